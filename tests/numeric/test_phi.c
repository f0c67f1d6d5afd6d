/* mgu_phi_funcs (src/numeric/phi.c) against closed forms:
 * (a) scalars z = 2.385, -37.5 (a stiff decay), 0.0153 (small: the closed
 *     form cancels, the series is the reference): phi_k(z) = (e^z -
 *     sum_{j<k} z^j/j!) / z^k, or the Taylor series sum z^j/(j+k)!;
 * (b) the rotation Z = [0 t; -t 0], t = 37.5 (an undamped mode over a step
 *     of 37.5 / omega): e^Z = [cos t, sin t; -sin t, cos t] and
 *     phi_1(Z) = Z^-1 (e^Z - I), phi_2(Z) = Z^-1 (phi_1 - I);
 * (c) the damped oscillator block Z = h [0 1; -w^2 -2 zeta w] (w h = 0.7385,
 *     zeta = 0.03): phi_1(Z) = Z^-1 (e^Z - I) with e^Z from the closed form
 *     of the damped oscillator;
 * (d) bad arguments. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "maglev/phi.h"

static double fact(int k) {
  double f = 1;
  for (int i = 2; i <= k; i++) f *= i;
  return f;
}

static double phi_ref(int k, double z) {
  if (fabs(z) < 0.1) { /* series */
    double s = 0;
    for (int j = 0; j < 30; j++) s += pow(z, j) / fact(j + k);
    return s;
  }
  double s = exp(z);
  for (int j = 0; j < k; j++) s -= pow(z, j) / fact(j);
  return s / pow(z, k);
}

/* inverse of a 2 x 2 column-major matrix applied: X = Z^-1 B */
static void solve2(const double* Z, const double* B, double* X) {
  double det = Z[0] * Z[3] - Z[2] * Z[1];
  for (int j = 0; j < 2; j++) {
    double b0 = B[2 * j], b1 = B[2 * j + 1];
    X[2 * j] = (Z[3] * b0 - Z[2] * b1) / det;
    X[2 * j + 1] = (-Z[1] * b0 + Z[0] * b1) / det;
  }
}

static void check_block(const char* tag, const double* phi, const double* E, const double* Z) {
  double B[4], P1[4], P2[4];
  for (int q = 0; q < 4; q++) B[q] = E[q] - (q == 0 || q == 3);
  solve2(Z, B, P1);
  for (int q = 0; q < 4; q++) B[q] = P1[q] - (q == 0 || q == 3);
  solve2(Z, B, P2);
  /* within 2e-14 of the largest entry of the matrix or of e^Z */
  const double* ref[3] = {E, P1, P2};
  double se = 0;
  for (int q = 0; q < 4; q++) se = fmax(se, fabs(E[q]));
  for (int k = 0; k < 3; k++) {
    double sc = se;
    for (int q = 0; q < 4; q++) sc = fmax(sc, fabs(ref[k][q]));
    for (int q = 0; q < 4; q++) {
      char w[160];
      snprintf(w, sizeof w, "(%s) phi_%d(Z)[%d] (tolerance 2e-14 of the largest entry)", tag, k, q);
      check_abs(w, phi[4 * k + q], ref[k][q], 2e-14 * sc);
    }
  }
}

int main(void) {
  const double zs[3] = {2.385, -37.5, 0.0153};
  for (int i = 0; i < 3; i++) {
    double phi[4];
    check_int("(a) status", mgu_phi_funcs(1, &zs[i], 3, phi), 0);
    for (int k = 0; k <= 3; k++) {
      char w[120];
      snprintf(w, sizeof w, "(a) phi_%d(%g) against the closed form", k, zs[i]);
      check_rel(w, phi[k], phi_ref(k, zs[i]), 2e-14);
    }
  }
  /* (b) rotation */
  double t = 37.5, Z[4] = {0, -t, t, 0}, E[4] = {cos(t), -sin(t), sin(t), cos(t)}, phi[16];
  check_int("(b) status", mgu_phi_funcs(2, Z, 3, phi), 0);
  check_block("b", phi, E, Z);
  /* (c) damped oscillator over one step */
  double w = 1848.2, zeta = 0.03, h = 0.7385 / w;
  double wd = w * sqrt(1 - zeta * zeta), sg = zeta * w, ex = exp(-sg * h);
  double c = cos(wd * h), s = sin(wd * h);
  /* x(h) = e^{Ah} x0: columns for x0 = (1, 0) and (0, 1) */
  double Ec[4] = {ex * (c + sg / wd * s), ex * (-(w * w) / wd * s), ex * s / wd,
                  ex * (c - sg / wd * s)};
  double Zc[4] = {0, -w * w * h, h, -2 * zeta * w * h};
  check_int("(c) status", mgu_phi_funcs(2, Zc, 3, phi), 0);
  check_block("c", phi, Ec, Zc);
  double nan = NAN;
  check_int("(d) n (p + 1) above MGU_PHI_MAXDIM", mgu_phi_funcs(5, Z, 3, phi), -1);
  check_int("(d) non-finite Z", mgu_phi_funcs(1, &nan, 2, phi), -1);
  return mg_check_done();
}
