/* maglev sweep: the grid. Axes multiply (the first --vary varies slowest);
 * the parameters of one axis (a --vary and the --zip after it) step
 * together; --seeds adds the realisations as the last, fastest axis, so the
 * realisations of a point are consecutive runs. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sweep.h"

/* LIST: v1,v2,... or a:b:n (linspace); 0 or an error printed and -1 */
static int parse_list(const char* opt, const char* name, const char* list, SwParam* p) {
  if (!*list) {
    fprintf(stderr, "maglev sweep: %s %s: empty value list\n", opt, name);
    return -1;
  }
  if (strchr(list, ':')) {
    double x[3];
    int np = 0, ok = 1;
    const char* s = list;
    while (ok && np < 4) {
      char* e;
      double v = strtod(s, &e);
      ok = e != s && isfinite(v) && (*e == ':' || *e == 0) && np < 3;
      if (ok) x[np++] = v;
      if (!ok || *e == 0) break;
      s = e + 1;
    }
    ok = ok && np == 3 && x[2] >= 1 && x[2] <= SW_MAX_VALUES && x[2] == floor(x[2]);
    if (!ok) {
      fprintf(stderr,
              "maglev sweep: %s %s=%s: malformed range (expected a:b:n with numbers a, b "
              "and an integer 1 <= n <= %d)\n",
              opt, name, list, SW_MAX_VALUES);
      return -1;
    }
    p->n = (int)x[2];
    p->v = malloc((size_t)p->n * sizeof(double));
    if (!p->v) return -1;
    for (int i = 0; i < p->n; i++)
      p->v[i] = p->n == 1 ? x[0] : (i == p->n - 1 ? x[1] : x[0] + (x[1] - x[0]) * i / (p->n - 1));
    return 0;
  }
  int n = 1;
  for (const char* s = list; *s; s++) n += *s == ',';
  if (n > SW_MAX_VALUES) {
    fprintf(stderr, "maglev sweep: %s %s: more than %d values\n", opt, name, SW_MAX_VALUES);
    return -1;
  }
  p->v = malloc((size_t)n * sizeof(double));
  if (!p->v) return -1;
  p->n = 0;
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
      fprintf(stderr, "maglev sweep: %s %s=%s: value %d is %s\n", opt, name, list, i + 1,
              len == 0 ? "empty" : "not a number");
      return -1;
    }
    p->v[p->n++] = x;
    s = end ? end + 1 : s + len;
  }
  return 0;
}

static int add_param(Sweep* S, const char* opt, const char* name, size_t len) {
  if (S->npar == SW_MAX_PARAM) {
    fprintf(stderr, "maglev sweep: at most %d varied parameters\n", SW_MAX_PARAM);
    return -1;
  }
  for (int i = 0; i < S->npar; i++)
    if (strlen(S->par[i].name) == len && !strncmp(S->par[i].name, name, len)) {
      fprintf(stderr, "maglev sweep: %s %.*s: parameter varied twice\n", opt, (int)len, name);
      return -1;
    }
  SwParam* p = &S->par[S->npar];
  memset(p, 0, sizeof(*p));
  p->name = malloc(len + 1);
  if (!p->name) return -1;
  memcpy(p->name, name, len);
  p->name[len] = 0;
  S->npar++;
  return 0;
}

int sw_grid_add(Sweep* S, const char* arg, int zip) {
  const char* opt = zip ? "--zip" : "--vary";
  const char* eq = strchr(arg, '=');
  if (!eq || eq == arg) {
    fprintf(stderr, "maglev sweep: %s %s: expected NAME=v1,v2,... or NAME=a:b:n\n", opt, arg);
    return -1;
  }
  if (zip && (S->naxis == 0 || S->axis[S->naxis - 1].first == S->seed_axis)) {
    fprintf(stderr, "maglev sweep: --zip %s: needs a --vary before it (it steps with that one)\n",
            arg);
    return -1;
  }
  if (add_param(S, opt, arg, (size_t)(eq - arg))) return -1;
  SwParam* p = &S->par[S->npar - 1];
  if (parse_list(opt, p->name, eq + 1, p)) return -1;
  if (zip) {
    SwAxis* a = &S->axis[S->naxis - 1];
    if (p->n != a->n) {
      fprintf(stderr,
              "maglev sweep: --zip %s: %d values, but %s (the --vary it zips with) has %d\n",
              p->name, p->n, S->par[a->first].name, a->n);
      return -1;
    }
    a->np++;
    p->axis = S->naxis - 1;
  } else {
    S->axis[S->naxis] = (SwAxis){S->npar - 1, 1, p->n};
    p->axis = S->naxis++;
  }
  return 0;
}

int sw_grid_add_seeds(Sweep* S, const char* name, int n, double base) {
  if (add_param(S, "--seeds over", name, strlen(name))) return -1;
  SwParam* p = &S->par[S->npar - 1];
  p->n = n;
  p->v = malloc((size_t)n * sizeof(double));
  if (!p->v) return -1;
  for (int i = 0; i < n; i++) p->v[i] = base + i;
  S->axis[S->naxis] = (SwAxis){S->npar - 1, 1, n};
  p->axis = S->seed_axis = S->naxis++;
  S->nseeds = n;
  return 0;
}

long sw_grid_count(const Sweep* S) {
  long n = 1;
  for (int a = 0; a < S->naxis; a++) {
    n *= S->axis[a].n;
    if (n > SW_MAX_RUNS) return -1;
  }
  return n;
}

double sw_grid_value(const Sweep* S, long k, int p) {
  int ax = S->par[p].axis;
  for (int a = S->naxis - 1; a > ax; a--) k /= S->axis[a].n;
  return S->par[p].v[k % S->axis[ax].n];
}

/* a growing text buffer */
typedef struct {
  char* s;
  size_t len, cap;
  int bad;
} Text;

static void put(Text* t, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
static void put(Text* t, const char* fmt, ...) {
  for (int pass = 0; pass < 2 && !t->bad; pass++) {
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(t->s ? t->s + t->len : NULL, t->s ? t->cap - t->len : 0, fmt, ap);
    va_end(ap);
    if (n < 0) {
      t->bad = 1;
    } else if (t->s && (size_t)n < t->cap - t->len) {
      t->len += (size_t)n;
      return;
    } else {
      size_t cap = t->cap ? t->cap : 4096;
      while (cap < t->len + (size_t)n + 1) cap *= 2;
      char* s = realloc(t->s, cap);
      if (!s) t->bad = 1;
      t->s = s ? s : t->s;
      t->cap = s ? cap : t->cap;
    }
  }
}

char* sw_grid_definition(const Sweep* S) {
  Text t = {NULL, 0, 0, 0};
  put(&t, "model %s\n", S->model);
  for (int i = 0; i < S->nset; i++) put(&t, "set %s\n", S->set[i]);
  for (int a = 0; a < S->naxis; a++)
    for (int p = S->axis[a].first; p < S->axis[a].first + S->axis[a].np; p++) {
      put(&t, "%s %d %s", a == S->seed_axis ? "seeds" : "axis", a, S->par[p].name);
      for (int i = 0; i < S->par[p].n; i++) put(&t, " %.17g", S->par[p].v[i]);
      put(&t, "\n");
    }
  for (int j = 0; j < S->nm; j++) put(&t, "metric %s\n", S->mt[j].spec);
  put(&t, "duration %.17g\nrate %.17g\n", S->duration, S->rate);
  if (S->metric_from > 0) put(&t, "metric_from %.17g\n", S->metric_from);
  if (t.bad) {
    free(t.s);
    return NULL;
  }
  return t.s;
}

void sw_grid_free(Sweep* S) {
  for (int i = 0; i < S->npar; i++) {
    free(S->par[i].name);
    free(S->par[i].v);
  }
  S->npar = S->naxis = 0;
}
