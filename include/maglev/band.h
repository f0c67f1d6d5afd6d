/* maglev: symmetric matrices in LAPACK band storage.
 *
 * A symmetric n x n matrix with half-bandwidth kd is stored in the upper band
 * layout of LAPACK ('U', column major, leading dimension ldab >= kd + 1):
 * A(i,j), max(0, j-kd) <= i <= j, is at ab[kd + i - j + j*ldab].
 * A diagonal matrix is the case kd = 0 (ldab = 1). */
#ifndef MAGLEV_BAND_H
#define MAGLEV_BAND_H

#ifdef __cplusplus
extern "C" {
#endif

/* A second-order system M y'' + C y' + K y = f in band storage. The arrays
 * are borrowed (not owned): they stay valid as long as their owner. */
typedef struct mgBandSystem {
  int n;            // number of unknowns
  int kd;           // half-bandwidth (0 = diagonal)
  int ldab;         // leading dimension of the band arrays (kd + 1)
  const double* M;  // (ldab x n) mass, kg or kg m^2
  const double* C;  // (ldab x n) damping, N s/m
  const double* K;  // (ldab x n) stiffness, N/m
} mgBandSystem;

/* Symmetric band matrix-vector product y = alpha*A*x + beta*y (x, y must not
 * overlap). */
void mgu_band_symv(int n, int kd, int ldab, const double* ab, double alpha, const double* x,
                   double beta, double* y);

/* Entry A(i,j) of a symmetric band matrix (0 outside the band). */
double mgu_band_get(int kd, int ldab, const double* ab, int i, int j);

/* Add v to A(i,j) (and, by symmetry, A(j,i)); |i-j| must be <= kd. */
void mgu_band_add(int kd, int ldab, double* ab, int i, int j, double v);

/* Solve A x = b in place with the upper band Cholesky factor U of A
 * (A = U^T U, as returned by LAPACKE_dpbtrf with 'U'). dinv (n) holds the
 * reciprocals 1/U(j,j), or NULL to divide. Equivalent to dpbtrs for one
 * right-hand side, without its per-call overhead. */
void mgu_band_cholsolve(int n, int kd, int ldab, const double* u, const double* dinv, double* b);

#ifdef __cplusplus
}
#endif
#endif
