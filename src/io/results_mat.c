/* timeseries.mat (MATLAB level 5, readable by MATLAB, Octave and
 * scipy.io.loadmat) through libmatio. Layout (docs/cli.md, "Output formats"):
 *   t                 time [s], nrow x 1
 *   one struct per channel group: the channel name split at its dots, each
 *                     part made a valid MATLAB name (other characters -> '_',
 *                     a leading non-letter gets an 'x'), e.g. frame.z ->
 *                     frame.z, left.car1.cabin.az -> left.car1.cabin.az,
 *                     lev1.1.gap -> lev1.x1.gap; leaves are nrow x 1 doubles
 *   channels, channel_vars, channel_units, channel_descriptions
 *                     nch x 1 cells: the names, the MATLAB paths of the data
 *                     ("lev1.x1.gap"), units and meanings, in CSV column order
 *   parameters        struct of the model-file parameters; parameter_names cell
 *   model_file, model_text, summary_json, status   char (UTF-16: scipy and Octave
 *                     decode it; MATLAB's char is UTF-16)
 * Names that clash with these variables or with each other get a trailing '_'.
 * matio's logging is left uninitialised, so it prints nothing. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/results_writer.h"
#include "maglev/recorder.h"
#include "maglev/results.h"

#ifdef MG_HAVE_MATIO
#include <matio.h>

#define MAT_NAME_MAX 64 /* MATLAB namelengthmax 63 + terminating 0 */

static const char* const reserved[] = {"t",           "channels",        "channel_vars",
                                       "channel_units", "channel_descriptions", "parameters",
                                       "parameter_names", "model_file",  "model_text",
                                       "summary_json",  "status",        NULL};

/* a node of the channel tree: a struct (col < 0) or a leaf (column col) */
typedef struct {
  char name[MAT_NAME_MAX];
  int col;
  int child, next; /* first child, next sibling (-1 none) */
} Node;

typedef struct {
  Node* n;
  int nn, cap;
} Tree;

/* a MATLAB name from one part of a channel name */
static void sanitize(const char* s, size_t len, char* out) {
  size_t o = 0;
  int letter = (s[0] >= 'A' && s[0] <= 'Z') || (s[0] >= 'a' && s[0] <= 'z');
  if (!letter) out[o++] = 'x';
  for (size_t i = 0; i < len && o < MAT_NAME_MAX - 2; i++) {
    char c = s[i];
    int ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    out[o++] = ok ? c : '_';
  }
  out[o] = 0;
}

static int add_node(Tree* t, int parent, const char* name, int col) {
  if (t->nn == t->cap) {
    int cap = t->cap ? 2 * t->cap : 64;
    Node* n = realloc(t->n, (size_t)cap * sizeof(Node));
    if (!n) return -1;
    t->n = n;
    t->cap = cap;
  }
  int k = t->nn++;
  Node* nd = &t->n[k];
  snprintf(nd->name, sizeof(nd->name), "%s", name);
  nd->col = col;
  nd->child = nd->next = -1;
  int* link = &t->n[parent].child;
  while (*link >= 0) link = &t->n[*link].next;
  *link = k;
  return k;
}

/* a tree with its root (node 0, a struct named `name`) */
static int tree_init(Tree* t, const char* name) {
  t->n = malloc(64 * sizeof(Node));
  if (!t->n) return -1;
  t->cap = 64;
  t->nn = 1;
  snprintf(t->n[0].name, MAT_NAME_MAX, "%s", name);
  t->n[0].col = -1;
  t->n[0].child = t->n[0].next = -1;
  return 0;
}

static int find_child(const Tree* t, int parent, const char* name) {
  for (int c = t->n[parent].child; c >= 0; c = t->n[c].next)
    if (!strcmp(t->n[c].name, name)) return c;
  return -1;
}

static int is_reserved(int parent, const char* name) {
  for (int i = 0; parent == 0 && reserved[i]; i++)
    if (!strcmp(name, reserved[i])) return 1;
  return 0;
}

/* a name not used by a sibling (nor reserved at the top) */
static void unique_name(const Tree* t, int parent, char* name) {
  while ((find_child(t, parent, name) >= 0 || is_reserved(parent, name)) &&
         strlen(name) < MAT_NAME_MAX - 1)
    strcat(name, "_");
}

/* insert channel col; path receives its MATLAB path. Returns 0 or -1. */
static int insert(Tree* t, const char* cname, int col, char* path, size_t pathsz) {
  int cur = 0;
  const char* p = cname;
  path[0] = 0;
  for (;;) {
    const char* dot = strchr(p, '.');
    size_t len = dot ? (size_t)(dot - p) : strlen(p);
    char part[MAT_NAME_MAX];
    sanitize(len ? p : "_", len ? len : 1, part);
    int k;
    if (dot) { /* a struct: reuse one of that name, else a new one */
      k = find_child(t, cur, part);
      while (k >= 0 && t->n[k].col >= 0 && strlen(part) < MAT_NAME_MAX - 1) {
        strcat(part, "_");
        k = find_child(t, cur, part);
      }
      if (k < 0) {
        unique_name(t, cur, part);
        k = add_node(t, cur, part, -1);
      }
    } else {
      unique_name(t, cur, part);
      k = add_node(t, cur, part, col);
    }
    if (k < 0) return -1;
    size_t pl = strlen(path);
    snprintf(path + pl, pathsz - pl, "%s%s", pl ? "." : "", t->n[k].name);
    if (!dot) return 0;
    cur = k;
    p = dot + 1;
  }
}

/* UTF-8 to UTF-16 code units (invalid bytes become '?') */
static mat_uint16_t* utf16(const char* s, size_t* n) {
  size_t len = strlen(s), o = 0;
  mat_uint16_t* u = malloc((len + 1) * 2 * sizeof(mat_uint16_t));
  if (!u) return NULL;
  const unsigned char* b = (const unsigned char*)s;
  for (size_t i = 0; i < len;) {
    unsigned c = b[i], cp = '?';
    int k = c < 0x80 ? 0 : (c & 0xE0) == 0xC0 ? 1 : (c & 0xF0) == 0xE0 ? 2 : (c & 0xF8) == 0xF0 ? 3 : -1;
    if (k == 0) {
      cp = c;
    } else if (k > 0 && i + (size_t)k < len + 0) {
      cp = c & (0x3F >> k);
      for (int j = 1; j <= k; j++) {
        if ((b[i + (size_t)j] & 0xC0) != 0x80) {
          cp = '?';
          k = j - 1;
          break;
        }
        cp = (cp << 6) | (b[i + (size_t)j] & 0x3F);
      }
    } else {
      k = 0;
    }
    i += (size_t)k + 1;
    if (cp >= 0x10000) {
      cp -= 0x10000;
      u[o++] = (mat_uint16_t)(0xD800 + (cp >> 10));
      u[o++] = (mat_uint16_t)(0xDC00 + (cp & 0x3FF));
    } else {
      u[o++] = (mat_uint16_t)cp;
    }
  }
  *n = o;
  return u;
}

static matvar_t* make_char(const char* name, const char* s) {
  size_t n = 0;
  mat_uint16_t* u = utf16(s ? s : "", &n);
  if (!u) return NULL;
  size_t dims[2] = {1, n};
  matvar_t* v = Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UTF16, 2, dims, u, 0);
  free(u);
  return v;
}

static matvar_t* make_cell(const char* name, int n, const char* const* s) {
  size_t dims[2] = {(size_t)n, 1};
  matvar_t** cells = calloc((size_t)(n > 0 ? n : 1), sizeof(matvar_t*));
  if (!cells) return NULL;
  matvar_t* c = Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, cells, 0);
  free(cells);
  for (int i = 0; c && i < n; i++) {
    matvar_t* e = make_char(NULL, s[i]);
    if (!e) {
      Mat_VarFree(c);
      return NULL;
    }
    Mat_VarSetCell(c, i, e);
  }
  return c;
}

static matvar_t* make_vec(const char* name, long n, double* data) {
  size_t dims[2] = {(size_t)n, 1};
  return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data, 0);
}

static int write_var(mat_t* mat, matvar_t* v) {
  if (!v) return -1;
  int rc = Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE);
  Mat_VarFree(v);
  return rc ? -1 : 0;
}

/* the variable of node k (a struct of its children, or a leaf column) */
static matvar_t* node_var(const Tree* t, int k, const mgResultsData* r, double* col) {
  const Node* nd = &t->n[k];
  if (nd->col >= 0) {
    size_t stride = (size_t)r->ncol + 1;
    for (long i = 0; i < r->nrow; i++) col[i] = r->rows[(size_t)i * stride + (size_t)nd->col + 1];
    return make_vec(nd->name, r->nrow, col);
  }
  int nf = 0;
  for (int c = nd->child; c >= 0; c = t->n[c].next) nf++;
  const char** fields = calloc((size_t)nf + 1, sizeof(char*));
  if (!fields) return NULL;
  nf = 0;
  for (int c = nd->child; c >= 0; c = t->n[c].next) fields[nf++] = t->n[c].name;
  size_t dims[2] = {1, 1};
  matvar_t* st = Mat_VarCreateStruct2(nd->name, 2, dims, fields);
  free(fields);
  for (int c = nd->child; st && c >= 0; c = t->n[c].next) {
    matvar_t* f = node_var(t, c, r, col);
    if (!f) {
      Mat_VarFree(st);
      return NULL;
    }
    matvar_t* old = Mat_VarSetStructFieldByName(st, t->n[c].name, 0, f);
    if (old) Mat_VarFree(old);
  }
  return st;
}

static matvar_t* params_var(const mgResultsData* r, double* col) {
  Tree t = {0};
  int bad = tree_init(&t, "parameters");
  for (int p = 0; !bad && p < r->nparam; p++) {
    char nm[MAT_NAME_MAX];
    sanitize(r->param_name[p], strlen(r->param_name[p]), nm);
    while (find_child(&t, 0, nm) >= 0 && strlen(nm) < MAT_NAME_MAX - 1) strcat(nm, "_");
    bad = add_node(&t, 0, nm, p) < 0;
  }
  matvar_t* v = NULL;
  if (!bad) {
    int nf = r->nparam;
    const char** fields = calloc((size_t)nf + 1, sizeof(char*));
    size_t dims[2] = {1, 1};
    int i = 0;
    for (int c = t.n[0].child; fields && c >= 0; c = t.n[c].next) fields[i++] = t.n[c].name;
    v = fields ? Mat_VarCreateStruct2("parameters", 2, dims, fields) : NULL;
    free(fields);
    for (int c = t.n[0].child; v && c >= 0; c = t.n[c].next) {
      size_t d1[2] = {1, 1};
      col[0] = r->param_value[t.n[c].col];
      matvar_t* f = Mat_VarCreate(t.n[c].name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, d1, col, 0);
      matvar_t* old = f ? Mat_VarSetStructFieldByName(v, t.n[c].name, 0, f) : NULL;
      if (old) Mat_VarFree(old);
      if (!f) {
        Mat_VarFree(v);
        v = NULL;
      }
    }
  }
  free(t.n);
  return v;
}

static int write_mat(const char* path, const mgResultsData* r, char* err, size_t errsz) {
  mat_t* mat = Mat_CreateVer(path, NULL, MAT_FT_MAT5);
  if (!mat) {
    snprintf(err, errsz, "%s: cannot create MAT file", path);
    return -1;
  }
  Tree t = {0};
  int bad = tree_init(&t, "");
  char** vars = calloc((size_t)r->ncol + 1, sizeof(char*));
  char* vbuf = malloc((size_t)(r->ncol + 1) * 4 * MAT_NAME_MAX);
  double* col = malloc((size_t)(r->nrow > 0 ? r->nrow : 1) * sizeof(double));
  bad = bad || !vars || !vbuf || !col;
  for (int j = 0; !bad && j < r->ncol; j++) {
    vars[j] = vbuf + (size_t)j * 4 * MAT_NAME_MAX;
    bad = insert(&t, r->name[j], j, vars[j], 4 * MAT_NAME_MAX);
  }
  /* the time, then one variable per top-level group */
  if (!bad) {
    size_t stride = (size_t)r->ncol + 1;
    for (long i = 0; i < r->nrow; i++) col[i] = r->rows[(size_t)i * stride];
    bad = write_var(mat, make_vec("t", r->nrow, col));
  }
  for (int c = bad ? -1 : t.n[0].child; !bad && c >= 0; c = t.n[c].next)
    bad = write_var(mat, node_var(&t, c, r, col));
  bad = bad || write_var(mat, make_cell("channels", r->ncol, r->name)) ||
        write_var(mat, make_cell("channel_vars", r->ncol, (const char* const*)vars)) ||
        write_var(mat, make_cell("channel_units", r->ncol, r->unit)) ||
        write_var(mat, make_cell("channel_descriptions", r->ncol, r->desc));
  if (!bad && r->nparam > 0)
    bad = write_var(mat, params_var(r, col)) ||
          write_var(mat, make_cell("parameter_names", r->nparam, r->param_name));
  bad = bad || write_var(mat, make_char("model_file", r->model_file)) ||
        write_var(mat, make_char("model_text", r->model_text ? r->model_text : "")) ||
        write_var(mat, make_char("summary_json", r->summary_json ? r->summary_json : "")) ||
        write_var(mat, make_char("status", r->status));
  free(t.n);
  free(vars);
  free(vbuf);
  free(col);
  if (Mat_Close(mat) || bad) {
    snprintf(err, errsz, "%s: MAT write failed", path);
    return -1;
  }
  return 0;
}

/* a char variable (UINT8/UTF-8 or UINT16) into s, ASCII only */
static void char_value(const matvar_t* v, char* s, size_t sz) {
  s[0] = 0;
  if (!v || v->class_type != MAT_C_CHAR || !v->data) return;
  size_t n = 1;
  for (int d = 0; d < v->rank; d++) n *= v->dims[d];
  size_t o = 0;
  for (size_t i = 0; i < n && o + 1 < sz; i++) {
    unsigned c = v->data_type == MAT_T_UINT16 || v->data_type == MAT_T_UTF16
                     ? ((const mat_uint16_t*)v->data)[i]
                     : ((const unsigned char*)v->data)[i];
    s[o++] = c < 0x80 ? (char)c : '?';
  }
  s[o] = 0;
}

static int read_mat(const char* path, mgResults** out, char* err, size_t errsz) {
  mat_t* mat = Mat_Open(path, MAT_ACC_RDONLY);
  if (!mat) {
    snprintf(err, errsz, "%s: not a MAT file", path);
    return -1;
  }
  int rc = -1;
  mgResults* r = NULL;
  matvar_t *names = Mat_VarRead(mat, "channels"), *vars = Mat_VarRead(mat, "channel_vars");
  matvar_t *units = Mat_VarRead(mat, "channel_units"), *tv = Mat_VarRead(mat, "t");
  matvar_t* top = NULL;
  if (names && vars && units && tv && names->class_type == MAT_C_CELL && vars->class_type == MAT_C_CELL &&
      tv->class_type == MAT_C_DOUBLE && tv->data && names->rank == 2) {
    int n = (int)(names->dims[0] * names->dims[1]);
    long nrow = (long)(tv->dims[0] * tv->dims[1]);
    r = mg_results_alloc(n + 1, nrow);
    if (r) {
      rc = 0;
      snprintf(r->name[0], MG_CHAN_NAME_MAX, "t");
      snprintf(r->unit[0], MG_UNIT_MAX, "s");
      memcpy(r->data, tv->data, (size_t)nrow * sizeof(double));
    }
    char topname[4 * MAT_NAME_MAX] = "";
    for (int j = 0; rc == 0 && j < n; j++) {
      char pth[4 * MAT_NAME_MAX];
      char_value(Mat_VarGetCell(names, j), r->name[j + 1], MG_CHAN_NAME_MAX);
      char_value(Mat_VarGetCell(units, j), r->unit[j + 1], MG_UNIT_MAX);
      char_value(Mat_VarGetCell(vars, j), pth, sizeof(pth));
      char* dot = strchr(pth, '.');
      if (dot) *dot = 0;
      if (!top || strcmp(topname, pth)) {
        Mat_VarFree(top);
        top = Mat_VarRead(mat, pth);
        snprintf(topname, sizeof(topname), "%s", pth);
      }
      matvar_t* v = top;
      for (char* p = dot ? dot + 1 : NULL; v && p;) {
        char* e = strchr(p, '.');
        if (e) *e = 0;
        v = v->class_type == MAT_C_STRUCT ? Mat_VarGetStructFieldByName(v, p, 0) : NULL;
        p = e ? e + 1 : NULL;
      }
      if (!v || v->class_type != MAT_C_DOUBLE || !v->data || (long)(v->dims[0] * v->dims[1]) != nrow)
        rc = -1;
      else
        memcpy(r->data + (size_t)(j + 1) * (size_t)nrow, v->data, (size_t)nrow * sizeof(double));
    }
  }
  Mat_VarFree(top);
  Mat_VarFree(names);
  Mat_VarFree(vars);
  Mat_VarFree(units);
  Mat_VarFree(tv);
  Mat_Close(mat);
  if (rc) {
    mg_results_free(r);
    snprintf(err, errsz, "%s: not a maglev timeseries.mat (needs t, channels, channel_vars, ...)",
             path);
    return -1;
  }
  *out = r;
  return 0;
}

int mg_mat_write(const char* path, int nvar, const mgMatVar* v, char* err, size_t errsz) {
  mat_t* mat = Mat_CreateVer(path, NULL, MAT_FT_MAT5);
  if (!mat) {
    snprintf(err, errsz, "%s: cannot create MAT file", path);
    return -1;
  }
  int bad = 0;
  for (int i = 0; i < nvar && !bad; i++) {
    if (v[i].data) {
      size_t dims[2] = {(size_t)v[i].nrow, (size_t)v[i].ncol};
      bad = write_var(mat, Mat_VarCreate(v[i].name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                         (void*)v[i].data, 0));
    } else {
      bad = write_var(mat, make_cell(v[i].name, v[i].nrow, v[i].str));
    }
  }
  if (Mat_Close(mat) || bad) {
    snprintf(err, errsz, "%s: MAT write failed", path);
    return -1;
  }
  return 0;
}

#else
int mg_mat_write(const char* path, int nvar, const mgMatVar* v, char* err, size_t errsz) {
  (void)nvar, (void)v;
  snprintf(err, errsz, "%s: this maglev was built without MAT support (libmatio-dev)", path);
  return -1;
}
static int write_mat(const char* path, const mgResultsData* r, char* err, size_t errsz) {
  (void)r;
  snprintf(err, errsz, "%s: this maglev was built without MAT support (libmatio-dev)", path);
  return -1;
}
static int read_mat(const char* path, mgResults** out, char* err, size_t errsz) {
  (void)out;
  snprintf(err, errsz, "%s: this maglev was built without MAT support (libmatio-dev)", path);
  return -1;
}
#endif

const mgResultsWriter mg_results_mat = {MG_FORMAT_MAT, "mat", "timeseries.mat", write_mat, read_mat};
