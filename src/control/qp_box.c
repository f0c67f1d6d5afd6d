/* Box-constrained dense convex QP by Bertsekas' projected Newton method (see
 * include/maglev/qp_box.h). */
#include "maglev/qp_box.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "control/ctrl_numerics.h"
#include "maglev/status.h"

void mg_qp_box_options_default(mgQpBoxOptions* opt) {
  if (!opt) return;
  opt->max_iter = 100;
  opt->tol = 1e-12;
  opt->eps_active = 1e-3;
  opt->armijo = 1e-4;
  opt->backtrack = 0.5;
  opt->max_backtrack = 60;
}

int mg_qp_box_create(int n, const mgQpBoxOptions* opt, mgQpBox** out) {
  if (!out) return MG_ERR_INPUT;
  *out = NULL;
  mgQpBoxOptions o;
  mg_qp_box_options_default(&o);
  if (opt) o = *opt;
  if (n < 1 || o.max_iter < 1 || !(o.tol > 0) || !(o.eps_active >= 0) || !(o.armijo > 0) ||
      !(o.armijo < 0.5) || !(o.backtrack > 0) || !(o.backtrack < 1) || o.max_backtrack < 1)
    return MG_ERR_INPUT;
  mgQpBox* qp = calloc(1, sizeof(*qp));
  if (!qp) return MG_ERR_MEMORY;
  size_t nn = (size_t)n * n;
  qp->n = n;
  qp->opt = o;
  qp->active = calloc((size_t)n, sizeof(int));
  qp->freeidx = calloc((size_t)n, sizeof(int));
  qp->lam = calloc((size_t)n, sizeof(double));
  qp->H = calloc(nn, sizeof(double));
  qp->Lh = calloc(nn, sizeof(double));
  qp->Hf = calloc(nn, sizeof(double));
  qp->grad = calloc((size_t)n, sizeof(double));
  qp->d = calloc((size_t)n, sizeof(double));
  qp->trial = calloc((size_t)n, sizeof(double));
  qp->tmp = calloc((size_t)n, sizeof(double));
  if (!qp->active || !qp->freeidx || !qp->lam || !qp->H || !qp->Lh || !qp->Hf || !qp->grad ||
      !qp->d || !qp->trial || !qp->tmp) {
    mg_qp_box_free(qp);
    return MG_ERR_MEMORY;
  }
  *out = qp;
  return MG_OK;
}

void mg_qp_box_free(mgQpBox* qp) {
  if (!qp) return;
  free(qp->active);
  free(qp->freeidx);
  free(qp->lam);
  free(qp->H);
  free(qp->Lh);
  free(qp->Hf);
  free(qp->grad);
  free(qp->d);
  free(qp->trial);
  free(qp->tmp);
  free(qp);
}

int mg_qp_box_set_hessian(mgQpBox* qp, const double* H, char* err, size_t errsz) {
  if (!qp || !H) return ctl_fail(err, errsz, MG_ERR_INPUT, "qp_box: NULL argument");
  int n = qp->n;
  qp->hset = 0;
  /* mirror the upper triangle */
  for (int j = 0; j < n; j++)
    for (int i = 0; i <= j; i++) {
      double v = H[i + (size_t)j * n];
      if (!isfinite(v))
        return ctl_fail(err, errsz, MG_ERR_NONFINITE, "qp_box: H(%d,%d) = %g", i, j, v);
      qp->H[i + (size_t)j * n] = qp->H[j + (size_t)i * n] = v;
    }
  ctl_copy((size_t)n * n, qp->H, qp->Lh);
  lapack_int info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'U', n, qp->Lh, n);
  if (info != 0)
    return ctl_fail(err, errsz, MG_ERR_SINGULAR,
                    "qp_box: H is not positive definite (dpotrf: leading minor %d)", (int)info);
  memset(qp->active, 0, sizeof(int) * (size_t)n);
  qp->hset = 1;
  return MG_OK;
}

static double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

/* grad = H u + g */
static void gradient(const mgQpBox* qp, const double* g, const double* u) {
  ctl_copy((size_t)qp->n, g, qp->grad);
  ctl_symv_upper(qp->n, 1.0, qp->H, u, 1.0, qp->grad);
}

/* x_F = -H_FF^-1 v_F for the nf indices in freeidx, written into x at those
 * indices: the full factor Lh when F is everything, else a new factor of the
 * gathered submatrix (dpotrf/dpotrs written out: ctrl_numerics.h). Returns
 * 0, or > 0 when H_FF is not positive definite. */
static int newton_free(mgQpBox* qp, int nf, const double* v, double* x) {
  int n = qp->n;
  const int* idx = qp->freeidx;
  double* r = qp->tmp;
  for (int k = 0; k < nf; k++) r[k] = -v[idx[k]];
  int info = 0;
  if (nf == n) {
    ctl_potrs_upper(n, qp->Lh, r);
  } else {
    for (int jj = 0; jj < nf; jj++)
      for (int ii = 0; ii <= jj; ii++)
        qp->Hf[ii + (size_t)jj * nf] = qp->H[idx[ii] + (size_t)idx[jj] * n];
    info = ctl_potrf_upper(nf, qp->Hf);
    if (info == 0) ctl_potrs_upper(nf, qp->Hf, r);
  }
  if (info != 0) return info;
  for (int k = 0; k < nf; k++) x[idx[k]] = r[k];
  return 0;
}

/* projected-gradient norm ||u - P[u - grad]||_inf */
static double proj_grad(const mgQpBox* qp, const double* lo, const double* hi, const double* u) {
  double w = 0;
  for (int i = 0; i < qp->n; i++) {
    double e = fabs(u[i] - clamp(u[i] - qp->grad[i], lo[i], hi[i]));
    if (e > w) w = e;
  }
  return w;
}

/* the active set, multipliers and objective of the final iterate u */
static void finish(mgQpBox* qp, const double* g, const double* lo, const double* hi,
                   const double* u, double w) {
  int na = 0;
  double f = 0;
  for (int i = 0; i < qp->n; i++) {
    int s = MG_QP_FREE;
    if (u[i] == lo[i])
      s = MG_QP_LOWER;
    else if (u[i] == hi[i])
      s = MG_QP_UPPER;
    qp->active[i] = s;
    na += s != MG_QP_FREE;
    qp->lam[i] = -qp->grad[i];
    f += 0.5 * u[i] * (qp->grad[i] + g[i]); /* 1/2 u'Hu + g'u = 1/2 u'(grad + g) */
  }
  qp->nactive = na;
  qp->kkt = w;
  qp->f = f;
}

int mg_qp_box_solve(mgQpBox* qp, const double* g, const double* lo, const double* hi, int warm,
                    double* u) {
  if (!qp || !qp->hset || !g || !lo || !hi || !u) return MG_ERR_INPUT;
  int n = qp->n;
  const mgQpBoxOptions* o = &qp->opt;
  double gnorm = 0;
  for (int i = 0; i < n; i++) {
    if (isnan(lo[i]) || isnan(hi[i]) || lo[i] > hi[i] || lo[i] == INFINITY || hi[i] == -INFINITY)
      return MG_ERR_INPUT;
    if (!isfinite(g[i])) return MG_ERR_NONFINITE;
    if (fabs(g[i]) > gnorm) gnorm = fabs(g[i]);
  }
  qp->iter = 0;

  /* start: the minimiser on the face of the guessed active set (free
   * variables from 0 by one Newton step), projected onto the box */
  int nf = 0;
  for (int i = 0; i < n; i++) {
    int s = warm ? qp->active[i] : MG_QP_FREE;
    if (s == MG_QP_LOWER && isfinite(lo[i]))
      u[i] = lo[i];
    else if (s == MG_QP_UPPER && isfinite(hi[i]))
      u[i] = hi[i];
    else {
      u[i] = 0.0;
      qp->freeidx[nf++] = i;
    }
  }
  if (nf > 0) {
    if (nf < n) gradient(qp, g, u);
    if (newton_free(qp, nf, nf < n ? qp->grad : g, u) != 0) return MG_ERR_SINGULAR;
    qp->iter = 1;
  }
  for (int i = 0; i < n; i++) u[i] = clamp(u[i], lo[i], hi[i]);

  int* held = qp->active; /* reused as a mark during the iterations */
  for (;;) {
    gradient(qp, g, u);
    double w = proj_grad(qp, lo, hi, u), hunorm = 0;
    for (int i = 0; i < n; i++)
      if (fabs(qp->grad[i] - g[i]) > hunorm) hunorm = fabs(qp->grad[i] - g[i]);
    if (w <= o->tol * (hunorm > gnorm ? hunorm : gnorm)) {
      finish(qp, g, lo, hi, u, w);
      return MG_OK;
    }
    if (qp->iter >= o->max_iter) {
      finish(qp, g, lo, hi, u, w);
      return MG_ERR_NOCONVERGE;
    }
    /* Bertsekas (1982) eq. (32): hold the variables within eps of a bound
     * whose gradient points out of the box, with a diagonally scaled
     * gradient step; Newton on the others */
    nf = 0;
    for (int i = 0; i < n; i++) {
      double width = hi[i] - lo[i];
      double e = isfinite(width) && o->eps_active * width < w ? o->eps_active * width : w;
      double gi = qp->grad[i];
      held[i] = (u[i] <= lo[i] + e && gi > 0) || (u[i] >= hi[i] - e && gi < 0);
      if (held[i])
        qp->d[i] = -gi / qp->H[i + (size_t)i * n];
      else
        qp->freeidx[nf++] = i;
    }
    if (nf > 0 && newton_free(qp, nf, qp->grad, qp->d) != 0) {
      finish(qp, g, lo, hi, u, w);
      return MG_ERR_SINGULAR;
    }
    qp->iter++;

    /* Armijo rule along the projection arc u(a) = P[u + a d], Bertsekas
     * (1982) eq. (34): f(u) - f(u(a)) >= sigma (a sum_free -grad_i d_i +
     * sum_held grad_i (u_i - u_i(a))) */
    double a = 1.0;
    int accepted = 0;
    double* delta = qp->tmp;
    double* Hdelta = qp->lam; /* scratch until finish() */
    for (int bt = 0; bt <= o->max_backtrack && !accepted; bt++, a *= o->backtrack) {
      double pred = 0, lin = 0;
      for (int i = 0; i < n; i++) {
        qp->trial[i] = clamp(u[i] + a * qp->d[i], lo[i], hi[i]);
        delta[i] = qp->trial[i] - u[i];
        pred += held[i] ? -qp->grad[i] * delta[i] : -a * qp->grad[i] * qp->d[i];
        lin += qp->grad[i] * delta[i];
      }
      /* f(u + delta) - f(u) = grad'delta + 1/2 delta'H delta */
      ctl_symv_upper(n, 1.0, qp->H, delta, 0.0, Hdelta);
      double df = lin + 0.5 * ctl_dot(n, delta, Hdelta);
      if (-df >= o->armijo * pred && pred > 0) accepted = 1;
    }
    if (!accepted) {
      finish(qp, g, lo, hi, u, w);
      return MG_ERR_NOCONVERGE;
    }
    ctl_copy((size_t)n, qp->trial, u);
  }
}
