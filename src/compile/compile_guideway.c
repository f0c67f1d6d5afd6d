/* The guideway of a model: the structure (compiled first, its size is part
 * of the layout), the structure lines of the model lines, the monolithic
 * structure mass factor, the irregularities of every line, the rails and
 * vehicle data of every magnet point, and the designed alignment. */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "compile/compile_internal.h"
#include "maglev/irregularity.h"
#include "maglev/status.h"
#include "maglev/structure.h"
#include "maglev/track_geometry.h"

int mg_compile_structure(const mgSpec* s, mgStructure** st, char* err, size_t errsz) {
  const mgSpecTrack* tr = &s->track;
  *st = NULL;
  if (!tr->structure) return 0;
  char e[768];
  e[0] = 0;
  int rc = mg_struct_compile(tr->structure, st, e, sizeof(e));
  if (rc != MG_OK) {
    if (!e[0]) snprintf(e, sizeof(e), "%s", mg_strerror(rc)); /* never an empty message */
    if (tr->structure_loc.file)
      snprintf(err, errsz, "%s:%d:%d: structure: %s", tr->structure_loc.file,
               tr->structure_loc.line, tr->structure_loc.col, e);
    else
      snprintf(err, errsz, "structure: %s", e);
    return -1;
  }
  if (mg_struct_is_ring(*st))
    for (int v = 0; v < s->nvehicle; v++)
      if (s->vehicle[v].direction < 0) {
        snprintf(err, errsz,
                 "structure: ring: vehicle '%s' runs against the chainage; a ring of "
                 "recycled spans needs every vehicle running forward",
                 s->vehicle[v].name);
        return -1;
      }
  return 0;
}

/* structure lines of the model lines; the monolithic mass factor */
static int structure_lines(const mgSpec* s, mgModel* m, char* err, size_t errsz) {
  const mgSpecTrack* tr = &s->track;
  int nl = tr->nline;
  for (int l = 0; l < nl; l++) {
    int k = mg_struct_line_find(m->st, tr->line[l].name);
    if (k < 0 && nl == 1 && mg_struct_nline(m->st) == 1) k = 0;
    if (k < 0) {
      const mgSrcLoc* lc = &tr->line[l].loc;
      snprintf(err, errsz, "%s:%d:%d: lines: line '%s' is not a line of the structure",
               lc->file ? lc->file : s->file, lc->line, lc->col, tr->line[l].name);
      return -1;
    }
    m->line_st[l] = k;
  }
  if (m->z.nstband > 0) {
    mgBandSystem sys;
    mg_struct_system(m->st, &sys);
    memcpy(m->st_mchol, sys.M, (size_t)m->z.nstband * sizeof(double));
    int info = LAPACKE_dpbtrf(LAPACK_COL_MAJOR, 'U', sys.n, sys.kd, m->st_mchol, sys.ldab);
    if (info) {
      snprintf(err, errsz, "structure: mass matrix not positive definite (%d)", info);
      return -1;
    }
  }
  return 0;
}

/* the alignment compiled from its description (owned by the model); every
 * vehicle must start on it */
static int alignment(const mgSpec* s, mgModel* m, char* err, size_t errsz) {
  if (!s->track.geometry) return 0;
  char msg[512];
  m->geom = mg_geom_create(s->track.geometry, msg, sizeof(msg));
  if (!m->geom) {
    const mgSrcLoc* lc = &s->track.geometry_loc;
    snprintf(err, errsz, "%s:%d:%d: geometry: %s",
             lc->file ? lc->file : (s->file ? s->file : "model"), lc->line, lc->col, msg);
    return -1;
  }
  double s0, s1;
  mg_geom_range(m->geom, &s0, &s1);
  for (int v = 0; v < s->nvehicle; v++) {
    const mgSpecVehicle* vh = &s->vehicle[v];
    if (vh->x0 < s0 - 1e-9 || vh->x0 > s1 + 1e-9) {
      const mgSrcLoc* lc = s->track.geometry_loc.file ? &s->track.geometry_loc : &vh->loc;
      snprintf(err, errsz,
               "%s:%d:%d: geometry: vehicle '%s' starts at chainage %g, outside the "
               "alignment [%g, %g]",
               lc->file ? lc->file : (s->file ? s->file : "model"), lc->line, lc->col, vh->name,
               vh->x0, s0, s1);
      return -1;
    }
  }
  return 0;
}

int mg_compile_guideway(const mgSpec* s, mgModel* m, char* err, size_t errsz) {
  const mgSpecTrack* tr = &s->track;
  if (m->st && structure_lines(s, m, err, errsz)) return -1;
  for (int l = 0; l < tr->nline; l++) {
    if (!tr->line[l].irr) continue;
    char e[768];
    if (mg_irr_rails_create(tr->line[l].irr, &m->irr[l], e, sizeof(e))) {
      const mgSrcLoc* lc = &tr->line[l].loc;
      snprintf(err, errsz, "%s:%d:%d: irregularities: %s", lc->file ? lc->file : s->file,
               lc->line, lc->col, e);
      return -1;
    }
  }
  /* per magnet point: vehicle, nominal x in the vehicle frame, rails */
  for (int p = 0; p < m->z.nmagpt; p++) {
    const mgSpecMagnet* mg = &s->mag[m->pt_mag[p]];
    const mgSpecBody* bd = &s->body[mg->body];
    int vi = bd->vehicle;
    int dir = s->vehicle[vi].direction < 0 ? -1 : 1;
    m->pt_vehicle[p] = vi;
    m->pt_x[p] = bd->pos[0] + m->pt_body[3 * p];
    double yv = bd->pos[1] + m->pt_body[3 * p + 1];
    int left = mg->rail == MG_RAIL_LEFT || (mg->rail == MG_RAIL_AUTO && dir * yv >= 0);
    m->pt_lev[p] = left ? MG_IRR_LEV_LEFT : MG_IRR_LEV_RIGHT;
    m->pt_gui[p] = left ? MG_IRR_GUI_LEFT : MG_IRR_GUI_RIGHT;
  }
  return alignment(s, m, err, errsz);
}
