/* The C side of the Python module maglev (python/maglev): the few functions
 * Python calls, over the public API, with plain structs and scalars only, so
 * that the cffi declarations (python/cffi_build.py, the same text) do not
 * depend on the layout of mgModel or mgData. Nothing here prints. */
#ifndef MAGLEV_PY_H
#define MAGLEV_PY_H

#include <stddef.h>

typedef struct mgSpec mgSpec;
typedef struct mgModel mgModel;

/* ---- the library as it is (public API, include/maglev) */
mgSpec* mg_spec_load(const char* path, int nset, const char* const* set, char* err, size_t errsz);
void mg_spec_free(mgSpec* spec);
mgModel* mg_compile(const mgSpec* spec, char* err, size_t errsz);
void mg_model_free(mgModel* m);
double mg_model_total_mass(const mgModel* m);
int mg_channel_describe(const mgModel* m, int k, char* buf, size_t bufsz);
const char* mg_channel_suggest(const mgModel* m, const char* name);
int mg_channels_select(const mgModel* m, int npat, const char* const* pat, int* sel);
const char* mg_strerror(int status);
const char* mg_status_key(int status);
unsigned mg_format_available(void);
int mg_format_parse(const char* s, unsigned* mask, char* err, size_t errsz);

/* ---- sizes and names */
typedef struct mgpySizes {
  int nbody, nroot, ndof, nx;  /* bodies, independent bodies, coordinates, states */
  int nmag_states, nsensor;    /* magnet and controller states, accelerometers */
  int nstructure_states;       /* monolithic structure states in x (0 else) */
  int nsd;                     /* structure unknowns (0: rigid) */
  int partitioned;             /* 1: partitioned vehicle-structure coupling */
  int nmag, nmagpt, ncontact, ncpt, nvehicle, nparam, npattern, nchan;
  double duration, rate, gravity; /* the scenario's */
} mgpySizes;

void mgpy_sizes(const mgModel* m, mgpySizes* z);
const char* mgpy_file(const mgModel* m);
const char* mgpy_chan_name(const mgModel* m, int k);
const char* mgpy_chan_unit(const mgModel* m, int k);
const char* mgpy_param_name(const mgModel* m, int p);
double mgpy_param_value(const mgModel* m, int p);
const char* mgpy_pattern(const mgModel* m, int i);
const char* mgpy_state_name(const mgModel* m, int i);
const char* mgpy_body_name(const mgModel* m, int b);
double mgpy_body_mass(const mgModel* m, int b);

/* ---- static loads (maglev check) */
typedef struct mgpyEq {
  int status;       /* MG_OK or the failure */
  int iterations;   /* Newton iterations */
  double residual;  /* scaled residual (g) */
  int method;       /* mgtEquilibrium used */
} mgpyEq;

typedef struct mgpyPoint {
  const char* name;   /* point (channel prefix) */
  const char* unit;   /* magnet unit */
  const char* model;  /* magnet model */
  double F0;          /* N, nominal force */
  double force;       /* N, static force along the axis */
  double vertical;    /* N, its vertical component */
  double gap;         /* m, static gap */
  int enabled;
} mgpyPoint;

typedef struct mgpyContact {
  const char* name;   /* contact point channel ("skid.N1") */
  double N;           /* N, static normal force */
} mgpyContact;

/* Static equilibrium of the mechanics (magnet, controller and sensor states
 * held; Newton, 200 iterations) as `maglev check`: the loads of every magnet
 * point (nmagpt) and contact point (ncpt). Returns 0, or -1 out of memory. */
int mgpy_static_loads(const mgModel* m, mgpyEq* eq, mgpyPoint* pts, mgpyContact* cts);

/* ---- linear analysis */
typedef struct mgpyMode {
  double re, im, freq_hz, damping, tau;
  int is_pair, eig_index, ndom;
  int dom_state[4];       /* state indices, largest first */
  double dom_share[4];    /* |v_i|^2 / sum |v_k|^2 */
} mgpyMode;

/* Equilibrium (method: mgtEquilibrium) and A = df/dx (nx x nx, column-major)
 * at it; x receives the equilibrium state (nx). Returns MG_OK or a status
 * with msg. */
int mgpy_linearize(const mgModel* m, int method, double* A, double* x, mgpyEq* eq, char* msg,
                   size_t msgsz);

/* Mode table (mg_modes_compute, sort: mgtModeSort) of A (n x n): modes (n),
 * *nmodes, eigenvalues wr, wi (n) and right eigenvectors vr (n x n, LAPACK
 * dgeev layout; may be NULL). Returns MG_OK or a status. */
int mgpy_modes(int n, const double* A, int sort, mgpyMode* modes, int* nmodes, double* wr,
               double* wi, double* vr);

/* The state space x' = A x + B u, y = C x + D u about the state x (nx, the
 * equilibrium of mgpy_linearize) with the inputs and outputs matching the
 * glob patterns (statespace.h, docs/linear-analysis.md). NULL with msg. */
typedef struct mgpySS mgpySS;
mgpySS* mgpy_ss_create(const mgModel* m, const double* x, int nin, const char* const* in, int nout,
                       const char* const* out, char* msg, size_t msgsz);
/* Numbers of inputs and outputs. */
void mgpy_ss_sizes(const mgpySS* s, int* nu, int* ny);
/* B (nx x nu), C (ny x nx), D (ny x nu), column-major, into caller arrays. */
void mgpy_ss_copy(const mgpySS* s, double* B, double* C, double* D);
/* Name and unit of input j, name of output i (its channel). */
const char* mgpy_ss_input(const mgpySS* s, int j);
const char* mgpy_ss_input_unit(const mgpySS* s, int j);
const char* mgpy_ss_output(const mgpySS* s, int i);
void mgpy_ss_free(mgpySS* s);

/* ---- simulation */
typedef struct mgpyStats {
  long steps, rhs_evals, jac_evals, lin_setups, err_fails, nonlin_iters, nonlin_fails, roots;
  double last_step, t_end;
  long samples;
  long cpl_steps, cpl_iters;  /* partitioned coupling */
  int cpl_iters_max;
  double cpl_res_max;
  long cpl_nonconv, ring_resets;
  double wall;                /* s, wall time of the run */
} mgpyStats;

typedef struct mgpyWarning {
  const char* key;
  const char* text;
  long count;
  double t_first, t_last;
  const char* element;
  double value;
} mgpyWarning;

typedef struct mgpyRun mgpyRun;

/* A run of m from its initial state recording the nsel channels sel; with
 * outdir also the files of `maglev run` (formats: MG_FORMAT_* mask, 0: the
 * model's). NULL with err. */
mgpyRun* mgpy_run_create(const mgModel* m, int nsel, const int* sel, const char* outdir,
                         unsigned formats, char* err, size_t errsz);

/* Simulate over [0, duration] at `rate` (<= 0: the model's values); returns
 * the status (MG_OK, MG_STOP_KINETIC or a failure with msg). The files, if
 * any, are written before it returns (file errors: *io_error = 1, msg). */
int mgpy_run(mgpyRun* r, double duration, double rate, mgpyStats* st, int* io_error, char* msg,
             size_t msgsz);

/* The recorded rows: rows x (nsel + 1) row-major doubles (t first). */
long mgpy_run_rows(const mgpyRun* r);
const double* mgpy_run_data(const mgpyRun* r);

/* The comfort indices of the last run: `"comfort": {...}` (comfort_run.h),
 * "" when the model has no comfort points. */
const char* mgpy_run_comfort_json(const mgpyRun* r);

/* The counted warnings of the run (up to maxw); returns their number. */
int mgpy_run_warnings(const mgpyRun* r, mgpyWarning* w, int maxw);

void mgpy_run_free(mgpyRun* r);

/* ---- statistics over realisations (include/maglev/stats.h) */
typedef struct mgpySampleStats {
  int n;                   /* finite values used */
  double mean, std;        /* std: divisor n - 1 */
  double mean_lo, mean_hi; /* Student-t interval of the mean */
  double min, max;
} mgpySampleStats;

/* mgu_sample_stats over x (n), npct percentiles pct (0..100) into q; work (n). */
int mgpy_sample_stats(const double* x, int n, double confidence, int npct, const double* pct,
                      double* work, mgpySampleStats* s, double* q, char* err, size_t errsz);

/* mgu_wilson_interval: p = k/n and its Wilson score interval. */
int mgu_wilson_interval(long k, long n, double confidence, double* p, double* lo, double* hi,
                        char* err, size_t errsz);

#endif
