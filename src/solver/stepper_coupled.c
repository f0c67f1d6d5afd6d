/* The partitioned vehicle-guideway stepper: the separated iterative approach
 * of seed 000 §4 (Fig. 6). In each step t_n -> t_n+1 = t_n + dt:
 *   1. guess the guideway motion at t_n+1 (the last step's; mg_coupling_set);
 *   2. advance the vehicles with the guideway inputs at the magnet points
 *      linear over the step (CVODE, or the precise integration method for a
 *      linear time-invariant vehicle, seed 000 §2.2.4);
 *   3. apply their magnet forces to the structure and advance it by
 *      Newmark-beta with the effective stiffness factorised once;
 *   4. compare with the guess (mg_coupling_test); repeat with relaxation
 *      (mg_coupling_iterate) until the change is below solver.coupling_tol. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/longitudinal.h"
#include "maglev/newmark.h"
#include "maglev/status.h"
#include "maglev/structure.h"
#include "solver/coupling.h"
#include "solver/cvode_common.h"
#include "solver/solver_internal.h"
#include "solver/vehint_pim.h"

typedef struct {
  double dt;
  long nsteps, step;
  mgNewmark* nm;
  mgCoupling* cpl;
  double *Yt, *Vt, *At;   /* Newmark trial for the latest forces */
  double *u0, *u1;        /* inputs at t_n and t_n+1 */
  double* xn;             /* vehicle state at t_n */
  double* zero;           /* (nsd) zeros: the structure at rest before the start */
  mgPimVehicle* pim;      /* precise integration, or */
  mgCvode* cv;            /* CVODE for the vehicles */
  mgSimStats acc;         /* vehicle CVODE counters of all steps */
} Coupled;

static void release(mgSim* s) {
  Coupled* c = s->impl;
  if (!c) return;
  mg_newmark_free(c->nm);
  mg_coupling_free(c->cpl);
  mg_pimveh_free(c->pim);
  mg_cvode_free(c->cv);
  double* arrays[] = {c->Yt, c->Vt, c->At, c->u0, c->u1, c->xn, c->zero};
  for (size_t i = 0; i < sizeof(arrays) / sizeof(arrays[0]); i++) free(arrays[i]);
  free(c);
  s->impl = NULL;
}

/* inputs at every magnet point for the structure motion (Y, V, A) at time t */
static void inputs_from(mgSim* s, double t, const double* Y, const double* V, const double* A,
                        double* u) {
  const mgModel* m = s->m;
  mgData* d = s->d;
  mgGuideway gw = {Y, V, A, NULL};
  mg_forward_guideway(m, d, &gw, t);
  memcpy(u, d->pt_w, (size_t)6 * m->z.nmagpt * sizeof(double));
}

static int create(mgSim* s, char* msg, size_t msgsz) {
  const mgModel* m = s->m;
  mgData* d = s->d;
  const mgSpecSolver* so = &m->opt.solver;
  int n = m->z.nx, nsd = m->z.nsd, np6 = 6 * m->z.nmagpt;
  double dt = so->dt;
  if (!(dt > 0) || !isfinite(dt)) {
    snprintf(msg, msgsz, "solver.dt must be > 0 for the partitioned coupling");
    return MG_ERR_INPUT;
  }
  double spo = 1.0 / (s->opt.rate * dt);
  long every = lround(spo);
  if (every < 1 || fabs(spo - (double)every) > 1e-6 * spo) {
    snprintf(msg, msgsz,
             "solver.dt = %g s must divide the output interval 1/rate = %g s (partitioned)", dt,
             1.0 / s->opt.rate);
    return MG_ERR_INPUT;
  }
  if (m->sample_period > 0) {
    double r = m->sample_period / dt;
    if (fabs(r - (double)lround(r)) > 1e-6 * r || lround(r) < 1) {
      snprintf(msg, msgsz, "solver.dt = %g s must divide the controllers' sample period %g s", dt,
               m->sample_period);
      return MG_ERR_INPUT;
    }
  }
  /* a vehicle without states (a moving load) needs no integrator */
  int pim = so->vehicle_integrator == MG_VEHINT_PIM || n == 0;
  if (pim && n > 0) {
    int r = mg_pimveh_check(m, msg, msgsz);
    if (r) return r;
  }
  Coupled* c = calloc(1, sizeof(*c));
  if (!c) return MG_ERR_MEMORY;
  s->impl = c;
  c->dt = dt;
  c->nsteps = lround((s->opt.t1 - s->opt.t0) / dt);
  size_t ns = (size_t)nsd + 1, nu = (size_t)np6 + 1;
  c->Yt = calloc(ns, sizeof(double));
  c->Vt = calloc(ns, sizeof(double));
  c->At = calloc(ns, sizeof(double));
  c->zero = calloc(ns, sizeof(double));
  c->u0 = calloc(nu, sizeof(double));
  c->u1 = calloc(nu, sizeof(double));
  c->xn = calloc((size_t)n + 1, sizeof(double));
  if (!c->Yt || !c->Vt || !c->At || !c->zero || !c->u0 || !c->u1 || !c->xn) return MG_ERR_MEMORY;
  int st = mg_coupling_create(nsd, so->relaxation, so->omega, so->coupling_maxit,
                              so->coupling_tol, &c->cpl);
  if (st) return st;
  /* the structure at rest, loaded by the vehicles at t0 */
  double t = s->t;
  inputs_from(s, t, c->zero, c->zero, c->zero, c->u0);
  mgGuideway gw = {NULL, NULL, NULL, c->u0};
  if (mg_forward(m, d, &gw, t, d->x, d->xdot)) {
    snprintf(msg, msgsz, "t = %.6g s: %s: cannot evaluate the initial state", t,
             d->bad_point >= 0 ? mg_sim_point_name(m, d->bad_point) : "model");
    return MG_ERR_INPUT;
  }
  mgBandSystem sys;
  mg_struct_system(m->st, &sys);
  mgNewmarkOptions nmo;
  mg_newmark_options_default(&nmo);
  if (m->opt.newmark_gamma > 0) nmo.gamma = m->opt.newmark_gamma;
  if (m->opt.newmark_beta > 0) nmo.beta = m->opt.newmark_beta;
  nmo.allow_unstable = m->opt.newmark_allow_unstable;
  st = mg_newmark_create(&sys, dt, &nmo, &c->nm, msg, msgsz);
  if (st == MG_OK) st = mg_newmark_set_state(c->nm, c->zero, c->zero, d->st_f);
  if (st == MG_OK && pim) st = mg_pimveh_create(m, d, dt, &c->pim, msg, msgsz);
  if (st == MG_OK && !pim) st = mg_cvode_create(m, d, t, d->x, 1, 1, &c->cv, msg, msgsz);
  if (st == MG_OK && c->pim) mg_pimveh_blocks(c->pim, &s->st.cpl_pim_blocks, &s->st.cpl_pim_distinct);
  return st;
}

/* the vehicles over [t, t1] from xn with the inputs u0 -> u1 into d->x */
static int vehicles(mgSim* s, Coupled* c, double t, double t1, char* msg, size_t msgsz) {
  mgData* d = s->d;
  int n = s->m->z.nx;
  if (c->pim) { /* the part of the step that the iteration does not change, once */
    if (c->cpl->it == 1) mg_pimveh_begin(c->pim, c->xn, c->u0);
    mg_pimveh_finish(c->pim, c->u1, d->x);
    return MG_OK;
  }
  mgCvode* cv = c->cv;
  double* y = N_VGetArrayPointer(cv->y);
  memcpy(y, c->xn, (size_t)n * sizeof(double));
  cv->u0 = c->u0;
  cv->u1 = c->u1;
  cv->tn = t;
  cv->dt = c->dt;
  if (CVodeReInit(cv->mem, t, cv->y) != CV_SUCCESS) {
    snprintf(msg, msgsz, "t = %.6g s: CVODE re-initialisation failed: %s", t, cv->cvmsg);
    return MG_ERR_SOLVER;
  }
  cv->jreuse = 1;
  CVodeSetStopTime(cv->mem, t1);
  double tr = t;
  int flag = CVode(cv->mem, t1, cv->y, &tr, CV_NORMAL);
  if (flag == CV_ROOT_RETURN) {
    /* a gap reached its limit inside the step: finish the step to report it */
    CVodeSetStopTime(cv->mem, t1);
    flag = CVode(cv->mem, t1, cv->y, &tr, CV_NORMAL);
  }
  if (flag < 0) {
    snprintf(msg, msgsz, "t = %.6g s: vehicle integration failed: %s", tr, cv->cvmsg);
    return MG_ERR_SOLVER;
  }
  memcpy(d->x, y, (size_t)n * sizeof(double));
  cv->u0 = cv->u1 = NULL;
  /* CVodeReInit resets the counters: accumulate them per step */
  mgSimStats one;
  memset(&one, 0, sizeof(one));
  mg_cvode_counters(cv, &one);
  mg_sim_stats_add(&c->acc, &one);
  c->acc.last_step = one.last_step;
  return MG_OK;
}

static int step(mgSim* s, double tout, double* tnew, mgStepEvent* ev, char* msg, size_t msgsz) {
  (void)tout, (void)ev;
  Coupled* c = s->impl;
  const mgModel* m = s->m;
  mgData* d = s->d;
  const mgSpecSolver* so = &m->opt.solver;
  int n = m->z.nx, nsd = m->z.nsd;
  *tnew = s->t;
  if (c->step >= c->nsteps) return 1;
  double t = s->t, t1 = s->opt.t0 + (double)(c->step + 1) * c->dt;
  memcpy(c->xn, d->x, (size_t)n * sizeof(double));
  /* inputs at t_n: those of the converged iteration of the last step (they
   * differ from the committed state's by less than the tolerance) */
  if (c->step == 0)
    inputs_from(s, t, mg_newmark_Y(c->nm), mg_newmark_V(c->nm), mg_newmark_A(c->nm), c->u0);
  else
    memcpy(c->u0, c->u1, (size_t)6 * m->z.nmagpt * sizeof(double));
  mgCoupling* cp = c->cpl;
  mg_coupling_set(cp, mg_newmark_Y(c->nm), mg_newmark_V(c->nm), mg_newmark_A(c->nm));
  /* free vehicles: the first iteration's inputs at their predicted chainage
   * (the vehicle integration starts from xn; later iterations use its result) */
  if (m->lon_x >= 0) mg_longitudinal_predict(m, d->veh_a, c->dt, d->x);
  int converged = 0;
  for (;;) {
    cp->it++;
    inputs_from(s, t1, cp->Yg, cp->Vg, cp->Ag, c->u1);
    double tv = mg_sim_now();
    int st = vehicles(s, c, t, t1, msg, msgsz);
    s->st.cpl_t_vehicle += mg_sim_now() - tv;
    if (st) return st;
    /* magnet forces at t_n+1 on the structure, Newmark trial */
    mgGuideway gw = {cp->Yg, cp->Vg, cp->Ag, c->u1};
    if (mg_forward_magnet_loads(m, d, &gw, t1, d->x) < 0) {
      snprintf(msg, msgsz, "t = %.6g s: model evaluation failed", t1);
      return MG_ERR_CALLBACK;
    }
    double ts = mg_sim_now();
    mg_newmark_predict(c->nm, d->st_f, c->Yt);
    memcpy(c->Vt, mg_newmark_trial_V(c->nm), (size_t)nsd * sizeof(double));
    memcpy(c->At, mg_newmark_trial_A(c->nm), (size_t)nsd * sizeof(double));
    s->st.cpl_t_structure += mg_sim_now() - ts;
    if (mg_coupling_test(cp, c->Yt)) {
      converged = 1;
      break;
    }
    if (cp->it >= cp->maxit) break;
    mg_coupling_iterate(cp, c->Yt, c->Vt, c->At);
  }
  s->st.cpl_iters += cp->it;
  if (cp->it > s->st.cpl_iters_max) s->st.cpl_iters_max = cp->it;
  if (!converged) {
    if (!so->coupling_warn) {
      snprintf(msg, msgsz,
               "t = %.6g s: %s DOF %s: coupling iteration did not converge in %d iterations "
               "(residual %.3g m > tol %.3g m)",
               t1, mg_struct_name(m->st), mg_struct_dof_name(m->st, cp->ires), cp->maxit,
               cp->res, cp->tol);
      return MG_ERR_COUPLING;
    }
    s->st.cpl_nonconv++;
    mg_warning(d, MG_WARN_COUPLING, t1, -1, cp->res);
  } else if (cp->res > s->st.cpl_res_max) {
    s->st.cpl_res_max = cp->res;
  }
  mg_newmark_commit(c->nm);
  if (c->cv) c->cv->jage++;
  c->step++;
  s->st.cpl_steps = c->step;
  *tnew = t1;
  int bad = mg_sim_nonfinite(m, d->x);
  if (bad >= 0) {
    snprintf(msg, msgsz, "t = %.6g s: %s: non-finite value in the state", t1,
             mg_sim_state_name(m, bad));
    return MG_ERR_NONFINITE;
  }
  return MG_OK;
}

static int state_at(mgSim* s, double ts, double* x, double* tused) {
  (void)ts, (void)x; /* the state is d->x at the step's end (dt divides the output interval) */
  *tused = s->t;
  return MG_OK;
}

static void guideway(mgSim* s, mgGuideway* gw) {
  Coupled* c = s->impl;
  gw->Y = mg_newmark_Y(c->nm);
  gw->V = mg_newmark_V(c->nm);
  gw->A = mg_newmark_A(c->nm);
  gw->u = NULL;
}

static int zero_spans(mgSim* s, const int* list, int n, char* msg, size_t msgsz) {
  (void)msg, (void)msgsz;
  Coupled* c = s->impl;
  for (int i = 0; i < n; i++) {
    int d0, nd;
    mg_struct_span_info(s->m->st, list[i], &d0, &nd, NULL, NULL);
    mg_newmark_zero_range(c->nm, d0, nd);
  }
  return MG_OK;
}

/* checkpoints: the step index, the structure (Y, V, A) and the inputs of
 * the last converged iteration (the next step's u0) */
static size_t state_size(const mgSim* s) {
  return 1 + 3 * (size_t)s->m->z.nsd + 6 * (size_t)s->m->z.nmagpt;
}

static void state_save(const mgSim* s, double* b) {
  const Coupled* c = s->impl;
  size_t nsd = (size_t)s->m->z.nsd, nu = 6 * (size_t)s->m->z.nmagpt;
  b[0] = (double)c->step;
  memcpy(b + 1, mg_newmark_Y(c->nm), nsd * sizeof(double));
  memcpy(b + 1 + nsd, mg_newmark_V(c->nm), nsd * sizeof(double));
  memcpy(b + 1 + 2 * nsd, mg_newmark_A(c->nm), nsd * sizeof(double));
  memcpy(b + 1 + 3 * nsd, c->u1, nu * sizeof(double));
}

static int state_load(mgSim* s, const double* b, char* msg, size_t msgsz) {
  Coupled* c = s->impl;
  size_t nsd = (size_t)s->m->z.nsd, nu = 6 * (size_t)s->m->z.nmagpt;
  if (!(b[0] >= 0 && b[0] <= (double)c->nsteps) || b[0] != floor(b[0])) {
    snprintf(msg, msgsz, "checkpoint: step %g outside 0..%ld", b[0], c->nsteps);
    return MG_ERR_INPUT;
  }
  c->step = (long)b[0];
  s->st.cpl_steps = c->step;
  mg_newmark_set_state_exact(c->nm, b + 1, b + 1 + nsd, b + 1 + 2 * nsd);
  memcpy(c->u1, b + 1 + 3 * nsd, nu * sizeof(double));
  return MG_OK;
}

static void stats(const mgSim* s, mgSimStats* st) {
  const Coupled* c = s->impl;
  if (!c) return;
  mg_sim_stats_add(st, &c->acc);
  st->last_step = c->pim || !c->cv ? c->dt : c->acc.last_step;
}

const mgStepperType mg_stepper_coupled = {
    .name = "partitioned",
    .create = create,
    .step = step,
    .state_at = state_at,
    .guideway = guideway,
    .zero_spans = zero_spans,
    .stats = stats,
    .free = release,
    .state_size = state_size,
    .state_save = state_save,
    .state_load = state_load,
    .has_roots = 0,
};
