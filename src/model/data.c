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
  free(d);
}
