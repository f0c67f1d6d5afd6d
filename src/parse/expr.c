/* Named values and the expression evaluator (muParser's C API).
 *
 * The names an expression uses are defined as muParser constants just
 * before it is parsed (pi and e last, so that they cannot be redefined).
 * With constants only, muParser's bytecode optimizer folds every operation
 * in the order of evaluation (ParserByteCode::ConstantFolding), so an
 * expression gives the value of plain left-to-right IEEE arithmetic, as
 * libmatheval's tree evaluation did; its pattern rewrites (a*x+b, x^2 ->
 * x*x) apply to variables only, and there are none: a name that is not
 * defined is caught by a variable factory and reported.
 *
 * The C API's message getters (mupGetErrorMsg, mupGetErrorToken,
 * mupGetExprVar) return static buffers and are not thread-safe; only the
 * per-handle error code and position are read here, and the messages are
 * composed from the expression text. */
#include "parse/expr.h"

#include <ctype.h>
#include <math.h>
#include <muParserDLL.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/status.h"
#include "parse/strmap.h"
#include "parse/ynode.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#ifndef M_E
#define M_E 2.7182818284590452354
#endif

#define MG_EXPR_UNDEF_MAX 8  /* undefined names recorded per evaluation */
#define MG_EXPR_NAME_MAX 256 /* longest name (muParser's limit is 255) */

/* muParser error codes (muParserDef.h, EErrorCodes) */
enum {
  MU_EOF = 2,         /* ecUNEXPECTED_EOF */
  MU_PARENS = 7,      /* ecUNEXPECTED_PARENS */
  MU_MISSING = 11,    /* ecMISSING_PARENS */
  MU_TOO_MANY = 14,   /* ecTOO_MANY_PARAMS */
  MU_TOO_FEW = 15,    /* ecTOO_FEW_PARAMS */
  MU_EMPTY = 25,      /* ecEMPTY_EXPRESSION */
  MU_TOO_LONG = 37,   /* ecEXPRESSION_TOO_LONG */
};

struct mgExpr {
  muParserHandle_t h;
  int nundef;                                  /* names the factory saw in this evaluation */
  char undef[MG_EXPR_UNDEF_MAX][MG_EXPR_NAME_MAX];
  double slot[MG_EXPR_UNDEF_MAX];              /* their (unused) storage */
  int mod_zero;                                /* mod(a, 0) was evaluated */
  int nused, capused, used_oom;                /* entries of t the last text used (mg_expr_used) */
  int* used;
};

/* ---- parameter table */

int mg_param_find(const mgParamTable* t, const char* name) {
  if (t->map) return mg_strmap_get(t->map, name);
  for (int i = t->n - 1; i >= 0; i--) /* a table filled by hand (no map) */
    if (strcmp(t->name[i], name) == 0) return i;
  return -1;
}

int mg_param_push(mgParamTable* t, const char* name, double value) {
  if (!t->map && !(t->map = calloc(1, sizeof(*t->map)))) return -1;
  if (t->n == t->cap) {
    int cap = t->cap ? 2 * t->cap : 32;
    char** nn = realloc(t->name, (size_t)cap * sizeof(char*));
    if (!nn) return -1;
    t->name = nn;
    double* nv = realloc(t->value, (size_t)cap * sizeof(double));
    if (!nv) return -1;
    t->value = nv;
    int* np = realloc(t->prev, (size_t)cap * sizeof(int));
    if (!np) return -1;
    t->prev = np;
    t->cap = cap;
  }
  size_t len = strlen(name) + 1;
  char* d = malloc(len);
  if (!d) return -1;
  memcpy(d, name, len);
  int prev = mg_strmap_get(t->map, name);
  if (mg_strmap_put(t->map, name, t->n)) {
    free(d);
    return -1;
  }
  t->name[t->n] = d;
  t->value[t->n] = value;
  t->prev[t->n] = prev;
  t->n++;
  return 0;
}

int mg_param_set(mgParamTable* t, const char* name, double value) {
  int i = mg_param_find(t, name);
  if (i < 0) return mg_param_push(t, name, value);
  t->value[i] = value;
  return 0;
}

void mg_param_pop(mgParamTable* t, int count) {
  while (count-- > 0 && t->n > 0) {
    int i = --t->n;
    if (t->prev[i] >= 0)
      mg_strmap_put(t->map, t->name[i], t->prev[i]); /* the key exists: no allocation */
    else
      mg_strmap_del(t->map, t->name[i]);
    free(t->name[i]);
  }
}

void mg_param_free(mgParamTable* t) {
  for (int i = 0; i < t->n; i++) free(t->name[i]);
  free(t->name);
  free(t->value);
  free(t->prev);
  if (t->map) mg_strmap_free(t->map);
  free(t->map);
  memset(t, 0, sizeof(*t));
}

/* ---- functions (docs/model-format.md, "Values") */

static double f_step(double x) { return x < 0 ? 0 : 1; } /* as libmatheval's step */
static double f_pow(double a, double b) { return pow(a, b); }
static double f_min(const double* a, int n) {
  double v = a[0];
  for (int i = 1; i < n; i++) v = a[i] < v ? a[i] : v;
  return v;
}
static double f_max(const double* a, int n) {
  double v = a[0];
  for (int i = 1; i < n; i++) v = a[i] > v ? a[i] : v;
  return v;
}
/* floored modulo a - b floor(a/b); b = 0 is flagged in the evaluator */
static double f_mod(void* ud, double a, double b) {
  if (b == 0) {
    ((mgExpr*)ud)->mod_zero = 1;
    return NAN;
  }
  return a - b * floor(a / b);
}

typedef struct {
  const char* name;
  double (*f1)(double);
  double (*f2)(double, double);
} mgExprFun;

static const mgExprFun funs[] = {
    {"floor", floor, NULL}, {"ceil", ceil, NULL},   {"round", round, NULL}, {"abs", fabs, NULL},
    {"sqrt", sqrt, NULL},   {"exp", exp, NULL},     {"log", log, NULL},     {"log10", log10, NULL},
    {"sin", sin, NULL},     {"cos", cos, NULL},     {"tan", tan, NULL},     {"asin", asin, NULL},
    {"acos", acos, NULL},   {"atan", atan, NULL},   {"sinh", sinh, NULL},   {"cosh", cosh, NULL},
    {"tanh", tanh, NULL},   {"asinh", asinh, NULL}, {"acosh", acosh, NULL}, {"atanh", atanh, NULL},
    {"erf", erf, NULL},     {"step", f_step, NULL}, {"atan2", NULL, atan2}, {"pow", NULL, f_pow},
};
#define NFUN ((int)(sizeof(funs) / sizeof(funs[0])))

/* arguments of a named function: 1 or 2, -1 for min/max (1 or more), 0: none */
static int fun_arity(const char* name) {
  if (!strcmp(name, "mod")) return 2;
  if (!strcmp(name, "min") || !strcmp(name, "max")) return -1;
  for (int i = 0; i < NFUN; i++)
    if (!strcmp(name, funs[i].name)) return funs[i].f1 ? 1 : 2;
  return 0;
}

/* NULL-terminated function names (for did-you-mean) */
static void fun_names(const char* out[NFUN + 4]) {
  int k = 0;
  for (int i = 0; i < NFUN; i++) out[k++] = funs[i].name;
  out[k++] = "mod";
  out[k++] = "min";
  out[k++] = "max";
  out[k] = NULL;
}

/* a name the expression uses but nobody defined: record it, give it storage */
static muFloat_t* factory(const muChar_t* name, void* ud) {
  mgExpr* x = ud;
  int k = x->nundef < MG_EXPR_UNDEF_MAX ? x->nundef++ : MG_EXPR_UNDEF_MAX - 1;
  snprintf(x->undef[k], MG_EXPR_NAME_MAX, "%s", name);
  return &x->slot[k];
}

int mg_expr_create(mgExpr** out) {
  *out = NULL;
  mgExpr* x = calloc(1, sizeof(*x));
  if (!x) return MG_ERR_MEMORY;
  x->h = mupCreate(muBASETYPE_FLOAT);
  if (!x->h) {
    free(x);
    return MG_ERR_MEMORY;
  }
  /* exactly the documented functions; muParser's own (rint, sum, _pi ...) go */
  mupClearFun(x->h);
  mupClearConst(x->h);
  for (int i = 0; i < NFUN; i++) {
    if (funs[i].f1)
      mupDefineFun1(x->h, funs[i].name, funs[i].f1, 1);
    else
      mupDefineFun2(x->h, funs[i].name, funs[i].f2, 1);
  }
  mupDefineFunUserData2(x->h, "mod", f_mod, x, 1);
  mupDefineMultFun(x->h, "min", f_min, 1);
  mupDefineMultFun(x->h, "max", f_max, 1);
  mupSetVarFactory(x->h, factory, x);
  if (mupError(x->h)) {
    mg_expr_free(x);
    return MG_ERR_MEMORY;
  }
  *out = x;
  return MG_OK;
}

void mg_expr_free(mgExpr* x) {
  if (!x) return;
  mupRelease(x->h);
  free(x->used);
  free(x);
}

int mg_expr_used(const mgExpr* x, const int** idx) {
  *idx = x->used;
  return x->used_oom ? -1 : x->nused;
}

/* note that text uses entry k of the table (once) */
static void note_used(mgExpr* x, int k) {
  for (int i = 0; i < x->nused; i++)
    if (x->used[i] == k) return;
  if (x->nused == x->capused) {
    int cap = x->capused ? 2 * x->capused : 16;
    int* nu = realloc(x->used, (size_t)cap * sizeof(int));
    if (!nu) {
      x->used_oom = 1;
      return;
    }
    x->used = nu;
    x->capused = cap;
  }
  x->used[x->nused++] = k;
}

/* ---- evaluation */

/* plain decimal number: read by strtod, without the parser */
static int parse_number(const char* s, double* out) {
  char* end = NULL;
  while (*s == ' ' || *s == '\t') s++;
  if (!*s) return -1;
  double v = strtod(s, &end);
  if (end == s) return -1;
  while (*end == ' ' || *end == '\t') end++;
  if (*end) return -1;
  *out = v;
  return 0;
}

static int name0(char c) { return isalpha((unsigned char)c) || c == '_'; }
static int namec(char c) { return isalnum((unsigned char)c) || c == '_'; }

/* define the names of t that text uses as constants, then pi and e (and
 * note their entries for mg_expr_used) */
static void define_names(mgExpr* x, const char* text, const mgParamTable* t) {
  mupClearConst(x->h);
  x->nused = 0;
  x->used_oom = 0;
  char name[MG_EXPR_NAME_MAX];
  for (size_t i = 0; text[i];) {
    if (name0(text[i])) {
      size_t b = i;
      while (namec(text[i])) i++;
      if (t && i - b < sizeof(name)) {
        memcpy(name, text + b, i - b);
        name[i - b] = 0;
        int k = mg_param_find(t, name);
        if (k >= 0) {
          mupDefineConst(x->h, name, t->value[k]);
          note_used(x, k);
        }
      }
    } else if (isdigit((unsigned char)text[i]) || text[i] == '.') {
      /* a number, with its exponent (1e-3 defines no name e) */
      while (isdigit((unsigned char)text[i]) || text[i] == '.') i++;
      if ((text[i] == 'e' || text[i] == 'E') &&
          (isdigit((unsigned char)text[i + 1]) ||
           ((text[i + 1] == '+' || text[i + 1] == '-') && isdigit((unsigned char)text[i + 2])))) {
        i += 2;
        while (isdigit((unsigned char)text[i])) i++;
      }
    } else {
      i++;
    }
  }
  mupDefineConst(x->h, "pi", M_PI);
  mupDefineConst(x->h, "e", M_E);
}

/* the token of text at pos (a name or number, else one character) */
static void token_at(const char* text, int pos, char* tok, size_t n) {
  size_t len = strlen(text), i = pos < 0 ? len : (size_t)pos, e = i;
  while (i < len && isspace((unsigned char)text[i])) e = ++i;
  if (i >= len) {
    tok[0] = 0;
    return;
  }
  if (namec(text[i]) || text[i] == '.')
    while (e < len && (namec(text[e]) || text[e] == '.')) e++;
  else
    e = i + 1;
  snprintf(tok, n, "%.*s", (int)(e - i), text + i);
}

/* the function whose argument list closes at or before pos */
static int call_before(const char* text, int pos, char* name, size_t n) {
  int len = (int)strlen(text), i = pos < len ? pos : len - 1;
  while (i >= 0 && text[i] != ')') i--;
  for (int lev = 0; i >= 0; i--) {
    if (text[i] == ')') lev++;
    if (text[i] == '(' && --lev == 0) break;
  }
  int e = i;
  while (e > 0 && isspace((unsigned char)text[e - 1])) e--;
  int b = e;
  while (b > 0 && namec(text[b - 1])) b--;
  if (i < 0 || b == e) return 0;
  snprintf(name, n, "%.*s", e - b, text + b);
  return 1;
}

/* the name that ends just before pos (spaces skipped) */
static int name_before(const char* text, int pos, char* name, size_t n) {
  int e = pos < (int)strlen(text) ? pos : (int)strlen(text);
  while (e > 0 && isspace((unsigned char)text[e - 1])) e--;
  int b = e;
  while (b > 0 && namec(text[b - 1])) b--;
  if (b == e || !name0(text[b])) return 0;
  snprintf(name, n, "%.*s", e - b, text + b);
  return 1;
}

static int is_undef(const mgExpr* x, const char* name) {
  for (int i = 0; i < x->nundef && i < MG_EXPR_UNDEF_MAX; i++)
    if (!strcmp(x->undef[i], name)) return 1;
  return 0;
}

/* the reason of a muParser syntax error (code, 0-based pos) */
static void syntax_reason(mgExpr* x, const char* text, int code, int pos, char* out, size_t n) {
  char tok[MG_EXPR_NAME_MAX], fn[MG_EXPR_NAME_MAX];
  token_at(text, pos, tok, sizeof(tok));
  if (code == MU_EMPTY) {
    snprintf(out, n, "empty expression");
  } else if (code == MU_MISSING) {
    snprintf(out, n, "missing ')'");
  } else if ((code == MU_TOO_MANY || code == MU_TOO_FEW) && call_before(text, pos, fn, sizeof(fn)) &&
             fun_arity(fn)) {
    int a = fun_arity(fn);
    snprintf(out, n, "%s takes %s%d argument%s", fn, a < 0 ? "at least " : "", a < 0 ? 1 : a,
             a == 1 || a < 0 ? "" : "s");
  } else if (code == MU_PARENS && !strcmp(tok, "(") && name_before(text, pos, fn, sizeof(fn)) &&
             is_undef(x, fn)) {
    /* an unknown name called as a function */
    const char* names[NFUN + 4];
    fun_names(names);
    const char* d = mg_did_you_mean(fn, names);
    snprintf(out, n, "unknown function '%s'%s%s%s", fn, d ? " (did you mean '" : "", d ? d : "",
             d ? "'?)" : "");
  } else if (code == MU_TOO_LONG) {
    snprintf(out, n, "longer than 9999 characters");
  } else if (!tok[0] || code == MU_EOF) {
    snprintf(out, n, "unexpected end");
  } else {
    snprintf(out, n, "unexpected '%s' at position %d", tok, pos + 1);
  }
}

/* parse and evaluate text with t's names: 0 ok (*out), 1 an undefined name
 * (x->undef[*bad]), -1 syntax error (reason in why) */
static int run(mgExpr* x, const char* text, const mgParamTable* t, double* out, int* bad,
               char* why, size_t whysz) {
  mupErrorReset(x->h);
  define_names(x, text, t);
  mupClearVar(x->h);
  x->nundef = 0;
  x->mod_zero = 0;
  mupSetExpr(x->h, text);
  int nres = 0;
  double* res = mupError(x->h) ? NULL : mupEvalMulti(x->h, &nres);
  if (mupError(x->h) || !res) {
    syntax_reason(x, text, mupGetErrorCode(x->h), mupGetErrorPos(x->h), why, whysz);
    return -1;
  }
  /* names muParser took for names but are not (1e, 2e5x) */
  for (int i = 0; i < x->nundef && i < MG_EXPR_UNDEF_MAX; i++)
    if (!name0(x->undef[i][0])) {
      const char* at = strstr(text, x->undef[i]);
      snprintf(why, whysz, "unexpected '%s' at position %d", x->undef[i],
               at ? (int)(at - text) + 1 : 1);
      return -1;
    }
  if (nres != 1) {
    int lev = 0, i = 0;
    for (; text[i]; i++) {
      lev += text[i] == '(' ? 1 : text[i] == ')' ? -1 : 0;
      if (text[i] == ',' && lev == 0) break;
    }
    snprintf(why, whysz, "unexpected ',' at position %d", i + 1);
    return -1;
  }
  if (x->nundef > 0) {
    *bad = 0;
    return 1;
  }
  *out = res[0];
  return 0;
}

/* an expression as quoted in messages: as written, or its start and length
 * when it is long (a message keeps its reason however long the input) */
static const char* shown(const char* text, char* buf, size_t n) {
  size_t len = strlen(text);
  if (len <= 200) return text;
  snprintf(buf, n, "%.60s... (%zu characters)", text, len);
  return buf;
}

int mg_expr_eval(mgExpr* x, const char* text, const mgParamTable* t, double* out, char* msg,
                 size_t msgsz) {
  char sb[128];
  x->nused = 0;
  x->used_oom = 0;
  if (parse_number(text, out) == 0) {
    if (!isfinite(*out)) {
      snprintf(msg, msgsz, "value '%s' is not finite", shown(text, sb, sizeof(sb)));
      return -1;
    }
    return 0;
  }
  double v = 0;
  int bad = 0;
  char why[2 * MG_EXPR_NAME_MAX];
  int rc = run(x, text, t, &v, &bad, why, sizeof(why));
  if (rc < 0) {
    /* "4000 km": a number and a word looks like a unit */
    char* end = NULL;
    strtod(text, &end);
    int unit = end && end != text && (*end == ' ' || *end == '\t');
    while (unit && (*end == ' ' || *end == '\t')) end++;
    unit = unit && isalpha((unsigned char)*end);
    snprintf(msg, msgsz, "cannot parse expression '%s': %s%s", shown(text, sb, sizeof(sb)), why,
             unit ? " (units are not written: every value is a number in SI units, "
                    "docs/model-format.md \"Values\")"
                  : "");
    return -1;
  }
  if (rc > 0) {
    snprintf(msg, msgsz, "undefined parameter '%s' in '%s'", x->undef[bad], shown(text, sb, sizeof(sb)));
    return -1;
  }
  if (x->mod_zero) {
    snprintf(msg, msgsz, "mod by zero in '%s'", shown(text, sb, sizeof(sb)));
    return -1;
  }
  if (!isfinite(v)) {
    snprintf(msg, msgsz, "expression '%s' is not finite (%g)", shown(text, sb, sizeof(sb)), v);
    return -1;
  }
  *out = v;
  return 0;
}

int mg_expr_missing(mgExpr* x, const char* text, const mgParamTable* t, char* name, size_t n) {
  double v;
  x->nused = 0;
  x->used_oom = 0;
  if (parse_number(text, &v) == 0) return 0;
  int bad = 0;
  char why[2 * MG_EXPR_NAME_MAX];
  int rc = run(x, text, t, &v, &bad, why, sizeof(why));
  if (rc > 0) snprintf(name, n, "%s", x->undef[bad]);
  return rc;
}
