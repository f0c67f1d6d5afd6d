/* Magnet units: the magnet model's and the controller's compile hooks (their
 * constants, coils and states), the per-unit constants of the forward pass,
 * and the force points with their maps and accelerometers. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "compile/compile_internal.h"

/* doubles of unit g's table parameters */
static int table_size(const mgSpecMagnet* g) {
  int n = 0;
  for (int t = 0; g->type && t < g->type->ntable; t++) n += g->table_n[t] * g->type->table[t].ncol;
  return n;
}

/* compile unit u of the spec into mu, mc with located errors; its table
 * parameters are copied to tab (table_size(g) doubles, in the model) and
 * the unit points there, or (tab NULL: a trial compile) into the spec */
static int unit_compile(const mgSpecMagnet* g, mgMagnetUnit* mu, mgControllerUnit* mc,
                        double* tab, char* err, size_t errsz) {
  int bad = -1;
  char msg[512] = "invalid parameters";
  memset(mc, 0, sizeof(*mc));
  if (!g->type)
    return mg_cerr(err, errsz, &g->loc, g->name, "magnet has no model");
  mgMagnetTable tables[MG_MAGNET_TABLE_MAX];
  for (int t = 0; t < g->type->ntable && t < MG_MAGNET_TABLE_MAX; t++) {
    int n = g->table_n[t] * g->type->table[t].ncol;
    tables[t] = (mgMagnetTable){g->table_n[t], g->table[t]};
    if (tab && n > 0) {
      memcpy(tab, g->table[t], (size_t)n * sizeof(double));
      tables[t].v = tab;
      tab += n;
    }
  }
  if (mg_magnet_unit_init_tables(mu, g->type, g->npoint, g->S0, g->F0, g->param, tables, &bad,
                                 msg, sizeof(msg))) {
    if (bad >= 0 && bad < g->type->nparam)
      return mg_cerr(err, errsz, &g->param_loc[bad], g->type->param[bad].key, "%s", msg);
    if (bad >= g->type->nparam && bad < g->type->nparam + g->type->ntable)
      return mg_cerr(err, errsz, &g->table_loc[bad - g->type->nparam],
                     g->type->table[bad - g->type->nparam].key, "%s", msg);
    return mg_cerr(err, errsz, &g->loc, g->name, "%s", msg);
  }
  if (g->type->drive == MG_DRIVE_NONE) {
    if (g->ctrl)
      return mg_cerr(err, errsz, &g->ctrl_loc, "controller",
                     "magnet model %s has no coils to control", g->type->name);
    return 0;
  }
  if (!g->ctrl)
    return mg_cerr(err, errsz, &g->loc, g->name,
                   "magnet model %s needs a controller (its default is %s)", g->type->name,
                   g->type->controller ? g->type->controller : "none");
  if (mg_controller_unit_init(mc, g->ctrl, g->ctrl_param, mu, &bad, msg, sizeof(msg))) {
    mg_controller_unit_release(mc);
    if (bad >= 0 && bad < g->ctrl->nparam)
      return mg_cerr(err, errsz, &g->ctrl_param_loc[bad], g->ctrl->param[bad].key, "%s", msg);
    return mg_cerr(err, errsz, &g->ctrl_loc, "controller", "%s", msg);
  }
  return 0;
}

static int nstate_m(const mgMagnetUnit* mu) { return mu->type->nstate ? mu->type->nstate(mu) : 0; }

static int nstate_c(const mgControllerUnit* mc, const mgMagnetUnit* mu) {
  return mc->type && mc->type->nstate ? mc->type->nstate(mc, mu) : 0;
}

/* sampled controllers: period (0: continuous) and discrete memory */
static double period_c(const mgControllerUnit* mc) {
  return mc->type && mc->type->period ? mc->type->period(mc) : 0;
}

static int ndisc_c(const mgControllerUnit* mc, const mgMagnetUnit* mu) {
  return period_c(mc) > 0 && mc->type->ndisc ? mc->type->ndisc(mc, mu) : 0;
}

/* guideway preview values per point (sampled controllers only) */
static int nprev_c(const mgControllerUnit* mc, const mgMagnetUnit* mu) {
  return period_c(mc) > 0 && mc->type->npreview ? mc->type->npreview(mc, mu) : 0;
}

int mg_compile_magnet_sizes(const mgSpec* s, mgModelSizes* z, char* err, size_t errsz) {
  int nz = 0;
  for (int u = 0; u < s->nmag; u++) {
    mgMagnetUnit mu;
    mgControllerUnit mc;
    if (unit_compile(&s->mag[u], &mu, &mc, NULL, err, errsz)) return -1;
    z->ntab += table_size(&s->mag[u]);
    nz += nstate_m(&mu) + nstate_c(&mc, &mu);
    z->ncoil += mu.ncoil;
    z->nunitch += mu.type->nchannel + (mc.type ? mc.type->nchannel : 0);
    z->ndisc += ndisc_c(&mc, &mu);
    z->nprev += nprev_c(&mc, &mu) * mu.npoint;
    mg_controller_unit_release(&mc);
  }
  z->nx = 2 * z->ndof + nz + 2 * z->nsensor;
  return 0;
}

int mg_compile_magnets(const mgSpec* s, mgModel* m, char* err, size_t errsz) {
  int base = 2 * m->z.ndof, nz = 0, nch = 0, ncoil = 0, nsens = 0, p = 0, nw = 0, ntab = 0;
  int npv = 0;
  for (int u = 0; u < s->nmag; u++) {
    const mgSpecMagnet* g = &s->mag[u];
    mgMagnetUnit* mu = &m->mag_unit[u];
    mgControllerUnit* mc = &m->mag_ctrl[u];
    if (unit_compile(g, mu, mc, m->mag_tab + ntab, err, errsz)) return -1;
    ntab += table_size(g);
    memcpy(m->mag_name[u], g->name, MG_NAME_MAX);
    m->mag_enabled[u] = g->enabled;
    m->mag_body[u] = g->body;
    m->mag_line[u] = g->line;
    m->mag_accel[u] = g->accel;
    memcpy(&m->mag_axis[3 * u], g->axis, sizeof(g->axis));
    memcpy(&m->mag_lateral[3 * u], g->lateral, sizeof(g->lateral));
    m->mag_length[u] = g->length;
    m->mag_lateral_shift[u] = g->lateral_shift;
    m->mag_gap_model[u] = g->gap_model;
    m->mag_sensor_freq[u] = g->sensor_freq;
    m->mag_sensor_zeta[u] = g->sensor_zeta;
    m->mag_comp_curve[u] = g->compensate_curve;
    m->mag_comp_gravity[u] = g->compensate_gravity;
    m->mag_pt0[u] = p;
    m->mag_z[u] = base + nz;
    m->mag_nz[u] = nstate_m(mu);
    m->mag_zc[u] = m->mag_z[u] + m->mag_nz[u];
    m->mag_nzc[u] = nstate_c(mc, mu);
    nz += m->mag_nz[u] + m->mag_nzc[u];
    m->mag_coil0[u] = ncoil;
    ncoil += mu->ncoil;
    m->mag_ch0[u] = nch;
    nch += mu->type->nchannel + (mc->type ? mc->type->nchannel : 0);
    m->mag_disc0[u] = nw;
    m->mag_ndisc[u] = ndisc_c(mc, mu);
    nw += m->mag_ndisc[u];
    m->mag_prev0[u] = npv;
    m->mag_nprev[u] = nprev_c(mc, mu);
    npv += m->mag_nprev[u] * mu->npoint;
    double T = period_c(mc);
    if (T > 0 && !mc->type->sample)
      return mg_cerr(err, errsz, &g->ctrl_loc, "controller", "sampled controller %s has no sample()",
                     mc->type->name);
    if (T > 0 && m->sample_period > 0 && fabs(T - m->sample_period) > 1e-12 * T)
      return mg_cerr(err, errsz, &g->ctrl_loc, "controller",
                     "sample period %g s differs from another sampled controller's %g s (one "
                     "period per model)",
                     T, m->sample_period);
    if (T > 0) m->sample_period = T;
    for (int i = 0; i < g->npoint; i++, p++) {
      m->pt_mag[p] = u;
      snprintf(m->pt_name[p], MG_CHAN_NAME_MAX, "%s", g->point_name[i]);
      memcpy(&m->pt_body[3 * p], &g->point[3 * i], 3 * sizeof(double));
      mg_point_map_make(m, g->body, &g->point[3 * i], &m->pt_map[p]);
      m->pt_sensor[p] = g->accel == MG_ACCEL_SENSOR ? nsens++ : -1;
    }
  }
  for (int k = 0; k < m->z.nmagpt; k++)
    if (m->pt_sensor[k] >= 0) m->pt_sensor[k] = base + nz + 2 * m->pt_sensor[k];
  return 0;
}
