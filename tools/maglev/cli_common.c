/* maglev CLI: shared option handling, clock and progress bar. */
#include "cli_common.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <math.h>

#include "maglev/model.h"
#include "maglev/recorder.h"
#include "maglev/suggest.h"

int mg_cli_take_set(int argc, char** argv, int* i, mgCliModelOpts* o) {
  const char* a = argv[*i];
  const char* v = NULL;
  if (strcmp(a, "--set") == 0) {
    if (*i + 1 >= argc) {
      fprintf(stderr, "maglev: --set needs name=value\n");
      return -1;
    }
    v = argv[++*i];
  } else if (strncmp(a, "--set=", 6) == 0) {
    v = a + 6;
  } else {
    return 0;
  }
  if (!strchr(v, '=') || v[0] == '=') {
    fprintf(stderr, "maglev: --set %s: expected name=value\n", v);
    return -1;
  }
  if (o->nset >= MG_CLI_MAX_SET) {
    fprintf(stderr, "maglev: too many --set options\n");
    return -1;
  }
  o->set[o->nset++] = v;
  return 1;
}

void mg_cli_bad_option(const char* cmd, const char* arg, const char* const* known) {
  for (int i = 0; known && known[i]; i++)
    if (!strcmp(arg, known[i])) {
      fprintf(stderr, "maglev %s: %s needs a value (see --help)\n", cmd, arg);
      return;
    }
  const char* s = known ? mgu_did_you_mean(arg, known) : NULL;
  if (s)
    fprintf(stderr, "maglev %s: unknown option '%s' (did you mean '%s'?)\n", cmd, arg, s);
  else
    fprintf(stderr, "maglev %s: unknown or incomplete option '%s' (see --help)\n", cmd, arg);
}

int mg_cli_take_model(const char* cmd, const char* arg, mgCliModelOpts* o,
                      const char* const* known) {
  if (arg[0] == '-') {
    mg_cli_bad_option(cmd, arg, known);
    return -1;
  }
  if (o->model) {
    fprintf(stderr, "maglev %s: only one MODEL\n", cmd);
    return -1;
  }
  o->model = arg;
  return 0;
}

int mg_cli_double(const char* opt, const char* s, double* out) {
  char* end = NULL;
  double v = s ? strtod(s, &end) : 0;
  if (!s || end == s || *end) {
    fprintf(stderr, "maglev: %s: expected a number, got '%s'\n", opt, s ? s : "");
    return -1;
  }
  *out = v;
  return 0;
}

int mg_cli_positive(const char* cmd, const char* opt, const char* s, double* out) {
  char* end = NULL;
  double v = s ? strtod(s, &end) : 0;
  if (!s || end == s || *end || !(v > 0) || !isfinite(v)) {
    fprintf(stderr, "maglev %s: %s: must be a number > 0 (got '%s')\n", cmd, opt, s ? s : "");
    return -1;
  }
  *out = v;
  return 0;
}

int mg_cli_format(const char* cmd, const char* s, unsigned* mask) {
  char err[256];
  if (mg_format_parse(s, mask, err, sizeof(err))) {
    fprintf(stderr, "maglev %s: --format: %s\n", cmd, err);
    return -1;
  }
  unsigned missing = *mask & ~mg_format_available();
  if (missing) {
    fprintf(stderr, "maglev %s: --format %s: this maglev was built without it (%s)\n", cmd,
            mg_format_name(missing & (0u - missing)),
            (missing & MG_FORMAT_HDF5) ? "libhdf5-dev" : "libmatio-dev");
    return -1;
  }
  return 0;
}

void mg_cli_channel_hint(const mgModel* m, const char* name, char* buf, size_t bufsz) {
  const char* s = mg_channel_suggest(m, name);
  if (s)
    snprintf(buf, bufsz, " (did you mean '%s'?)", s);
  else if (bufsz)
    buf[0] = 0;
}

void mg_cli_param_hint(const mgModel* m, const char* name, char* buf, size_t bufsz) {
  const char* list[MG_CLI_MAX_SET + 1];
  int n = m->z.nparam < MG_CLI_MAX_SET ? m->z.nparam : MG_CLI_MAX_SET;
  for (int i = 0; i < n; i++) list[i] = m->param_name[i];
  list[n] = NULL;
  const char* s = mgu_did_you_mean(name, list);
  if (s)
    snprintf(buf, bufsz, " (did you mean '%s'?)", s);
  else if (bufsz)
    buf[0] = 0;
}

volatile sig_atomic_t mg_cli_signal = 0;

static void on_signal(int sig) { mg_cli_signal = sig; }

void mg_cli_catch_signals(void) {
  struct sigaction sa;
  memset(&sa, 0, sizeof(sa));
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND; /* a second signal ends the process */
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
}

double mg_cli_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void mg_progress_init(mgProgress* p, double t_end) {
  p->t0_wall = mg_cli_now();
  p->last_draw = 0;
  p->t_end = t_end;
  p->active = 0;
  p->enabled = isatty(2);
}

void mg_progress_update(mgProgress* p, double t) {
  if (!p->enabled) return;
  double now = mg_cli_now();
  if (now - p->t0_wall < 1.0 || now - p->last_draw < 0.1) return;
  p->last_draw = now;
  p->active = 1;
  double frac = p->t_end > 0 ? t / p->t_end : 1;
  if (frac > 1) frac = 1;
  int w = 40, k = (int)(frac * w);
  char bar[64];
  for (int i = 0; i < w; i++) bar[i] = i < k ? '#' : '.';
  bar[w] = 0;
  double el = now - p->t0_wall;
  double eta = frac > 0 ? el * (1 - frac) / frac : 0;
  fprintf(stderr, "\r[%s] %5.1f%%  t = %.3f s  elapsed %.1f s  eta %.1f s ", bar, 100 * frac, t,
          el, eta);
}

void mg_progress_done(mgProgress* p) {
  if (p->active) fprintf(stderr, "\n");
  p->active = 0;
}
