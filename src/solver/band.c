/* Symmetric band storage utilities (LAPACK upper band layout). */
#include "maglev/band.h"

void mgu_band_symv(int n, int kd, int ldab, const double* ab, double alpha, const double* x,
                   double beta, double* y) {
  for (int i = 0; i < n; i++) y[i] = (beta == 0.0) ? 0.0 : beta * y[i];
  for (int j = 0; j < n; j++) {
    const double* col = ab + (long)j * ldab + kd - j;  // col[i] = A(i,j)
    int i0 = j - kd > 0 ? j - kd : 0;
    double sum = 0.0, axj = alpha * x[j];
    for (int i = i0; i < j; i++) {
      y[i] += axj * col[i];
      sum += col[i] * x[i];
    }
    y[j] += axj * col[j] + alpha * sum;
  }
}

double mgu_band_get(int kd, int ldab, const double* ab, int i, int j) {
  if (i > j) {
    int t = i;
    i = j;
    j = t;
  }
  if (j - i > kd) return 0.0;
  return ab[kd + i - j + (long)j * ldab];
}

void mgu_band_add(int kd, int ldab, double* ab, int i, int j, double v) {
  if (i > j) {
    int t = i;
    i = j;
    j = t;
  }
  ab[kd + i - j + (long)j * ldab] += v;
}

void mgu_band_cholsolve(int n, int kd, int ldab, const double* u, double* b) {
  // U^T z = b (forward), then U x = z (backward); U(i,j) = u[kd + i - j + j*ldab]
  for (int j = 0; j < n; j++) {
    const double* col = u + (long)j * ldab + kd - j;
    int i0 = j - kd > 0 ? j - kd : 0;
    double s = b[j];
    for (int i = i0; i < j; i++) s -= col[i] * b[i];
    b[j] = s / col[j];
  }
  for (int j = n - 1; j >= 0; j--) {
    const double* col = u + (long)j * ldab + kd - j;
    int i0 = j - kd > 0 ? j - kd : 0;
    double xj = b[j] / col[j];
    b[j] = xj;
    for (int i = i0; i < j; i++) b[i] -= col[i] * xj;
  }
}
