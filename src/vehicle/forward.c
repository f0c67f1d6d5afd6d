/* The forward pass: state derivative of the vehicle model M q'' = Q(q, q',
 * z, t), the magnet, controller and sensor state equations, and (monolithic
 * coupling) the structure. Two phases so that acceleration feedback needs no
 * algebraic loop: (1) forces from positions, velocities and states, solve
 * for q''; (2) measured accelerations, then the controllers' coil drive, the
 * magnet and controller state derivatives. */
#include <math.h>
#include <string.h>

#include "maglev/data.h"
#include "maglev/status.h"
#include "vehicle/forward_internal.h"

/* spring-dampers between bodies or to the track (spec.h: F2 = f0 - k d - c d') */
static void connection_forces(const mgModel* m, mgData* d, const double* q, const double* qd) {
  for (int c = 0; c < m->z.nconn; c++) {
    if (m->conn_type[c] != MG_CONN_SPRING_DAMPER) continue;
    const mgPointMap* m1 = &m->conn_map[2 * c];
    const mgPointMap* m2 = &m->conn_map[2 * c + 1];
    const double *k = &m->conn_k[3 * c], *cc = &m->conn_c[3 * c], *kr = &m->conn_kr[3 * c];
    const double *cr = &m->conn_cr[3 * c], *f0 = &m->conn_f0[3 * c];
    double u1[3], u2[3], v1[3], v2[3], r1[3], r2[3], w1[3], w2[3], f[3], mo[3];
    mg_pmap_apply(m1, m1->P, q, u1);
    mg_pmap_apply(m2, m2->P, q, u2);
    mg_pmap_apply(m1, m1->P, qd, v1);
    mg_pmap_apply(m2, m2->P, qd, v2);
    mg_pmap_apply(m1, m1->R, q, r1);
    mg_pmap_apply(m2, m2->R, q, r2);
    mg_pmap_apply(m1, m1->R, qd, w1);
    mg_pmap_apply(m2, m2->R, qd, w2);
    int b1 = m->conn_body[2 * c], b2 = m->conn_body[2 * c + 1];
    if (m->z.nlon && b1 >= 0) {
      /* bodies of two vehicles, one of them free: the change of their
       * chainage distance is part of the x deflection */
      int va = m->body_vehicle[b1], vb = m->body_vehicle[b2];
      if (va != vb && (m->veh_lon[va] >= 0 || m->veh_lon[vb] >= 0)) {
        double dir = m->veh_dir[va];
        u2[0] += dir * ((d->veh_s[vb] - d->veh_s[va]) - (m->veh_x0[vb] - m->veh_x0[va]));
        v2[0] += d->veh_v[vb] - d->veh_v[va];
      }
    }
    for (int a = 0; a < 3; a++) {
      double del = u2[a] - u1[a], ddel = v2[a] - v1[a];
      f[a] = f0[a] - k[a] * del - cc[a] * ddel;
      mo[a] = -kr[a] * (r2[a] - r1[a]) - cr[a] * (w2[a] - w1[a]);
      d->conn_f[3 * c + a] = f[a];
      d->conn_d[3 * c + a] = del;
    }
    mg_apply_force(m, d, m2, b2, f, d->Q);
    mg_pmap_addT(m2, m2->R, mo, d->Q);
    for (int a = 0; a < 3; a++) {
      f[a] = -f[a];
      mo[a] = -mo[a];
    }
    mg_apply_force(m, d, m1, b1, f, d->Q);
    mg_pmap_addT(m1, m1->R, mo, d->Q);
  }
}

/* unilateral points-plane contacts with regularised Coulomb friction
 * (seed 004 §29.3.4, §29.4.1.7) */
static void contact_forces(const mgModel* m, mgData* d, const double* q, const double* qd) {
  for (int k = 0; k < m->z.ncpt; k++) {
    int c = m->cpt_contact[k];
    const mgPointMap* pm = &m->cpt_map[k];
    double u[3], v[3];
    mg_pmap_apply(pm, pm->P, q, u);
    mg_pmap_apply(pm, pm->P, qd, v);
    const double* n = &m->contact_normal[3 * c];
    double pen = -m->contact_gap[c] - mg_dot3(n, u), penr = -mg_dot3(n, v), N = 0;
    if (m->contact_enabled[c] && pen > 0) {
      N = m->contact_k[c] * pen + m->contact_c[c] * penr;
      if (N < 0) N = 0;
    }
    d->contact_N[k] = N;
    if (N == 0) continue;
    /* sliding velocity relative to the track includes the vehicle speed */
    double vr[3] = {v[0] + d->veh_v[m->body_vehicle[m->contact_body[c]]], v[1], v[2]};
    double vn = mg_dot3(n, vr), vt[3], f[3];
    for (int a = 0; a < 3; a++) vt[a] = vr[a] - vn * n[a];
    double vs = m->contact_vslip[c], mu = m->contact_mu[c];
    double sl = sqrt(mg_dot3(vt, vt) + vs * vs);
    for (int a = 0; a < 3; a++) f[a] = N * n[a] - mu * N * vt[a] / sl;
    mg_apply_force(m, d, pm, m->contact_body[c], f, d->Q);
  }
}

/* displacement and velocity (vehicle axes) of point p of unit u: the
 * linear point map, or the exact kinematics of eq. (1) */
static void point_motion(const mgModel* m, int u, int p, const double* q, const double* qd,
                         double uu[3], double vv[3]) {
  int b = m->mag_body[u];
  if (b >= 0 && m->body_exact[b]) {
    mg_exact_point(m, b, &m->pt_body[3 * p], q, qd, NULL, uu, vv, NULL);
    return;
  }
  const mgPointMap* pm = &m->pt_map[p];
  mg_pmap_apply(pm, pm->P, q, uu);
  mg_pmap_apply(pm, pm->P, qd, vv);
}

/* phase 1 of the magnets: kinematics of every point and forces */
static int magnet_forces(const mgModel* m, mgData* d, double t, const double* x) {
  const double* q = x;
  const double* qd = x + m->z.ndof;
  for (int u = 0; u < m->z.nmag; u++) {
    const mgMagnetUnit* mu = &m->mag_unit[u];
    const double *axis = &m->mag_axis[3 * u], *lat = &m->mag_lateral[3 * u];
    double S0 = mu->S0, lshift = m->mag_lateral_shift[u];
    int p0 = m->mag_pt0[u];
    for (int i = 0; i < mu->npoint; i++) {
      int p = p0 + i;
      double uu[3], vv[3], *dir = &d->pt_dir[3 * p];
      point_motion(m, u, p, q, qd, uu, vv);
      mgMagnetKin* k = &d->kin[p];
      /* guideway displacement w (vehicle axes) and its rate at the point */
      const double* w = &d->pt_w[6 * p];
      double wv[3] = {0, w[0], w[1]}, wr[3] = {0, w[2], w[3]};
      k->disp = mg_dot3(axis, uu);
      k->track = mg_dot3(axis, wv);
      k->track_acc = 0; /* set in phase 2 */
      k->gap = S0 - k->disp + k->track;
      k->gapdot = -mg_dot3(axis, vv) + mg_dot3(axis, wr);
      memcpy(dir, axis, 3 * sizeof(double));
      if (m->mag_gap_model[u] == MG_GAP_VECTOR) {
        /* seed 001 eqs (1), (7), (8): r = r_b + r_g - (r_c + T r_a), the gap
         * its lateral-vertical length, the force along it */
        double ry = S0 * axis[1] + wv[1] - uu[1], rz = S0 * axis[2] + wv[2] - uu[2];
        double h = sqrt(ry * ry + rz * rz);
        dir[0] = 0;
        dir[1] = h > 0 ? ry / h : axis[1];
        dir[2] = h > 0 ? rz / h : axis[2];
        k->gap = h;
        k->gapdot = dir[1] * (wr[1] - vv[1]) + dir[2] * (wr[2] - vv[2]);
      }
      k->shift = mg_dot3(lat, uu) + lshift - mg_dot3(lat, wv);
      k->shiftdot = mg_dot3(lat, vv) - mg_dot3(lat, wr);
      int si = m->pt_sensor[p];
      /* a = (k/m) dx, seed 004 §29.3.3; ideal: set in phase 2 */
      k->accel = si >= 0 ? mg_sensor_accel_measure(m->mag_sensor_freq[u], &x[si]) : 0;
    }
    if (!m->mag_enabled[u]) {
      for (int i = 0; i < mu->npoint; i++) d->fa[p0 + i] = d->fl[p0 + i] = 0;
      continue;
    }
    int r = mu->type->force(mu, t, &d->kin[p0], x + m->mag_z[u], &d->fa[p0], &d->fl[p0]);
    if (r) {
      d->bad_point = p0;
      if (r > 0) mg_warning(d, MG_WARN_GAP_CLOSED, t, p0, d->kin[p0].gap);
      return r;
    }
    int b = m->mag_body[u];
    for (int i = 0; i < mu->npoint; i++) {
      int p = p0 + i;
      double f[3];
      const double* dir = &d->pt_dir[3 * p];
      for (int a = 0; a < 3; a++) f[a] = d->fa[p] * dir[a] + d->fl[p] * lat[a];
      if (b >= 0 && m->body_exact[b])
        mg_exact_force(m, b, &m->pt_body[3 * p], q, f, d->Q);
      else
        mg_apply_force(m, d, &m->pt_map[p], b, f, d->Q);
    }
  }
  return 0;
}

/* the unit's measurements for its controller */
static void control_input(const mgModel* m, mgData* d, int u, double t, const double* x,
                          mgControlInput* in) {
  const mgMagnetUnit* mu = &m->mag_unit[u];
  double* cur = &d->coil_i[m->mag_coil0[u]];
  in->t = t;
  in->npoint = mu->npoint;
  in->kin = &d->kin[m->mag_pt0[u]];
  in->ncoil = mu->ncoil;
  in->current = cur;
  in->disc = m->mag_ndisc[u] ? &d->disc[m->mag_disc0[u]] : NULL;
  in->npreview = m->mag_nprev[u];
  in->preview = m->mag_nprev[u] ? &d->preview[m->mag_prev0[u]] : NULL;
  if (mu->ncoil && mu->type->current) mu->type->current(mu, x + m->mag_z[u], cur);
}

/* phase 2: measured accelerations, sensor states, coil drive, magnet and
 * controller state derivatives */
static int magnet_derivs(const mgModel* m, mgData* d, double t, const double* x, double* xdot) {
  for (int u = 0; u < m->z.nmag; u++) {
    const mgMagnetUnit* mu = &m->mag_unit[u];
    const mgControllerUnit* mc = &m->mag_ctrl[u];
    const double* axis = &m->mag_axis[3 * u];
    int p0 = m->mag_pt0[u];
    for (int i = 0; i < mu->npoint; i++) {
      int p = p0 + i;
      const mgPointMap* pm = &m->pt_map[p];
      int b = m->mag_body[u];
      double aa[3];
      if (b >= 0 && m->body_exact[b]) {
        double uu[3], vv[3];
        mg_exact_point(m, b, &m->pt_body[3 * p], x, x + m->z.ndof, d->qacc, uu, vv, aa);
      } else {
        mg_pmap_apply(pm, pm->P, d->qacc, aa);
      }
      double acc = mg_track_frame_accel(m, d, p, x, mg_dot3(axis, aa));
      const double* w = &d->pt_w[6 * p];
      double wa[3] = {0, w[4], w[5]};
      d->kin[p].track_acc = mg_dot3(axis, wa);
      int si = m->pt_sensor[p];
      if (si >= 0) /* proof mass (seed 004 §29.3.3) */
        mg_sensor_accel_deriv(m->mag_sensor_freq[u], m->mag_sensor_zeta[u], &x[si], acc,
                              &xdot[si]);
      else
        d->kin[p].accel = acc;
    }
    int nz = m->mag_nz[u] + m->mag_nzc[u];
    double* zd = xdot + m->mag_z[u];
    if (nz == 0) continue;
    if (!m->mag_enabled[u] || !mu->type->deriv) {
      memset(zd, 0, (size_t)nz * sizeof(double));
      continue;
    }
    mgControlInput in;
    control_input(m, d, u, t, x, &in);
    double* cu = &d->coil_u[m->mag_coil0[u]];
    double* rate = mc->type && mc->type->has_rate_estimate ? &d->rate_est[p0] : NULL;
    const double* zc = x + m->mag_zc[u];
    /* a gap reference offset: the controller sees gap - ref (linear analysis) */
    int shift = d->inputs_on && mc->type;
    if (shift)
      for (int i = 0; i < mu->npoint; i++) d->kin[p0 + i].gap -= d->gap_ref[p0 + i];
    int r = mc->type ? mc->type->output(mc, mu, &in, zc, cu, rate, NULL) : 0;
    if (shift)
      for (int i = 0; i < mu->npoint; i++) d->kin[p0 + i].gap += d->gap_ref[p0 + i];
    mgCoilDrive drive = {cu, rate};
    if (!r) r = mu->type->deriv(mu, t, &d->kin[p0], x + m->mag_z[u], &drive, zd);
    if (shift)
      for (int i = 0; i < mu->npoint; i++) d->kin[p0 + i].gap -= d->gap_ref[p0 + i];
    if (!r && mc->type && mc->type->deriv) r = mc->type->deriv(mc, mu, &in, zc, xdot + m->mag_zc[u]);
    if (shift)
      for (int i = 0; i < mu->npoint; i++) d->kin[p0 + i].gap += d->gap_ref[p0 + i];
    if (r) {
      d->bad_point = p0;
      if (r > 0) mg_warning(d, MG_WARN_GAP_CLOSED, t, p0, d->kin[p0].gap);
      return r;
    }
  }
  return 0;
}

/* q'' = M^-1 Q */
static void accelerations(const mgModel* m, mgData* d) {
  memcpy(d->qacc, d->Q, (size_t)m->z.ndof * sizeof(double));
  mg_mass_solve(m, d->qacc);
}

/* the guideway state used by an evaluation: gw, or the model's own */
static mgGuideway own_guideway(const mgModel* m, const mgData* d, const mgGuideway* gw,
                               const double* x) {
  if (gw) return *gw;
  mgGuideway g = {NULL, NULL, NULL, NULL};
  if (m->st_x >= 0) {
    g.Y = x + m->st_x;
    g.V = x + m->st_x + m->z.nsd;
    g.A = d->st_acc;
  }
  return g;
}

int mg_forward(const mgModel* m, mgData* d, const mgGuideway* gw, double t, const double* x,
               double* xdot) {
  int nd = m->z.ndof;
  const double* q = x;
  const double* qd = x + nd;
  mgGuideway g = own_guideway(m, d, gw, x);
  int mono = !gw && m->st_x >= 0;
  d->t = t;
  d->bad_state = d->bad_point = -1;
  mg_guideway_vehicles(m, d, t, x);
  if (nd) memset(d->Q, 0, (size_t)nd * sizeof(double));
  if (m->z.nlon) memset(d->body_fx, 0, (size_t)m->z.nbody * sizeof(double));
  /* monolithic: the structure accelerations follow from the loads below */
  mg_guideway_inputs(m, d, g.u, g.Y, g.V, g.A, !mono);

  /* gravity and the d'Alembert forces of the moving track frame (straight
   * level track: -m a along x, -m g along z) */
  mg_track_frame_forces(m, d, t, d->Q);
  connection_forces(m, d, q, qd);
  contact_forces(m, d, q, qd);
  mg_disturbance_forces(m, d, t, q, d->Q); /* cross-wind gusts, seed 001 eqs (12), (16) */
  if (d->inputs_on) /* external forces and moments at the CGs (linear-analysis inputs) */
    for (int b = 0; b < m->z.nbody; b++) {
      const mgPointMap* cg = &m->body_cg[b];
      mg_pmap_addT(cg, cg->P, &d->ext_f[6 * b], d->Q);
      mg_pmap_addT(cg, cg->R, &d->ext_f[6 * b + 3], d->Q);
    }
  int r = magnet_forces(m, d, t, x);
  if (r) return r;
  /* propulsion and running resistances of free vehicles */
  if (m->lon_x >= 0) mg_longitudinal_forces(m, d, t, x, xdot);
  /* structure loads and, monolithic, the structure acceleration */
  if (m->st) {
    r = mg_guideway_loads(m, d, d->st_f);
    if (r) return r;
    if (mono) {
      mg_guideway_accel(m, d, g.Y, g.V);
      memcpy(xdot + m->st_x, g.V, (size_t)m->z.nsd * sizeof(double));
      memcpy(xdot + m->st_x + m->z.nsd, d->st_acc, (size_t)m->z.nsd * sizeof(double));
      mg_guideway_inputs_acc(m, d, g.Y, g.V, d->st_acc);
    }
  }
  /* exact bodies: the gyroscopic terms of Euler's equations (seed 001 eqs 14-16) */
  if (nd) mg_exact_gyro(m, qd, d->Q);
  if (nd) accelerations(m, d);
  /* free vehicles: their accelerations and the coupled q'' */
  if (m->lon_x >= 0) mg_longitudinal_accel(m, d, t, x, xdot);
  if (nd) {
    memcpy(xdot, qd, (size_t)nd * sizeof(double));
    memcpy(xdot + nd, d->qacc, (size_t)nd * sizeof(double));
    mg_exact_rates(m, q, qd, xdot); /* seed 001 eqs (17)-(19) */
  }
  r = magnet_derivs(m, d, t, x, xdot);
  if (r) return r;
  for (int i = 0; i < m->z.nx; i++)
    if (!isfinite(xdot[i])) {
      d->bad_state = i;
      return 1;
    }
  return 0;
}

void mg_forward_outputs(const mgModel* m, mgData* d, const mgGuideway* gw, double t,
                        const double* x) {
  int nd = m->z.ndof;
  const double* q = x;
  const double* qd = x + nd;
  /* body motion, kinetic energy 1/2 q'^T M q' (per block of M) */
  for (int b = 0; b < m->z.nbody; b++) {
    const mgPointMap* cg = &m->body_cg[b];
    mg_map_apply(cg->P, cg->dof, q, &d->body_u[6 * b]);
    mg_map_apply(cg->R, cg->dof, q, &d->body_u[6 * b + 3]);
    mg_map_apply(cg->P, cg->dof, qd, &d->body_v[6 * b]);
    mg_map_apply(cg->R, cg->dof, qd, &d->body_v[6 * b + 3]);
    mg_map_apply(cg->P, cg->dof, d->qacc, &d->body_a[6 * b]);
    mg_map_apply(cg->R, cg->dof, d->qacc, &d->body_a[6 * b + 3]);
  }
  double ke = 0;
  for (int k = 0; k < m->z.nblock; k++) {
    int q0 = m->block_q0[k], n = m->block_n[k];
    for (int j = q0; j < q0 + n; j++) {
      double mv = 0;
      const double* col = &m->mass[(size_t)j * nd];
      for (int i = q0; i < q0 + n; i++) mv += col[i] * qd[i];
      ke += 0.5 * qd[j] * mv;
    }
  }
  if (m->lon_x >= 0) ke += mg_longitudinal_outputs(m, d, x);
  d->kinetic = ke;
  /* magnet and controller unit channels */
  for (int u = 0; u < m->z.nmag; u++) {
    const mgMagnetUnit* mu = &m->mag_unit[u];
    const mgControllerUnit* mc = &m->mag_ctrl[u];
    double* out = &d->unit_chan[m->mag_ch0[u]];
    if (mu->type->nchannel && mu->type->channels)
      mu->type->channels(mu, t, &d->kin[m->mag_pt0[u]], x + m->mag_z[u], out);
    if (mc->type && mc->type->nchannel && mc->type->channels) {
      mgControlInput in;
      control_input(m, d, u, t, x, &in);
      mc->type->channels(mc, mu, &in, x + m->mag_zc[u], out + mu->type->nchannel);
    }
  }
  /* the structure state for structure output channels */
  mgGuideway g = own_guideway(m, d, gw, x);
  d->st_valid = m->st && g.Y;
  if (d->st_valid) {
    size_t n = (size_t)m->z.nsd * sizeof(double);
    memcpy(d->st_Y, g.Y, n);
    if (g.V) memcpy(d->st_V, g.V, n); else memset(d->st_V, 0, n);
    if (g.A) memcpy(d->st_A, g.A, n); else memset(d->st_A, 0, n);
  }
}

int mg_eval(const mgModel* m, mgData* d, double t, const double* x, double* xdot) {
  int r = mg_forward(m, d, NULL, t, x, xdot);
  /* outputs also when only a derivative is not finite (the state is shown) */
  if (r == 0 || (r > 0 && d->bad_state >= 0)) mg_forward_outputs(m, d, NULL, t, x);
  return r;
}

int mg_forward_magnet_loads(const mgModel* m, mgData* d, const mgGuideway* gw, double t,
                            const double* x) {
  mgGuideway g = own_guideway(m, d, gw, x);
  d->t = t;
  mg_guideway_vehicles(m, d, t, x);
  mg_guideway_inputs(m, d, g.u, g.Y, g.V, g.A, 0);
  int r = magnet_forces(m, d, t, x);
  if (r) return r;
  return m->st ? mg_guideway_loads(m, d, d->st_f) : 0;
}

void mg_forward_guideway(const mgModel* m, mgData* d, const mgGuideway* gw, double t) {
  mg_guideway_vehicles(m, d, t, d->x);
  if (gw)
    mg_guideway_inputs(m, d, gw->u, gw->Y, gw->V, gw->A, 1);
  else
    mg_guideway_inputs(m, d, NULL, NULL, NULL, NULL, 1);
}

int mg_forward_rederive(const mgModel* m, mgData* d, double t, const double* x, double* xdot) {
  int r = magnet_derivs(m, d, t, x, xdot);
  if (r) return r;
  for (int i = 0; i < m->z.nx; i++)
    if (!isfinite(xdot[i])) {
      d->bad_state = i;
      return 1;
    }
  return 0;
}

int mg_forward_sample(const mgModel* m, mgData* d, double t, const double* x) {
  for (int u = 0; u < m->z.nmag; u++) {
    if (!m->mag_ndisc[u] || !m->mag_enabled[u]) continue;
    const mgControllerUnit* mc = &m->mag_ctrl[u];
    /* the guideway ahead of the unit's points (seed 001 Part II: preview) */
    int np = m->mag_nprev[u];
    for (int i = 0; np && i < m->mag_unit[u].npoint; i++)
      mg_guideway_preview(m, d, m->mag_pt0[u] + i, np, m->sample_period,
                          &d->preview[m->mag_prev0[u] + i * np]);
    mgControlInput in;
    control_input(m, d, u, t, x, &in);
    int r = mc->type->sample(mc, &m->mag_unit[u], &in, x + m->mag_zc[u], &d->disc[m->mag_disc0[u]]);
    if (r) {
      d->bad_point = m->mag_pt0[u];
      return r;
    }
  }
  return 0;
}
