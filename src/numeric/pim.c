/* Precise integration method for LTI systems (see include/maglev/pim.h). */
#include "maglev/pim.h"

#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/status.h"

/* number of N x N scratch matrices (the Pade core needs the most) */
#define PIM_NSCRATCH 9
/* largest number of squarings the Taylor core may raise N to */
#define PIM_MAX_SQUARE 200

void mg_pim_options_default(mgPimOptions* opt) {
  if (!opt) return;
  opt->core = MG_PIM_TAYLOR;
  opt->nsquare = 20;
  opt->taylor_order = 4;
  opt->taylor_norm = 1e-3;
}

int mg_pim_create(int n, int m, mgPim** out) {
  if (!out) return MG_ERR_INPUT;
  *out = NULL;
  if (n <= 0 || m < 0) return MG_ERR_INPUT;
  size_t N = (size_t)n + 2 * (size_t)m;
  mgPim* p = calloc(1, sizeof(*p));
  if (!p) return MG_ERR_MEMORY;
  p->n = n;
  p->m = m;
  p->Phi = calloc((size_t)n * n, sizeof(double));
  p->G0 = calloc((size_t)n * (m > 0 ? m : 1), sizeof(double));
  p->G1 = calloc((size_t)n * (m > 0 ? m : 1), sizeof(double));
  p->scratch = calloc(PIM_NSCRATCH * N * N, sizeof(double));
  p->ipiv = calloc(N, sizeof(int));
  if (!p->Phi || !p->G0 || !p->G1 || !p->scratch || !p->ipiv) {
    mg_pim_free(p);
    return MG_ERR_MEMORY;
  }
  *out = p;
  return MG_OK;
}

void mg_pim_free(mgPim* p) {
  if (!p) return;
  free(p->Phi);
  free(p->G0);
  free(p->G1);
  free(p->scratch);
  free(p->ipiv);
  free(p);
}

size_t mg_pim_work_size(const mgPim* p) { return p ? (size_t)p->m : 0; }

/* 1-norm (largest column sum) of an N x N matrix */
static double norm1(int N, const double* M) {
  double best = 0;
  for (int j = 0; j < N; j++) {
    double s = 0;
    for (int i = 0; i < N; i++) s += fabs(M[(size_t)j * N + i]);
    if (s > best) best = s;
  }
  return best;
}

static void set_identity(int N, double* M, double diag) {
  memset(M, 0, sizeof(double) * (size_t)N * N);
  for (int i = 0; i < N; i++) M[(size_t)i * N + i] = diag;
}

/* Zhong's precise integration: Ta = e^{Mdt} - I without forming I + small.
 * Taylor core on tau = 1/2^nsq of Mdt (Horner form
 *   Ta(tau) = X (I + X/2 (I + X/3 (... (I + X/q)))),  X = Mdt / 2^nsq),
 * then nsq squarings e^{2X} - I = 2 Ta + Ta Ta. Uses 3 scratch matrices. */
static void expm1_taylor(int N, const double* Mdt, int nsq, int order, double* scratch,
                         double* Ta) {
  size_t NN = (size_t)N * N;
  double* X = scratch;
  double* P = scratch + NN;
  double* W = scratch + 2 * NN;
  double scale = ldexp(1.0, -nsq);
  for (size_t k = 0; k < NN; k++) X[k] = Mdt[k] * scale;
  /* P = I + X/q, then P = I + (X/k) P for k = q-1..2, Ta = X P */
  set_identity(N, P, 1.0);
  if (order >= 2) {
    for (size_t k = 0; k < NN; k++) P[k] += X[k] / order;
    for (int k = order - 1; k >= 2; k--) {
      set_identity(N, W, 1.0);
      cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, N, N, N, 1.0 / k, X, N, P, N, 1.0, W,
                  N);
      memcpy(P, W, sizeof(double) * NN);
    }
  }
  cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, N, N, N, 1.0, X, N, P, N, 0.0, Ta, N);
  /* squarings: Ta <- 2 Ta + Ta Ta (Zhong 1994) */
  for (int s = 0; s < nsq; s++) {
    for (size_t k = 0; k < NN; k++) W[k] = 2.0 * Ta[k];
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, N, N, N, 1.0, Ta, N, Ta, N, 1.0, W, N);
    memcpy(Ta, W, sizeof(double) * NN);
  }
}

/* Higham (2005) scaling and squaring with the [13/13] Pade approximant:
 * E = e^{Mdt}. Uses 7 scratch matrices; returns MG_OK, MG_ERR_SINGULAR or
 * MG_ERR_LAPACK. */
static int expm_pade13(int N, const double* Mdt, double* scratch, int* ipiv, double* E) {
  static const double b[14] = {64764752532480000.0,
                               32382376266240000.0,
                               7771770303897600.0,
                               1187353796428800.0,
                               129060195264000.0,
                               10559470521600.0,
                               670442572800.0,
                               33522128640.0,
                               1323241920.0,
                               40840800.0,
                               960960.0,
                               16380.0,
                               182.0,
                               1.0};
  const double theta13 = 5.371920351148152; /* Higham 2005, Table 2.3 */
  size_t NN = (size_t)N * N;
  double* X = scratch;
  double* A2 = scratch + NN;
  double* A4 = scratch + 2 * NN;
  double* A6 = scratch + 3 * NN;
  double* U = scratch + 4 * NN;
  double* V = scratch + 5 * NN;
  double* W = scratch + 6 * NN;
  double nrm = norm1(N, Mdt);
  int s = 0;
  if (nrm > theta13) s = (int)ceil(log2(nrm / theta13));
  if (s < 0) s = 0;
  double scale = ldexp(1.0, -s);
  for (size_t k = 0; k < NN; k++) X[k] = Mdt[k] * scale;
  cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, N, N, N, 1.0, X, N, X, N, 0.0, A2, N);
  cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, N, N, N, 1.0, A2, N, A2, N, 0.0, A4, N);
  cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, N, N, N, 1.0, A2, N, A4, N, 0.0, A6, N);
  /* W = b13 A6 + b11 A4 + b9 A2; U = X (A6 W + b7 A6 + b5 A4 + b3 A2 + b1 I) */
  for (size_t k = 0; k < NN; k++) W[k] = b[13] * A6[k] + b[11] * A4[k] + b[9] * A2[k];
  for (size_t k = 0; k < NN; k++) V[k] = b[7] * A6[k] + b[5] * A4[k] + b[3] * A2[k];
  for (int i = 0; i < N; i++) V[(size_t)i * N + i] += b[1];
  cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, N, N, N, 1.0, A6, N, W, N, 1.0, V, N);
  cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, N, N, N, 1.0, X, N, V, N, 0.0, U, N);
  /* V = A6 (b12 A6 + b10 A4 + b8 A2) + b6 A6 + b4 A4 + b2 A2 + b0 I */
  for (size_t k = 0; k < NN; k++) W[k] = b[12] * A6[k] + b[10] * A4[k] + b[8] * A2[k];
  for (size_t k = 0; k < NN; k++) V[k] = b[6] * A6[k] + b[4] * A4[k] + b[2] * A2[k];
  for (int i = 0; i < N; i++) V[(size_t)i * N + i] += b[0];
  cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, N, N, N, 1.0, A6, N, W, N, 1.0, V, N);
  /* solve (V - U) E = (V + U) */
  for (size_t k = 0; k < NN; k++) {
    double u = U[k], v = V[k];
    W[k] = v - u;
    E[k] = v + u;
  }
  lapack_int info = LAPACKE_dgesv_work(LAPACK_COL_MAJOR, N, N, W, N, ipiv, E, N);
  if (info > 0) return MG_ERR_SINGULAR;
  if (info < 0) return MG_ERR_LAPACK;
  /* undo the scaling: s squarings */
  for (int k = 0; k < s; k++) {
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, N, N, N, 1.0, E, N, E, N, 0.0, W, N);
    memcpy(E, W, sizeof(double) * NN);
  }
  return MG_OK;
}

int mg_pim_setup(mgPim* p, const double* A, const double* B, double dt, const mgPimOptions* opt) {
  mgPimOptions def;
  if (!opt) {
    mg_pim_options_default(&def);
    opt = &def;
  }
  if (!p || !A || (p->m > 0 && !B) || !(dt > 0) || !isfinite(dt)) return MG_ERR_INPUT;
  if (opt->core != MG_PIM_TAYLOR && opt->core != MG_PIM_PADE13) return MG_ERR_INPUT;
  if (opt->core == MG_PIM_TAYLOR &&
      (opt->nsquare < 0 || opt->nsquare > PIM_MAX_SQUARE || opt->taylor_order < 1 ||
       opt->taylor_order > 12 || !(opt->taylor_norm > 0)))
    return MG_ERR_INPUT;
  int n = p->n, m = p->m, N = n + 2 * m;
  size_t NN = (size_t)N * N;
  for (size_t k = 0; k < (size_t)n * n; k++)
    if (!isfinite(A[k])) return MG_ERR_NONFINITE;
  for (size_t k = 0; k < (size_t)n * m; k++)
    if (!isfinite(B[k])) return MG_ERR_NONFINITE;

  /* augmented matrix M dt = [[A, B, 0], [0, 0, I], [0, 0, 0]] dt (Van Loan) */
  double* Mdt = p->scratch;
  double* Ta = p->scratch + NN;
  double* core = p->scratch + 2 * NN; /* 7 matrices left: Taylor needs 3, Pade 7 */
  memset(Mdt, 0, sizeof(double) * NN);
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) Mdt[(size_t)j * N + i] = A[(size_t)j * n + i] * dt;
  for (int j = 0; j < m; j++) {
    for (int i = 0; i < n; i++) Mdt[(size_t)(n + j) * N + i] = B[(size_t)j * n + i] * dt;
    Mdt[(size_t)(n + m + j) * N + (n + j)] = dt;
  }

  if (opt->core == MG_PIM_TAYLOR) {
    /* raise N until the core's argument is small enough (no magic: taylor_norm) */
    int nsq = opt->nsquare;
    double nrm = norm1(N, Mdt);
    while (nsq < PIM_MAX_SQUARE && ldexp(nrm, -nsq) > opt->taylor_norm) nsq++;
    expm1_taylor(N, Mdt, nsq, opt->taylor_order, core, Ta);
    p->nsquare_used = nsq;
    /* Phi = I + Ta (top-left); off-diagonal blocks of Ta are those of e^{Mdt} */
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++)
        p->Phi[(size_t)j * n + i] = Ta[(size_t)j * N + i] + (i == j ? 1.0 : 0.0);
  } else {
    int rc = expm_pade13(N, Mdt, core, p->ipiv, Ta);
    if (rc != MG_OK) return rc;
    p->nsquare_used = 0;
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++) p->Phi[(size_t)j * n + i] = Ta[(size_t)j * N + i];
  }
  /* G0 = Gamma0 B (top-middle block), G1 = Gamma1 B / dt (top-right block) */
  for (int j = 0; j < m; j++)
    for (int i = 0; i < n; i++) {
      p->G0[(size_t)j * n + i] = Ta[(size_t)(n + j) * N + i];
      p->G1[(size_t)j * n + i] = Ta[(size_t)(n + m + j) * N + i] / dt;
    }
  for (size_t k = 0; k < (size_t)n * n; k++)
    if (!isfinite(p->Phi[k])) return MG_ERR_NONFINITE;
  p->dt = dt;
  return MG_OK;
}

int mg_pim_step(const mgPim* p, const double* x, const double* u0, const double* u1, double* xnext,
                double* work) {
  if (!p || !x || !xnext || x == xnext || !(p->dt > 0)) return MG_ERR_INPUT;
  int n = p->n, m = p->m;
  if (m > 0 && (!u0 || !u1 || !work)) return MG_ERR_INPUT;
  /* seed 000 sec. 4 (precise integration): x1 = Phi x0 + G0 u0 + G1 (u1 - u0) */
  cblas_dgemv(CblasColMajor, CblasNoTrans, n, n, 1.0, p->Phi, n, x, 1, 0.0, xnext, 1);
  if (m > 0) {
    for (int j = 0; j < m; j++) work[j] = u1[j] - u0[j];
    cblas_dgemv(CblasColMajor, CblasNoTrans, n, m, 1.0, p->G0, n, u0, 1, 1.0, xnext, 1);
    cblas_dgemv(CblasColMajor, CblasNoTrans, n, m, 1.0, p->G1, n, work, 1, 1.0, xnext, 1);
  }
  return MG_OK;
}


int mg_pim_step_base(const mgPim* p, const double* x, const double* u0, double* b) {
  if (!p || !x || !b || x == b || !(p->dt > 0)) return MG_ERR_INPUT;
  int n = p->n, m = p->m;
  if (m > 0 && !u0) return MG_ERR_INPUT;
  cblas_dgemv(CblasColMajor, CblasNoTrans, n, n, 1.0, p->Phi, n, x, 1, 0.0, b, 1);
  if (m > 0) cblas_dgemv(CblasColMajor, CblasNoTrans, n, m, 1.0, p->G0, n, u0, 1, 1.0, b, 1);
  return MG_OK;
}

int mg_pim_step_finish(const mgPim* p, const double* b, const double* u0, const double* u1,
                       double* xnext, double* work) {
  if (!p || !b || !xnext || b == xnext) return MG_ERR_INPUT;
  int n = p->n, m = p->m;
  memcpy(xnext, b, (size_t)n * sizeof(double));
  if (m > 0) {
    if (!u0 || !u1 || !work) return MG_ERR_INPUT;
    for (int j = 0; j < m; j++) work[j] = u1[j] - u0[j];
    cblas_dgemv(CblasColMajor, CblasNoTrans, n, m, 1.0, p->G1, n, work, 1, 1.0, xnext, 1);
  }
  return MG_OK;
}

/* C (n x k) += A (n x q) B (q x k), column-major (ldc = n, ldb = q): four
 * columns of A at a time against every column of B, so A is read from
 * memory once for all k right-hand sides (a dgemv per column reads it k
 * times); rows in fixed blocks of 8 (vectorised at -O2), zero groups of B
 * skipped. AVX-512 / AVX2 clones where available (no FMA contraction in ISO
 * C mode: the same bytes from every clone). */
#define GEMM_ROWS 8
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
static void gemm_acc(int n, int q, int k, const double* restrict A, const double* restrict B,
                     double* restrict C) {
  int n8 = n - n % GEMM_ROWS, j = 0;
  for (; j < q; j += 4) {
    int w = q - j < 4 ? q - j : 4;
    const double* a0 = A + (size_t)j * n;
    const double* a1 = w > 1 ? a0 + n : a0;
    const double* a2 = w > 2 ? a1 + n : a0;
    const double* a3 = w > 3 ? a2 + n : a0;
    for (int c = 0; c < k; c++) {
      const double* b = B + (size_t)c * q + j;
      double b0 = b[0], b1 = w > 1 ? b[1] : 0.0, b2 = w > 2 ? b[2] : 0.0, b3 = w > 3 ? b[3] : 0.0;
      if (b0 == 0.0 && b1 == 0.0 && b2 == 0.0 && b3 == 0.0) continue;
      double* restrict cc = C + (size_t)c * n;
      for (int i0 = 0; i0 < n8; i0 += GEMM_ROWS)
        for (int l = 0; l < GEMM_ROWS; l++) {
          int i = i0 + l;
          cc[i] += a0[i] * b0 + a1[i] * b1 + a2[i] * b2 + a3[i] * b3;
        }
      for (int i = n8; i < n; i++) cc[i] += a0[i] * b0 + a1[i] * b1 + a2[i] * b2 + a3[i] * b3;
    }
  }
}

int mg_pim_step_base_multi(const mgPim* p, int k, const double* X, const double* U0, double* Bs) {
  if (!p || k < 1 || !X || !Bs || !(p->dt > 0)) return MG_ERR_INPUT;
  int n = p->n, m = p->m;
  if (m > 0 && !U0) return MG_ERR_INPUT;
  memset(Bs, 0, (size_t)n * k * sizeof(double));
  gemm_acc(n, n, k, p->Phi, X, Bs);
  if (m > 0) gemm_acc(n, m, k, p->G0, U0, Bs);
  return MG_OK;
}

int mg_pim_step_finish_multi(const mgPim* p, int k, const double* Bs, const double* dU,
                             double* Xn) {
  if (!p || k < 1 || !Bs || !Xn) return MG_ERR_INPUT;
  int n = p->n, m = p->m;
  memcpy(Xn, Bs, (size_t)n * k * sizeof(double));
  if (m > 0) {
    if (!dU) return MG_ERR_INPUT;
    gemm_acc(n, m, k, p->G1, dU, Xn);
  }
  return MG_OK;
}
