/* maglev sweep MODEL --vary NAME=LIST ...: a parameter study. Every point of
 * the cartesian product of the varied parameters' value lists is an
 * independent simulation (the spec loaded once with the --set list, edited
 * with mg_spec_set to the varied values and compiled; the file loaded again
 * with the varied values as --set only when a varied parameter shapes the
 * model, e.g. a repeat count; mg_simulate with a recorder into
 * DIR/run_<k>/); the runs are spread
 * over worker processes (fork/waitpid, at most --jobs at a time); one summary
 * row per run goes to DIR/sweep.csv, written atomically in run order.
 *
 * Worker processes rather than threads: every run is isolated (a crash or an
 * abort in one run cannot take the sweep down, and the parent reports it), and
 * no thread-safety of the libraries needs to be assumed. A worker hands
 * its result row back in DIR/run_<k>/sweep_row.txt (removed by the parent). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_common.h"
#include "commands.h"
#include "maglev/comfort_run.h"
#include "maglev/equilibrium.h"
#include "maglev/model.h"
#include "maglev/recorder.h"
#include "maglev/sim.h"
#include "maglev/spec.h"
#include "maglev/status.h"

#define SWEEP_MAX_VARY 16
#define SWEEP_MAX_METRIC 64
#define SWEEP_MAX_RUNS 1000000
#define SWEEP_MAX_VALUES 100000

static void help(void) {
  printf(
      "usage: maglev sweep MODEL --vary NAME=LIST [--vary NAME=LIST]... [options]\n\n"
      "Runs one simulation per point of the cartesian product of the varied\n"
      "parameters (the first --vary varies slowest), in parallel worker processes.\n"
      "Run k writes DIR/run_<k>/timeseries.csv and summary.json as `maglev run`;\n"
      "DIR/sweep.csv gets one row per run in run order: run, each varied\n"
      "parameter, status, wall_s, and one column per --metric.\n\n"
      "LIST: v1,v2,...   explicit values\n"
      "      a:b:n       n >= 1 equally spaced values from a to b (linspace)\n\n"
      "options:\n"
      "  --set name=value      override a parameter in every run (repeatable)\n"
      "  --jobs N              parallel runs (default: number of online cores)\n"
      "  --out DIR             output directory (default out/<model name>_sweep)\n"
      "  --metric CHANNEL:STAT min, max, rms or mean of an output channel over\n"
      "                        all samples of a run, e.g. cabin.az:max (repeatable)\n"
      "  --metric POINT:INDEX  a ride-comfort index of a comfort point, e.g.\n"
      "                        floor_mid:wz_z, floor_mid:aw_z, floor_mid:nmv\n"
      "  --duration T          simulated time per run (default: the model's)\n"
      "  --rate HZ             output rate (default: the model's)\n"
      "  --format F[,F...]     run outputs: csv, hdf5, mat (default: the model's, csv)\n\n"
      "exit codes: 0 all runs ok, 2 usage, 3 invalid model/parameter/channel,\n"
      "4 at least one run failed (its status is in sweep.csv), 5 output error.\n");
}

typedef struct {
  char* name;
  int n;
  double* v;
} Vary;

typedef enum { ST_MIN = 0, ST_MAX, ST_RMS, ST_MEAN, ST_COMFORT } MetricStat;
static const char* const stat_names[] = {"min", "max", "rms", "mean"};

typedef struct {
  const char* spec; /* "CHANNEL:stat" as given */
  char chan[MG_CHAN_NAME_MAX];
  int stat;
  int k;       /* channel index in the model (ST_COMFORT: comfort point) */
  int comfort; /* ST_COMFORT: the comfort index (comfort_run.h) of the point `chan` */
} Metric;

/* parse LIST (see help) into v->v; returns 0 or prints an error and returns -1 */
static int parse_list(const char* name, const char* list, Vary* v) {
  if (!*list) {
    fprintf(stderr, "maglev sweep: --vary %s: empty value list\n", name);
    return -1;
  }
  const char* c1 = strchr(list, ':');
  if (c1) {
    char buf[256];
    if (strlen(list) >= sizeof(buf)) {
      fprintf(stderr, "maglev sweep: --vary %s: range too long\n", name);
      return -1;
    }
    strcpy(buf, list);
    char* p[3];
    int np = 0;
    char* s = buf;
    for (;;) {
      if (np == 3) {
        np = 4;
        break;
      }
      p[np++] = s;
      char* c = strchr(s, ':');
      if (!c) break;
      *c = 0;
      s = c + 1;
    }
    double a, b, n;
    char* e;
    int ok = np == 3;
    if (ok) {
      a = strtod(p[0], &e);
      ok = e != p[0] && !*e && isfinite(a);
    }
    if (ok) {
      b = strtod(p[1], &e);
      ok = e != p[1] && !*e && isfinite(b);
    }
    if (ok) {
      n = strtod(p[2], &e);
      ok = e != p[2] && !*e && n >= 1 && n <= SWEEP_MAX_VALUES && n == floor(n);
    }
    if (!ok) {
      fprintf(stderr,
              "maglev sweep: --vary %s=%s: malformed range (expected a:b:n with numbers a, b "
              "and an integer 1 <= n <= %d)\n",
              name, list, SWEEP_MAX_VALUES);
      return -1;
    }
    v->n = (int)n;
    v->v = malloc((size_t)v->n * sizeof(double));
    if (!v->v) return -1;
    for (int i = 0; i < v->n; i++)
      v->v[i] = v->n == 1 ? a : (i == v->n - 1 ? b : a + (b - a) * i / (v->n - 1));
    return 0;
  }
  int n = 1;
  for (const char* s = list; *s; s++) n += *s == ',';
  if (n > SWEEP_MAX_VALUES) {
    fprintf(stderr, "maglev sweep: --vary %s: more than %d values\n", name, SWEEP_MAX_VALUES);
    return -1;
  }
  v->v = malloc((size_t)n * sizeof(double));
  if (!v->v) return -1;
  v->n = 0;
  const char* s = list;
  for (int i = 0; i < n; i++) {
    const char* end = strchr(s, ',');
    size_t len = end ? (size_t)(end - s) : strlen(s);
    char buf[128];
    char* e = NULL;
    double x = 0;
    if (len > 0 && len < sizeof(buf)) {
      memcpy(buf, s, len);
      buf[len] = 0;
      x = strtod(buf, &e);
    }
    if (len == 0 || len >= sizeof(buf) || e == buf || *e || !isfinite(x)) {
      fprintf(stderr, "maglev sweep: --vary %s=%s: value %d is %s\n", name, list, i + 1,
              len == 0 ? "empty" : "not a number");
      return -1;
    }
    v->v[v->n++] = x;
    s = end ? end + 1 : s + len;
  }
  return 0;
}

static int parse_metric(const char* a, Metric* mt) {
  const char* c = strrchr(a, ':');
  size_t len = c ? (size_t)(c - a) : 0;
  mt->spec = a;
  mt->stat = -1;
  if (c)
    for (int s = 0; s < 4; s++)
      if (!strcmp(c + 1, stat_names[s])) mt->stat = s;
  /* POINT:INDEX, a ride-comfort index of a comfort point (docs/comfort.md) */
  if (c && mt->stat < 0 && (mt->comfort = mg_comfort_index_find(c + 1)) >= 0) mt->stat = ST_COMFORT;
  if (!c || len == 0 || len >= MG_CHAN_NAME_MAX || mt->stat < 0) {
    fprintf(stderr,
            "maglev sweep: --metric %s: expected CHANNEL:min|max|rms|mean or "
            "COMFORT_POINT:INDEX (wz_z, aw_z, nmv, ...: docs/comfort.md)\n",
            a);
    return -1;
  }
  memcpy(mt->chan, a, len);
  mt->chan[len] = 0;
  return 0;
}

/* ---------------------------------------------------------------- one run */

typedef struct {
  mgRecorder* rec;
  int nm;
  const Metric* mt;
  double* acc; /* (nm) running min / max / sum of squares / sum */
  long n;
  mgComfortRun* comfort; /* the comfort metrics' meters, NULL: none */
  double t_rec;          /* s, first recorded time (scenario settle_time) */
} RunCtx;

static int on_sample(const mgModel* m, const mgData* d, void* ctx) {
  RunCtx* c = ctx;
  if (d->t < c->t_rec - 1e-9) return 0; /* settle phase: not recorded */
  if (c->comfort) mg_comfort_run_sample(m, d, c->comfort);
  for (int j = 0; j < c->nm; j++) {
    if (c->mt[j].stat == ST_COMFORT) continue;
    double v = mg_channel_value(m, d, c->mt[j].k);
    double* a = &c->acc[j];
    switch (c->mt[j].stat) {
      case ST_MIN: *a = c->n == 0 ? v : fmin(*a, v); break;
      case ST_MAX: *a = c->n == 0 ? v : fmax(*a, v); break;
      case ST_RMS: *a += v * v; break;
      default: *a += v; break;
    }
  }
  c->n++;
  return mg_recorder_sample(m, d, c->rec);
}

typedef struct {
  const char* model;
  mgSpec* spec; /* the loaded spec (edited in each worker), NULL: load each run */
  int nset;
  const char** set; /* (nset + nvary) */
  int nvary;
  const Vary* vary;
  int nm;
  Metric* mt;
  const char* outdir;
  double duration, rate;
  unsigned formats;
} Sweep;

/* indices of run k into each value list (first --vary slowest) */
static void run_point(const Sweep* S, long k, int* idx) {
  for (int i = S->nvary - 1; i >= 0; i--) {
    idx[i] = (int)(k % S->vary[i].n);
    k /= S->vary[i].n;
  }
}

/* the worker: simulate run k and write its row file; returns the exit code */
static int worker(const Sweep* S, long k) {
  int idx[SWEEP_MAX_VARY];
  char setbuf[SWEEP_MAX_VARY][MG_NAME_MAX + 40];
  run_point(S, k, idx);
  for (int i = 0; i < S->nvary; i++) {
    snprintf(setbuf[i], sizeof(setbuf[i]), "%s=%.17g", S->vary[i].name, S->vary[i].v[idx[i]]);
    S->set[S->nset + i] = setbuf[i];
  }
  char dir[2048], path[2100], err[1024], msg[1024];
  snprintf(dir, sizeof(dir), "%s/run_%ld", S->outdir, k);
  snprintf(path, sizeof(path), "%s/sweep_row.txt", dir);
  double w0 = mg_cli_now();
  int status = MG_OK, rc = MG_EXIT_OK;
  double acc[SWEEP_MAX_METRIC] = {0};
  long nsamp = 0;
  msg[0] = 0;
  mgModel* m = NULL;
  if (S->spec) { /* this worker's own copy of the spec (fork) */
    int ok = 1;
    for (int i = 0; i < S->nvary && ok; i++)
      ok = mg_spec_set(S->spec, S->vary[i].name, S->vary[i].v[idx[i]], err, sizeof(err)) == MG_OK;
    if (ok) m = mg_compile(S->spec, err, sizeof(err));
  } else {
    m = mg_model_load(S->model, S->nset + S->nvary, S->set, err, sizeof(err));
  }
  if (!m) {
    status = MG_ERR_INPUT;
    rc = MG_EXIT_INPUT;
    snprintf(msg, sizeof(msg), "%s", err);
    mkdir(dir, 0777);
  } else {
    mgData* d = mg_data_create(m);
    mgRecorder* rec = d ? mg_recorder_open_format(m, dir, S->formats, err, sizeof(err)) : NULL;
    if (!rec) {
      status = d ? MG_ERR_IO : MG_ERR_MEMORY;
      rc = MG_EXIT_IO;
      snprintf(msg, sizeof(msg), "%s", d ? err : "out of memory");
    } else {
      mgSimOptions opt;
      mg_sim_options_default(m, &opt);
      if (S->duration > 0) opt.t1 = S->duration;
      if (S->rate > 0) opt.rate = S->rate;
      int ncomfort = 0;
      for (int j = 0; j < S->nm; j++) {
        int cf = S->mt[j].stat == ST_COMFORT;
        ncomfort += cf;
        S->mt[j].k = cf ? mg_name2id(m, MG_OBJ_COMFORT, S->mt[j].chan)
                        : mg_channel_find(m, S->mt[j].chan);
      }
      int bad = 0;
      for (int j = 0; j < S->nm; j++) bad |= S->mt[j].k < 0;
      RunCtx ctx = {rec, S->nm, S->mt, acc, 0, NULL, opt.t0};
      opt.t0 -= mg_sim_settle_time(m, opt.rate);
      /* the comfort points' indices: in summary.json as maglev run, and for the metrics */
      if ((ncomfort || m->z.ncomfort) && !bad &&
          mg_comfort_run_create(m, opt.rate, (long)((opt.t1 - opt.t0) * opt.rate) + 2,
                                &ctx.comfort, err, sizeof(err)) != MG_OK)
        bad = 2;
      mgSimStats st;
      memset(&st, 0, sizeof(st));
      if (bad) {
        status = MG_ERR_INPUT;
        snprintf(msg, sizeof(msg), "%s",
                 bad == 2 ? err : "a --metric channel does not exist in this run's model");
      } else {
        status = m->opt.start_equilibrium ? mg_start_equilibrium(m, d, opt.t0, msg, sizeof(msg)) : MG_OK;
        if (status == MG_OK) status = mg_simulate(m, d, &opt, on_sample, &ctx, &st, msg, sizeof(msg));
      }
      if (ctx.comfort && mg_comfort_run_evaluate(ctx.comfort, err, sizeof(err)) == MG_OK) {
        for (int j = 0; j < S->nm; j++)
          if (S->mt[j].stat == ST_COMFORT)
            acc[j] = mg_comfort_run_value(ctx.comfort, S->mt[j].k, S->mt[j].comfort);
        size_t cap = 4096 + (size_t)m->z.ncomfort * 2048;
        char* js = malloc(cap);
        if (js && mg_comfort_run_json(ctx.comfort, js, cap) > 0) mg_recorder_set_extra(rec, js);
        free(js);
      }
      mg_comfort_run_free(ctx.comfort);
      nsamp = ctx.n;
      rc = status >= 0 ? MG_EXIT_OK : bad ? MG_EXIT_INPUT : MG_EXIT_RUN;
      if (mg_recorder_close(rec, d, status, msg, &st, mg_cli_now() - w0, err, sizeof(err))) {
        fprintf(stderr, "maglev sweep: run %ld: %s\n", k, err);
        rc = MG_EXIT_IO;
      }
    }
    mg_data_free(d);
    mg_model_free(m);
  }
  double wall = mg_cli_now() - w0;
  FILE* f = fopen(path, "w");
  if (!f) {
    fprintf(stderr, "maglev sweep: run %ld: cannot write %s: %s\n", k, path, strerror(errno));
    return MG_EXIT_IO;
  }
  fprintf(f, "%d %.17g", status, wall);
  for (int j = 0; j < S->nm; j++) {
    double v = acc[j];
    if (nsamp == 0)
      v = NAN;
    else if (S->mt[j].stat == ST_RMS)
      v = sqrt(v / (double)nsamp);
    else if (S->mt[j].stat == ST_MEAN)
      v = v / (double)nsamp;
    fprintf(f, " %.17g", v);
  }
  fprintf(f, "\n");
  if (fclose(f)) return MG_EXIT_IO;
  if (status < 0 && msg[0]) fprintf(stderr, "maglev sweep: run %ld: %s: %s\n", k, mg_status_key(status), msg);
  return rc;
}

/* --------------------------------------------------------------- the sweep */

typedef struct {
  int status;   /* mg status of the run (from its row file) */
  int crashed;  /* worker killed by a signal or ended without a row file */
  int exit_code;
  double wall;
  double* metric; /* (nm) */
} RunRow;

static int read_row(const Sweep* S, long k, RunRow* r) {
  char path[2100];
  snprintf(path, sizeof(path), "%s/run_%ld/sweep_row.txt", S->outdir, k);
  FILE* f = fopen(path, "r");
  if (!f) return -1;
  int ok = fscanf(f, "%d %lf", &r->status, &r->wall) == 2;
  for (int j = 0; ok && j < S->nm; j++) {
    char tok[64];
    ok = fscanf(f, "%63s", tok) == 1;
    if (ok) r->metric[j] = strtod(tok, NULL); /* also reads nan/inf */
  }
  fclose(f);
  if (ok) unlink(path);
  return ok ? 0 : -1;
}

static int write_csv(const Sweep* S, long nrun, const RunRow* rows, char* err, size_t errsz) {
  char path[2100], tmp[2200];
  snprintf(path, sizeof(path), "%s/sweep.csv", S->outdir);
  snprintf(tmp, sizeof(tmp), "%s.tmp.%ld", path, (long)getpid());
  FILE* f = fopen(tmp, "w");
  if (!f) {
    snprintf(err, errsz, "cannot write %s: %s", tmp, strerror(errno));
    return -1;
  }
  fprintf(f, "run");
  for (int i = 0; i < S->nvary; i++) fprintf(f, ",%s", S->vary[i].name);
  fprintf(f, ",status,wall_s");
  for (int j = 0; j < S->nm; j++) fprintf(f, ",%s", S->mt[j].spec);
  fprintf(f, "\n");
  int idx[SWEEP_MAX_VARY];
  for (long k = 0; k < nrun; k++) {
    run_point(S, k, idx);
    fprintf(f, "%ld", k);
    for (int i = 0; i < S->nvary; i++) fprintf(f, ",%.17g", S->vary[i].v[idx[i]]);
    const RunRow* r = &rows[k];
    fprintf(f, ",%s,%.6g", r->crashed ? "crashed" : mg_status_key(r->status), r->wall);
    for (int j = 0; j < S->nm; j++) fprintf(f, ",%.17g", r->crashed ? NAN : r->metric[j]);
    fprintf(f, "\n");
  }
  if (fflush(f) || ferror(f)) {
    fclose(f);
    unlink(tmp);
    snprintf(err, errsz, "write error on %s", tmp);
    return -1;
  }
  fclose(f);
  if (rename(tmp, path)) {
    snprintf(err, errsz, "cannot rename %s to %s: %s", tmp, path, strerror(errno));
    unlink(tmp);
    return -1;
  }
  return 0;
}

static int mkdir_p(const char* dir) {
  char buf[2048];
  if (strlen(dir) >= sizeof(buf)) return -1;
  strcpy(buf, dir);
  for (char* p = buf + 1; *p; p++)
    if (*p == '/') {
      *p = 0;
      if (mkdir(buf, 0777) && errno != EEXIST) return -1;
      *p = '/';
    }
  if (mkdir(buf, 0777) && errno != EEXIST) return -1;
  struct stat sb;
  return stat(buf, &sb) == 0 && S_ISDIR(sb.st_mode) ? 0 : -1;
}

static const char* const options[] = {"--set", "--vary", "--metric", "--jobs", "--out",
                                      "--duration", "--rate", "--format", "--help", NULL};

int cmd_sweep(int argc, char** argv) {
  mgCliModelOpts o = {0};
  unsigned formats = 0;
  Vary vary[SWEEP_MAX_VARY];
  Metric mt[SWEEP_MAX_METRIC];
  int nvary = 0, nm = 0, rc = MG_EXIT_OK;
  long jobs = 0;
  const char* outdir = NULL;
  double duration = -1, rate = -1;
  memset(vary, 0, sizeof(vary));
  for (int i = 1; i < argc && rc == MG_EXIT_OK; i++) {
    int r = mg_cli_take_set(argc, argv, &i, &o);
    if (r < 0) rc = MG_EXIT_USAGE;
    if (r) continue;
    const char* a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
      help();
      goto done;
    } else if (!strcmp(a, "--vary") && v) {
      i++;
      const char* eq = strchr(v, '=');
      if (!eq || eq == v) {
        fprintf(stderr, "maglev sweep: --vary %s: expected NAME=v1,v2,... or NAME=a:b:n\n", v);
        rc = MG_EXIT_USAGE;
        break;
      }
      if (nvary == SWEEP_MAX_VARY) {
        fprintf(stderr, "maglev sweep: at most %d --vary options\n", SWEEP_MAX_VARY);
        rc = MG_EXIT_USAGE;
        break;
      }
      size_t len = (size_t)(eq - v);
      char* name = malloc(len + 1);
      memcpy(name, v, len);
      name[len] = 0;
      vary[nvary].name = name;
      nvary++;
      for (int k = 0; k < nvary - 1; k++)
        if (!strcmp(vary[k].name, name)) {
          fprintf(stderr, "maglev sweep: --vary %s given twice\n", name);
          rc = MG_EXIT_USAGE;
        }
      if (rc == MG_EXIT_OK && parse_list(name, eq + 1, &vary[nvary - 1])) rc = MG_EXIT_USAGE;
    } else if (!strcmp(a, "--metric") && v) {
      i++;
      if (nm == SWEEP_MAX_METRIC) {
        fprintf(stderr, "maglev sweep: at most %d --metric options\n", SWEEP_MAX_METRIC);
        rc = MG_EXIT_USAGE;
      } else if (parse_metric(v, &mt[nm])) {
        rc = MG_EXIT_USAGE;
      } else {
        nm++;
      }
    } else if (!strcmp(a, "--jobs") && v) {
      double j;
      i++;
      if (mg_cli_double(a, v, &j) || j < 1 || j > 4096 || j != floor(j)) {
        fprintf(stderr, "maglev sweep: --jobs: an integer 1..4096\n");
        rc = MG_EXIT_USAGE;
      } else {
        jobs = (long)j;
      }
    } else if (!strcmp(a, "--out") && v) {
      outdir = argv[++i];
    } else if (!strcmp(a, "--duration") && v) {
      i++;
      if (mg_cli_positive("sweep", a, v, &duration)) rc = MG_EXIT_USAGE;
    } else if (!strcmp(a, "--rate") && v) {
      i++;
      if (mg_cli_positive("sweep", a, v, &rate)) rc = MG_EXIT_USAGE;
    } else if (!strcmp(a, "--format") && v) {
      i++;
      if (mg_cli_format("sweep", v, &formats)) rc = MG_EXIT_USAGE;
    } else if (mg_cli_take_model("sweep", a, &o, options)) {
      rc = MG_EXIT_USAGE;
    }
  }
  if (rc != MG_EXIT_OK) goto done;
  if (!o.model || nvary == 0) {
    fprintf(stderr, "usage: maglev sweep MODEL --vary NAME=LIST [--vary ...] [options] (see --help)\n");
    rc = MG_EXIT_USAGE;
    goto done;
  }
  long nrun = 1;
  for (int i = 0; i < nvary; i++) {
    nrun *= vary[i].n;
    if (nrun > SWEEP_MAX_RUNS) {
      fprintf(stderr, "maglev sweep: more than %d runs\n", SWEEP_MAX_RUNS);
      rc = MG_EXIT_USAGE;
      goto done;
    }
  }
  /* load the model once; validate the varied names (parameters of the
   * model, not also in --set) and the metric channels before starting any run */
  char err[8192];
  mgSpec* spec0 = mg_spec_load(o.model, o.nset, o.set, err, sizeof(err));
  mgModel* m0 = spec0 ? mg_compile(spec0, err, sizeof(err)) : NULL;
  if (!m0) {
    fprintf(stderr, "%s\n", err);
    mg_spec_free(spec0);
    rc = MG_EXIT_INPUT;
    goto done;
  }
  int reload = 0;
  for (int i = 0; i < nvary && rc == MG_EXIT_OK; i++) {
    int structural = 0;
    if (mg_spec_param_find(spec0, vary[i].name, &structural, err, sizeof(err)) == 0) {
      fprintf(stderr, "maglev sweep: %s: --vary %s: %s\n", o.model, vary[i].name, err);
      rc = MG_EXIT_INPUT;
    }
    reload |= structural; /* e.g. a repeat count: each run loads the file */
    size_t len = strlen(vary[i].name);
    for (int s = 0; s < o.nset && rc == MG_EXIT_OK; s++)
      if (!strncmp(o.set[s], vary[i].name, len) && o.set[s][len] == '=') {
        fprintf(stderr, "maglev sweep: %s is both varied and set with --set\n", vary[i].name);
        rc = MG_EXIT_USAGE;
      }
  }
  for (int j = 0; j < nm && rc == MG_EXIT_OK; j++) {
    if (mt[j].stat == ST_COMFORT) {
      if (mg_name2id(m0, MG_OBJ_COMFORT, mt[j].chan) < 0) {
        fprintf(stderr, "maglev sweep: --metric %s: no comfort point '%s' in %s (%d comfort points)\n",
                mt[j].spec, mt[j].chan, o.model, m0->z.ncomfort);
        rc = MG_EXIT_INPUT;
      }
      continue;
    }
    int found = mg_channel_find(m0, mt[j].chan) >= 0;
    if (!found) {
      char hint[MG_CHAN_NAME_MAX + 32];
      mg_cli_channel_hint(m0, mt[j].chan, hint, sizeof(hint));
      fprintf(stderr,
              "maglev sweep: --metric %s: no channel '%s' in %s%s; `maglev channels %s` lists "
              "the %d channels\n",
              mt[j].spec, mt[j].chan, o.model, hint, o.model, m0->nchan);
      rc = MG_EXIT_INPUT;
    }
  }
  mg_model_free(m0);
  if (reload) {
    mg_spec_free(spec0);
    spec0 = NULL;
  }
  if (rc != MG_EXIT_OK) {
    mg_spec_free(spec0);
    goto done;
  }

  char defdir[1024];
  if (!outdir) {
    const char* base = strrchr(o.model, '/');
    base = base ? base + 1 : o.model;
    snprintf(defdir, sizeof(defdir), "out/%s", base);
    char* dot = strrchr(defdir, '.');
    if (dot && dot > defdir + 4) *dot = 0;
    strncat(defdir, "_sweep", sizeof(defdir) - strlen(defdir) - 1);
    outdir = defdir;
  }
  if (mkdir_p(outdir)) {
    fprintf(stderr, "maglev sweep: cannot create %s: %s\n", outdir, strerror(errno));
    mg_spec_free(spec0);
    rc = MG_EXIT_IO;
    goto done;
  }
  if (jobs <= 0) {
    jobs = sysconf(_SC_NPROCESSORS_ONLN);
    if (jobs < 1) jobs = 1;
  }
  if (jobs > nrun) jobs = nrun;

  const char** set = malloc(((size_t)o.nset + nvary + 1) * sizeof(char*));
  RunRow* rows = calloc((size_t)nrun, sizeof(RunRow));
  double* mbuf = calloc((size_t)nrun * (nm + 1), sizeof(double));
  pid_t* pid = calloc((size_t)nrun, sizeof(pid_t));
  if (!set || !rows || !mbuf || !pid) {
    fprintf(stderr, "maglev sweep: out of memory\n");
    free(set);
    free(rows);
    free(mbuf);
    free(pid);
    mg_spec_free(spec0);
    rc = MG_EXIT_IO;
    goto done;
  }
  for (int s = 0; s < o.nset; s++) set[s] = o.set[s];
  Sweep S = {o.model, spec0, o.nset, set, nvary, vary, nm, mt, outdir, duration, rate, formats};
  for (long k = 0; k < nrun; k++) rows[k].metric = &mbuf[(size_t)k * (nm + 1)];

  double w0 = mg_cli_now();
  long next = 0, running = 0, ndone = 0;
  fprintf(stderr, "maglev sweep: %ld runs, %ld jobs -> %s/\n", nrun, jobs, outdir);
  while (ndone < nrun) {
    /* start workers up to the job limit */
    while (running < jobs && next < nrun) {
      fflush(stdout);
      fflush(stderr);
      pid_t p = fork();
      if (p < 0) {
        if (running == 0) {
          fprintf(stderr, "maglev sweep: fork failed: %s\n", strerror(errno));
          rows[next].crashed = 1;
          rows[next].exit_code = MG_EXIT_RUN;
          next++;
          ndone++;
        }
        break;
      }
      if (p == 0) _exit(worker(&S, next));
      pid[next++] = p;
      running++;
    }
    if (running == 0) continue;
    int wst;
    pid_t p = waitpid(-1, &wst, 0);
    if (p < 0) {
      if (errno == EINTR) continue;
      fprintf(stderr, "maglev sweep: waitpid: %s\n", strerror(errno));
      break;
    }
    long k = -1;
    for (long j = 0; j < next; j++)
      if (pid[j] == p) k = j;
    if (k < 0) continue;
    pid[k] = 0;
    running--;
    ndone++;
    RunRow* r = &rows[k];
    if (WIFEXITED(wst)) {
      r->exit_code = WEXITSTATUS(wst);
      if (read_row(&S, k, r)) r->crashed = 1;
    } else {
      r->crashed = 1;
      r->exit_code = MG_EXIT_RUN;
    }
    if (r->crashed)
      fprintf(stderr, "maglev sweep: run %ld: worker %s\n", k,
              WIFSIGNALED(wst) ? strsignal(WTERMSIG(wst)) : "ended without a result");
    else
      fprintf(stderr, "maglev sweep: run %ld/%ld: %s (%.3f s)\n", k, nrun, mg_status_key(r->status),
              r->wall);
  }
  int nfail = 0, worst = MG_EXIT_OK;
  for (long k = 0; k < nrun; k++) {
    const RunRow* r = &rows[k];
    if (r->crashed || r->status < 0) nfail++;
    int e = r->crashed ? MG_EXIT_RUN : r->exit_code;
    /* precedence: output error > invalid input > run failure */
    if (e == MG_EXIT_IO || (e == MG_EXIT_INPUT && worst != MG_EXIT_IO) ||
        (e == MG_EXIT_RUN && worst == MG_EXIT_OK))
      worst = e;
  }
  if (ndone < nrun) worst = MG_EXIT_RUN;
  if (write_csv(&S, nrun, rows, err, sizeof(err))) {
    fprintf(stderr, "maglev sweep: %s\n", err);
    worst = MG_EXIT_IO;
  }
  fprintf(stderr, "maglev sweep: %ld runs, %d failed, %.3f s wall -> %s/sweep.csv\n", nrun, nfail,
          mg_cli_now() - w0, outdir);
  rc = worst;
  mg_spec_free(spec0);
  free(set);
  free(rows);
  free(mbuf);
  free(pid);
done:
  for (int i = 0; i < nvary; i++) {
    free(vary[i].name);
    free(vary[i].v);
  }
  return rc;
}
