/* Recording the parameter bindings while a model file is loaded
 * (spec_bind.h). Every evaluation of a node that uses parameters or repeat
 * indices leaves a pending record (its text and uses, mg_bind_note, the
 * scope observer of mg_ynum); a loader that knows where the value went
 * claims it (mg_bind_at, mg_bind_auto). At the end, pending records that
 * nobody claimed mark their parameters as structural. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parse/spec_bind.h"
#include "parse/spec_internal.h"

typedef struct {
  const mgYNode* node; /* its node and key (alive while its file is loaded) */
  const char* key;
  int u0, nu;    /* uses in R->pu */
  int has_param; /* a PARAM use among them */
  int bind;      /* claimed by binding (-2: by a parameter), -1: not */
} Pend;

#define MG_BIND_PCACHE 512 /* interned strings by address (cleared with each file) */

typedef struct mgBindRec {
  Pend* pend;
  int npend, cappend;
  mgBindUse* pu; /* uses of the pending records */
  int npu, cappu;
  uint64_t* hkey; /* destination -> binding (open addressing, key 0 = empty) */
  int* hval;
  int hcap, hn;
  int* sh; /* interned strings: pool offsets by content hash (-1 = empty) */
  int shcap, shn;
  int* aux_bind; /* binding of each aux slot, -1 */
  int capab;
  mgBindUse* du; /* uses of the description being read */
  int ndu, capdu;
  int ord; /* next parameter evaluation order */
  int oom;
  const char* pc_ptr[MG_BIND_PCACHE]; /* address -> pool offset of interned strings */
  int pc_off[MG_BIND_PCACHE];
} mgBindRec;

/* ---- growth and hashing */

static int grow(void** arr, int* cap, int n, int more, size_t sz) {
  if (n + more <= *cap) return 0;
  int c = *cap ? *cap : 16;
  while (c < n + more) c *= 2;
  void* a = realloc(*arr, (size_t)c * sz);
  if (!a) return -1;
  *arr = a;
  *cap = c;
  return 0;
}

static uint64_t hash_str(const char* s) {
  uint64_t h = 1469598103934665603ull; /* FNV-1a */
  for (; *s; s++) h = (h ^ (unsigned char)*s) * 1099511628211ull;
  return h;
}

static uint64_t mix(uint64_t k) {
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdull;
  k ^= k >> 33;
  return k;
}

/* pool offset of s, interned; -1 when out of memory */
static int intern(mgLoad* L, const char* s) {
  mgBindRec* R = L->rec;
  mgSpecBind* B = L->bind;
  if (2 * (R->shn + 1) > R->shcap) {
    int cap = R->shcap ? 2 * R->shcap : 1024;
    int* n = malloc((size_t)cap * sizeof(int));
    if (!n) return R->oom = 1, -1;
    for (int i = 0; i < cap; i++) n[i] = -1;
    for (int i = 0; i < R->shcap; i++)
      if (R->sh[i] >= 0) {
        size_t j = hash_str(B->pool + R->sh[i]) & (size_t)(cap - 1);
        while (n[j] >= 0) j = (j + 1) & (size_t)(cap - 1);
        n[j] = R->sh[i];
      }
    free(R->sh);
    R->sh = n;
    R->shcap = cap;
  }
  size_t j = hash_str(s) & (size_t)(R->shcap - 1);
  while (R->sh[j] >= 0) {
    if (!strcmp(B->pool + R->sh[j], s)) return R->sh[j];
    j = (j + 1) & (size_t)(R->shcap - 1);
  }
  int off = mg_bind_str(B, s);
  if (off < 0) return R->oom = 1, -1;
  R->sh[j] = off;
  R->shn++;
  return off;
}

/* intern with the address cache (strings of the documents being loaded) */
static int intern_c(mgLoad* L, const char* s) {
  mgBindRec* R = L->rec;
  size_t h = (size_t)(((uintptr_t)s >> 3) * 0x9e3779b97f4a7c15ull >> 55) & (MG_BIND_PCACHE - 1);
  if (R->pc_ptr[h] == s) return R->pc_off[h];
  int off = intern(L, s);
  if (off >= 0) {
    R->pc_ptr[h] = s;
    R->pc_off[h] = off;
  }
  return off;
}

static uint64_t dest_key(int region, int index, int off) {
  return ((uint64_t)(region + 1) << 56) | ((uint64_t)(uint32_t)(index + 1) & 0xffffffu) << 32 |
         (uint32_t)off;
}

/* slot of a destination key in the map (empty slot if absent) */
static size_t map_slot(const mgBindRec* R, uint64_t k) {
  size_t j = mix(k) & (size_t)(R->hcap - 1);
  while (R->hkey[j] && R->hkey[j] != k) j = (j + 1) & (size_t)(R->hcap - 1);
  return j;
}

static int map_get(const mgBindRec* R, uint64_t k) {
  if (!R->hcap) return -1;
  size_t j = map_slot(R, k);
  return R->hkey[j] ? R->hval[j] : -1;
}

static int map_put(mgBindRec* R, uint64_t k, int v) {
  if (2 * (R->hn + 1) > R->hcap) {
    int cap = R->hcap ? 2 * R->hcap : 1024;
    uint64_t* nk = calloc((size_t)cap, sizeof(uint64_t));
    int* nv = malloc((size_t)cap * sizeof(int));
    if (!nk || !nv) {
      free(nk);
      free(nv);
      return R->oom = 1, -1;
    }
    uint64_t* ok = R->hkey;
    int* ov = R->hval;
    int oc = R->hcap;
    R->hkey = nk, R->hval = nv, R->hcap = cap;
    for (int i = 0; i < oc; i++)
      if (ok[i]) {
        size_t j = map_slot(R, ok[i]);
        R->hkey[j] = ok[i];
        R->hval[j] = ov[i];
      }
    free(ok);
    free(ov);
  }
  size_t j = map_slot(R, k);
  if (!R->hkey[j]) R->hn++;
  R->hkey[j] = k;
  R->hval[j] = v;
  return 0;
}

/* ---- begin, end */

int mg_bind_begin(mgLoad* L) {
  L->bind = calloc(1, sizeof(*L->bind));
  L->rec = calloc(1, sizeof(*L->rec));
  L->desc = -1;
  if (!L->bind || !L->rec) return -1;
  const double zero[3] = {0, 0, 0};
  L->off_slot = mg_bind_aux(L, zero, 3);
  return L->off_slot < 0 ? -1 : 0;
}

static void rec_free(mgBindRec* R) {
  if (!R) return;
  free(R->pend);
  free(R->pu);
  free(R->hkey);
  free(R->hval);
  free(R->sh);
  free(R->aux_bind);
  free(R->du);
  free(R);
}

void mg_bind_abort(mgLoad* L) {
  rec_free(L->rec);
  mg_bind_free(L->bind);
  L->rec = NULL;
  L->bind = NULL;
}

/* a structural use of parameter record gid at a pending record */
static int mark_structural(mgLoad* L, int gid, const Pend* p) {
  mgSpecBind* B = L->bind;
  if (B->p[gid].suse >= 0) return 0;
  if (grow((void**)&B->su, &B->caps, B->ns, 1, sizeof(*B->su))) return -1;
  mgBindSUse* s = &B->su[B->ns];
  s->key = intern_c(L, p->key ? p->key : "value");
  s->file = intern_c(L, p->node->file ? p->node->file : L->file);
  s->line = p->node->line;
  s->col = p->node->col;
  B->p[gid].suse = B->ns++;
  return 0;
}

void mg_bind_file_end(mgLoad* L, int first) {
  mgBindRec* R = L->rec;
  if (!R || first >= R->npend) {
    if (R) memset(R->pc_ptr, 0, sizeof(R->pc_ptr));
    return;
  }
  /* values nobody claimed shape the spec */
  for (int i = first; i < R->npend; i++) {
    const Pend* p = &R->pend[i];
    if (p->bind != -1 || !p->has_param) continue;
    for (int k = 0; k < p->nu; k++)
      if (R->pu[p->u0 + k].kind == MG_BU_PARAM && mark_structural(L, R->pu[p->u0 + k].id, p))
        R->oom = 1;
  }
  /* the file's nodes go away with it */
  R->npu = R->pend[first].u0;
  R->npend = first;
  memset(R->pc_ptr, 0, sizeof(R->pc_ptr));
}

int mg_bind_end(mgLoad* L) {
  mgBindRec* R = L->rec;
  mgSpecBind* B = L->bind;
  if (!R || !B) return -1;
  int rc = R->oom ? -1 : 0; /* unclaimed values: mg_bind_file_end */
  /* drop superseded bindings; rebuild the uses (parameters first) */
  size_t need = 1; /* bindings copied from the default vehicle share uses */
  for (int i = 0; i < B->np; i++) need += (size_t)B->p[i].nuse;
  for (int i = 0; i < B->nb; i++) need += B->b[i].kind < 0 ? 0 : (size_t)B->b[i].nuse;
  int* remap = rc ? NULL : malloc((size_t)(B->nb + 1) * sizeof(int));
  mgBindUse* nu = rc ? NULL : malloc(need * sizeof(mgBindUse));
  if (!rc && (!remap || !nu)) rc = -1;
  if (!rc) {
    int n = 0, m = 0;
    for (int i = 0; i < B->np; i++) {
      mgParamRec* p = &B->p[i];
      memcpy(nu + m, B->u + p->use0, (size_t)p->nuse * sizeof(mgBindUse));
      p->use0 = m;
      m += p->nuse;
    }
    for (int i = 0; i < B->nb; i++) remap[i] = B->b[i].kind < 0 ? -1 : n++;
    n = 0;
    for (int i = 0; i < B->nb; i++) {
      mgBinding b = B->b[i];
      if (b.kind < 0) continue;
      int u0 = m;
      for (int k = 0; k < b.nuse; k++) {
        mgBindUse u = B->u[b.use0 + k];
        if (u.kind == MG_BU_REF) {
          u.id = remap[u.id];
          if (u.id < 0) continue; /* its target was superseded: never dirty */
        }
        nu[m++] = u;
      }
      b.use0 = u0;
      b.nuse = m - u0;
      B->b[n++] = b;
    }
    B->nb = n;
    for (int i = 0; i < m; i++) /* names of parameter uses: their records' names */
      if (nu[i].kind == MG_BU_PARAM) nu[i].name = B->p[nu[i].id].base;
    free(B->u);
    B->u = nu;
    B->nu = B->capu = m;
    nu = NULL;
    mgSpec* s = L->spec;
    B->nbody = s->nbody, B->nconn = s->nconn, B->nmag = s->nmag;
    B->ncontact = s->ncontact, B->ncomfort = s->ncomfort, B->nvehicle = s->nvehicle;
    B->nline = s->track.nline, B->nprop = s->nprop, B->nres = s->nres;
    B->ndist = s->ndist;
    if (!s->arena) rc = -1;
  }
  free(remap);
  free(nu);
  if (!rc) {
    ((mgSpecArena*)L->spec->arena)->bind = B;
    L->bind = NULL;
  }
  mg_bind_abort(L);
  return rc;
}

/* ---- observing evaluations */

void mg_bind_note(void* ud, const mgYNode* node, const char* key) {
  mgLoad* L = ud;
  mgBindRec* R = L->rec;
  if (!R || !L->par) return;
  const int* idx;
  int n = mg_expr_used(L->ex, &idx);
  if (n < 0) R->oom = 1;
  if (n <= 0) return;
  int np = 0;
  for (int k = 0; k < n; k++) np += idx[k] < L->npar_file;
  if (L->desc >= 0) {
    /* a description: the union of the parameters its numbers use */
    for (int k = 0; k < n; k++) {
      if (idx[k] >= L->npar_file) continue;
      int gid = L->par_gid[idx[k]], dup = 0;
      for (int j = 0; j < R->ndu; j++) dup |= R->du[j].id == gid;
      if (dup) continue;
      if (grow((void**)&R->du, &R->capdu, R->ndu, 1, sizeof(*R->du))) {
        R->oom = 1;
        return;
      }
      mgBindUse u = {MG_BU_PARAM, L->bind->p[gid].base, gid, 0};
      R->du[R->ndu++] = u;
    }
    return;
  }
  if (grow((void**)&R->pend, &R->cappend, R->npend, 1, sizeof(Pend)) ||
      grow((void**)&R->pu, &R->cappu, R->npu, n, sizeof(mgBindUse))) {
    R->oom = 1;
    return;
  }
  Pend* p = &R->pend[R->npend];
  p->node = node;
  p->key = key;
  p->u0 = R->npu;
  p->nu = n;
  p->has_param = np > 0;
  p->bind = -1;
  for (int k = 0; k < n; k++) {
    mgBindUse* u = &R->pu[R->npu++];
    if (idx[k] < L->npar_file) {
      u->kind = MG_BU_PARAM;
      u->id = L->par_gid[idx[k]];
      u->name = L->bind->p[u->id].base;
      u->value = 0;
    } else {
      u->kind = MG_BU_CONST;
      u->id = -1;
      u->name = intern(L, L->par->name[idx[k]]); /* a repeat index: freed when popped */
      u->value = L->par->value[idx[k]];
    }
  }
  R->npend++;
}

int mg_bind_npending(const mgLoad* L) { return L->rec ? L->rec->npend : 0; }

int mg_bind_pending(const mgLoad* L, const mgYNode* node) {
  const mgBindRec* R = L->rec;
  if (!R || !node) return -1;
  for (int i = R->npend - 1; i >= L->pend_base; i--)
    if (R->pend[i].node == node) return i;
  return -1;
}

/* ---- claiming */

/* binding k has been superseded */
static void kill(mgSpecBind* B, int k) {
  if (k >= 0) B->b[k].kind = -1;
}

void mg_bind_unbind(mgLoad* L, int region, int index, int off) {
  mgBindRec* R = L->rec;
  if (!R || !R->hcap) return;
  uint64_t k = dest_key(region, index, off);
  size_t j = map_slot(R, k);
  if (!R->hkey[j] || R->hval[j] < 0) return;
  kill(L->bind, R->hval[j]);
  R->hval[j] = -1;
}

int mg_bind_at(mgLoad* L, const mgYNode* node, const char* text, const char* key, const mgYNode* at,
               const mgBindDest* d) {
  mgBindRec* R = L->rec;
  mgSpecBind* B = L->bind;
  if (!R) return 0;
  int pi = mg_bind_pending(L, node);
  Pend* p = pi >= 0 ? &R->pend[pi] : NULL;
  mgBindUse ref[2];
  int nref = 0;
  if (d->kind == MG_BK_ADD || d->kind == MG_BK_CONN) {
    int ab = d->a >= 0 && d->a < B->naux ? R->aux_bind[d->a] : -1;
    if (ab >= 0) ref[nref++] = (mgBindUse){MG_BU_REF, -1, ab, 0};
  }
  if (d->kind == MG_BK_CONN && d->b >= 0) {
    int pb = map_get(R, dest_key(MG_BR_BODY, d->b,
                                 (int)(offsetof(mgSpecBody, pos) + (size_t)d->c * sizeof(double))));
    if (pb >= 0) ref[nref++] = (mgBindUse){MG_BU_REF, -1, pb, 0};
  }
  if ((!p || !p->has_param) && nref == 0) {
    /* a constant now: no binding (and none left from before) */
    mg_bind_unbind(L, d->region, d->index, d->off);
    return 0;
  }
  mgBinding b;
  memset(&b, 0, sizeof(b));
  b.region = d->region, b.kind = d->kind, b.index = d->index, b.off = d->off;
  b.a = d->a, b.b = d->b, b.c = d->c, b.flags = d->flags, b.comp = d->comp;
  const mgYNode* where = node ? node : at;
  b.text = intern_c(L, node && node->str ? node->str : text ? text : "0");
  b.file = intern_c(L, where && where->file ? where->file : L->file);
  b.line = where ? where->line : 0;
  b.col = where ? where->col : 0;
  b.key = intern_c(L, key ? key : "value");
  b.use0 = B->nu;
  if (p && mg_bind_add_uses(B, R->pu ? R->pu + p->u0 : NULL, p->nu) < 0) return R->oom = 1, 0;
  if (mg_bind_add_uses(B, ref, nref) < 0) return R->oom = 1, 0;
  b.nuse = B->nu - b.use0;
  int k = mg_bind_add(B, &b);
  if (k < 0) return R->oom = 1, 0;
  uint64_t dk = dest_key(d->region, d->index, d->off);
  kill(B, map_get(R, dk));
  map_put(R, dk, k);
  if (d->region == MG_BR_AUX && d->off >= 0 && d->off < B->naux) R->aux_bind[d->off] = k;
  if (p) p->bind = k;
  return 0;
}

int mg_bind_addr(const mgLoad* L, const void* addr, mgBindDest* d) {
  const mgSpec* s = L->spec;
  uintptr_t a = (uintptr_t)addr;
  memset(d, 0, sizeof(*d));
  d->a = d->b = -1;
#define MG_IN(ptr, n, reg)                                              \
  if ((ptr) && a >= (uintptr_t)(ptr) && a < (uintptr_t)((ptr) + (n))) { \
    d->region = reg;                                                    \
    d->index = (int)((a - (uintptr_t)(ptr)) / sizeof(*(ptr)));          \
    d->off = (int)((a - (uintptr_t)(ptr)) % sizeof(*(ptr)));            \
    return 0;                                                           \
  }
  MG_IN(s, 1, MG_BR_SPEC)
  MG_IN(s->body, L->cap_body, MG_BR_BODY)
  MG_IN(s->conn, L->cap_conn, MG_BR_CONN)
  MG_IN(s->mag, L->cap_mag, MG_BR_MAG)
  MG_IN(s->contact, L->cap_contact, MG_BR_CONTACT)
  MG_IN(s->vehicle, L->cap_vehicle, MG_BR_VEHICLE)
  MG_IN(s->track.line, L->cap_line, MG_BR_LINE)
  MG_IN(s->prop, L->cap_prop, MG_BR_PROP)
  MG_IN(s->res, L->cap_res, MG_BR_RES)
  MG_IN(s->dist, L->cap_dist, MG_BR_DIST)
  MG_IN(s->comfort, L->cap_comfort, MG_BR_COMFORT)
  MG_IN(L->defveh_w, 1, MG_BR_DEFVEH)
#undef MG_IN
  return -1;
}

int mg_bind_auto(mgLoad* L, const mgYNode* node, const char* key, const double* addr,
                 unsigned flags, int comp) {
  if (!L->rec) return 0;
  mgBindDest d;
  if (mg_bind_addr(L, addr, &d)) return 0; /* not a place a binding can name */
  d.kind = MG_BK_PLAIN;
  d.flags = flags;
  d.comp = comp;
  return mg_bind_at(L, node, NULL, key, node, &d);
}

int mg_bind_flag(mgLoad* L, const double* addr, unsigned flags) {
  mgBindDest d;
  if (!L->rec || mg_bind_addr(L, addr, &d)) return 0;
  int k = map_get(L->rec, dest_key(d.region, d.index, d.off));
  if (k >= 0) L->bind->b[k].flags |= flags;
  return 0;
}

int mg_bind_param_value(mgLoad* L, const char* name, const char* key, const mgYNode* at,
                        const mgBindDest* d) {
  if (!L->rec || !L->par) return 0;
  int k = mg_param_find(L->par, name);
  if (k < 0 || k >= L->npar_file) return 0;
  mgSpecBind* B = L->bind;
  mgBinding b;
  memset(&b, 0, sizeof(b));
  b.region = d->region, b.kind = d->kind, b.index = d->index, b.off = d->off;
  b.a = b.b = -1;
  b.text = intern_c(L, name);
  b.key = intern_c(L, key);
  b.file = intern_c(L, at && at->file ? at->file : L->file);
  b.line = at ? at->line : 0;
  b.col = at ? at->col : 0;
  mgBindUse u = {MG_BU_PARAM, B->p[L->par_gid[k]].base, L->par_gid[k], 0};
  b.use0 = mg_bind_add_uses(B, &u, 1);
  b.nuse = 1;
  if (b.use0 < 0 || mg_bind_add(B, &b) < 0) return L->rec->oom = 1, 0;
  map_put(L->rec, dest_key(d->region, d->index, d->off), B->nb - 1);
  return 0;
}

int mg_bind_aux(mgLoad* L, const double* v, int n) {
  mgBindRec* R = L->rec;
  if (!R) return -1;
  int s = mg_bind_add_aux(L->bind, v, n);
  if (s < 0 || grow((void**)&R->aux_bind, &R->capab, s, n, sizeof(int))) return R->oom = 1, -1;
  for (int i = 0; i < n; i++) R->aux_bind[s + i] = -1;
  return s;
}

/* ---- the scenario's default vehicle */

int mg_bind_copy_defveh(mgLoad* L, int vehicle) {
  mgSpecBind* B = L->bind;
  if (!L->rec) return 0;
  int nb = B->nb;
  for (int i = 0; i < nb; i++) {
    mgBinding b = B->b[i];
    if (b.kind < 0) continue;
    if (b.region == MG_BR_DEFVEH)
      b.region = MG_BR_VEHICLE;
    else if (b.region != MG_BR_PROFV || b.index != -1)
      continue;
    b.index = vehicle;
    int k = mg_bind_add(B, &b);
    if (k < 0) return L->rec->oom = 1, 0;
    uint64_t dk = dest_key(b.region, b.index, b.off);
    kill(B, map_get(L->rec, dk));
    map_put(L->rec, dk, k);
  }
  return 0;
}

void mg_bind_unbind_speed(mgLoad* L, int vehicle) {
  mgSpecBind* B = L->bind;
  if (!L->rec) return;
  int r = vehicle < 0 ? MG_BR_DEFVEH : MG_BR_VEHICLE;
  mg_bind_unbind(L, r, vehicle < 0 ? 0 : vehicle, (int)offsetof(mgSpecVehicle, speed));
  for (int i = 0; i < B->nb; i++)
    if (B->b[i].kind >= 0 && B->b[i].region == MG_BR_PROFV && B->b[i].index == vehicle)
      mg_bind_unbind(L, MG_BR_PROFV, vehicle, B->b[i].off);
}

void mg_bind_drop_defveh(mgLoad* L) {
  mgSpecBind* B = L->bind;
  if (!L->rec) return;
  for (int i = 0; i < B->nb; i++) {
    mgBinding* b = &B->b[i];
    if (b->kind >= 0 && (b->region == MG_BR_DEFVEH || (b->region == MG_BR_PROFV && b->index == -1)))
      mg_bind_unbind(L, b->region, b->index, b->off);
  }
}

/* ---- parameters */

int mg_bind_inst(mgLoad* L, const char* prefix, const char* file, int n) {
  mgSpecBind* B = L->bind;
  if (!L->rec) return -1;
  if (grow((void**)&B->inst, &B->capi, B->ni, 1, sizeof(*B->inst)) ||
      grow((void**)&B->p, &B->capp, B->np, n, sizeof(*B->p)))
    return L->rec->oom = 1, -1;
  mgBindInst* in = &B->inst[B->ni];
  in->prefix = intern(L, prefix);
  in->file = intern(L, file);
  in->first = B->np;
  in->n = n;
  L->inst = B->ni++;
  memset(B->p + B->np, 0, (size_t)n * sizeof(*B->p));
  B->np += n;
  return in->first;
}

int mg_bind_param_uses(mgLoad* L, const int* tidx, int n, const int* tdef, int first, int* u0,
                       int* nu) {
  mgBindRec* R = L->rec;
  *u0 = R ? R->npu : 0;
  *nu = 0;
  if (!R) return 0;
  if (grow((void**)&R->pu, &R->cappu, R->npu, n, sizeof(mgBindUse))) return R->oom = 1, 0;
  for (int k = 0; k < n; k++) {
    int gid = first + tdef[tidx[k]];
    mgBindUse u = {MG_BU_PARAM, -1, gid, 0};
    R->pu[R->npu++] = u;
  }
  *nu = n;
  return 0;
}

int mg_bind_param(mgLoad* L, int gid, const char* prefix, const char* base, double value,
                  const char* text, int u0, int nu, int pend, const char* file, int line, int col) {
  mgBindRec* R = L->rec;
  mgSpecBind* B = L->bind;
  if (!R) return 0;
  mgParamRec* p = &B->p[gid];
  char q[4 * MG_NAME_MAX];
  snprintf(q, sizeof(q), "%s%s%s", prefix, prefix[0] ? "." : "", base);
  p->name = intern(L, q);
  p->base = intern(L, base);
  p->inst = L->inst;
  p->value = value;
  p->slot = -1;
  p->suse = -1;
  p->file = file ? intern(L, file) : -1;
  p->line = line, p->col = col;
  /* (no uses recorded yet: pu is NULL, and NULL + 0 is undefined) */
  const mgBindUse* src = R->pu ? R->pu + u0 : NULL;
  if (pend >= 0) {
    Pend* pp = &R->pend[pend];
    pp->bind = -2;
    src = R->pu ? R->pu + pp->u0 : NULL;
    nu = pp->nu;
    p->text = intern(L, pp->node->str ? pp->node->str : "0");
  } else {
    p->text = intern(L, text ? text : "0");
  }
  p->use0 = B->nu;
  if (mg_bind_add_uses(B, src, nu) < 0) return R->oom = 1, 0;
  p->nuse = nu; /* the names of PARAM uses are set at the end (mg_bind_end) */
  return 0;
}

int mg_bind_param_order(mgLoad* L, int gid) {
  if (!L->rec) return 0;
  L->bind->p[gid].ord = L->rec->ord++;
  return 0;
}

/* ---- descriptions */

void mg_bind_desc_begin(mgLoad* L) {
  if (!L->rec) return;
  L->desc = 0;
  L->rec->ndu = 0;
}

int mg_bind_desc_end(mgLoad* L, const mgYNode* node, int kind, int line, const char* dir) {
  mgBindRec* R = L->rec;
  mgSpecBind* B = L->bind;
  if (!R) return 0;
  L->desc = -1;
  if (R->ndu == 0) return 0; /* no parameters: nothing to re-read */
  if (grow((void**)&B->d, &B->capd, B->nd, 1, sizeof(*B->d))) return R->oom = 1, 0;
  mgBindDesc* ds = &B->d[B->nd];
  ds->kind = kind;
  ds->line = line;
  ds->dir = intern(L, dir ? dir : "");
  ds->doc = mg_ydoc_clone(node);
  if (!ds->doc) return R->oom = 1, 0;
  int di = B->nd++;
  mgBinding b;
  memset(&b, 0, sizeof(b));
  b.region = MG_BR_DESC, b.kind = MG_BK_DESC, b.index = di;
  b.a = b.b = -1;
  b.text = intern(L, "");
  b.key = intern(L, kind == MG_BD_STRUCT ? "structure"
                    : kind == MG_BD_IRR  ? "irregularities"
                                         : "geometry");
  b.file = intern(L, node->file ? node->file : L->file);
  b.line = node->line, b.col = node->col;
  b.use0 = mg_bind_add_uses(B, R->du, R->ndu);
  b.nuse = R->ndu;
  if (b.use0 < 0 || mg_bind_add(B, &b) < 0) return R->oom = 1, 0;
  return 0;
}
