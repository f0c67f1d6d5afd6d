/* The binding store of a spec (spec_bind.h): growth, strings, copy, free,
 * the destination of a binding, and the parameters a name addresses. */
#include "parse/spec_bind.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parse/spec_internal.h"

/* make room for one more of n elements of size sz in *arr (capacity *cap) */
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

int mg_bind_str(mgSpecBind* B, const char* s) {
  int len = (int)strlen(s) + 1;
  if (grow((void**)&B->pool, &B->cappool, B->npool, len, 1)) return -1;
  memcpy(B->pool + B->npool, s, (size_t)len);
  B->npool += len;
  return B->npool - len;
}

int mg_bind_add_uses(mgSpecBind* B, const mgBindUse* u, int n) {
  if (n <= 0) return B->nu;
  if (grow((void**)&B->u, &B->capu, B->nu, n, sizeof(*u))) return -1;
  memcpy(B->u + B->nu, u, (size_t)n * sizeof(*u));
  B->nu += n;
  return B->nu - n;
}

int mg_bind_add(mgSpecBind* B, const mgBinding* b) {
  if (grow((void**)&B->b, &B->capb, B->nb, 1, sizeof(*b))) return -1;
  B->b[B->nb] = *b;
  return B->nb++;
}

int mg_bind_add_aux(mgSpecBind* B, const double* v, int n) {
  if (grow((void**)&B->aux, &B->capaux, B->naux, n, sizeof(double))) return -1;
  memcpy(B->aux + B->naux, v, (size_t)n * sizeof(double));
  B->naux += n;
  return B->naux - n;
}

void mg_bind_free(mgSpecBind* B) {
  if (!B) return;
  for (int i = 0; i < B->nd; i++) mg_ydoc_free(B->d[i].doc);
  free(B->b);
  free(B->u);
  free(B->p);
  free(B->su);
  free(B->inst);
  free(B->d);
  free(B->aux);
  free(B->pool);
  mg_expr_free(B->ex);
  free(B);
}

static void* dup(const void* a, int n, size_t sz, int* ok) {
  if (n <= 0 || !a) return NULL;
  void* d = malloc((size_t)n * sz);
  if (!d)
    *ok = 0;
  else
    memcpy(d, a, (size_t)n * sz);
  return d;
}

mgSpecBind* mg_bind_copy(const mgSpecBind* B) {
  mgSpecBind* c = calloc(1, sizeof(*c));
  if (!c) return NULL;
  int ok = 1;
  *c = *B;
  c->ex = NULL;
  c->capb = B->nb, c->capu = B->nu, c->capp = B->np, c->caps = B->ns;
  c->capi = B->ni, c->capd = B->nd, c->capaux = B->naux, c->cappool = B->npool;
  c->b = dup(B->b, B->nb, sizeof(*B->b), &ok);
  c->u = dup(B->u, B->nu, sizeof(*B->u), &ok);
  c->p = dup(B->p, B->np, sizeof(*B->p), &ok);
  c->su = dup(B->su, B->ns, sizeof(*B->su), &ok);
  c->inst = dup(B->inst, B->ni, sizeof(*B->inst), &ok);
  c->aux = dup(B->aux, B->naux, sizeof(double), &ok);
  c->pool = dup(B->pool, B->npool, 1, &ok);
  c->d = dup(B->d, B->nd, sizeof(*B->d), &ok);
  for (int i = 0; c->d && i < B->nd; i++) {
    c->d[i].doc = mg_ydoc_clone(B->d[i].doc->root);
    if (!c->d[i].doc) ok = 0;
  }
  if (!c->d) c->nd = 0;
  if (!ok) {
    mg_bind_free(c);
    return NULL;
  }
  return c;
}

mgSpecBind* mg_spec_bind(const mgSpec* spec) {
  const mgSpecArena* a = spec ? spec->arena : NULL;
  return a ? a->bind : NULL;
}

double* mg_bind_dest(mgSpec* s, mgSpecBind* B, int region, int index, int off) {
  char* base = NULL;
  switch (region) {
    case MG_BR_SPEC:
      return (double*)((char*)s + off);
    case MG_BR_BODY:
      base = index < s->nbody ? (char*)&s->body[index] : NULL;
      break;
    case MG_BR_CONN:
      base = index < s->nconn ? (char*)&s->conn[index] : NULL;
      break;
    case MG_BR_MAG:
      base = index < s->nmag ? (char*)&s->mag[index] : NULL;
      break;
    case MG_BR_CONTACT:
      base = index < s->ncontact ? (char*)&s->contact[index] : NULL;
      break;
    case MG_BR_COMFORT:
      base = index < s->ncomfort ? (char*)&s->comfort[index] : NULL;
      break;
    case MG_BR_VEHICLE:
      base = index < s->nvehicle ? (char*)&s->vehicle[index] : NULL;
      break;
    case MG_BR_LINE:
      base = index < s->track.nline ? (char*)&s->track.line[index] : NULL;
      break;
    case MG_BR_PROP:
      base = index < s->nprop ? (char*)&s->prop[index] : NULL;
      break;
    case MG_BR_RES:
      base = index < s->nres ? (char*)&s->res[index] : NULL;
      break;
    case MG_BR_DIST:
      base = index < s->ndist ? (char*)&s->dist[index] : NULL;
      break;
    case MG_BR_MAGPT:
      return index < s->nmag && off < 3 * s->mag[index].npoint ? &s->mag[index].point[off] : NULL;
    case MG_BR_CONTPT:
      return index < s->ncontact && off < 3 * s->contact[index].npoint
                 ? &s->contact[index].point[off]
                 : NULL;
    case MG_BR_PROFV:
      return index >= 0 && index < s->nvehicle && off < s->vehicle[index].nprofile
                 ? &s->vehicle[index].profile_v[off]
                 : NULL;
    case MG_BR_AUX:
      return off < B->naux ? &B->aux[off] : NULL;
    default:
      return NULL;
  }
  return base && index >= 0 ? (double*)(base + off) : NULL;
}

/* ---- resolving names (the --set rule) */

int mg_bind_resolve(const mgSpecBind* B, const char* name, int* out, int max) {
  int n = 0;
  if (!B) return 0;
  if (strchr(name, '.')) { /* PREFIX.name: one include instance */
    for (int i = 0; i < B->np && n < max; i++)
      if (B->p[i].inst > 0 && !strcmp(mg_bind_s(B, B->p[i].name), name)) out[n++] = i;
    return n;
  }
  for (int i = 0; i < B->np && n < max; i++) /* a parameter of the main file */
    if (B->p[i].inst == 0 && !strcmp(mg_bind_s(B, B->p[i].base), name)) out[n++] = i;
  if (n) return n;
  for (int i = 0; i < B->np && n < max; i++) /* else every included file that has it */
    if (B->p[i].inst > 0 && !strcmp(mg_bind_s(B, B->p[i].base), name)) out[n++] = i;
  return n;
}

void mg_bind_resolve_msg(const mgSpecBind* B, const char* name, int cli, char* msg, size_t n) {
  const char* dot = strrchr(name, '.');
  const char* base = dot ? dot + 1 : name;
  int first = -1, last = -1, count = 0;
  for (int i = 0; B && i < B->np; i++)
    if (B->p[i].inst > 0 && !strcmp(mg_bind_s(B, B->p[i].base), base)) {
      if (first < 0) first = i;
      last = i;
      count++;
    }
  if (count > 0) {
    const char* q1 = mg_bind_s(B, B->p[first].name);
    const char* qn = mg_bind_s(B, B->p[last].name);
    const char* file = mg_bind_s(B, B->inst[B->p[first].inst].file);
    const char* f = strrchr(file, '/');
    char use[3 * MG_NAME_MAX];
    if (cli)
      snprintf(use, sizeof(use), "--set %s=...", q1);
    else
      snprintf(use, sizeof(use), "'%s'", q1);
    if (count == 1)
      snprintf(msg, n,
               "unknown parameter '%s': '%s' is a parameter of the included file %s: use %s", name,
               base, f ? f + 1 : file, use);
    else
      snprintf(msg, n,
               "unknown parameter '%s': '%s' is a parameter of the included file %s: use %s "
               "(%d instances: %s ... %s)",
               name, base, f ? f + 1 : file, use, count, q1, qn);
    return;
  }
  /* did you mean: the main file's names and the included files' names */
  int np = B ? B->np : 0;
  const char** list = malloc((size_t)(2 * np + 1) * sizeof(char*));
  const char* s = NULL;
  if (list) {
    int k = 0;
    for (int i = 0; i < np; i++) {
      list[k++] = mg_bind_s(B, B->p[i].inst == 0 ? B->p[i].base : B->p[i].name);
      if (B->p[i].inst > 0 && !dot) list[k++] = mg_bind_s(B, B->p[i].base);
    }
    list[k] = NULL;
    s = mg_did_you_mean(name, list);
  }
  if (s)
    snprintf(msg, n, "unknown parameter '%s' (did you mean '%s'?)", name, s);
  else
    snprintf(msg, n, "unknown parameter '%s'", name);
  free(list);
}
