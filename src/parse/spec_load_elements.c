/* `connections:` and `contacts:` elements. */
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parse/spec_internal.h"

static const char* const conn_keys[] = {
    "name",      "type",    "body1",         "body2",       "point1",  "point2", "point",
    "stiffness", "damping", "rot_stiffness", "rot_damping", "preload", "repeat", NULL};
static const char* const rigid_keys[] = {"name", "type", "body1", "body2", "repeat", NULL};
static const char* const conn_types[] = {"spring_damper", "rigid", NULL};

int mg_load_connection(mgLoad* L, mgYNode* m, int index) {
  mgSpec* s = L->spec;
  char name[MG_NAME_MAX] = "", ctx[128];
  mgYNode* nn = mg_ymap_get(m, "name");
  if (nn && mg_load_name_node(L, nn, "name", 1, name)) return -1;
  mg_load_context(ctx, sizeof(ctx), "connection", name, index);
  int type;
  if (mg_load_enum(L, m, "type", conn_types, MG_CONN_SPRING_DAMPER, &type)) return -1;
  if (type == MG_CONN_RIGID) {
    char rctx[140];
    mg_load_context(rctx, sizeof(rctx), "rigid connection", name, index);
    if (mg_load_keys(L, m, rigid_keys, rctx)) return -1;
  } else if (mg_load_keys(L, m, conn_keys, ctx))
    return -1;
  if (!nn) return mg_yerr(m, "name", L->err, MG_LOAD_ERRSZ, "required key missing in %s", ctx);
  int dup = mg_load_name_find(L, MG_LN_CONN, name);
  if (dup >= 0)
    return mg_yerr(nn, "name", L->err, MG_LOAD_ERRSZ,
                   "duplicate connection name '%s' (first at %s:%d)", name, s->conn[dup].loc.file,
                   s->conn[dup].loc.line);
  mgSpecConnection* c = mg_load_grow((void**)&s->conn, &L->cap_conn, s->nconn, sizeof(*c));
  if (!c) return mg_yerr(m, "name", L->err, MG_LOAD_ERRSZ, "out of memory");
  memcpy(c->name, name, sizeof(name));
  c->type = type;
  c->loc = mg_load_loc(L, m);
  if (mg_load_body_ref(L, m, "body1", 1, ctx, &c->body1) ||
      mg_load_body_ref(L, m, "body2", 0, ctx, &c->body2))
    return -1;
  if (c->body1 == c->body2)
    return mg_yerr(mg_ymap_get(m, "body2"), "body2", L->err, MG_LOAD_ERRSZ,
                   "body2 must differ from body1 ('%s')", s->body[c->body2].name);
  if (type == MG_CONN_SPRING_DAMPER) {
    int has1 = mg_ymap_find(m, "point1") >= 0, has2 = mg_ymap_find(m, "point2") >= 0;
    mgYNode* pn = mg_ymap_get(m, "point");
    if (pn && (has1 || has2))
      return mg_yerr_key(m, "point", L->err, MG_LOAD_ERRSZ,
                         "give either point or point1/point2 in %s, not both", ctx);
    const double zero[3] = {0, 0, 0};
    const double* pos1 = c->body1 == MG_TRACK_BODY ? zero : s->body[c->body1].pos;
    const double* pos2 = s->body[c->body2].pos;
    int k = s->nconn;
    if (pn) {
      double p[3];
      if (mg_load_vec3_node(L, pn, "point", 0, p)) return -1;
      for (int i = 0; i < 3; i++) {
        c->p1[i] = p[i] + L->offset[i] - pos1[i];
        c->p2[i] = p[i] + L->offset[i] - pos2[i];
        /* bound to the point, the include offset and the bodies' positions */
        mgBindDest d1 = {MG_BR_CONN,
                         MG_BK_CONN,
                         k,
                         (int)(offsetof(mgSpecConnection, p1) + i * sizeof(double)),
                         L->off_slot + i,
                         c->body1,
                         i,
                         0,
                         0};
        mgBindDest d2 = d1;
        d2.off = (int)(offsetof(mgSpecConnection, p2) + i * sizeof(double));
        d2.b = c->body2;
        mg_bind_at(L, pn->item[i], NULL, "point", pn, &d1);
        mg_bind_at(L, pn->item[i], NULL, "point", pn, &d2);
      }
    } else {
      if (mg_load_vec3(L, m, "point1", NULL, 0, ctx, c->p1) ||
          mg_load_vec3(L, m, "point2", NULL, 0, ctx, c->p2))
        return -1;
      if (c->body1 == MG_TRACK_BODY && has1) {
        mgYNode* p1 = mg_ymap_get(m, "point1");
        for (int i = 0; i < 3; i++) {
          c->p1[i] += L->offset[i];
          mgBindDest d = {MG_BR_CONN,
                          MG_BK_ADD,
                          k,
                          (int)(offsetof(mgSpecConnection, p1) + i * sizeof(double)),
                          L->off_slot + i,
                          -1,
                          0,
                          0,
                          0};
          mg_bind_at(L, p1->item[i], NULL, "point1", p1, &d);
        }
      }
    }
    if (mg_load_vec3(L, m, "stiffness", NULL, MG_LD_NONNEG, ctx, c->k) ||
        mg_load_vec3(L, m, "damping", NULL, MG_LD_NONNEG, ctx, c->c) ||
        mg_load_vec3(L, m, "rot_stiffness", NULL, MG_LD_NONNEG, ctx, c->kr) ||
        mg_load_vec3(L, m, "rot_damping", NULL, MG_LD_NONNEG, ctx, c->cr) ||
        mg_load_vec3(L, m, "preload", NULL, 0, ctx, c->f0))
      return -1;
  }
  if (mg_load_name_add(L, MG_LN_CONN, name, s->nconn, nn)) return -1;
  s->nconn++;
  return 0;
}

static const char* const contact_keys[] = {
    "name",    "body",     "point",         "points",  "normal", "gap", "stiffness",
    "damping", "friction", "slip_velocity", "enabled", "repeat", NULL};

int mg_load_contact(mgLoad* L, mgYNode* m, int index) {
  mgSpec* s = L->spec;
  char name[MG_NAME_MAX] = "", ctx[128];
  mgYNode* nn = mg_ymap_get(m, "name");
  if (nn && mg_load_name_node(L, nn, "name", 1, name)) return -1;
  mg_load_context(ctx, sizeof(ctx), "contact", name, index);
  if (mg_load_keys(L, m, contact_keys, ctx)) return -1;
  if (!nn) return mg_yerr(m, "name", L->err, MG_LOAD_ERRSZ, "required key missing in %s", ctx);
  int dup = mg_load_name_find(L, MG_LN_CONTACT, name);
  if (dup >= 0)
    return mg_yerr(nn, "name", L->err, MG_LOAD_ERRSZ,
                   "duplicate contact name '%s' (first at %s:%d)", name, s->contact[dup].loc.file,
                   s->contact[dup].loc.line);
  mgSpecContact* c = mg_load_grow((void**)&s->contact, &L->cap_contact, s->ncontact, sizeof(*c));
  if (!c) return mg_yerr(m, "name", L->err, MG_LOAD_ERRSZ, "out of memory");
  memcpy(c->name, name, sizeof(name));
  c->loc = mg_load_loc(L, m);
  if (mg_load_name_add(L, MG_LN_CONTACT, name, s->ncontact, nn)) return -1;
  s->ncontact++; /* owns c->point from here on (freed with the spec) */
  const double zdir[3] = {0, 0, 1};
  const mgYNode* where;
  if (mg_load_body_ref(L, m, "body", 0, ctx, &c->body) ||
      mg_load_points(L, m, ctx, 1, &c->point, &c->npoint, &where, MG_BR_CONTPT, s->ncontact - 1) ||
      mg_load_dir(L, m, "normal", zdir, NULL, c->normal) ||
      mg_load_num(L, m, "gap", 0, MG_LD_NONNEG, ctx, &c->gap) ||
      mg_load_num(L, m, "stiffness", 0, MG_LD_REQUIRED | MG_LD_POSITIVE, ctx, &c->k) ||
      mg_load_num(L, m, "damping", 0, MG_LD_NONNEG, ctx, &c->c) ||
      mg_load_num(L, m, "friction", 0, MG_LD_NONNEG, ctx, &c->mu) ||
      mg_load_num(L, m, "slip_velocity", 1e-3, MG_LD_POSITIVE, ctx, &c->v_slip) ||
      mg_load_bool(L, m, "enabled", 1, &c->enabled))
    return -1;
  return 0;
}

/* ---- comfort points */

static const char* const comfort_keys[] = {"name", "body", "point", "repeat", NULL};

int mg_load_comfort(mgLoad* L, mgYNode* m, int index) {
  mgSpec* s = L->spec;
  char name[MG_NAME_MAX] = "", ctx[128];
  mgYNode* nn = mg_ymap_get(m, "name");
  if (nn && mg_load_name_node(L, nn, "name", 1, name)) return -1;
  mg_load_context(ctx, sizeof(ctx), "comfort point", name, index);
  if (mg_load_keys(L, m, comfort_keys, ctx)) return -1;
  if (!nn) return mg_yerr(m, "name", L->err, MG_LOAD_ERRSZ, "required key missing in %s", ctx);
  for (int i = 0; i < s->ncomfort; i++)
    if (strcmp(s->comfort[i].name, name) == 0)
      return mg_yerr(nn, "name", L->err, MG_LOAD_ERRSZ,
                     "duplicate comfort point name '%s' (first at %s:%d)", name,
                     s->comfort[i].loc.file, s->comfort[i].loc.line);
  mgSpecComfort* c = mg_load_grow((void**)&s->comfort, &L->cap_comfort, s->ncomfort, sizeof(*c));
  if (!c) return mg_yerr(m, "name", L->err, MG_LOAD_ERRSZ, "out of memory");
  memset(c, 0, sizeof(*c));
  memcpy(c->name, name, sizeof(name));
  c->loc = mg_load_loc(L, m);
  s->ncomfort++;
  if (mg_load_body_ref(L, m, "body", 0, ctx, &c->body) ||
      mg_load_vec3(L, m, "point", NULL, 0, ctx, c->point))
    return -1;
  return 0;
}
