/* The guideway as seen by the vehicle: flexible structure motion and
 * irregularities at every magnet point, and the magnet loads on the
 * structure (seed 000 eqs 41-47, seed 001 eqs 26-38, seed 004 §29.8.6).
 *
 * Axes. Vehicle frame: x forward, y left, z up; a vehicle running against the
 * chainage (direction -1) has its frame turned by 180 degrees about z
 * (seed 000 eq. 38, T_m). Track axes: y left, z up. Structure axes
 * (structure.h): y right, z down. The guideway displacement w seen at a point
 * in vehicle axes is w = (0, dir*(gui - y_s), lev - z_s) with gui/lev the
 * guidance/levitation irregularity of the rail and y_s, z_s the structure
 * displacement of the line. With s(t) the point's chainage (ds/dt = dir v):
 *   dw/dt  = w' s' + dw/dt|_s,
 *   d2w/dt2 = w'' s'^2 + w' s'' + 2 s' (dw/dt)' + d2w/dt2|_s   (seed 000 eq. 46). */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "guideway/guideway_runtime.h"
#include "maglev/band.h"
#include "maglev/irregularity.h"
#include "maglev/status.h"
#include "maglev/structure.h"
#include "model/model_internal.h"

int mg_guideway_compile(mgModel* m, char* err, size_t errsz) {
  const mgSpec* s = m->spec;
  const mgSpecTrack* tr = &s->track;
  int nl = tr->nline;
  m->st_x = -1;
  m->line_st = malloc((size_t)(nl ? nl : 1) * sizeof(int));
  m->irr = calloc((size_t)(nl ? nl : 1), sizeof(mgIrrRails));
  if (!m->line_st || !m->irr) goto oom;
  for (int l = 0; l < nl; l++) m->line_st[l] = -1;
  if (tr->structure) {
    char e[768];
    int r = mg_struct_compile(tr->structure, &m->st, e, sizeof(e));
    if (r != MG_OK) {
      if (tr->structure_loc.file)
        snprintf(err, errsz, "%s:%d:%d: structure: %s", tr->structure_loc.file,
                 tr->structure_loc.line, tr->structure_loc.col, e);
      else
        snprintf(err, errsz, "structure: %s", e);
      return -1;
    }
    m->nsd = mg_struct_ndof(m->st);
    if (mg_struct_is_ring(m->st))
      for (int v = 0; v < s->nvehicle; v++)
        if (s->vehicle[v].direction < 0) {
          snprintf(err, errsz,
                   "structure: ring: vehicle '%s' runs against the chainage; a ring of "
                   "recycled spans needs every vehicle running forward",
                   s->vehicle[v].name);
          return -1;
        }
    for (int l = 0; l < nl; l++) {
      int k = mg_struct_line_find(m->st, tr->line[l].name);
      if (k < 0 && nl == 1 && mg_struct_nline(m->st) == 1) k = 0;
      if (k < 0) {
        const mgSrcLoc* lc = &tr->line[l].loc;
        snprintf(err, errsz, "%s:%d:%d: lines: line '%s' is not a line of the structure",
                 lc->file ? lc->file : s->file, lc->line, lc->col, tr->line[l].name);
        return -1;
      }
      m->line_st[l] = k;
    }
    if (s->solver.coupling == MG_COUPLING_MONOLITHIC) {
      mgBandSystem sys;
      mg_struct_system(m->st, &sys);
      size_t sz = (size_t)sys.ldab * (size_t)sys.n;
      m->st_mchol = malloc(sz * sizeof(double) + 1);
      if (!m->st_mchol) goto oom;
      memcpy(m->st_mchol, sys.M, sz * sizeof(double));
      int info = LAPACKE_dpbtrf(LAPACK_COL_MAJOR, 'U', sys.n, sys.kd, m->st_mchol, sys.ldab);
      if (info) {
        snprintf(err, errsz, "structure: mass matrix not positive definite (%d)", info);
        return -1;
      }
    }
  }
  for (int l = 0; l < nl; l++) {
    if (!tr->line[l].irr) continue;
    char e[768];
    if (mg_irr_rails_create(tr->line[l].irr, &m->irr[l], e, sizeof(e))) {
      const mgSrcLoc* lc = &tr->line[l].loc;
      snprintf(err, errsz, "%s:%d:%d: irregularities: %s", lc->file ? lc->file : s->file,
               lc->line, lc->col, e);
      return -1;
    }
  }
  /* per magnet point: vehicle, nominal x in the vehicle frame, rails */
  int np = m->nmagpt;
  m->pt_vehicle = malloc((size_t)(np ? np : 1) * sizeof(int));
  m->pt_lev = malloc((size_t)(np ? np : 1) * sizeof(int));
  m->pt_gui = malloc((size_t)(np ? np : 1) * sizeof(int));
  m->pt_x = malloc((size_t)(np ? np : 1) * sizeof(double));
  if (!m->pt_vehicle || !m->pt_lev || !m->pt_gui || !m->pt_x) goto oom;
  for (int p = 0; p < np; p++) {
    const mgSpecMagnet* mg = &s->mag[m->pt_mag[p]];
    const mgSpecBody* bd = &s->body[mg->body];
    int vi = bd->vehicle;
    int dir = s->vehicle[vi].direction < 0 ? -1 : 1;
    m->pt_vehicle[p] = vi;
    m->pt_x[p] = bd->pos[0] + m->pt_body[3 * p];
    double yv = bd->pos[1] + m->pt_body[3 * p + 1];
    int left = mg->rail == MG_RAIL_LEFT || (mg->rail == MG_RAIL_AUTO && dir * yv >= 0);
    m->pt_lev[p] = left ? MG_IRR_LEV_LEFT : MG_IRR_LEV_RIGHT;
    m->pt_gui[p] = left ? MG_IRR_GUI_LEFT : MG_IRR_GUI_RIGHT;
  }
  return 0;
oom:
  snprintf(err, errsz, "out of memory");
  return -1;
}

void mg_guideway_free(mgModel* m) {
  if (m->irr)
    for (int l = 0; l < m->spec->track.nline; l++) mg_irr_rails_free(&m->irr[l]);
  free(m->irr);
  mg_struct_free(m->st);
  free(m->st_mchol);
  free(m->line_st);
  free(m->pt_vehicle);
  free(m->pt_lev);
  free(m->pt_gui);
  free(m->pt_x);
}

void mg_guideway_vehicles(const mgModel* m, mgData* d, double t) {
  const mgSpec* s = m->spec;
  for (int v = 0; v < s->nvehicle; v++)
    mg_vehicle_motion(&s->vehicle[v], t, &d->veh_s[v], &d->veh_v[v], &d->veh_a[v]);
  d->s = d->veh_s[0];
  d->v = d->veh_v[0];
  d->a = d->veh_a[0];
}

/* irregularity r = (value, d/ds, d2/ds2) of level `lev` on line l at s */
static void irr_at(const mgModel* m, int l, int lev, double s, double r[3]) {
  const mgIrregularity* ir = m->irr[l].level[lev];
  if (!ir || mg_irr_eval(ir, s, r)) r[0] = r[1] = r[2] = 0;
}

/* ---- infinite guideway (ring of recycled spans) ---------------------------- */

static int is_ring(const mgModel* m) { return m->st && mg_struct_is_ring(m->st); }

/* structure sample/load at chainage so from the origin: on a ring, so >= 0
 * wraps (split across the seam); before the origin the guideway is rigid */
static int gw_sample(const mgModel* m, int ls, double so, double len, const double* Y, double z[3],
                     double y[3]) {
  if (is_ring(m) && so - 0.5 * len >= 0) return mg_struct_ring_sample(m->st, ls, so, len, Y, z, y);
  return mg_struct_sample(m->st, ls, so, len, Y, z, y);
}

static int gw_load(const mgModel* m, int ls, double so, double len, double Fz, double Fy,
                   double* f) {
  if (is_ring(m) && so - 0.5 * len >= 0) return mg_struct_ring_load(m->st, ls, so, len, Fz, Fy, f);
  return mg_struct_load(m->st, ls, so, len, Fz, Fy, f);
}

long mg_guideway_phys_span(const mgModel* m, double so, int* k0) {
  if (k0) *k0 = -1;
  int n = m->st ? mg_struct_nspan(m->st) : 0;
  double Lr = n ? mg_struct_length(m->st) : 0;
  if (!n || !(so >= 0) || !isfinite(so)) return -1;
  double c = 0;
  if (is_ring(m)) {
    c = floor(so / Lr);
    so -= c * Lr;
  } else if (so > Lr) {
    return -1;
  }
  int k = n - 1;
  for (int i = 1; i < n; i++) {
    double x0;
    mg_struct_span_info(m->st, i, NULL, NULL, &x0, NULL);
    if (so < x0) {
      k = i - 1;
      break;
    }
  }
  if (k0) *k0 = k;
  return (long)c * n + k;
}

/* start and end chainage (from the origin) of physical span j */
static void phys_span_range(const mgModel* m, long j, double* a, double* b) {
  int n = mg_struct_nspan(m->st);
  double x0, L, Lr = mg_struct_length(m->st);
  mg_struct_span_info(m->st, (int)(j % n), NULL, NULL, &x0, &L);
  *a = (double)(j / n) * Lr + x0;
  *b = *a + L;
}

/* extent [lo, hi] (from the origin) of all magnets on structure lines at t */
static int magnet_extent(const mgModel* m, double t, double* lo, double* hi) {
  const mgSpec* s = m->spec;
  *lo = INFINITY;
  *hi = -INFINITY;
  int vlast = -1;
  double vs = 0, vv, va;
  for (int p = 0; p < m->nmagpt; p++) {
    const mgSpecMagnet* mg = &s->mag[m->pt_mag[p]];
    int vi = m->pt_vehicle[p];
    if (m->line_st[mg->line] < 0) continue;
    if (vi != vlast) mg_vehicle_motion(&s->vehicle[vi], t, &vs, &vv, &va);
    vlast = vi;
    double dir = s->vehicle[vi].direction < 0 ? -1.0 : 1.0;
    double sp = vs + dir * m->pt_x[p] - s->track.structure_origin;
    *lo = fmin(*lo, sp - 0.5 * mg->length);
    *hi = fmax(*hi, sp + 0.5 * mg->length);
  }
  return *lo <= *hi;
}

void mg_ring_begin(const mgModel* m, double t, mgRing* r) {
  memset(r, 0, sizeof(*r));
  if (!is_ring(m)) return;
  r->on = 1;
  r->n = mg_struct_nspan(m->st);
  double lo, hi;
  if (!magnet_extent(m, t, &lo, &hi)) lo = 0;
  for (int k = 0; k < r->n; k++) {
    /* the first image of span k that the vehicles have not yet left */
    long j = k;
    double a, b;
    phys_span_range(m, j, &a, &b);
    while (lo >= b) {
      j += r->n;
      phys_span_range(m, j, &a, &b);
    }
    r->held[k] = j;
  }
}

int mg_ring_update(const mgModel* m, double t, mgRing* r, int* list, char* msg, size_t msgsz) {
  if (!r->on) return 0;
  double lo, hi;
  if (!magnet_extent(m, t, &lo, &hi)) return 0;
  int cnt = 0;
  for (int k = 0; k < r->n; k++) {
    double a, b;
    phys_span_range(m, r->held[k], &a, &b);
    if (lo < b) continue; /* still (or not yet) carrying a magnet */
    long j = r->held[k] + r->n;
    phys_span_range(m, j, &a, &b);
    if (hi > a) {
      snprintf(msg, msgsz,
               "t = %.6g s: structure ring: the vehicles reach span %ld (ring span %d) before "
               "leaving span %ld; the ring of %d spans is too short for the train",
               t, j, k, r->held[k], r->n);
      return MG_ERR_INPUT;
    }
    r->held[k] = j;
    r->nreset++;
    list[cnt++] = k;
  }
  return cnt;
}

double mg_guideway_under(const mgModel* m, const mgData* d, int comp) {
  int k;
  long j = mg_guideway_phys_span(m, d->veh_s[0] - m->spec->track.structure_origin, &k);
  if (comp == 0) return (double)j;
  const double* Y = comp == 1 ? d->gY : comp == 2 ? d->gV : d->gA;
  if (j < 0) return 0.0;
  if (!Y) return NAN;
  double x0, L, z[3];
  mg_struct_span_info(m->st, k, NULL, NULL, &x0, &L);
  if (mg_struct_sample(m->st, 0, x0 + 0.5 * L, 0.0, Y, z, NULL)) return NAN;
  return -z[0]; /* structure axes (z down) to track axes (z up) */
}

void mg_guideway_inputs(const mgModel* m, mgData* d, int with_acc) {
  const mgSpec* s = m->spec;
  for (int p = 0; p < m->nmagpt; p++) {
    const mgSpecMagnet* mg = &s->mag[m->pt_mag[p]];
    int vi = m->pt_vehicle[p];
    double dir = s->vehicle[vi].direction < 0 ? -1.0 : 1.0;
    double sp = d->veh_s[vi] + dir * m->pt_x[p];
    double sd = dir * d->veh_v[vi], sdd = dir * d->veh_a[vi];
    double* w = &d->pt_w[6 * p];
    d->pt_s[p] = sp;
    if (d->u_in) {
      memcpy(w, &d->u_in[6 * p], 6 * sizeof(double));
    } else {
      /* track axes (y left, z up): value, rate, acceleration */
      double wy[3] = {0, 0, 0}, wz[3] = {0, 0, 0}, by = 0, bz = 0;
      int l = mg->line;
      if (m->st && m->line_st[l] >= 0 && d->gY) {
        int ls = m->line_st[l];
        double so = sp - s->track.structure_origin;
        double zY[3], yY[3], zV[3], yV[3], zA[3], yA[3];
        if (mg->length == 0 && !is_ring(m) && with_acc && d->gA) {
          /* point magnet: Y, V and A from one set of shape functions */
          double z3[3][3], y3[3][3];
          mg_struct_sample3(m->st, ls, so, d->gY, d->gV, d->gA, z3, y3);
          memcpy(zY, z3[0], sizeof(zY));
          memcpy(yY, y3[0], sizeof(yY));
          memcpy(zV, z3[1], sizeof(zV));
          memcpy(yV, y3[1], sizeof(yV));
          memcpy(zA, z3[2], sizeof(zA));
          memcpy(yA, y3[2], sizeof(yA));
        } else {
          gw_sample(m, ls, so, mg->length, d->gY, zY, yY);
          gw_sample(m, ls, so, mg->length, d->gV, zV, yV);
          if (with_acc && d->gA) gw_sample(m, ls, so, mg->length, d->gA, zA, yA);
        }
        wz[0] = -zY[0];
        wy[0] = -yY[0];
        wz[1] = -(zY[1] * sd + zV[0]);
        wy[1] = -(yY[1] * sd + yV[0]);
        if (with_acc && d->gA) {
          wz[2] = -(zY[2] * sd * sd + zY[1] * sdd + 2 * sd * zV[1] + zA[0]);
          wy[2] = -(yY[2] * sd * sd + yY[1] * sdd + 2 * sd * yV[1] + yA[0]);
        }
        by = wy[0];
        bz = wz[0];
      }
      double rl[3], rg[3];
      irr_at(m, l, m->pt_lev[p], sp, rl);
      irr_at(m, l, m->pt_gui[p], sp, rg);
      wz[0] += rl[0];
      wz[1] += rl[1] * sd;
      wy[0] += rg[0];
      wy[1] += rg[1] * sd;
      if (with_acc) {
        wz[2] += rl[2] * sd * sd + rl[1] * sdd;
        wy[2] += rg[2] * sd * sd + rg[1] * sdd;
      }
      /* to vehicle axes */
      w[0] = dir * wy[0];
      w[1] = wz[0];
      w[2] = dir * wy[1];
      w[3] = wz[1];
      if (with_acc) {
        w[4] = dir * wy[2];
        w[5] = wz[2];
      }
      d->pt_irr[p] = mg->axis[1] * dir * rg[0] + mg->axis[2] * rl[0];
      d->pt_dirr[p] = mg->axis[1] * dir * rg[1] + mg->axis[2] * rl[1];
      d->pt_beam[p] = mg->axis[1] * dir * by + mg->axis[2] * bz;
    }
  }
}

int mg_guideway_loads(const mgModel* m, mgData* d, double* f) {
  const mgSpec* s = m->spec;
  memset(f, 0, (size_t)m->nsd * sizeof(double));
  for (int p = 0; p < m->nmagpt; p++) {
    const mgSpecMagnet* mg = &s->mag[m->pt_mag[p]];
    int l = mg->line;
    if (!mg->enabled || m->line_st[l] < 0) continue;
    double dir = s->vehicle[m->pt_vehicle[p]].direction < 0 ? -1.0 : 1.0;
    double Fy = d->fa[p] * mg->axis[1] + d->fl[p] * mg->lateral[1];
    double Fz = d->fa[p] * mg->axis[2] + d->fl[p] * mg->lateral[2];
    /* reaction on the rail in structure axes (z down, y right) */
    int r = gw_load(m, m->line_st[l], d->pt_s[p] - s->track.structure_origin, mg->length, Fz,
                    dir * Fy, f);
    if (r) return r;
  }
  return 0;
}

void mg_guideway_accel(const mgModel* m, mgData* d) {
  mgBandSystem sys;
  mg_struct_system(m->st, &sys);
  double* a = d->st_acc;
  memcpy(a, d->st_f, (size_t)sys.n * sizeof(double));
  mgu_band_symv(sys.n, sys.kd, sys.ldab, sys.C, -1.0, d->gV, 1.0, a);
  mgu_band_symv(sys.n, sys.kd, sys.ldab, sys.K, -1.0, d->gY, 1.0, a);
  mgu_band_cholsolve(sys.n, sys.kd, sys.ldab, m->st_mchol, NULL, a);
}
