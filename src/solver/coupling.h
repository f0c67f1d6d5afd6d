/* The iteration of the partitioned vehicle-structure coupling within one
 * step (seed 000 §4, Fig. 6), split as GSL splits its iterative solvers:
 *   mg_coupling_set()     first guess of the structure motion at t_n+1
 *                         (the last step's, seed 000 §4);
 *   (the caller advances the vehicles with the guess and the structure with
 *    the vehicles' forces: a trial Yt, Vt, At)
 *   mg_coupling_test()    residual max |Yt - Yg| against the tolerance;
 *   mg_coupling_iterate() the next guess: relaxation none, fixed or Aitken's
 *                         dynamic relaxation (Irons & Tuck 1969).
 * Internal to src/solver; no allocation after create. */
#ifndef MAGLEV_SOLVER_COUPLING_H
#define MAGLEV_SOLVER_COUPLING_H

typedef struct mgCoupling {
  int n;                  /* structure unknowns */
  int relax;              /* mgtRelax */
  double omega0;          /* fixed relaxation factor / Aitken start */
  int maxit;              /* iterations per step */
  double tol;             /* m */
  double *Yg, *Vg, *Ag;   /* (n) the guess of the structure motion at t_n+1 */
  double *gr, *grp;       /* (n) residual and the previous residual */
  int it;                 /* iterations done in this step */
  double res;             /* m, last residual */
  int ires;               /* the unknown where it is largest */
  double w;               /* current relaxation factor */
} mgCoupling;

/* Allocate for n unknowns with the options (<= 0: the defaults of sim.h). */
int mg_coupling_create(int n, int relax, double omega, int maxit, double tol, mgCoupling** out);
void mg_coupling_free(mgCoupling* c);

/* First guess: the committed motion (Y, V, A); resets it, res and w. */
void mg_coupling_set(mgCoupling* c, const double* Y, const double* V, const double* A);

/* Residual of the trial Yt against the guess; 1 when converged (res <= tol). */
int mg_coupling_test(mgCoupling* c, const double* Yt);

/* The next guess from the trial (Yt, Vt, At) with the relaxation. */
void mg_coupling_iterate(mgCoupling* c, const double* Yt, const double* Vt, const double* At);

#endif
