/* YAML loader of the track macro profile. */
#include "parse/geometry_yaml.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/status.h"

/* number at map[key]: 0 set, 1 absent, -1 error (ynode.h) */
static int get_num(mgYNode* map, const char* key, const mgScope* sc, double* out, char* err,
                   size_t errsz) {
  return mg_ymap_num(map, key, sc, out, err, errsz);
}

static int get_dir(mgYNode* map, int* dir, char* err, size_t errsz) {
  mgYNode* nd = mg_ymap_get(map, "direction");
  if (!nd) return 1;
  if (nd->kind == MG_YSCALAR && !strcmp(nd->str, "left")) *dir = 1;
  else if (nd->kind == MG_YSCALAR && !strcmp(nd->str, "right")) *dir = -1;
  else return mg_yerr(nd, "direction", err, errsz, "expected left or right");
  return 0;
}

/* optional `start:` of an element must continue the previous one */
static int check_start(mgYNode* it, const mgScope* sc, double s, const char* what,
                       char* err, size_t errsz) {
  double st;
  int rc = get_num(it, "start", sc, &st, err, errsz);
  if (rc < 0) return -1;
  if (rc == 0 && st < s - 1e-9)
    return mg_yerr_key(it, "start", err, errsz,
                       "%s starts at chainage %g, overlapping the previous element (ends at %g)",
                       what, st, s);
  if (rc == 0 && st > s + 1e-9)
    return mg_yerr_key(it, "start", err, errsz,
                       "%s starts at chainage %g, leaving a gap after the previous element "
                       "(ends at %g)", what, st, s);
  return 0;
}

int mg_geom_spec_parse(mgYNode* map, const mgScope* sc, mgGeomSpec** out, char* err,
                       size_t errsz) {
  static const char* const keys[] = {"start", "horizontal", "vertical", "superelevation", NULL};
  static const char* const skeys[] = {"chainage", "x", "y", "z", "heading", "grade", NULL};
  static const char* const hkeys[] = {"type", "length", "radius", "radius_end", "direction",
                                      "start", NULL};
  static const char* const vkeys[] = {"type", "length", "grade", "grade_end", "start", NULL};
  static const char* const rkeys[] = {"start", "length", "from", "to", NULL};
  *out = NULL;
  if (!map || map->kind != MG_YMAP) return mg_yerr(map, "geometry", err, errsz, "expected a map");
  if (mg_ymap_check_keys(map, keys, "geometry", err, errsz)) return -1;
  mgGeomSpec* sp = calloc(1, sizeof(*sp));
  if (!sp) return mg_yerr(map, "geometry", err, errsz, "out of memory");
  mgYNode* st = mg_ymap_get(map, "start");
  if (st) {
    if (st->kind != MG_YMAP) {
      mg_yerr(st, "start", err, errsz, "expected a map");
      goto fail;
    }
    if (mg_ymap_check_keys(st, skeys, "geometry start", err, errsz)) goto fail;
    double* dst[] = {&sp->s0, &sp->x0, &sp->y0, &sp->z0, &sp->heading0, &sp->grade0};
    for (int i = 0; skeys[i]; i++)
      if (get_num(st, skeys[i], sc, dst[i], err, errsz) < 0) goto fail;
  }
  mgYNode* hn = mg_ymap_get(map, "horizontal");
  if (!hn || hn->kind != MG_YSEQ || hn->n < 1) {
    mg_yerr(hn ? hn : map, "horizontal", err, errsz, "expected a list of elements");
    goto fail;
  }
  mgGeomElement* h = sp->h = calloc((size_t)hn->n, sizeof(*h));
  if (!h) goto oom;
  double s = sp->s0;
  for (int i = 0; i < hn->n; i++) {
    mgYNode* it = hn->item[i];
    mgGeomElement* e = &h[i];
    if (it->kind != MG_YMAP) {
      mg_yerr(it, "horizontal", err, errsz, "expected an element map");
      goto fail;
    }
    if (mg_ymap_check_keys(it, hkeys, "horizontal element", err, errsz)) goto fail;
    mgYNode* tn = mg_ymap_get(it, "type");
    if (!tn || tn->kind != MG_YSCALAR) {
      mg_yerr(tn ? tn : it, "type", err, errsz, "missing element type (straight, clothoid, curve)");
      goto fail;
    }
    if (!strcmp(tn->str, "straight")) e->type = MG_GEOM_STRAIGHT;
    else if (!strcmp(tn->str, "clothoid")) e->type = MG_GEOM_CLOTHOID;
    else if (!strcmp(tn->str, "curve")) e->type = MG_GEOM_CURVE;
    else {
      static const char* const tl[] = {"straight", "clothoid", "curve", NULL};
      const char* dm = mg_did_you_mean(tn->str, tl);
      mg_yerr(tn, "type", err, errsz, "unknown element type '%s'%s%s%s", tn->str,
              dm ? " (did you mean '" : "", dm ? dm : "", dm ? "'?)" : "");
      goto fail;
    }
    if (check_start(it, sc, s, "element", err, errsz)) goto fail;
    int rc = get_num(it, "length", sc, &e->length, err, errsz);
    if (rc < 0) goto fail;
    if (rc == 1 || !(e->length > 0)) {
      mg_yerr(rc == 1 ? it : mg_ymap_get(it, "length"), "length", err, errsz,
              "element length must be > 0%s", rc == 1 ? " (missing)" : "");
      goto fail;
    }
    const char* rk = e->type == MG_GEOM_CLOTHOID ? "radius_end" : "radius";
    if (e->type == MG_GEOM_STRAIGHT && mg_ymap_find(it, "radius") >= 0) {
      mg_yerr_key(it, "radius", err, errsz, "a straight has no radius");
      goto fail;
    }
    if (e->type != MG_GEOM_STRAIGHT) {
      rc = get_num(it, rk, sc, &e->radius, err, errsz);
      if (rc < 0) goto fail;
      if (e->type == MG_GEOM_CURVE && (rc == 1 || !(e->radius > 0))) {
        if (rc == 1)
          mg_yerr(it, "radius", err, errsz, "missing curve radius");
        else
          mg_yerr_key(it, "radius", err, errsz, "curve radius must be > 0 (got %g)", e->radius);
        goto fail;
      }
      if (e->type == MG_GEOM_CLOTHOID && rc == 0 && !(e->radius > 0)) {
        mg_yerr_key(it, "radius_end", err, errsz,
                    "clothoid end radius must be > 0 (got %g; omit it to end on a straight)",
                    e->radius);
        goto fail;
      }
      if (e->type == MG_GEOM_CLOTHOID && rc == 1) e->radius = 0;
      int need = e->radius > 0;
      rc = get_dir(it, &e->direction, err, errsz);
      if (rc < 0) goto fail;
      if (rc == 1 && need) {
        mg_yerr(it, "direction", err, errsz, "missing direction (left or right)");
        goto fail;
      }
    }
    s += e->length;
  }
  sp->nh = hn->n;
  mgYNode* vn = mg_ymap_get(map, "vertical");
  if (vn) {
    if (vn->kind != MG_YSEQ) {
      mg_yerr(vn, "vertical", err, errsz, "expected a list of elements");
      goto fail;
    }
    mgGeomVertical* v = sp->v = calloc((size_t)(vn->n > 0 ? vn->n : 1), sizeof(*v));
    if (!v) goto oom;
    s = sp->s0;
    for (int i = 0; i < vn->n; i++) {
      mgYNode* it = vn->item[i];
      mgGeomVertical* e = &v[i];
      if (it->kind != MG_YMAP) {
        mg_yerr(it, "vertical", err, errsz, "expected an element map");
        goto fail;
      }
      if (mg_ymap_check_keys(it, vkeys, "vertical element", err, errsz)) goto fail;
      mgYNode* tn = mg_ymap_get(it, "type");
      if (tn && tn->kind == MG_YSCALAR && !strcmp(tn->str, "gradient")) e->type = MG_GEOM_GRADIENT;
      else if (tn && tn->kind == MG_YSCALAR && !strcmp(tn->str, "vertical_curve")) e->type = MG_GEOM_VCURVE;
      else {
        mg_yerr(tn ? tn : it, "type", err, errsz, "expected gradient or vertical_curve");
        goto fail;
      }
      if (check_start(it, sc, s, "vertical element", err, errsz)) goto fail;
      int rc = get_num(it, "length", sc, &e->length, err, errsz);
      if (rc < 0) goto fail;
      if (rc == 1 || !(e->length > 0)) {
        mg_yerr(rc == 1 ? it : mg_ymap_get(it, "length"), "length", err, errsz,
                "element length must be > 0");
        goto fail;
      }
      const char* gk = e->type == MG_GEOM_GRADIENT ? "grade" : "grade_end";
      rc = get_num(it, gk, sc, &e->grade, err, errsz);
      if (rc < 0) goto fail;
      if (rc == 1) {
        mg_yerr(it, gk, err, errsz, "missing %s", gk);
        goto fail;
      }
      s += e->length;
    }
    sp->nv = vn->n;
  }
  mgYNode* rn = mg_ymap_get(map, "superelevation");
  if (rn) {
    if (rn->kind != MG_YSEQ) {
      mg_yerr(rn, "superelevation", err, errsz, "expected a list of ramps");
      goto fail;
    }
    mgGeomRamp* r = sp->ramp = calloc((size_t)(rn->n > 0 ? rn->n : 1), sizeof(*r));
    if (!r) goto oom;
    for (int i = 0; i < rn->n; i++) {
      mgYNode* it = rn->item[i];
      if (it->kind != MG_YMAP) {
        mg_yerr(it, "superelevation", err, errsz, "expected a ramp map");
        goto fail;
      }
      if (mg_ymap_check_keys(it, rkeys, "superelevation ramp", err, errsz)) goto fail;
      double* dst[] = {&r[i].start, &r[i].length, &r[i].from, &r[i].to};
      for (int k = 0; rkeys[k]; k++) {
        int rc = get_num(it, rkeys[k], sc, dst[k], err, errsz);
        if (rc < 0) goto fail;
        if (rc == 1) {
          mg_yerr(it, rkeys[k], err, errsz, "missing %s of the ramp", rkeys[k]);
          goto fail;
        }
      }
      if (!(r[i].length >= 0)) {
        mg_yerr_key(it, "length", err, errsz, "ramp length must be >= 0 (got %g)", r[i].length);
        goto fail;
      }
      if (i > 0 && r[i].start < r[i - 1].start + r[i - 1].length) {
        mg_yerr_key(it, "start", err, errsz,
                    "ramp starts at chainage %g, overlapping the previous ramp (%g..%g)",
                    r[i].start, r[i - 1].start, r[i - 1].start + r[i - 1].length);
        goto fail;
      }
    }
    sp->nramp = rn->n;
  }
  /* what compiles now compiles with the model */
  char msg[512];
  mgGeometry* g = mg_geom_create(sp, msg, sizeof(msg));
  if (!g) {
    /* "element N: ..." and "vertical element N: ..." at that element's length */
    int ei = 0, vert = !strncmp(msg, "vertical ", 9);
    mgYNode* list = mg_ymap_get(map, vert ? "vertical" : "horizontal");
    const char* rest = strstr(msg, ": ");
    if (sscanf(msg + (vert ? 9 : 0), "element %d:", &ei) == 1 && rest && list &&
        list->kind == MG_YSEQ && ei >= 1 && ei <= list->n && list->item[ei - 1]->kind == MG_YMAP)
      mg_yerr_key(list->item[ei - 1], "length", err, errsz, "%s", rest + 2);
    else
      mg_yerr(map, "geometry", err, errsz, "%s", msg);
    goto fail;
  }
  mg_geom_free(g);
  *out = sp;
  return 0;
oom:
  mg_yerr(map, "geometry", err, errsz, "out of memory");
fail:
  mg_geom_spec_free(sp);
  return -1;
}

mgGeomSpec* mg_geom_spec_load(const char* path, char* err, size_t errsz) {
  mgYDoc* doc = mg_ydoc_load(path, err, errsz);
  if (!doc) return NULL;
  mgGeomSpec* sp = NULL;
  static const char* const keys[] = {"geometry", NULL};
  mgYNode* gn = NULL;
  if (!doc->root || doc->root->kind != MG_YMAP)
    mg_yerr(doc->root, "geometry", err, errsz, "expected a map with key 'geometry'");
  else if (!mg_ymap_check_keys(doc->root, keys, "track file", err, errsz) &&
           !(gn = mg_ymap_get(doc->root, "geometry")))
    mg_yerr(doc->root, "geometry", err, errsz, "missing 'geometry' section");
  if (gn) {
    mgScope sc = {NULL, NULL, NULL, NULL}; /* a track file has no parameters */
    if (mg_expr_create(&sc.ex) != MG_OK)
      mg_yerr(gn, "geometry", err, errsz, "out of memory");
    else
      mg_geom_spec_parse(gn, &sc, &sp, err, errsz);
    mg_expr_free(sc.ex);
  }
  mg_ydoc_free(doc);
  return sp;
}

mgGeometry* mg_geom_load(const char* path, char* err, size_t errsz) {
  mgGeomSpec* sp = mg_geom_spec_load(path, err, errsz);
  if (!sp) return NULL;
  char msg[512];
  mgGeometry* g = mg_geom_create(sp, msg, sizeof(msg));
  if (!g) snprintf(err, errsz, "%s: geometry: %s", path, msg);
  mg_geom_spec_free(sp);
  return g;
}
