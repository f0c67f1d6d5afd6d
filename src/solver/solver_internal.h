/* Internal interface of the time drivers (src/solver): the simulation
 * object, the stepper type objects behind it, and the pieces the steppers
 * share. The driver (driver.c) owns the loop; a stepper advances the state
 * and reports its statistics. */
#ifndef MAGLEV_SOLVER_INTERNAL_H
#define MAGLEV_SOLVER_INTERNAL_H

#include <stddef.h>

#include "maglev/data.h"
#include "maglev/model.h"
#include "maglev/sim.h"

struct mgSim;

/* Result of one step besides its status. */
typedef struct mgStepEvent {
  int gap_point;  /* >= 0: a gap reached a bound at the step's end (root) */
  int gap_upper;  /* 1: the upper bound 2 S0, 0: zero */
} mgStepEvent;

/* A stepper: an integrator of the model's state behind mgSim. */
typedef struct mgStepperType {
  const char* name;
  /* allocate the integrator memory at sim->t (state sim->d->x); MG_OK or a status */
  int (*create)(struct mgSim* s, char* msg, size_t msgsz);
  /* advance from sim->t by one step (not beyond tout); *tnew the time reached */
  int (*step)(struct mgSim* s, double tout, double* tnew, mgStepEvent* ev, char* msg,
              size_t msgsz);
  /* the state at ts (sim->t_prev < ts <= *tnew) into x; *tused the time it holds */
  int (*state_at)(struct mgSim* s, double ts, double* x, double* tused);
  /* the guideway state for evaluations at the current time (all NULL: own) */
  void (*guideway)(struct mgSim* s, mgGuideway* gw);
  /* zero the states of structure spans list[0..n) (recycled) at sim->t */
  int (*zero_spans)(struct mgSim* s, const int* list, int n, char* msg, size_t msgsz);
  /* the right-hand side changed discontinuously at sim->t (a sampled
   * controller's new drive): restart the integrator there (NULL: nothing to do) */
  int (*restart)(struct mgSim* s, char* msg, size_t msgsz);
  /* d->xdot is f(sim->t, state) with the current drive (the driver evaluated
   * it at a controller sample): the next step may take it as its first stage
   * (NULL: not used) */
  void (*first_stage)(struct mgSim* s, const double* xdot);
  /* add the integrator's statistics to st */
  void (*stats)(const struct mgSim* s, mgSimStats* st);
  /* checkpoints: the stepper's own state beyond d->x (NULL: none), as
   * doubles: their number, save them, load them into a stepper just created
   * at the checkpoint's time */
  size_t (*state_size)(const struct mgSim* s);
  void (*state_save)(const struct mgSim* s, double* buf);
  int (*state_load)(struct mgSim* s, const double* buf, char* msg, size_t msgsz);
  void (*free)(struct mgSim* s);
  int has_roots;  /* 1: gap bounds are event functions of the integrator */
} mgStepperType;

extern const mgStepperType mg_stepper_cvode;   /* stepper_cvode.c */
extern const mgStepperType mg_stepper_coupled; /* stepper_coupled.c */
extern const mgStepperType mg_stepper_erk;     /* stepper_erk.c (method: rk4) */
extern const mgStepperType mg_stepper_erk_adaptive; /* stepper_erk_adaptive.c (method: erk) */
extern const mgStepperType mg_stepper_exp;     /* stepper_exp.c (method: exp) */

/* The fixed step of the rk4 stepper (s): solver.dt, at most the sample period. */
double mg_erk_step_size(const mgModel* m);

/* ---- ring.c: infinite guideway, a ring of recycled spans (seed 003 Fig. 4)
 * A modal_spans structure with ring: true is reused as the vehicle goes:
 * chainage so = s - structure_origin >= 0 maps to so mod length (so < 0 is
 * rigid). Physical span j is ring span j mod n. Once every magnet (with its
 * length) has left the held span and no magnet is yet on its next image
 * j + n, the span is recycled: its modal states are zeroed and it holds
 * j + n. Exact for simply supported spans: an unloaded span has no influence
 * on the vehicle. */
typedef struct mgRing {
  int on;        /* 1: the structure is a ring */
  int n;         /* spans in the ring */
  long* held;    /* (n) physical span held by each ring span */
  int* list;     /* (n) spans recycled by the last update */
  long nreset;   /* spans recycled so far */
} mgRing;

/* Allocate and initialise r at time t with the state x (free vehicles'
 * chainage; r->on = 0 without a ring). */
int mg_ring_create(const mgModel* m, double t, const double* x, mgRing* r);
void mg_ring_free(mgRing* r);

/* Spans to recycle at time t (state x) into r->list; returns their number,
 * or MG_ERR_INPUT with a message when the ring is too short for the train. */
int mg_ring_update(const mgModel* m, double t, const double* x, mgRing* r, char* msg,
                   size_t msgsz);

/* The simulation object. */
struct mgSim {
  const mgModel* m;
  mgData* d;
  mgSimOptions opt;
  mgOutputFn out;
  void* ctx;
  const mgStepperType* type;
  void* impl;             /* the stepper's memory */
  double t;               /* s, time reached */
  double t_prev;          /* s, time before the last step */
  long k;                 /* index of the next output sample */
  double dt_out;          /* s, output interval */
  mgRing ring;
  mgSimStats st;          /* driver statistics (samples, roots, ring, coupling) */
  long ksample;           /* sampled controllers: index of the next sample */
  double next_sample;     /* s, its time (INFINITY: no sampled controllers) */
  int done;               /* 1: stopped (status kept in status) */
  int status;
  long ckpt_every;        /* output intervals between checkpoints (0: none) */
  double next_ckpt;       /* s, the next checkpoint time (INFINITY: none) */
};

/* ---- driver.c: pieces the restart shares */
/* Check the options and the budget, allocate a simulation and choose its
 * stepper (nothing created yet): MG_OK or a status with msg. */
int mg_sim_alloc(const mgModel* m, mgData* d, const mgSimOptions* opt, mgOutputFn out, void* ctx,
                 struct mgSim** sim, char* msg, size_t msgsz);
/* Evaluate the dynamics and outputs at (t, d->x) with the stepper's guideway. */
int mg_sim_evaluate(struct mgSim* s, double t);

/* Re-create the stepper at sim->t from d->x and its own saved state (what a
 * restarted run does at its start): MG_OK or a status with msg. */
int mg_sim_recreate(struct mgSim* s, char* msg, size_t msgsz);
/* The next checkpoint time after sample index k (INFINITY: none). */
double mg_sim_next_checkpoint(const struct mgSim* s, long k);

/* ---- sim_util.c: pieces shared by the driver and the steppers */

/* Name of magnet point p / of state i (never NULL). */
const char* mg_sim_point_name(const mgModel* m, int p);
const char* mg_sim_state_name(const mgModel* m, int i);

/* First enabled magnet point whose gap (d->kin) is outside [0, 2 S0] with
 * the slack MG_GAP_SLACK, or -1. */
int mg_sim_gap_check(const mgModel* m, const mgData* d);

/* First non-finite component of x (nx), or -1. */
int mg_sim_nonfinite(const mgModel* m, const double* x);

/* st += the solver counters of one (steps, evaluations, ...). */
void mg_sim_stats_add(mgSimStats* st, const mgSimStats* one);

/* Monotonic wall clock, s. */
double mg_sim_now(void);

#endif
