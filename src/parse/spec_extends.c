/* `extends: FILE`: a model file as a variant of another (docs/model-format.md,
 * "extends"). The base file's document (its own `extends:` resolved first)
 * is merged with this file's keys, at the level of the YAML tree:
 *
 *   parameters, scenario, solver, track   merged key by key (this file's
 *                                         value of a key replaces the base's)
 *   include, bodies, connections,         the base's items, then this file's
 *   magnets, contacts
 *   any other key (description, vehicles) this file's replaces the base's
 *
 * Every node keeps its file and position, so messages point into the file
 * the text came from, and relative file names (include, geometry, tables)
 * are taken relative to the file that names them. */
#define _XOPEN_SOURCE 700 /* realpath */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parse/spec_internal.h"

static const char* const merged_maps[] = {"parameters", "scenario", "solver", "track", NULL};
static const char* const merged_lists[] = {"include", "bodies",   "connections",
                                           "magnets", "contacts", "disturbances", NULL};

static int in_list(const char* k, const char* const* l) {
  for (int i = 0; l[i]; i++)
    if (!strcmp(k, l[i])) return 1;
  return 0;
}

/* a synthetic collection of capacity n at the position of `at` (kept in x) */
static mgYNode* syn_new(mgExtends* x, mgtYKind kind, const mgYNode* at, int n) {
  if (x->nsyn == x->capsyn) {
    int cap = x->capsyn ? 2 * x->capsyn : 8;
    mgYNode** s = realloc(x->syn, (size_t)cap * sizeof(*s));
    if (!s) return NULL;
    x->syn = s;
    x->capsyn = cap;
  }
  mgYNode* nd = calloc(1, sizeof(*nd));
  if (!nd) return NULL;
  x->syn[x->nsyn++] = nd;
  nd->kind = kind;
  nd->file = at->file;
  nd->line = at->line;
  nd->col = at->col;
  nd->item = calloc((size_t)n + 1, sizeof(*nd->item));
  if (!nd->item) return NULL;
  if (kind == MG_YMAP) {
    nd->key = calloc((size_t)n + 1, sizeof(*nd->key));
    nd->key_line = calloc((size_t)n + 1, sizeof(int));
    nd->key_col = calloc((size_t)n + 1, sizeof(int));
    nd->used = calloc((size_t)n + 1, 1);
    if (!nd->key || !nd->key_line || !nd->key_col || !nd->used) return NULL;
  }
  return nd;
}

/* append entry i of map m (key and value) to the synthetic map r */
static void push_entry(mgYNode* r, const mgYNode* m, int i, mgYNode* value) {
  r->key[r->n] = m->key[i];
  r->key_line[r->n] = m->key_line[i];
  r->key_col[r->n] = m->key_col[i];
  r->item[r->n++] = value ? value : m->item[i];
}

/* base's keys with over's values replacing them, then over's new keys */
static mgYNode* merge_map(mgExtends* x, const mgYNode* base, const mgYNode* over) {
  mgYNode* r = syn_new(x, MG_YMAP, over, base->n + over->n);
  if (!r) return NULL;
  for (int i = 0; i < base->n; i++) {
    int j = mg_ymap_find(over, base->key[i]);
    if (j < 0)
      push_entry(r, base, i, NULL);
    else
      push_entry(r, over, j, NULL);
  }
  for (int j = 0; j < over->n; j++)
    if (mg_ymap_find(base, over->key[j]) < 0) push_entry(r, over, j, NULL);
  return r;
}

static mgYNode* concat_seq(mgExtends* x, const mgYNode* base, const mgYNode* over) {
  mgYNode* r = syn_new(x, MG_YSEQ, over, base->n + over->n);
  if (!r) return NULL;
  for (int i = 0; i < base->n; i++) r->item[r->n++] = base->item[i];
  for (int i = 0; i < over->n; i++) r->item[r->n++] = over->item[i];
  return r;
}

/* the root of `over` (a file with extends:) merged over the root of base */
static mgYNode* merge_root(mgExtends* x, const mgYNode* base, mgYNode* over) {
  mgYNode* r = syn_new(x, MG_YMAP, over, base->n + over->n);
  if (!r) return NULL;
  for (int i = 0; i < base->n; i++) {
    const char* k = base->key[i];
    int j = mg_ymap_find(over, k);
    if (j < 0) {
      push_entry(r, base, i, NULL);
      continue;
    }
    const mgYNode* b = base->item[i];
    const mgYNode* o = over->item[j];
    mgYNode* v = NULL;
    if (in_list(k, merged_maps) && b->kind == MG_YMAP && o->kind == MG_YMAP)
      v = merge_map(x, b, o);
    else if (in_list(k, merged_lists) && b->kind == MG_YSEQ && o->kind == MG_YSEQ)
      v = concat_seq(x, b, o);
    else
      v = over->item[j];
    if (!v) return NULL;
    push_entry(r, over, j, v);
  }
  for (int j = 0; j < over->n; j++)
    if (strcmp(over->key[j], "extends") && mg_ymap_find(base, over->key[j]) < 0)
      push_entry(r, over, j, NULL);
  return r;
}

mgYNode* mg_load_extends(mgLoad* L, mgYDoc* doc, const char* canon, mgExtends* x) {
  mgYNode* root = doc->root;
  char* chain[MG_INCLUDE_DEPTH_MAX + 2];
  int nchain = 0;
  chain[nchain++] = canon ? realpath(canon, NULL) : NULL;
  mgYNode* res = root;
  /* the chain of files, this one first */
  mgYNode* roots[MG_INCLUDE_DEPTH_MAX + 2];
  int nroot = 0;
  roots[nroot++] = root;
  mgYNode* cur = root;
  int ok = 1;
  while (ok && cur->kind == MG_YMAP && mg_ymap_find(cur, "extends") >= 0) {
    mgYNode* en = mg_ymap_get(cur, "extends");
    if (en->kind != MG_YSCALAR || !en->str[0]) {
      mg_yerr(en, "extends", L->err, MG_LOAD_ERRSZ, "expected a file name");
      ok = 0;
      break;
    }
    if (nroot > MG_INCLUDE_DEPTH_MAX) {
      mg_yerr(en, "extends", L->err, MG_LOAD_ERRSZ, "extends nested deeper than %d",
              MG_INCLUDE_DEPTH_MAX);
      ok = 0;
      break;
    }
    /* relative to the file that names it */
    char path[2048];
    const char* slash = strrchr(en->file, '/');
    if (en->str[0] == '/' || !slash)
      snprintf(path, sizeof(path), "%s", en->str);
    else
      snprintf(path, sizeof(path), "%.*s/%s", (int)(slash - en->file), en->file, en->str);
    char* c = realpath(path, NULL);
    if (!c) {
      mg_yerr(en, "extends", L->err, MG_LOAD_ERRSZ, "cannot open '%s'", path);
      ok = 0;
      break;
    }
    for (int i = 0; i < nchain && ok; i++)
      if (chain[i] && !strcmp(chain[i], c)) {
        mg_yerr(en, "extends", L->err, MG_LOAD_ERRSZ, "extends cycle through '%s'", en->str);
        ok = 0;
      }
    chain[nchain++] = c;
    if (!ok) break;
    mgYDoc* bd = mg_ydoc_load_at(path, en, "extends", L->err, MG_LOAD_ERRSZ);
    if (!bd) {
      ok = 0;
      break;
    }
    x->doc[x->ndoc++] = bd;
    if (bd->root->kind != MG_YMAP) {
      mg_yerr(bd->root, "model", L->err, MG_LOAD_ERRSZ, "the model file must be a YAML map");
      ok = 0;
      break;
    }
    roots[nroot++] = cur = bd->root;
  }
  /* merge from the last base up */
  if (ok && nroot > 1) {
    res = roots[nroot - 1];
    for (int i = nroot - 2; i >= 0 && res; i--) res = merge_root(x, res, roots[i]);
    if (!res) mg_yerr(root, "extends", L->err, MG_LOAD_ERRSZ, "out of memory");
  }
  for (int i = 0; i < nchain; i++) free(chain[i]);
  return ok ? res : NULL;
}

void mg_load_extends_free(mgExtends* x) {
  for (int i = 0; i < x->nsyn; i++) {
    mgYNode* nd = x->syn[i];
    free(nd->item);
    free(nd->key);
    free(nd->key_line);
    free(nd->key_col);
    free(nd->used);
    free(nd);
  }
  free(x->syn);
  for (int i = 0; i < x->ndoc; i++) mg_ydoc_free(x->doc[i]);
  memset(x, 0, sizeof(*x));
}
