/* maglev: static equilibrium of the mechanics. */
#ifndef MAGLEV_STATICS_H
#define MAGLEV_STATICS_H

#include "maglev/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Newton iterations on Q(q) = 0 at zero velocities with magnet/sensor states
 * held at d->x; on success d->x holds the equilibrium and d the evaluated
 * forces. tol is relative to the total weight. Returns MG_OK,
 * MG_ERR_NOCONVERGE, MG_ERR_SINGULAR or MG_ERR_MEMORY. */
int mg_statics_solve(const mgModel* m, mgData* d, int maxit, double tol, int* iters,
                     double* residual);

#ifdef __cplusplus
}
#endif
#endif
