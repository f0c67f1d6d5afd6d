/* maglev: time simulation.
 *
 * One driver (mg_simulate, the lifecycle of mgSim: create / advance / free)
 * runs a model with one of two steppers: the CVODE integrator of the whole
 * state (rigid guideway, or the monolithic vehicle-structure coupling), or
 * the partitioned coupling of seed 000 §4 (Newmark-beta for the structure,
 * CVODE or the precise integration method for the vehicles, iterated per
 * step). The driver owns what both share: output samples, the non-finite
 * scan, the gap check, the recycling of infinite-guideway spans, the stop
 * criteria, statistics and warnings. Every default is a named constant here. */
#ifndef MAGLEV_SIM_H
#define MAGLEV_SIM_H

#include <signal.h>
#include <stddef.h>

#include "maglev/data.h"
#include "maglev/limits.h"
#include "maglev/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- defaults of the solver section (model-format.md) ------------------- */
#define MG_SIM_MAX_STEPS_DEFAULT 100000   /* CVODE internal steps per output interval */
#define MG_COUPLING_OMEGA_DEFAULT 1.0     /* fixed relaxation factor / Aitken start */
#define MG_COUPLING_MAXIT_DEFAULT 20      /* coupling iterations per step */
#define MG_COUPLING_TOL_DEFAULT 1e-8      /* m, structure displacement change that ends them */
#define MG_AITKEN_OMEGA_MAX 10.0          /* |omega| above it restarts Aitken at omega */
/* structural tolerances (not options) */
#define MG_GAP_SLACK 1e-12                /* relative to S0: rounding allowed at the gap bounds */
#define MG_GAP_LOST_FRAC 0.02             /* a solver failure with a gap within 2 % of S0 of a bound
                                             is a loss of levitation (status levitation_lost) */
#define MG_TIME_EPS 1e-14                 /* relative: sample times on the step grid */
#define MG_JAC_REUSE_MAX 20               /* partitioned CVODE: coupling steps a Jacobian is kept */

/* Called at every output sample after the outputs at that time are
 * evaluated; return non-zero to stop (status MG_ERR_INTERRUPT). */
typedef int (*mgOutputFn)(const mgModel* m, const mgData* d, void* ctx);

/* Solver statistics of a run. */
typedef struct mgSimStats {
  long steps, rhs_evals, jac_evals, lin_setups, err_fails, nonlin_iters, nonlin_fails;
  long roots;
  double last_step;       /* s */
  double t_end;           /* s, time reached */
  long samples;           /* output rows written */
  /* partitioned coupling (seed 000 §4) */
  long cpl_steps;         /* coupling time steps */
  long cpl_iters;         /* iterations in all steps */
  int cpl_iters_max;      /* most iterations in one step */
  double cpl_res_max;     /* m, largest converged residual */
  long cpl_nonconv;       /* steps that did not converge (warned) */
  double cpl_t_vehicle;   /* s, wall time in the vehicle integration */
  double cpl_t_structure; /* s, wall time in the structure solution */
  int cpl_pim_blocks;     /* PIM: independent vehicle blocks, distinct exponentials */
  int cpl_pim_distinct;
  long ring_resets;       /* infinite guideway: spans recycled */
} mgSimStats;

struct mgSim;

/* Called at every checkpoint time (mg_sim_checkpoint_write saves the
 * simulation there); return non-zero to stop the run (status MG_ERR_IO). */
typedef int (*mgCheckpointFn)(const struct mgSim* sim, void* ctx);

/* Run options (mg_sim_options_default gives the model's scenario values;
 * every field is checked by mg_sim_options_check). */
typedef struct mgSimOptions {
  double t0, t1;          /* s, interval (finite, t0 <= t1) */
  double rate;            /* Hz, output sample rate (finite, > 0) */
  double stop_kinetic;    /* J, 0 = off (finite, >= 0) */
  double stop_min_time;   /* s (finite) */
  int stop_on_gap;        /* 0 or 1: stop with MG_ERR_LEVITATION when a gap leaves [0, 2 S0] */
  int stop_on_touchdown;  /* 0 or 1: stop with MG_ERR_TOUCHDOWN when a contact point touches down */
  /* checkpoints (docs/reliability.md, "Checkpoint and restart"): every
   * checkpoint_every seconds of simulated time, rounded to a whole number of
   * output intervals, the integrator is re-created from the state there (so
   * that a run restarted from it follows the same sequence) and checkpoint()
   * is called; 0 = off (finite, >= 0; > 0 needs checkpoint and at least one
   * output interval) */
  double checkpoint_every; /* s */
  mgCheckpointFn checkpoint;
  void* checkpoint_ctx;
  /* non-NULL: read after every step; non-zero ends the run with
   * MG_ERR_INTERRUPT (a signal handler sets it) */
  const volatile sig_atomic_t* interrupt;
} mgSimOptions;

/* The integrator `solver: method: auto` chooses for a model: when every
 * state is mechanical or structural (no magnet coils, controller or sensor
 * states, no contacts, no sampled controllers) MG_METHOD_EXP if the state
 * holds a diagonal structure system (monolithic modal_spans, or a reduced
 * fe_girder), else MG_METHOD_ERK; otherwise MG_METHOD_BDF. */
int mg_sim_auto_method(const mgModel* m);

/* Fill opt with the model's scenario values (t0 = 0, t1 = duration). */
void mg_sim_options_default(const mgModel* m, mgSimOptions* opt);

/* Check every field of the options: finite times with t0 <= t1, a finite
 * rate > 0, at most MG_SIM_MAX_SAMPLES rows, stop_kinetic finite and >= 0,
 * stop_min_time finite, stop_on_gap and stop_on_touchdown 0 or 1,
 * checkpoint_every finite, >= 0
 * and (if > 0) at least one output interval with a checkpoint function.
 * Returns MG_OK or MG_ERR_INPUT with a message naming the field. */
#define MG_SIM_MAX_SAMPLES MG_LIMIT_ROWS
int mg_sim_options_check(const mgSimOptions* opt, char* msg, size_t msgsz);

/* mg_sim_options_check and the run budget of the model with these options:
 * fixed-step steppers (rk4, partitioned) at most MG_LIMIT_FIXED_STEPS steps. */
int mg_sim_check(const mgModel* m, const mgSimOptions* opt, char* msg, size_t msgsz);

/* A simulation in progress (the integrator memory of one mgData). */
typedef struct mgSim mgSim;

/* Create a simulation of d's current state from opt->t0; evaluates and
 * reports (out) the initial sample. Returns MG_OK, or a negative status with
 * `t = ...: element: cause` in msg (*out NULL). */
int mg_sim_create(const mgModel* m, mgData* d, const mgSimOptions* opt, mgOutputFn out,
                  void* ctx, mgSim** sim, char* msg, size_t msgsz);

/* Advance to t_stop (<= opt->t1), reporting every output sample on the way.
 * Returns MG_OK (reached), MG_STOP_KINETIC, or a negative status with msg. */
int mg_sim_advance(mgSim* sim, double t_stop, char* msg, size_t msgsz);

/* Statistics so far. */
void mg_sim_stats(const mgSim* sim, mgSimStats* st);

/* Free a simulation (NULL is fine); the data keeps the last state. */
void mg_sim_free(mgSim* sim);

/* Write the simulation's state at its current time (a checkpoint time:
 * call it from the mgCheckpointFn) to path, atomically (a temporary file in
 * the same directory, synced and renamed): time, output and controller
 * sample indices, the state vector, the sampled controllers' memory, the
 * ring of recycled spans, the stepper's own state (partitioned: structure
 * and step), a fingerprint of the model and a checksum. Returns MG_OK or
 * MG_ERR_IO with a message. */
int mg_sim_checkpoint_write(const mgSim* sim, const char* path, char* msg, size_t msgsz);

/* mg_sim_create from a checkpoint written by the same model with the same
 * rate and t0 (t1 >= its time): the simulation continues at the checkpoint's
 * time with its state; out() is called for the samples after that time (the
 * one at it was reported by the run that wrote it). With the writing run's
 * checkpoint_every (mg_sim_checkpoint_info) the rows are those of that run
 * bit for bit; with another, they may differ in the last digits after the
 * next checkpoint of either run (each re-creates its stepper there). Returns
 * MG_OK, or MG_ERR_IO (unreadable, truncated, checksum) / MG_ERR_INPUT
 * (another model or options) with a message. */
int mg_sim_restart(const mgModel* m, mgData* d, const mgSimOptions* opt, const char* path,
                   mgOutputFn out, void* ctx, mgSim** sim, char* msg, size_t msgsz);

/* Time of a checkpoint file (s) and the checkpoint_every of the run that
 * wrote it (s), for callers choosing options; MG_OK or MG_ERR_IO with a
 * message. */
int mg_sim_checkpoint_info(const char* path, double* t, double* every, char* msg, size_t msgsz);

/* Integrate from the data's current state: mg_sim_create, mg_sim_advance to
 * opt->t1, mg_sim_stats, mg_sim_free. Calls out() at t0 and every 1/rate.
 * Returns MG_OK, MG_STOP_KINETIC, or a negative status; on failure msg holds
 * "t = ...: element: cause". */
int mg_simulate(const mgModel* m, mgData* d, const mgSimOptions* opt, mgOutputFn out, void* ctx,
                mgSimStats* stats, char* msg, size_t msgsz);

#ifdef __cplusplus
}
#endif
#endif
