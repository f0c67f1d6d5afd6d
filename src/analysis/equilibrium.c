/* Equilibrium (one Newton least-squares solver for both problems) and
 * linearisation of a compiled model; see include/maglev/equilibrium.h. */
#include "maglev/equilibrium.h"

#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/jacobian.h"
#include "maglev/linear.h"
#include "maglev/sim.h"
#include "maglev/status.h"

/* scale of the residual of a first-order state: (|x| + this) per second */
#define MG_EQ_RATE_FLOOR 1e-3
/* rcond of the least-squares step */
#define MG_EQ_RCOND 1e-12
/* fictitious stiffness of a loaded, unsupported coordinate: one g per mm */
#define MG_EQ_FICTITIOUS_K 1e3

void mg_equilibrium_options_default(mgEquilibriumOptions* o) {
  o->method = MG_EQ_AUTO;
  o->problem = MG_EQP_FULL;
  o->maxit = MG_EQ_MAXIT_DEFAULT;
  o->tol = MG_EQ_TOL_DEFAULT;
  o->t = 0;
}

typedef struct {
  const mgModel* m;
  mgData* d;
  double t; /* s, time of the equations */
} EvalCtx;

static int rhs(double t, const double* x, double* xdot, void* ctx) {
  EvalCtx* c = ctx;
  return mg_forward(c->m, c->d, NULL, t + c->t, x, xdot);
}

/* The problem: the unknowns (unk), the equation (index into xdot) of each,
 * and which states are velocity-type (zero at rest). */
typedef struct {
  int nu;
  int* unk;            /* (nu) unknown states */
  int* eq;             /* (nx) equation of each state */
  unsigned char* isvel;/* (nx) */
  unsigned char* drop; /* (nu) dropped equations (first-order states without influence) */
} Problem;

static void classify(const mgModel* m, int problem, Problem* P) {
  int nd = m->z.ndof, nx = m->z.nx;
  memset(P->isvel, 0, (size_t)nx);
  for (int i = 0; i < nx; i++) P->eq[i] = i;
  for (int i = 0; i < nd; i++) {
    P->isvel[nd + i] = 1;
    P->eq[i] = nd + i; /* positions: accelerations vanish */
  }
  for (int p = 0; p < m->z.nmagpt; p++) {
    int s = m->pt_sensor[p];
    if (s < 0) continue;
    P->isvel[s + 1] = 1;
    P->eq[s] = s + 1;
  }
  /* monolithic structure: displacements Y by their accelerations, V = 0 */
  if (m->st_x >= 0)
    for (int i = 0; i < m->z.nsd; i++) {
      P->isvel[m->st_x + m->z.nsd + i] = 1;
      P->eq[m->st_x + i] = m->st_x + m->z.nsd + i;
    }
  P->nu = 0;
  /* the longitudinal states (free vehicles' chainage and speed, speed
   * controllers, energies) are held: the last states of x */
  int last = problem == MG_EQP_MECHANICS ? nd : m->lon_x >= 0 ? m->lon_x : nx;
  for (int i = 0; i < last; i++)
    if (!P->isvel[i]) P->unk[P->nu++] = i;
}

static int newton(const mgModel* m, mgData* d, const mgEquilibriumOptions* o,
                  mgEquilibriumInfo* info, char* msg, size_t msgsz) {
  int nx = m->z.nx, nd = m->z.ndof, mech = o->problem == MG_EQP_MECHANICS;
  int maxit = o->maxit > 0 ? o->maxit : MG_EQ_MAXIT_DEFAULT;
  double tol = o->tol > 0 ? o->tol : MG_EQ_TOL_DEFAULT;
  size_t n1 = (size_t)nx + 1;
  /* one block: x f f1 r sv rs cs (n1 each), J (nx^2 + 1), ints unk eq (n1), bytes isvel drop */
  size_t nbytes = (7 * n1 + (size_t)nx * nx + 1) * sizeof(double) + 2 * n1 * sizeof(int) + 2 * n1;
  char* blk = malloc(nbytes);
  if (!blk) return MG_ERR_MEMORY;
  double* x = (double*)(void*)blk;
  double* f = x + n1;
  double* f1 = f + n1;
  double* r = f1 + n1;
  double* sv = r + n1;
  double* rs = sv + n1;
  double* cs = rs + n1;
  double* J = cs + n1;
  int* unk = (int*)(void*)(J + (size_t)nx * nx + 1);
  Problem P = {0, unk, unk + n1, (unsigned char*)(unk + 2 * n1), NULL};
  P.drop = P.isvel + n1;
  memset(P.drop, 0, n1);
  classify(m, o->problem, &P);
  int nu = P.nu, st = MG_ERR_NOCONVERGE;
  memcpy(x, d->x, (size_t)nx * sizeof(double));
  for (int i = 0; i < nx; i++)
    if (P.isvel[i]) x[i] = 0;
  double g = m->opt.gravity > 0 ? m->opt.gravity : 1;
  EvalCtx ec = {m, d, o->t};
  mgFdOptions fo = {0, MG_EQ_FD_STEP, MG_EQ_RATE_FLOOR, NULL, 0};
  for (int it = 0; it <= maxit; it++) {
    if (mg_forward(m, d, NULL, o->t, x, f)) {
      snprintf(msg, msgsz, "Newton: model evaluation failed at iteration %d", it);
      st = MG_ERR_CALLBACK;
      goto done;
    }
    /* residual scaled per equation: accelerations by g, first-order states by
     * (|x| + 1e-3) per second */
    double res = 0;
    for (int k = 0; k < nu; k++) {
      int i = unk[k], e = P.eq[i];
      rs[k] = e != i ? g : fabs(x[i]) + MG_EQ_RATE_FLOOR;
      r[k] = P.drop[k] ? 0 : -f[e] / rs[k];
      res = fmax(res, fabs(r[k]));
    }
    info->iterations = it;
    info->residual = res;

    if (res <= tol) {
      st = MG_OK;
      break;
    }
    if (it == maxit) break;
    for (int c = 0; c < nu; c++) {
      int j = unk[c];
      if (mg_jacobian_fd_column(rhs, &ec, 0, nx, x, nx, f, j, &fo, f1, NULL, NULL)) {
        snprintf(msg, msgsz, "Newton: model evaluation failed in the Jacobian");
        st = MG_ERR_CALLBACK;
        goto done;
      }
      for (int k = 0; k < nu; k++) J[(size_t)c * nu + k] = f1[P.eq[unk[k]]] / rs[k];
    }
    for (int c = 0; c < nu; c++) {
      int zero = 1;
      for (int k = 0; k < nu && zero; k++) zero = J[(size_t)c * nu + k] == 0;
      if (!zero) continue;
      if (P.eq[unk[c]] == unk[c]) {
        /* a first-order state that no equation depends on (e.g. the gap
         * integral of a controller with Uis = 0) may drift at the
         * equilibrium; its own equation (dS = 0) is dropped, it keeps its value */
        P.drop[c] = 1;
        r[c] = 0;
        for (int j = 0; j < nu; j++) J[(size_t)j * nu + c] = 0;
      } else if (unk[c] < nd && fabs(r[c]) > tol) {
        /* loaded but unsupported (e.g. a body above inactive contacts): a
         * fictitious stiffness of its weight per mm moves it towards its
         * supports (modified Newton; the solution is unaffected) */
        J[(size_t)c * nu + c] = -MG_EQ_FICTITIOUS_K;
      }
    }
    /* column equilibration: the unknowns mix metres, radians, amperes and
     * observer states, whose columns differ by 15 orders of magnitude; the
     * least-squares solve of the scaled system keeps their directions */
    for (int c = 0; c < nu; c++) {
      double nrm = 0;
      for (int k = 0; k < nu; k++) nrm += J[(size_t)c * nu + k] * J[(size_t)c * nu + k];
      cs[c] = nrm > 0 ? 1 / sqrt(nrm) : 1;
      for (int k = 0; k < nu; k++) J[(size_t)c * nu + k] *= cs[c];
    }
    int rank = 0;
    int info_l = LAPACKE_dgelsd(LAPACK_COL_MAJOR, nu, nu, 1, J, nu, r, nu, sv, MG_EQ_RCOND, &rank);
    if (info_l) {
      st = MG_ERR_LAPACK;
      snprintf(msg, msgsz, "Newton: least-squares solve failed (%d)", info_l);
      goto done;
    }
    for (int k = 0; k < nu; k++) r[k] *= cs[k];
    /* at most MG_EQ_STEP_MAX (1 mm / 1 mrad) per iteration for the mechanical coordinates */
    double mx = 0;
    for (int k = 0; k < nu; k++)
      if (unk[k] < nd) mx = fmax(mx, fabs(r[k]));
    double sc = mx > MG_EQ_STEP_MAX ? MG_EQ_STEP_MAX / mx : 1;
    for (int k = 0; k < nu; k++) x[unk[k]] += sc * r[k];
  }
  if (st == MG_OK || mech) {
    memcpy(d->x, x, (size_t)nx * sizeof(double));
    mg_eval(m, d, o->t, d->x, d->xdot);
  }
  if (st != MG_OK && !msg[0])
    snprintf(msg, msgsz, "Newton did not converge in %d iterations (residual %.3g)", maxit,
             info->residual);
done:
  free(blk);
  return st;
}

static int integrate(const mgModel* m, mgData* d, mgEquilibriumInfo* info, char* msg,
                     size_t msgsz) {
  mgSimOptions o;
  mg_sim_options_default(m, &o);
  o.t0 = 0;
  o.t1 = MG_EQ_SETTLE_TIME;
  o.rate = 50;
  o.stop_kinetic = m->opt.stop_kinetic > 0 ? m->opt.stop_kinetic : MG_EQ_SETTLE_KINETIC;
  o.stop_min_time = 0.5;
  mgSimStats st;
  int r = mg_simulate(m, d, &o, NULL, NULL, &st, msg, msgsz);
  info->t_settle = d->t;
  info->kinetic = d->kinetic;
  if (r != MG_STOP_KINETIC) {
    if (r >= 0)
      snprintf(msg, msgsz, "integration at v = 0 did not settle in %.0f s (kinetic energy %.3g J)",
               o.t1, d->kinetic);
    return r < 0 ? r : MG_ERR_NOCONVERGE;
  }
  /* "set zero velocities" (seed 004 §29.9.1) */
  for (int i = m->z.ndof; i < 2 * m->z.ndof; i++) d->x[i] = 0;
  for (int p = 0; p < m->z.nmagpt; p++)
    if (m->pt_sensor[p] >= 0) d->x[m->pt_sensor[p] + 1] = 0;
  mg_eval(m, d, 0, d->x, d->xdot);
  msg[0] = 0;
  return MG_OK;
}

int mg_equilibrium_solve(const mgModel* m, mgData* d, const mgEquilibriumOptions* o,
                         mgEquilibriumInfo* info, char* msg, size_t msgsz) {
  memset(info, 0, sizeof(*info));
  msg[0] = 0;
  info->method = o->method;
  if (o->method == MG_EQ_NONE)
    return mg_eval(m, d, 0, d->x, d->xdot) < 0 ? MG_ERR_CALLBACK : MG_OK;
  if (o->method == MG_EQ_INTEGRATE) return integrate(m, d, info, msg, msgsz);
  if (m->z.nx == 0) return mg_eval(m, d, 0, d->x, d->xdot) < 0 ? MG_ERR_CALLBACK : MG_OK;
  double* x0 = malloc((size_t)m->z.nx * sizeof(double) + 1);
  if (!x0) return MG_ERR_MEMORY;
  memcpy(x0, d->x, (size_t)m->z.nx * sizeof(double));
  int r = newton(m, d, o, info, msg, msgsz);
  info->method = MG_EQ_NEWTON;
  if (r != MG_OK && o->method == MG_EQ_AUTO && o->problem == MG_EQP_FULL) {
    memcpy(d->x, x0, (size_t)m->z.nx * sizeof(double));
    info->method = MG_EQ_INTEGRATE;
    msg[0] = 0;
    r = integrate(m, d, info, msg, msgsz);
  }
  free(x0);
  return r;
}

int mg_equilibrium(const mgModel* m, mgData* d, int method, mgEquilibriumInfo* info, char* msg,
                   size_t msgsz) {
  mgEquilibriumOptions o;
  mg_equilibrium_options_default(&o);
  o.method = method;
  return mg_equilibrium_solve(m, d, &o, info, msg, msgsz);
}

/* scaled residual of the start (accelerations / g): the round-off floor of
 * long trains with stiff inter-bogie links is ~1e-10 */
#define MG_START_TOL 1e-8

int mg_start_equilibrium(const mgModel* m, mgData* d, double t0, char* msg, size_t msgsz) {
  mgEquilibriumOptions o;
  mg_equilibrium_options_default(&o);
  o.method = MG_EQ_NEWTON;
  o.t = t0;
  o.tol = MG_START_TOL;
  mgEquilibriumInfo info;
  d->static_guideway = 1;
  int r = mg_equilibrium_solve(m, d, &o, &info, msg, msgsz);
  d->static_guideway = 0;
  if (r == MG_OK) mg_eval(m, d, t0, d->x, d->xdot);
  return r;
}

double mg_sim_settle_time(const mgModel* m, double rate) {
  double T = m->opt.settle_time;
  if (!(T > 0) || !(rate > 0)) return 0;
  return ceil(T * rate - 1e-9) / rate;
}

int mg_linearize(const mgModel* m, mgData* d, double* A) {
  int n = m->z.nx;
  double* xs = malloc((size_t)n * sizeof(double) + 1);
  double* x0 = malloc((size_t)n * sizeof(double) + 1);
  double* w = malloc(mg_jacobian_fd_work_size(n) * sizeof(double) + 1);
  if (!xs || !x0 || !w) {
    free(xs);
    free(x0);
    free(w);
    return MG_ERR_MEMORY;
  }
  for (int i = 0; i < n; i++) xs[i] = MG_EQ_RATE_FLOOR;
  memcpy(x0, d->x, (size_t)n * sizeof(double));
  EvalCtx c = {m, d, 0};
  int r = mg_jacobian_fd(rhs, &c, 0, n, x0, xs, 0, A, w);
  mg_eval(m, d, 0, x0, d->xdot);
  free(xs);
  free(x0);
  free(w);
  return r;
}
