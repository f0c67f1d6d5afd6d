/* Internal helpers shared by the model compiler and the evaluators. */
#ifndef MAGLEV_MODEL_INTERNAL_H
#define MAGLEV_MODEL_INTERNAL_H

#include <stddef.h>

#include "maglev/model.h"

/* Map of point p (body frame, from the CG) of `body` (MG_TRACK_BODY: none). */
void mg_point_map_make(const mgModel* m, int body, const double p[3], mgPointMap* pm);

/* State layout, element maps and the initial state (model_layout.c). */
int mg_model_layout(mgModel* m, char* err, size_t errsz);

/* Output channel list (model_channels.c). */
int mg_model_channels(mgModel* m, char* err, size_t errsz);

/* Name of DOF axis 0..5 ("x" .. "yaw"). */
const char* mg_dof_name(int axis);

/* out = P . u for a 3x6 map (u indexed through dof, missing coordinates 0) */
static inline void mg_map_apply(const double* P, const int* dof, const double* q, double out[3]) {
  out[0] = out[1] = out[2] = 0;
  for (int j = 0; j < 6; j++) {
    if (dof[j] < 0) continue;
    double v = q[dof[j]];
    out[0] += P[j] * v;
    out[1] += P[6 + j] * v;
    out[2] += P[12 + j] * v;
  }
}

/* Q += P^T f */
static inline void mg_map_addT(const double* P, const int* dof, const double f[3], double* Q) {
  for (int j = 0; j < 6; j++) {
    if (dof[j] < 0) continue;
    Q[dof[j]] += P[j] * f[0] + P[6 + j] * f[1] + P[12 + j] * f[2];
  }
}

static inline double mg_dot3(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Vehicle reference motion at time t: chainage, speed, acceleration (seed 004 §29.8.5). */
void mg_vehicle_motion(const mgSpecVehicle* v, double t, double* s, double* vel, double* acc);

#endif
