/* Main-file sections `scenario:`, `vehicles:` (with `speed:`) and
 * `solver:` (`track:` is in spec_load_track.c). */
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/recorder.h"
#include "parse/spec_internal.h"

/* the vehicle index of veh for bindings (-1: the scenario's default) */
static int veh_index(const mgLoad* L, const mgSpecVehicle* veh) {
  return veh == L->defveh_w ? -1 : (int)(veh - L->spec->vehicle);
}

/* ---- speed */

static const char* const speed_keys[] = {"mode", "v", "v_kmh", "profile", "v0", "v0_kmh", NULL};
static const char* const speed_modes[] = {"zero", "constant", "profile", "free", NULL};

static int load_profile(mgLoad* L, mgYNode* pn, mgSpecVehicle* veh) {
  if (mg_load_want_seq(L, pn, "profile")) return -1;
  if (pn->n < 2)
    return mg_yerr(pn, "profile", L->err, MG_LOAD_ERRSZ, "needs at least 2 points [t, v] (got %d)",
                   pn->n);
  free(veh->profile_t);
  free(veh->profile_v);
  veh->profile_t = malloc((size_t)pn->n * sizeof(double));
  veh->profile_v = malloc((size_t)pn->n * sizeof(double));
  if (!veh->profile_t || !veh->profile_v)
    return mg_yerr(pn, "profile", L->err, MG_LOAD_ERRSZ, "out of memory");
  veh->nprofile = pn->n;
  for (int i = 0; i < pn->n; i++) {
    const mgYNode* it = pn->item[i];
    if (it->kind != MG_YSEQ || it->n != 2)
      return mg_yerr(it, "profile", L->err, MG_LOAD_ERRSZ, "expected a pair [t, v]");
    if (mg_load_scalar(L, it->item[0], "profile", &veh->profile_t[i]) ||
        mg_load_scalar(L, it->item[1], "profile", &veh->profile_v[i]))
      return -1;
    /* speeds are bound; times (an ordered list) shape the profile */
    mgBindDest d = {MG_BR_PROFV, MG_BK_PLAIN, veh_index(L, veh), i, -1, -1, 0, 0, 0};
    mg_bind_at(L, it->item[1], NULL, "profile", it, &d);
    if (i > 0 && !(veh->profile_t[i] > veh->profile_t[i - 1]))
      return mg_yerr(it->item[0], "profile", L->err, MG_LOAD_ERRSZ,
                     "time must be strictly increasing (t = %g after t = %g)", veh->profile_t[i],
                     veh->profile_t[i - 1]);
  }
  return 0;
}

int mg_load_speed(mgLoad* L, mgYNode* node, mgSpecVehicle* veh) {
  if (node->kind == MG_YSCALAR) {
    veh->speed_mode = MG_SPEED_CONSTANT;
    if (mg_load_scalar(L, node, "speed", &veh->speed)) return -1;
    return mg_bind_auto(L, node, "speed", &veh->speed, 0, 0);
  }
  if (mg_load_want_map(L, node, "speed") || mg_load_keys(L, node, speed_keys, "speed")) return -1;
  int hv = mg_ymap_find(node, "v") >= 0, hk = mg_ymap_find(node, "v_kmh") >= 0;
  int hp = mg_ymap_find(node, "profile") >= 0;
  if (hv && hk)
    return mg_yerr_key(node, "v_kmh", L->err, MG_LOAD_ERRSZ, "give either v or v_kmh, not both");
  int def = hp ? MG_SPEED_PROFILE : (hv || hk) ? MG_SPEED_CONSTANT : MG_SPEED_ZERO;
  if (mg_load_enum(L, node, "mode", speed_modes, def, &veh->speed_mode)) return -1;
  veh->speed = 0;
  if (hv && mg_load_num(L, node, "v", 0, 0, "speed", &veh->speed)) return -1;
  if (hk) {
    if (mg_load_num(L, node, "v_kmh", 0, 0, "speed", &veh->speed)) return -1;
    veh->speed /= 3.6;
    mgBindDest d;
    if (!mg_bind_addr(L, &veh->speed, &d)) {
      d.kind = MG_BK_KMH;
      mg_bind_at(L, mg_ymap_get(node, "v_kmh"), NULL, "v_kmh", node, &d);
    }
  }
  if (veh->speed_mode == MG_SPEED_CONSTANT && !hv && !hk)
    return mg_yerr(node, "v", L->err, MG_LOAD_ERRSZ,
                   "required key missing in speed (mode constant)");
  if (veh->speed_mode == MG_SPEED_PROFILE && !hp)
    return mg_yerr(node, "profile", L->err, MG_LOAD_ERRSZ,
                   "required key missing in speed (mode profile)");
  if (hp && load_profile(L, mg_ymap_get(node, "profile"), veh)) return -1;
  /* free: the initial speed (longitudinal.h) */
  int h0 = mg_ymap_find(node, "v0") >= 0, h0k = mg_ymap_find(node, "v0_kmh") >= 0;
  if ((h0 || h0k) && veh->speed_mode != MG_SPEED_FREE)
    return mg_yerr_key(node, h0 ? "v0" : "v0_kmh", L->err, MG_LOAD_ERRSZ,
                       "the initial speed belongs to mode free (use v for mode constant)");
  if (veh->speed_mode == MG_SPEED_FREE) {
    if (hv || hk || hp)
      return mg_yerr_key(node, hp ? "profile" : hv ? "v" : "v_kmh", L->err, MG_LOAD_ERRSZ,
                         "mode free takes its initial speed as v0 (or v0_kmh)");
    if (h0 && h0k)
      return mg_yerr_key(node, "v0_kmh", L->err, MG_LOAD_ERRSZ, "give either v0 or v0_kmh, not both");
    if (mg_load_num(L, node, "v0", 0, MG_LD_NONNEG, "speed", &veh->speed)) return -1;
    if (h0k) {
      if (mg_load_num(L, node, "v0_kmh", 0, MG_LD_NONNEG, "speed", &veh->speed)) return -1;
      veh->speed /= 3.6;
    }
  }
  return 0;
}

/* ---- scenario */

static const char* const scenario_keys[] = {"duration",      "rate",   "gravity",
                                            "speed",         "x0",     "stop_kinetic_energy",
                                            "stop_min_time", "output", "format", "comfort",
                                            "start",         "settle_time", "stop_on_touchdown",
                                            NULL};
static const char* const comfort_opt_keys[] = {"settle", "window", NULL};
static const char* const start_names[] = {"nominal", "equilibrium", NULL};

int mg_load_scenario(mgLoad* L, mgYNode* node, mgSpecVehicle* defveh) {
  mgSpecScenario* sc = &L->spec->scenario;
  if (mg_load_want_map(L, node, "scenario") || mg_load_keys(L, node, scenario_keys, "scenario"))
    return -1;
  int gi = mg_param_find(L->par, "g");
  double g = gi >= 0 ? L->par->value[gi] : 9.81;
  sc->loc = mg_load_loc(L, node);
  if (mg_load_num(L, node, "duration", 0, MG_LD_REQUIRED | MG_LD_POSITIVE, "scenario",
                  &sc->duration) ||
      mg_load_num(L, node, "rate", 1000, MG_LD_POSITIVE, "scenario", &sc->rate) ||
      mg_load_num(L, node, "gravity", g, 0, "scenario", &sc->gravity) ||
      mg_load_num(L, node, "stop_kinetic_energy", 0, MG_LD_NONNEG, "scenario", &sc->stop_kinetic) ||
      mg_load_num(L, node, "stop_min_time", 0, MG_LD_NONNEG, "scenario", &sc->stop_min_time) ||
      mg_load_num(L, node, "x0", 0, 0, "scenario", &defveh->x0) ||
      mg_load_bool(L, node, "stop_on_touchdown", 0, &sc->stop_on_touchdown))
    return -1;
  if (mg_ymap_find(node, "gravity") < 0) { /* the default follows the parameter g */
    mgBindDest d = {MG_BR_SPEC, MG_BK_PLAIN, 0, (int)offsetof(mgSpec, scenario.gravity), -1, -1,
                    0,          0,           0};
    mg_bind_param_value(L, "g", "gravity", node, &d);
  }
  mgYNode* sp = mg_ymap_get(node, "speed");
  if (sp && mg_load_speed(L, sp, defveh)) return -1;
  /* comfort: {settle, window} of the comfort-point indices */
  mgYNode* co = mg_ymap_get(node, "comfort");
  sc->comfort_settle = 0;
  sc->comfort_window = 1;
  if (co && (mg_load_want_map(L, co, "comfort") ||
             mg_load_keys(L, co, comfort_opt_keys, "scenario.comfort") ||
             mg_load_num(L, co, "settle", 0, MG_LD_NONNEG, "scenario.comfort", &sc->comfort_settle) ||
             mg_load_num(L, co, "window", 1, MG_LD_POSITIVE, "scenario.comfort", &sc->comfort_window)))
    return -1;
  if (mg_load_enum(L, node, "start", start_names, 0, &sc->start_equilibrium) ||
      mg_load_num(L, node, "settle_time", 0, MG_LD_NONNEG, "scenario", &sc->settle_time))
    return -1;
  mgYNode* out = mg_ymap_get(node, "output");
  if (out) {
    int n = out->kind == MG_YSCALAR ? 1 : out->kind == MG_YSEQ ? out->n : -1;
    if (n < 0)
      return mg_yerr(out, "output", L->err, MG_LOAD_ERRSZ, "expected a list of channel patterns");
    sc->channel = calloc((size_t)(n ? n : 1), sizeof(char*));
    sc->channel_loc = calloc((size_t)(n ? n : 1), sizeof(mgSrcLoc));
    if (!sc->channel || !sc->channel_loc)
      return mg_yerr(out, "output", L->err, MG_LOAD_ERRSZ, "out of memory");
    for (int i = 0; i < n; i++) {
      const mgYNode* it = out->kind == MG_YSCALAR ? out : out->item[i];
      if (it->kind != MG_YSCALAR || !it->str[0])
        return mg_yerr(it, "output", L->err, MG_LOAD_ERRSZ, "expected a channel pattern");
      size_t len = strlen(it->str) + 1;
      sc->channel[i] = malloc(len);
      if (!sc->channel[i]) return mg_yerr(it, "output", L->err, MG_LOAD_ERRSZ, "out of memory");
      memcpy(sc->channel[i], it->str, len);
      sc->channel_loc[i] = mg_load_loc(L, it);
      sc->nchannel++;
    }
  }
  /* format: csv | hdf5 | mat, or a list of them */
  mgYNode* fmt = mg_ymap_get(node, "format");
  if (fmt) {
    int n = fmt->kind == MG_YSCALAR ? 1 : fmt->kind == MG_YSEQ ? fmt->n : -1;
    if (n < 1)
      return mg_yerr(fmt, "format", L->err, MG_LOAD_ERRSZ, "expected csv, hdf5, mat or a list of them");
    for (int i = 0; i < n; i++) {
      const mgYNode* it = fmt->kind == MG_YSCALAR ? fmt : fmt->item[i];
      unsigned f = 0;
      char msg[256];
      if (it->kind != MG_YSCALAR || mg_format_parse(it->str, &f, msg, sizeof(msg)))
        return mg_yerr(it, "format", L->err, MG_LOAD_ERRSZ, "%s",
                       it->kind == MG_YSCALAR ? msg : "expected csv, hdf5 or mat");
      sc->format |= f;
    }
  }
  return 0;
}

/* ---- vehicles */

static const char* const vehicle_keys[] = {"name", "line",   "direction", "speed",
                                           "x0",   "repeat", NULL};

/* copy speed settings (profile arrays duplicated) */
static int copy_speed(mgSpecVehicle* d, const mgSpecVehicle* s) {
  d->speed_mode = s->speed_mode;
  d->speed = s->speed;
  d->x0 = s->x0;
  d->nprofile = 0;
  if (s->nprofile > 0) {
    d->profile_t = malloc((size_t)s->nprofile * sizeof(double));
    d->profile_v = malloc((size_t)s->nprofile * sizeof(double));
    if (!d->profile_t || !d->profile_v) return -1;
    memcpy(d->profile_t, s->profile_t, (size_t)s->nprofile * sizeof(double));
    memcpy(d->profile_v, s->profile_v, (size_t)s->nprofile * sizeof(double));
    d->nprofile = s->nprofile;
  }
  return 0;
}

int mg_load_vehicle(mgLoad* L, mgYNode* m, int index) {
  mgSpec* s = L->spec;
  char name[MG_NAME_MAX] = "", ctx[128];
  mgYNode* nn = mg_ymap_get(m, "name");
  if (nn && mg_load_name_node(L, nn, "name", 0, name)) return -1;
  mg_load_context(ctx, sizeof(ctx), "vehicle", name, index);
  if (mg_load_keys(L, m, vehicle_keys, ctx)) return -1;
  if (!nn) return mg_yerr(m, "name", L->err, MG_LOAD_ERRSZ, "required key missing in %s", ctx);
  if (mg_load_name_find(L, MG_LN_VEHICLE, name) >= 0)
    return mg_yerr(nn, "name", L->err, MG_LOAD_ERRSZ, "duplicate vehicle name '%s'", name);
  mgSpecVehicle* v = mg_load_grow((void**)&s->vehicle, &L->cap_vehicle, s->nvehicle, sizeof(*v));
  if (!v) return mg_yerr(m, "name", L->err, MG_LOAD_ERRSZ, "out of memory");
  if (mg_load_name_add(L, MG_LN_VEHICLE, name, s->nvehicle, nn)) return -1;
  s->nvehicle++;
  memcpy(v->name, name, sizeof(name));
  v->loc = mg_load_loc(L, m);
  if (copy_speed(v, L->defveh)) return mg_yerr(m, "speed", L->err, MG_LOAD_ERRSZ, "out of memory");
  mg_bind_copy_defveh(L, s->nvehicle - 1);
  double dir;
  if (mg_load_line_ref(L, m, "line", &v->line) ||
      mg_load_num(L, m, "direction", 1, MG_LD_INTEGER, ctx, &dir) ||
      mg_load_num(L, m, "x0", v->x0, 0, ctx, &v->x0))
    return -1;
  if (dir != 1 && dir != -1)
    return mg_yerr(mg_ymap_get(m, "direction"), "direction", L->err, MG_LOAD_ERRSZ,
                   "must be 1 or -1 (got %g)", dir);
  v->direction = (int)dir;
  mgYNode* sp = mg_ymap_get(m, "speed");
  if (sp) {
    mg_bind_unbind_speed(L, s->nvehicle - 1);
    free(v->profile_t);
    free(v->profile_v);
    v->profile_t = v->profile_v = NULL;
    v->nprofile = 0;
    if (mg_load_speed(L, sp, v)) return -1;
  }
  return 0;
}

/* ---- solver */

static const char* const solver_keys[] = {"method",     "linear_solver", "rtol",
                                          "atol",       "max_step",      "init_step",
                                          "max_steps",  "coupling",      "vehicle_integrator",
                                          "dt",         "coupling_tol",  "coupling_maxit",
                                          "relaxation", "omega",         "on_noconverge",
                                          "erk_order",  NULL};
static const char* const methods[] = {"bdf", "adams", "rk4", "erk", "auto", "exp", "rk2", "rk3", NULL};
static const char* const linsols[] = {"dense", "band", NULL};
static const char* const couplings[] = {"monolithic", "partitioned", NULL};
static const char* const vehints[] = {"cvode", "pim", NULL};
static const char* const relaxations[] = {"none", "fixed", "aitken", NULL};
static const char* const noconverge[] = {"stop", "warn", NULL};

/* defaults (also without a `solver:` section) */
#define SOLVER_DT 1e-3           /* s, partitioned time step */
#define SOLVER_COUPLING_TOL 1e-8 /* m */
#define SOLVER_COUPLING_MAXIT 20
#define SOLVER_OMEGA 1.0

int mg_load_solver(mgLoad* L, mgYNode* node) {
  mgSpecSolver* so = &L->spec->solver;
  so->method = MG_METHOD_BDF;
  so->linsol = MG_LINSOL_DENSE;
  so->rtol = 1e-6;
  so->atol = 1e-9;
  so->max_step = 0;
  so->init_step = 0;
  so->max_steps = 100000;
  so->coupling = MG_COUPLING_MONOLITHIC;
  so->vehicle_integrator = MG_VEHINT_CVODE;
  so->dt = SOLVER_DT;
  so->coupling_tol = SOLVER_COUPLING_TOL;
  so->coupling_maxit = SOLVER_COUPLING_MAXIT;
  so->relaxation = MG_RELAX_AITKEN;
  so->omega = SOLVER_OMEGA;
  so->coupling_warn = 0;
  so->loc = mg_load_loc(L, node);
  if (!node) return 0;
  double ms, mi;
  if (mg_load_want_map(L, node, "solver") || mg_load_keys(L, node, solver_keys, "solver") ||
      mg_load_enum(L, node, "method", methods, MG_METHOD_BDF, &so->method) ||
      mg_load_enum(L, node, "linear_solver", linsols, MG_LINSOL_DENSE, &so->linsol) ||
      mg_load_num(L, node, "rtol", 1e-6, MG_LD_POSITIVE, "solver", &so->rtol) ||
      mg_load_num(L, node, "atol", 1e-9, MG_LD_POSITIVE, "solver", &so->atol) ||
      mg_load_num(L, node, "max_step", 0, MG_LD_NONNEG, "solver", &so->max_step) ||
      mg_load_num(L, node, "init_step", 0, MG_LD_NONNEG, "solver", &so->init_step) ||
      mg_load_num(L, node, "max_steps", 100000, MG_LD_POSITIVE | MG_LD_INTEGER, "solver", &ms))
    return -1;
  so->max_steps = (long)ms;
  double eo;
  if (mg_load_num(L, node, "erk_order", 0, MG_LD_POSITIVE | MG_LD_INTEGER, "solver", &eo))
    return -1;
  if (eo != 0 && eo != 5 && eo != 6 && eo != 8)
    return mg_yerr(mg_ymap_get(node, "erk_order"), "erk_order", L->err, MG_LOAD_ERRSZ,
                   "must be 5, 6 or 8 (got %g)", eo);
  so->erk_order = (int)eo;
  /* vehicle-guideway coupling */
  if (mg_load_enum(L, node, "coupling", couplings, MG_COUPLING_MONOLITHIC, &so->coupling) ||
      mg_load_enum(L, node, "vehicle_integrator", vehints, MG_VEHINT_CVODE,
                   &so->vehicle_integrator) ||
      mg_load_num(L, node, "dt", SOLVER_DT, MG_LD_POSITIVE, "solver", &so->dt) ||
      mg_load_num(L, node, "coupling_tol", SOLVER_COUPLING_TOL, MG_LD_POSITIVE, "solver",
                  &so->coupling_tol) ||
      mg_load_num(L, node, "coupling_maxit", SOLVER_COUPLING_MAXIT, MG_LD_POSITIVE | MG_LD_INTEGER,
                  "solver", &mi) ||
      mg_load_enum(L, node, "relaxation", relaxations, MG_RELAX_AITKEN, &so->relaxation) ||
      mg_load_num(L, node, "omega", SOLVER_OMEGA, 0, "solver", &so->omega) ||
      mg_load_enum(L, node, "on_noconverge", noconverge, 0, &so->coupling_warn))
    return -1;
  so->coupling_maxit = (int)mi;
  if (!(so->omega > 0 && so->omega <= 1))
    return mg_yerr(mg_ymap_get(node, "omega"), "omega", L->err, MG_LOAD_ERRSZ,
                   "must be in (0, 1] (got %g)", so->omega);
  return mg_bind_flag(L, &so->omega, MG_BF_OMEGA);
}
