/* Partitioned coupling iteration (coupling.h). */
#include "solver/coupling.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/sim.h"
#include "maglev/spec.h"
#include "maglev/status.h"

int mg_coupling_create(int n, int relax, double omega, int maxit, double tol, mgCoupling** out) {
  *out = NULL;
  mgCoupling* c = calloc(1, sizeof(*c));
  if (!c) return MG_ERR_MEMORY;
  c->n = n;
  c->relax = relax;
  c->omega0 = omega > 0 ? omega : MG_COUPLING_OMEGA_DEFAULT;
  c->maxit = maxit > 0 ? maxit : MG_COUPLING_MAXIT_DEFAULT;
  c->tol = tol > 0 ? tol : MG_COUPLING_TOL_DEFAULT;
  size_t ns = (size_t)n + 1;
  double** b[] = {&c->Yg, &c->Vg, &c->Ag, &c->gr, &c->grp};
  for (size_t i = 0; i < sizeof(b) / sizeof(b[0]); i++) {
    *b[i] = calloc(ns, sizeof(double));
    if (!*b[i]) {
      mg_coupling_free(c);
      return MG_ERR_MEMORY;
    }
  }
  *out = c;
  return MG_OK;
}

void mg_coupling_free(mgCoupling* c) {
  if (!c) return;
  free(c->Yg);
  free(c->Vg);
  free(c->Ag);
  free(c->gr);
  free(c->grp);
  free(c);
}

void mg_coupling_set(mgCoupling* c, const double* Y, const double* V, const double* A) {
  size_t sz = (size_t)c->n * sizeof(double);
  memcpy(c->Yg, Y, sz);
  memcpy(c->Vg, V, sz);
  memcpy(c->Ag, A, sz);
  c->it = 0;
  c->res = INFINITY;
  c->w = c->omega0;
}

int mg_coupling_test(mgCoupling* c, const double* Yt) {
  double r = 0;
  c->ires = 0;
  for (int i = 0; i < c->n; i++) {
    double e = fabs(Yt[i] - c->Yg[i]);
    if (e > r || !(e == e)) r = e, c->ires = i; /* NaN: named too */
  }
  c->res = r;
  return r <= c->tol;
}

void mg_coupling_iterate(mgCoupling* c, const double* Yt, const double* Vt, const double* At) {
  int n = c->n;
  for (int i = 0; i < n; i++) c->gr[i] = Yt[i] - c->Yg[i];
  if (c->relax == MG_RELAX_NONE) {
    c->w = 1.0;
  } else if (c->relax == MG_RELAX_AITKEN && c->it > 1) {
    /* Aitken: w_k = -w_{k-1} (r_{k-1} . (r_k - r_{k-1})) / |r_k - r_{k-1}|^2 */
    double num = 0, den = 0;
    for (int i = 0; i < n; i++) {
      double dg = c->gr[i] - c->grp[i];
      num += c->grp[i] * dg;
      den += dg * dg;
    }
    if (den > 0) c->w = -c->w * num / den;
    if (!(fabs(c->w) < MG_AITKEN_OMEGA_MAX)) c->w = c->omega0;
  }
  double w = c->w;
  for (int i = 0; i < n; i++) {
    c->grp[i] = c->gr[i];
    c->Yg[i] += w * c->gr[i];
    c->Vg[i] += w * (Vt[i] - c->Vg[i]);
    c->Ag[i] += w * (At[i] - c->Ag[i]);
  }
}
