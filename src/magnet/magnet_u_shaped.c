/* U-shaped EMS levitation magnets with passive lateral guidance, Models A and
 * B (seed 004 §29.6.3, eq. 29.2), on the single-pole electrical and controller
 * dynamics of seed 004 §29.6.2 (single_pole_core.c). With F = kappa (I/S)^2
 * (eq. 29.1), y the lateral shift of the magnet relative to the rail (along
 * `lateral`, including the staggered offset of §29.8.3) and lambda the
 * lateral force ratio:
 *   Model A (eq. 29.2): Fy = F lambda (S/S0) atan(y/S),
 *                       Fz = F (1 + lambda S/S0) - Fy y/S;
 *   Model B:            Fy = F lambda (y/S0) / (1 + pi |y| / (4 S)),
 *                       Fz = F - Fy y/S.
 * Fz is the axial force fa; the lateral force restores: fl = -Fy. The manual
 * writes Model B for y >= 0; |y| in the denominator makes Fy odd in y (the
 * physical symmetry) and keeps it finite for y < 0. For the same pole width
 * Wm, lambda_A = 2 S0/(pi Wm) and lambda_B = pi S0/(4 Wm) = 1.234 lambda_A.
 * The nominal current carries F0 at S = S0, y = 0: I0 = S0 sqrt(F0/(kappa
 * (1 + lambda))) for Model A (which reduces to single_pole at lambda = 0),
 * I0 = S0 sqrt(F0/kappa) for Model B. States per point: I, int dS dt. */
#include <math.h>

#include "maglev/magnet.h"
#include "magnet/single_pole_core.h"

enum { P_LAMBDA = MG_SP_NP, NP };

static const mgMagnetParam params[NP] = {
    MG_SP_PARAM_ENTRIES,
    [P_LAMBDA] = {"lambda", "", 0, MG_PARAM_REQUIRED | MG_PARAM_NONNEG,
                  "lateral force ratio (A: 2 S0/(pi Wm), B: pi S0/(4 Wm))"},
};

/* force shape at the nominal point: Fz / F at S = S0, y = 0 */
static double shape0_a(const mgSpecMagnet* m) { return 1 + m->param[P_LAMBDA]; }
static double shape0_b(const mgSpecMagnet* m) {
  (void)m;
  return 1;
}

static double i0_a(const mgSpecMagnet* m) { return mg_sp_nominal_current(m, shape0_a(m)); }
static double i0_b(const mgSpecMagnet* m) { return mg_sp_nominal_current(m, shape0_b(m)); }

static int validate_a(const mgSpecMagnet* m, int* bad, char* msg, size_t n) {
  return mg_sp_validate(m, i0_a(m), "u_shaped_a", bad, msg, n);
}
static int validate_b(const mgSpecMagnet* m, int* bad, char* msg, size_t n) {
  return mg_sp_validate(m, i0_b(m), "u_shaped_b", bad, msg, n);
}

static int nstate(const mgSpecMagnet* m) { return 2 * m->npoint; }

static const char* state_name(const mgSpecMagnet* m, int k) {
  (void)m;
  return mg_sp_state_name(k);
}

static void init_a(const mgSpecMagnet* m, double* z) { mg_sp_init(m, i0_a(m), z); }
static void init_b(const mgSpecMagnet* m, double* z) { mg_sp_init(m, i0_b(m), z); }

/* forces of both models; model 0 = A, 1 = B */
static int force_ab(int model, const mgSpecMagnet* m, const mgMagnetKin* kin, const double* z,
                    double* fa, double* fl) {
  double lam = m->param[P_LAMBDA];
  for (int i = 0; i < m->npoint; i++) {
    double s = kin[i].gap, y = kin[i].shift, cur = z[2 * i];
    if (!(s > 0)) return 1; /* gap closed: recoverable */
    /* seed 004 eq. (29.1) */
    double f = m->param[MG_SP_KAPPA] * (cur / s) * (cur / s), fy;
    if (model == 0) {
      /* seed 004 eq. (29.2), Model A */
      fy = f * lam * (s / m->S0) * atan(y / s);
      fa[i] = f * (1 + lam * s / m->S0) - fy * y / s;
    } else {
      /* seed 004 §29.6.3, Model B */
      fy = f * lam * (y / m->S0) / (1 + MG_SP_PI * fabs(y) / (4 * s));
      fa[i] = f - fy * y / s;
    }
    fl[i] = -fy; /* restoring: opposes the shift */
  }
  return 0;
}

static int force_a(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                   double* fa, double* fl) {
  (void)t;
  return force_ab(0, m, kin, z, fa, fl);
}
static int force_b(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                   double* fa, double* fl) {
  (void)t;
  return force_ab(1, m, kin, z, fa, fl);
}

static int deriv_a(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                   double* zdot) {
  (void)t;
  return mg_sp_deriv(m, i0_a(m), kin, z, zdot);
}
static int deriv_b(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                   double* zdot) {
  (void)t;
  return mg_sp_deriv(m, i0_b(m), kin, z, zdot);
}

static void channels_a(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                       double* out) {
  (void)t;
  mg_sp_channels(m, i0_a(m), kin, z, out);
}
static void channels_b(const mgSpecMagnet* m, double t, const mgMagnetKin* kin, const double* z,
                       double* out) {
  (void)t;
  mg_sp_channels(m, i0_b(m), kin, z, out);
}

const mgMagnetType mg_magnet_u_shaped_a = {
    .name = "u_shaped_a",
    .doc = "U-shaped EMS magnet, lateral force Model A (seed 004 §29.6.3, eq. 29.2)",
    .nparam = NP,
    .param = params,
    .min_points = 1,
    .max_points = 1,
    .has_lateral = 1,
    .uses_accel = 1,
    .validate = validate_a,
    .nstate = nstate,
    .state_name = state_name,
    .init = init_a,
    .force = force_a,
    .deriv = deriv_a,
    .nchannel = MG_SP_NCHANNEL,
    .channel = mg_sp_channel_list,
    .channels = channels_a,
};

const mgMagnetType mg_magnet_u_shaped_b = {
    .name = "u_shaped_b",
    .doc = "U-shaped EMS magnet, lateral force Model B (seed 004 §29.6.3)",
    .nparam = NP,
    .param = params,
    .min_points = 1,
    .max_points = 1,
    .has_lateral = 1,
    .uses_accel = 1,
    .validate = validate_b,
    .nstate = nstate,
    .state_name = state_name,
    .init = init_b,
    .force = force_b,
    .deriv = deriv_b,
    .nchannel = MG_SP_NCHANNEL,
    .channel = mg_sp_channel_list,
    .channels = channels_b,
};
