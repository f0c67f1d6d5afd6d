/* Partitioned vehicle-guideway solution (partitioned.c). */
#ifndef MAGLEV_SOLVER_PARTITIONED_H
#define MAGLEV_SOLVER_PARTITIONED_H

#include <stddef.h>

#include "maglev/sim.h"

/* The separated iterative approach of seed 000 §4; called by mg_simulate for
 * models with a structure and solver.coupling = partitioned. */
int mg_simulate_partitioned(const mgModel* m, mgData* d, const mgSimOptions* opt, mgOutputFn out,
                            void* ctx, mgSimStats* stats, char* msg, size_t msgsz);

#endif
