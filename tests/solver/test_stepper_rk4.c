/* The fixed-step explicit Runge-Kutta stepper (src/solver/stepper_erk.c,
 * `solver: method: rk4 | rk3 | rk2`): (a) against the closed form of the
 * damped oscillator of models/basic/spring_mass.yaml, with the convergence
 * order of each method (error ratio 16, 8, 4 when the step halves);
 * (b) against CVODE (BDF, rtol 1e-10) on the nonlinear TR08 vehicle with
 * the continuous PID controllers (models/tr08/tr08_coarse_pid.yaml: the
 * start transient of displaced car bodies on the rigid lead-in). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "maglev/maglev.h"

typedef struct {
  int n, k[4];
  double v[4];
} Last;

static int last_fn(const mgModel* m, const mgData* d, void* ctx) {
  Last* l = ctx;
  for (int i = 0; i < l->n; i++) l->v[i] = mg_channel_value(m, d, l->k[i]);
  return 0;
}

/* run file with overrides; the last values of the channels names[0..n) */
static int run(const char* file, int nset, const char* const* set, int bump, int method, double dt,
               double rtol, double t1, int n, const char* const* names, double* out, long* steps) {
  char path[512], err[512];
  snprintf(path, sizeof path, "%s/%s", MG_SOURCE_DIR, file);
  mgSpec* s = mg_spec_load(path, nset, set, err, sizeof err);
  if (!s) {
    printf("  %s\n", err);
    return -1;
  }
  if (bump) /* the start transient of (b): mid car body 2.385 mm up, rear one pitched */
    for (int b = 0; b < s->nbody; b++) {
      if (!strcmp(s->body[b].name, "cb1")) s->body[b].q0[2] = 2.385e-3;
      if (!strcmp(s->body[b].name, "cb0")) s->body[b].q0[4] = 1.37e-4;
    }
  s->solver.method = method;
  s->solver.dt = dt;
  s->solver.rtol = rtol;
  s->solver.atol = rtol * 1e-3;
  mgModel* m = mg_compile(s, err, sizeof err);
  if (!m) {
    printf("  %s\n", err);
    mg_spec_free(s);
    return -1;
  }
  mgData* d = mg_data_create(m);
  Last l = {n, {0}, {0}};
  for (int i = 0; i < n; i++) l.k[i] = mg_channel_find(m, names[i]);
  mgSimOptions o;
  mg_sim_options_default(m, &o);
  o.t1 = t1;
  o.rate = 1.0 / t1;
  mgSimStats st;
  int rc = mg_simulate(m, d, &o, last_fn, &l, &st, err, sizeof err);
  if (rc) printf("  %s\n", err);
  for (int i = 0; i < n; i++) out[i] = l.v[i];
  *steps = st.steps;
  mg_data_free(d);
  mg_model_free(m);
  mg_spec_free(s);
  return rc;
}

/* the closed form of spring_mass.yaml with rk4, rk3, rk2 at h and h/2: the
 * error against the global bound (the phase error per step of the method on
 * an oscillator, (w h)^(p+1)/(p+1)!, over t/h steps) and the convergence
 * order (error ratio 2^p when the step halves) */
static void test_closed_form(void) {
  /* spring_mass.yaml: m 2385, kp 3.7e6, zeta 0.05, z0 1.2 mm, F0 = m g */
  /* t and the steps are binary fractions, so that the steps add up to t
   * exactly (the driver takes the last sample only on the step grid) */
  double m = 2385.0, kp = 3.7e6, zeta = 0.05, z0 = 0.0012, t = 0.6875;
  double w = sqrt(kp / m), wd = w * sqrt(1 - zeta * zeta);
  double ref = exp(-zeta * w * t) * (z0 * cos(wd * t) + zeta * w * z0 / wd * sin(wd * t));
  const char* names[1] = {"mass.z"};
  const int meth[3] = {MG_METHOD_RK4, MG_METHOD_RK3, MG_METHOD_RK2}, order[3] = {4, 3, 2};
  const char* mname[3] = {"rk4", "rk3", "rk2"};
  const double fact[3] = {120, 24, 6};
  for (int q = 0; q < 3; q++) {
    double e[2];
    long steps[2];
    int p = order[q];
    for (int k = 0; k < 2; k++) {
      double z;
      double h = (p == 2 ? 0x1p-11 : 0x1p-9) / (1 << k);
      run("models/basic/spring_mass.yaml", 0, NULL, 0, meth[q], h, 1e-6, t, 1, names, &z, &steps[k]);
      e[k] = fabs(z - ref);
      char wh[160];
      snprintf(wh, sizeof wh, "(a) %s, h = %g ms: z(%g s) against the closed form (m)", mname[q],
               h * 1e3, t);
      check_abs(wh, z, ref, t * w * pow(w * h, p) / fact[q] * z0);
      if (k == 0) {
        snprintf(wh, sizeof wh, "(a) %s: steps at h = %g ms", mname[q], h * 1e3);
        check_int(wh, steps[0], (long)round(t / h));
      }
    }
    char wh[160];
    snprintf(wh, sizeof wh, "(a) %s: error ratio h / (h/2) (order %d: %d)", mname[q], p, 1 << p);
    check_rel(wh, e[0] / e[1], 1 << p, 0.1);
  }
}

static void test_cvode(void) {
  /* on the rigid lead-in; the nominal state is the static equilibrium, so
   * the start is perturbed (bump: the car bodies displaced, below) */
  const char* set[1] = {"lead=100"};
  const char* names[4] = {"ch5.z", "cb1.pitch", "mg11.1.gap", "mg0.I1"};
  double a[4], b[4];
  long sa, sb;
  int ra = run("models/tr08/tr08_coarse_pid.yaml", 1, set, 1, MG_METHOD_RK4, 1e-4, 1e-6, 0.1, 4,
               names, a, &sa);
  int rb = run("models/tr08/tr08_coarse_pid.yaml", 1, set, 1, MG_METHOD_BDF, 1e-4, 1e-10, 0.1, 4,
               names, b, &sb);
  check_true("(b) both runs complete", ra == 0 && rb == 0);
  printf("  rk4 %ld steps, CVODE BDF %ld steps\n", sa, sb);
  /* the motion's size (m, rad, m) and, for the current, the current itself:
   * the reluctance network is solved to a flux balance of 1e-10 with warm
   * starts that follow each integrator's own evaluation sequence */
  const double scale[4] = {1e-3, 1e-4, 1e-3, fabs(b[3])};
  for (int i = 0; i < 4; i++) {
    char w[160];
    snprintf(w, sizeof w, "(b) %s at 0.1 s, rk4 (h = 0.1 ms) vs CVODE (rtol 1e-10)", names[i]);
    check_abs(w, a[i], b[i], 1e-6 * scale[i]);
  }
}

int main(void) {
  test_closed_form();
  test_cvode();
  return mg_check_done();
}
