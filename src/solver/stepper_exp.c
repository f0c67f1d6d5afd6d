/* The exponential Runge-Kutta stepper (`solver: method: exp`) for the
 * monolithic state x' = A x + N(t, x): A is the constant linear block of a
 * diagonal structure system (modal_spans, or fe_girder with reduce_modes),
 * per mode i the oscillator [Y_i; V_i]' = [0 1; -K_i/M_i -C_i/M_i] [Y_i; V_i]
 * integrated exactly; N is everything else (the vehicle's right-hand side,
 * and the generalised loads F_i / M_i of the modes), which must be
 * non-stiff. Scheme: Hochbruck & Ostermann's five-stage explicit
 * exponential Runge-Kutta method of stiff order 4 (SIAM J. Numer. Anal. 43
 * (2005) 1069, eq. (5.19); Acta Numerica 19 (2010) 209, Table 5.2):
 *
 *   U_i = e^{c_i h A} x_n + h sum_j a_ij(hA) G_j,  G_j = N(t_n + c_j h, U_j)
 *   x_{n+1} = e^{hA} x_n + h sum_i b_i(hA) G_i,  c = (0, 1/2, 1/2, 1, 1/2)
 *
 * with the phi-functions phi_1..3 of hA and hA/2 (maglev/phi.h) computed
 * once per step size. The highest mode then costs nothing: the step follows
 * the loads' and the vehicle's time scales, not omega_max.
 *
 * Step control by step doubling (Hairer, Norsett & Wanner, Solving ODEs I,
 * II.4): each step h is also done as two steps h/2; the local error of the
 * two half steps is (x_half - x_full) / (2^4 - 1), measured in CVODE's
 * weighted RMS norm with solver.rtol/atol; the pair of half steps is kept.
 * Step sizes lie on a dyadic ladder h_k = H / 2^k below the output interval
 * (H = the interval to the next output sample, split into equal parts no
 * longer than solver.max_step), so every sample is a step end and the
 * phi-functions of a level are computed once and cached. A level goes up
 * after a rejected step and down (from an even position) when the error is
 * below 1/64 (a doubled step would pass with a margin of 2). 14 right-hand
 * sides per accepted step. No event functions: the driver checks the gaps
 * after each step (the step's last evaluation is at its end). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/phi.h"
#include "maglev/status.h"
#include "maglev/structure.h"
#include "solver/solver_internal.h"

#define MG_EXP_LEVELS 40     /* dyadic levels below the output interval */
#define MG_EXP_NCOEF 30      /* doubles per mode and level */
#define MG_EXP_COARSEN 0.015625 /* error below which the next step doubles (2^-6) */

/* coefficient offsets inside a mode's (or the scalars') block of a level:
 * e^{hA/2} and e^{hA} (2 x 2, row-major), then h times the second column
 * of a21, a31, a32, a41, a42 (= a43), a51, a52 (= a53), a54, b1, b4, b5 */
enum { C_EH = 0, C_EF = 4, C_A21 = 8, C_A31 = 10, C_A32 = 12, C_A41 = 14, C_A42 = 16,
       C_A51 = 18, C_A52 = 20, C_A54 = 22, C_B1 = 24, C_B4 = 26, C_B5 = 28 };

typedef struct {
  double h;      /* s, step of the level (0: not computed) */
  double* mode;  /* (nsd x MG_EXP_NCOEF) */
  double sc[11]; /* h a_ij(0), h b_i(0) for the non-structure states */
} Level;

typedef struct {
  int nx, nsd, st_x;        /* st_x -1: no structure in the state */
  double *w2, *cd;          /* (nsd) omega_i^2 = K/M, C/M */
  double* minv;             /* (nsd) 1/M_i */
  Level lev[MG_EXP_LEVELS + 2];
  Level irr;                /* a step of any length (to tout, state_at) */
  double* y;                /* (nx) state at s->t */
  double* g1;               /* (nx) N at (s->t, y) */
  double* yprev;            /* (nx) state at the start of the last step */
  double* g1prev;
  double tprev;
  double *G[5], *U, *xb, *xh, *gh, *xo; /* (nx) stage work */
  double ta, tb;            /* the current interval (between output samples) */
  double hlen;              /* its length: the output interval itself when it is one */
  int nsub;                 /* equal parts of H in the interval */
  long idx;                 /* position in the interval, in steps of level k */
  int k;                    /* current level */
  int have_interval;
  long steps, rhs, fails;
  double hlast;
} ExpS;

/* ---- phi-functions of one level */

/* the coefficients of step h for mode i into c (MG_EXP_NCOEF) */
static int mode_coefs(double w2, double cd, double h, double* c) {
  /* balanced: D A D^-1 = [0 w; -w -cd] with D = diag(1, 1/w) */
  double w = sqrt(w2), dsc = w > 0 ? w : 1.0;
  double Ahat[4] = {0, -(w2 / dsc), dsc, -cd}; /* column-major: [0 dsc; -w2/dsc -cd] */
  if (!(w > 0)) Ahat[1] = -w2, Ahat[2] = 1.0;
  double ph[2][16];
  for (int half = 0; half < 2; half++) {
    double tau = half ? h : 0.5 * h, Z[4];
    for (int q = 0; q < 4; q++) Z[q] = tau * Ahat[q];
    if (mgu_phi_funcs(2, Z, 3, ph[half])) return -1;
    /* undo the balancing: P_ij d_j / d_i with d = (1, 1/dsc) */
    for (int kk = 0; kk < 4; kk++) {
      double* P = ph[half] + 4 * kk;
      P[2] /= dsc; /* (0,1) */
      P[1] *= dsc; /* (1,0) */
    }
  }
  /* second column of phi_k at c = 1/2 (H) and c = 1 (F): v[0] = (0,1), v[1] = (1,1) */
#define COL(half, kk, r) (ph[half][4 * (kk) + 2 + (r)])
  const double* eh = ph[0];
  const double* ef = ph[1];
  c[C_EH + 0] = eh[0], c[C_EH + 1] = eh[2], c[C_EH + 2] = eh[1], c[C_EH + 3] = eh[3];
  c[C_EF + 0] = ef[0], c[C_EF + 1] = ef[2], c[C_EF + 2] = ef[1], c[C_EF + 3] = ef[3];
  for (int r = 0; r < 2; r++) {
    double p1h = COL(0, 1, r), p2h = COL(0, 2, r), p3h = COL(0, 3, r);
    double p1 = COL(1, 1, r), p2 = COL(1, 2, r), p3 = COL(1, 3, r);
    double a52 = 0.5 * p2h - p3 + 0.25 * p2 - 0.5 * p3h;
    double a54 = 0.25 * p2h - a52;
    c[C_A21 + r] = h * 0.5 * p1h;
    c[C_A31 + r] = h * (0.5 * p1h - p2h);
    c[C_A32 + r] = h * p2h;
    c[C_A41 + r] = h * (p1 - 2 * p2);
    c[C_A42 + r] = h * p2;
    c[C_A51 + r] = h * (0.5 * p1h - 2 * a52 - a54);
    c[C_A52 + r] = h * a52;
    c[C_A54 + r] = h * a54;
    c[C_B1 + r] = h * (p1 - 3 * p2 + 4 * p3);
    c[C_B4 + r] = h * (-p2 + 4 * p3);
    c[C_B5 + r] = h * (4 * p2 - 8 * p3);
  }
#undef COL
  return 0;
}

static int level_set(ExpS* e, Level* L, double h) {
  if (L->h == h) return 0;
  for (int i = 0; i < e->nsd; i++)
    if (mode_coefs(e->w2[i], e->cd[i], h, L->mode + (size_t)i * MG_EXP_NCOEF)) return -1;
  /* phi_k(0) = 1/k!: the classical coefficients */
  const double s[11] = {0.5, 0.0, 0.5, 0.0, 0.5, 0.25, 0.125, 0.0, 1.0 / 6, 1.0 / 6, 2.0 / 3};
  for (int q = 0; q < 11; q++) L->sc[q] = h * s[q];
  L->h = h;
  return 0;
}

/* ---- one step */

/* G = N(t, x): the right-hand side, with the structure velocity rows
 * replaced by the generalised loads over the modal masses */
static int eval_N(mgSim* s, ExpS* e, double t, const double* x, double* G) {
  int r = mg_forward(s->m, s->d, NULL, t, x, G);
  e->rhs++;
  if (r) return r;
  if (e->st_x >= 0) {
    double* gv = G + e->st_x + e->nsd;
    for (int i = 0; i < e->nsd; i++) gv[i] = s->d->st_f[i] * e->minv[i];
  }
  return 0;
}

/* out = E x + sum_j coef_j G_j for every state: E = e^{c h A} (which = C_EH
 * or C_EF), nj terms with the coefficient offsets co[] and vectors Gs[] */
static void combine(const ExpS* e, const Level* L, int which, int nj, const int* co,
                    double* const* Gs, const double* x, double* out) {
  int st = e->st_x, nsd = e->nsd, n = e->nx;
  /* the states outside the structure block: [0, i1) and [i2, n) */
  int i1 = st >= 0 ? st : n, i2 = st >= 0 ? st + 2 * nsd : n;
  double sc[5];
  for (int j = 0; j < nj; j++) sc[j] = L->sc[(co[j] - C_A21) / 2];
  for (int part = 0; part < 2; part++) {
    int a = part ? i2 : 0, b = part ? n : i1;
    for (int i = a; i < b; i++) {
      double v = x[i];
      for (int j = 0; j < nj; j++) v += sc[j] * Gs[j][i];
      out[i] = v;
    }
  }
  if (st < 0) return;
  for (int i = 0; i < nsd; i++) {
    const double* c = L->mode + (size_t)i * MG_EXP_NCOEF;
    int iy = st + i, iv = st + nsd + i;
    const double* E = c + which;
    double y = E[0] * x[iy] + E[1] * x[iv], v = E[2] * x[iy] + E[3] * x[iv];
    for (int j = 0; j < nj; j++) {
      double g = Gs[j][iv];
      y += c[co[j]] * g;
      v += c[co[j] + 1] * g;
    }
    out[iy] = y, out[iv] = v;
  }
}

/* one Hochbruck-Ostermann step of level L from (t, x) with G1 = N(t, x)
 * into xo; > 0 recoverable, < 0 fatal */
static int ho_step(mgSim* s, ExpS* e, const Level* L, double t, const double* x,
                   const double* g1, double* xo) {
  double h = L->h;
  double** G = e->G;
  memcpy(G[0], g1, (size_t)e->nx * sizeof(double));
  int r;
  {
    const int co[1] = {C_A21};
    combine(e, L, C_EH, 1, co, G, x, e->U);
    if ((r = eval_N(s, e, t + 0.5 * h, e->U, G[1]))) return r;
  }
  {
    const int co[2] = {C_A31, C_A32};
    combine(e, L, C_EH, 2, co, G, x, e->U);
    if ((r = eval_N(s, e, t + 0.5 * h, e->U, G[2]))) return r;
  }
  {
    const int co[3] = {C_A41, C_A42, C_A42};
    combine(e, L, C_EF, 3, co, G, x, e->U);
    if ((r = eval_N(s, e, t + h, e->U, G[3]))) return r;
  }
  {
    const int co[4] = {C_A51, C_A52, C_A52, C_A54};
    combine(e, L, C_EH, 4, co, G, x, e->U);
    if ((r = eval_N(s, e, t + 0.5 * h, e->U, G[4]))) return r;
  }
  {
    const int co[3] = {C_B1, C_B4, C_B5};
    double* Gb[3] = {G[0], G[3], G[4]};
    combine(e, L, C_EF, 3, co, Gb, x, xo);
  }
  for (int i = 0; i < e->nx; i++)
    if (!isfinite(xo[i])) return 1;
  return 0;
}

/* ---- the stepper */

static void release(mgSim* s) {
  ExpS* e = s->impl;
  if (!e) return;
  free(e->w2);
  for (int k = 0; k < MG_EXP_LEVELS + 2; k++) free(e->lev[k].mode);
  free(e->irr.mode);
  free(e->y);
  free(e);
  s->impl = NULL;
}

static int create(mgSim* s, char* msg, size_t msgsz) {
  const mgModel* m = s->m;
  ExpS* e = calloc(1, sizeof(*e));
  if (!e) return MG_ERR_MEMORY;
  s->impl = e;
  e->nx = m->z.nx;
  e->st_x = m->st ? m->st_x : -1;
  e->nsd = e->st_x >= 0 ? m->z.nsd : 0;
  if (m->st && m->st_x < 0) {
    snprintf(msg, msgsz, "solver: method exp integrates the monolithic state (coupling: monolithic)");
    return MG_ERR_INPUT;
  }
  int nsd = e->nsd, n = e->nx > 0 ? e->nx : 1;
  e->w2 = calloc(3 * (size_t)nsd + 1, sizeof(double));
  if (!e->w2) return MG_ERR_MEMORY;
  e->cd = e->w2 + nsd;
  e->minv = e->w2 + 2 * nsd;
  if (nsd) {
    mgBandSystem sys;
    mg_struct_system(m->st, &sys);
    if (sys.kd != 0) {
      snprintf(msg, msgsz,
               "solver: method exp needs a diagonal structure system (modal_spans, or fe_girder "
               "with reduce_modes); %s has half-bandwidth %d",
               mg_struct_name(m->st), sys.kd);
      return MG_ERR_INPUT;
    }
    for (int i = 0; i < nsd; i++) {
      double M = sys.M[i];
      e->w2[i] = sys.K[i] / M;
      e->cd[i] = sys.C[i] / M;
      e->minv[i] = 1.0 / M;
    }
  }
  for (int k = 0; k < MG_EXP_LEVELS + 2; k++) {
    e->lev[k].mode = calloc((size_t)nsd * MG_EXP_NCOEF + 1, sizeof(double));
    if (!e->lev[k].mode) return MG_ERR_MEMORY;
  }
  e->irr.mode = calloc((size_t)nsd * MG_EXP_NCOEF + 1, sizeof(double));
  e->y = calloc(14 * (size_t)n, sizeof(double));
  if (!e->irr.mode || !e->y) return MG_ERR_MEMORY;
  double* p = e->y + n;
  e->g1 = p, p += n;
  e->yprev = p, p += n;
  e->g1prev = p, p += n;
  for (int j = 0; j < 5; j++) e->G[j] = p, p += n;
  e->U = p, p += n;
  e->xb = p, p += n;
  e->xh = p, p += n;
  e->gh = p, p += n;
  e->xo = p;
  memcpy(e->y, s->d->x, (size_t)m->z.nx * sizeof(double));
  if (eval_N(s, e, s->t, e->y, e->g1)) {
    snprintf(msg, msgsz, "t = %.6g s: cannot evaluate the initial state", s->t);
    return MG_ERR_INPUT;
  }
  return MG_OK;
}

/* weighted RMS of (xh - xb) / 15 against xh (CVODE's norm) */
static double err_norm(const mgSim* s, const ExpS* e, const double* xh, const double* xb) {
  double rt = s->m->opt.solver.rtol, at = s->m->opt.solver.atol, sum = 0;
  for (int i = 0; i < e->nx; i++) {
    double d = (xh[i] - xb[i]) / 15.0 / (rt * fabs(xh[i]) + at);
    sum += d * d;
  }
  return e->nx ? sqrt(sum / e->nx) : 0.0;
}

/* the next interval from s->t: to the next output sample, or tout */
static void new_interval(mgSim* s, ExpS* e, double tout) {
  double ts = s->opt.t0 + (double)s->k * s->dt_out;
  while (ts <= s->t * (1 + MG_TIME_EPS) + MG_TIME_EPS) ts += s->dt_out;
  e->ta = s->t;
  e->tb = ts < tout ? ts : tout;
  double hmax = s->m->opt.solver.max_step;
  double len = e->tb - e->ta;
  /* a whole output interval: its nominal length, so that every interval
   * has the same steps (and phi-functions) bit for bit */
  if (fabs(len - s->dt_out) <= 1e-9 * s->dt_out) len = s->dt_out;
  e->hlen = len;
  e->nsub = hmax > 0 && len > hmax ? (int)ceil(len / hmax * (1 - 1e-12)) : 1;
  e->idx = 0;
  e->have_interval = 1;
}

static int step(mgSim* s, double tout, double* tnew, mgStepEvent* ev, char* msg, size_t msgsz) {
  (void)ev;
  ExpS* e = s->impl;
  const mgModel* m = s->m;
  size_t nb = (size_t)e->nx * sizeof(double);
  if (!e->have_interval || s->t >= e->tb * (1 - MG_TIME_EPS) - MG_TIME_EPS || tout < e->tb)
    new_interval(s, e, tout);
  for (;;) {
    long nunits = (long)e->nsub << e->k;
    double H = e->hlen / e->nsub, h = ldexp(H, -e->k);
    int last = e->idx + 1 >= nunits;
    double tend = last ? e->tb : e->ta + (double)(e->idx + 1) * h;
    Level* L = &e->lev[e->k];
    Level* Lh = &e->lev[e->k + 1];
    int r = level_set(e, L, h);
    if (!r) r = level_set(e, Lh, 0.5 * h);
    if (r) {
      snprintf(msg, msgsz, "t = %.6g s: phi-functions of step %.3g s not finite", s->t, h);
      return MG_ERR_SOLVER;
    }
    double err = INFINITY;
    r = ho_step(s, e, L, s->t, e->y, e->g1, e->xb);
    if (!r) r = ho_step(s, e, Lh, s->t, e->y, e->g1, e->xh);
    if (!r) r = eval_N(s, e, s->t + 0.5 * h, e->xh, e->gh);
    if (!r) r = ho_step(s, e, Lh, s->t + 0.5 * h, e->xh, e->gh, e->xo);
    if (r < 0) {
      const mgData* d = s->d;
      snprintf(msg, msgsz, "t = %.6g s: %s: right-hand side failed (%d)", s->t,
               d->bad_point >= 0 ? mg_sim_point_name(m, d->bad_point) : "model", r);
      return MG_ERR_CALLBACK;
    }
    if (!r) err = err_norm(s, e, e->xo, e->xb);
    if (!(err <= 1.0)) {
      e->fails++;
      if (e->k + 1 >= MG_EXP_LEVELS) {
        snprintf(msg, msgsz, "t = %.6g s: exponential RK step %.3g s still fails the tolerance",
                 s->t, h);
        return MG_ERR_SOLVER;
      }
      e->k++;
      e->idx *= 2;
      continue;
    }
    /* accepted: the two half steps */
    memcpy(e->yprev, e->y, nb);
    memcpy(e->g1prev, e->g1, nb);
    e->tprev = s->t;
    memcpy(e->y, e->xo, nb);
    r = eval_N(s, e, tend, e->y, e->g1); /* the next step's G1, and the driver's last evaluation */
    if (r < 0) {
      snprintf(msg, msgsz, "t = %.6g s: right-hand side failed (%d)", tend, r);
      return MG_ERR_CALLBACK;
    }
    if (r > 0) { /* the end state cannot be evaluated: a shorter step */
      memcpy(e->y, e->yprev, nb);
      memcpy(e->g1, e->g1prev, nb);
      e->fails++;
      if (e->k + 1 >= MG_EXP_LEVELS) {
        snprintf(msg, msgsz, "t = %.6g s: no step length gives an evaluable state", s->t);
        return MG_ERR_SOLVER;
      }
      e->k++;
      e->idx *= 2;
      continue;
    }
    e->steps++;
    e->hlast = h;
    e->idx++;
    *tnew = tend;
    if (last) {
      e->have_interval = 0;
      if (err < MG_EXP_COARSEN && e->k > 0) e->k--; /* the next interval starts aligned */
    } else if (err < MG_EXP_COARSEN && e->k > 0 && e->idx % 2 == 0) {
      e->k--;
      e->idx /= 2;
    }
    return MG_OK;
  }
}

static int state_at(mgSim* s, double ts, double* x, double* tused) {
  ExpS* e = s->impl;
  size_t nb = (size_t)e->nx * sizeof(double);
  if (fabs(ts - s->t) <= 1e-12 * (1 + fabs(s->t)) || !(ts > e->tprev) || !(ts < s->t)) {
    memcpy(x, e->y, nb);
    *tused = s->t;
    return MG_OK;
  }
  /* inside the last step: one step of the scheme from its start */
  if (level_set(e, &e->irr, ts - e->tprev)) return MG_ERR_SOLVER;
  if (ho_step(s, e, &e->irr, e->tprev, e->yprev, e->g1prev, x)) return MG_ERR_SOLVER;
  *tused = ts;
  return MG_OK;
}

static void guideway(mgSim* s, mgGuideway* gw) {
  (void)s;
  memset(gw, 0, sizeof(*gw));
}

static int restart(mgSim* s, char* msg, size_t msgsz) {
  ExpS* e = s->impl;
  if (eval_N(s, e, s->t, e->y, e->g1) < 0) {
    snprintf(msg, msgsz, "t = %.6g s: right-hand side failed at the restart", s->t);
    return MG_ERR_CALLBACK;
  }
  e->have_interval = 0;
  return MG_OK;
}

static int zero_spans(mgSim* s, const int* list, int n, char* msg, size_t msgsz) {
  ExpS* e = s->impl;
  if (e->st_x < 0) return MG_OK;
  for (int i = 0; i < n; i++) {
    int d0, nd;
    mg_struct_span_info(s->m->st, list[i], &d0, &nd, NULL, NULL);
    for (int j = d0; j < d0 + nd; j++) e->y[e->st_x + j] = e->y[e->st_x + e->nsd + j] = 0.0;
  }
  return restart(s, msg, msgsz);
}

static void stats(const mgSim* s, mgSimStats* st) {
  const ExpS* e = s->impl;
  if (!e) return;
  st->steps += e->steps;
  st->rhs_evals += e->rhs;
  st->err_fails += e->fails;
  st->last_step = e->hlast;
}

const mgStepperType mg_stepper_exp = {
    .name = "exp",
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
