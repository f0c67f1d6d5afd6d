/* `disturbances:` elements: time-shaped loads on a body's CG (seed 001
 * §2.1.3, eqs 12 and 16: the cross-wind side force F_w and yaw moment M_w).
 * A table shape reads `file:` (CSV, two columns t [s], factor; lines that do
 * not start with a number are skipped) or an inline `table: [[t, g], ...]`. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parse/spec_internal.h"

static const char* const dist_keys[] = {"name", "body",   "shape", "t0",    "T",      "force",
                                        "moment", "file", "table", "repeat", NULL};
static const char* const shape_names[] = {"cosine", "step", "table", NULL}; /* mgtDistShape */

/* append (t, g) to the disturbance's table */
static int tab_push(mgSpecDisturbance* d, int* cap, double t, double g) {
  if (d->ntab == *cap) {
    int nc = *cap ? 2 * *cap : 16;
    double* a = realloc(d->tab_t, (size_t)nc * sizeof(double));
    if (!a) return -1;
    d->tab_t = a;
    double* b = realloc(d->tab_g, (size_t)nc * sizeof(double));
    if (!b) return -1;
    d->tab_g = b;
    *cap = nc;
  }
  d->tab_t[d->ntab] = t;
  d->tab_g[d->ntab] = g;
  d->ntab++;
  return 0;
}

static int read_csv(mgLoad* L, mgYNode* fn, mgSpecDisturbance* d) {
  char path[2048];
  const char* file = fn->file ? fn->file : L->file;
  const char* slash = file ? strrchr(file, '/') : NULL;
  if (fn->str[0] == '/' || !slash)
    snprintf(path, sizeof(path), "%s", fn->str);
  else
    snprintf(path, sizeof(path), "%.*s/%s", (int)(slash - file), file, fn->str);
  FILE* f = fopen(path, "r");
  if (!f)
    return mg_yerr(fn, "file", L->err, MG_LOAD_ERRSZ, "cannot open '%s': %s", path,
                   strerror(errno));
  char line[512];
  int cap = 0, ln = 0, rc = 0;
  while (!rc && fgets(line, sizeof(line), f)) {
    ln++;
    char *p = line, *e;
    double t = strtod(p, &e);
    if (e == p) continue; /* header or comment */
    p = e;
    while (*p == ',' || *p == ' ' || *p == '\t' || *p == ';') p++;
    double g = strtod(p, &e);
    if (e == p)
      rc = mg_yerr(fn, "file", L->err, MG_LOAD_ERRSZ, "%s:%d: expected two numbers t, g", path,
                   ln);
    else if (tab_push(d, &cap, t, g))
      rc = mg_yerr(fn, "file", L->err, MG_LOAD_ERRSZ, "out of memory");
  }
  fclose(f);
  return rc;
}

static int read_inline(mgLoad* L, mgYNode* tn, mgSpecDisturbance* d) {
  if (mg_load_want_seq(L, tn, "table")) return -1;
  int cap = 0;
  for (int i = 0; i < tn->n; i++) {
    mgYNode* it = tn->item[i];
    if (it->kind != MG_YSEQ || it->n != 2)
      return mg_yerr(it, "table", L->err, MG_LOAD_ERRSZ, "expected a pair [t, g]");
    double t, g;
    if (mg_load_scalar(L, it->item[0], "table", &t) || mg_load_scalar(L, it->item[1], "table", &g))
      return -1;
    if (tab_push(d, &cap, t, g)) return mg_yerr(it, "table", L->err, MG_LOAD_ERRSZ, "out of memory");
  }
  return 0;
}

int mg_load_disturbance(mgLoad* L, mgYNode* m, int index) {
  mgSpec* s = L->spec;
  char name[MG_NAME_MAX] = "", ctx[128];
  mgYNode* nn = mg_ymap_get(m, "name");
  if (nn && mg_load_name_node(L, nn, "name", 1, name)) return -1;
  mg_load_context(ctx, sizeof(ctx), "disturbance", name, index);
  if (mg_load_want_map(L, m, "disturbances") || mg_load_keys(L, m, dist_keys, ctx)) return -1;
  if (!nn) return mg_yerr(m, "name", L->err, MG_LOAD_ERRSZ, "required key missing in %s", ctx);
  for (int i = 0; i < s->ndist; i++)
    if (strcmp(s->dist[i].name, name) == 0)
      return mg_yerr(nn, "name", L->err, MG_LOAD_ERRSZ,
                     "duplicate disturbance name '%s' (first at %s:%d)", name, s->dist[i].loc.file,
                     s->dist[i].loc.line);
  mgSpecDisturbance* d = mg_load_grow((void**)&s->dist, &L->cap_dist, s->ndist, sizeof(*d));
  if (!d) return mg_yerr(m, "name", L->err, MG_LOAD_ERRSZ, "out of memory");
  s->ndist++; /* owns its table from here on */
  memcpy(d->name, name, sizeof(name));
  d->loc = mg_load_loc(L, m);
  const double zero[3] = {0, 0, 0};
  if (mg_load_body_ref(L, m, "body", 0, ctx, &d->body) ||
      mg_load_enum(L, m, "shape", shape_names, MG_DIST_COSINE, &d->shape) ||
      mg_load_num(L, m, "t0", 0, 0, ctx, &d->t0) ||
      mg_load_num(L, m, "T", 0, MG_LD_NONNEG, ctx, &d->T) ||
      mg_load_vec3(L, m, "force", zero, 0, ctx, d->force) ||
      mg_load_vec3(L, m, "moment", zero, 0, ctx, d->moment))
    return -1;
  mgYNode* fn = mg_ymap_get(m, "file");
  mgYNode* tn = mg_ymap_get(m, "table");
  if (d->shape == MG_DIST_TABLE) {
    if ((fn != NULL) == (tn != NULL))
      return mg_yerr(m, "shape", L->err, MG_LOAD_ERRSZ,
                     "shape: table needs exactly one of file: and table: in %s", ctx);
    if (fn && fn->kind != MG_YSCALAR)
      return mg_yerr(fn, "file", L->err, MG_LOAD_ERRSZ, "expected a file name");
    if (fn ? read_csv(L, fn, d) : read_inline(L, tn, d)) return -1;
    mgYNode* at = fn ? fn : tn;
    if (d->ntab < 1)
      return mg_yerr(at, fn ? "file" : "table", L->err, MG_LOAD_ERRSZ, "the table is empty");
    for (int i = 1; i < d->ntab; i++)
      if (!(d->tab_t[i] > d->tab_t[i - 1]))
        return mg_yerr(at, fn ? "file" : "table", L->err, MG_LOAD_ERRSZ,
                       "table times must increase (point %d: %g after %g)", i + 1, d->tab_t[i],
                       d->tab_t[i - 1]);
  } else {
    if (fn || tn)
      return mg_yerr_key(m, fn ? "file" : "table", L->err, MG_LOAD_ERRSZ,
                         "only shape: table reads a table");
    if (d->shape == MG_DIST_COSINE && !(d->T > 0))
      return mg_yerr(m, "T", L->err, MG_LOAD_ERRSZ, "a cosine gust needs T > 0 in %s", ctx);
  }
  return 0;
}
