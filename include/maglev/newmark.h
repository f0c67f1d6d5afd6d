/* maglev: Newmark-beta integrator for M y'' + C y' + K y = f(t) (band storage).
 *
 * Newmark (1959), seed 000 sec. 3 (bridge equation (40)). The effective
 * stiffness K + a0 M + a1 C is factorised once at creation (LAPACKE_dpbtrf);
 * each step is a trial `predict` (any number of times, e.g. inside a
 * partitioned coupling iteration, with new forces) followed by `commit`.
 * No allocation after creation. The workspace borrows the system matrices. */
#ifndef MAGLEV_NEWMARK_H
#define MAGLEV_NEWMARK_H

#include <stddef.h>

#include "maglev/band.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mgNewmarkOptions {
  double gamma;        // default 1/2 (average acceleration)
  double beta;         // default 1/4
  int allow_unstable;  // 1: accept (gamma, beta) outside the unconditionally stable range
} mgNewmarkOptions;

typedef struct mgNewmark mgNewmark;

/* Default options: gamma = 1/2, beta = 1/4, allow_unstable = 0. */
void mg_newmark_options_default(mgNewmarkOptions* opt);

/* Check options: unconditional stability needs gamma >= 1/2 and
 * beta >= (gamma + 1/2)^2 / 4. Returns MG_OK, or MG_ERR_INPUT with a message
 * (unless allow_unstable; beta <= 0 is always rejected). */
int mg_newmark_check_options(const mgNewmarkOptions* opt, char* err, size_t errsz);

/* Create a workspace for step dt (s) and factorise the effective stiffness.
 * opt NULL = defaults. State starts at zero. Returns MG_OK, MG_ERR_INPUT,
 * MG_ERR_SINGULAR (effective stiffness not positive definite), MG_ERR_MEMORY. */
int mg_newmark_create(const mgBandSystem* sys, double dt, const mgNewmarkOptions* opt,
                      mgNewmark** out, char* err, size_t errsz);

/* Free a workspace (NULL is fine). */
void mg_newmark_free(mgNewmark* nm);

/* Set the committed state: Y, V (NULL = 0) and A from equilibrium
 * M A = f - C V - K Y (f NULL = 0). Uses the mass factor from creation.
 * Also resets the step counter (use it to reset a recycled span, seed 003).
 * Returns MG_OK or MG_ERR_NONFINITE. */
int mg_newmark_set_state(mgNewmark* nm, const double* Y, const double* V, const double* f);

/* Zero the committed Y, V, A of unknowns [first, first + count) — the reset
 * of a recycled span (seed 003) whose DOFs are decoupled from the others
 * and unloaded (modal spans). Discards a pending trial. Returns MG_OK or
 * MG_ERR_INPUT (range outside 0..n). */
int mg_newmark_zero_range(mgNewmark* nm, int first, int count);

/* Trial step with the force at the end of the step f_next (n): computes the
 * trial Y, V, A without committing; copies the trial Y into Y_next if not
 * NULL. May be called repeatedly. Returns MG_OK, or MG_ERR_NONFINITE (NaN/Inf in
 * the trial; the committed state is kept and commit is refused). */
int mg_newmark_predict(mgNewmark* nm, const double* f_next, double* Y_next);

/* Accept the last trial step. Returns MG_OK, or MG_ERR_INPUT without trial. */
int mg_newmark_commit(mgNewmark* nm);

/* Committed state (n each) and trial state (valid after predict). */
const double* mg_newmark_Y(const mgNewmark* nm);
const double* mg_newmark_V(const mgNewmark* nm);
const double* mg_newmark_A(const mgNewmark* nm);
const double* mg_newmark_trial_Y(const mgNewmark* nm);
const double* mg_newmark_trial_V(const mgNewmark* nm);
const double* mg_newmark_trial_A(const mgNewmark* nm);

/* Number of committed steps and the time step. */
long mg_newmark_steps(const mgNewmark* nm);
double mg_newmark_dt(const mgNewmark* nm);

/* Energy 1/2 V'MV + 1/2 Y'KY of the committed state (J). */
double mg_newmark_energy(const mgNewmark* nm);

/* Set the committed state to (Y, V, A) exactly, as saved from
 * mg_newmark_Y/V/A (a checkpoint; n each, NULL: zero). */
void mg_newmark_set_state_exact(mgNewmark* nm, const double* Y, const double* V, const double* A);

#ifdef __cplusplus
}
#endif
#endif
