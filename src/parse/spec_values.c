/* Scalar, vector, boolean, name and reference readers of the model loader.
 * Each reports errors at the offending value's position. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parse/spec_internal.h"

/* ASCII case-insensitive comparison (strcasecmp is not C11) */
static int strcasecmp_ascii(const char* a, const char* b) {
  for (;; a++, b++) {
    int ca = tolower((unsigned char)*a), cb = tolower((unsigned char)*b);
    if (ca != cb || !ca) return ca - cb;
  }
}

void mg_load_context(char* out, size_t n, const char* kind, const char* name, int index) {
  if (name && name[0])
    snprintf(out, n, "%s '%s'", kind, name);
  else
    snprintf(out, n, "%s #%d", kind, index + 1);
}

mgSrcLoc mg_load_loc(const mgLoad* L, const mgYNode* node) {
  mgSrcLoc s = {L->file, node ? node->line : 0, node ? node->col : 0};
  /* a node of another file (extends:): that file's name, kept in the arena */
  if (node && node->file && strcmp(node->file, L->file)) {
    const char* f = mg_load_arena_str(L->spec, node->file);
    if (f) s.file = f;
  }
  return s;
}

static const char* kind_name(const mgYNode* node) { return mg_ynode_kind_name(node); }

mgScope mg_load_scope(const mgLoad* L) {
  mgScope sc = {L->ex, L->par, L->rec ? mg_bind_note : NULL, (void*)L};
  return sc;
}

int mg_load_eval(mgLoad* L, const mgYNode* node, const char* key, const char* text, double* out,
                 char* msg, size_t msgsz) {
  if (mg_expr_eval(L->ex, text, L->par, out, msg, msgsz)) return -1;
  if (node) mg_bind_note(L, node, key); /* never claimed: structural */
  return 0;
}

int mg_load_want_map(mgLoad* L, const mgYNode* node, const char* key) {
  if (node->kind == MG_YMAP) return 0;
  return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ, "expected a map, got %s", kind_name(node));
}

int mg_load_want_seq(mgLoad* L, const mgYNode* node, const char* key) {
  if (node->kind == MG_YSEQ) return 0;
  return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ, "expected a list, got %s", kind_name(node));
}

int mg_load_keys(mgLoad* L, const mgYNode* map, const char* const* allowed, const char* ctx) {
  return mg_ymap_check_keys(map, allowed, ctx, L->err, MG_LOAD_ERRSZ);
}

int mg_load_scalar(mgLoad* L, const mgYNode* node, const char* key, double* out) {
  mgScope sc = mg_load_scope(L);
  return mg_ynum(node, key, &sc, out, L->err, MG_LOAD_ERRSZ);
}

int mg_load_check(mgLoad* L, const mgYNode* node, const char* key, double v, unsigned flags) {
  if ((flags & MG_LD_POSITIVE) && !(v > 0))
    return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ, "must be > 0 (got %g)", v);
  if ((flags & MG_LD_NONNEG) && !(v >= 0))
    return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ, "must be >= 0 (got %g)", v);
  if ((flags & MG_LD_INTEGER) && (fabs(v - round(v)) > 1e-9 || fabs(v) > 1e9))
    return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ, "must be an integer (got %g)", v);
  return 0;
}

int mg_load_num(mgLoad* L, mgYNode* map, const char* key, double def, unsigned flags,
                const char* ctx, double* out) {
  mgScope sc = mg_load_scope(L);
  double v;
  int rc = mg_ymap_num(map, key, &sc, &v, L->err, MG_LOAD_ERRSZ);
  if (rc < 0) return -1;
  if (rc > 0) {
    if (flags & MG_LD_REQUIRED)
      return mg_yerr(map, key, L->err, MG_LOAD_ERRSZ, "required key missing in %s", ctx);
    *out = def;
    return 0;
  }
  mgYNode* nd = mg_ymap_get(map, key);
  if (mg_load_check(L, nd, key, v, flags)) return -1;
  *out = (flags & MG_LD_INTEGER) ? round(v) : v;
  /* an integer shapes the spec (left unclaimed); a number is bound where it went */
  if (!(flags & MG_LD_INTEGER))
    return mg_bind_auto(L, nd, key, out, flags & (MG_LD_POSITIVE | MG_LD_NONNEG), 0);
  return 0;
}

int mg_load_vec3_node(mgLoad* L, const mgYNode* node, const char* key, unsigned flags,
                      double out[3]) {
  if (node->kind != MG_YSEQ)
    return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ, "expected a list of 3 numbers, got %s",
                   kind_name(node));
  if (node->n != 3)
    return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ, "expected a list of 3 numbers, got %d item%s",
                   node->n, node->n == 1 ? "" : "s");
  for (int i = 0; i < 3; i++) {
    double v;
    if (mg_load_scalar(L, node->item[i], key, &v)) return -1;
    if (flags & (MG_LD_POSITIVE | MG_LD_NONNEG)) {
      int pos = (flags & MG_LD_POSITIVE) != 0;
      if (pos ? !(v > 0) : !(v >= 0))
        return mg_yerr(node->item[i], key, L->err, MG_LOAD_ERRSZ,
                       "component %d must be %s 0 (got %g)", i + 1, pos ? ">" : ">=", v);
    }
    out[i] = v;
    unsigned bf = flags & (MG_LD_POSITIVE | MG_LD_NONNEG);
    if (mg_bind_auto(L, node->item[i], key, &out[i], bf ? bf | MG_BF_COMP : 0, i + 1)) return -1;
  }
  return 0;
}

int mg_load_vec3(mgLoad* L, mgYNode* map, const char* key, const double def[3], unsigned flags,
                 const char* ctx, double out[3]) {
  mgYNode* nd = mg_ymap_get(map, key);
  if (!nd) {
    if (flags & MG_LD_REQUIRED)
      return mg_yerr(map, key, L->err, MG_LOAD_ERRSZ, "required key missing in %s", ctx);
    for (int i = 0; i < 3; i++) out[i] = def ? def[i] : 0;
    return 0;
  }
  return mg_load_vec3_node(L, nd, key, flags, out);
}

int mg_load_bool(mgLoad* L, mgYNode* map, const char* key, int def, int* out) {
  mgYNode* nd = mg_ymap_get(map, key);
  if (!nd) {
    *out = def;
    return 0;
  }
  if (nd->kind == MG_YSCALAR) {
    static const char* const t[] = {"true", "yes", "on", NULL};
    static const char* const f[] = {"false", "no", "off", NULL};
    for (int i = 0; t[i]; i++) {
      if (strcasecmp_ascii(nd->str, t[i]) == 0) {
        *out = 1;
        return 0;
      }
      if (strcasecmp_ascii(nd->str, f[i]) == 0) {
        *out = 0;
        return 0;
      }
    }
  }
  double v;
  char msg[600];
  if (nd->kind != MG_YSCALAR || mg_load_eval(L, nd, key, nd->str, &v, msg, sizeof(msg)))
    return mg_yerr(nd, key, L->err, MG_LOAD_ERRSZ,
                   "expected true, false, yes, no, on, off or a number (got %s%s%s)",
                   nd->kind == MG_YSCALAR ? "'" : "",
                   nd->kind == MG_YSCALAR ? nd->str : kind_name(nd),
                   nd->kind == MG_YSCALAR ? "'" : "");
  *out = v != 0;
  return 0;
}

int mg_load_str(mgLoad* L, mgYNode* map, const char* key, int required, const char* ctx,
                const mgYNode** node, const char** out) {
  mgYNode* nd = mg_ymap_get(map, key);
  if (node) *node = nd;
  *out = NULL;
  if (!nd) {
    if (required)
      return mg_yerr(map, key, L->err, MG_LOAD_ERRSZ, "required key missing in %s", ctx);
    return 0;
  }
  if (nd->kind != MG_YSCALAR)
    return mg_yerr(nd, key, L->err, MG_LOAD_ERRSZ, "expected a string, got %s", kind_name(nd));
  *out = nd->str;
  return 0;
}

int mg_load_subst(mgLoad* L, const mgYNode* node, const char* key, const char* text, char* out,
                  size_t n) {
  size_t o = 0;
  for (const char* s = text; *s;) {
    if (*s == '}') return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ, "unbalanced '}' in '%s'", text);
    if (*s != '{') {
      if (o + 1 >= n) goto toolong;
      out[o++] = *s++;
      continue;
    }
    const char* e = strchr(s, '}');
    if (!e) return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ, "unbalanced '{' in '%s'", text);
    char ex[256], msg[600];
    size_t len = (size_t)(e - s - 1);
    if (len == 0 || len >= sizeof(ex))
      return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ, "bad substitution in '%s'", text);
    memcpy(ex, s + 1, len);
    ex[len] = 0;
    double v;
    if (mg_load_eval(L, node, key, ex, &v, msg, sizeof(msg)))
      return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ, "%s", msg);
    if (fabs(v - round(v)) > 1e-9 || fabs(v) > 1e15)
      return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ,
                     "substitution {%s} must be an integer (got %g)", ex, v);
    int w = snprintf(out + o, n - o, "%lld", (long long)llround(v));
    if (w < 0 || (size_t)w >= n - o) goto toolong;
    o += (size_t)w;
    s = e + 1;
  }
  out[o] = 0;
  return 0;
toolong:
  return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ, "name '%s' too long (max %d characters)", text,
                 MG_NAME_MAX - 1);
}

int mg_load_name_node(mgLoad* L, const mgYNode* node, const char* key, int prefix,
                      char out[MG_NAME_MAX]) {
  if (node->kind != MG_YSCALAR)
    return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ, "expected a name, got %s", kind_name(node));
  char buf[4 * MG_NAME_MAX];
  if (mg_load_subst(L, node, key, node->str, buf, sizeof(buf))) return -1;
  char full[8 * MG_NAME_MAX];
  snprintf(full, sizeof(full), "%s%s", prefix ? L->prefix : "", buf);
  if (!buf[0]) return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ, "name must not be empty");
  size_t len = strlen(full);
  if (len > MG_NAME_MAX - 1)
    return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ, "name '%s' too long (%zu characters, max %d)",
                   full, len, MG_NAME_MAX - 1);
  for (size_t i = 0; i < len; i++) {
    unsigned char c = (unsigned char)full[i];
    if (!isalnum(c) && c != '_' && c != '.' && c != '-')
      return mg_yerr(node, key, L->err, MG_LOAD_ERRSZ,
                     "invalid name '%s' (allowed characters: A-Z a-z 0-9 _ . -)", full);
  }
  memcpy(out, full, len + 1);
  return 0;
}

int mg_load_name(mgLoad* L, mgYNode* map, const char* key, int prefix, const char* ctx,
                 char out[MG_NAME_MAX]) {
  mgYNode* nd = mg_ymap_get(map, key);
  if (!nd) return mg_yerr(map, key, L->err, MG_LOAD_ERRSZ, "required key missing in %s", ctx);
  return mg_load_name_node(L, nd, key, prefix, out);
}

int mg_load_enum(mgLoad* L, mgYNode* map, const char* key, const char* const* names, int def,
                 int* out) {
  mgYNode* nd = mg_ymap_get(map, key);
  if (!nd) {
    *out = def;
    return 0;
  }
  if (nd->kind == MG_YSCALAR)
    for (int i = 0; names[i]; i++)
      if (strcmp(nd->str, names[i]) == 0) {
        *out = i;
        return 0;
      }
  char list[256];
  size_t o = 0;
  list[0] = 0;
  for (int i = 0; names[i] && o < sizeof(list); i++)
    o += (size_t)snprintf(list + o, sizeof(list) - o, "%s%s", i ? ", " : "", names[i]);
  if (nd->kind != MG_YSCALAR)
    return mg_yerr(nd, key, L->err, MG_LOAD_ERRSZ, "expected one of %s, got %s", list,
                   kind_name(nd));
  const char* s = mg_did_you_mean(nd->str, names);
  if (s)
    return mg_yerr(nd, key, L->err, MG_LOAD_ERRSZ, "unknown value '%s' (did you mean '%s'?)",
                   nd->str, s);
  return mg_yerr(nd, key, L->err, MG_LOAD_ERRSZ, "unknown value '%s' (allowed: %s)", nd->str, list);
}

int mg_load_dir(mgLoad* L, mgYNode* map, const char* key, const double def[3], int* given,
                double out[3]) {
  mgYNode* nd = mg_ymap_get(map, key);
  if (given) *given = nd != NULL;
  if (!nd) {
    for (int i = 0; i < 3; i++) out[i] = def[i];
    return 0;
  }
  double v[3] = {0, 0, 0};
  if (nd->kind == MG_YSCALAR) {
    static const char* const ax[] = {"x", "-x", "y", "-y", "z", "-z", NULL};
    const char* s = nd->str[0] == '+' ? nd->str + 1 : nd->str;
    int k = -1;
    for (int i = 0; ax[i]; i++)
      if (strcmp(s, ax[i]) == 0) k = i;
    if (k < 0)
      return mg_yerr(nd, key, L->err, MG_LOAD_ERRSZ,
                     "expected x, -x, y, -y, z, -z or a vector [x, y, z], got '%s'", nd->str);
    v[k / 2] = k % 2 ? -1 : 1;
  } else {
    if (mg_load_vec3_node(L, nd, key, 0, v)) return -1;
  }
  double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(len > 1e-12)) return mg_yerr(nd, key, L->err, MG_LOAD_ERRSZ, "zero direction vector");
  for (int i = 0; i < 3; i++) out[i] = v[i] / len;
  return 0;
}

int mg_load_points(mgLoad* L, mgYNode* map, const char* ctx, int required, double** pt, int* npt,
                   const mgYNode** where, int region, int index) {
  mgYNode* one = mg_ymap_get(map, "point");
  mgYNode* many = mg_ymap_get(map, "points");
  *pt = NULL;
  *npt = 0;
  *where = one ? one : many ? many : map;
  if (one && many)
    return mg_yerr_key(map, "points", L->err, MG_LOAD_ERRSZ,
                       "give either point or points in %s, not both", ctx);
  if (!one && !many) {
    if (required)
      return mg_yerr(map, "points", L->err, MG_LOAD_ERRSZ, "required key missing in %s", ctx);
    return 0;
  }
  int n = 1;
  if (many) {
    if (mg_load_want_seq(L, many, "points")) return -1;
    if (many->n < 1)
      return mg_yerr(many, "points", L->err, MG_LOAD_ERRSZ, "needs at least one point");
    n = many->n;
  }
  double* p = malloc((size_t)n * 3 * sizeof(double));
  if (!p) return mg_yerr(map, "points", L->err, MG_LOAD_ERRSZ, "out of memory");
  for (int i = 0; i < n; i++) {
    const mgYNode* pn = one ? one : many->item[i];
    const char* key = one ? "point" : "points";
    if (mg_load_vec3_node(L, pn, key, 0, p + 3 * i)) {
      free(p);
      return -1;
    }
    for (int k = 0; k < 3; k++) {
      mgBindDest d = {region, MG_BK_PLAIN, index, 3 * i + k, -1, -1, 0, 0, 0};
      if (mg_bind_at(L, pn->item[k], NULL, key, pn, &d)) {
        free(p);
        return -1;
      }
    }
  }
  *pt = p;
  *npt = n;
  return 0;
}

/* NULL-terminated list of body names (for did-you-mean); caller frees */
static const char** body_names(const mgSpec* s) {
  const char** l = malloc((size_t)(s->nbody + 2) * sizeof(char*));
  if (!l) return NULL;
  for (int i = 0; i < s->nbody; i++) l[i] = s->body[i].name;
  l[s->nbody] = "track";
  l[s->nbody + 1] = NULL;
  return l;
}

int mg_load_body_ref(mgLoad* L, mgYNode* map, const char* key, int allow_track, const char* ctx,
                     int* out) {
  mgYNode* nd = mg_ymap_get(map, key);
  if (!nd) return mg_yerr(map, key, L->err, MG_LOAD_ERRSZ, "required key missing in %s", ctx);
  if (nd->kind == MG_YSCALAR && strcmp(nd->str, "track") == 0) {
    if (!allow_track)
      return mg_yerr(nd, key, L->err, MG_LOAD_ERRSZ,
                     "'track' is not allowed here (a body is needed)");
    *out = MG_TRACK_BODY;
    return 0;
  }
  char name[MG_NAME_MAX];
  if (mg_load_name_node(L, nd, key, 1, name)) return -1;
  int k = mg_load_name_find(L, MG_LN_BODY, name);
  if (k >= 0) {
    *out = k;
    return 0;
  }
  const char** l = body_names(L->spec);
  if (l && !allow_track) l[L->spec->nbody] = NULL;
  const char* s = l ? mg_did_you_mean(name, l) : NULL;
  if (s)
    mg_yerr(nd, key, L->err, MG_LOAD_ERRSZ, "unknown body '%s' (did you mean '%s'?)", name, s);
  else
    mg_yerr(nd, key, L->err, MG_LOAD_ERRSZ, "unknown body '%s'", name);
  free(l);
  return -1;
}

int mg_load_line_ref(mgLoad* L, mgYNode* map, const char* key, int* out) {
  mgYNode* nd = mg_ymap_get(map, key);
  *out = 0;
  if (!nd) return 0;
  char name[MG_NAME_MAX];
  if (mg_load_name_node(L, nd, key, 0, name)) return -1;
  const mgSpecTrack* tr = &L->spec->track;
  for (int i = 0; i < tr->nline; i++)
    if (strcmp(tr->line[i].name, name) == 0) {
      *out = i;
      return 0;
    }
  const char* l[17];
  int n = 0;
  for (int i = 0; i < tr->nline && n < 16; i++) l[n++] = tr->line[i].name;
  l[n] = NULL;
  const char* s = mg_did_you_mean(name, l);
  if (s)
    return mg_yerr(nd, key, L->err, MG_LOAD_ERRSZ, "unknown line '%s' (did you mean '%s'?)", name,
                   s);
  return mg_yerr(nd, key, L->err, MG_LOAD_ERRSZ, "unknown line '%s'", name);
}

void* mg_load_grow(void** arr, int* cap, int n, size_t elsz) {
  if (n >= *cap) {
    int nc = *cap ? 2 * *cap : 8;
    void* na = realloc(*arr, (size_t)nc * elsz);
    if (!na) return NULL;
    *arr = na;
    *cap = nc;
  }
  char* e = (char*)*arr + (size_t)n * elsz;
  memset(e, 0, elsz);
  return e;
}
