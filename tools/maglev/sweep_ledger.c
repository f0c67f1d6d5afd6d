/* maglev sweep: the ledger. Every rank appends one line per finished run to
 * its own DIR/rows/rank<r>.csv (the run's row of sweep.csv, written with one
 * write() and flushed) and its timing to DIR/rows/timing<r>.csv. A run is
 * done when its row is there, whoever wrote it: --resume computes the
 * others. Rank 0 merges every row file in run order into DIR/sweep.csv, so
 * the table is the same bytes whatever the number of ranks or processes,
 * the order they finished in, or how often the sweep was resumed. The
 * definition of the runs is kept in DIR/sweep_def.txt; --resume refuses a
 * different one. */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "commands.h"
#include "maglev/status.h"
#include "sweep.h"

static int mkdir_p(const char* dir) {
  char buf[2048];
  if (strlen(dir) >= sizeof(buf)) return -1;
  strcpy(buf, dir);
  for (char* p = buf + 1; *p; p++)
    if (*p == '/') {
      *p = 0;
      if (mkdir(buf, 0777) && errno != EEXIST) return -1;
      *p = '/';
    }
  if (mkdir(buf, 0777) && errno != EEXIST) return -1;
  struct stat sb;
  return stat(buf, &sb) == 0 && S_ISDIR(sb.st_mode) ? 0 : -1;
}

/* a whole file into a 0-terminated buffer (the caller's), NULL if unreadable */
static char* slurp(const char* path, size_t* len) {
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  size_t cap = 1 << 16, n = 0;
  char* s = malloc(cap);
  while (s) {
    n += fread(s + n, 1, cap - n - 1, f);
    if (n < cap - 1) break;
    char* t = realloc(s, cap * 2);
    if (!t) {
      free(s);
      s = NULL;
    }
    s = t;
    cap *= 2;
  }
  int bad = ferror(f);
  fclose(f);
  if (!s || bad) {
    free(s);
    return NULL;
  }
  s[n] = 0;
  if (len) *len = n;
  return s;
}

/* files of DIR/rows named PREFIX<r>.csv, one call of fn per file */
static int each_file(const Sweep* S, const char* prefix, int (*fn)(const char* path, void* ctx),
                     void* ctx) {
  char dir[2100];
  snprintf(dir, sizeof(dir), "%s/rows", S->outdir);
  DIR* d = opendir(dir);
  if (!d) return errno == ENOENT ? 0 : -1;
  int rc = 0;
  size_t pl = strlen(prefix);
  struct dirent* e;
  while (rc == 0 && (e = readdir(d))) {
    size_t n = strlen(e->d_name);
    if (n <= pl + 4 || strncmp(e->d_name, prefix, pl) || strcmp(e->d_name + n - 4, ".csv")) continue;
    char path[2400];
    snprintf(path, sizeof(path), "%s/%s", dir, e->d_name);
    rc = fn(path, ctx);
  }
  closedir(d);
  return rc;
}

static int remove_file(const char* path, void* ctx) {
  (void)ctx;
  return unlink(path) ? -1 : 0;
}

/* resume: cut a row file after its last complete line (a kill during a write) */
static int trim_file(const char* path, void* ctx) {
  (void)ctx;
  size_t n;
  char* s = slurp(path, &n);
  if (!s) return -1;
  size_t keep = n;
  while (keep > 0 && s[keep - 1] != '\n') keep--;
  free(s);
  return keep < n ? truncate(path, (off_t)keep) : 0;
}

/* keep the lines of a file for which keep(line, ctx) is nonzero (the file
 * rewritten under a temporary name and renamed); 0 or -1 */
static int filter_file(const char* path, int (*keep)(const char* line, void* ctx), void* ctx,
                       long* dropped) {
  size_t n;
  char* s = slurp(path, &n);
  if (!s) return -1;
  char tmp[2500];
  snprintf(tmp, sizeof(tmp), "%s.tmp", path);
  FILE* f = NULL;
  long drop = 0;
  int bad = 0;
  for (char* line = s; *line && !bad;) {
    char* nl = strchr(line, '\n');
    if (!nl) break;
    *nl = 0;
    if (keep(line, ctx)) {
      if (!f && !(f = fopen(tmp, "w"))) bad = 1;
      if (f && fprintf(f, "%s\n", line) < 0) bad = 1;
    } else {
      drop++;
    }
    line = nl + 1;
  }
  free(s);
  if (drop == 0) { /* nothing to drop: leave the file alone */
    if (f) fclose(f);
    unlink(tmp);
    return bad ? -1 : 0;
  }
  if (!f && !bad && !(f = fopen(tmp, "w"))) bad = 1;
  if (f && fclose(f)) bad = 1;
  if (bad || rename(tmp, path)) {
    unlink(tmp);
    return -1;
  }
  if (dropped) *dropped += drop;
  return 0;
}

/* resume: a row whose worker crashed (status "crashed": killed by a
 * signal, e.g. the OOM killer, or ended without a result) holds no result
 * of its point, so it is dropped and the run computed again */
typedef struct {
  const Sweep* S;
  const unsigned char* done;
  long ncrashed;
} Drop;

static int not_crashed(const char* line, void* ctx) {
  const Drop* c = ctx;
  const char* f = line;
  for (int i = 0; i < 1 + c->S->npar && f; i++) /* run, parameters: numbers, no commas */
    if ((f = strchr(f, ','))) f++;
  return !f || strncmp(f, "crashed,", 8);
}

static int drop_crashed(const char* path, void* ctx) {
  Drop* c = ctx;
  return filter_file(path, not_crashed, c, &c->ncrashed);
}

/* resume: timing lines of runs with a row (not of crashed runs, nor of a
 * run killed between its timing and its row): every run once */
static int timing_done(const char* line, void* ctx) {
  const Drop* c = ctx;
  char* e;
  long k = strtol(line, &e, 10);
  return e != line && *e == ',' && k >= 0 && k < c->S->nrun && c->done[k];
}

static int drop_timing(const char* path, void* ctx) { return filter_file(path, timing_done, ctx, NULL); }

/* the run index of each complete line of a row file */
typedef struct {
  const Sweep* S;
  unsigned char* done;
  long ndone;
  char** row; /* merge: (nrun) the line of each run (first one wins), or NULL */
} Scan;

static int scan_file(const char* path, void* ctx) {
  Scan* c = ctx;
  char* s = slurp(path, NULL);
  if (!s) return -1;
  for (char* line = s; *line;) {
    char* nl = strchr(line, '\n');
    if (!nl) break; /* an incomplete last line */
    char* e;
    long k = strtol(line, &e, 10);
    if (e != line && *e == ',' && k >= 0 && k < c->S->nrun && !c->done[k]) {
      c->done[k] = 1;
      c->ndone++;
      if (c->row) {
        size_t len = (size_t)(nl - line) + 1;
        c->row[k] = malloc(len + 1);
        if (!c->row[k]) {
          free(s);
          return -1;
        }
        memcpy(c->row[k], line, len);
        c->row[k][len] = 0;
      }
    }
    line = nl + 1;
  }
  free(s);
  return 0;
}

int sw_ledger_prepare(const Sweep* S, int resume, unsigned char* done, long* ndone) {
  char path[2100], rows[2100];
  snprintf(rows, sizeof(rows), "%s/rows", S->outdir);
  snprintf(path, sizeof(path), "%s/sweep_def.txt", S->outdir);
  if (mkdir_p(S->outdir) || mkdir_p(rows)) {
    fprintf(stderr, "maglev sweep: cannot create %s: %s\n", rows, strerror(errno));
    return MG_EXIT_IO;
  }
  char* def = sw_grid_definition(S);
  if (!def) {
    fprintf(stderr, "maglev sweep: out of memory\n");
    return MG_EXIT_IO;
  }
  memset(done, 0, (size_t)S->nrun);
  *ndone = 0;
  int rc = MG_EXIT_OK;
  if (resume) {
    char* old = slurp(path, NULL);
    if (!old) {
      fprintf(stderr, "maglev sweep: --resume: no sweep to resume in %s (no sweep_def.txt)\n",
              S->outdir);
      rc = MG_EXIT_USAGE;
    } else if (strcmp(old, def)) {
      int line = 1;
      for (size_t i = 0; old[i] && old[i] == def[i]; i++) line += old[i] == '\n';
      fprintf(stderr,
              "maglev sweep: --resume: %s was started as a different sweep (line %d of its "
              "sweep_def.txt differs: the model, --set, --vary/--zip/--seeds, --metric, "
              "--duration and --rate must be the same)\n",
              S->outdir, line);
      rc = MG_EXIT_USAGE;
    }
    free(old);
    Scan c = {S, done, 0, NULL};
    Drop dc = {S, done, 0};
    if (rc == MG_EXIT_OK &&
        ((resume == 1 && (each_file(S, "rank", trim_file, NULL) ||
                          each_file(S, "rank", drop_crashed, &dc))) ||
         each_file(S, "rank", scan_file, &c) ||
         (resume == 1 && each_file(S, "timing", drop_timing, &dc)))) {
      fprintf(stderr, "maglev sweep: --resume: cannot read the rows in %s\n", rows);
      rc = MG_EXIT_IO;
    }
    if (rc == MG_EXIT_OK && dc.ncrashed > 0)
      fprintf(stderr, "maglev sweep: --resume: %ld crashed run%s to run again\n", dc.ncrashed,
              dc.ncrashed > 1 ? "s" : "");
    *ndone = c.ndone;
  } else {
    char tmp[2200];
    snprintf(tmp, sizeof(tmp), "%s.tmp", path);
    FILE* f = NULL;
    if (each_file(S, "rank", remove_file, NULL) || each_file(S, "timing", remove_file, NULL) ||
        !(f = fopen(tmp, "w")) || fputs(def, f) < 0 || fclose(f) || rename(tmp, path)) {
      fprintf(stderr, "maglev sweep: cannot prepare %s: %s\n", S->outdir, strerror(errno));
      rc = MG_EXIT_IO;
    }
  }
  free(def);
  return rc;
}

struct SwLedger {
  int fd_row, fd_time;
};

SwLedger* sw_ledger_open(const Sweep* S) {
  char p1[2100], p2[2100];
  snprintf(p1, sizeof(p1), "%s/rows/rank%d.csv", S->outdir, S->rank);
  snprintf(p2, sizeof(p2), "%s/rows/timing%d.csv", S->outdir, S->rank);
  SwLedger* L = malloc(sizeof(*L));
  if (!L) return NULL;
  L->fd_row = open(p1, O_WRONLY | O_CREAT | O_APPEND, 0666);
  L->fd_time = open(p2, O_WRONLY | O_CREAT | O_APPEND, 0666);
  if (L->fd_row < 0 || L->fd_time < 0) {
    fprintf(stderr, "maglev sweep: cannot open %s: %s\n", L->fd_row < 0 ? p1 : p2, strerror(errno));
    sw_ledger_close(L);
    return NULL;
  }
  return L;
}

static const char* status_name(int status) {
  return status == SW_CRASHED ? "crashed" : status == SW_MISSING ? "not_run" : mg_status_key(status);
}

static int status_code(const char* key) {
  if (!strcmp(key, "crashed")) return SW_CRASHED;
  for (int s = -64; s <= 64; s++)
    if (!strcmp(key, mg_status_key(s)) && strcmp(mg_status_key(s), mg_status_key(-10000))) return s;
  return SW_MISSING;
}

/* a number of the table: %.17g, NaN always as "nan" (printf may give -nan) */
static int put_num(char* buf, size_t sz, double v) {
  return isnan(v) ? snprintf(buf, sz, ",nan") : snprintf(buf, sz, ",%.17g", v);
}

/* the row of run k as in sweep.csv, with its newline; returns its length */
static size_t format_row(const Sweep* S, long k, const SwResult* r, char* buf, size_t sz) {
  size_t n = (size_t)snprintf(buf, sz, "%ld", k);
  for (int p = 0; p < S->npar && n < sz; p++) n += (size_t)put_num(buf + n, sz - n, sw_grid_value(S, k, p));
  if (n < sz) n += (size_t)snprintf(buf + n, sz - n, ",%s", status_name(r->status));
  for (int j = 0; j < S->nm && n < sz; j++) n += (size_t)put_num(buf + n, sz - n, r->metric[j]);
  if (n < sz) n += (size_t)snprintf(buf + n, sz - n, ",");
  if (r->msg[0] && n + 3 < sz) { /* RFC 4180: quoted, inner quotes doubled */
    buf[n++] = '"';
    for (const char* c = r->msg; *c && n + 3 < sz; c++) {
      if (*c == '"') buf[n++] = '"';
      buf[n++] = (*c == '\n' || *c == '\r') ? ' ' : *c;
    }
    buf[n++] = '"';
  }
  if (n + 1 >= sz) n = sz - 2;
  buf[n++] = '\n';
  buf[n] = 0;
  return n;
}

static int write_all(int fd, const char* s, size_t n) {
  while (n > 0) {
    ssize_t w = write(fd, s, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return -1;
    s += w;
    n -= (size_t)w;
  }
  return 0;
}

int sw_ledger_append(SwLedger* L, const Sweep* S, long k, const SwResult* r, double wall,
                     double cpu) {
  char row[SW_MSG_MAX * 2 + SW_MAX_METRIC * 26 + SW_MAX_PARAM * 26 + 64];
  size_t n = format_row(S, k, r, row, sizeof(row));
  char t[128];
  int nt = snprintf(t, sizeof(t), "%ld,%d,%.6f,%.6f\n", k, S->rank, wall, cpu);
  /* the timing first: a row without its timing is still a finished run */
  int bad = write_all(L->fd_time, t, (size_t)nt) || write_all(L->fd_row, row, n);
  return bad ? -1 : 0;
}

int sw_ledger_close(SwLedger* L) {
  if (!L) return 0;
  int bad = (L->fd_row >= 0 && close(L->fd_row)) || (L->fd_time >= 0 && close(L->fd_time));
  free(L);
  return bad ? -1 : 0;
}

/* ------------------------------------------------------------- the merge */

/* parse a row of sweep.csv into T's run k */
static void parse_row(const Sweep* S, const char* row, SwTable* T, long k) {
  const char* s = row;
  int field = 0, nfix = 2 + S->npar + S->nm; /* run, params, status, metrics */
  T->status[k] = SW_MISSING;
  while (field < nfix) {
    const char* e = strchr(s, ',');
    if (!e) return;
    if (field == 1 + S->npar) {
      char key[64];
      size_t len = (size_t)(e - s) < sizeof(key) - 1 ? (size_t)(e - s) : sizeof(key) - 1;
      memcpy(key, s, len);
      key[len] = 0;
      T->status[k] = status_code(key);
    } else if (field > 1 + S->npar) {
      T->metric[k * S->nm + (field - 2 - S->npar)] = strtod(s, NULL);
    }
    field++;
    s = e + 1;
  }
  /* the message: the rest, unquoted */
  size_t len = strcspn(s, "\n");
  char* m = malloc(len + 1);
  if (!m) return;
  size_t n = 0;
  if (len >= 2 && s[0] == '"') {
    for (size_t i = 1; i + 1 < len; i++) {
      m[n++] = s[i];
      if (s[i] == '"' && s[i + 1] == '"') i++;
    }
  } else {
    memcpy(m, s, len);
    n = len;
  }
  m[n] = 0;
  T->msg[k] = m;
}

typedef struct {
  long nrun;
  char** line; /* (nrun) */
} TimeScan;

static int scan_timing(const char* path, void* ctx) {
  TimeScan* c = ctx;
  char* s = slurp(path, NULL);
  if (!s) return -1;
  for (char* line = s; *line;) {
    char* nl = strchr(line, '\n');
    if (!nl) break;
    long k = strtol(line, NULL, 10);
    if (k >= 0 && k < c->nrun && !c->line[k]) {
      size_t len = (size_t)(nl - line) + 1;
      c->line[k] = malloc(len + 1);
      if (c->line[k]) {
        memcpy(c->line[k], line, len);
        c->line[k][len] = 0;
      }
    }
    line = nl + 1;
  }
  free(s);
  return 0;
}

/* write path from the header and nrun lines (NULL: skipped) through path.tmp */
static int write_lines(const char* path, const char* header, long n, char* const* line,
                       const Sweep* S, int missing_rows) {
  char tmp[2200];
  snprintf(tmp, sizeof(tmp), "%s.tmp", path);
  FILE* f = fopen(tmp, "w");
  if (!f) return -1;
  fputs(header, f);
  for (long k = 0; k < n; k++) {
    if (line[k]) {
      fputs(line[k], f);
    } else if (missing_rows) {
      SwResult r;
      memset(&r, 0, sizeof(r));
      r.status = SW_MISSING;
      for (int j = 0; j < S->nm; j++) r.metric[j] = NAN;
      char row[SW_MSG_MAX * 2 + SW_MAX_METRIC * 26 + SW_MAX_PARAM * 26 + 64];
      format_row(S, k, &r, row, sizeof(row));
      fputs(row, f);
    }
  }
  int bad = fflush(f) || ferror(f);
  bad |= fclose(f) != 0;
  if (bad || rename(tmp, path)) {
    unlink(tmp);
    return -1;
  }
  return 0;
}

int sw_ledger_merge(const Sweep* S, long* nfail, long* nnotrun) {
  long n = S->nrun;
  unsigned char* done = calloc((size_t)n, 1);
  char** row = calloc((size_t)n, sizeof(char*));
  char** tim = calloc((size_t)n, sizeof(char*));
  SwTable T = {n, calloc((size_t)n, sizeof(int)), calloc((size_t)n * (S->nm + 1), sizeof(double)),
               calloc((size_t)n, sizeof(char*))};
  int rc = MG_EXIT_OK;
  char err[4096];
  err[0] = 0;
  if (!done || !row || !tim || !T.status || !T.metric || !T.msg) {
    snprintf(err, sizeof(err), "out of memory");
    rc = MG_EXIT_IO;
  }
  Scan c = {S, done, 0, row};
  TimeScan ts = {n, tim};
  if (rc == MG_EXIT_OK && (each_file(S, "rank", scan_file, &c) || each_file(S, "timing", scan_timing, &ts))) {
    snprintf(err, sizeof(err), "cannot read the rows in %s/rows", S->outdir);
    rc = MG_EXIT_IO;
  }
  /* the header */
  size_t hcap = 64 + (size_t)S->npar * (MG_NAME_MAX + 2) + (size_t)S->nm * (MG_CHAN_NAME_MAX + 16);
  char* header = rc == MG_EXIT_OK ? malloc(hcap) : NULL;
  if (header) {
    size_t h = (size_t)snprintf(header, hcap, "run");
    for (int p = 0; p < S->npar; p++) h += (size_t)snprintf(header + h, hcap - h, ",%s", S->par[p].name);
    h += (size_t)snprintf(header + h, hcap - h, ",status");
    for (int j = 0; j < S->nm; j++) h += (size_t)snprintf(header + h, hcap - h, ",%s", S->mt[j].spec);
    snprintf(header + h, hcap - h, ",message\n");
  } else if (rc == MG_EXIT_OK) {
    snprintf(err, sizeof(err), "out of memory");
    rc = MG_EXIT_IO;
  }
  char path[2100];
  snprintf(path, sizeof(path), "%s/sweep.csv", S->outdir);
  if (rc == MG_EXIT_OK && write_lines(path, header, n, row, S, 1)) {
    snprintf(err, sizeof(err), "cannot write %s: %s", path, strerror(errno));
    rc = MG_EXIT_IO;
  }
  snprintf(path, sizeof(path), "%s/sweep_timing.csv", S->outdir);
  if (rc == MG_EXIT_OK && write_lines(path, "run,rank,wall_s,cpu_s\n", n, tim, S, 0)) {
    snprintf(err, sizeof(err), "cannot write %s: %s", path, strerror(errno));
    rc = MG_EXIT_IO;
  }
  /* the statuses and the exit code: output error > invalid input > run failure */
  int worst = MG_EXIT_OK;
  *nfail = 0;
  *nnotrun = 0;
  for (long k = 0; rc == MG_EXIT_OK && k < n; k++) {
    for (int j = 0; j < S->nm; j++) T.metric[k * S->nm + j] = NAN;
    if (row[k])
      parse_row(S, row[k], &T, k);
    else
      T.status[k] = SW_MISSING;
    int st = T.status[k];
    if (st >= 0) continue;
    (*nfail)++;
    *nnotrun += st == SW_MISSING;
    int e = st == MG_ERR_IO ? MG_EXIT_IO : st == MG_ERR_INPUT ? MG_EXIT_INPUT : MG_EXIT_RUN;
    if (e == MG_EXIT_IO || (e == MG_EXIT_INPUT && worst != MG_EXIT_IO) ||
        (e == MG_EXIT_RUN && worst == MG_EXIT_OK))
      worst = e;
  }
  if (rc == MG_EXIT_OK && sw_stats_write(S, &T, err, sizeof(err))) rc = MG_EXIT_IO;
  if (rc != MG_EXIT_OK) fprintf(stderr, "maglev sweep: %s\n", err);
  for (long k = 0; k < n; k++) {
    if (row) free(row[k]);
    if (tim) free(tim[k]);
    if (T.msg) free(T.msg[k]);
  }
  free(header);
  free(done);
  free(row);
  free(tim);
  free(T.status);
  free(T.metric);
  free(T.msg);
  return rc != MG_EXIT_OK ? rc : worst;
}
