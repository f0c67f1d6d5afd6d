/* Vehicle-guideway coupling against independent references:
 *  1. a moving constant force over a simply supported beam (Biggs beam, Fryba
 *     1972 closed form by modal superposition, with the free vibration after
 *     the force leaves) for alpha = 0.25, 0.5, 1.0, modal span and FE beam,
 *     solved monolithically and partitioned; the dynamic amplification at
 *     alpha = 1 is 1.548;
 *  2. a sprung mass (Biggs / Yang & Yau): monolithic, partitioned with CVODE
 *     and partitioned with the precise integration method agree on the peak
 *     midspan deflection and vehicle acceleration, and converge in dt;
 *  3. a controlled single-pole EMS magnet carrying a mass over the flexible
 *     span: monolithic and partitioned agree on the gap history. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sim_trace.h"
#include "maglev/model.h"
#include "maglev/sim.h"
#include "maglev/status.h"

#define VAL MG_SOURCE_DIR "/models/validation/"
#define DAT MG_SOURCE_DIR "/tests/data/models/"

/* Biggs beam */
static const double L = 25.0, E = 2.87e9, I = 2.9, mu = 2303.0, P = 5750 * 9.81;

/* midspan deflection (down positive) under P moving at v from s = 0: each
 * mode is an undamped oscillator driven by (2P/(mu L)) sin(j pi v t / L) until
 * t = L/v, then in free vibration (exact solution per mode) */
static double fryba_mid(double t, double v) {
  double om = M_PI * v / L, F = 2 * P / (mu * L), T = L / v, sum = 0;
  for (int j = 1; j <= 400; j++) {
    double wj = j * j * (M_PI / L) * (M_PI / L) * sqrt(E * I / mu), W = j * om;
    double tt = t <= T ? t : T, q, qd;
    if (fabs(wj - W) < 1e-12 * wj) {
      q = F / (2 * wj * wj) * (sin(wj * tt) - wj * tt * cos(wj * tt));
      qd = F / 2 * tt * sin(wj * tt);
    } else {
      q = F / (wj * wj - W * W) * (sin(W * tt) - W / wj * sin(wj * tt));
      qd = F / (wj * wj - W * W) * (W * cos(W * tt) - W * cos(wj * tt));
    }
    if (t > T) {
      double s = t - T, q0 = q;
      q = q0 * cos(wj * s) + qd / wj * sin(wj * s);
    }
    sum += q * sin(j * M_PI / 2);
  }
  return sum;
}

/* run a model with the given coupling; record up to 4 channels */
static int run(const char* path, int nset, const char** set, int coupling, int vehint, double dt,
               const char* const* chans, int nch, Trace* tr, mgSimStats* st) {
  char err[1024];
  mgSpec* s = mg_spec_load(path, nset, set, err, sizeof(err));
  if (!s) {
    printf("FAIL load %s: %s\n", path, err);
    return -1;
  }
  s->solver.coupling = coupling;
  s->solver.vehicle_integrator = vehint;
  if (dt > 0) s->solver.dt = dt;
  mgModel* m = mg_compile(s, err, sizeof(err));
  mg_spec_free(s);
  if (!m) {
    printf("FAIL compile %s: %s\n", path, err);
    return -1;
  }
  char msg[512];
  int r = trace_run(m, chans, nch, tr, st, msg, sizeof(msg));
  if (r < 0) printf("run %s: %s: %s\n", path, r == -100 ? "no channel" : mg_status_key(r), msg);
  return r;
}

static double vmax(const double* a, int n) {
  double x = -INFINITY;
  for (int i = 0; i < n; i++) x = fmax(x, a[i]);
  return x;
}

static double vmin(const double* a, int n) {
  double x = INFINITY;
  for (int i = 0; i < n; i++) x = fmin(x, a[i]);
  return x;
}

static void moving_force(const char* path, const char* label, const char* chan, double alpha,
                         int coupling, double dt, const char* extra) {
  char set[64];
  snprintf(set, sizeof(set), "alpha=%.17g", alpha);
  const char* sets[] = {set, extra};
  const char* ch[] = {chan};
  Trace tr;
  mgSimStats st;
  if (run(path, extra ? 2 : 1, sets, coupling, MG_VEHINT_CVODE, dt, ch, 1, &tr, &st) < 0) {
    check_true("moving-force run", 0);
    return;
  }
  double v = alpha * (M_PI / L) * sqrt(E * I / mu), err = 0, peak = 0;
  for (int i = 0; i < tr.n; i++) {
    double ref = fryba_mid(tr.t[i], v);
    err = fmax(err, fabs(-tr.v[0][i] - ref));
    peak = fmax(peak, fabs(ref));
  }
  char what[160];
  snprintf(what, sizeof(what), "%s alpha=%.2f %s: max error / peak (%d samples to 2L/v)", label,
           alpha, coupling == MG_COUPLING_MONOLITHIC ? "monolithic" : "partitioned", tr.n);
  check_abs(what, err / peak, 0, 5e-3);
  if (alpha == 1.0) {
    double stat = P * L * L * L / (48 * E * I);
    snprintf(what, sizeof(what), "%s dynamic amplification at alpha = 1 (pi/2 x 48/48.705)", label);
    check_rel(what, -vmin(tr.v[0], tr.n) / stat, 1.548, 1e-3);
  }
  trace_free(&tr);
}

/* peaks of the sprung-mass run: min midspan deflection, max |vehicle accel| */
static int sprung(int coupling, int vehint, double dt, double* zmin, double* amax) {
  const char* ch[] = {"beam.mid.z", "mass.az"};
  Trace tr;
  mgSimStats st;
  int r = run(VAL "sprung_mass_biggs.yaml", 0, NULL, coupling, vehint, dt, ch, 2, &tr, &st);
  if (r < 0) return r;
  *zmin = vmin(tr.v[0], tr.n);
  *amax = fmax(vmax(tr.v[1], tr.n), -vmin(tr.v[1], tr.n));
  if (coupling == MG_COUPLING_PARTITIONED)
    printf("  partitioned (%s, dt %g): %.3f iterations per step, max %d\n",
           vehint == MG_VEHINT_PIM ? "pim" : "cvode", dt,
           (double)st.cpl_iters / (double)st.cpl_steps, st.cpl_iters_max);
  trace_free(&tr);
  return 0;
}

int main(void) {
  /* 1. moving force: modal span (20 modes, monolithic and partitioned), FE beam
   * of 24 elements (reduced to its lowest 20 modes for the monolithic
   * solution; the full model with Newmark in the partitioned one) */
  const double alphas[3] = {0.25, 0.5, 1.0};
  for (int k = 0; k < 3; k++) {
    moving_force(VAL "moving_force_a050.yaml", "modal span", "biggs_beam.mid.z", alphas[k],
                 MG_COUPLING_MONOLITHIC, 0, NULL);
    moving_force(DAT "moving_force_fe.yaml", "FE beam (20 modes)", "beam.mid.z", alphas[k],
                 MG_COUPLING_MONOLITHIC, 0, "nred=20");
    moving_force(DAT "moving_force_fe.yaml", "FE beam (full)", "beam.mid.z", alphas[k],
                 MG_COUPLING_PARTITIONED, 2.5e-4, NULL);
  }
  moving_force(VAL "moving_force_a050.yaml", "modal span", "biggs_beam.mid.z", 0.5,
               MG_COUPLING_PARTITIONED, 2.5e-4, NULL);

  /* 2. sprung mass: monolithic vs partitioned (CVODE, PIM), convergence in dt */
  double zm, am, zp, ap, zq, aq, zp2, ap2;
  if (sprung(MG_COUPLING_MONOLITHIC, 0, 0, &zm, &am) == 0 &&
      sprung(MG_COUPLING_PARTITIONED, MG_VEHINT_CVODE, 5e-4, &zp, &ap) == 0 &&
      sprung(MG_COUPLING_PARTITIONED, MG_VEHINT_PIM, 5e-4, &zq, &aq) == 0 &&
      sprung(MG_COUPLING_PARTITIONED, MG_VEHINT_PIM, 2.5e-4, &zp2, &ap2) == 0) {
    printf("  peaks: midspan %.6e m, vehicle acceleration %.6e m/s^2 (monolithic)\n", zm, am);
    check_rel("sprung mass: partitioned(cvode) vs monolithic peak midspan deflection", zp, zm, 5e-3);
    check_rel("sprung mass: partitioned(cvode) vs monolithic peak vehicle acceleration", ap, am, 5e-3);
    check_rel("sprung mass: partitioned(pim) vs monolithic peak midspan deflection", zq, zm, 5e-3);
    check_rel("sprung mass: partitioned(pim) vs monolithic peak vehicle acceleration", aq, am, 5e-3);
    check_rel("sprung mass: halving dt changes the peak deflection", zp2, zq, 1e-3);
    check_rel("sprung mass: halving dt changes the peak acceleration", ap2, aq, 1e-3);
  } else {
    check_true("sprung-mass runs", 0);
  }

  /* 3. controlled EMS magnet over the flexible span: gap histories */
  const char* ch[] = {"lev.gap"};
  Trace a, b;
  mgSimStats st;
  if (run(VAL "ems_span.yaml", 0, NULL, MG_COUPLING_MONOLITHIC, 0, 0, ch, 1, &a, &st) >= 0 &&
      run(VAL "ems_span.yaml", 0, NULL, MG_COUPLING_PARTITIONED, MG_VEHINT_CVODE, 5e-4, ch, 1, &b,
          &st) >= 0 &&
      a.n == b.n) {
    double dmax = 0, amp = 0, s0 = a.v[0][0];
    for (int i = 0; i < a.n; i++) {
      dmax = fmax(dmax, fabs(a.v[0][i] - b.v[0][i]));
      amp = fmax(amp, fabs(a.v[0][i] - s0));
    }
    printf("  EMS over the span: gap excursion %.4e m, %.2f iterations per step\n", amp,
           (double)st.cpl_iters / (double)st.cpl_steps);
    check_true("EMS run: the gap moves (the span deflects under the magnet)", amp > 1e-5);
    check_abs("EMS gap history: max |monolithic - partitioned| / max gap excursion", dmax / amp, 0,
              1e-2);
    trace_free(&a);
    trace_free(&b);
  } else {
    check_true("EMS runs", 0);
  }
  /* 4. an iteration that cannot converge in the allowed iterations: stop with
   * the time and the residual, or continue with counted warnings */
  {
    char err[1024], msg[512];
    for (int warn = 0; warn <= 1; warn++) {
      mgSpec* s = mg_spec_load(VAL "sprung_mass_biggs.yaml", 0, NULL, err, sizeof(err));
      if (!s) {
        check_true("load", 0);
        break;
      }
      s->solver.coupling = MG_COUPLING_PARTITIONED;
      s->solver.coupling_maxit = 1;
      s->solver.coupling_tol = 1e-15;
      s->solver.coupling_warn = warn;
      mgModel* m = mg_compile(s, err, sizeof(err));
      mg_spec_free(s);
      mgData* d = mg_data_create(m);
      mgSimOptions o;
  mg_sim_options_default(m, &o);
      mgSimStats sts;
      int r = mg_simulate(m, d, &o, NULL, NULL, &sts, msg, sizeof(msg));
      printf("  maxit 1, warn %d: %s: %s (%ld warned steps)\n", warn, mg_status_key(r), msg,
             sts.cpl_nonconv);
      if (!warn) {
        check_true("non-converged coupling stops with coupling_not_converged",
                   r == MG_ERR_COUPLING);
        check_true("its message names the time and the residual",
                   strstr(msg, "t = ") && strstr(msg, "residual") && strstr(msg, "did not converge"));
      } else {
        check_true("with on_noconverge: warn the run completes", r == MG_OK);
        check_true("and counts the non-converged steps", sts.cpl_nonconv == sts.cpl_steps);
      }
      mg_data_free(d);
      mg_model_free(m);
    }
  }
  return mg_check_done();
}
