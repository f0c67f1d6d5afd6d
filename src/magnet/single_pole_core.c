/* Shared single-pole EMS electrical and controller dynamics (seed 004 §29.6.2);
 * see single_pole_core.h. */
#include "magnet/single_pole_core.h"

#include <stdio.h>

double mg_sp_nominal_current(const mgSpecMagnet* m, double shape0) {
  /* seed 004 §29.6.2: I0 = S0 sqrt(F0/kappa), generalised by the force shape */
  return m->S0 * sqrt(m->F0 / (m->param[MG_SP_KAPPA] * shape0));
}

double mg_sp_stationary_voltage(const mgSpecMagnet* m, double i0) {
  /* seed 004 §29.6.2: U0 = R I0 */
  return isnan(m->param[MG_SP_U0]) ? m->param[MG_SP_R] * i0 : m->param[MG_SP_U0];
}

int mg_sp_validate(const mgSpecMagnet* m, double i0, const char* model, int* bad, char* msg,
                   size_t n) {
  *bad = -1;
  if (!(m->F0 > 0)) {
    snprintf(msg, n, "%s magnet needs F0 > 0 (got %g)", model, m->F0);
    return -1;
  }
  double u0 = mg_sp_stationary_voltage(m, i0);
  if (!(m->param[MG_SP_UMAX] > fabs(u0))) {
    *bad = MG_SP_UMAX;
    snprintf(msg, n, "voltage limit %g V must exceed |U0| = %g V", m->param[MG_SP_UMAX], fabs(u0));
    return -1;
  }
  return 0;
}

const char* mg_sp_state_name(int k) { return k % 2 == 0 ? "current" : "gap_integral"; }

void mg_sp_init(const mgSpecMagnet* m, double i0, double* z) {
  double iinit = isnan(m->param[MG_SP_I0]) ? i0 : m->param[MG_SP_I0];
  for (int i = 0; i < m->npoint; i++) {
    z[2 * i] = iinit;
    z[2 * i + 1] = 0;
  }
}

double mg_sp_voltage(const mgSpecMagnet* m, double i0, const mgMagnetKin* k, const double* zi,
                     double* comp) {
  /* seed 004 §29.6.2: U = U0 + Us dS + Uv dS' + Uis int(dS) - Ua Z'' */
  double c[5] = {mg_sp_stationary_voltage(m, i0), m->param[MG_SP_US] * (k->gap - m->S0),
                 m->param[MG_SP_UV] * k->gapdot, m->param[MG_SP_UIS] * zi[1],
                 -m->param[MG_SP_UA] * k->accel};
  double u = c[0] + c[1] + c[2] + c[3] + c[4];
  double umax = m->param[MG_SP_UMAX];
  if (u > umax) u = umax;
  if (u < -umax) u = -umax;
  if (comp)
    for (int j = 0; j < 5; j++) comp[j] = c[j];
  return u;
}

int mg_sp_deriv(const mgSpecMagnet* m, double i0, const mgMagnetKin* kin, const double* z,
                double* zdot) {
  for (int i = 0; i < m->npoint; i++) {
    const mgMagnetKin* k = &kin[i];
    double s = k->gap, cur = z[2 * i];
    if (!(s > 0)) return 1;
    /* seed 004 §29.6.2: L = 2 kappa / S, L I' = -R I + (L I / S) S' + U */
    double L = 2 * m->param[MG_SP_KAPPA] / s;
    double u = mg_sp_voltage(m, i0, k, &z[2 * i], NULL);
    zdot[2 * i] = (-m->param[MG_SP_R] * cur + L * cur / s * k->gapdot + u) / L;
    zdot[2 * i + 1] = s - m->S0;
  }
  return 0;
}

const mgMagnetChannel mg_sp_channel_list[MG_SP_NCHANNEL] = {
    {"current", "A"},    {"voltage", "V"},   {"voltage_s", "V"},      {"voltage_v", "V"},
    {"voltage_is", "V"}, {"voltage_a", "V"}, {"gap_integral", "m s"},
};

void mg_sp_channels(const mgSpecMagnet* m, double i0, const mgMagnetKin* kin, const double* z,
                    double* out) {
  double c[5];
  out[0] = z[0];
  out[1] = mg_sp_voltage(m, i0, &kin[0], z, c);
  out[2] = c[1];
  out[3] = c[2];
  out[4] = c[3];
  out[5] = c[4];
  out[6] = z[1];
}
