/* Matrix files: MATLAB `load`-able dense text and MatrixMarket (see
 * include/maglev/linear.h). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/limits.h"
#include "maglev/linear.h"
#include "maglev/status.h"

static void set_err(char* err, size_t errsz, const char* path, int line, const char* msg) {
  if (!err || errsz == 0) return;
  if (line > 0)
    snprintf(err, errsz, "%s:%d: %s", path ? path : "(null)", line, msg);
  else
    snprintf(err, errsz, "%s: %s", path ? path : "(null)", msg);
}

/* one value, spelled so that MATLAB/Octave `load` reads it back exactly */
static int put_value(FILE* fp, double v) {
  if (isnan(v)) return fputs("NaN", fp);
  if (isinf(v)) return fputs(v > 0 ? "Inf" : "-Inf", fp);
  return fprintf(fp, "%.17g", v);
}

int mg_matrix_write_txt(const char* path, int nrow, int ncol, const double* A, char* err,
                        size_t errsz) {
  if (!path || nrow <= 0 || ncol <= 0 || !A) {
    set_err(err, errsz, path, 0, "invalid matrix or path");
    return MG_ERR_INPUT;
  }
  FILE* fp = fopen(path, "w");
  if (!fp) {
    set_err(err, errsz, path, 0, strerror(errno));
    return MG_ERR_IO;
  }
  int bad = 0;
  for (int i = 0; i < nrow && !bad; i++) {
    for (int j = 0; j < ncol && !bad; j++) {
      if (j > 0 && fputc(' ', fp) == EOF) bad = 1;
      if (!bad && put_value(fp, A[(size_t)j * nrow + i]) < 0) bad = 1;
    }
    if (!bad && fputc('\n', fp) == EOF) bad = 1;
  }
  if (fclose(fp) != 0) bad = 1;
  if (bad) {
    set_err(err, errsz, path, 0, "write failed");
    return MG_ERR_IO;
  }
  return MG_OK;
}

int mg_matrix_write_mtx(const char* path, int nrow, int ncol, const double* A, char* err,
                        size_t errsz) {
  if (!path || nrow <= 0 || ncol <= 0 || !A) {
    set_err(err, errsz, path, 0, "invalid matrix or path");
    return MG_ERR_INPUT;
  }
  size_t nnz = 0;
  for (size_t k = 0; k < (size_t)nrow * ncol; k++) {
    if (!isfinite(A[k])) {
      set_err(err, errsz, path, 0, "MatrixMarket cannot hold NaN or Inf");
      return MG_ERR_NONFINITE;
    }
    nnz += A[k] != 0;
  }
  FILE* fp = fopen(path, "w");
  if (!fp) {
    set_err(err, errsz, path, 0, strerror(errno));
    return MG_ERR_IO;
  }
  int bad = fprintf(fp,
                    "%%%%MatrixMarket matrix coordinate real general\n%% written by maglev\n"
                    "%d %d %zu\n",
                    nrow, ncol, nnz) < 0;
  for (int j = 0; j < ncol && !bad; j++)
    for (int i = 0; i < nrow && !bad; i++) {
      double v = A[(size_t)j * nrow + i];
      if (v != 0 && fprintf(fp, "%d %d %.17g\n", i + 1, j + 1, v) < 0) bad = 1;
    }
  if (fclose(fp) != 0) bad = 1;
  if (bad) {
    set_err(err, errsz, path, 0, "write failed");
    return MG_ERR_IO;
  }
  return MG_OK;
}

int mg_matrix_read_mtx(const char* path, int nrow, int ncol, double* A, char* err, size_t errsz) {
  if (!path || nrow <= 0 || ncol <= 0 || !A) {
    set_err(err, errsz, path, 0, "invalid matrix or path");
    return MG_ERR_INPUT;
  }
  /* bounded lines (limits.h): a longer line is an error, not read in pieces */
  mguLines rd;
  char why[256];
  if (mgu_lines_open(&rd, path, MG_LIMIT_TABLE_BYTES, why, sizeof(why))) {
    set_err(err, errsz, path, 0, why);
    return MG_ERR_IO;
  }
  memset(A, 0, sizeof(double) * (size_t)nrow * ncol);
  char obj[32], fmt[32], field[32], sym[32];
  const char* line = rd.buf;
  int lineno = 1, rc = MG_OK, r;
  if (mgu_lines_next(&rd, why, sizeof(why)) <= 0 ||
      sscanf(line, "%%%%MatrixMarket %31s %31s %31s %31s", obj, fmt, field, sym) != 4 ||
      strcmp(obj, "matrix") != 0 || strcmp(field, "real") != 0 || strcmp(sym, "general") != 0 ||
      (strcmp(fmt, "coordinate") != 0 && strcmp(fmt, "array") != 0)) {
    set_err(err, errsz, path, 1, "expected '%%MatrixMarket matrix coordinate|array real general'");
    mgu_lines_close(&rd);
    return MG_ERR_INPUT;
  }
  int coord = strcmp(fmt, "coordinate") == 0;
  /* size line after comments */
  long nr = 0, nc = 0, nz = 0;
  int got = 0;
  while ((r = mgu_lines_next(&rd, why, sizeof(why))) > 0) {
    lineno++;
    if (line[0] == '%' || line[strspn(line, " \t\r\n")] == '\0') continue;
    got = coord ? sscanf(line, "%ld %ld %ld", &nr, &nc, &nz) == 3
                : sscanf(line, "%ld %ld", &nr, &nc) == 2;
    break;
  }
  if (!got || nr != nrow || nc != ncol || (coord && (nz < 0 || nz > (long)nrow * ncol))) {
    set_err(err, errsz, path, lineno, r < 0 ? why : "size line missing or not the expected size");
    mgu_lines_close(&rd);
    return MG_ERR_INPUT;
  }
  long count = coord ? nz : (long)nrow * ncol;
  for (long k = 0; k < count && rc == MG_OK; k++) {
    if ((r = mgu_lines_next(&rd, why, sizeof(why))) <= 0) {
      set_err(err, errsz, path, lineno, r < 0 ? why : "unexpected end of file");
      rc = MG_ERR_INPUT;
      break;
    }
    lineno++;
    char* end;
    if (coord) {
      long i = 0, j = 0;
      int off = 0;
      if (sscanf(line, "%ld %ld %n", &i, &j, &off) < 2 || i < 1 || i > nrow || j < 1 || j > ncol) {
        set_err(err, errsz, path, lineno, "bad entry (row col value expected)");
        rc = MG_ERR_INPUT;
        break;
      }
      double v = strtod(line + off, &end);
      if (end == line + off) {
        set_err(err, errsz, path, lineno, "bad value");
        rc = MG_ERR_INPUT;
        break;
      }
      A[(size_t)(j - 1) * nrow + (size_t)(i - 1)] = v;
    } else {
      double v = strtod(line, &end);
      if (end == line) {
        set_err(err, errsz, path, lineno, "bad value");
        rc = MG_ERR_INPUT;
        break;
      }
      A[k] = v; /* array format is column-major */
    }
  }
  mgu_lines_close(&rd);
  return rc;
}
