/* mg_spec_load: the model file (and its includes) -> mgSpec.
 *
 * Order within a file: parameters; (main file only) track, scenario,
 * vehicles, control_centre, solver; includes; bodies; connections; magnets;
 * contacts; propulsion; resistances. So an element may refer to bodies (and
 * magnets) of its own file and of the files it includes. */
#define _XOPEN_SOURCE 700 /* realpath */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parse/spec_internal.h"
#include "maglev/spec.h"
#include "maglev/status.h"

static const char* const top_keys[] = {"parameters",  "include",     "bodies",      "connections",
                                       "magnets",     "contacts",    "vehicles",    "track",
                                       "scenario",    "solver",      "description", "propulsion",
                                       "resistances", "control_centre", "comfort_points",
                                       "disturbances", NULL};
static const char* const include_keys[] = {"file",   "prefix",  "offset", "parameters",
                                           "repeat", "vehicle", NULL};

static char* xstrdup(const char* s) {
  size_t n = strlen(s) + 1;
  char* d = malloc(n);
  if (d) memcpy(d, s, n);
  return d;
}

/* add a parameter to spec->param_name/value; its index in *slot (-1: an
 * entry of that name came first and wins) */
static int add_param(mgLoad* L, const char* name, double value, int* slot) {
  mgSpec* s = L->spec;
  *slot = -1;
  if (mg_load_name_find(L, MG_LN_PARAM, name) >= 0) return 0; /* first definition wins */
  if (s->nparam == L->cap_param) {
    int cap = L->cap_param ? 2 * L->cap_param : 16;
    char** nn = realloc(s->param_name, (size_t)cap * sizeof(char*));
    if (!nn) return -1;
    s->param_name = nn;
    double* nv = realloc(s->param_value, (size_t)cap * sizeof(double));
    if (!nv) return -1;
    s->param_value = nv;
    L->cap_param = cap;
  }
  char* d = xstrdup(name);
  if (!d) return -1;
  if (mg_load_name_add(L, MG_LN_PARAM, name, s->nparam, NULL)) {
    free(d);
    return -1;
  }
  s->param_name[s->nparam] = d;
  s->param_value[s->nparam] = value;
  *slot = s->nparam++;
  return 0;
}

/* the main file's sections that the included files do not have */
static int load_main_sections(mgLoad* L, mgYNode* root) {
  mgSpec* s = L->spec;
  if (mg_load_track(L, mg_ymap_get(root, "track"))) return -1;
  mgYNode* sc = mg_ymap_get(root, "scenario");
  if (!sc && mg_ymap_find(root, "include") >= 0)
    return mg_yerr(root, "scenario", L->err, MG_LOAD_ERRSZ,
                   "required key missing in model file (an included file's scenario is not "
                   "used; to run a file with its scenario and solver, write extends: FILE)");
  if (!sc)
    return mg_yerr(root, "scenario", L->err, MG_LOAD_ERRSZ, "required key missing in model file");
  mgSpecVehicle def;
  memset(&def, 0, sizeof(def));
  def.direction = 1;
  snprintf(def.name, MG_NAME_MAX, "vehicle");
  L->defveh_w = &def;
  int rc = mg_load_scenario(L, sc, &def);
  if (!rc) {
    L->defveh = &def;
    rc = mg_load_list(L, mg_ymap_get(root, "vehicles"), "vehicles", mg_load_vehicle);
    L->defveh = NULL;
  }
  if (!rc && s->nvehicle == 0) {
    /* the default vehicle takes over def's profile arrays */
    s->vehicle = calloc(1, sizeof(*s->vehicle));
    if (!s->vehicle) {
      rc = mg_yerr(root, "vehicles", L->err, MG_LOAD_ERRSZ, "out of memory");
    } else {
      def.loc = mg_load_loc(L, sc);
      s->vehicle[0] = def;
      s->nvehicle = 1;
      L->cap_vehicle = 1;
      def.profile_t = def.profile_v = NULL;
      mg_bind_copy_defveh(L, 0);
    }
  }
  mg_bind_drop_defveh(L);
  L->defveh_w = NULL;
  free(def.profile_t);
  free(def.profile_v);
  if (rc) return -1;
  if (mg_load_control_centre(L, mg_ymap_get(root, "control_centre"))) return -1;
  return mg_load_solver(L, mg_ymap_get(root, "solver"));
}

/* load one model file; incnode: the include entry's file node (NULL: main) */
static int load_file(mgLoad* L, const char* path, const mgParamOverride* ov, int nov,
                     const mgYNode* incnode) {
  mgSpec* s = L->spec;
  char* canon = realpath(path, NULL);
  if (incnode) {
    if (!canon) return mg_yerr(incnode, "file", L->err, MG_LOAD_ERRSZ, "cannot open '%s'", path);
    for (int i = 0; i <= L->depth; i++)
      if (L->stack[i] && strcmp(L->stack[i], canon) == 0) {
        char msg[700];
        size_t o = (size_t)snprintf(msg, sizeof(msg), "include cycle: ");
        for (int j = i; j <= L->depth && o < sizeof(msg); j++)
          o += (size_t)snprintf(msg + o, sizeof(msg) - o, "%s -> ", L->stack_name[j]);
        if (o < sizeof(msg)) snprintf(msg + o, sizeof(msg) - o, "%s", path);
        free(canon);
        return mg_yerr(incnode, "file", L->err, MG_LOAD_ERRSZ, "%s", msg);
      }
    if (L->depth + 1 > MG_INCLUDE_DEPTH_MAX) {
      free(canon);
      return mg_yerr(incnode, "file", L->err, MG_LOAD_ERRSZ, "includes nested deeper than %d",
                     MG_INCLUDE_DEPTH_MAX);
    }
  }
  mgYDoc* doc = mg_ydoc_load_at(path, incnode, "file", L->err, MG_LOAD_ERRSZ);
  if (!doc) {
    free(canon);
    return -1;
  }
  const char* fname = mg_load_arena_str(s, path);
  int depth = incnode ? L->depth + 1 : 0;
  const char* oldfile = L->file;
  int oldmain = L->main, olddepth = L->depth;
  mgParamTable* oldpar = L->par;
  int* oldgid = L->par_gid;
  int oldnpar = L->npar_file, oldinst = L->inst;
  int* gid = NULL;
  mgExtends ext;
  memset(&ext, 0, sizeof(ext));
  int pend0 = mg_bind_npending(L);
  mgParamTable par;
  memset(&par, 0, sizeof(par));
  int rc = -1;
  if (!fname) {
    mg_yerr(NULL, path, L->err, MG_LOAD_ERRSZ, "out of memory");
    goto done;
  }
  L->file = fname;
  L->main = incnode == NULL;
  L->depth = depth;
  L->stack[depth] = canon;
  L->stack_name[depth] = fname;
  mgYNode* root = doc->root->kind == MG_YMAP ? mg_load_extends(L, doc, canon, &ext) : doc->root;
  if (!root) goto done;
  if (root->kind != MG_YMAP) {
    mg_yerr(root, "model", L->err, MG_LOAD_ERRSZ, "the model file must be a YAML map");
    goto done;
  }
  if (mg_load_keys(L, root, top_keys, "model file")) goto done;
  if (mg_load_params(L, mg_ymap_get(root, "parameters"), ov, nov, &par, &gid)) goto done;
  L->par = &par;
  L->par_gid = gid;
  L->npar_file = par.n;
  /* parameters of included files are recorded as PREFIX.name (without the
   * predefined g) */
  int own_g = mg_ymap_find(mg_ymap_get(root, "parameters"), "g") >= 0;
  char qual[MG_NAME_MAX];
  mg_load_qualifier(L->main ? "" : L->prefix, qual, sizeof(qual));
  for (int i = 0; i < par.n; i++) {
    char nm[2 * MG_NAME_MAX + 8];
    if (!L->main && !own_g && strcmp(par.name[i], "g") == 0) continue;
    snprintf(nm, sizeof(nm), "%s%s%s", qual, qual[0] ? "." : "", par.name[i]);
    int slot;
    if (add_param(L, nm, par.value[i], &slot)) {
      mg_yerr(NULL, "parameters", L->err, MG_LOAD_ERRSZ, "out of memory");
      goto done;
    }
    if (L->bind) L->bind->p[gid[i]].slot = slot;
  }
  if (L->main && load_main_sections(L, root)) goto done;
  if (mg_load_list(L, mg_ymap_get(root, "include"), "include", mg_load_include) ||
      mg_load_list(L, mg_ymap_get(root, "bodies"), "bodies", mg_load_body) ||
      mg_load_list(L, mg_ymap_get(root, "connections"), "connections", mg_load_connection) ||
      mg_load_list(L, mg_ymap_get(root, "magnets"), "magnets", mg_load_magnet) ||
      mg_load_list(L, mg_ymap_get(root, "contacts"), "contacts", mg_load_contact) ||
      mg_load_list(L, mg_ymap_get(root, "propulsion"), "propulsion", mg_load_propulsion) ||
      mg_load_list(L, mg_ymap_get(root, "resistances"), "resistances", mg_load_resistance) ||
      mg_load_list(L, mg_ymap_get(root, "comfort_points"), "comfort_points", mg_load_comfort) ||
      mg_load_list(L, mg_ymap_get(root, "disturbances"), "disturbances", mg_load_disturbance))
    goto done;
  rc = 0;
done:
  L->stack[depth] = NULL;
  L->file = oldfile;
  L->main = oldmain;
  L->depth = olddepth;
  L->par = oldpar;
  L->par_gid = oldgid;
  L->npar_file = oldnpar;
  L->inst = oldinst;
  if (!rc) mg_bind_file_end(L, pend0); /* before its nodes go */
  mg_param_free(&par);
  free(gid);
  free(canon);
  mg_load_extends_free(&ext);
  mg_ydoc_free(doc);
  return rc;
}

int mg_load_include(mgLoad* L, mgYNode* e, int index) {
  (void)index;
  char file[1024], pre[MG_NAME_MAX] = "";
  double off[3] = {0, 0, 0};
  const mgYNode* fn = e;
  mgParamOverride* ov = NULL;
  int nov = 0, rc = -1, incveh = L->inc_vehicle;
  if (e->kind == MG_YSCALAR) {
    snprintf(file, sizeof(file), "%s", e->str);
  } else {
    const char* f;
    if (mg_load_keys(L, e, include_keys, "include") ||
        mg_load_str(L, e, "file", 1, "include", &fn, &f) ||
        mg_load_subst(L, fn, "file", f, file, sizeof(file)))
      return -1;
    const mgYNode* pn;
    const char* p;
    if (mg_load_str(L, e, "prefix", 0, "include", &pn, &p)) return -1;
    if (p && p[0]) {
      /* validated as a name (a prefix is the start of one) */
      if (mg_load_name_node(L, pn, "prefix", 0, pre)) return -1;
    }
    if (mg_load_vec3(L, e, "offset", NULL, 0, "include", off)) return -1;
    /* vehicle of the included bodies (e.g. the cars of a train) */
    mgYNode* vn = mg_ymap_get(e, "vehicle");
    if (vn) {
      char vname[MG_NAME_MAX];
      if (mg_load_name_node(L, vn, "vehicle", 0, vname)) return -1;
      int k = -1;
      for (int i = 0; i < L->spec->nvehicle; i++)
        if (strcmp(L->spec->vehicle[i].name, vname) == 0) k = i;
      if (k < 0) return mg_yerr(vn, "vehicle", L->err, MG_LOAD_ERRSZ, "unknown vehicle '%s'", vname);
      incveh = k;
    }
    mgYNode* pm = mg_ymap_get(e, "parameters");
    if (pm) {
      if (mg_load_want_map(L, pm, "parameters")) return -1;
      ov = calloc((size_t)pm->n + 1, sizeof(*ov));
      if (!ov) return mg_yerr(pm, "parameters", L->err, MG_LOAD_ERRSZ, "out of memory");
      for (int i = 0; i < pm->n; i++) {
        pm->used[i] = 1;
        if (mg_load_scalar(L, pm->item[i], pm->key[i], &ov[i].value)) goto done;
        ov[i].pend = mg_bind_pending(L, pm->item[i]);
        ov[i].name = pm->key[i];
        ov[i].has_value = 1;
        ov[i].file = pm->item[i]->file;
        ov[i].line = pm->key_line[i];
        ov[i].col = pm->key_col[i];
        nov++;
      }
    }
  }
  if (!file[0]) {
    rc = mg_yerr(fn, "file", L->err, MG_LOAD_ERRSZ, "empty file name");
    goto done;
  }
  /* path relative to the file of the include entry */
  char path[2048];
  const char* from = fn->file ? fn->file : L->file;
  const char* slash = strrchr(from, '/');
  if (file[0] == '/' || !slash)
    snprintf(path, sizeof(path), "%s", file);
  else
    snprintf(path, sizeof(path), "%.*s/%s", (int)(slash - from), from, file);
  char oldpre[MG_NAME_MAX];
  double oldoff[3];
  memcpy(oldpre, L->prefix, sizeof(oldpre));
  memcpy(oldoff, L->offset, sizeof(oldoff));
  if (strlen(L->prefix) + strlen(pre) > MG_NAME_MAX - 1) {
    rc = mg_yerr(fn, "prefix", L->err, MG_LOAD_ERRSZ, "prefix '%s%s' too long", L->prefix, pre);
    goto done;
  }
  strcat(L->prefix, pre);
  for (int i = 0; i < 3; i++) L->offset[i] += off[i];
  /* the cumulative offset in aux slots, bound when it depends on parameters */
  int oldslot = L->off_slot, slot = mg_bind_aux(L, L->offset, 3);
  const mgYNode* on = e->kind == MG_YMAP ? mg_ymap_get(e, "offset") : NULL;
  for (int i = 0; i < 3 && slot >= 0; i++) {
    mgBindDest d = {MG_BR_AUX, MG_BK_ADD, 0, slot + i, oldslot + i, -1, 0, 0, 0};
    mg_bind_at(L, on ? on->item[i] : NULL, "0", "offset", e, &d);
  }
  if (slot >= 0) L->off_slot = slot;
  int oldveh = L->inc_vehicle, oldgrp = L->inc_group;
  L->inc_vehicle = incveh;
  if (L->inc_group < 0) {
    /* a top-level include instance is a group (a car of a consist) */
    mgSpec* sp = L->spec;
    char (*gn)[MG_NAME_MAX] = realloc(sp->group_name, (size_t)(sp->ngroup + 1) * sizeof(*gn));
    if (!gn) {
      rc = mg_yerr(fn, "include", L->err, MG_LOAD_ERRSZ, "out of memory");
      goto done;
    }
    sp->group_name = gn;
    snprintf(gn[sp->ngroup], MG_NAME_MAX, "%s", L->prefix);
    size_t gl = strlen(gn[sp->ngroup]);
    if (gl > 0 && gn[sp->ngroup][gl - 1] == '.') gn[sp->ngroup][gl - 1] = 0;
    if (!gn[sp->ngroup][0]) snprintf(gn[sp->ngroup], MG_NAME_MAX, "group%d", sp->ngroup + 1);
    L->inc_group = sp->ngroup++;
  }
  rc = load_file(L, path, ov, nov, fn);
  L->off_slot = oldslot;
  L->inc_vehicle = oldveh;
  L->inc_group = oldgrp;
  memcpy(L->prefix, oldpre, sizeof(oldpre));
  memcpy(L->offset, oldoff, sizeof(oldoff));
done:
  free(ov);
  return rc;
}

/* "name=value" overrides of --set */
static int parse_sets(mgLoad* L, int nset, const char* const* set, mgParamOverride* ov,
                      char** buf) {
  for (int i = 0; i < nset; i++) {
    const char* eq = set[i] ? strchr(set[i], '=') : NULL;
    if (!eq) {
      snprintf(L->err, MG_LOAD_ERRSZ, "--set: expected name=value (got '%s')",
               set[i] ? set[i] : "(null)");
      return -1;
    }
    char* b = xstrdup(set[i]);
    if (!b) {
      snprintf(L->err, MG_LOAD_ERRSZ, "--set: out of memory");
      return -1;
    }
    buf[i] = b;
    char* e = b + (eq - set[i]);
    *e = 0;
    char* name = b;
    while (*name == ' ' || *name == '\t') name++;
    for (char* t = e - 1; t >= name && (*t == ' ' || *t == '\t'); t--) *t = 0;
    char* val = e + 1;
    while (*val == ' ' || *val == '\t') val++;
    if (!name[0] || !val[0]) {
      snprintf(L->err, MG_LOAD_ERRSZ, "--set: expected name=value (got '%s')", set[i]);
      return -1;
    }
    ov[i].name = name;
    ov[i].text = val;
    ov[i].pend = -1;
  }
  return 0;
}

/* every --set must have set a parameter somewhere */
static int check_sets(mgLoad* L) {
  for (int i = 0; i < L->ngset; i++) {
    if (L->gset[i].nmatch > 0) continue;
    char msg[MG_LOAD_ERRSZ - 16];
    mg_bind_resolve_msg(L->bind, L->gset[i].name, 1, msg, sizeof(msg));
    snprintf(L->err, MG_LOAD_ERRSZ, "--set: %s", msg);
    return -1;
  }
  return 0;
}

mgSpec* mg_spec_load(const char* path, int nset, const char* const* set, char* err, size_t errsz) {
  char ebuf[MG_LOAD_ERRSZ];
  ebuf[0] = 0;
  mgLoad L;
  memset(&L, 0, sizeof(L));
  L.err = ebuf;
  L.inc_vehicle = -1;
  L.inc_group = -1;
  mgSpec* spec = calloc(1, sizeof(*spec));
  mgParamOverride* ov = nset > 0 ? calloc((size_t)nset, sizeof(*ov)) : NULL;
  char** buf = nset > 0 ? calloc((size_t)nset, sizeof(char*)) : NULL;
  int rc = -1;
  if (mg_expr_create(&L.ex) != MG_OK || !spec || (nset > 0 && (!ov || !buf))) {
    snprintf(ebuf, sizeof(ebuf), "%s: out of memory", path ? path : "model");
  } else if (!path) {
    snprintf(ebuf, sizeof(ebuf), "model: no file given");
  } else if ((spec->file = xstrdup(path)) == NULL) {
    snprintf(ebuf, sizeof(ebuf), "%s: out of memory", path);
  } else if (mg_bind_begin(&L)) {
    snprintf(ebuf, sizeof(ebuf), "%s: out of memory", path);
  } else {
    L.spec = spec;
    L.gset = ov;
    L.ngset = nset < 0 ? 0 : nset;
    if (parse_sets(&L, L.ngset, set, ov, buf) == 0) rc = load_file(&L, path, NULL, 0, NULL);
    if (!rc) rc = check_sets(&L);
    if (!rc && mg_bind_end(&L)) {
      snprintf(ebuf, sizeof(ebuf), "%s: out of memory", path);
      rc = -1;
    }
  }
  mg_bind_abort(&L);
  mg_load_names_free(&L);
  for (int i = 0; buf && i < nset; i++) free(buf[i]);
  free(buf);
  free(ov);
  mg_expr_free(L.ex);
  if (rc) {
    if (err && errsz) snprintf(err, errsz, "%s", ebuf);
    mg_spec_free(spec);
    return NULL;
  }
  if (err && errsz) err[0] = 0;
  return spec;
}
