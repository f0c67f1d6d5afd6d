/* maglev: reading a run's output back (timeseries.csv, .h5 or .mat) into a
 * table of columns, for plots and spectra of recorded channels. The writers
 * are in the recorder (recorder.h); the layouts of the three files are in
 * docs/cli.md, "Output formats". */
#ifndef MAGLEV_RESULTS_H
#define MAGLEV_RESULTS_H

#include <stddef.h>

#include "maglev/model.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MG_UNIT_MAX 32 /* unit strings, including the terminating 0 */

/* The recorded columns of one run: column 0 is the time t [s]. */
typedef struct mgResults {
  int ncol;                        /* columns, the time included */
  long nrow;                       /* output samples */
  char (*name)[MG_CHAN_NAME_MAX];  /* (ncol) column names ("t", "frame.z", ...) */
  char (*unit)[MG_UNIT_MAX];       /* (ncol) SI units ("s", "m", ...) */
  double* data;                    /* (nrow x ncol) column-major: data[j * nrow + i] */
  char source[MG_PATH_MAX];        /* the file read */
} mgResults;

/* Read a run: `path` is a run directory (its timeseries.csv, else .h5, else
 * .mat) or one of those files (format from the extension). Returns 0 with
 * *out (the caller's, mg_results_free), or -1 with a message in err. */
int mg_results_read(const char* path, mgResults** out, char* err, size_t errsz);

/* Free a table (NULL is fine). */
void mg_results_free(mgResults* r);

/* Column index of `name` in r, or -1. */
int mg_results_find(const mgResults* r, const char* name);

/* Pointer to column j (nrow values). */
const double* mg_results_column(const mgResults* r, int j);

/* One variable of a MAT file for mg_mat_write: a real matrix (data, nrow x
 * ncol, column-major) or, with data NULL, a cell column of nrow strings. */
typedef struct mgMatVar {
  const char* name;        /* a valid MATLAB name */
  int nrow, ncol;
  const double* data;      /* (nrow x ncol) column-major, or NULL */
  const char* const* str;  /* (nrow) strings when data is NULL */
} mgMatVar;

/* Write nvar variables to a MATLAB level-5 file (libmatio; e.g. the A, B,
 * C, D matrices of `maglev linear`). Returns 0, or -1 with a reason in err
 * (also in a build without libmatio). */
int mg_mat_write(const char* path, int nvar, const mgMatVar* v, char* err, size_t errsz);

#ifdef __cplusplus
}
#endif
#endif
