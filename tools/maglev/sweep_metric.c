/* maglev sweep: per-run metrics CHANNEL:STAT, reduced over every output
 * sample of a run (the channel values mg_channel_value gives the recorder).
 *
 * A metric type is a row of `types`: its STAT name, a one-line meaning, the
 * doubles of state it needs, and three functions (start, sample, finish).
 * A further per-sample reduction is a further row. The ride-comfort indices
 * of a comfort point (POINT:INDEX, type SW_METRIC_COMFORT) come from the
 * run's mgComfortRun (include/maglev/comfort_run.h), as in `maglev run`'s
 * summary.json (sweep_point.c). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/comfort_run.h"
#include "maglev/data.h"
#include "sweep.h"

typedef struct SwMetricType {
  const char* name;
  const char* doc;
  void (*start)(double* st, double rate);
  void (*sample)(double* st, double v);
  double (*finish)(const double* st);
} SwMetricType;

/* state: st[0] accumulator, st[1] sample count */
static void start_zero(double* st, double rate) {
  (void)rate;
  st[0] = st[1] = 0;
}
static void s_min(double* st, double v) {
  st[0] = st[1] == 0 ? v : fmin(st[0], v);
  st[1]++;
}
static void s_max(double* st, double v) {
  st[0] = st[1] == 0 ? v : fmax(st[0], v);
  st[1]++;
}
static void s_absmax(double* st, double v) {
  st[0] = st[1] == 0 ? fabs(v) : fmax(st[0], fabs(v));
  st[1]++;
}
static void s_sumsq(double* st, double v) {
  st[0] += v * v;
  st[1]++;
}
static void s_sum(double* st, double v) {
  st[0] += v;
  st[1]++;
}
static double f_value(const double* st) { return st[1] > 0 ? st[0] : NAN; }
static double f_rms(const double* st) { return st[1] > 0 ? sqrt(st[0] / st[1]) : NAN; }
static double f_mean(const double* st) { return st[1] > 0 ? st[0] / st[1] : NAN; }

#define SW_METRIC_STATE 2 /* doubles of state per metric (raise for a comfort meter) */

static const SwMetricType types[] = {
    {"min", "smallest value", start_zero, s_min, f_value},
    {"max", "largest value", start_zero, s_max, f_value},
    {"absmax", "largest absolute value", start_zero, s_absmax, f_value},
    {"rms", "root mean square, sqrt(sum v^2 / n)", start_zero, s_sumsq, f_rms},
    {"mean", "mean, sum v / n", start_zero, s_sum, f_mean},
};
#define NTYPE ((int)(sizeof(types) / sizeof(types[0])))

const char* sw_metric_names(void) { return "min|max|absmax|rms|mean"; }

int sw_metric_parse(const char* a, SwMetric* mt) {
  const char* c = strrchr(a, ':');
  size_t len = c ? (size_t)(c - a) : 0;
  mt->spec = a;
  mt->type = -1;
  mt->comfort = -1;
  mt->k = -1;
  if (c)
    for (int s = 0; s < NTYPE; s++)
      if (!strcmp(c + 1, types[s].name)) mt->type = s;
  /* POINT:INDEX, a ride-comfort index of a comfort point (docs/comfort.md) */
  if (c && mt->type < 0 && (mt->comfort = mg_comfort_index_find(c + 1)) >= 0)
    mt->type = SW_METRIC_COMFORT;
  if (!c || len == 0 || len >= MG_CHAN_NAME_MAX || mt->type == -1) {
    fprintf(stderr,
            "maglev sweep: --metric %s: expected CHANNEL:%s or COMFORT_POINT:INDEX (wz_z, aw_z, "
            "nmv, ...: docs/comfort.md)\n",
            a, sw_metric_names());
    return -1;
  }
  memcpy(mt->chan, a, len);
  mt->chan[len] = 0;
  return 0;
}

struct SwMetricAcc {
  const Sweep* S;
  double st[SW_MAX_METRIC * SW_METRIC_STATE];
};

SwMetricAcc* sw_metric_acc_create(const Sweep* S, double rate) {
  SwMetricAcc* a = calloc(1, sizeof(*a));
  if (!a) return NULL;
  a->S = S;
  for (int j = 0; j < S->nm; j++)
    if (S->mt[j].type >= 0) types[S->mt[j].type].start(&a->st[j * SW_METRIC_STATE], rate);
  return a;
}

void sw_metric_acc_sample(SwMetricAcc* a, const mgModel* m, const mgData* d) {
  const Sweep* S = a->S;
  if (d->t < S->metric_from) return;
  for (int j = 0; j < S->nm; j++)
    if (S->mt[j].type >= 0)
      types[S->mt[j].type].sample(&a->st[j * SW_METRIC_STATE], mg_channel_value(m, d, S->mt[j].k));
}

void sw_metric_acc_finish(SwMetricAcc* a, double* out) {
  for (int j = 0; j < a->S->nm; j++) /* comfort metrics: filled by the run (sweep_point.c) */
    out[j] = a->S->mt[j].type >= 0 ? types[a->S->mt[j].type].finish(&a->st[j * SW_METRIC_STATE]) : NAN;
}

void sw_metric_acc_free(SwMetricAcc* a) { free(a); }
