/* Natural modes of a guideway structure with damping, modal masses and
 * participation along a line (struct_modes.h). Shapes are scaled to a
 * largest displacement of 1 with the sign that makes int phi >= 0. */
#include "maglev/struct_modes.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "maglev/status.h"

void mg_struct_modes_free(mgStructModes* md) {
  if (!md) return;
  free(md->mode);
  free(md->s);
  free(md->z);
  free(md->y);
  free(md);
}

/* trapezoid integral of f (n samples at spacing h) */
static double trapz(const double* f, int n, double h) {
  double s = 0;
  for (int i = 0; i < n; i++) s += (i == 0 || i == n - 1 ? 0.5 : 1.0) * f[i];
  return s * h;
}

/* x^T A x of a band matrix (upper storage) */
static double quad_band(const mgBandSystem* sys, const double* A, const double* x, double* tmp) {
  mgu_band_symv(sys->n, sys->kd, sys->ldab, A, 1.0, x, 0.0, tmp);
  double q = 0;
  for (int i = 0; i < sys->n; i++) q += x[i] * tmp[i];
  return q;
}

int mg_struct_modes_compute(const mgStructure* st, int line, int nmax, int ns, mgStructModes** out,
                            char* err, size_t errsz) {
  *out = NULL;
  if (!st || line < 0 || line >= mg_struct_nline(st) || ns < 3) {
    snprintf(err, errsz, "structure modes: bad line %d or sample count %d", line, ns);
    return MG_ERR_INPUT;
  }
  mgBandSystem sys;
  mg_struct_system(st, &sys);
  int n = sys.n, kd = sys.kd, ld = sys.ldab;
  int nm = nmax > 0 && nmax < n ? nmax : n;
  mgStructModes* md = calloc(1, sizeof(*md));
  double* ab = malloc((size_t)ld * n * sizeof(double));
  double* bb = malloc((size_t)ld * n * sizeof(double));
  double* w = malloc((size_t)n * sizeof(double));
  double* Z = malloc((size_t)n * n * sizeof(double));
  double* tmp = malloc((size_t)n * sizeof(double));
  double* phi = malloc((size_t)n * sizeof(double));
  int rc = MG_OK;
  if (md) {
    md->nmode = nm, md->ns = ns, md->line = line;
    md->mode = calloc((size_t)nm, sizeof(*md->mode));
    md->s = malloc((size_t)ns * sizeof(double));
    md->z = malloc((size_t)nm * ns * sizeof(double));
    md->y = malloc((size_t)nm * ns * sizeof(double));
  }
  if (!md || !ab || !bb || !w || !Z || !tmp || !phi || !md->mode || !md->s || !md->z || !md->y) {
    snprintf(err, errsz, "out of memory");
    rc = MG_ERR_MEMORY;
  }
  if (rc == MG_OK) {
    memcpy(ab, sys.K, (size_t)ld * n * sizeof(double));
    memcpy(bb, sys.M, (size_t)ld * n * sizeof(double));
    /* K phi = w^2 M phi, M-orthonormal phi (LAPACK dsbgv, upper band storage) */
    lapack_int info = LAPACKE_dsbgv(LAPACK_COL_MAJOR, 'V', 'U', n, kd, kd, ab, ld, bb, ld, w, Z, n);
    if (info) {
      snprintf(err, errsz, "structure modes: LAPACKE_dsbgv failed (%d)", (int)info);
      rc = MG_ERR_LAPACK;
    }
  }
  double L = rc == MG_OK ? mg_struct_length(st) : 0, h = L / (ns - 1);
  for (int i = 0; rc == MG_OK && i < ns; i++) md->s[i] = i * h;
  for (int k = 0; rc == MG_OK && k < nm; k++) {
    mgStructModeInfo* mi = &md->mode[k];
    memcpy(phi, &Z[(size_t)k * n], (size_t)n * sizeof(double));
    mi->omega = sqrt(fmax(w[k], 0));
    mi->freq_hz = mi->omega / (2 * M_PI);
    double mm = quad_band(&sys, sys.M, phi, tmp);
    mi->damping = mi->omega > 0 ? quad_band(&sys, sys.C, phi, tmp) / (2 * mi->omega * mm) : NAN;
    /* the kind of structure.h for the same frequency */
    mi->kind = -1;
    double best = INFINITY;
    for (int j = 0; j < mg_struct_nfreq(st); j++) {
      mgtModeKind kind;
      double wj = mg_struct_omega(st, j, &kind);
      if (fabs(wj - mi->omega) < best) best = fabs(wj - mi->omega), mi->kind = (int)kind;
    }
    double* zs = &md->z[(size_t)k * ns];
    double* ys = &md->y[(size_t)k * ns];
    double zmax = 0, ymax = 0;
    for (int i = 0; i < ns; i++) {
      double z3[3], y3[3];
      if (mg_struct_sample(st, line, md->s[i], 0, phi, z3, y3)) z3[0] = y3[0] = NAN;
      zs[i] = z3[0];
      ys[i] = y3[0];
      zmax = fmax(zmax, fabs(zs[i]));
      ymax = fmax(ymax, fabs(ys[i]));
    }
    mi->dir = ymax > zmax;
    double amax = mi->dir ? ymax : zmax;
    /* sign: int phi >= 0 (a non-negative participation) */
    const double* sh = mi->dir ? ys : zs;
    double sg = trapz(sh, ns, h) < 0 ? -1 : 1;
    double scale = amax > 0 ? sg / amax : 0;
    for (int i = 0; i < ns; i++) zs[i] *= scale, ys[i] *= scale;
    if (amax > 0) {
      mi->modal_mass = mm * scale * scale;
      sh = mi->dir ? ys : zs;
      double i1 = trapz(sh, ns, h), i2 = 0;
      for (int i = 0; i < ns; i++) i2 += (i == 0 || i == ns - 1 ? 0.5 : 1.0) * sh[i] * sh[i] * h;
      mi->participation = i2 > 0 ? i1 / i2 : NAN;
      mi->eff_mass = i2 > 0 ? i1 * i1 / (L * i2) : NAN;
    } else {
      mi->modal_mass = mi->participation = mi->eff_mass = NAN;
    }
  }
  free(ab);
  free(bb);
  free(w);
  free(Z);
  free(tmp);
  free(phi);
  if (rc != MG_OK) {
    mg_struct_modes_free(md);
    return rc;
  }
  *out = md;
  return MG_OK;
}
