/* mg_spec_set: change a model-file parameter of a loaded spec and
 * re-evaluate exactly what depends on it (spec_bind.h).
 *
 * 1. the parameter records the name addresses (the --set rule);
 * 2. the dirty set: every parameter whose definition uses a changed one,
 *    in evaluation order; if one of them shapes the spec, refuse;
 * 3. the dirty parameters are evaluated, then every binding that uses a
 *    dirty parameter or a re-evaluated binding, in load order, with the
 *    loader's checks, and each touched magnet's model and controller
 *    compile(); a description is read again from its YAML;
 * 4. on any error every write is undone (an undo log), so the spec stays
 *    as it was; the message is the loader's `file:line:col: key: message`. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/irregularity.h"
#include "maglev/newmark.h"
#include "maglev/spec.h"
#include "maglev/status.h"
#include "maglev/structure.h"
#include "maglev/track_geometry.h"
#include "parse/spec_bind.h"
#include "parse/spec_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- the undo log */

typedef struct {
  void* addr;
  size_t size;
  unsigned char old[8];
} Undo;

typedef struct {
  void** slot; /* a description pointer in the spec */
  void* old;
  int kind; /* MG_BD_* (how to free) */
} Swap;

typedef struct {
  mgSpec* s;
  mgSpecBind* B;
  Undo* u;
  int nu, capu;
  Swap* w;
  int nw, capw;
  int oom;
  char* err;
  size_t errsz;
} Ctx;

static void save(Ctx* c, void* addr, size_t size) {
  if (c->nu == c->capu) {
    int cap = c->capu ? 2 * c->capu : 64;
    Undo* n = realloc(c->u, (size_t)cap * sizeof(Undo));
    if (!n) {
      c->oom = 1;
      return;
    }
    c->u = n;
    c->capu = cap;
  }
  Undo* e = &c->u[c->nu++];
  e->addr = addr;
  e->size = size;
  memcpy(e->old, addr, size);
}

static void put(Ctx* c, double* dest, double v) {
  save(c, dest, sizeof(double));
  if (!c->oom) *dest = v; /* nothing is written that cannot be undone */
}

static void desc_free(int kind, void* p) {
  if (!p) return;
  if (kind == MG_BD_IRR) mg_irr_rails_spec_free(p);
  if (kind == MG_BD_GEOM)
    mg_geom_spec_free(p);
  else
    free(p);
}

static void swap(Ctx* c, void** slot, void* neu, int kind) {
  if (c->nw == c->capw) {
    int cap = c->capw ? 2 * c->capw : 8;
    Swap* n = realloc(c->w, (size_t)cap * sizeof(Swap));
    if (!n) {
      c->oom = 1;
      desc_free(kind, neu);
      return;
    }
    c->w = n;
    c->capw = cap;
  }
  Swap* e = &c->w[c->nw++];
  e->slot = slot;
  e->old = *slot;
  e->kind = kind;
  *slot = neu;
}

/* undo every write (reverse order) or, ok, free the replaced descriptions */
static void finish(Ctx* c, int ok) {
  if (!ok) {
    for (int i = c->nu - 1; i >= 0; i--) memcpy(c->u[i].addr, c->u[i].old, c->u[i].size);
    for (int i = c->nw - 1; i >= 0; i--) {
      desc_free(c->w[i].kind, *c->w[i].slot);
      *c->w[i].slot = c->w[i].old;
    }
  } else {
    for (int i = 0; i < c->nw; i++) desc_free(c->w[i].kind, c->w[i].old);
  }
  free(c->u);
  free(c->w);
}

/* ---- evaluation */

/* the table of a list of uses (names in the pool) */
typedef struct {
  mgParamTable t;
  int cap;
} Tab;

static int tab_of(Tab* tb, const mgSpecBind* B, const mgBindUse* u, int n) {
  if (n > tb->cap) {
    int cap = n > 2 * tb->cap ? n : 2 * tb->cap;
    char** nn = realloc(tb->t.name, (size_t)cap * sizeof(char*));
    if (!nn) return -1;
    tb->t.name = nn;
    double* nv = realloc(tb->t.value, (size_t)cap * sizeof(double));
    if (!nv) return -1;
    tb->t.value = nv;
    tb->cap = cap;
  }
  int k = 0;
  for (int i = 0; i < n; i++) {
    if (u[i].kind == MG_BU_REF) continue;
    tb->t.name[k] = (char*)mg_bind_s(B, u[i].name);
    tb->t.value[k] = u[i].kind == MG_BU_PARAM ? B->p[u[i].id].value : u[i].value;
    k++;
  }
  tb->t.n = tb->t.cap = k;
  return 0;
}

static void tab_free(Tab* tb) {
  free(tb->t.name);
  free(tb->t.value);
}

/* `file:line:col: key: message` of a binding */
static int bind_err(Ctx* c, const mgBinding* b, const char* fmt, double v) {
  char msg[600];
  snprintf(msg, sizeof(msg), fmt, v);
  snprintf(c->err, c->errsz, "%s:%d:%d: %s: %s", mg_bind_s(c->B, b->file), b->line, b->col,
           mg_bind_s(c->B, b->key), msg);
  return -1;
}

/* the loader's checks of a value (mg_load_check, mg_load_vec3_node) */
static int check_value(Ctx* c, const mgBinding* b, double v) {
  char fmt[64];
  if (b->flags & MG_BF_COMP) {
    int pos = (b->flags & MG_BF_POSITIVE) != 0;
    if ((b->flags & (MG_BF_POSITIVE | MG_BF_NONNEG)) && (pos ? !(v > 0) : !(v >= 0))) {
      snprintf(fmt, sizeof(fmt), "component %d must be %s 0 (got %%g)", b->comp, pos ? ">" : ">=");
      return bind_err(c, b, fmt, v);
    }
    return 0;
  }
  if ((b->flags & MG_BF_POSITIVE) && !(v > 0)) return bind_err(c, b, "must be > 0 (got %g)", v);
  if ((b->flags & MG_BF_NONNEG) && !(v >= 0)) return bind_err(c, b, "must be >= 0 (got %g)", v);
  if ((b->flags & MG_BF_OMEGA) && !(v > 0 && v <= 1))
    return bind_err(c, b, "must be in (0, 1] (got %g)", v);
  return 0;
}

/* the main file's parameters as the scope of a description */
static int main_scope(const mgSpecBind* B, Tab* tb) {
  const mgBindInst* in = &B->inst[0];
  if (tb->cap < in->n + 1) {
    int cap = in->n + 1;
    char** nn = realloc(tb->t.name, (size_t)cap * sizeof(char*));
    if (!nn) return -1;
    tb->t.name = nn;
    double* nv = realloc(tb->t.value, (size_t)cap * sizeof(double));
    if (!nv) return -1;
    tb->t.value = nv;
    tb->cap = cap;
  }
  for (int i = 0; i < in->n; i++) {
    tb->t.name[i] = (char*)mg_bind_s(B, B->p[in->first + i].base);
    tb->t.value[i] = B->p[in->first + i].value;
  }
  tb->t.n = tb->t.cap = in->n;
  return 0;
}

/* read a description again (the loader's functions, spec_load_track.c) */
static int reread(Ctx* c, const mgBindDesc* d, Tab* scope) {
  mgSpec* s = c->s;
  mgScope sc = {c->B->ex, &scope->t, NULL, NULL};
  mgYNode* nd = d->doc->root;
  if (d->kind == MG_BD_STRUCT) {
    mgStructSpec* st;
    mgNewmarkOptions nm;
    if (mg_load_structure_desc(nd, &sc, &st, &nm, c->err, c->errsz)) return -1;
    swap(c, (void**)&s->track.structure, st, MG_BD_STRUCT);
    put(c, &s->track.newmark_gamma, nm.gamma);
    put(c, &s->track.newmark_beta, nm.beta);
    save(c, &s->track.newmark_allow_unstable, sizeof(int));
    if (!c->oom) s->track.newmark_allow_unstable = nm.allow_unstable;
    return 0;
  }
  if (d->kind == MG_BD_IRR) {
    if (d->line >= s->track.nline) {
      snprintf(c->err, c->errsz, "irregularities: line %d no longer exists", d->line + 1);
      return -1;
    }
    mgIrrRailSpec* rs;
    if (mg_load_rails_desc(nd, &sc, mg_bind_s(c->B, d->dir), d->line, &rs, c->err, c->errsz))
      return -1;
    swap(c, (void**)&s->track.line[d->line].irr, rs, MG_BD_IRR);
    return 0;
  }
  mgGeomSpec* g;
  if (mg_load_geometry_desc(nd, &sc, &g, c->err, c->errsz)) return -1;
  swap(c, (void**)&s->track.geometry, g, MG_BD_GEOM);
  return 0;
}

/* apply binding b with value v */
static int apply(Ctx* c, const mgBinding* b, double v) {
  mgSpec* s = c->s;
  mgSpecBind* B = c->B;
  double* dest = mg_bind_dest(s, B, b->region, b->index, b->off);
  if (!dest) {
    snprintf(c->err, c->errsz, "%s:%d:%d: %s: the spec's arrays changed since it was loaded",
             mg_bind_s(B, b->file), b->line, b->col, mg_bind_s(B, b->key));
    return -1;
  }
  double x = v;
  switch (b->kind) {
    case MG_BK_ADD:
      x = v + B->aux[b->a];
      break;
    case MG_BK_CONN: {
      const double zero[3] = {0, 0, 0};
      const double* pos = b->b >= 0 ? s->body[b->b].pos : zero;
      x = v + B->aux[b->a] - pos[b->c];
      break;
    }
    case MG_BK_KMH:
      x = v / 3.6;
      break;
    case MG_BK_CANT: {
      /* spec_load_magnets.c load_axes */
      if (!(v > -90 && v < 90)) return bind_err(c, b, "must be in (-90, 90) degrees (got %g)", v);
      mgSpecMagnet* g = &s->mag[b->index];
      double a[3], l[3];
      memcpy(a, B->aux + b->a, sizeof(a));
      memcpy(l, B->aux + b->a + 3, sizeof(l));
      double cant = v * M_PI / 180.0;
      mg_load_cant_rotate(cant, a, l);
      for (int i = 0; i < 3; i++) {
        put(c, &g->axis[i], a[i]);
        put(c, &g->lateral[i], l[i]);
      }
      x = cant;
      break;
    }
    default:
      break;
  }
  if (check_value(c, b, v)) return -1;
  put(c, dest, x);
  return 0;
}

/* ---- parameters */

/* records in evaluation order */
static int eval_order(const mgSpecBind* B, int* order) {
  for (int i = 0; i < B->np; i++) order[i] = -1;
  for (int i = 0; i < B->np; i++) {
    int o = B->p[i].ord;
    if (o < 0 || o >= B->np || order[o] >= 0) return -1;
    order[o] = i;
  }
  return 0;
}

/* topological order of the records after an edit of definitions (Kahn);
 * -1 on a cycle, with the record on it in *bad */
static int reorder(mgSpecBind* B, int* bad) {
  int n = B->np, rc = 0;
  int* indeg = calloc((size_t)n + 1, sizeof(int));
  int* queue = malloc(((size_t)n + 1) * sizeof(int));
  if (!indeg || !queue) {
    free(indeg);
    free(queue);
    return -2;
  }
  for (int i = 0; i < n; i++)
    for (int k = 0; k < B->p[i].nuse; k++) indeg[i] += B->u[B->p[i].use0 + k].kind == MG_BU_PARAM;
  int h = 0, t = 0;
  for (int i = 0; i < n; i++)
    if (!indeg[i]) queue[t++] = i;
  while (h < t) {
    int i = queue[h++];
    B->p[i].ord = h - 1;
    for (int j = 0; j < n; j++)
      for (int k = 0; k < B->p[j].nuse; k++) {
        const mgBindUse* u = &B->u[B->p[j].use0 + k];
        if (u->kind == MG_BU_PARAM && u->id == i && --indeg[j] == 0) queue[t++] = j;
      }
  }
  if (t < n) {
    rc = -1;
    for (int i = 0; i < n; i++)
      if (indeg[i]) *bad = i;
  }
  free(indeg);
  free(queue);
  return rc;
}

/* a path of definitions from record `from` to record `to` (DFS): its
 * length written to path (records, from first), 0 if none */
static int path_to(const mgSpecBind* B, int from, int to, int* path, int max, unsigned char* seen) {
  if (max <= 0 || seen[from]) return 0;
  seen[from] = 1;
  path[0] = from;
  if (from == to) return 1;
  const mgParamRec* p = &B->p[from];
  for (int k = 0; k < p->nuse; k++) {
    const mgBindUse* u = &B->u[p->use0 + k];
    if (u->kind != MG_BU_PARAM) continue;
    int n = path_to(B, u->id, to, path + 1, max - 1, seen);
    if (n) return n + 1;
  }
  return 0;
}

/* the message of a parameter evaluation error (spec_params.c def_err) */
static int param_err(Ctx* c, const mgParamRec* p, const char* msg) {
  const mgSpecBind* B = c->B;
  if (p->file < 0)
    snprintf(c->err, c->errsz, "--set: %s: %s", mg_bind_s(B, p->name), msg);
  else
    snprintf(c->err, c->errsz, "%s:%d:%d: %s: %s", mg_bind_s(B, p->file), p->line, p->col,
             mg_bind_s(B, p->base), msg);
  return -1;
}

/* ---- mg_spec_set */

/* the edit of targets t (nt): value v, or definition `text` evaluated in each
 * target's file */
static int edit(mgSpec* s, const char* name, const int* t, int nt, const char* text, double v,
                char* err, size_t errsz) {
  mgSpecBind* B = mg_spec_bind(s);
  Ctx c = {s, B, NULL, 0, 0, NULL, 0, 0, 0, err, errsz};
  unsigned char* pd = calloc((size_t)B->np + 1, 1);
  unsigned char* bd = calloc((size_t)B->nb + 1, 1);
  unsigned char* tg = calloc((size_t)B->np + 1, 1);
  int* order = malloc(((size_t)B->np + 1) * sizeof(int));
  mgParamRec* saved = malloc((size_t)nt * sizeof(mgParamRec));
  Tab tb = {{0, 0, NULL, NULL, NULL, NULL}, 0}, msc = {{0, 0, NULL, NULL, NULL, NULL}, 0};
  int rc = MG_ERR_INPUT, ok = 0, have_main = 0, nuse0 = B->nu;
  if (!pd || !bd || !tg || !order || !saved) {
    snprintf(err, errsz, "%s: out of memory", name);
    rc = MG_ERR_MEMORY;
    goto out;
  }
  for (int i = 0; i < nt; i++) saved[i] = B->p[t[i]], tg[t[i]] = 1;
  /* the new definitions */
  int need_reorder = 0;
  for (int i = 0; i < nt; i++) {
    mgParamRec* p = &B->p[t[i]];
    if (!text) {
      p->text = -1;
      p->nuse = 0;
      continue;
    }
    const mgBindInst* in = &B->inst[p->inst];
    /* the file's own parameters */
    int nn = in->n;
    mgBindUse* us = malloc((size_t)(nn + 1) * sizeof(mgBindUse));
    if (!us) goto oom;
    for (int k = 0; k < nn; k++)
      us[k] = (mgBindUse){MG_BU_PARAM, B->p[in->first + k].base, in->first + k, 0};
    int r = tab_of(&tb, B, us, nn);
    double val;
    char msg[600];
    if (!r && mg_expr_eval(B->ex, text, &tb.t, &val, msg, sizeof(msg))) {
      snprintf(err, errsz, "%s: %s", mg_bind_s(B, p->name), msg);
      free(us);
      goto out;
    }
    const int* used;
    int nused = r ? -1 : mg_expr_used(B->ex, &used);
    mgBindUse* nu = nused > 0 ? malloc((size_t)nused * sizeof(mgBindUse)) : NULL;
    if (nused < 0 || (nused > 0 && !nu)) {
      free(us);
      free(nu);
      goto oom;
    }
    int self = 0;
    for (int k = 0; k < nused; k++) {
      nu[k] = us[used[k]];
      if (B->p[nu[k].id].ord > p->ord) need_reorder = 1;
      self |= nu[k].id == t[i];
    }
    free(us);
    /* a use that depends on the parameter itself: a cycle */
    int path[64], np = self;
    path[0] = path[1] = t[i];
    for (int k = 0; k < nused && !np; k++) {
      unsigned char* seen = calloc((size_t)B->np + 1, 1);
      if (!seen) {
        free(nu);
        goto oom;
      }
      np = path_to(B, nu[k].id, t[i], path + 1, 63, seen);
      free(seen);
    }
    if (np) {
      char cyc[600];
      size_t o = (size_t)snprintf(cyc, sizeof(cyc), "%s", mg_bind_s(B, p->name));
      for (int k = 1; k <= np && o < sizeof(cyc); k++)
        o += (size_t)snprintf(cyc + o, sizeof(cyc) - o, " -> %s", mg_bind_s(B, B->p[path[k]].name));
      snprintf(err, errsz, "%s: circular parameter definition %s", name, cyc);
      free(nu);
      goto out;
    }
    int u0 = mg_bind_add_uses(B, nu, nused);
    free(nu);
    if (u0 < 0) goto oom;
    p->text = mg_bind_str(B, text);
    if (p->text < 0) goto oom;
    p->use0 = u0;
    p->nuse = nused;
    p->file = -1;
  }
  if (need_reorder) {
    int bad = -1, r = reorder(B, &bad);
    if (r == -2) goto oom;
    if (r) {
      snprintf(err, errsz, "%s: circular parameter definition through '%s'", name,
               bad >= 0 ? mg_bind_s(B, B->p[bad].name) : "?");
      goto out;
    }
  }
  if (eval_order(B, order)) {
    snprintf(err, errsz, "%s: the parameter records are inconsistent", name);
    goto out;
  }
  /* the dirty set, and what shapes the spec */
  for (int o = 0; o < B->np; o++) {
    int i = order[o];
    const mgParamRec* p = &B->p[i];
    int d = tg[i];
    for (int k = 0; k < p->nuse && !d; k++) {
      const mgBindUse* u = &B->u[p->use0 + k];
      d = u->kind == MG_BU_PARAM && pd[u->id];
    }
    pd[i] = (unsigned char)d;
    if (d && p->suse >= 0) {
      const mgBindSUse* su = &B->su[p->suse];
      char via[3 * MG_NAME_MAX] = "";
      if (!tg[i]) snprintf(via, sizeof(via), " (through '%s')", mg_bind_s(B, p->name));
      snprintf(err, errsz,
               "%s: shapes the model: %s:%d:%d: %s uses it%s, which a loaded spec cannot change "
               "(load the file again with --set %s=...)",
               name, mg_bind_s(B, su->file), su->line, su->col, mg_bind_s(B, su->key), via, name);
      goto out;
    }
  }
  /* the parameters */
  for (int o = 0; o < B->np; o++) {
    int i = order[o];
    mgParamRec* p = &B->p[i];
    if (!pd[i]) continue;
    double val = v;
    if (p->text >= 0) {
      char msg[600];
      if (tab_of(&tb, B, B->u + p->use0, p->nuse)) goto oom;
      if (mg_expr_eval(B->ex, mg_bind_s(B, p->text), &tb.t, &val, msg, sizeof(msg))) {
        param_err(&c, p, msg);
        goto out;
      }
    }
    put(&c, &p->value, val);
    if (p->slot >= 0 && p->slot < s->nparam) put(&c, &s->param_value[p->slot], val);
    if (c.oom) goto oom;
  }
  /* the bindings, in load order; each touched magnet checked when its
   * bindings end (as the loader checks it after its keys) */
  int mag = -1;
  for (int i = 0; i < B->nb; i++) {
    const mgBinding* b = &B->b[i];
    if (mag >= 0 && !(b->region == MG_BR_MAG && b->index == mag)) {
      if (mg_load_magnet_check(&s->mag[mag], err, errsz)) goto out;
      mag = -1;
    }
    int d = 0;
    for (int k = 0; k < b->nuse && !d; k++) {
      const mgBindUse* u = &B->u[b->use0 + k];
      d = u->kind == MG_BU_PARAM ? pd[u->id] : u->kind == MG_BU_REF ? bd[u->id] : 0;
    }
    if (!d) continue;
    bd[i] = 1;
    if (b->kind == MG_BK_DESC) {
      if (!have_main && main_scope(B, &msc)) goto oom;
      have_main = 1;
      if (reread(&c, &B->d[b->index], &msc)) goto out;
      if (c.oom) goto oom;
      continue;
    }
    double val;
    char msg[600];
    if (tab_of(&tb, B, B->u + b->use0, b->nuse)) goto oom;
    if (mg_expr_eval(B->ex, mg_bind_s(B, b->text), &tb.t, &val, msg, sizeof(msg))) {
      snprintf(err, errsz, "%s:%d:%d: %s: %s", mg_bind_s(B, b->file), b->line, b->col,
               mg_bind_s(B, b->key), msg);
      goto out;
    }
    if (apply(&c, b, val)) goto out;
    if (c.oom) goto oom;
    if (b->region == MG_BR_MAG && b->index < s->nmag) mag = b->index;
  }
  if (mag >= 0 && mg_load_magnet_check(&s->mag[mag], err, errsz)) goto out;
  if (c.oom) goto oom;
  ok = 1;
  rc = MG_OK;
  if (err && errsz) err[0] = 0;
  goto out;
oom:
  snprintf(err, errsz, "%s: out of memory", name);
  rc = MG_ERR_MEMORY;
out:
  finish(&c, ok);
  if (!ok && saved) { /* the old definitions (and order) */
    for (int i = 0; i < nt; i++) B->p[t[i]] = saved[i];
    if (text) {
      int bad;
      B->nu = nuse0;
      reorder(B, &bad);
    }
  }
  tab_free(&tb);
  tab_free(&msc);
  free(pd);
  free(bd);
  free(tg);
  free(order);
  free(saved);
  return rc;
}

/* the records a name addresses (*t malloc'd), with the checks common to
 * every call */
static int targets(mgSpec* s, const char* name, int** t, int* nt, char* err, size_t errsz) {
  mgSpecBind* B = mg_spec_bind(s);
  *nt = 0;
  *t = NULL;
  if (!name || !name[0]) {
    snprintf(err, errsz, "mg_spec_set: no parameter name");
    return MG_ERR_INPUT;
  }
  if (!B) {
    snprintf(err, errsz, "%s: the spec has no parameters to set (it was not loaded from a file)",
             name);
    return MG_ERR_INPUT;
  }
  if (s->nbody != B->nbody || s->nconn != B->nconn || s->nmag != B->nmag ||
      s->ncontact != B->ncontact || s->ncomfort != B->ncomfort || s->nvehicle != B->nvehicle ||
      s->track.nline != B->nline || s->nprop != B->nprop || s->nres != B->nres ||
      s->ndist != B->ndist) {
    snprintf(err, errsz, "%s: the spec's element arrays changed since it was loaded", name);
    return MG_ERR_INPUT;
  }
  *t = malloc(((size_t)B->np + 1) * sizeof(int));
  if (!*t) {
    snprintf(err, errsz, "%s: out of memory", name);
    return MG_ERR_MEMORY;
  }
  *nt = mg_bind_resolve(B, name, *t, B->np);
  if (*nt == 0) {
    mg_bind_resolve_msg(B, name, 0, err, errsz);
    return MG_ERR_INPUT;
  }
  if (!B->ex && mg_expr_create(&B->ex) != MG_OK) {
    snprintf(err, errsz, "%s: out of memory", name);
    return MG_ERR_MEMORY;
  }
  return MG_OK;
}

int mg_spec_set(mgSpec* spec, const char* name, double value, char* err, size_t errsz) {
  char ebuf[MG_LOAD_ERRSZ];
  int* t = NULL;
  int nt = 0, rc = targets(spec, name, &t, &nt, ebuf, sizeof(ebuf));
  if (rc == MG_OK && !isfinite(value)) {
    snprintf(ebuf, sizeof(ebuf), "%s: value %g is not finite", name, value);
    rc = MG_ERR_INPUT;
  }
  if (rc == MG_OK) rc = edit(spec, name, t, nt, NULL, value, ebuf, sizeof(ebuf));
  free(t);
  if (err && errsz) snprintf(err, errsz, "%s", rc == MG_OK ? "" : ebuf);
  return rc;
}

int mg_spec_set_expr(mgSpec* spec, const char* assignment, char* err, size_t errsz) {
  char ebuf[MG_LOAD_ERRSZ], buf[1024];
  const char* eq = assignment ? strchr(assignment, '=') : NULL;
  int rc = MG_ERR_INPUT;
  if (!eq || strlen(assignment) >= sizeof(buf)) {
    snprintf(ebuf, sizeof(ebuf), "mg_spec_set_expr: expected name=expression (got '%s')",
             assignment ? assignment : "(null)");
  } else {
    /* trimmed name and expression, as --set */
    snprintf(buf, sizeof(buf), "%s", assignment);
    char* e = buf + (eq - assignment);
    *e = 0;
    char* name = buf;
    while (*name == ' ' || *name == '\t') name++;
    for (char* q = e - 1; q >= name && (*q == ' ' || *q == '\t'); q--) *q = 0;
    char* val = e + 1;
    while (*val == ' ' || *val == '\t') val++;
    if (!name[0] || !val[0]) {
      snprintf(ebuf, sizeof(ebuf), "mg_spec_set_expr: expected name=expression (got '%s')",
               assignment);
    } else {
      int* t = NULL;
      int nt = 0;
      rc = targets(spec, name, &t, &nt, ebuf, sizeof(ebuf));
      if (rc == MG_OK) rc = edit(spec, name, t, nt, val, 0, ebuf, sizeof(ebuf));
      free(t);
    }
  }
  if (err && errsz) snprintf(err, errsz, "%s", rc == MG_OK ? "" : ebuf);
  return rc;
}

int mg_spec_param_find(const mgSpec* spec, const char* name, int* structural, char* err,
                       size_t errsz) {
  const mgSpecBind* B = mg_spec_bind(spec);
  if (structural) *structural = 0;
  int* t = B ? malloc(((size_t)B->np + 1) * sizeof(int)) : NULL;
  int n = t && name ? mg_bind_resolve(B, name, t, B->np) : 0;
  if (n == 0) {
    if (err && errsz) {
      if (!B)
        snprintf(err, errsz, "%s: the spec has no parameters (it was not loaded from a file)",
                 name ? name : "");
      else
        mg_bind_resolve_msg(B, name ? name : "", 0, err, errsz);
    }
    free(t);
    return 0;
  }
  /* structural: a structural mark on a record that depends on a target */
  unsigned char* pd = calloc((size_t)B->np + 1, 1);
  int* order = malloc(((size_t)B->np + 1) * sizeof(int));
  int st = 0;
  if (pd && order && !eval_order(B, order)) {
    for (int i = 0; i < n; i++) pd[t[i]] = 1;
    for (int o = 0; o < B->np && !st; o++) {
      const mgParamRec* p = &B->p[order[o]];
      int d = pd[order[o]];
      for (int k = 0; k < p->nuse && !d; k++) {
        const mgBindUse* u = &B->u[p->use0 + k];
        d = u->kind == MG_BU_PARAM && pd[u->id];
      }
      pd[order[o]] = (unsigned char)d;
      st = d && p->suse >= 0;
    }
  } else {
    st = 1; /* cannot tell: a reload is always right */
  }
  if (structural) *structural = st;
  if (err && errsz) err[0] = 0;
  free(pd);
  free(order);
  free(t);
  return n;
}
