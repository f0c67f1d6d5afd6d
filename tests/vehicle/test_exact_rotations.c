/* Exact rotations (seed 001 §2.1, eqs 1-19) of a body (`rotations: exact`):
 * (a) the gap vector, forces and moments of canted modules at a given roll,
 *     pitch and yaw against eqs (1)-(11) written out by hand here, and zero
 *     moment at the nominal position (tests/data/sc/exact_gap.yaml);
 * (b) a torque-free spinning body from 10 degree angles conserves energy and
 *     the inertial angular momentum (tests/data/sc/exact_spin.yaml);
 * (c) for 1e-4 rad motions the exact and the small-angle bodies agree: gaps
 *     relative to S0 within 1e-6 (the forces differ by the spring constant
 *     times that, printed), the
 *     difference is of second order (halving the amplitude quarters it)
 *     (tests/data/sc/exact_box.yaml). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/model.h"
#include "maglev/sim.h"
#include "maglev/status.h"

#define DIR MG_SOURCE_DIR "/tests/data/sc/"

static mgModel* load(const char* file, int exact, int nset, const char** set) {
  char err[1024];
  mgSpec* s = mg_spec_load(file, nset, set, err, sizeof(err));
  if (!s) {
    printf("load failed: %s\n", err);
    return NULL;
  }
  if (exact >= 0) s->body[0].rotations = exact;
  mgModel* m = mg_compile(s, err, sizeof(err));
  mg_spec_free(s);
  if (!m) printf("compile failed: %s\n", err);
  return m;
}

static double param(const mgModel* m, const char* name) {
  return m->param_value[mg_name2id(m, MG_OBJ_PARAM, name)];
}

/* seed 001 eq. (2), written out again */
static void rpy(double f, double t, double p, double T[3][3]) {
  T[0][0] = cos(t) * cos(p);
  T[0][1] = sin(f) * sin(t) * cos(p) - cos(f) * sin(p);
  T[0][2] = cos(f) * sin(t) * cos(p) + sin(f) * sin(p);
  T[1][0] = cos(t) * sin(p);
  T[1][1] = sin(f) * sin(t) * sin(p) + cos(f) * cos(p);
  T[1][2] = cos(f) * sin(t) * sin(p) - sin(f) * cos(p);
  T[2][0] = -sin(t);
  T[2][1] = sin(f) * cos(t);
  T[2][2] = cos(f) * cos(t);
}

/* (a) eqs (1)-(11) by hand at one pose; zero moment at the nominal pose */
static void test_gap_vector(void) {
  mgModel* m = load(DIR "exact_gap.yaml", -1, 0, NULL);
  if (!check_true("exact_gap.yaml compiles", m != NULL)) return;
  mgData* d = mg_data_create(m);
  int Nm = (int)param(m, "Nm");
  double lm = param(m, "l_m"), wc = param(m, "w_c"), hc = param(m, "h_c"), h0 = param(m, "h0");
  double beta = param(m, "beta"), f0 = param(m, "f0"), Mv = param(m, "M_v");
  double* x = malloc((size_t)m->z.nx * sizeof(double));
  double* xd = malloc((size_t)m->z.nx * sizeof(double));
  /* nominal pose: the canted forces pass through the vehicle axis */
  memcpy(x, m->x0, (size_t)m->z.nx * sizeof(double));
  check_status("nominal evaluation", mg_eval(m, d, 0, x, xd), 0);
  check_abs("nominal roll moment (N m)", d->Q[2], 0, 1e-9 * f0 * wc);
  check_abs("nominal pitch moment (N m)", d->Q[3], 0, 1e-9 * f0 * lm);
  check_abs("nominal yaw moment (N m)", d->Q[4], 0, 1e-9 * f0 * lm);
  check_abs("nominal lateral force (N)", d->Q[0], 0, 1e-9 * f0);
  check_abs("nominal vertical force - weight (N)", d->Q[1], 0, 1e-9 * f0);
  /* a general pose: y, z, roll, pitch, yaw */
  double yc = 0.00317, zc = -0.00173, phi = 0.0523, th = -0.0311, psi = 0.0437;
  x[0] = yc;
  x[1] = zc;
  x[2] = phi;
  x[3] = th;
  x[4] = psi;
  check_status("evaluation at the pose", mg_eval(m, d, 0, x, xd), 0);
  double T[3][3];
  rpy(phi, th, psi, T);
  double F[3] = {0, 0, 0}, M[3] = {0, 0, 0}, maxe = 0;
  for (int side = 0; side < 2; side++)
    for (int j = 1; j <= Nm; j++) {
      double sg = side == 0 ? -1 : 1; /* eq. (3): j <= Nm at -w_c */
      double ra[3] = {lm * ((Nm + 1) / 2.0 - j), sg * wc, -hc};
      double rb[3] = {ra[0], sg * (wc - h0 * sin(beta)), -hc + h0 * cos(beta)}; /* eq. (4) */
      double rc[3] = {0, yc, zc};                                                /* eq. (5) */
      double r[3];
      for (int i = 0; i < 3; i++) /* eq. (1), r_g = 0 */
        r[i] = -(T[i][0] * ra[0] + T[i][1] * ra[1] + T[i][2] * ra[2]) - rc[i] + rb[i];
      double h = sqrt(r[1] * r[1] + r[2] * r[2]); /* eq. (7) */
      char name[32];
      snprintf(name, sizeof(name), "mod%d_%d", j, side + 1);
      int p = m->mag_pt0[mg_name2id(m, MG_OBJ_MAGNET, name)];
      double e = fabs(d->kin[p].gap - h) / h0;
      if (e > maxe) maxe = e;
      double Fj[3] = {0, f0 * r[1] / h, f0 * r[2] / h}; /* eq. (8) */
      double fb[3];                                     /* T^T F_j */
      for (int i = 0; i < 3; i++) fb[i] = T[0][i] * Fj[0] + T[1][i] * Fj[1] + T[2][i] * Fj[2];
      double Mj[3] = {ra[1] * fb[2] - ra[2] * fb[1], ra[2] * fb[0] - ra[0] * fb[2],
                      ra[0] * fb[1] - ra[1] * fb[0]}; /* eq. (9) */
      for (int i = 0; i < 3; i++) {
        F[i] += Fj[i];
        M[i] += Mj[i];
      }
      if (side == 0 && j == 1) check_rel("gap h_1 at the pose (m)", d->kin[p].gap, h, 1e-12);
    }
  check_abs("max gap error over the modules / h0", maxe, 0, 1e-12);
  double g = m->opt.gravity;
  check_rel("F_y (eq. 10)", d->Q[0], F[1], 1e-10);
  check_rel("F_z - M_v g (eqs 10, 13)", d->Q[1], F[2] - Mv * g, 1e-10);
  check_rel("M_x (eq. 11)", d->Q[2], M[0], 1e-10);
  check_rel("M_y (eq. 11)", d->Q[3], M[1], 1e-10);
  check_rel("M_z (eq. 11)", d->Q[4], M[2], 1e-10);
  /* angle rates (eqs 17-19) and Euler's equations (14)-(16) at given rates */
  double w[3] = {0.317, -0.213, 0.0931};
  for (int i = 0; i < 3; i++) x[5 + 2 + i] = w[i];
  x[5] = x[6] = 0;
  check_status("evaluation with rates", mg_eval(m, d, 0, x, xd), 0);
  double s = w[1] * sin(phi) + w[2] * cos(phi);
  check_rel("phi' (eq. 17)", xd[2], w[0] + s * tan(th), 1e-13);
  check_rel("theta' (eq. 18)", xd[3], w[1] * cos(phi) - w[2] * sin(phi), 1e-13);
  check_rel("psi' (eq. 19)", xd[4], s / cos(th), 1e-13);
  const double* I = &m->body_inertia[0];
  /* the moments with the rates: the forces of constant-magnitude modules do
   * not depend on velocity (kp = cp = 0), so M is the M above */
  check_rel("omega_x' (eq. 14)", xd[7], (M[0] + (I[1] - I[2]) * w[1] * w[2]) / I[0], 1e-10);
  check_rel("omega_y' (eq. 15)", xd[8], (M[1] + (I[2] - I[0]) * w[2] * w[0]) / I[1], 1e-10);
  check_rel("omega_z' (eq. 16)", xd[9], (M[2] + (I[0] - I[1]) * w[0] * w[1]) / I[2], 1e-10);
  free(x);
  free(xd);
  mg_data_free(d);
  mg_model_free(m);
}

/* trace of the full state at the output samples */
typedef struct {
  int n, cap, nx, ch[3];
  double *x, *a; /* (cap x nx) states, (cap x 3) channels ch (ch[0] < 0: none) */
} Trace;

static int record(const mgModel* m, const mgData* d, void* ctx) {
  Trace* tr = ctx;
  if (tr->n == tr->cap) return 1;
  memcpy(&tr->x[(size_t)tr->n * tr->nx], d->x, (size_t)tr->nx * sizeof(double));
  for (int k = 0; k < 3 && tr->ch[0] >= 0; k++)
    tr->a[3 * tr->n + k] = mg_channel_value(m, d, tr->ch[k]);
  tr->n++;
  return 0;
}

static int run(const mgModel* m, Trace* tr) {
  mgData* d = mg_data_create(m);
  mgSimOptions o;
  mg_sim_options_default(m, &o);
  tr->nx = m->z.nx;
  tr->cap = (int)((o.t1 - o.t0) * o.rate) + 10;
  tr->n = 0;
  tr->x = malloc((size_t)tr->cap * tr->nx * sizeof(double));
  tr->a = malloc((size_t)tr->cap * 3 * sizeof(double));
  tr->ch[0] = mg_channel_find(m, "tip.ax");
  tr->ch[1] = mg_channel_find(m, "tip.ay");
  tr->ch[2] = mg_channel_find(m, "tip.az");
  mgSimStats st;
  char msg[512];
  int r = mg_simulate(m, d, &o, record, tr, &st, msg, sizeof(msg));
  if (r != MG_OK) printf("simulation: %s\n", msg);
  mg_data_free(d);
  return r;
}

/* (b) torque-free spin: T = 1/2 w.I w, L = T_c (I w) */
static void test_spin(void) {
  mgModel* m = load(DIR "exact_spin.yaml", -1, 0, NULL);
  if (!check_true("exact_spin.yaml compiles", m != NULL)) return;
  Trace tr;
  check_status("spin simulation", run(m, &tr), MG_OK);
  const double* I = &m->body_inertia[0];
  double E0 = 0, L0[3] = {0, 0, 0}, dE = 0, dL = 0, Ln = 0;
  for (int k = 0; k < tr.n; k++) {
    const double* x = &tr.x[(size_t)k * tr.nx];
    double T[3][3], h[3] = {I[0] * x[3], I[1] * x[4], I[2] * x[5]}, L[3];
    rpy(x[0], x[1], x[2], T);
    for (int i = 0; i < 3; i++) L[i] = T[i][0] * h[0] + T[i][1] * h[1] + T[i][2] * h[2];
    double E = 0.5 * (h[0] * x[3] + h[1] * x[4] + h[2] * x[5]);
    if (k == 0) {
      E0 = E;
      memcpy(L0, L, sizeof(L0));
      Ln = sqrt(L[0] * L[0] + L[1] * L[1] + L[2] * L[2]);
    }
    double e = fabs(E - E0) / E0;
    double l = sqrt((L[0] - L0[0]) * (L[0] - L0[0]) + (L[1] - L0[1]) * (L[1] - L0[1]) +
                    (L[2] - L0[2]) * (L[2] - L0[2])) /
               Ln;
    if (e > dE) dE = e;
    if (l > dL) dL = l;
  }
  /* the body really tumbles: the angles travel far from their start */
  const double* xe = &tr.x[(size_t)(tr.n - 1) * tr.nx];
  check_true("roll turned more than 5 rad", fabs(xe[0] - tr.x[0]) > 5);
  /* rtol 1e-10 over ~ 2 s: 1e-7 allows the global error of the integrator */
  check_abs("max relative energy drift (rtol 1e-10)", dE, 0, 1e-7);
  check_abs("max relative angular momentum drift (rtol 1e-10)", dL, 0, 1e-7);
  /* comfort point: its acceleration channels against the central second
   * differences of T r (h = 1 ms: truncation ~ (omega h)^2 / 12 ~ 1e-6,
   * integrator noise ~ rtol |r| / h^2 ~ 1e-4 of |a|) */
  const double r[3] = {1.37, -0.52, 0.81};
  double ea = 0, amax = 0, h = 1e-3;
  check_true("comfort point channels tip.ax/ay/az exist", tr.ch[0] >= 0 && tr.ch[2] >= 0);
  for (int k = 1; tr.ch[0] >= 0 && k + 1 < tr.n; k++) {
    double p[3][3];
    for (int j = -1; j <= 1; j++) {
      const double* x = &tr.x[(size_t)(k + j) * tr.nx];
      double T[3][3];
      rpy(x[0], x[1], x[2], T);
      for (int i = 0; i < 3; i++) p[j + 1][i] = T[i][0] * r[0] + T[i][1] * r[1] + T[i][2] * r[2];
    }
    for (int i = 0; i < 3; i++) {
      double afd = (p[2][i] - 2 * p[1][i] + p[0][i]) / (h * h);
      ea = fmax(ea, fabs(tr.a[3 * k + i] - afd));
      amax = fmax(amax, fabs(afd));
    }
  }
  check_abs("comfort point on the spinning body: max |a - FD(T r)| / max |a|", ea / amax, 0, 1e-3);
  free(tr.a);
  free(tr.x);
  mg_model_free(m);
}

/* (c) exact vs small angles: max over time of |gap diff| / S0 and
 * |force diff| / F0 over the magnet points */
static void compare(const char* amp, double* dgap, double* dforce) {
  const char* set[1] = {amp};
  mgModel* ms = load(DIR "exact_box.yaml", MG_ROT_SMALL, 1, set);
  mgModel* me = load(DIR "exact_box.yaml", MG_ROT_EXACT, 1, set);
  *dgap = *dforce = NAN;
  if (!ms || !me) return;
  Trace ts, te;
  check_status("small-angle run", run(ms, &ts), MG_OK);
  check_status("exact run", run(me, &te), MG_OK);
  mgData* ds = mg_data_create(ms);
  mgData* de = mg_data_create(me);
  double* xd = malloc((size_t)ms->z.nx * sizeof(double));
  double eg = 0, ef = 0, Fref = 0; /* forces relative to the largest nominal one */
  for (int p = 0; p < ms->z.nmagpt; p++) Fref = fmax(Fref, ms->mag_unit[ms->pt_mag[p]].F0);
  int n = ts.n < te.n ? ts.n : te.n;
  for (int k = 0; k < n; k++) {
    double t = k / 2000.0;
    mg_eval(ms, ds, t, &ts.x[(size_t)k * ts.nx], xd);
    mg_eval(me, de, t, &te.x[(size_t)k * te.nx], xd);
    for (int p = 0; p < ms->z.nmagpt; p++) {
      double S0 = ms->mag_unit[ms->pt_mag[p]].S0;
      double a = fabs(ds->kin[p].gap - de->kin[p].gap) / S0;
      double b = fabs(ds->fa[p] - de->fa[p]) / Fref;
      if (a > eg) eg = a;
      if (b > ef) ef = b;
    }
  }
  *dgap = eg;
  *dforce = ef;
  free(xd);
  free(ts.x);
  free(te.x);
  free(ts.a);
  free(te.a);
  mg_data_free(ds);
  mg_data_free(de);
  mg_model_free(ms);
  mg_model_free(me);
}

static void test_small_vs_exact(void) {
  double g1, f1, g2, f2;
  compare("a=1e-4", &g1, &f1);
  check_abs("1e-4 rad: max |gap_exact - gap_small| / S0", g1, 0, 1e-6);
  printf("info: 1e-4 rad: max |force_exact - force_small| / max F0 = %.3g (k S0 / F0 = 11:\n"
         "      the gap difference times the spring stiffness)\n", f1);
  compare("a=0.5e-4", &g2, &f2);
  /* second order: halving the amplitude divides the difference by 4 */
  check_rel("difference ratio (1e-4 vs 0.5e-4 rad), gaps", g1 / g2, 4.0, 0.1);
}

int main(void) {
  test_gap_vector();
  test_spin();
  test_small_vs_exact();
  return mg_check_done();
}
