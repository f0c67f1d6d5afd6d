/* `magnets:` elements: common keys, then the model's own parameter keys
 * and table parameters (magnet.h type objects) and its controller's (control.h: `controller:` as
 * a type name or a map with `type:`, else the model's default with its
 * parameters at the magnet level), defaults, and both types' compile(). */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/control.h"
#include "maglev/magnet.h"
#include "parse/spec_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Default guideway line of a magnet without `line:`: the line of its body's
 * vehicle (a car included with `vehicle: right` runs on that vehicle's line). */
static int default_line(const mgLoad* L, int body) {
  const mgSpec* s = L->spec;
  if (body < 0 || body >= s->nbody) return 0;
  int v = s->body[body].vehicle;
  return v >= 0 && v < s->nvehicle ? s->vehicle[v].line : 0;
}

static const char* const mag_keys[] = {
    "name",  "model",  "body",   "point",  "points",        "point_names", "axis",    "lateral",
    "cant",  "S0",     "F0",     "length", "lateral_shift", "line",        "enabled", "rail",
    "accel", "sensor", "compensate_curve", "compensate_gravity", "controller", "gap", "repeat", NULL};
static const char* const gap_names[] = {"axis", "vector", NULL}; /* mgtGapModel order */
#define NMAGKEYS ((int)(sizeof(mag_keys) / sizeof(mag_keys[0])) - 1)

static const char* const accel_names[] = {"ideal", "sensor", NULL};
static const char* const rail_names[] = {"auto", "left", "right", NULL}; /* mgtRail order */
static const char* const sensor_keys[] = {"mass", "frequency", "damping", NULL};

/* sensor defaults: seed 004 §29.3.3, Figure 29.11 (ms, fs, beta) */
#define SENSOR_MASS 0.01
#define SENSOR_FREQ 500.0
#define SENSOR_ZETA 0.3

static int load_model(mgLoad* L, mgYNode* m, const char* ctx, const mgMagnetType** out) {
  const mgYNode* nd;
  const char* model;
  if (mg_load_str(L, m, "model", 1, ctx, &nd, &model)) return -1;
  *out = mg_magnet_type_find(model);
  if (*out) {
    if ((*out)->nparam > MG_MAGNET_PARAM_MAX)
      return mg_yerr(nd, "model", L->err, MG_LOAD_ERRSZ, "model '%s' has too many parameters",
                     model);
    return 0;
  }
  const char* const* names = mg_magnet_type_names();
  const char* s = mg_did_you_mean(model, names);
  if (s)
    return mg_yerr(nd, "model", L->err, MG_LOAD_ERRSZ,
                   "unknown magnet model '%s' (did you mean '%s'?)", model, s);
  char list[256];
  size_t o = 0;
  list[0] = 0;
  for (int i = 0; names[i] && o < sizeof(list); i++)
    o += (size_t)snprintf(list + o, sizeof(list) - o, "%s%s", i ? ", " : "", names[i]);
  return mg_yerr(nd, "model", L->err, MG_LOAD_ERRSZ, "unknown magnet model '%s' (known: %s)", model,
                 list);
}

/* is a point name used by an earlier magnet (or earlier in this one)? */
/* the magnet g if one of its first n points is named name (earlier magnets'
 * points are in the loader's registry) */
static const char* point_name_owner(const mgSpecMagnet* g, int n, const char* name) {
  for (int j = 0; j < n; j++)
    if (g->point_name[j][0] && strcmp(g->point_name[j], name) == 0) return g->name;
  return NULL;
}

static int load_point_names(mgLoad* L, mgYNode* m, mgSpecMagnet* g) {
  mgSpec* s = L->spec;
  g->point_name = calloc((size_t)g->npoint, MG_NAME_MAX);
  if (!g->point_name) return mg_yerr(m, "point_names", L->err, MG_LOAD_ERRSZ, "out of memory");
  mgYNode* pn = mg_ymap_get(m, "point_names");
  const mgYNode* at = pn ? pn : mg_ymap_get(m, "name");
  if (pn) {
    if (mg_load_want_seq(L, pn, "point_names")) return -1;
    if (pn->n != g->npoint)
      return mg_yerr(pn, "point_names", L->err, MG_LOAD_ERRSZ,
                     "expected %d name%s (one per point), got %d", g->npoint,
                     g->npoint == 1 ? "" : "s", pn->n);
  }
  for (int j = 0; j < g->npoint; j++) {
    char nm[MG_NAME_MAX];
    if (pn) {
      if (mg_load_name_node(L, pn->item[j], "point_names", 1, nm)) return -1;
      at = pn->item[j];
    } else if (g->npoint == 1) {
      memcpy(nm, g->name, MG_NAME_MAX);
    } else {
      char tmp[2 * MG_NAME_MAX];
      snprintf(tmp, sizeof(tmp), "%s.%d", g->name, j + 1);
      if (strlen(tmp) > MG_NAME_MAX - 1)
        return mg_yerr(at, "name", L->err, MG_LOAD_ERRSZ, "point name '%s' too long (max %d)", tmp,
                       MG_NAME_MAX - 1);
      memcpy(nm, tmp, MG_NAME_MAX);
    }
    int own = mg_load_name_find(L, MG_LN_MAGPT, nm);
    const char* owner = own >= 0 ? s->mag[own].name : point_name_owner(g, j, nm);
    if (owner)
      return mg_yerr(at, pn ? "point_names" : "name", L->err, MG_LOAD_ERRSZ,
                     "duplicate magnet point name '%s' (used by magnet '%s')", nm, owner);
    if (mg_load_name_add(L, MG_LN_MAGPT, nm, s->nmag - 1, at)) return -1;
    memcpy(g->point_name[j], nm, MG_NAME_MAX);
  }
  return 0;
}

/* axis, lateral and cant (rotation about the vehicle x axis) */
static int load_axes(mgLoad* L, mgYNode* m, const char* ctx, mgSpecMagnet* g) {
  const double z[3] = {0, 0, 1};
  if (mg_load_dir(L, m, "axis", z, NULL, g->axis)) return -1;
  const double* a = g->axis;
  double base[3] = {0, 0, 0};
  if (fabs(a[2]) >= fabs(a[0]) && fabs(a[2]) >= fabs(a[1]))
    base[1] = 1;
  else
    base[2] = 1;
  int given;
  if (mg_load_dir(L, m, "lateral", base, &given, g->lateral)) return -1;
  double* l = g->lateral;
  double d = a[0] * l[0] + a[1] * l[1] + a[2] * l[2];
  if (given && fabs(d) > 1e-9)
    return mg_yerr(mg_ymap_get(m, "lateral"), "lateral", L->err, MG_LOAD_ERRSZ,
                   "must be perpendicular to axis (axis . lateral = %g)", d);
  if (!given) { /* Gram-Schmidt on the default direction */
    for (int i = 0; i < 3; i++) l[i] -= d * a[i];
    double n = sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    for (int i = 0; i < 3; i++) l[i] /= n;
  }
  double cant;
  if (mg_load_num(L, m, "cant", 0, 0, ctx, &cant)) return -1;
  mgYNode* cn = mg_ymap_get(m, "cant");
  if (!(cant > -90 && cant < 90))
    return mg_yerr(cn, "cant", L->err, MG_LOAD_ERRSZ, "must be in (-90, 90) degrees (got %g)",
                   cant);
  if (cn && mg_bind_pending(L, cn) >= 0) {
    /* bound: the unrotated directions are kept for a new cant */
    double dir[6] = {g->axis[0], g->axis[1], g->axis[2], l[0], l[1], l[2]};
    int slot = mg_bind_aux(L, dir, 6);
    mgBindDest bd = {
        MG_BR_MAG, MG_BK_CANT, L->spec->nmag - 1, (int)offsetof(mgSpecMagnet, cant), slot, -1, 0,
        0,         0};
    if (slot >= 0) mg_bind_at(L, cn, NULL, "cant", cn, &bd);
  }
  g->cant = cant * M_PI / 180.0;
  mg_load_cant_rotate(g->cant, g->axis, g->lateral);
  return 0;
}

void mg_load_cant_rotate(double cant, double axis[3], double lateral[3]) {
  double c = cos(cant), s = sin(cant);
  double* v[2] = {axis, lateral};
  for (int k = 0; k < 2; k++) {
    double y = v[k][1], zz = v[k][2];
    v[k][1] = c * y - s * zz;
    v[k][2] = s * y + c * zz;
  }
}

static int load_sensor(mgLoad* L, mgYNode* m, const char* mctx, mgSpecMagnet* g) {
  g->sensor_mass = SENSOR_MASS;
  g->sensor_freq = SENSOR_FREQ;
  g->sensor_zeta = SENSOR_ZETA;
  mgYNode* sn = mg_ymap_get(m, "sensor");
  if (!sn) return 0;
  char ctx[160];
  snprintf(ctx, sizeof(ctx), "sensor of %s", mctx);
  if (mg_load_want_map(L, sn, "sensor") || mg_load_keys(L, sn, sensor_keys, ctx)) return -1;
  return mg_load_num(L, sn, "mass", SENSOR_MASS, MG_LD_POSITIVE, ctx, &g->sensor_mass) ||
                 mg_load_num(L, sn, "frequency", SENSOR_FREQ, MG_LD_POSITIVE, ctx,
                             &g->sensor_freq) ||
                 mg_load_num(L, sn, "damping", SENSOR_ZETA, MG_LD_POSITIVE, ctx, &g->sensor_zeta)
             ? -1
             : 0;
}

int mg_load_type_params(mgLoad* L, mgYNode* m, const char* ctx, const char* tname, int np,
                        const mgMagnetParam* tab, double* val, mgSrcLoc* loc) {
  for (int i = 0; i < np; i++) {
    const mgMagnetParam* p = &tab[i];
    mgYNode* nd = mg_ymap_get(m, p->key);
    loc[i] = mg_load_loc(L, nd ? nd : m);
    if (!nd) {
      if (p->flags & MG_PARAM_REQUIRED)
        return mg_yerr(m, p->key, L->err, MG_LOAD_ERRSZ, "required key missing in %s (model %s)",
                       ctx, tname);
      val[i] = p->def;
      continue;
    }
    double v;
    unsigned fl = (p->flags & MG_PARAM_POSITIVE ? MG_LD_POSITIVE : 0) |
                  (p->flags & MG_PARAM_NONNEG ? MG_LD_NONNEG : 0);
    if (mg_load_scalar(L, nd, p->key, &v) || mg_load_check(L, nd, p->key, v, fl)) return -1;
    val[i] = v;
    mg_bind_auto(L, nd, p->key, &val[i], fl, 0);
  }
  return 0;
}

/* the model's table parameters: `key: [[a, b, ...], ...]`, rows of ncol
 * numbers (expressions allowed) */
static int load_tables(mgLoad* L, mgYNode* m, mgSpecMagnet* g) {
  const mgMagnetType* t = g->type;
  for (int i = 0; i < t->ntable; i++) {
    const mgMagnetTableParam* tp = &t->table[i];
    mgYNode* nd = mg_ymap_get(m, tp->key);
    g->table_loc[i] = mg_load_loc(L, nd ? nd : m);
    if (!nd) continue;
    if (mg_load_want_seq(L, nd, tp->key)) return -1;
    if (nd->n < 1) return mg_yerr(nd, tp->key, L->err, MG_LOAD_ERRSZ, "empty table");
    g->table[i] = malloc(sizeof(double) * (size_t)nd->n * (size_t)tp->ncol);
    if (!g->table[i]) return mg_yerr(nd, tp->key, L->err, MG_LOAD_ERRSZ, "out of memory");
    g->table_n[i] = nd->n;
    for (int r = 0; r < nd->n; r++) {
      const mgYNode* row = nd->item[r];
      if (mg_load_want_seq(L, row, tp->key)) return -1;
      if (row->n != tp->ncol)
        return mg_yerr(row, tp->key, L->err, MG_LOAD_ERRSZ,
                       "row %d: expected %d numbers (%s), got %d", r + 1, tp->ncol, tp->unit,
                       row->n);
      for (int c = 0; c < tp->ncol; c++)
        if (mg_load_scalar(L, row->item[c], tp->key, &g->table[i][r * tp->ncol + c])) return -1;
    }
  }
  return 0;
}

/* a compile() failure as `file:line:col: key: msg` at the offending parameter
 * (bad = np + t: table parameter t) */
static int param_error(char* err, size_t errsz, const mgSpecMagnet* g, int bad, int np,
                       const mgMagnetParam* tab, const mgSrcLoc* loc, const char* msg) {
  int nt = tab == g->type->param ? g->type->ntable : 0;
  if (bad >= 0 && bad < np)
    snprintf(err, errsz, "%s:%d:%d: %s: %s", loc[bad].file, loc[bad].line,
             loc[bad].col, tab[bad].key, msg);
  else if (bad >= np && bad < np + nt)
    snprintf(err, errsz, "%s:%d:%d: %s: %s", g->table_loc[bad - np].file,
             g->table_loc[bad - np].line, g->table_loc[bad - np].col,
             g->type->table[bad - np].key, msg);
  else
    snprintf(err, errsz, "%s:%d:%d: %s: %s", g->loc.file, g->loc.line, g->loc.col, g->name, msg);
  return -1;
}

/* the magnet model's compile() (validation) */
static int check_model(const mgSpecMagnet* g, mgMagnetUnit* u, char* err, size_t errsz) {
  const mgMagnetType* t = g->type;
  int bad = -1;
  char msg[512] = "invalid parameters";
  mgMagnetTable tab[MG_MAGNET_TABLE_MAX];
  for (int i = 0; i < t->ntable; i++) tab[i] = (mgMagnetTable){g->table_n[i], g->table[i]};
  if (mg_magnet_unit_init_tables(u, t, g->npoint, g->S0, g->F0, g->param, tab, &bad, msg,
                                 sizeof(msg)))
    return param_error(err, errsz, g, bad, t->nparam, t->param, g->param_loc, msg);
  return 0;
}

/* the controller's compile() */
static int check_controller(const mgSpecMagnet* g, const mgMagnetUnit* u, char* err, size_t errsz) {
  const mgControllerType* c = g->ctrl;
  if (!c) return 0;
  mgControllerUnit cu;
  int bad = -1;
  char msg[512] = "invalid controller parameters";
  int r = mg_controller_unit_init(&cu, c, g->ctrl_param, u, &bad, msg, sizeof(msg));
  mg_controller_unit_release(&cu);
  if (r) return param_error(err, errsz, g, bad, c->nparam, c->param, g->ctrl_param_loc, msg);
  return 0;
}

int mg_load_magnet_check(const mgSpecMagnet* g, char* err, size_t errsz) {
  mgMagnetUnit unit;
  return check_model(g, &unit, err, errsz) || check_controller(g, &unit, err, errsz) ? -1 : 0;
}

/* the model's parameters, then its compile() (validation) */
static int load_model_params(mgLoad* L, mgYNode* m, const char* ctx, mgSpecMagnet* g,
                             mgMagnetUnit* u) {
  const mgMagnetType* t = g->type;
  if (mg_load_type_params(L, m, ctx, t->name, t->nparam, t->param, g->param, g->param_loc) ||
      load_tables(L, m, g))
    return -1;
  return check_model(g, u, L->err, MG_LOAD_ERRSZ);
}

/* `controller:` absent (the model's default, parameters at the magnet level),
 * a type name (parameters at the magnet level) or a map {type, parameters} */
static int load_controller_type(mgLoad* L, mgYNode* m, const char* ctx, mgSpecMagnet* g,
                                mgYNode** pmap) {
  const mgMagnetType* t = g->type;
  mgYNode* cn = mg_ymap_get(m, "controller");
  *pmap = m;
  g->ctrl_loc = mg_load_loc(L, cn ? cn : m);
  const char* name = t->controller;
  const mgYNode* at = cn;
  if (cn && cn->kind == MG_YMAP) {
    const mgYNode* tn;
    if (mg_load_str(L, cn, "type", 1, "controller", &tn, &name)) return -1;
    at = tn;
    *pmap = cn;
  } else if (cn) {
    if (mg_load_str(L, m, "controller", 1, ctx, &at, &name)) return -1;
  }
  if (!cn && !name) return 0; /* no coils, no controller */
  if (t->drive == MG_DRIVE_NONE)
    return mg_yerr(cn, "controller", L->err, MG_LOAD_ERRSZ,
                   "magnet model %s has no coils to control", t->name);
  g->ctrl = mg_controller_type_find(name);
  if (g->ctrl) return 0;
  const char* const* names = mg_controller_type_names();
  const char* s = mg_did_you_mean(name, names);
  char list[256];
  size_t o = 0;
  list[0] = 0;
  for (int i = 0; names[i] && o < sizeof(list); i++)
    o += (size_t)snprintf(list + o, sizeof(list) - o, "%s%s", i ? ", " : "", names[i]);
  if (s)
    return mg_yerr(at, "controller", L->err, MG_LOAD_ERRSZ,
                   "unknown controller '%s' (did you mean '%s'?)", name, s);
  return mg_yerr(at, "controller", L->err, MG_LOAD_ERRSZ, "unknown controller '%s' (known: %s)",
                 name, list);
}

/* the controller's parameters (from map pm) and its compile() */
static int load_controller_params(mgLoad* L, mgYNode* pm, const char* ctx, mgSpecMagnet* g,
                                  const mgMagnetUnit* u) {
  const mgControllerType* c = g->ctrl;
  if (!c) return 0;
  if (mg_load_type_params(L, pm, ctx, c->name, c->nparam, c->param, g->ctrl_param,
                          g->ctrl_param_loc))
    return -1;
  return check_controller(g, u, L->err, MG_LOAD_ERRSZ);
}

int mg_load_magnet(mgLoad* L, mgYNode* m, int index) {
  mgSpec* s = L->spec;
  char name[MG_NAME_MAX] = "", ctx[128];
  mgYNode* nn = mg_ymap_get(m, "name");
  if (nn && mg_load_name_node(L, nn, "name", 1, name)) return -1;
  mg_load_context(ctx, sizeof(ctx), "magnet", name, index);
  const mgMagnetType* type;
  if (load_model(L, m, ctx, &type)) return -1;
  mgSpecMagnet probe; /* the controller type decides the allowed keys */
  memset(&probe, 0, sizeof(probe));
  probe.type = type;
  mgYNode* cmap;
  if (load_controller_type(L, m, ctx, &probe, &cmap)) return -1;
  /* allowed keys: common keys + the model's keys (+ the controller's when
   * its parameters are given at the magnet level) */
  const char* allowed[NMAGKEYS + MG_MAGNET_PARAM_MAX + MG_MAGNET_TABLE_MAX + MG_CTRL_PARAM_MAX + 1];
  int na = 0;
  for (int i = 0; i < NMAGKEYS; i++) allowed[na++] = mag_keys[i];
  for (int i = 0; i < type->nparam; i++) allowed[na++] = type->param[i].key;
  for (int i = 0; i < type->ntable && i < MG_MAGNET_TABLE_MAX; i++)
    allowed[na++] = type->table[i].key;
  if (probe.ctrl && cmap == m)
    for (int i = 0; i < probe.ctrl->nparam; i++) allowed[na++] = probe.ctrl->param[i].key;
  allowed[na] = NULL;
  char kctx[200];
  snprintf(kctx, sizeof(kctx), "%s (model %s)", ctx, type->name);
  if (mg_load_keys(L, m, allowed, kctx)) {
    /* no close key to suggest: list the model's own keys (and the
     * controller's); the common ones are in docs/model-format.md */
    if (strstr(L->err, "did you mean")) return -1;
    size_t o = strlen(L->err);
    for (int i = NMAGKEYS; i < na && o < MG_LOAD_ERRSZ; i++)
      o += (size_t)snprintf(L->err + o, MG_LOAD_ERRSZ - o, "%s%s",
                            i == NMAGKEYS ? "; the keys of this model: " : ", ", allowed[i]);
    if (o < MG_LOAD_ERRSZ)
      snprintf(L->err + o, MG_LOAD_ERRSZ - o, "%s(the common keys: docs/model-format.md, magnets)",
               na > NMAGKEYS ? " " : "; ");
    return -1;
  }
  if (probe.ctrl && cmap != m) {
    const char* ckeys[MG_CTRL_PARAM_MAX + 2];
    int nc = 0;
    ckeys[nc++] = "type";
    for (int i = 0; i < probe.ctrl->nparam; i++) ckeys[nc++] = probe.ctrl->param[i].key;
    ckeys[nc] = NULL;
    char cctx[240];
    snprintf(cctx, sizeof(cctx), "controller of %s (type %s)", ctx, probe.ctrl->name);
    if (mg_load_keys(L, cmap, ckeys, cctx)) return -1;
  }
  if (!nn) return mg_yerr(m, "name", L->err, MG_LOAD_ERRSZ, "required key missing in %s", ctx);
  int dup = mg_load_name_find(L, MG_LN_MAGNET, name);
  if (dup >= 0)
    return mg_yerr(nn, "name", L->err, MG_LOAD_ERRSZ,
                   "duplicate magnet name '%s' (first at %s:%d)", name, s->mag[dup].loc.file,
                   s->mag[dup].loc.line);
  mgSpecMagnet* g = mg_load_grow((void**)&s->mag, &L->cap_mag, s->nmag, sizeof(*g));
  if (!g) return mg_yerr(m, "name", L->err, MG_LOAD_ERRSZ, "out of memory");
  if (mg_load_name_add(L, MG_LN_MAGNET, name, s->nmag, nn)) return -1;
  s->nmag++; /* owns point and point_name from here on */
  memcpy(g->name, name, sizeof(name));
  g->type = type;
  g->ctrl = probe.ctrl;
  g->ctrl_loc = probe.ctrl_loc;
  g->loc = mg_load_loc(L, m);
  const mgYNode* where;
  if (mg_load_body_ref(L, m, "body", 0, ctx, &g->body) ||
      mg_load_points(L, m, ctx, 1, &g->point, &g->npoint, &where, MG_BR_MAGPT, s->nmag - 1))
    return -1;
  if (g->npoint < type->min_points || g->npoint > type->max_points) {
    if (type->min_points == type->max_points)
      return mg_yerr(where, "points", L->err, MG_LOAD_ERRSZ,
                     "model %s takes %d point%s per magnet (got %d)", type->name, type->min_points,
                     type->min_points == 1 ? "" : "s", g->npoint);
    return mg_yerr(where, "points", L->err, MG_LOAD_ERRSZ,
                   "model %s takes %d to %d points per magnet (got %d)", type->name,
                   type->min_points, type->max_points, g->npoint);
  }
  if (load_point_names(L, m, g) || load_axes(L, m, ctx, g) ||
      mg_load_num(L, m, "S0", 0, MG_LD_REQUIRED | MG_LD_POSITIVE, ctx, &g->S0) ||
      mg_load_num(L, m, "F0", 0, 0, ctx, &g->F0) ||
      mg_load_num(L, m, "length", 0, MG_LD_NONNEG, ctx, &g->length) ||
      mg_load_num(L, m, "lateral_shift", 0, 0, ctx, &g->lateral_shift) ||
      mg_load_line_ref(L, m, "line", &g->line) ||
      (!mg_ymap_get(m, "line") && (g->line = default_line(L, g->body), 0)) ||
      mg_load_enum(L, m, "rail", rail_names, MG_RAIL_AUTO, &g->rail) ||
      mg_load_enum(L, m, "gap", gap_names, MG_GAP_AXIS, &g->gap_model) ||
      mg_load_bool(L, m, "enabled", 1, &g->enabled) ||
      mg_load_bool(L, m, "compensate_curve", 0, &g->compensate_curve) ||
      mg_load_bool(L, m, "compensate_gravity", 0, &g->compensate_gravity) ||
      mg_load_enum(L, m, "accel", accel_names, MG_ACCEL_IDEAL, &g->accel) ||
      load_sensor(L, m, ctx, g))
    return -1;
  mgMagnetUnit unit;
  if (load_model_params(L, m, ctx, g, &unit) || load_controller_params(L, cmap, ctx, g, &unit))
    return -1;
  return 0;
}
