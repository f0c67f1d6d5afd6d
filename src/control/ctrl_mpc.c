/* Offset-free model predictive gap control per half magnet (seed 003: the
 * MPC of its ref. [16], Schmid & Eberhard 2021, reduced to a linear
 * prediction model), a sampled controller type. Per coil c (one half magnet
 * with its gap measurement unit, mgMagnetType.sensor_point) the prediction
 * model is the coil's small-signal model (mgMagnetType.coil_model) carrying
 * the mass m = F0/g (or `mass`) on a rigid guideway,
 *   x = [ds, ds', dI],  ds'' = -(F_s ds + F_i dI)/m + d,
 *   L dI' = (dU - R dI)/(1 + R Ge) - psi_s ds',
 * with d a constant disturbance acceleration (a load change, the elastic
 * suspension, the guideway: what the model lacks), discretised with the
 * zero-order hold over the sample period T (mg_c2d_zoh), output y = ds
 * (the GMU gap) and, with use_accel, the GMU's acceleration
 * a = -ds'' = (F_s ds + F_i dI)/m - d. mgMpc (include/maglev/mpc.h) does the estimate, target, box
 * QP on the voltage U in [u_min, u_max] and prediction; with use_current the
 * measured current replaces the predicted one before each update. The model
 * keeps only the constant maps; the running state (prediction, previous
 * move, active set, held voltage) lives in the unit's discrete memory
 * (mgData.disc), so that one compiled model serves many mgData. With
 * T_gmu > 0 the GMU is a first-order lag of the gap at its point (one
 * controller state per coil), else the gap at t_k is sampled directly.
 * A unit with more coils than its magnet body has rigid-body DOF (the bow
 * magnet: 3 coil groups on z and pitch) must leave one coil without the
 * disturbance estimate (`no_integral`: that coil's model has no d), else the
 * estimates drift against each other along the forces that move no DOF.
 * docs/tr08-validation.md §3, §6. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "control/ctrl_mpc.h"
#include "maglev/control.h"
#include "maglev/lqr.h"
#include "maglev/pim.h"
#include "maglev/status.h"

enum {
  P_PERIOD, P_HORIZON, P_QGAP, P_QRATE, P_RVOLT, P_SDVOLT, P_UMAX, P_UMIN, P_MASS, P_GREF,
  P_WDIST, P_WACC, P_WCUR, P_VGAP, P_VACC, P_USEACC, P_USECUR, P_TGMU, P_NOINT, NP
};

static const mgMagnetParam params[NP] = {
    [P_PERIOD] = {"period", "s", 1e-3, MG_PARAM_POSITIVE, "sample period"},
    [P_HORIZON] = {"horizon", "", 10, MG_PARAM_POSITIVE, "prediction horizon (moves)"},
    [P_QGAP] = {"q_gap", "1/m^2", 1e8, MG_PARAM_NONNEG, "weight of the gap error"},
    [P_QRATE] = {"q_rate", "s^2/m^2", 1e4, MG_PARAM_NONNEG, "weight of the gap rate"},
    [P_RVOLT] = {"r_volt", "1/V^2", 1e-2, MG_PARAM_POSITIVE, "weight of the voltage deviation"},
    [P_SDVOLT] = {"s_dvolt", "1/V^2", 0, MG_PARAM_NONNEG, "weight of the voltage change per sample"},
    [P_UMAX] = {"u_max", "V", 440, 0, "upper voltage bound"},
    [P_UMIN] = {"u_min", "V", -440, 0, "lower voltage bound"},
    [P_MASS] = {"mass", "kg", NAN, 0, "mass of the prediction model per coil (default F0/g_ref)"},
    [P_GREF] = {"g_ref", "m/s^2", 9.81, MG_PARAM_POSITIVE, "gravity for the default mass"},
    [P_WDIST] = {"w_dist", "m^2/s^4", 1e2, MG_PARAM_POSITIVE,
                 "estimator: disturbance random-walk intensity per sample"},
    [P_WACC] = {"w_acc", "m^2/s^4", 1e1, MG_PARAM_POSITIVE,
                "estimator: acceleration noise per sample"},
    [P_WCUR] = {"w_cur", "A^2", 1e-2, MG_PARAM_POSITIVE, "estimator: current noise per sample"},
    [P_VGAP] = {"v_gap", "m^2", 1e-10, MG_PARAM_POSITIVE, "estimator: gap measurement noise"},
    [P_VACC] = {"v_acc", "m^2/s^4", 1e-2, MG_PARAM_POSITIVE,
                 "estimator: acceleration measurement noise"},
    [P_USEACC] = {"use_accel", "", 1, MG_PARAM_NONNEG,
                  "1: the GMU acceleration is a second measured output"},
    [P_USECUR] = {"use_current", "", 1, MG_PARAM_NONNEG,
                  "1: the measured current replaces the predicted one"},
    [P_TGMU] = {"T_gmu", "s", 0, MG_PARAM_NONNEG, "GMU first-order lag (0: ideal sampling)"},
    [P_NOINT] = {"no_integral", "", 0, MG_PARAM_NONNEG,
                 "coil (1-based) without the disturbance estimate (not offset-free), 0: none"},
};

/* discrete memory of one coil: [held dU, nstep, then the mgMpc running
 * state and scratch, then the box QP's] (offsets from the block start) */
typedef struct Lay {
  int zpred, z, u_prev, xs, us, U, theta, g, innov, ts, lam, Hf, grad, d, trial, tmp, active,
      freeidx, size;
} Lay;

static Lay layout(const mgMpc* c) {
  Lay l;
  int o = 2, nU = c->nU;
  l.zpred = o, o += c->nz;
  l.z = o, o += c->nz;
  l.u_prev = o, o += c->nu;
  l.xs = o, o += c->nx;
  l.us = o, o += c->nu;
  l.U = o, o += nU;
  l.theta = o, o += c->ntheta;
  l.g = o, o += nU;
  l.innov = o, o += c->ny;
  l.ts = o, o += c->nx + c->nu;
  l.lam = o, o += nU;
  l.Hf = o, o += nU * nU;
  l.grad = o, o += nU;
  l.d = o, o += nU;
  l.trial = o, o += nU;
  l.tmp = o, o += nU;
  l.active = o, o += nU; /* ints, one per double slot */
  l.freeidx = o, o += nU;
  l.size = o;
  return l;
}

static void release(mgControllerUnit* c) {
  mgCtrlMpcData* md = c->data;
  if (!md) return;
  for (int k = 0; k < md->ncoil; k++) mg_mpc_free(md->mpc[k]);
  free(md);
  c->data = NULL;
}

#define FAIL(idx, ...)                 \
  do {                                 \
    *bad = (idx);                      \
    snprintf(msg, n, __VA_ARGS__);     \
    release(c);                        \
    if (pim) mg_pim_free(pim);         \
    return -1;                         \
  } while (0)

/* continuous prediction model of coil k (see the file comment) */
static void model(mgCtrlMpcData* md, int k) {
  const mgCoilModel* cm = &md->cm[k];
  double m = md->mass[k], e = 1 + cm->R * cm->Ge;
  double* A = md->Ac[k];
  double* B = md->Bc[k];
  memset(A, 0, 9 * sizeof(double));
  memset(B, 0, 6 * sizeof(double));
  A[0 + 3 * 1] = 1;                      /* ds' */
  A[1 + 3 * 0] = -cm->F_s / m;           /* ds'' from ds */
  A[1 + 3 * 2] = -cm->F_i / m;           /* ds'' from dI */
  A[2 + 3 * 1] = -cm->psi_s / cm->L;     /* motional EMF */
  A[2 + 3 * 2] = -cm->R / (e * cm->L);   /* resistance */
  B[2] = 1 / (e * cm->L);                /* voltage */
  B[3 + 1] = 1;                          /* disturbance acceleration */
}

static int compile(mgControllerUnit* c, const mgMagnetUnit* mag, int* bad, char* msg, size_t n) {
  const double* p = c->param;
  mgPim* pim = NULL;
  *bad = -1;
  c->data = NULL;
  if (!mag->type->coil_model)
    FAIL(-1, "mpc needs a magnet model with a small-signal coil model (coil_model); %s has none",
         mag->type->name);
  if (mag->ncoil < 1 || mag->ncoil > MG_CMPC_MAXCOIL)
    FAIL(-1, "mpc drives 1..%d coils, magnet %s has %d", MG_CMPC_MAXCOIL, mag->type->name,
         mag->ncoil);
  int N = (int)p[P_HORIZON];
  if (N != p[P_HORIZON] || N < 1 || N > 200) FAIL(P_HORIZON, "horizon must be an integer 1..200");
  if (p[P_USECUR] != 0 && p[P_USECUR] != 1) FAIL(P_USECUR, "use_current must be 0 or 1");
  if (p[P_USEACC] != 0 && p[P_USEACC] != 1) FAIL(P_USEACC, "use_accel must be 0 or 1");
  if (!(p[P_UMAX] > p[P_UMIN])) FAIL(P_UMAX, "u_max must exceed u_min");
  int noint = (int)p[P_NOINT];
  if (noint != p[P_NOINT] || noint < 0 || noint > mag->ncoil)
    FAIL(P_NOINT, "no_integral must be a coil number 1..%d or 0, got %g", mag->ncoil, p[P_NOINT]);
  mgCtrlMpcData* md = calloc(1, sizeof(*md));
  if (!md) FAIL(-1, "out of memory");
  c->data = md;
  md->ncoil = mag->ncoil;
  md->T = p[P_PERIOD];
  if (mg_pim_create(3, 2, &pim) != MG_OK) FAIL(-1, "out of memory");
  for (int k = 0; k < md->ncoil; k++) {
    mgCoilModel* cm = &md->cm[k];
    int st = mag->type->coil_model(mag, k, cm);
    if (st) FAIL(-1, "coil %d: small-signal model failed (%s)", k + 1, mg_strerror(st));
    md->mass[k] = isnan(p[P_MASS]) ? cm->F0 / p[P_GREF] : p[P_MASS];
    if (!(md->mass[k] > 0)) FAIL(P_MASS, "mass must be > 0 (got %g kg)", md->mass[k]);
    if (!(cm->u0 > p[P_UMIN] && cm->u0 < p[P_UMAX]))
      FAIL(P_UMAX, "coil %d: nominal voltage %g V outside [u_min, u_max]", k + 1, cm->u0);
    model(md, k);
    double Ad[9], BB[6];
    char err[256];
    if (mg_c2d_zoh(pim, md->Ac[k], md->Bc[k], md->T, Ad, BB, err, sizeof err) != MG_OK)
      FAIL(P_PERIOD, "zero-order hold: %s", err);
    int ny = p[P_USEACC] != 0 && !(k + 1 == noint) ? 2 : 1;
    /* outputs: the gap, and the magnet's upward acceleration
     * a = -ds'' = (F_s ds + F_i dI)/m - d (rigid guideway) */
    double Qy[4] = {p[P_QGAP], 0, 0, 0}, R = p[P_RVOLT], S = p[P_SDVOLT];
    double V[4] = {p[P_VGAP], 0, 0, p[P_VACC]};
    double C[6] = {1, -md->Ac[k][1], 0, 0, 0, -md->Ac[k][1 + 3 * 2]}, Cd[2] = {0, -1};
    double Qx[9] = {0};
    Qx[4] = p[P_QRATE];
    double W[16] = {0};
    double T = md->T;
    int nd = k + 1 == noint ? 0 : 1, nz = 3 + nd;
    /* process noise of [ds, ds', dI, d]: the acceleration noise integrated
     * over a sample, the current noise, the disturbance random walk */
    W[0] = p[P_WACC] * T * T * T * T / 4;
    W[1 + nz * 1] = p[P_WACC] * T * T;
    W[0 + nz * 1] = W[1 + nz * 0] = p[P_WACC] * T * T * T / 2;
    W[2 + nz * 2] = p[P_WCUR];
    if (nd) W[3 + nz * 3] = p[P_WDIST];
    double lo = p[P_UMIN] - cm->u0, hi = p[P_UMAX] - cm->u0;
    mgMpcDesign d;
    mg_mpc_design_default(&d);
    d.nx = 3, d.nu = 1, d.ny = ny, d.nd = nd;
    double C1[3] = {1, 0, 0};
    d.A = Ad, d.B = BB, d.C = ny == 2 ? C : C1;
    d.Bd = nd ? BB + 3 : NULL, d.Cd = nd && ny == 2 ? Cd : NULL;
    d.horizon = N;
    double Qy1 = p[P_QGAP], V1 = p[P_VGAP];
    d.Qx = Qx, d.Qy = ny == 2 ? Qy : &Qy1, d.R = &R, d.S = S > 0 ? &S : NULL;
    d.u_lo = &lo, d.u_hi = &hi;
    d.W = W, d.V = ny == 2 ? V : &V1;
    st = mg_mpc_create(&d, &md->mpc[k], err, sizeof err);
    if (st != MG_OK) FAIL(-1, "coil %d: %s", k + 1, err);
  }
  md->block = 0; /* the largest coil's (a coil without d has a smaller state) */
  for (int k = 0; k < md->ncoil; k++)
    if (layout(md->mpc[k]).size > md->block) md->block = layout(md->mpc[k]).size;
  mg_pim_free(pim);
  return 0;
}

static double period(const mgControllerUnit* c) { return c->param[P_PERIOD]; }

static int ndisc(const mgControllerUnit* c, const mgMagnetUnit* mag) {
  (void)mag;
  const mgCtrlMpcData* md = c->data;
  return md ? md->ncoil * md->block : 0;
}

static int nstate(const mgControllerUnit* c, const mgMagnetUnit* mag) {
  return c->param[P_TGMU] > 0 ? mag->ncoil : 0;
}

static const char* state_name(const mgControllerUnit* c, const mgMagnetUnit* mag, int k) {
  (void)c, (void)mag, (void)k;
  return "gmu_gap";
}

static void init(const mgControllerUnit* c, const mgMagnetUnit* mag, double* z) {
  if (c->param[P_TGMU] > 0)
    for (int k = 0; k < mag->ncoil; k++) z[k] = mag->S0;
}

/* the gap the GMU of coil k reports */
static double gmu_gap(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                      const double* z, int k) {
  if (c->param[P_TGMU] > 0) return z[k];
  return in->kin[mg_magnet_sensor_point(mag, k)].gap;
}

static int deriv(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                 const double* z, double* zdot) {
  double T = c->param[P_TGMU];
  if (!(T > 0)) return 0;
  for (int k = 0; k < mag->ncoil; k++)
    zdot[k] = (in->kin[mg_magnet_sensor_point(mag, k)].gap - z[k]) / T;
  return 0;
}

/* a copy of the shared controller whose running state and scratch point
 * into the coil's discrete memory blk */
static void bind(const mgMpc* shared, double* blk, mgMpc* loc, mgQpBox* qp) {
  Lay l = layout(shared);
  *loc = *shared;
  *qp = *shared->qp;
  loc->qp = qp;
  loc->z = blk + l.z;
  loc->zpred = blk + l.zpred;
  loc->u_prev = blk + l.u_prev;
  loc->xs = blk + l.xs;
  loc->us = blk + l.us;
  loc->U = blk + l.U;
  loc->theta = blk + l.theta;
  loc->g = blk + l.g;
  loc->innov = blk + l.innov;
  loc->ts = blk + l.ts;
  loc->nstep = (long)blk[1];
  qp->lam = blk + l.lam;
  qp->Hf = blk + l.Hf;
  qp->grad = blk + l.grad;
  qp->d = blk + l.d;
  qp->trial = blk + l.trial;
  qp->tmp = blk + l.tmp;
  qp->active = (int*)(void*)(blk + l.active);
  qp->freeidx = (int*)(void*)(blk + l.freeidx);
}

static int sample(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                  const double* z, double* disc) {
  const mgCtrlMpcData* md = c->data;
  if (!md) return MG_ERR_INPUT;
  for (int k = 0; k < md->ncoil; k++) {
    double* blk = disc + (size_t)k * md->block;
    mgMpc loc;
    mgQpBox qp;
    bind(md->mpc[k], blk, &loc, &qp);
    double dI = in->current[k] - md->cm[k].i0;
    if (loc.nstep == 0) { /* first sample: a fresh loop at the measured current */
      double x0[3] = {0, 0, dI};
      mg_mpc_reset(&loc, x0, NULL, NULL);
      for (int i = 0; i < loc.nU; i++) qp.active[i] = MG_QP_FREE;
    } else if (c->param[P_USECUR] != 0) {
      loc.zpred[2] = dI;
    }
    double y[2] = {gmu_gap(c, mag, in, z, k) - mag->S0,
                   in->kin[mg_magnet_sensor_point(mag, k)].accel},
           du = 0;
    int st = mg_mpc_step(&loc, y, NULL, &du);
    if (st != MG_OK && st != MG_ERR_NOCONVERGE) return st;
    blk[0] = du;
    blk[1] = (double)loc.nstep;
  }
  return 0;
}

static int output(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                  const double* z, double* u, double* rate, double* comp) {
  (void)z, (void)rate, (void)comp;
  const mgCtrlMpcData* md = c->data;
  if (!md) return MG_ERR_INPUT;
  for (int k = 0; k < mag->ncoil; k++)
    u[k] = md->cm[k].u0 + (in->disc ? in->disc[(size_t)k * md->block] : 0.0);
  return 0;
}

static const mgMagnetChannel channels_list[] = {
    {"U1", "V", "coil voltage of coil 1 (half magnet), held over the sample period"},
    {"U2", "V", "coil voltage of coil 2 (0 if the unit has fewer coils)"},
    {"U3", "V", "coil voltage of coil 3 (0 if the unit has fewer coils)"},
    {"d1", "m/s^2", "MPC disturbance-acceleration estimate of coil 1"},
    {"d2", "m/s^2", "MPC disturbance-acceleration estimate of coil 2"},
    {"d3", "m/s^2", "MPC disturbance-acceleration estimate of coil 3"},
};

static void channels(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                     const double* z, double* out) {
  (void)z;
  const mgCtrlMpcData* md = c->data;
  for (int k = 0; k < 6; k++) out[k] = 0;
  if (!md) return;
  for (int k = 0; k < mag->ncoil && k < 3; k++) {
    const double* blk = in->disc ? in->disc + (size_t)k * md->block : NULL;
    out[k] = md->cm[k].u0 + (blk ? blk[0] : 0.0);
    /* the disturbance estimate [x^; d^]: entry 3 of the filtered estimate */
    out[3 + k] = blk && md->mpc[k]->nd > 0 ? blk[layout(md->mpc[k]).z + 3] : 0.0;
  }
}

const mgControllerType mg_controller_mpc = {
    .name = "mpc",
    .doc = "offset-free MPC per half magnet: linear magnet-and-gap model, disturbance estimate, "
           "box-constrained voltage (sampled; seed 003)",
    .nparam = NP,
    .param = params,
    .drives = MG_DRIVE_VOLTAGE,
    .uses_accel = 1,
    .is_lti = 0,
    .compile = compile,
    .free = release,
    .nstate = nstate,
    .state_name = state_name,
    .init = init,
    .output = output,
    .deriv = deriv,
    .period = period,
    .ndisc = ndisc,
    .sample = sample,
    .nchannel = 6,
    .channel = channels_list,
    .channels = channels,
};
