/* B-H curve of the TR08 magnet kernels: monotone piecewise cubic Hermite
 * interpolation of a table (Fritsch & Carlson, SIAM J. Numer. Anal. 17(2),
 * 1980; slopes by the weighted harmonic mean of Fritsch & Butland, SIAM J.
 * Sci. Stat. Comput. 5(2), 1984, as in MATLAB's pchip), odd in H, continued
 * above the last point with the vacuum slope mu0 (deep saturation: B = J_s +
 * mu0 H). The last knot's slope is set to mu0 so the continuation is C1.
 * W(H) = int_0^H B dh (the co-energy density) is integrated exactly per
 * cubic segment. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "maglev/status.h"
#include "tr08_internal.h"

size_t mg_bh_size(int n) { return 12 * (size_t)(n > 0 ? n : 0); }

/* one-sided three-point end slope, kept shape-preserving (Fritsch-Butland) */
static double end_slope(double h0, double h1, double del0, double del1) {
  double d = ((2 * h0 + h1) * del0 - h0 * del1) / (h0 + h1);
  if (d * del0 <= 0) return 0;
  if (del0 * del1 <= 0 && fabs(d) > fabs(3 * del0)) return 3 * del0;
  return d;
}

int mg_bh_init(mgBHCurve* c, const mgTr08BH* t, double mu0, double* mem, char* err, size_t errsz) {
  memset(c, 0, sizeof(*c));
  c->mu0 = mu0;
  if (t->n == 0) {
    if (!(t->mu_r >= 1) || !isfinite(t->mu_r)) {
      snprintf(err, errsz, "B-H: linear iron needs mu_r >= 1 (got %g)", t->mu_r);
      return MG_ERR_INPUT;
    }
    c->mu = mu0 * t->mu_r;
    return MG_OK;
  }
  int n = t->n;
  if (n < 2 || !t->H || !t->B) {
    snprintf(err, errsz, "B-H: table needs at least 2 points (got %d)", n);
    return MG_ERR_INPUT;
  }
  if (t->H[0] != 0 || t->B[0] != 0) {
    snprintf(err, errsz, "B-H: table must start at H = 0, B = 0");
    return MG_ERR_INPUT;
  }
  for (int k = 1; k < n; k++) {
    if (!(t->H[k] > t->H[k - 1]) || !(t->B[k] > t->B[k - 1]) || !isfinite(t->H[k]) ||
        !isfinite(t->B[k])) {
      snprintf(err, errsz, "B-H: H and B must increase strictly (point %d: H %g, B %g)", k, t->H[k],
               t->B[k]);
      return MG_ERR_INPUT;
    }
  }
  double last = (t->B[n - 1] - t->B[n - 2]) / (t->H[n - 1] - t->H[n - 2]);
  if (!(3 * last >= mu0)) {
    snprintf(err, errsz,
             "B-H: last secant slope %g H/m below mu0/3; the table must end in saturation with a "
             "slope of at least mu0/3",
             last);
    return MG_ERR_INPUT;
  }
  c->n = n;
  c->H = mem;
  c->B = mem + n;
  c->d = mem + 2 * n;
  c->W = mem + 3 * n;
  c->ih = mem + 4 * n;
  c->c1 = mem + 5 * n;
  c->c2 = mem + 6 * n;
  c->c3 = mem + 7 * n;
  c->q0 = mem + 8 * n;
  c->q1 = mem + 9 * n;
  c->q2 = mem + 10 * n;
  c->q3 = mem + 11 * n;
  memcpy(c->H, t->H, (size_t)n * sizeof(double));
  memcpy(c->B, t->B, (size_t)n * sizeof(double));
  /* slopes */
  if (n == 2) {
    c->d[0] = last;
  } else {
    double h0 = c->H[1] - c->H[0], h1 = c->H[2] - c->H[1];
    c->d[0] = end_slope(h0, h1, (c->B[1] - c->B[0]) / h0, (c->B[2] - c->B[1]) / h1);
    for (int k = 1; k < n - 1; k++) {
      double hl = c->H[k] - c->H[k - 1], hr = c->H[k + 1] - c->H[k];
      double dl = (c->B[k] - c->B[k - 1]) / hl, dr = (c->B[k + 1] - c->B[k]) / hr;
      double w1 = 2 * hr + hl, w2 = hr + 2 * hl;
      c->d[k] = (dl * dr <= 0) ? 0 : (w1 + w2) / (w1 / dl + w2 / dr);
    }
  }
  c->d[n - 1] = mu0; /* C1 join with the saturation line; in [0, 3 secant] by the check */
  /* cumulative integral, exact for the cubic (Simpson) */
  c->W[0] = 0;
  for (int k = 0; k < n - 1; k++) {
    double h = c->H[k + 1] - c->H[k];
    double bm = 0.5 * (c->B[k] + c->B[k + 1]) + 0.125 * h * (c->d[k] - c->d[k + 1]);
    c->W[k + 1] = c->W[k] + h / 6 * (c->B[k] + 4 * bm + c->B[k + 1]);
  }
  /* the segments' cubic Hermite interpolant in monomial form (in t) and its
   * integral h int_0^t B dt' */
  for (int k = 0; k < n - 1; k++) {
    double h = c->H[k + 1] - c->H[k], y0 = c->B[k], y1 = c->B[k + 1];
    double m0 = h * c->d[k], m1 = h * c->d[k + 1];
    c->ih[k] = 1 / h;
    c->c1[k] = m0;
    c->c2[k] = 3 * (y1 - y0) - 2 * m0 - m1;
    c->c3[k] = 2 * (y0 - y1) + m0 + m1;
    c->q0[k] = h * y0;
    c->q1[k] = h * 0.5 * c->c1[k];
    c->q2[k] = h * c->c2[k] / 3;
    c->q3[k] = h * 0.25 * c->c3[k];
  }
  return MG_OK;
}

double mg_bh_eval_seg(const mgBHCurve* c, double H, double* dBdH, double* W, int* seg) {
  if (c->n == 0) {
    if (dBdH) *dBdH = c->mu;
    if (W) *W = 0.5 * c->mu * H * H;
    return c->mu * H;
  }
  double sg = H < 0 ? -1 : 1, x = fabs(H), b, db, w;
  int n = c->n;
  if (x >= c->H[n - 1]) {
    double e = x - c->H[n - 1];
    b = c->B[n - 1] + c->mu0 * e;
    db = c->mu0;
    w = c->W[n - 1] + c->B[n - 1] * e + 0.5 * c->mu0 * e * e;
  } else {
    /* segment lo with H[lo] <= x < H[lo + 1]: the cached one or a neighbour,
     * else bisection */
    int lo = *seg;
    if (lo < 0 || lo > n - 2 || x < c->H[lo] || x >= c->H[lo + 1]) {
      if (lo >= 0 && lo < n - 2 && x >= c->H[lo + 1] && x < c->H[lo + 2])
        lo++;
      else if (lo > 0 && lo <= n - 2 && x >= c->H[lo - 1] && x < c->H[lo])
        lo--;
      else {
        int hi = n - 1;
        lo = 0;
        while (hi - lo > 1) {
          int mid = (lo + hi) / 2;
          if (c->H[mid] <= x)
            lo = mid;
          else
            hi = mid;
        }
      }
      *seg = lo;
    }
    /* the segment's cubic, its derivative and integral (Horner) */
    double ih = c->ih[lo], t = (x - c->H[lo]) * ih;
    double c1 = c->c1[lo], c2 = c->c2[lo], c3 = c->c3[lo];
    b = c->B[lo] + t * (c1 + t * (c2 + t * c3));
    db = (c1 + t * (2 * c2 + t * 3 * c3)) * ih;
    w = c->W[lo] + t * (c->q0[lo] + t * (c->q1[lo] + t * (c->q2[lo] + t * c->q3[lo])));
  }
  if (dBdH) *dBdH = db;
  if (W) *W = w;
  return sg * b;
}

double mg_bh_eval(const mgBHCurve* c, double H, double* dBdH, double* W) {
  int seg = -1;
  return mg_bh_eval_seg(c, H, dBdH, W, &seg);
}

int mg_tr08_bh_pair(const mgTr08MagnetParams* p, mgBHCurve bh[2], double* mem, char* err,
                    size_t errsz) {
  char msg[200];
  int st = mg_bh_init(&bh[0], &p->iron, p->mu0, mem, msg, sizeof msg);
  if (st != MG_OK) {
    snprintf(err, errsz, "tr08 magnet: iron: %s", msg);
    return st;
  }
  st = mg_bh_init(&bh[1], &p->stator, p->mu0, mem + mg_bh_size(p->iron.n), msg, sizeof msg);
  if (st != MG_OK) snprintf(err, errsz, "tr08 magnet: stator: %s", msg);
  return st;
}

double mgu_tr08_bh(const mgTr08BH* t, double mu0, double H, double* dBdH, double* W) {
  double mem[12 * 64];
  mgBHCurve c;
  char err[8];
  if (!t || t->n > 64 || mg_bh_init(&c, t, mu0, mem, err, sizeof err) != MG_OK) return NAN;
  return mg_bh_eval(&c, H, dBdH, W);
}
