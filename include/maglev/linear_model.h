/* maglev: equilibrium and linearisation of a compiled model (seed 004 §29.9).
 *
 * Equilibrium: Newton's method on the static equations (all accelerations and
 * first-order state derivatives zero, velocities zero; the derivative of a
 * first-order state that no equation depends on, e.g. the gap integral of a
 * controller with Uis = 0, need not vanish and that state keeps its value),
 * with a least-squares
 * step so that undetermined states (an integrator with zero gain, a free
 * rigid-body coordinate) keep their values; where Newton does not converge,
 * integration at v = 0 until the kinetic energy falls below a threshold
 * (seed 004 §29.9.1). Linearisation: A = df/dx of the full state equations
 * (vehicle + magnet + controller + observer + sensor states) by central
 * differences. */
#ifndef MAGLEV_LINEAR_MODEL_H
#define MAGLEV_LINEAR_MODEL_H

#include <stddef.h>

#include "maglev/model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum mgtEquilibrium {
  MG_EQ_AUTO = 0,      /* Newton, then integration if Newton fails */
  MG_EQ_NEWTON = 1,
  MG_EQ_INTEGRATE = 2,
  MG_EQ_NONE = 3       /* linearise about the initial state */
} mgtEquilibrium;

typedef struct mgEquilibriumInfo {
  int method;          /* mgtEquilibrium actually used */
  int iterations;      /* Newton iterations */
  double residual;     /* max |derivative| scaled (Newton) */
  double t_settle;     /* s, integration time (MG_EQ_INTEGRATE) */
  double kinetic;      /* J, kinetic energy at the end */
} mgEquilibriumInfo;

/* Find the equilibrium of the model starting from d->x; d->x receives it.
 * Returns MG_OK or a negative status with a message. */
int mg_equilibrium(const mgModel* m, mgData* d, int method, mgEquilibriumInfo* info, char* msg,
                   size_t msgsz);

/* A = df/dx (nx x nx, column-major) at (t = 0, d->x). Returns MG_OK or a status. */
int mg_linearize(const mgModel* m, mgData* d, double* A);

#ifdef __cplusplus
}
#endif
#endif
