/* maglev sweep: the parts of a parameter study (docs/cli.md "sweep").
 *   sweep_grid.c    axes: --vary (product), --zip (with the previous --vary),
 *                   --seeds (realisations, the fastest axis); run k -> values
 *   sweep_metric.c  the per-run metrics CHANNEL:STAT (the place for comfort
 *                   indices, issue #14)
 *   sweep_point.c   one run in a worker process, its result row
 *   sweep_ledger.c  the rows every rank appends (DIR/rows/), resume, the
 *                   deterministic merge into DIR/sweep.csv
 *   sweep_stats.c   statistics over the realisations of each point
 *   sweep_exec.c    worker processes on this machine, and ranks (MPI) */
#ifndef MAGLEV_TOOLS_SWEEP_H
#define MAGLEV_TOOLS_SWEEP_H

#include <stddef.h>

#include "maglev/data.h"
#include "maglev/model.h"
#include "maglev/spec.h"

#define SW_MAX_PARAM 16     /* varied parameters (--vary, --zip, the seed) */
#define SW_MAX_METRIC 64
#define SW_MAX_LIMIT 32
#define SW_MAX_PCT 16
#define SW_MAX_RUNS 1000000
#define SW_MAX_VALUES 100000
#define SW_MSG_MAX 1024

/* A varied parameter: its values (n, one per index of its axis). */
typedef struct SwParam {
  char* name;
  int n;
  double* v; /* (n) */
  int axis;  /* the axis it belongs to */
} SwParam;

/* An axis of the grid: the parameters [first, first + np) step together. */
typedef struct SwAxis {
  int first, np, n;
} SwAxis;

/* A per-run metric CHANNEL:STAT (sweep_metric.c). */
typedef struct SwMetric {
  const char* spec;            /* as given, the column name */
  char chan[MG_CHAN_NAME_MAX];
  int type;                    /* index into the metric types; SW_METRIC_COMFORT */
  int k;                       /* channel index (comfort metric: comfort point) in the run's model */
  int comfort;                 /* SW_METRIC_COMFORT: the comfort index (comfort_run.h) */
} SwMetric;
/* SwMetric.type of POINT:INDEX, a ride-comfort index of a comfort point
 * (docs/comfort.md), evaluated by the run's mgComfortRun, not per sample */
#define SW_METRIC_COMFORT (-2)

/* An exceedance limit: metric `metric` below (op '<') or above ('>') value. */
typedef struct SwLimit {
  const char* spec; /* as given, e.g. "mag.gap:min<0.004" */
  int metric;
  char op;
  double value;
} SwLimit;

typedef struct Sweep {
  const char* model;
  mgSpec* spec;      /* loaded once (edited in each worker); NULL: load per run */
  int nset;
  const char** set;  /* (nset + npar) the --set list, then room for the varied values */
  int npar, naxis;
  SwParam par[SW_MAX_PARAM];
  SwAxis axis[SW_MAX_PARAM];
  int seed_axis;     /* axis of --seeds (the last), -1 without */
  int nseeds;
  int nm;
  SwMetric mt[SW_MAX_METRIC];
  int nlim;
  SwLimit lim[SW_MAX_LIMIT];
  int npct;
  double pct[SW_MAX_PCT]; /* percentiles (0..100) of the statistics */
  double confidence;      /* level of the intervals (0.95) */
  const char* outdir;
  double duration, rate;  /* overrides (<= 0: the model's) */
  double metric_from;     /* s, the metrics read the samples at t >= metric_from (0) */
  unsigned formats;       /* MG_FORMAT_* of the runs (and of sweep.h5) */
  long nrun, npoint;      /* runs; points = runs / realisations */
  int rank, nrank;        /* MPI rank and size (0, 1 without) */
} Sweep;

/* ---- sweep_grid.c */
/* Parse "NAME=LIST" of --vary (zip = 0: a new axis) or --zip (zip = 1: the
 * previous axis); prints an error and returns -1. */
int sw_grid_add(Sweep* S, const char* arg, int zip);
/* --seeds N over parameter `name` starting at `base`: the last axis. */
int sw_grid_add_seeds(Sweep* S, const char* name, int n, double base);
/* Number of runs (product of the axes); -1 past SW_MAX_RUNS. */
long sw_grid_count(const Sweep* S);
/* Value of parameter p in run k. */
double sw_grid_value(const Sweep* S, long k, int p);
/* The definition of the runs (model, --set, parameters and values, metrics,
 * duration, rate) as text (the caller's, free), compared by --resume; NULL
 * when out of memory. */
char* sw_grid_definition(const Sweep* S);
void sw_grid_free(Sweep* S);

/* ---- sweep_metric.c */
/* Parse CHANNEL:STAT into mt; prints an error and returns -1. */
int sw_metric_parse(const char* arg, SwMetric* mt);
/* The STAT names, "min|max|..." */
const char* sw_metric_names(void);
/* Per-run accumulation of the metrics (one state for all of them). */
typedef struct SwMetricAcc SwMetricAcc;
SwMetricAcc* sw_metric_acc_create(const Sweep* S, double rate);
void sw_metric_acc_sample(SwMetricAcc* a, const mgModel* m, const mgData* d);
void sw_metric_acc_finish(SwMetricAcc* a, double* out); /* (nm) values, NaN without samples */
void sw_metric_acc_free(SwMetricAcc* a);

/* ---- sweep_point.c */
/* The result of one run, handed from the worker process to its parent. */
typedef struct SwResult {
  int status;         /* mg status of the run; SW_CRASHED: the worker died */
  double metric[SW_MAX_METRIC];
  char msg[SW_MSG_MAX];
  int exit_code;
} SwResult;
#define SW_CRASHED (-1000)
/* In the worker process: simulate run k into DIR/run_<k>/ and write the
 * result file; returns the exit code of the worker. */
int sw_point_run(const Sweep* S, long k);
/* In the parent: read (and remove) the result file of run k; -1 if none. */
int sw_point_result(const Sweep* S, long k, SwResult* r);

/* ---- sweep_ledger.c */
/* Prepare DIR (rank 0): create it, compare or write DIR/sweep_def.txt,
 * clear DIR/rows/ (resume 0: a new sweep), mark the runs already done
 * (resume 1: --resume, which first cuts an incomplete last line, drops the
 * rows of crashed runs and the timing lines of runs without a row; 2:
 * --merge, which changes nothing in the ledger, so that it may read the
 * ledger of a sweep still running: an incomplete last line is skipped);
 * done: nrun flags). Prints the error; returns an exit code. */
int sw_ledger_prepare(const Sweep* S, int resume, unsigned char* done, long* ndone);
/* Open this rank's row and timing files (append). */
typedef struct SwLedger SwLedger;
SwLedger* sw_ledger_open(const Sweep* S);
/* Append the row of run k (one write); timing: wall and CPU seconds. */
int sw_ledger_append(SwLedger* L, const Sweep* S, long k, const SwResult* r, double wall,
                     double cpu);
int sw_ledger_close(SwLedger* L);
/* Rank 0 after all ranks closed their files: merge every row file into
 * DIR/sweep.csv in run order (and DIR/sweep_timing.csv), the statistics
 * files, DIR/sweep.h5 with --format hdf5. Returns the exit code of the
 * sweep (worst status of all runs, output errors); nfail: the runs without
 * a status >= 0, nnotrun: of them, those without a row. */
int sw_ledger_merge(const Sweep* S, long* nfail, long* nnotrun);

/* ---- sweep_stats.c */
/* The merged table, as the statistics read it. */
typedef struct SwTable {
  long nrun;
  int* status;     /* (nrun) mg status, SW_CRASHED, or SW_MISSING */
  double* metric;  /* (nrun x nm) row-major */
  char** msg;      /* (nrun) */
} SwTable;
#define SW_MISSING (-2000)
/* Write DIR/sweep_stats.csv and DIR/sweep_exceed.csv (with --seeds), and
 * DIR/sweep.h5 with --format hdf5; 0 or -1 with err. */
int sw_stats_write(const Sweep* S, const SwTable* T, char* err, size_t errsz);

/* ---- sweep_exec.c */
/* Start MPI when run by mpirun (S->rank, S->nrank); 0 or -1. */
int sw_exec_init(Sweep* S, int* argc, char*** argv);
/* Rank 0 tells the others an exit code (also the result of a check that
 * only rank 0 makes); returns it on every rank. */
int sw_exec_share(const Sweep* S, int code);
/* Run the runs that are not done (done: nrun flags, read on rank 0) on
 * `jobs` worker processes per rank; every rank appends its rows. Returns
 * 0, or -1 when a rank could not run its share. */
int sw_exec_run(const Sweep* S, const unsigned char* done, long jobs);
/* Wait for every rank (without spinning). */
void sw_exec_barrier(const Sweep* S);
void sw_exec_finalize(const Sweep* S);
/* 1 when this binary was built with MPI. */
int sw_exec_has_mpi(void);

#endif
