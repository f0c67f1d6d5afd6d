/* The exact %.17g formatter (include/maglev/fmt_g17.h). */
#include "maglev/fmt_g17.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* "00" .. "99" */
static const char DIG2[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/* 10^0 .. 10^27 are exact in a 64-bit significand (5^27 < 2^63) */
#define EXACT_POW 27

static int slow(char* buf, double v, int P) { return snprintf(buf, MGU_FMT_G17_MAX, "%.*g", P, v); }

#ifdef __SIZEOF_INT128__
__extension__ typedef unsigned __int128 u128;
/* 5^0 .. 5^27 (5^27 < 2^63) */
static const uint64_t P5[28] = {1ULL,
                                5ULL,
                                25ULL,
                                125ULL,
                                625ULL,
                                3125ULL,
                                15625ULL,
                                78125ULL,
                                390625ULL,
                                1953125ULL,
                                9765625ULL,
                                48828125ULL,
                                244140625ULL,
                                1220703125ULL,
                                6103515625ULL,
                                30517578125ULL,
                                152587890625ULL,
                                762939453125ULL,
                                3814697265625ULL,
                                19073486328125ULL,
                                95367431640625ULL,
                                476837158203125ULL,
                                2384185791015625ULL,
                                11920928955078125ULL,
                                59604644775390625ULL,
                                298023223876953125ULL,
                                1490116119384765625ULL,
                                7450580596923828125ULL};

/* exact: the integer part *ip of y = m 2^q 10^k (m < 2^53) and the class of
 * its fraction (*fc: 0 zero, 1 below 1/2, 2 one half, 3 above); 0 when the
 * operands do not fit in 128 bits */
/* floor(L / 2^r) of the 192-bit L (3 limbs, least significant first) into
 * *ip and the class of the remainder into *fc; 0 when it is 2^63 or more */
static int shift3(const uint64_t L[3], int r, uint64_t* ip, int* fc) {
  int w = r >> 6, b = r & 63;
  uint64_t I, nxt = w + 1 < 3 ? L[w + 1] : 0;
  if (b == 0) {
    I = L[w];
    if (nxt) return 0;
  } else {
    I = (L[w] >> b) | (nxt << (64 - b));
    if (nxt >> b) return 0;
  }
  if ((w + 2 < 3 && L[w + 2]) || (I >> 63)) return 0;
  int hb = r - 1, hw = hb >> 6, hbit = hb & 63;
  int half = (int)((L[hw] >> hbit) & 1);
  int sticky = (L[hw] & ((1ULL << hbit) - 1)) != 0;
  for (int i = 0; i < hw; i++) sticky |= L[i] != 0;
  *fc = half ? (sticky ? 3 : 2) : (sticky ? 1 : 0);
  *ip = I;
  return 1;
}

static int scale_exact(uint64_t m, int q, int k, uint64_t* ip, int* fc) {
  u128 I;
  if (k > 27) { /* y = m 5^27 5^(k-27) 2^(q+k): a 179-bit product, shifted right */
    int r = -(q + k);
    if (k > 54 || r < 64 || r > 191) return 0;
    u128 N = (u128)m * P5[27];
    uint64_t f = P5[k - 27];
    u128 lo = (u128)(uint64_t)N * f;
    u128 hi = (u128)(uint64_t)(N >> 64) * f + (lo >> 64);
    uint64_t L[3] = {(uint64_t)lo, (uint64_t)hi, (uint64_t)(hi >> 64)};
    return shift3(L, r, ip, fc);
  }
  if (k >= 0) {
    u128 N = (u128)m * P5[k]; /* < 2^116 */
    int sh = q + k;           /* y = N 2^sh */
    if (sh >= 0) {
      if (sh > 11) return 0;
      I = N << sh, *fc = 0;
    } else {
      int r = -sh;
      if (r >= 127) return 0;
      I = N >> r;
      u128 rem = N - (I << r), half = (u128)1 << (r - 1);
      *fc = rem == 0 ? 0 : rem < half ? 1 : rem == half ? 2 : 3;
    }
  } else {
    int j = -k, sh = q - j; /* y = m 2^sh / 5^j */
    if (j > 27 || sh < 0 || sh > 74) return 0;
    u128 N = (u128)m << sh, d = P5[j];
    I = N / d;
    u128 rem2 = 2 * (N - I * d);
    *fc = rem2 == 0 ? 0 : rem2 < d ? 1 : rem2 == d ? 2 : 3;
  }
  if (I >> 63) return 0;
  *ip = (uint64_t)I;
  return 1;
}

/* round half to even of ip + fraction (class fc) */
static uint64_t round_fc(uint64_t ip, int fc) { return ip + (fc == 3 || (fc == 2 && (ip & 1))); }

/* ip (18 digits) + fraction (class fc) divided by 10, rounded half to even */
static uint64_t round_div10(uint64_t ip, int fc) {
  uint64_t D = ip / 10;
  int r = (int)(ip - 10 * D);
  int up = r > 5 || (r == 5 && (fc != 0 || (D & 1)));
  return D + (uint64_t)up;
}
#endif

#if LDBL_MANT_DIG >= 64
static const long double P10[EXACT_POW + 1] = {
    1e0L,  1e1L,  1e2L,  1e3L,  1e4L,  1e5L,  1e6L,  1e7L,  1e8L,  1e9L,
    1e10L, 1e11L, 1e12L, 1e13L, 1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L,
    1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L, 1e26L, 1e27L};

/* |v| 10^k with at most two roundings; 0 if |k| needs more than two exact factors */
static int scale(long double x, int k, long double* y) {
  int a = k < 0 ? -k : k;
  if (a > 2 * EXACT_POW) return 0;
  int a1 = a > EXACT_POW ? EXACT_POW : a, a2 = a - a1;
  if (k >= 0)
    *y = x * P10[a1] * P10[a2];
  else
    *y = x / P10[a1] / P10[a2];
  return 1;
}
#endif

/* 10^0 .. 10^18 */
static const uint64_t U10[19] = {1ULL, 10ULL, 100ULL, 1000ULL, 10000ULL, 100000ULL, 1000000ULL,
    10000000ULL, 100000000ULL, 1000000000ULL, 10000000000ULL, 100000000000ULL, 1000000000000ULL,
    10000000000000ULL, 100000000000000ULL, 1000000000000000ULL, 10000000000000000ULL,
    100000000000000000ULL, 1000000000000000000ULL};

int mgu_fmt_g(char* buf, double v, int P) {
  if (P < 1 || P > 17) P = P < 1 ? 1 : 17;
#if LDBL_MANT_DIG >= 64
  if (!isfinite(v)) return slow(buf, v, P);
  char* p = buf;
  if (signbit(v)) *p++ = '-';
  if (v == 0) {
    *p++ = '0';
    *p = 0;
    return (int)(p - buf);
  }
  uint64_t bits;
  memcpy(&bits, &v, sizeof bits);
  int be = (int)((bits >> 52) & 0x7ff);
  /* decimal exponent X of the first digit: floor((e2 - 1) log10 2) with
   * |v| in [2^(e2-1), 2^e2), by 78913 / 2^18 ~ log10 2 (never above X) */
  int e2 = be - 1022, t = (e2 - 1) * 78913;
  int X = t >= 0 ? t >> 18 : -((-t + (1 << 18) - 1) >> 18);
  if (be == 0) { /* subnormal */
    int e;
    frexp(v, &e);
    X = (int)floor((e - 1) * 0.30102999566398120);
  }
  uint64_t D = 0;
  int done = 0;
#ifdef __SIZEOF_INT128__
  if (be > 0) { /* normal: |v| = m 2^q exactly */
    uint64_t m = (bits & ((1ULL << 52) - 1)) | (1ULL << 52), ip;
    int q = be - 1075, fc;
    uint64_t lo10 = U10[P - 1], hi10 = U10[P];
    if (scale_exact(m, q, P - 1 - X, &ip, &fc)) {
      if (ip >= hi10) { /* P + 1 digits: X was one low */
        if (ip < U10[P + 1]) X++, D = round_div10(ip, fc), done = 1;
      } else if (ip >= lo10) {
        D = round_fc(ip, fc), done = 1;
      } else if (scale_exact(m, q, P - X, &ip, &fc) && ip >= lo10 && ip < hi10) {
        X--, D = round_fc(ip, fc), done = 1;
      }
    }
  }
#endif
  if (!done) { /* the long double path */
    long double x = fabsl((long double)v), y, lo10 = (long double)U10[P - 1];
    long double hi10 = (long double)U10[P];
    if (!scale(x, P - 1 - X, &y)) return slow(buf, v, P);
    if (y >= hi10) {
      X++;
      if (!scale(x, P - 1 - X, &y)) return slow(buf, v, P);
    } else if (y < lo10) {
      X--;
      if (!scale(x, P - 1 - X, &y)) return slow(buf, v, P);
    }
    /* the computed y must decide the rounding and the decade by a margin */
    if (!(y >= lo10 + 1 && y <= hi10 - 2)) return slow(buf, v, P);
    long double f = floorl(y), fr = y - f;
    if (fabsl(fr - 0.5L) < MGU_FMT_G17_GUARD) return slow(buf, v, P);
    D = (uint64_t)f + (fr > 0.5L);
  }
  if (D == U10[P]) D = U10[P - 1], X++; /* rounded up a decade */
  /* D as 17 digits (zero-padded); its P digits start at dg + 17 - P */
  char dgb[18];
  uint32_t hi = (uint32_t)(D / 100000000ULL), lo = (uint32_t)(D % 100000000ULL);
  for (int i = 15; i >= 9; i -= 2) memcpy(dgb + i, DIG2 + 2 * (lo % 100), 2), lo /= 100;
  for (int i = 7; i >= 1; i -= 2) memcpy(dgb + i, DIG2 + 2 * (hi % 100), 2), hi /= 100;
  dgb[0] = (char)('0' + hi);
  const char* dg = dgb + 17 - P;
  int nd = P; /* significant digits after removing trailing zeros */
  while (nd > 1 && dg[nd - 1] == '0') nd--;
  if (X < -4 || X >= P) { /* d.ddde+XX */
    *p++ = dg[0];
    if (nd > 1) {
      *p++ = '.';
      memcpy(p, dg + 1, (size_t)nd - 1);
      p += nd - 1;
    }
    *p++ = 'e';
    int ex = X;
    if (ex < 0) *p++ = '-', ex = -ex;
    else *p++ = '+';
    if (ex >= 100) *p++ = (char)('0' + ex / 100), ex %= 100;
    *p++ = (char)('0' + ex / 10);
    *p++ = (char)('0' + ex % 10);
  } else if (X >= 0) { /* ddd.ddd: X + 1 integer digits */
    int ni = X + 1;
    memcpy(p, dg, (size_t)ni);
    p += ni;
    if (nd > ni) {
      *p++ = '.';
      memcpy(p, dg + ni, (size_t)(nd - ni));
      p += nd - ni;
    }
  } else { /* 0.000ddd */
    *p++ = '0';
    *p++ = '.';
    for (int i = 0; i < -X - 1; i++) *p++ = '0';
    memcpy(p, dg, (size_t)nd);
    p += nd;
  }
  *p = 0;
  return (int)(p - buf);
#else
  return slow(buf, v, P);
#endif
}

int mgu_fmt_g17(char* buf, double v) { return mgu_fmt_g(buf, v, 17); }
