/* Root locus over a parameter sweep (seed 004 sec. 29.9.3; see
 * include/maglev/linear.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/linear.h"
#include "maglev/status.h"

/* largest number of bisection steps (a double bracket cannot shrink further) */
#define RL_MAX_BISECT 2000

int mg_rootlocus_create(int n, int npts, mgRootLocus** out) {
  if (!out) return MG_ERR_INPUT;
  *out = NULL;
  if (n <= 0 || npts < 2) return MG_ERR_INPUT;
  mgRootLocus* rl = calloc(1, sizeof(*rl));
  if (!rl) return MG_ERR_MEMORY;
  rl->n = n;
  rl->npts = npts;
  size_t nk = (size_t)n * npts;
  rl->p = calloc((size_t)npts, sizeof(double));
  rl->re = calloc(nk, sizeof(double));
  rl->im = calloc(nk, sizeof(double));
  rl->A = calloc((size_t)n * n, sizeof(double));
  rl->wr = calloc((size_t)n, sizeof(double));
  rl->wi = calloc((size_t)n, sizeof(double));
  rl->work = calloc(mg_eig_work_size(n), sizeof(double));
  rl->used = calloc(2 * (size_t)n, sizeof(int));
  if (!rl->p || !rl->re || !rl->im || !rl->A || !rl->wr || !rl->wi || !rl->work || !rl->used) {
    mg_rootlocus_free(rl);
    return MG_ERR_MEMORY;
  }
  *out = rl;
  return MG_OK;
}

void mg_rootlocus_free(mgRootLocus* rl) {
  if (!rl) return;
  free(rl->p);
  free(rl->re);
  free(rl->im);
  free(rl->A);
  free(rl->wr);
  free(rl->wi);
  free(rl->work);
  free(rl->used);
  free(rl);
}

/* eigenvalues of A(p) into rl->wr, rl->wi */
static int eig_at(mgRootLocus* rl, mgBuildAFn build, void* ctx, double p) {
  if (build(p, rl->A, ctx) != 0) return MG_ERR_CALLBACK;
  return mg_eig(rl->n, rl->A, rl->wr, rl->wi, NULL, rl->work);
}

/* assign the eigenvalues at point k to branches: greedy nearest neighbour to
 * the prediction from points k-1 (and k-2: linear extrapolation, so that
 * branches that cross keep their direction) */
static void match(mgRootLocus* rl, int k) {
  int n = rl->n, np = rl->npts;
  int* bdone = rl->used;
  int* eused = rl->used + n;
  memset(rl->used, 0, sizeof(int) * 2 * (size_t)n);
  for (int step = 0; step < n; step++) {
    double best = INFINITY;
    int bb = -1, be = -1;
    for (int b = 0; b < n; b++) {
      if (bdone[b]) continue;
      double pr = rl->re[(size_t)b * np + k - 1], pi = rl->im[(size_t)b * np + k - 1];
      if (k >= 2) {
        pr = 2 * pr - rl->re[(size_t)b * np + k - 2];
        pi = 2 * pi - rl->im[(size_t)b * np + k - 2];
      }
      for (int e = 0; e < n; e++) {
        if (eused[e]) continue;
        double d = hypot(rl->wr[e] - pr, rl->wi[e] - pi);
        if (d < best || bb < 0) {
          best = d;
          bb = b;
          be = e;
        }
      }
    }
    bdone[bb] = 1;
    eused[be] = 1;
    rl->re[(size_t)bb * np + k] = rl->wr[be];
    rl->im[(size_t)bb * np + k] = rl->wi[be];
  }
}

int mg_rootlocus_sweep(mgRootLocus* rl, mgBuildAFn build, void* ctx, double a, double b) {
  if (!rl || !build || !isfinite(a) || !isfinite(b) || a == b) return MG_ERR_INPUT;
  int n = rl->n, np = rl->npts;
  rl->nfilled = 0;
  for (int k = 0; k < np; k++) {
    /* the end point exactly b */
    double p = (k == np - 1) ? b : a + (b - a) * (double)k / (double)(np - 1);
    int rc = eig_at(rl, build, ctx, p);
    if (rc != MG_OK) return rc;
    rl->p[k] = p;
    if (k == 0) {
      for (int e = 0; e < n; e++) {
        rl->re[(size_t)e * np] = rl->wr[e];
        rl->im[(size_t)e * np] = rl->wi[e];
      }
    } else {
      match(rl, k);
    }
    rl->nfilled = k + 1;
  }
  return MG_OK;
}

int mg_rootlocus_write_csv(const mgRootLocus* rl, FILE* fp) {
  if (!rl || !fp) return MG_ERR_IO;
  const double twopi = 6.283185307179586476925;
  if (fputs("parameter,index,re,im,freq_hz,damping\n", fp) < 0) return MG_ERR_IO;
  for (int k = 0; k < rl->nfilled; k++)
    for (int b = 0; b < rl->n; b++) {
      double re = rl->re[(size_t)b * rl->npts + k], im = rl->im[(size_t)b * rl->npts + k];
      double absl = hypot(re, im);
      /* damping ratio -re/|lambda| (real roots: +-1; lambda = 0: 0) */
      double zeta = absl > 0 ? -re / absl : 0.0;
      if (fprintf(fp, "%.17g,%d,%.17g,%.17g,%.17g,%.17g\n", rl->p[k], b, re, im, fabs(im) / twopi,
                  zeta) < 0)
        return MG_ERR_IO;
    }
  return MG_OK;
}

int mg_rootlocus_max_re(mgRootLocus* rl, mgBuildAFn build, void* ctx, double p, double* max_re) {
  if (!rl || !build || !max_re || !isfinite(p)) return MG_ERR_INPUT;
  int rc = eig_at(rl, build, ctx, p);
  if (rc != MG_OK) return rc;
  double m = -INFINITY;
  for (int e = 0; e < rl->n; e++) m = fmax(m, rl->wr[e]);
  *max_re = m;
  return MG_OK;
}

/* largest real part at sweep point k */
static double sweep_max_re(const mgRootLocus* rl, int k) {
  double m = -INFINITY;
  for (int b = 0; b < rl->n; b++) m = fmax(m, rl->re[(size_t)b * rl->npts + k]);
  return m;
}

int mg_rootlocus_crossing(mgRootLocus* rl, mgBuildAFn build, void* ctx, double tol, int* found,
                          double* pcross, int* dir) {
  if (!rl || !build || !found || !pcross || !(tol > 0) || rl->nfilled < 2) return MG_ERR_INPUT;
  *found = 0;
  for (int k = 0; k + 1 < rl->nfilled; k++) {
    double f0 = sweep_max_re(rl, k), f1 = sweep_max_re(rl, k + 1);
    if ((f0 > 0) == (f1 > 0)) continue;
    /* bisection keeping lo on the side of f0's sign */
    double lo = rl->p[k], hi = rl->p[k + 1];
    int lo_pos = f0 > 0;
    for (int it = 0; it < RL_MAX_BISECT && fabs(hi - lo) > tol; it++) {
      double mid = 0.5 * (lo + hi), fm;
      if (mid == lo || mid == hi) break;
      int rc = mg_rootlocus_max_re(rl, build, ctx, mid, &fm);
      if (rc != MG_OK) return rc;
      if ((fm > 0) == lo_pos)
        lo = mid;
      else
        hi = mid;
    }
    *pcross = 0.5 * (lo + hi);
    *found = 1;
    /* direction with increasing p */
    int up = rl->p[k + 1] > rl->p[k];
    if (dir) *dir = ((f1 > 0) == up) ? +1 : -1;
    return MG_OK;
  }
  return MG_OK;
}
