/* mgu_fmt_g17 (src/core/fmt_g17.c) against glibc's snprintf("%.17g") byte
 * for byte, and strtod of its output against the value bit for bit:
 * (a) 2 000 000 uniformly random bit patterns (every exponent, subnormals,
 *     NaNs and infinities included);
 * (b) 2 000 000 random significands at decimal exponents uniform in
 *     [-45, 75] (the fast path's range and beyond it), both signs;
 * (c) structured cases: +-0, the smallest subnormal, DBL_MIN, DBL_MAX,
 *     powers of ten and their neighbours (nextafter), exact ties (n + 1/2
 *     at 17 digits: integers 2^54 + 1 .. scaled), powers of two, integers
 *     near 2^53, values just below a decade (9.99..95e k);
 * (d) mgu_fmt_g at precisions 15 and 16 (the CSV time column's shortest
 *     round trip) and 1, 6 against snprintf("%.*g") on 500 000 values of
 *     (b)'s kind each and (c)'s structured cases. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/fmt_g17.h"

static uint64_t rng = 0x2385a1b7c9d3e5f1ULL;
static uint64_t next64(void) { /* splitmix64 */
  uint64_t z = (rng += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

static long nbad_bytes, nbad_back, ncases;
static char first_bad[160];

static void one(double v) {
  char a[MGU_FMT_G17_MAX], b[64];
  int la = mgu_fmt_g17(a, v);
  int lb = snprintf(b, sizeof b, "%.17g", v);
  ncases++;
  if (la != lb || strcmp(a, b) != 0) {
    if (!nbad_bytes) snprintf(first_bad, sizeof first_bad, "%a: %s vs printf %s", v, a, b);
    nbad_bytes++;
  }
  if (!isnan(v)) {
    double r = strtod(a, NULL);
    if (memcmp(&r, &v, sizeof r) != 0) nbad_back++;
  }
}

static long nbad_p;
static char first_bad_p[160];
static void one_p(double v, int P) {
  char a[MGU_FMT_G17_MAX], b[64];
  int la = mgu_fmt_g(a, v, P), lb = snprintf(b, sizeof b, "%.*g", P, v);
  ncases++;
  if (la != lb || strcmp(a, b) != 0) {
    if (!nbad_p) snprintf(first_bad_p, sizeof first_bad_p, "%a P %d: %s vs %s", v, P, a, b);
    nbad_p++;
  }
}

static void report(const char* tag) {
  char w[200];
  snprintf(w, sizeof w, "(%s) %ld values: outputs differing from snprintf %%.17g", tag, ncases);
  check_int(w, nbad_bytes, 0);
  if (nbad_bytes) printf("  first: %s\n", first_bad);
  snprintf(w, sizeof w, "(%s) %ld values: strtod(output) != value (bit for bit)", tag, ncases);
  check_int(w, nbad_back, 0);
  nbad_bytes = nbad_back = ncases = 0;
}

int main(void) {
  for (long i = 0; i < 2000000; i++) {
    uint64_t u = next64();
    double v;
    memcpy(&v, &u, sizeof v);
    one(v);
  }
  report("a");
  for (long i = 0; i < 2000000; i++) {
    double m = 1.0 + (double)(next64() >> 11) * 0x1p-53 * 9.0; /* [1, 10) */
    int e = (int)(next64() % 121) - 45;
    double v = m * pow(10.0, e);
    one(next64() & 1 ? -v : v);
  }
  report("b");
  one(0.0);
  one(-0.0);
  one(4.9406564584124654e-324);
  one(DBL_MIN);
  one(DBL_MAX);
  one(-DBL_MAX);
  one(INFINITY);
  one(-INFINITY);
  one(NAN);
  for (int k = -330; k <= 310; k++) {
    double p = pow(10.0, k);
    one(p);
    one(nextafter(p, 0));
    one(nextafter(p, INFINITY));
    one(-p);
    one(9.9999999999999995 * p);
    one(nextafter(9.9999999999999995 * p, 0));
    one(1.0000000000000005 * p);
  }
  for (int k = -1074; k <= 1023; k++) one(ldexp(1.0, k));
  /* ties at the 17th digit: 2^54 + j (18 digits, last digit 5 sometimes)
   * and their scalings by powers of two */
  for (int64_t j = -2000; j <= 2000; j++) {
    double v = (double)((INT64_C(1) << 54) + 10 * j + 5);
    one(v);
    one(ldexp(v, -60));
    one(ldexp(v, 30));
    one((double)((INT64_C(1) << 53) + j));
    one(0.5 + (double)j);
    one(((double)j + 0.5) * 1e-3);
  }
  report("c");
  const int Ps[4] = {15, 16, 1, 6};
  for (int k = 0; k < 4; k++) {
    long n0 = ncases;
    for (long i = 0; i < (Ps[k] >= 15 ? 500000 : 100000); i++) {
      double m = 1.0 + (double)(next64() >> 11) * 0x1p-53 * 9.0;
      int e = (int)(next64() % 121) - 45;
      one_p(next64() & 1 ? -m * pow(10.0, e) : m * pow(10.0, e), Ps[k]);
    }
    for (int e = -330; e <= 310; e++) {
      double p = pow(10.0, e);
      one_p(p, Ps[k]), one_p(nextafter(p, 0), Ps[k]), one_p(9.9999999999999995 * p, Ps[k]);
      one_p((0.5 + e) * 1e-3, Ps[k]);
    }
    char w[200];
    snprintf(w, sizeof w, "(d) precision %d, %ld values: outputs differing from snprintf %%.%dg",
             Ps[k], ncases - n0, Ps[k]);
    check_int(w, nbad_p, 0);
    if (nbad_p) printf("  first: %s\n", first_bad_p);
    nbad_p = 0;
  }
  return mg_check_done();
}
