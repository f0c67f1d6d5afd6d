/* Statistics over realisations (include/maglev/stats.h) against closed forms
 * and published numbers:
 *   - an arithmetic progression x_i = a + d i (i = 1..n, shuffled, with a
 *     NaN that must be left out): mean a + d (n + 1)/2, sample standard
 *     deviation d sqrt(n (n + 1)/12), percentiles (Hyndman & Fan type 7)
 *     a + d (1 + (n - 1) f);
 *   - the t interval of the mean with the tabulated Student quantiles
 *     t(0.975, 9) = 2.262157 and t(0.95, 4) = 2.131847 (e.g. NIST/SEMATECH
 *     e-Handbook of Statistical Methods, table 1.3.6.7.2);
 *   - Wilson score intervals of Newcombe, Stat. Med. 17 (1998) 857-872,
 *     Table II, method 3: 81/263 -> 0.2553-0.3662, 15/148 -> 0.0624-0.1605,
 *     0/20 -> 0-0.1611, 1/29 -> 0.0061-0.1718 (4 decimals as printed);
 *   - every error path. */
#include <math.h>

#include "check.h"
#include "maglev/stats.h"
#include "maglev/status.h"

int main(void) {
  char err[256];
  /* arithmetic progression, shuffled, one NaN */
  const double a = 2.385, d = 0.731;
  const int n = 10, order[10] = {7, 2, 9, 4, 1, 10, 5, 3, 8, 6};
  double x[11], work[11], q[4];
  for (int i = 0; i < n; i++) x[i] = a + d * order[i];
  x[n] = NAN;
  const double pct[4] = {0, 5, 50, 95};
  mgSampleStats s;
  int rc = mgu_sample_stats(x, n + 1, 0.95, 4, pct, work, &s, q, err, sizeof(err));
  check_status("stats of 10 values and a NaN: MG_OK", rc, MG_OK);
  check_int("NaN left out: n", s.n, n);
  check_rel("mean = a + d (n+1)/2", s.mean, a + d * (n + 1) / 2.0, 1e-14);
  double sd = d * sqrt(n * (n + 1) / 12.0);
  check_rel("std = d sqrt(n (n+1)/12)", s.std, sd, 1e-13);
  check_rel("min", s.min, a + d, 1e-15);
  check_rel("max", s.max, a + d * n, 1e-15);
  for (int j = 0; j < 4; j++) {
    char what[64];
    snprintf(what, sizeof(what), "percentile %g = a + d (1 + (n-1) f)", pct[j]);
    check_rel(what, q[j], a + d * (1 + (n - 1) * pct[j] / 100), 1e-14);
  }
  double h = 2.262157 * sd / sqrt((double)n); /* t(0.975, 9), tabulated to 6 decimals */
  check_rel("95 % t interval: mean - t(0.975, 9) s / sqrt(n)", s.mean_lo, s.mean - h, 2e-7);
  check_rel("95 % t interval: mean + t(0.975, 9) s / sqrt(n)", s.mean_hi, s.mean + h, 2e-7);
  /* 90 % with 5 values */
  rc = mgu_sample_stats(x, 5, 0.90, 0, NULL, work, &s, q, err, sizeof(err));
  double m5 = 0, v5 = 0;
  for (int i = 0; i < 5; i++) m5 += x[i] / 5;
  for (int i = 0; i < 5; i++) v5 += (x[i] - m5) * (x[i] - m5) / 4;
  check_rel("90 % t interval, n = 5: half width t(0.95, 4) s / sqrt(5)", s.mean_hi - s.mean,
            2.131847 * sqrt(v5 / 5), 5e-7);
  /* one value: no spread, no interval */
  rc = mgu_sample_stats(x, 1, 0.95, 1, pct + 2, work, &s, q, err, sizeof(err));
  check_true("n = 1: std and interval NaN, median = the value",
             rc == MG_OK && isnan(s.std) && isnan(s.mean_lo) && q[0] == x[0] && s.mean == x[0]);
  rc = mgu_sample_stats(x + n, 1, 0.95, 1, pct, work, &s, q, err, sizeof(err));
  check_true("only NaN: n = 0, all NaN", rc == MG_OK && s.n == 0 && isnan(s.mean) && isnan(q[0]));

  /* Wilson score intervals, Newcombe (1998) Table II */
  const long kn[4][2] = {{81, 263}, {15, 148}, {0, 20}, {1, 29}};
  const double ref[4][2] = {{0.2553, 0.3662}, {0.0624, 0.1605}, {0, 0.1611}, {0.0061, 0.1718}};
  for (int i = 0; i < 4; i++) {
    double p, lo, hi;
    rc = mgu_wilson_interval(kn[i][0], kn[i][1], 0.95, &p, &lo, &hi, err, sizeof(err));
    char what[80];
    snprintf(what, sizeof(what), "Wilson %ld/%ld: p", kn[i][0], kn[i][1]);
    check_rel(what, p, (double)kn[i][0] / kn[i][1], 1e-15);
    snprintf(what, sizeof(what), "Wilson %ld/%ld: lower (Newcombe 1998)", kn[i][0], kn[i][1]);
    check_abs(what, lo, ref[i][0], 5e-5);
    snprintf(what, sizeof(what), "Wilson %ld/%ld: upper (Newcombe 1998)", kn[i][0], kn[i][1]);
    check_abs(what, hi, ref[i][1], 5e-5);
  }
  /* k = n mirrors k = 0: upper 1, lower 1 - upper(0/n) */
  double p, lo, hi, lo0, hi0;
  mgu_wilson_interval(20, 20, 0.95, &p, &lo, &hi, err, sizeof(err));
  mgu_wilson_interval(0, 20, 0.95, &p, &lo0, &hi0, err, sizeof(err));
  check_abs("Wilson 20/20: lower = 1 - upper of 0/20", lo, 1 - hi0, 1e-15);
  check_abs("Wilson 20/20: upper = 1", hi, 1, 0);
  rc = mgu_wilson_interval(0, 0, 0.95, &p, &lo, &hi, err, sizeof(err));
  check_true("Wilson 0/0: NaN", rc == MG_OK && isnan(p) && isnan(lo) && isnan(hi));

  /* errors */
  check_status("confidence 1.2 refused", mgu_sample_stats(x, 3, 1.2, 0, NULL, work, &s, q, err, sizeof(err)),
               MG_ERR_INPUT);
  printf("  message: %s\n", err);
  double bad = 120;
  check_status("percentile 120 refused", mgu_sample_stats(x, 3, 0.95, 1, &bad, work, &s, q, err, sizeof(err)),
               MG_ERR_INPUT);
  printf("  message: %s\n", err);
  check_status("n < 0 refused", mgu_sample_stats(x, -1, 0.95, 0, NULL, work, &s, q, err, sizeof(err)),
               MG_ERR_INPUT);
  check_status("k > n refused", mgu_wilson_interval(5, 4, 0.95, &p, &lo, &hi, err, sizeof(err)),
               MG_ERR_INPUT);
  printf("  message: %s\n", err);
  check_status("confidence 0 refused", mgu_wilson_interval(1, 4, 0, &p, &lo, &hi, err, sizeof(err)),
               MG_ERR_INPUT);
  return mg_check_done();
}
