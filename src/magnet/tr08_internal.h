/* TR08 magnet kernels, internal: the compiled B-H curve, the generic
 * magnetic reluctance network (node potentials, Newton, banded Cholesky) and
 * the shared electrical equations. See include/maglev/tr08_magnet.h. */
#ifndef MAGLEV_SRC_MAGNET_TR08_INTERNAL_H
#define MAGLEV_SRC_MAGNET_TR08_INTERNAL_H

#include <stddef.h>

#include "maglev/tr08_magnet.h"

/* compiled B-H curve: knots, monotone cubic Hermite slopes, cumulative
 * integral of B over H at the knots; per segment k (H_k..H_k+1, width h_k,
 * t = (H - H_k)/h_k) the cubic B = B_k + t (c1 + t (c2 + t c3)) and its
 * integral W = W_k + t (q0 + t (q1 + t (q2 + t q3))) */
typedef struct mgBHCurve {
  int n;      /* knots; 0: linear */
  double mu;  /* H/m, linear iron permeability (n == 0) */
  double mu0; /* H/m, slope above the last knot */
  double* H;  /* (n) A/m */
  double* B;  /* (n) T */
  double* d;  /* (n) H/m, dB/dH at the knots */
  double* W;  /* (n) J/m^3, int_0^H_k B dh */
  double* ih; /* (n - 1) m/A, 1 / h_k */
  double *c1, *c2, *c3; /* (n - 1) T, the segments' cubic in t */
  double *q0, *q1, *q2, *q3; /* (n - 1) J/m^3, its integral over H in t */
} mgBHCurve;

/* Number of doubles a curve of table size n needs (12 n). */
size_t mg_bh_size(int n);

/* Compile t into c using mem (mg_bh_size doubles). MG_OK or MG_ERR_INPUT
 * (message in err). */
int mg_bh_init(mgBHCurve* c, const mgTr08BH* t, double mu0, double* mem, char* err, size_t errsz);

/* B(H) (T), dB/dH and W = int_0^H B dh (J/m^3), odd/even in H. */
double mg_bh_eval(const mgBHCurve* c, double H, double* dBdH, double* W);

/* mg_bh_eval starting the segment search at *seg (updated): a hunt from the
 * last segment, for warm-started iterations. */
double mg_bh_eval_seg(const mgBHCurve* c, double H, double* dBdH, double* W, int* seg);

/* branch kinds of the reluctance network */
enum { MG_BR_IRON, MG_BR_GAP, MG_BR_CONST };

/* A reluctance network: nn unknown node potentials (A), one implicit ground
 * node (index -1, potential 0), nb branches i -> j, each with flux phi_b (Wb)
 * driven by the MMF drop F_b = u_i - u_j + turns_b I_src(b):
 *   iron  phi = A B(F / len)                      (curve mat)
 *   gap   phi = P(s_gap) F, P = mu0 A / s_eff + (2 mu0 Le / pi) ln(1 + pi hf / (2 s))
 *   const phi = P F
 * Node equations: net flux out of every node = 0 (the stationarity of the
 * co-energy W' = sum_b int_0^F_b phi df, convex in u). */
typedef struct mgRelNet {
  int nn, nb, nsrc, ngap, kd, ldab;
  int *bi, *bj, *type, *mat, *src, *gap; /* (nb) */
  int* seg;                              /* (nb) last B-H table segment of each branch */
  double *A, *len, *Le, *P, *turns;      /* (nb) */
  double mu0, hf, slot_pitch, slot_width;
  const mgBHCurve* bh[2];
  double tol;
  int maxit;
  int builtin; /* 1: built-in banded Cholesky instead of LAPACK dpbtrf/dpbtrs */
  /* work */
  double *u, *ut, *du, *r, *ab; /* (nn), (nn), (nn), (nn), (ldab x nn) */
  double *F, *phi, *G, *w;      /* (nb) drop, flux, dphi/dF, co-energy */
  double *Pg, *dPg;             /* (nb) gap permeance and d/ds at the current gaps */
  double* X;                    /* (nn x nsrc) J^-1 dr/dI at the last solution */
  double* Ix;                   /* (nsrc) A, currents of the last solution */
  double* sx;                   /* (ngap) m, gaps of the last solution */
  double* dinv;                 /* (nn) 1 / U(j, j) of the built-in factor */
  int abvalid;                  /* ab holds a Jacobian factor near the last solution */
  double E;                     /* co-energy at u */
  int iterations;
  int cold;    /* 1: u is not a solution nearby (first solve, after a failure) */
  void* block; /* the one allocation */
} mgRelNet;

/* Allocate a network of nn nodes, nb branches, nsrc sources, ngap gaps. The
 * caller fills the branch arrays, then calls mg_relnet_finish. */
int mg_relnet_alloc(mgRelNet* n, int nn, int nb, int nsrc, int ngap);
void mg_relnet_free(mgRelNet* n);

/* Compute the bandwidth from the branches (call once after filling). */
void mg_relnet_finish(mgRelNet* n);

/* Gap permeance P (Wb/A) and dP/ds (Wb/(A m)) of a face of area A (m^2) and
 * edge length Le (m) at gap s (m). */
void mg_relnet_gap_perm(const mgRelNet* n, double A, double Le, double s, double* P, double* dP);

/* Solve for the node potentials at sources I (nsrc, A) and gaps s (ngap, m),
 * starting from the stored potentials. MG_OK, 1 (gap <= 0),
 * MG_ERR_NOCONVERGE, MG_ERR_LAPACK, MG_ERR_NONFINITE. */
int mg_relnet_solve(mgRelNet* n, const double* cur, const double* s);

/* After a solve: factor the Jacobian at the solution (also used by the next
 * solve's predictor) and X = J^-1 dr/dI. MG_OK or MG_ERR_LAPACK. */
int mg_relnet_sens(mgRelNet* n);

/* After a solve: force on gap k (N, attraction) accumulated into f[k] with
 * factor scale (f has ngap entries, zeroed by the caller). */
void mg_relnet_forces(const mgRelNet* n, double scale, double* f);

/* After a solve: flux linkage psi[g] = scale sum_{b in src g} turns_b phi_b. */
void mg_relnet_psi(const mgRelNet* n, double scale, double* psi);

/* After mg_relnet_sens: L (nsrc x nsrc, col-major) = scale (D - C^T X) and,
 * if dpsi_ds is not NULL, dpsi_ds (nsrc x ngap, col-major) = scale dpsi/ds. */
void mg_relnet_inductance(const mgRelNet* n, double scale, double* L, double* dpsi_ds);

/* One group's three-node cell of the coarse model solved on its own
 * (tr08_cell.c; node order b stator, a pole tip, c yoke; branches core, gap,
 * leakage, stator, yoke): the built-in path of the coarse model. */
typedef struct mgTr08Cell {
  double turns;                  /* turns per full pole */
  double A[5], len[5];           /* m^2, m: branch areas and lengths (iron; A[gap]: face) */
  double Le;                     /* m, edge length of the gap face (fringing) */
  double Pl;                     /* Wb/A, leakage permeance */
  const mgBHCurve *iron, *stator;
  double tol;
  int maxit;
  /* state and work */
  double u[3];                   /* A, node potentials (b, a, c) */
  double F[5], phi[5], G[5], w[5]; /* A, Wb, Wb/A, J: per branch at u */
  double Pg, dPg;                /* Wb/A, Wb/(A m): gap permeance and d/ds at the gap */
  double E;                      /* J, co-energy at u */
  double d[3], l[2];             /* L D L^T factor of the Jacobian: 1 / D, L */
  double Ix, sx;                 /* A, m: current and gap of the last solution */
  int seg[3];                    /* last B-H segment of core, stator, yoke */
  int fvalid;                    /* d, l factor a Jacobian near the last solution */
  int cold;                      /* 1: u is no solution nearby */
  int iterations;
} mgTr08Cell;

/* Set up the cell of a group whose gap face has edge length Le (m, per
 * equivalent pole) from p and the compiled curves bh (iron, stator). */
void mg_tr08_cell_init(mgTr08Cell* c, const mgTr08MagnetParams* p, const mgBHCurve bh[2],
                       double Le);

/* Forget the last solution (the next solve starts cold). */
void mg_tr08_cell_reset(mgTr08Cell* c);

/* Solve the cell at current cur (A) and gap s (m), with net's gap permeance
 * (mu0, fringing, Carter). MG_OK, 1 (s <= 0), MG_ERR_NOCONVERGE,
 * MG_ERR_LAPACK (Jacobian not positive definite), MG_ERR_NONFINITE. */
int mg_tr08_cell_solve(mgTr08Cell* c, const mgRelNet* net, double cur, double s);

/* After a solve: factor at the solution; the cell's inductance *L (H) and
 * dpsi/ds (Wb/m), per equivalent pole. MG_OK or MG_ERR_LAPACK. */
int mg_tr08_cell_sens(mgTr08Cell* c, double* L, double* dpsi_ds);

/* Electrical right-hand side shared by both models (see the public header):
 * per group psidot = (U - R Im)/(1 + R Ge), Ic = Im + Ge psidot, and
 * L dIm = psidot - dpsi_ds sdot (L ng x ng SPD, dpsi_ds ng x ns). work: ng*ng.
 * MG_OK or MG_ERR_LAPACK (L not positive definite). */
int mg_tr08_electrical(int ng, int ns, const double* R, const double* Ge, const double* Im,
                       const double* U, const double* L, const double* dpsi_ds, const double* sdot,
                       double* dIm, double* Ic, double* work);

/* Compile the iron and stator curves of p into bh using mem
 * (mg_bh_size(iron.n) + mg_bh_size(stator.n) doubles). */
int mg_tr08_bh_pair(const mgTr08MagnetParams* p, mgBHCurve bh[2], double* mem, char* err,
                    size_t errsz);

/* Coil resistance of group g (Ohm): R_pole times the group's turns / turns. */
double mg_tr08_group_resistance(const mgTr08MagnetParams* p, int g);

/* Face edge length (m) of pole k: 2 (w_k + l_core). */
double mg_tr08_pole_edge(const mgTr08MagnetParams* p, int k);

/* width factor of pole k: end_width for the end poles, else 1 */
double mg_tr08_pole_width_factor(const mgTr08MagnetParams* p, int k);

#endif
