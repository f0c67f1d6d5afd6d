/* The exponential Runge-Kutta stepper (src/solver/stepper_exp.c,
 * `solver: method: exp`):
 * (a) the undamped 20-mode beam under a moving constant force
 *     (models/validation/moving_force_a050.yaml) against the closed form of
 *     the same modal system (Fryba 1972, ch. 1: per mode, forced response
 *     while the force is on the span, free vibration after it), at every
 *     output sample, rtol 1e-10;
 * (b) convergence order in h: the sprung mass on the 10-mode beam
 *     (models/validation/sprung_mass_biggs.yaml) at fixed steps (tolerances
 *     so loose that no step is rejected or refined, max_step = H), H = 10,
 *     5, 2.5 ms (60 to 240 steps, 31 samples over 0.6 s), against a tight explicit Runge-Kutta reference (erk order 8,
 *     rtol 1e-12): the error falls like H^4 (on average over 10 -> 2.5 ms);
 * (c) the sprung mass on the 25-mode beam against ARKODE's order-8 erk
 *     at rtol 1e-12 (a second method), exp at the model's rtol 1e-9, and
 *     fewer right-hand sides than erk at that rtol;
 * (d) `auto` picks exp for the sprung mass (monolithic modal beam), erk for
 *     the rigid-guideway spring-mass, BDF for the UM bogie (coils);
 * (e) a full FE girder (banded system) is refused with a message. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "maglev/maglev.h"

typedef struct {
  int n, k[4];
  double v[4], t;
  /* (b) the trajectory of channel 0 + channel 1 at every sample */
  double* traj;
  long ntraj;
  /* (a) the closed form at every sample */
  int fryba;
  double err_max, peak;
  long nsample;
} Obs;

typedef struct {
  int method, order;
  double rtol, atol, t1, rate, max_step;
  int mono; /* 1: coupling monolithic */
} RunOpt;

/* Fryba: the moving_force_a050.yaml beam (L 25 m, EI 2.87e9 x 2.9 N m^2,
 * m 2303 kg/m, P 5750 g, v = alpha v_cr, alpha 0.5), 20 modes, midspan */
static const double FL = 25.0, FEI = 2.87e9 * 2.9, FM = 2303.0, FP = 5750 * 9.81;

static double fryba_mid(double t, int nmodes) {
  double vcr = M_PI / FL * sqrt(FEI / FM), v = 0.5 * vcr, T = FL / v, w = 0;
  double Mj = 0.5 * FM * FL;
  for (int j = 1; j <= nmodes; j++) {
    double wj = j * j * M_PI * M_PI / (FL * FL) * sqrt(FEI / FM), Wj = j * M_PI * v / FL;
    /* M_j b'' + M_j wj^2 b = P sin(Wj t), b(0) = b'(0) = 0, for t <= T */
    double a = FP / Mj / (wj * wj - Wj * Wj);
    double te = t < T ? t : T;
    double b = a * (sin(Wj * te) - Wj / wj * sin(wj * te));
    if (t > T) { /* free vibration from the state at T */
      double bd = a * Wj * (cos(Wj * T) - cos(wj * T));
      b = b * cos(wj * (t - T)) + bd / wj * sin(wj * (t - T));
    }
    w += b * sin(j * M_PI * 0.5);
  }
  return w;
}

static int obs_fn(const mgModel* m, const mgData* d, void* ctx) {
  Obs* o = ctx;
  for (int i = 0; i < o->n; i++) o->v[i] = mg_channel_value(m, d, o->k[i]);
  o->t = d->t;
  if (o->traj) o->traj[o->ntraj++] = o->v[0] + o->v[1];
  if (o->fryba) {
    /* the spring_damper pulls the beam up (z is down positive): w = -z */
    double ref = fryba_mid(d->t, 20), e = fabs(-o->v[0] - ref);
    if (e > o->err_max) o->err_max = e;
    if (fabs(ref) > o->peak) o->peak = fabs(ref);
    o->nsample++;
  }
  return 0;
}

/* run file with overrides; channels names[0..n) at the last sample */
static int run(const char* file, const char* set, const RunOpt* ro, Obs* o,
               const char* const* names, mgSimStats* st, char* err, size_t errsz) {
  char path[512];
  snprintf(path, sizeof path, "%s/%s", MG_SOURCE_DIR, file);
  const char* sets[1] = {set};
  mgSpec* s = mg_spec_load(path, set ? 1 : 0, sets, err, errsz);
  if (!s) return -1;
  s->solver.method = ro->method;
  s->solver.erk_order = ro->order;
  s->solver.rtol = ro->rtol;
  s->solver.atol = ro->atol;
  s->solver.max_step = ro->max_step;
  s->solver.max_steps = 10000000;
  if (ro->mono) s->solver.coupling = MG_COUPLING_MONOLITHIC;
  mgModel* m = mg_compile(s, err, errsz);
  mg_spec_free(s);
  if (!m) return -1;
  mgData* d = mg_data_create(m);
  for (int i = 0; i < o->n; i++) o->k[i] = mg_channel_find(m, names[i]);
  mgSimOptions op;
  mg_sim_options_default(m, &op);
  if (ro->t1 > 0) op.t1 = ro->t1;
  if (ro->rate > 0) op.rate = ro->rate;
  memset(st, 0, sizeof(*st));
  int rc = mg_simulate(m, d, &op, obs_fn, o, st, err, errsz);
  mg_data_free(d);
  mg_model_free(m);
  return rc;
}

static void test_fryba(void) {
  const char* names[1] = {"biggs_beam.mid.z"};
  Obs o = {1, {0}, {0}, 0, NULL, 0, 1, 0, 0, 0};
  RunOpt ro = {MG_METHOD_EXP, 0, 1e-10, 1e-14, 0, 0, 0, 0};
  mgSimStats st;
  char err[512], w[200];
  int rc = run("models/validation/moving_force_a050.yaml", NULL, &ro, &o, names, &st, err,
               sizeof err);
  if (rc) printf("  %s\n", err);
  check_int("(a) status", rc, 0);
  snprintf(w, sizeof w,
           "(a) max |w_mid - closed form| over %ld samples / peak %.4g mm (%ld steps, %ld rhs)",
           o.nsample, 1e3 * o.peak, st.steps, st.rhs_evals);
  check_abs(w, o.err_max / o.peak, 0.0, 1e-9);
}

static void test_order(void) {
  const char* names[2] = {"beam.mid.z", "mass.z"};
  static double tr_ref[64], tr[64];
  Obs ref = {2, {0}, {0}, 0, tr_ref, 0, 0, 0, 0, 0};
  mgSimStats st;
  char err[512];
  /* 0.6 s sampled every 20 ms (31 samples) */
  RunOpt rr = {MG_METHOD_ERK, 8, 1e-12, 1e-16, 0.6, 50, 0, 0};
  if (run("models/validation/sprung_mass_biggs.yaml", "modes=10", &rr, &ref, names, &st, err,
          sizeof err))
    printf("  %s\n", err);
  double e[3];
  const double H[3] = {0.01, 0.005, 0.0025};
  for (int k = 0; k < 3; k++) {
    Obs o = {2, {0}, {0}, 0, tr, 0, 0, 0, 0, 0};
    /* tolerances that never reject: the steps stay at H = max_step */
    RunOpt ro = {MG_METHOD_EXP, 0, 1e6, 1e6, 0.6, 50, H[k], 0};
    if (run("models/validation/sprung_mass_biggs.yaml", "modes=10", &ro, &o, names, &st, err,
            sizeof err))
      printf("  %s\n", err);
    e[k] = 0;
    for (long i = 0; i < o.ntraj && i < ref.ntraj; i++) e[k] = fmax(e[k], fabs(tr[i] - tr_ref[i]));
    char w[200];
    snprintf(w, sizeof w, "(b) H = %g ms: %ld steps, no rejections", 1e3 * H[k], st.steps);
    check_int(w, st.err_fails, 0);
    printf("  H = %g ms: max |error| of beam.mid.z + mass.z over %ld samples = %.3e m\n",
           1e3 * H[k], o.ntraj, e[k]);
  }
  /* stiff order 4 bounds the error by C H^4 uniformly in the modes' omega H
   * (Hochbruck & Ostermann 2005, Thm. 4.3); the ratio of one halving varies
   * with omega_j H of the upper modes (here 0.5 to 30), the average does not */
  for (int k = 0; k < 2; k++) {
    char w[200];
    snprintf(w, sizeof w, "(b) order of one halving log2(e(%g ms)/e(%g ms)) = %.2f >= 3",
             1e3 * H[k], 1e3 * H[k + 1], log2(e[k] / e[k + 1]));
    check_true(w, log2(e[k] / e[k + 1]) >= 3.0);
  }
  check_abs("(b) average order log2(e(10 ms)/e(2.5 ms))/2 against 4", 0.5 * log2(e[0] / e[2]),
            4.0, 0.35);
}

static void test_sprung50(void) {
  const char* names[2] = {"beam.mid.z", "mass.z"};
  Obs a = {2, {0}, {0}, 0, NULL, 0, 0, 0, 0, 0}, b = a, c = a;
  mgSimStats sa, sb, sc;
  char err[512];
  RunOpt re = {MG_METHOD_EXP, 0, 1e-9, 1e-13, 0.6, 2000, 0, 0};
  RunOpt rr = {MG_METHOD_ERK, 8, 1e-12, 1e-16, 0.6, 2000, 0, 0};
  RunOpt rk = {MG_METHOD_ERK, 8, 1e-9, 1e-13, 0.6, 2000, 0, 0};
  if (run("models/validation/sprung_mass_biggs.yaml", "modes=25", &re, &a, names, &sa, err,
          sizeof err))
    printf("  %s\n", err);
  if (run("models/validation/sprung_mass_biggs.yaml", "modes=25", &rr, &b, names, &sb, err,
          sizeof err))
    printf("  %s\n", err);
  if (run("models/validation/sprung_mass_biggs.yaml", "modes=25", &rk, &c, names, &sc, err,
          sizeof err))
    printf("  %s\n", err);
  for (int i = 0; i < 2; i++) {
    char w[200];
    snprintf(w, sizeof w, "(c) %s at 0.6 s, exp (rtol 1e-9) vs erk-8 (rtol 1e-12) (m; 1e-8 of 2.4 mm)",
             names[i]);
    check_abs(w, a.v[i], b.v[i], 2.4e-11);
  }
  char w[200];
  snprintf(w, sizeof w, "(c) rhs evaluations at rtol 1e-9: exp %ld (%ld steps) < erk-8 %ld (%ld steps)",
           sa.rhs_evals, sa.steps, sc.rhs_evals, sc.steps);
  check_true(w, sa.rhs_evals < sc.rhs_evals);
}

static void test_auto(void) {
  const char* files[3] = {"models/validation/sprung_mass_biggs.yaml",
                          "models/basic/spring_mass.yaml", "models/um/bogie_6dof.yaml"};
  const int want[3] = {MG_METHOD_EXP, MG_METHOD_ERK, MG_METHOD_BDF};
  for (int k = 0; k < 3; k++) {
    char path[512], err[512], w[200];
    snprintf(path, sizeof path, "%s/%s", MG_SOURCE_DIR, files[k]);
    mgSpec* s = mg_spec_load(path, 0, NULL, err, sizeof err);
    mgModel* m = s ? mg_compile(s, err, sizeof err) : NULL;
    if (!m) printf("  %s\n", err);
    snprintf(w, sizeof w, "(d) auto method for %s (%d exp, %d erk, %d bdf)", files[k],
             MG_METHOD_EXP, MG_METHOD_ERK, MG_METHOD_BDF);
    check_int(w, m ? mg_sim_auto_method(m) : -1, want[k]);
    mg_model_free(m);
    mg_spec_free(s);
  }
}

static void test_fe_refused(void) {
  const char* names[1] = {"mass.z"};
  Obs o = {0, {0}, {0}, 0, NULL, 0, 0, 0, 0, 0};
  RunOpt ro = {MG_METHOD_EXP, 0, 1e-8, 1e-12, 0.01, 1000, 0, 1};
  mgSimStats st;
  char err[512] = "";
  int rc = run("tests/data/models/moving_force_fe.yaml", NULL, &ro, &o, names, &st, err,
               sizeof err);
  printf("  %s\n", err);
  check_int("(e) full FE girder with method exp: MG_ERR_INPUT", rc, MG_ERR_INPUT);
  check_true("(e) the message names the diagonal system", strstr(err, "diagonal") != NULL);
}

int main(void) {
  test_fryba();
  test_order();
  test_sprung50();
  test_auto();
  test_fe_refused();
  return mg_check_done();
}
