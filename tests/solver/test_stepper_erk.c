/* The adaptive explicit Runge-Kutta stepper (src/solver/stepper_erk_adaptive.c,
 * `solver: method: erk`) and `method: auto`:
 * (a) the damped oscillator of models/basic/spring_mass.yaml against its
 *     closed form at every table (5, 6, 8) and rtol 1e-10;
 * (b) the gap event: the undamped oscillator released from S = S0 without
 *     the preload (F0 = 0) swings to S = 2 S0 at t* = acos(1 + S0/z_e)/w
 *     (z_e = -m g/kp): the run stops with MG_ERR_LEVITATION at t*;
 * (c) the sprung mass on the 10-mode beam (models/validation/
 *     sprung_mass_biggs.yaml) against CVODE BDF at rtol 1e-11, and fewer
 *     steps than BDF at the same rtol;
 * (d) `auto` picks BDF for the UM bogie (magnet coils and controllers) and,
 *     for the mechanical/structural sprung mass on its modal beam, the
 *     exponential method (tests/solver/test_stepper_exp.c (d)). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "maglev/maglev.h"

typedef struct {
  int n, k[4];
  double v[4], t;
} Last;

static int last_fn(const mgModel* m, const mgData* d, void* ctx) {
  Last* l = ctx;
  for (int i = 0; i < l->n; i++) l->v[i] = mg_channel_value(m, d, l->k[i]);
  l->t = d->t;
  return 0;
}

typedef struct {
  int method, order;
  double rtol, t1, rate;
} RunOpt;

/* run file with overrides; the channels names[0..n) at the last sample */
static int run(const char* file, int nset, const char* const* set, const RunOpt* ro, int n,
               const char* const* names, double* out, double* tlast, mgSimStats* st, char* err,
               size_t errsz) {
  char path[512];
  snprintf(path, sizeof path, "%s/%s", MG_SOURCE_DIR, file);
  mgSpec* s = mg_spec_load(path, nset, set, err, errsz);
  if (!s) return -1;
  s->solver.method = ro->method;
  s->solver.erk_order = ro->order;
  s->solver.rtol = ro->rtol;
  s->solver.atol = ro->rtol * 1e-4;
  mgModel* m = mg_compile(s, err, errsz);
  mg_spec_free(s);
  if (!m) return -1;
  mgData* d = mg_data_create(m);
  Last l = {n, {0}, {0}, 0};
  for (int i = 0; i < n; i++) l.k[i] = mg_channel_find(m, names[i]);
  mgSimOptions o;
  mg_sim_options_default(m, &o);
  o.t1 = ro->t1;
  o.rate = ro->rate;
  int rc = mg_simulate(m, d, &o, last_fn, &l, st, err, errsz);
  for (int i = 0; i < n; i++) out[i] = l.v[i];
  if (tlast) *tlast = l.t;
  mg_data_free(d);
  mg_model_free(m);
  return rc;
}

/* spring_mass.yaml: m 2385 kg, kp 3.7e6 N/m, S0 10 mm, z0 1.2 mm */
static const double SM_M = 2385.0, SM_KP = 3.7e6, SM_S0 = 0.010, SM_G = 9.81;

static void test_closed_form(void) {
  double zeta = 0.05, z0 = 0.0012, t = 0.7;
  double w = sqrt(SM_KP / SM_M), wd = w * sqrt(1 - zeta * zeta);
  double ref = exp(-zeta * w * t) * (z0 * cos(wd * t) + zeta * w * z0 / wd * sin(wd * t));
  const char* names[1] = {"mass.z"};
  const int orders[3] = {5, 6, 8};
  for (int k = 0; k < 3; k++) {
    RunOpt ro = {MG_METHOD_ERK, orders[k], 1e-10, t, 1.0 / t};
    double z;
    mgSimStats st;
    char err[512], wh[160];
    int rc = run("models/basic/spring_mass.yaml", 0, NULL, &ro, 1, names, &z, NULL, &st, err,
                 sizeof err);
    if (rc) printf("  %s\n", err);
    snprintf(wh, sizeof wh, "(a) order %d, rtol 1e-10: z(0.7 s) against the closed form (m), %ld steps",
             orders[k], st.steps);
    /* global error of a tolerance-controlled run over 4.5 periods: within
     * 1e3 rtol of the amplitude */
    check_abs(wh, z, ref, 1e-7 * z0);
  }
}

static void test_gap_event(void) {
  const char* set[3] = {"F0=0", "zeta=0", "z0=0"};
  double w = sqrt(SM_KP / SM_M), ze = -SM_M * SM_G / SM_KP;
  double tstar = acos(1 + SM_S0 / ze) / w;
  const char* names[1] = {"spring.gap"};
  RunOpt ro = {MG_METHOD_ERK, 0, 1e-10, 0.2, 2000};
  double gap, tl;
  mgSimStats st;
  char err[512];
  int rc = run("models/basic/spring_mass.yaml", 3, set, &ro, 1, names, &gap, &tl, &st, err,
               sizeof err);
  printf("  %s\n", err);
  check_int("(b) status of the run whose gap swings past 2 S0", rc, MG_ERR_LEVITATION);
  check_abs("(b) stop time against the closed-form crossing t* (s)", tl, tstar, 1e-9);
  check_abs("(b) gap at the stop against 2 S0 (m)", gap, 2 * SM_S0, 1e-9);
}

static void test_sprung_mass(void) {
  const char* set[1] = {"modes=10"};
  const char* names[2] = {"beam.mid.z", "mass.z"};
  double a[2], b[2];
  mgSimStats sa, sb;
  char err[512];
  RunOpt re = {MG_METHOD_ERK, 0, 1e-9, 0.6, 1 / 0.6};
  RunOpt rb = {MG_METHOD_BDF, 0, 1e-11, 0.6, 1 / 0.6};
  int ra = run("models/validation/sprung_mass_biggs.yaml", 1, set, &re, 2, names, a, NULL, &sa,
               err, sizeof err);
  if (ra) printf("  %s\n", err);
  int rr = run("models/validation/sprung_mass_biggs.yaml", 1, set, &rb, 2, names, b, NULL, &sb,
               err, sizeof err);
  if (rr) printf("  %s\n", err);
  double c[2];
  mgSimStats sc;
  RunOpt rc = {MG_METHOD_BDF, 0, 1e-9, 0.6, 1 / 0.6};
  if (run("models/validation/sprung_mass_biggs.yaml", 1, set, &rc, 2, names, c, NULL, &sc, err,
          sizeof err))
    printf("  %s\n", err);
  for (int i = 0; i < 2; i++) {
    char w[160];
    snprintf(w, sizeof w, "(c) %s at 0.6 s, erk vs BDF (m; 1e-6 of the 2.4 mm deflection)",
             names[i]);
    check_abs(w, a[i], b[i], 2.4e-9);
  }
  char w[160];
  snprintf(w, sizeof w, "(c) steps at rtol 1e-9: erk %ld < BDF %ld (undamped modes)", sa.steps,
           sc.steps);
  check_true(w, sa.steps < sc.steps);
}

static void test_auto(void) {
  const char* files[2] = {"models/validation/sprung_mass_biggs.yaml", "models/um/bogie_6dof.yaml"};
  const int want[2] = {MG_METHOD_EXP, MG_METHOD_BDF};
  for (int k = 0; k < 2; k++) {
    char path[512], err[512], w[200];
    snprintf(path, sizeof path, "%s/%s", MG_SOURCE_DIR, files[k]);
    mgSpec* s = mg_spec_load(path, 0, NULL, err, sizeof err);
    mgModel* m = s ? mg_compile(s, err, sizeof err) : NULL;
    if (!m) printf("  %s\n", err);
    snprintf(w, sizeof w, "(d) auto method for %s (%d exp, %d bdf)", files[k], MG_METHOD_EXP,
             MG_METHOD_BDF);
    check_int(w, m ? mg_sim_auto_method(m) : -1, want[k]);
    mg_model_free(m);
    mg_spec_free(s);
  }
}

int main(void) {
  test_closed_form();
  test_gap_event();
  test_sprung_mass();
  test_auto();
  return mg_check_done();
}
