/* Precise integration of a linear time-invariant vehicle (vehint_pim.h). */
#include "solver/vehint_pim.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/jacobian.h"
#include "maglev/pim.h"
#include "maglev/status.h"

/* the difference step of the linearisation (the model is linear: exact up
 * to rounding) and the round-off dropped from the constant term so that
 * identical cars share one exponential */
#define MG_PIM_FD_STEP 1e-3
#define MG_PIM_CONST_DROP 1e-9
#define MG_PIM_SAME_REL 1e-12

/* one independent block of a linear time-invariant vehicle model */
typedef struct PimBlock {
  int n, nu;          /* states; inputs including the constant */
  double* base;       /* (n) Phi dx_n + G0 u0 of the step in progress */
  double* u0;         /* (nu) the block's inputs at t_n */
  int* xs;            /* (n) state indices */
  int* us;            /* (nu - 1) input indices (the last input is the constant 1) */
  mgPim* pim;         /* exponential (shared between identical blocks) */
  int owner;          /* 1: this block frees pim */
} PimBlock;

/* blocks sharing one exponential, advanced together (mg_pim_*_multi) */
typedef struct PimGroup {
  const mgPim* pim;
  int k;              /* blocks */
  int* blk;           /* (k) their indices */
  double *X, *U0, *Bs, *dU, *Xn; /* (n x k), (nu x k), (n x k), (nu x k), (n x k) */
} PimGroup;

struct mgPimVehicle {
  int nx, nu;
  int nblk, ndistinct;
  PimBlock* blk;
  int ngrp;
  PimGroup* grp;
  double* xlin;       /* linearisation point */
  double *bx, *bu0, *bu1, *bxn, *bwork;
};

static int make_groups(mgPimVehicle* p);

int mg_pimveh_check(const mgModel* m, char* msg, size_t msgsz) {
  for (int u = 0; u < m->z.nmag; u++) {
    const mgMagnetUnit* mu = &m->mag_unit[u];
    const mgControllerType* ct = m->mag_ctrl[u].type;
    if (!mu->type->is_lti) {
      snprintf(msg, msgsz,
               "solver.vehicle_integrator: pim needs a linear time-invariant vehicle; magnet '%s' "
               "uses the nonlinear model '%s' (use cvode)",
               m->mag_name[u], mu->type->name);
      return MG_ERR_INPUT;
    }
    if (m->mag_ndisc[u]) {
      snprintf(msg, msgsz,
               "solver.vehicle_integrator: pim needs a continuous vehicle; magnet '%s' has the "
               "sampled controller '%s' (use cvode)",
               m->mag_name[u], ct->name);
      return MG_ERR_INPUT;
    }
    if (ct && !ct->is_lti) {
      snprintf(msg, msgsz,
               "solver.vehicle_integrator: pim needs a linear time-invariant vehicle; magnet '%s' "
               "uses the nonlinear controller '%s' (use cvode)",
               m->mag_name[u], ct->name);
      return MG_ERR_INPUT;
    }
  }
  for (int b = 0; b < m->z.nbody; b++)
    if (m->body_exact[b]) {
      snprintf(msg, msgsz,
               "solver.vehicle_integrator: pim needs a linear vehicle; body '%s' has exact "
               "rotations (use cvode)",
               m->body_name[b]);
      return MG_ERR_INPUT;
    }
  for (int c = 0; c < m->z.ncontact; c++)
    if (m->contact_enabled[c]) {
      snprintf(msg, msgsz,
               "solver.vehicle_integrator: pim needs a linear vehicle; contact '%s' is "
               "unilateral (disable it or use cvode)",
               m->contact_name[c]);
      return MG_ERR_INPUT;
    }
  for (int v = 0; v < m->z.nvehicle; v++)
    if (m->veh_speed_mode[v] == MG_SPEED_PROFILE || m->veh_speed_mode[v] == MG_SPEED_FREE) {
      snprintf(msg, msgsz, "solver.vehicle_integrator: pim needs constant vehicle speeds");
      return MG_ERR_INPUT;
    }
  return MG_OK;
}

void mg_pimveh_free(mgPimVehicle* p) {
  if (!p) return;
  for (int b = 0; b < p->nblk; b++) {
    if (p->blk[b].owner) mg_pim_free(p->blk[b].pim);
    free(p->blk[b].xs);
    free(p->blk[b].us);
    free(p->blk[b].base);
    free(p->blk[b].u0);
  }
  for (int g = 0; p->grp && g < p->ngrp; g++) {
    free(p->grp[g].blk);
    free(p->grp[g].X);
  }
  free(p->grp);
  free(p->blk);
  free(p->xlin);
  free(p->bx);
  free(p->bu0);
  free(p->bu1);
  free(p->bxn);
  free(p->bwork);
  free(p);
}

void mg_pimveh_blocks(const mgPimVehicle* p, int* nblock, int* ndistinct) {
  *nblock = p->nblk;
  *ndistinct = p->ndistinct;
}

/* the model at t = 0 as a function of the state (inputs u) or of the inputs
 * (state xlin) */
typedef struct {
  const mgModel* m;
  mgData* d;
  const double* x;
  const double* u;
} LinCtx;

static int f_of_x(double t, const double* x, double* out, void* ctx) {
  LinCtx* c = ctx;
  mgGuideway gw = {NULL, NULL, NULL, c->u};
  return mg_forward(c->m, c->d, &gw, t, x, out);
}

static int f_of_u(double t, const double* u, double* out, void* ctx) {
  LinCtx* c = ctx;
  mgGuideway gw = {NULL, NULL, NULL, u};
  return mg_forward(c->m, c->d, &gw, t, c->x, out);
}

static int find(int* par, int i) {
  while (par[i] != i) i = par[i] = par[par[i]];
  return i;
}

/* independent blocks: connected components of the coupling graph of A; the
 * inputs each block uses */
static int make_blocks(mgPimVehicle* p, const double* A, const double* B, int* par, int* bid,
                       int* maxn, int* maxu) {
  int n = p->nx, nu = p->nu;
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
  if (!p->blk) return MG_ERR_MEMORY;
  p->nblk = nb;
  *maxn = *maxu = 0;
  for (int b = 0; b < nb; b++) {
    PimBlock* bk = &p->blk[b];
    for (int i = 0; i < n; i++)
      if (bid[find(par, i)] == b) bk->n++;
    bk->xs = malloc((size_t)bk->n * sizeof(int));
    bk->us = malloc(((size_t)nu + 1) * sizeof(int));
    bk->base = malloc((size_t)bk->n * sizeof(double) + 1);
    bk->u0 = malloc(((size_t)nu + 1) * sizeof(double));
    if (!bk->xs || !bk->us || !bk->base || !bk->u0) return MG_ERR_MEMORY;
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
    if (bk->n > *maxn) *maxn = bk->n;
    if (bk->nu > *maxu) *maxu = bk->nu;
  }
  return MG_OK;
}

/* exponentials, shared between identical blocks (identical cars) */
static int make_exponentials(mgPimVehicle* p, const double* A, const double* B, const double* c,
                             double dt, int maxn, int maxu, char* msg, size_t msgsz) {
  int n = p->nx, nb = p->nblk, st = MG_OK;
  double* Ab = malloc((size_t)maxn * maxn * sizeof(double) + 1);
  double* Bb = malloc((size_t)maxn * maxu * sizeof(double) + 1);
  double** keepA = calloc((size_t)nb + 1, sizeof(double*));
  double** keepB = calloc((size_t)nb + 1, sizeof(double*));
  if (!Ab || !Bb || !keepA || !keepB) st = MG_ERR_MEMORY;
  mgPimOptions po;
  mg_pim_options_default(&po);
  int distinct = 0;
  for (int b = 0; b < nb && st == MG_OK; b++) {
    PimBlock* bk = &p->blk[b];
    int nn = bk->n, mm = bk->nu;
    for (int j = 0; j < nn; j++)
      for (int i = 0; i < nn; i++) Ab[(size_t)j * nn + i] = A[(size_t)bk->xs[j] * n + bk->xs[i]];
    for (int j = 0; j < mm - 1; j++)
      for (int i = 0; i < nn; i++) Bb[(size_t)j * nn + i] = B[(size_t)bk->us[j] * n + bk->xs[i]];
    /* constant term f(x_lin, 0): zero at an equilibrium; round-off below
     * MG_PIM_CONST_DROP (m/s^2, A/s, ...) is dropped so identical cars share
     * one exponential */
    for (int i = 0; i < nn; i++) {
      double ci = c[bk->xs[i]];
      Bb[(size_t)(mm - 1) * nn + i] = fabs(ci) < MG_PIM_CONST_DROP ? 0.0 : ci;
    }
    /* the same matrices as an earlier block up to the round-off of the
     * differences (MG_PIM_SAME_REL of the largest entry)? */
    double amax = 0, bmax = 0;
    for (int q = 0; q < nn * nn; q++) amax = fmax(amax, fabs(Ab[q]));
    for (int q = 0; q < nn * mm; q++) bmax = fmax(bmax, fabs(Bb[q]));
    for (int e = 0; e < b && !bk->pim; e++) {
      PimBlock* o = &p->blk[e];
      if (!o->owner || o->n != nn || o->nu != mm) continue;
      int same = 1;
      for (int q = 0; q < nn * nn && same; q++)
        same = fabs(keepA[e][q] - Ab[q]) <= MG_PIM_SAME_REL * amax;
      for (int q = 0; q < nn * mm && same; q++)
        same = fabs(keepB[e][q] - Bb[q]) <= MG_PIM_SAME_REL * bmax;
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
  for (int b = 0; keepA && keepB && b < nb; b++) {
    free(keepA[b]);
    free(keepB[b]);
  }
  free(keepA);
  free(keepB);
  free(Ab);
  free(Bb);
  p->ndistinct = distinct;
  if (st == MG_OK) {
    p->bx = malloc((size_t)maxn * sizeof(double) + 1);
    p->bxn = malloc((size_t)maxn * sizeof(double) + 1);
    p->bu0 = malloc((size_t)maxu * sizeof(double) + 1);
    p->bu1 = malloc((size_t)maxu * sizeof(double) + 1);
    p->bwork = malloc((size_t)(maxu + maxn + 1) * sizeof(double));
    if (!p->bx || !p->bxn || !p->bu0 || !p->bu1 || !p->bwork) st = MG_ERR_MEMORY;
  }
  return st;
}

/* the independent body groups of the vehicle model: bodies joined by
 * connections (or rigid attachments) are one group; every state and every
 * guideway input belongs to the group of its body. Returns the number of
 * groups; sg (nx) and ug (nu) receive the group of each state and input. */
static int body_groups(const mgModel* m, int* sg, int* ug, int* bg) {
  int nb = m->z.nbody;
  for (int b = 0; b < nb; b++) bg[b] = b;
  for (int c = 0; c < m->z.nconn; c++) {
    int b1 = m->conn_body[2 * c], b2 = m->conn_body[2 * c + 1];
    if (b1 < 0 || b2 < 0) continue;
    int a = find(bg, b1), b = find(bg, b2);
    if (a != b) bg[a] = b;
  }
  int ng = 0;
  int* id = sg; /* scratch: the group of each root body */
  int* root = ug; /* scratch: the root of each body */
  for (int b = 0; b < nb; b++) {
    id[b] = -1;
    root[b] = find(bg, b);
  }
  for (int b = 0; b < nb; b++)
    if (id[root[b]] < 0) id[root[b]] = ng++;
  for (int b = 0; b < nb; b++) bg[b] = id[root[b]];
  int nd = m->z.ndof;
  for (int i = 0; i < m->z.nx; i++) sg[i] = -1;
  for (int q = 0; q < nd; q++) sg[q] = sg[nd + q] = bg[m->dof_body[q]];
  for (int u = 0; u < m->z.nmag; u++) {
    int g = bg[m->mag_body[u]];
    for (int k = 0; k < m->mag_nz[u] + m->mag_nzc[u]; k++) sg[m->mag_z[u] + k] = g;
  }
  for (int p = 0; p < m->z.nmagpt; p++) {
    int g = bg[m->mag_body[m->pt_mag[p]]];
    if (m->pt_sensor[p] >= 0) sg[m->pt_sensor[p]] = sg[m->pt_sensor[p] + 1] = g;
    for (int k = 0; k < 6; k++) ug[6 * p + k] = g;
  }
  return ng;
}

/* columns of df/dv (v: the states or the inputs, nv of them, group vg[j])
 * into J (n x nv) by central differences with h_j = MG_PIM_FD_STEP max(|v_j|,
 * 1), one evaluation pair per colour: the k-th member of every group
 * perturbed at once. Groups do not interact, so every row of group g sees
 * only its own member: the same columns as one pair per column, bit for bit
 * (the rows of other groups are exactly 0 either way). Returns 0 or -1. */
static int grouped_columns(mgVecFn f, void* ctx, int n, const int* sg, int nv, double* v,
                           const int* vg, int ng, double* J, double* fp, double* fm, double* v0,
                           int* member, int* count) {
  for (int g = 0; g < ng; g++) count[g] = 0;
  int ncol = 0;
  for (int j = 0; j < nv; j++) {
    member[j] = count[vg[j]]++;
    if (count[vg[j]] > ncol) ncol = count[vg[j]];
  }
  memcpy(v0, v, (size_t)nv * sizeof(double));
  for (int k = 0; k < ncol; k++) {
    for (int j = 0; j < nv; j++)
      if (member[j] == k) v[j] = v0[j] + MG_PIM_FD_STEP * fmax(fabs(v0[j]), 1.0);
    int r = f(0, v, fp, ctx);
    for (int j = 0; j < nv; j++)
      if (member[j] == k) v[j] = v0[j] - MG_PIM_FD_STEP * fmax(fabs(v0[j]), 1.0);
    if (!r) r = f(0, v, fm, ctx);
    for (int j = 0; j < nv; j++)
      if (member[j] == k) v[j] = v0[j];
    if (r) return -1;
    for (int j = 0; j < nv; j++) {
      if (member[j] != k) continue;
      double h = MG_PIM_FD_STEP * fmax(fabs(v0[j]), 1.0);
      double* col = &J[(size_t)j * n];
      for (int i = 0; i < n; i++)
        if (sg[i] == vg[j]) col[i] = (fp[i] - fm[i]) / (2 * h);
    }
  }
  return 0;
}

int mg_pimveh_create(const mgModel* m, mgData* d, double dt, mgPimVehicle** out, char* msg,
                     size_t msgsz) {
  int n = m->z.nx, nu = 6 * m->z.nmagpt, st = MG_OK;
  *out = NULL;
  mgPimVehicle* p = calloc(1, sizeof(*p));
  if (!p) return MG_ERR_MEMORY;
  p->nx = n;
  p->nu = nu;
  double* A = calloc((size_t)n * n + 1, sizeof(double));
  double* B = calloc((size_t)n * nu + 1, sizeof(double));
  double* c = calloc((size_t)n + 1, sizeof(double));
  double* f2 = calloc((size_t)n + 1, sizeof(double));
  double* f1 = calloc((size_t)n + 1, sizeof(double));
  double* u = calloc((size_t)nu + 1, sizeof(double));
  double* x = calloc((size_t)n + 1, sizeof(double));
  size_t nmax = (size_t)(n > nu ? n : nu) + (size_t)m->z.nbody + 1;
  int* par = malloc(nmax * sizeof(int));
  int* bid = malloc(nmax * sizeof(int));
  int* gbody = malloc(nmax * sizeof(int));
  int* member = malloc(nmax * sizeof(int));
  int* count = malloc(nmax * sizeof(int));
  double* v0 = malloc(nmax * sizeof(double));
  p->xlin = calloc((size_t)n + 1, sizeof(double));
  if (!A || !B || !c || !f1 || !f2 || !u || !x || !par || !bid || !gbody || !member || !count ||
      !v0 || !p->xlin) {
    st = MG_ERR_MEMORY;
    goto done;
  }
  memcpy(p->xlin, d->x, (size_t)n * sizeof(double));
  memcpy(x, d->x, (size_t)n * sizeof(double));
  /* A = df/dx, B = df/du (inputs), c = f(x_lin, 0) by central differences:
   * the model is linear, so the differences are exact up to rounding */
  LinCtx lc = {m, d, p->xlin, u};
  mgFdOptions o = {1, MG_PIM_FD_STEP, 1.0, NULL, 0};
  double t0 = 0;
  int bad = f_of_x(t0, x, c, &lc) != 0;
  /* independent body groups (cars) share the evaluations */
  int ng = body_groups(m, par, bid, gbody);
  int grouped = !bad && ng > 1;
  for (int i = 0; i < n && grouped; i++) grouped = par[i] >= 0;
  if (grouped) {
    bad = grouped_columns(f_of_x, &lc, n, par, n, x, par, ng, A, f1, f2, v0, member, count) ||
          (n > 0 && grouped_columns(f_of_u, &lc, n, par, nu, u, bid, ng, B, f1, f2, v0, member,
                                    count));
  } else {
    for (int j = 0; j < n && !bad; j++)
      bad = mg_jacobian_fd_column(f_of_x, &lc, t0, n, x, n, NULL, j, &o, &A[(size_t)j * n], f2,
                                  NULL) != MG_OK;
    for (int j = 0; j < nu && n > 0 && !bad; j++)
      bad = mg_jacobian_fd_column(f_of_u, &lc, t0, nu, u, n, NULL, j, &o, &B[(size_t)j * n], f2,
                                  NULL) != MG_OK;
  }
  if (bad) {
    snprintf(msg, msgsz, "precise integration: the model cannot be evaluated at the initial state");
    st = MG_ERR_CALLBACK;
    goto done;
  }
  int maxn, maxu;
  st = make_blocks(p, A, B, par, bid, &maxn, &maxu);
  if (st == MG_OK) st = make_exponentials(p, A, B, c, dt, maxn, maxu, msg, msgsz);
  if (st == MG_OK) st = make_groups(p);
done:
  free(A);
  free(B);
  free(c);
  free(f1);
  free(f2);
  free(gbody);
  free(member);
  free(count);
  free(v0);
  free(u);
  free(x);
  free(par);
  free(bid);
  if (st != MG_OK) {
    mg_pimveh_free(p);
    return st;
  }
  *out = p;
  return MG_OK;
}

void mg_pimveh_begin(mgPimVehicle* p, const double* xn, const double* u0) {
  for (int g = 0; g < p->ngrp; g++) {
    PimGroup* G = &p->grp[g];
    for (int c = 0; c < G->k; c++) {
      const PimBlock* bk = &p->blk[G->blk[c]];
      double* x = G->X + (size_t)c * bk->n;
      double* u = G->U0 + (size_t)c * bk->nu;
      for (int i = 0; i < bk->n; i++) x[i] = xn[bk->xs[i]] - p->xlin[bk->xs[i]];
      for (int j = 0; j < bk->nu - 1; j++) u[j] = u0[bk->us[j]];
      u[bk->nu - 1] = 1.0;
    }
    mg_pim_step_base_multi(G->pim, G->k, G->X, G->U0, G->Bs);
  }
}

void mg_pimveh_finish(mgPimVehicle* p, const double* u1, double* x) {
  for (int g = 0; g < p->ngrp; g++) {
    PimGroup* G = &p->grp[g];
    for (int c = 0; c < G->k; c++) {
      const PimBlock* bk = &p->blk[G->blk[c]];
      const double* u = G->U0 + (size_t)c * bk->nu;
      double* du = G->dU + (size_t)c * bk->nu;
      for (int j = 0; j < bk->nu - 1; j++) du[j] = u1[bk->us[j]] - u[j];
      du[bk->nu - 1] = 0.0; /* the constant input: 1 - 1 */
    }
    mg_pim_step_finish_multi(G->pim, G->k, G->Bs, G->dU, G->Xn);
    for (int c = 0; c < G->k; c++) {
      const PimBlock* bk = &p->blk[G->blk[c]];
      const double* xs = G->Xn + (size_t)c * bk->n;
      for (int i = 0; i < bk->n; i++) x[bk->xs[i]] = p->xlin[bk->xs[i]] + xs[i];
    }
  }
}

/* the groups of blocks sharing an exponential (after make_exponentials) */
static int make_groups(mgPimVehicle* p) {
  p->grp = calloc((size_t)p->nblk + 1, sizeof(PimGroup));
  if (!p->grp) return MG_ERR_MEMORY;
  for (int b = 0; b < p->nblk; b++) {
    const PimBlock* bk = &p->blk[b];
    int g = 0;
    while (g < p->ngrp && p->grp[g].pim != bk->pim) g++;
    PimGroup* G = &p->grp[g];
    if (g == p->ngrp) {
      p->ngrp++;
      G->pim = bk->pim;
      G->blk = calloc((size_t)p->nblk, sizeof(int));
      if (!G->blk) return MG_ERR_MEMORY;
    }
    G->blk[G->k++] = b;
  }
  for (int g = 0; g < p->ngrp; g++) {
    PimGroup* G = &p->grp[g];
    size_t n = (size_t)p->blk[G->blk[0]].n, nu = (size_t)p->blk[G->blk[0]].nu, k = (size_t)G->k;
    G->X = malloc((3 * n + 2 * nu) * k * sizeof(double));
    if (!G->X) return MG_ERR_MEMORY;
    G->Bs = G->X + n * k;
    G->Xn = G->Bs + n * k;
    G->U0 = G->Xn + n * k;
    G->dU = G->U0 + nu * k;
  }
  return MG_OK;
}

/* x_n+1 = x_lin + Phi dx + G0 u0 + G1 (u1 - u0) per block (one dgemv pass
 * per block: faster here than a dgemm over the blocks sharing an exponential) */
void mg_pimveh_advance(mgPimVehicle* p, const double* xn, const double* u0, const double* u1,
                       double* x) {
  for (int b = 0; b < p->nblk; b++) {
    const PimBlock* bk = &p->blk[b];
    for (int i = 0; i < bk->n; i++) p->bx[i] = xn[bk->xs[i]] - p->xlin[bk->xs[i]];
    for (int j = 0; j < bk->nu - 1; j++) {
      p->bu0[j] = u0[bk->us[j]];
      p->bu1[j] = u1[bk->us[j]];
    }
    p->bu0[bk->nu - 1] = p->bu1[bk->nu - 1] = 1.0;
    mg_pim_step(bk->pim, p->bx, p->bu0, p->bu1, p->bxn, p->bwork);
    for (int i = 0; i < bk->n; i++) x[bk->xs[i]] = p->xlin[bk->xs[i]] + p->bxn[i];
  }
}
