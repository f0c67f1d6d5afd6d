/* Time integration of a model with SUNDIALS CVODE (BDF or Adams, dense or
 * banded direct linear solver, root-finding for the gap range, output at a
 * fixed sample rate by CVodeGetDky). */
#include <cvode/cvode.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "guideway/guideway_runtime.h"
#include "maglev/sim.h"
#include "maglev/status.h"
#include "model/model_internal.h"
#include "solver/cvode_internal.h"
#include "solver/partitioned.h"



void mg_solver_free(void* solver) {
  Solver* s = solver;
  if (!s) return;
  if (s->mem) CVodeFree(&s->mem);
  if (s->LS) SUNLinSolFree(s->LS);
  if (s->A) SUNMatDestroy(s->A);
  if (s->y) N_VDestroy(s->y);
  if (s->yout) N_VDestroy(s->yout);
  if (s->ctx) SUNContext_Free(&s->ctx);
  free(s->scratch);
  free(s->rootpt);
  free(s->rootsfound);
  free(s->ut);
  free(s->jcache);
  free(s);
}

static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  Solver* s = user;
  if (s->u0) { /* partitioned coupling: guideway inputs linear over the step */
    double a = (t - s->tn) / s->dt;
    int n6 = 6 * s->m->nmagpt;
    for (int i = 0; i < n6; i++) s->ut[i] = s->u0[i] + a * (s->u1[i] - s->u0[i]);
    s->d->u_in = s->ut;
  }
  int r = mg_eval(s->m, s->d, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return r > 0 ? 1 : r < 0 ? -1 : 0;
}

/* Jacobian by forward differences with a per-state scale: CVODE's own
 * difference quotients take increments from |y| and |f|, which vanish at an
 * exact equilibrium (every state and derivative zero) */
static int jac(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* user, N_Vector t1,
               N_Vector t2, N_Vector t3) {
  (void)t2;
  (void)t3;
  Solver* s = user;
  const mgModel* m = s->m;
  int n = m->nx;
  double* x = N_VGetArrayPointer(y);
  const double* f0 = N_VGetArrayPointer(fy);
  double* f1 = N_VGetArrayPointer(t1);
  int band = SUNMatGetID(J) == SUNMATRIX_BAND;
  long mu = band ? SM_UBAND_B(J) : n, ml = band ? SM_LBAND_B(J) : n;
  /* partitioned coupling: CVodeReInit at every iteration would force a new
   * Jacobian each time; an older one serves Newton as well (at most 20
   * coupling steps old, and only once per CVode call, so that a convergence
   * failure gets a fresh one) */
  if (s->jreuse && s->jcache && s->jage < 20 && !band) {
    s->jreuse = 0;
    memcpy(SM_DATA_D(J), s->jcache, (size_t)n * n * sizeof(double));
    return 0;
  }
  s->jreuse = 0;
  for (int j = 0; j < n; j++) {
    double xj = x[j], sc = fmax(fabs(xj), fmax(fabs(m->x0[j]), 1e-3));
    double h = 1.4901161193847656e-08 * sc;
    x[j] = xj + h;
    h = x[j] - xj;
    int r = mg_eval(m, s->d, t, x, f1);
    x[j] = xj;
    if (r) return r > 0 ? 1 : -1;
    if (band) {
      long i0 = j - mu < 0 ? 0 : j - mu, i1 = j + ml > n - 1 ? n - 1 : j + ml;
      for (long i = i0; i <= i1; i++) SM_ELEMENT_B(J, i, j) = (f1[i] - f0[i]) / h;
    } else {
      double* col = SM_COLUMN_D(J, j);
      for (int i = 0; i < n; i++) col[i] = (f1[i] - f0[i]) / h;
    }
  }
  if (s->u0 && !band) {
    if (!s->jcache) s->jcache = malloc((size_t)n * n * sizeof(double) + 1);
    if (s->jcache) memcpy(s->jcache, SM_DATA_D(J), (size_t)n * n * sizeof(double));
    s->jage = 0;
  }
  return 0;
}

/* gap of every enabled magnet point from the positions alone */
static int roots(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
  (void)t;
  Solver* s = user;
  const mgModel* m = s->m;
  const double* x = N_VGetArrayPointer(y);
  int nr = m->nroot / 2;
  for (int r = 0; r < nr; r++) {
    int p = s->rootpt[r];
    const mgSpecMagnet* mg = &m->spec->mag[m->pt_mag[p]];
    double u[3];
    mg_map_apply(m->pt_map[p].P, m->pt_map[p].dof, x, u);
    double gap = mg->S0 - mg_dot3(mg->axis, u);
    g[2 * r] = gap;
    g[2 * r + 1] = 2 * mg->S0 - gap;
  }
  return 0;
}

static void err_handler(int code, const char* module, const char* function, char* msg,
                        void* user) {
  Solver* s = user;
  snprintf(s->cvmsg, sizeof(s->cvmsg), "%s %s (%d): %s", module, function, code, msg);
}

/* half-bandwidths of the Jacobian from one finite-difference sweep at x0 */
static void jacobian_bandwidth(const mgModel* m, mgData* d, double t, double* x, double* f0,
                               double* f1, int* mu, int* ml) {
  int n = m->nx;
  *mu = *ml = 0;
  mg_eval(m, d, t, x, f0);
  for (int j = 0; j < n; j++) {
    double xj = x[j], h = 1e-7 * (fabs(xj) > 1e-3 ? fabs(xj) : 1e-3);
    x[j] = xj + h;
    int r = mg_eval(m, d, t, x, f1);
    x[j] = xj;
    if (r) {
      *mu = *ml = n - 1;
      return;
    }
    for (int i = 0; i < n; i++)
      if (f1[i] != f0[i]) {
        if (i - j > *ml) *ml = i - j;
        if (j - i > *mu) *mu = j - i;
      }
  }
}

mgSimOptions mg_sim_options_default(const mgModel* m) {
  const mgSpecScenario* sc = &m->spec->scenario;
  mgSimOptions o;
  o.t0 = 0;
  o.t1 = sc->duration;
  o.rate = sc->rate;
  o.stop_kinetic = sc->stop_kinetic;
  o.stop_min_time = sc->stop_min_time;
  o.stop_on_gap = 1;
  return o;
}

int mg_cvode_setup(const mgModel* m, mgData* d, double t0, char* msg, size_t msgsz) {
  const mgSpecSolver* so = &m->spec->solver;
  int n = m->nx;
  Solver* s = calloc(1, sizeof(*s));
  if (!s) return MG_ERR_MEMORY;
  d->solver = s;
  s->m = m;
  s->d = d;
  if (SUNContext_Create(NULL, &s->ctx)) return MG_ERR_MEMORY;
  s->y = N_VNew_Serial(n, s->ctx);
  s->yout = N_VNew_Serial(n, s->ctx);
  s->scratch = calloc((size_t)n + 1, sizeof(double));
  s->rootpt = calloc((size_t)m->nroot / 2 + 1, sizeof(int));
  s->rootsfound = calloc((size_t)m->nroot + 1, sizeof(int));
  s->ut = calloc((size_t)6 * m->nmagpt + 1, sizeof(double));
  if (!s->y || !s->yout || !s->scratch || !s->rootpt || !s->rootsfound || !s->ut)
    return MG_ERR_MEMORY;
  memcpy(N_VGetArrayPointer(s->y), d->x, (size_t)n * sizeof(double));
  s->mem = CVodeCreate(so->method == MG_METHOD_ADAMS ? CV_ADAMS : CV_BDF, s->ctx);
  if (!s->mem) return MG_ERR_MEMORY;
  CVodeSetErrHandlerFn(s->mem, err_handler, s);
  if (CVodeInit(s->mem, rhs, t0, s->y) != CV_SUCCESS) goto cvfail;
  CVodeSetUserData(s->mem, s);
  if (CVodeSStolerances(s->mem, so->rtol, so->atol) != CV_SUCCESS) goto cvfail;
  if (so->linsol == MG_LINSOL_BAND) {
    int mu, ml;
    double* f1 = malloc((size_t)n * sizeof(double));
    if (!f1) return MG_ERR_MEMORY;
    jacobian_bandwidth(m, d, t0, d->x, s->scratch, f1, &mu, &ml);
    free(f1);
    s->A = SUNBandMatrix(n, mu, ml, s->ctx);
    s->LS = s->A ? SUNLinSol_Band(s->y, s->A, s->ctx) : NULL;
  } else {
    s->A = SUNDenseMatrix(n, n, s->ctx);
    s->LS = s->A ? SUNLinSol_Dense(s->y, s->A, s->ctx) : NULL;
  }
  if (!s->LS) return MG_ERR_MEMORY;
  if (CVodeSetLinearSolver(s->mem, s->LS, s->A) != CV_SUCCESS) goto cvfail;
  if (CVodeSetJacFn(s->mem, jac) != CV_SUCCESS) goto cvfail;
  if (so->max_step > 0) CVodeSetMaxStep(s->mem, so->max_step);
  if (so->init_step > 0) CVodeSetInitStep(s->mem, so->init_step);
  CVodeSetMaxNumSteps(s->mem, so->max_steps > 0 ? so->max_steps : 100000);
  int nr = 0;
  for (int p = 0; p < m->nmagpt; p++)
    if (m->spec->mag[m->pt_mag[p]].enabled) s->rootpt[nr++] = p;
  if (m->nroot) {
    if (CVodeRootInit(s->mem, m->nroot, roots) != CV_SUCCESS) goto cvfail;
    int* dir = s->rootsfound; /* reuse as direction buffer: only falling through zero */
    for (int i = 0; i < m->nroot; i++) dir[i] = -1;
    CVodeSetRootDirection(s->mem, dir);
    CVodeSetNoInactiveRootWarn(s->mem);
  }
  return MG_OK;
cvfail:
  snprintf(msg, msgsz, "CVODE set-up failed: %s", s->cvmsg);
  return MG_ERR_SOLVER;
}

void mg_cvode_stats(const Solver* s, mgSimStats* st, double t) {
  long v = 0;
  CVodeGetNumSteps(s->mem, &v);
  st->steps = v;
  CVodeGetNumRhsEvals(s->mem, &v);
  st->rhs_evals = v;
  CVodeGetNumJacEvals(s->mem, &v);
  st->jac_evals = v;
  CVodeGetNumLinSolvSetups(s->mem, &v);
  st->lin_setups = v;
  CVodeGetNumErrTestFails(s->mem, &v);
  st->err_fails = v;
  CVodeGetNumNonlinSolvIters(s->mem, &v);
  st->nonlin_iters = v;
  CVodeGetNumNonlinSolvConvFails(s->mem, &v);
  st->nonlin_fails = v;
  double h = 0;
  CVodeGetLastStep(s->mem, &h);
  st->last_step = h;
  st->t_end = t;
}

/* name of the first non-finite state component, or NULL */
static const char* nonfinite_state(const mgModel* m, const double* x) {
  for (int i = 0; i < m->nx; i++)
    if (!isfinite(x[i])) return m->state_name[i];
  return NULL;
}

static int gap_out_of_range(const mgModel* m, const mgData* d, int* which) {
  for (int p = 0; p < m->nmagpt; p++) {
    const mgSpecMagnet* mg = &m->spec->mag[m->pt_mag[p]];
    if (!mg->enabled) continue;
    double gap = d->kin[p].gap;
    if (gap < -1e-12 * mg->S0 || gap > 2 * mg->S0 * (1 + 1e-12)) {
      *which = p;
      return 1;
    }
  }
  return 0;
}

static const char* point_name(const mgModel* m, int p) {
  int u = m->pt_mag[p];
  return m->spec->mag[u].point_name[p - m->mag_pt0[u]];
}

int mg_simulate(const mgModel* m, mgData* d, const mgSimOptions* opt, mgOutputFn out, void* ctx,
                mgSimStats* stats, char* msg, size_t msgsz) {
  memset(stats, 0, sizeof(*stats));
  msg[0] = 0;
  if (m->st && m->spec->solver.coupling == MG_COUPLING_PARTITIONED)
    return mg_simulate_partitioned(m, d, opt, out, ctx, stats, msg, msgsz);
  mg_solver_free(d->solver);
  d->solver = NULL;
  int st = mg_cvode_setup(m, d, opt->t0, msg, msgsz);
  Solver* s = d->solver;
  if (st) {
    if (!msg[0]) snprintf(msg, msgsz, "%s", mg_strerror(st));
    return st;
  }
  int n = m->nx;
  double* y = N_VGetArrayPointer(s->y);
  double* yo = N_VGetArrayPointer(s->yout);
  double dt_out = 1.0 / opt->rate;
  double t = opt->t0;
  long k = 0;

  /* initial sample */
  int r = mg_eval(m, d, t, d->x, d->xdot);
  if (r) {
    const char* nm = r > 0 && d->bad_index >= 0 && d->bad_index < m->nmagpt
                         ? point_name(m, d->bad_index)
                         : "model";
    snprintf(msg, msgsz, "t = %.6g s: %s: cannot evaluate the initial state (gap closed?)", t, nm);
    return MG_ERR_INPUT;
  }
  int which = -1;
  if (opt->stop_on_gap && gap_out_of_range(m, d, &which)) {
    const mgSpecMagnet* mg = &m->spec->mag[m->pt_mag[which]];
    snprintf(msg, msgsz, "t = %.6g s: %s: initial gap %.6g m outside [0, %.6g] m", t,
             point_name(m, which), d->kin[which].gap, 2 * mg->S0);
    mg_cvode_stats(s, stats, t);
    return MG_ERR_LEVITATION;
  }
  if (out && out(m, d, ctx)) return MG_ERR_INTERRUPT;
  stats->samples = 1;
  k = 1;
  CVodeSetStopTime(s->mem, opt->t1);
  int status = MG_OK;
  mgRing ring;
  int rlist[MG_STRUCT_MAXSPAN];
  mg_ring_begin(m, t, &ring);
  mgSimStats racc; /* counters before the last CVodeReInit (ring) */
  memset(&racc, 0, sizeof(racc));
  while (t < opt->t1 - 1e-12 * (1 + fabs(opt->t1))) {
    double tret = t;
    int flag = CVode(s->mem, opt->t1, s->y, &tret, CV_ONE_STEP);
    if (flag < 0) {
      const char* bad = nonfinite_state(m, y);
      if (bad) {
        snprintf(msg, msgsz, "t = %.6g s: %s: non-finite value in the state", tret, bad);
        status = MG_ERR_NONFINITE;
      } else if (flag == CV_RHSFUNC_FAIL || flag == CV_REPTD_RHSFUNC_ERR ||
                 flag == CV_UNREC_RHSFUNC_ERR || flag == CV_FIRST_RHSFUNC_ERR) {
        int bi = d->bad_index;
        const char* nm = bi >= 0 && bi < m->nx ? m->state_name[bi] : "model";
        snprintf(msg, msgsz, "t = %.6g s: %s: model evaluation failed repeatedly (%s)", tret,
                 nm, s->cvmsg);
        status = MG_ERR_SOLVER;
      } else {
        snprintf(msg, msgsz, "t = %.6g s: CVODE: %s", tret, s->cvmsg);
        status = MG_ERR_SOLVER;
      }
      t = tret;
      break;
    }
    t = tret;
    /* output samples inside the step just taken */
    for (;;) {
      double ts = opt->t0 + (double)k * dt_out;
      if (ts > t * (1 + 1e-14) + 1e-14) break;
      if (ts > opt->t1 * (1 + 1e-14)) break;
      if (CVodeGetDky(s->mem, ts, 0, s->yout) != CV_SUCCESS) break;
      memcpy(d->x, yo, (size_t)n * sizeof(double));
      const char* bad = nonfinite_state(m, d->x);
      if (bad) {
        snprintf(msg, msgsz, "t = %.6g s: %s: non-finite value in the state", ts, bad);
        status = MG_ERR_NONFINITE;
        break;
      }
      mg_eval(m, d, ts, d->x, d->xdot);
      if (out && out(m, d, ctx)) {
        status = MG_ERR_INTERRUPT;
        break;
      }
      stats->samples++;
      k++;
      if (opt->stop_kinetic > 0 && ts >= opt->stop_min_time && d->kinetic < opt->stop_kinetic) {
        status = MG_STOP_KINETIC;
        snprintf(msg, msgsz, "t = %.6g s: kinetic energy %.6g J below %.6g J", ts, d->kinetic,
                 opt->stop_kinetic);
        break;
      }
    }
    if (status != MG_OK) break;
    if (flag == CV_ROOT_RETURN) {
      stats->roots++;
      CVodeGetRootInfo(s->mem, s->rootsfound);
      int p = -1, upper = 0;
      for (int i = 0; i < m->nroot; i++)
        if (s->rootsfound[i]) {
          p = s->rootpt[i / 2];
          upper = i % 2;
          break;
        }
      memcpy(d->x, y, (size_t)n * sizeof(double));
      mg_eval(m, d, t, d->x, d->xdot);
      if (p >= 0 && opt->stop_on_gap) {
        const mgSpecMagnet* mg = &m->spec->mag[m->pt_mag[p]];
        if (out) out(m, d, ctx);
        stats->samples++;
        snprintf(msg, msgsz, "t = %.6g s: %s: gap reached %s %.6g m (levitation lost)", t,
                 point_name(m, p), upper ? "the upper limit 2*S0 =" : "zero,",
                 upper ? 2 * mg->S0 : 0.0);
        status = MG_ERR_LEVITATION;
        break;
      }
    }
    /* infinite guideway: recycle the spans the vehicles have left (zero
     * their modal states and restart the multistep history there) */
    if (ring.on && m->st_x >= 0) {
      int nr = mg_ring_update(m, t, &ring, rlist, msg, msgsz);
      if (nr < 0) {
        status = nr;
        break;
      }
      for (int i = 0; i < nr; i++) {
        int d0, nd;
        mg_struct_span_info(m->st, rlist[i], &d0, &nd, NULL, NULL);
        for (int j = d0; j < d0 + nd; j++) y[m->st_x + j] = y[m->st_x + m->nsd + j] = 0.0;
      }
      if (nr > 0) {
        stats->ring_resets += nr;
        mgSimStats one;
        mg_cvode_stats(s, &one, t);
        racc.steps += one.steps;
        racc.rhs_evals += one.rhs_evals;
        racc.jac_evals += one.jac_evals;
        racc.lin_setups += one.lin_setups;
        racc.err_fails += one.err_fails;
        racc.nonlin_iters += one.nonlin_iters;
        racc.nonlin_fails += one.nonlin_fails;
        if (CVodeReInit(s->mem, t, s->y) != CV_SUCCESS) {
          snprintf(msg, msgsz, "t = %.6g s: CVODE re-initialisation failed: %s", t, s->cvmsg);
          status = MG_ERR_SOLVER;
          break;
        }
        CVodeSetStopTime(s->mem, opt->t1);
      }
    }
  }
  if (status != MG_STOP_KINETIC) {
    memcpy(d->x, y, (size_t)n * sizeof(double));
    d->t = t;
  }
  long resets = stats->ring_resets;
  mg_cvode_stats(s, stats, t);
  stats->ring_resets = resets;
  stats->steps += racc.steps;
  stats->rhs_evals += racc.rhs_evals;
  stats->jac_evals += racc.jac_evals;
  stats->lin_setups += racc.lin_setups;
  stats->err_fails += racc.err_fails;
  stats->nonlin_iters += racc.nonlin_iters;
  stats->nonlin_fails += racc.nonlin_fails;
  return status;
}
