/* State layout of a compiled model: element point maps, magnet and sensor
 * states, the initial state vector and state names. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/model.h"
#include "guideway/guideway_runtime.h"
#include "maglev/structure.h"
#include "model/model_internal.h"

int mg_model_layout(mgModel* m, char* err, size_t errsz) {
  const mgSpec* s = m->spec;
  int ndof = m->ndof;

  /* connections: maps of both attachment points (track side: none) */
  m->conn_map = calloc((size_t)(s->nconn ? 2 * s->nconn : 1), sizeof(mgPointMap));
  if (!m->conn_map) goto oom;
  for (int c = 0; c < s->nconn; c++) {
    const mgSpecConnection* cn = &s->conn[c];
    mg_point_map_make(m, cn->body1, cn->p1, &m->conn_map[2 * c]);
    mg_point_map_make(m, cn->body2, cn->p2, &m->conn_map[2 * c + 1]);
  }

  /* magnet units and points */
  int nmag = s->nmag, npt = 0, nz = 0, nch = 0, nsens = 0;
  for (int u = 0; u < nmag; u++) npt += s->mag[u].npoint;
  m->nmag = nmag;
  m->nmagpt = npt;
  size_t nm1 = (size_t)(nmag ? nmag : 1), np1 = (size_t)(npt ? npt : 1);
  m->mag_pt0 = malloc(nm1 * sizeof(int));
  m->mag_z = malloc(nm1 * sizeof(int));
  m->mag_nz = malloc(nm1 * sizeof(int));
  m->mag_ch0 = malloc(nm1 * sizeof(int));
  m->pt_mag = malloc(np1 * sizeof(int));
  m->pt_map = calloc(np1, sizeof(mgPointMap));
  m->pt_body = calloc(np1 * 3, sizeof(double));
  m->pt_sensor = malloc(np1 * sizeof(int));
  if (!m->mag_pt0 || !m->mag_z || !m->mag_nz || !m->mag_ch0 || !m->pt_mag || !m->pt_map ||
      !m->pt_body || !m->pt_sensor)
    goto oom;
  int base = 2 * ndof, p = 0;
  for (int u = 0; u < nmag; u++) {
    const mgSpecMagnet* mg = &s->mag[u];
    m->mag_pt0[u] = p;
    m->mag_z[u] = base + nz;
    m->mag_nz[u] = mg->type->nstate ? mg->type->nstate(mg) : 0;
    nz += m->mag_nz[u];
    m->mag_ch0[u] = nch;
    nch += mg->type->nchannel;
    for (int i = 0; i < mg->npoint; i++, p++) {
      m->pt_mag[p] = u;
      memcpy(&m->pt_body[3 * p], &mg->point[3 * i], 3 * sizeof(double));
      mg_point_map_make(m, mg->body, &mg->point[3 * i], &m->pt_map[p]);
      m->pt_sensor[p] = mg->accel == MG_ACCEL_SENSOR ? nsens++ : -1;
    }
  }
  m->nmagch = nch;
  for (int k = 0; k < npt; k++)
    if (m->pt_sensor[k] >= 0) m->pt_sensor[k] = base + nz + 2 * m->pt_sensor[k];
  m->nx = base + nz + 2 * nsens;

  /* contact points */
  int ncpt = 0;
  for (int c = 0; c < s->ncontact; c++) ncpt += s->contact[c].npoint;
  m->ncpt = ncpt;
  m->cpt_contact = malloc((size_t)(ncpt ? ncpt : 1) * sizeof(int));
  m->cpt_map = calloc((size_t)(ncpt ? ncpt : 1), sizeof(mgPointMap));
  if (!m->cpt_contact || !m->cpt_map) goto oom;
  int k = 0;
  for (int c = 0; c < s->ncontact; c++)
    for (int i = 0; i < s->contact[c].npoint; i++, k++) {
      m->cpt_contact[k] = c;
      mg_point_map_make(m, s->contact[c].body, &s->contact[c].point[3 * i], &m->cpt_map[k]);
    }

  /* guideway; in the monolithic coupling the structure's displacements and
   * velocities join the state vector */
  if (mg_guideway_compile(m, err, errsz)) return -1;
  if (m->st && s->solver.coupling == MG_COUPLING_MONOLITHIC) {
    m->st_x = m->nx;
    m->nx += 2 * m->nsd;
  }

  /* initial state and state names */
  int nx = m->nx;
  m->x0 = calloc((size_t)(nx ? nx : 1), sizeof(double));
  m->state_name = calloc((size_t)(nx ? nx : 1), sizeof(*m->state_name));
  if (!m->x0 || !m->state_name) goto oom;
  for (int q = 0; q < ndof; q++) {
    const mgSpecBody* bd = &s->body[m->dof_body[q]];
    int a = m->dof_axis[q];
    m->x0[q] = bd->q0[a];
    m->x0[ndof + q] = bd->v0[a];
    snprintf(m->state_name[q], MG_CHAN_NAME_MAX, "%s.%s", bd->name, mg_dof_name(a));
    snprintf(m->state_name[ndof + q], MG_CHAN_NAME_MAX, "%s.v%s", bd->name, mg_dof_name(a));
  }
  for (int u = 0; u < nmag; u++) {
    const mgSpecMagnet* mg = &s->mag[u];
    if (mg->type->init) mg->type->init(mg, &m->x0[m->mag_z[u]]);
    for (int j = 0; j < m->mag_nz[u]; j++) {
      const char* sn = mg->type->state_name ? mg->type->state_name(mg, j) : "state";
      /* "unit.name" when the name is unique within the unit, else "unit.name<j>" */
      int dup = 0;
      for (int o = 0; o < m->mag_nz[u] && mg->type->state_name; o++)
        if (o != j && strcmp(mg->type->state_name(mg, o), sn) == 0) dup = 1;
      if (dup)
        snprintf(m->state_name[m->mag_z[u] + j], MG_CHAN_NAME_MAX, "%s.%s%d", mg->name, sn, j);
      else
        snprintf(m->state_name[m->mag_z[u] + j], MG_CHAN_NAME_MAX, "%s.%s", mg->name, sn);
    }
  }
  for (int q = 0; q < npt; q++) {
    if (m->pt_sensor[q] < 0) continue;
    const mgSpecMagnet* mg = &s->mag[m->pt_mag[q]];
    const char* pn = mg->point_name[q - m->mag_pt0[m->pt_mag[q]]];
    snprintf(m->state_name[m->pt_sensor[q]], MG_CHAN_NAME_MAX, "%s.sensor_x", pn);
    snprintf(m->state_name[m->pt_sensor[q] + 1], MG_CHAN_NAME_MAX, "%s.sensor_v", pn);
  }
  if (m->st_x >= 0) {
    const char* sn = s->track.structure->name[0] ? s->track.structure->name : "structure";
    for (int i = 0; i < m->nsd; i++) {
      snprintf(m->state_name[m->st_x + i], MG_CHAN_NAME_MAX, "%s.%s", sn,
               mg_struct_dof_name(m->st, i));
      snprintf(m->state_name[m->st_x + m->nsd + i], MG_CHAN_NAME_MAX, "%s.v_%s", sn,
               mg_struct_dof_name(m->st, i));
    }
  }
  for (int i = 0; i < nx; i++)
    if (!isfinite(m->x0[i])) {
      snprintf(err, errsz, "initial state %s is not finite", m->state_name[i]);
      return -1;
    }

  /* event functions: lower and upper gap bound per enabled magnet point */
  m->nroot = 0;
  for (int q = 0; q < npt; q++)
    if (s->mag[m->pt_mag[q]].enabled) m->nroot += 2;
  return 0;
oom:
  snprintf(err, errsz, "out of memory");
  return -1;
}
