/* Exact rotations of a root body (seed 001 §2.1): the roll-pitch-yaw
 * matrix of eq. (2), the point kinematics r_c + T r_a of eq. (1), forces
 * and moments (eqs 8-11), Euler's equations with the gyroscopic terms
 * (eqs 14-16) and the angle rates (eqs 17-19). Coordinates of the body:
 * translations (x, y, z) of the CG in vehicle axes and the angles (phi,
 * theta, psi); velocities: the CG velocity and the body-axis rates
 * omega = (omega_x, omega_y, omega_z). */
#include <math.h>

#include "vehicle/forward_internal.h"

void mg_rpy_matrix(double phi, double theta, double psi, double T[9]) {
  /* seed 001 eq. (2): carbody to inertial, yaw psi about z, then pitch theta
   * about the new y, then roll phi about the new x */
  double cf = cos(phi), sf = sin(phi), ct = cos(theta), st = sin(theta);
  double cp = cos(psi), sp = sin(psi);
  T[0] = ct * cp;
  T[1] = sf * st * cp - cf * sp;
  T[2] = cf * st * cp + sf * sp;
  T[3] = ct * sp;
  T[4] = sf * st * sp + cf * cp;
  T[5] = cf * st * sp - sf * cp;
  T[6] = -st;
  T[7] = sf * ct;
  T[8] = cf * ct;
}

/* value of coordinate j (0..5) of root body b in x (0 when fixed) */
static double coord(const mgModel* m, int b, int j, const double* x) {
  int q = m->root_dof[6 * b + j];
  return q >= 0 ? x[q] : 0.0;
}

static void cross3(const double a[3], const double b[3], double c[3]) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

static void matvec(const double T[9], const double a[3], double out[3]) {
  for (int i = 0; i < 3; i++) out[i] = T[3 * i] * a[0] + T[3 * i + 1] * a[1] + T[3 * i + 2] * a[2];
}

void mg_exact_point(const mgModel* m, int b, const double ra[3], const double* q,
                    const double* qd, const double* qdd, double u[3], double v[3],
                    double a[3]) {
  double T[9], w[3], wr[3], tmp[3];
  mg_rpy_matrix(coord(m, b, 3, q), coord(m, b, 4, q), coord(m, b, 5, q), T);
  for (int i = 0; i < 3; i++) w[i] = coord(m, b, 3 + i, qd);
  /* eq. (1): the point at r_c + T r_a, its displacement from r_a */
  matvec(T, ra, tmp);
  for (int i = 0; i < 3; i++) u[i] = coord(m, b, i, q) + tmp[i] - ra[i];
  /* velocity r_c' + T (omega x r_a) */
  cross3(w, ra, wr);
  if (v) {
    matvec(T, wr, tmp);
    for (int i = 0; i < 3; i++) v[i] = coord(m, b, i, qd) + tmp[i];
  }
  /* acceleration r_c'' + T (omega' x r_a + omega x (omega x r_a)) */
  if (a && qdd) {
    double wd[3], e[3], f[3];
    for (int i = 0; i < 3; i++) wd[i] = coord(m, b, 3 + i, qdd);
    cross3(wd, ra, e);
    cross3(w, wr, f);
    for (int i = 0; i < 3; i++) e[i] += f[i];
    matvec(T, e, tmp);
    for (int i = 0; i < 3; i++) a[i] = coord(m, b, i, qdd) + tmp[i];
  }
}

void mg_exact_force(const mgModel* m, int b, const double ra[3], const double* q,
                    const double f[3], double* Q) {
  double T[9], fb[3], mo[3];
  mg_rpy_matrix(coord(m, b, 3, q), coord(m, b, 4, q), coord(m, b, 5, q), T);
  /* eqs (9), (11): the moment about the CG in carbody axes, r_a x T^T F */
  for (int i = 0; i < 3; i++) fb[i] = T[i] * f[0] + T[3 + i] * f[1] + T[6 + i] * f[2];
  cross3(ra, fb, mo);
  for (int j = 0; j < 3; j++) {
    int qt = m->root_dof[6 * b + j], qr = m->root_dof[6 * b + 3 + j];
    if (qt >= 0) Q[qt] += f[j];
    if (qr >= 0) Q[qr] += mo[j];
  }
}

void mg_exact_gyro(const mgModel* m, const double* qd, double* Q) {
  for (int b = 0; b < m->z.nbody; b++) {
    if (!m->body_exact[b]) continue;
    const double* I = &m->body_inertia[3 * b];
    double wx = coord(m, b, 3, qd), wy = coord(m, b, 4, qd), wz = coord(m, b, 5, qd);
    /* eqs (14)-(16): I_x omega_x' = M_x + (I_y - I_z) omega_y omega_z, ... */
    Q[m->root_dof[6 * b + 3]] += (I[1] - I[2]) * wy * wz;
    Q[m->root_dof[6 * b + 4]] += (I[2] - I[0]) * wz * wx;
    Q[m->root_dof[6 * b + 5]] += (I[0] - I[1]) * wx * wy;
  }
}

void mg_exact_rates(const mgModel* m, const double* q, const double* qd, double* qdot) {
  for (int b = 0; b < m->z.nbody; b++) {
    if (!m->body_exact[b]) continue;
    double phi = coord(m, b, 3, q), theta = coord(m, b, 4, q);
    double wx = coord(m, b, 3, qd), wy = coord(m, b, 4, qd), wz = coord(m, b, 5, qd);
    double sf = sin(phi), cf = cos(phi), s = wy * sf + wz * cf;
    /* eqs (17)-(19) */
    qdot[m->root_dof[6 * b + 3]] = wx + s * tan(theta);
    qdot[m->root_dof[6 * b + 4]] = wy * cf - wz * sf;
    qdot[m->root_dof[6 * b + 5]] = s / cos(theta);
  }
}
