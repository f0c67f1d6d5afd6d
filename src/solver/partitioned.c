/* Partitioned vehicle-guideway solution: the separated iterative approach of
 * seed 000 §4 (Fig. 6). In each step t_n -> t_n+1 = t_n + dt:
 *   1. guess the guideway motion at t_n+1 (the last step's, seed 000 §4);
 *   2. advance the vehicles with the guideway inputs at the magnet points
 *      linear over the step (CVODE, or the precise integration method for a
 *      linear time-invariant vehicle, seed 000 §2.2.4);
 *   3. apply their magnet forces to the structure and advance it by
 *      Newmark-beta with the effective stiffness factorised once;
 *   4. compare with the guess; repeat with relaxation (fixed or Aitken)
 *      until the change is below solver.coupling_tol. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "guideway/guideway_runtime.h"
#include "maglev/linear.h"
#include "maglev/newmark.h"
#include "maglev/pim.h"
#include "maglev/sim.h"
#include "maglev/status.h"
#include "maglev/structure.h"
#include "model/model_internal.h"
#include "solver/cvode_internal.h"
#include "solver/partitioned.h"

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* one independent block of a linear time-invariant vehicle model */
typedef struct PimBlock {
  int n, nu;          /* states; inputs including the constant */
  int* xs;            /* (n) state indices */
  int* us;            /* (nu - 1) input indices (the last input is the constant 1) */
  mgPim* pim;         /* exponential (shared between identical blocks) */
  int owner;          /* 1: this block frees pim */
} PimBlock;

typedef struct Part {
  int nsd, nu;            /* structure unknowns; inputs 6 nmagpt */
  mgNewmark* nm;
  double *Yg, *Vg, *Ag;   /* guess of the structure motion at t_n+1 */
  double *Yt, *Vt, *At;   /* Newmark trial for the latest forces */
  double *gr, *grp;       /* residual and previous residual (Aitken) */
  double *gv, *ga;
  double *u0, *u1;        /* inputs at t_n and t_n+1 */
  double* xn;             /* vehicle state at t_n */
  /* precise integration */
  int nblk, ndistinct;
  PimBlock* blk;
  double* xlin;           /* linearisation point */
  double *bx, *bu0, *bu1, *bxn, *bwork;
} Part;

static void part_free(Part* p) {
  if (!p) return;
  mg_newmark_free(p->nm);
  double* arrays[] = {p->Yg, p->Vg, p->Ag, p->Yt, p->Vt, p->At, p->gr, p->grp, p->gv, p->ga,
                      p->u0, p->u1, p->xn, p->xlin, p->bx, p->bu0, p->bu1, p->bxn, p->bwork};
  for (size_t i = 0; i < sizeof(arrays) / sizeof(arrays[0]); i++) free(arrays[i]);
  for (int b = 0; b < p->nblk; b++) {
    if (p->blk[b].owner) mg_pim_free(p->blk[b].pim);
    free(p->blk[b].xs);
    free(p->blk[b].us);
  }
  free(p->blk);
  free(p);
}

/* inputs at every magnet point for the structure motion (Y, V, A) at time t */
static void inputs_from(const mgModel* m, mgData* d, double t, const double* Y, const double* V,
                        const double* A, double* u) {
  d->gY = Y;
  d->gV = V;
  d->gA = A;
  d->u_in = NULL;
  mg_guideway_vehicles(m, d, t);
  mg_guideway_inputs(m, d, 1);
  memcpy(u, d->pt_w, (size_t)6 * m->nmagpt * sizeof(double));
}

/* ---- precise integration: linear time-invariant vehicle ------------------- */

static int lti_check(const mgModel* m, char* msg, size_t msgsz) {
  const mgSpec* s = m->spec;
  for (int u = 0; u < s->nmag; u++) {
    const char* tn = s->mag[u].type->name;
    if (strcmp(tn, "spring_damper") && strcmp(tn, "linear_ems")) {
      snprintf(msg, msgsz,
               "solver.vehicle_integrator: pim needs a linear time-invariant vehicle; magnet '%s' "
               "uses the nonlinear model '%s' (use cvode)",
               s->mag[u].name, tn);
      return MG_ERR_INPUT;
    }
  }
  for (int c = 0; c < s->ncontact; c++)
    if (s->contact[c].enabled) {
      snprintf(msg, msgsz,
               "solver.vehicle_integrator: pim needs a linear vehicle; contact '%s' is "
               "unilateral (disable it or use cvode)",
               s->contact[c].name);
      return MG_ERR_INPUT;
    }
  for (int v = 0; v < s->nvehicle; v++)
    if (s->vehicle[v].speed_mode == MG_SPEED_PROFILE) {
      snprintf(msg, msgsz, "solver.vehicle_integrator: pim needs constant vehicle speeds");
      return MG_ERR_INPUT;
    }
  return MG_OK;
}

static int find(int* par, int i) {
  while (par[i] != i) i = par[i] = par[par[i]];
  return i;
}

/* A = df/dx, B = df/du (inputs), c = f(x0, 0) by central differences: the
 * model is linear, so the differences are exact up to rounding */
static int pim_setup(const mgModel* m, mgData* d, Part* p, double dt, char* msg, size_t msgsz) {
  int n = m->nx, nu = p->nu, st = MG_OK;
  double* A = calloc((size_t)n * n + 1, sizeof(double));
  double* B = calloc((size_t)n * nu + 1, sizeof(double));
  double* c = calloc((size_t)n + 1, sizeof(double));
  double* f1 = calloc((size_t)n + 1, sizeof(double));
  double* f2 = calloc((size_t)n + 1, sizeof(double));
  double* u = calloc((size_t)nu + 1, sizeof(double));
  double* x = calloc((size_t)n + 1, sizeof(double));
  int* par = malloc(((size_t)n + 1) * sizeof(int));
  int* bid = malloc(((size_t)n + 1) * sizeof(int));
  p->xlin = calloc((size_t)n + 1, sizeof(double));
  if (!A || !B || !c || !f1 || !f2 || !u || !x || !par || !bid || !p->xlin) {
    st = MG_ERR_MEMORY;
    goto done;
  }
  memcpy(p->xlin, d->x, (size_t)n * sizeof(double));
  memcpy(x, d->x, (size_t)n * sizeof(double));
  d->gY = d->gV = d->gA = NULL;
  d->u_in = u;
  double t0 = 0;
  if (mg_eval(m, d, t0, x, c)) goto evalfail;
  for (int j = 0; j < n; j++) {
    double h = 1e-3 * fmax(fabs(x[j]), 1.0);
    double xj = x[j];
    x[j] = xj + h;
    if (mg_eval(m, d, t0, x, f1)) goto evalfail;
    x[j] = xj - h;
    if (mg_eval(m, d, t0, x, f2)) goto evalfail;
    x[j] = xj;
    for (int i = 0; i < n; i++) A[(size_t)j * n + i] = (f1[i] - f2[i]) / (2 * h);
  }
  for (int j = 0; j < nu; j++) {
    double h = 1e-3;
    u[j] = h;
    if (mg_eval(m, d, t0, x, f1)) goto evalfail;
    u[j] = -h;
    if (mg_eval(m, d, t0, x, f2)) goto evalfail;
    u[j] = 0;
    for (int i = 0; i < n; i++) B[(size_t)j * n + i] = (f1[i] - f2[i]) / (2 * h);
  }
  d->u_in = NULL;
  /* independent blocks: connected components of the coupling graph of A */
  for (int i = 0; i < n; i++) par[i] = i;
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++)
      if (A[(size_t)j * n + i] != 0) {
        int a = find(par, i), b = find(par, j);
        if (a != b) par[a] = b;
      }
  int nb = 0;
  for (int i = 0; i < n; i++) bid[i] = -1;
  for (int i = 0; i < n; i++) {
    int r = find(par, i);
    if (bid[r] < 0) bid[r] = nb++;
  }
  p->blk = calloc((size_t)nb + 1, sizeof(PimBlock));
  if (!p->blk) {
    st = MG_ERR_MEMORY;
    goto done;
  }
  p->nblk = nb;
  int maxn = 0, maxu = 0;
  for (int b = 0; b < nb; b++) {
    PimBlock* bk = &p->blk[b];
    for (int i = 0; i < n; i++)
      if (bid[find(par, i)] == b) bk->n++;
    bk->xs = malloc((size_t)bk->n * sizeof(int));
    bk->us = malloc(((size_t)nu + 1) * sizeof(int));
    if (!bk->xs || !bk->us) {
      st = MG_ERR_MEMORY;
      goto done;
    }
    int k = 0;
    for (int i = 0; i < n; i++)
      if (bid[find(par, i)] == b) bk->xs[k++] = i;
    int q = 0;
    for (int j = 0; j < nu; j++) {
      int used = 0;
      for (int a = 0; a < bk->n && !used; a++) used = B[(size_t)j * n + bk->xs[a]] != 0;
      if (used) bk->us[q++] = j;
    }
    bk->nu = q + 1;
    if (bk->n > maxn) maxn = bk->n;
    if (bk->nu > maxu) maxu = bk->nu;
  }
  /* exponentials, shared between identical blocks (identical cars) */
  double* Ab = malloc((size_t)maxn * maxn * sizeof(double) + 1);
  double* Bb = malloc((size_t)maxn * maxu * sizeof(double) + 1);
  double** keepA = calloc((size_t)nb + 1, sizeof(double*));
  double** keepB = calloc((size_t)nb + 1, sizeof(double*));
  if (!Ab || !Bb || !keepA || !keepB) {
    free(Ab);
    free(Bb);
    free(keepA);
    free(keepB);
    st = MG_ERR_MEMORY;
    goto done;
  }
  mgPimOptions po;
  mg_pim_options_default(&po);
  int distinct = 0;
  for (int b = 0; b < nb && st == MG_OK; b++) {
    PimBlock* bk = &p->blk[b];
    int nn = bk->n, mm = bk->nu;
    for (int j = 0; j < nn; j++)
      for (int i = 0; i < nn; i++)
        Ab[(size_t)j * nn + i] = A[(size_t)bk->xs[j] * n + bk->xs[i]];
    for (int j = 0; j < mm - 1; j++)
      for (int i = 0; i < nn; i++) Bb[(size_t)j * nn + i] = B[(size_t)bk->us[j] * n + bk->xs[i]];
    /* constant term f(x_lin, 0): zero at an equilibrium; round-off below
     * 1e-9 (m/s^2, A/s, ...) is dropped so identical cars share one exponential */
    for (int i = 0; i < nn; i++) {
      double ci = c[bk->xs[i]];
      Bb[(size_t)(mm - 1) * nn + i] = fabs(ci) < 1e-9 ? 0.0 : ci;
    }
    /* the same matrices as an earlier block (identical cars) up to the
     * round-off of the differences (1e-12 of the largest entry)? */
    double amax = 0, bmax = 0;
    for (int q = 0; q < nn * nn; q++) amax = fmax(amax, fabs(Ab[q]));
    for (int q = 0; q < nn * mm; q++) bmax = fmax(bmax, fabs(Bb[q]));
    for (int e = 0; e < b && !bk->pim; e++) {
      PimBlock* o = &p->blk[e];
      if (!o->owner || o->n != nn || o->nu != mm) continue;
      int same = 1;
      for (int q = 0; q < nn * nn && same; q++) same = fabs(keepA[e][q] - Ab[q]) <= 1e-12 * amax;
      for (int q = 0; q < nn * mm && same; q++) same = fabs(keepB[e][q] - Bb[q]) <= 1e-12 * bmax;
      if (same) bk->pim = o->pim;
    }
    if (bk->pim) continue;
    keepA[b] = malloc((size_t)nn * nn * sizeof(double));
    keepB[b] = malloc((size_t)nn * mm * sizeof(double));
    if (!keepA[b] || !keepB[b]) {
      st = MG_ERR_MEMORY;
      break;
    }
    memcpy(keepA[b], Ab, (size_t)nn * nn * sizeof(double));
    memcpy(keepB[b], Bb, (size_t)nn * mm * sizeof(double));
    st = mg_pim_create(nn, mm, &bk->pim);
    if (st == MG_OK) st = mg_pim_setup(bk->pim, Ab, Bb, dt, &po);
    bk->owner = 1;
    distinct++;
    if (st != MG_OK) snprintf(msg, msgsz, "precise integration set-up failed (%d)", st);
  }
  for (int b = 0; b < nb; b++) {
    free(keepA[b]);
    free(keepB[b]);
  }
  free(keepA);
  free(keepB);
  free(Ab);
  free(Bb);
  p->bx = malloc((size_t)maxn * sizeof(double) + 1);
  p->bxn = malloc((size_t)maxn * sizeof(double) + 1);
  p->bu0 = malloc((size_t)maxu * sizeof(double) + 1);
  p->bu1 = malloc((size_t)maxu * sizeof(double) + 1);
  p->bwork = malloc((size_t)(maxu + maxn + 1) * sizeof(double));
  if (!p->bx || !p->bxn || !p->bu0 || !p->bu1 || !p->bwork) st = MG_ERR_MEMORY;
  p->ndistinct = distinct;
  goto done;
evalfail:
  snprintf(msg, msgsz, "precise integration: the model cannot be evaluated at the initial state");
  st = MG_ERR_CALLBACK;
done:
  d->u_in = NULL;
  free(A);
  free(B);
  free(c);
  free(f1);
  free(f2);
  free(u);
  free(x);
  free(par);
  free(bid);
  return st;
}

/* x_n+1 = x_lin + Phi dx + G0 u0 + G1 (u1 - u0) per block (one dgemv pass
 * per block: faster here than a dgemm over the blocks sharing an exponential) */
static void pim_advance(const Part* p, const double* xn, double* x) {
  for (int b = 0; b < p->nblk; b++) {
    const PimBlock* bk = &p->blk[b];
    for (int i = 0; i < bk->n; i++) p->bx[i] = xn[bk->xs[i]] - p->xlin[bk->xs[i]];
    for (int j = 0; j < bk->nu - 1; j++) {
      p->bu0[j] = p->u0[bk->us[j]];
      p->bu1[j] = p->u1[bk->us[j]];
    }
    p->bu0[bk->nu - 1] = p->bu1[bk->nu - 1] = 1.0;
    mg_pim_step(bk->pim, p->bx, p->bu0, p->bu1, p->bxn, p->bwork);
    for (int i = 0; i < bk->n; i++) x[bk->xs[i]] = p->xlin[bk->xs[i]] + p->bxn[i];
  }
}

/* ---- the driver ------------------------------------------------------------ */

static double max_abs_diff(int n, const double* a, const double* b) {
  double r = 0;
  for (int i = 0; i < n; i++) r = fmax(r, fabs(a[i] - b[i]));
  return r;
}

static int gap_violation(const mgModel* m, const mgData* d) {
  for (int p = 0; p < m->nmagpt; p++) {
    const mgSpecMagnet* mg = &m->spec->mag[m->pt_mag[p]];
    if (mg->enabled && (d->kin[p].gap < 0 || d->kin[p].gap > 2 * mg->S0)) return p;
  }
  return -1;
}

static const char* point_name(const mgModel* m, int p) {
  int u = m->pt_mag[p];
  return m->spec->mag[u].point_name[p - m->mag_pt0[u]];
}

int mg_simulate_partitioned(const mgModel* m, mgData* d, const mgSimOptions* opt, mgOutputFn out,
                            void* ctx, mgSimStats* stats, char* msg, size_t msgsz) {
  const mgSpecSolver* so = &m->spec->solver;
  int n = m->nx, nsd = m->nsd, np6 = 6 * m->nmagpt;
  double dt = so->dt;
  if (!(dt > 0)) {
    snprintf(msg, msgsz, "solver.dt must be > 0 for the partitioned coupling");
    return MG_ERR_INPUT;
  }
  double spo = 1.0 / (opt->rate * dt);
  long every = lround(spo);
  if (every < 1 || fabs(spo - (double)every) > 1e-6 * spo) {
    snprintf(msg, msgsz,
             "solver.dt = %g s must divide the output interval 1/rate = %g s (partitioned)", dt,
             1.0 / opt->rate);
    return MG_ERR_INPUT;
  }
  /* a vehicle without states (a moving load) needs no integrator */
  int pim = so->vehicle_integrator == MG_VEHINT_PIM || n == 0;
  if (pim && n > 0) {
    int r = lti_check(m, msg, msgsz);
    if (r) return r;
  }
  Part* p = calloc(1, sizeof(*p));
  if (!p) return MG_ERR_MEMORY;
  p->nsd = nsd;
  p->nu = np6;
  size_t ns = (size_t)nsd + 1, nu = (size_t)np6 + 1;
  double** bufs[] = {&p->Yg, &p->Vg, &p->Ag, &p->Yt, &p->Vt, &p->At, &p->gr, &p->grp, &p->gv, &p->ga};
  for (size_t i = 0; i < sizeof(bufs) / sizeof(bufs[0]); i++) *bufs[i] = calloc(ns, sizeof(double));
  p->u0 = calloc(nu, sizeof(double));
  p->u1 = calloc(nu, sizeof(double));
  p->xn = calloc((size_t)n + 1, sizeof(double));
  int status = MG_OK;
  for (size_t i = 0; i < sizeof(bufs) / sizeof(bufs[0]); i++)
    if (!*bufs[i]) status = MG_ERR_MEMORY;
  if (status || !p->u0 || !p->u1 || !p->xn) {
    part_free(p);
    return MG_ERR_MEMORY;
  }

  /* structure at rest, loaded by the vehicles at t0 */
  double t = opt->t0;
  inputs_from(m, d, t, p->Yg, p->Vg, p->Ag, p->u0);
  d->u_in = p->u0;
  if (mg_eval(m, d, t, d->x, d->xdot)) {
    snprintf(msg, msgsz, "t = %.6g s: cannot evaluate the initial state", t);
    part_free(p);
    return MG_ERR_INPUT;
  }
  mgBandSystem sys;
  mg_struct_system(m->st, &sys);
  mgNewmarkOptions nmo = {m->spec->track.newmark_gamma > 0 ? m->spec->track.newmark_gamma : 0.5,
                          m->spec->track.newmark_beta > 0 ? m->spec->track.newmark_beta : 0.25,
                          m->spec->track.newmark_allow_unstable};
  status = mg_newmark_create(&sys, dt, &nmo, &p->nm, msg, msgsz);
  if (status == MG_OK) status = mg_newmark_set_state(p->nm, p->Yg, p->Vg, d->st_f);
  if (status == MG_OK && pim) status = pim_setup(m, d, p, dt, msg, msgsz);
  Solver* cv = NULL;
  if (status == MG_OK && !pim) {
    mg_solver_free(d->solver);
    d->solver = NULL;
    status = mg_cvode_setup(m, d, t, msg, msgsz);
    cv = d->solver;
  }
  if (status != MG_OK) {
    if (!msg[0]) snprintf(msg, msgsz, "%s", mg_strerror(status));
    part_free(p);
    return status;
  }
  stats->cpl_pim_blocks = pim ? p->nblk : 0;
  stats->cpl_pim_distinct = pim ? p->ndistinct : 0;
  /* initial sample */
  d->u_in = NULL;
  d->gY = mg_newmark_Y(p->nm);
  d->gV = mg_newmark_V(p->nm);
  d->gA = mg_newmark_A(p->nm);
  mg_eval(m, d, t, d->x, d->xdot);
  if (out && out(m, d, ctx)) status = MG_ERR_INTERRUPT;
  stats->samples = 1;

  mgSimStats acc;
  memset(&acc, 0, sizeof(acc));
  mgRing ring;
  int rlist[MG_STRUCT_MAXSPAN];
  mg_ring_begin(m, t, &ring);
  long step = 0;
  long nsteps = lround((opt->t1 - opt->t0) / dt);
  double omega = so->omega > 0 ? so->omega : 1.0;
  int maxit = so->coupling_maxit > 0 ? so->coupling_maxit : 20;
  double tol = so->coupling_tol > 0 ? so->coupling_tol : 1e-8;
  while (status == MG_OK && step < nsteps) {
    double t1 = opt->t0 + (double)(step + 1) * dt;
    memcpy(p->xn, d->x, (size_t)n * sizeof(double));
    /* inputs at t_n: those of the converged iteration of the last step (they
     * differ from the committed state's by less than the tolerance) */
    if (step == 0)
      inputs_from(m, d, t, mg_newmark_Y(p->nm), mg_newmark_V(p->nm), mg_newmark_A(p->nm), p->u0);
    else
      memcpy(p->u0, p->u1, (size_t)np6 * sizeof(double));
    /* first guess: the last step's motion (seed 000 §4) */
    memcpy(p->Yg, mg_newmark_Y(p->nm), (size_t)nsd * sizeof(double));
    memcpy(p->Vg, mg_newmark_V(p->nm), (size_t)nsd * sizeof(double));
    memcpy(p->Ag, mg_newmark_A(p->nm), (size_t)nsd * sizeof(double));
    double res = INFINITY, w = omega;
    int it = 0, converged = 0;
    for (it = 1; it <= maxit; it++) {
      inputs_from(m, d, t1, p->Yg, p->Vg, p->Ag, p->u1);
      /* vehicles */
      double tv = now_s();
      if (pim) {
        pim_advance(p, p->xn, d->x);
      } else {
        double* y = N_VGetArrayPointer(cv->y);
        memcpy(y, p->xn, (size_t)n * sizeof(double));
        cv->u0 = p->u0;
        cv->u1 = p->u1;
        cv->tn = t;
        cv->dt = dt;
        CVodeReInit(cv->mem, t, cv->y);
        cv->jreuse = 1;
        CVodeSetStopTime(cv->mem, t1);
        double tr = t;
        int flag = CVode(cv->mem, t1, cv->y, &tr, CV_NORMAL);
        if (flag < 0) {
          snprintf(msg, msgsz, "t = %.6g s: vehicle integration failed: %s", tr, cv->cvmsg);
          status = MG_ERR_SOLVER;
          break;
        }
        if (flag == CV_ROOT_RETURN) {
          /* a gap reached its limit inside the step: finish the step to report it */
          CVodeSetStopTime(cv->mem, t1);
          flag = CVode(cv->mem, t1, cv->y, &tr, CV_NORMAL);
        }
        memcpy(d->x, y, (size_t)n * sizeof(double));
        cv->u0 = cv->u1 = NULL;
        /* CVodeReInit resets the counters: accumulate them per step */
        mgSimStats one;
        memset(&one, 0, sizeof(one));
        mg_cvode_stats(cv, &one, t1);
        acc.steps += one.steps;
        acc.rhs_evals += one.rhs_evals;
        acc.jac_evals += one.jac_evals;
        acc.lin_setups += one.lin_setups;
        acc.err_fails += one.err_fails;
        acc.nonlin_iters += one.nonlin_iters;
        acc.nonlin_fails += one.nonlin_fails;
        acc.last_step = one.last_step;
      }
      stats->cpl_t_vehicle += now_s() - tv;
      /* magnet forces at t_n+1 on the structure, Newmark trial */
      d->u_in = p->u1;
      d->gY = p->Yg;
      d->gV = p->Vg;
      d->gA = p->Ag;
      if (mg_eval_magnet_loads(m, d, t1, d->x) < 0) {
        snprintf(msg, msgsz, "t = %.6g s: model evaluation failed", t1);
        status = MG_ERR_CALLBACK;
        break;
      }
      double ts = now_s();
      mg_newmark_predict(p->nm, d->st_f, p->Yt);
      memcpy(p->Vt, mg_newmark_trial_V(p->nm), (size_t)nsd * sizeof(double));
      memcpy(p->At, mg_newmark_trial_A(p->nm), (size_t)nsd * sizeof(double));
      stats->cpl_t_structure += now_s() - ts;
      res = max_abs_diff(nsd, p->Yt, p->Yg);
      if (res <= tol) {
        converged = 1;
        break;
      }
      /* relaxation of the guess */
      for (int i = 0; i < nsd; i++) p->gr[i] = p->Yt[i] - p->Yg[i];
      if (so->relaxation == MG_RELAX_NONE) {
        w = 1.0;
      } else if (so->relaxation == MG_RELAX_AITKEN && it > 1) {
        double num = 0, den = 0;
        for (int i = 0; i < nsd; i++) {
          double dg = p->gr[i] - p->grp[i];
          num += p->grp[i] * dg;
          den += dg * dg;
        }
        if (den > 0) w = -w * num / den;
        if (!(fabs(w) < 10)) w = omega;
      }
      for (int i = 0; i < nsd; i++) {
        p->grp[i] = p->gr[i];
        p->Yg[i] += w * p->gr[i];
        p->Vg[i] += w * (p->Vt[i] - p->Vg[i]);
        p->Ag[i] += w * (p->At[i] - p->Ag[i]);
      }
    }
    if (status != MG_OK) break;
    if (it > maxit) it = maxit;
    stats->cpl_iters += it;
    if (it > stats->cpl_iters_max) stats->cpl_iters_max = it;
    if (!converged) {
      if (!so->coupling_warn) {
        snprintf(msg, msgsz,
                 "t = %.6g s: coupling iteration did not converge in %d iterations (residual "
                 "%.3g m > tol %.3g m)",
                 t1, maxit, res, tol);
        status = MG_ERR_NOCONVERGE;
        break;
      }
      stats->cpl_nonconv++;
    } else if (res > stats->cpl_res_max) {
      stats->cpl_res_max = res;
    }
    mg_newmark_commit(p->nm);
    if (cv) cv->jage++;
    step++;
    t = t1;
    stats->cpl_steps = step;
    /* infinite guideway: recycle the spans the vehicles have left */
    if (ring.on) {
      int nr = mg_ring_update(m, t, &ring, rlist, msg, msgsz);
      if (nr < 0) {
        status = nr;
        break;
      }
      for (int i = 0; i < nr; i++) {
        int d0, nd;
        mg_struct_span_info(m->st, rlist[i], &d0, &nd, NULL, NULL);
        mg_newmark_zero_range(p->nm, d0, nd);
      }
      stats->ring_resets += nr;
    }
    /* the kinematics of the last iteration serve the gap check; the state at
     * t_n+1 with the committed structure motion is evaluated for outputs */
    for (int i = 0; i < n; i++)
      if (!isfinite(d->x[i])) {
        snprintf(msg, msgsz, "t = %.6g s: %s: non-finite value in the state", t, m->state_name[i]);
        status = MG_ERR_NONFINITE;
        break;
      }
    if (status != MG_OK) break;
    int gp = opt->stop_on_gap ? gap_violation(m, d) : -1;
    if (gp >= 0 || step % every == 0) {
      d->u_in = NULL;
      d->gY = mg_newmark_Y(p->nm);
      d->gV = mg_newmark_V(p->nm);
      d->gA = mg_newmark_A(p->nm);
      mg_eval(m, d, t, d->x, d->xdot);
      if (out && out(m, d, ctx)) status = MG_ERR_INTERRUPT;
      stats->samples++;
    }
    if (gp >= 0) {
      const mgSpecMagnet* mg = &m->spec->mag[m->pt_mag[gp]];
      snprintf(msg, msgsz, "t = %.6g s: %s: gap %.6g m left [0, %.6g] m (levitation lost)", t,
               point_name(m, gp), d->kin[gp].gap, 2 * mg->S0);
      status = MG_ERR_LEVITATION;
      break;
    }
    if (step % every == 0 && opt->stop_kinetic > 0 && t >= opt->stop_min_time &&
        d->kinetic < opt->stop_kinetic) {
      snprintf(msg, msgsz, "t = %.6g s: kinetic energy %.6g J below %.6g J", t, d->kinetic,
               opt->stop_kinetic);
      status = MG_STOP_KINETIC;
    }
  }
  stats->steps = acc.steps;
  stats->rhs_evals = acc.rhs_evals;
  stats->jac_evals = acc.jac_evals;
  stats->lin_setups = acc.lin_setups;
  stats->err_fails = acc.err_fails;
  stats->nonlin_iters = acc.nonlin_iters;
  stats->nonlin_fails = acc.nonlin_fails;
  stats->last_step = pim ? dt : acc.last_step;
  stats->t_end = t;
  d->t = t;
  d->u_in = NULL;
  d->gY = d->gV = d->gA = NULL; /* they pointed into the freed Newmark state */
  part_free(p);
  return status;
}
