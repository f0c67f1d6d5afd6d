/* Output channels of a compiled model (names "element.quantity" with SI
 * units): vehicles, energy, structure outputs, bodies, track-frame body
 * accelerations, magnet points, magnet and controller unit channels,
 * contacts and connections. */
#include <fnmatch.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "compile/compile_internal.h"
#include "maglev/irregularity.h"
#include "maglev/structure.h"

typedef struct {
  mgChannel* ch;
  int n, cap;
} ChanList;

static int add(ChanList* l, const char* name, const char* unit, int kind, int index) {
  if (l->n == l->cap) {
    int cap = l->cap ? 2 * l->cap : 64;
    mgChannel* c = realloc(l->ch, (size_t)cap * sizeof(*c));
    if (!c) return -1;
    l->ch = c;
    l->cap = cap;
  }
  mgChannel* c = &l->ch[l->n++];
  snprintf(c->name, sizeof(c->name), "%s", name);
  c->unit = unit;
  c->kind = kind;
  c->index = index;
  return 0;
}

static int add_to(void* list, const char* name, const char* unit, int kind, int index) {
  return add(list, name, unit, kind, index);
}

/* does body coordinate `axis` move at all (any free coordinate in its row)? */
static int body_axis_moves(const mgModel* m, int b, int axis) {
  const mgPointMap* cg = &m->body_cg[b];
  const double* row = axis < 3 ? &cg->P[6 * axis] : &cg->R[6 * (axis - 3)];
  for (int j = 0; j < 6; j++)
    if (cg->dof[j] >= 0 && row[j] != 0) return 1;
  return 0;
}

static int structure_channels(const mgModel* m, ChanList* l) {
  static const char* const comp[6] = {"z", "y", "vz", "vy", "az", "ay"};
  static const char* const cu[6] = {"m", "m", "m/s", "m/s", "m/s^2", "m/s^2"};
  char nm[MG_CHAN_NAME_MAX + 64];
  int r = 0;
  const char* sn = mg_struct_name(m->st);
  for (int k = 0; k < mg_struct_nout(m->st); k++)
    for (int c = 0; c < 6; c++) {
      snprintf(nm, sizeof(nm), "%s.%s.%s", sn, mg_struct_output_name(m->st, k), comp[c]);
      r |= add(l, nm, cu[c], MG_CH_ST_OUT, 6 * k + c);
    }
  /* the span carrying vehicle 0 (guideway_inputs.c, mg_guideway_under) */
  if (mg_struct_nspan(m->st) > 0) {
    static const char* const uc[4] = {"span", "z", "vz", "az"};
    static const char* const uu[4] = {"-", "m", "m/s", "m/s^2"};
    for (int c = 0; c < 4; c++) {
      snprintf(nm, sizeof(nm), "%s.under.%s", sn, uc[c]);
      r |= add(l, nm, uu[c], MG_CH_ST_UNDER, c);
    }
  }
  return r;
}

static int magnet_channels(const mgModel* m, int u, ChanList* l) {
  const mgMagnetUnit* mu = &m->mag_unit[u];
  const mgControllerType* ct = m->mag_ctrl[u].type;
  char nm[MG_CHAN_NAME_MAX + 64];
  int r = 0, line = m->mag_line[u];
  for (int i = 0; i < mu->npoint; i++) {
    int p = m->mag_pt0[u] + i;
    const char* pn = m->pt_name[p];
    snprintf(nm, sizeof(nm), "%s.gap", pn);
    r |= add(l, nm, "m", MG_CH_MAG_GAP, p);
    snprintf(nm, sizeof(nm), "%s.gapdot", pn);
    r |= add(l, nm, "m/s", MG_CH_MAG_GAPDOT, p);
    snprintf(nm, sizeof(nm), "%s.force", pn);
    r |= add(l, nm, "N", MG_CH_MAG_FORCE, p);
    if (mu->type->has_lateral) {
      snprintf(nm, sizeof(nm), "%s.lateral_force", pn);
      r |= add(l, nm, "N", MG_CH_MAG_LATFORCE, p);
    }
    if (m->irr[line].level[m->pt_lev[p]] || m->irr[line].level[m->pt_gui[p]]) {
      snprintf(nm, sizeof(nm), "%s.irr", pn);
      r |= add(l, nm, "m", MG_CH_MAG_IRR, p);
      snprintf(nm, sizeof(nm), "%s.dirr", pn);
      r |= add(l, nm, "-", MG_CH_MAG_DIRR, p);
    }
    if (m->st && m->line_st[line] >= 0) {
      snprintf(nm, sizeof(nm), "%s.beam", pn);
      r |= add(l, nm, "m", MG_CH_MAG_BEAM, p);
    }
    if (ct && ct->uses_accel) {
      snprintf(nm, sizeof(nm), "%s.accel", pn);
      r |= add(l, nm, "m/s^2", MG_CH_MAG_ACCEL, p);
    }
  }
  int k0 = m->mag_ch0[u];
  for (int k = 0; k < mu->type->nchannel; k++) {
    snprintf(nm, sizeof(nm), "%s.%s", m->mag_name[u], mu->type->channel[k].suffix);
    r |= add(l, nm, mu->type->channel[k].unit, MG_CH_MAG_UNIT, k0 + k);
  }
  k0 += mu->type->nchannel;
  for (int k = 0; ct && k < ct->nchannel; k++) {
    snprintf(nm, sizeof(nm), "%s.%s", m->mag_name[u], ct->channel[k].suffix);
    r |= add(l, nm, ct->channel[k].unit, MG_CH_MAG_UNIT, k0 + k);
  }
  return r;
}

int mg_compile_channels(mgModel* m, char* err, size_t errsz) {
  static const char* const tu[3] = {"m", "m/s", "m/s^2"};
  static const char* const ru[3] = {"rad", "rad/s", "rad/s^2"};
  static const char* const pre[3] = {"", "v", "a"};
  static const char* const ax[3] = {"x", "y", "z"};
  const mgModelSizes* z = &m->z;
  ChanList l = {0};
  char nm[MG_CHAN_NAME_MAX + 64];
  int r = 0;
  r |= add(&l, "vehicle.s", "m", MG_CH_VEH0_S, 0);
  r |= add(&l, "vehicle.v", "m/s", MG_CH_VEH_V, 0);
  r |= add(&l, "energy.kinetic", "J", MG_CH_KINETIC, 0);
  if (z->nvehicle > 1)
    for (int v = 0; v < z->nvehicle; v++) {
      snprintf(nm, sizeof(nm), "%s.s", m->veh_name[v]);
      r |= add(&l, nm, "m", MG_CH_VEH_S, v);
    }
  /* structure output points, in track axes (z up, y left) */
  if (m->st) r |= structure_channels(m, &l);
  for (int b = 0; b < z->nbody; b++)
    for (int kind = 0; kind < 3; kind++)
      for (int a = 0; a < 6; a++) {
        if (!body_axis_moves(m, b, a)) continue;
        snprintf(nm, sizeof(nm), "%s.%s%s", m->body_name[b], pre[kind], mg_dof_name(a));
        r |= add(&l, nm, a < 3 ? tu[kind] : ru[kind], MG_CH_BODY_U + kind, 6 * b + a);
      }
  /* comfort points: accelerations of body-fixed points */
  for (int c = 0; c < z->ncomfort; c++)
    for (int a = 0; a < 3; a++) {
      snprintf(nm, sizeof(nm), "%s.a%s", m->cft_name[c], ax[a]);
      r |= add(&l, nm, "m/s^2", MG_CH_COMFORT_A, 3 * c + a);
    }
  /* track-frame (TSC) accelerations of every body (seed 004 §29.8.7) */
  if (m->geom) {
    static const char* const tfn[MG_TF_NKIND] = {"ay_uncomp", "ay_comp", "az_uncomp"};
    for (int b = 0; b < z->nbody; b++)
      for (int k = 0; k < MG_TF_NKIND; k++) {
        snprintf(nm, sizeof(nm), "%s.%s", m->body_name[b], tfn[k]);
        r |= add(&l, nm, "m/s^2", MG_CH_TRACK_FRAME, MG_TF_NKIND * b + k);
      }
  }
  for (int u = 0; u < z->nmag; u++) r |= magnet_channels(m, u, &l);
  for (int k = 0; k < z->ncpt; k++) {
    int c = m->cpt_contact[k], first = k;
    while (first > 0 && m->cpt_contact[first - 1] == c) first--;
    snprintf(nm, sizeof(nm), "%s.N%d", m->contact_name[c], k - first + 1);
    r |= add(&l, nm, "N", MG_CH_CONTACT_N, k);
  }
  for (int c = 0; c < z->nconn; c++) {
    if (m->conn_type[c] != MG_CONN_SPRING_DAMPER) continue;
    for (int a = 0; a < 3; a++) {
      int i = 3 * c + a;
      if (m->conn_k[i] == 0 && m->conn_c[i] == 0 && m->conn_f0[i] == 0) continue;
      snprintf(nm, sizeof(nm), "%s.f%s", m->conn_name[c], ax[a]);
      r |= add(&l, nm, "N", MG_CH_CONN_F, i);
      snprintf(nm, sizeof(nm), "%s.d%s", m->conn_name[c], ax[a]);
      r |= add(&l, nm, "m", MG_CH_CONN_D, i);
    }
  }
  r |= mg_compile_longitudinal_channels(m, add_to, &l);
  if (r) {
    free(l.ch);
    snprintf(err, errsz, "out of memory");
    return -1;
  }
  m->chan = l.ch;
  m->nchan = l.n;
  return 0;
}

int mg_compile_check_patterns(const mgSpec* s, const mgModel* m, char* err, size_t errsz) {
  const mgSpecScenario* sc = &s->scenario;
  for (int i = 0; i < sc->nchannel; i++) {
    int hit = 0;
    for (int k = 0; k < m->nchan && !hit; k++) hit = fnmatch(sc->channel[i], m->chan[k].name, 0) == 0;
    if (hit) continue;
    const mgSrcLoc* loc = sc->channel_loc ? &sc->channel_loc[i] : &sc->loc;
    const char* sug = mg_channel_suggest(m, sc->channel[i]);
    char hint[MG_CHAN_NAME_MAX + 32] = "";
    if (sug) snprintf(hint, sizeof(hint), "did you mean '%s'? ", sug);
    return mg_cerr(err, errsz, loc, "scenario.output",
                   "pattern '%s' matches no channel (%s`maglev channels MODEL` lists the %d "
                   "channels)",
                   sc->channel[i], hint, m->nchan);
  }
  return 0;
}
