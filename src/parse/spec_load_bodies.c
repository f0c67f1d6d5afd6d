/* `bodies:` elements. */
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "parse/spec_internal.h"

static const char* const body_keys[] = {"name",   "mass",    "inertia",          "position",
                                        "dof",    "initial", "initial_velocity", "vehicle",
                                        "rotations", "repeat", NULL};
static const char* const rot_names[] = {"small", "exact", NULL};
static const char* const dof_names[] = {"x", "y", "z", "roll", "pitch", "yaw", NULL};

static int load_dof(mgLoad* L, mgYNode* map, unsigned char free_[6]) {
  mgYNode* nd = mg_ymap_get(map, "dof");
  for (int i = 0; i < 6; i++) free_[i] = 1;
  if (!nd) return 0;
  if (nd->kind == MG_YSCALAR) {
    if (strcmp(nd->str, "all") == 0) return 0;
    if (strcmp(nd->str, "none") == 0) {
      memset(free_, 0, 6);
      return 0;
    }
    return mg_yerr(nd, "dof", L->err, MG_LOAD_ERRSZ,
                   "expected 'all', 'none' or a list of x, y, z, roll, pitch, yaw (got '%s')",
                   nd->str);
  }
  if (mg_load_want_seq(L, nd, "dof")) return -1;
  memset(free_, 0, 6);
  for (int i = 0; i < nd->n; i++) {
    const mgYNode* it = nd->item[i];
    int k = -1;
    if (it->kind == MG_YSCALAR)
      for (int j = 0; dof_names[j]; j++)
        if (strcmp(it->str, dof_names[j]) == 0) k = j;
    if (k < 0) {
      if (it->kind != MG_YSCALAR)
        return mg_yerr(it, "dof", L->err, MG_LOAD_ERRSZ, "expected a degree-of-freedom name");
      const char* s = mg_did_you_mean(it->str, dof_names);
      if (s)
        return mg_yerr(it, "dof", L->err, MG_LOAD_ERRSZ,
                       "unknown degree of freedom '%s' (did you mean '%s'?)", it->str, s);
      return mg_yerr(it, "dof", L->err, MG_LOAD_ERRSZ,
                     "unknown degree of freedom '%s' (allowed: x, y, z, roll, pitch, yaw)",
                     it->str);
    }
    free_[k] = 1;
  }
  return 0;
}

/* initial: {x:, y:, z:, roll:, pitch:, yaw:} */
static int load_q6(mgLoad* L, mgYNode* map, const char* key, const char* bctx, double q[6]) {
  mgYNode* nd = mg_ymap_get(map, key);
  for (int i = 0; i < 6; i++) q[i] = 0;
  if (!nd) return 0;
  char ctx[160];
  snprintf(ctx, sizeof(ctx), "%s of %s", key, bctx);
  if (mg_load_want_map(L, nd, key) || mg_load_keys(L, nd, dof_names, ctx)) return -1;
  for (int i = 0; i < 6; i++)
    if (mg_load_num(L, nd, dof_names[i], 0, 0, ctx, &q[i])) return -1;
  return 0;
}

int mg_load_body(mgLoad* L, mgYNode* m, int index) {
  mgSpec* s = L->spec;
  char name[MG_NAME_MAX] = "", ctx[128];
  mgYNode* nn = mg_ymap_get(m, "name");
  if (nn && mg_load_name_node(L, nn, "name", 1, name)) return -1;
  mg_load_context(ctx, sizeof(ctx), "body", name, index);
  if (mg_load_keys(L, m, body_keys, ctx)) return -1;
  if (!nn) return mg_yerr(m, "name", L->err, MG_LOAD_ERRSZ, "required key missing in %s", ctx);
  if (strcmp(name, "track") == 0)
    return mg_yerr(nn, "name", L->err, MG_LOAD_ERRSZ, "'track' is reserved for the guideway");
  int dup = mg_load_name_find(L, MG_LN_BODY, name);
  if (dup >= 0)
    return mg_yerr(nn, "name", L->err, MG_LOAD_ERRSZ, "duplicate body name '%s' (first at %s:%d)",
                   name, s->body[dup].loc.file, s->body[dup].loc.line);
  mgSpecBody* b = mg_load_grow((void**)&s->body, &L->cap_body, s->nbody, sizeof(*b));
  if (!b) return mg_yerr(m, "name", L->err, MG_LOAD_ERRSZ, "out of memory");
  memcpy(b->name, name, sizeof(name));
  b->loc = mg_load_loc(L, m);
  if (mg_load_num(L, m, "mass", 0, MG_LD_REQUIRED | MG_LD_POSITIVE, ctx, &b->mass) ||
      load_dof(L, m, b->free))
    return -1;
  int rot = b->free[3] || b->free[4] || b->free[5];
  if (mg_load_vec3(L, m, "inertia", NULL, MG_LD_POSITIVE | (rot ? MG_LD_REQUIRED : 0), ctx,
                   b->inertia) ||
      mg_load_vec3(L, m, "position", NULL, 0, ctx, b->pos) ||
      load_q6(L, m, "initial", ctx, b->q0) || load_q6(L, m, "initial_velocity", ctx, b->v0) ||
      mg_load_enum(L, m, "rotations", rot_names, MG_ROT_SMALL, &b->rotations))
    return -1;
  mgYNode* pn = mg_ymap_get(m, "position");
  for (int i = 0; i < 3; i++) {
    b->pos[i] += L->offset[i];
    /* bound to the position and the include offset */
    mgBindDest d = {MG_BR_BODY,
                    MG_BK_ADD,
                    s->nbody,
                    (int)(offsetof(mgSpecBody, pos) + i * sizeof(double)),
                    L->off_slot + i,
                    -1,
                    0,
                    0,
                    0};
    mg_bind_at(L, pn ? pn->item[i] : NULL, "0", "position", m, &d);
  }
  /* vehicle reference (default: the first vehicle) */
  mgYNode* vn = mg_ymap_get(m, "vehicle");
  b->vehicle = L->inc_vehicle >= 0 ? L->inc_vehicle : 0;
  b->group = L->inc_group;
  if (vn) {
    char vname[MG_NAME_MAX];
    if (mg_load_name_node(L, vn, "vehicle", 0, vname)) return -1;
    int k = -1;
    for (int i = 0; i < s->nvehicle; i++)
      if (strcmp(s->vehicle[i].name, vname) == 0) k = i;
    if (k < 0) {
      const char* l[33];
      int n = 0;
      for (int i = 0; i < s->nvehicle && n < 32; i++) l[n++] = s->vehicle[i].name;
      l[n] = NULL;
      const char* sug = mg_did_you_mean(vname, l);
      if (sug)
        return mg_yerr(vn, "vehicle", L->err, MG_LOAD_ERRSZ,
                       "unknown vehicle '%s' (did you mean '%s'?)", vname, sug);
      return mg_yerr(vn, "vehicle", L->err, MG_LOAD_ERRSZ, "unknown vehicle '%s'", vname);
    }
    b->vehicle = k;
  }
  if (mg_load_name_add(L, MG_LN_BODY, name, s->nbody, nn)) return -1;
  s->nbody++;
  return 0;
}
