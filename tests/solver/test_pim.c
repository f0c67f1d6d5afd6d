/* Precise integration method: closed forms, Taylor vs Pade cores, exactness
 * for ramps, and a 50-state random system against CVODE. */
#include <cvode/cvode.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "check.h"
#include "maglev/pim.h"
#include "maglev/status.h"

/* allocation counter: interpose malloc & co. (glibc, not under ASan, which
 * owns the allocator) so that the step can be checked to allocate nothing */
#include "alloc_count.h"

/* largest |a - b| over k entries, divided by the largest |b| */
static double relmax(size_t k, const double* a, const double* b) {
  double e = 0, s = 0;
  for (size_t i = 0; i < k; i++) {
    if (fabs(a[i] - b[i]) > e) e = fabs(a[i] - b[i]);
    if (fabs(b[i]) > s) s = fabs(b[i]);
  }
  return e / (s > 0 ? s : 1);
}

/* deterministic uniform numbers in [-1, 1) */
static unsigned long long rng_state = 0x2545F4914F6CDD1DULL;
static double urand(void) {
  rng_state ^= rng_state << 13;
  rng_state ^= rng_state >> 7;
  rng_state ^= rng_state << 17;
  return (double)(rng_state >> 11) / 9007199254740992.0 * 2.0 - 1.0;
}

/* damped oscillator x'' + 2 zeta w x' + w^2 x = u: A = [[0,1],[-w^2,-2 zeta w]] */
static const double W0 = 8.6079638, ZETA = 0.0523;

static void oscillator(double* A, double* B) {
  A[0] = 0;              /* (0,0) */
  A[1] = -W0 * W0;       /* (1,0) */
  A[2] = 1;              /* (0,1) */
  A[3] = -2 * ZETA * W0; /* (1,1) */
  B[0] = 0;
  B[1] = 1;
}

/* closed form e^{At} = e^{-zeta w t} [cos(wd t) I + sin(wd t)/wd (A + zeta w I)] */
static void oscillator_expm(double t, double* E) {
  double wd = W0 * sqrt(1 - ZETA * ZETA), sw = ZETA * W0, e = exp(-sw * t);
  double c = cos(wd * t), s = sin(wd * t) / wd;
  E[0] = e * (c + s * sw);
  E[1] = e * s * (-W0 * W0);
  E[2] = e * s;
  E[3] = e * (c + s * (-2 * sw + sw));
}

/* exact response to u = a + b t from (x0, v0) */
static void oscillator_ramp(double t, double a, double b, double x0, double v0, double* x) {
  double w2 = W0 * W0, wd = W0 * sqrt(1 - ZETA * ZETA), sw = ZETA * W0;
  double c1 = b / w2, c0 = (a - 2 * sw * c1) / w2;
  double C1 = x0 - c0, C2 = (v0 - c1 + sw * C1) / wd;
  double e = exp(-sw * t), c = cos(wd * t), s = sin(wd * t);
  x[0] = c0 + c1 * t + e * (C1 * c + C2 * s);
  x[1] = c1 + e * (-sw * (C1 * c + C2 * s) + wd * (-C1 * s + C2 * c));
}

/* ---- CVODE reference for dx/dt = A x + B u(t), u piecewise linear ---- */
#define NR 50
#define MR 3
typedef struct {
  const double* A;
  const double* B;
  const double* unode; /* (MR x nnode) input at the nodes, column per node */
  double h;            /* node spacing */
  int nnode;
} RefSys;

static void input_at(const RefSys* r, double t, double* u) {
  int k = (int)floor(t / r->h);
  if (k < 0) k = 0;
  if (k > r->nnode - 2) k = r->nnode - 2;
  double s = (t - k * r->h) / r->h;
  for (int j = 0; j < MR; j++)
    u[j] = (1 - s) * r->unode[(size_t)k * MR + j] + s * r->unode[(size_t)(k + 1) * MR + j];
}

static int ref_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* ud) {
  const RefSys* r = ud;
  const double* x = N_VGetArrayPointer(y);
  double* f = N_VGetArrayPointer(ydot);
  double u[MR];
  input_at(r, t, u);
  for (int i = 0; i < NR; i++) {
    double s = 0;
    for (int j = 0; j < NR; j++) s += r->A[(size_t)j * NR + i] * x[j];
    for (int j = 0; j < MR; j++) s += r->B[(size_t)j * NR + i] * u[j];
    f[i] = s;
  }
  return 0;
}

static int ref_jac(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* ud, N_Vector t1,
                   N_Vector t2, N_Vector t3) {
  (void)t, (void)y, (void)fy, (void)t1, (void)t2, (void)t3;
  const RefSys* r = ud;
  for (int j = 0; j < NR; j++)
    for (int i = 0; i < NR; i++) SM_ELEMENT_D(J, i, j) = r->A[(size_t)j * NR + i];
  return 0;
}

static void test_closed_forms(void) {
  mgPim* p = NULL;
  double A[4], B[2], E[4];
  mgPimOptions opt;
  mg_pim_options_default(&opt);
  check_true("create 2x2", mg_pim_create(2, 1, &p) == MG_OK);
  oscillator(A, B);
  const double dts[3] = {0.0137, 0.25, 1.7};
  for (int k = 0; k < 3; k++) {
    char what[96];
    for (int core = 0; core < 2; core++) {
      opt.core = core ? MG_PIM_PADE13 : MG_PIM_TAYLOR;
      mg_pim_setup(p, A, B, dts[k], &opt);
      oscillator_expm(dts[k], E);
      snprintf(what, sizeof what, "oscillator e^{A dt} dt=%g %s", dts[k], core ? "pade" : "taylor");
      check_abs(what, relmax(4, p->Phi, E), 0, 1e-12);
    }
  }
  /* rotation A = [[0,-w],[w,0]]: e^{At} = [[c,-s],[s,c]] */
  double w = 3.71;
  double R[4] = {0, w, -w, 0};
  for (int core = 0; core < 2; core++) {
    opt.core = core ? MG_PIM_PADE13 : MG_PIM_TAYLOR;
    double t = 0.913;
    mg_pim_setup(p, R, B, t, &opt);
    double c = cos(w * t), s = sin(w * t);
    double Er[4] = {c, s, -s, c};
    check_abs(core ? "rotation e^{At} pade" : "rotation e^{At} taylor", relmax(4, p->Phi, Er), 0,
              1e-12);
  }
  mg_pim_free(p);
}

static void test_ramp(void) {
  mgPim* p = NULL;
  double A[4], B[2], work[1];
  oscillator(A, B);
  mg_pim_create(2, 1, &p);
  const double a = 3.85, b = -2.17, x0 = 0.0123, v0 = -0.271, tend = 2.5;
  /* forced response with a ramp input, several step sizes */
  const double dts[3] = {0.1, 0.0125, 0.3125};
  double xend[3][2];
  for (int k = 0; k < 3; k++) {
    mg_pim_setup(p, A, B, dts[k], NULL);
    int nstep = (int)lround(tend / dts[k]);
    double x[2] = {x0, v0}, xn[2];
    for (int s = 0; s < nstep; s++) {
      double u0 = a + b * s * dts[k], u1 = a + b * (s + 1) * dts[k];
      mg_pim_step(p, x, &u0, &u1, xn, work);
      x[0] = xn[0];
      x[1] = xn[1];
    }
    double ex[2];
    oscillator_ramp(nstep * dts[k], a, b, x0, v0, ex);
    char what[80];
    snprintf(what, sizeof what, "ramp response vs exact, dt=%g", dts[k]);
    check_abs(what, relmax(2, x, ex), 0, 1e-12);
    xend[k][0] = x[0];
    xend[k][1] = x[1];
  }
  check_abs("ramp: dt=0.0125 vs dt=0.1", relmax(2, xend[1], xend[0]), 0, 1e-12);
  check_abs("ramp: dt=0.3125 vs dt=0.1", relmax(2, xend[2], xend[0]), 0, 1e-12);
  /* a single long step is exact too */
  mg_pim_setup(p, A, B, tend, NULL);
  double x[2] = {x0, v0}, xn[2], u0 = a, u1 = a + b * tend, ex[2];
  mg_pim_step(p, x, &u0, &u1, xn, work);
  oscillator_ramp(tend, a, b, x0, v0, ex);
  check_abs("ramp: one step of 2.5 s vs exact", relmax(2, xn, ex), 0, 1e-12);
  mg_pim_free(p);
}

static void test_random_vs_cvode(void) {
  static double A[NR * NR], B[NR * MR];
  /* A = -1.6 I + R/sqrt(n) + (K - K^T) 3/sqrt(n): stable, oscillatory */
  for (int j = 0; j < NR; j++)
    for (int i = 0; i < NR; i++) A[(size_t)j * NR + i] = urand() / sqrt(NR);
  for (int j = 0; j < NR; j++)
    for (int i = 0; i < j; i++) {
      double k = 3.0 * urand() / sqrt(NR);
      A[(size_t)j * NR + i] += k;
      A[(size_t)i * NR + j] -= k;
    }
  for (int i = 0; i < NR; i++) A[(size_t)i * NR + i] -= 1.6;
  for (int k = 0; k < NR * MR; k++) B[k] = urand();

  /* Taylor and Pade cores agree on Phi, G0, G1 */
  const double h = 0.02;
  mgPim *pt = NULL, *pp = NULL;
  mgPimOptions opt;
  mg_pim_options_default(&opt);
  mg_pim_create(NR, MR, &pt);
  mg_pim_create(NR, MR, &pp);
  check_true("setup taylor 50", mg_pim_setup(pt, A, B, h, &opt) == MG_OK);
  opt.core = MG_PIM_PADE13;
  check_true("setup pade 50", mg_pim_setup(pp, A, B, h, &opt) == MG_OK);
  check_abs("taylor vs pade: Phi", relmax(NR * NR, pt->Phi, pp->Phi), 0, 1e-12);
  check_abs("taylor vs pade: G0", relmax(NR * MR, pt->G0, pp->G0), 0, 1e-12);
  check_abs("taylor vs pade: G1", relmax(NR * MR, pt->G1, pp->G1), 0, 1e-12);
  /* long step: Pade squarings kick in */
  opt.core = MG_PIM_TAYLOR;
  mg_pim_setup(pt, A, B, 3.3, &opt);
  opt.core = MG_PIM_PADE13;
  mg_pim_setup(pp, A, B, 3.3, &opt);
  check_abs("taylor vs pade: Phi, dt=3.3", relmax(NR * NR, pt->Phi, pp->Phi), 0, 1e-12);
  check_abs("taylor vs pade: G1, dt=3.3", relmax(NR * MR, pt->G1, pp->G1), 0, 1e-12);
  mg_pim_setup(pt, A, B, h, NULL);

  /* piecewise linear input on nodes every h */
  const double tend = 2.0;
  int nnode = (int)lround(tend / h) + 1;
  double* unode = malloc(sizeof(double) * MR * nnode);
  for (int k = 0; k < nnode; k++)
    for (int j = 0; j < MR; j++)
      unode[(size_t)k * MR + j] = sin(1.3 * (j + 1) * k * h + 0.4 * j) + 0.3 * urand();
  RefSys rs = {A, B, unode, h, nnode};
  double x[NR], xn[NR], work[MR];
  for (int i = 0; i < NR; i++) x[i] = urand();

  SUNContext ctx;
  SUNContext_Create(NULL, &ctx);
  N_Vector y = N_VNew_Serial(NR, ctx);
  for (int i = 0; i < NR; i++) NV_Ith_S(y, i) = x[i];
  void* cv = CVodeCreate(CV_BDF, ctx);
  CVodeInit(cv, ref_rhs, 0.0, y);
  CVodeSStolerances(cv, 1e-12, 1e-14);
  CVodeSetUserData(cv, &rs);
  CVodeSetMaxNumSteps(cv, 200000);
  SUNMatrix J = SUNDenseMatrix(NR, NR, ctx);
  SUNLinearSolver LS = SUNLinSol_Dense(y, J, ctx);
  CVodeSetLinearSolver(cv, LS, J);
  CVodeSetJacFn(cv, ref_jac);
  double worst = 0;
  int cvfail = 0;
  for (int k = 0; k + 1 < nnode; k++) {
    mg_pim_step(pt, x, &unode[(size_t)k * MR], &unode[(size_t)(k + 1) * MR], xn, work);
    for (int i = 0; i < NR; i++) x[i] = xn[i];
    /* stop at the kink of u so that CVODE never steps across it */
    double tout = (k + 1) * h, tret;
    CVodeSetStopTime(cv, tout);
    if (CVode(cv, tout, y, &tret, CV_NORMAL) < 0) cvfail = 1;
    double e = relmax(NR, x, N_VGetArrayPointer(y));
    if (e > worst) worst = e;
  }
  check_true("cvode integrated", !cvfail);
  check_abs("50-state random system vs CVODE (max over 100 steps)", worst, 0, 1e-8);
  CVodeFree(&cv);
  SUNLinSolFree(LS);
  SUNMatDestroy(J);
  N_VDestroy(y);
  SUNContext_Free(&ctx);
  free(unode);
  mg_pim_free(pt);
  mg_pim_free(pp);
}

/* 10 000 steps of a 50-state system allocate nothing */
static void test_no_alloc(void) {
#ifdef MG_COUNT_ALLOC
  const int n = 50, m = 3;
  double* A = malloc(sizeof(double) * n * n);
  double* B = malloc(sizeof(double) * n * m);
  for (int k = 0; k < n * n; k++) A[k] = 0.1 * urand();
  for (int i = 0; i < n; i++) A[i * n + i] -= 2.0;
  for (int k = 0; k < n * m; k++) B[k] = urand();
  mgPim* p = NULL;
  long c0 = mg_nalloc;
  mg_pim_create(n, m, &p);
  check_true("allocation counter sees mg_pim_create", mg_nalloc - c0 >= 5);
  mg_pim_setup(p, A, B, 0.01, NULL);
  double x[50] = {1.0}, xn[50], u0[3] = {0.1, 0.2, 0.3}, u1[3] = {0.2, 0.1, 0.0}, work[3];
  mg_pim_step(p, x, u0, u1, xn, work); /* warm-up: BLAS initialisation */
  long before = mg_nalloc;
  for (int s = 0; s < 10000; s++) {
    mg_pim_step(p, (s & 1) ? xn : x, u0, u1, (s & 1) ? x : xn, work);
  }
  long count = mg_nalloc - before;
  check_abs("allocations in 10000 steps", (double)count, 0, 0);
  mg_pim_free(p);
  free(A);
  free(B);
#else
  check_true("allocation count skipped (sanitizer or non-glibc)", 1);
#endif
}

/* mg_pim_step_base_multi / _finish_multi (k = 6 systems sharing one
 * propagator, 53 states and 23 inputs: odd sizes exercise the remainders of
 * the blocked kernel) against mg_pim_step_base / _finish per system */
static void test_multi(void) {
  enum { N = 53, M = 23, K = 6 };
  static double A[N * N], B[N * M], X[N * K], U0[M * K], U1[M * K], dU[M * K];
  static double Bs[N * K], Xn[N * K], b1[N], x1[N], work[M];
  for (int k = 0; k < N * N; k++) A[k] = urand() / sqrt(N);
  for (int i = 0; i < N; i++) A[(size_t)i * N + i] -= 2.385;
  for (int k = 0; k < N * M; k++) B[k] = urand();
  for (int k = 0; k < N * K; k++) X[k] = urand();
  for (int k = 0; k < M * K; k++) U0[k] = urand(), U1[k] = urand(), dU[k] = U1[k] - U0[k];
  for (int c = 0; c < K; c++) U0[(size_t)c * M + 7] = U1[(size_t)c * M + 7] = dU[(size_t)c * M + 7] = 0;
  mgPim* p = NULL;
  mgPimOptions o;
  mg_pim_options_default(&o);
  if (mg_pim_create(N, M, &p) || mg_pim_setup(p, A, B, 0.0137, &o)) {
    check_true("multi: set-up", 0);
    return;
  }
  check_int("multi: base status", mg_pim_step_base_multi(p, K, X, U0, Bs), MG_OK);
  check_int("multi: finish status", mg_pim_step_finish_multi(p, K, Bs, dU, Xn), MG_OK);
  double eb = 0, ex = 0;
  for (int c = 0; c < K; c++) {
    mg_pim_step_base(p, X + (size_t)c * N, U0 + (size_t)c * M, b1);
    mg_pim_step_finish(p, b1, U0 + (size_t)c * M, U1 + (size_t)c * M, x1, work);
    eb = fmax(eb, relmax(N, Bs + (size_t)c * N, b1));
    ex = fmax(ex, relmax(N, Xn + (size_t)c * N, x1));
  }
  check_abs("multi: Phi X + G0 U0 against the per-system dgemv (relative, 6 systems)", eb, 0, 1e-14);
  check_abs("multi: + G1 (U1 - U0) against the per-system dgemv (relative)", ex, 0, 1e-14);
  check_int("multi: k = 0 refused", mg_pim_step_base_multi(p, 0, X, U0, Bs), MG_ERR_INPUT);
  mg_pim_free(p);
}

static void test_errors(void) {
  mgPim* p = NULL;
  double A[4], B[2], x[2] = {1, 2}, u = 0, work[1];
  oscillator(A, B);
  mgPimOptions opt;
  mg_pim_options_default(&opt);
  check_true("create n=0 -> MG_ERR_INPUT", mg_pim_create(0, 1, &p) == MG_ERR_INPUT && !p);
  check_true("create m<0 -> MG_ERR_INPUT", mg_pim_create(2, -1, &p) == MG_ERR_INPUT);
  check_true("create NULL out -> MG_ERR_INPUT", mg_pim_create(2, 1, NULL) == MG_ERR_INPUT);
  mg_pim_create(2, 1, &p);
  check_true("step before setup -> MG_ERR_INPUT",
             mg_pim_step(p, x, &u, &u, x + 0, work) == MG_ERR_INPUT);
  check_true("setup dt=0 -> MG_ERR_INPUT", mg_pim_setup(p, A, B, 0.0, NULL) == MG_ERR_INPUT);
  check_true("setup dt=NaN -> MG_ERR_INPUT", mg_pim_setup(p, A, B, NAN, NULL) == MG_ERR_INPUT);
  check_true("setup B=NULL with m=1 -> MG_ERR_INPUT",
             mg_pim_setup(p, A, NULL, 0.1, NULL) == MG_ERR_INPUT);
  opt.taylor_order = 0;
  check_true("setup order 0 -> MG_ERR_INPUT", mg_pim_setup(p, A, B, 0.1, &opt) == MG_ERR_INPUT);
  opt.taylor_order = 4;
  opt.core = (mgtPimCore)7;
  check_true("setup bad core -> MG_ERR_INPUT", mg_pim_setup(p, A, B, 0.1, &opt) == MG_ERR_INPUT);
  A[1] = NAN;
  check_true("setup NaN in A -> MG_ERR_NONFINITE",
             mg_pim_setup(p, A, B, 0.1, NULL) == MG_ERR_NONFINITE);
  oscillator(A, B);
  mg_pim_setup(p, A, B, 0.1, NULL);
  double xn[2];
  check_true("step aliasing x -> MG_ERR_INPUT", mg_pim_step(p, x, &u, &u, x, work) == MG_ERR_INPUT);
  check_true("step u0=NULL -> MG_ERR_INPUT", mg_pim_step(p, x, NULL, &u, xn, work) == MG_ERR_INPUT);
  check_true("step work=NULL -> MG_ERR_INPUT", mg_pim_step(p, x, &u, &u, xn, NULL) == MG_ERR_INPUT);
  check_true("work size = m", mg_pim_work_size(p) == 1);
  mg_pim_free(p);
  /* no inputs */
  check_true("create m=0", mg_pim_create(2, 0, &p) == MG_OK);
  check_true("setup m=0, B=NULL", mg_pim_setup(p, A, NULL, 0.1, NULL) == MG_OK);
  check_true("step m=0", mg_pim_step(p, x, NULL, NULL, xn, NULL) == MG_OK);
  double E[4];
  oscillator_expm(0.1, E);
  check_abs("m=0: step = e^{A dt} x",
            relmax(2, xn, (double[]){E[0] * x[0] + E[2] * x[1], E[1] * x[0] + E[3] * x[1]}), 0,
            1e-12);
  mg_pim_free(p);
  mg_pim_free(NULL);
}

int main(void) {
  test_closed_forms();
  test_ramp();
  test_random_vs_cvode();
  test_no_alloc();
  test_multi();
  test_errors();
  return mg_check_done();
}
