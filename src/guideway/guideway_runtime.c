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
        mg_struct_sample(m->st, ls, so, mg->length, d->gY, zY, yY);
        mg_struct_sample(m->st, ls, so, mg->length, d->gV, zV, yV);
        wz[0] = -zY[0];
        wy[0] = -yY[0];
        wz[1] = -(zY[1] * sd + zV[0]);
        wy[1] = -(yY[1] * sd + yV[0]);
        if (with_acc && d->gA) {
          mg_struct_sample(m->st, ls, so, mg->length, d->gA, zA, yA);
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
    int r = mg_struct_load(m->st, m->line_st[l], d->pt_s[p] - s->track.structure_origin,
                           mg->length, Fz, dir * Fy, f);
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
