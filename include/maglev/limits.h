/* maglev: the documented limits on inputs and run budgets, and the bounded
 * readers every file read goes through.
 *
 * Every size that an input determines is computed in a wide type (long or
 * double) and checked against one of these limits before anything is
 * allocated; a violation is an MG_ERR_INPUT with `file:line:col: key: ...
 * exceeds ...` (docs/reliability.md lists the limits with their reasons). */
#ifndef MAGLEV_LIMITS_H
#define MAGLEV_LIMITS_H

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- files */
#define MG_LIMIT_FILE_BYTES (64L << 20)   /* a YAML file: model, include, geometry, irregularity spec */
#define MG_LIMIT_TABLE_BYTES (512L << 20) /* a CSV table: profile, PSD table, timeseries, matrix */
#define MG_LIMIT_LINE_BYTES 65536L        /* one line of a CSV table, with its line end */

/* ---- model size (totals over the whole model after repeat and include) */
#define MG_LIMIT_INSTANCES 100000L /* element instances (bodies, magnets, ..., includes) */
#define MG_LIMIT_STRUCT_DOF 100000L /* modal structure: modes summed over the spans */
#define MG_LIMIT_FE_NODES 2000L     /* FE girder nodes (its eigen-analysis is dense: */
                                    /* 6 x 2000 equations hold a 1.15 GB matrix) */
#define MG_LIMIT_IRR_SAMPLES 10000000L /* samples of one irregularity profile (length/dx + 1) */
#define MG_LIMIT_IRR_WORK 2e10         /* harmonic synthesis: harmonics x samples */
#define MG_LIMIT_PILLARS 10000000L     /* discrete irregularities: pillars or stator packs */
#define MG_LIMIT_GEOM_LENGTH 1e7       /* m, length of one alignment element */
#define MG_LIMIT_CLOTHOID_STEPS 10000L /* quadrature intervals of one clothoid (turn/0.05 rad + length/200 m) */

/* ---- run budget (checked when a model is compiled and when a run starts) */
#define MG_LIMIT_ROWS 100000000L        /* output rows: duration x rate */
#define MG_LIMIT_FIXED_STEPS 1000000000L /* fixed-step steppers (rk4, partitioned): duration / dt */

/* Read the whole file at path into a NUL-terminated buffer (*text, malloc'd,
 * *len bytes without the NUL), refusing more than max bytes (a directory,
 * an endless device, a file that grows). Returns 0, or -1 with the reason
 * in err, without the path: "cannot open file: No such file or directory", "is a
 * directory", "larger than the limit of 67108864 bytes". */
int mgu_read_file(const char* path, long max, char** text, size_t* len, char* err, size_t errsz);

/* A line reader with limits on the line length and the bytes read. */
typedef struct mguLines {
  FILE* f;
  char* buf;   /* (MG_LIMIT_LINE_BYTES + 2) the current line, NUL-terminated */
  long line;   /* 1-based number of the current line */
  long bytes;  /* bytes read so far */
  long max;    /* bytes allowed in the file */
} mguLines;

/* Open path for mgu_lines_next (max: bytes allowed). Returns 0, or -1 with
 * the reason in err (as mgu_read_file). */
int mgu_lines_open(mguLines* r, const char* path, long max, char* err, size_t errsz);

/* The next line into r->buf (line end kept). Returns 1, 0 at the end of the
 * file, or -1 with the reason in err: "line N: longer than 65536 bytes",
 * "line N: NUL byte", "larger than the limit of ... bytes", "read error". */
int mgu_lines_next(mguLines* r, char* err, size_t errsz);

/* Close the reader (safe on a reader that failed to open). */
void mgu_lines_close(mguLines* r);

#ifdef __cplusplus
}
#endif
#endif
