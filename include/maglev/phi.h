/* maglev: the phi-functions of exponential integrators for small matrices.
 *
 *   phi_0(Z) = e^Z,  phi_k(Z) = int_0^1 e^{(1-s) Z} s^{k-1} / (k-1)! ds  (k >= 1)
 *
 * (Hochbruck & Ostermann, "Exponential integrators", Acta Numerica 19 (2010)
 * 209, eq. (2.10)); phi_k(0) = 1/k!, phi_k(Z) = Z phi_{k+1}(Z) + I/k!. All
 * of phi_0..phi_p come from one exponential of the block upper-triangular
 * augmented matrix (Saad 1992; Sidje, ACM TOMS 24 (1998) 130, Thm. 1)
 *
 *       | Z  I  0 .. 0 |                  | phi_0  phi_1  ..  phi_p     |
 *   W = | 0  0  I .. 0 |  (n (p+1)),  e^W = |  0      I    ..  1/(p-1)! I |
 *       | ..        I  |                  |  ..                         |
 *       | 0  0  0 .. 0 |                  |  0      0    ..     I       |
 *
 * by scaling and squaring with a Taylor core: W / 2^s with ||W / 2^s||_1 <=
 * 1/2, the series to degree MGU_PHI_TAYLOR (remainder < 2e-23 relative),
 * then s squarings. Without cancellation for small ||Z|| (unlike the
 * closed form Z^-k (e^Z - sum Z^j/j!)). For well-scaled Z (balance an
 * oscillator's position and velocity first); no allocation. */
#ifndef MAGLEV_PHI_H
#define MAGLEV_PHI_H

#ifdef __cplusplus
extern "C" {
#endif

#define MGU_PHI_MAXDIM 16 /* n (p + 1) at most */
#define MGU_PHI_TAYLOR 18 /* degree of the Taylor core */

/* phi_0(Z) .. phi_p(Z) of the n x n matrix Z (column-major) into phi
 * (p + 1 blocks of n x n, column-major, phi_k at phi + k n^2). Needs
 * n (p + 1) <= MGU_PHI_MAXDIM and finite Z. Returns 0, or -1 for bad
 * arguments. */
int mgu_phi_funcs(int n, const double* Z, int p, double* phi);

#ifdef __cplusplus
}
#endif
#endif
