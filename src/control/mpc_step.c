/* Model predictive control: the per-step part, estimate, target, QP, move,
 * prediction (see include/maglev/mpc.h). Allocates nothing. */
#include <math.h>
#include <string.h>

#include "control/ctrl_numerics.h"
#include "maglev/mpc.h"
#include "maglev/status.h"

void mg_mpc_reset(mgMpc* c, const double* x0, const double* d0, const double* u_prev) {
  if (!c) return;
  memset(c->zpred, 0, sizeof(double) * (size_t)c->nz);
  if (x0) ctl_copy((size_t)c->nx, x0, c->zpred);
  if (d0 && c->nd > 0) ctl_copy((size_t)c->nd, d0, c->zpred + c->nx);
  ctl_copy((size_t)c->nz, c->zpred, c->z);
  memset(c->u_prev, 0, sizeof(double) * (size_t)c->nu);
  if (u_prev) ctl_copy((size_t)c->nu, u_prev, c->u_prev);
  memset(c->U, 0, sizeof(double) * (size_t)c->nU);
  c->nstep = 0;
  c->qp_iter = 0;
  c->qp_status = MG_OK;
}

/* the previous move, clamped: the output when the QP gives nothing usable */
static void hold(const mgMpc* c, double* u) {
  for (int i = 0; i < c->nu; i++) {
    double v = c->u_prev[i];
    u[i] = v < c->lo[i] ? c->lo[i] : (v > c->hi[i] ? c->hi[i] : v);
  }
}

int mg_mpc_step(mgMpc* c, const double* y, const double* r, double* u) {
  if (!c || !y || !u) return MG_ERR_INPUT;
  int nx = c->nx, nu = c->nu, ny = c->ny, nd = c->nd, nz = c->nz;
  if (!ctl_finite((size_t)ny, y) || (r && !ctl_finite((size_t)ny, r))) {
    hold(c, u);
    return MG_ERR_NONFINITE;
  }
  /* 1. measurement update (filter form): z = z- + Lf (y - Ca z-) */
  ctl_copy((size_t)ny, y, c->innov);
  ctl_gemv(ny, nz, -1.0, c->Ca, ny, c->zpred, 1.0, c->innov);
  ctl_copy((size_t)nz, c->zpred, c->z);
  ctl_gemv(nz, ny, 1.0, c->Lf, nz, c->innov, 1.0, c->z);

  /* 2. theta = [x^; d^; r; u_prev], targets [x_s; u_s] = T [d^; r] */
  double* th = c->theta;
  ctl_copy((size_t)nz, c->z, th);
  if (r)
    ctl_copy((size_t)ny, r, th + nz);
  else
    memset(th + nz, 0, sizeof(double) * (size_t)ny);
  ctl_copy((size_t)nu, c->u_prev, th + nz + ny);
  ctl_gemv(nx + nu, nd + ny, 1.0, c->T, nx + nu, th + nx, 0.0, c->ts);
  ctl_copy((size_t)nx, c->ts, c->xs);
  ctl_copy((size_t)nu, c->ts + nx, c->us);

  /* 3. g = F theta; the QP warm-started from the last active set shifted by
   * one move (the receding horizon), the last block repeated */
  ctl_gemv(c->nU, c->ntheta, 1.0, c->F, c->nU, th, 0.0, c->g);
  int warm = c->nstep > 0;
  if (warm && c->N > 1) {
    int* act = c->qp->active;
    memmove(act, act + nu, sizeof(int) * (size_t)(c->nU - nu));
  }
  int rc = mg_qp_box_solve(c->qp, c->g, c->lo, c->hi, warm, c->U);
  c->qp_status = rc;
  c->qp_iter = c->qp->iter;
  if (rc != MG_OK && rc != MG_ERR_NOCONVERGE) {
    hold(c, u);
    return rc;
  }

  /* 4. apply the first move; predict z- = Aa z + Ba u */
  ctl_copy((size_t)nu, c->U, u);
  ctl_copy((size_t)nu, u, c->u_prev);
  ctl_gemv(nz, nz, 1.0, c->Aa, nz, c->z, 0.0, c->zpred);
  ctl_gemv(nz, nu, 1.0, c->Ba, nz, u, 1.0, c->zpred);
  c->nstep++;
  return rc;
}
