/* The scene of a model: vehicles and their reference motion, guideway lines,
 * include groups, parameters, options and output patterns. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "compile/compile_internal.h"
#include "maglev/limits.h"

/* the run budget of the scenario (limits.h): rows and fixed steps, in
 * floating point (an inf or 1e300 never reaches an integer) */
static int budget(const mgSpec* s, char* err, size_t errsz) {
  const mgSpecScenario* sc = &s->scenario;
  const mgSpecSolver* so = &s->solver;
  if (!(sc->duration > 0) || !isfinite(sc->duration))
    return mg_cerr(err, errsz, &sc->loc, "duration", "must be a finite number > 0 (got %g)",
                   sc->duration);
  if (!(sc->rate > 0) || !isfinite(sc->rate))
    return mg_cerr(err, errsz, &sc->loc, "rate", "must be a finite number > 0 (got %g)", sc->rate);
  double rows = sc->duration * sc->rate + 1;
  if (!(rows <= (double)MG_LIMIT_ROWS))
    return mg_cerr(err, errsz, &sc->loc, "rate",
                   "%g s at %g Hz gives %.4g output rows, exceeding the limit of %ld "
                   "(MG_LIMIT_ROWS)",
                   sc->duration, sc->rate, rows, MG_LIMIT_ROWS);
  int fixed = so->method == MG_METHOD_RK4 ||
              (s->track.structure && so->coupling == MG_COUPLING_PARTITIONED);
  if (fixed) {
    double steps = sc->duration / so->dt;
    if (!(so->dt > 0) || !(steps <= (double)MG_LIMIT_FIXED_STEPS))
      return mg_cerr(err, errsz, so->loc.file ? &so->loc : &sc->loc, "dt",
                     "%g s at a fixed step of %g s gives %.4g steps, exceeding the limit of %ld "
                     "(MG_LIMIT_FIXED_STEPS)",
                     sc->duration, so->dt, steps, MG_LIMIT_FIXED_STEPS);
  }
  return 0;
}

int mg_compile_scene(const mgSpec* s, mgModel* m, char* err, size_t errsz) {
  const mgSpecScenario* sc = &s->scenario;
  mgModelOptions* o = &m->opt;
  if (budget(s, err, errsz)) return -1;
  o->duration = sc->duration;
  o->rate = sc->rate;
  o->gravity = sc->gravity;
  o->stop_kinetic = sc->stop_kinetic;
  o->stop_min_time = sc->stop_min_time;
  o->comfort_settle = sc->comfort_settle;
  o->comfort_window = sc->comfort_window > 0 ? sc->comfort_window : 1;
  o->start_equilibrium = sc->start_equilibrium;
  o->settle_time = sc->settle_time;
  o->stop_on_touchdown = sc->stop_on_touchdown != 0;
  o->format = sc->format;
  o->solver = s->solver;
  memset(&o->solver.loc, 0, sizeof(o->solver.loc));
  o->structure_origin = s->track.structure_origin;
  o->newmark_gamma = s->track.newmark_gamma;
  o->newmark_beta = s->track.newmark_beta;
  o->newmark_allow_unstable = s->track.newmark_allow_unstable;
  int np = 0;
  for (int v = 0; v < s->nvehicle; v++) {
    const mgSpecVehicle* vh = &s->vehicle[v];
    memcpy(m->veh_name[v], vh->name, MG_NAME_MAX);
    m->veh_line[v] = vh->line;
    m->veh_dir[v] = vh->direction < 0 ? -1 : 1;
    m->veh_speed_mode[v] = vh->speed_mode;
    m->veh_speed[v] = vh->speed;
    m->veh_x0[v] = vh->x0;
    m->veh_prof0[v] = np;
    m->veh_nprof[v] = vh->speed_mode == MG_SPEED_PROFILE ? vh->nprofile : 0;
    for (int k = 0; k < m->veh_nprof[v]; k++, np++) {
      m->prof_t[np] = vh->profile_t[k];
      m->prof_v[np] = vh->profile_v[k];
    }
  }
  for (int l = 0; l < s->track.nline; l++) {
    memcpy(m->line_name[l], s->track.line[l].name, MG_NAME_MAX);
    m->line_y[l] = s->track.line[l].y;
    m->line_z[l] = s->track.line[l].z;
    m->line_st[l] = -1;
  }
  for (int g = 0; g < s->ngroup; g++) memcpy(m->group_name[g], s->group_name[g], MG_NAME_MAX);
  for (int p = 0; p < s->nparam; p++) {
    snprintf(m->param_name[p], MG_NAME_MAX, "%s", s->param_name[p]);
    m->param_value[p] = s->param_value[p];
  }
  for (int k = 0; k < sc->nchannel; k++) {
    if (strlen(sc->channel[k]) >= MG_PATTERN_MAX)
      return mg_cerr(err, errsz, &sc->loc, "output", "pattern '%.40s...' longer than %d characters",
                     sc->channel[k], MG_PATTERN_MAX - 1);
    snprintf(m->pattern[k], MG_PATTERN_MAX, "%s", sc->channel[k]);
  }
  return 0;
}
