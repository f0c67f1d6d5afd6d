/* Linear analysis: finite-difference Jacobian vs analytic, eigenvalues and the
 * mode table of a matrix with known spectrum and eigenvectors, unstable list,
 * matrix files (text and MatrixMarket round trips), error paths. */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "maglev/linear.h"
#include "maglev/status.h"

#define TWOPI 6.283185307179586476925

/* ---- Jacobian ---- */
/* f(x) = [x0^2 x1 + sin(x2), exp(0.3 x0) - x1 x2 t, x0 x1 x2 + 2.5 x2^3] */
static int f3(double t, const double* x, double* f, void* ctx) {
  int* calls = ctx;
  if (calls) (*calls)++;
  f[0] = x[0] * x[0] * x[1] + sin(x[2]);
  f[1] = exp(0.3 * x[0]) - x[1] * x[2] * t;
  f[2] = x[0] * x[1] * x[2] + 2.5 * x[2] * x[2] * x[2];
  return 0;
}

static void jac3(double t, const double* x, double* J) {
  /* column-major J[i + 3 j] = df_i/dx_j */
  J[0] = 2 * x[0] * x[1];
  J[1] = 0.3 * exp(0.3 * x[0]);
  J[2] = x[1] * x[2];
  J[3] = x[0] * x[0];
  J[4] = -x[2] * t;
  J[5] = x[0] * x[2];
  J[6] = cos(x[2]);
  J[7] = -x[1] * t;
  J[8] = x[0] * x[1] + 7.5 * x[2] * x[2];
}

static int f_fail(double t, const double* x, double* f, void* ctx) {
  (void)t, (void)x, (void)f, (void)ctx;
  return -3;
}

static int f_nan(double t, const double* x, double* f, void* ctx) {
  (void)t, (void)ctx;
  f[0] = x[0];
  f[1] = NAN;
  return 0;
}

static void test_jacobian(void) {
  double x[3] = {1.385, -0.7213, 2.0571}, A[9], J[9], work[9];
  int calls = 0;
  const double t = 1.93;
  check_true("work size 3n", mg_jacobian_fd_work_size(3) == 9);
  check_true("jacobian ok", mg_jacobian_fd(f3, &calls, t, 3, x, NULL, 0, A, work) == MG_OK);
  check_true("2n callback calls", calls == 6);
  jac3(t, x, J);
  double worst = 0;
  for (int k = 0; k < 9; k++) worst = fmax(worst, fabs(A[k] - J[k]) / fmax(fabs(J[k]), 1.0));
  check_abs("FD Jacobian vs analytic (max rel/abs error)", worst, 0, 1e-9);
  /* tiny states: the caller's typical scale (1) sets the step, not |x| */
  double xs[3] = {2.1e-7, -3.3e-7, 1.7e-7}, scale[3] = {1.0, 1.0, 1.0};
  mg_jacobian_fd(f3, NULL, t, 3, xs, scale, 0, A, work);
  jac3(t, xs, J);
  worst = 0;
  for (int k = 0; k < 9; k++) worst = fmax(worst, fabs(A[k] - J[k]) / fmax(fabs(J[k]), 1.0));
  check_abs("FD Jacobian at tiny states with xscale = 1", worst, 0, 1e-9);
  check_true("x0 not modified", x[0] == 1.385 && x[1] == -0.7213 && x[2] == 2.0571);
  check_true("callback failure -> MG_ERR_CALLBACK",
             mg_jacobian_fd(f_fail, NULL, 0, 3, x, NULL, 0, A, work) == MG_ERR_CALLBACK);
  check_true("NaN from callback -> MG_ERR_NONFINITE",
             mg_jacobian_fd(f_nan, NULL, 0, 2, x, NULL, 0, A, work) == MG_ERR_NONFINITE);
  double zero[3] = {0, 0, 0}, zs[3] = {0, 0, 0};
  check_true("zero state with zero scale -> MG_ERR_INPUT",
             mg_jacobian_fd(f3, NULL, 0, 3, zero, zs, 0, A, work) == MG_ERR_INPUT);
  check_true("n = 0 -> MG_ERR_INPUT",
             mg_jacobian_fd(f3, NULL, 0, 0, x, NULL, 0, A, work) == MG_ERR_INPUT);
  check_true("NULL f -> MG_ERR_INPUT",
             mg_jacobian_fd(NULL, NULL, 0, 3, x, NULL, 0, A, work) == MG_ERR_INPUT);
}

/* ---- eigenvalues and modes ---- */
/* A = H J H with H = I - 2 v v^T / v^T v (H = H^-1) and J block diagonal:
 * blocks [[s, w], [-w, s]] (eigenvalues s +- i w, eigenvectors e_a -+ i e_b)
 * and real diagonal entries. Eigenvectors of A: H e_a -+ i H e_b. */
#define NE 7
static const double SIG[3] = {-0.4125, 0.0317, -2.85}; /* pair real parts */
static const double OMG[3] = {19.37, 4.113, 61.2};     /* pair imaginary parts */
static const double REAL[1] = {-5.375};                /* real eigenvalue */

static void build_known(double* A, double* H) {
  double v[NE] = {0.3, -1.2, 0.77, 0.05, 2.1, -0.41, 0.9}, vv = 0, J[NE * NE] = {0}, T[NE * NE];
  for (int i = 0; i < NE; i++) vv += v[i] * v[i];
  for (int j = 0; j < NE; j++)
    for (int i = 0; i < NE; i++) H[j * NE + i] = (i == j) - 2 * v[i] * v[j] / vv;
  for (int b = 0; b < 3; b++) {
    int a = 2 * b;
    J[a * NE + a] = SIG[b];
    J[(a + 1) * NE + (a + 1)] = SIG[b];
    J[(a + 1) * NE + a] = OMG[b];
    J[a * NE + (a + 1)] = -OMG[b];
  }
  J[6 * NE + 6] = REAL[0];
  /* A = H J H */
  for (int j = 0; j < NE; j++)
    for (int i = 0; i < NE; i++) {
      double s = 0;
      for (int k = 0; k < NE; k++) s += J[k * NE + i] * H[j * NE + k];
      T[j * NE + i] = s;
    }
  for (int j = 0; j < NE; j++)
    for (int i = 0; i < NE; i++) {
      double s = 0;
      for (int k = 0; k < NE; k++) s += H[k * NE + i] * T[j * NE + k];
      A[j * NE + i] = s;
    }
}

static void test_modes(void) {
  double A[NE * NE], H[NE * NE], wr[NE], wi[NE];
  build_known(A, H);
  size_t lw = mg_modes_work_size(NE);
  double* work = malloc(sizeof(double) * lw);
  mgMode modes[NE];
  int nm = 0;
  check_true("modes ok",
             mg_modes_compute(NE, A, MG_MODE_SORT_FREQ, modes, &nm, wr, wi, work) == MG_OK);
  check_true("4 modes: 3 pairs + 1 real", nm == 4);
  /* by frequency: OMG sorted 4.113, 19.37, 61.2 -> blocks 1, 0, 2; real last */
  const int order[3] = {1, 0, 2};
  for (int k = 0; k < 3; k++) {
    int b = order[k];
    char what[96];
    double lam = hypot(SIG[b], OMG[b]);
    snprintf(what, sizeof what, "mode %d frequency (Hz)", k + 1);
    check_rel(what, modes[k].freq_hz, OMG[b] / TWOPI, 1e-12);
    snprintf(what, sizeof what, "mode %d damping ratio", k + 1);
    check_rel(what, modes[k].damping, -SIG[b] / lam, 1e-10);
    snprintf(what, sizeof what, "mode %d time constant (s)", k + 1);
    check_rel(what, modes[k].tau, 1 / fabs(SIG[b]), 1e-10);
    /* dominant state: largest |H e_a|^2 + |H e_b|^2 */
    int a = 2 * b, best = 0;
    double mag[NE], tot = 0;
    for (int i = 0; i < NE; i++) {
      mag[i] = H[a * NE + i] * H[a * NE + i] + H[(a + 1) * NE + i] * H[(a + 1) * NE + i];
      tot += mag[i];
      if (mag[i] > mag[best]) best = i;
    }
    snprintf(what, sizeof what, "mode %d dominant state index %d", k + 1, best);
    check_true(what, modes[k].dom_state[0] == best);
    snprintf(what, sizeof what, "mode %d dominant share", k + 1);
    check_rel(what, modes[k].dom_share[0], mag[best] / tot, 1e-10);
    check_true("pair flag", modes[k].is_pair);
  }
  check_true("real mode last", !modes[3].is_pair);
  check_rel("real mode rate", modes[3].re, REAL[0], 1e-12);
  check_rel("real mode damping +1", modes[3].damping, 1.0, 0);
  check_rel("real mode time constant", modes[3].tau, 1 / fabs(REAL[0]), 1e-12);
  check_rel("dominant magnitude normalised to 1", modes[0].dom_mag[0], 1.0, 1e-15);
  /* sort by real part: the unstable pair first */
  mg_modes_compute(NE, A, MG_MODE_SORT_REAL, modes, &nm, NULL, NULL, work);
  check_rel("sort real: first is unstable pair", modes[0].re, SIG[1], 1e-10);
  check_rel("sort real: last is the real root", modes[3].re, REAL[0], 1e-12);
  mg_modes_compute(NE, A, MG_MODE_SORT_DAMPING, modes, &nm, NULL, NULL, work);
  check_true("sort damping: negative damping first",
             modes[0].damping < 0 && modes[1].damping <= modes[2].damping);
  /* unstable eigenvalues: the pair 0.0317 +- 4.113i */
  int idx[NE];
  int nu = mg_eig_unstable(NE, wr, wi, 1e-9, idx, NE);
  check_true("two unstable eigenvalues", nu == 2 && fabs(wr[idx[0]] - SIG[1]) < 1e-10 &&
                                             fabs(fabs(wi[idx[1]]) - OMG[1]) < 1e-10);
  check_true("unstable above a tolerance 0.05: none",
             mg_eig_unstable(NE, wr, wi, 0.05, idx, NE) == 0);
  check_true("unstable count with maxidx 1", mg_eig_unstable(NE, wr, wi, 0, idx, 1) == 2);
  const char* names[NE] = {"z", "zdot", "phi", "phidot", "I1", "I2", "h"};
  FILE* fp = tmpfile();
  check_true("write modes", fp && mg_modes_write(fp, modes, nm, names) == MG_OK);
  if (fp) fclose(fp);
  mg_modes_compute(NE, A, MG_MODE_SORT_FREQ, modes, &nm, NULL, NULL, work);
  mg_modes_write(stdout, modes, nm, names);
  /* errors */
  A[3] = NAN;
  check_true(
      "NaN in A -> MG_ERR_NONFINITE",
      mg_modes_compute(NE, A, MG_MODE_SORT_FREQ, modes, &nm, NULL, NULL, work) == MG_ERR_NONFINITE);
  check_true("bad sort -> MG_ERR_INPUT",
             mg_modes_compute(NE, A, (mgtModeSort)9, modes, &nm, NULL, NULL, work) == MG_ERR_INPUT);
  check_true("eig n = 0 -> MG_ERR_INPUT", mg_eig(0, A, wr, wi, NULL, work) == MG_ERR_INPUT);
  free(work);
}

/* ---- matrix files ---- */
static void test_matrix_io(void) {
  const int nr = 4, nc = 3;
  double A[12] = {1.0 / 3, 0, -2.5e-300, 7.125, 0, 0, 1e300, -0.1, 6.02214076e23, 0, 0, -1};
  double B[12];
  char err[256] = "";
  const char* mtx = MG_BINARY_DIR "/tests/test_linear_A.mtx";
  const char* txt = MG_BINARY_DIR "/tests/test_linear_A.txt";
  check_true("write mtx", mg_matrix_write_mtx(mtx, nr, nc, A, err, sizeof err) == MG_OK);
  check_true("read mtx", mg_matrix_read_mtx(mtx, nr, nc, B, err, sizeof err) == MG_OK);
  int same = 1;
  for (int k = 0; k < 12; k++) same &= A[k] == B[k];
  check_true("mtx round trip is exact (%.17g)", same);
  /* nonzero count in the header */
  FILE* fp = fopen(mtx, "r");
  char line[256];
  int r = 0, c = 0, nz = 0;
  if (fp) {
    if (fgets(line, sizeof line, fp))
      check_str("mtx banner", line, "%%MatrixMarket matrix coordinate real general\n");
    while (fgets(line, sizeof line, fp) && line[0] == '%') {
    }
    sscanf(line, "%d %d %d", &r, &c, &nz);
    fclose(fp);
  }
  check_true("mtx size line 4 3 7", r == 4 && c == 3 && nz == 7);
  check_true("read with the wrong size -> MG_ERR_INPUT",
             mg_matrix_read_mtx(mtx, 3, 3, B, err, sizeof err) == MG_ERR_INPUT);
  printf("INFO message: %s\n", err);
  check_true("message has file:line", strstr(err, "test_linear_A.mtx:3:") != NULL);
  /* dense text: parse it as MATLAB load would (rows of numbers) */
  A[5] = NAN;
  A[9] = -INFINITY;
  check_true("write txt", mg_matrix_write_txt(txt, nr, nc, A, err, sizeof err) == MG_OK);
  fp = fopen(txt, "r");
  int ok = fp != NULL, rows = 0;
  while (fp && fgets(line, sizeof line, fp)) {
    char* s = line;
    for (int j = 0; j < nc; j++) {
      char* e;
      double v = strtod(s, &e);
      double ref = A[j * nr + rows];
      if (e == s || !(v == ref || (isnan(v) && isnan(ref)))) ok = 0;
      s = e;
    }
    rows++;
  }
  if (fp) fclose(fp);
  check_true("txt: 4 rows of 3 exact values (NaN, -Inf spelled for MATLAB)", ok && rows == 4);
  check_true("mtx refuses NaN -> MG_ERR_NONFINITE",
             mg_matrix_write_mtx(mtx, nr, nc, A, err, sizeof err) == MG_ERR_NONFINITE);
  check_true(
      "write to a missing directory -> MG_ERR_IO",
      mg_matrix_write_txt("/nonexistent/dir/A.txt", nr, nc, A, err, sizeof err) == MG_ERR_IO);
  check_true("read missing file -> MG_ERR_IO",
             mg_matrix_read_mtx("/nonexistent/A.mtx", nr, nc, B, err, sizeof err) == MG_ERR_IO);
  check_true("read a non-MatrixMarket file -> MG_ERR_INPUT",
             mg_matrix_read_mtx(txt, nr, nc, B, err, sizeof err) == MG_ERR_INPUT);
  check_true("write 0 rows -> MG_ERR_INPUT",
             mg_matrix_write_mtx(mtx, 0, nc, A, err, sizeof err) == MG_ERR_INPUT);
}

int main(void) {
  test_jacobian();
  test_modes();
  test_matrix_io();
  return mg_check_done();
}
