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

#include <stddef.h>

#include "maglev/data.h"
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

/* Run options (mg_sim_options_default gives the model's scenario values). */
typedef struct mgSimOptions {
  double t0, t1;          /* s, interval */
  double rate;            /* Hz, output sample rate */
  double stop_kinetic;    /* J, 0 = off */
  double stop_min_time;   /* s */
  int stop_on_gap;        /* stop with MG_ERR_LEVITATION when a gap leaves [0, 2 S0] */
} mgSimOptions;

/* The integrator `solver: method: auto` chooses for a model: when every
 * state is mechanical or structural (no magnet coils, controller or sensor
 * states, no contacts, no sampled controllers) MG_METHOD_EXP if the state
 * holds a diagonal structure system (monolithic modal_spans, or a reduced
 * fe_girder), else MG_METHOD_ERK; otherwise MG_METHOD_BDF. */
int mg_sim_auto_method(const mgModel* m);

/* Fill opt with the model's scenario values (t0 = 0, t1 = duration). */
void mg_sim_options_default(const mgModel* m, mgSimOptions* opt);

/* Check options: finite, t1 > t0, rate > 0, and the number of samples
 * within MG_SIM_MAX_SAMPLES. Returns MG_OK or MG_ERR_INPUT with a message. */
#define MG_SIM_MAX_SAMPLES 100000000L
int mg_sim_options_check(const mgSimOptions* opt, char* msg, size_t msgsz);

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
