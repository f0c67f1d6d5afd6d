/* Superconducting hybrid magnet module (seed 001 §2.2, eqs 20-24): an iron
 * core with a superconducting (SC) coil of N_SC turns carrying the constant
 * current I_SC and normal (trim) coils of N_n turns carrying the trim current
 * i. Each force point is one module of n_m magnets driven by one supply:
 *   f = mu0 A_m n_m (N_SC I_SC + N_n i)^2 / (4 h^2)                       (23)
 *   u = R_c i + (mu0 A_m N_n^2 / (2h)) di/dt
 *             - (mu0 A_m N_n (N_SC I_SC + N_n i) / (2h^2)) dh/dt           (24)
 * Eq. (24) is the voltage balance (22) u = R_c i + N_n d(B_m A_m)/dt of ONE
 * magnet (B_m of eq. 21); R_c and u are per magnet, so the n_m magnets of a
 * module in series see n_m u and n_m R_c and di/dt does not depend on n_m
 * (only the force, eq. 23, scales with n_m). The seed's "R_{c,j}" in eq. (24)
 * is read as R_c i_j.
 * Control law (seed 001 Part II's preview controller is not given; a
 * PD + I + acceleration law like seed 004 §29.6.2, docs/assumptions.md):
 *   u = U0 + Us dh + Uv dh/dt + Uis int(dh) dt - Ua Z'',  |u| <= Umax,
 * dh = h - S0, Z'' the acceleration along the axis (towards the rail).
 * Nominal point: the trim current i_nom carries F0 at h = S0,
 *   N_SC I_SC + N_n i_nom = 2 S0 sqrt(F0 / (mu0 A_m n_m));
 * without I_SC given, I_SC is chosen so that i_nom = 0. U0 defaults to
 * R_c i_nom. The canted axis (angle beta of seed 001) is applied by the
 * loader. States per point: i (A), int dh dt (m s). */
#include <math.h>
#include <stdio.h>

#include "maglev/magnet.h"

#define MG_PI 3.14159265358979323846

enum {
  P_MU0,
  P_AM,
  P_NM,
  P_NSC,
  P_NN,
  P_ISC,
  P_RC,
  P_U0,
  P_US,
  P_UV,
  P_UIS,
  P_UA,
  P_UMAX,
  P_IINIT,
  NP
};

static const mgMagnetParam params[NP] = {
    [P_MU0] = {"mu0", "H/m", 4e-7 * MG_PI, MG_PARAM_POSITIVE, "permeability of vacuum"},
    [P_AM] = {"Am", "m^2", 0, MG_PARAM_REQUIRED | MG_PARAM_POSITIVE, "face area of each pole"},
    [P_NM] = {"nm", "", 1, MG_PARAM_POSITIVE, "number of magnets in the module"},
    [P_NSC] = {"Nsc", "", 0, MG_PARAM_REQUIRED | MG_PARAM_POSITIVE, "turns of the SC coil"},
    [P_NN] = {"Nn", "", 0, MG_PARAM_REQUIRED | MG_PARAM_POSITIVE, "turns of the normal coils"},
    [P_ISC] = {"Isc", "A", NAN, 0, "SC current (default: carries F0 at S0 with zero trim current)"},
    [P_RC] = {"Rc", "Ohm", 0, MG_PARAM_REQUIRED | MG_PARAM_NONNEG,
              "resistance of the normal coils of one magnet"},
    [P_U0] = {"U0", "V", NAN, 0, "stationary voltage (default: Rc i_nom)"},
    [P_US] = {"Us", "V/m", 0, 0, "gap (proportional) control factor"},
    [P_UV] = {"Uv", "V s/m", 0, 0, "gap velocity (differential) control factor"},
    [P_UIS] = {"Uis", "V/(m s)", 0, 0, "integral control factor"},
    [P_UA] = {"Ua", "V s^2/m", 0, 0, "acceleration control factor"},
    [P_UMAX] = {"Umax", "V", INFINITY, MG_PARAM_POSITIVE, "maximum voltage magnitude (per magnet)"},
    [P_IINIT] = {"i_init", "A", NAN, 0, "initial trim current (default: nominal i_nom)"},
};

/* ampere-turns carrying F0 at S0 (eq. 23 solved for N_SC I_SC + N_n i) */
static double mmf_nominal(const mgSpecMagnet* m) {
  return 2 * m->S0 * sqrt(m->F0 / (m->param[P_MU0] * m->param[P_AM] * m->param[P_NM]));
}

/* SC current: parameter, or the value giving zero nominal trim current */
static double sc_current(const mgSpecMagnet* m) {
  return isnan(m->param[P_ISC]) ? mmf_nominal(m) / m->param[P_NSC] : m->param[P_ISC];
}

/* nominal trim current i_nom */
static double trim_nominal(const mgSpecMagnet* m) {
  return (mmf_nominal(m) - m->param[P_NSC] * sc_current(m)) / m->param[P_NN];
}

static double stationary_voltage(const mgSpecMagnet* m) {
  return isnan(m->param[P_U0]) ? m->param[P_RC] * trim_nominal(m) : m->param[P_U0];
}

static int validate(const mgSpecMagnet* m, int* bad, char* msg, size_t n) {
  *bad = -1;
  if (!(m->F0 > 0) || !(m->S0 > 0)) {
    snprintf(msg, n, "sc_hybrid magnet needs F0 > 0 and S0 > 0 (got F0 = %g, S0 = %g)", m->F0,
             m->S0);
    return -1;
  }
  double u0 = stationary_voltage(m);
  if (!(m->param[P_UMAX] > fabs(u0))) {
    *bad = P_UMAX;
    snprintf(msg, n, "voltage limit %g V must exceed |U0| = %g V", m->param[P_UMAX], fabs(u0));
    return -1;
  }
  return 0;
}

static int nstate(const mgSpecMagnet* m) { return 2 * m->npoint; }

static const char* state_name(const mgSpecMagnet* m, int k) {
  (void)m;
  return k % 2 == 0 ? "trim_current" : "gap_integral";
}

static void init(const mgSpecMagnet* m, double* z) {
  double i = isnan(m->param[P_IINIT]) ? trim_nominal(m) : m->param[P_IINIT];
  for (int p = 0; p < m->npoint; p++) {
    z[2 * p] = i;
    z[2 * p + 1] = 0;
  }
}

static int force(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                 double* fa, double* fl) {
  (void)t;
  double nisc = m->param[P_NSC] * sc_current(m);
  for (int p = 0; p < m->npoint; p++) {
    double h = kin[p].gap;
    if (!(h > 0)) return 1; /* gap closed: recoverable */
    double mmf = nisc + m->param[P_NN] * z[2 * p];
    /* seed 001 eq. (23) */
    fa[p] = m->param[P_MU0] * m->param[P_AM] * m->param[P_NM] * mmf * mmf / (4 * h * h);
    fl[p] = 0;
  }
  return 0;
}

/* voltage components [U0, Us dh, Uv h', Uis int, -Ua Z''] and the clamped total */
static double voltage(const mgSpecMagnet* m, const mgMagnetKin* k, const double* zp, double* comp) {
  double c[5] = {stationary_voltage(m), m->param[P_US] * (k->gap - m->S0),
                 m->param[P_UV] * k->gapdot, m->param[P_UIS] * zp[1], -m->param[P_UA] * k->accel};
  double u = c[0] + c[1] + c[2] + c[3] + c[4], umax = m->param[P_UMAX];
  if (u > umax) u = umax;
  if (u < -umax) u = -umax;
  if (comp)
    for (int j = 0; j < 5; j++) comp[j] = c[j];
  return u;
}

static int deriv(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                 double* zdot) {
  (void)t;
  double mu0 = m->param[P_MU0], am = m->param[P_AM], nn = m->param[P_NN];
  double nisc = m->param[P_NSC] * sc_current(m);
  for (int p = 0; p < m->npoint; p++) {
    const mgMagnetKin* k = &kin[p];
    double h = k->gap, i = z[2 * p];
    if (!(h > 0)) return 1;
    /* seed 001 eq. (24) solved for di/dt */
    double lself = mu0 * am * nn * nn / (2 * h);
    double cmot = mu0 * am * nn * (nisc + nn * i) / (2 * h * h);
    double u = voltage(m, k, &z[2 * p], NULL);
    zdot[2 * p] = (u - m->param[P_RC] * i + cmot * k->gapdot) / lself;
    zdot[2 * p + 1] = h - m->S0;
  }
  return 0;
}

static const mgMagnetChannel channels_list[] = {
    {"trim_current", "A"}, {"voltage", "V"},   {"voltage_s", "V"},      {"voltage_v", "V"},
    {"voltage_is", "V"},   {"voltage_a", "V"}, {"gap_integral", "m s"}, {"sc_current", "A"},
};
#define NCH ((int)(sizeof(channels_list) / sizeof(channels_list[0])))

/* channels of the first module of the unit */
static void channels(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                     double* out) {
  (void)t;
  double c[5];
  out[0] = z[0];
  out[1] = voltage(m, &kin[0], z, c);
  out[2] = c[1];
  out[3] = c[2];
  out[4] = c[3];
  out[5] = c[4];
  out[6] = z[1];
  out[7] = sc_current(m);
}

const mgMagnetType mg_magnet_sc_hybrid = {
    .name = "sc_hybrid",
    .doc = "superconducting hybrid magnet modules with trim-current control (seed 001 §2.2)",
    .nparam = NP,
    .param = params,
    .min_points = 1,
    .max_points = 64,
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
