/* CVODE integrator memory shared by the drivers (cvode_driver.c, partitioned.c). */
#ifndef MAGLEV_SOLVER_CVODE_INTERNAL_H
#define MAGLEV_SOLVER_CVODE_INTERNAL_H

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include "maglev/model.h"
#include "maglev/sim.h"

typedef struct Solver {
  SUNContext ctx;
  void* mem;
  N_Vector y, yout;
  SUNMatrix A;
  SUNLinearSolver LS;
  const mgModel* m;
  mgData* d;
  double* scratch;     /* (nx) derivative scratch for root/output evaluations */
  int* rootpt;         /* (nroot/2) magnet point of each root pair */
  int* rootsfound;     /* (nroot) */
  char cvmsg[512];     /* last message from CVODE's error handler */
  /* partitioned coupling: guideway inputs at t_n (u0) and t_n+1 (u1), NULL otherwise */
  const double* u0;
  const double* u1;
  double tn, dt;
  double* ut;          /* (6 nmagpt) interpolated inputs */
  /* partitioned coupling: Jacobian kept across CVodeReInit (modified Newton) */
  double* jcache;      /* (nx x nx) last Jacobian, NULL: none */
  int jreuse;          /* 1: the next Jacobian request may return jcache */
  long jage;           /* coupling steps since jcache was computed */
} Solver;

/* Create the integrator for d (state d->x at t0) into d->solver. */
int mg_cvode_setup(const mgModel* m, mgData* d, double t0, char* msg, size_t msgsz);

/* Free integrator memory (NULL is fine). */
void mg_solver_free(void* solver);

/* Fill the solver statistics. */
void mg_cvode_stats(const Solver* s, mgSimStats* st, double t);

#endif
