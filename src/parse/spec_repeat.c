/* Lists of elements and `repeat:` expansion.
 *
 *   repeat: {count: N, index: q, from: 1}      one loop
 *   repeat: [{count: 2, index: s}, {count: 5, index: b}]   nested, first outermost
 *
 * The index variables are pushed into the parameter scope for every instance
 * (inner counts may use outer indices) and popped afterwards. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "maglev/limits.h"
#include "parse/spec_internal.h"

#define MG_REPEAT_MAX MG_LIMIT_INSTANCES /* instances per repeat level (and in total) */

static const char* const repeat_keys[] = {"count", "index", "from", NULL};

/* one instance: its values are claimed among the evaluations it makes; it
 * counts against the budget of instances (blamed on `at`, `key`) */
static int call(mgLoad* L, mgLoadElemFn fn, mgYNode* elem, int index, const mgYNode* at,
                const char* key) {
  if (mg_load_instance(L, at, key)) return -1;
  int old = L->pend_base;
  L->pend_base = mg_bind_npending(L);
  int rc = fn(L, elem, index);
  L->pend_base = old;
  return rc;
}

static int run_level(mgLoad* L, mgYNode* elem, int index, mgYNode* const* lev, int nlev,
                     mgLoadElemFn fn) {
  if (nlev == 0) /* blamed on the innermost count */
    return call(L, fn, elem, index, mg_ymap_get(lev[-1], "count"), "count");
  mgYNode* r = lev[0];
  if (mg_load_want_map(L, r, "repeat") || mg_load_keys(L, r, repeat_keys, "repeat")) return -1;
  double count, from;
  if (mg_load_num(L, r, "count", 0, MG_LD_REQUIRED | MG_LD_INTEGER, "repeat", &count) ||
      mg_load_num(L, r, "from", 1, MG_LD_INTEGER, "repeat", &from))
    return -1;
  if (count < 1)
    return mg_yerr(mg_ymap_get(r, "count"), "count", L->err, MG_LOAD_ERRSZ,
                   "must be a positive integer (got %g)", count);
  if (count > MG_REPEAT_MAX)
    return mg_yerr(mg_ymap_get(r, "count"), "count", L->err, MG_LOAD_ERRSZ,
                   "too large (got %g, max %ld)", count, MG_REPEAT_MAX);
  const char* idx = "i";
  const mgYNode* in = NULL;
  if (mg_load_str(L, r, "index", 0, "repeat", &in, &idx)) return -1;
  if (!idx) idx = "i";
  int ok = isalpha((unsigned char)idx[0]) || idx[0] == '_';
  for (const char* s = idx; *s; s++)
    if (!isalnum((unsigned char)*s) && *s != '_') ok = 0;
  if (!ok)
    return mg_yerr(in, "index", L->err, MG_LOAD_ERRSZ, "invalid index variable name '%s'", idx);
  if (strcmp(idx, "e") == 0 || strcmp(idx, "pi") == 0)
    return mg_yerr(in, "index", L->err, MG_LOAD_ERRSZ, "'%s' is a predefined constant", idx);
  for (long k = 0; k < (long)count; k++) {
    if (mg_param_push(L->par, idx, from + (double)k))
      return mg_yerr(r, "repeat", L->err, MG_LOAD_ERRSZ, "out of memory");
    int rc = run_level(L, elem, index, lev + 1, nlev - 1, fn);
    mg_param_pop(L->par, 1);
    if (rc) return rc;
  }
  return 0;
}

int mg_load_list(mgLoad* L, mgYNode* list, const char* key, mgLoadElemFn fn) {
  if (!list) return 0;
  if (mg_load_want_seq(L, list, key)) return -1;
  for (int i = 0; i < list->n; i++) {
    mgYNode* it = list->item[i];
    if (it->kind != MG_YMAP) {
      if (strcmp(key, "include") == 0 && it->kind == MG_YSCALAR) {
        if (call(L, fn, it, i, it, key)) return -1;
        continue;
      }
      return mg_yerr(it, key, L->err, MG_LOAD_ERRSZ, "expected a map for each element");
    }
    mgYNode* r = mg_ymap_get(it, "repeat");
    int rc;
    if (!r)
      rc = call(L, fn, it, i, it, key);
    else if (r->kind == MG_YSEQ) {
      if (r->n == 0) return mg_yerr(r, "repeat", L->err, MG_LOAD_ERRSZ, "empty repeat list");
      rc = run_level(L, it, i, r->item, r->n, fn);
    } else
      rc = run_level(L, it, i, &r, 1, fn);
    if (rc) return rc;
  }
  return 0;
}
