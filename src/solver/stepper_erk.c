/* The fixed-step explicit Runge-Kutta stepper (`solver: method: rk4`, `rk3`,
 * `rk2`): the whole state by SUNDIALS ARKODE's ERKStep with the classical
 * four-stage RK4 table, Kutta's third-order table or Heun's second-order
 * method (Kutta 1901; Hairer, Norsett & Wanner, Solving ODEs I, Table 1.2
 * and eqs. (1.9), (1.13)) at the fixed step h = solver.dt, shortened to the sample period of
 * sampled controllers when that is smaller, one step at a time
 * (ARK_ONE_STEP) with the stop time at the next sample. After every step,
 * at a sample (the right-hand side changes discontinuously) and where
 * recycled ring spans are zeroed the integrator is reset (ERKStepReset),
 * which restarts the stages from the new state: a one-step method loses
 * nothing there, unlike CVODE's multistep history. Samples between step
 * ends: linear interpolation over the step. No event functions: the driver
 * checks the gaps after every step. For non-stiff models only (the explicit
 * stability bound on the real axis |lambda| h < 2.78, 2.51, 2.0 for rk4,
 * rk3, rk2); the TR08 vehicle's fastest modes are ~ 160 rad/s, the PID
 * loops' 722 1/s (docs/tr08-validation.md §4). */
#include <arkode/arkode_erkstep.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>

#include "maglev/status.h"
#include "maglev/structure.h"
#include "solver/solver_internal.h"

typedef struct {
  double* yprev;        /* (nx) state at the start of the last step */
  double tprev;
  SUNContext ctx;
  void* mem;
  N_Vector y, yout;
  ARKodeButcherTable B;
  double h;             /* s, fixed step */
  double t0;            /* s, start of the step grid t0 + k h */
  long k;               /* steps taken */
  double tstop;
  char msg[256];
} ErkStep;

/* Error weights for ERKStep, which takes the weighted RMS norm of the
 * state every step for its tolerance check (a fixed step uses neither):
 * its own choice for fixed steps, weights of SUN_SMALL_REAL, makes every
 * product in that norm subnormal, at ~25 ns per state (11 % of a TR08 run,
 * bench/README.md); unit weights cost nothing and leave the solution
 * unchanged. */
static int unit_weights(N_Vector y, N_Vector w, void* user) {
  (void)y, (void)user;
  sunrealtype* a = N_VGetArrayPointer(w);
  for (sunindextype i = 0, n = N_VGetLength(w); i < n; i++) a[i] = 1.0;
  return 0;
}

static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  mgSim* s = user;
  int r = mg_forward(s->m, s->d, NULL, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return r > 0 ? 1 : r < 0 ? -1 : 0;
}

static void errh(int code, const char* module, const char* fn, char* text, void* user) {
  (void)code, (void)module, (void)fn;
  ErkStep* e = user;
  snprintf(e->msg, sizeof e->msg, "%s", text);
}

static void release(mgSim* s) {
  ErkStep* e = s->impl;
  if (!e) return;
  if (e->mem) ERKStepFree(&e->mem);
  if (e->B) ARKodeButcherTable_Free(e->B);
  if (e->y) N_VDestroy(e->y);
  if (e->yout) N_VDestroy(e->yout);
  if (e->ctx) SUNContext_Free(&e->ctx);
  free(e->yprev);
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
  int n = s->m->z.nx;
  e->h = mg_erk_step_size(s->m);
  if (!(e->h > 0)) {
    snprintf(msg, msgsz, "solver: methods rk2, rk3, rk4 need a step dt > 0");
    return MG_ERR_INPUT;
  }
  if (SUNContext_Create(NULL, &e->ctx)) return MG_ERR_MEMORY;
  e->y = N_VNew_Serial(n > 0 ? n : 1, e->ctx);
  e->yout = N_VNew_Serial(n > 0 ? n : 1, e->ctx);
  e->yprev = calloc((size_t)(n > 0 ? n : 1), sizeof(double));
  if (!e->y || !e->yout || !e->yprev) return MG_ERR_MEMORY;
  memcpy(N_VGetArrayPointer(e->y), s->d->x, (size_t)n * sizeof(double));
  /* A (row-major, strictly lower), b, c of the three tables:
   * classical RK4: c = (0, 1/2, 1/2, 1), b = (1, 2, 2, 1)/6;
   * Kutta's RK3: c = (0, 1/2, 1), a31 = -1, a32 = 2, b = (1, 4, 1)/6;
   * Heun's RK2: c = (0, 1), a21 = 1, b = (1/2, 1/2) */
  static const double c4[4] = {0, 0.5, 0.5, 1}, b4[4] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
  static const double A4[16] = {0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1, 0};
  static const double c3[3] = {0, 0.5, 1}, b3[3] = {1.0 / 6, 2.0 / 3, 1.0 / 6};
  static const double A3[9] = {0, 0, 0, 0.5, 0, 0, -1, 2, 0};
  static const double c2[2] = {0, 1}, b2[2] = {0.5, 0.5}, A2[4] = {0, 0, 1, 0};
  int meth = s->m->opt.solver.method;
  if (meth == MG_METHOD_RK2)
    e->B = ARKodeButcherTable_Create(2, 2, 0, (double*)c2, (double*)A2, (double*)b2, NULL);
  else if (meth == MG_METHOD_RK3)
    e->B = ARKodeButcherTable_Create(3, 3, 0, (double*)c3, (double*)A3, (double*)b3, NULL);
  else
    e->B = ARKodeButcherTable_Create(4, 4, 0, (double*)c4, (double*)A4, (double*)b4, NULL);
  e->mem = ERKStepCreate(rhs, s->t, e->y, e->ctx);
  if (!e->B || !e->mem) return MG_ERR_MEMORY;
  if (ERKStepSetErrHandlerFn(e->mem, errh, e) || ERKStepSetUserData(e->mem, s) ||
      ERKStepSetTable(e->mem, e->B) || ERKStepSetFixedStep(e->mem, e->h) ||
      ERKStepSetMaxNumSteps(e->mem, -1) || ERKStepWFtolerances(e->mem, unit_weights) ||
      ERKStepSetStopTime(e->mem, s->opt.t1)) {
    snprintf(msg, msgsz, "ARKODE ERKStep set-up failed: %s", e->msg);
    return MG_ERR_SOLVER;
  }
  e->tstop = s->opt.t1;
  e->t0 = s->t;
  return MG_OK;
}

static int step(mgSim* s, double tout, double* tnew, mgStepEvent* ev, char* msg, size_t msgsz) {
  (void)ev;
  ErkStep* e = s->impl;
  const mgModel* m = s->m;
  if (tout != e->tstop) {
    e->tstop = tout;
    ERKStepSetStopTime(e->mem, tout);
  }
  double tret = s->t;
  memcpy(e->yprev, N_VGetArrayPointer(e->y), (size_t)m->z.nx * sizeof(double));
  e->tprev = s->t;
  /* the step ends on the grid t0 + k h (or at tout), not where the sum of
   * the steps would drift by rounding: the last one lands on t1 */
  double tg = e->t0 + (double)(e->k + 1) * e->h;
  if (tg > tout) tg = tout;
  int flag = tg > s->t ? ERKStepSetFixedStep(e->mem, tg - s->t) : ARK_ILL_INPUT;
  if (flag == ARK_SUCCESS) flag = ERKStepEvolve(e->mem, tout, e->y, &tret, ARK_ONE_STEP);
  if (flag >= 0) e->k = (long)floor((tret - e->t0) / e->h + 0.5);
  *tnew = tret;
  /* a fresh start of the stages from the step's end state: without it
   * ARKODE 5.4 does not give the classical method (third order instead of
   * fourth in tests/solver/test_stepper_rk4.c); with it the result is the
   * textbook RK4 to rounding, at no extra right-hand side */
  if (flag >= 0 && ERKStepReset(e->mem, tret, e->y) != ARK_SUCCESS) flag = -1;
  /* the reset also drops the stop time: set it again, else the steps
   * between two samples (dt below the sample period) run past the sample
   * time by up to a step whenever rounding leaves them short of it */
  if (flag >= 0 && ERKStepSetStopTime(e->mem, e->tstop) != ARK_SUCCESS) flag = -1;
  if (flag < 0) {
    int bad = mg_sim_nonfinite(m, N_VGetArrayPointer(e->y));
    const mgData* d = s->d;
    if (bad >= 0) {
      snprintf(msg, msgsz, "t = %.6g s: %s: non-finite value in the state", tret,
               mg_sim_state_name(m, bad));
      return MG_ERR_NONFINITE;
    }
    const char* nm = d->bad_state >= 0   ? mg_sim_state_name(m, d->bad_state)
                     : d->bad_point >= 0 ? mg_sim_point_name(m, d->bad_point)
                                         : "model";
    snprintf(msg, msgsz, "t = %.6g s: %s: %s step failed (%s)", tret, nm,
             meth_name(m->opt.solver.method), e->msg);
    return MG_ERR_SOLVER;
  }
  return MG_OK;
}

static int state_at(mgSim* s, double ts, double* x, double* tused) {
  ErkStep* e = s->impl;
  int n = s->m->z.nx;
  if (ts == s->t) {
    memcpy(x, N_VGetArrayPointer(e->y), (size_t)n * sizeof(double));
    *tused = s->t;
    return MG_OK;
  }
  /* inside the last step: linear interpolation (choose output rates whose
   * sample times are step ends for exact values) */
  double h = s->t - e->tprev;
  if (!(h > 0) || ts < e->tprev) return MG_ERR_SOLVER;
  double a = (ts - e->tprev) / h;
  const double* y1 = N_VGetArrayPointer(e->y);
  for (int i = 0; i < n; i++) x[i] = e->yprev[i] + a * (y1[i] - e->yprev[i]);
  *tused = ts;
  return MG_OK;
}

static void guideway(mgSim* s, mgGuideway* gw) {
  (void)s;
  memset(gw, 0, sizeof(*gw));
}

static int restart(mgSim* s, char* msg, size_t msgsz) {
  ErkStep* e = s->impl;
  if (ERKStepReset(e->mem, s->t, e->y) != ARK_SUCCESS) {
    snprintf(msg, msgsz, "t = %.6g s: ARKODE reset failed: %s", s->t, e->msg);
    return MG_ERR_SOLVER;
  }
  e->tstop = s->opt.t1;
  ERKStepSetStopTime(e->mem, e->tstop);
  return MG_OK;
}

static int zero_spans(mgSim* s, const int* list, int n, char* msg, size_t msgsz) {
  ErkStep* e = s->impl;
  const mgModel* m = s->m;
  if (m->st_x < 0) return MG_OK;
  double* y = N_VGetArrayPointer(e->y);
  for (int i = 0; i < n; i++) {
    int d0, nd;
    mg_struct_span_info(m->st, list[i], &d0, &nd, NULL, NULL);
    for (int j = d0; j < d0 + nd; j++) y[m->st_x + j] = y[m->st_x + m->z.nsd + j] = 0.0;
  }
  return restart(s, msg, msgsz);
}

static void stats(const mgSim* s, mgSimStats* st) {
  const ErkStep* e = s->impl;
  if (!e || !e->mem) return;
  long ns = 0, ne = 0;
  ERKStepGetNumSteps(e->mem, &ns);
  ERKStepGetNumRhsEvals(e->mem, &ne);
  st->steps += ns; /* ARKODE's counters run on across resets */
  st->rhs_evals += ne;
  st->last_step = e->h;
}

const mgStepperType mg_stepper_erk = {
    .name = "rk4",
    .create = create,
    .step = step,
    .state_at = state_at,
    .guideway = guideway,
    .zero_spans = zero_spans,
    .restart = restart,
    .stats = stats,
    .free = release,
    .has_roots = 0,
};
