/* Internal interface of the model-file loader (YAML -> mgSpec).
 *
 * The loader walks the YAML tree (ynode.h) of the main file and its includes
 * with one context (mgLoad): the spec under construction, the evaluator and
 * the parameter scope of the current file (expr.h, plus repeat index
 * variables), the name prefix
 * and position offset of the current include, and the error buffer. Every
 * function returns 0 on success and -1 after writing
 * `file:line:column: key: message` into L->err. */
#ifndef MAGLEV_PARSE_SPEC_INTERNAL_H
#define MAGLEV_PARSE_SPEC_INTERNAL_H

#include <stddef.h>

#include "maglev/spec.h"
#include "parse/expr.h"
#include "parse/spec_bind.h"
#include "parse/ynode.h"

#define MG_INCLUDE_DEPTH_MAX 8 /* nested includes below the main file */
#define MG_LOAD_ERRSZ 1024     /* internal error buffer */

/* value flags of the scalar readers (values shared with magnet.h) */
#define MG_LD_POSITIVE 1u /* > 0 */
#define MG_LD_NONNEG 2u   /* >= 0 */
#define MG_LD_REQUIRED 4u /* key must be present */
#define MG_LD_INTEGER 8u  /* integer value */

/* Storage owned by a spec beyond its arrays: copies of the file names that
 * mgSrcLoc.file points to. */
typedef struct mgSpecArena {
  int n, cap;
  char** str;
  struct mgSpecBind* bind; /* parameter bindings (spec_bind.h), NULL: none */
} mgSpecArena;

/* Loader context. */
typedef struct mgLoad {
  mgSpec* spec;
  char* err;                /* MG_LOAD_ERRSZ bytes */
  mgExpr* ex;               /* the evaluator of every number (expr.h) */
  mgParamTable* par;        /* parameter scope of the current file (+ repeat indices) */
  const char* file;         /* current file name (arena copy) */
  int main;                 /* 1 while loading the main file */
  char prefix[MG_NAME_MAX]; /* prepended to element names and body references */
  double offset[3];         /* m, added to body positions and vehicle-frame points */
  int inc_vehicle;          /* vehicle of the bodies of an include (-1: default) */
  int inc_group;            /* group (top-level include instance) of the bodies, -1 */
  int depth;                /* include depth (0: main file) */
  char* stack[MG_INCLUDE_DEPTH_MAX + 2];            /* canonical paths of the open files */
  const char* stack_name[MG_INCLUDE_DEPTH_MAX + 2]; /* their names as opened */
  int cap_param;
  int cap_body, cap_conn, cap_mag, cap_contact, cap_vehicle, cap_line, cap_prop, cap_res;
  int cap_comfort, cap_dist;
  const mgSpecVehicle* defveh; /* speed/x0 defaults of vehicles (from scenario) */
  mgSpecVehicle* defveh_w;     /* the same while the scenario is read */
  struct mgParamOverride* gset; /* the --set list (all files) */
  int ngset;
  /* parameter bindings (spec_bind.h, spec_bind_load.c) */
  struct mgSpecBind* bind; /* the store being recorded, NULL: none */
  struct mgBindRec* rec;   /* recording state */
  int* par_gid;            /* (npar_file) parameter record of each file entry of L->par */
  int npar_file;           /* entries of L->par that are the file's parameters */
  int inst;                /* current file instance */
  int off_slot;            /* aux slots (3) of the current cumulative offset */
  int pend_base;           /* first pending evaluation of the current element */
  int desc;                /* >= 0: collecting the parameters of a description */
  struct mgStrMap* names;  /* (MG_LN_COUNT) element names -> index (spec_names.c), NULL */
  long ninst;              /* element instances so far (MG_LIMIT_INSTANCES) */
} mgLoad;

/* ---- spec_names.c: the loader's hashed element names (duplicates and
 * references in O(1), so that 10^6 repeated bodies load in linear time) */
enum { MG_LN_BODY, MG_LN_CONN, MG_LN_CONTACT, MG_LN_MAGNET, MG_LN_VEHICLE, MG_LN_MAGPT, MG_LN_PARAM,
       MG_LN_COUNT };
/* Index registered for name in kind (MG_LN_*), or -1. */
int mg_load_name_find(const mgLoad* L, int kind, const char* name);
/* Register name -> index in kind; 0, or -1 (out of memory, message at node). */
int mg_load_name_add(mgLoad* L, int kind, const char* name, int index, const mgYNode* node);
/* Free the registry (end of a load). */
void mg_load_names_free(mgLoad* L);
/* Count one more element instance (at node, key): 0, or -1 with
 * "... exceed the limit of MG_LIMIT_INSTANCES instances". */
int mg_load_instance(mgLoad* L, const mgYNode* node, const char* key);

/* A parameter override: `--set name=text` (node == NULL) or a numeric value
 * from an include entry's parameters (has_value; located at file:line:col). */
typedef struct mgParamOverride {
  const char* name;
  const char* text;
  double value;
  int has_value;
  const char* file;
  int line, col;
  int pend;     /* include override: its pending evaluation (spec_bind_load.c), -1 */
  int nmatch;   /* --set: parameter instances it set */
  int main_hit; /* --set: it names a parameter of the main file */
} mgParamOverride;

/* ---- spec_extends.c */
/* What a resolved `extends:` chain keeps alive while its file is loaded. */
typedef struct mgExtends {
  mgYDoc* doc[MG_INCLUDE_DEPTH_MAX + 2]; /* the base files */
  int ndoc;
  mgYNode** syn; /* merged collections (their children belong to the documents) */
  int nsyn, capsyn;
} mgExtends;
/* The root to load for document doc of file canon: doc->root, or with its
 * `extends:` chain merged (docs/model-format.md, "extends"); NULL with the
 * error in L->err. */
mgYNode* mg_load_extends(mgLoad* L, mgYDoc* doc, const char* canon, mgExtends* x);
void mg_load_extends_free(mgExtends* x);

/* ---- spec_free.c */
/* Copy a string into the spec's arena; NULL when out of memory. */
const char* mg_load_arena_str(mgSpec* spec, const char* s);

/* ---- spec_params.c */
/* Resolve a `parameters:` map (may be NULL) with include overrides `ov` and
 * the --set list L->gset into `out` (predefined g first unless the file
 * defines it, then definition order); *gid (malloc'd, out->n) gets the
 * parameter record of each entry. */
int mg_load_params(mgLoad* L, mgYNode* map, const mgParamOverride* ov, int nov, mgParamTable* out,
                   int** gid);
/* The include prefix without its final '.': "left.car1." -> "left.car1". */
void mg_load_qualifier(const char* prefix, char* out, size_t n);

/* ---- spec_values.c */
/* "KIND 'NAME'" or "KIND #INDEX" for messages. */
void mg_load_context(char* out, size_t n, const char* kind, const char* name, int index);
/* The scope numbers are evaluated in: L->ex with the names of L->par. */
mgScope mg_load_scope(const mgLoad* L);
/* Evaluate text (a number or expression) in the current scope; 0, or -1 with
 * the reason in msg. The value (read at node, key) is not bound: the
 * parameters it uses shape the spec (spec_bind.h). */
int mg_load_eval(mgLoad* L, const mgYNode* node, const char* key, const char* text, double* out,
                 char* msg, size_t msgsz);
/* Evaluate a scalar node as a number. */
int mg_load_scalar(mgLoad* L, const mgYNode* node, const char* key, double* out);
/* Check flags (positive, nonneg, integer) of an evaluated value. */
int mg_load_check(mgLoad* L, const mgYNode* node, const char* key, double v, unsigned flags);
/* Numeric key of a map: absent -> def (or error if MG_LD_REQUIRED). */
int mg_load_num(mgLoad* L, mgYNode* map, const char* key, double def, unsigned flags,
                const char* ctx, double* out);
/* Vector of 3 numbers; flags apply to each component. */
int mg_load_vec3_node(mgLoad* L, const mgYNode* node, const char* key, unsigned flags,
                      double out[3]);
int mg_load_vec3(mgLoad* L, mgYNode* map, const char* key, const double def[3], unsigned flags,
                 const char* ctx, double out[3]);
/* Boolean: true/false/yes/no/on/off or a numeric expression (nonzero = true). */
int mg_load_bool(mgLoad* L, mgYNode* map, const char* key, int def, int* out);
/* Raw string scalar (NULL if absent and not required). */
int mg_load_str(mgLoad* L, mgYNode* map, const char* key, int required, const char* ctx,
                const mgYNode** node, const char** out);
/* Substitute `{expr}` (integer expressions of the scope) in text. */
int mg_load_subst(mgLoad* L, const mgYNode* node, const char* key, const char* text, char* out,
                  size_t n);
/* Name from a scalar node: substitution, optional prefix, validation. */
int mg_load_name_node(mgLoad* L, const mgYNode* node, const char* key, int prefix,
                      char out[MG_NAME_MAX]);
/* Name key of a map (required). */
int mg_load_name(mgLoad* L, mgYNode* map, const char* key, int prefix, const char* ctx,
                 char out[MG_NAME_MAX]);
/* One of NULL-terminated `names`; absent -> def. */
int mg_load_enum(mgLoad* L, mgYNode* map, const char* key, const char* const* names, int def,
                 int* out);
/* Unit direction: axis name (x, -x, y, -y, z, -z) or a vector (normalised). */
int mg_load_dir(mgLoad* L, mgYNode* map, const char* key, const double def[3], int* given,
                double out[3]);
/* Points: `point: [x,y,z]` or `points: [[..], ..]`; *pt malloc'd (npt x 3),
 * bound as point array `region` (MG_BR_MAGPT, MG_BR_CONTPT) of element index. */
int mg_load_points(mgLoad* L, mgYNode* map, const char* ctx, int required, double** pt, int* npt,
                   const mgYNode** where, int region, int index);
/* Body reference (prefixed): index, or MG_TRACK_BODY if allow_track and "track". */
int mg_load_body_ref(mgLoad* L, mgYNode* map, const char* key, int allow_track, const char* ctx,
                     int* out);
/* Line reference by name (default: line 0). */
int mg_load_line_ref(mgLoad* L, mgYNode* map, const char* key, int* out);
/* Check that the map's keys are in `allowed`. */
int mg_load_keys(mgLoad* L, const mgYNode* map, const char* const* allowed, const char* ctx);
/* Fail unless node is a map / a sequence. */
int mg_load_want_map(mgLoad* L, const mgYNode* node, const char* key);
int mg_load_want_seq(mgLoad* L, const mgYNode* node, const char* key);
/* Append one zeroed element to a growing array (n elements, capacity *cap);
 * returns the new element or NULL when out of memory (the array keeps n). */
void* mg_load_grow(void** arr, int* cap, int n, size_t elsz);
/* Location of a node. */
mgSrcLoc mg_load_loc(const mgLoad* L, const mgYNode* node);

/* ---- spec_bind_load.c: recording parameter bindings (spec_bind.h) */
/* A destination of mg_bind_at (fields as mgBinding). */
typedef struct mgBindDest {
  int region, kind, index, off, a, b, c;
  unsigned flags;
  int comp;
} mgBindDest;
/* Start recording (L->bind, L->rec, the main file's offset slots); -1: out of memory. */
int mg_bind_begin(mgLoad* L);
/* Finish: structural marks, compaction; the store goes to the spec's arena. */
int mg_bind_end(mgLoad* L);
/* Drop the recording (failed load). */
void mg_bind_abort(mgLoad* L);
/* The scope observer (mgScope.note, ud = L): a pending record per evaluation. */
void mg_bind_note(void* ud, const mgYNode* node, const char* key);
/* End of a file whose pending evaluations start at `first`: the unclaimed
 * ones mark their parameters as structural, then all are dropped. */
void mg_bind_file_end(mgLoad* L, int first);
/* Number of pending evaluations so far (the start of an element). */
int mg_bind_npending(const mgLoad* L);
/* Latest pending evaluation of node in the current element, -1. */
int mg_bind_pending(const mgLoad* L, const mgYNode* node);
/* Bind the value last read from node (or, node NULL, the constant `text`)
 * to d: a binding when it used parameters or d refers to bound values,
 * else the destination is left unbound. at: position when node is NULL. */
int mg_bind_at(mgLoad* L, const mgYNode* node, const char* text, const char* key, const mgYNode* at,
               const mgBindDest* d);
/* Where addr lies in the spec under construction: 0 and d, or -1. */
int mg_bind_addr(const mgLoad* L, const void* addr, mgBindDest* d);
/* mg_bind_at with a plain destination found from its address (nothing
 * when the address is not in the spec, e.g. a local variable). */
int mg_bind_auto(mgLoad* L, const mgYNode* node, const char* key, const double* addr,
                 unsigned flags, int comp);
/* Add check flags to the binding at addr (if any). */
int mg_bind_flag(mgLoad* L, const double* addr, unsigned flags);
/* Bind a destination to the value of a parameter of the file (a default). */
int mg_bind_param_value(mgLoad* L, const char* name, const char* key, const mgYNode* at,
                        const mgBindDest* d);
/* Remove the binding of a destination. */
void mg_bind_unbind(mgLoad* L, int region, int index, int off);
/* New aux slots with values v: the first, -1. */
int mg_bind_aux(mgLoad* L, const double* v, int n);
/* The scenario's default vehicle: copy its bindings to a vehicle; remove a
 * vehicle's speed bindings (vehicle -1: the default's); drop the default's. */
int mg_bind_copy_defveh(mgLoad* L, int vehicle);
void mg_bind_unbind_speed(mgLoad* L, int vehicle);
void mg_bind_drop_defveh(mgLoad* L);
/* A file instance with n parameter records: the first record, -1. */
int mg_bind_inst(mgLoad* L, const char* prefix, const char* file, int n);
/* Uses of a parameter definition evaluated in the resolution table: tidx
 * (n) table entries, tdef their definitions, first the instance's first
 * record; *u0, *nu for mg_bind_param. */
int mg_bind_param_uses(mgLoad* L, const int* tidx, int n, const int* tdef, int first, int* u0,
                       int* nu);
/* Record parameter gid (uses u0/nu from mg_bind_param_uses, or those of
 * pending evaluation pend >= 0 for an include override). */
int mg_bind_param(mgLoad* L, int gid, const char* prefix, const char* base, double value,
                  const char* text, int u0, int nu, int pend, const char* file, int line, int col);
/* Its evaluation order (call when it is resolved). */
int mg_bind_param_order(mgLoad* L, int gid);
/* Collect the parameters of a description's numbers; then bind it as a
 * whole (kind MG_BD_*, line and directory for irregularities). */
void mg_bind_desc_begin(mgLoad* L);
int mg_bind_desc_end(mgLoad* L, const mgYNode* node, int kind, int line, const char* dir);

/* ---- descriptions read by the loader and again by mg_spec_set */
struct mgStructSpec;
struct mgNewmarkOptions;
struct mgIrrRailSpec;
struct mgGeomSpec;
/* `track: structure:` map -> a new structure description (malloc'd) and its
 * Newmark options (spec_load_track.c). */
int mg_load_structure_desc(mgYNode* nd, const mgScope* sc, struct mgStructSpec** out,
                           struct mgNewmarkOptions* nm, char* err, size_t errsz);
/* An irregularity rail set map -> a new description (line: its default
 * `line`; dir: directory of relative table files) (spec_load_track.c). */
int mg_load_rails_desc(mgYNode* nd, const mgScope* sc, const char* dir, int line,
                       struct mgIrrRailSpec** out, char* err, size_t errsz);
/* An inline `track: geometry:` map -> a new description (spec_load_geometry.c). */
int mg_load_geometry_desc(mgYNode* nd, const mgScope* sc, struct mgGeomSpec** out, char* err,
                          size_t errsz);

/* ---- spec_load_magnets.c */
/* The magnet model's and the controller's compile() checks of a magnet, as
 * `file:line:col: key: message` at the offending parameter. */
int mg_load_magnet_check(const mgSpecMagnet* g, char* err, size_t errsz);
/* Rotate axis and lateral about the vehicle x axis by cant (rad). */
void mg_load_cant_rotate(double cant, double axis[3], double lateral[3]);

/* ---- spec_load_magnets.c */
/* Parameters of a type's table (magnet, controller, propulsion, speed
 * controller) from map m in table order, with defaults; loc receives each
 * value's location. */
int mg_load_type_params(mgLoad* L, mgYNode* m, const char* ctx, const char* tname, int np,
                        const mgMagnetParam* tab, double* val, mgSrcLoc* loc);

/* ---- spec_repeat.c */
/* Element loader called once per instance of a list element. */
typedef int (*mgLoadElemFn)(mgLoad* L, mgYNode* elem, int index);
/* Run fn for every item of the list `list` (key `key`), expanding `repeat:`. */
int mg_load_list(mgLoad* L, mgYNode* list, const char* key, mgLoadElemFn fn);

/* ---- element loaders (one instance each) */
int mg_load_body(mgLoad* L, mgYNode* elem, int index);       /* spec_load_bodies.c */
int mg_load_connection(mgLoad* L, mgYNode* elem, int index); /* spec_load_elements.c */
int mg_load_contact(mgLoad* L, mgYNode* elem, int index);    /* spec_load_elements.c */
int mg_load_comfort(mgLoad* L, mgYNode* elem, int index);    /* spec_load_elements.c */
int mg_load_magnet(mgLoad* L, mgYNode* elem, int index);     /* spec_load_magnets.c */
int mg_load_include(mgLoad* L, mgYNode* elem, int index);    /* spec_load.c */
int mg_load_propulsion(mgLoad* L, mgYNode* elem, int index); /* spec_load_longitudinal.c */
int mg_load_resistance(mgLoad* L, mgYNode* elem, int index); /* spec_load_longitudinal.c */
int mg_load_disturbance(mgLoad* L, mgYNode* elem, int index); /* spec_load_disturbance.c */
/* `control_centre:` (main file; node NULL: none), spec_load_longitudinal.c */
int mg_load_control_centre(mgLoad* L, mgYNode* node);

/* ---- spec_load_track.c, spec_load_scene.c (main file only) */
int mg_load_track(mgLoad* L, mgYNode* node); /* node NULL: defaults */
/* `track: geometry:` (docs/track-format.md), spec_load_geometry.c; map: the track map */
int mg_load_track_geometry(mgLoad* L, mgYNode* map);
int mg_load_scenario(mgLoad* L, mgYNode* node, mgSpecVehicle* defveh);
int mg_load_vehicle(mgLoad* L, mgYNode* elem, int index); /* one `vehicles:` element */
int mg_load_solver(mgLoad* L, mgYNode* node);
/* speed: map (mode, v, v_kmh, profile) or a number (constant m/s) */
int mg_load_speed(mgLoad* L, mgYNode* node, mgSpecVehicle* veh);

#endif
