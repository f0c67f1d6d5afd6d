/* Private helpers of the control numerics (lqr, qp_box, mpc): messages and
 * small dense-matrix utilities. Column-major throughout. The per-step
 * kernels below (gemv, symv, dot, Cholesky solves) are written out for the
 * MPC's tiny products (n <= ~20, one right-hand side): there the BLAS and
 * LAPACK calls cost several times their arithmetic (per-call set-up and
 * OpenBLAS's buffer mutex; bench/README.md, TR08). */
#ifndef MAGLEV_CTRL_NUMERICS_H
#define MAGLEV_CTRL_NUMERICS_H

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

/* write a message into (err, errsz) if given and return rc */
static inline int ctl_fail(char* err, size_t errsz, int rc, const char* fmt, ...) {
  if (err && errsz) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errsz, fmt, ap);
    va_end(ap);
  }
  return rc;
}

/* 1 if all k entries are finite (NULL with k > 0: 0) */
static inline int ctl_finite(size_t k, const double* a) {
  if (k && !a) return 0;
  for (size_t i = 0; i < k; i++)
    if (!isfinite(a[i])) return 0;
  return 1;
}

/* dst (n x n) = (src + src') / 2 */
static inline void ctl_symmetrise(int n, const double* src, double* dst) {
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++)
      dst[i + (size_t)j * n] = 0.5 * (src[i + (size_t)j * n] + src[j + (size_t)i * n]);
}

/* Frobenius norm of k entries */
static inline double ctl_fro(size_t k, const double* a) {
  double s = 0;
  for (size_t i = 0; i < k; i++) s += a[i] * a[i];
  return sqrt(s);
}

/* dst (r x c) = src (r x c), both with leading dimension r */
static inline void ctl_copy(size_t k, const double* src, double* dst) {
  memcpy(dst, src, k * sizeof(double));
}

/* y (m) = alpha A x + beta y, A (m x n) with leading dimension lda */
static inline void ctl_gemv(int m, int n, double alpha, const double* A, int lda, const double* x,
                            double beta, double* y) {
  for (int i = 0; i < m; i++) y[i] *= beta;
  for (int j = 0; j < n; j++) {
    double a = alpha * x[j];
    const double* col = A + (size_t)j * lda;
    for (int i = 0; i < m; i++) y[i] += col[i] * a;
  }
}

/* y (n) = alpha A x + beta y for symmetric A (n x n) given by its upper triangle */
static inline void ctl_symv_upper(int n, double alpha, const double* A, const double* x,
                                  double beta, double* y) {
  for (int i = 0; i < n; i++) y[i] *= beta;
  for (int j = 0; j < n; j++) {
    const double* col = A + (size_t)j * n;
    double t = 0, a = alpha * x[j];
    for (int i = 0; i < j; i++) {
      y[i] += col[i] * a;
      t += col[i] * x[i];
    }
    y[j] += col[j] * a + alpha * t;
  }
}

static inline double ctl_dot(int n, const double* x, const double* y) {
  double s = 0;
  for (int i = 0; i < n; i++) s += x[i] * y[i];
  return s;
}

/* A (n x n, upper triangle, leading dimension n) = U'U in place (dpotrf 'U');
 * returns 0, or the order of the first non-positive leading minor */
static inline int ctl_potrf_upper(int n, double* A) {
  for (int j = 0; j < n; j++) {
    double* cj = A + (size_t)j * n;
    for (int i = 0; i < j; i++) {
      const double* ci = A + (size_t)i * n;
      double a = cj[i];
      for (int k = 0; k < i; k++) a -= ci[k] * cj[k];
      cj[i] = a / ci[i];
    }
    double d = cj[j];
    for (int k = 0; k < j; k++) d -= cj[k] * cj[k];
    if (!(d > 0)) return j + 1;
    cj[j] = sqrt(d);
  }
  return 0;
}

/* b (n) = (U'U)^-1 b with the factor of ctl_potrf_upper (dpotrs 'U') */
static inline void ctl_potrs_upper(int n, const double* U, double* b) {
  for (int i = 0; i < n; i++) { /* U' y = b */
    const double* ci = U + (size_t)i * n;
    double a = b[i];
    for (int k = 0; k < i; k++) a -= ci[k] * b[k];
    b[i] = a / ci[i];
  }
  for (int i = n - 1; i >= 0; i--) { /* U x = y */
    double a = b[i];
    for (int k = i + 1; k < n; k++) a -= U[i + (size_t)k * n] * b[k];
    b[i] = a / U[i + (size_t)i * n];
  }
}

#endif
