/* The girder of seed 003 (a simply supported TVE span of 24 Euler-Bernoulli
 * beam elements reduced to its first three modes, Hermite load transfer and
 * interpolation; its ref. [13]) against modal_spans with 3 sine modes, the
 * model of models/tr08 (docs/tr08-validation.md §4):
 *  - frequencies of both against the closed form (j pi/L)^2 sqrt(EI/mu);
 *  - a force crossing the span at 300 km/h (undamped): midspan and quarter
 *    point deflection of both against the 3-mode series of Fryba (1972,
 *    ch. 1; as in test_struct_moving_force.c), and FE against modal spans.
 * Tolerances follow from the discretisation errors stated at each check. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "maglev/newmark.h"
#include "maglev/status.h"
#include "maglev/structure.h"

#define TVE_L 24.768   /* m, span (docs/tr08-parameters.md §7) */
#define TVE_EI 1.99e10 /* N m^2 */
#define TVE_MU 7066.0  /* kg/m */
#define LOAD_P 3.18e5  /* N, about the load of one magnet row section (2.385 magnets) */
#define SPEED (300 / 3.6)
#define NMODE 3

static void modal_spec(mgStructSpec* sp) {
  mg_struct_spec_default(sp);
  sp->kind = MG_STRUCT_MODAL_SPANS;
  sp->nspan = 1;
  sp->span[0].length = TVE_L;
  sp->span[0].EI = TVE_EI;
  sp->span[0].mass = TVE_MU;
  sp->span[0].zeta = 0;
  sp->span[0].nmodes = NMODE;
}

/* 24 elements; concrete E, the TVE EI and mass; lateral bending, torsion and
 * the axial modes made stiff enough that the three lowest modes are the
 * vertical bending modes 1, 2, 3 (the 2-D girder of the seed) */
static void fe_spec(mgStructSpec* sp) {
  mg_struct_spec_default(sp);
  sp->kind = MG_STRUCT_FE_GIRDER;
  sp->nspan = 1;
  sp->span[0].length = TVE_L;
  sp->element_length = TVE_L / 24;
  sp->nsec = 1;
  mgStructSection* s = &sp->sec[0];
  s->E = 3.7e10, s->G = 1.54e10;
  s->A = 10.0, s->rho = TVE_MU / s->A;
  s->Iy = TVE_EI / s->E;
  s->Iz = 400 * s->Iy, s->J = 1000, s->Ip = 0;
  mg_struct_spec_span_supports(sp);
  sp->damping.explicit_ab = 1; /* undamped */
  sp->nmodes_reduce = NMODE;
}

/* 3-mode Fryba series at x, time t (force on the span for t < L/v, free
 * vibration after): w = sum_j q_j(t) sin(j pi x/L) */
static double fryba3(double x, double t, double w1) {
  double L = TVE_L, w0 = 2 * LOAD_P * L * L * L / (pow(M_PI, 4) * TVE_EI);
  double om = M_PI * SPEED / L, alpha = om / w1, T = L / SPEED, w = 0;
  for (int j = 1; j <= NMODE; j++) {
    double wj = j * j * w1, tt = t < T ? t : T, c = w0 / (j * j * (j * j - alpha * alpha));
    double q = c * (sin(j * om * tt) - alpha / j * sin(wj * tt));
    double qd = c * (j * om * cos(j * om * tt) - alpha / j * wj * cos(wj * tt));
    if (t > T) q = q * cos(wj * (t - T)) + qd / wj * sin(wj * (t - T));
    w += q * sin(j * M_PI * x / L);
  }
  return w;
}

/* deflection histories at L/2 and L/4 (nstep + 1 samples each) */
static int ride(const mgStructure* st, double dt, int nstep, double* wm, double* wq) {
  mgBandSystem sys;
  mg_struct_system(st, &sys);
  mgNewmark* nm = NULL;
  char err[256];
  if (mg_newmark_create(&sys, dt, NULL, &nm, err, sizeof err) != MG_OK) {
    printf("newmark: %s\n", err);
    return -1;
  }
  int n = sys.n;
  double* f = calloc((size_t)n, sizeof(double));
  mg_newmark_set_state(nm, NULL, NULL, NULL);
  wm[0] = wq[0] = 0;
  for (int k = 1; k <= nstep; k++) {
    double s = SPEED * k * dt, z[3];
    for (int i = 0; i < n; i++) f[i] = 0;
    if (s <= TVE_L) mg_struct_load(st, 0, s, 0.0, LOAD_P, 0.0, f);
    mg_newmark_predict(nm, f, NULL);
    mg_newmark_commit(nm);
    mg_struct_sample(st, 0, TVE_L / 2, 0, mg_newmark_Y(nm), z, NULL);
    wm[k] = z[0];
    mg_struct_sample(st, 0, TVE_L / 4, 0, mg_newmark_Y(nm), z, NULL);
    wq[k] = z[0];
  }
  free(f);
  mg_newmark_free(nm);
  return 0;
}

int main(void) {
  char err[256], what[160];
  mgStructSpec sp;
  mgStructure *sm = NULL, *sf = NULL;
  modal_spec(&sp);
  int rc = mg_struct_compile(&sp, &sm, err, sizeof err);
  if (rc) printf("%s\n", err);
  check_true("compile modal spans (3 modes)", rc == MG_OK);
  fe_spec(&sp);
  rc = mg_struct_compile(&sp, &sf, err, sizeof err);
  if (rc) printf("%s\n", err);
  check_true("compile FE girder (24 elements, reduced to 3 modes)", rc == MG_OK);
  if (!sm || !sf) return mg_check_done();
  check_int("FE unknowns after the reduction", mg_struct_ndof(sf), NMODE);

  /* frequencies: the cubic Hermite element with consistent mass
   * overestimates omega_j^2 by (k h)^4/720 to leading order (k = j pi/L,
   * h = L/24), i.e. omega_j by (k h)^4/1440; tolerance twice that */
  double w1 = pow(M_PI / TVE_L, 2) * sqrt(TVE_EI / TVE_MU);
  printf("TVE span: f1 = %.6f Hz, v/v_cr = %.4f\n", w1 / (2 * M_PI), SPEED / (w1 * TVE_L / M_PI));
  for (int j = 1; j <= NMODE; j++) {
    mgtModeKind kind;
    double wc = j * j * w1, wf = mg_struct_omega(sf, j - 1, &kind);
    double kh = j * M_PI / 24, est = pow(kh, 4) / 1440;
    snprintf(what, sizeof what, "FE mode %d is vertical bending", j);
    check_true(what, kind == MG_MODE_VERTICAL);
    snprintf(what, sizeof what, "modal spans omega_%d vs (j pi/L)^2 sqrt(EI/mu)", j);
    check_rel(what, mg_struct_omega(sm, j - 1, NULL), wc, 1e-14);
    snprintf(what, sizeof what, "FE omega_%d vs closed form (Hermite error est. %.2e)", j, est);
    check_rel(what, wf, wc, 2 * est);
  }

  /* the force crossing at 300 km/h and 1.5 s of free vibration after, both
   * by the same Newmark (average acceleration) at dt = T1/2000 */
  double T1 = 2 * M_PI / w1, dt = T1 / 2000, tend = TVE_L / SPEED + 1.5;
  int nstep = (int)ceil(tend / dt);
  double* buf = calloc(4 * ((size_t)nstep + 1), sizeof(double));
  double *mm = buf, *mq = buf + nstep + 1, *fm = buf + 2 * (nstep + 1), *fq = buf + 3 * (nstep + 1);
  if (!buf || ride(sm, dt, nstep, mm, mq) || ride(sf, dt, nstep, fm, fq)) {
    check_true("moving-force rides", 0);
    free(buf);
    return mg_check_done();
  }
  double pk = 0, e_mf = 0, e_m = 0, e_f = 0, pkq = 0, e_mfq = 0, e_mq = 0, e_fq = 0;
  for (int k = 0; k <= nstep; k++) {
    double t = k * dt, rm = fryba3(TVE_L / 2, t, w1), rq = fryba3(TVE_L / 4, t, w1);
    pk = fmax(pk, fabs(rm)), pkq = fmax(pkq, fabs(rq));
    e_mf = fmax(e_mf, fabs(fm[k] - mm[k])), e_mfq = fmax(e_mfq, fabs(fq[k] - mq[k]));
    e_m = fmax(e_m, fabs(mm[k] - rm)), e_mq = fmax(e_mq, fabs(mq[k] - rq));
    e_f = fmax(e_f, fabs(fm[k] - rm)), e_fq = fmax(e_fq, fabs(fq[k] - rq));
  }
  printf("peak midspan deflection %.6e m (static P L^3/(48 EI) = %.6e m), quarter point %.6e m\n",
         pk, LOAD_P * pow(TVE_L, 3) / (48 * TVE_EI), pkq);
  /* against the series: the time discretisation; the trapezoidal rule's
   * period error (omega dt)^2/12 is 7e-5 for mode 3 at this step, whose
   * share of the response is ~1/81 of mode 1's: tolerance 1e-4 of the peak */
  check_abs("modal spans vs 3-mode series: max |dw| / peak, midspan", e_m / pk, 0, 1e-4);
  check_abs("modal spans vs 3-mode series: max |dw| / peak, L/4", e_mq / pkq, 0, 1e-4);
  check_abs("FE (3 modes) vs 3-mode series: max |dw| / peak, midspan", e_f / pk, 0, 1e-4);
  check_abs("FE (3 modes) vs 3-mode series: max |dw| / peak, L/4", e_fq / pkq, 0, 1e-4);
  /* FE against modal spans (same integrator and step: only the space
   * discretisation differs): (a) cubic Hermite interpolation of sin(k x)
   * errs by at most (k h)^4/384 of the mode's amplitude, in the load
   * transfer and the sampling alike; (b) the FE frequency error est_j
   * (above) drifts mode j's phase by est_j omega_j t over the ride. Bound:
   * sum over j of the mode's share a_j of the response (its series
   * amplitude w0/(j^2 (j^2 - alpha^2)) sin(j pi x/L), relative to the
   * peak) times (2 (k h)^4/384 + est_j omega_j tend) */
  double alpha = (M_PI * SPEED / TVE_L) / w1, w0 = 2 * LOAD_P * pow(TVE_L, 3) / (pow(M_PI, 4) * TVE_EI);
  double bm = 0, bq = 0;
  for (int j = 1; j <= NMODE; j++) {
    double kh = j * M_PI / 24, aj = w0 / (j * j * fabs(j * j - alpha * alpha));
    double e = 2 * pow(kh, 4) / 384 + pow(kh, 4) / 1440 * j * j * w1 * tend;
    bm += aj * fabs(sin(j * M_PI / 2)) * e / pk;
    bq += aj * fabs(sin(j * M_PI / 4)) * e / pkq;
  }
  snprintf(what, sizeof what, "FE (3 modes) vs modal spans: max |dw| / peak, midspan (bound %.2e)", bm);
  check_abs(what, e_mf / pk, 0, bm);
  snprintf(what, sizeof what, "FE (3 modes) vs modal spans: max |dw| / peak, L/4 (bound %.2e)", bq);
  check_abs(what, e_mfq / pkq, 0, bq);
  free(buf);
  mg_struct_free(sm);
  mg_struct_free(sf);
  return mg_check_done();
}
