/* Named values and the one expression evaluator of every parser (muParser).
 *
 * Every number of a model file (parameters, every key of every section,
 * `--set` values, `{expr}` substitutions), of a structure section, of an
 * irregularity spec and of a geometry file is read by mg_expr_eval(): a
 * number, or an expression of named values with + - * / ^, parentheses, the
 * constants pi and e and the functions listed in docs/model-format.md,
 * "Values". An evaluator (mgExpr) owns one muParser handle; it serves one
 * thread (one per loader or context) and the module keeps no mutable global
 * state, so evaluators in different threads run concurrently. */
#ifndef MAGLEV_PARSE_EXPR_H
#define MAGLEV_PARSE_EXPR_H

#include <stddef.h>

/* Named values, in definition order; a later entry of the same name
 * shadows an earlier one. Filled by mg_param_set/push, lookups are hashed;
 * a table filled by hand (name, value, n; map NULL) is searched linearly. */
typedef struct mgParamTable {
  int n, cap;
  char** name;         /* (n) names */
  double* value;       /* (n) values */
  int* prev;           /* (n) earlier entry of the same name, -1 (restored by pop) */
  struct mgStrMap* map; /* name -> its last entry (NULL until the table is used) */
} mgParamTable;

/* Set the value of a name (its last entry), or append it. Returns 0, or -1
 * when out of memory. */
int mg_param_set(mgParamTable* t, const char* name, double value);

/* Append an entry that shadows any entry of the same name (scoped repeat
 * index variables). Returns 0, or -1 when out of memory. */
int mg_param_push(mgParamTable* t, const char* name, double value);

/* Index of the last entry of a name, or -1. */
int mg_param_find(const mgParamTable* t, const char* name);

/* Remove the last `count` entries. */
void mg_param_pop(mgParamTable* t, int count);

/* Free the table's storage (the table is left empty). */
void mg_param_free(mgParamTable* t);

/* An evaluator: one muParser handle with the functions defined, plus its
 * scratch. Not to be used by two threads at once. */
typedef struct mgExpr mgExpr;

/* Create an evaluator. Returns MG_OK and sets *out, or MG_ERR_MEMORY. */
int mg_expr_create(mgExpr** out);

/* Free an evaluator (NULL allowed). */
void mg_expr_free(mgExpr* x);

/* Evaluate `text` with the names of t (NULL: none). Returns 0 and sets *out
 * to a finite value, or -1 with the reason in msg, e.g. "undefined parameter
 * 'kz' in 'kz*2'", "cannot parse expression '12 kg': unexpected 'kg' at
 * position 4", "mod by zero in 'mod(q, 0)'". */
int mg_expr_eval(mgExpr* x, const char* text, const mgParamTable* t, double* out, char* msg,
                 size_t msgsz);

/* First name used by `text` that t (NULL: none) does not define, in reading
 * order: 1 with the name in `name`, 0 when every name is defined, -1 when
 * the text does not parse. */
int mg_expr_missing(mgExpr* x, const char* text, const mgParamTable* t, char* name, size_t n);

/* The entries of t (indices into t->name) that the last mg_expr_eval or
 * mg_expr_missing of x found in its text, each once, in reading order (none
 * for a plain number): the names an expression depends on. Returns their
 * number and points *idx at them (valid until the next evaluation), or -1
 * when recording them ran out of memory. */
int mg_expr_used(const mgExpr* x, const int** idx);

struct mgYNode;

/* What a YAML reader evaluates numbers with: an evaluator and the names in
 * scope (par NULL: none), and an optional observer `note` that mg_ynum calls
 * after each successful evaluation of a node (with `ud`, the node and its
 * key; mg_expr_used tells what it used): the model loader records there
 * which parameters every value depends on (spec_bind.h). */
typedef struct mgScope {
  mgExpr* ex;
  const mgParamTable* par;
  void (*note)(void* ud, const struct mgYNode* node, const char* key);
  void* ud;
} mgScope;

#endif
