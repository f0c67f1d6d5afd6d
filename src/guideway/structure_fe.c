/* 3-D finite-element girder (seed 000 sec. 3.1, eq. (40)).
 *
 * Two-node Euler-Bernoulli beam elements along x with 6 DOF per node
 * (ux, uy, uz, rx, ry, rz): linear axial and torsion fields, Hermite cubic
 * bending fields in the vertical (x-z, EIy, slope duz/dx = -ry) and lateral
 * (x-y, EIz, slope duy/dx = rz) planes; consistent mass including the rotary
 * torsional mass rho Ip (Logan, "A First Course in the FEM", ch. 5).
 * Section properties are evaluated at the element midpoint. Restrained
 * support DOFs are ELIMINATED (no equation); springs are added to K.
 *
 * A guideway line sits at (ey, ez) from the axis on a rigid link, so its
 * displacement is u + r x u_rot: uz_line = uz + ey rx, uy_line = uy - ez rx,
 * and a line force (Fy, Fz) adds the torsional moment Mx = ey Fz - ez Fy.
 * Loads and samples use the same shape functions (reciprocity). */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "guideway/structure_impl.h"
#include "maglev/limits.h"
#include "maglev/status.h"

static const char* const dof_names[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};

#define FE(st) ((mgFeData*)(st)->impl)

/* element containing x: node a with node_x[a] <= x <= node_x[a+1] */
static int elem_of(const mgStructure* st, double x) {
  int lo = 0, hi = FE(st)->nnode - 2;
  while (lo < hi) {
    int mid = (lo + hi + 1) / 2;
    if (x >= FE(st)->node_x[mid])
      lo = mid;
    else
      hi = mid - 1;
  }
  return lo;
}

/* Shape-function coefficients of the line displacement at x in element a:
 * cz[d][k], cy[d][k] = d-th x-derivative (d = 0..2) of the line's vertical
 * and lateral displacement per unit of element DOF k (0..11). */
static void fe_coeffs(const mgStructure* st, int line, int a, double x, double cz[3][12],
                      double cy[3][12]) {
  double x0 = FE(st)->node_x[a], Le = FE(st)->node_x[a + 1] - x0, t = (x - x0) / Le;
  double ey = st->line[line].ey, ez = st->line[line].ez;
  // Hermite cubics N = (w1, w1', w2, w2') and their x-derivatives
  double H[3][4] = {
      {1 - 3 * t * t + 2 * t * t * t, Le * (t - 2 * t * t + t * t * t), 3 * t * t - 2 * t * t * t,
       Le * (-t * t + t * t * t)},
      {(-6 * t + 6 * t * t) / Le, 1 - 4 * t + 3 * t * t, (6 * t - 6 * t * t) / Le,
       -2 * t + 3 * t * t},
      {(-6 + 12 * t) / (Le * Le), (-4 + 6 * t) / Le, (6 - 12 * t) / (Le * Le), (-2 + 6 * t) / Le}};
  double Lin[3][2] = {{1 - t, t}, {-1 / Le, 1 / Le}, {0, 0}};
  for (int d = 0; d < 3; d++) {
    memset(cz[d], 0, 12 * sizeof(double));
    memset(cy[d], 0, 12 * sizeof(double));
    // vertical: uz = N1 uz_a - N2 ry_a + N3 uz_b - N4 ry_b, + ey rx
    cz[d][2] = H[d][0], cz[d][4] = -H[d][1], cz[d][8] = H[d][2], cz[d][10] = -H[d][3];
    cz[d][3] = ey * Lin[d][0], cz[d][9] = ey * Lin[d][1];
    // lateral: uy = N1 uy_a + N2 rz_a + N3 uy_b + N4 rz_b, - ez rx
    cy[d][1] = H[d][0], cy[d][5] = H[d][1], cy[d][7] = H[d][2], cy[d][11] = H[d][3];
    cy[d][3] = -ez * Lin[d][0], cy[d][9] = -ez * Lin[d][1];
  }
}

/* element DOF values from a (full or modal) DOF vector */
static void fe_gather(const mgStructure* st, int a, const double* Y, double u[12]) {
  for (int k = 0; k < 12; k++) {
    int e = FE(st)->eq[6 * a + k];
    if (e < 0) {
      u[k] = 0.0;
    } else if (FE(st)->nred == 0) {
      u[k] = Y[e];
    } else {
      double s = 0.0;
      for (int m = 0; m < FE(st)->nred; m++) s += FE(st)->phi[e + (size_t)m * FE(st)->nfull] * Y[m];
      u[k] = s;
    }
  }
}

/* add element nodal forces into a (full or modal) force vector */
static void fe_scatter(const mgStructure* st, int a, const double fe[12], double* f) {
  for (int k = 0; k < 12; k++) {
    int e = FE(st)->eq[6 * a + k];
    if (e < 0 || fe[k] == 0.0) continue;
    if (FE(st)->nred == 0)
      f[e] += fe[k];
    else
      for (int m = 0; m < FE(st)->nred; m++) f[m] += FE(st)->phi[e + (size_t)m * FE(st)->nfull] * fe[k];
  }
}

static void fe_point(const mgStructure* st, int line, double x, const double* Y, double z[3],
                     double y[3]) {
  int a = elem_of(st, x);
  double cz[3][12], cy[3][12], u[12];
  fe_coeffs(st, line, a, x, cz, cy);
  fe_gather(st, a, Y, u);
  for (int d = 0; d < 3; d++) {
    z[d] = y[d] = 0.0;
    for (int k = 0; k < 12; k++) z[d] += cz[d][k] * u[k], y[d] += cy[d][k] * u[k];
  }
}

/* fe_point of three DOF vectors (displacement, velocity, acceleration):
 * one element search and one set of shape-function coefficients */
static void fe_point3(const mgStructure* st, int line, double x, const double* const Y[3],
                      double z[3][3], double y[3][3]) {
  int a = elem_of(st, x);
  double cz[3][12], cy[3][12], u[12];
  fe_coeffs(st, line, a, x, cz, cy);
  for (int v = 0; v < 3; v++) {
    fe_gather(st, a, Y[v], u);
    for (int d = 0; d < 3; d++) {
      double zz = 0.0, yy = 0.0;
      for (int k = 0; k < 12; k++) zz += cz[d][k] * u[k], yy += cy[d][k] * u[k];
      z[v][d] = zz;
      y[v][d] = yy;
    }
  }
}

/* located points: element index and the coefficients cz (36) then cy (36) */
static int fe_locate(const mgStructure* st, int line, double x, mgStructLoc* loc) {
  if (MG_STRUCT_LOC_MAX < 72) return -1;
  int a = elem_of(st, x);
  double cz[3][12], cy[3][12];
  fe_coeffs(st, line, a, x, cz, cy);
  loc->cell = a;
  memcpy(loc->c, cz, sizeof(cz));
  memcpy(loc->c + 36, cy, sizeof(cy));
  return 0;
}

/* the element DOFs a line's vertical (uz, rx, ry) and lateral (uy, rx, rz)
 * shape functions touch (fe_coeffs leaves the others exactly zero) */
static const int KZ[6] = {2, 3, 4, 8, 9, 10};
static const int KY[6] = {1, 3, 5, 7, 9, 11};

/* fe_point3 on located coefficients (vectors may be NULL): the sums of
 * fe_point without their zero terms, in the same order (so the same values
 * bit for bit for finite DOF values) */
static void fe_point3_at(const mgStructure* st, const mgStructLoc* loc, const double* const Y[3],
                         double z[3][3], double y[3][3]) {
  const double(*cz)[12] = (const double(*)[12])loc->c;
  const double(*cy)[12] = (const double(*)[12])(loc->c + 36);
  double u[12];
  for (int v = 0; v < 3; v++) {
    if (!Y[v]) {
      for (int d = 0; d < 3; d++) z[v][d] = y[v][d] = 0.0;
      continue;
    }
    fe_gather(st, loc->cell, Y[v], u);
    for (int d = 0; d < 3; d++) {
      double zz = 0.0, yy = 0.0;
      for (int q = 0; q < 6; q++) zz += cz[d][KZ[q]] * u[KZ[q]], yy += cy[d][KY[q]] * u[KY[q]];
      z[v][d] = zz;
      y[v][d] = yy;
    }
  }
}

static void fe_load_point_at(const mgStructure* st, const mgStructLoc* loc, double Fz, double Fy,
                             double* f) {
  const double* cz0 = loc->c;
  const double* cy0 = loc->c + 36;
  double fe[12];
  for (int k = 0; k < 12; k++) fe[k] = Fz * cz0[k] + Fy * cy0[k];
  fe_scatter(st, loc->cell, fe, f);
}

/* 3-point Gauss-Legendre: exact for the cubic fields */
static const double gx[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
static const double gw[3] = {0.5555555555555556, 0.8888888888888888, 0.5555555555555556};

static void fe_integral(const mgStructure* st, int line, double x1, double x2, const double* Y,
                        double* iz, double* iy) {
  double sz = 0.0, sy = 0.0, cz[3][12], cy[3][12], u[12];
  for (int a = elem_of(st, x1); a < FE(st)->nnode - 1 && FE(st)->node_x[a] < x2; a++) {
    double lo = x1 > FE(st)->node_x[a] ? x1 : FE(st)->node_x[a];
    double hi = x2 < FE(st)->node_x[a + 1] ? x2 : FE(st)->node_x[a + 1];
    if (hi <= lo) continue;
    fe_gather(st, a, Y, u);
    for (int g = 0; g < 3; g++) {
      double x = 0.5 * (lo + hi) + 0.5 * (hi - lo) * gx[g], w = 0.5 * (hi - lo) * gw[g];
      fe_coeffs(st, line, a, x, cz, cy);
      for (int k = 0; k < 12; k++) sz += w * cz[0][k] * u[k], sy += w * cy[0][k] * u[k];
    }
  }
  *iz = sz;
  *iy = sy;
}

static void fe_load_point(const mgStructure* st, int line, double x, double Fz, double Fy,
                          double* f) {
  int a = elem_of(st, x);
  double cz[3][12], cy[3][12], fe[12];
  fe_coeffs(st, line, a, x, cz, cy);
  for (int k = 0; k < 12; k++) fe[k] = Fz * cz[0][k] + Fy * cy[0][k];
  fe_scatter(st, a, fe, f);
}

static void fe_load_uniform(const mgStructure* st, int line, double x1, double x2, double qz,
                            double qy, double* f) {
  double cz[3][12], cy[3][12], fe[12];
  for (int a = elem_of(st, x1); a < FE(st)->nnode - 1 && FE(st)->node_x[a] < x2; a++) {
    double lo = x1 > FE(st)->node_x[a] ? x1 : FE(st)->node_x[a];
    double hi = x2 < FE(st)->node_x[a + 1] ? x2 : FE(st)->node_x[a + 1];
    if (hi <= lo) continue;
    memset(fe, 0, sizeof(fe));
    for (int g = 0; g < 3; g++) {
      double x = 0.5 * (lo + hi) + 0.5 * (hi - lo) * gx[g], w = 0.5 * (hi - lo) * gw[g];
      fe_coeffs(st, line, a, x, cz, cy);
      for (int k = 0; k < 12; k++) fe[k] += w * (qz * cz[0][k] + qy * cy[0][k]);
    }
    fe_scatter(st, a, fe, f);
  }
}


/* ---------------------------------------------------------------- compile */

typedef struct {
  double A, Iy, Iz, J, Ip, E, G, rho, mx;
} mgSecProps;

/* section properties at x: stations interpolated linearly, then the depth law */
static void section_at(const mgStructSpec* spec, double x, mgSecProps* p) {
  const mgStructSection* s = spec->sec;
  int n = spec->nsec, i = 0;
  double w = 0.0;
  if (n == 1 || x <= s[0].x) {
    i = 0, w = 0.0;
  } else if (x >= s[n - 1].x) {
    i = n - 2, w = 1.0;
  } else {
    while (i < n - 2 && x > s[i + 1].x) i++;
    w = (x - s[i].x) / (s[i + 1].x - s[i].x);
  }
  const mgStructSection* a = &s[i];
  const mgStructSection* b = n > 1 ? &s[i + 1] : &s[i];
#define LERP(f) ((1 - w) * a->f + w * b->f)
  p->A = LERP(A), p->Iy = LERP(Iy), p->Iz = LERP(Iz), p->J = LERP(J), p->E = LERP(E);
  p->G = LERP(G), p->rho = LERP(rho), p->mx = LERP(mass_extra);
  p->Ip = (a->Ip > 0 && b->Ip > 0) ? LERP(Ip) : p->Iy + p->Iz;
#undef LERP
  if (spec->depth.enabled) {
    // parabolic haunch: h_pier at interior supports (span ends other than
    // the girder ends), h_mid at midspan, parabola in between
    double x0 = 0.0;
    int k = 0;
    while (k < spec->nspan - 1 && x > x0 + spec->span[k].length) x0 += spec->span[k++].length;
    double L = spec->span[k].length, xi = (x - x0) / L;
    int pier = xi < 0.5 ? (k > 0) : (k < spec->nspan - 1);
    double d = xi < 0.5 ? 1.0 - 2.0 * xi : 2.0 * xi - 1.0;
    double h = spec->depth.h_mid + (pier ? (spec->depth.h_pier - spec->depth.h_mid) * d * d : 0.0);
    double r = h / spec->depth.h_mid, rp = pow(r, spec->depth.p);
    p->A *= r, p->Iz *= r, p->mx *= r, p->J *= r * r, p->Iy *= rp, p->Ip *= rp;
  }
}

static int cmp_dbl(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

/* Rayleigh coefficients from damping ratios z1, z2 at w1, w2:
 * zeta(w) = alpha/(2w) + beta w/2 */
static int rayleigh(double w1, double w2, double z1, double z2, double* alpha, double* beta) {
  double den = w2 * w2 - w1 * w1;
  if (!(fabs(den) > 0)) return -1;
  *beta = 2.0 * (z2 * w2 - z1 * w1) / den;
  *alpha = 2.0 * w1 * w2 * (z1 * w2 - z2 * w1) / den;
  return 0;
}

static void fe_free(void* impl) {
  mgFeData* d = impl;
  if (!d) return;
  free(d->node_x);
  free(d->eq);
  free(d->phi);
  free(d);
}

static int compile_fe(const mgStructSpec* spec, mgStructure* st, char* err, size_t errsz);

const mgStructType mg_struct_type_fe = {
    .name = "fe_girder",
    .kind = MG_STRUCT_FE_GIRDER,
    .compile = compile_fe,
    .free = fe_free,
    .point = fe_point,
    .integral = fe_integral,
    .point3 = fe_point3,
    .load_point = fe_load_point,
    .load_uniform = fe_load_uniform,
    .locate = fe_locate,
    .point3_at = fe_point3_at,
    .load_point_at = fe_load_point_at,
};

static int compile_fe(const mgStructSpec* spec, mgStructure* st, char* err, size_t errsz) {
  st->impl = calloc(1, sizeof(mgFeData));
  if (!st->impl) return MG_ERR_MEMORY;
  double L = st->length;
  // validate sections
  if (spec->nsec < 1 || spec->nsec > MG_STRUCT_MAXSEC) {
    snprintf(err, errsz, "section: need 1 to %d section stations, got %d", MG_STRUCT_MAXSEC,
             spec->nsec);
    return MG_ERR_INPUT;
  }
  for (int i = 0; i < spec->nsec; i++) {
    const mgStructSection* s = &spec->sec[i];
    const char* bad = NULL;
    double v = 0;
    if (!(s->A > 0))
      bad = "A", v = s->A;
    else if (!(s->Iy > 0))
      bad = "Iy", v = s->Iy;
    else if (!(s->Iz > 0))
      bad = "Iz", v = s->Iz;
    else if (!(s->J > 0))
      bad = "J", v = s->J;
    else if (!(s->E > 0))
      bad = "E", v = s->E;
    else if (!(s->G > 0))
      bad = "G", v = s->G;
    else if (!(s->rho > 0))
      bad = "rho", v = s->rho;
    else if (!(s->Ip >= 0))
      bad = "Ip", v = s->Ip;
    else if (!(s->mass_extra >= 0))
      bad = "mass_extra", v = s->mass_extra;
    if (bad) {
      snprintf(err, errsz, "sections[%d]: %s must be positive, got %g", i, bad, v);
      return MG_ERR_INPUT;
    }
    if (i > 0 && !(s->x > spec->sec[i - 1].x)) {
      snprintf(err, errsz, "sections[%d]: station x = %g m must exceed the previous one (%g m)", i,
               s->x, spec->sec[i - 1].x);
      return MG_ERR_INPUT;
    }
  }
  if (spec->depth.enabled &&
      (!(spec->depth.h_pier > 0) || !(spec->depth.h_mid > 0) || !(spec->depth.p > 0))) {
    snprintf(err, errsz, "depth_law: h_pier, h_mid and p must be positive");
    return MG_ERR_INPUT;
  }
  if (!(spec->element_length > 0)) {
    snprintf(err, errsz, "element_length: must be positive, got %g m", spec->element_length);
    return MG_ERR_INPUT;
  }
  if (spec->nsup < 1 || spec->nsup > MG_STRUCT_MAXSUP) {
    snprintf(err, errsz, "supports: need 1 to %d supports, got %d", MG_STRUCT_MAXSUP, spec->nsup);
    return MG_ERR_INPUT;
  }
  double tolx = 1e-9 * L;
  for (int i = 0; i < spec->nsup; i++) {
    const mgStructSupport* s = &spec->sup[i];
    if (!(s->x >= -tolx && s->x <= L + tolx)) {
      snprintf(err, errsz, "supports[%d]: x = %g m outside the girder (0..%g m)", i, s->x, L);
      return MG_ERR_INPUT;
    }
    for (int d = 0; d < 6; d++)
      if (!(s->k[d] >= 0)) {
        snprintf(err, errsz, "supports[%d]: spring k_%s = %g must be >= 0", i, dof_names[d],
                 s->k[d]);
        return MG_ERR_INPUT;
      }
  }
  // mesh: breakpoints at girder ends, span ends and supports
  int nbp = 0;
  double bp[2 * MG_STRUCT_MAXSPAN + MG_STRUCT_MAXSUP + 2];
  double x = 0.0;
  bp[nbp++] = 0.0;
  for (int k = 0; k < spec->nspan; k++) bp[nbp++] = (x += spec->span[k].length);
  for (int i = 0; i < spec->nsup; i++) bp[nbp++] = fmin(fmax(spec->sup[i].x, 0.0), L);
  qsort(bp, (size_t)nbp, sizeof(double), cmp_dbl);
  int m = 0;
  for (int i = 0; i < nbp; i++)
    if (m == 0 || bp[i] - bp[m - 1] > tolx) bp[m++] = bp[i];
  nbp = m;
  /* the node count in floating point against its limit before any cast
   * (an element length of 1e-300 m would give 1e302 elements) */
  double nnode_d = 1;
  for (int i = 0; i + 1 < nbp; i++) nnode_d += ceil((bp[i + 1] - bp[i]) / spec->element_length - 1e-9);
  if (!(nnode_d <= (double)MG_LIMIT_FE_NODES)) {
    snprintf(err, errsz,
             "element_length: %g m on %g m of girder gives %.4g nodes, exceeding the limit of %ld "
             "(MG_LIMIT_FE_NODES)",
             spec->element_length, L, nnode_d, MG_LIMIT_FE_NODES);
    return MG_ERR_INPUT;
  }
  int nnode = (int)nnode_d;
  FE(st)->nnode = nnode;
  FE(st)->node_x = malloc((size_t)nnode * sizeof(double));
  FE(st)->eq = malloc(6 * (size_t)nnode * sizeof(int));
  if (!FE(st)->node_x || !FE(st)->eq) return MG_ERR_MEMORY;
  int nn = 0;
  FE(st)->node_x[nn++] = 0.0;
  for (int i = 0; i + 1 < nbp; i++) {
    int ne = (int)ceil((bp[i + 1] - bp[i]) / spec->element_length - 1e-9);
    for (int e = 1; e <= ne; e++)
      FE(st)->node_x[nn++] = e == ne ? bp[i + 1] : bp[i] + (bp[i + 1] - bp[i]) * e / ne;
  }
  // restraints and springs per node
  unsigned* fix = calloc((size_t)nnode, sizeof(unsigned));
  double* spring = calloc(6 * (size_t)nnode, sizeof(double));
  if (!fix || !spring) {
    free(fix), free(spring);
    return MG_ERR_MEMORY;
  }
  for (int i = 0; i < spec->nsup; i++) {
    int best = 0;
    for (int a = 1; a < nnode; a++)
      if (fabs(FE(st)->node_x[a] - spec->sup[i].x) < fabs(FE(st)->node_x[best] - spec->sup[i].x)) best = a;
    fix[best] |= spec->sup[i].fix;
    for (int d = 0; d < 6; d++) spring[6 * best + d] += spec->sup[i].k[d];
  }
  int neq = 0;
  for (int a = 0; a < nnode; a++)
    for (int d = 0; d < 6; d++) FE(st)->eq[6 * a + d] = (fix[a] & (1u << d)) ? -1 : neq++;
  free(fix);
  if (neq == 0) {
    free(spring);
    snprintf(err, errsz, "supports: every DOF is restrained");
    return MG_ERR_INPUT;
  }
  int kd = 0;
  for (int a = 0; a + 1 < nnode; a++) {
    int lo = neq, hi = -1;
    for (int k = 0; k < 12; k++) {
      int e = FE(st)->eq[6 * a + k];
      if (e >= 0) lo = e < lo ? e : lo, hi = e > hi ? e : hi;
    }
    if (hi - lo > kd) kd = hi - lo;
  }
  int ldab = kd + 1;
  size_t nb = (size_t)ldab * (size_t)neq;
  double* M = calloc(3 * nb, sizeof(double));
  if (!M) {
    free(spring);
    return MG_ERR_MEMORY;
  }
  double *C = M + nb, *K = M + 2 * nb;
  // element assembly
  for (int a = 0; a + 1 < nnode; a++) {
    double Le = FE(st)->node_x[a + 1] - FE(st)->node_x[a];
    mgSecProps p;
    section_at(spec, 0.5 * (FE(st)->node_x[a] + FE(st)->node_x[a + 1]), &p);
    double ke[12][12], me[12][12];
    memset(ke, 0, sizeof(ke));
    memset(me, 0, sizeof(me));
    double mu = p.rho * p.A + p.mx;  // kg/m
    // axial (0, 6) and torsion (3, 9): linear elements
    int ax[2] = {0, 6}, tr[2] = {3, 9};
    for (int i = 0; i < 2; i++)
      for (int j = 0; j < 2; j++) {
        double sg = i == j ? 1.0 : -1.0, mm = i == j ? 2.0 : 1.0;
        ke[ax[i]][ax[j]] = sg * p.E * p.A / Le;
        me[ax[i]][ax[j]] = mm * mu * Le / 6.0;
        ke[tr[i]][tr[j]] = sg * p.G * p.J / Le;
        me[tr[i]][tr[j]] = mm * p.rho * p.Ip * Le / 6.0;
      }
    // bending: Hermite 4x4 on (w1, w1', w2, w2')
    double k4[4][4] = {{12, 6 * Le, -12, 6 * Le},
                       {6 * Le, 4 * Le * Le, -6 * Le, 2 * Le * Le},
                       {-12, -6 * Le, 12, -6 * Le},
                       {6 * Le, 2 * Le * Le, -6 * Le, 4 * Le * Le}};
    double m4[4][4] = {{156, 22 * Le, 54, -13 * Le},
                       {22 * Le, 4 * Le * Le, 13 * Le, -3 * Le * Le},
                       {54, 13 * Le, 156, -22 * Le},
                       {-13 * Le, -3 * Le * Le, -22 * Le, 4 * Le * Le}};
    int vz[4] = {2, 4, 8, 10}, vy[4] = {1, 5, 7, 11};
    double sz[4] = {1, -1, 1, -1};  // duz/dx = -ry
    double cz = p.E * p.Iy / (Le * Le * Le), cy = p.E * p.Iz / (Le * Le * Le), cm = mu * Le / 420.0;
    for (int i = 0; i < 4; i++)
      for (int j = 0; j < 4; j++) {
        ke[vz[i]][vz[j]] = sz[i] * sz[j] * cz * k4[i][j];
        me[vz[i]][vz[j]] = sz[i] * sz[j] * cm * m4[i][j];
        ke[vy[i]][vy[j]] = cy * k4[i][j];
        me[vy[i]][vy[j]] = cm * m4[i][j];
      }
    for (int i = 0; i < 12; i++) {
      int ei = FE(st)->eq[6 * a + i];
      if (ei < 0) continue;
      for (int j = i; j < 12; j++) {
        int ej = FE(st)->eq[6 * a + j];
        if (ej < 0) continue;
        if (ke[i][j] != 0.0) mgu_band_add(kd, ldab, K, ei, ej, ke[i][j]);
        if (me[i][j] != 0.0) mgu_band_add(kd, ldab, M, ei, ej, me[i][j]);
      }
    }
  }
  for (int a = 0; a < nnode; a++)
    for (int d = 0; d < 6; d++)
      if (FE(st)->eq[6 * a + d] >= 0 && spring[6 * a + d] > 0)
        mgu_band_add(kd, ldab, K, FE(st)->eq[6 * a + d], FE(st)->eq[6 * a + d], spring[6 * a + d]);
  free(spring);
  st->M = M, st->C = C, st->K = K;
  st->ndof = FE(st)->nfull = neq;
  st->kd = kd, st->ldab = ldab;
  // mechanism check: banded Cholesky of K with a relative pivot test
  double* work = malloc(nb * sizeof(double));
  if (!work) return MG_ERR_MEMORY;
  memcpy(work, K, nb * sizeof(double));
  lapack_int info = LAPACKE_dpbtrf(LAPACK_COL_MAJOR, 'U', neq, kd, work, ldab);
  int bad = -1;
  if (info > 0) {
    bad = (int)info - 1;
  } else if (info == 0) {
    for (int i = 0; i < neq && bad < 0; i++) {
      double u = work[kd + (size_t)i * ldab], kii = K[kd + (size_t)i * ldab];
      if (u * u < spec->pivot_tol * kii) bad = i;
    }
  }
  if (info < 0 || bad >= 0) {
    free(work);
    if (info < 0) return MG_ERR_LAPACK;
    for (int a = 0; a < nnode; a++)
      for (int d = 0; d < 6; d++)
        if (FE(st)->eq[6 * a + d] == bad)
          snprintf(err, errsz,
                   "supports: the girder is a mechanism: zero pivot in K at node %d (x = %g m) "
                   "DOF %s; restrain %s with a support or spring",
                   a, FE(st)->node_x[a], dof_names[d], dof_names[d]);
    return MG_ERR_SINGULAR;
  }
  // generalized eigenproblem K phi = w^2 M phi (banded, all pairs)
  double* bk = work;
  double* bm = malloc(nb * sizeof(double));
  double* w2 = malloc((size_t)neq * sizeof(double));
  double* Z = malloc((size_t)neq * (size_t)neq * sizeof(double));
  double* mz = malloc((size_t)neq * sizeof(double));
  if (!bm || !w2 || !Z || !mz) {
    free(work), free(bm), free(w2), free(Z), free(mz);
    return MG_ERR_MEMORY;
  }
  memcpy(bk, K, nb * sizeof(double));
  memcpy(bm, M, nb * sizeof(double));
  info = LAPACKE_dsbgvd(LAPACK_COL_MAJOR, 'V', 'U', neq, kd, kd, bk, ldab, bm, ldab, w2, Z, neq);
  free(bm);
  int rc = MG_OK;
  if (info != 0) {
    snprintf(err, errsz, "eigenproblem failed (dsbgvd info %d%s)", (int)info,
             info > neq ? ": mass matrix not positive definite" : "");
    rc = MG_ERR_LAPACK;
    goto done;
  }
  // classify modes by kinetic energy share per DOF type
  st->nfreq = neq;
  st->omega = malloc((size_t)neq * sizeof(double));
  st->modekind = malloc((size_t)neq * sizeof(int));
  if (!st->omega || !st->modekind) {
    rc = MG_ERR_MEMORY;
    goto done;
  }
  int dofkind[6] = {MG_MODE_AXIAL,   MG_MODE_LATERAL,  MG_MODE_VERTICAL,
                    MG_MODE_TORSION, MG_MODE_VERTICAL, MG_MODE_LATERAL};
  int* eqkind = malloc((size_t)neq * sizeof(int));
  if (!eqkind) {
    rc = MG_ERR_MEMORY;
    goto done;
  }
  for (int a = 0; a < nnode; a++)
    for (int d = 0; d < 6; d++)
      if (FE(st)->eq[6 * a + d] >= 0) eqkind[FE(st)->eq[6 * a + d]] = dofkind[d];
  for (int j = 0; j < neq; j++) {
    double* z = Z + (size_t)j * neq;
    st->omega[j] = sqrt(fmax(w2[j], 0.0));
    mgu_band_symv(neq, kd, ldab, M, 1.0, z, 0.0, mz);
    double share[4] = {0, 0, 0, 0};
    for (int i = 0; i < neq; i++) share[eqkind[i]] += z[i] * mz[i];
    int best = 0;
    for (int t = 1; t < 4; t++)
      if (share[t] > share[best]) best = t;
    st->modekind[j] = best;
  }
  free(eqkind);
  // Rayleigh damping C = alpha M + beta K
  const mgStructDamping* dm = &spec->damping;
  if (dm->explicit_ab) {
    st->alpha = dm->alpha, st->beta = dm->beta;
    if (!(st->alpha >= 0) || !(st->beta >= 0)) {
      snprintf(err, errsz, "damping: Rayleigh alpha = %g, beta = %g must be >= 0", st->alpha,
               st->beta);
      rc = MG_ERR_INPUT;
      goto done;
    }
  } else {
    double wa = 2 * M_PI * dm->freq[0], wb = 2 * M_PI * dm->freq[1];
    if (!(dm->freq[0] > 0) || !(dm->freq[1] > 0)) {
      int nv = 0;
      for (int j = 0; j < neq && nv < 2; j++)
        if (st->modekind[j] == MG_MODE_VERTICAL)
          (nv++ == 0 ? (wa = st->omega[j]) : (wb = st->omega[j]));
      if (nv < 2) wa = st->omega[0], wb = st->omega[neq > 1 ? 1 : 0];
    }
    if (!(dm->zeta[0] >= 0) || !(dm->zeta[1] >= 0) ||
        rayleigh(wa, wb, dm->zeta[0], dm->zeta[1], &st->alpha, &st->beta) || st->alpha < 0 ||
        st->beta < 0) {
      snprintf(err, errsz,
               "damping: zeta = (%g, %g) at (%g, %g) Hz gives a negative or undefined Rayleigh "
               "coefficient (alpha = %g 1/s, beta = %g s); choose ratios with "
               "zeta2/zeta1 between f1/f2 and f2/f1",
               dm->zeta[0], dm->zeta[1], wa / (2 * M_PI), wb / (2 * M_PI), st->alpha, st->beta);
      rc = MG_ERR_INPUT;
      goto done;
    }
  }
  for (size_t i = 0; i < nb; i++) C[i] = st->alpha * M[i] + st->beta * K[i];
  if (spec->nmodes_reduce > 0) {
    // modal reduction to the lowest N modes: M = I, K = w^2, C = alpha + beta w^2
    int nr = spec->nmodes_reduce < neq ? spec->nmodes_reduce : neq;
    FE(st)->phi = malloc((size_t)neq * (size_t)nr * sizeof(double));
    double* R = calloc(3 * (size_t)nr, sizeof(double));
    if (!FE(st)->phi || !R) {
      free(R);
      rc = MG_ERR_MEMORY;
      goto done;
    }
    memcpy(FE(st)->phi, Z, (size_t)neq * (size_t)nr * sizeof(double));
    for (int j = 0; j < nr; j++) {
      R[j] = 1.0;
      R[nr + j] = st->alpha + st->beta * w2[j];
      R[2 * nr + j] = w2[j];
    }
    free(st->M);
    st->M = R, st->C = R + nr, st->K = R + 2 * nr;
    FE(st)->nred = nr, st->ndof = nr, st->kd = 0, st->ldab = 1;
    st->nfreq = nr;
  }
  st->dofname = calloc((size_t)st->ndof, sizeof(mgDofName));
  if (!st->dofname) {
    rc = MG_ERR_MEMORY;
    goto done;
  }
  if (FE(st)->nred)
    for (int j = 0; j < FE(st)->nred; j++) snprintf(st->dofname[j], sizeof(mgDofName), "mode%d", j + 1);
  else
    for (int a = 0; a < nnode; a++)
      for (int d = 0; d < 6; d++)
        if (FE(st)->eq[6 * a + d] >= 0)
          snprintf(st->dofname[FE(st)->eq[6 * a + d]], sizeof(mgDofName), "n%d.%s", a, dof_names[d]);
done:
  free(work), free(w2), free(Z), free(mz);
  return rc;
}
