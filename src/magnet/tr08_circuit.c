/* Coarse TR08 magnet model (one force per coil group, "half magnet") and the
 * electrical equations shared with the fine model.
 *
 * Reduced circuit (docs/tr08-parameters.md §6): with equal gaps
 * and currents the fine network has the antisymmetric pole pattern
 * u(pole k+1) = -u(pole k), so the segment midpoints of yoke, stator and the
 * leakage paths are at potential 0. One pole pitch then is a three-node cell
 * (a pole tip, b stator, c yoke; ground = the midpoints):
 *   core    c -> a    iron (w_core l_core, h_core), MMF N I
 *   gap     a -> b    air, face w_pole l_core, edge length = the group's mean
 *   leak    a -> 0    4 P_leak       (two paths of drop 2a)
 *   stator  b -> 0    iron (2 h_stator l_stator, tau/2)   (two half segments)
 *   yoke    c -> 0    iron (2 h_yoke l_core, tau/2)
 * and a group's force, flux linkage, inductance and co-energy are the cell's
 * times the group's equivalent full poles n_g (face area / full face). The
 * end half poles have the same cell (half of everything), except for their
 * extra outer-face fringing, which the mean edge length carries. The cells of
 * the groups are independent: the coarse model has no mutual inductance. */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/status.h"
#include "tr08_internal.h"

#define MG_TR08_COARSE_MAXG 8 /* groups of the built-in cell path (more: the network) */

struct mgTr08Coarse {
  mgTr08MagnetParams p;
  int group[64];
  mgBHCurve bh[2];
  mgRelNet net;                      /* the cells as one network (LAPACK path) */
  mgTr08Cell cell[MG_TR08_COARSE_MAXG]; /* the cells one by one (built-in path) */
  double *neq, *R, *Ge, *L, *dpsi, *work, *force, *f1, *s1, *I1; /* ng or ng^2 each */
  double* mem;
};

int mg_tr08_electrical(int ng, int ns, const double* R, const double* Ge, const double* Im,
                       const double* U, const double* L, const double* dpsi_ds, const double* sdot,
                       double* dIm, double* Ic, double* work) {
  for (int g = 0; g < ng; g++) {
    double psidot = (U[g] - R[g] * Im[g]) / (1 + R[g] * Ge[g]);
    if (Ic) Ic[g] = Im[g] + Ge[g] * psidot;
    double rhs = psidot;
    for (int m = 0; m < ns; m++) rhs -= dpsi_ds[g + (size_t)m * ng] * sdot[m];
    dIm[g] = rhs;
  }
  int diag = 1; /* the coarse model: no mutual inductance */
  for (int j = 0; j < ng && diag; j++)
    for (int i = 0; i < ng; i++)
      if (i != j && L[i + j * ng] != 0) diag = 0;
  if (diag) {
    for (int g = 0; g < ng; g++) {
      if (!(L[g + g * ng] > 0)) return MG_ERR_LAPACK;
      dIm[g] /= L[g + g * ng];
    }
    return MG_OK;
  }
  if (ng > 4) { /* beyond the TR08 magnets: LAPACK */
    memcpy(work, L, (size_t)ng * ng * sizeof(double));
    lapack_int info = LAPACKE_dposv_work(LAPACK_COL_MAJOR, 'U', ng, 1, work, ng, dIm, ng);
    return info == 0 ? MG_OK : MG_ERR_LAPACK;
  }
  /* ng <= 4 (2 or 3 groups): L = U^T U and the two triangular solves
   * written out (dposv's algorithm, C = U; its per-call overhead is several
   * times the arithmetic for these sizes) */
  double* C = work; /* U of L = U^T U */
  for (int j = 0; j < ng; j++) {
    for (int i = 0; i <= j; i++) {
      double a = L[i + j * ng];
      for (int k = 0; k < i; k++) a -= C[k + i * ng] * C[k + j * ng];
      if (i < j) {
        C[i + j * ng] = a / C[i + i * ng];
      } else {
        if (!(a > 0)) return MG_ERR_LAPACK;
        C[j + j * ng] = sqrt(a);
      }
    }
  }
  for (int i = 0; i < ng; i++) { /* U^T y = b */
    double a = dIm[i];
    for (int k = 0; k < i; k++) a -= C[k + i * ng] * dIm[k];
    dIm[i] = a / C[i + i * ng];
  }
  for (int i = ng - 1; i >= 0; i--) { /* U x = y */
    double a = dIm[i];
    for (int k = i + 1; k < ng; k++) a -= C[i + k * ng] * dIm[k];
    dIm[i] = a / C[i + i * ng];
  }
  return MG_OK;
}

void mg_tr08_coarse_free(mgTr08Coarse* c) {
  if (!c) return;
  mg_relnet_free(&c->net);
  free(c->mem);
  free(c);
}

int mg_tr08_coarse_create(const mgTr08MagnetParams* p, mgTr08Coarse** out, char* err,
                          size_t errsz) {
  *out = NULL;
  int st = mg_tr08_magnet_validate(p, err, errsz);
  if (st != MG_OK) return st;
  mgTr08Coarse* c = calloc(1, sizeof(*c));
  if (!c) return MG_ERR_MEMORY;
  c->p = *p;
  memcpy(c->group, p->group, (size_t)p->npole * sizeof(int));
  c->p.group = c->group;
  int ng = p->ngroup;
  size_t nbh = mg_bh_size(p->iron.n) + mg_bh_size(p->stator.n);
  size_t nd = 7 * (size_t)ng + 3 * (size_t)ng * ng;
  c->mem = calloc(nbh + nd, sizeof(double));
  if (!c->mem) {
    free(c);
    return MG_ERR_MEMORY;
  }
  if ((st = mg_tr08_bh_pair(p, c->bh, c->mem, err, errsz)) != MG_OK) {
    mg_tr08_coarse_free(c);
    return st;
  }
  double* d = c->mem + nbh;
  c->neq = d;
  c->R = d + ng;
  c->Ge = d + 2 * ng;
  c->force = d + 3 * ng;
  c->f1 = d + 4 * ng;
  c->s1 = d + 5 * ng;
  c->I1 = d + 6 * ng;
  c->L = d + 7 * ng;
  c->dpsi = c->L + (size_t)ng * ng;
  c->work = c->dpsi + (size_t)ng * ng;
  for (int g = 0; g < ng; g++) {
    c->neq[g] = mg_tr08_group_poles(p, g);
    c->R[g] = mg_tr08_group_resistance(p, g);
  }

  mgRelNet* n = &c->net;
  if ((st = mg_relnet_alloc(n, 3 * ng, 5 * ng, ng, ng)) != MG_OK) {
    mg_tr08_coarse_free(c);
    return st;
  }
  n->mu0 = p->mu0;
  n->hf = p->h_fringe;
  n->slot_pitch = p->slot_pitch;
  n->slot_width = p->slot_width;
  n->bh[0] = &c->bh[0];
  n->bh[1] = &c->bh[1];
  n->tol = p->newton_tol;
  n->maxit = p->newton_maxit;
  n->builtin = p->band_solver == MG_TR08_BUILTIN;
  double pleak = p->h_leak > 0 ? p->mu0 * p->l_core * p->h_leak / (p->tau - p->w_core) : 0;
  for (int g = 0; g < ng; g++) {
    int a = 3 * g, bn = a + 1, cn = a + 2, b = 5 * g;
    double edge = 0;
    for (int k = 0; k < p->npole; k++)
      if (p->group[k] == g) edge += mg_tr08_pole_edge(p, k);
    /* core */
    n->bi[b] = cn;
    n->bj[b] = a;
    n->type[b] = MG_BR_IRON;
    n->mat[b] = 0;
    n->A[b] = p->w_core * p->l_core;
    n->len[b] = p->h_core;
    n->src[b] = g;
    n->turns[b] = p->turns;
    /* gap: the group's permeance per equivalent pole */
    n->bi[b + 1] = a;
    n->bj[b + 1] = bn;
    n->type[b + 1] = MG_BR_GAP;
    n->A[b + 1] = p->w_pole * p->l_core;
    n->Le[b + 1] = edge / c->neq[g];
    n->gap[b + 1] = g;
    /* leakage */
    n->bi[b + 2] = a;
    n->bj[b + 2] = -1;
    n->type[b + 2] = MG_BR_CONST;
    n->P[b + 2] = 4 * pleak;
    /* stator and yoke half segments, doubled */
    n->bi[b + 3] = bn;
    n->bj[b + 3] = -1;
    n->type[b + 3] = MG_BR_IRON;
    n->mat[b + 3] = 1;
    n->A[b + 3] = 2 * p->h_stator * p->l_stator;
    n->len[b + 3] = 0.5 * p->tau;
    n->bi[b + 4] = cn;
    n->bj[b + 4] = -1;
    n->type[b + 4] = MG_BR_IRON;
    n->mat[b + 4] = 0;
    n->A[b + 4] = 2 * p->h_yoke * p->l_core;
    n->len[b + 4] = 0.5 * p->tau;
  }
  mg_relnet_finish(n);
  if (n->builtin && ng > MG_TR08_COARSE_MAXG) n->builtin = 0;
  if (n->builtin)
    for (int g = 0; g < ng; g++) mg_tr08_cell_init(&c->cell[g], p, c->bh, n->Le[5 * g + 1]);

  if (p->T_eddy > 0) {
    for (int g = 0; g < ng; g++) {
      c->I1[g] = p->I_ref;
      c->s1[g] = p->s_ref;
    }
    mgTr08Result r = {.force = c->f1, .L = c->L};
    if ((st = mg_tr08_coarse_static(c, c->I1, c->s1, &r)) != MG_OK) {
      snprintf(err, errsz, "tr08 coarse: reference point solve failed (%d)", st);
      mg_tr08_coarse_free(c);
      return st < 0 ? st : MG_ERR_INPUT;
    }
    for (int g = 0; g < ng; g++) c->Ge[g] = p->T_eddy / c->L[g + g * ng];
  }
  *out = c;
  return MG_OK;
}

const double* mg_tr08_coarse_eddy_conductance(const mgTr08Coarse* c) { return c->Ge; }

/* mg_tr08_coarse_static by the cells one by one */
static int cells_static(mgTr08Coarse* c, const double* cur, const double* s, mgTr08Result* r) {
  int ng = c->p.ngroup, st = MG_OK;
  for (int g = 0; g < ng; g++)
    if (!(s[g] > 0)) return 1;
  r->iterations = 0;
  for (int g = 0; g < ng && st == MG_OK; g++) {
    st = mg_tr08_cell_solve(&c->cell[g], &c->net, cur[g], s[g]);
    if (c->cell[g].iterations > r->iterations) r->iterations = c->cell[g].iterations;
  }
  if (st != MG_OK) {
    if (st < 0)
      for (int g = 0; g < ng; g++) mg_tr08_cell_reset(&c->cell[g]);
    return st;
  }
  double E = 0;
  for (int g = 0; g < ng; g++) {
    const mgTr08Cell* q = &c->cell[g];
    r->force[g] = -c->neq[g] * 0.5 * q->dPg * q->F[1] * q->F[1];
    E += c->neq[g] * (q->w[0] + q->w[1] + q->w[2] + q->w[3] + q->w[4]);
    if (r->psi) r->psi[g] = c->neq[g] * q->turns * q->phi[0];
  }
  r->coenergy = E;
  if (r->L || r->dpsi_ds) {
    double* L = r->L ? r->L : c->L;
    for (int k = 0; k < ng * ng; k++) {
      L[k] = 0;
      if (r->dpsi_ds) r->dpsi_ds[k] = 0;
    }
    for (int g = 0; g < ng; g++) {
      double Lg, dg;
      if ((st = mg_tr08_cell_sens(&c->cell[g], &Lg, &dg)) != MG_OK) return st;
      L[g + g * ng] = c->neq[g] * Lg;
      if (r->dpsi_ds) r->dpsi_ds[g + g * ng] = c->neq[g] * dg;
    }
  }
  return MG_OK;
}

int mg_tr08_coarse_static(mgTr08Coarse* c, const double* cur, const double* s, mgTr08Result* r) {
  mgRelNet* n = &c->net;
  if (n->builtin) return cells_static(c, cur, s, r);
  int st = mg_relnet_solve(n, cur, s);
  if (st != MG_OK) {
    if (st < 0) {
      memset(n->u, 0, (size_t)n->nn * sizeof(double));
      n->cold = 1;
      n->abvalid = 0;
    }
    return st;
  }
  int ng = c->p.ngroup;
  r->iterations = n->iterations;
  for (int g = 0; g < ng; g++) r->force[g] = 0;
  mg_relnet_forces(n, 1.0, r->force);
  double E = 0;
  for (int g = 0; g < ng; g++) {
    r->force[g] *= c->neq[g];
    double e = 0;
    for (int b = 5 * g; b < 5 * g + 5; b++) e += n->w[b];
    E += c->neq[g] * e;
  }
  r->coenergy = E;
  if (r->psi) {
    mg_relnet_psi(n, 1.0, r->psi);
    for (int g = 0; g < ng; g++) r->psi[g] *= c->neq[g];
  }
  if (r->L || r->dpsi_ds) {
    if ((st = mg_relnet_sens(n)) != MG_OK) return st;
    double* L = r->L ? r->L : c->L;
    mg_relnet_inductance(n, 1.0, L, r->dpsi_ds);
    for (int g = 0; g < ng; g++)
      for (int h = 0; h < ng; h++) {
        L[g + h * ng] *= c->neq[g];
        if (r->dpsi_ds) r->dpsi_ds[g + h * ng] *= c->neq[g];
      }
  }
  return MG_OK;
}

int mg_tr08_coarse_deriv(mgTr08Coarse* c, const double* Im, const double* U, const double* s,
                         const double* sdot, double* dIm, double* Ic, double* force) {
  mgTr08Result r = {.force = force ? force : c->force, .L = c->L, .dpsi_ds = c->dpsi};
  int st = mg_tr08_coarse_static(c, Im, s, &r);
  if (st != MG_OK) return st;
  int ng = c->p.ngroup;
  return mg_tr08_electrical(ng, ng, c->R, c->Ge, Im, U, c->L, c->dpsi, sdot, dIm, Ic, c->work);
}

int mg_tr08_coarse_current(mgTr08Coarse* c, int g, double F, double s, double* current) {
  int ng = c->p.ngroup;
  if (!(F > 0) || !(s > 0) || g < 0 || g >= ng) return MG_ERR_INPUT;
  /* start: ideal iron, main gap only */
  double P, dP;
  mg_relnet_gap_perm(&c->net, c->p.w_pole * c->p.l_core, 0, s, &P, &dP);
  double x = sqrt(2 * F / (-dP * c->neq[g])) / c->p.turns, lo = 0, hi = INFINITY;
  for (int g2 = 0; g2 < ng; g2++) c->s1[g2] = s;
  for (int it = 0; it < 60; it++) {
    for (int g2 = 0; g2 < ng; g2++) c->I1[g2] = x;
    mgTr08Result r = {.force = c->f1, .dpsi_ds = c->dpsi, .L = c->L};
    int st = mg_tr08_coarse_static(c, c->I1, c->s1, &r);
    if (st != MG_OK) return st < 0 ? st : MG_ERR_NOCONVERGE;
    double f = c->f1[g] - F, dfdI = -c->dpsi[g + g * ng];
    if (f > 0)
      hi = x;
    else
      lo = x;
    double xn = x - f / dfdI;
    if (!(xn > lo && xn < hi)) xn = isfinite(hi) ? 0.5 * (lo + hi) : 2 * x;
    if (fabs(f) <= 1e-11 * F || fabs(xn - x) <= 1e-14 * x) {
      *current = x;
      return MG_OK;
    }
    x = xn;
  }
  return MG_ERR_NOCONVERGE;
}
