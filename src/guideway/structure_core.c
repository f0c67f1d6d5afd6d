/* Guideway structures: spec defaults, compilation dispatch and the public
 * per-step functions (clipping, averaging, output points). */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "guideway/structure_impl.h"
#include "maglev/status.h"

void mg_struct_spec_default(mgStructSpec* spec) {
  memset(spec, 0, sizeof(*spec));
  spec->kind = MG_STRUCT_MODAL_SPANS;
  snprintf(spec->name, sizeof(spec->name), "structure");
  spec->element_length = 2.0;
  spec->damping.zeta[0] = spec->damping.zeta[1] = 0.03;  // seed 000 sec. 3.1
  spec->pivot_tol = 1e-9;
  spec->nline = 1;
  snprintf(spec->line[0].name, sizeof(spec->line[0].name), "main");
}

int mg_struct_spec_span_supports(mgStructSpec* spec) {
  if (spec->nspan + 1 + spec->nsup > MG_STRUCT_MAXSUP) return MG_ERR_INPUT;
  double x = 0.0;
  for (int i = 0; i <= spec->nspan; i++) {
    mgStructSupport* s = &spec->sup[spec->nsup++];
    memset(s, 0, sizeof(*s));
    s->x = x;
    s->fix = i == 0 ? MG_SUPPORT_PINNED : MG_SUPPORT_ROLLER;
    if (i < spec->nspan) x += spec->span[i].length;
  }
  return MG_OK;
}

void mg_struct_free(mgStructure* st) {
  if (!st) return;
  if (st->type && st->type->free) st->type->free(st->impl);
  free(st->M);
  free(st->dofname);
  free(st->omega);
  free(st->modekind);
  free(st);
}

int mg_struct_compile_type(const mgStructType* type, const mgStructSpec* spec, mgStructure** out,
                           char* err, size_t errsz) {
  *out = NULL;
  if (err && errsz) err[0] = 0;
  if (!type || !type->compile || !type->point || !type->integral || !type->load_point ||
      !type->load_uniform) {
    snprintf(err, errsz, "type: incomplete structure type");
    return MG_ERR_INPUT;
  }
  if (spec->nspan < 1 || spec->nspan > MG_STRUCT_MAXSPAN) {
    snprintf(err, errsz, "spans: need 1 to %d spans, got %d", MG_STRUCT_MAXSPAN, spec->nspan);
    return MG_ERR_INPUT;
  }
  double length = 0.0;
  for (int i = 0; i < spec->nspan; i++) {
    double L = spec->span[i].length;
    if (!(L > 0) || !isfinite(L)) {
      snprintf(err, errsz, "spans[%d]: span length must be positive, got %g m", i, L);
      return MG_ERR_INPUT;
    }
    length += L;
  }
  if (!isfinite(length)) {
    snprintf(err, errsz, "spans: the total length is not finite (%g m)", length);
    return MG_ERR_INPUT;
  }
  if (spec->nline < 1 || spec->nline > MG_STRUCT_MAXLINE) {
    snprintf(err, errsz, "lines: need 1 to %d lines, got %d", MG_STRUCT_MAXLINE, spec->nline);
    return MG_ERR_INPUT;
  }
  if (spec->nout < 0 || spec->nout > MG_STRUCT_MAXOUT) {
    snprintf(err, errsz, "outputs: at most %d output points", MG_STRUCT_MAXOUT);
    return MG_ERR_INPUT;
  }
  for (int k = 0; k < spec->nout; k++) {
    const mgStructOutput* o = &spec->out[k];
    if (o->line < 0 || o->line >= spec->nline || !(o->s >= 0 && o->s <= length)) {
      snprintf(err, errsz,
               "outputs: point '%s' (line %d, s = %g m) outside the structure (0..%g m)", o->name,
               o->line, o->s, length);
      return MG_ERR_INPUT;
    }
  }
  if (spec->ring && !(type->can_ring && type->nspan && type->span)) {
    snprintf(err, errsz, "ring: only a modal_spans structure can be a ring of recycled spans");
    return MG_ERR_INPUT;
  }
  mgStructure* st = calloc(1, sizeof(*st));
  if (!st) {
    snprintf(err, errsz, "out of memory");
    return MG_ERR_MEMORY;
  }
  st->type = type;
  st->ring = spec->ring != 0;
  memcpy(st->name, spec->name, sizeof(st->name));
  st->name[MG_STRUCT_NAMELEN - 1] = 0;
  st->length = length;
  st->nline = spec->nline;
  memcpy(st->line, spec->line, sizeof(st->line));
  st->nout = spec->nout;
  memcpy(st->out, spec->out, sizeof(st->out));
  int rc = type->compile(spec, st, err, errsz);
  if (rc == MG_OK && (!st->M || st->ndof < 1)) {
    snprintf(err, errsz, "type %s: compile left no system matrices", type->name);
    rc = MG_ERR_INPUT;
  }
  if (rc) {
    if (rc == MG_ERR_MEMORY && err && !err[0]) snprintf(err, errsz, "out of memory");
    mg_struct_free(st);
    return rc;
  }
  *out = st;
  return MG_OK;
}

int mg_struct_compile(const mgStructSpec* spec, mgStructure** out, char* err, size_t errsz) {
  const mgStructType* type = spec->type ? spec->type : mg_struct_type_for_kind(spec->kind);
  if (!type) {
    *out = NULL;
    snprintf(err, errsz, "type: unknown structure kind %d", (int)spec->kind);
    return MG_ERR_INPUT;
  }
  return mg_struct_compile_type(type, spec, out, err, errsz);
}

/* ---- builder functions for a type's compile() */

int mg_struct_set_system(mgStructure* st, int n, int kd) {
  if (n < 1 || kd < 0 || kd >= n) return MG_ERR_INPUT;
  free(st->M);
  free(st->dofname);
  size_t sz = (size_t)(kd + 1) * (size_t)n;
  st->M = calloc(3 * sz, sizeof(double));
  st->dofname = calloc((size_t)n, sizeof(mgDofName));
  if (!st->M || !st->dofname) return MG_ERR_MEMORY;
  st->C = st->M + sz;
  st->K = st->M + 2 * sz;
  st->ndof = n;
  st->kd = kd;
  st->ldab = kd + 1;
  return MG_OK;
}

double* mg_struct_M(mgStructure* st) { return st->M; }
double* mg_struct_C(mgStructure* st) { return st->C; }
double* mg_struct_K(mgStructure* st) { return st->K; }

void mg_struct_set_dofname(mgStructure* st, int i, const char* name) {
  if (i >= 0 && i < st->ndof) snprintf(st->dofname[i], sizeof(mgDofName), "%s", name);
}

int mg_struct_set_nfreq(mgStructure* st, int nfreq) {
  free(st->omega);
  free(st->modekind);
  st->omega = calloc((size_t)nfreq + 1, sizeof(double));
  st->modekind = calloc((size_t)nfreq + 1, sizeof(int));
  if (!st->omega || !st->modekind) return MG_ERR_MEMORY;
  st->nfreq = nfreq;
  return MG_OK;
}

void mg_struct_set_frequency(mgStructure* st, int i, double omega, int kind) {
  if (i < 0 || i >= st->nfreq) return;
  st->omega[i] = omega;
  st->modekind[i] = kind;
}

void mg_struct_set_rayleigh(mgStructure* st, double alpha, double beta) {
  st->alpha = alpha;
  st->beta = beta;
}

void mg_struct_set_impl(mgStructure* st, void* impl) { st->impl = impl; }
void* mg_struct_impl(const mgStructure* st) { return st->impl; }

const char* mg_struct_name(const mgStructure* st) { return st->name[0] ? st->name : "structure"; }
const char* mg_struct_type_name(const mgStructure* st) { return st->type->name; }
int mg_struct_ndof(const mgStructure* st) { return st->ndof; }
const char* mg_struct_dof_name(const mgStructure* st, int i) {
  return (i >= 0 && i < st->ndof) ? st->dofname[i] : NULL;
}
void mg_struct_system(const mgStructure* st, mgBandSystem* sys) {
  sys->n = st->ndof;
  sys->kd = st->kd;
  sys->ldab = st->ldab;
  sys->M = st->M;
  sys->C = st->C;
  sys->K = st->K;
}
double mg_struct_length(const mgStructure* st) { return st->length; }
int mg_struct_nline(const mgStructure* st) { return st->nline; }
int mg_struct_line_find(const mgStructure* st, const char* name) {
  for (int i = 0; i < st->nline; i++)
    if (strcmp(st->line[i].name, name) == 0) return i;
  return -1;
}
void mg_struct_rayleigh(const mgStructure* st, double* alpha, double* beta) {
  if (alpha) *alpha = st->alpha;
  if (beta) *beta = st->beta;
}
int mg_struct_nfreq(const mgStructure* st) { return st->nfreq; }
double mg_struct_omega(const mgStructure* st, int i, mgtModeKind* kind) {
  if (i < 0 || i >= st->nfreq) return NAN;
  if (kind) *kind = (mgtModeKind)st->modekind[i];
  return st->omega[i];
}

int mg_struct_load(const mgStructure* st, int line, double s, double len, double Fz, double Fy,
                   double* f) {
  if (line < 0 || line >= st->nline || !(len >= 0) || !isfinite(s)) return MG_ERR_INPUT;
  if (len == 0.0) {
    if (s >= 0.0 && s <= st->length) st->type->load_point(st, line, s, Fz, Fy, f);
    return MG_OK;
  }
  // seed 001 eq. (26): uniform over the magnet length; the part beyond the
  // structure ends rests on rigid ground and carries no load here
  double x1 = s - 0.5 * len, x2 = s + 0.5 * len;
  if (x1 < 0.0) x1 = 0.0;
  if (x2 > st->length) x2 = st->length;
  if (x2 > x1) st->type->load_uniform(st, line, x1, x2, Fz / len, Fy / len, f);
  return MG_OK;
}

/* point sample with the rigid ground (0) outside the structure */
static void sample_point(const mgStructure* st, int line, double x, const double* Y, double z[3],
                         double y[3]) {
  if (x < 0.0 || x > st->length) {
    z[0] = z[1] = z[2] = y[0] = y[1] = y[2] = 0.0;
    return;
  }
  st->type->point(st, line, x, Y, z, y);
}

int mg_struct_sample(const mgStructure* st, int line, double s, double len, const double* Y,
                     double z[3], double y[3]) {
  if (line < 0 || line >= st->nline || !(len >= 0) || !isfinite(s)) return MG_ERR_INPUT;
  double zz[3], yy[3];
  if (len == 0.0) {
    sample_point(st, line, s, Y, zz, yy);
  } else {
    // seed 001 eq. (38): deflection averaged over the magnet length; the
    // derivatives of the average are end differences (Leibniz rule)
    double h = 0.5 * len, za[3], ya[3], zb[3], yb[3];
    double x1 = s - h, x2 = s + h, iz = 0.0, iy = 0.0;
    if (x1 < 0.0) x1 = 0.0;
    if (x2 > st->length) x2 = st->length;
    if (x2 > x1) st->type->integral(st, line, x1, x2, Y, &iz, &iy);
    sample_point(st, line, s - h, Y, za, ya);
    sample_point(st, line, s + h, Y, zb, yb);
    zz[0] = iz / len;
    yy[0] = iy / len;
    zz[1] = (zb[0] - za[0]) / len;
    yy[1] = (yb[0] - ya[0]) / len;
    zz[2] = (zb[1] - za[1]) / len;
    yy[2] = (yb[1] - ya[1]) / len;
  }
  if (z) memcpy(z, zz, sizeof(zz));
  if (y) memcpy(y, yy, sizeof(yy));
  return MG_OK;
}

int mg_struct_sample3(const mgStructure* st, int line, double s, const double* Y,
                      const double* V, const double* A, double z[3][3], double y[3][3]) {
  if (line < 0 || line >= st->nline || !isfinite(s)) return MG_ERR_INPUT;
  const double* const v[3] = {Y, V, A};
  if (st->type->point3 && s >= 0.0 && s <= st->length) {
    st->type->point3(st, line, s, v, z, y);
    return MG_OK;
  }
  for (int k = 0; k < 3; k++) {
    int r = mg_struct_sample(st, line, s, 0.0, v[k], z[k], y[k]);
    if (r) return r;
  }
  return MG_OK;
}

int mg_struct_nout(const mgStructure* st) { return st->nout; }

int mg_struct_locate(const mgStructure* st, int line, double s, mgStructLoc* loc) {
  if (line < 0 || line >= st->nline || !isfinite(s)) return MG_ERR_INPUT;
  loc->line = line;
  loc->s = s;
  loc->state = 2;
  if (st->type->locate && s >= 0.0 && s <= st->length && st->type->locate(st, line, s, loc) == 0)
    loc->state = 1;
  return MG_OK;
}

int mg_struct_sample3_loc(const mgStructure* st, const mgStructLoc* loc, const double* Y,
                          const double* V, const double* A, double z[3][3], double y[3][3]) {
  if (loc->state == 1) {
    const double* const v[3] = {Y, V, A};
    st->type->point3_at(st, loc, v, z, y);
    return MG_OK;
  }
  const double* const v[3] = {Y, V, A};
  for (int k = 0; k < 3; k++) {
    if (!v[k]) {
      for (int d = 0; d < 3; d++) z[k][d] = y[k][d] = 0.0;
      continue;
    }
    int r = mg_struct_sample(st, loc->line, loc->s, 0.0, v[k], z[k], y[k]);
    if (r) return r;
  }
  return MG_OK;
}

int mg_struct_load_loc(const mgStructure* st, const mgStructLoc* loc, double Fz, double Fy,
                       double* f) {
  if (loc->state == 1) {
    st->type->load_point_at(st, loc, Fz, Fy, f);
    return MG_OK;
  }
  return mg_struct_load(st, loc->line, loc->s, 0.0, Fz, Fy, f);
}
int mg_struct_output_find(const mgStructure* st, const char* name) {
  for (int k = 0; k < st->nout; k++)
    if (strcmp(st->out[k].name, name) == 0) return k;
  return -1;
}
const char* mg_struct_output_name(const mgStructure* st, int k) {
  return (k >= 0 && k < st->nout) ? st->out[k].name : NULL;
}

int mg_struct_output_eval(const mgStructure* st, int k, const double* Y, const double* V,
                          const double* A, double out[6]) {
  if (k < 0 || k >= st->nout) return MG_ERR_INPUT;
  const mgStructOutput* o = &st->out[k];
  const double* v[3] = {Y, V, A};
  for (int i = 0; i < 3; i++) {
    double z[3] = {0, 0, 0}, y[3] = {0, 0, 0};
    if (v[i]) mg_struct_sample(st, o->line, o->s, 0.0, v[i], z, y);
    out[2 * i] = z[0];
    out[2 * i + 1] = y[0];
  }
  return MG_OK;
}

size_t mg_struct_static_work(const mgStructure* st) { return (size_t)st->ldab * (size_t)st->ndof; }

int mg_struct_static_solve(const mgStructure* st, double* f, double* work) {
  memcpy(work, st->K, mg_struct_static_work(st) * sizeof(double));
  lapack_int info = LAPACKE_dpbtrf(LAPACK_COL_MAJOR, 'U', st->ndof, st->kd, work, st->ldab);
  if (info > 0) return MG_ERR_SINGULAR;
  if (info < 0) return MG_ERR_LAPACK;
  info = LAPACKE_dpbtrs(LAPACK_COL_MAJOR, 'U', st->ndof, st->kd, 1, work, st->ldab, f, st->ndof);
  return info == 0 ? MG_OK : MG_ERR_LAPACK;
}

int mg_struct_span_info(const mgStructure* st, int k, int* dof0, int* ndof, double* x0,
                        double* length) {
  if (!st->type->span) return MG_ERR_INPUT;
  return st->type->span(st, k, dof0, ndof, x0, length);
}

/* seed 003: recycled spans; s mod length, split across the seam */
static double ring_local(const mgStructure* st, double s) {
  double L = st->length, r = fmod(s, L);
  return r < 0 ? r + L : r;
}

int mg_struct_ring_load(const mgStructure* st, int line, double s, double len, double Fz, double Fy,
                        double* f) {
  if (!isfinite(s) || !(len >= 0) || len > st->length) return MG_ERR_INPUT;
  double r = ring_local(st, s);
  int rc = mg_struct_load(st, line, r, len, Fz, Fy, f);
  // the parts clipped at either end re-enter at the other end
  if (rc == MG_OK && len > 0 && r + 0.5 * len > st->length)
    rc = mg_struct_load(st, line, r - st->length, len, Fz, Fy, f);
  if (rc == MG_OK && len > 0 && r - 0.5 * len < 0)
    rc = mg_struct_load(st, line, r + st->length, len, Fz, Fy, f);
  return rc;
}

int mg_struct_ring_sample(const mgStructure* st, int line, double s, double len, const double* Y,
                          double z[3], double y[3]) {
  if (!isfinite(s) || !(len >= 0) || len > st->length) return MG_ERR_INPUT;
  double r = ring_local(st, s), zs[3], ys[3], za[3], ya[3];
  int rc = mg_struct_sample(st, line, r, len, Y, zs, ys);
  // averages and end differences are linear in the pieces: add the images
  for (int img = -1; img <= 1 && rc == MG_OK; img += 2) {
    double ri = r + img * st->length;
    if (len > 0 && ri + 0.5 * len > 0 && ri - 0.5 * len < st->length) {
      rc = mg_struct_sample(st, line, ri, len, Y, za, ya);
      for (int d = 0; d < 3; d++) zs[d] += za[d], ys[d] += ya[d];
    }
  }
  if (z) memcpy(z, zs, sizeof(zs));
  if (y) memcpy(y, ys, sizeof(ys));
  return rc;
}

int mg_struct_ring_reset_span(const mgStructure* st, int k, double* Y, double* V) {
  int d0, nd;
  if (mg_struct_span_info(st, k, &d0, &nd, NULL, NULL)) return MG_ERR_INPUT;
  for (int i = d0; i < d0 + nd; i++) {
    if (Y) Y[i] = 0.0;
    if (V) V[i] = 0.0;
  }
  return MG_OK;
}

int mg_struct_is_ring(const mgStructure* st) { return st && st->ring; }

int mg_struct_nspan(const mgStructure* st) {
  return st && st->type->nspan ? st->type->nspan(st) : 0;
}
