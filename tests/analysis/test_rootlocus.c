/* Root locus: the nonlinear 1-d.o.f. single-pole magnet (seed 004 sec. 29.6.5),
 * linearised numerically, against the closed-form roots of the cubic; the
 * sweep over Uv crosses into the right half-plane at Uv*; branch matching
 * through a crossing of two real branches; CSV output. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/linear.h"
#include "maglev/magnet_theory.h"
#include "maglev/status.h"

/* the 1-d.o.f. magnet, state x = (S - S0 [m], dS/dt [m/s], I [A]) */
typedef struct {
  mgMagnetTheoryInput in;
  double I0, U0;
} Magnet1;

/* seed 004 sec. 29.6.5: m Z'' = -F0 + kappa (I/S)^2,
 * L I' = -R I + U0 + Us dS + (Uv + L I/S) S' - Ua Z'',  L = 2 kappa/S, S = S0 - (Z - Z0) */
static int magnet_rhs(double t, const double* x, double* xdot, void* ctx) {
  (void)t;
  const Magnet1* mg = ctx;
  const mgMagnetTheoryInput* p = &mg->in;
  double S = p->S0 + x[0], Sd = x[1], I = x[2];
  if (!(S > 0)) return 1;
  double zdd = (-p->F0 + p->kappa * (I / S) * (I / S)) / p->m;
  double L = 2 * p->kappa / S;
  double U = mg->U0 + p->Us * x[0] + p->Uv * Sd - p->Ua * zdd;
  xdot[0] = Sd;
  xdot[1] = -zdd;
  xdot[2] = (-p->R * I + U + L * I / S * Sd) / L;
  return 0;
}

static Magnet1 magnet(double Uv) {
  Magnet1 mg;
  mgMagnetTheoryInput in = {0.010, 9319.5, 950.0, 0.01, 1.0, 0.0, 2000.0, Uv, 4.0};
  mg.in = in;
  mg.I0 = in.S0 * sqrt(in.F0 / in.kappa);
  mg.U0 = in.R * mg.I0;
  return mg;
}

/* builder for the root locus: A(Uv) by central differences at equilibrium */
static int build_magnet(double Uv, double* A, void* ctx) {
  (void)ctx;
  Magnet1 mg = magnet(Uv);
  double x0[3] = {0, 0, mg.I0}, scale[3] = {mg.in.S0, 0.1, mg.I0}, work[9];
  return mg_jacobian_fd(magnet_rhs, &mg, 0.0, 3, x0, scale, 0, A, work) == MG_OK ? 0 : -1;
}

static int build_fail(double p, double* A, void* ctx) {
  (void)A, (void)ctx;
  return p > 0.5 ? -1 : 0;
}

/* two real branches that cross: eigenvalues p and 1 - p (similar to a diagonal) */
static int build_cross(double p, double* A, void* ctx) {
  (void)ctx;
  /* A = S diag(-p, p - 1) S^-1 with S = [[1, 0.3], [0, 1]] */
  double a = -p, b = p - 1, s = 0.3;
  A[0] = a;
  A[1] = 0;
  A[2] = s * (b - a);
  A[3] = b;
  return 0;
}

static void test_linearised_vs_cubic(void) {
  const double uvs[3] = {180.0, 226.0, 260.0};
  double A[9], wr[3], wi[3];
  double* work = malloc(sizeof(double) * mg_eig_work_size(3));
  for (int k = 0; k < 3; k++) {
    build_magnet(uvs[k], A, NULL);
    mg_eig(3, A, wr, wi, NULL, work);
    Magnet1 mg = magnet(uvs[k]);
    mgMagnetTheory t;
    mg_magnet_theory_compute(&mg.in, &t);
    double worst = 0, scale = 0;
    for (int i = 0; i < 3; i++) {
      double best = INFINITY;
      scale = fmax(scale, hypot(t.root_re[i], t.root_im[i]));
      for (int j = 0; j < 3; j++)
        best = fmin(best, hypot(t.root_re[i] - wr[j], t.root_im[i] - wi[j]));
      worst = fmax(worst, best);
    }
    char what[96];
    snprintf(what, sizeof what, "Uv=%g: eig(FD Jacobian) vs Cardano roots (rel)", uvs[k]);
    check_abs(what, worst / scale, 0, 1e-7);
  }
  free(work);
}

static void test_sweep(void) {
  Magnet1 mg = magnet(0);
  mgMagnetTheory t;
  mg_magnet_theory_compute(&mg.in, &t);
  mgRootLocus* rl = NULL;
  const int npts = 31;
  check_true("create", mg_rootlocus_create(3, npts, &rl) == MG_OK);
  check_true("sweep Uv 150..300",
             mg_rootlocus_sweep(rl, build_magnet, NULL, 150.0, 300.0) == MG_OK);
  /* continuity: each branch keeps the sign of its imaginary part and moves
   * less than a tenth of the distance to the other roots */
  int cont = 1;
  for (int b = 0; b < 3; b++)
    for (int k = 1; k < npts; k++) {
      double i0 = rl->im[b * npts + k - 1], i1 = rl->im[b * npts + k];
      double jump = hypot(rl->re[b * npts + k] - rl->re[b * npts + k - 1], i1 - i0);
      if ((i0 > 0) != (i1 > 0) || (i0 < 0) != (i1 < 0) || jump > 1.0) cont = 0;
    }
  check_true("branches continuous (conjugates stay apart, jumps < 1 1/s)", cont);
  int found = 0, dir = 0;
  double uvc = 0;
  check_true("crossing",
             mg_rootlocus_crossing(rl, build_magnet, NULL, 1e-9, &found, &uvc, &dir) == MG_OK);
  check_true("crossing found, stable -> unstable with decreasing Uv", found && dir == -1);
  check_rel("crossing of max Re at Uv* (numerical linearisation vs theory)", uvc, t.Uv_star, 1e-6);
  printf("INFO root-locus crossing Uv = %.9g, theory Uv* = %.9g\n", uvc, t.Uv_star);
  double mr;
  mg_rootlocus_max_re(rl, build_magnet, NULL, 235.0, &mr);
  printf("INFO numerically linearised model: max Re at Uv = 235: %.6g 1/s\n", mr);
  check_rel("Uv = 235: max Re, FD model vs closed form", mr, -0.0749256065, 1e-5);
  mg_rootlocus_max_re(rl, build_magnet, NULL, 220.0, &mr);
  printf("INFO numerically linearised model: max Re at Uv = 220: %.6g 1/s\n", mr);
  check_rel("Uv = 220: max Re, FD model vs closed form", mr, 0.0628631899, 1e-5);
  /* CSV */
  FILE* fp = tmpfile();
  check_true("write csv", fp && mg_rootlocus_write_csv(rl, fp) == MG_OK);
  if (fp) {
    rewind(fp);
    char line[512];
    int nl = 0, hdr = 0;
    while (fgets(line, sizeof line, fp)) {
      if (nl == 0) hdr = strcmp(line, "parameter,index,re,im,freq_hz,damping\n") == 0;
      nl++;
    }
    fclose(fp);
    check_true("csv header", hdr);
    check_true("csv rows = 1 + npts n", nl == 1 + npts * 3);
  }
  const char* csv = MG_BINARY_DIR "/tests/test_rootlocus_uv.csv";
  fp = fopen(csv, "w");
  if (fp) {
    mg_rootlocus_write_csv(rl, fp);
    fclose(fp);
  }
  /* errors */
  check_true("crossing tol 0 -> MG_ERR_INPUT",
             mg_rootlocus_crossing(rl, build_magnet, NULL, 0, &found, &uvc, &dir) == MG_ERR_INPUT);
  check_true("sweep a == b -> MG_ERR_INPUT",
             mg_rootlocus_sweep(rl, build_magnet, NULL, 1, 1) == MG_ERR_INPUT);
  check_true("builder failure -> MG_ERR_CALLBACK",
             mg_rootlocus_sweep(rl, build_fail, NULL, 0, 1) == MG_ERR_CALLBACK);
  check_true("nfilled tells how far", rl->nfilled == 16);
  mg_rootlocus_free(rl);
  check_true("create npts 1 -> MG_ERR_INPUT", mg_rootlocus_create(3, 1, &rl) == MG_ERR_INPUT);
  mg_rootlocus_free(NULL);
}

static void test_branch_crossing(void) {
  mgRootLocus* rl = NULL;
  const int npts = 41;
  mg_rootlocus_create(2, npts, &rl);
  mg_rootlocus_sweep(rl, build_cross, NULL, 0.0, 1.0);
  /* the branch that starts at -p = 0 must end at -1 (not bounce back at p = 0.5) */
  int b0 = fabs(rl->re[0]) < fabs(rl->re[npts]) ? 0 : 1;
  check_abs("branch starting at 0 ends at -1", rl->re[b0 * npts + npts - 1], -1.0, 1e-12);
  double worst = 0;
  for (int k = 0; k < npts; k++) worst = fmax(worst, fabs(rl->re[b0 * npts + k] + rl->p[k]));
  check_abs("branch follows -p through the crossing", worst, 0, 1e-12);
  int found = 0;
  double pc = 0;
  mg_rootlocus_crossing(rl, build_cross, NULL, 1e-9, &found, &pc, NULL);
  check_true("stable everywhere (max Re = 0 only at p = 0): no crossing", !found);
  /* the plot (SVG): written, with the legend of the end values; refused
   * without a sweep, and an unwritable path is an error with its reason */
  char err[512] = "";
  const char* svg = MG_BINARY_DIR "/tests/test_rootlocus_cross.svg";
  remove(svg);
  int rc = mg_rootlocus_plot(rl, svg, "two crossing branches", err, sizeof(err));
  check_status("plot: written", rc, MG_OK);
  FILE* f = fopen(svg, "r");
  static char text[1 << 20];
  size_t nt = f ? fread(text, 1, sizeof(text) - 1, f) : 0;
  if (f) fclose(f);
  text[nt] = 0;
  /* PLplot strokes its text; the branches are the polylines through every
   * sweep point (41 vertices each) */
  int nbranch = 0;
  for (const char* q = strstr(text, "points=\""); q; q = strstr(q + 1, "points=\"")) {
    int nv = 0;
    for (const char* c = q + 8; *c && *c != '"'; c++) nv += *c == ',';
    nbranch += nv == npts;
  }
  check_true("plot: a complete SVG", strstr(text, "<svg") && strstr(text, "</svg>"));
  check_int("plot: polylines through all 41 sweep points (one per branch)", nbranch, 2);
  rc = mg_rootlocus_plot(rl, MG_BINARY_DIR "/no_such_dir/locus.svg", NULL, err, sizeof(err));
  printf("INFO unwritable plot: %s\n", err);
  check_true("plot into a missing directory: MG_ERR_IO with the reason",
             rc == MG_ERR_IO && strstr(err, "no_such_dir"));
  rl->nfilled = 0;
  rc = mg_rootlocus_plot(rl, svg, NULL, err, sizeof(err));
  check_true("plot without a sweep: MG_ERR_INPUT, 'no root locus to plot'",
             rc == MG_ERR_INPUT && strstr(err, "no root locus to plot"));
  mg_rootlocus_free(rl);
}

int main(void) {
  test_linearised_vs_cubic();
  test_sweep();
  test_branch_crossing();
  return mg_check_done();
}
