/* bench_fmt: nanoseconds per value of snprintf("%.17g") and mgu_fmt_g17
 * (include/maglev/fmt_g17.h) on values like a simulation's channels
 * (random significands at decimal exponents -9 .. 5, both signs; and
 * uniformly random bit patterns), CPU time, min of 5 repeats. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "maglev/fmt_g17.h"

static double cpu(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char** argv) {
  long n = argc > 1 ? atol(argv[1]) : 1000000;
  double* v = malloc((size_t)n * sizeof(double));
  double* u = malloc((size_t)n * sizeof(double));
  uint64_t s = 0x2385;
  for (long i = 0; i < n; i++) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    double m = 1.0 + (double)(s >> 11) * 0x1p-53 * 9.0;
    v[i] = ((s >> 7) & 1 ? -1 : 1) * m * pow(10.0, (int)((s >> 20) % 15) - 9);
    uint64_t b = s ^ (s >> 29) * 0xbf58476d1ce4e5b9ULL;
    memcpy(&u[i], &b, sizeof b);
  }
  const double* sets[2] = {v, u};
  const char* names[2] = {"channel-like values", "random bit patterns"};
  char buf[64];
  size_t sink = 0;
  for (int k = 0; k < 2; k++) {
    double best_p = 1e30, best_f = 1e30;
    for (int r = 0; r < 5; r++) {
      double t0 = cpu();
      for (long i = 0; i < n; i++) sink += (size_t)snprintf(buf, sizeof buf, "%.17g", sets[k][i]);
      double t1 = cpu();
      for (long i = 0; i < n; i++) sink += (size_t)mgu_fmt_g17(buf, sets[k][i]);
      double t2 = cpu();
      if (t1 - t0 < best_p) best_p = t1 - t0;
      if (t2 - t1 < best_f) best_f = t2 - t1;
    }
    printf("%-22s snprintf %%.17g %6.1f ns   mgu_fmt_g17 %6.1f ns   ratio %.2f\n", names[k],
           1e9 * best_p / n, 1e9 * best_f / n, best_p / best_f);
  }
  printf("(checksum %zu)\n", sink);
  free(v);
  free(u);
  return 0;
}
