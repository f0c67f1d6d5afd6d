/* YAML document tree with source locations (libyaml event parser). */
#include "parse/ynode.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "maglev/limits.h"
#include "maglev/suggest.h"
#include "parse/strmap.h"

/* children of one list or map (a file holds at most MG_LIMIT_FILE_BYTES) */
#define MG_YNODE_MAX_ITEMS (1 << 26)

static char* xstrdup(const char* s) {
  size_t n = strlen(s) + 1;
  char* d = malloc(n);
  if (d) memcpy(d, s, n);
  return d;
}

static mgYNode* node_new(mgtYKind kind, const char* file, const yaml_mark_t* mk) {
  mgYNode* nd = calloc(1, sizeof(*nd));
  if (!nd) return NULL;
  nd->kind = kind;
  nd->file = file;
  nd->line = (int)mk->line + 1;
  nd->col = (int)mk->column + 1;
  return nd;
}

static void node_free(mgYNode* nd) {
  if (!nd) return;
  for (int i = 0; i < nd->n; i++) {
    node_free(nd->item[i]);
    if (nd->key) free(nd->key[i]);
  }
  free(nd->item);
  free(nd->key);
  free(nd->key_line);
  free(nd->key_col);
  free(nd->used);
  free(nd->str);
  free(nd);
}

/* append a child (and key, for maps) to a collection node; the arrays grow
 * by doubling (one realloc per element is quadratic with some allocators) */
static int node_push(mgYNode* nd, mgYNode* child, char* key, int kl, int kc) {
  if (nd->n == MG_YNODE_MAX_ITEMS) return -1;
  if (nd->n == nd->cap) {
    int cap = nd->cap ? (nd->cap > MG_YNODE_MAX_ITEMS / 2 ? MG_YNODE_MAX_ITEMS : 2 * nd->cap) : 4;
    mgYNode** it = realloc(nd->item, (size_t)cap * sizeof(*it));
    if (!it) return -1;
    nd->item = it;
    if (nd->kind == MG_YMAP) {
      char** k = realloc(nd->key, (size_t)cap * sizeof(*k));
      if (!k) return -1;
      nd->key = k;
      int* l = realloc(nd->key_line, (size_t)cap * sizeof(int));
      if (!l) return -1;
      nd->key_line = l;
      int* c = realloc(nd->key_col, (size_t)cap * sizeof(int));
      if (!c) return -1;
      nd->key_col = c;
      unsigned char* u = realloc(nd->used, (size_t)cap);
      if (!u) return -1;
      nd->used = u;
    }
    nd->cap = cap;
  }
  int n = nd->n;
  if (nd->kind == MG_YMAP) {
    nd->key[n] = key;
    nd->key_line[n] = kl;
    nd->key_col[n] = kc;
    nd->used[n] = 0;
  }
  nd->item[n] = child;
  nd->n = n + 1;
  return 0;
}

typedef struct {
  yaml_parser_t parser;
  const char* file;
  const char* text; /* the input (reader errors give a byte offset into it) */
  size_t len;
  char* err;
  size_t errsz;
} Ctx;

/* 1-based line and column (in characters, as libyaml counts) of a byte offset */
static void offset_position(const char* text, size_t len, size_t off, int* line, int* col) {
  int l = 1, c = 1;
  if (off > len) off = len;
  for (size_t i = 0; i < off; i++) {
    unsigned char b = (unsigned char)text[i];
    if (b == '\n') {
      l++;
      c = 1;
    } else if ((b & 0xC0) != 0x80) { /* not a UTF-8 continuation byte */
      c++;
    }
  }
  *line = l;
  *col = c;
}

static int parse_error(Ctx* c) {
  const yaml_parser_t* p = &c->parser;
  int line, col;
  if (p->error == YAML_READER_ERROR) {
    /* the reader (encoding, control characters) knows only the byte offset */
    offset_position(c->text, c->len, p->problem_offset, &line, &col);
  } else {
    const yaml_mark_t* mk = p->problem_offset || p->problem_mark.line || p->problem_mark.column
                                ? &p->problem_mark
                                : &p->context_mark;
    line = (int)mk->line + 1;
    col = (int)mk->column + 1;
  }
  snprintf(c->err, c->errsz, "%s:%d:%d: YAML syntax error: %s%s%s", c->file, line, col,
           p->problem ? p->problem : "unknown", p->context ? " " : "",
           p->context ? p->context : "");
  return -1;
}

/* parse the node whose first event is ev (already consumed) */
static mgYNode* parse_node(Ctx* c, yaml_event_t* ev, int depth);

/* index of key among the first n keys of a map being built: a linear scan
 * for small maps, the hash `keys` (filled here) beyond */
static int key_index(mgYNode* nd, mgStrMap* keys, const char* key, int* oom) {
  if (nd->n < 16) {
    for (int i = 0; i < nd->n; i++)
      if (strcmp(nd->key[i], key) == 0) return i;
    return -1;
  }
  if (keys->cap == 0)
    for (int i = 0; i < nd->n; i++)
      if (mg_strmap_put(keys, nd->key[i], i)) *oom = 1;
  return mg_strmap_get(keys, key);
}

static mgYNode* collection_fail(mgYNode* nd, mgStrMap* keys) {
  mg_strmap_free(keys);
  node_free(nd);
  return NULL;
}

static mgYNode* parse_collection(Ctx* c, mgYNode* nd, int depth) {
  mgStrMap keys = {0, 0, NULL, NULL};
  for (;;) {
    yaml_event_t ev;
    if (!yaml_parser_parse(&c->parser, &ev)) {
      parse_error(c);
      return collection_fail(nd, &keys);
    }
    if (ev.type == YAML_SEQUENCE_END_EVENT || ev.type == YAML_MAPPING_END_EVENT) {
      yaml_event_delete(&ev);
      mg_strmap_free(&keys);
      return nd;
    }
    char* key = NULL;
    int kl = 0, kc = 0;
    if (nd->kind == MG_YMAP) {
      if (ev.type != YAML_SCALAR_EVENT) {
        snprintf(c->err, c->errsz, "%s:%d:%d: mapping keys must be plain scalars", c->file,
                 (int)ev.start_mark.line + 1, (int)ev.start_mark.column + 1);
        yaml_event_delete(&ev);
        return collection_fail(nd, &keys);
      }
      key = xstrdup((const char*)ev.data.scalar.value);
      kl = (int)ev.start_mark.line + 1;
      kc = (int)ev.start_mark.column + 1;
      int oom = !key, dup = key ? key_index(nd, &keys, key, &oom) : -1;
      if (oom || dup >= 0 || (nd->n >= 16 && mg_strmap_put(&keys, key, nd->n))) {
        if (oom || dup < 0)
          snprintf(c->err, c->errsz, "%s:%d:%d: out of memory", c->file, kl, kc);
        else
          snprintf(c->err, c->errsz, "%s:%d:%d: %s: duplicate key (first at line %d)", c->file,
                   kl, kc, key, nd->key_line[dup]);
        free(key);
        yaml_event_delete(&ev);
        return collection_fail(nd, &keys);
      }
      yaml_event_delete(&ev);
      if (!yaml_parser_parse(&c->parser, &ev)) {
        parse_error(c);
        free(key);
        return collection_fail(nd, &keys);
      }
    }
    int el = (int)ev.start_mark.line + 1, ec = (int)ev.start_mark.column + 1;
    mgYNode* child = parse_node(c, &ev, depth + 1);
    if (!child) {
      free(key);
      return collection_fail(nd, &keys);
    }
    if (node_push(nd, child, key, kl, kc)) {
      if (nd->n == MG_YNODE_MAX_ITEMS)
        snprintf(c->err, c->errsz, "%s:%d:%d: more than %d items in one list or map", c->file, el,
                 ec, MG_YNODE_MAX_ITEMS);
      else
        snprintf(c->err, c->errsz, "%s:%d:%d: out of memory", c->file, el, ec);
      free(key);
      node_free(child);
      return collection_fail(nd, &keys);
    }
  }
}

static mgYNode* parse_node(Ctx* c, yaml_event_t* ev, int depth) {
  mgYNode* nd = NULL;
  if (depth > 64) {
    snprintf(c->err, c->errsz, "%s:%d:%d: nesting too deep", c->file,
             (int)ev->start_mark.line + 1, (int)ev->start_mark.column + 1);
    yaml_event_delete(ev);
    return NULL;
  }
  switch (ev->type) {
    case YAML_SCALAR_EVENT:
      nd = node_new(MG_YSCALAR, c->file, &ev->start_mark);
      if (nd) {
        nd->str = xstrdup((const char*)ev->data.scalar.value);
        nd->quoted = ev->data.scalar.style != YAML_PLAIN_SCALAR_STYLE;
      }
      yaml_event_delete(ev);
      return nd;
    case YAML_SEQUENCE_START_EVENT:
      nd = node_new(MG_YSEQ, c->file, &ev->start_mark);
      yaml_event_delete(ev);
      return nd ? parse_collection(c, nd, depth) : NULL;
    case YAML_MAPPING_START_EVENT:
      nd = node_new(MG_YMAP, c->file, &ev->start_mark);
      yaml_event_delete(ev);
      return nd ? parse_collection(c, nd, depth) : NULL;
    case YAML_ALIAS_EVENT:
      snprintf(c->err, c->errsz,
               "%s:%d:%d: YAML aliases are not supported (use parameters or repeat)", c->file,
               (int)ev->start_mark.line + 1, (int)ev->start_mark.column + 1);
      yaml_event_delete(ev);
      return NULL;
    default:
      snprintf(c->err, c->errsz, "%s:%d:%d: unexpected YAML event", c->file,
               (int)ev->start_mark.line + 1, (int)ev->start_mark.column + 1);
      yaml_event_delete(ev);
      return NULL;
  }
}

mgYDoc* mg_ydoc_parse(const char* text, size_t len, const char* file, char* err,
                      size_t errsz) {
  mgYDoc* doc = calloc(1, sizeof(*doc));
  if (!doc) return NULL;
  doc->file = xstrdup(file);
  Ctx c;
  memset(&c, 0, sizeof(c));
  c.file = doc->file;
  c.text = text;
  c.len = len;
  c.err = err;
  c.errsz = errsz;
  if (!yaml_parser_initialize(&c.parser)) {
    snprintf(err, errsz, "%s: cannot initialise YAML parser", file);
    mg_ydoc_free(doc);
    return NULL;
  }
  yaml_parser_set_input_string(&c.parser, (const unsigned char*)text, len);
  int ok = 1;
  for (;;) {
    yaml_event_t ev;
    if (!yaml_parser_parse(&c.parser, &ev)) {
      parse_error(&c);
      ok = 0;
      break;
    }
    yaml_event_type_t t = ev.type;
    if (t == YAML_STREAM_END_EVENT) {
      yaml_event_delete(&ev);
      break;
    }
    if (t == YAML_SCALAR_EVENT || t == YAML_SEQUENCE_START_EVENT ||
        t == YAML_MAPPING_START_EVENT || t == YAML_ALIAS_EVENT) {
      if (doc->root) {
        snprintf(err, errsz, "%s:%d:%d: only one YAML document per file", file,
                 (int)ev.start_mark.line + 1, (int)ev.start_mark.column + 1);
        yaml_event_delete(&ev);
        ok = 0;
        break;
      }
      doc->root = parse_node(&c, &ev, 0);
      if (!doc->root) {
        ok = 0;
        break;
      }
      continue;
    }
    yaml_event_delete(&ev);
  }
  yaml_parser_delete(&c.parser);
  if (!ok) {
    mg_ydoc_free(doc);
    return NULL;
  }
  if (!doc->root) {
    yaml_mark_t mk = {0, 0, 0};
    doc->root = node_new(MG_YMAP, doc->file, &mk);
  }
  return doc;
}

mgYDoc* mg_ydoc_load(const char* path, char* err, size_t errsz) {
  return mg_ydoc_load_at(path, NULL, NULL, err, errsz);
}

mgYDoc* mg_ydoc_load_at(const char* path, const mgYNode* at, const char* key, char* err,
                        size_t errsz) {
  char* buf = NULL;
  size_t len = 0;
  char why[256];
  if (mgu_read_file(path, MG_LIMIT_FILE_BYTES, &buf, &len, why, sizeof(why))) {
    if (at)
      mg_yerr(at, key, err, errsz, "%s: %s", path, why);
    else
      snprintf(err, errsz, "%s: %s", path, why);
    return NULL;
  }
  mgYDoc* doc = mg_ydoc_parse(buf, len, path, err, errsz);
  free(buf);
  return doc;
}

/* deep copy of a subtree, every node in file `file` */
static mgYNode* node_clone(const mgYNode* o, const char* file) {
  mgYNode* nd = calloc(1, sizeof(*nd));
  if (!nd) return NULL;
  nd->kind = o->kind;
  nd->file = file;
  nd->line = o->line;
  nd->col = o->col;
  nd->quoted = o->quoted;
  if (o->str && !(nd->str = xstrdup(o->str))) goto fail;
  if (o->n > 0) {
    nd->item = calloc((size_t)o->n, sizeof(*nd->item));
    if (!nd->item) goto fail;
    if (o->kind == MG_YMAP) {
      nd->key = calloc((size_t)o->n, sizeof(*nd->key));
      nd->key_line = malloc((size_t)o->n * sizeof(int));
      nd->key_col = malloc((size_t)o->n * sizeof(int));
      nd->used = calloc((size_t)o->n, 1);
      if (!nd->key || !nd->key_line || !nd->key_col || !nd->used) goto fail;
      memcpy(nd->key_line, o->key_line, (size_t)o->n * sizeof(int));
      memcpy(nd->key_col, o->key_col, (size_t)o->n * sizeof(int));
    }
    for (int i = 0; i < o->n; i++) {
      nd->n = i + 1; /* freed up to here on failure */
      nd->cap = o->n;
      if (o->key && !(nd->key[i] = xstrdup(o->key[i]))) goto fail;
      if (!(nd->item[i] = node_clone(o->item[i], file))) goto fail;
    }
  }
  return nd;
fail:
  node_free(nd);
  return NULL;
}

mgYDoc* mg_ydoc_clone(const mgYNode* node) {
  if (!node) return NULL;
  mgYDoc* doc = calloc(1, sizeof(*doc));
  if (!doc) return NULL;
  doc->file = xstrdup(node->file ? node->file : "");
  doc->root = doc->file ? node_clone(node, doc->file) : NULL;
  if (!doc->root) {
    mg_ydoc_free(doc);
    return NULL;
  }
  return doc;
}

void mg_ydoc_free(mgYDoc* doc) {
  if (!doc) return;
  node_free(doc->root);
  free(doc->file);
  free(doc);
}

int mg_ymap_find(const mgYNode* map, const char* key) {
  if (!map || map->kind != MG_YMAP) return -1;
  for (int i = 0; i < map->n; i++)
    if (strcmp(map->key[i], key) == 0) return i;
  return -1;
}

mgYNode* mg_ymap_get(mgYNode* map, const char* key) {
  int i = mg_ymap_find(map, key);
  if (i < 0) return NULL;
  map->used[i] = 1;
  return map->item[i];
}

const char* mg_did_you_mean(const char* word, const char* const* list) {
  return mgu_did_you_mean(word, list);
}

int mg_ymap_check_keys(const mgYNode* map, const char* const* allowed, const char* context,
                       char* err, size_t errsz) {
  if (!map || map->kind != MG_YMAP) return 0;
  for (int i = 0; i < map->n; i++) {
    int ok = 0;
    for (int j = 0; allowed[j]; j++)
      if (strcmp(map->key[i], allowed[j]) == 0) ok = 1;
    if (ok) continue;
    const char* s = mg_did_you_mean(map->key[i], allowed);
    const char* file = map->item[i]->file; /* the key's file (a merged map mixes files) */
    if (s)
      snprintf(err, errsz, "%s:%d:%d: %s: unknown key in %s (did you mean '%s'?)", file,
               map->key_line[i], map->key_col[i], map->key[i], context, s);
    else
      snprintf(err, errsz, "%s:%d:%d: %s: unknown key in %s", file, map->key_line[i],
               map->key_col[i], map->key[i], context);
    return -1;
  }
  return 0;
}

int mg_yerr(const mgYNode* node, const char* key, char* err, size_t errsz, const char* fmt,
            ...) {
  char msg[768];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof(msg), fmt, ap);
  va_end(ap);
  if (node)
    snprintf(err, errsz, "%s:%d:%d: %s: %s", node->file, node->line, node->col,
             key ? key : "value", msg);
  else
    snprintf(err, errsz, "%s: %s", key ? key : "value", msg);
  return -1;
}

int mg_yerr_key(const mgYNode* map, const char* key, char* err, size_t errsz, const char* fmt,
                ...) {
  char msg[768];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof(msg), fmt, ap);
  va_end(ap);
  int i = mg_ymap_find(map, key);
  if (i >= 0)
    snprintf(err, errsz, "%s:%d:%d: %s: %s", map->item[i]->file, map->key_line[i], map->key_col[i],
             key, msg);
  else if (map)
    snprintf(err, errsz, "%s:%d:%d: %s: %s", map->file, map->line, map->col, key, msg);
  else
    snprintf(err, errsz, "%s: %s", key, msg);
  return -1;
}
