/* Single-pole EMS magnet with gap controller (seed 004 §29.6.2, eq. 29.1):
 *   F = kappa (I/S)^2,  L = 2 kappa / S,
 *   L dI/dt = -R I + (L I / S) dS/dt + U,
 *   U = U0 + Us dS + Uv dS/dt + Uis int(dS) dt - Ua Z'',  |U| <= Umax,
 * with dS = S - S0 and Z'' the acceleration of the magnet along its axis.
 * One unit may have several points; each point is an independent magnet with
 * its own current and gap integral (states: I, int dS per point). The
 * electrical and controller part is shared with the U-shaped models
 * (single_pole_core.c). */
#include <math.h>

#include "maglev/magnet.h"
#include "magnet/single_pole_core.h"

static const mgMagnetParam params[MG_SP_NP] = {MG_SP_PARAM_ENTRIES};

/* seed 004 §29.6.2: I0 = S0 sqrt(F0/kappa) */
static double nominal_current(const mgSpecMagnet* m) { return mg_sp_nominal_current(m, 1.0); }

static int validate(const mgSpecMagnet* m, int* bad, char* msg, size_t n) {
  return mg_sp_validate(m, nominal_current(m), "single_pole", bad, msg, n);
}

static int nstate(const mgSpecMagnet* m) { return 2 * m->npoint; }

static const char* state_name(const mgSpecMagnet* m, int k) {
  (void)m;
  return mg_sp_state_name(k);
}

static void init(const mgSpecMagnet* m, double* z) { mg_sp_init(m, nominal_current(m), z); }

static int force(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                 double* fa, double* fl) {
  (void)t;
  for (int i = 0; i < m->npoint; i++) {
    double s = kin[i].gap, cur = z[2 * i];
    if (!(s > 0)) return 1; /* gap closed: recoverable (solver retries smaller step) */
    /* seed 004 eq. (29.1): F = kappa (I/S)^2 */
    fa[i] = m->param[MG_SP_KAPPA] * (cur / s) * (cur / s);
    fl[i] = 0;
  }
  return 0;
}

static int deriv(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                 double* zdot) {
  (void)t;
  return mg_sp_deriv(m, nominal_current(m), kin, z, zdot);
}

/* channels of the first point of the unit (single-point units are the rule) */
static void channels(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                     double* out) {
  (void)t;
  mg_sp_channels(m, nominal_current(m), kin, z, out);
}

const mgMagnetType mg_magnet_single_pole = {
    .name = "single_pole",
    .doc = "single-pole EMS magnet with PD/PID + acceleration gap control (seed 004 §29.6.2)",
    .nparam = MG_SP_NP,
    .param = params,
    .min_points = 1,
    .max_points = 1,
    .uses_accel = 1,
    .validate = validate,
    .nstate = nstate,
    .state_name = state_name,
    .init = init,
    .force = force,
    .deriv = deriv,
    .nchannel = MG_SP_NCHANNEL,
    .channel = mg_sp_channel_list,
    .channels = channels,
};
