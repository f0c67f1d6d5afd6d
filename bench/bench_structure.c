/* Benchmark: 280 m three-span girder (85 + 110 + 85 m, 2 m elements),
 * Newmark step with the pre-factored banded effective stiffness, load
 * assembly and sampling of 40 magnet loads. Prints the figures recorded in
 * bench/README.md. */
#define _POSIX_C_SOURCE 199309L
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "maglev/newmark.h"
#include "maglev/status.h"
#include "maglev/structure.h"

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(void) {
  mgStructSpec sp;
  mg_struct_spec_default(&sp);
  sp.kind = MG_STRUCT_FE_GIRDER;
  sp.nspan = 3;
  sp.span[0].length = 85, sp.span[1].length = 110, sp.span[2].length = 85;
  sp.element_length = 2.0;
  sp.nsec = 1;
  sp.sec[0] = (mgStructSection){
      .A = 9.2, .Iy = 12.4, .Iz = 60.1, .J = 25.3, .E = 3.45e10, .G = 1.44e10, .rho = 2600};
  sp.depth = (mgStructDepthLaw){1, 6.5, 3.5, 2.2};
  mg_struct_spec_span_supports(&sp);
  sp.nline = 2;
  sp.line[0] = (mgStructLine){"left", -2.05, -1.4};
  sp.line[1] = (mgStructLine){"right", 2.05, -1.4};
  char err[512];
  mgStructure* st = NULL;
  double t0 = now();
  if (mg_struct_compile(&sp, &st, err, sizeof(err))) {
    fprintf(stderr, "%s\n", err);
    return 1;
  }
  double tcomp = now() - t0;
  mgBandSystem sys;
  mg_struct_system(st, &sys);
  int n = sys.n;
  printf("girder: %d DOF, kd = %d, compile (assembly + mechanism check + dsbgvd) %.3f s\n", n,
         sys.kd, tcomp);
  mgNewmark* nm = NULL;
  t0 = now();
  if (mg_newmark_create(&sys, 1e-3, NULL, &nm, err, sizeof(err))) {
    fprintf(stderr, "%s\n", err);
    return 1;
  }
  double tcreate = now() - t0;
  // one banded Cholesky for reference (what a refactorizing step would add)
  double* ab = malloc((size_t)sys.ldab * n * sizeof(double));
  t0 = now();
  int reps = 200;
  for (int r = 0; r < reps; r++) {
    memcpy(ab, sys.K, (size_t)sys.ldab * n * sizeof(double));
    LAPACKE_dpbtrf(LAPACK_COL_MAJOR, 'U', n, sys.kd, ab, sys.ldab);
  }
  double tfac = (now() - t0) / reps;
  free(ab);
  double* f = calloc((size_t)n, sizeof(double));
  mg_newmark_set_state(nm, NULL, NULL, NULL);
  // 40 magnets: 20 per line, 1.3 m pitch, vehicle around midspan
  const int nmag = 40, nsteps = 20000;
  double tload = 0, tstep = 0, tsamp = 0, tload_d = 0, sink = 0;
  for (int k = 0; k < nsteps; k++) {
    double x0 = 60.0 + 0.1 * k * 1e-3 * 100.0;  // 100 m/s
    double a = now();
    memset(f, 0, (size_t)n * sizeof(double));
    for (int j = 0; j < nmag; j++)
      mg_struct_load(st, j % 2, x0 + 1.3 * (j / 2), 0.0, 2.5e4, 300.0, f);
    double b = now();
    mg_newmark_predict(nm, f, NULL);
    mg_newmark_commit(nm);
    double c = now();
    for (int j = 0; j < nmag; j++) {
      double z[3], y[3];
      mg_struct_sample(st, j % 2, x0 + 1.3 * (j / 2), 0.0, mg_newmark_Y(nm), z, y);
      sink += z[0] + y[0];
    }
    double d = now();
    tload += b - a, tstep += c - b, tsamp += d - c;
    if (k < 2000) {
      double e = now();
      for (int j = 0; j < nmag; j++)
        mg_struct_load(st, j % 2, x0 + 1.3 * (j / 2), 1.2, 2.5e4, 300.0, f);
      tload_d += now() - e;
    }
  }
  printf("newmark create (2 banded Cholesky factorizations): %.3f ms\n", 1e3 * tcreate);
  printf("one banded Cholesky dpbtrf of K (not done per step): %.1f us\n", 1e6 * tfac);
  printf("per step: predict + commit (2 band matvecs + pre-factored band solve): %.1f us\n", 1e6 * tstep / nsteps);
  printf("per step: load assembly, 40 point loads (incl. zeroing f): %.2f us\n",
         1e6 * tload / nsteps);
  printf("per step: load assembly, 40 distributed loads (1.2 m): %.2f us\n", 1e6 * tload_d / 2000);
  printf("per step: sampling 40 line points (z, y with derivatives): %.2f us\n",
         1e6 * tsamp / nsteps);
  printf("(checksum %g)\n", sink);
  free(f);
  mg_newmark_free(nm);
  mg_struct_free(st);
  return 0;
}
