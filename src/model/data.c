/* Run-time data of a model: all arrays allocated here, before any time loop. */
#include <stdlib.h>
#include <string.h>

#include "maglev/model.h"
#include "model/model_internal.h"

void mg_solver_free(void* solver); /* solver/cvode_driver.c */

static void* zalloc(size_t n, size_t size) { return calloc(n ? n : 1, size); }

mgData* mg_data_create(const mgModel* m) {
  mgData* d = calloc(1, sizeof(*d));
  if (!d) return NULL;
  const mgSpec* s = m->spec;
  d->x = zalloc((size_t)m->nx, sizeof(double));
  d->xdot = zalloc((size_t)m->nx, sizeof(double));
  d->Q = zalloc((size_t)m->ndof, sizeof(double));
  d->qacc = zalloc((size_t)m->ndof, sizeof(double));
  d->body_u = zalloc((size_t)m->nbody * 6, sizeof(double));
  d->body_v = zalloc((size_t)m->nbody * 6, sizeof(double));
  d->body_a = zalloc((size_t)m->nbody * 6, sizeof(double));
  d->kin = zalloc((size_t)m->nmagpt, sizeof(mgMagnetKin));
  d->fa = zalloc((size_t)m->nmagpt, sizeof(double));
  d->fl = zalloc((size_t)m->nmagpt, sizeof(double));
  d->mag_chan = zalloc((size_t)m->nmagch, sizeof(double));
  d->contact_N = zalloc((size_t)m->ncpt, sizeof(double));
  d->conn_f = zalloc((size_t)s->nconn * 3, sizeof(double));
  d->conn_d = zalloc((size_t)s->nconn * 3, sizeof(double));
  size_t nsd = (size_t)m->nsd, np = (size_t)m->nmagpt, nv = (size_t)s->nvehicle;
  d->st_acc = zalloc(nsd, sizeof(double));
  d->st_f = zalloc(nsd, sizeof(double));
  d->st_tmp = zalloc(nsd, sizeof(double));
  d->pt_s = zalloc(np, sizeof(double));
  d->pt_w = zalloc(6 * np, sizeof(double));
  d->pt_irr = zalloc(np, sizeof(double));
  d->pt_dirr = zalloc(np, sizeof(double));
  d->pt_beam = zalloc(np, sizeof(double));
  d->veh_s = zalloc(nv, sizeof(double));
  d->veh_v = zalloc(nv, sizeof(double));
  d->veh_a = zalloc(nv, sizeof(double));
  if (!d->st_acc || !d->st_f || !d->st_tmp || !d->pt_s || !d->pt_w || !d->pt_irr || !d->pt_dirr ||
      !d->pt_beam || !d->veh_s || !d->veh_v || !d->veh_a) {
    mg_data_free(d);
    return NULL;
  }
  if (!d->x || !d->xdot || !d->Q || !d->qacc || !d->body_u || !d->body_v || !d->body_a ||
      !d->kin || !d->fa || !d->fl || !d->mag_chan || !d->contact_N || !d->conn_f || !d->conn_d) {
    mg_data_free(d);
    return NULL;
  }
  memcpy(d->x, m->x0, (size_t)m->nx * sizeof(double));
  return d;
}

void mg_data_free(mgData* d) {
  if (!d) return;
  mg_solver_free(d->solver);
  free(d->x);
  free(d->xdot);
  free(d->Q);
  free(d->qacc);
  free(d->body_u);
  free(d->body_v);
  free(d->body_a);
  free(d->kin);
  free(d->fa);
  free(d->fl);
  free(d->mag_chan);
  free(d->contact_N);
  free(d->conn_f);
  free(d->conn_d);
  free(d->st_acc);
  free(d->st_f);
  free(d->st_tmp);
  free(d->pt_s);
  free(d->pt_w);
  free(d->pt_irr);
  free(d->pt_dirr);
  free(d->pt_beam);
  free(d->veh_s);
  free(d->veh_v);
  free(d->veh_a);
  free(d);
}
