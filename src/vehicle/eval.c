/* State derivative of the vehicle model: M q'' = Q(q, q', z, t), magnet and
 * sensor state equations. Two phases so that acceleration feedback needs no
 * algebraic loop: (1) forces from positions, velocities and states, solve for
 * q''; (2) measured accelerations, then magnet and sensor state derivatives. */
#include <lapacke.h>
#include <math.h>
#include <string.h>

#include "maglev/model.h"
#include "maglev/status.h"
#include "guideway/guideway_runtime.h"
#include "model/model_internal.h"
#include "vehicle/track_frame.h"

/* spring-dampers between bodies or to the track (spec.h: F2 = f0 - k d - c d') */
static void connection_forces(const mgModel* m, mgData* d, const double* q, const double* qd) {
  const mgSpec* s = m->spec;
  for (int c = 0; c < s->nconn; c++) {
    const mgSpecConnection* cn = &s->conn[c];
    if (cn->type != MG_CONN_SPRING_DAMPER) continue;
    const mgPointMap* m1 = &m->conn_map[2 * c];
    const mgPointMap* m2 = &m->conn_map[2 * c + 1];
    double u1[3], u2[3], v1[3], v2[3], r1[3], r2[3], w1[3], w2[3], f[3], mo[3];
    mg_map_apply(m1->P, m1->dof, q, u1);
    mg_map_apply(m2->P, m2->dof, q, u2);
    mg_map_apply(m1->P, m1->dof, qd, v1);
    mg_map_apply(m2->P, m2->dof, qd, v2);
    mg_map_apply(m1->R, m1->dof, q, r1);
    mg_map_apply(m2->R, m2->dof, q, r2);
    mg_map_apply(m1->R, m1->dof, qd, w1);
    mg_map_apply(m2->R, m2->dof, qd, w2);
    for (int a = 0; a < 3; a++) {
      double del = u2[a] - u1[a], ddel = v2[a] - v1[a];
      f[a] = cn->f0[a] - cn->k[a] * del - cn->c[a] * ddel;
      mo[a] = -cn->kr[a] * (r2[a] - r1[a]) - cn->cr[a] * (w2[a] - w1[a]);
      d->conn_f[3 * c + a] = f[a];
      d->conn_d[3 * c + a] = del;
    }
    mg_map_addT(m2->P, m2->dof, f, d->Q);
    mg_map_addT(m2->R, m2->dof, mo, d->Q);
    for (int a = 0; a < 3; a++) {
      f[a] = -f[a];
      mo[a] = -mo[a];
    }
    mg_map_addT(m1->P, m1->dof, f, d->Q);
    mg_map_addT(m1->R, m1->dof, mo, d->Q);
  }
}

/* unilateral points-plane contacts with regularised Coulomb friction
 * (seed 004 §29.3.4, §29.4.1.7) */
static void contact_forces(const mgModel* m, mgData* d, const double* q, const double* qd) {
  const mgSpec* s = m->spec;
  for (int k = 0; k < m->ncpt; k++) {
    const mgSpecContact* ct = &s->contact[m->cpt_contact[k]];
    const mgPointMap* pm = &m->cpt_map[k];
    double u[3], v[3];
    mg_map_apply(pm->P, pm->dof, q, u);
    mg_map_apply(pm->P, pm->dof, qd, v);
    const double* n = ct->normal;
    double pen = -ct->gap - mg_dot3(n, u), penr = -mg_dot3(n, v), N = 0;
    if (ct->enabled && pen > 0) {
      N = ct->k * pen + ct->c * penr;
      if (N < 0) N = 0;
    }
    d->contact_N[k] = N;
    if (N == 0) continue;
    /* sliding velocity relative to the track includes the vehicle speed */
    double vr[3] = {v[0] + d->veh_v[s->body[ct->body].vehicle], v[1], v[2]};
    double vn = mg_dot3(n, vr), vt[3], f[3];
    for (int a = 0; a < 3; a++) vt[a] = vr[a] - vn * n[a];
    double sl = sqrt(mg_dot3(vt, vt) + ct->v_slip * ct->v_slip);
    for (int a = 0; a < 3; a++) f[a] = N * n[a] - ct->mu * N * vt[a] / sl;
    mg_map_addT(pm->P, pm->dof, f, d->Q);
  }
}

/* phase 1 of the magnets: kinematics of every point and forces */
static int magnet_forces(const mgModel* m, mgData* d, double t, const double* x) {
  const mgSpec* s = m->spec;
  const double* q = x;
  const double* qd = x + m->ndof;
  for (int u = 0; u < s->nmag; u++) {
    const mgSpecMagnet* mg = &s->mag[u];
    int p0 = m->mag_pt0[u];
    for (int i = 0; i < mg->npoint; i++) {
      int p = p0 + i;
      const mgPointMap* pm = &m->pt_map[p];
      double uu[3], vv[3];
      mg_map_apply(pm->P, pm->dof, q, uu);
      mg_map_apply(pm->P, pm->dof, qd, vv);
      mgMagnetKin* k = &d->kin[p];
      /* guideway displacement w (vehicle axes) and its rate at the point */
      const double* w = &d->pt_w[6 * p];
      double wv[3] = {0, w[0], w[1]}, wr[3] = {0, w[2], w[3]};
      k->disp = mg_dot3(mg->axis, uu);
      k->track = mg_dot3(mg->axis, wv);
      k->track_acc = 0; /* set in phase 2 */
      k->gap = mg->S0 - k->disp + k->track;
      k->gapdot = -mg_dot3(mg->axis, vv) + mg_dot3(mg->axis, wr);
      k->shift = mg_dot3(mg->lateral, uu) + mg->lateral_shift - mg_dot3(mg->lateral, wv);
      k->shiftdot = mg_dot3(mg->lateral, vv) - mg_dot3(mg->lateral, wr);
      if (m->pt_sensor[p] >= 0) {
        double om = 2 * M_PI * mg->sensor_freq;
        k->accel = -om * om * x[m->pt_sensor[p]]; /* a = (k/m) dx, seed 004 §29.3.3 */
      } else {
        k->accel = 0; /* ideal: set in phase 2 */
      }
    }
    if (!mg->enabled) {
      for (int i = 0; i < mg->npoint; i++) d->fa[p0 + i] = d->fl[p0 + i] = 0;
      continue;
    }
    int r = mg->type->force(mg, t, &d->kin[p0], x + m->mag_z[u], &d->fa[p0], &d->fl[p0]);
    if (r) {
      d->bad_index = p0;
      return r;
    }
    for (int i = 0; i < mg->npoint; i++) {
      int p = p0 + i;
      double f[3];
      for (int a = 0; a < 3; a++) f[a] = d->fa[p] * mg->axis[a] + d->fl[p] * mg->lateral[a];
      mg_map_addT(m->pt_map[p].P, m->pt_map[p].dof, f, d->Q);
    }
  }
  return 0;
}

/* phase 2: measured accelerations, sensor and magnet state derivatives */
static int magnet_derivs(const mgModel* m, mgData* d, double t, const double* x, double* xdot) {
  const mgSpec* s = m->spec;
  for (int u = 0; u < s->nmag; u++) {
    const mgSpecMagnet* mg = &s->mag[u];
    int p0 = m->mag_pt0[u];
    for (int i = 0; i < mg->npoint; i++) {
      int p = p0 + i;
      const mgPointMap* pm = &m->pt_map[p];
      double aa[3];
      mg_map_apply(pm->P, pm->dof, d->qacc, aa);
      double acc = mg_track_frame_accel(m, d, p, x, mg_dot3(mg->axis, aa));
      const double* w = &d->pt_w[6 * p];
      double wa[3] = {0, w[4], w[5]};
      d->kin[p].track_acc = mg_dot3(mg->axis, wa);
      int si = m->pt_sensor[p];
      if (si >= 0) {
        /* proof mass xi'' + 2 zeta w xi' + w^2 xi = -a_casing (seed 004 §29.3.3) */
        double om = 2 * M_PI * mg->sensor_freq;
        xdot[si] = x[si + 1];
        xdot[si + 1] = -2 * mg->sensor_zeta * om * x[si + 1] - om * om * x[si] - acc;
      } else {
        d->kin[p].accel = acc;
      }
    }
    int nz = m->mag_nz[u];
    double* zd = xdot + m->mag_z[u];
    if (nz == 0) continue;
    if (!mg->enabled || !mg->type->deriv) {
      memset(zd, 0, (size_t)nz * sizeof(double));
      continue;
    }
    int r = mg->type->deriv(mg, t, &d->kin[p0], x + m->mag_z[u], zd);
    if (r) {
      d->bad_index = p0;
      return r;
    }
  }
  return 0;
}

int mg_eval_magnet_loads(const mgModel* m, mgData* d, double t, const double* x) {
  d->t = t;
  mg_guideway_vehicles(m, d, t);
  mg_guideway_inputs(m, d, 0);
  int r = magnet_forces(m, d, t, x);
  if (r) return r;
  return m->st ? mg_guideway_loads(m, d, d->st_f) : 0;
}

int mg_eval(const mgModel* m, mgData* d, double t, const double* x, double* xdot) {
  const mgSpec* s = m->spec;
  int nd = m->ndof;
  const double* q = x;
  const double* qd = x + nd;
  d->t = t;
  mg_guideway_vehicles(m, d, t);
  if (nd) memset(d->Q, 0, (size_t)nd * sizeof(double));
  /* guideway state: part of x in the monolithic coupling */
  if (m->st_x >= 0) {
    d->gY = x + m->st_x;
    d->gV = x + m->st_x + m->nsd;
    d->gA = d->st_acc;
  }
  mg_guideway_inputs(m, d, m->st_x < 0);

  /* gravity and the d'Alembert forces of the moving track frame (straight
   * level track: -m a along x, -m g along z) */
  mg_track_frame_forces(m, d, t, d->Q);
  connection_forces(m, d, q, qd);
  contact_forces(m, d, q, qd);
  int r = magnet_forces(m, d, t, x);
  if (r) return r;
  /* structure loads and, monolithic, the structure acceleration */
  if (m->st) {
    r = mg_guideway_loads(m, d, d->st_f);
    if (r) return r;
    if (m->st_x >= 0) {
      mg_guideway_accel(m, d);
      memcpy(xdot + m->st_x, d->gV, (size_t)m->nsd * sizeof(double));
      memcpy(xdot + m->st_x + m->nsd, d->st_acc, (size_t)m->nsd * sizeof(double));
      mg_guideway_inputs(m, d, 1);
    }
  }

  /* q'' = M^-1 Q with the Cholesky factors of the per-root blocks of M
   * computed at compile time (forward and back substitution, <= 6 x 6) */
  if (nd) {
    memcpy(d->qacc, d->Q, (size_t)nd * sizeof(double));
    for (int k = 0; k < m->nblock; k++) {
      int n = m->block_n[k];
      const double* L = &m->block_chol[36 * k];
      double* y = d->qacc + m->block_q0[k];
      for (int i = 0; i < n; i++) {
        double v = y[i];
        for (int j = 0; j < i; j++) v -= L[j * n + i] * y[j];
        y[i] = v / L[i * n + i];
      }
      for (int i = n - 1; i >= 0; i--) {
        double v = y[i];
        for (int j = i + 1; j < n; j++) v -= L[i * n + j] * y[j];
        y[i] = v / L[i * n + i];
      }
    }
    memcpy(xdot, qd, (size_t)nd * sizeof(double));
    memcpy(xdot + nd, d->qacc, (size_t)nd * sizeof(double));
  }
  r = magnet_derivs(m, d, t, x, xdot);
  if (r) return r;

  /* body motion for outputs, kinetic energy 1/2 q'^T M q' */
  for (int b = 0; b < s->nbody; b++) {
    const mgPointMap* cg = &m->body_cg[b];
    mg_map_apply(cg->P, cg->dof, q, &d->body_u[6 * b]);
    mg_map_apply(cg->R, cg->dof, q, &d->body_u[6 * b + 3]);
    mg_map_apply(cg->P, cg->dof, qd, &d->body_v[6 * b]);
    mg_map_apply(cg->R, cg->dof, qd, &d->body_v[6 * b + 3]);
    mg_map_apply(cg->P, cg->dof, d->qacc, &d->body_a[6 * b]);
    mg_map_apply(cg->R, cg->dof, d->qacc, &d->body_a[6 * b + 3]);
  }
  double ke = 0; /* per block of M */
  for (int k = 0; k < m->nblock; k++) {
    int q0 = m->block_q0[k], n = m->block_n[k];
    for (int j = q0; j < q0 + n; j++) {
      double mv = 0;
      const double* col = &m->mass[(size_t)j * nd];
      for (int i = q0; i < q0 + n; i++) mv += col[i] * qd[i];
      ke += 0.5 * qd[j] * mv;
    }
  }
  d->kinetic = ke;
  for (int i = 0; i < m->nx; i++)
    if (!isfinite(xdot[i])) {
      d->bad_index = i;
      return 1;
    }
  /* unit channels */
  for (int u = 0; u < s->nmag; u++) {
    const mgSpecMagnet* mg = &s->mag[u];
    if (mg->type->nchannel && mg->type->channels)
      mg->type->channels(mg, t, &d->kin[m->mag_pt0[u]], x + m->mag_z[u],
                         &d->mag_chan[m->mag_ch0[u]]);
  }
  return 0;
}
