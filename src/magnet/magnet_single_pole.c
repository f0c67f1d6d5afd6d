/* Single-pole EMS magnet with gap controller (seed 004 §29.6.2, eq. 29.1):
 *   F = kappa (I/S)^2,  L = 2 kappa / S,
 *   L dI/dt = -R I + (L I / S) dS/dt + U,
 *   U = U0 + Us dS + Uv dS/dt + Uis int(dS) dt - Ua Z'',  |U| <= Umax,
 * with dS = S - S0 and Z'' the acceleration of the magnet along its axis.
 * One unit may have several points; each point is an independent magnet with
 * its own current and gap integral (states: I, int dS per point). */
#include <math.h>
#include <stdio.h>

#include "maglev/magnet.h"

enum { P_KAPPA, P_R, P_U0, P_US, P_UV, P_UIS, P_UA, P_UMAX, P_MASS, P_I0, NP };

static const mgMagnetParam params[NP] = {
    [P_KAPPA] = {"kappa", "N m^2/A^2", 0, MG_PARAM_REQUIRED | MG_PARAM_POSITIVE,
                 "magnet constant, F = kappa (I/S)^2"},
    [P_R] = {"R", "Ohm", 0, MG_PARAM_REQUIRED | MG_PARAM_NONNEG, "coil resistance"},
    [P_U0] = {"U0", "V", NAN, 0, "stationary voltage (default: nominal R I0)"},
    [P_US] = {"Us", "V/m", 0, 0, "gap (proportional) control factor"},
    [P_UV] = {"Uv", "V s/m", 0, 0, "gap velocity (differential) control factor"},
    [P_UIS] = {"Uis", "V/(m s)", 0, 0, "integral control factor"},
    [P_UA] = {"Ua", "V s^2/m", 0, 0, "acceleration control factor"},
    [P_UMAX] = {"Umax", "V", INFINITY, MG_PARAM_POSITIVE, "maximum voltage magnitude"},
    [P_MASS] = {"mass", "kg", NAN, MG_PARAM_POSITIVE,
                "mass carried by the magnet for the stability estimates (default F0/g)"},
    [P_I0] = {"I_init", "A", NAN, 0, "initial current (default: nominal I0)"},
};

static double nominal_current(const mgSpecMagnet* m) {
  return m->S0 * sqrt(m->F0 / m->param[P_KAPPA]);
}

static double stationary_voltage(const mgSpecMagnet* m) {
  return isnan(m->param[P_U0]) ? m->param[P_R] * nominal_current(m) : m->param[P_U0];
}

static int validate(const mgSpecMagnet* m, int* bad, char* msg, size_t n) {
  *bad = -1;
  if (!(m->F0 > 0)) {
    snprintf(msg, n, "single_pole magnet needs F0 > 0 (got %g)", m->F0);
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
  return k % 2 == 0 ? "current" : "gap_integral";
}

static void init(const mgSpecMagnet* m, double* z) {
  double i0 = isnan(m->param[P_I0]) ? nominal_current(m) : m->param[P_I0];
  for (int i = 0; i < m->npoint; i++) {
    z[2 * i] = i0;
    z[2 * i + 1] = 0;
  }
}

static int force(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                 double* fa, double* fl) {
  (void)t;
  for (int i = 0; i < m->npoint; i++) {
    double s = kin[i].gap, cur = z[2 * i];
    if (!(s > 0)) return 1; /* gap closed: recoverable (solver retries smaller step) */
    fa[i] = m->param[P_KAPPA] * (cur / s) * (cur / s);
    fl[i] = 0;
  }
  return 0;
}

/* voltage components: [U0, Us dS, Uv dS', Uis int, -Ua Z''] and the clamped total */
static double voltage(const mgSpecMagnet* m, const mgMagnetKin* k, const double* zi, double* comp) {
  double c[5] = {stationary_voltage(m), m->param[P_US] * (k->gap - m->S0),
                 m->param[P_UV] * k->gapdot, m->param[P_UIS] * zi[1], -m->param[P_UA] * k->accel};
  double u = c[0] + c[1] + c[2] + c[3] + c[4];
  double umax = m->param[P_UMAX];
  if (u > umax) u = umax;
  if (u < -umax) u = -umax;
  if (comp)
    for (int j = 0; j < 5; j++) comp[j] = c[j];
  return u;
}

static int deriv(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                 double* zdot) {
  (void)t;
  for (int i = 0; i < m->npoint; i++) {
    const mgMagnetKin* k = &kin[i];
    double s = k->gap, cur = z[2 * i];
    if (!(s > 0)) return 1;
    double L = 2 * m->param[P_KAPPA] / s;
    double u = voltage(m, k, &z[2 * i], NULL);
    zdot[2 * i] = (-m->param[P_R] * cur + L * cur / s * k->gapdot + u) / L;
    zdot[2 * i + 1] = s - m->S0;
  }
  return 0;
}

static const mgMagnetChannel channels_list[] = {
    {"current", "A"},   {"voltage", "V"},    {"voltage_s", "V"},      {"voltage_v", "V"},
    {"voltage_is", "V"}, {"voltage_a", "V"}, {"gap_integral", "m s"},
};
#define NCH ((int)(sizeof(channels_list) / sizeof(channels_list[0])))

/* channels of the first point of the unit (single-point units are the rule) */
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
}

const mgMagnetType mg_magnet_single_pole = {
    .name = "single_pole",
    .doc = "single-pole EMS magnet with PD/PID + acceleration gap control (seed 004 §29.6.2)",
    .nparam = NP,
    .param = params,
    .min_points = 1,
    .max_points = 1,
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
