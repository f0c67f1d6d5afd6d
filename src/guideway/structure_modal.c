/* Simply supported spans by modal superposition (seed 001 sec. 2.3).
 *
 * Span k (start x0, length L) deflects as w(x,t) = sum_j b_j(t) sin(j pi xi),
 * xi = (x - x0)/L (eq. 34). Multiplying eq. (36) by gamma L / 2 gives the
 * diagonal system with generalised mass gamma L/2, stiffness
 * EI (j pi/L)^4 L/2, damping c L/2 (or 2 zeta omega_j gamma L/2) and
 * generalised force Q_j = int f sin(j pi xi) dx, evaluated analytically for
 * point and uniform (staircase) loads. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "guideway/structure_impl.h"
#include "maglev/limits.h"
#include "maglev/status.h"

#define MD(st) ((const mgModalData*)(st)->impl)

/* span containing x (left-closed; the last span also takes x = length) */
static int span_of(const mgStructure* st, double x) {
  int lo = 0, hi = MD(st)->nspan - 1;
  while (lo < hi) {
    int mid = (lo + hi + 1) / 2;
    if (x >= MD(st)->span_x0[mid])
      lo = mid;
    else
      hi = mid - 1;
  }
  return lo;
}

/* The modal kernels need sin(j pi xi), cos(j pi xi) for j = 1..n: they
 * step by angle addition from one sin and cos (rounding grows like j eps,
 * below 1e-14 for a hundred modes), where n library calls were 40 % of a
 * modal right-hand side. */

/* sum_j b_j (cos(j pi xa) - cos(j pi xb)) / j (b = NULL: accumulate
 * c (cos - cos) / j into q_j instead) */
static double cos_difference_sum(const double* b, int n, double xa, double xb, double c,
                                 double* q) {
  double ca1 = cos(M_PI * xa), sa1 = sin(M_PI * xa), cb1 = cos(M_PI * xb), sb1 = sin(M_PI * xb);
  double ca = ca1, sa = sa1, cb = cb1, sb = sb1, sum = 0.0;
  for (int j = 1; j <= n; j++) {
    if (b)
      sum += b[j - 1] * (ca - cb) / j;
    else
      q[j - 1] += c * (ca - cb) / j;
    double t = ca * ca1 - sa * sa1;
    sa = sa * ca1 + ca * sa1, ca = t;
    t = cb * cb1 - sb * sb1;
    sb = sb * cb1 + cb * sb1, cb = t;
  }
  return sum;
}

static void modal_point(const mgStructure* st, int line, double x, const double* Y, double z[3],
                        double y[3]) {
  (void)line;
  int k = span_of(st, x);
  double L = MD(st)->span_L[k], xi = (x - MD(st)->span_x0[k]) / L;
  const double* b = Y + MD(st)->span_off[k];
  double w = 0, w1 = 0, w2 = 0;
  double s1 = sin(M_PI * xi), c1 = cos(M_PI * xi), sn = s1, cs = c1;
  for (int j = 1; j <= MD(st)->span_nm[k]; j++) {
    double kj = j * M_PI / L;
    w += b[j - 1] * sn;
    w1 += b[j - 1] * kj * cs;
    w2 -= b[j - 1] * kj * kj * sn;
    double s2 = sn * c1 + cs * s1; /* angle addition: sin, cos of (j+1) pi xi */
    cs = cs * c1 - sn * s1;
    sn = s2;
  }
  z[0] = w, z[1] = w1, z[2] = w2;
  y[0] = y[1] = y[2] = 0.0;
}

/* the sums of modal_point for up to three DOF vectors (Y, V, A; NULL rows
 * are 0) with one recurrence from s1 = sin(pi xi), c1 = cos(pi xi): the same
 * operations in the same order, so the same values bit for bit as
 * modal_point */
static void point3_span(const mgStructure* st, int k, double s1, double c1,
                        const double* const Y[3], double z[3][3], double y[3][3]) {
  double L = MD(st)->span_L[k];
  int off = MD(st)->span_off[k], n = MD(st)->span_nm[k];
  const double* b0 = Y[0] ? Y[0] + off : NULL;
  const double* b1 = Y[1] ? Y[1] + off : NULL;
  const double* b2 = Y[2] ? Y[2] + off : NULL;
  double w[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  const double* b[3] = {b0, b1, b2};
  /* the recurrence in blocks of 64 modes, then one sum per vector */
  double sn = s1, cs = c1, tsn[64], tcs[64], tk[64];
  for (int j0 = 1; j0 <= n; j0 += 64) {
    int nb = n - j0 + 1 < 64 ? n - j0 + 1 : 64;
    for (int q = 0; q < nb; q++) {
      tsn[q] = sn, tcs[q] = cs, tk[q] = (j0 + q) * M_PI / L;
      double s2 = sn * c1 + cs * s1;
      cs = cs * c1 - sn * s1;
      sn = s2;
    }
    for (int v = 0; v < 3; v++) {
      if (!b[v]) continue;
      const double* bv = b[v] + j0 - 1;
      double a0 = w[v][0], a1 = w[v][1], a2 = w[v][2];
      for (int q = 0; q < nb; q++) {
        double kj = tk[q];
        a0 += bv[q] * tsn[q];
        a1 += bv[q] * kj * tcs[q];
        a2 -= bv[q] * kj * kj * tsn[q];
      }
      w[v][0] = a0, w[v][1] = a1, w[v][2] = a2;
    }
  }
  for (int v = 0; v < 3; v++)
    for (int d = 0; d < 3; d++) z[v][d] = w[v][d], y[v][d] = 0.0;
}

static void modal_point3(const mgStructure* st, int line, double x, const double* const Y[3],
                         double z[3][3], double y[3][3]) {
  (void)line;
  int k = span_of(st, x);
  double xi = (x - MD(st)->span_x0[k]) / MD(st)->span_L[k];
  point3_span(st, k, sin(M_PI * xi), cos(M_PI * xi), Y, z, y);
}

/* located point: the span (cell) and sin, cos of pi xi (c[0], c[1]), the
 * seeds of every recurrence at that point */
static int modal_locate(const mgStructure* st, int line, double x, mgStructLoc* loc) {
  (void)line;
  int k = span_of(st, x);
  double xi = (x - MD(st)->span_x0[k]) / MD(st)->span_L[k];
  loc->cell = k;
  loc->c[0] = sin(M_PI * xi);
  loc->c[1] = cos(M_PI * xi);
  return 0;
}

static void modal_point3_at(const mgStructure* st, const mgStructLoc* loc,
                            const double* const Y[3], double z[3][3], double y[3][3]) {
  point3_span(st, loc->cell, loc->c[0], loc->c[1], Y, z, y);
}

/* modal_load_point at a located point (the same operations) */
static void modal_load_point_at(const mgStructure* st, const mgStructLoc* loc, double Fz,
                                double Fy, double* f) {
  (void)Fy;
  int k = loc->cell;
  double* q = f + MD(st)->span_off[k];
  double s1 = loc->c[0], c1 = loc->c[1], sn = s1, cs = c1;
  for (int j = 1; j <= MD(st)->span_nm[k]; j++) {
    q[j - 1] += Fz * sn;
    double s2 = sn * c1 + cs * s1;
    cs = cs * c1 - sn * s1;
    sn = s2;
  }
}

static void modal_integral(const mgStructure* st, int line, double x1, double x2, const double* Y,
                           double* iz, double* iy) {
  (void)line;
  double sum = 0.0;
  for (int k = span_of(st, x1); k < MD(st)->nspan && MD(st)->span_x0[k] < x2; k++) {
    double L = MD(st)->span_L[k], a = x1 > MD(st)->span_x0[k] ? x1 : MD(st)->span_x0[k];
    double bnd = x2 < MD(st)->span_x0[k + 1] ? x2 : MD(st)->span_x0[k + 1];
    if (bnd <= a) continue;
    double xa = (a - MD(st)->span_x0[k]) / L, xb = (bnd - MD(st)->span_x0[k]) / L;
    sum += L / M_PI * cos_difference_sum(Y + MD(st)->span_off[k], MD(st)->span_nm[k], xa, xb, 0, NULL);
  }
  *iz = sum;
  *iy = 0.0;
}

static void modal_load_point(const mgStructure* st, int line, double x, double Fz, double Fy,
                             double* f) {
  (void)line, (void)Fy;
  int k = span_of(st, x);
  double xi = (x - MD(st)->span_x0[k]) / MD(st)->span_L[k];
  double* q = f + MD(st)->span_off[k];
  double s1 = sin(M_PI * xi), c1 = cos(M_PI * xi), sn = s1, cs = c1;
  for (int j = 1; j <= MD(st)->span_nm[k]; j++) {
    q[j - 1] += Fz * sn;
    double s2 = sn * c1 + cs * s1;
    cs = cs * c1 - sn * s1;
    sn = s2;
  }
}

/* eqs. (35)-(36): int_{x1}^{x2} q sin(j pi xi) dx, split at the supports */
static void modal_load_uniform(const mgStructure* st, int line, double x1, double x2, double qz,
                               double qy, double* f) {
  (void)line, (void)qy;
  for (int k = span_of(st, x1); k < MD(st)->nspan && MD(st)->span_x0[k] < x2; k++) {
    double L = MD(st)->span_L[k], a = x1 > MD(st)->span_x0[k] ? x1 : MD(st)->span_x0[k];
    double bnd = x2 < MD(st)->span_x0[k + 1] ? x2 : MD(st)->span_x0[k + 1];
    if (bnd <= a) continue;
    double xa = (a - MD(st)->span_x0[k]) / L, xb = (bnd - MD(st)->span_x0[k]) / L;
    cos_difference_sum(NULL, MD(st)->span_nm[k], xa, xb, qz * L / M_PI, f + MD(st)->span_off[k]);
  }
}

static void modal_free(void* impl) {
  mgModalData* d = impl;
  if (!d) return;
  free(d->span_x0);
  free(d->span_L);
  free(d->span_nm);
  free(d->span_off);
  free(d);
}

static int modal_nspan(const mgStructure* st) { return MD(st)->nspan; }

static int modal_span(const mgStructure* st, int k, int* dof0, int* ndof, double* x0,
                      double* length) {
  const mgModalData* d = MD(st);
  if (k < 0 || k >= d->nspan) return MG_ERR_INPUT;
  if (dof0) *dof0 = d->span_off[k];
  if (ndof) *ndof = d->span_nm[k];
  if (x0) *x0 = d->span_x0[k];
  if (length) *length = d->span_L[k];
  return MG_OK;
}

static int compile_modal(const mgStructSpec* spec, mgStructure* st, char* err, size_t errsz);

const mgStructType mg_struct_type_modal = {
    .name = "modal_spans",
    .kind = MG_STRUCT_MODAL_SPANS,
    .can_ring = 1,
    .compile = compile_modal,
    .free = modal_free,
    .point = modal_point,
    .point3 = modal_point3,
    .integral = modal_integral,
    .load_point = modal_load_point,
    .load_uniform = modal_load_uniform,
    .locate = modal_locate,
    .point3_at = modal_point3_at,
    .load_point_at = modal_load_point_at,
    .nspan = modal_nspan,
    .span = modal_span,
};

static int cmp_freq(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

static int compile_modal(const mgStructSpec* spec, mgStructure* st, char* err, size_t errsz) {
  int n = 0, ns = spec->nspan;
  /* the size first, in a wide type, against its limit (limits.h) */
  long total = 0;
  for (int k = 0; k < ns; k++) {
    long nm = spec->span[k].nmodes;
    if (nm > 0) total += nm;
    if (total > MG_LIMIT_STRUCT_DOF) {
      snprintf(err, errsz,
               "modes: the modes of spans 1..%d sum to more than %ld, the limit of a modal "
               "structure (MG_LIMIT_STRUCT_DOF)",
               k + 1, MG_LIMIT_STRUCT_DOF);
      return MG_ERR_INPUT;
    }
  }
  mgModalData* md = calloc(1, sizeof(*md));
  if (!md) return MG_ERR_MEMORY;
  st->impl = md;
  md->span_x0 = calloc((size_t)ns + 1, sizeof(double));
  md->span_L = calloc((size_t)ns + 1, sizeof(double));
  md->span_nm = calloc((size_t)ns + 1, sizeof(int));
  md->span_off = calloc((size_t)ns + 1, sizeof(int));
  if (!md->span_x0 || !md->span_L || !md->span_nm || !md->span_off) return MG_ERR_MEMORY;
  md->nspan = ns;
  md->span_x0[0] = 0.0;
  for (int k = 0; k < spec->nspan; k++) {
    const mgStructSpan* sp = &spec->span[k];
    if (!(sp->EI > 0) || !(sp->mass > 0) || sp->nmodes < 1 || !(sp->c >= 0) || !(sp->zeta >= 0)) {
      snprintf(err, errsz,
               "spans[%d]: need EI > 0, mass > 0, modes >= 1, c >= 0, zeta >= 0 (got EI = %g, "
               "mass = %g, modes = %d, c = %g, zeta = %g)",
               k, sp->EI, sp->mass, sp->nmodes, sp->c, sp->zeta);
      return MG_ERR_INPUT;
    }
    md->span_L[k] = sp->length;
    md->span_nm[k] = sp->nmodes;
    md->span_off[k] = n;
    md->span_x0[k + 1] = md->span_x0[k] + sp->length;
    n += sp->nmodes;
  }
  st->ndof = n;
  st->kd = 0;
  st->ldab = 1;
  st->M = calloc(3 * (size_t)n, sizeof(double));
  st->dofname = calloc((size_t)n, sizeof(mgDofName));
  st->omega = calloc((size_t)n, sizeof(double));
  st->modekind = calloc((size_t)n, sizeof(int));
  if (!st->M || !st->dofname || !st->omega || !st->modekind) return MG_ERR_MEMORY;
  st->C = st->M + n;
  st->K = st->M + 2 * n;
  for (int k = 0; k < spec->nspan; k++) {
    const mgStructSpan* sp = &spec->span[k];
    double L = sp->length;
    for (int j = 1; j <= sp->nmodes; j++) {
      int i = md->span_off[k] + j - 1;
      double kj = j * M_PI / L;
      double m = 0.5 * sp->mass * L, kk = 0.5 * sp->EI * kj * kj * kj * kj * L;
      double w = sqrt(kk / m);
      st->M[i] = m;
      st->K[i] = kk;
      st->C[i] = sp->c > 0 ? 0.5 * sp->c * L : 2.0 * sp->zeta * w * m;
      st->omega[i] = w;
      st->modekind[i] = MG_MODE_VERTICAL;
      snprintf(st->dofname[i], sizeof(mgDofName), "span%d.b%d", k + 1, j);
    }
  }
  qsort(st->omega, (size_t)n, sizeof(double), cmp_freq);
  st->nfreq = n;
  return MG_OK;
}
