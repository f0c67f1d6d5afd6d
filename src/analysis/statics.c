/* Static equilibrium of the mechanics by Newton's method: Q(q) = 0 at zero
 * velocities with the magnet and sensor states held at their initial values
 * (seed 004 §29.9.1 "solving equations"). Used for static loads. */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/model.h"
#include "maglev/statics.h"
#include "maglev/status.h"

int mg_statics_solve(const mgModel* m, mgData* d, int maxit, double tol, int* iters,
                     double* residual) {
  int nd = m->ndof, nx = m->nx;
  *iters = 0;
  *residual = 0;
  if (nd == 0) return mg_eval(m, d, 0, d->x, d->xdot) < 0 ? MG_ERR_CALLBACK : MG_OK;
  double* x = malloc((size_t)nx * sizeof(double));
  double* f = malloc((size_t)nx * sizeof(double));
  double* J = malloc((size_t)nd * nd * sizeof(double));
  double* Q0 = malloc((size_t)nd * sizeof(double));
  int* piv = malloc((size_t)nd * sizeof(int));
  int st = MG_ERR_NOCONVERGE;
  if (!x || !f || !J || !Q0 || !piv) {
    st = MG_ERR_MEMORY;
    goto done;
  }
  memcpy(x, d->x, (size_t)nx * sizeof(double));
  for (int i = nd; i < 2 * nd; i++) x[i] = 0;
  double fscale = 0;
  for (int b = 0; b < m->spec->nbody; b++) fscale += m->spec->body[b].mass;
  fscale *= m->spec->scenario.gravity > 0 ? m->spec->scenario.gravity : 1;
  if (fscale <= 0) fscale = 1;
  for (int it = 0; it < maxit; it++) {
    if (mg_eval(m, d, 0, x, f)) goto done;
    memcpy(Q0, d->Q, (size_t)nd * sizeof(double));
    double res = 0;
    for (int i = 0; i < nd; i++) res = fmax(res, fabs(Q0[i]));
    *residual = res / fscale;
    *iters = it;
    if (res <= tol * fscale) {
      st = MG_OK;
      break;
    }
    /* Jacobian dQ/dq by forward differences */
    for (int j = 0; j < nd; j++) {
      double qj = x[j], h = 1e-7 * fmax(fabs(qj), 1e-3);
      x[j] = qj + h;
      int r = mg_eval(m, d, 0, x, f);
      x[j] = qj;
      if (r) goto done;
      for (int i = 0; i < nd; i++) J[(size_t)j * nd + i] = (d->Q[i] - Q0[i]) / h;
    }
    for (int i = 0; i < nd; i++) Q0[i] = -Q0[i];
    /* coordinates without any stiffness (free rigid modes, e.g. x at v = 0)
     * and without load are held fixed */
    for (int j = 0; j < nd; j++) {
      double cmax = 0;
      for (int i = 0; i < nd; i++) cmax = fmax(cmax, fabs(J[(size_t)j * nd + i]));
      if (cmax == 0 && fabs(Q0[j]) <= tol * fscale) {
        for (int i = 0; i < nd; i++) J[(size_t)i * nd + j] = 0;
        J[(size_t)j * nd + j] = 1;
        Q0[j] = 0;
      } else if (cmax == 0) {
        /* loaded but unsupported (e.g. a body above inactive contacts): a
         * fictitious stiffness of the total weight per mm moves it towards
         * its supports (modified Newton; the solution is unaffected) */
        J[(size_t)j * nd + j] = -fscale * 1e3;
      }
    }
    int info = LAPACKE_dgesv(LAPACK_COL_MAJOR, nd, 1, J, nd, piv, Q0, nd);
    if (info) {
      st = MG_ERR_SINGULAR;
      goto done;
    }
    /* limit the step to 1 mm / 1 mrad per iteration for robustness */
    double mx = 0;
    for (int i = 0; i < nd; i++) mx = fmax(mx, fabs(Q0[i]));
    double sc = mx > 1e-3 ? 1e-3 / mx : 1;
    for (int i = 0; i < nd; i++) x[i] += sc * Q0[i];
  }
  mg_eval(m, d, 0, x, f);
  memcpy(d->x, x, (size_t)nx * sizeof(double));
done:
  free(x);
  free(f);
  free(J);
  free(Q0);
  free(piv);
  return st;
}
