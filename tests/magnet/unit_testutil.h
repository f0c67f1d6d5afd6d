/* Test helper: a magnet unit with its controller, driven through the type
 * objects exactly as the forward pass does (controller output, magnet coil
 * derivatives, controller state derivatives), with one combined parameter
 * list (the magnet's parameters, then the controller's) and one state vector
 * (the magnet's states, then the controller's). */
#ifndef MAGLEV_TESTS_UNIT_TESTUTIL_H
#define MAGLEV_TESTS_UNIT_TESTUTIL_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "maglev/control.h"
#include "maglev/magnet.h"

#define TU_MAXP (MG_MAGNET_PARAM_MAX + MG_CTRL_PARAM_MAX)
#define TU_MAXC 64

typedef struct TSpec {
  const mgMagnetType* type;
  const mgControllerType* ctrl; /* NULL: none */
  int npoint;
  double S0, F0;
  double param[TU_MAXP];        /* magnet parameters, then the controller's */
} TSpec;

/* defaults of both tables; ctrl NULL: the magnet type's default controller */
static inline void tu_init(TSpec* s, const mgMagnetType* t, const mgControllerType* ctrl,
                           int npoint, double S0, double F0) {
  memset(s, 0, sizeof(*s));
  s->type = t;
  s->ctrl = ctrl ? ctrl : (t->controller ? mg_controller_type_find(t->controller) : NULL);
  s->npoint = npoint;
  s->S0 = S0;
  s->F0 = F0;
  for (int k = 0; k < t->nparam; k++) s->param[k] = t->param[k].def;
  for (int k = 0; s->ctrl && k < s->ctrl->nparam; k++)
    s->param[t->nparam + k] = s->ctrl->param[k].def;
}

/* combined index of a parameter key, or -1 */
static inline int tu_p(const TSpec* s, const char* key) {
  int k = mg_magnet_param_index(s->type, key);
  if (k >= 0) return k;
  k = s->ctrl ? mg_controller_param_index(s->ctrl, key) : -1;
  return k >= 0 ? s->type->nparam + k : -1;
}

static inline int tu_nparam(const TSpec* s) {
  return s->type->nparam + (s->ctrl ? s->ctrl->nparam : 0);
}

static inline const mgMagnetParam* tu_param(const TSpec* s, int k) {
  return k < s->type->nparam ? &s->type->param[k] : &s->ctrl->param[k - s->type->nparam];
}

/* compile both units; 0 ok, else -1 with msg and the combined index in *bad */
static inline int tu_compile(const TSpec* s, mgMagnetUnit* mu, mgControllerUnit* mc, int* bad,
                             char* msg, size_t n) {
  memset(mc, 0, sizeof(*mc));
  if (mg_magnet_unit_init(mu, s->type, s->npoint, s->S0, s->F0, s->param, bad, msg, n)) return -1;
  if (!s->ctrl) return 0;
  int r = mg_controller_unit_init(mc, s->ctrl, &s->param[s->type->nparam], mu, bad, msg, n);
  if (r && *bad >= 0) *bad += s->type->nparam;
  mg_controller_unit_release(mc);
  return r;
}

static inline int tu_validate(const TSpec* s, int* bad, char* msg, size_t n) {
  mgMagnetUnit mu;
  mgControllerUnit mc;
  return tu_compile(s, &mu, &mc, bad, msg, n);
}

/* compiled units for evaluation (the test values must be valid). The last
 * compiled pair is kept (with the controller's instance data and the
 * magnet's per-data workspace, as mg_data_create would make it) and reused
 * while the spec is unchanged, released when another spec comes. */
typedef struct TuCache {
  int valid;
  TSpec spec;
  mgMagnetUnit mu;
  mgControllerUnit mc;
  void* work;
} TuCache;

static TuCache tu_cache;

static inline void tu_release(void) {
  if (!tu_cache.valid) return;
  mg_controller_unit_release(&tu_cache.mc);
  if (tu_cache.work && tu_cache.mu.type->work_free) tu_cache.mu.type->work_free(tu_cache.work);
  memset(&tu_cache, 0, sizeof(tu_cache));
}

static inline void tu_units(const TSpec* s, mgMagnetUnit* mu, mgControllerUnit* mc) {
  if (!tu_cache.valid || memcmp(s, &tu_cache.spec, sizeof(*s)) != 0) {
    tu_release();
    int bad;
    char msg[256];
    memset(&tu_cache.mc, 0, sizeof(tu_cache.mc));
    if (mg_magnet_unit_init(&tu_cache.mu, s->type, s->npoint, s->S0, s->F0, s->param, &bad, msg,
                            sizeof msg))
      printf("  (tu_units: %s)\n", msg);
    else if (s->ctrl && mg_controller_unit_init(&tu_cache.mc, s->ctrl, &s->param[s->type->nparam],
                                                &tu_cache.mu, &bad, msg, sizeof msg))
      printf("  (tu_units: %s)\n", msg);
    if (tu_cache.mu.type && tu_cache.mu.type->work_create &&
        tu_cache.mu.type->work_create(&tu_cache.mu, &tu_cache.work) != 0)
      printf("  (tu_units: work_create failed)\n");
    memcpy(&tu_cache.spec, s, sizeof(*s));
    tu_cache.valid = 1;
  }
  *mu = tu_cache.mu;
  *mc = tu_cache.mc;
}

/* kin with the cached unit's workspace (at most TU_MAXC points) */
static inline const mgMagnetKin* tu_kin(const mgMagnetUnit* mu, const mgMagnetKin* kin,
                                        mgMagnetKin* buf) {
  if (!tu_cache.work || mu->npoint > TU_MAXC) return kin;
  for (int i = 0; i < mu->npoint; i++) {
    buf[i] = kin[i];
    buf[i].work = tu_cache.work;
  }
  return buf;
}

static inline int tu_nzm(const mgMagnetUnit* mu) { return mu->type->nstate ? mu->type->nstate(mu) : 0; }
static inline int tu_nzc(const mgControllerUnit* mc, const mgMagnetUnit* mu) {
  return mc->type && mc->type->nstate ? mc->type->nstate(mc, mu) : 0;
}

static inline int tu_nstate(const TSpec* s) {
  mgMagnetUnit mu;
  mgControllerUnit mc;
  tu_units(s, &mu, &mc);
  return tu_nzm(&mu) + tu_nzc(&mc, &mu);
}

static inline const char* tu_state_name(const TSpec* s, int k) {
  mgMagnetUnit mu;
  mgControllerUnit mc;
  tu_units(s, &mu, &mc);
  int nm = tu_nzm(&mu);
  if (k < nm) return mu.type->state_name ? mu.type->state_name(&mu, k) : NULL;
  return mc.type && mc.type->state_name ? mc.type->state_name(&mc, &mu, k - nm) : NULL;
}

static inline void tu_initial(const TSpec* s, double* z) {
  mgMagnetUnit mu;
  mgControllerUnit mc;
  tu_units(s, &mu, &mc);
  if (mu.type->init) mu.type->init(&mu, z);
  if (mc.type && mc.type->init) mc.type->init(&mc, &mu, z + tu_nzm(&mu));
}

static inline int tu_force(const TSpec* s, double t, const mgMagnetKin* kin, const double* z,
                           double* fa, double* fl) {
  mgMagnetUnit mu;
  mgControllerUnit mc;
  tu_units(s, &mu, &mc);
  mgMagnetKin kb[TU_MAXC];
  return mu.type->force(&mu, t, tu_kin(&mu, kin, kb), z, fa, fl);
}

/* the unit's state derivatives as the forward pass computes them */
static inline int tu_deriv(const TSpec* s, double t, const mgMagnetKin* kin, const double* z,
                           double* zdot) {
  mgMagnetUnit mu;
  mgControllerUnit mc;
  tu_units(s, &mu, &mc);
  mgMagnetKin kb[TU_MAXC];
  kin = tu_kin(&mu, kin, kb);
  int nm = tu_nzm(&mu);
  double cur[TU_MAXC], u[TU_MAXC], rate[TU_MAXC];
  if (mu.ncoil && mu.type->current) mu.type->current(&mu, z, cur);
  mgControlInput in = {t, mu.npoint, kin, mu.ncoil, cur, NULL, 0, NULL};
  const double* zc = z + nm;
  int r = 0;
  double* re = mc.type && mc.type->has_rate_estimate ? rate : NULL;
  if (mc.type) r = mc.type->output(&mc, &mu, &in, zc, u, re, NULL);
  mgCoilDrive drive = {u, re};
  if (!r && mu.type->deriv) r = mu.type->deriv(&mu, t, kin, z, &drive, zdot);
  if (!r && mc.type && mc.type->deriv) r = mc.type->deriv(&mc, &mu, &in, zc, zdot + nm);
  return r;
}

static inline int tu_nchannel(const TSpec* s) {
  return s->type->nchannel + (s->ctrl ? s->ctrl->nchannel : 0);
}

static inline const mgMagnetChannel* tu_channel(const TSpec* s, int k) {
  return k < s->type->nchannel ? &s->type->channel[k] : &s->ctrl->channel[k - s->type->nchannel];
}

/* index of the channel with this suffix, or -1 */
static inline int tu_channel_find(const TSpec* s, const char* suffix) {
  for (int k = 0; k < tu_nchannel(s); k++)
    if (strcmp(tu_channel(s, k)->suffix, suffix) == 0) return k;
  return -1;
}

static inline void tu_channels(const TSpec* s, double t, const mgMagnetKin* kin, const double* z,
                               double* out) {
  mgMagnetUnit mu;
  mgControllerUnit mc;
  tu_units(s, &mu, &mc);
  mgMagnetKin kb[TU_MAXC];
  kin = tu_kin(&mu, kin, kb);
  int nm = tu_nzm(&mu);
  double cur[TU_MAXC];
  if (mu.ncoil && mu.type->current) mu.type->current(&mu, z, cur);
  mgControlInput in = {t, mu.npoint, kin, mu.ncoil, cur, NULL, 0, NULL};
  if (mu.type->nchannel && mu.type->channels) mu.type->channels(&mu, t, kin, z, out);
  if (mc.type && mc.type->channels) mc.type->channels(&mc, &mu, &in, z + nm, out + mu.type->nchannel);
}

#endif
