/* Output channels of a compiled model (names "element.quantity" with SI units). */
#include <fnmatch.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "guideway/guideway_runtime.h"
#include "maglev/model.h"
#include "maglev/irregularity.h"
#include "maglev/structure.h"
#include "model/model_internal.h"
#include "vehicle/track_frame.h"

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

/* does body coordinate `axis` move at all (any free coordinate in its row)? */
static int body_axis_moves(const mgModel* m, int b, int axis) {
  const mgPointMap* cg = &m->body_cg[b];
  const double* row = axis < 3 ? &cg->P[6 * axis] : &cg->R[6 * (axis - 3)];
  for (int j = 0; j < 6; j++)
    if (cg->dof[j] >= 0 && row[j] != 0) return 1;
  return 0;
}

int mg_model_channels(mgModel* m, char* err, size_t errsz) {
  const mgSpec* s = m->spec;
  static const char* const tu[3] = {"m", "m/s", "m/s^2"};
  static const char* const ru[3] = {"rad", "rad/s", "rad/s^2"};
  static const char* const pre[3] = {"", "v", "a"};
  static const char* const ax[3] = {"x", "y", "z"};
  ChanList l = {0};
  char nm[MG_CHAN_NAME_MAX + 64];
  int r = 0;
  r |= add(&l, "vehicle.s", "m", MG_CH_TIME_S, 0);
  r |= add(&l, "vehicle.v", "m/s", MG_CH_VEH_V, 0);
  r |= add(&l, "energy.kinetic", "J", MG_CH_KINETIC, 0);
  if (s->nvehicle > 1)
    for (int v = 0; v < s->nvehicle; v++) {
      snprintf(nm, sizeof(nm), "%s.s", s->vehicle[v].name);
      r |= add(&l, nm, "m", MG_CH_VEH_S, v);
    }
  /* structure output points, in track axes (z up, y left) */
  if (m->st) {
    static const char* const comp[6] = {"z", "y", "vz", "vy", "az", "ay"};
    static const char* const cu[6] = {"m", "m", "m/s", "m/s", "m/s^2", "m/s^2"};
    const char* sn = s->track.structure->name[0] ? s->track.structure->name : "structure";
    for (int k = 0; k < mg_struct_nout(m->st); k++)
      for (int c = 0; c < 6; c++) {
        snprintf(nm, sizeof(nm), "%s.%s.%s", sn, mg_struct_output_name(m->st, k), comp[c]);
        r |= add(&l, nm, cu[c], MG_CH_ST_OUT, 6 * k + c);
      }
    /* the span carrying vehicle 0 (guideway_runtime.c, mg_guideway_under) */
    if (mg_struct_nspan(m->st) > 0) {
      static const char* const uc[4] = {"span", "z", "vz", "az"};
      static const char* const uu[4] = {"-", "m", "m/s", "m/s^2"};
      for (int c = 0; c < 4; c++) {
        snprintf(nm, sizeof(nm), "%s.under.%s", sn, uc[c]);
        r |= add(&l, nm, uu[c], MG_CH_ST_UNDER, c);
      }
    }
  }
  for (int b = 0; b < s->nbody; b++)
    for (int kind = 0; kind < 3; kind++)
      for (int a = 0; a < 6; a++) {
        if (!body_axis_moves(m, b, a)) continue;
        snprintf(nm, sizeof(nm), "%s.%s%s", s->body[b].name, pre[kind], mg_dof_name(a));
        r |= add(&l, nm, a < 3 ? tu[kind] : ru[kind], MG_CH_BODY_U + kind, 6 * b + a);
      }
  /* track-frame (TSC) accelerations of every body (seed 004 §29.8.7) */
  if (m->geom) {
    static const char* const tfn[MG_TF_NKIND] = {"ay_uncomp", "ay_comp", "az_uncomp"};
    for (int b = 0; b < s->nbody; b++)
      for (int k = 0; k < MG_TF_NKIND; k++) {
        snprintf(nm, sizeof(nm), "%s.%s", s->body[b].name, tfn[k]);
        r |= add(&l, nm, "m/s^2", MG_CH_TRACK_FRAME, MG_TF_NKIND * b + k);
      }
  }
  for (int u = 0; u < s->nmag; u++) {
    const mgSpecMagnet* mg = &s->mag[u];
    for (int i = 0; i < mg->npoint; i++) {
      int p = m->mag_pt0[u] + i;
      const char* pn = mg->point_name[i];
      snprintf(nm, sizeof(nm), "%s.gap", pn);
      r |= add(&l, nm, "m", MG_CH_MAG_GAP, p);
      snprintf(nm, sizeof(nm), "%s.gapdot", pn);
      r |= add(&l, nm, "m/s", MG_CH_MAG_GAPDOT, p);
      snprintf(nm, sizeof(nm), "%s.force", pn);
      r |= add(&l, nm, "N", MG_CH_MAG_FORCE, p);
      if (mg->type->has_lateral) {
        snprintf(nm, sizeof(nm), "%s.lateral_force", pn);
        r |= add(&l, nm, "N", MG_CH_MAG_LATFORCE, p);
      }
      if (m->irr[mg->line].level[m->pt_lev[p]] || m->irr[mg->line].level[m->pt_gui[p]]) {
        snprintf(nm, sizeof(nm), "%s.irr", pn);
        r |= add(&l, nm, "m", MG_CH_MAG_IRR, p);
        snprintf(nm, sizeof(nm), "%s.dirr", pn);
        r |= add(&l, nm, "-", MG_CH_MAG_DIRR, p);
      }
      if (m->st && m->line_st[mg->line] >= 0) {
        snprintf(nm, sizeof(nm), "%s.beam", pn);
        r |= add(&l, nm, "m", MG_CH_MAG_BEAM, p);
      }
      if (mg->type->uses_accel) {
        snprintf(nm, sizeof(nm), "%s.accel", pn);
        r |= add(&l, nm, "m/s^2", MG_CH_MAG_ACCEL, p);
      }
    }
    for (int k = 0; k < mg->type->nchannel; k++) {
      snprintf(nm, sizeof(nm), "%s.%s", mg->name, mg->type->channel[k].suffix);
      r |= add(&l, nm, mg->type->channel[k].unit, MG_CH_MAG_UNIT, m->mag_ch0[u] + k);
    }
  }
  for (int k = 0; k < m->ncpt; k++) {
    int c = m->cpt_contact[k], first = k;
    while (first > 0 && m->cpt_contact[first - 1] == c) first--;
    snprintf(nm, sizeof(nm), "%s.N%d", s->contact[c].name, k - first + 1);
    r |= add(&l, nm, "N", MG_CH_CONTACT_N, k);
  }
  for (int c = 0; c < s->nconn; c++) {
    const mgSpecConnection* cn = &s->conn[c];
    if (cn->type != MG_CONN_SPRING_DAMPER) continue;
    for (int a = 0; a < 3; a++) {
      if (cn->k[a] == 0 && cn->c[a] == 0 && cn->f0[a] == 0) continue;
      snprintf(nm, sizeof(nm), "%s.f%s", cn->name, ax[a]);
      r |= add(&l, nm, "N", MG_CH_CONN_F, 3 * c + a);
      snprintf(nm, sizeof(nm), "%s.d%s", cn->name, ax[a]);
      r |= add(&l, nm, "m", MG_CH_CONN_D, 3 * c + a);
    }
  }
  if (r) {
    free(l.ch);
    snprintf(err, errsz, "out of memory");
    return -1;
  }
  m->chan = l.ch;
  m->nchan = l.n;
  return 0;
}

double mg_channel_value(const mgModel* m, const mgData* d, int k) {
  const mgChannel* c = &m->chan[k];
  switch (c->kind) {
    case MG_CH_TIME_S: return d->s;
    case MG_CH_VEH_V: return d->v;
    case MG_CH_KINETIC: return d->kinetic;
    case MG_CH_BODY_U: return d->body_u[c->index];
    case MG_CH_BODY_V: return d->body_v[c->index];
    case MG_CH_BODY_A: return d->body_a[c->index];
    case MG_CH_MAG_GAP: return d->kin[c->index].gap;
    case MG_CH_MAG_GAPDOT: return d->kin[c->index].gapdot;
    case MG_CH_MAG_FORCE: return d->fa[c->index];
    case MG_CH_MAG_LATFORCE: return d->fl[c->index];
    case MG_CH_MAG_ACCEL: return d->kin[c->index].accel;
    case MG_CH_MAG_UNIT: return d->mag_chan[c->index];
    case MG_CH_CONTACT_N: return d->contact_N[c->index];
    case MG_CH_CONN_F: return d->conn_f[c->index];
    case MG_CH_CONN_D: return d->conn_d[c->index];
    case MG_CH_MAG_IRR: return d->pt_irr[c->index];
    case MG_CH_MAG_DIRR: return d->pt_dirr[c->index];
    case MG_CH_MAG_BEAM: return d->pt_beam[c->index];
    case MG_CH_VEH_S: return d->veh_s[c->index];
    case MG_CH_TRACK_FRAME:
      return mg_track_frame_channel(m, d, c->index / MG_TF_NKIND, c->index % MG_TF_NKIND);
    case MG_CH_ST_UNDER: return mg_guideway_under(m, d, c->index);
    case MG_CH_ST_OUT: {
      double o[6];
      if (!d->gY || mg_struct_output_eval(m->st, c->index / 6, d->gY, d->gV, d->gA, o)) return NAN;
      /* structure axes (z down, y right) to track axes (z up, y left) */
      return -o[c->index % 6];
    }
    default: return 0;
  }
}

int mg_channels_select(const mgModel* m, int npat, char* const* pat, int* sel) {
  int n = 0;
  for (int k = 0; k < m->nchan; k++) {
    int ok = npat == 0;
    for (int i = 0; i < npat && !ok; i++) ok = fnmatch(pat[i], m->chan[k].name, 0) == 0;
    if (ok) sel[n++] = k;
  }
  return n;
}
