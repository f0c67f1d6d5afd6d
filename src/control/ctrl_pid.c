/* PID + acceleration gap control per coil (half magnet), continuous, the
 * baseline of the TR08 MPC (seed 003):
 *   U_k = u0_k + kp e + kd e' + ki int(e) dt - ka a,   u_min <= U_k <= u_max,
 * e = s - S0 and e' at coil k's gap measurement unit (mgMagnetType.sensor_point),
 * a its measured acceleration (up is positive, towards the stator: a = -s''
 * on a rigid guideway). Gains not given (NaN) are placed from the magnet's
 * small-signal coil model (mgMagnetType.coil_model) with the mass F0/g_ref
 * so that the linear closed loop has the fourfold pole -omega:
 *   with a1 = -F_s/m, a2 = -F_i/m, b = 1/((1 + R Ge) L), r = R b, c = psi_s/L,
 *   det = s^4 + (r - b a2 ka) s^3 + (a2 c - a1 - a2 b kd) s^2 - (a1 r + a2 b kp) s - a2 b ki
 *       = (s + omega)^4
 * (derivation: docs/tr08-validation.md §3). State per coil: int e dt (m s).
 * A unit with more coils than its magnet body has rigid-body DOF (the bow
 * magnet: 3 coil groups on z and pitch) must leave one coil without integral
 * action (`no_integral`), else the integrators drift against each other
 * along the forces that move no DOF (docs/tr08-validation.md §6); that
 * coil's gains place the threefold pole -omega of
 *   s^3 + (r - b a2 ka) s^2 + (a2 c - a1 - a2 b kd) s - (a1 r + a2 b kp) = (s + omega)^3. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "maglev/control.h"

enum { P_KP, P_KD, P_KI, P_KA, P_OMEGA, P_UMAX, P_UMIN, P_GREF, P_NOINT, NP };

static const mgMagnetParam params[NP] = {
    [P_KP] = {"kp", "V/m", NAN, 0, "gap gain (default: pole placement)"},
    [P_KD] = {"kd", "V s/m", NAN, 0, "gap-rate gain (default: pole placement)"},
    [P_KI] = {"ki", "V/(m s)", NAN, 0, "integral gain (default: pole placement)"},
    [P_KA] = {"ka", "V s^2/m", NAN, 0, "acceleration gain (default: pole placement)"},
    [P_OMEGA] = {"omega", "rad/s", 50, MG_PARAM_POSITIVE, "closed-loop pole of the placement"},
    [P_UMAX] = {"u_max", "V", 440, 0, "upper voltage bound"},
    [P_UMIN] = {"u_min", "V", -440, 0, "lower voltage bound"},
    [P_GREF] = {"g_ref", "m/s^2", 9.81, MG_PARAM_POSITIVE, "gravity for the model mass F0/g"},
    [P_NOINT] = {"no_integral", "", 0, MG_PARAM_NONNEG,
                 "coil (1-based) without integral action (ki = 0), 0: none"},
};

#define MAXCOIL 4
/* constants per coil k: [u0, kp, kd, ki, ka] at 5 k */
enum { C_U0, C_KP, C_KD, C_KI, C_KA, C_N };

static int compile(mgControllerUnit* c, const mgMagnetUnit* mag, int* bad, char* msg, size_t n) {
  const double* p = c->param;
  *bad = -1;
  if (mag->ncoil < 1 || mag->ncoil > MAXCOIL) {
    snprintf(msg, n, "pid drives 1..%d coils, magnet %s has %d", MAXCOIL, mag->type->name,
             mag->ncoil);
    return -1;
  }
  if (!(p[P_UMAX] > p[P_UMIN])) {
    *bad = P_UMAX;
    snprintf(msg, n, "u_max must exceed u_min");
    return -1;
  }
  int noint = (int)p[P_NOINT];
  if (noint != p[P_NOINT] || noint < 0 || noint > mag->ncoil) {
    *bad = P_NOINT;
    snprintf(msg, n, "no_integral must be a coil number 1..%d or 0, got %g", mag->ncoil,
             p[P_NOINT]);
    return -1;
  }
  int place = isnan(p[P_KP]) || isnan(p[P_KD]) || isnan(p[P_KI]) || isnan(p[P_KA]);
  for (int k = 0; k < mag->ncoil; k++) {
    double* cs = &c->cst[C_N * k];
    mgCoilModel cm;
    memset(&cm, 0, sizeof cm);
    cm.u0 = mag->u_nom;
    if (mag->type->coil_model && mag->type->coil_model(mag, k, &cm) != 0) {
      snprintf(msg, n, "coil %d: small-signal model failed", k + 1);
      return -1;
    }
    if (place && !mag->type->coil_model) {
      snprintf(msg, n, "pid: give kp, kd, ki and ka (magnet %s has no coil model to place "
               "them)", mag->type->name);
      return -1;
    }
    cs[C_U0] = cm.u0;
    if (!(cm.u0 > p[P_UMIN] && cm.u0 < p[P_UMAX])) {
      *bad = P_UMAX;
      snprintf(msg, n, "coil %d: nominal voltage %g V outside [u_min, u_max]", k + 1, cm.u0);
      return -1;
    }
    double kp = p[P_KP], kd = p[P_KD], ki = p[P_KI], ka = p[P_KA];
    if (place) {
      double m = cm.F0 / p[P_GREF], w = p[P_OMEGA];
      double a1 = -cm.F_s / m, a2 = -cm.F_i / m, b = 1 / ((1 + cm.R * cm.Ge) * cm.L);
      double r = cm.R * b, cc = cm.psi_s / cm.L, ab = a2 * b;
      if (!(m > 0) || !(ab != 0) || !isfinite(ab)) {
        snprintf(msg, n, "coil %d: degenerate coil model for the pole placement", k + 1);
        return -1;
      }
      if (k + 1 == noint) { /* coefficients of (s + w)^3 (file comment) */
        if (isnan(ka)) ka = (r - 3 * w) / ab;
        if (isnan(kd)) kd = (a2 * cc - a1 - 3 * w * w) / ab;
        if (isnan(kp)) kp = (-a1 * r - w * w * w) / ab;
      } else { /* coefficients of (s + w)^4 (file comment) */
        if (isnan(ka)) ka = (r - 4 * w) / ab;
        if (isnan(kd)) kd = (a2 * cc - a1 - 6 * w * w) / ab;
        if (isnan(kp)) kp = (-a1 * r - 4 * w * w * w) / ab;
        if (isnan(ki)) ki = -w * w * w * w / ab;
      }
    }
    if (k + 1 == noint) ki = 0;
    cs[C_KP] = kp, cs[C_KD] = kd, cs[C_KI] = ki, cs[C_KA] = ka;
  }
  return 0;
}

static int nstate(const mgControllerUnit* c, const mgMagnetUnit* mag) {
  (void)c;
  return mag->ncoil;
}

static const char* state_name(const mgControllerUnit* c, const mgMagnetUnit* mag, int k) {
  (void)c, (void)mag, (void)k;
  return "gap_integral";
}

static void init(const mgControllerUnit* c, const mgMagnetUnit* mag, double* z) {
  (void)c;
  for (int k = 0; k < mag->ncoil; k++) z[k] = 0;
}

static double voltage(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                      const double* z, int k) {
  const double* cs = &c->cst[C_N * k];
  const mgMagnetKin* g = &in->kin[mg_magnet_sensor_point(mag, k)];
  double u = cs[C_U0] + cs[C_KP] * (g->gap - mag->S0) + cs[C_KD] * g->gapdot + cs[C_KI] * z[k] -
             cs[C_KA] * g->accel;
  if (u > c->param[P_UMAX]) u = c->param[P_UMAX];
  if (u < c->param[P_UMIN]) u = c->param[P_UMIN];
  return u;
}

static int output(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                  const double* z, double* u, double* rate, double* comp) {
  (void)rate, (void)comp;
  for (int k = 0; k < mag->ncoil; k++) u[k] = voltage(c, mag, in, z, k);
  return 0;
}

static int deriv(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                 const double* z, double* zdot) {
  (void)z;
  for (int k = 0; k < mag->ncoil; k++)
    zdot[k] = k + 1 == (int)c->param[P_NOINT] ? 0.0
                                              : in->kin[mg_magnet_sensor_point(mag, k)].gap - mag->S0;
  return 0;
}

static const mgMagnetChannel channel_list[] = {
    {"U1", "V", "coil voltage of coil 1 (half magnet) after the bounds"},
    {"U2", "V", "coil voltage of coil 2 (0 if the unit has fewer coils)"},
    {"U3", "V", "coil voltage of coil 3 (0 if the unit has fewer coils)"}};

static void channels(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                     const double* z, double* out) {
  for (int k = 0; k < 3; k++) out[k] = k < mag->ncoil ? voltage(c, mag, in, z, k) : 0.0;
}

const mgControllerType mg_controller_pid = {
    .name = "pid",
    .doc = "PID + acceleration gap control per coil at its gap sensor, gains by pole placement "
           "on the coil model unless given (TR08 baseline)",
    .nparam = NP,
    .param = params,
    .drives = MG_DRIVE_VOLTAGE,
    .uses_accel = 1,
    .compile = compile,
    .nstate = nstate,
    .state_name = state_name,
    .init = init,
    .output = output,
    .deriv = deriv,
    .nchannel = 3,
    .channel = channel_list,
    .channels = channels,
};
