/* maglev: standalone magnet kernels of the Transrapid TR08 levitation magnet
 * (seed 003, Schneider et al. ENOC 2022; detailed and simplified model after
 * its ref. [4], Schmid et al., IEEE Trans. Magn. 57(2), 2021, as far as that
 * paper's model can be reconstructed: see docs/tr08-parameters.md §5-6).
 *
 * Geometry (one magnet, one side of the vehicle; the 2-D model sums the left
 * and right magnets, i.e. doubles forces and keeps one circuit per side):
 * npole poles of pitch tau along x with alternating polarity, each with a
 * core (width w_core, height h_core, length l_core across the track) under a
 * pole shoe (face width w_pole), on a common yoke; above the air gap s the
 * slotted long-stator pack. The two end poles are half poles (inner half of a
 * full pole, end_width = 0.5) with the full turns, so that with equal gaps the
 * flux pattern is that of an infinite magnet (docs/tr08-parameters.md §5, end poles).
 * Poles are grouped into ngroup coils ("half magnets", 2 per standard magnet,
 * 3 per bow magnet), each with its own voltage, current and gap sensor.
 *
 * Two static maps (currents I, gaps s) -> forces, flux linkages psi, the
 * incremental inductance L = dpsi/dI and dpsi/ds:
 *   fine   one force per pole from a reluctance network (per pole: yoke, pole
 *          tip and stator nodes; core, gap, fringing, pole-to-pole leakage,
 *          yoke and stator segments; saturating iron from a B-H table),
 *          solved by Newton on the node magnetic potentials (banded Cholesky,
 *          LAPACK dpbtrf/dpbtrs, or optionally the same written out);
 *   coarse one force per coil group from the reduced circuit: the unit cell
 *          of the fine network under the antisymmetric pole pattern, times
 *          the group's number of equivalent full poles (docs/tr08-parameters.md §6).
 * Both share the electrical equations (per group g, magnetizing current Im
 * as the state, coil current Ic, eddy-current conductance Ge referred to the
 * coil, which puts a first-order flux lag behind the coil current):
 *   U = R Ic + dpsi/dt,   Ic = Im + Ge dpsi/dt,   psi = psi(Im, s)
 *   => dpsi/dt = (U - R Im) / (1 + R Ge),
 *      L dIm/dt = dpsi/dt - (dpsi/ds) ds/dt.
 * Ge = T_eddy / L_gg(I_ref, s_ref): at the reference point the flux lags the
 * coil current by T_eddy. All quantities SI; forces are attractions (> 0
 * pulls the magnet towards the stator, closing the gap). */
#ifndef MAGLEV_TR08_MAGNET_H
#define MAGLEV_TR08_MAGNET_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* A B-H curve: a table (monotone cubic interpolation, odd in H, continued
 * above the last point with slope mu0) or, with n == 0, linear iron. */
typedef struct mgTr08BH {
  int n;           /* number of table points (>= 2), or 0 for linear iron */
  const double* H; /* (n) A/m, strictly increasing, H[0] = 0 */
  const double* B; /* (n) T, strictly increasing, B[0] = 0 */
  double mu_r;     /* relative permeability of linear iron (n == 0) */
} mgTr08BH;

/* Geometry, winding, electrical and numerical parameters of one magnet. */
typedef struct mgTr08MagnetParams {
  int npole;         /* number of poles (even; 12 standard, 14 bow) */
  int ngroup;        /* number of coil groups (half magnets) */
  const int* group;  /* (npole) group index 0..ngroup-1 of each pole */
  double tau;        /* m, pole pitch */
  double w_pole;     /* m, pole-face (shoe) width along x, full pole */
  double w_core;     /* m, pole-core width along x, full pole */
  double l_core;     /* m, core and pole-face length across the track */
  double h_core;     /* m, pole-core height (flux path in the core) */
  double h_yoke;     /* m, yoke (back iron) thickness */
  double h_stator;   /* m, stator-pack yoke height above the slots */
  double l_stator;   /* m, stator-pack width across the track */
  double slot_pitch; /* m, stator slot pitch (Carter's factor) */
  double slot_width; /* m, stator slot opening; 0: smooth stator */
  double h_fringe;   /* m, pole side height open to fringing flux; 0: none */
  double h_leak;     /* m, effective height of the core-to-core leakage path; 0: none */
  double end_width;  /* end-pole width / full-pole width (core and face) */
  double end_turns;  /* end-pole turns / turns */
  double turns;      /* turns per full pole */
  double R_pole;   /* Ohm, resistance of one full-pole coil (group: sum over its poles, by turns) */
  double T_eddy;   /* s, eddy-current flux lag at the reference point; 0: none */
  double I_ref;    /* A, reference current for T_eddy */
  double s_ref;    /* m, reference gap for T_eddy */
  double mu0;      /* H/m, permeability of vacuum */
  mgTr08BH iron;   /* magnet iron (cores, yoke) */
  mgTr08BH stator; /* stator-pack iron */
  double newton_tol; /* node flux balance |r|_inf <= tol * max branch flux */
  int newton_maxit;  /* Newton iterations per solve */
  int band_solver;   /* MG_TR08_LAPACK (default) or MG_TR08_BUILTIN banded Cholesky */
} mgTr08MagnetParams;

/* Linear solver of the network Newton steps: LAPACK dpbtrf/dpbtrs, or the
 * same banded Cholesky written out (no per-call BLAS overhead; docs/tr08-parameters.md §9);
 * the coarse model's built-in path solves its independent group cells one
 * by one (3 x 3 tridiagonal, docs/tr08-parameters.md §6). */
enum { MG_TR08_LAPACK = 0, MG_TR08_BUILTIN = 1 };

/* Outputs of a static evaluation. Arrays are the caller's; the optional
 * ones may be NULL. nf = npole (fine) or ngroup (coarse). */
typedef struct mgTr08Result {
  double* force;   /* (nf) N, attraction of each pole (fine) or group (coarse) */
  double* psi;     /* (ngroup) Wb, flux linkage of each coil group; may be NULL */
  double* L;       /* (ngroup x ngroup) H, dpsi/dI, column-major; may be NULL */
  double* dpsi_ds; /* (ngroup x nf) Wb/m, dpsi_g/ds_k, column-major; may be NULL */
  double coenergy; /* J, magnetic co-energy W'(I, s) */
  int iterations;  /* Newton iterations used */
} mgTr08Result;

typedef struct mgTr08Fine mgTr08Fine;
typedef struct mgTr08Coarse mgTr08Coarse;

/* Fill p with the assumed TR08 defaults of docs/tr08-parameters.md: the
 * standard magnet (12 poles, groups 6 + 6) for bow == 0, the bow magnet
 * (14 poles, groups 5 + 5 + 4) otherwise; group map and B-H table point to
 * static data. */
void mg_tr08_magnet_defaults(mgTr08MagnetParams* p, int bow);

/* Check p; on failure write "tr08 magnet: <key>: <reason>" into err and
 * return MG_ERR_INPUT, else MG_OK. */
int mg_tr08_magnet_validate(const mgTr08MagnetParams* p, char* err, size_t errsz);

/* Pole-face centres x (npole, m) along the magnet, relative to the magnet
 * centre (end poles: centre of the kept inner part). */
void mg_tr08_pole_x(const mgTr08MagnetParams* p, double* x);

/* Force application points of the coarse model: face-area weighted centres
 * x (ngroup, m) of each group's poles, relative to the magnet centre. */
void mg_tr08_group_x(const mgTr08MagnetParams* p, double* x);

/* Number of equivalent full poles (face area / full face area) of group g. */
double mg_tr08_group_poles(const mgTr08MagnetParams* p, int g);

/* Create the fine (per-pole reluctance network) model; the workspace holds
 * everything an evaluation needs, including the last node potentials as the
 * next Newton start. Returns MG_OK, MG_ERR_INPUT, MG_ERR_MEMORY or a solver
 * error of the reference-point solve (for T_eddy). */
int mg_tr08_fine_create(const mgTr08MagnetParams* p, mgTr08Fine** out, char* err, size_t errsz);
void mg_tr08_fine_free(mgTr08Fine* w);

/* Static map of the fine model: magnetizing currents I (ngroup, A), pole gaps
 * s (npole, m) -> r (force per pole). Returns MG_OK, 1 if a gap is <= 0
 * (recoverable; outputs untouched), MG_ERR_NOCONVERGE, MG_ERR_LAPACK or
 * MG_ERR_NONFINITE. No allocation. */
int mg_tr08_fine_static(mgTr08Fine* w, const double* cur, const double* s, mgTr08Result* r);

/* Right-hand side of the fine model: states Im (ngroup, A), voltages U
 * (ngroup, V), pole gaps s and gap rates sdot (npole, m and m/s) -> dIm
 * (ngroup, A/s), coil currents Ic (ngroup, A; may be NULL), pole forces
 * force (npole, N; may be NULL). Return codes as mg_tr08_fine_static. */
int mg_tr08_fine_deriv(mgTr08Fine* w, const double* Im, const double* U, const double* s,
                       const double* sdot, double* dIm, double* Ic, double* force);

/* Eddy-current conductance Ge (ngroup, A/V) referred to each coil. */
const double* mg_tr08_fine_eddy_conductance(const mgTr08Fine* w);

/* Create the coarse (reduced circuit, one force per group) model. Returns as
 * mg_tr08_fine_create. */
int mg_tr08_coarse_create(const mgTr08MagnetParams* p, mgTr08Coarse** out, char* err, size_t errsz);
void mg_tr08_coarse_free(mgTr08Coarse* c);

/* Static map of the coarse model: I (ngroup, A), group gaps s (ngroup, m) ->
 * r (force per group; L diagonal; dpsi_ds (ngroup x ngroup) diagonal).
 * Return codes as mg_tr08_fine_static. */
int mg_tr08_coarse_static(mgTr08Coarse* c, const double* cur, const double* s, mgTr08Result* r);

/* Right-hand side of the coarse model, as mg_tr08_fine_deriv with s, sdot
 * and force per group (ngroup). */
int mg_tr08_coarse_deriv(mgTr08Coarse* c, const double* Im, const double* U, const double* s,
                         const double* sdot, double* dIm, double* Ic, double* force);

/* Eddy-current conductance Ge (ngroup, A/V) referred to each coil. */
const double* mg_tr08_coarse_eddy_conductance(const mgTr08Coarse* c);

/* Current of group g that gives the group force F (N) at gap s (m) in the
 * coarse model (safeguarded Newton, dF/dI = -dpsi/ds by reciprocity).
 * Returns MG_OK, MG_ERR_INPUT (F <= 0, s <= 0) or MG_ERR_NOCONVERGE. */
int mg_tr08_coarse_current(mgTr08Coarse* c, int g, double F, double s, double* current);

/* Monotone B-H interpolation of curve t at field strength H (A/m): returns
 * B (T); dBdH (H/m) and W = int_0^H B dh (J/m^3) if not NULL. For tests and
 * tools (tables up to 64 points); the models use the same routine. Returns
 * NaN for an invalid t. */
double mgu_tr08_bh(const mgTr08BH* t, double mu0, double H, double* dBdH, double* W);

#ifdef __cplusplus
}
#endif
#endif
