/* Eigenvalues, eigenvectors and the mode table (see include/maglev/linear.h). */
#include <lapacke.h>
#include <math.h>
#include <string.h>

#include "maglev/linear.h"
#include "maglev/status.h"

/* optimal LAPACK dgeev work length with right eigenvectors (at least 4n) */
static size_t geev_lwork(int n) {
  double q = 0, dummy = 0;
  lapack_int info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'V', n, &dummy, n, &dummy, &dummy,
                                       &dummy, 1, &dummy, n, &q, -1);
  size_t lw = (info == 0 && q > 0) ? (size_t)q : 0;
  if (lw < 4 * (size_t)n) lw = 4 * (size_t)n;
  return lw;
}

size_t mg_eig_work_size(int n) {
  if (n <= 0) return 0;
  return (size_t)n * n + geev_lwork(n);
}

int mg_eig(int n, const double* A, double* wr, double* wi, double* vr, double* work) {
  if (n <= 0 || !A || !wr || !wi || !work) return MG_ERR_INPUT;
  size_t nn = (size_t)n * n;
  for (size_t k = 0; k < nn; k++)
    if (!isfinite(A[k])) return MG_ERR_NONFINITE;
  double* a = work;
  memcpy(a, A, sizeof(double) * nn);
  double dummy = 0;
  lapack_int info =
      LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', vr ? 'V' : 'N', n, a, n, wr, wi, &dummy, 1,
                         vr ? vr : &dummy, vr ? n : 1, work + nn, (lapack_int)geev_lwork(n));
  return info == 0 ? MG_OK : MG_ERR_LAPACK;
}

int mg_eig_unstable(int n, const double* wr, const double* wi, double tol, int* idx, int maxidx) {
  if (n < 0 || !wr || !wi || (maxidx > 0 && !idx) || !isfinite(tol)) return MG_ERR_INPUT;
  int count = 0;
  for (int k = 0; k < n; k++)
    if (wr[k] > tol) {
      if (count < maxidx) idx[count] = k;
      count++;
    }
  return count;
}

size_t mg_modes_work_size(int n) {
  if (n <= 0) return 0;
  return mg_eig_work_size(n) + (size_t)n * n + 3 * (size_t)n;
}

/* sort key comparison: 1 if a goes before b */
static int mode_before(const mgMode* a, const mgMode* b, mgtModeSort sort) {
  switch (sort) {
    case MG_MODE_SORT_REAL:
      return a->re > b->re;
    case MG_MODE_SORT_DAMPING:
      if (a->damping != b->damping) return a->damping < b->damping;
      return a->freq_hz < b->freq_hz;
    case MG_MODE_SORT_FREQ:
    default:
      /* pairs by increasing frequency, real modes last by decreasing real part */
      if (a->is_pair != b->is_pair) return a->is_pair;
      if (a->is_pair) return a->freq_hz < b->freq_hz;
      return a->re > b->re;
  }
}

int mg_modes_compute(int n, const double* A, mgtModeSort sort, mgMode* modes, int* nmodes,
                     double* wr, double* wi, double* work) {
  if (n <= 0 || !A || !modes || !nmodes || !work) return MG_ERR_INPUT;
  if (sort != MG_MODE_SORT_FREQ && sort != MG_MODE_SORT_REAL && sort != MG_MODE_SORT_DAMPING)
    return MG_ERR_INPUT;
  size_t nn = (size_t)n * n;
  double* vr = work;
  double* er = work + nn;
  double* ei = er + n;
  double* mag = ei + n;
  double* ework = mag + n;
  int rc = mg_eig(n, A, er, ei, vr, ework);
  if (rc != MG_OK) return rc;
  if (wr) memcpy(wr, er, sizeof(double) * (size_t)n);
  if (wi) memcpy(wi, ei, sizeof(double) * (size_t)n);
  const double twopi = 6.283185307179586476925;
  int nm = 0;
  for (int j = 0; j < n; j++) {
    int pair = ei[j] != 0;
    if (pair && ei[j] < 0) continue; /* conjugate handled with its partner */
    mgMode* md = &modes[nm++];
    memset(md, 0, sizeof(*md));
    md->re = er[j];
    md->im = fabs(ei[j]);
    md->is_pair = pair;
    md->eig_index = j;
    md->freq_hz = md->im / twopi;
    double absl = hypot(md->re, md->im);
    if (pair)
      md->damping = -md->re / absl;
    else
      md->damping = md->re > 0 ? -1.0 : 1.0; /* real: +1 decaying (or neutral), -1 growing */
    md->tau = md->re != 0 ? 1.0 / fabs(md->re) : INFINITY;
    /* eigenvector magnitudes: pair j, j+1 is vr[:,j] + i vr[:,j+1] */
    double vmax = 0, vsum = 0;
    for (int i = 0; i < n; i++) {
      double v = vr[(size_t)j * n + i];
      double w = pair && j + 1 < n ? vr[(size_t)(j + 1) * n + i] : 0.0;
      mag[i] = hypot(v, w);
      vmax = fmax(vmax, mag[i]);
      vsum += mag[i] * mag[i];
    }
    /* dominant states: the MG_MODE_NDOM largest magnitudes */
    int nd = n < MG_MODE_NDOM ? n : MG_MODE_NDOM;
    for (int d = 0; d < nd; d++) {
      int best = -1;
      for (int i = 0; i < n; i++) {
        int taken = 0;
        for (int e = 0; e < d; e++) taken |= md->dom_state[e] == i;
        if (!taken && (best < 0 || mag[i] > mag[best])) best = i;
      }
      md->dom_state[d] = best;
      md->dom_mag[d] = vmax > 0 ? mag[best] / vmax : 0;
      md->dom_share[d] = vsum > 0 ? mag[best] * mag[best] / vsum : 0;
    }
    md->ndom = nd;
  }
  /* insertion sort (stable, no allocation) */
  for (int i = 1; i < nm; i++) {
    mgMode key = modes[i];
    int k = i - 1;
    while (k >= 0 && mode_before(&key, &modes[k], sort)) {
      modes[k + 1] = modes[k];
      k--;
    }
    modes[k + 1] = key;
  }
  *nmodes = nm;
  return MG_OK;
}

int mg_modes_write(FILE* fp, const mgMode* modes, int nmodes, const char* const* names) {
  if (!fp || (nmodes > 0 && !modes)) return MG_ERR_IO;
  if (fprintf(fp, "%4s %14s %14s %12s %10s %12s  %s\n", "mode", "re (1/s)", "im (rad/s)",
              "freq (Hz)", "damping", "tau (s)", "dominant states (energy share)") < 0)
    return MG_ERR_IO;
  for (int k = 0; k < nmodes; k++) {
    const mgMode* md = &modes[k];
    if (fprintf(fp, "%4d %14.6g %14.6g %12.6g %10.4f %12.6g ", k + 1, md->re, md->im, md->freq_hz,
                md->damping, md->tau) < 0)
      return MG_ERR_IO;
    for (int d = 0; d < md->ndom; d++) {
      int s = md->dom_state[d];
      int rc = (names && names[s]) ? fprintf(fp, " %s(%.0f%%)", names[s], 100 * md->dom_share[d])
                                   : fprintf(fp, " x%d(%.0f%%)", s, 100 * md->dom_share[d]);
      if (rc < 0) return MG_ERR_IO;
    }
    if (fputc('\n', fp) == EOF) return MG_ERR_IO;
  }
  return MG_OK;
}
