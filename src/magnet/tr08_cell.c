/* The coarse TR08 model's unit cell solved on its own (tr08_internal.h):
 * the three-node cell of tr08_circuit.c (nodes b stator, a pole tip, c yoke;
 * branches core c -> a with the MMF N I, gap a -> b, leakage a -> 0, stator
 * b -> 0, yoke c -> 0). The groups' cells are independent, so each is one
 * 3 x 3 problem; in the node order (b, a, c) its Jacobian is tridiagonal
 *   [ Gg + Gs   -Gg            0       ]
 *   [ -Gg       Gc + Gg + Gl   -Gc     ]
 *   [ 0         -Gc            Gc + Gy ]
 * and factored as L D L^T written out. The iteration is mg_relnet_solve's
 * (predictor from the last solution, Newton with the Armijo line search on
 * the co-energy, the same tolerance, cold start by the linearised iron),
 * with the tolerance test per cell (max |r| <= tol max |phi| of the cell);
 * the generic network remains the LAPACK path of the coarse model and the
 * second method of tests/magnet/test_tr08_solver.c. */
#include <float.h>
#include <math.h>

#include "maglev/status.h"
#include "tr08_internal.h"

/* the constants of tr08_network.c's line search */
#define MG_CELL_ARMIJO 1e-4
#define MG_CELL_MAXHALF 30
#define MG_CELL_EFLAT 1e-13

enum { BR_CORE, BR_GAP, BR_LEAK, BR_STATOR, BR_YOKE };

void mg_tr08_cell_init(mgTr08Cell* c, const mgTr08MagnetParams* p, const mgBHCurve bh[2],
                       double Le) {
  *c = (mgTr08Cell){0};
  c->turns = p->turns;
  c->A[BR_CORE] = p->w_core * p->l_core;
  c->len[BR_CORE] = p->h_core;
  c->A[BR_GAP] = p->w_pole * p->l_core;
  c->Le = Le;
  c->Pl = p->h_leak > 0 ? 4 * p->mu0 * p->l_core * p->h_leak / (p->tau - p->w_core) : 0;
  c->A[BR_STATOR] = 2 * p->h_stator * p->l_stator;
  c->len[BR_STATOR] = 0.5 * p->tau;
  c->A[BR_YOKE] = 2 * p->h_yoke * p->l_core;
  c->len[BR_YOKE] = 0.5 * p->tau;
  c->iron = &bh[0];
  c->stator = &bh[1];
  c->tol = p->newton_tol;
  c->maxit = p->newton_maxit;
  c->cold = 1;
}

void mg_tr08_cell_reset(mgTr08Cell* c) {
  c->u[0] = c->u[1] = c->u[2] = 0;
  c->cold = 1;
  c->fvalid = 0;
}

/* iron branch b of drop F: flux, conductance, co-energy */
static void iron(mgTr08Cell* c, int b, const mgBHCurve* bh, int* seg, double F) {
  double db, wd, len = c->len[b], A = c->A[b];
  c->phi[b] = A * mg_bh_eval_seg(bh, F / len, &db, &wd, seg);
  c->G[b] = A * db / len;
  c->w[b] = A * len * wd;
}

/* branch fluxes, conductances, co-energy E and residual r (order b, a, c)
 * at potentials u (order b, a, c) and current cur; max |phi| in *pm */
static int eval(mgTr08Cell* c, const double* u, double cur, double* r, double* pm) {
  double Fc = u[2] - u[1] + c->turns * cur, Fg = u[1] - u[0];
  c->F[BR_CORE] = Fc;
  c->F[BR_GAP] = Fg;
  c->F[BR_LEAK] = u[1];
  c->F[BR_STATOR] = u[0];
  c->F[BR_YOKE] = u[2];
  iron(c, BR_CORE, c->iron, &c->seg[0], Fc);
  iron(c, BR_STATOR, c->stator, &c->seg[1], u[0]);
  iron(c, BR_YOKE, c->iron, &c->seg[2], u[2]);
  c->phi[BR_GAP] = c->Pg * Fg;
  c->G[BR_GAP] = c->Pg;
  c->w[BR_GAP] = 0.5 * c->Pg * Fg * Fg;
  c->phi[BR_LEAK] = c->Pl * u[1];
  c->G[BR_LEAK] = c->Pl;
  c->w[BR_LEAK] = 0.5 * c->Pl * u[1] * u[1];
  r[0] = c->phi[BR_STATOR] - c->phi[BR_GAP];
  r[1] = c->phi[BR_GAP] + c->phi[BR_LEAK] - c->phi[BR_CORE];
  r[2] = c->phi[BR_CORE] + c->phi[BR_YOKE];
  double E = 0, m = 0;
  for (int b = 0; b < 5; b++) {
    E += c->w[b];
    if (fabs(c->phi[b]) > m) m = fabs(c->phi[b]);
  }
  c->E = E;
  *pm = m;
  return isfinite(E) ? MG_OK : MG_ERR_NONFINITE;
}

/* J = L D L^T from the current conductances (MG_ERR_LAPACK: a pivot <= 0,
 * as dpbtrf's info > 0) */
static int factor(mgTr08Cell* c) {
  double Gc = c->G[BR_CORE], Gg = c->G[BR_GAP];
  double d0 = Gg + c->G[BR_STATOR];
  if (!(d0 > 0)) return MG_ERR_LAPACK;
  double l0 = -Gg / d0, d1 = Gc + Gg + c->G[BR_LEAK] + l0 * Gg;
  if (!(d1 > 0)) return MG_ERR_LAPACK;
  double l1 = -Gc / d1, d2 = Gc + c->G[BR_YOKE] + l1 * Gc;
  if (!(d2 > 0)) return MG_ERR_LAPACK;
  c->d[0] = 1 / d0, c->d[1] = 1 / d1, c->d[2] = 1 / d2, c->l[0] = l0, c->l[1] = l1;
  return MG_OK;
}

/* x := J^-1 x with the factor */
static void solve(const mgTr08Cell* c, double* x) {
  x[1] -= c->l[0] * x[0];
  x[2] -= c->l[1] * x[1];
  x[2] *= c->d[2];
  x[1] = x[1] * c->d[1] - c->l[1] * x[2];
  x[0] = x[0] * c->d[0] - c->l[0] * x[1];
}

static double maxabs3(const double* v) {
  double a = fabs(v[0]);
  if (fabs(v[1]) > a) a = fabs(v[1]);
  if (fabs(v[2]) > a) a = fabs(v[2]);
  return a;
}

static void accept(mgTr08Cell* c, double cur, double s) {
  c->Ix = cur;
  c->sx = s;
  c->fvalid = 1;
}

int mg_tr08_cell_solve(mgTr08Cell* c, const mgRelNet* net, double cur, double s) {
  if (!(s > 0)) return 1;
  double du[3], r[3], ut[3], pm;
  int st;
  if (!c->cold && c->fvalid) {
    /* first-order predictor from the last solution (its F, G, dP/ds and
     * Jacobian factor): du = -J^-1 (dr/dI dI + dr/ds ds) */
    double qc = c->G[BR_CORE] * c->turns * (cur - c->Ix), qg = c->dPg * c->F[BR_GAP] * (s - c->sx);
    if (qc != 0 || qg != 0) {
      du[0] = qg;       /* gap a -> b: du[a] -= qg, du[b] += qg */
      du[1] = qc - qg;  /* core c -> a: du[c] -= qc, du[a] += qc */
      du[2] = -qc;
      solve(c, du);
      for (int k = 0; k < 3; k++) c->u[k] += du[k];
    }
  }
  mg_relnet_gap_perm(net, c->A[BR_GAP], c->Le, s, &c->Pg, &c->dPg);
  if ((st = eval(c, c->u, cur, r, &pm)) != MG_OK) return st;
  if (c->cold) {
    /* one step with the iron linearised at its initial permeability */
    double db;
    mg_bh_eval(c->iron, 0, &db, NULL);
    c->G[BR_CORE] = c->A[BR_CORE] * db / c->len[BR_CORE];
    c->G[BR_YOKE] = c->A[BR_YOKE] * db / c->len[BR_YOKE];
    mg_bh_eval(c->stator, 0, &db, NULL);
    c->G[BR_STATOR] = c->A[BR_STATOR] * db / c->len[BR_STATOR];
    if ((st = factor(c)) != MG_OK) return st;
    for (int k = 0; k < 3; k++) du[k] = -r[k];
    solve(c, du);
    for (int k = 0; k < 3; k++) c->u[k] += du[k];
    if ((st = eval(c, c->u, cur, r, &pm)) != MG_OK) return st;
    c->cold = 0;
  }
  for (int it = 0; it <= c->maxit; it++) {
    c->iterations = it;
    if (maxabs3(r) <= c->tol * pm) {
      accept(c, cur, s);
      return MG_OK;
    }
    if (it == c->maxit) break;
    if ((st = factor(c)) != MG_OK) return st;
    for (int k = 0; k < 3; k++) du[k] = -r[k];
    solve(c, du);
    if (maxabs3(du) <= 4 * DBL_EPSILON * maxabs3(c->u)) {
      accept(c, cur, s); /* below round-off of the potentials */
      return MG_OK;
    }
    double slope = r[0] * du[0] + r[1] * du[1] + r[2] * du[2], E0 = c->E, alpha = 1;
    for (int ls = 0;; ls++) {
      for (int k = 0; k < 3; k++) ut[k] = c->u[k] + alpha * du[k];
      if ((st = eval(c, ut, cur, r, &pm)) != MG_OK) return st;
      if (c->E <= E0 + MG_CELL_ARMIJO * alpha * slope ||
          fabs(c->E - E0) <= MG_CELL_EFLAT * fabs(E0) || ls == MG_CELL_MAXHALF)
        break;
      alpha *= 0.5;
    }
    for (int k = 0; k < 3; k++) c->u[k] = ut[k];
  }
  return MG_ERR_NOCONVERGE;
}

int mg_tr08_cell_sens(mgTr08Cell* c, double* L, double* dpsi_ds) {
  int st = factor(c);
  if (st != MG_OK) return st;
  /* X = J^-1 dr/dI: the core's source c = Gc N enters node c (+) and a (-) */
  double cc = c->G[BR_CORE] * c->turns, x[3] = {0, -cc, cc};
  solve(c, x);
  /* L = Gc N^2 - Gc N (X_c - X_a); dpsi/ds = -dPg F_gap (X_a - X_b) */
  *L = cc * c->turns - cc * (x[2] - x[1]);
  *dpsi_ds = -c->dPg * c->F[BR_GAP] * (x[1] - x[0]);
  return MG_OK;
}
