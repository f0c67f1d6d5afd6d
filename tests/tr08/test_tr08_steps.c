/* Step halving on the TR08 runs (docs/tr08-validation.md §4): the models'
 * fixed-step integrators (coarse + MPC: rk3 at the 1 ms sample period;
 * coarse + PID: rk2 at 1 ms) against the same model at h/2 and h/4, over 3 s
 * of the ride, from 1.5 s on (the whole train has run off the rigid lead-in
 * onto the girders, their pillar kinks and the stator-pack steps; the
 * entries onto the first girder, a start-up event, are excluded). The steps of the guideway make every
 * method first order (an RK step straddling a step of the gap errs by O(h)),
 * so the error of step h is estimated from the halvings by Richardson's
 * rule e(h) ~ 2 |x(h) - x(h/2)| and checked against the amplitude of each
 * quantity (its largest deviation from the nominal state), with the
 * observed order: |x(h) - x(h/2)| / |x(h/2) - x(h/4)| near 2. Bounds (MPC):
 * the fine-coarse differences of the 62 s comparison over the amplitudes
 * (docs/tr08-validation.md §5: the integration error of the shipped step
 * must stay below the effect compared; it is 15-70 % of it, §5 shows the
 * comparison at h/2); PID baseline: a few per cent of the gap motion. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/maglev.h"

#define NCH 6
#define NMAX 1600
static const char* const chans[NCH] = {"mg11.1.gap", "mg0.3.gap", "ch5.z", "ch8.z", "cb1.z", "mg11.I1"};

typedef struct {
  int n, k[NCH];
  double v[NMAX][NCH];
} Rec;

static int rec_fn(const mgModel* m, const mgData* d, void* ctx) {
  Rec* r = ctx;
  if (r->n >= NMAX) return 0;
  for (int i = 0; i < NCH; i++) r->v[r->n][i] = mg_channel_value(m, d, r->k[i]);
  r->n++;
  return 0;
}

static int run(const char* file, int method, double h, double t1, Rec* r) {
  char path[512], err[512];
  snprintf(path, sizeof path, "%s/models/tr08/%s", MG_SOURCE_DIR, file);
  mgSpec* s = mg_spec_load(path, 0, NULL, err, sizeof err);
  mgModel* m = NULL;
  if (s) {
    s->solver.method = method;
    s->solver.dt = h;
    m = mg_compile(s, err, sizeof err);
  }
  if (!m) {
    printf("  %s\n", err);
    mg_spec_free(s);
    return -1;
  }
  r->n = 0;
  for (int i = 0; i < NCH; i++) r->k[i] = mg_channel_find(m, chans[i]);
  mgData* d = mg_data_create(m);
  mgSimOptions o;
  mg_sim_options_default(m, &o);
  o.t1 = t1;
  o.rate = 250; /* every 4 ms: a step end of every run */
  mgSimStats st;
  int rc = mg_simulate(m, d, &o, rec_fn, r, &st, err, sizeof err);
  if (rc) printf("  %s\n", err);
  mg_data_free(d);
  mg_model_free(m);
  mg_spec_free(s);
  return rc;
}

#define K0 375 /* the first sample evaluated: 1.5 s at 250 Hz */

/* max over t >= 1.5 s of |a - b| for channel i */
static double maxdiff(const Rec* a, const Rec* b, int i) {
  double e = 0;
  int n = a->n < b->n ? a->n : b->n;
  for (int k = K0; k < n; k++) e = fmax(e, fabs(a->v[k][i] - b->v[k][i]));
  return e;
}

/* largest deviation from the nominal state (gaps S0, currents their mean) */
static double amplitude(const Rec* a, int i) {
  double base = 0, e = 0;
  if (strstr(chans[i], ".gap")) base = 0.010;
  if (strstr(chans[i], ".I")) {
    for (int k = K0; k < a->n; k++) base += a->v[k][i];
    base /= a->n - K0;
  }
  for (int k = K0; k < a->n; k++) e = fmax(e, fabs(a->v[k][i] - base));
  return e;
}

static void study(const char* file, const char* mname, int method, const double* bound) {
  Rec* r = malloc(3 * sizeof(Rec));
  if (!r) return;
  char w[200];
  int ok = 1;
  for (int k = 0; k < 3; k++) ok = ok && run(file, method, 1e-3 / (1 << k), 3.0, &r[k]) == 0;
  snprintf(w, sizeof w, "%s, %s at h = 1, 0.5, 0.25 ms: 3 s complete", file, mname);
  if (!check_true(w, ok && r[0].n == r[2].n && r[0].n == 751)) {
    free(r);
    return;
  }
  for (int i = 0; i < NCH; i++) {
    double d1 = maxdiff(&r[0], &r[1], i), d2 = maxdiff(&r[1], &r[2], i), amp = amplitude(&r[2], i);
    printf("  %-11s amplitude %.4g, |x(h) - x(h/2)| %.3g, |x(h/2) - x(h/4)| %.3g, order %.2f\n",
           chans[i], amp, d1, d2, log2(d1 / d2));
    snprintf(w, sizeof w, "%s: %s, h = 1 ms: Richardson error / amplitude", file, chans[i]);
    check_abs(w, 2 * d1 / amp, 0, bound[i]);
  }
  /* the observed order of the gap (first order: 1; the stator steps) */
  double d1 = maxdiff(&r[0], &r[1], 0), d2 = maxdiff(&r[1], &r[2], 0);
  snprintf(w, sizeof w, "%s: observed order of %s (first order at the steps)", file, chans[0]);
  check_abs(w, log2(d1 / d2), 1.0, 0.5);
  free(r);
}

int main(void) {
  /* MPC: max |fine - coarse| / amplitude in the 62 s runs: the mid-section
   * gap 0.134 mm of 2.8 mm, the rear gap 0.039 of 1.38 mm, z_LC 0.062 of
   * 8.5 and 0.092 of 8.1 mm, z_CB 0.0097 of 7.2 mm, the current 1.0 of
   * 12 A */
  const double b_mpc[NCH] = {0.048, 0.028, 0.0072, 0.011, 0.0013, 0.084};
  study("tr08_coarse_mpc.yaml", "rk3", MG_METHOD_RK3, b_mpc);
  /* PID baseline: 8 % of the gap motion and the current, 1.2 % of the
   * chassis and 0.2 % of the car-body motion */
  const double b_pid[NCH] = {0.08, 0.08, 0.012, 0.012, 2e-3, 0.08};
  study("tr08_coarse_pid.yaml", "rk2", MG_METHOD_RK2, b_pid);
  return mg_check_done();
}
