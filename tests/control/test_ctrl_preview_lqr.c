/* The preview_lqr controller (seed 001 Part II) on one sc_hybrid module:
 * its sampled voltage for a given measurement and previewed guideway against
 * an independent design written here: the module's coil constants from eqs
 * (23)-(24) by hand, the zero-order hold by a Taylor series of the augmented
 * exponential, and the augmented Riccati difference equation iterated to
 * convergence (no SLICOT, no Pade). Also: preview = 0 ignores the preview,
 * the held voltage is clamped to Umax, and a design without the coil model
 * is refused. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "control/ctl_testutil.h"
#include "maglev/control.h"
#include "maglev/magnet.h"

#define MU0 (4e-7 * 3.14159265358979323846)
static const double S0 = 0.040, F0 = 20092.0, AM = 0.0789, NMAG = 2, NSC = 250, NN = 100;
static const double ISC = 99.86, RC = 0.5, T = 1e-3, QG = 1.7e6, QA = 0.37, QI = 0, RV = 1.3e-3;
static const double PREVIEW = 0.008; /* s: np = 8 */

static void fill(const mgMagnetParam* p, int n, double* v) {
  for (int k = 0; k < n; k++) v[k] = p[k].def;
}

static int setp(const mgMagnetParam* p, int n, double* v, const char* key, double x) {
  for (int k = 0; k < n; k++)
    if (!strcmp(p[k].key, key)) {
      v[k] = x;
      return 0;
    }
  return -1;
}

static int make(double preview, double umax, mgMagnetUnit* mu, mgControllerUnit* mc) {
  const mgMagnetType* mt = mg_magnet_type_find("sc_hybrid");
  const mgControllerType* ct = mg_controller_type_find("preview_lqr");
  double pm[MG_MAGNET_PARAM_MAX], pc[MG_CTRL_PARAM_MAX];
  fill(mt->param, mt->nparam, pm);
  fill(ct->param, ct->nparam, pc);
  setp(mt->param, mt->nparam, pm, "Am", AM);
  setp(mt->param, mt->nparam, pm, "nm", NMAG);
  setp(mt->param, mt->nparam, pm, "Nsc", NSC);
  setp(mt->param, mt->nparam, pm, "Nn", NN);
  setp(mt->param, mt->nparam, pm, "Isc", ISC);
  setp(mt->param, mt->nparam, pm, "Rc", RC);
  setp(ct->param, ct->nparam, pc, "period", T);
  setp(ct->param, ct->nparam, pc, "preview", preview);
  setp(ct->param, ct->nparam, pc, "q_gap", QG);
  setp(ct->param, ct->nparam, pc, "q_acc", QA);
  setp(ct->param, ct->nparam, pc, "q_int", QI);
  setp(ct->param, ct->nparam, pc, "r_volt", RV);
  setp(ct->param, ct->nparam, pc, "Umax", umax);
  int bad;
  char msg[512];
  memset(mc, 0, sizeof(*mc));
  if (mg_magnet_unit_init(mu, mt, 1, S0, F0, pm, &bad, msg, sizeof(msg))) {
    printf("magnet: %s\n", msg);
    return -1;
  }
  if (mg_controller_unit_init(mc, ct, pc, mu, &bad, msg, sizeof(msg))) {
    printf("controller: %s\n", msg);
    return -1;
  }
  return 0;
}

/* e^{M} of an (n x n) matrix by its Taylor series (small norm) */
static void expm_taylor(int n, const double* M, double* E) {
  double term[64], tmp[64];
  memset(E, 0, (size_t)n * n * sizeof(double));
  memset(term, 0, sizeof(term));
  for (int i = 0; i < n; i++) E[i + i * n] = term[i + i * n] = 1;
  for (int k = 1; k < 40; k++) {
    mm(0, 0, n, n, n, 1.0 / k, term, M, 0.0, tmp);
    memcpy(term, tmp, (size_t)n * n * sizeof(double));
    for (int i = 0; i < n * n; i++) E[i] += term[i];
  }
}

/* the independent gains Ka = [Kx, Kw_0..Kw_np] (na) */
static int reference_gains(int np, double* Ka, int* na_out) {
  /* coil constants by hand (eqs 23, 24 at S0) */
  double mmf = 2 * S0 * sqrt(F0 / (MU0 * AM * NMAG)), i0 = (mmf - NSC * ISC) / NN;
  double L = MU0 * AM * NN * NN / (2 * S0), cm = MU0 * AM * NN * mmf / (2 * S0 * S0);
  double Fi = MU0 * AM * NMAG * 2 * mmf * NN / (4 * S0 * S0), Fs = -2 * F0 / S0, M = F0 / 9.81;
  (void)i0;
  /* continuous [A B E; 0 0 0] for x = [dh, dh', di], T-scaled, exponentiated */
  double Mc[25] = {0}, Ex[25];
  int n5 = 5;
  Mc[0 + 1 * n5] = T;
  Mc[1 + 0 * n5] = -Fs / M * T;
  Mc[1 + 2 * n5] = -Fi / M * T;
  Mc[2 + 1 * n5] = cm / L * T;
  Mc[2 + 2 * n5] = -RC / L * T;
  Mc[2 + 3 * n5] = 1 / L * T;
  Mc[1 + 4 * n5] = T;
  expm_taylor(5, Mc, Ex);
  int n = 3, na = n + np + 1;
  double* Aa = calloc((size_t)na * na, sizeof(double));
  double* Ba = calloc((size_t)na, sizeof(double));
  double* Qa = calloc((size_t)na * na, sizeof(double));
  double* P = calloc((size_t)na * na, sizeof(double));
  double* Pn = calloc((size_t)na * na, sizeof(double));
  double* W1 = calloc((size_t)na * na, sizeof(double));
  double* W2 = calloc((size_t)na * na, sizeof(double));
  double* PB = calloc((size_t)na, sizeof(double));
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) Aa[i + j * na] = Ex[i + j * n5];
  for (int i = 0; i < n; i++) {
    Ba[i] = Ex[i + 3 * n5];
    Aa[i + n * na] = Ex[i + 4 * n5]; /* E acts on w_k */
  }
  for (int r = n; r < na - 1; r++) Aa[r + (r + 1) * na] = 1; /* shift */
  double c[3] = {Fs / M, 0, Fi / M};
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) Qa[i + j * na] = QA * c[i] * c[j];
  Qa[0] += QG;
  memcpy(P, Qa, (size_t)na * na * sizeof(double));
  int it, conv = 0;
  for (it = 0; it < 200000 && !conv; it++) {
    /* P+ = A'PA - A'PB (R + B'PB)^-1 B'PA + Q */
    mm(0, 0, na, 1, na, 1.0, P, Ba, 0.0, PB);
    double s = RV;
    for (int i = 0; i < na; i++) s += Ba[i] * PB[i];
    mm(1, 0, na, 1, na, 1.0, Aa, PB, 0.0, W2); /* A'PB (na) */
    mm(0, 0, na, na, na, 1.0, P, Aa, 0.0, W1); /* PA */
    mm(1, 0, na, na, na, 1.0, Aa, W1, 0.0, Pn); /* A'PA */
    double dmax = 0, pmax = 0;
    for (int j = 0; j < na; j++)
      for (int i = 0; i < na; i++) {
        double v = Pn[i + j * na] - W2[i] * W2[j] / s + Qa[i + j * na];
        dmax = fmax(dmax, fabs(v - P[i + j * na]));
        pmax = fmax(pmax, fabs(v));
        Pn[i + j * na] = v;
      }
    memcpy(P, Pn, (size_t)na * na * sizeof(double));
    conv = dmax <= 1e-14 * pmax;
  }
  /* K = (R + B'PB)^-1 B'PA */
  mm(0, 0, na, 1, na, 1.0, P, Ba, 0.0, PB);
  double s = RV;
  for (int i = 0; i < na; i++) s += Ba[i] * PB[i];
  mm(1, 0, 1, na, na, 1.0, PB, Aa, 0.0, Ka);
  for (int i = 0; i < na; i++) Ka[i] /= s;
  printf("info: Riccati difference equation converged in %d iterations (na = %d)\n", it, na);
  free(Aa), free(Ba), free(Qa), free(P), free(Pn), free(W1), free(W2), free(PB);
  *na_out = na;
  return conv ? 0 : -1;
}

int main(void) {
  mgMagnetUnit mu;
  mgControllerUnit mc;
  int np = (int)lround(PREVIEW / T);
  if (!check_true("module and preview_lqr compile", make(PREVIEW, INFINITY, &mu, &mc) == 0))
    return mg_check_done();
  const mgControllerType* ct = mc.type;
  check_int("preview values per point", ct->npreview(&mc, &mu), np + 1);
  double Ka[64];
  int na;
  check_true("reference Riccati iteration converges", reference_gains(np, Ka, &na) == 0);
  /* a measurement and a preview with high-entropy numbers */
  mgMagnetKin kin;
  memset(&kin, 0, sizeof(kin));
  kin.gap = S0 + 0.000731;
  kin.gapdot = -0.0237;
  double cur = mu.i_nom + 1.917, wprev[64], disc[4] = {0, 0, 0, 0}, z[1] = {0};
  for (int j = 0; j <= np; j++) wprev[j] = 0.83 * sin(1.3 + 0.71 * j) - 0.21 * j;
  mgControlInput in = {0.0, 1, &kin, 1, &cur, disc, np + 1, wprev};
  check_status("sample()", ct->sample(&mc, &mu, &in, z, disc), 0);
  double x[3] = {kin.gap - S0, kin.gapdot, cur - mu.i_nom}, du = 0;
  for (int i = 0; i < 3; i++) du -= Ka[i] * x[i];
  for (int j = 0; j <= np; j++) du -= Ka[3 + j] * wprev[j];
  double uref = mu.u_nom + du;
  check_rel("held voltage vs the iterated Riccati design (V)", disc[0], uref, 1e-7);
  /* the preview part alone: the same measurement without the preview */
  double du_x = 0;
  for (int i = 0; i < 3; i++) du_x -= Ka[i] * x[i];
  printf("info: voltage feedback part %.6g V, preview part %.6g V\n", du_x, du - du_x);
  check_true("the preview part is not negligible (> 1 % of the feedback part)",
             fabs(du - du_x) > 0.01 * fabs(du_x));
  double ch[3];
  ct->channels(&mc, &mu, &in, z, ch);
  check_rel("channel kx_gap = Kx[0] (V/m)", ch[1], Ka[0], 1e-7);
  check_rel("channel kw0 = Kw_0 (V s^2/m)", ch[2], Ka[3], 1e-7);
  mg_controller_unit_release(&mc);

  /* preview = 0: the plain LQR gain, no preview read */
  make(0.0, INFINITY, &mu, &mc);
  check_int("preview = 0: no preview values", mc.type->npreview(&mc, &mu), 0);
  double K0[64];
  int na0;
  reference_gains(0, K0, &na0);
  in.npreview = 0;
  in.preview = NULL;
  mc.type->sample(&mc, &mu, &in, z, disc);
  double u0 = mu.u_nom;
  for (int i = 0; i < 3; i++) u0 -= K0[i] * x[i];
  check_rel("preview = 0: held voltage vs the plain LQR (V)", disc[0], u0, 1e-7);
  check_rel("preview = 0: Kx equals the previewed design's Kx (feedback unchanged)", K0[0], Ka[0],
            1e-9);
  mg_controller_unit_release(&mc);

  /* the voltage limit */
  make(PREVIEW, 3.0, &mu, &mc);
  in.npreview = np + 1;
  in.preview = wprev;
  kin.gap = S0 + 0.004;
  mc.type->sample(&mc, &mu, &in, z, disc);
  check_abs("held voltage clamped to Umax = 3 V", fabs(disc[0]), 3.0, 0);
  mg_controller_unit_release(&mc);

  /* a magnet without a coil model is refused */
  {
    const mgMagnetType* mt = mg_magnet_type_find("single_pole");
    double pm[MG_MAGNET_PARAM_MAX], pc[MG_CTRL_PARAM_MAX];
    fill(mt->param, mt->nparam, pm);
    fill(mc.type->param, mc.type->nparam, pc);
    setp(mt->param, mt->nparam, pm, "kappa", 0.0113);
    setp(mt->param, mt->nparam, pm, "R", 1.07);
    setp(mc.type->param, mc.type->nparam, pc, "q_gap", 1e6);
    setp(mc.type->param, mc.type->nparam, pc, "r_volt", 1e-3);
    int bad;
    char msg[512] = "";
    mgMagnetUnit m1;
    mgControllerUnit c1;
    memset(&c1, 0, sizeof(c1));
    mg_magnet_unit_init(&m1, mt, 1, 0.0102, 10791.0, pm, &bad, msg, sizeof(msg));
    int r = mg_controller_unit_init(&c1, mc.type, pc, &m1, &bad, msg, sizeof(msg));
    printf("  %s\n", msg);
    check_true("single_pole (no coil model) refused with a message",
               r != 0 && strstr(msg, "coil model") != NULL);
    mg_controller_unit_release(&c1);
  }
  return mg_check_done();
}
