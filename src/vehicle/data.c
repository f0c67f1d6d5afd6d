/* Run-time data of a model: one buffer laid out from MG_DATA_FIELDS, before
 * any time loop; the warning counters. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/data.h"
#include "maglev/structure.h"

#define MG_FIELD_ALIGN 64

static size_t align_up(size_t n) {
  return (n + MG_FIELD_ALIGN - 1) & ~(size_t)(MG_FIELD_ALIGN - 1);
}

mgData* mg_data_create(const mgModel* m) {
  mgData* d = calloc(1, sizeof(*d));
  if (!d) return NULL;
  const mgModelSizes z = m->z;
  size_t total = 0;
#define MG_SIZE(type, name, count, doc) total += align_up(sizeof(type) * (size_t)(count));
  MG_DATA_FIELDS(MG_SIZE)
#undef MG_SIZE
  d->buffer = aligned_alloc(MG_FIELD_ALIGN, total ? total : MG_FIELD_ALIGN);
  if (!d->buffer) {
    free(d);
    return NULL;
  }
  char* p = d->buffer;
#define MG_PLACE(type, name, count, doc) \
  d->name = (type*)(void*)p;             \
  p += align_up(sizeof(type) * (size_t)(count));
  MG_DATA_FIELDS(MG_PLACE)
#undef MG_PLACE
  memset(d->buffer, 0, total);
  /* per-data magnet workspaces; every point of a unit reaches its unit's */
  size_t nw = m->z.nmag > 0 ? (size_t)m->z.nmag : 1;
  d->mag_work = calloc(nw, sizeof(void*));
  d->mag_work_free = calloc(nw, sizeof(*d->mag_work_free));
  if (!d->mag_work || !d->mag_work_free) {
    mg_data_free(d);
    return NULL;
  }
  d->nmag_work = m->z.nmag;
  for (int u = 0; u < m->z.nmag; u++) {
    const mgMagnetUnit* mu = &m->mag_unit[u];
    if (!mu->type->work_create) continue;
    if (mu->type->work_create(mu, &d->mag_work[u]) != 0) {
      mg_data_free(d);
      return NULL;
    }
    d->mag_work_free[u] = mu->type->work_free;
    for (int i = 0; i < mu->npoint; i++) d->kin[m->mag_pt0[u] + i].work = d->mag_work[u];
  }
  mg_data_reset(m, d);
  return d;
}

void mg_data_reset(const mgModel* m, mgData* d) {
  d->t = 0;
  d->kinetic = 0;
  d->st_valid = 0;
  d->bad_state = d->bad_point = -1;
  for (int w = 0; w < MG_NWARN; w++) {
    memset(&d->warning[w], 0, sizeof(d->warning[w]));
    d->warning[w].last_index = -1;
  }
  memcpy(d->x, m->x0, (size_t)m->z.nx * sizeof(double));
  for (int p = 0; p < m->z.nmagpt; p++) d->pt_rcache[7 * p] = NAN; /* no chainage cached */
  for (int p = 0; p < m->z.nmagpt; p++) d->pt_loc[p].state = 0;
  /* sampled controllers start afresh (as in a new mgData) */
  if (m->z.ndisc) memset(d->disc, 0, (size_t)m->z.ndisc * sizeof(double));
  d->inputs_on = 0;
  d->static_guideway = 0;
  memset(d->ext_f, 0, 6 * (size_t)m->z.nbody * sizeof(double));
  memset(d->gap_ref, 0, (size_t)m->z.nmagpt * sizeof(double));
}

void mg_data_free(mgData* d) {
  if (!d) return;
  for (int u = 0; d->mag_work && u < d->nmag_work; u++)
    if (d->mag_work[u] && d->mag_work_free && d->mag_work_free[u])
      d->mag_work_free[u](d->mag_work[u]);
  free(d->mag_work);
  free(d->mag_work_free);
  free(d->buffer);
  free(d);
}

static const char* const warn_key[MG_NWARN] = {
#define MG_WARNING_KEY(name, key, text) key,
    MG_WARNING_LIST(MG_WARNING_KEY)
#undef MG_WARNING_KEY
};
static const char* const warn_text[MG_NWARN] = {
#define MG_WARNING_TEXT(name, key, text) text,
    MG_WARNING_LIST(MG_WARNING_TEXT)
#undef MG_WARNING_TEXT
};

const char* mg_warning_key(int w) { return w >= 0 && w < MG_NWARN ? warn_key[w] : "unknown"; }
const char* mg_warning_text(int w) { return w >= 0 && w < MG_NWARN ? warn_text[w] : "unknown"; }

void mg_warning(mgData* d, int w, double t, int index, double value) {
  if (w < 0 || w >= MG_NWARN) return;
  mgWarningStat* s = &d->warning[w];
  if (s->number == 0) s->first_t = t;
  s->number++;
  s->last_t = t;
  s->last_index = index;
  s->last_value = value;
}

const char* mg_warning_element(const mgModel* m, int w, int index) {
  if (w == MG_WARN_GAP_CLOSED && index >= 0 && index < m->z.nmagpt) return m->pt_name[index];
  if (w == MG_WARN_COUPLING && m->st) return mg_struct_name(m->st);
  return "";
}
