/* Disturbance loads on a body's CG (seed 001 §2.1.3, eqs 12 and 16): the
 * cross-wind side force F_w(t) and yaw moment M_w(t) as a 1 - cosine gust, a
 * (ramped) step or a table, scaled by the element's peak force and moment. */
#include <math.h>

#include "vehicle/forward_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

double mg_disturbance_factor(const mgModel* m, int k, double t) {
  double t0 = m->dist_t0[k], T = m->dist_T[k], tau = t - t0;
  switch (m->dist_shape[k]) {
    case MG_DIST_COSINE: /* 1 - cosine gust of length T */
      return tau < 0 || tau > T ? 0.0 : 0.5 * (1 - cos(2 * M_PI * tau / T));
    case MG_DIST_STEP:
      if (tau < 0) return 0.0;
      return T > 0 && tau < T ? tau / T : 1.0;
    default: { /* table: linear between its points, held outside */
      int n = m->dist_ntab[k];
      const double* tt = &m->dtab_t[m->dist_tab0[k]];
      const double* g = &m->dtab_g[m->dist_tab0[k]];
      if (t <= tt[0]) return g[0];
      if (t >= tt[n - 1]) return g[n - 1];
      int lo = 0, hi = n - 1;
      while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (tt[mid] <= t) lo = mid; else hi = mid;
      }
      return g[lo] + (g[hi] - g[lo]) * (t - tt[lo]) / (tt[hi] - tt[lo]);
    }
  }
}

void mg_disturbance_forces(const mgModel* m, mgData* d, double t, const double* q, double* Q) {
  for (int k = 0; k < m->z.ndist; k++) {
    double g = mg_disturbance_factor(m, k, t);
    if (g == 0) continue;
    int b = m->dist_body[k];
    const double *F = &m->dist_force[3 * k], *M = &m->dist_moment[3 * k];
    double f[3] = {g * F[0], g * F[1], g * F[2]}, mo[3] = {g * M[0], g * M[1], g * M[2]};
    const mgPointMap* cg = &m->body_cg[b];
    if (m->body_exact[b]) { /* the force at the CG; the moment on the body rates (eq. 16) */
      const double zero[3] = {0, 0, 0};
      mg_exact_force(m, b, zero, q, f, Q);
    } else {
      mg_apply_force(m, d, cg, b, f, Q);
    }
    mg_map_addT(cg->R, cg->dof, mo, Q);
  }
}
