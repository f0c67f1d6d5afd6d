/* The guideway as seen by the vehicle (guideway_runtime.c). */
#ifndef MAGLEV_GUIDEWAY_RUNTIME_H
#define MAGLEV_GUIDEWAY_RUNTIME_H

#include <stddef.h>

#include "maglev/model.h"

/* Compile the structure, irregularities and per-point rail data into m.
 * Called by mg_model_compile after the magnet layout. */
int mg_guideway_compile(mgModel* m, char* err, size_t errsz);

/* Free what mg_guideway_compile allocated. */
void mg_guideway_free(mgModel* m);

/* Chainage, speed and acceleration of every vehicle frame at t. */
void mg_guideway_vehicles(const mgModel* m, mgData* d, double t);

/* Guideway inputs at every magnet point (d->pt_w, pt_s, pt_irr, pt_dirr,
 * pt_beam) from d->u_in, or from d->gY/gV/gA and the irregularities; the
 * acceleration part only when with_acc. */
void mg_guideway_inputs(const mgModel* m, mgData* d, int with_acc);

/* Structure load vector f (nsd) from the magnet forces d->fa, d->fl. */
int mg_guideway_loads(const mgModel* m, mgData* d, double* f);

/* Monolithic coupling: d->st_acc = M^-1 (d->st_f - C gV - K gY). */
void mg_guideway_accel(const mgModel* m, mgData* d);

#endif
