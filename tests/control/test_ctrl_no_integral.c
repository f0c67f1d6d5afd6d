/* `no_integral` of the pid and mpc controllers (a coil without integral
 * action, for a magnet body with more coils than rigid-body DOF: the TR08
 * bow magnet, docs/tr08-validation.md §3, §6), on a tr08_coarse bow magnet
 * (3 coils):
 *  (a) pid: the gains read back through the type's output() give, with the
 *      coil's small-signal model, a closed loop whose characteristic
 *      polynomial det(sI - A) (LU at five values of s) is (s + omega)^4 for
 *      coils 1 and 3 (with the integrator) and (s + omega)^3 for coil 2
 *      (ki = 0, its integrator state frozen: derivative 0);
 *  (b) mpc: coil 2's design has no disturbance state and the gap as its
 *      only output, coils 1 and 3 the disturbance and gap + acceleration;
 *  (c) both: no_integral outside 0..ncoil or not an integer is rejected. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "control/ctrl_mpc.h"
#include "maglev/control.h"
#include "maglev/magnet.h"

static int bow_unit(mgMagnetUnit* mu) {
  const mgMagnetType* mt = mg_magnet_type_find("tr08_coarse");
  double mp[MG_MAGNET_PARAM_MAX];
  for (int k = 0; k < mt->nparam; k++) mp[k] = mt->param[k].def;
  mp[mg_magnet_param_index(mt, "T_eddy")] = 0.0213;
  int bad;
  char msg[256];
  int r = mg_magnet_unit_init(mu, mt, 3, 0.0100, 6658.0, mp, &bad, msg, sizeof msg);
  if (r) printf("  %s\n", msg);
  return r;
}

static int ctrl_unit(const char* type, const mgMagnetUnit* mu, double noint, double omega,
                     mgControllerUnit* mc, char* msg, size_t n) {
  const mgControllerType* ct = mg_controller_type_find(type);
  double cp[MG_CTRL_PARAM_MAX];
  for (int k = 0; k < ct->nparam; k++) cp[k] = ct->param[k].def;
  cp[mg_controller_param_index(ct, "no_integral")] = noint;
  if (omega > 0) cp[mg_controller_param_index(ct, "omega")] = omega;
  int bad;
  return mg_controller_unit_init(mc, ct, cp, mu, &bad, msg, n);
}

/* determinant of the (n x n) row-major M by LU with partial pivoting */
static double det(int n, double* M) {
  double d = 1;
  for (int k = 0; k < n; k++) {
    int p = k;
    for (int i = k + 1; i < n; i++)
      if (fabs(M[i * n + k]) > fabs(M[p * n + k])) p = i;
    if (p != k) {
      for (int j = 0; j < n; j++) {
        double t = M[k * n + j];
        M[k * n + j] = M[p * n + j];
        M[p * n + j] = t;
      }
      d = -d;
    }
    d *= M[k * n + k];
    for (int i = k + 1; i < n; i++) {
      double f = M[i * n + k] / M[k * n + k];
      for (int j = k; j < n; j++) M[i * n + j] -= f * M[k * n + j];
    }
  }
  return d;
}

static void test_pid(void) {
  mgMagnetUnit mu;
  mgControllerUnit mc;
  char msg[256];
  double w = 43.7;
  if (!check_true("(a) bow magnet unit", bow_unit(&mu) == 0)) return;
  if (!check_true("(a) pid with no_integral 2", ctrl_unit("pid", &mu, 2, w, &mc, msg, sizeof msg) == 0)) {
    printf("  %s\n", msg);
    return;
  }
  /* the gains from output(): one input at a time against the nominal drive */
  mgMagnetKin kin[3];
  double cur[3], z[3] = {0, 0, 0}, u0[3], u[3];
  memset(kin, 0, sizeof kin);
  for (int k = 0; k < 3; k++) kin[k].gap = mu.S0, cur[k] = mu.i_nom;
  mgControlInput in = {0, 3, kin, 3, cur, NULL, 0, NULL};
  mc.type->output(&mc, &mu, &in, z, u0, NULL, NULL);
  double g[3][4]; /* kp, kd, ki, ka per coil */
  const double de = 1.37e-6, dv = 2.91e-5, dz = 3.3e-7, da = 1.9e-2;
  for (int k = 0; k < 3; k++) {
    kin[k].gap = mu.S0 + de;
    mc.type->output(&mc, &mu, &in, z, u, NULL, NULL);
    g[k][0] = (u[k] - u0[k]) / de;
    kin[k].gap = mu.S0;
    kin[k].gapdot = dv;
    mc.type->output(&mc, &mu, &in, z, u, NULL, NULL);
    g[k][1] = (u[k] - u0[k]) / dv;
    kin[k].gapdot = 0;
    z[k] = dz;
    mc.type->output(&mc, &mu, &in, z, u, NULL, NULL);
    g[k][2] = (u[k] - u0[k]) / dz;
    z[k] = 0;
    kin[k].accel = da;
    mc.type->output(&mc, &mu, &in, z, u, NULL, NULL);
    g[k][3] = -(u[k] - u0[k]) / da; /* U = ... - ka a */
    kin[k].accel = 0;
  }
  double zd[3];
  kin[1].gap = mu.S0 + de;
  mc.type->deriv(&mc, &mu, &in, z, zd);
  check_abs("(a) coil 2: integrator state frozen (derivative, m)", zd[1], 0, 0);
  check_abs("(a) coil 2: ki (V/(m s))", g[1][2], 0, 0);
  for (int k = 0; k < 3; k++) {
    mgCoilModel cm;
    mu.type->coil_model(&mu, k, &cm);
    double m = cm.F0 / 9.81, a1 = -cm.F_s / m, a2 = -cm.F_i / m;
    double b = 1 / ((1 + cm.R * cm.Ge) * cm.L), r = cm.R * b, c = cm.psi_s / cm.L;
    double kp = g[k][0], kd = g[k][1], ki = g[k][2], ka = g[k][3];
    int n = k == 1 ? 3 : 4;
    double worst = 0;
    const double sv[5] = {-0.31 * w, 0.27 * w, 1.13 * w, 2.9 * w, 7.3 * w};
    for (int q = 0; q < 5; q++) {
      /* x = [e, e', dI, int e]: e'' = a1 e + a2 dI, dI' = b dU - r dI - c e',
       * dU = kp e + kd e' + ki int e + ka e'' (the measured a = -e'') */
      double A[16] = {0, 1, 0, 0,
                      a1, 0, a2, 0,
                      b * (kp + ka * a1), b * kd - c, b * ka * a2 - r, b * ki,
                      1, 0, 0, 0};
      double M[16];
      for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) M[i * n + j] = (i == j ? sv[q] : 0) - A[i * 4 + j];
      double ref = pow(sv[q] + w, n);
      worst = fmax(worst, fabs(det(n, M) / ref - 1));
    }
    char wh[160];
    snprintf(wh, sizeof wh, "(a) coil %d: det(sI - A) / (s + omega)^%d - 1, worst of 5 s", k + 1, n);
    check_abs(wh, worst, 0, 1e-9);
  }
  mg_controller_unit_release(&mc);
}

static void test_mpc(void) {
  mgMagnetUnit mu;
  mgControllerUnit mc;
  char msg[256];
  if (!check_true("(b) bow magnet unit", bow_unit(&mu) == 0)) return;
  if (!check_true("(b) mpc with no_integral 2", ctrl_unit("mpc", &mu, 2, 0, &mc, msg, sizeof msg) == 0)) {
    printf("  %s\n", msg);
    return;
  }
  const mgCtrlMpcData* md = mc.data;
  for (int k = 0; k < 3; k++) {
    char wh[120];
    snprintf(wh, sizeof wh, "(b) coil %d: disturbance states", k + 1);
    check_int(wh, md->mpc[k]->nd, k == 1 ? 0 : 1);
    snprintf(wh, sizeof wh, "(b) coil %d: measured outputs", k + 1);
    check_int(wh, md->mpc[k]->ny, k == 1 ? 1 : 2);
  }
  mg_controller_unit_release(&mc);
}

static void test_errors(void) {
  mgMagnetUnit mu;
  mgControllerUnit mc;
  char msg[256];
  if (bow_unit(&mu)) return;
  const char* types[2] = {"pid", "mpc"};
  const double bad[3] = {4, 1.5, -1};
  for (int t = 0; t < 2; t++)
    for (int i = 0; i < 3; i++) {
      int r = ctrl_unit(types[t], &mu, bad[i], 0, &mc, msg, sizeof msg);
      mg_controller_unit_release(&mc);
      char wh[400];
      snprintf(wh, sizeof wh, "(c) %s: no_integral %g rejected (%.200s)", types[t], bad[i],
               r ? msg : "accepted");
      check_true(wh, r != 0);
    }
}

int main(void) {
  test_pid();
  test_mpc();
  test_errors();
  return mg_check_done();
}
