/* Linearised EMS magnet group with shared control current, feedback control
 * and state observer (seed 000 §2.1-2.2, eqs 1-7 and 24-30).
 *
 * A unit is a group of np magnets (force points, normally the two adjacent
 * magnets of seed 000 sharing one control current) with ONE fluctuating
 * current Di and ONE controller. States (1 + 2 np):
 *   z[0]        = Di          (A)   fluctuating control current, eq. (5)
 *   z[1 + 2r]   = Dh^_r       (m)   observer estimate of the gap deviation, eq. (29)
 *   z[2 + 2r]   = Dh^'_r      (m/s) observer estimate of its rate, eq. (29)
 *
 * Forces per point r, with Dh_r = S_r - S0, G0 = F0, h0 = S0:
 *   fa_r = F0 + ki Di - kh Dh_r                                  eqs (2)-(4)
 *   ki = mu0 A0 N0^2 i0 / (2 h0^2),  kh = mu0 A0 N0^2 i0^2 / (2 h0^3) = 2 F0 / h0
 *   fl_r = -ke shift_r,  ke = 2 G0 / (pi d0)                     eq. (7)
 * fa is the attraction towards the rail (along the axis); a larger gap lowers
 * it: dF/dh = -2F/h = -kh from eq. (1), hence the minus sign.
 *
 * Current (eq. (5) with the observer estimate in place of the true gap rate,
 * as the seed does in eq. (26)):
 *   dDi/dt = (i0/h0) mean(Dh^') - (R0/L0) Di + DU / L0,  L0 = mu0 N0^2 A0 / (2 h0)  (6)
 *   DU = kd mean(Dh^) + kv mean(Dh^') - ka mean(accel)                   cf. (24)
 * Sign convention: seed 000 writes eq. (24) as DU = -ka y'' - kv Dh' - kd Dh
 * with y, h positive away from the rail (h = N1 Y - U, eq. 30). Taken
 * literally with positive gains and the Di, Dh of eqs (4)-(5), that law is
 * destabilising (a growing gap would lower the current); the stabilising law
 * is its negative, i.e. the seed's gains are of the opposite polarity. Here
 * accel is the measured acceleration along OUR axis (towards the rail) =
 * -y'' of the seed, so DU = -(seed eq. 24 with y'' = -accel): positive ka, kv,
 * kd stabilise (docs/assumptions.md). DU is clamped to |DU| <= dUmax.
 *
 * Observer (eq. (29) per point, written out as eq. (30)):
 *   dDh^/dt  = Dh^' + L1 (Dh - Dh^)
 *   dDh^'/dt = S''_meas + L2 (Dh - Dh^),   S''_meas = track_acc - accel
 * which is the seed's N1 Y'' - U'' (eq. 30) in our convention S = S0 - disp +
 * track: Dh is the measured gap, S''_meas the measured gap acceleration
 * (sensor pair of rail accelerometer and magnet accelerometer). The estimation
 * error obeys e'' + L1 e' + L2 e = 0.
 *
 * Map to seed 000 eqs (25)-(30): eq. (25) dDI = D Y'' + G DI + J DH^' + O DH^
 * is the assembled form of our current equation (row p: G = -R0/L0, the
 * acceleration row D = ka/L0 on the mean accel (seed: -ka/L0 on y''), J =
 * (i0/h0 + kv/L0)/np and O = kd/L0/np on each point's estimates; seed eq. 26
 * has (i0/h0 - kv/L0) and -kd/L0 in its polarity); eqs (27)-(28) are the gap
 * model (double integrator driven by the measured gap acceleration, output
 * the measured gap) that the observer (29) copies with the gains L1 = L_ob1,
 * L2 = L_ob2 (scalar per point here); eq. (30) is (29) with Dh = N1 Y - U and
 * the gap acceleration N1 Y'' - U'', i.e. our kin.gap - S0 and
 * track_acc - accel. The multibody layer assembles the N1 (point kinematics). */
#include <math.h>
#include <stdio.h>

#include "maglev/magnet.h"

#define MG_PI 3.14159265358979323846

enum { P_MU0, P_A0, P_N0, P_R0, P_I0, P_KA, P_KV, P_KD, P_L1, P_L2, P_D0, P_GUIDE, P_DUMAX, NP };

static const mgMagnetParam params[NP] = {
    [P_MU0] = {"mu0", "H/m", 4e-7 * MG_PI, MG_PARAM_POSITIVE, "permeability of vacuum"},
    [P_A0] = {"A0", "m^2", 0, MG_PARAM_REQUIRED | MG_PARAM_POSITIVE, "pole face area"},
    [P_N0] = {"N0", "", 0, MG_PARAM_REQUIRED | MG_PARAM_POSITIVE, "number of coil turns"},
    [P_R0] = {"R0", "Ohm", 0, MG_PARAM_REQUIRED | MG_PARAM_NONNEG, "coil resistance"},
    [P_I0] = {"i0", "A", NAN, MG_PARAM_POSITIVE,
              "nominal current (default from eq. 3 with G0 = F0, h0 = S0)"},
    [P_KA] = {"ka", "V s^2/m", 0, 0, "acceleration feedback gain (eq. 24)"},
    [P_KV] = {"kv", "V s/m", 0, 0, "gap velocity feedback gain (eq. 24)"},
    [P_KD] = {"kd", "V/m", 0, 0, "gap feedback gain (eq. 24)"},
    [P_L1] = {"L1", "1/s", 0, MG_PARAM_NONNEG, "observer gain on the gap (eq. 29)"},
    [P_L2] = {"L2", "1/s^2", 0, MG_PARAM_NONNEG, "observer gain on the gap rate (eq. 29)"},
    [P_D0] = {"d0", "m", 0, MG_PARAM_NONNEG,
              "magnet width for ke = 2 G0/(pi d0), 0: no guide force"},
    [P_GUIDE] = {"guide", "", 1, MG_PARAM_NONNEG, "1: lateral guide force of eq. 7 (needs d0 > 0)"},
    [P_DUMAX] = {"dUmax", "V", INFINITY, MG_PARAM_POSITIVE,
                 "limit of the fluctuating voltage |DU|"},
};

/* mu0 A0 N0^2 (H m) */
static double c0(const mgSpecMagnet* m) {
  return m->param[P_MU0] * m->param[P_A0] * m->param[P_N0] * m->param[P_N0];
}

/* eq. (3): G0 = mu0 A0 N0^2 i0^2 / (4 h0^2) solved for i0 with G0 = F0 */
static double nominal_current(const mgSpecMagnet* m) {
  if (!isnan(m->param[P_I0])) return m->param[P_I0];
  return 2 * m->S0 * sqrt(m->F0 / c0(m));
}

/* eq. (4): ki = mu0 A0 N0^2 i0 / (2 h0^2) */
static double coef_ki(const mgSpecMagnet* m) {
  return c0(m) * nominal_current(m) / (2 * m->S0 * m->S0);
}

/* eq. (4): kh = mu0 A0 N0^2 i0^2 / (2 h0^3) */
static double coef_kh(const mgSpecMagnet* m) {
  double i0 = nominal_current(m);
  return c0(m) * i0 * i0 / (2 * m->S0 * m->S0 * m->S0);
}

/* eq. (6): L0 = mu0 N0^2 A0 / (2 h0) */
static double coef_L0(const mgSpecMagnet* m) { return c0(m) / (2 * m->S0); }

/* eq. (7): ke = 2 G0 / (pi d0), 0 when disabled */
static double coef_ke(const mgSpecMagnet* m) {
  if (!(m->param[P_D0] > 0) || m->param[P_GUIDE] == 0) return 0;
  return 2 * m->F0 / (MG_PI * m->param[P_D0]);
}

static int validate(const mgSpecMagnet* m, int* bad, char* msg, size_t n) {
  *bad = -1;
  if (!(m->F0 > 0) || !(m->S0 > 0)) {
    snprintf(msg, n, "linear_ems magnet needs F0 > 0 and S0 > 0 (got F0 = %g, S0 = %g)", m->F0,
             m->S0);
    return -1;
  }
  if (m->param[P_GUIDE] != 0 && m->param[P_GUIDE] != 1) {
    *bad = P_GUIDE;
    snprintf(msg, n, "guide must be 0 or 1 (got %g)", m->param[P_GUIDE]);
    return -1;
  }
  if (!isnan(m->param[P_I0])) {
    /* eq. (3) consistency: the given i0 must carry F0 at S0 within 1 % */
    double i0 = m->param[P_I0], g0 = c0(m) * i0 * i0 / (4 * m->S0 * m->S0);
    if (fabs(g0 - m->F0) > 1e-2 * m->F0) {
      *bad = P_I0;
      snprintf(msg, n,
               "i0 = %g A gives G0 = %g N by eq. 3 but F0 = %g N (omit i0 to derive it from F0)",
               i0, g0, m->F0);
      return -1;
    }
  }
  return 0;
}

static int nstate(const mgSpecMagnet* m) { return 1 + 2 * m->npoint; }

static const char* state_name(const mgSpecMagnet* m, int k) {
  (void)m;
  if (k == 0) return "dcurrent";
  return (k - 1) % 2 == 0 ? "gap_est" : "gaprate_est";
}

static void init(const mgSpecMagnet* m, double* z) {
  for (int k = 0; k < 1 + 2 * m->npoint; k++) z[k] = 0;
}

static int force(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                 double* fa, double* fl) {
  (void)t;
  double ki = coef_ki(m), kh = coef_kh(m), ke = coef_ke(m);
  for (int r = 0; r < m->npoint; r++) {
    if (!(kin[r].gap > 0)) return 1; /* gap closed: recoverable */
    /* seed 000 eq. (4): F = G0 + ki Di - kh Dh */
    fa[r] = m->F0 + ki * z[0] - kh * (kin[r].gap - m->S0);
    /* seed 000 eq. (7): lateral guide force */
    fl[r] = -ke * kin[r].shift;
  }
  return 0;
}

/* fluctuating voltage and its components [ka, kv, kd terms] (comp may be NULL) */
static double voltage(const mgSpecMagnet* m, const mgMagnetKin* kin, const double* z,
                      double* comp) {
  double h = 0, hd = 0, acc = 0;
  for (int r = 0; r < m->npoint; r++) {
    h += z[1 + 2 * r];
    hd += z[2 + 2 * r];
    acc += kin[r].accel;
  }
  h /= m->npoint;
  hd /= m->npoint;
  acc /= m->npoint;
  /* seed 000 eq. (24) in our sign convention (see the file comment) */
  double c[3] = {-m->param[P_KA] * acc, m->param[P_KV] * hd, m->param[P_KD] * h};
  double du = c[0] + c[1] + c[2], lim = m->param[P_DUMAX];
  if (du > lim) du = lim;
  if (du < -lim) du = -lim;
  if (comp)
    for (int j = 0; j < 3; j++) comp[j] = c[j];
  return du;
}

static int deriv(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                 double* zdot) {
  (void)t;
  double i0 = nominal_current(m), L0 = coef_L0(m), hd = 0;
  for (int r = 0; r < m->npoint; r++) {
    if (!(kin[r].gap > 0)) return 1;
    hd += z[2 + 2 * r];
  }
  hd /= m->npoint;
  /* seed 000 eqs (5), (26): current with the observed mean gap rate */
  zdot[0] = i0 / m->S0 * hd - m->param[P_R0] / L0 * z[0] + voltage(m, kin, z, NULL) / L0;
  /* seed 000 eqs (29), (30): observer per point */
  for (int r = 0; r < m->npoint; r++) {
    double e = (kin[r].gap - m->S0) - z[1 + 2 * r];
    zdot[1 + 2 * r] = z[2 + 2 * r] + m->param[P_L1] * e;
    zdot[2 + 2 * r] = (kin[r].track_acc - kin[r].accel) + m->param[P_L2] * e;
  }
  return 0;
}

static const mgMagnetChannel channels_list[] = {
    {"current", "A"},   {"dcurrent", "A"},  {"voltage", "V"}, {"voltage_a", "V"},
    {"voltage_v", "V"}, {"voltage_d", "V"}, {"gap_est", "m"}, {"gaprate_est", "m/s"},
};
#define NCH ((int)(sizeof(channels_list) / sizeof(channels_list[0])))

/* channels of the unit: total current i0 + Di, DU and its terms, mean estimates */
static void channels(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                     double* out) {
  (void)t;
  double c[3], h = 0, hd = 0;
  for (int r = 0; r < m->npoint; r++) {
    h += z[1 + 2 * r];
    hd += z[2 + 2 * r];
  }
  out[0] = nominal_current(m) + z[0];
  out[1] = z[0];
  out[2] = voltage(m, kin, z, c);
  out[3] = c[0];
  out[4] = c[1];
  out[5] = c[2];
  out[6] = h / m->npoint;
  out[7] = hd / m->npoint;
}

const mgMagnetType mg_magnet_linear_ems = {
    .name = "linear_ems",
    .doc = "linearised EMS magnet group with shared current, feedback and observer (seed 000 §2)",
    .nparam = NP,
    .param = params,
    .min_points = 1,
    .max_points = 8,
    .has_lateral = 1,
    .uses_accel = 1,
    .validate = validate,
    .nstate = nstate,
    .state_name = state_name,
    .init = init,
    .force = force,
    .deriv = deriv,
    .nchannel = NCH,
    .channel = channels_list,
    .channels = channels,
};
