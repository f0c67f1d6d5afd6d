/* Parameter bindings of a loaded spec: what mg_spec_set re-evaluates.
 *
 * While a model file is loaded, every number that came from an expression
 * using model-file parameters is recorded as a binding: the expression text,
 * the names it uses resolved to parameter records of its scope (repeat
 * indices as constants), and where the value went in the spec, as a region
 * (an element array, the spec itself, a point array, an include offset
 * slot, a description) + element index + byte offset, so that the records
 * survive the realloc of the element arrays and a copy of the spec. A
 * binding may also depend on earlier bindings (REF uses): a body position
 * on its include's offset, a connection `point:` on its bodies' positions.
 * Bindings are kept in load order, so every REF points backwards.
 *
 * The numbers of a structure, irregularity or geometry description are
 * bound as a whole: the description's YAML (a clone) is kept with the union
 * of the parameters its numbers use, and read again by its own parser when
 * one of them changes (the same code gives the same values and the same
 * validation messages).
 *
 * A value that shapes the spec (a repeat count, an integer, a `{expr}`
 * substitution, a boolean, a direction vector, a speed-profile time) is not
 * bound: the parameters it uses get a structural mark (the first such use,
 * for the message), and mg_spec_set refuses to change them or anything they
 * depend on. Every evaluated node that uses parameters and is not claimed by
 * a binding gets that mark, so an unforeseen use errs on the side of a
 * reload.
 *
 * The store is position-independent (indices and string-pool offsets, no
 * pointers except the description clones and the evaluator), so that
 * mg_spec_copy copies it with memcpy. */
#ifndef MAGLEV_PARSE_SPEC_BIND_H
#define MAGLEV_PARSE_SPEC_BIND_H

#include <stddef.h>

#include "maglev/spec.h"
#include "parse/expr.h"
#include "parse/ynode.h"

/* what a use of a name refers to */
enum { MG_BU_PARAM = 0, MG_BU_CONST = 1, MG_BU_REF = 2 };

typedef struct mgBindUse {
  int kind;     /* MG_BU_* */
  int name;     /* pool offset of the name (PARAM: the record's base name) */
  int id;       /* PARAM: parameter record; REF: binding index */
  double value; /* CONST: the value (a repeat index) */
} mgBindUse;

/* where a bound value is stored */
enum {
  MG_BR_SPEC = 0, /* off: byte offset in mgSpec (scenario, solver, track scalars) */
  MG_BR_BODY,     /* index: element, off: byte offset in the element */
  MG_BR_CONN,
  MG_BR_MAG,
  MG_BR_CONTACT,
  MG_BR_VEHICLE,
  MG_BR_LINE,   /* track.line */
  MG_BR_MAGPT,  /* index: magnet, off: index into its point array */
  MG_BR_CONTPT, /* index: contact, off: index into its point array */
  MG_BR_PROFV,  /* index: vehicle (-1: the scenario's default), off: profile_v index */
  MG_BR_AUX,    /* off: aux slot (include offsets) */
  MG_BR_DEFVEH, /* the scenario's default vehicle (loading only) */
  MG_BR_DESC,   /* index: description (mgBindDesc) */
  MG_BR_PROP,   /* index: propulsion element, off: byte offset in it */
  MG_BR_RES,    /* index: resistance element */
  MG_BR_DIST,   /* index: disturbance element, off: byte offset in it */
  MG_BR_COMFORT /* index: comfort point, off: byte offset in the element */
};

/* how the value is computed from v, the expression's value */
enum {
  MG_BK_PLAIN = 0, /* v */
  MG_BK_ADD,       /* v + aux[a] (body position, include offset, track point1) */
  MG_BK_CONN,      /* v + aux[a] - body[b].pos[c] (connection point:, b -1: the track) */
  MG_BK_KMH,       /* v / 3.6 (speed v_kmh) */
  MG_BK_CANT,      /* magnet cant in degrees: range check, rad, axis/lateral from aux[a..a+5] */
  MG_BK_DESC       /* re-read the description */
};

/* check flags of a binding (MG_LD_POSITIVE 1, MG_LD_NONNEG 2 as spec_internal.h) */
#define MG_BF_POSITIVE 1u
#define MG_BF_NONNEG 2u
#define MG_BF_COMP 16u  /* "component N must be ..." (N in comp) */
#define MG_BF_OMEGA 32u /* in (0, 1] (solver omega) */

typedef struct mgBinding {
  int text;       /* expression (pool) */
  int use0, nuse; /* its uses: u[use0 .. use0 + nuse) */
  int region, kind;
  int index, off; /* destination (see MG_BR_*) */
  int a, b, c;    /* kind data (see MG_BK_*) */
  unsigned flags; /* MG_BF_* */
  int comp;       /* component number for MG_BF_COMP (1-based) */
  int key, file;  /* key and file of the value (pool), for messages */
  int line, col;
} mgBinding;

/* a model-file parameter of one file instance */
typedef struct mgParamRec {
  int name; /* qualified name (pool): PREFIX + base, e.g. "left.car1.kv" */
  int base; /* its name in its file (pool) */
  int inst; /* file instance */
  int ord;  /* evaluation order (uses come first) */
  double value;
  int text;            /* definition (pool), -1: a number given by mg_spec_set */
  int use0, nuse;      /* names the definition uses */
  int file, line, col; /* where it is defined (file -1: --set or predefined) */
  int slot;            /* index in spec->param_value, -1 (an entry of the same name came first) */
  int suse;            /* first structural use (mgBindSUse), -1: none */
} mgParamRec;

/* a use that shapes the spec */
typedef struct mgBindSUse {
  int key, file, line, col;
} mgBindSUse;

/* a file instance (the main file, each include instance) */
typedef struct mgBindInst {
  int prefix;   /* include prefix (pool), "" for the main file */
  int file;     /* file name (pool) */
  int first, n; /* its parameter records */
} mgBindInst;

/* a description bound as a whole */
enum { MG_BD_STRUCT = 0, MG_BD_IRR, MG_BD_GEOM };
typedef struct mgBindDesc {
  int kind;    /* MG_BD_* */
  int line;    /* MG_BD_IRR: the line index (and default `line:`) */
  int dir;     /* MG_BD_IRR: directory of its file (pool) */
  mgYDoc* doc; /* clone of its YAML map (owned) */
} mgBindDesc;

/* the store (owned by the spec's arena) */
typedef struct mgSpecBind {
  int nb, capb;
  mgBinding* b;
  int nu, capu;
  mgBindUse* u;
  int np, capp;
  mgParamRec* p;
  int ns, caps;
  mgBindSUse* su;
  int ni, capi;
  mgBindInst* inst;
  int nd, capd;
  mgBindDesc* d;
  int naux, capaux;
  double* aux;
  char* pool;
  int npool, cappool;
  /* element counts at the end of loading (a spec whose arrays were
   * resized by the program has void bindings) */
  int nbody, nconn, nmag, ncontact, ncomfort, nvehicle, nline, nprop, nres, ndist;
  mgExpr* ex; /* evaluator of mg_spec_set (created on first use, not copied) */
} mgSpecBind;

/* ---- spec_bind.c: the store */

/* Free a store (NULL allowed). */
void mg_bind_free(mgSpecBind* B);

/* Deep copy (descriptions cloned, no evaluator); NULL when out of memory. */
mgSpecBind* mg_bind_copy(const mgSpecBind* B);

/* Append a string to the pool; its offset, or -1 when out of memory. */
int mg_bind_str(mgSpecBind* B, const char* s);

/* Append n uses; index of the first, or -1 when out of memory. */
int mg_bind_add_uses(mgSpecBind* B, const mgBindUse* u, int n);

/* Append a binding (copied); its index, or -1 when out of memory. */
int mg_bind_add(mgSpecBind* B, const mgBinding* b);

/* Append aux slots (values v); the first, or -1 when out of memory. */
int mg_bind_add_aux(mgSpecBind* B, const double* v, int n);

/* String of the pool ("" for -1). */
static inline const char* mg_bind_s(const mgSpecBind* B, int off) {
  return off >= 0 ? B->pool + off : "";
}

/* The store of a spec (NULL: none, e.g. a spec built in memory). */
mgSpecBind* mg_spec_bind(const mgSpec* spec);

/* The destination of a binding in spec (NULL: out of range). */
double* mg_bind_dest(mgSpec* spec, mgSpecBind* B, int region, int index, int off);

/* Parameter records addressed by `name` under the --set rule
 * (docs/model-format.md, "parameters"): a qualified name PREFIX.name, or an
 * unqualified name of the main file, else of every included file that has
 * it. Writes up to `max` record indices to out and returns their number. */
int mg_bind_resolve(const mgSpecBind* B, const char* name, int* out, int max);

/* The message for a name that addresses no parameter: the qualified names
 * of an included file's parameter of that name (cli: as `--set X=...`), or
 * a did-you-mean. */
void mg_bind_resolve_msg(const mgSpecBind* B, const char* name, int cli, char* msg, size_t n);

#endif
