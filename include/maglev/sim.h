/* maglev: time simulation with SUNDIALS CVODE. */
#ifndef MAGLEV_SIM_H
#define MAGLEV_SIM_H

#include <stddef.h>

#include "maglev/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Called at every output sample after mg_eval at that time; return non-zero to stop. */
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

/* Default options from the model's scenario. */
mgSimOptions mg_sim_options_default(const mgModel* m);

/* Integrate from the data's current state. Calls out() at t0 and every
 * 1/rate. Returns MG_OK, MG_STOP_KINETIC, or a negative status; on failure
 * msg holds "t = ...: element: cause". */
int mg_simulate(const mgModel* m, mgData* d, const mgSimOptions* opt, mgOutputFn out, void* ctx,
                mgSimStats* stats, char* msg, size_t msgsz);

#ifdef __cplusplus
}
#endif
#endif
