/* Test 1: moving constant force over a simply supported beam, undamped
 * (Fryba 1972, ch. 1): midspan history against the closed-form series,
 * continued by exact free vibration of each mode after the force leaves. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "guideway/struct_testutil.h"
#include "maglev/newmark.h"
#include "maglev/status.h"

/* modal coordinate j (of sin(j pi x/L)) and its rate at time t */
static void fryba_mode(int j, double alpha, double w1, double t, double* q, double* qd) {
  double L = BIGGS_L, EI = BIGGS_E * BIGGS_I, P = BIGGS_P;
  double w0 = 2 * P * L * L * L / (pow(M_PI, 4) * EI);
  double om = alpha * w1, wj = j * j * w1, T = M_PI / om;  // T = L/v
  double tt = t < T ? t : T;
  double a, ad;
  if (j == 1 && fabs(alpha - 1.0) < 1e-12) {
    // resonance limit: (sin th - th cos th)/2
    double th = w1 * tt;
    a = w0 * 0.5 * (sin(th) - th * cos(th));
    ad = w0 * 0.5 * w1 * th * sin(th);
  } else {
    double c = w0 / (j * j * (j * j - alpha * alpha));
    a = c * (sin(j * om * tt) - alpha / j * sin(wj * tt));
    ad = c * (j * om * cos(j * om * tt) - alpha / j * wj * cos(wj * tt));
  }
  if (t > T) {
    // free vibration continuation from the state at t = L/v
    double d = t - T;
    double a2 = a * cos(wj * d) + ad / wj * sin(wj * d);
    ad = -a * wj * sin(wj * d) + ad * cos(wj * d);
    a = a2;
  }
  *q = a;
  *qd = ad;
}

static double fryba_mid(double alpha, double w1, double t) {
  double w = 0.0, q, qd;
  for (int j = 1; j <= 399; j += 2) {
    fryba_mode(j, alpha, w1, t, &q, &qd);
    w += q * sin(j * M_PI / 2);
  }
  return w;
}

/* run one structure; returns max error / peak, and the simulated peak */
static double run(const mgStructure* st, double alpha, double w1, int nper, double* peak_sim,
                  double* peak_ref) {
  double L = BIGGS_L, v = alpha * w1 * L / M_PI, T1 = 2 * M_PI / w1;
  double dt = T1 / nper, tend = 2 * L / v;
  int nsteps = (int)ceil(tend / dt);
  dt = tend / nsteps;
  mgBandSystem sys;
  mg_struct_system(st, &sys);
  mgNewmark* nm = NULL;
  char err[256];
  if (mg_newmark_create(&sys, dt, NULL, &nm, err, sizeof(err)) != MG_OK) {
    printf("newmark: %s\n", err);
    return 1e9;
  }
  int n = sys.n, mid = mg_struct_output_find(st, "mid");
  double* f = calloc((size_t)n, sizeof(double));
  mg_newmark_set_state(nm, NULL, NULL, NULL);
  double maxerr = 0, pk = 0, pr = 0;
  for (int k = 1; k <= nsteps; k++) {
    double t = k * dt, s = v * t;
    for (int i = 0; i < n; i++) f[i] = 0.0;
    if (s <= L) mg_struct_load(st, 0, s, 0.0, BIGGS_P, 0.0, f);
    mg_newmark_predict(nm, f, NULL);
    mg_newmark_commit(nm);
    double out[6];
    mg_struct_output_eval(st, mid, mg_newmark_Y(nm), NULL, NULL, out);
    double ref = fryba_mid(alpha, w1, t);
    if (fabs(out[0] - ref) > maxerr) maxerr = fabs(out[0] - ref);
    if (fabs(ref) > pr) pr = fabs(ref);
    if (fabs(out[0]) > pk) pk = fabs(out[0]);
  }
  free(f);
  mg_newmark_free(nm);
  *peak_sim = pk;
  *peak_ref = pr;
  return maxerr / pr;
}

int main(void) {
  double EI = BIGGS_E * BIGGS_I, L = BIGGS_L;
  double w1 = (M_PI / L) * (M_PI / L) * sqrt(EI / BIGGS_M);
  double vcr = w1 * L / M_PI;
  printf("Biggs beam: omega1 = %.6f rad/s, v_cr = %.4f m/s\n", w1, vcr);
  check_rel("v_cr = (pi/L) sqrt(EI/m)", vcr, 238.9, 1e-3);
  double wst = BIGGS_P * L * L * L / (48 * EI);
  char err[256], what[128];
  mgStructSpec sp;
  mgStructure *sm = NULL, *sf = NULL;
  biggs_modal(&sp, 20);
  check_true("compile modal spans", mg_struct_compile(&sp, &sm, err, sizeof(err)) == MG_OK);
  biggs_fe(&sp, 24);
  int rc = mg_struct_compile(&sp, &sf, err, sizeof(err));
  if (rc) printf("%s\n", err);
  check_true("compile FE beam (24 elements)", rc == MG_OK);
  if (!sm || !sf) return mg_check_done();
  // FE first vertical frequency against the closed form
  for (int i = 0; i < mg_struct_nfreq(sf); i++) {
    mgtModeKind kind;
    double w = mg_struct_omega(sf, i, &kind);
    if (kind == MG_MODE_VERTICAL) {
      check_rel("FE omega1 vs (pi/L)^2 sqrt(EI/m)", w, w1, 1e-6);
      break;
    }
  }
  const double alphas[3] = {0.25, 0.5, 1.0};
  for (int a = 0; a < 3; a++) {
    double pk, pr;
    double e = run(sm, alphas[a], w1, 500, &pk, &pr);
    snprintf(what, sizeof(what), "modal spans alpha=%.2f: max |w - w_Fryba| / peak", alphas[a]);
    check_abs(what, e, 0.0, 5e-3);
    e = run(sf, alphas[a], w1, 500, &pk, &pr);
    snprintf(what, sizeof(what), "FE beam alpha=%.2f: max |w - w_Fryba| / peak", alphas[a]);
    check_abs(what, e, 0.0, 5e-3);
    printf("alpha = %.2f: peak midspan DAF: series %.5f, FE %.5f\n", alphas[a], pr / wst, pk / wst);
    if (alphas[a] == 1.0) {
      // first-mode value (pi/2)(96/pi^4) = 48/pi^3 = 1.5481; the full series
      // adds the higher modes
      printf("alpha = 1: first-mode DAF 48/pi^3 = %.5f\n", 48 / pow(M_PI, 3));
      check_rel("alpha=1 DAF (series) vs stated 1.548", pr / wst, 1.548, 1e-3);
      check_rel("alpha=1 DAF (FE) vs series", pk / wst, pr / wst, 2e-3);
    }
  }
  mg_struct_free(sm);
  mg_struct_free(sf);
  return mg_check_done();
}
