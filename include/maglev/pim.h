/* maglev: precise integration method (PIM) for linear time-invariant systems.
 *
 *   dx/dt = A x + B u(t),  u piecewise linear over each step dt
 *
 *   x_{n+1} = Phi x_n + G0 u_n + G1 (u_{n+1} - u_n)
 *   Phi = e^{A dt},  G0 = Gamma0 B,  G1 = Gamma1 B / dt,
 *   Gamma0 = int_0^dt e^{A tau} dtau,  Gamma1 = int_0^dt e^{A tau} (dt - tau) dtau
 *
 * (seed 000 sec. 2.2.4 and 4: the car's state-space equation, eq. (31)ff., is
 * solved by the precise integration method.) The step is exact for inputs that
 * are linear within the step. Phi, Gamma0 B and Gamma1 B are the top block row
 * of the exponential of the augmented matrix (Van Loan 1978)
 *
 *       | A  B  0 |
 *   M = | 0  0  I |  (size n + 2m),   e^{M dt} = | Phi  Gamma0 B  Gamma1 B |
 *       | 0  0  0 |                              |  0      I        dt I   |
 *                                                |  0      0         I     |
 *
 * computed once in mg_pim_setup() by one of two cores:
 *  - MG_PIM_TAYLOR (default): Zhong's precise integration, 2^N scaling with a
 *    Taylor core for T_a = e^{M tau} - I, tau = dt / 2^N, then N squarings
 *    T_a <- 2 T_a + T_a T_a, keeping T_a apart from I to avoid cancellation;
 *  - MG_PIM_PADE13: Higham's scaling and squaring with the [13/13] Pade
 *    approximant (Higham, SIAM J. Matrix Anal. Appl. 26 (2005) 1179).
 * All matrices are dense, column-major. */
#ifndef MAGLEV_PIM_H
#define MAGLEV_PIM_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum mgtPimCore {
  MG_PIM_TAYLOR = 0, /* Zhong: 2^N scaling, Taylor core on e^{M tau} - I */
  MG_PIM_PADE13 = 1  /* Higham 2005: scaling and squaring, [13/13] Pade */
} mgtPimCore;

typedef struct mgPimOptions {
  mgtPimCore core;    /* default MG_PIM_TAYLOR */
  int nsquare;        /* Taylor core: number N of squarings, default 20 */
  int taylor_order;   /* Taylor core: order of the series for T_a, default 4 (1..12) */
  double taylor_norm; /* Taylor core: N is raised until ||M tau||_1 <= taylor_norm,
                         default 1e-3 (never lowered below nsquare) */
} mgPimOptions;

/* Precomputed propagator of one (A, B, dt): the workspace of the step. */
typedef struct mgPim {
  int n;            /* number of states */
  int m;            /* number of inputs (may be 0) */
  double dt;        /* s, step */
  int nsquare_used; /* squarings used by the last setup */
  double* Phi;      /* (n x n) e^{A dt} */
  double* G0;       /* (n x m) Gamma0 B, s */
  double* G1;       /* (n x m) Gamma1 B / dt, s */
  double* scratch;  /* setup scratch, (n+2m)^2 x 9 doubles + ints, owned */
  int* ipiv;        /* (n+2m) pivots of the Pade solve, owned */
} mgPim;

/* Fill the options with their defaults. */
void mg_pim_options_default(mgPimOptions* opt);

/* Allocate a propagator for n states and m inputs (all memory of setup and
 * step). Returns MG_OK, MG_ERR_INPUT or MG_ERR_MEMORY. */
int mg_pim_create(int n, int m, mgPim** out);

/* Free a propagator (NULL is ignored). */
void mg_pim_free(mgPim* p);

/* Compute Phi, G0, G1 for A (n x n), B (n x m, may be NULL when m = 0) and
 * dt > 0 with options opt (NULL: defaults). Does not allocate; may be called
 * again with a new A, B or dt. Returns MG_OK, MG_ERR_INPUT, MG_ERR_NONFINITE,
 * MG_ERR_SINGULAR (Pade denominator) or MG_ERR_LAPACK. */
int mg_pim_setup(mgPim* p, const double* A, const double* B, double dt, const mgPimOptions* opt);

/* The step in two parts, for an iteration that changes only u1 (the
 * partitioned coupling): mg_pim_step_base() computes b = Phi x + G0 u0 (n)
 * once; mg_pim_step_finish() then gives x1 = b + G1 (u1 - u0) for each u1.
 * Together they perform exactly the operations of mg_pim_step() (same
 * results bit for bit). work as for mg_pim_step(). */
int mg_pim_step_base(const mgPim* p, const double* x, const double* u0, double* b);
int mg_pim_step_finish(const mgPim* p, const double* b, const double* u0, const double* u1,
                       double* xnext, double* work);

/* mg_pim_step_base / _finish for k systems that share this propagator
 * (identical cars), the matrices read once for all of them: Bs = Phi X +
 * G0 U0 and Xn = Bs + G1 dU with X, Bs, Xn (n x k) and U0, dU (m x k)
 * column-major (dU = u1 - u0 per column). The same products as the
 * single-system calls up to the order of the additions (rounding).
 * Returns MG_OK or MG_ERR_INPUT. No allocation. */
int mg_pim_step_base_multi(const mgPim* p, int k, const double* X, const double* U0, double* Bs);
int mg_pim_step_finish_multi(const mgPim* p, int k, const double* Bs, const double* dU,
                             double* Xn);

/* Number of doubles that mg_pim_step() needs in `work` (m). */
size_t mg_pim_work_size(const mgPim* p);

/* One step: xnext = Phi x + G0 u0 + G1 (u1 - u0), with u0 = u(t_n) and
 * u1 = u(t_n + dt) (m each, may be NULL when m = 0). xnext must not alias x.
 * Uses only dgemv and no allocation. Returns MG_OK or MG_ERR_INPUT. */
int mg_pim_step(const mgPim* p, const double* x, const double* u0, const double* u1, double* xnext,
                double* work);

#ifdef __cplusplus
}
#endif
#endif
