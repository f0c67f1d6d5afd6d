/* Benchmarks of irregularity synthesis and evaluation (not run by ctest).
 *  1. a 10 km rail set (four components, 3000 harmonics each, dx = 0.1 m)
 *     combined into the four levels by seed 000 eqs. (53)-(56): target < 2 s;
 *  2. the FFT path for 10 km and 100 km;
 *  3. evaluation at a magnet inside the time loop: quintic table lookup vs
 *     direct summation of all 3000 harmonics, with the table's error. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "maglev/irregularity.h"

static double now(void) {
  struct timespec t;
  timespec_get(&t, TIME_UTC);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(void) {
  char err[512];
  /* 1. rail set */
  mgIrrRailSpec rs;
  mg_irr_rails_default(&rs);
  rs.length = 10000;
  rs.dx = 0.1;
  rs.seed = 7;
  rs.half_gauge = 1.1;
  for (int i = 0; i < 4; i++) {
    rs.src[i].kind = MG_IRR_SRC_SPEC;
    mg_irr_spec_default(&rs.src[i].spec);
    mg_irr_psd_default(&rs.src[i].spec.psd, MG_IRR_FRYBA_VERTICAL + i);
  }
  mgIrrRails rails;
  double t0 = now();
  if (mg_irr_rails_create(&rs, &rails, err, sizeof(err))) {
    fprintf(stderr, "%s\n", err);
    return 1;
  }
  double t1 = now();
  printf("harmonic rail set: 10 km, dx 0.1 m, 4 x 3000 harmonics, 4 levels: %.3f s\n", t1 - t0);
  mg_irr_rails_free(&rails);
  /* 2. FFT path */
  for (int k = 0; k < 2; k++) {
    mgIrrSpec s;
    mg_irr_spec_default(&s);
    s.method = MG_IRR_FFT;
    s.length = k ? 100000 : 10000;
    t0 = now();
    mgIrregularity* r = mg_irr_create(&s, err, sizeof(err));
    t1 = now();
    printf("fft single profile: %.0f km, dx 0.1 m (%d harmonics): %.3f s\n", s.length / 1000,
           r ? mg_irr_harmonics(r, NULL, NULL, NULL) : 0, t1 - t0);
    mg_irr_free(r);
  }
  /* 3. evaluation */
  mgIrrSpec s;
  mg_irr_spec_default(&s);
  s.length = 10000;
  mgIrregularity* r = mg_irr_create(&s, err, sizeof(err));
  if (!r) return 1;
  int n = 2000000;
  double acc = 0, o[3], d[3];
  t0 = now();
  for (int i = 0; i < n; i++) {
    mg_irr_eval(r, 10.0 + i * 0.004731, o); /* 300 km/h at dt = 5.7e-5 s */
    acc += o[0];
  }
  t1 = now();
  double tt = (t1 - t0) / n;
  int nd = 20000;
  double emax = 0, e1 = 0, e2 = 0, d2max = 0;
  t0 = now();
  for (int i = 0; i < nd; i++) {
    double x = 10.0 + i * 0.4731;
    mg_irr_eval_direct(r, x, d);
    mg_irr_eval(r, x, o);
    emax = fmax(emax, fabs(o[0] - d[0]));
    e1 = fmax(e1, fabs(o[1] - d[1]));
    e2 = fmax(e2, fabs(o[2] - d[2]));
    d2max = fmax(d2max, fabs(d[2]));
  }
  t1 = now();
  double td = (t1 - t0) / nd - tt;
  printf("eval: quintic table %.1f ns/call, direct 3000 harmonics %.1f us/call (x%.0f)\n",
         tt * 1e9, td * 1e6, td / tt);
  printf("table error (dx 0.1 m): value %.2e m, slope %.2e, curvature %.2e 1/m (max |z''| %.2e)\n",
         emax, e1, e2, d2max);
  printf("(checksum %.3e)\n", acc);
  mg_irr_free(r);
  mg_irr_rails_spec_free(&rs);
  return 0;
}
