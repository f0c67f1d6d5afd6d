/* phi-functions of small matrices by the augmented exponential
 * (include/maglev/phi.h). */
#include "maglev/phi.h"

#include <math.h>
#include <string.h>

#define NMAX MGU_PHI_MAXDIM

/* C = A B for N x N column-major matrices (leading dimension NMAX) */
static void matmul(int N, const double* A, const double* B, double* C) {
  for (int j = 0; j < N; j++) {
    double* c = C + j * NMAX;
    for (int i = 0; i < N; i++) c[i] = 0.0;
    for (int k = 0; k < N; k++) {
      double b = B[k + j * NMAX];
      if (b == 0.0) continue;
      const double* a = A + k * NMAX;
      for (int i = 0; i < N; i++) c[i] += a[i] * b;
    }
  }
}

int mgu_phi_funcs(int n, const double* Z, int p, double* phi) {
  int N = n * (p + 1);
  if (n < 1 || p < 0 || N > NMAX || !Z || !phi) return -1;
  double W[NMAX * NMAX], E[NMAX * NMAX], T[NMAX * NMAX], U[NMAX * NMAX];
  memset(W, 0, sizeof W);
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) {
      if (!isfinite(Z[i + j * n])) return -1;
      W[i + j * NMAX] = Z[i + j * n];
    }
  for (int b = 0; b < p; b++) /* the identity blocks above the diagonal */
    for (int i = 0; i < n; i++) W[(b * n + i) + ((b + 1) * n + i) * NMAX] = 1.0;
  /* scaling: ||W / 2^s||_1 <= 1/2 */
  double nrm = 0;
  for (int j = 0; j < N; j++) {
    double c = 0;
    for (int i = 0; i < N; i++) c += fabs(W[i + j * NMAX]);
    if (c > nrm) nrm = c;
  }
  int s = 0;
  while (nrm > 0.5 && s < 1000) nrm *= 0.5, s++;
  double sc = ldexp(1.0, -s);
  for (int j = 0; j < N; j++)
    for (int i = 0; i < N; i++) W[i + j * NMAX] *= sc;
  /* Taylor core by Horner: E = I + W (I + W/2 (I + ... (I + W/d))) */
  memset(E, 0, sizeof E);
  for (int i = 0; i < N; i++) E[i + i * NMAX] = 1.0;
  for (int k = MGU_PHI_TAYLOR; k >= 1; k--) {
    matmul(N, W, E, T);
    memset(E, 0, sizeof E);
    for (int j = 0; j < N; j++)
      for (int i = 0; i < N; i++) E[i + j * NMAX] = T[i + j * NMAX] / k + (i == j ? 1.0 : 0.0);
  }
  /* squarings */
  for (int k = 0; k < s; k++) {
    matmul(N, E, E, U);
    memcpy(E, U, sizeof U);
  }
  for (int b = 0; b <= p; b++)
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++) phi[(size_t)b * n * n + i + j * n] = E[i + (b * n + j) * NMAX];
  return 0;
}
