/* Symmetric band storage utilities (LAPACK upper band layout). */
#include "maglev/band.h"

void mgu_band_symv(int n, int kd, int ldab, const double* ab, double alpha, const double* x,
                   double beta, double* y) {
  if (kd == 0) { /* diagonal (modal systems): the operations below for m = 0 */
    for (int j = 0; j < n; j++) {
      double yj = (beta == 0.0) ? 0.0 : beta * y[j];
      y[j] = yj + (alpha * x[j] * ab[(long)j * ldab] + alpha * (0.0 + 0.0));
    }
    return;
  }
  for (int i = 0; i < n; i++) y[i] = (beta == 0.0) ? 0.0 : beta * y[i];
  // column j holds A(j-kd..j, j): upper part scatters into y, its transpose
  // gathers from x (x and y must not overlap)
  for (int j = 0; j < n; j++) {
    int i0 = j - kd > 0 ? j - kd : 0, m = j - i0;
    const double* restrict col = ab + (long)j * ldab + kd - m;  // col[k] = A(i0+k, j)
    const double* restrict xx = x + i0;
    double* restrict yy = y + i0;
    double axj = alpha * x[j], s0 = 0.0, s1 = 0.0;
    int k = 0;
    for (; k + 1 < m; k += 2) {
      yy[k] += axj * col[k];
      yy[k + 1] += axj * col[k + 1];
      s0 += col[k] * xx[k];
      s1 += col[k + 1] * xx[k + 1];
    }
    for (; k < m; k++) {
      yy[k] += axj * col[k];
      s0 += col[k] * xx[k];
    }
    y[j] += axj * col[m] + alpha * (s0 + s1);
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

void mgu_band_cholsolve(int n, int kd, int ldab, const double* u, const double* dinv, double* b) {
  // U^T z = b (forward), then U x = z (backward); U(i,j) = u[kd + i - j + j*ldab]
  if (kd == 0) { /* diagonal: the operations below without the empty loops */
    for (int j = 0; j < n; j++) {
      double uj = u[(long)j * ldab];
      double s = dinv ? b[j] * dinv[j] : b[j] / uj;
      b[j] = dinv ? s * dinv[j] : s / uj;
    }
    return;
  }
  for (int j = 0; j < n; j++) {
    const double* col = u + (long)j * ldab + kd - j;
    int i0 = j - kd > 0 ? j - kd : 0;
    double s = b[j];
    for (int i = i0; i < j; i++) s -= col[i] * b[i];
    b[j] = dinv ? s * dinv[j] : s / col[j];
  }
  for (int j = n - 1; j >= 0; j--) {
    const double* col = u + (long)j * ldab + kd - j;
    int i0 = j - kd > 0 ? j - kd : 0;
    double xj = dinv ? b[j] * dinv[j] : b[j] / col[j];
    b[j] = xj;
    for (int i = i0; i < j; i++) b[i] -= col[i] * xj;
  }
}
