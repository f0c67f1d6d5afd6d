/* Track macro profile: compilation and chainage lookup. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "guideway/geometry_internal.h"
#include "maglev/limits.h"

/* 10-point Gauss-Legendre nodes and weights on [-1, 1] */
static const double GLX[5] = {0.1488743389816312, 0.4333953941292472, 0.6794095682990244,
                              0.8650633666889845, 0.9739065285171717};
static const double GLW[5] = {0.2955242247147529, 0.2692667193099963, 0.2190863625159820,
                              0.1494513491505806, 0.0666713443086881};

/* quadrature intervals of a clothoid from curvature k0 changing at dk over t:
 * one per 0.05 rad of turn and per 200 m (in floating point: checked against
 * MG_LIMIT_CLOTHOID_STEPS before any cast) */
static double clothoid_steps_d(double k0, double dk, double t) {
  double turn = fabs(k0 * t) + fabs(0.5 * dk * t * t);
  return 1 + floor(turn / 0.05) + floor(t / 200.0);
}
static int clothoid_steps(double k0, double dk, double t) {
  double n = clothoid_steps_d(k0, dk, t);
  return n <= (double)MG_LIMIT_CLOTHOID_STEPS ? (int)n : (int)MG_LIMIT_CLOTHOID_STEPS;
}

/* heading, position along a horizontal element at local abscissa t */
static void h_eval(const mgiGeomH* e, double t, double* x, double* y, double* th) {
  double k0 = e->k0, dk = e->dk;
  *th = e->th0 + k0 * t + 0.5 * dk * t * t;
  if (dk == 0.0) {
    if (fabs(k0 * t) < 1e-9) { /* straight (or nearly): series of the arc */
      double c = cos(e->th0), s = sin(e->th0), a = k0 * t;
      *x = e->x0 + t * (c * (1 - a * a / 6) - s * (a / 2));
      *y = e->y0 + t * (s * (1 - a * a / 6) + c * (a / 2));
    } else { /* circular arc, exact */
      *x = e->x0 + (sin(*th) - sin(e->th0)) / k0;
      *y = e->y0 - (cos(*th) - cos(e->th0)) / k0;
    }
    return;
  }
  /* clothoid: composite Gauss-Legendre on sub-intervals of <= 0.05 rad turn
   * (at most MG_LIMIT_CLOTHOID_STEPS, checked by mg_geom_create) */
  int ns = clothoid_steps(k0, dk, t);
  double h = t / ns, sx = 0, sy = 0;
  for (int i = 0; i < ns; i++) {
    double mid = (i + 0.5) * h;
    for (int k = 0; k < 5; k++)
      for (int sg = -1; sg <= 1; sg += 2) {
        double u = mid + sg * 0.5 * h * GLX[k];
        double a = e->th0 + k0 * u + 0.5 * dk * u * u;
        sx += GLW[k] * cos(a);
        sy += GLW[k] * sin(a);
      }
  }
  *x = e->x0 + 0.5 * h * sx;
  *y = e->y0 + 0.5 * h * sy;
}

mgGeometry* mg_geom_create(const mgGeomSpec* sp, char* err, size_t errsz) {
  double kprev = 0; /* curvature at the end of the previous element */
  if (sp->nh < 1) {
    snprintf(err, errsz, "horizontal: at least one element needed");
    return NULL;
  }
  for (int i = 0; i < sp->nh; i++) {
    const mgGeomElement* e = &sp->h[i];
    if (!(e->length > 0) || !isfinite(e->length)) {
      snprintf(err, errsz, "element %d: length must be > 0 (got %g)", i + 1, e->length);
      return NULL;
    }
    if (!(e->length <= MG_LIMIT_GEOM_LENGTH)) {
      snprintf(err, errsz, "element %d: length %g m exceeds the limit of %g m (MG_LIMIT_GEOM_LENGTH)",
               i + 1, e->length, MG_LIMIT_GEOM_LENGTH);
      return NULL;
    }
    double kend = e->type == MG_GEOM_STRAIGHT ? 0.0
                  : e->radius > 0            ? e->direction / e->radius
                                             : 0.0;
    if (e->type == MG_GEOM_CLOTHOID &&
        !(clothoid_steps_d(kprev, (kend - kprev) / e->length, e->length) <=
          (double)MG_LIMIT_CLOTHOID_STEPS)) {
      snprintf(err, errsz,
               "element %d: a clothoid of %g m turning by %g rad needs more than %ld quadrature "
               "intervals (MG_LIMIT_CLOTHOID_STEPS)",
               i + 1, e->length, fabs(0.5 * (kprev + kend) * e->length), MG_LIMIT_CLOTHOID_STEPS);
      return NULL;
    }
    kprev = kend;
    if (e->type == MG_GEOM_CURVE && !(e->radius > 0)) {
      snprintf(err, errsz, "element %d: curve radius must be > 0 (got %g)", i + 1, e->radius);
      return NULL;
    }
    if (e->type == MG_GEOM_CLOTHOID && !(e->radius >= 0)) {
      snprintf(err, errsz, "element %d: clothoid end radius must be > 0 (got %g)", i + 1,
               e->radius);
      return NULL;
    }
    if ((e->type == MG_GEOM_CURVE || (e->type == MG_GEOM_CLOTHOID && e->radius > 0)) &&
        e->direction != 1 && e->direction != -1) {
      snprintf(err, errsz, "element %d: direction must be left (+1) or right (-1)", i + 1);
      return NULL;
    }
    if (e->type < MG_GEOM_STRAIGHT || e->type > MG_GEOM_CURVE) {
      snprintf(err, errsz, "element %d: unknown type %d", i + 1, e->type);
      return NULL;
    }
  }
  for (int i = 0; i < sp->nv; i++)
    if (!(sp->v[i].length > 0) || !(sp->v[i].length <= MG_LIMIT_GEOM_LENGTH) ||
        !isfinite(sp->v[i].grade)) {
      snprintf(err, errsz, "vertical element %d: length must be > 0 (got %g)", i + 1,
               sp->v[i].length);
      return NULL;
    }
  for (int i = 0; i < sp->nramp; i++) {
    const mgGeomRamp* r = &sp->ramp[i];
    if (!(r->length >= 0) || !isfinite(r->from) || !isfinite(r->to)) {
      snprintf(err, errsz, "superelevation ramp %d: length must be >= 0", i + 1);
      return NULL;
    }
    if (i > 0 && r->start < sp->ramp[i - 1].start + sp->ramp[i - 1].length) {
      snprintf(err, errsz, "superelevation ramp %d: starts at %g, overlapping ramp %d (ends at %g)",
               i + 1, r->start, i, sp->ramp[i - 1].start + sp->ramp[i - 1].length);
      return NULL;
    }
  }
  mgGeometry* g = calloc(1, sizeof(*g));
  if (!g) goto oom;
  g->nh = sp->nh;
  g->nv = sp->nv;
  g->nramp = sp->nramp;
  g->h = calloc((size_t)sp->nh, sizeof(*g->h));
  g->v = calloc((size_t)sp->nv + 1, sizeof(*g->v));
  g->ramp = calloc((size_t)(sp->nramp > 0 ? sp->nramp : 1), sizeof(*g->ramp));
  if (!g->h || !g->v || !g->ramp) goto oom;
  if (sp->nramp) memcpy(g->ramp, sp->ramp, (size_t)sp->nramp * sizeof(*g->ramp));
  double s = sp->s0, x = sp->x0, y = sp->y0, th = sp->heading0, k = 0;
  for (int i = 0; i < sp->nh; i++) {
    const mgGeomElement* e = &sp->h[i];
    mgiGeomH* h = &g->h[i];
    double kend = e->type == MG_GEOM_STRAIGHT ? 0.0
                  : e->radius > 0            ? e->direction / e->radius
                                             : 0.0;
    h->s0 = s;
    h->len = e->length;
    h->x0 = x;
    h->y0 = y;
    h->th0 = th;
    if (e->type == MG_GEOM_CLOTHOID) {
      h->k0 = k; /* curvature continuous from the previous element */
      h->dk = (kend - k) / e->length;
    } else {
      h->k0 = kend;
      h->dk = 0.0;
    }
    h_eval(h, e->length, &x, &y, &th);
    k = kend;
    s += e->length;
  }
  double z = sp->z0, gr = sp->grade0;
  s = sp->s0;
  for (int i = 0; i <= sp->nv; i++) {
    mgiGeomV* v = &g->v[i];
    v->s0 = s;
    v->z0 = z;
    if (i == sp->nv) { /* continue the end grade */
      v->len = HUGE_VAL;
      v->g0 = gr;
      v->c = 0;
      break;
    }
    const mgGeomVertical* e = &sp->v[i];
    v->len = e->length;
    if (e->type == MG_GEOM_GRADIENT) {
      v->g0 = e->grade;
      v->c = 0;
    } else {
      v->g0 = gr;
      v->c = (e->grade - gr) / e->length;
    }
    z += v->g0 * e->length + 0.5 * v->c * e->length * e->length;
    gr = v->g0 + v->c * e->length;
    s += e->length;
  }
  return g;
oom:
  mg_geom_free(g);
  snprintf(err, errsz, "out of memory");
  return NULL;
}

void mg_geom_free(mgGeometry* g) {
  if (!g) return;
  free(g->h);
  free(g->v);
  free(g->ramp);
  free(g);
}

void mg_geom_range(const mgGeometry* g, double* s0, double* s1) {
  if (s0) *s0 = g->h[0].s0;
  if (s1) *s1 = g->h[g->nh - 1].s0 + g->h[g->nh - 1].len;
}

int mg_geom_eval(const mgGeometry* g, double s, mgGeomPoint* o) {
  int rc = 0;
  memset(o, 0, sizeof(*o));
  /* horizontal: binary search of the element */
  double sa = g->h[0].s0, sb = g->h[g->nh - 1].s0 + g->h[g->nh - 1].len;
  if (s < sa || s > sb) {
    rc = 1;
    const mgiGeomH* e = s < sa ? &g->h[0] : &g->h[g->nh - 1];
    double xe, ye, the, te = s < sa ? 0.0 : e->len;
    h_eval(e, te, &xe, &ye, &the);
    double d = s - (e->s0 + te);
    o->x = xe + d * cos(the);
    o->y = ye + d * sin(the);
    o->heading = the;
  } else {
    int lo = 0, hi = g->nh - 1;
    while (lo < hi) {
      int mid = (lo + hi + 1) / 2;
      if (g->h[mid].s0 <= s)
        lo = mid;
      else
        hi = mid - 1;
    }
    const mgiGeomH* e = &g->h[lo];
    double t = s - e->s0;
    h_eval(e, t, &o->x, &o->y, &o->heading);
    o->curvature = e->k0 + e->dk * t;
    o->dcurvature = e->dk;
  }
  /* vertical */
  int i = 0;
  if (s >= g->v[0].s0)
    while (i < g->nv && s >= g->v[i].s0 + g->v[i].len) i++;
  const mgiGeomV* v = &g->v[i];
  double t = s - v->s0;
  if (s < g->v[0].s0) { /* before the start: the start grade, straight */
    o->z = v->z0 + v->g0 * t;
    o->grade = v->g0;
  } else {
    o->z = v->z0 + v->g0 * t + 0.5 * v->c * t * t;
    o->grade = v->g0 + v->c * t;
    o->vcurvature = v->c;
  }
  /* superelevation: ramps, held between them */
  double a = 0;
  for (int k = 0; k < g->nramp; k++) {
    const mgGeomRamp* r = &g->ramp[k];
    if (s < r->start) break;
    if (s < r->start + r->length) {
      double u = (s - r->start) / r->length;
      a = r->from + u * (r->to - r->from);
      o->dsuperelevation = (r->to - r->from) / r->length;
      break;
    }
    a = r->to;
  }
  o->superelevation = a;
  return rc;
}
