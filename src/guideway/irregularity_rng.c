/* Portable random numbers and elementary functions for irregularities.
 *
 * Same seed -> same track, byte for byte, on every machine: the generator is
 * xoshiro256** (Blackman & Vigna 2018) seeded by splitmix64, and sin/cos,
 * log and exp are evaluated here from IEEE-754 + - * / only (no libm), so
 * results do not depend on the C library. Accuracy: a few ulp for the
 * arguments used (|x| < 1e6). */
#include <math.h>

#include "guideway/irregularity_internal.h"

/* bytes identical on every machine: no fused multiply-add contraction
 * (GCC in ISO C mode does not contract; clang needs the pragma) */
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

static uint64_t splitmix64(uint64_t* x) {
  uint64_t z = (*x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

void mgu_rng_init(mguRng* r, uint64_t seed, uint64_t stream) {
  uint64_t x = seed;
  uint64_t h = splitmix64(&x);
  x = h ^ (stream * 0xD1B54A32D192ED03ull);
  for (int i = 0; i < 4; i++) r->s[i] = splitmix64(&x);
}

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

uint64_t mgu_rng_next(mguRng* r) {
  uint64_t* s = r->s;
  uint64_t result = rotl(s[1] * 5, 7) * 9;
  uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return result;
}

double mgu_rng_uniform(mguRng* r) { return (double)(mgu_rng_next(r) >> 11) * 0x1.0p-53; }

double mgu_rng_normal(mguRng* r) {
  double u1 = 1.0 - mgu_rng_uniform(r); /* (0, 1] */
  double u2 = mgu_rng_uniform(r);
  double s, c;
  mgu_sincos(6.283185307179586 * u2, &s, &c);
  return sqrt(-2.0 * mgu_log(u1)) * c;
}

/* Cody-Waite reduction by pi/2 (fdlibm constants: 33-bit pieces) */
static const double PIO2_1 = 1.57079632673412561417e+00;
static const double PIO2_2 = 6.07710050630396597660e-11;
static const double PIO2_3 = 2.02226624871116645580e-21;
static const double PIO2_3T = 8.47842766036889956997e-32;
static const double TWO_OVER_PI = 6.36619772367581382433e-01;

/* Taylor kernels on |r| <= pi/4 (truncation < 1e-18) */
static double ksin(double r) {
  double z = r * r;
  double p = 1.0 / 355687428096000.0;               /* 1/17! */
  p = -1.0 / 1307674368000.0 + z * p;               /* 1/15! */
  p = 1.0 / 6227020800.0 + z * p;                   /* 1/13! */
  p = -1.0 / 39916800.0 + z * p;
  p = 1.0 / 362880.0 + z * p;
  p = -1.0 / 5040.0 + z * p;
  p = 1.0 / 120.0 + z * p;
  p = -1.0 / 6.0 + z * p;
  return r + r * z * p;
}

static double kcos(double r) {
  double z = r * r;
  double p = 1.0 / 6402373705728000.0;              /* 1/18! */
  p = -1.0 / 20922789888000.0 + z * p;              /* 1/16! */
  p = 1.0 / 87178291200.0 + z * p;                  /* 1/14! */
  p = -1.0 / 479001600.0 + z * p;
  p = 1.0 / 3628800.0 + z * p;
  p = -1.0 / 40320.0 + z * p;
  p = 1.0 / 720.0 + z * p;
  p = -1.0 / 24.0 + z * p;
  p = 0.5 + z * p;
  return 1.0 - z * p;
}

void mgu_sincos(double x, double* s, double* c) {
  double k = floor(x * TWO_OVER_PI + 0.5);
  double r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
  r -= k * PIO2_3T;
  double sr = ksin(r), cr = kcos(r);
  /* quadrant from k mod 4 (k exact as double for |x| < 2^50) */
  double q = k - 4.0 * floor(k * 0.25);
  int iq = (int)q;
  switch (iq) {
    case 0: *s = sr; *c = cr; break;
    case 1: *s = cr; *c = -sr; break;
    case 2: *s = -sr; *c = -cr; break;
    default: *s = -cr; *c = sr; break;
  }
}

static const double LN2_HI = 6.93147180369123816490e-01;
static const double LN2_LO = 1.90821492927058770002e-10;

double mgu_log(double x) {
  if (!(x > 0)) return x == 0 ? -HUGE_VAL : NAN;
  if (isinf(x)) return x;
  int e;
  double m = frexp(x, &e); /* exact: x = m 2^e, m in [0.5, 1) */
  if (m < 0.70710678118654752440) {
    m *= 2.0;
    e -= 1;
  }
  /* log m = 2 atanh(z), z = (m-1)/(m+1), |z| <= 0.1716 */
  double z = (m - 1.0) / (m + 1.0), w = z * z;
  double p = 1.0 / 23.0;
  p = 1.0 / 21.0 + w * p;
  p = 1.0 / 19.0 + w * p;
  p = 1.0 / 17.0 + w * p;
  p = 1.0 / 15.0 + w * p;
  p = 1.0 / 13.0 + w * p;
  p = 1.0 / 11.0 + w * p;
  p = 1.0 / 9.0 + w * p;
  p = 1.0 / 7.0 + w * p;
  p = 1.0 / 5.0 + w * p;
  p = 1.0 / 3.0 + w * p;
  double lm = 2.0 * z + 2.0 * z * w * p;
  double de = (double)e;
  return de * LN2_HI + (lm + de * LN2_LO);
}

double mgu_exp(double x) {
  if (x > 709.0) return HUGE_VAL;
  if (x < -745.0) return 0.0;
  double k = floor(x / 0.69314718055994530942 + 0.5);
  double r = (x - k * LN2_HI) - k * LN2_LO; /* |r| <= 0.35 */
  double p = 1.0 / 87178291200.0;           /* 1/14! */
  static const double inv[] = {1.0 / 6227020800.0, 1.0 / 479001600.0, 1.0 / 39916800.0,
                               1.0 / 3628800.0,    1.0 / 362880.0,    1.0 / 40320.0,
                               1.0 / 5040.0,       1.0 / 720.0,       1.0 / 120.0,
                               1.0 / 24.0,         1.0 / 6.0,         0.5,
                               1.0,                1.0};
  for (int i = 0; i < 14; i++) p = inv[i] + r * p;
  return ldexp(p, (int)k);
}
