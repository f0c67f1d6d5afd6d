/* The fixed-step explicit Runge-Kutta stepper (`solver: method: rk4`, `rk3`,
 * `rk2`): the whole state by the classical four-stage RK4 table, Kutta's
 * third-order table or Heun's second-order method (Kutta 1901; Hairer,
 * Norsett & Wanner, Solving ODEs I, Table 1.2 and eqs. (1.9), (1.13)) at the
 * fixed step h = solver.dt, shortened to the sample period of sampled
 * controllers when that is smaller, one step at a time, never past the next
 * sample (tout), the steps ending on the grid t0 + k h. A one-step method
 * needs no restart at a sample or where recycled ring spans are zeroed: the
 * next step starts its stages from the new state. Samples between step
 * ends: linear interpolation over the step. No event functions: the driver
 * checks the gaps after every step. For non-stiff models only (the explicit
 * stability bound on the real axis |lambda| h < 2.78, 2.51, 2.0 for rk4,
 * rk3, rk2); the TR08 vehicle's fastest modes are ~ 160 rad/s, the PID
 * loops' 722 1/s (docs/tr08-validation.md §4).
 *
 * The stages are written out here (Hairer et al. eq. (1.8): k_i = f(t + c_i
 * h, y + h sum_j a_ij k_j), y1 = y + h sum_i b_i k_i) rather than taken from
 * ARKODE's ERKStep, which this stepper used before: with a fixed step
 * ERKStep does nothing beyond these sums, but in SUNDIALS 6.4 it had to be
 * reset after every step to give the classical order (without the reset the
 * first stage of a step was not f(t_n, y_n): rk3 and rk4 lost an order in
 * tests/solver/test_stepper_rk4.c), the reset dropped its stop time, and its
 * per-step setup and vector operations (Debian's build) were 13 % of the
 * TR08 benchmark (bench/README.md). The results agree with the ERKStep
 * version to round-off (5e-14 of each channel's peak over 2 s of the TR08
 * runs). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/status.h"
#include "maglev/structure.h"
#include "solver/solver_internal.h"

typedef struct {
  int nx, ns;           /* states, stages */
  const double* A;      /* (ns x ns) row-major, strictly lower */
  const double* b;      /* (ns) weights */
  const double* c;      /* (ns) nodes */
  double* y;            /* (nx) state at the end of the last step */
  double* yprev;        /* (nx) state at its start */
  double* ys;           /* (nx) stage state */
  double* k[4];         /* (nx) each: stage derivatives */
  double tprev;
  double h;             /* s, fixed step */
  double t0;            /* s, start of the step grid t0 + k h */
  long kstep;           /* steps on the grid so far */
  int k0_valid;         /* k[0] = f(k0_t, y) given by the driver (first_stage) */
  double k0_t;
  long nsteps, nrhs;    /* statistics */
} ErkStep;

/* A (row-major, strictly lower), b, c of the three tables:
 * classical RK4: c = (0, 1/2, 1/2, 1), b = (1, 2, 2, 1)/6;
 * Kutta's RK3: c = (0, 1/2, 1), a31 = -1, a32 = 2, b = (1, 4, 1)/6;
 * Heun's RK2: c = (0, 1), a21 = 1, b = (1/2, 1/2) */
static const double c4[4] = {0, 0.5, 0.5, 1}, b4[4] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
static const double A4[16] = {0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1, 0};
static const double c3[3] = {0, 0.5, 1}, b3[3] = {1.0 / 6, 2.0 / 3, 1.0 / 6};
static const double A3[9] = {0, 0, 0, 0.5, 0, 0, -1, 2, 0};
static const double c2[2] = {0, 1}, b2[2] = {0.5, 0.5}, A2[4] = {0, 0, 1, 0};

static void release(mgSim* s) {
  ErkStep* e = s->impl;
  if (!e) return;
  free(e->y);
  free(e);
  s->impl = NULL;
}

static const char* meth_name(int meth) {
  return meth == MG_METHOD_RK2 ? "rk2" : meth == MG_METHOD_RK3 ? "rk3" : "rk4";
}

/* the fixed step: solver.dt, not beyond the sample period */
double mg_erk_step_size(const mgModel* m) {
  double h = m->opt.solver.dt;
  if (m->sample_period > 0 && !(h <= m->sample_period)) h = m->sample_period;
  return h;
}

static int create(mgSim* s, char* msg, size_t msgsz) {
  ErkStep* e = calloc(1, sizeof(*e));
  if (!e) return MG_ERR_MEMORY;
  s->impl = e;
  int n = s->m->z.nx, meth = s->m->opt.solver.method;
  e->h = mg_erk_step_size(s->m);
  if (!(e->h > 0)) {
    snprintf(msg, msgsz, "solver: methods rk2, rk3, rk4 need a step dt > 0");
    return MG_ERR_INPUT;
  }
  e->ns = meth == MG_METHOD_RK2 ? 2 : meth == MG_METHOD_RK3 ? 3 : 4;
  e->A = meth == MG_METHOD_RK2 ? A2 : meth == MG_METHOD_RK3 ? A3 : A4;
  e->b = meth == MG_METHOD_RK2 ? b2 : meth == MG_METHOD_RK3 ? b3 : b4;
  e->c = meth == MG_METHOD_RK2 ? c2 : meth == MG_METHOD_RK3 ? c3 : c4;
  e->nx = n;
  size_t nv = (size_t)(n > 0 ? n : 1);
  e->y = calloc((3 + (size_t)e->ns) * nv, sizeof(double)); /* y, yprev, ys, k[0..ns) */
  if (!e->y) return MG_ERR_MEMORY;
  e->yprev = e->y + nv;
  e->ys = e->y + 2 * nv;
  for (int i = 0; i < e->ns; i++) e->k[i] = e->y + (3 + (size_t)i) * nv;
  memcpy(e->y, s->d->x, (size_t)n * sizeof(double));
  e->t0 = s->t;
  return MG_OK;
}

/* the failure of a step at tf: the state or point named as far as known */
static int failure(mgSim* s, double tf, const double* y, char* msg, size_t msgsz) {
  const mgModel* m = s->m;
  const mgData* d = s->d;
  int bad = mg_sim_nonfinite(m, y);
  if (bad >= 0) {
    snprintf(msg, msgsz, "t = %.6g s: %s: non-finite value in the state", tf,
             mg_sim_state_name(m, bad));
    return MG_ERR_NONFINITE;
  }
  const char* nm = d->bad_state >= 0   ? mg_sim_state_name(m, d->bad_state)
                   : d->bad_point >= 0 ? mg_sim_point_name(m, d->bad_point)
                                       : "model";
  snprintf(msg, msgsz, "t = %.6g s: %s: %s step failed (the right-hand side failed at t = %.6g s)",
           s->t, nm, meth_name(m->opt.solver.method), tf);
  return MG_ERR_SOLVER;
}

static int step(mgSim* s, double tout, double* tnew, mgStepEvent* ev, char* msg, size_t msgsz) {
  (void)ev;
  ErkStep* e = s->impl;
  int n = e->nx, ns = e->ns;
  /* the step ends on the grid t0 + k h (or at tout), not where the sum of
   * the steps would drift by rounding: the last one lands on t1 */
  double t = s->t, tg = e->t0 + (double)(e->kstep + 1) * e->h;
  if (tg > tout) tg = tout;
  double h = tg - t;
  if (!(h > 0)) {
    snprintf(msg, msgsz, "t = %.6g s: %s step of %g s to %.6g s", t,
             meth_name(s->m->opt.solver.method), h, tout);
    return MG_ERR_SOLVER;
  }
  for (int i = 0; i < ns; i++) {
    const double* yi = e->y;
    if (i > 0) {
      double* ys = e->ys;
      for (int q = 0; q < n; q++) ys[q] = e->y[q];
      for (int j = 0; j < i; j++) {
        double a = h * e->A[i * ns + j];
        if (a == 0) continue;
        const double* kj = e->k[j];
        for (int q = 0; q < n; q++) ys[q] += a * kj[q];
      }
      yi = ys;
    }
    double ti = t + e->c[i] * h;
    if (i == 0 && e->k0_valid && e->k0_t == t) continue; /* the driver's evaluation */
    e->nrhs++;
    if (mg_forward(s->m, s->d, NULL, ti, yi, e->k[i])) return failure(s, ti, yi, msg, msgsz);
  }
  e->k0_valid = 0;
  memcpy(e->yprev, e->y, (size_t)n * sizeof(double));
  e->tprev = t;
  for (int i = 0; i < ns; i++) {
    double bh = h * e->b[i];
    const double* ki = e->k[i];
    for (int q = 0; q < n; q++) e->y[q] += bh * ki[q];
  }
  e->nsteps++;
  e->kstep = (long)floor((tg - e->t0) / e->h + 0.5);
  *tnew = tg;
  return MG_OK;
}

static int state_at(mgSim* s, double ts, double* x, double* tused) {
  ErkStep* e = s->impl;
  int n = s->m->z.nx;
  if (ts == s->t) {
    memcpy(x, e->y, (size_t)n * sizeof(double));
    *tused = s->t;
    return MG_OK;
  }
  /* inside the last step: linear interpolation (choose output rates whose
   * sample times are step ends for exact values) */
  double h = s->t - e->tprev;
  if (!(h > 0) || ts < e->tprev) return MG_ERR_SOLVER;
  double a = (ts - e->tprev) / h;
  const double* y1 = e->y;
  for (int i = 0; i < n; i++) x[i] = e->yprev[i] + a * (y1[i] - e->yprev[i]);
  *tused = ts;
  return MG_OK;
}

static void guideway(mgSim* s, mgGuideway* gw) {
  (void)s;
  memset(gw, 0, sizeof(*gw));
}

/* the driver's f(t, y) at a sample (the same as stage 0 would compute) */
static void first_stage(mgSim* s, const double* xdot) {
  ErkStep* e = s->impl;
  memcpy(e->k[0], xdot, (size_t)e->nx * sizeof(double));
  e->k0_valid = 1;
  e->k0_t = s->t;
}

static int zero_spans(mgSim* s, const int* list, int n, char* msg, size_t msgsz) {
  (void)msg, (void)msgsz;
  ErkStep* e = s->impl;
  const mgModel* m = s->m;
  e->k0_valid = 0; /* the state changes */
  if (m->st_x < 0) return MG_OK;
  for (int i = 0; i < n; i++) {
    int d0, nd;
    mg_struct_span_info(m->st, list[i], &d0, &nd, NULL, NULL);
    for (int j = d0; j < d0 + nd; j++) e->y[m->st_x + j] = e->y[m->st_x + m->z.nsd + j] = 0.0;
  }
  return MG_OK;
}

static void stats(const mgSim* s, mgSimStats* st) {
  const ErkStep* e = s->impl;
  if (!e) return;
  st->steps += e->nsteps;
  st->rhs_evals += e->nrhs;
  st->last_step = e->h;
}

const mgStepperType mg_stepper_erk = {
    .name = "rk4",
    .create = create,
    .step = step,
    .state_at = state_at,
    .guideway = guideway,
    .zero_spans = zero_spans,
    .restart = NULL,
    .first_stage = first_stage,
    .stats = stats,
    .free = release,
    .has_roots = 0,
};
