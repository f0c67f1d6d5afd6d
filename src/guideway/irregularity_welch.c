/* Welch PSD estimate with the convention of seed 000 eq. (52): one-sided in
 * Omega [rad/m], so that sum S dOmega over the bins equals the variance. */
#include <fftw3.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "guideway/irregularity_internal.h"

#define MG_PI 3.14159265358979323846

int mg_irr_welch(const double* z, int n, double dx, int nseg, double* omega, double* S,
                 char* err, size_t errsz) {
  if (nseg < 8 || nseg > n) {
    snprintf(err, errsz, "segment length %d must be in 8..%d (number of samples)", nseg, n);
    return -1;
  }
  if (!(dx > 0)) {
    snprintf(err, errsz, "sample spacing must be > 0 (got %g)", dx);
    return -1;
  }
  int nc = nseg / 2 + 1;
  double* y = fftw_malloc(sizeof(double) * (size_t)nseg);
  double* w = fftw_malloc(sizeof(double) * (size_t)nseg);
  fftw_complex* X = fftw_malloc(sizeof(fftw_complex) * (size_t)nc);
  if (!y || !w || !X) {
    fftw_free(y);
    fftw_free(w);
    fftw_free(X);
    snprintf(err, errsz, "out of memory");
    return -1;
  }
  fftw_plan plan = fftw_plan_dft_r2c_1d(nseg, y, X, FFTW_ESTIMATE);
  /* periodic Hann window */
  double u = 0;
  for (int j = 0; j < nseg; j++) {
    w[j] = 0.5 - 0.5 * cos(2.0 * MG_PI * j / nseg);
    u += w[j] * w[j];
  }
  for (int k = 0; k < nc; k++) S[k] = 0;
  int step = nseg / 2, nav = 0;
  for (int j0 = 0; j0 + nseg <= n; j0 += step) {
    double mean = 0;
    for (int j = 0; j < nseg; j++) mean += z[j0 + j];
    mean /= nseg;
    for (int j = 0; j < nseg; j++) y[j] = (z[j0 + j] - mean) * w[j];
    fftw_execute(plan);
    for (int k = 0; k < nc; k++) S[k] += X[k][0] * X[k][0] + X[k][1] * X[k][1];
    nav++;
  }
  /* one-sided in Omega: S = 2 dx |X|^2 / (2 pi sum w^2), DC and Nyquist once */
  for (int k = 0; k < nc; k++) {
    double f = (k == 0 || (nseg % 2 == 0 && k == nseg / 2)) ? 1.0 : 2.0;
    S[k] *= f * dx / (2.0 * MG_PI * u * nav);
    omega[k] = 2.0 * MG_PI * k / (nseg * dx);
  }
  fftw_destroy_plan(plan);
  fftw_free(y);
  fftw_free(w);
  fftw_free(X);
  return nav;
}
