/* The designed alignment in the vehicle dynamics: gravity and d'Alembert
 * forces of the moving, curved and superelevated track frame, track-frame
 * (TSC) body channels and accelerometer compensation (seed 004 §29.8.2,
 * §29.8.7). Formulation and neglected terms: docs/track-format.md,
 * "Track frame in the dynamics".
 *
 * Track centreline r(s) with s the horizontal chainage: r' = (cos psi,
 * sin psi, g), r'' = (-kappa sin psi, kappa cos psi, g'), grade g = tan theta.
 * Frame axes: e_x = r'/|r'|, e_y = cos(phi) e_y0 - sin(phi) e_z0,
 * e_z = sin(phi) e_y0 + cos(phi) e_z0 (e_y0 horizontal left, e_z0 = e_x x e_y0).
 * The origin moves with s' = dir v, s'' = dir a, so its acceleration
 * A = r' s'' + r'' s'^2 has, in vehicle axes (kappa, phi, theta as seen by the
 * vehicle: multiplied by dir),
 *   A_x = a / cos(theta) + v^2 g' sin(theta)
 *   A_y = v^2 (kappa cos(phi) - g' cos(theta) sin(phi))
 *   A_z = v^2 (kappa sin(phi) + g' cos(theta) cos(phi))
 * and gravity G = (-g sin(theta), g sin(phi) cos(theta), -g cos(phi) cos(theta)).
 * A body of mass m gets f = m (G - A); the frame's angular acceleration gives
 * the Euler moments M = -I omega_f' (finite parts only). */
#include <math.h>
#include <stdio.h>

#include "maglev/track_geometry.h"
#include "vehicle/forward_internal.h"

void mg_track_frame_at(const mgModel* m, const mgData* d, int veh, double s, mgTrackFrame* tf) {
  double dir = m->veh_dir[veh];
  double g = m->opt.gravity, v = d->veh_v[veh], a = d->veh_a[veh];
  tf->s = s;
  tf->v = v;
  tf->a = a;
  tf->kappa = tf->dkappa = tf->phi = tf->dphi = tf->theta = tf->vcurv = 0;
  if (m->geom) {
    mgGeomPoint p;
    mg_geom_eval(m->geom, s, &p); /* outside: end tangents, curvature 0 */
    /* as seen by the vehicle: odd quantities change sign with dir, their
     * derivatives along the distance run do not */
    tf->kappa = dir * p.curvature;
    tf->dkappa = p.dcurvature;
    tf->phi = dir * p.superelevation;
    tf->dphi = p.dsuperelevation;
    tf->theta = atan(dir * p.grade);
    tf->vcurv = p.vcurvature;
  }
  double st = sin(tf->theta), ct = cos(tf->theta), sf = sin(tf->phi), cf = cos(tf->phi);
  double v2 = v * v;
  tf->acc[0] = a / ct + v2 * tf->vcurv * st;
  tf->acc[1] = v2 * (tf->kappa * cf - tf->vcurv * ct * sf);
  tf->acc[2] = v2 * (tf->kappa * sf + tf->vcurv * ct * cf);
  tf->grav[0] = -g * st;
  tf->grav[1] = g * sf * ct;
  tf->grav[2] = -g * cf * ct;
}

/* chainage of body b's CG */
static double body_chainage(const mgModel* m, const mgData* d, int b) {
  int vi = m->body_vehicle[b];
  double dir = m->veh_dir[vi];
  return d->veh_s[vi] + dir * m->body_pos[3 * b];
}

void mg_track_frame_forces(const mgModel* m, mgData* d, double t, double* Q) {
  (void)t;
  double g = m->opt.gravity;
  for (int b = 0; b < m->z.nbody; b++) {
    const mgPointMap* cg = &m->body_cg[b];
    const double mass = m->body_mass[b], *inertia = &m->body_inertia[3 * b];
    int vi = m->body_vehicle[b];
    if (!m->geom) { /* straight level track: exactly the plain gravity */
      double f[3] = {-mass * d->veh_a[vi], 0, -mass * g};
      mg_apply_force(m, d, cg, b, f, Q);
      continue;
    }
    mgTrackFrame tf;
    mg_track_frame_at(m, d, vi, body_chainage(m, d, b), &tf);
    double f[3];
    for (int k = 0; k < 3; k++) f[k] = mass * (tf.grav[k] - tf.acc[k]);
    mg_apply_force(m, d, cg, b, f, Q);
    /* Euler moments -I omega_f' of the frame's angular acceleration, the
     * finite parts: omega_f = (-v phi', -v theta', v kappa) (roll, pitch,
     * yaw, small-angle projections), d/dt = a (.) + v^2 (.)'; the Dirac
     * parts at kinks of the superelevation and grade are neglected */
    double ct = cos(tf.theta);
    double mo[3] = {inertia[0] * tf.a * tf.dphi, inertia[1] * tf.a * tf.vcurv * ct * ct,
                    -inertia[2] * (tf.a * tf.kappa + tf.v * tf.v * tf.dkappa)};
    mg_map_addT(cg->R, cg->dof, mo, Q);
  }
}

double mg_track_frame_kappa(const mgModel* m, const mgData* d, int b) {
  if (!m->geom) return 1.0;
  mgGeomPoint p;
  mg_geom_eval(m->geom, body_chainage(m, d, b), &p);
  return sqrt(1 + p.grade * p.grade); /* 1 / cos(theta) */
}

double mg_track_frame_dqda(const mgModel* m, const mgData* d, int veh, double* dq) {
  double mk = 0;
  for (int b = 0; b < m->z.nbody; b++) {
    if (m->body_vehicle[b] != veh) continue;
    const mgPointMap* cg = &m->body_cg[b];
    const double mass = m->body_mass[b], *inertia = &m->body_inertia[3 * b];
    if (!m->geom) {
      double f[3] = {-mass, 0, 0};
      mg_map_addT(cg->P, cg->dof, f, dq);
      mk += mass;
      continue;
    }
    /* the a-linear parts of mg_track_frame_forces: -m a / cos(theta) along
     * x and the Euler moments of the frame's angular acceleration */
    mgTrackFrame tf;
    mg_track_frame_at(m, d, veh, body_chainage(m, d, b), &tf);
    double ct = cos(tf.theta);
    double f[3] = {-mass / ct, 0, 0};
    mg_map_addT(cg->P, cg->dof, f, dq);
    double mo[3] = {inertia[0] * tf.dphi, inertia[1] * tf.vcurv * ct * ct, -inertia[2] * tf.kappa};
    mg_map_addT(cg->R, cg->dof, mo, dq);
    mk += mass / ct;
  }
  return mk;
}

double mg_track_frame_channel(const mgModel* m, const mgData* d, int body, int kind) {
  mgTrackFrame tf;
  mg_track_frame_at(m, d, m->body_vehicle[body], body_chainage(m, d, body), &tf);
  const double* ar = &d->body_a[6 * body];
  switch (kind) {
    case MG_TF_AY_UNCOMP:
      return ar[1] + tf.acc[1] - tf.grav[1];
    case MG_TF_AY_COMP:
      return ar[1];
    case MG_TF_AZ_UNCOMP:
      return ar[2] + tf.acc[2] - tf.grav[2] - m->opt.gravity;
    default:
      return 0;
  }
}

double mg_comfort_point_accel(const mgModel* m, const mgData* d, int k, int axis) {
  int b = m->cft_body[k];
  const double* r = &m->cft_point[3 * k];
  const double* a = &d->body_a[6 * b];
  const double* al = &d->body_a[6 * b + 3];
  /* rigid body, small rotations: a_P = a_cg + alpha x r (the centripetal
   * omega x (omega x r) is second order) */
  double ap[3] = {a[0] + al[1] * r[2] - al[2] * r[1], a[1] + al[2] * r[0] - al[0] * r[2],
                  a[2] + al[0] * r[1] - al[1] * r[0]};
  if (m->body_exact[b]) {
    /* exact rotations (seed 001 eqs 1-2): a_cg + T (omega' x r + omega x (omega x r)),
     * body_u: the angles, body_v: the body-axis rates */
    const double *ang = &d->body_u[6 * b + 3], *w = &d->body_v[6 * b + 3];
    double T[9], wr[3], e[3];
    mg_rpy_matrix(ang[0], ang[1], ang[2], T);
    wr[0] = w[1] * r[2] - w[2] * r[1];
    wr[1] = w[2] * r[0] - w[0] * r[2];
    wr[2] = w[0] * r[1] - w[1] * r[0];
    e[0] = al[1] * r[2] - al[2] * r[1] + w[1] * wr[2] - w[2] * wr[1];
    e[1] = al[2] * r[0] - al[0] * r[2] + w[2] * wr[0] - w[0] * wr[2];
    e[2] = al[0] * r[1] - al[1] * r[0] + w[0] * wr[1] - w[1] * wr[0];
    for (int i = 0; i < 3; i++)
      ap[i] = a[i] + T[3 * i] * e[0] + T[3 * i + 1] * e[1] + T[3 * i + 2] * e[2];
  }
  if (m->geom && axis == 1) return ap[1] - a[1] + mg_track_frame_channel(m, d, b, MG_TF_AY_UNCOMP);
  if (m->geom && axis == 2) return ap[2] - a[2] + mg_track_frame_channel(m, d, b, MG_TF_AZ_UNCOMP);
  return axis >= 0 && axis < 3 ? ap[axis] : 0;
}

double mg_track_frame_accel(const mgModel* m, const mgData* d, int p, const double* x, double acc) {
  if (!m->geom) return acc;
  int u = m->pt_mag[p];
  const double* axis = &m->mag_axis[3 * u];
  if (axis[1] == 0) return acc;
  int vi = m->pt_vehicle[p];
  mgTrackFrame tf;
  mg_track_frame_at(m, d, vi, d->pt_s[p], &tf);
  double lat = 0;
  if (!m->mag_comp_curve[u]) lat += tf.v * tf.v * tf.kappa * cos(tf.phi);
  if (!m->mag_comp_gravity[u]) {
    /* specific force of gravity on the sensor's lateral axis rolled by
     * (track roll -phi) + (body roll r_x): g sin(r_x - phi) cos(theta) */
    double r[3];
    const mgPointMap* pm = &m->pt_map[p];
    mg_map_apply(pm->R, pm->dof, x, r);
    lat += m->opt.gravity * sin(r[0] - tf.phi) * cos(tf.theta);
  }
  return acc + axis[1] * lat;
}
