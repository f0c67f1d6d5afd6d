/* Optimal preview control (seed 001 Part II, Tomizuka 1975): a sampled
 * discrete-time LQR per coil on the linearised magnet-mass plant, augmented
 * with a shift register of the guideway acceleration previewed ahead of the
 * coil's point. Per coil, from the magnet's small-signal coil model
 * (mgMagnetType.coil_model) carrying the mass M (default F0/g):
 *   x = [dh, dh', di (, int dh)],  dh = gap - S0, di = i - i0,
 *   dh''  = w - (F_i di + F_s dh) / M      (w: the guideway's acceleration
 *                                           along the axis; the module's
 *                                           acceleration a = (F_i di + F_s dh)/M)
 *   L di' = du - R di - psi_s dh',
 * zero-order hold over the period T (mg_c2d_zoh), the cost per sample
 *   q_gap dh^2 + q_acc a^2 + q_int (int dh)^2 + r_volt du^2,
 * and the preview gains of the augmented DARE (mg_preview_lqr_design,
 * SLICOT SB02OD): du_k = -Kx x_k - sum_{j=0..np} Kw_j w_{k+j},
 * np = round(preview / T) samples beyond the current one; preview = 0: the
 * plain LQR (no disturbance information). The voltage u = u0 + du, |u| <=
 * Umax, is held over the period. States: int dh per coil when q_int > 0. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/control.h"
#include "maglev/lqr.h"
#include "maglev/status.h"

enum { P_PERIOD, P_PREVIEW, P_QGAP, P_QACC, P_QINT, P_RVOLT, P_MASS, P_UMAX, NP };

static const mgMagnetParam params[NP] = {
    [P_PERIOD] = {"period", "s", 1e-3, MG_PARAM_POSITIVE, "sample period T"},
    [P_PREVIEW] = {"preview", "s", 0, MG_PARAM_NONNEG,
                   "preview time (length / speed); 0: plain LQR without disturbance information"},
    [P_QGAP] = {"q_gap", "1/m^2", 0, MG_PARAM_REQUIRED | MG_PARAM_POSITIVE,
                "weight of the gap deviation per sample"},
    [P_QACC] = {"q_acc", "s^4/m^2", 0, MG_PARAM_NONNEG,
                "weight of the magnet's acceleration per sample"},
    [P_QINT] = {"q_int", "1/(m s)^2", 0, MG_PARAM_NONNEG,
                "weight of the gap integral (0: no integral state)"},
    [P_RVOLT] = {"r_volt", "1/V^2", 0, MG_PARAM_REQUIRED | MG_PARAM_POSITIVE,
                 "weight of the voltage deviation per sample"},
    [P_MASS] = {"mass", "kg", NAN, MG_PARAM_POSITIVE, "mass carried per coil (default F0/g)"},
    [P_UMAX] = {"Umax", "V", INFINITY, MG_PARAM_POSITIVE, "voltage limit"},
};

#define PL_G 9.81 /* m/s^2, F0/g for the default mass */

/* instance data: the gains of one coil (all coils of a unit are alike) */
typedef struct {
  int nx, np;    /* plant states (3 or 4), preview samples beyond the current one */
  double Kx[4];  /* (1 x nx) */
  double* Kw;    /* (np + 1) */
  double u0, i0; /* V, A: the nominal point */
} PlData;

/* continuous plant (A n x n, [B E] n x 2) of one coil, column-major */
static void plant(const mgCoilModel* cm, double M, int nx, double* A, double* BE) {
  memset(A, 0, (size_t)nx * nx * sizeof(double));
  memset(BE, 0, (size_t)nx * 2 * sizeof(double));
  A[0 + 1 * nx] = 1;                   /* dh' */
  A[1 + 0 * nx] = -cm->F_s / M;        /* dh'' */
  A[1 + 2 * nx] = -cm->F_i / M;
  A[2 + 1 * nx] = -cm->psi_s / cm->L;  /* di' */
  A[2 + 2 * nx] = -cm->R / cm->L;
  if (nx == 4) A[3 + 0 * nx] = 1;      /* (int dh)' */
  BE[2] = 1 / cm->L;                   /* du */
  BE[1 + nx] = 1;                      /* w */
}

static int compile(mgControllerUnit* c, const mgMagnetUnit* mag, int* bad, char* msg,
                   size_t n) {
  *bad = -1;
  c->data = NULL;
  if (!mag->type->coil_model || mag->ncoil != mag->npoint) {
    snprintf(msg, n, "preview_lqr needs one coil per point and the magnet's coil model (%s has %s)",
             mag->type->name, mag->type->coil_model ? "several points per coil" : "none");
    return -1;
  }
  mgCoilModel cm;
  if (mag->type->coil_model(mag, 0, &cm) || !(cm.L > 0)) {
    snprintf(msg, n, "preview_lqr: no small-signal coil model at the nominal point");
    return -1;
  }
  double T = c->param[P_PERIOD], M = isnan(c->param[P_MASS]) ? mag->F0 / PL_G : c->param[P_MASS];
  if (!(fabs(cm.u0) < c->param[P_UMAX])) {
    *bad = P_UMAX;
    snprintf(msg, n, "voltage limit %g V must exceed |u0| = %g V", c->param[P_UMAX], fabs(cm.u0));
    return -1;
  }
  int nx = c->param[P_QINT] > 0 ? 4 : 3;
  int np = (int)lround(c->param[P_PREVIEW] / T);
  PlData* pd = calloc(1, sizeof(*pd));
  double A[16], BE[8], Ad[16], BEd[8], Bd[4], Ed[4], Q[16], R = c->param[P_RVOLT];
  mgPim* pim = NULL;
  mgPreviewLqr* pl = NULL;
  mgLqrWork* w = NULL;
  char err[256] = "";
  int rc = pd ? MG_OK : MG_ERR_MEMORY;
  if (!rc) {
    pd->Kw = calloc((size_t)np + 1, sizeof(double));
    if (!pd->Kw) rc = MG_ERR_MEMORY;
  }
  if (!rc) rc = mg_pim_create(nx, 2, &pim);
  if (!rc) {
    plant(&cm, M, nx, A, BE);
    rc = mg_c2d_zoh(pim, A, BE, T, Ad, BEd, err, sizeof(err));
  }
  if (!rc) {
    for (int i = 0; i < nx; i++) Bd[i] = BEd[i], Ed[i] = BEd[nx + i];
    /* Q = q_gap e1 e1' + q_acc c c' + q_int e4 e4', a = c . x = (F_s dh + F_i di)/M */
    double cv[4] = {cm.F_s / M, 0, cm.F_i / M, 0};
    for (int j = 0; j < nx; j++)
      for (int i = 0; i < nx; i++) Q[i + j * nx] = c->param[P_QACC] * cv[i] * cv[j];
    Q[0] += c->param[P_QGAP];
    if (nx == 4) Q[15] += c->param[P_QINT];
    rc = mg_preview_lqr_create(nx, 1, 1, np, &pl);
  }
  if (!rc) rc = mg_lqr_work_create(pl->na, 1, &w);
  if (!rc) rc = mg_preview_lqr_design(pl, Ad, Bd, Ed, Q, &R, w, err, sizeof(err));
  if (!rc) {
    pd->nx = nx;
    pd->np = np;
    memcpy(pd->Kx, pl->Kx, (size_t)nx * sizeof(double));
    memcpy(pd->Kw, pl->Kw, ((size_t)np + 1) * sizeof(double));
    pd->u0 = cm.u0;
    pd->i0 = cm.i0;
  }
  mg_lqr_work_free(w);
  mg_preview_lqr_free(pl);
  mg_pim_free(pim);
  if (rc) {
    if (pd) free(pd->Kw);
    free(pd);
    snprintf(msg, n, "preview_lqr design failed: %s", err[0] ? err : "out of memory");
    return -1;
  }
  c->data = pd;
  return 0;
}

static void release(mgControllerUnit* c) {
  PlData* pd = c->data;
  if (pd) free(pd->Kw);
  free(pd);
  c->data = NULL;
}

static int nstate(const mgControllerUnit* c, const mgMagnetUnit* mag) {
  return c->param[P_QINT] > 0 ? mag->ncoil : 0;
}

static const char* state_name(const mgControllerUnit* c, const mgMagnetUnit* mag, int k) {
  (void)c, (void)mag, (void)k;
  return "gap_integral";
}

static void init(const mgControllerUnit* c, const mgMagnetUnit* mag, double* z) {
  for (int k = 0; k < nstate(c, mag); k++) z[k] = 0;
}

static double period(const mgControllerUnit* c) { return c->param[P_PERIOD]; }

/* discrete memory: the held voltage per coil and a "started" flag */
static int ndisc(const mgControllerUnit* c, const mgMagnetUnit* mag) {
  (void)c;
  return mag->ncoil + 1;
}

static int npreview(const mgControllerUnit* c, const mgMagnetUnit* mag) {
  (void)mag;
  const PlData* pd = c->data;
  return pd && pd->np > 0 ? pd->np + 1 : 0;
}

/* the voltage of coil k from the measurements (unclamped) */
static double law(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                  const double* z, int k) {
  const PlData* pd = c->data;
  double x[4] = {in->kin[k].gap - mag->S0, in->kin[k].gapdot, in->current[k] - pd->i0,
                 pd->nx == 4 ? z[k] : 0};
  double du = 0;
  for (int i = 0; i < pd->nx; i++) du -= pd->Kx[i] * x[i];
  if (pd->np > 0 && in->preview) {
    const double* wp = &in->preview[k * (pd->np + 1)];
    for (int j = 0; j <= pd->np; j++) du -= pd->Kw[j] * wp[j];
  }
  return pd->u0 + du;
}

static double clamp(const mgControllerUnit* c, double u) {
  double um = c->param[P_UMAX];
  return u > um ? um : u < -um ? -um : u;
}

static int sample(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                  const double* z, double* disc) {
  for (int k = 0; k < mag->ncoil; k++) disc[k] = clamp(c, law(c, mag, in, z, k));
  disc[mag->ncoil] = 1;
  return 0;
}

static int output(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                  const double* z, double* u, double* rate, double* comp) {
  (void)rate, (void)comp;
  const PlData* pd = c->data;
  /* before the first sample (the initial evaluation): the nominal voltage */
  int started = in->disc && in->disc[mag->ncoil] > 0;
  for (int k = 0; k < mag->ncoil; k++) u[k] = started ? in->disc[k] : pd->u0;
  (void)z;
  return 0;
}

static int deriv(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                 const double* z, double* zdot) {
  (void)z;
  for (int k = 0; k < nstate(c, mag); k++) zdot[k] = in->kin[k].gap - mag->S0;
  return 0;
}

static const mgMagnetChannel channel_list[] = {
    {"voltage", "V", "coil voltage of the first coil, held over the sample period"},
    {"kx_gap", "V/m", "LQR feedback gain on the gap deviation (first entry of Kx)"},
    {"kw0", "V s^2/m", "preview gain on the current guideway acceleration (Kw_0)"},
};
#define NCH ((int)(sizeof(channel_list) / sizeof(channel_list[0])))

static void channels(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                     const double* z, double* out) {
  const PlData* pd = c->data;
  double u[1];
  if (mag->ncoil >= 1) {
    int started = in->disc && in->disc[mag->ncoil] > 0;
    u[0] = started ? in->disc[0] : pd->u0;
  } else {
    u[0] = 0;
  }
  (void)z;
  out[0] = u[0];
  out[1] = pd->Kx[0];
  out[2] = pd->np > 0 ? pd->Kw[0] : 0;
}

const mgControllerType mg_controller_preview_lqr = {
    .name = "preview_lqr",
    .doc = "discrete-time LQR per coil with a preview of the guideway ahead (seed 001 Part II; "
           "sampled)",
    .nparam = NP,
    .param = params,
    .drives = MG_DRIVE_VOLTAGE,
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
    .npreview = npreview,
    .nchannel = NCH,
    .channel = channel_list,
    .channels = channels,
};
