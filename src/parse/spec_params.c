/* The `parameters:` section: order-independent resolution by repeated passes,
 * include-entry overrides and `--set` overrides (the rule of
 * docs/model-format.md, "parameters": PREFIX.name for one include instance,
 * an unqualified name for the main file, else for every included file that
 * defines it), cycle detection; each parameter is recorded with the names
 * its definition uses (spec_bind.h). */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parse/spec_internal.h"
#include "parse/strmap.h"

typedef struct {
  const char* name;
  const char* text;    /* expression (or number) */
  const mgYNode* node; /* value node, NULL for predefined g */
  int from_set;        /* text comes from --set */
  const char* set_name; /* the --set name as given */
  int has_value;       /* value given (include override) */
  double value;
  int pend;          /* include override: its pending evaluation, -1 */
  const char* ofile; /* include override: position of its key */
  int oline, ocol;
  int done;
  int u0, nu; /* uses of the definition (spec_bind_load.c) */
} Def;

static int is_ident(const char* s) {
  if (!isalpha((unsigned char)s[0]) && s[0] != '_') return 0;
  for (; *s; s++)
    if (!isalnum((unsigned char)*s) && *s != '_') return 0;
  return 1;
}

/* error at a definition (its value node, or --set) */
static int def_err(mgLoad* L, const Def* d, const char* msg) {
  if (d->from_set || !d->node)
    snprintf(L->err, MG_LOAD_ERRSZ, "--set: %s: %s", d->set_name ? d->set_name : d->name, msg);
  else
    mg_yerr(d->node, d->name, L->err, MG_LOAD_ERRSZ, "%s", msg);
  return -1;
}

/* the definitions by name (hashed: a file may define 10^5 parameters) */
static int def_find(const mgStrMap* names, const char* name) { return mg_strmap_get(names, name); }

static int apply_overrides(mgLoad* L, Def* d, int n, const mgStrMap* dmap,
                           const mgParamOverride* ov, int nov) {
  const char** names = malloc((size_t)(n + 1) * sizeof(char*));
  if (!names) return mg_yerr(NULL, "parameters", L->err, MG_LOAD_ERRSZ, "out of memory");
  for (int i = 0; i < n; i++) names[i] = d[i].name;
  names[n] = NULL;
  int rc = 0;
  for (int k = 0; k < nov && !rc; k++) {
    int i = def_find(dmap, ov[k].name);
    if (i < 0) {
      const char* s = mg_did_you_mean(ov[k].name, names);
      char hint[128] = "";
      if (s) snprintf(hint, sizeof(hint), " (did you mean '%s'?)", s);
      if (!ov[k].file)
        snprintf(L->err, MG_LOAD_ERRSZ, "--set: unknown parameter '%s'%s", ov[k].name, hint);
      else
        snprintf(L->err, MG_LOAD_ERRSZ, "%s:%d:%d: %s: not a parameter of '%s'%s", ov[k].file,
                 ov[k].line, ov[k].col, ov[k].name, L->file, hint);
      rc = -1;
      break;
    }
    if (ov[k].has_value) {
      d[i].has_value = 1;
      d[i].value = ov[k].value;
      d[i].pend = ov[k].pend;
      d[i].ofile = ov[k].file;
      d[i].oline = ov[k].line;
      d[i].ocol = ov[k].col;
    } else {
      d[i].text = ov[k].text;
      d[i].from_set = 1;
    }
  }
  free(names);
  return rc;
}

/* the include prefix without its final '.' (the qualifier of PREFIX.name) */
void mg_load_qualifier(const char* prefix, char* out, size_t n) {
  size_t len = strlen(prefix);
  if (len > 0 && prefix[len - 1] == '.') len--;
  snprintf(out, n, "%.*s", (int)len, prefix);
}

/* the --set entries that name a parameter of this file (last one wins) */
static void apply_sets(mgLoad* L, Def* d, int n) {
  char q[MG_NAME_MAX];
  mg_load_qualifier(L->main ? "" : L->prefix, q, sizeof(q));
  size_t ql = strlen(q);
  for (int k = 0; k < L->ngset; k++) {
    mgParamOverride* o = &L->gset[k];
    int qualified = strchr(o->name, '.') != NULL;
    for (int i = 0; i < n; i++) {
      int hit;
      if (L->main)
        hit = !strcmp(o->name, d[i].name);
      else if (qualified)
        hit = ql > 0 && !strncmp(o->name, q, ql) && o->name[ql] == '.' &&
              !strcmp(o->name + ql + 1, d[i].name);
      else
        hit = !o->main_hit && !strcmp(o->name, d[i].name);
      if (!hit) continue;
      d[i].text = o->text;
      d[i].from_set = 1;
      d[i].set_name = o->name;
      d[i].has_value = 0;
      d[i].pend = -1;
      o->nmatch++;
      if (L->main) o->main_hit = 1;
    }
  }
}

/* unresolved: report an undefined name or a cycle */
static int report_unresolved(mgLoad* L, Def* d, int n, const mgStrMap* dmap,
                             const mgParamTable* t) {
  int first = -1;
  for (int i = 0; i < n && first < 0; i++)
    if (!d[i].done) first = i;
  int* seen = calloc((size_t)n, sizeof(int));
  int* chain = malloc((size_t)n * sizeof(int) + sizeof(int)); /* definition at each step */
  if (!seen || !chain) {
    free(seen);
    free(chain);
    return def_err(L, &d[first], "out of memory");
  }
  int cur = first, step = 1, rc = -1;
  char miss[128], msg[600];
  for (;;) {
    chain[step] = cur;
    seen[cur] = step++;
    if (mg_expr_missing(L->ex, d[cur].text, t, miss, sizeof(miss)) != 1) { /* cannot happen */
      rc = def_err(L, &d[cur], "cannot resolve parameter");
      break;
    }
    int nx = def_find(dmap, miss);
    if (nx < 0) {
      snprintf(msg, sizeof(msg), "undefined parameter '%s' in '%s'", miss, d[cur].text);
      rc = def_err(L, &d[cur], msg);
      break;
    }
    if (seen[nx]) {
      /* cycle nx -> ... -> cur -> nx, in chain order */
      size_t o = 0;
      o += (size_t)snprintf(msg + o, sizeof(msg) - o, "circular parameter definition ");
      for (int s = seen[nx]; s < step && o < sizeof(msg); s++)
        o += (size_t)snprintf(msg + o, sizeof(msg) - o, "%s -> ", d[chain[s]].name);
      if (o < sizeof(msg)) snprintf(msg + o, sizeof(msg) - o, "%s", d[nx].name);
      rc = def_err(L, &d[nx], msg);
      break;
    }
    cur = nx;
  }
  free(seen);
  free(chain);
  return rc;
}

int mg_load_params(mgLoad* L, mgYNode* map, const mgParamOverride* ov, int nov, mgParamTable* out,
                   int** gid) {
  memset(out, 0, sizeof(*out));
  *gid = NULL;
  if (map && mg_load_want_map(L, map, "parameters")) return -1;
  int nmap = map ? map->n : 0;
  Def* d = calloc((size_t)nmap + 1, sizeof(Def));
  if (!d) return mg_yerr(map, "parameters", L->err, MG_LOAD_ERRSZ, "out of memory");
  int n = 0, rc = -1;
  int* tdef = NULL; /* definition of each entry of the resolution table */
  mgStrMap dmap = {0, 0, NULL, NULL};
  for (int i = 0; i <= nmap; i++) d[i].pend = -1;
  if (mg_ymap_find(map, "g") < 0) {
    d[n].name = "g";
    d[n].text = "9.81";
    n++;
  }
  for (int i = 0; i < nmap; i++) {
    const char* key = map->key[i];
    const mgYNode* v = map->item[i];
    map->used[i] = 1;
    if (!is_ident(key)) {
      mg_yerr_key(map, key, L->err, MG_LOAD_ERRSZ,
                  "invalid parameter name (letters, digits and _, not starting with a digit)");
      goto done;
    }
    if (strcmp(key, "pi") == 0 || strcmp(key, "e") == 0) {
      mg_yerr_key(map, key, L->err, MG_LOAD_ERRSZ, "'%s' is a predefined constant", key);
      goto done;
    }
    if (v->kind != MG_YSCALAR || !v->str[0]) {
      mg_yerr(v, key, L->err, MG_LOAD_ERRSZ, "expected a number or expression");
      goto done;
    }
    d[n].name = key;
    d[n].text = v->str;
    d[n].node = v;
    n++;
  }
  for (int i = 0; i < n; i++)
    if (mg_strmap_put(&dmap, d[i].name, i)) {
      mg_yerr(map, "parameters", L->err, MG_LOAD_ERRSZ, "out of memory");
      goto done;
    }
  if (apply_overrides(L, d, n, &dmap, ov, nov)) goto done;
  apply_sets(L, d, n);
  char qual[MG_NAME_MAX];
  mg_load_qualifier(L->main ? "" : L->prefix, qual, sizeof(qual));
  int first = mg_bind_inst(L, qual, L->file, n);
  tdef = malloc((size_t)(n + 1) * sizeof(int));
  *gid = malloc((size_t)(n + 1) * sizeof(int));
  if (first < 0 || !tdef || !*gid) {
    mg_yerr(map, "parameters", L->err, MG_LOAD_ERRSZ, "out of memory");
    goto done;
  }

  /* resolution in dependency order: a definition whose first undefined name
   * is another definition waits on a stack until that one is resolved (each
   * definition is evaluated once, so a chain of 10^5 parameters in any order
   * takes linear time); a chain that ends in an undefined name or a cycle
   * fails as a whole and is reported below */
  mgParamTable t = {0};
  int left = n, sp = 0;
  char miss[128], msg[600];
  int* stack = malloc((size_t)(n + 1) * sizeof(int));
  unsigned char* state = calloc((size_t)n + 1, 1); /* 0 new, 1 on the stack, 2 done, 3 failed */
  if (!stack || !state) {
    free(stack);
    free(state);
    mg_yerr(map, "parameters", L->err, MG_LOAD_ERRSZ, "out of memory");
    goto done;
  }
  for (int i0 = 0; i0 < n; i0++) {
    if (state[i0]) continue;
    stack[sp++] = i0;
    state[i0] = 1;
    while (sp) {
      int i = stack[sp - 1];
      double v = d[i].value;
      if (!d[i].has_value) {
        if (mg_expr_missing(L->ex, d[i].text, &t, miss, sizeof(miss)) == 1) {
          int j = def_find(&dmap, miss);
          if (j >= 0 && state[j] == 0) {
            stack[sp++] = j;
            state[j] = 1;
            continue;
          }
          while (sp) state[stack[--sp]] = 3;
          break;
        }
        if (mg_expr_eval(L->ex, d[i].text, &t, &v, msg, sizeof(msg))) {
          def_err(L, &d[i], msg);
          goto fail;
        }
        const int* used;
        int nused = mg_expr_used(L->ex, &used);
        if (nused < 0 || mg_bind_param_uses(L, used, nused, tdef, first, &d[i].u0, &d[i].nu)) {
          def_err(L, &d[i], "out of memory");
          goto fail;
        }
      }
      tdef[t.n] = i;
      mg_bind_param_order(L, first + i);
      if (mg_param_set(&t, d[i].name, v)) {
        def_err(L, &d[i], "out of memory");
        goto fail;
      }
      d[i].value = v;
      d[i].done = 1;
      state[i] = 2;
      left--;
      sp--;
    }
  }
  free(stack);
  free(state);
  if (left) {
    report_unresolved(L, d, n, &dmap, &t);
    mg_param_free(&t);
    goto done;
  }
  mg_param_free(&t);
  /* definition order */
  for (int i = 0; i < n; i++) {
    if (mg_param_set(out, d[i].name, d[i].value)) {
      def_err(L, &d[i], "out of memory");
      goto done;
    }
    (*gid)[i] = first + i;
    const char* f = d[i].from_set    ? NULL
                    : d[i].has_value ? d[i].ofile
                    : d[i].node      ? d[i].node->file
                                     : NULL;
    int line = d[i].has_value ? d[i].oline : d[i].node ? d[i].node->line : 0;
    int col = d[i].has_value ? d[i].ocol : d[i].node ? d[i].node->col : 0;
    mg_bind_param(L, first + i, qual[0] ? qual : "", d[i].name, d[i].value, d[i].text, d[i].u0,
                  d[i].has_value ? 0 : d[i].nu, d[i].has_value ? d[i].pend : -1, f, line, col);
  }
  rc = 0;
  goto done;
fail:
  free(stack);
  free(state);
  mg_param_free(&t);
done:
  mg_strmap_free(&dmap);
  if (rc) {
    mg_param_free(out);
    free(*gid);
    *gid = NULL;
  }
  free(tdef);
  free(d);
  return rc;
}
