/* maglev: equilibrium and linearisation of a compiled model (seed 004 §29.9).
 *
 * One equilibrium solver for two problems:
 *  - MG_EQP_FULL: every state equation at rest (accelerations and first-order
 *    state derivatives zero, velocities zero): the operating point of the
 *    linear analysis (maglev linear, check's stability line);
 *  - MG_EQP_MECHANICS: the static equilibrium of the mechanics with the
 *    magnet, controller and sensor states held at their values (the static
 *    loads of maglev check).
 * Newton's method with a least-squares step (LAPACK dgelsd, minimum norm) so
 * that undetermined states keep their values: a first-order state that no
 * equation depends on (the gap integral of a controller with Uis = 0) has
 * its own equation dropped; a free rigid-body coordinate without load stays;
 * a loaded but unsupported coordinate (a body above inactive contacts) gets
 * a fictitious stiffness of one g per mm towards its supports (the solution
 * is unaffected). The Jacobian is mg_jacobian_fd_column's forward
 * differences. SUNDIALS KINSOL is not used: its direct linear solvers need a
 * nonsingular Jacobian, and these systems are rank-deficient by nature.
 * Where Newton fails (MG_EQ_AUTO), integration at v = 0 until the kinetic
 * energy falls below a threshold (seed 004 §29.9.1). Linearisation: A =
 * df/dx of the full state equations by central differences. */
#ifndef MAGLEV_EQUILIBRIUM_H
#define MAGLEV_EQUILIBRIUM_H

#include <stddef.h>

#include "maglev/data.h"
#include "maglev/model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum mgtEquilibrium {
  MG_EQ_AUTO = 0,      /* Newton, then integration if Newton fails */
  MG_EQ_NEWTON = 1,
  MG_EQ_INTEGRATE = 2,
  MG_EQ_NONE = 3       /* the initial state as it is */
} mgtEquilibrium;

typedef enum mgtEqProblem {
  MG_EQP_FULL = 0,      /* all state equations at rest */
  MG_EQP_MECHANICS = 1  /* the mechanics only; magnet/controller/sensor states held */
} mgtEqProblem;

/* defaults */
#define MG_EQ_MAXIT_DEFAULT 100        /* Newton iterations */
#define MG_EQ_TOL_DEFAULT 1e-10        /* scaled residual: accelerations / g, rates / (|x| + 1e-3) */
#define MG_EQ_FD_STEP 1e-7             /* forward-difference step, relative to max(|x|, 1e-3) */
#define MG_EQ_STEP_MAX 1e-3            /* m, rad: largest step of a mechanical coordinate */
#define MG_EQ_SETTLE_TIME 200.0        /* s, integration limit of MG_EQ_INTEGRATE */
#define MG_EQ_SETTLE_KINETIC 1e-6      /* J, its kinetic-energy threshold (unless the scenario's) */

typedef struct mgEquilibriumOptions {
  int method;          /* mgtEquilibrium */
  int problem;         /* mgtEqProblem */
  int maxit;           /* Newton iterations (<= 0: default) */
  double tol;          /* scaled residual (<= 0: default) */
  double t;            /* s, time of the equations (vehicle positions on the track; 0) */
} mgEquilibriumOptions;

/* Defaults: MG_EQ_AUTO, MG_EQP_FULL, MG_EQ_MAXIT_DEFAULT, MG_EQ_TOL_DEFAULT. */
void mg_equilibrium_options_default(mgEquilibriumOptions* o);

typedef struct mgEquilibriumInfo {
  int method;          /* mgtEquilibrium actually used */
  int iterations;      /* Newton iterations */
  double residual;     /* largest scaled residual (Newton) */
  double t_settle;     /* s, integration time (MG_EQ_INTEGRATE) */
  double kinetic;      /* J, kinetic energy at the end */
} mgEquilibriumInfo;

/* Find the equilibrium from d->x; d->x receives it (MECHANICS: also the last
 * iterate when Newton does not converge) and d the evaluated quantities.
 * Returns MG_OK or a negative status with a message. */
int mg_equilibrium_solve(const mgModel* m, mgData* d, const mgEquilibriumOptions* o,
                         mgEquilibriumInfo* info, char* msg, size_t msgsz);

/* mg_equilibrium_solve of the full problem with `method` and the defaults. */
int mg_equilibrium(const mgModel* m, mgData* d, int method, mgEquilibriumInfo* info, char* msg,
                   size_t msgsz);

/* The start of a run in the static equilibrium on the actual track
 * (`scenario: start: equilibrium`, docs/model-format.md): every state
 * equation at rest at time t0 with the vehicles where they are at t0, the
 * guideway at the magnet points as it is there (irregularities; a
 * monolithic structure's deflection under the vehicles is solved with them)
 * but at rest (its rates taken as 0), velocities 0. Newton from d->x; d->x
 * receives the start state. A partitioned structure is at rest and
 * undeflected at t0. What a static state cannot hold is the vehicle's
 * dynamic response to the track before t0; `scenario: settle_time: T` runs
 * the vehicles over the T s of track before their start (from t0 - T, not
 * recorded) for that (mg_sim_settle_time).
 * Called by maglev run, sweep and the Python module when the model asks for
 * it (the solver layer cannot call this layer). Returns MG_OK or a status
 * with a message. */
int mg_start_equilibrium(const mgModel* m, mgData* d, double t0, char* msg, size_t msgsz);

/* The settle time of m (scenario settle_time) rounded up to whole output
 * intervals at `rate` [Hz], s: a run starts at t0 - this with the vehicles
 * that far behind, and records from t0 (maglev run, sweep, Python). */
double mg_sim_settle_time(const mgModel* m, double rate);

/* A = df/dx (nx x nx, column-major) at (t = 0, d->x). Returns MG_OK or a status. */
int mg_linearize(const mgModel* m, mgData* d, double* A);

#ifdef __cplusplus
}
#endif
#endif
