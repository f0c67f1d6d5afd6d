/* Reading a run's output back: timeseries.csv (header row `name[unit]`, one
 * row per sample) and the dispatch to the HDF5/MAT readers. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "io/results_writer.h"
#include "maglev/limits.h"
#include "maglev/recorder.h"
#include "maglev/results.h"

/* one header cell "name[unit]" into name and unit */
static void split_header(const char* cell, size_t len, char* name, char* unit) {
  size_t nl = len;
  unit[0] = 0;
  if (len >= 2 && cell[len - 1] == ']') {
    const char* lb = memchr(cell, '[', len);
    const char* last = lb;
    while (lb) { /* the last '[' */
      last = lb;
      lb = memchr(lb + 1, '[', (size_t)(cell + len - lb - 1));
    }
    if (last) {
      nl = (size_t)(last - cell);
      size_t ul = len - nl - 2;
      if (ul >= MG_UNIT_MAX) ul = MG_UNIT_MAX - 1;
      memcpy(unit, last + 1, ul);
      unit[ul] = 0;
    }
  }
  if (nl >= MG_CHAN_NAME_MAX) nl = MG_CHAN_NAME_MAX - 1;
  memcpy(name, cell, nl);
  name[nl] = 0;
}

/* read a whole file; NULL with err */
static char* slurp(const char* path, size_t* len, char* err, size_t errsz) {
  char* b = NULL;
  char why[256];
  if (mgu_read_file(path, MG_LIMIT_TABLE_BYTES, &b, len, why, sizeof(why))) {
    snprintf(err, errsz, "%s: %s", path, why);
    return NULL;
  }
  return b;
}

int mg_results_read_csv(const char* path, mgResults** out, char* err, size_t errsz) {
  size_t len;
  char* text = slurp(path, &len, err, errsz);
  if (!text) return -1;
  char* eol = strchr(text, '\n');
  if (!eol || eol == text) {
    snprintf(err, errsz, "%s:1: expected a header row name[unit],...", path);
    free(text);
    return -1;
  }
  int ncol = 1;
  for (char* p = text; p < eol; p++) ncol += *p == ',';
  long nrow = 0;
  for (char* p = eol + 1; *p; p++) nrow += *p == '\n';
  if (len > 0 && text[len - 1] != '\n') nrow++; /* a last row without newline */
  mgResults* r = mg_results_alloc(ncol, nrow);
  if (!r) {
    free(text);
    snprintf(err, errsz, "%s: out of memory", path);
    return -1;
  }
  snprintf(r->source, sizeof(r->source), "%s", path);
  const char* c = text;
  for (int j = 0; j < ncol; j++) {
    const char* e = c;
    while (e < eol && *e != ',') e++;
    size_t cl = (size_t)(e - c);
    if (cl && c[cl - 1] == '\r') cl--;
    split_header(c, cl, r->name[j], r->unit[j]);
    c = e + 1;
  }
  char* p = eol + 1;
  long i = 0;
  for (; i < nrow && *p; i++) {
    for (int j = 0; j < ncol; j++) {
      char* e;
      errno = 0;
      double v = strtod(p, &e);
      if (e == p || (j < ncol - 1 ? *e != ',' : (*e != '\n' && *e != '\r' && *e != 0))) {
        snprintf(err, errsz, "%s:%ld: column %d (%s): not a number or wrong column count", path,
                 i + 2, j + 1, r->name[j]);
        mg_results_free(r);
        free(text);
        return -1;
      }
      r->data[(size_t)j * (size_t)nrow + (size_t)i] = v;
      p = e + 1;
      if (*e == '\r' && p[0] == '\n') p++;
    }
  }
  r->nrow = i;
  free(text);
  *out = r;
  return 0;
}

static int ends_with(const char* s, const char* suf) {
  size_t n = strlen(s), m = strlen(suf);
  return n >= m && !strcmp(s + n - m, suf);
}

static int is_file(const char* p) {
  struct stat st;
  return stat(p, &st) == 0 && S_ISREG(st.st_mode);
}

int mg_results_read(const char* path, mgResults** out, char* err, size_t errsz) {
  *out = NULL;
  struct stat st;
  if (!path || stat(path, &st) != 0) {
    snprintf(err, errsz, "%s: no such run directory or file", path ? path : "(null)");
    return -1;
  }
  char file[MG_PATH_MAX + 32];
  unsigned fmt = 0;
  if (S_ISDIR(st.st_mode)) {
    static const unsigned order[3] = {MG_FORMAT_CSV, MG_FORMAT_HDF5, MG_FORMAT_MAT};
    for (int i = 0; i < 3 && !fmt; i++) {
      snprintf(file, sizeof(file), "%s/%s", path, mg_format_file(order[i]));
      if (is_file(file)) fmt = order[i];
    }
    if (!fmt) {
      snprintf(err, errsz, "%s: no timeseries.csv, timeseries.h5 or timeseries.mat in it", path);
      return -1;
    }
  } else {
    snprintf(file, sizeof(file), "%s", path);
    fmt = ends_with(path, ".h5") || ends_with(path, ".hdf5") ? MG_FORMAT_HDF5
          : ends_with(path, ".mat")                         ? MG_FORMAT_MAT
                                                            : MG_FORMAT_CSV;
  }
  if (fmt == MG_FORMAT_CSV) return mg_results_read_csv(file, out, err, errsz);
  const mgResultsWriter* w = mg_results_writer(fmt);
  int rc = w->read(file, out, err, errsz);
  if (rc == 0) snprintf((*out)->source, sizeof((*out)->source), "%.*s", MG_PATH_MAX - 1, file);
  return rc;
}
