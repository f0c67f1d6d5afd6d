/* YAML document tree with source locations, built on libyaml.
 *
 * The loader of every model, spec and scenario file walks this tree: each node
 * knows its file, line and column (1-based) so that every error can be given
 * as `file:line:column: key: message`. */
#ifndef MAGLEV_PARSE_YNODE_H
#define MAGLEV_PARSE_YNODE_H

#include <stddef.h>

typedef enum { MG_YSCALAR, MG_YSEQ, MG_YMAP } mgtYKind;

typedef struct mgYNode mgYNode;
struct mgYNode {
  mgtYKind kind;
  const char* file;  // file name (owned by the document)
  int line, col;     // 1-based position of the node
  char* str;         // scalar text (MG_YSCALAR)
  int quoted;        // scalar was quoted in the source
  int n;             // number of children (seq items or map pairs)
  int cap;           // room for children (while the tree is built)
  mgYNode** item;    // seq items, or map values (n)
  char** key;        // map keys (n), NULL for sequences
  int* key_line;     // map key positions (n)
  int* key_col;
  unsigned char* used;  // map: key consumed by the loader (for unknown-key checks)
};

typedef struct mgYDoc {
  mgYNode* root;
  char* file;
} mgYDoc;

/* Parse a YAML file into a tree. Returns NULL and fills err with
 * `file:line:column: message` on failure. */
mgYDoc* mg_ydoc_load(const char* path, char* err, size_t errsz);

/* mg_ydoc_load for a file named at node `at` (an include or extends entry,
 * a file: key): a file that cannot be read (missing, a directory, larger
 * than MG_LIMIT_FILE_BYTES) is reported at `at` as `file:line:col: key:
 * PATH: reason`; YAML errors point into the file read. */
mgYDoc* mg_ydoc_load_at(const char* path, const mgYNode* at, const char* key, char* err,
                        size_t errsz);

/* Parse YAML text (file is the name used in messages). */
mgYDoc* mg_ydoc_parse(const char* text, size_t len, const char* file, char* err,
                      size_t errsz);

/* A document holding a deep copy of the subtree at node (its nodes keep
 * their positions; their file is the copy's own copy of node->file).
 * NULL when out of memory. */
mgYDoc* mg_ydoc_clone(const mgYNode* node);

/* Free a document. */
void mg_ydoc_free(mgYDoc* doc);

/* Map lookup; marks the key as used. NULL if absent or node is not a map. */
mgYNode* mg_ymap_get(mgYNode* map, const char* key);

/* Index of key in a map, or -1. Does not mark the key as used. */
int mg_ymap_find(const mgYNode* map, const char* key);

/* Check that every key of a map is in the NULL-terminated list `allowed`
 * and appears once. On failure fills err with
 * `file:line:col: KEY: unknown key in CONTEXT (did you mean 'X'?)` and returns -1. */
int mg_ymap_check_keys(const mgYNode* map, const char* const* allowed,
                       const char* context, char* err, size_t errsz);

/* Closest entry of a NULL-terminated list to `word` (edit distance <= 3),
 * or NULL. */
const char* mg_did_you_mean(const char* word, const char* const* list);

/* Format `file:line:col: key: message` for a node into err. Returns -1. */
int mg_yerr(const mgYNode* node, const char* key, char* err, size_t errsz,
            const char* fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* Format an error at the position of key `key` in map `map` (the key itself,
 * not its value). Returns -1. */
int mg_yerr_key(const mgYNode* map, const char* key, char* err, size_t errsz,
                const char* fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* "a map", "a list" or "a scalar" (for messages). */
const char* mg_ynode_kind_name(const mgYNode* node);

struct mgScope;

/* Number of a scalar node: a number or an expression of the scope's names
 * (expr.h). Returns 0, or -1 with `file:line:col: key: message` in err
 * ("expected a number or expression, got a list", "undefined parameter ..."). */
int mg_ynum(const mgYNode* node, const char* key, const struct mgScope* sc, double* out,
            char* err, size_t errsz);

/* Number at map[key], read by mg_ynum: 0 set, 1 absent (*out unchanged),
 * -1 error. */
int mg_ymap_num(mgYNode* map, const char* key, const struct mgScope* sc, double* out, char* err,
                size_t errsz);

#endif
