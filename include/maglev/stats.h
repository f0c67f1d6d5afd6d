/* maglev: statistics over realisations (Monte Carlo sweeps over irregularity
 * seeds, `maglev sweep --seeds`, docs/cli.md "Statistics over
 * realisations"): sample mean and standard deviation with a Student-t
 * confidence interval of the mean, percentiles, and the probability that a
 * metric exceeds a limit with a Wilson score interval. The quantiles of
 * the t and normal distributions and the percentiles come from GSL
 * (gsl_cdf_tdist_Pinv, gsl_cdf_ugaussian_Pinv,
 * gsl_stats_quantile_from_sorted_data). Pure functions: nothing allocates,
 * prints or exits. */
#ifndef MAGLEV_STATS_H
#define MAGLEV_STATS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Summary of one sample of n realisations of a scalar metric. */
typedef struct mgSampleStats {
  int n;                   /* realisations used (the finite values) */
  double mean;             /* sample mean, unit of the metric */
  double std;              /* sample standard deviation (divisor n - 1); NaN for n < 2 */
  double mean_lo, mean_hi; /* two-sided Student-t interval of the mean at the confidence
                              level: mean -+ t(1 - a/2, n - 1) std / sqrt(n); NaN for n < 2 */
  double min, max;         /* extremes of the sample */
} mgSampleStats;

/* Statistics of x (n values, any unit; NaN and Inf values are left out and
 * not counted in s->n): mean, standard deviation, the t interval of the
 * mean at `confidence` (0 < confidence < 1, e.g. 0.95), extremes, and the
 * npct percentiles pct (each 0..100) into q (npct), by linear
 * interpolation between the order statistics, Q(f) = x(i) + (x(i+1) -
 * x(i)) ((n - 1) f - i) with i = floor((n - 1) f) (Hyndman & Fan 1996,
 * definition 7; GSL's gsl_stats_quantile_from_sorted_data). work holds n
 * doubles (sorted copy). With no finite value every output is NaN and
 * s->n = 0. Returns MG_OK, or MG_ERR_INPUT (message in err) for n < 0, a
 * confidence outside (0, 1) or a percentile outside [0, 100]. */
int mgu_sample_stats(const double* x, int n, double confidence, int npct, const double* pct,
                     double* work, mgSampleStats* s, double* q, char* err, size_t errsz);

/* Probability p = k / n that a metric exceeds its limit, from k of n
 * realisations, and the Wilson score interval at `confidence` (Wilson,
 * J. Am. Stat. Assoc. 22 (1927) 209-212; Newcombe, Stat. Med. 17 (1998)
 * 857-872, method 3):
 *   (p + z^2/(2n) -+ z sqrt(p (1 - p)/n + z^2/(4 n^2))) / (1 + z^2/n),
 * z = the (1 + confidence)/2 quantile of the standard normal distribution.
 * Unlike the normal (Wald) interval it stays inside [0, 1] and is not empty
 * for k = 0 or k = n. n = 0 gives NaN for all three. Returns MG_OK, or
 * MG_ERR_INPUT (message in err) for k < 0, k > n or a confidence outside
 * (0, 1). */
int mgu_wilson_interval(long k, long n, double confidence, double* p, double* lo, double* hi,
                        char* err, size_t errsz);

#ifdef __cplusplus
}
#endif
#endif
