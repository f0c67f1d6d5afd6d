/* Harmonic and FFT synthesis: determinism, seeds, statistics, analytic
 * derivatives against finite differences, table interpolation accuracy,
 * discrete irregularities, rail combination (seed 000 eqs. 53-56), CSV. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/irregularity.h"

#define TWO_PI 6.283185307179586
#define IRR_DET_HASH 0x04ca323f0f39a78dull

static uint64_t fnv1a_file(const char* path) {
  FILE* f = fopen(path, "rb");
  uint64_t h = 1469598103934665603ull;
  if (!f) return 0;
  int c;
  while ((c = fgetc(f)) != EOF) h = (h ^ (uint64_t)c) * 1099511628211ull;
  fclose(f);
  return h;
}

static double var_of(const mgIrregularity* r) {
  int n;
  mg_irr_grid(r, NULL, NULL, &n);
  const double* t = mg_irr_table(r);
  double m = 0, v = 0;
  for (int j = 0; j < n; j++) m += t[3 * j];
  m /= n;
  for (int j = 0; j < n; j++) v += (t[3 * j] - m) * (t[3 * j] - m);
  return v / n;
}

static void test_determinism(void) {
  mgIrrSpec s;
  mg_irr_spec_default(&s);
  s.length = 200;
  s.harmonics = 400;
  s.seed = 7;
  char err[256];
  mgIrregularity* a = mg_irr_create(&s, err, sizeof(err));
  mgIrregularity* b = mg_irr_create(&s, err, sizeof(err));
  s.seed = 8;
  mgIrregularity* c = mg_irr_create(&s, err, sizeof(err));
  int n;
  mg_irr_grid(a, NULL, NULL, &n);
  check_true("same seed: identical tables (memcmp)",
             memcmp(mg_irr_table(a), mg_irr_table(b), (size_t)n * 3 * sizeof(double)) == 0);
  double diff = 0;
  for (int j = 0; j < n; j++) diff += fabs(mg_irr_table(a)[3 * j] - mg_irr_table(c)[3 * j]);
  check_true("different seeds: different tracks", diff / n > 1e-5);
  mg_irr_write_csv(a, "irr_det_a.csv", "elevation", err, sizeof(err));
  mg_irr_write_csv(b, "irr_det_b.csv", "elevation", err, sizeof(err));
  uint64_t ha = fnv1a_file("irr_det_a.csv"), hb = fnv1a_file("irr_det_b.csv");
  check_true("same seed: identical CSV bytes", ha == hb && ha != 0);
  /* answer file: the bytes must be the same on every machine (portable
   * generator and trigonometry); reference hash recorded on x86-64 glibc */
  printf("csv hash %016llx\n", (unsigned long long)ha);
  check_true("CSV bytes match the recorded portable answer",
             ha == IRR_DET_HASH);
  mg_irr_free(a);
  mg_irr_free(b);
  mg_irr_free(c);
}

static void test_harmonic_vs_fft(void) {
  mgIrrSpec s;
  mg_irr_spec_default(&s);
  s.length = 20000;
  s.dx = 0.2;
  s.seed = 31;
  char err[256];
  mgIrregularity* h = mg_irr_create(&s, err, sizeof(err));
  s.method = MG_IRR_FFT;
  mgIrregularity* f = mg_irr_create(&s, err, sizeof(err));
  check_true("fft realization created", f != NULL);
  if (!h || !f) return;
  check_rel("harmonic vs fft: variance", var_of(h), var_of(f), 0.03);
  /* the FFT table equals the direct sum of its own harmonics */
  double x = 12345.6789, o[3], d[3];
  mg_irr_eval(f, x, o);
  mg_irr_eval_direct(f, x, d);
  check_abs("fft: table vs direct sum of its harmonics (m)", o[0], d[0], 1e-9);
  /* at a node the tabulated curvature is the transform itself */
  double x0, dx;
  mg_irr_grid(f, &x0, &dx, NULL);
  mg_irr_eval_direct(f, x0 + 61728 * dx, d);
  check_rel("fft: tabulated second derivative at a node vs direct sum",
            mg_irr_table(f)[3 * 61728 + 2], d[2], 1e-9);
  check_rel("fft: tabulated first derivative at a node vs direct sum",
            mg_irr_table(f)[3 * 61728 + 1], d[1], 1e-9);
  mg_irr_free(h);
  mg_irr_free(f);
}

/* analytic derivatives vs central differences of the synthesized profile */
static void test_derivatives(void) {
  mgIrrSpec s;
  mg_irr_spec_default(&s);
  s.length = 500;
  s.harmonics = 3000;
  s.seed = 2385;
  char err[256];
  mgIrregularity* r = mg_irr_create(&s, err, sizeof(err));
  if (!check_true("profile for derivative test", r != NULL)) return;
  /* 8th-order central difference at h = lambda_min/10 */
  static const double c8[5] = {-205.0 / 72, 8.0 / 5, -1.0 / 5, 8.0 / 315, -1.0 / 560};
  static const double g8[5] = {0, 4.0 / 5, -1.0 / 5, 4.0 / 105, -1.0 / 280};
  double h = s.lambda_min / 10, e2 = 0, n2 = 0, e1 = 0, n1 = 0, e2b = 0;
  for (int i = 0; i < 400; i++) {
    double x = 20.0 + i * 1.1537, o[3], p[3], q[3], fd2 = 0, fd1 = 0;
    mg_irr_eval(r, x, o);
    mg_irr_eval_direct(r, x, p);
    fd2 = c8[0] * p[0];
    for (int k = 1; k <= 4; k++) {
      double a[3], b[3];
      mg_irr_eval_direct(r, x + k * h, a);
      mg_irr_eval_direct(r, x - k * h, b);
      fd2 += c8[k] * (a[0] + b[0]);
      fd1 += g8[k] * (a[0] - b[0]);
    }
    fd2 /= h * h;
    fd1 /= h;
    e2 += (fd2 - o[2]) * (fd2 - o[2]);
    n2 += o[2] * o[2];
    e1 += (fd1 - o[1]) * (fd1 - o[1]);
    n1 += o[1] * o[1];
    /* plain 3-point difference at h = lambda_min/200 */
    double hs = s.lambda_min / 200;
    mg_irr_eval_direct(r, x + hs, p);
    mg_irr_eval_direct(r, x - hs, q);
    double c[3];
    mg_irr_eval_direct(r, x, c);
    double f3 = (p[0] - 2 * c[0] + q[0]) / (hs * hs);
    e2b += (f3 - o[2]) * (f3 - o[2]);
  }
  check_abs("d2z/dx2 vs 8th-order central difference, h = lambda_min/10 (rel. rms)",
            sqrt(e2 / n2), 0, 1e-4);
  check_abs("dz/dx vs 8th-order central difference, h = lambda_min/10 (rel. rms)",
            sqrt(e1 / n1), 0, 1e-4);
  check_abs("d2z/dx2 vs 3-point central difference, h = lambda_min/200 (rel. rms)",
            sqrt(e2b / n2), 0, 1e-4);
  /* table interpolation vs direct summation at off-node points */
  double emax = 0, e1max = 0, e2max = 0, d2rms = sqrt(n2 / 400);
  for (int i = 0; i < 20000; i++) {
    double x = 0.013 + i * 0.02493, o[3], p[3];
    mg_irr_eval(r, x, o);
    mg_irr_eval_direct(r, x, p);
    emax = fmax(emax, fabs(o[0] - p[0]));
    e1max = fmax(e1max, fabs(o[1] - p[1]));
    e2max = fmax(e2max, fabs(o[2] - p[2]));
  }
  check_abs("quintic table vs direct sum, value (m), dx = 0.1", emax, 0, 1e-9);
  check_abs("quintic table vs direct sum, slope", e1max, 0, 1e-8);
  check_abs("quintic table vs direct sum, curvature (rel. to rms)", e2max / d2rms, 0, 3e-4);
  double o[3];
  check_true("outside the range: return 1 and zeros",
             mg_irr_eval(r, -1.0, o) == 1 && o[0] == 0 && mg_irr_eval(r, 500.2, o) == 1);
  mg_irr_free(r);
}

static void test_discrete(void) {
  mgIrrSpec s;
  mg_irr_spec_default(&s);
  s.psd.C = 0; /* discrete parts only */
  s.length = 24.768 * 2000;
  s.dx = 0.2;
  s.harmonics = 10;
  s.discrete.span = 24.768;
  s.discrete.pillar_sigma = 1.3e-3;
  char err[256];
  mgIrregularity* r = mg_irr_create(&s, err, sizeof(err));
  if (!check_true("pillar realization", r != NULL)) return;
  double m = 0, v = 0, o[3], lin = 0;
  int np = 2000;
  for (int i = 0; i < np; i++) {
    mg_irr_eval(r, i * s.discrete.span, o);
    m += o[0];
    v += o[0] * o[0];
    double a[3], b[3], c[3];
    mg_irr_eval(r, (i + 0.25) * s.discrete.span, a);
    mg_irr_eval(r, i * s.discrete.span + 1e-9, b);
    mg_irr_eval(r, (i + 1) * s.discrete.span - 1e-9, c);
    lin = fmax(lin, fabs(a[0] - (0.75 * b[0] + 0.25 * c[0])));
  }
  m /= np;
  v = v / np - m * m;
  check_rel("pillar heights: sample std vs pillar_sigma (2000 pillars)", sqrt(v), 1.3e-3, 0.05);
  check_abs("girder linear between pillars (m)", lin, 0, 1e-12);
  mg_irr_free(r);
  s.discrete.span = 0;
  s.discrete.stator_length = 1.032;
  s.discrete.stator_tol = 0.4e-3;
  r = mg_irr_create(&s, err, sizeof(err));
  double mx = 0, mn = 0, jump = 0;
  for (int i = 0; i < 4000; i++) {
    double a[3], b[3];
    mg_irr_eval(r, (i + 0.5) * 1.032, a);
    mg_irr_eval(r, (i + 0.9) * 1.032, b);
    mx = fmax(mx, a[0]);
    mn = fmin(mn, a[0]);
    jump = fmax(jump, fabs(a[0] - b[0]));
  }
  check_true("stator packs within +-tolerance", mx <= 0.4e-3 && mn >= -0.4e-3);
  check_abs("stator pack offsets constant over a pack (m)", jump, 0, 1e-15);
  check_rel("stator packs: extremes reach the tolerance", mx - mn, 0.8e-3, 0.01);
  mg_irr_free(r);
}

static void test_rails(void) {
  mgIrrRailSpec rs;
  mg_irr_rails_default(&rs);
  rs.length = 300;
  rs.seed = 99;
  rs.half_gauge = 1.1;
  for (int i = 0; i < 4; i++) {
    rs.src[i].kind = MG_IRR_SRC_SPEC;
    mg_irr_spec_default(&rs.src[i].spec);
    mg_irr_psd_default(&rs.src[i].spec.psd, MG_IRR_FRYBA_VERTICAL + i);
    rs.src[i].spec.harmonics = 500;
  }
  mgIrrRails rails;
  char err[512];
  if (!check_true("rail set created", mg_irr_rails_create(&rs, &rails, err, sizeof(err)) == 0)) {
    printf("  %s\n", err);
    return;
  }
  /* independent components on the same grid, streams 0..3 */
  mgIrregularity* comp[4];
  for (int i = 0; i < 4; i++) {
    mgIrrSpec c = rs.src[i].spec;
    c.length = rs.length;
    c.dx = rs.dx;
    c.seed = rs.seed;
    c.stream = (uint64_t)i;
    comp[i] = mg_irr_create(&c, err, sizeof(err));
  }
  double e53 = 0, e54 = 0, x = 123.4567;
  double ll[3], lr[3], gl[3], gr[3], z[3], phi[3], y[3], g[3];
  mg_irr_eval(rails.level[MG_IRR_LEV_LEFT], x, ll);
  mg_irr_eval(rails.level[MG_IRR_LEV_RIGHT], x, lr);
  mg_irr_eval(rails.level[MG_IRR_GUI_LEFT], x, gl);
  mg_irr_eval(rails.level[MG_IRR_GUI_RIGHT], x, gr);
  mg_irr_eval(comp[0], x, z);
  mg_irr_eval(comp[1], x, phi);
  mg_irr_eval(comp[2], x, y);
  mg_irr_eval(comp[3], x, g);
  for (int d = 0; d < 3; d++) {
    e53 = fmax(e53, fabs(ll[d] - (z[d] + 1.1 * phi[d])) + fabs(lr[d] - (z[d] - 1.1 * phi[d])));
    e54 = fmax(e54, fabs(gl[d] - (y[d] - 0.5 * g[d])) + fabs(gr[d] - (y[d] + 0.5 * g[d])));
  }
  check_abs("eq. (53): levitation left/right = R1 +- b_h R2 (value, slope, curvature)", e53, 0,
            1e-12);
  check_abs("eq. (54) corrected: guidance left/right = R3 -+ R4/2", e54, 0, 1e-12);
  for (int i = 0; i < 4; i++) mg_irr_free(comp[i]);
  mg_irr_rails_free(&rails);
  /* coherent right rail and the factor (seed 004 Fig. 29.43) */
  rs.coherent = 1;
  rs.factor = 2.0;
  mg_irr_rails_create(&rs, &rails, err, sizeof(err));
  mg_irr_eval(rails.level[MG_IRR_LEV_LEFT], x, ll);
  mg_irr_eval(rails.level[MG_IRR_LEV_RIGHT], x, lr);
  check_true("coherent: right levitation level = left", ll[0] == lr[0] && ll[2] == lr[2]);
  check_rel("factor 2: levitation level = R1/2", ll[0], 0.5 * z[0], 1e-12);
  mg_irr_rails_free(&rails);
  mg_irr_rails_spec_free(&rs);
}

static void test_csv(void) {
  mgIrrSpec s;
  mg_irr_spec_default(&s);
  s.length = 400;
  s.harmonics = 800;
  s.lambda_min = 2.0;
  char err[512];
  mgIrregularity* r = mg_irr_create(&s, err, sizeof(err));
  check_true("csv write", mg_irr_write_csv(r, "irr_roundtrip.csv", "elevation", err, sizeof(err)) == 0);
  mgIrregularity* q = mg_irr_load_csv("irr_roundtrip.csv", err, sizeof(err));
  if (!check_true("csv load", q != NULL)) {
    printf("  %s\n", err);
    mg_irr_free(r);
    return;
  }
  double em = 0, es = 0, ns = 0;
  for (int i = 0; i < 3000; i++) {
    double x = 5 + i * 0.1300001, a[3], b[3];
    mg_irr_eval(r, x, a);
    mg_irr_eval(q, x, b);
    em = fmax(em, fabs(a[0] - b[0]));
    es += (a[1] - b[1]) * (a[1] - b[1]);
    ns += a[1] * a[1];
  }
  double o[3], p[3];
  mg_irr_eval(r, 200.0, o);
  mg_irr_eval(q, 200.0, p);
  check_abs("csv round trip: value at a node (m)", p[0], o[0], 1e-17);
  check_abs("csv round trip: spline between nodes (m, lambda_min = 20 dx)", em, 0, 2e-6 * sqrt(var_of(r)) + 1e-9);
  check_abs("csv round trip: spline slope (rel. rms)", sqrt(es / ns), 0, 5e-3);
  /* a measured level in a rail set, divided by the factor (seed 004 Fig. 29.43) */
  mgIrrRailSpec rs;
  mg_irr_rails_default(&rs);
  rs.combine = 0;
  rs.factor = 1.6;
  rs.length = 300;
  rs.src[MG_IRR_LEV_LEFT].kind = MG_IRR_SRC_CSV;
  snprintf(rs.src[MG_IRR_LEV_LEFT].path, sizeof(rs.src[0].path), "irr_roundtrip.csv");
  mgIrrRails rails;
  if (check_true("rail set from a CSV level", mg_irr_rails_create(&rs, &rails, err, sizeof(err)) == 0)) {
    mg_irr_eval(rails.level[MG_IRR_LEV_LEFT], 200.0, p);
    check_rel("CSV level divided by the factor", p[0], o[0] / 1.6, 1e-14);
    mg_irr_eval(rails.level[MG_IRR_GUI_RIGHT], 200.0, p);
    check_abs("absent level is zero", p[0], 0, 0);
    mg_irr_rails_free(&rails);
  } else {
    printf("  %s\n", err);
  }
  mg_irr_free(r);
  mg_irr_free(q);
}

int main(void) {
  test_determinism();
  test_harmonic_vs_fft();
  test_derivatives();
  test_discrete();
  test_rails();
  test_csv();
  return mg_check_done();
}
