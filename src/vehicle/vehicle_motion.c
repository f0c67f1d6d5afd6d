/* Prescribed reference motion of a vehicle frame along the track. */
#include "maglev/spec.h"
#include "model/model_internal.h"

void mg_vehicle_motion(const mgSpecVehicle* v, double t, double* s, double* vel, double* acc) {
  double dir = v->direction < 0 ? -1.0 : 1.0;
  switch (v->speed_mode) {
    case MG_SPEED_CONSTANT:
      *s = v->x0 + dir * v->speed * t;
      *vel = v->speed;
      *acc = 0;
      return;
    case MG_SPEED_PROFILE: {
      /* speed linear between profile points, constant outside; distance is its integral */
      int n = v->nprofile;
      const double* T = v->profile_t;
      const double* V = v->profile_v;
      double dist = 0;
      if (t <= T[0]) {
        dist = V[0] * t;
        *vel = V[0];
        *acc = 0;
      } else {
        dist = V[0] * T[0];
        int i = 0;
        for (; i < n - 1 && t > T[i + 1]; i++)
          dist += 0.5 * (V[i] + V[i + 1]) * (T[i + 1] - T[i]);
        if (i == n - 1) {
          dist += V[n - 1] * (t - T[n - 1]);
          *vel = V[n - 1];
          *acc = 0;
        } else {
          double a = (V[i + 1] - V[i]) / (T[i + 1] - T[i]), h = t - T[i];
          dist += V[i] * h + 0.5 * a * h * h;
          *vel = V[i] + a * h;
          *acc = a;
        }
      }
      *s = v->x0 + dir * dist;
      return;
    }
    default:
      *s = v->x0;
      *vel = 0;
      *acc = 0;
  }
}
