/* Internal interface of the binary result writers (src/io): the recorder
 * spools every output row as raw doubles and, when the run is finished,
 * hands the rows and the run's metadata to each writer of a format the run
 * asked for. A writer is a small type object: its file name, a write() that
 * writes one complete file from an mgResultsData, and a read() that reads
 * such a file back (maglev plot, maglev psd). */
#ifndef MAGLEV_IO_RESULTS_WRITER_H
#define MAGLEV_IO_RESULTS_WRITER_H

#include <stddef.h>

#include "maglev/recorder.h"
#include "maglev/results.h"

/* A finished run, as the writers see it. */
typedef struct mgResultsData {
  int ncol;                      /* channels (without the time) */
  long nrow;                     /* output samples */
  const double* rows;            /* (nrow x (ncol + 1)) row-major: t, then the channels */
  const char* const* name;       /* (ncol) channel names */
  const char* const* unit;       /* (ncol) SI units */
  const char* const* desc;       /* (ncol) meanings (mg_channel_describe) */
  const char* model_file;        /* the model file name ("" if built in memory) */
  const char* model_text;        /* its text, NULL if unreadable */
  int nparam;
  const char* const* param_name; /* (nparam) model-file parameters */
  const double* param_value;     /* (nparam) their values */
  const char* summary_json;      /* the text of summary.json, NULL if none */
  const char* status;            /* the run's status key ("ok", "levitation_lost", ...) */
} mgResultsData;

typedef struct mgResultsWriter {
  unsigned format;               /* MG_FORMAT_* bit */
  const char* name;              /* "hdf5" */
  const char* file;              /* "timeseries.h5" */
  /* write the file at path; 0, or -1 with a message in err */
  int (*write)(const char* path, const mgResultsData* r, char* err, size_t errsz);
  /* read such a file into a table; 0, or -1 with a message in err */
  int (*read)(const char* path, mgResults** out, char* err, size_t errsz);
} mgResultsWriter;

/* The writers; their write/read report "not built" without the library. */
extern const mgResultsWriter mg_results_hdf5;
extern const mgResultsWriter mg_results_mat;

/* Writer of one format bit (HDF5 or MAT), or NULL. */
static inline const mgResultsWriter* mg_results_writer(unsigned format) {
  return format == MG_FORMAT_HDF5 ? &mg_results_hdf5 : format == MG_FORMAT_MAT ? &mg_results_mat : NULL;
}

/* A table of nrow x ncol (t first) with room for the names and units
 * (results_table.c); NULL when out of memory. */
mgResults* mg_results_alloc(int ncol, long nrow);

/* The CSV reader of timeseries.csv (results_read.c). */
int mg_results_read_csv(const char* path, mgResults** out, char* err, size_t errsz);

/* At the end of a run: map the spool file (nrow rows of ncol + 1 doubles),
 * fill an mgResultsData from the model, the selected channels and the
 * summary text, and write every binary format of `formats` to a temporary
 * of the output directory od (outfile.h), synced, for mg_outdir_commit to
 * rename. Returns 0, or -1 with a message in err. (results_spool.c) */
struct mgModel;
struct mgOutDir;
int mg_results_write_binary(const struct mgModel* m, struct mgOutDir* od, unsigned formats,
                            const char* spool, int ncol, const int* sel, long nrow,
                            const char* status, const char* summary_json, char* err,
                            size_t errsz);

#endif
