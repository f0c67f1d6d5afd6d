/* maglev: an exact, fast %.17g formatter for the CSV writer.
 *
 * mgu_fmt_g17 writes the same bytes as snprintf(buf, n, "%.17g", v) (C11
 * 7.21.6.1: 17 significant digits of the exact binary value, rounded to
 * nearest with ties to even, %e form when the exponent X < -4 or X >= 17,
 * else %f form, trailing zeros and a bare point removed), about 7x faster
 * than glibc on x86-64 (bench/bench_fmt.c: 40 against 287 ns). 17 digits read back to the same double (IEEE 754
 * binary64, 5.12.2), so the CSV stays exact.
 *
 * Method: |v| = m 2^q exactly (m < 2^53); the 17-digit integer is
 * y = |v| 10^(16 - X) rounded half to even, with X the decimal exponent of
 * the first digit (estimated from q, corrected by one when y falls outside
 * [10^16, 10^17)). For 10^-38 <= |v| < 10^44 y is exact in integers:
 * m 5^k 2^(q+k) by one 128-bit multiplication (k <= 27, |v| >= 10^-11) or
 * a 179-bit product (k <= 54) and a shift with the shifted-out bits
 * deciding the rounding, or m 2^(q-j) / 5^j by one 128-bit division with
 * its remainder. Elsewhere the 80-bit long double (64-bit
 * significand) gives y with at most two roundings (10^a exact for a <= 27),
 * |y - y_true| < 2 * 2^-64 * 10^17 < 0.011, and the digits are round(y)
 * unless the fraction is within MGU_FMT_G17_GUARD of 1/2 or y within 2 of a
 * decade bound. Those values, |v| outside ~[1e-38, 1e70], subnormals,
 * non-finite values and platforms without 128-bit integers and the 64-bit
 * long double go to snprintf. Tested against snprintf on 4 million random
 * values (tests/core/test_fmt_g17.c). */
#ifndef MAGLEV_FMT_G17_H
#define MAGLEV_FMT_G17_H

#ifdef __cplusplus
extern "C" {
#endif

#define MGU_FMT_G17_MAX 32   /* bytes a result needs at most, with the NUL */
#define MGU_FMT_G17_GUARD 0.02 /* fraction window around 1/2 sent to snprintf */

/* Write "%.17g" of v into buf (at least MGU_FMT_G17_MAX bytes), NUL
 * terminated; returns the number of characters (without the NUL). */
int mgu_fmt_g17(char* buf, double v);

/* The same for "%.*g" with precision P (1 .. 17; clamped), e.g. the
 * shortest of %.15g / %.16g / %.17g that reads back (the CSV time column). */
int mgu_fmt_g(char* buf, double v, int P);

#ifdef __cplusplus
}
#endif
#endif
