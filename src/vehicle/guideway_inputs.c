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
 *   d2w/dt2 = w'' s'^2 + w' s'' + 2 s' (dw/dt)' + d2w/dt2|_s   (seed 000 eq. 46).
 *
 * Infinite guideway (seed 003 Fig. 4): on a ring structure the chainage
 * so = s - structure_origin >= 0 wraps (loads and samples split across the
 * seam, structure.h); before the origin the guideway is rigid. */
#include <math.h>
#include <string.h>

#include "maglev/band.h"
#include "maglev/irregularity.h"
#include "maglev/status.h"
#include "maglev/structure.h"
#include "vehicle/forward_internal.h"

void mg_guideway_vehicles(const mgModel* m, mgData* d, double t, const double* x) {
  for (int v = 0; v < m->z.nvehicle; v++) {
    int k = m->veh_lon[v];
    if (k < 0) {
      mg_vehicle_motion(m, v, t, &d->veh_s[v], &d->veh_v[v], &d->veh_a[v]);
      continue;
    }
    /* free: the states; the acceleration follows from the forces (longitudinal.c) */
    d->veh_s[v] = x[k];
    d->veh_v[v] = x[k + 1];
    d->veh_a[v] = 0;
  }
}

/* irregularity r = (value, d/ds, d2/ds2) of level `lev` on line l at s */
static void irr_at(const mgModel* m, int l, int lev, double s, double r[3]) {
  const mgIrregularity* ir = m->irr[l].level[lev];
  if (!ir || mg_irr_eval(ir, s, r)) r[0] = r[1] = r[2] = 0;
}

static int is_ring(const mgModel* m) { return m->st && mg_struct_is_ring(m->st); }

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

/* point p located on structure line ls at so (the last location reused);
 * on a ring (so >= 0) at so mod length, as mg_struct_ring_sample and
 * mg_struct_ring_load do with len = 0 */
static const mgStructLoc* point_loc(const mgModel* m, mgData* d, int p, int ls, double so) {
  mgStructLoc* loc = &d->pt_loc[p];
  if (is_ring(m) && so >= 0) {
    double L = mg_struct_length(m->st), r = fmod(so, L);
    if (r < 0) r += L;
    if (loc->state == 0 || loc->s != r || loc->line != ls) mg_struct_locate(m->st, ls, r, loc);
    return loc;
  }
  if (loc->state == 0 || loc->s != so || loc->line != ls) mg_struct_locate(m->st, ls, so, loc);
  return loc;
}

/* physical span index at structure chainage so (ring or not), -1 off the
 * structure; *k0 the structure span holding it */
static long phys_span(const mgModel* m, double so, int* k0) {
  *k0 = -1;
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
  *k0 = k;
  return (long)c * n + k;
}

double mg_guideway_under(const mgModel* m, const mgData* d, int comp) {
  int k;
  long j = phys_span(m, d->veh_s[0] - m->opt.structure_origin, &k);
  if (comp == 0) return (double)j;
  const double* Y = comp == 1 ? d->st_Y : comp == 2 ? d->st_V : d->st_A;
  if (j < 0) return 0.0;
  if (!d->st_valid) return NAN;
  double x0, L, z[3];
  mg_struct_span_info(m->st, k, NULL, NULL, &x0, &L);
  if (mg_struct_sample(m->st, 0, x0 + 0.5 * L, 0.0, Y, z, NULL)) return NAN;
  return -z[0]; /* structure axes (z down) to track axes (z up) */
}

void mg_guideway_inputs(const mgModel* m, mgData* d, const double* u, const double* Y,
                        const double* V, const double* A, int with_acc) {
  for (int p = 0; p < m->z.nmagpt; p++) {
    int mu = m->pt_mag[p];
    const double* axis = &m->mag_axis[3 * mu];
    double len = m->mag_length[mu];
    int vi = m->pt_vehicle[p];
    double dir = m->veh_dir[vi];
    double sp = d->veh_s[vi] + dir * m->pt_x[p];
    double sd = dir * d->veh_v[vi], sdd = dir * d->veh_a[vi];
    double* w = &d->pt_w[6 * p];
    d->pt_s[p] = sp;
    if (u) {
      memcpy(w, &u[6 * p], 6 * sizeof(double));
      if (m->z.nlon) d->pt_wslope[2 * p] = d->pt_wslope[2 * p + 1] = 0;
      continue;
    }
    /* track axes (y left, z up): value, rate, acceleration */
    double wy[3] = {0, 0, 0}, wz[3] = {0, 0, 0}, by = 0, bz = 0, wy_slope = 0, wz_slope = 0;
    double* wacc = &d->pt_wacc[4 * p];
    wacc[0] = wacc[1] = 0; /* the structure's terms without A (mg_guideway_inputs_acc) */
    int l = m->mag_line[mu];
    if (m->st && m->line_st[l] >= 0 && Y) {
      int ls = m->line_st[l];
      double so = sp - m->opt.structure_origin;
      double zY[3], yY[3], zV[3], yV[3], zA[3], yA[3];
      if (len == 0) {
        /* point magnet: Y, V and A from one set of shape functions */
        double z3[3][3], y3[3][3];
        mg_struct_sample3_loc(m->st, point_loc(m, d, p, ls, so), Y, V, with_acc ? A : NULL, z3,
                              y3);
        memcpy(zY, z3[0], sizeof(zY));
        memcpy(yY, y3[0], sizeof(yY));
        memcpy(zV, z3[1], sizeof(zV));
        memcpy(yV, y3[1], sizeof(yV));
        memcpy(zA, z3[2], sizeof(zA));
        memcpy(yA, y3[2], sizeof(yA));
      } else {
        gw_sample(m, ls, so, len, Y, zY, yY);
        gw_sample(m, ls, so, len, V, zV, yV);
        if (with_acc && A) gw_sample(m, ls, so, len, A, zA, yA);
      }
      wz[0] = -zY[0];
      wy[0] = -yY[0];
      wz[1] = -(zY[1] * sd + zV[0]);
      wy[1] = -(yY[1] * sd + yV[0]);
      if (with_acc && A) {
        wz[2] = -(zY[2] * sd * sd + zY[1] * sdd + 2 * sd * zV[1] + zA[0]);
        wy[2] = -(yY[2] * sd * sd + yY[1] * sdd + 2 * sd * yV[1] + yA[0]);
      } else {
        wacc[0] = zY[2] * sd * sd + zY[1] * sdd + 2 * sd * zV[1];
        wacc[1] = yY[2] * sd * sd + yY[1] * sdd + 2 * sd * yV[1];
      }
      by = wy[0];
      bz = wz[0];
      wz_slope = -zY[1];
      wy_slope = -yY[1];
    }
    /* the rails' irregularities at sp (the last chainage's reused: the
     * coupling iterations of a step sample the same points) */
    double* rc = &d->pt_rcache[7 * p];
    if (rc[0] != sp) {
      rc[0] = sp;
      irr_at(m, l, m->pt_lev[p], sp, rc + 1);
      irr_at(m, l, m->pt_gui[p], sp, rc + 4);
    }
    const double* rl = rc + 1;
    const double* rg = rc + 4;
    wz[0] += rl[0];
    wz[1] += rl[1] * sd;
    wy[0] += rg[0];
    wy[1] += rg[1] * sd;
    wacc[2] = rl[2] * sd * sd + rl[1] * sdd;
    wacc[3] = rg[2] * sd * sd + rg[1] * sdd;
    if (with_acc) {
      wz[2] += wacc[2];
      wy[2] += wacc[3];
    }
    /* slopes along the chainage: the s'' terms of a free vehicle (its
     * acceleration is known only after the forces, longitudinal.c) */
    double slope[2] = {rg[1], rl[1]};
    if (m->st && m->line_st[l] >= 0 && Y) {
      slope[0] += wy_slope;
      slope[1] += wz_slope;
    }
    /* the alignment at the point (versine, twist), point_geometry.c */
    if (m->opt.geometry_at_magnets && m->geom) mg_point_geometry(m, d, p, wy, wz, slope);
    if (m->z.nlon) {
      d->pt_wslope[2 * p] = slope[0];
      d->pt_wslope[2 * p + 1] = dir * slope[1];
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
    if (d->static_guideway) w[2] = w[3] = w[4] = w[5] = 0; /* the track at rest under the point */
    d->pt_irr[p] = axis[1] * dir * rg[0] + axis[2] * rl[0];
    d->pt_dirr[p] = axis[1] * dir * rg[1] + axis[2] * rl[1];
    d->pt_beam[p] = axis[1] * dir * by + axis[2] * bz;
  }
}

void mg_guideway_inputs_acc(const mgModel* m, mgData* d, const double* Y, const double* V,
                            const double* A) {
  if (m->opt.geometry_at_magnets && m->geom) { /* its terms are not kept apart */
    mg_guideway_inputs(m, d, NULL, Y, V, A, 1);
    return;
  }
  for (int p = 0; p < m->z.nmagpt; p++) {
    int mu = m->pt_mag[p], l = m->mag_line[mu];
    double dir = m->veh_dir[m->pt_vehicle[p]];
    const double* wacc = &d->pt_wacc[4 * p];
    double wz2 = 0, wy2 = 0;
    if (m->st && m->line_st[l] >= 0 && Y) {
      /* the same operations as mg_guideway_inputs with A */
      double zA[3], yA[3], so = d->pt_s[p] - m->opt.structure_origin, len = m->mag_length[mu];
      if (len == 0) {
        double z3[3][3], y3[3][3];
        mg_struct_sample3_loc(m->st, point_loc(m, d, p, m->line_st[l], so), NULL, NULL, A, z3,
                              y3);
        memcpy(zA, z3[2], sizeof(zA));
        memcpy(yA, y3[2], sizeof(yA));
      } else {
        gw_sample(m, m->line_st[l], so, len, A, zA, yA);
      }
      wz2 = -(wacc[0] + zA[0]);
      wy2 = -(wacc[1] + yA[0]);
    }
    wz2 += wacc[2];
    wy2 += wacc[3];
    double* w = &d->pt_w[6 * p];
    w[4] = dir * wy2;
    w[5] = wz2;
    if (d->static_guideway) w[4] = w[5] = 0;
  }
}

int mg_guideway_loads(const mgModel* m, mgData* d, double* f) {
  /* d->pt_s of the evaluation's inputs */
  memset(f, 0, (size_t)m->z.nsd * sizeof(double));
  for (int p = 0; p < m->z.nmagpt; p++) {
    int mu = m->pt_mag[p];
    int l = m->mag_line[mu];
    if (!m->mag_enabled[mu] || m->line_st[l] < 0) continue;
    const double* axis = &d->pt_dir[3 * p]; /* the force direction (mag_axis or eq. 8) */
    const double* lat = &m->mag_lateral[3 * mu];
    double dir = m->veh_dir[m->pt_vehicle[p]];
    double Fy = d->fa[p] * axis[1] + d->fl[p] * lat[1];
    double Fz = d->fa[p] * axis[2] + d->fl[p] * lat[2];
    /* reaction on the rail in structure axes (z down, y right) */
    int ls = m->line_st[l];
    double so = d->pt_s[p] - m->opt.structure_origin, len = m->mag_length[mu];
    int r = len == 0
                ? mg_struct_load_loc(m->st, point_loc(m, d, p, ls, so), Fz, dir * Fy, f)
                : gw_load(m, ls, so, len, Fz, dir * Fy, f);
    if (r) return r;
  }
  return 0;
}

void mg_guideway_accel(const mgModel* m, mgData* d, const double* Y, const double* V) {
  mgBandSystem sys;
  mg_struct_system(m->st, &sys);
  double* a = d->st_acc;
  memcpy(a, d->st_f, (size_t)sys.n * sizeof(double));
  mgu_band_symv(sys.n, sys.kd, sys.ldab, sys.C, -1.0, V, 1.0, a);
  mgu_band_symv(sys.n, sys.kd, sys.ldab, sys.K, -1.0, Y, 1.0, a);
  mgu_band_cholsolve(sys.n, sys.kd, sys.ldab, m->st_mchol, NULL, a);
}

void mg_guideway_preview(const mgModel* m, const mgData* d, int p, int n, double dt, double* out) {
  int mu = m->pt_mag[p], l = m->mag_line[mu], vi = m->pt_vehicle[p];
  const double* axis = &m->mag_axis[3 * mu];
  double dir = m->veh_dir[vi], V = d->veh_v[vi], sp = d->pt_s[p];
  /* rates of the rails in vehicle axes at chainage s: (w_y', w_z') =
   * (r_g' V, dir r_l' V) (as mg_guideway_inputs) */
  double rl[3], rg[3], prev = 0;
  for (int k = 0; k <= n; k++) {
    double s = sp + dir * V * k * dt;
    irr_at(m, l, m->pt_lev[p], s, rl);
    irr_at(m, l, m->pt_gui[p], s, rg);
    double rate = axis[1] * rg[1] * V + axis[2] * dir * rl[1] * V;
    if (k > 0) out[k - 1] = (rate - prev) / dt; /* mean acceleration over the period */
    prev = rate;
  }
}
