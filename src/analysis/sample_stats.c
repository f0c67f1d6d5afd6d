/* Statistics over realisations (include/maglev/stats.h): GSL's
 * distribution quantiles and percentile of a sorted sample. */
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdio.h>

#include "maglev/stats.h"
#include "maglev/status.h"

static int bad_confidence(double c, char* err, size_t errsz) {
  if (c > 0 && c < 1) return 0;
  snprintf(err, errsz, "confidence level %g: must be in (0, 1)", c);
  return 1;
}

int mgu_sample_stats(const double* x, int n, double confidence, int npct, const double* pct,
                     double* work, mgSampleStats* s, double* q, char* err, size_t errsz) {
  if (n < 0 || npct < 0) {
    snprintf(err, errsz, "sample size %d, percentile count %d: must be >= 0", n, npct);
    return MG_ERR_INPUT;
  }
  if (bad_confidence(confidence, err, errsz)) return MG_ERR_INPUT;
  for (int j = 0; j < npct; j++)
    if (!(pct[j] >= 0 && pct[j] <= 100)) {
      snprintf(err, errsz, "percentile %g: must be in [0, 100]", pct[j]);
      return MG_ERR_INPUT;
    }
  int m = 0;
  for (int i = 0; i < n; i++)
    if (isfinite(x[i])) work[m++] = x[i];
  s->n = m;
  s->mean = s->std = s->mean_lo = s->mean_hi = s->min = s->max = NAN;
  for (int j = 0; j < npct; j++) q[j] = NAN;
  if (m == 0) return MG_OK;
  gsl_sort(work, 1, (size_t)m);
  s->min = work[0];
  s->max = work[m - 1];
  s->mean = gsl_stats_mean(work, 1, (size_t)m);
  for (int j = 0; j < npct; j++)
    q[j] = gsl_stats_quantile_from_sorted_data(work, 1, (size_t)m, pct[j] / 100.0);
  if (m >= 2) {
    s->std = gsl_stats_sd_m(work, 1, (size_t)m, s->mean);
    /* two-sided Student-t interval of the mean */
    double t = gsl_cdf_tdist_Pinv(0.5 * (1 + confidence), (double)(m - 1));
    double h = t * s->std / sqrt((double)m);
    s->mean_lo = s->mean - h;
    s->mean_hi = s->mean + h;
  }
  return MG_OK;
}

int mgu_wilson_interval(long k, long n, double confidence, double* p, double* lo, double* hi,
                        char* err, size_t errsz) {
  if (k < 0 || k > n) {
    snprintf(err, errsz, "exceedances %ld of %ld realisations: need 0 <= k <= n", k, n);
    return MG_ERR_INPUT;
  }
  if (bad_confidence(confidence, err, errsz)) return MG_ERR_INPUT;
  if (n == 0) {
    *p = *lo = *hi = NAN;
    return MG_OK;
  }
  /* Wilson (1927); Newcombe (1998) method 3 */
  double z = gsl_cdf_ugaussian_Pinv(0.5 * (1 + confidence));
  double nn = (double)n, ph = (double)k / nn, z2 = z * z;
  double c = (ph + z2 / (2 * nn)) / (1 + z2 / nn);
  double h = z * sqrt(ph * (1 - ph) / nn + z2 / (4 * nn * nn)) / (1 + z2 / nn);
  *p = ph;
  *lo = k == 0 ? 0.0 : c - h; /* exact 0 and 1 at the ends (no rounding residue) */
  *hi = k == n ? 1.0 : c + h;
  return MG_OK;
}
