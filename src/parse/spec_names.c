/* The loader's element names, hashed (spec_internal.h), and the budget of
 * element instances (limits.h: MG_LIMIT_INSTANCES). */
#include <stdio.h>
#include <stdlib.h>

#include "maglev/limits.h"
#include "parse/spec_internal.h"
#include "parse/strmap.h"

int mg_load_name_find(const mgLoad* L, int kind, const char* name) {
  return L->names ? mg_strmap_get(&L->names[kind], name) : -1;
}

int mg_load_name_add(mgLoad* L, int kind, const char* name, int index, const mgYNode* node) {
  if (!L->names && !(L->names = calloc(MG_LN_COUNT, sizeof(*L->names))))
    return mg_yerr(node, "name", L->err, MG_LOAD_ERRSZ, "out of memory");
  if (mg_strmap_put(&L->names[kind], name, index))
    return mg_yerr(node, "name", L->err, MG_LOAD_ERRSZ, "out of memory");
  return 0;
}

void mg_load_names_free(mgLoad* L) {
  if (!L->names) return;
  for (int k = 0; k < MG_LN_COUNT; k++) mg_strmap_free(&L->names[k]);
  free(L->names);
  L->names = NULL;
}

int mg_load_instance(mgLoad* L, const mgYNode* node, const char* key) {
  if (++L->ninst <= MG_LIMIT_INSTANCES) return 0;
  return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ,
                 "the model's elements after repeat and include exceed the limit of %ld "
                 "instances in total (MG_LIMIT_INSTANCES)",
                 MG_LIMIT_INSTANCES);
}
