/* mg_compile: spec -> a self-contained mgModel in one buffer (model.h). The
 * sizes come first (bodies, elements, magnet and controller states, the
 * structure), then the buffer is laid out from MG_MODEL_FIELDS and each
 * section fills its arrays; nothing keeps a pointer into the spec. */
#include <fnmatch.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "compile/compile_internal.h"
#include "maglev/irregularity.h"
#include "maglev/model.h"
#include "maglev/structure.h"
#include "maglev/track_geometry.h"

/* fields start on cache lines */
#define MG_FIELD_ALIGN 64

static size_t align_up(size_t n) {
  return (n + MG_FIELD_ALIGN - 1) & ~(size_t)(MG_FIELD_ALIGN - 1);
}

/* one buffer for all array fields of m (sizes in m->z) */
static int layout(mgModel* m) {
  const mgModelSizes z = m->z;
  size_t total = 0;
#define MG_SIZE(type, name, count, doc) total += align_up(sizeof(type) * (size_t)(count));
  MG_MODEL_FIELDS(MG_SIZE)
#undef MG_SIZE
  m->buffer = aligned_alloc(MG_FIELD_ALIGN, total ? total : MG_FIELD_ALIGN);
  if (!m->buffer) return -1;
  memset(m->buffer, 0, total);
  char* p = m->buffer;
#define MG_PLACE(type, name, count, doc) \
  m->name = (type*)(void*)p;             \
  p += align_up(sizeof(type) * (size_t)(count));
  MG_MODEL_FIELDS(MG_PLACE)
#undef MG_PLACE
  return 0;
}

mgModel* mg_compile(const mgSpec* s, char* err, size_t errsz) {
  if (err && errsz) err[0] = 0;
  if (!s) {
    snprintf(err, errsz, "no spec");
    return NULL;
  }
  mgModel* m = calloc(1, sizeof(*m));
  if (!m) {
    snprintf(err, errsz, "out of memory");
    return NULL;
  }
  m->st_x = -1;
  m->lon_x = -1;
  snprintf(m->file, sizeof(m->file), "%s", s->file ? s->file : "");
  int nlonx = 0;
  if (mg_compile_sizes(s, &m->z, err, errsz) || mg_compile_magnet_sizes(s, &m->z, err, errsz) ||
      mg_compile_longitudinal_sizes(s, &m->z, &nlonx, err, errsz) ||
      mg_compile_structure(s, &m->st, err, errsz))
    goto fail;
  if (m->st) {
    m->z.nsd = mg_struct_ndof(m->st);
    if (s->solver.coupling == MG_COUPLING_MONOLITHIC) {
      mgBandSystem sys;
      mg_struct_system(m->st, &sys);
      m->z.nstband = sys.ldab * sys.n;
      m->st_x = m->z.nx;
      m->z.nx += 2 * m->z.nsd;
    }
  }
  if (nlonx) { /* longitudinal states last */
    m->lon_x = m->z.nx;
    m->z.nx += nlonx;
    m->z.nlonx = nlonx;
  }
  if (layout(m)) {
    snprintf(err, errsz, "out of memory");
    goto fail;
  }
  if (mg_compile_scene(s, m, err, errsz) || mg_compile_bodies(s, m, err, errsz) ||
      mg_compile_elements(s, m, err, errsz) || mg_compile_magnets(s, m, err, errsz) ||
      mg_compile_guideway(s, m, err, errsz) || mg_compile_longitudinal(s, m, err, errsz) ||
      mg_compile_layout(s, m, err, errsz) || mg_compile_channels(m, err, errsz) ||
      mg_compile_check_patterns(s, m, err, errsz))
    goto fail;
  return m;
fail:
  mg_model_free(m);
  return NULL;
}

mgModel* mg_model_load(const char* path, int nset, const char* const* set, char* err,
                       size_t errsz) {
  mgSpec* s = mg_spec_load(path, nset, set, err, errsz);
  if (!s) return NULL;
  mgModel* m = mg_compile(s, err, errsz);
  mg_spec_free(s);
  return m;
}

void mg_model_free(mgModel* m) {
  if (!m) return;
  if (m->buffer) {
    for (int l = 0; l < m->z.nline; l++) mg_irr_rails_free(&m->irr[l]);
    for (int u = 0; u < m->z.nmag; u++) mg_controller_unit_release(&m->mag_ctrl[u]);
  }
  mg_struct_free(m->st);
  mg_geom_free((mgGeometry*)m->geom);
  free(m->chan);
  free(m->buffer);
  free(m);
}

double mg_model_total_mass(const mgModel* m) {
  double t = 0;
  for (int b = 0; b < m->z.nbody; b++) t += m->body_mass[b];
  return t;
}

/* index of `name` in n fixed-size names of `stride` bytes from base, or -1 */
static int find_in(const char* base, size_t stride, int n, const char* name) {
  for (int i = 0; i < n; i++)
    if (strcmp(base + (size_t)i * stride, name) == 0) return i;
  return -1;
}
#define find_name(arr, n, name) find_in((const char*)(arr), sizeof(*(arr)), (n), (name))
#define find_chan_name(arr, n, name) find_in((const char*)(arr), sizeof(*(arr)), (n), (name))

int mg_name2id(const mgModel* m, int kind, const char* name) {
  if (!m || !name) return -1;
  switch (kind) {
    case MG_OBJ_BODY: return find_name(m->body_name, m->z.nbody, name);
    case MG_OBJ_CONNECTION: return find_name(m->conn_name, m->z.nconn, name);
    case MG_OBJ_CONTACT: return find_name(m->contact_name, m->z.ncontact, name);
    case MG_OBJ_MAGNET: return find_name(m->mag_name, m->z.nmag, name);
    case MG_OBJ_POINT: return find_chan_name(m->pt_name, m->z.nmagpt, name);
    case MG_OBJ_VEHICLE: return find_name(m->veh_name, m->z.nvehicle, name);
    case MG_OBJ_LINE: return find_name(m->line_name, m->z.nline, name);
    case MG_OBJ_PARAM: return find_name(m->param_name, m->z.nparam, name);
    case MG_OBJ_STATE: return find_chan_name(m->state_name, m->z.nx, name);
    case MG_OBJ_CHANNEL: return mg_channel_find(m, name);
    case MG_OBJ_COMFORT: return find_name(m->cft_name, m->z.ncomfort, name);
    default: return -1;
  }
}

int mg_channel_find(const mgModel* m, const char* name) {
  if (!m || !name) return -1;
  for (int k = 0; k < m->nchan; k++)
    if (strcmp(m->chan[k].name, name) == 0) return k;
  return -1;
}

int mg_channels_select(const mgModel* m, int npat, const char* const* pat, int* sel) {
  int n = 0;
  for (int k = 0; k < m->nchan; k++) {
    int ok = npat == 0;
    for (int i = 0; i < npat && !ok; i++) ok = fnmatch(pat[i], m->chan[k].name, 0) == 0;
    if (ok) sel[n++] = k;
  }
  return n;
}

