/* The shipped seed-001 vehicle (models/sc/vehicle.yaml): canted SC hybrid
 * modules on a carbody with exact rotations.
 * (a) the cant beta = atan(w_c/h_c) puts every module force through the
 *     vehicle axis: zero moments and the weight carried at the nominal state;
 * (b) at a displaced pose with off-nominal trim currents, module forces
 *     (eqs 7, 23) and the trim-current equation (24) against the seed's
 *     formulas written out here;
 * (c) from a 2 mm / 0.3 degree offset the PD baseline brings every gap back
 *     to 40 mm. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/model.h"
#include "maglev/sim.h"
#include "maglev/status.h"

#define MODEL MG_SOURCE_DIR "/models/sc/vehicle.yaml"

static double param(const mgModel* m, const char* name) {
  return m->param_value[mg_name2id(m, MG_OBJ_PARAM, name)];
}

static void rpy(double f, double t, double p, double T[3][3]) {
  T[0][0] = cos(t) * cos(p);
  T[0][1] = sin(f) * sin(t) * cos(p) - cos(f) * sin(p);
  T[0][2] = cos(f) * sin(t) * cos(p) + sin(f) * sin(p);
  T[1][0] = cos(t) * sin(p);
  T[1][1] = sin(f) * sin(t) * sin(p) + cos(f) * cos(p);
  T[1][2] = cos(f) * sin(t) * sin(p) - sin(f) * cos(p);
  T[2][0] = -sin(t);
  T[2][1] = sin(f) * cos(t);
  T[2][2] = cos(f) * cos(t);
}

int main(void) {
  char err[1024];
  mgModel* m = mg_model_load(MODEL, 0, NULL, err, sizeof(err));
  if (!check_true("models/sc/vehicle.yaml loads", m != NULL)) {
    printf("%s\n", err);
    return mg_check_done();
  }
  mgData* d = mg_data_create(m);
  int nx = m->z.nx, Nm = (int)param(m, "Nm");
  double lm = param(m, "l_m"), wc = param(m, "w_c"), hc = param(m, "h_c"), h0 = param(m, "h0");
  double f0 = param(m, "f0"), Mv = param(m, "M_v"), mu0 = param(m, "mu0"), Am = param(m, "Am");
  double nm = param(m, "nm"), Nsc = param(m, "Nsc"), Nn = param(m, "Nn"), Isc = param(m, "Isc");
  double Rc = param(m, "Rc");
  double* x = malloc((size_t)nx * sizeof(double));
  double* xd = malloc((size_t)nx * sizeof(double));

  /* (a) nominal state */
  memcpy(x, m->x0, (size_t)nx * sizeof(double));
  check_status("nominal evaluation", mg_eval(m, d, 0, x, xd), 0);
  double beta = atan(wc / hc);
  int u11 = mg_name2id(m, MG_OBJ_MAGNET, "mod1_1"), u12 = mg_name2id(m, MG_OBJ_MAGNET, "mod1_2");
  check_rel("right module axis y = sin(beta)", m->mag_axis[3 * u11 + 1], sin(beta), 1e-14);
  check_rel("left module axis y = -sin(beta)", m->mag_axis[3 * u12 + 1], -sin(beta), 1e-14);
  /* force line through the axis: the arm's cross product with the axis */
  const double* a = &m->mag_axis[3 * u11];
  const double* r = &m->pt_body[3 * m->mag_pt0[u11]];
  check_abs("module force line through the vehicle axis (r_y a_z - r_z a_y)",
            r[1] * a[2] - r[2] * a[1], 0, 1e-15);
  check_abs("nominal roll moment / (f0 w_c)", d->Q[2] / (f0 * wc), 0, 1e-12);
  check_abs("nominal pitch moment / (f0 l_m)", d->Q[3] / (f0 * lm), 0, 1e-12);
  check_abs("nominal yaw moment / (f0 l_m)", d->Q[4] / (f0 * lm), 0, 1e-12);
  check_abs("nominal lateral force / f0", d->Q[0] / f0, 0, 1e-12);
  check_abs("nominal vertical force - weight / f0", d->Q[1] / f0, 0, 1e-12);
  check_rel("2 N_m f0 cos(beta) = M_v g", 2 * Nm * f0 * cos(beta), Mv * m->opt.gravity, 1e-14);

  /* (b) a pose with off-nominal trim currents and rates */
  double yc = 0.0021, zc = -0.0013, phi = 0.0071, th = -0.0023, psi = 0.0031;
  double q[5] = {yc, zc, phi, th, psi}, qd[5] = {0.013, -0.021, 0.011, -0.004, 0.006};
  for (int i = 0; i < 5; i++) {
    x[i] = q[i];
    x[5 + i] = qd[i];
  }
  for (int u = 0; u < m->z.nmag; u++) x[m->mag_z[u]] = 5.0 + 0.37 * (u % 7) - 1.1;
  check_status("evaluation at the pose", mg_eval(m, d, 0, x, xd), 0);
  double T[3][3], w[3] = {qd[2], qd[3], qd[4]}, emax_f = 0, emax_i = 0;
  rpy(phi, th, psi, T);
  for (int u = 0; u < m->z.nmag; u++) {
    int p = m->mag_pt0[u];
    const double* ra = &m->pt_body[3 * p];
    const double* ax = &m->mag_axis[3 * u];
    double rb[3] = {ra[0] + h0 * ax[0], ra[1] + h0 * ax[1], ra[2] + h0 * ax[2]}; /* eq. (4) */
    double rc[3] = {0, yc, zc}, rv[3], wr[3], vr[3];
    for (int i = 0; i < 3; i++) /* eq. (1) */
      rv[i] = -(T[i][0] * ra[0] + T[i][1] * ra[1] + T[i][2] * ra[2]) - rc[i] + rb[i];
    double h = sqrt(rv[1] * rv[1] + rv[2] * rv[2]); /* eq. (7) */
    /* dh/dt = -(r . d/dt(r_c + T r_a)) / h over the lateral-vertical part */
    wr[0] = w[1] * ra[2] - w[2] * ra[1];
    wr[1] = w[2] * ra[0] - w[0] * ra[2];
    wr[2] = w[0] * ra[1] - w[1] * ra[0];
    for (int i = 0; i < 3; i++) vr[i] = T[i][0] * wr[0] + T[i][1] * wr[1] + T[i][2] * wr[2];
    double hd = -(rv[1] * (qd[0] + vr[1]) + rv[2] * (qd[1] + vr[2])) / h;
    double i = x[m->mag_z[u]], NI = Nsc * Isc + Nn * i;
    double f = mu0 * Am * nm * NI * NI / (4 * h * h); /* eq. (23) */
    double ef = fabs(d->fa[p] - f) / f0;
    if (ef > emax_f) emax_f = ef;
    /* eq. (24) solved for di/dt with the controller's voltage */
    double uu = d->coil_u[m->mag_coil0[u]];
    double didt = (uu - Rc * i + mu0 * Am * Nn * NI / (2 * h * h) * hd) / (mu0 * Am * Nn * Nn / (2 * h));
    double ei = fabs(xd[m->mag_z[u]] - didt) / fmax(fabs(didt), 1.0);
    if (ei > emax_i) emax_i = ei;
  }
  check_abs("max |f_j - eq. (23)| / f0 over the 24 modules", emax_f, 0, 1e-12);
  check_abs("max |di_j/dt - eq. (24)| / max(|di/dt|, 1 A/s)", emax_i, 0, 1e-9);

  /* (c) recovery from an offset */
  memcpy(d->x, m->x0, (size_t)nx * sizeof(double));
  d->x[1] = -0.002;
  d->x[2] = 0.3 * M_PI / 180;
  mgSimOptions o;
  mg_sim_options_default(m, &o);
  o.t1 = 10.0; /* the roll-sway mode decays at 0.715 1/s (docs/sc-validation.md) */
  mgSimStats st;
  char msg[512];
  check_status("recovery run", mg_simulate(m, d, &o, NULL, NULL, &st, msg, sizeof(msg)), MG_OK);
  mg_eval(m, d, o.t1, d->x, xd);
  double gmax = 0;
  for (int p = 0; p < m->z.nmagpt; p++) gmax = fmax(gmax, fabs(d->kin[p].gap - h0));
  check_abs("max |gap - h0| after 10 s (m)", gmax, 0, 1e-6);
  free(x);
  free(xd);
  mg_data_free(d);
  mg_model_free(m);
  return mg_check_done();
}
