/* CSV import and export of (chainage, value) irregularities, locale
 * independent: numbers written with "%.17g" (C locale is assumed for the
 * decimal point, as the library never calls setlocale) and read by a small
 * parser of our own. */
#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "guideway/irregularity_internal.h"
#include "maglev/limits.h"

/* parse one number of [-+]digits[.digits][e[-+]digits] (or inf/nan rejected);
 * returns pointer after it or NULL */
static const char* parse_num(const char* p, double* out) {
  const char* q = p;
  if (*q == '+' || *q == '-') q++;
  int nd = 0;
  while (isdigit((unsigned char)*q)) q++, nd++;
  if (*q == '.') {
    q++;
    while (isdigit((unsigned char)*q)) q++, nd++;
  }
  if (nd == 0) return NULL;
  if (*q == 'e' || *q == 'E') {
    const char* e = q + 1;
    if (*e == '+' || *e == '-') e++;
    if (!isdigit((unsigned char)*e)) return NULL;
    while (isdigit((unsigned char)*e)) e++;
    q = e;
  }
  char buf[128];
  size_t len = (size_t)(q - p);
  if (len >= sizeof(buf)) return NULL;
  memcpy(buf, p, len);
  buf[len] = 0;
  errno = 0;
  *out = strtod(buf, NULL);
  if (!isfinite(*out)) return NULL;
  return q;
}

/* append (x, y, line) to the growing columns; 0, or -1 when out of memory */
static int push_row(double** a, double** b, int** ln, int* cap, int n, double x, double y,
                    int line) {
  if (n == *cap) {
    int c = 2 * *cap;
    double* na = realloc(*a, (size_t)c * sizeof(double));
    if (!na) return -1;
    *a = na;
    double* nb = realloc(*b, (size_t)c * sizeof(double));
    if (!nb) return -1;
    *b = nb;
    int* nl = realloc(*ln, (size_t)c * sizeof(int));
    if (!nl) return -1;
    *ln = nl;
    *cap = c;
  }
  (*a)[n] = x;
  (*b)[n] = y;
  (*ln)[n] = line;
  return 0;
}

int mg_irr_read_columns(const char* path, double** pa, double** pb, int** plines, int* pn,
                        char* err, size_t errsz) {
  *pa = *pb = NULL;
  if (plines) *plines = NULL;
  *pn = 0;
  /* bounded: at most MG_LIMIT_TABLE_BYTES, lines of at most MG_LIMIT_LINE_BYTES
   * (a longer line, e.g. a long comment, is an error, not read in pieces),
   * no NUL bytes (an endless device of zeros is not a table of blank lines) */
  mguLines rd;
  char why[256];
  if (mgu_lines_open(&rd, path, MG_LIMIT_TABLE_BYTES, why, sizeof(why))) {
    snprintf(err, errsz, "%s: %s", path, why);
    return -1;
  }
  int cap = 1024, n = 0, seen = 0, rc = -1;
  double* a = malloc((size_t)cap * sizeof(double));
  double* b = malloc((size_t)cap * sizeof(double));
  int* ln = malloc((size_t)cap * sizeof(int));
  if (!a || !b || !ln) {
    snprintf(err, errsz, "%s: out of memory", path);
    goto done;
  }
  for (;;) {
    int r = mgu_lines_next(&rd, why, sizeof(why));
    if (r < 0) {
      snprintf(err, errsz, "%s: %s", path, why);
      goto done;
    }
    if (r == 0) break;
    if (rd.line > INT_MAX - 1) {
      snprintf(err, errsz, "%s: more than %d lines", path, INT_MAX - 1);
      goto done;
    }
    int line = (int)rd.line;
    const char* buf = rd.buf;
    const char* p = buf;
    while (*p == ' ' || *p == '\t') p++;
    if (*p == '#' || *p == '\n' || *p == '\r' || *p == 0) continue;
    double v[2];
    const char* q = parse_num(p, &v[0]);
    int ok = q != NULL;
    if (ok) {
      while (*q == ' ' || *q == '\t') q++;
      if (*q == ',' || *q == ';') q++;
      while (*q == ' ' || *q == '\t') q++;
      q = parse_num(q, &v[1]);
      ok = q != NULL;
      if (ok) {
        while (*q == ' ' || *q == '\t' || *q == '\r' || *q == '\n') q++;
        ok = *q == 0 || *q == '#';
      }
    }
    if (!ok) {
      if (!seen && !isdigit((unsigned char)*p) && *p != '-' && *p != '+' && *p != '.') {
        seen = 1; /* a header row */
        continue;
      }
      size_t l = strcspn(buf, "\r\n");
      if (l > 60) l = 60;
      snprintf(err, errsz, "%s:%d: non-numeric row '%.*s' (expected two numbers)", path, line,
               (int)l, buf);
      goto done;
    }
    seen = 1;
    if (push_row(&a, &b, &ln, &cap, n, v[0], v[1], line)) {
      snprintf(err, errsz, "%s:%d: out of memory", path, line);
      goto done;
    }
    n++;
  }
  if (n == 0) {
    snprintf(err, errsz, "%s:%ld: no data rows", path, rd.line);
    goto done;
  }
  rc = 0;
done:
  mgu_lines_close(&rd);
  if (rc) {
    free(a);
    free(b);
    free(ln);
    return -1;
  }
  *pa = a;
  *pb = b;
  *pn = n;
  if (plines)
    *plines = ln;
  else
    free(ln);
  return 0;
}

/* natural cubic spline second derivatives (tridiagonal, Thomas algorithm) */
static int spline_m(const double* x, const double* z, int n, double* m) {
  double* c = malloc((size_t)n * sizeof(double));
  if (!c) return -1;
  m[0] = 0;
  c[0] = 0;
  for (int i = 1; i < n - 1; i++) {
    double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    double rhs = 6.0 * ((z[i + 1] - z[i]) / h1 - (z[i] - z[i - 1]) / h0);
    double diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
    c[i] = h1 / diag;
    m[i] = (rhs - h0 * m[i - 1]) / diag;
  }
  m[n - 1] = 0;
  for (int i = n - 2; i >= 1; i--) m[i] -= c[i] * m[i + 1];
  free(c);
  return 0;
}

mgIrregularity* mg_irr_from_samples(const double* x, const double* z, int n, double dx,
                                    char* err, size_t errsz) {
  if (n < 4) {
    snprintf(err, errsz, "need at least 4 samples (got %d)", n);
    return NULL;
  }
  for (int i = 1; i < n; i++)
    if (!(x[i] > x[i - 1])) {
      snprintf(err, errsz, "row %d: chainage %.10g does not increase (previous %.10g)", i + 1,
               x[i], x[i - 1]);
      return NULL;
    }
  double len = x[n - 1] - x[0];
  if (!(dx > 0)) dx = len / (n - 1);
  double nd = floor(len / dx + 1e-9) + 1; /* in floating point before the cast */
  if (!(nd <= (double)MG_LIMIT_IRR_SAMPLES)) {
    snprintf(err, errsz,
             "%g m of profile at dx = %g m gives %.4g samples, exceeding the limit of %ld "
             "(MG_LIMIT_IRR_SAMPLES)",
             len, dx, nd, MG_LIMIT_IRR_SAMPLES);
    return NULL;
  }
  int nn = (int)nd;
  mgIrregularity* r = mgi_irr_alloc(x[0], dx, nn);
  double* m = malloc((size_t)n * sizeof(double));
  if (!r || !m || spline_m(x, z, n, m)) {
    mg_irr_free(r);
    free(m);
    snprintf(err, errsz, "out of memory");
    return NULL;
  }
  int i = 0;
  for (int j = 0; j < nn; j++) {
    double xj = x[0] + j * dx;
    while (i < n - 2 && xj > x[i + 1]) i++;
    double h = x[i + 1] - x[i], a = (x[i + 1] - xj) / h, b = (xj - x[i]) / h;
    double* t = r->tab + 3 * j;
    t[0] = a * z[i] + b * z[i + 1] + ((a * a * a - a) * m[i] + (b * b * b - b) * m[i + 1]) * h * h / 6;
    t[1] = (z[i + 1] - z[i]) / h - (3 * a * a - 1) * h / 6 * m[i] + (3 * b * b - 1) * h / 6 * m[i + 1];
    t[2] = a * m[i] + b * m[i + 1];
  }
  free(m);
  return r;
}

mgIrregularity* mg_irr_load_csv(const char* path, char* err, size_t errsz) {
  double *x, *z;
  int n, *ln;
  if (mg_irr_read_columns(path, &x, &z, &ln, &n, err, errsz)) return NULL;
  for (int i = 1; i < n; i++)
    if (!(x[i] > x[i - 1])) {
      snprintf(err, errsz, "%s:%d: chainage %.10g overlaps the previous row (%.10g at line %d)",
               path, ln[i], x[i], x[i - 1], ln[i - 1]);
      free(x);
      free(z);
      free(ln);
      return NULL;
    }
  free(ln);
  char msg[512];
  mgIrregularity* r = mg_irr_from_samples(x, z, n, 0.0, msg, sizeof(msg));
  if (!r) snprintf(err, errsz, "%s: %s", path, msg);
  free(x);
  free(z);
  return r;
}

int mg_irr_write_csv(const mgIrregularity* r, const char* path, const char* label, char* err,
                     size_t errsz) {
  FILE* f = fopen(path, "w");
  if (!f) {
    snprintf(err, errsz, "%s: cannot write: %s", path, strerror(errno));
    return -1;
  }
  fprintf(f, "# chainage [m], %s\n", label ? label : "value [m]");
  for (int j = 0; j < r->n; j++) {
    double x = r->x0 + j * r->dx, o[3] = {r->tab[3 * j], 0, 0};
    if (r->npillar || r->nstator) mgi_irr_discrete_add(r, x, o);
    fprintf(f, "%.17g,%.17g\n", x, o[0]);
  }
  if (fclose(f)) {
    snprintf(err, errsz, "%s: write error", path);
    return -1;
  }
  return 0;
}
