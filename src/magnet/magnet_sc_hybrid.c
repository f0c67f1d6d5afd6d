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
 * The voltage u comes from the unit's controller (default pd_ia: the PD + I +
 * acceleration law of seed 004 §29.6.2 on dh = h - S0, docs/assumptions.md).
 * Nominal point: the trim current i_nom carries F0 at h = S0,
 *   N_SC I_SC + N_n i_nom = 2 S0 sqrt(F0 / (mu0 A_m n_m));
 * without I_SC given, I_SC is chosen so that i_nom = 0. U0 defaults to
 * R_c i_nom. The canted axis (angle beta of seed 001) is applied by the
 * loader. State per point: i (A). */
#include <math.h>
#include <stdio.h>

#include "maglev/magnet.h"

#define MG_PI 3.14159265358979323846

enum { P_MU0, P_AM, P_NM, P_NSC, P_NN, P_ISC, P_RC, P_IINIT, NP };

static const mgMagnetParam params[NP] = {
    [P_MU0] = {"mu0", "H/m", 4e-7 * MG_PI, MG_PARAM_POSITIVE, "permeability of vacuum"},
    [P_AM] = {"Am", "m^2", 0, MG_PARAM_REQUIRED | MG_PARAM_POSITIVE, "face area of each pole"},
    [P_NM] = {"nm", "", 1, MG_PARAM_POSITIVE, "number of magnets in the module"},
    [P_NSC] = {"Nsc", "", 0, MG_PARAM_REQUIRED | MG_PARAM_POSITIVE, "turns of the SC coil"},
    [P_NN] = {"Nn", "", 0, MG_PARAM_REQUIRED | MG_PARAM_POSITIVE, "turns of the normal coils"},
    [P_ISC] = {"Isc", "A", NAN, 0, "SC current (default: carries F0 at S0 with zero trim current)"},
    [P_RC] = {"Rc", "Ohm", 0, MG_PARAM_REQUIRED | MG_PARAM_NONNEG,
              "resistance of the normal coils of one magnet"},
    [P_IINIT] = {"i_init", "A", NAN, 0, "initial trim current (default: nominal i_nom)"},
};

/* derived constants: SC ampere-turns N_SC I_SC and the SC current */
enum { C_NISC, C_ISC, NC };

/* ampere-turns carrying F0 at S0 (eq. 23 solved for N_SC I_SC + N_n i) */
static double mmf_nominal(const mgMagnetUnit* m) {
  return 2 * m->S0 * sqrt(m->F0 / (m->param[P_MU0] * m->param[P_AM] * m->param[P_NM]));
}

static int compile(mgMagnetUnit* m, int* bad, char* msg, size_t n) {
  *bad = -1;
  if (!(m->F0 > 0) || !(m->S0 > 0)) {
    snprintf(msg, n, "sc_hybrid magnet needs F0 > 0 and S0 > 0 (got F0 = %g, S0 = %g)", m->F0,
             m->S0);
    return -1;
  }
  /* SC current: parameter, or the value giving zero nominal trim current */
  double isc = isnan(m->param[P_ISC]) ? mmf_nominal(m) / m->param[P_NSC] : m->param[P_ISC];
  m->cst[C_ISC] = isc;
  m->cst[C_NISC] = m->param[P_NSC] * isc;
  /* nominal trim current i_nom */
  m->i_nom = (mmf_nominal(m) - m->param[P_NSC] * isc) / m->param[P_NN];
  m->u_nom = m->param[P_RC] * m->i_nom;
  m->ncoil = m->npoint;
  return 0;
}

static int nstate(const mgMagnetUnit* m) { return m->npoint; }

static const char* state_name(const mgMagnetUnit* m, int k) {
  (void)m, (void)k;
  return "trim_current";
}

static void init(const mgMagnetUnit* m, double* z) {
  double i = isnan(m->param[P_IINIT]) ? m->i_nom : m->param[P_IINIT];
  for (int p = 0; p < m->npoint; p++) z[p] = i;
}

static int force(const mgMagnetUnit* m, double t, const mgMagnetKin* kin, const double* z,
                 double* fa, double* fl) {
  (void)t;
  double nisc = m->cst[C_NISC];
  for (int p = 0; p < m->npoint; p++) {
    double h = kin[p].gap;
    if (!(h > 0)) return 1; /* gap closed: recoverable */
    double mmf = nisc + m->param[P_NN] * z[p];
    /* seed 001 eq. (23) */
    fa[p] = m->param[P_MU0] * m->param[P_AM] * m->param[P_NM] * mmf * mmf / (4 * h * h);
    fl[p] = 0;
  }
  return 0;
}

static void current(const mgMagnetUnit* m, const double* z, double* cur) {
  for (int p = 0; p < m->npoint; p++) cur[p] = z[p];
}

static int deriv(const mgMagnetUnit* m, double t, const mgMagnetKin* kin, const double* z,
                 const mgCoilDrive* drive, double* zdot) {
  (void)t;
  double mu0 = m->param[P_MU0], am = m->param[P_AM], nn = m->param[P_NN];
  double nisc = m->cst[C_NISC];
  for (int p = 0; p < m->npoint; p++) {
    const mgMagnetKin* k = &kin[p];
    double h = k->gap, i = z[p];
    if (!(h > 0)) return 1;
    /* seed 001 eq. (24) solved for di/dt */
    double lself = mu0 * am * nn * nn / (2 * h);
    double cmot = mu0 * am * nn * (nisc + nn * i) / (2 * h * h);
    zdot[p] = (drive->u[p] - m->param[P_RC] * i + cmot * k->gapdot) / lself;
  }
  return 0;
}

/* small-signal model of module c about S0, i_nom (eqs 23-24 linearised):
 * L di/dt = u - R i - psi_s dh/dt with psi_s = -mu0 A_m N_n (N I)_0 / (2 S0^2),
 * F_i = 2 F0 N_n / (N I)_0, F_s = -2 F0 / S0 */
static int coil_model(const mgMagnetUnit* m, int coil, mgCoilModel* out) {
  if (coil < 0 || coil >= m->ncoil) return -1;
  double mu0 = m->param[P_MU0], am = m->param[P_AM], nn = m->param[P_NN], s0 = m->S0;
  double mmf = mmf_nominal(m);
  out->i0 = m->i_nom;
  out->u0 = m->u_nom;
  out->R = m->param[P_RC];
  out->L = mu0 * am * nn * nn / (2 * s0);
  out->psi_s = -mu0 * am * nn * mmf / (2 * s0 * s0);
  out->Ge = 0;
  out->F0 = m->F0;
  out->F_i = 2 * m->F0 * nn / mmf;
  out->F_s = -2 * m->F0 / s0;
  return 0;
}

static const mgMagnetChannel channels_list[] = {
    {"trim_current", "A", "normal-conducting trim-coil current of the first module (seed 001 eq. 24)"},
    {"sc_current", "A", "superconducting coil current (constant, a parameter)"}};
#define NCH ((int)(sizeof(channels_list) / sizeof(channels_list[0])))

/* channels of the first module of the unit */
static void channels(const mgMagnetUnit* m, double t, const mgMagnetKin* kin, const double* z,
                     double* out) {
  (void)t, (void)kin;
  out[0] = z[0];
  out[1] = m->cst[C_ISC];
}

const mgMagnetType mg_magnet_sc_hybrid = {
    .name = "sc_hybrid",
    .doc = "superconducting hybrid magnet modules with trim coils (seed 001 §2.2)",
    .nparam = NP,
    .param = params,
    .min_points = 1,
    .max_points = 64,
    .drive = MG_DRIVE_VOLTAGE,
    .controller = "pd_ia",
    .compile = compile,
    .nstate = nstate,
    .state_name = state_name,
    .init = init,
    .force = force,
    .current = current,
    .deriv = deriv,
    .nchannel = NCH,
    .channel = channels_list,
    .channels = channels,
    .coil_model = coil_model,
};
