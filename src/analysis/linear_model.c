/* Equilibrium and linearisation of a compiled model (seed 004 §29.9). */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/linear.h"
#include "maglev/linear_model.h"
#include "maglev/sim.h"
#include "maglev/status.h"

typedef struct {
  const mgModel* m;
  mgData* d;
} EvalCtx;

static int rhs(double t, const double* x, double* xdot, void* ctx) {
  EvalCtx* c = ctx;
  return mg_eval(c->m, c->d, t, x, xdot);
}

/* velocity-type states (fixed to zero at equilibrium): 1, else 0; for the
 * others eq[i] is the index of the derivative that must vanish */
static void classify(const mgModel* m, unsigned char* isvel, int* eq) {
  int nd = m->ndof, nx = m->nx;
  memset(isvel, 0, (size_t)nx);
  for (int i = 0; i < nx; i++) eq[i] = i;
  for (int i = 0; i < nd; i++) {
    isvel[nd + i] = 1;
    eq[i] = nd + i; /* positions: accelerations vanish */
  }
  for (int p = 0; p < m->nmagpt; p++) {
    int s = m->pt_sensor[p];
    if (s < 0) continue;
    isvel[s + 1] = 1;
    eq[s] = s + 1;
  }
}

static int newton(const mgModel* m, mgData* d, int maxit, double tol, mgEquilibriumInfo* info,
                  char* msg, size_t msgsz) {
  int nx = m->nx;
  unsigned char* isvel = malloc((size_t)nx + 1);
  int* eq = malloc(((size_t)nx + 1) * sizeof(int));
  int* unk = malloc(((size_t)nx + 1) * sizeof(int));
  double* x = malloc(((size_t)nx + 1) * sizeof(double));
  double* f = malloc(((size_t)nx + 1) * sizeof(double));
  double* f1 = malloc(((size_t)nx + 1) * sizeof(double));
  double* J = malloc(((size_t)nx * nx + 1) * sizeof(double));
  double* r = malloc(((size_t)nx + 1) * sizeof(double));
  double* sv = malloc(((size_t)nx + 1) * sizeof(double));
  double* rs = malloc(((size_t)nx + 1) * sizeof(double));
  unsigned char* drop = calloc((size_t)nx + 1, 1);
  int st = MG_ERR_NOCONVERGE;
  if (!isvel || !eq || !unk || !x || !f || !f1 || !J || !r || !sv || !rs || !drop) {
    st = MG_ERR_MEMORY;
    goto done;
  }
  classify(m, isvel, eq);
  int nu = 0;
  for (int i = 0; i < nx; i++)
    if (!isvel[i]) unk[nu++] = i;
  memcpy(x, d->x, (size_t)nx * sizeof(double));
  for (int i = 0; i < nx; i++)
    if (isvel[i]) x[i] = 0;
  double g = m->spec->scenario.gravity > 0 ? m->spec->scenario.gravity : 1;
  for (int it = 0; it <= maxit; it++) {
    if (mg_eval(m, d, 0, x, f)) {
      snprintf(msg, msgsz, "Newton: model evaluation failed at iteration %d", it);
      st = MG_ERR_CALLBACK;
      goto done;
    }
    /* residual scaled per equation: accelerations by g, first-order states by
     * (|x| + 1e-3) per second */
    double res = 0;
    for (int k = 0; k < nu; k++) {
      int i = unk[k], e = eq[i];
      rs[k] = e != i ? g : fabs(x[i]) + 1e-3;
      r[k] = drop[k] ? 0 : -f[e] / rs[k];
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
      double xj = x[j], h = 1e-7 * fmax(fabs(xj), 1e-3);
      x[j] = xj + h;
      int rr = mg_eval(m, d, 0, x, f1);
      x[j] = xj;
      if (rr) {
        snprintf(msg, msgsz, "Newton: model evaluation failed in the Jacobian");
        st = MG_ERR_CALLBACK;
        goto done;
      }
      for (int k = 0; k < nu; k++) {
        int e = eq[unk[k]];
        J[(size_t)c * nu + k] = (f1[e] - f[e]) / h / rs[k];
      }
    }
    /* a first-order state that no equation depends on (zero column: e.g. the
     * gap integral of a controller with Uis = 0) may drift at the
     * equilibrium; its own equation (dS = 0) is dropped, it keeps its value */
    for (int c = 0; c < nu; c++) {
      if (eq[unk[c]] != unk[c]) continue;
      int zero = 1;
      for (int k = 0; k < nu && zero; k++) zero = J[(size_t)c * nu + k] == 0;
      if (!zero) continue;
      drop[c] = 1;
      r[c] = 0;
      for (int j = 0; j < nu; j++) J[(size_t)j * nu + c] = 0;
    }
    int rank = 0;
    int info_l = LAPACKE_dgelsd(LAPACK_COL_MAJOR, nu, nu, 1, J, nu, r, nu, sv, 1e-12, &rank);
    if (info_l) {
      st = MG_ERR_LAPACK;
      snprintf(msg, msgsz, "Newton: least-squares solve failed (%d)", info_l);
      goto done;
    }
    /* at most 1 mm / 1 mrad per iteration for the mechanical coordinates */
    double mx = 0;
    for (int k = 0; k < nu; k++)
      if (unk[k] < m->ndof) mx = fmax(mx, fabs(r[k]));
    double sc = mx > 1e-3 ? 1e-3 / mx : 1;
    for (int k = 0; k < nu; k++) x[unk[k]] += sc * r[k];
  }
  if (st == MG_OK) {
    memcpy(d->x, x, (size_t)nx * sizeof(double));
    mg_eval(m, d, 0, d->x, d->xdot);
  } else if (!msg[0]) {
    snprintf(msg, msgsz, "Newton did not converge in %d iterations (residual %.3g)", maxit,
             info->residual);
  }
done:
  free(isvel);
  free(eq);
  free(unk);
  free(x);
  free(f);
  free(f1);
  free(J);
  free(r);
  free(sv);
  free(rs);
  free(drop);
  return st;
}

static int integrate(const mgModel* m, mgData* d, mgEquilibriumInfo* info, char* msg,
                     size_t msgsz) {
  mgSimOptions o = mg_sim_options_default(m);
  o.t0 = 0;
  o.t1 = 200;
  o.rate = 50;
  o.stop_kinetic = m->spec->scenario.stop_kinetic > 0 ? m->spec->scenario.stop_kinetic : 1e-6;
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
  for (int i = m->ndof; i < 2 * m->ndof; i++) d->x[i] = 0;
  for (int p = 0; p < m->nmagpt; p++)
    if (m->pt_sensor[p] >= 0) d->x[m->pt_sensor[p] + 1] = 0;
  mg_eval(m, d, 0, d->x, d->xdot);
  msg[0] = 0;
  return MG_OK;
}

int mg_equilibrium(const mgModel* m, mgData* d, int method, mgEquilibriumInfo* info, char* msg,
                   size_t msgsz) {
  memset(info, 0, sizeof(*info));
  msg[0] = 0;
  info->method = method;
  if (method == MG_EQ_NONE) return mg_eval(m, d, 0, d->x, d->xdot) < 0 ? MG_ERR_CALLBACK : MG_OK;
  if (method == MG_EQ_INTEGRATE) return integrate(m, d, info, msg, msgsz);
  double* x0 = malloc((size_t)m->nx * sizeof(double) + 1);
  if (!x0) return MG_ERR_MEMORY;
  memcpy(x0, d->x, (size_t)m->nx * sizeof(double));
  int r = newton(m, d, 100, 1e-10, info, msg, msgsz);
  info->method = MG_EQ_NEWTON;
  if (r != MG_OK && method == MG_EQ_AUTO) {
    memcpy(d->x, x0, (size_t)m->nx * sizeof(double));
    info->method = MG_EQ_INTEGRATE;
    msg[0] = 0;
    r = integrate(m, d, info, msg, msgsz);
  }
  free(x0);
  return r;
}

int mg_linearize(const mgModel* m, mgData* d, double* A) {
  int n = m->nx;
  double* xs = malloc((size_t)n * sizeof(double) + 1);
  double* x0 = malloc((size_t)n * sizeof(double) + 1);
  double* w = malloc(mg_jacobian_fd_work_size(n) * sizeof(double) + 1);
  if (!xs || !x0 || !w) {
    free(xs);
    free(x0);
    free(w);
    return MG_ERR_MEMORY;
  }
  for (int i = 0; i < n; i++) xs[i] = 1e-3;
  memcpy(x0, d->x, (size_t)n * sizeof(double));
  EvalCtx c = {m, d};
  int r = mg_jacobian_fd(rhs, &c, 0, n, x0, xs, 0, A, w);
  mg_eval(m, d, 0, x0, d->xdot);
  free(xs);
  free(x0);
  free(w);
  return r;
}
