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

/* ---- infinite guideway: a ring of recycled spans (seed 003 Fig. 4) -------
 * A modal_spans structure with ring: true is reused as the vehicle goes:
 * chainage so = s - structure_origin >= 0 maps to so mod length (so < 0 is
 * rigid, as before any structure). Physical span j (0, 1, 2, ...) is ring
 * span j mod n. The solvers keep an mgRing: each ring span holds one
 * physical span; once every magnet (with its length) has left the held span
 * and no magnet is yet on its next image j + n, the span is recycled: its
 * modal states are zeroed (the caller does it in its state) and it holds
 * j + n. Exact for simply supported spans: a span without load has no
 * influence on the vehicle. */
#include "maglev/structure.h"

typedef struct mgRing {
  int on;                       /* 1: the structure is a ring */
  int n;                        /* spans in the ring */
  long held[MG_STRUCT_MAXSPAN]; /* physical span held by each ring span */
  long nreset;                  /* spans recycled so far */
} mgRing;

/* Initialise r at time t (vehicles' positions at t; structure at rest).
 * r->on = 0 without a ring structure. */
void mg_ring_begin(const mgModel* m, double t, mgRing* r);

/* Spans to recycle at time t: their ring indices in list (n entries at
 * most); returns their number, or MG_ERR_INPUT with a message if a vehicle
 * already reaches the next image of a span it has not yet left (the ring
 * is too short for the train). */
int mg_ring_update(const mgModel* m, double t, mgRing* r, int* list, char* msg, size_t msgsz);

/* Physical span index at structure chainage so (ring or not), -1 off the
 * structure; *k0 (may be NULL) the structure span holding it. */
long mg_guideway_phys_span(const mgModel* m, double so, int* k0);

/* Channel "<structure>.under.*" (comp 0: physical span index carrying the
 * reference point of vehicle 0, 1..3: midspan z, vz, az of that span in
 * track axes, z up); NAN without structure state. */
double mg_guideway_under(const mgModel* m, const mgData* d, int comp);

#endif
