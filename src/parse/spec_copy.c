/* mg_spec_copy: a deep copy of a spec, so that a program can load a model
 * once and compile edited copies many times. Every array, the structure,
 * irregularity and geometry descriptions and the file names that the
 * source locations point to (into the copy's own arena) are copied. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/irregularity.h"
#include "maglev/magnet.h"
#include "maglev/spec.h"
#include "maglev/structure.h"
#include "maglev/track_geometry.h"
#include "parse/spec_internal.h"

typedef struct {
  mgSpec* c; /* the copy */
  int ok;    /* 0 once an allocation failed */
} mgCopy;

/* copy of n elements of size sz (NULL for n = 0) */
static void* dup_n(mgCopy* k, const void* a, int n, size_t sz) {
  if (n <= 0 || !a) return NULL;
  void* d = malloc((size_t)n * sz);
  if (!d) {
    k->ok = 0;
    return NULL;
  }
  memcpy(d, a, (size_t)n * sz);
  return d;
}

static char* dup_str(mgCopy* k, const char* s) {
  return s ? dup_n(k, s, (int)strlen(s) + 1, 1) : NULL;
}

/* a location with its file name in the copy's arena */
static mgSrcLoc loc(mgCopy* k, mgSrcLoc l) {
  if (l.file) {
    const char* f = mg_load_arena_str(k->c, l.file);
    if (!f) k->ok = 0;
    l.file = f;
  }
  return l;
}

static void copy_magnets(mgCopy* k, const mgSpec* s) {
  mgSpec* c = k->c;
  c->mag = dup_n(k, s->mag, s->nmag, sizeof(*s->mag));
  if (!c->mag) return;
  for (int i = 0; i < s->nmag; i++) {
    c->mag[i].point = NULL, c->mag[i].point_name = NULL;
    for (int t = 0; t < MG_MAGNET_TABLE_MAX; t++) c->mag[i].table[t] = NULL;
  }
  c->nmag = s->nmag;
  for (int i = 0; i < s->nmag; i++) {
    mgSpecMagnet* m = &c->mag[i];
    const mgSpecMagnet* o = &s->mag[i];
    m->point = dup_n(k, o->point, 3 * o->npoint, sizeof(double));
    m->point_name = dup_n(k, o->point_name, o->npoint, sizeof(*o->point_name));
    m->loc = loc(k, o->loc);
    for (int j = 0; j < MG_MAGNET_PARAM_MAX; j++) m->param_loc[j] = loc(k, o->param_loc[j]);
    for (int t = 0; o->type && t < o->type->ntable; t++) {
      m->table[t] = dup_n(k, o->table[t], o->table_n[t] * o->type->table[t].ncol, sizeof(double));
      m->table_loc[t] = loc(k, o->table_loc[t]);
    }
  }
}

static void copy_bodies_and_elements(mgCopy* k, const mgSpec* s) {
  mgSpec* c = k->c;
  if ((c->body = dup_n(k, s->body, s->nbody, sizeof(*s->body)))) c->nbody = s->nbody;
  for (int i = 0; i < c->nbody; i++) c->body[i].loc = loc(k, s->body[i].loc);
  if ((c->conn = dup_n(k, s->conn, s->nconn, sizeof(*s->conn)))) c->nconn = s->nconn;
  for (int i = 0; i < c->nconn; i++) c->conn[i].loc = loc(k, s->conn[i].loc);
  copy_magnets(k, s);
  if ((c->contact = dup_n(k, s->contact, s->ncontact, sizeof(*s->contact)))) {
    for (int i = 0; i < s->ncontact; i++) c->contact[i].point = NULL;
    c->ncontact = s->ncontact;
    for (int i = 0; i < s->ncontact; i++) {
      c->contact[i].point = dup_n(k, s->contact[i].point, 3 * s->contact[i].npoint, sizeof(double));
      c->contact[i].loc = loc(k, s->contact[i].loc);
    }
  }
  if ((c->comfort = dup_n(k, s->comfort, s->ncomfort, sizeof(*s->comfort)))) {
    c->ncomfort = s->ncomfort;
    for (int i = 0; i < c->ncomfort; i++) c->comfort[i].loc = loc(k, s->comfort[i].loc);
  }
  if ((c->group_name = dup_n(k, s->group_name, s->ngroup, sizeof(*s->group_name))))
    c->ngroup = s->ngroup;
  if ((c->vehicle = dup_n(k, s->vehicle, s->nvehicle, sizeof(*s->vehicle)))) {
    for (int i = 0; i < s->nvehicle; i++) c->vehicle[i].profile_t = c->vehicle[i].profile_v = NULL;
    c->nvehicle = s->nvehicle;
    for (int i = 0; i < s->nvehicle; i++) {
      const mgSpecVehicle* o = &s->vehicle[i];
      c->vehicle[i].profile_t = dup_n(k, o->profile_t, o->nprofile, sizeof(double));
      c->vehicle[i].profile_v = dup_n(k, o->profile_v, o->nprofile, sizeof(double));
      c->vehicle[i].loc = loc(k, o->loc);
    }
  }
}

/* propulsion units, resistances and the control centre (longitudinal.h) */
static void copy_longitudinal(mgCopy* k, const mgSpec* s) {
  mgSpec* c = k->c;
  if ((c->prop = dup_n(k, s->prop, s->nprop, sizeof(*s->prop)))) {
    for (int i = 0; i < s->nprop; i++) c->prop[i].mag = NULL;
    c->nprop = s->nprop;
    for (int i = 0; i < s->nprop; i++) {
      mgSpecPropulsion* p = &c->prop[i];
      const mgSpecPropulsion* o = &s->prop[i];
      p->mag = dup_n(k, o->mag, o->nmag, sizeof(int));
      p->loc = loc(k, o->loc);
      p->ctrl_loc = loc(k, o->ctrl_loc);
      for (int j = 0; j < MG_PROP_PARAM_MAX; j++) p->param_loc[j] = loc(k, o->param_loc[j]);
      for (int j = 0; j < MG_SPEED_PARAM_MAX; j++)
        p->ctrl_param_loc[j] = loc(k, o->ctrl_param_loc[j]);
    }
  }
  if ((c->res = dup_n(k, s->res, s->nres, sizeof(*s->res)))) {
    for (int i = 0; i < s->nres; i++) c->res[i].mag = NULL;
    c->nres = s->nres;
    for (int i = 0; i < s->nres; i++) {
      c->res[i].mag = dup_n(k, s->res[i].mag, s->res[i].nmag, sizeof(int));
      c->res[i].loc = loc(k, s->res[i].loc);
    }
  }
  if ((c->dist = dup_n(k, s->dist, s->ndist, sizeof(*s->dist)))) {
    for (int i = 0; i < s->ndist; i++) c->dist[i].tab_t = c->dist[i].tab_g = NULL;
    c->ndist = s->ndist;
    for (int i = 0; i < s->ndist; i++) {
      const mgSpecDisturbance* o = &s->dist[i];
      c->dist[i].tab_t = dup_n(k, o->tab_t, o->ntab, sizeof(double));
      c->dist[i].tab_g = dup_n(k, o->tab_g, o->ntab, sizeof(double));
      c->dist[i].loc = loc(k, o->loc);
    }
  }
  c->ccc = s->ccc;
  c->ccc.seg = dup_n(k, s->ccc.seg, 3 * s->ccc.nseg, sizeof(double));
  c->ccc.stop = dup_n(k, s->ccc.stop, s->ccc.nstop, sizeof(double));
  c->ccc.loc = loc(k, s->ccc.loc);
}

/* a rail set with its PSD tables */
static mgIrrRailSpec* copy_rails(mgCopy* k, const mgIrrRailSpec* r) {
  mgIrrRailSpec* d = malloc(sizeof(*d));
  if (!d) {
    k->ok = 0;
    return NULL;
  }
  *d = *r;
  for (int i = 0; i < 4; i++) d->src[i].spec.psd.tab = NULL;
  for (int i = 0; i < 4; i++)
    if (mg_irr_psd_copy(&d->src[i].spec.psd, &r->src[i].spec.psd)) k->ok = 0;
  return d;
}

static void copy_track(mgCopy* k, const mgSpecTrack* t) {
  mgSpecTrack* d = &k->c->track;
  d->line = dup_n(k, t->line, t->nline, sizeof(*t->line));
  if (d->line) {
    for (int i = 0; i < t->nline; i++) d->line[i].irr = NULL;
    d->nline = t->nline;
    for (int i = 0; i < t->nline; i++) {
      if (t->line[i].irr) d->line[i].irr = copy_rails(k, t->line[i].irr);
      d->line[i].loc = loc(k, t->line[i].loc);
    }
  }
  d->structure = dup_n(k, t->structure, t->structure ? 1 : 0, sizeof(*t->structure));
  if (t->geometry && !(d->geometry = mg_geom_spec_copy(t->geometry))) k->ok = 0;
  d->loc = loc(k, t->loc);
  d->structure_loc = loc(k, t->structure_loc);
  d->geometry_loc = loc(k, t->geometry_loc);
}

mgSpec* mg_spec_copy(const mgSpec* s, char* err, size_t errsz) {
  if (!s) {
    if (err && errsz) snprintf(err, errsz, "spec: nothing to copy");
    return NULL;
  }
  mgCopy k = {calloc(1, sizeof(mgSpec)), 1};
  mgSpec* c = k.c;
  if (!c) goto oom;
  /* the scalars and fixed-size members; every pointer below is replaced */
  c->track.type = s->track.type;
  c->track.structure_origin = s->track.structure_origin;
  c->track.newmark_gamma = s->track.newmark_gamma;
  c->track.newmark_beta = s->track.newmark_beta;
  c->track.newmark_allow_unstable = s->track.newmark_allow_unstable;
  c->track.geometry_at_magnets = s->track.geometry_at_magnets;
  c->scenario = s->scenario;
  c->scenario.nchannel = 0;
  c->scenario.channel = NULL;
  c->scenario.channel_loc = NULL;
  c->solver = s->solver;
  /* the source's file names first, in their order */
  const mgSpecArena* a = s->arena;
  for (int i = 0; a && i < a->n; i++)
    if (!mg_load_arena_str(c, a->str[i])) k.ok = 0;
  c->file = dup_str(&k, s->file);
  if ((c->param_name = dup_n(&k, s->param_name, s->nparam, sizeof(char*)))) {
    for (int i = 0; i < s->nparam; i++) c->param_name[i] = NULL;
    c->nparam = s->nparam;
    for (int i = 0; i < s->nparam; i++) c->param_name[i] = dup_str(&k, s->param_name[i]);
  }
  c->param_value = dup_n(&k, s->param_value, s->nparam, sizeof(double));
  copy_bodies_and_elements(&k, s);
  copy_track(&k, &s->track);
  copy_longitudinal(&k, s);
  if ((c->scenario.channel = dup_n(&k, s->scenario.channel, s->scenario.nchannel, sizeof(char*)))) {
    for (int i = 0; i < s->scenario.nchannel; i++) c->scenario.channel[i] = NULL;
    c->scenario.nchannel = s->scenario.nchannel;
    for (int i = 0; i < s->scenario.nchannel; i++)
      c->scenario.channel[i] = dup_str(&k, s->scenario.channel[i]);
  }
  if ((c->scenario.channel_loc =
           dup_n(&k, s->scenario.channel_loc, s->scenario.nchannel, sizeof(mgSrcLoc))))
    for (int i = 0; i < s->scenario.nchannel; i++)
      c->scenario.channel_loc[i] = loc(&k, s->scenario.channel_loc[i]);
  c->scenario.loc = loc(&k, s->scenario.loc);
  c->solver.loc = loc(&k, s->solver.loc);
  /* the parameter bindings (mg_spec_set) */
  const mgSpecBind* b = mg_spec_bind(s);
  if (b && k.ok) {
    mgSpecArena* ca = c->arena;
    if (!ca || !(ca->bind = mg_bind_copy(b))) k.ok = 0;
  }
  if (k.ok) {
    if (err && errsz) err[0] = 0;
    return c;
  }
oom:
  mg_spec_free(c);
  if (err && errsz) snprintf(err, errsz, "%s: out of memory copying the spec", s->file ? s->file : "spec");
  return NULL;
}
