/* Recognising the kind of a file maglev reads (files.h). */
#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "maglev/files.h"
#include "maglev/limits.h"
#include "parse/ynode.h"

const char* mg_file_kind_name(int kind) {
  switch (kind) {
    case MG_FILE_MODEL: return "model";
    case MG_FILE_IRREGULARITY: return "irregularity spec";
    case MG_FILE_GEOMETRY: return "track geometry";
    case MG_FILE_PSD_TABLE: return "PSD table";
    case MG_FILE_PROFILE: return "irregularity profile";
    case MG_FILE_TIMESERIES: return "run time series";
    case MG_FILE_MODEL_PART: return "model part";
    default: return "unknown";
  }
}

static int ends_with(const char* s, const char* suf) {
  size_t n = strlen(s), m = strlen(suf);
  if (n < m) return 0;
  for (size_t i = 0; i < m; i++)
    if (tolower((unsigned char)s[n - m + i]) != suf[i]) return 0;
  return 1;
}

/* does the line mention `word` (case-insensitive)? */
static int mentions(const char* line, const char* word) {
  size_t wl = strlen(word);
  for (const char* p = line; *p; p++) {
    size_t i = 0;
    while (i < wl && p[i] && tolower((unsigned char)p[i]) == word[i]) i++;
    if (i == wl) return 1;
  }
  return 0;
}

/* CSV: the comment lines and the first row decide */
static int csv_kind(const char* path, char* err, size_t errsz) {
  mguLines rd;
  char why[256];
  if (mgu_lines_open(&rd, path, MG_LIMIT_TABLE_BYTES, why, sizeof(why))) {
    snprintf(err, errsz, "%s: %s", path, why);
    return -1;
  }
  int kind = MG_FILE_UNKNOWN, omega = 0, chainage = 0, r;
  while ((r = mgu_lines_next(&rd, why, sizeof(why))) > 0) {
    const char* p = rd.buf;
    while (*p == ' ' || *p == '\t') p++;
    if (!*p || *p == '\n' || *p == '\r') continue;
    if (*p == '#') {
      omega |= mentions(p, "omega");
      chainage |= mentions(p, "chainage");
      continue;
    }
    /* the first row: a header (not a number) or data */
    if (!strncmp(p, "t[", 2)) kind = MG_FILE_TIMESERIES;
    if (!isdigit((unsigned char)*p) && *p != '-' && *p != '+' && *p != '.') {
      omega |= mentions(p, "omega");
      chainage |= mentions(p, "chainage") || !strncmp(p, "s[", 2) || !strncmp(p, "x[", 2);
    }
    break;
  }
  mgu_lines_close(&rd);
  if (r < 0) {
    snprintf(err, errsz, "%s: %s", path, why);
    return -1;
  }
  if (kind == MG_FILE_UNKNOWN) kind = omega && !chainage ? MG_FILE_PSD_TABLE
                                      : chainage && !omega ? MG_FILE_PROFILE
                                                           : MG_FILE_UNKNOWN;
  if (kind == MG_FILE_UNKNOWN)
    snprintf(err, errsz,
             "%s: cannot tell the kind of this CSV file (a PSD table needs a header or comment "
             "naming Omega, an irregularity profile one naming the chainage, a run's time series "
             "the header t[s],...)",
             path);
  return kind;
}

int mg_file_kind(const char* path, char* err, size_t errsz) {
  if (err && errsz) err[0] = 0;
  if (!path) return -1;
  if (ends_with(path, ".csv") || ends_with(path, ".txt")) return csv_kind(path, err, errsz);
  mgYDoc* doc = mg_ydoc_load(path, err, errsz);
  if (!doc) return -1;
  const mgYNode* r = doc->root;
  int kind = MG_FILE_MODEL;
  if (r && r->kind == MG_YMAP) {
    static const char* const model_keys[] = {"bodies",   "include",  "magnets", "scenario",
                                             "contacts", "vehicles", "track",   "solver",
                                             "connections", NULL};
    int has_model_keys = 0;
    for (int i = 0; model_keys[i]; i++) has_model_keys |= mg_ymap_find(r, model_keys[i]) >= 0;
    /* a part made to be included: the keys of a model but no scenario and
     * nothing to stand on (no bodies, no include) */
    int part = mg_ymap_find(r, "scenario") < 0 && mg_ymap_find(r, "bodies") < 0 &&
               mg_ymap_find(r, "include") < 0 &&
               (mg_ymap_find(r, "magnets") >= 0 || mg_ymap_find(r, "connections") >= 0 ||
                mg_ymap_find(r, "contacts") >= 0);
    if (part)
      kind = MG_FILE_MODEL_PART;
    else if (!has_model_keys && mg_ymap_find(r, "geometry") >= 0)
      kind = MG_FILE_GEOMETRY;
    else if (!has_model_keys && (mg_ymap_find(r, "rails") >= 0 || mg_ymap_find(r, "model") >= 0))
      kind = MG_FILE_IRREGULARITY;
  }
  mg_ydoc_free(doc);
  return kind;
}
