/* Run outputs: timeseries.csv (one header row naming every channel with its
 * unit) and summary.json (status, statistics, min/max/RMS per channel). The
 * binary formats (HDF5, MAT) get the same rows through a spool of raw
 * doubles that the writers of src/io/results_*.c read when the run ends. */
#include "maglev/recorder.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/outfile.h"
#include "io/results_writer.h"
#include "maglev/fmt_g17.h"
#include "maglev/status.h"

/* output patterns considered (model files have a handful) */
#define MG_RECORDER_MAX_PATTERNS 1024

struct mgRecorder {
  const mgModel* m;
  mgOutDir od;            /* the locked output directory and its temporaries (outfile.h) */
  const char* csv_tmp;    /* the CSV's temporary (in od) */
  FILE* f;
  int n;
  int* sel;
  double *mn, *mx, *sum2, *tmn, *tmx;
  double* sum2s; /* sums of (v 2^-600)^2: the rms of channels above 1e154, whose v^2 overflows */
  long rows;
  char* extra;
  int io_error;
  unsigned formats;       /* MG_FORMAT_* */
  FILE* spool;            /* raw rows for the binary formats, or NULL */
  const char* spool_path; /* its temporary (in od, never renamed) */
  double* row;            /* (n + 1) the row being sampled: t, then the channels */
};

/* every failure path ends here: the temporaries go, the lock is released,
 * the directory keeps the outputs it had */
static void rec_free(mgRecorder* r) {
  if (!r) return;
  if (r->f) fclose(r->f);
  if (r->spool) fclose(r->spool);
  mg_outdir_close(&r->od);
  free(r->row);
  free(r->sel);
  free(r->mn);
  free(r->mx);
  free(r->sum2);
  free(r->sum2s);
  free(r->tmn);
  free(r->tmx);
  free(r->extra);
  free(r);
}

/* the rms of a channel from its sum of squares, or (when v^2 overflowed:
 * |v| > 1.3e154) from the sum of scaled squares; the squares that underflow
 * there (|v| < 4e26) add less than 1e-200 of the total */
#define MG_RMS_SCALE 0x1p-600
static double rms(double sum2, double sum2s, long rows) {
  if (isfinite(sum2)) return sqrt(sum2 / (double)rows);
  return sqrt(sum2s / (double)rows) / MG_RMS_SCALE;
}

/* the shortest %.15g/%.16g/%.17g of v that reads back as v (the bytes of
 * snprintf by mgu_fmt_g) */
static int fmt_exact(char* buf, size_t sz, double v) {
  (void)sz; /* buf holds MGU_FMT_G17_MAX */
  int len = mgu_fmt_g(buf, v, 15);
  if (strtod(buf, NULL) == v || !isfinite(v)) return len;
  len = mgu_fmt_g(buf, v, 16);
  if (strtod(buf, NULL) == v) return len;
  return mgu_fmt_g(buf, v, 17);
}

mgRecorder* mg_recorder_open(const mgModel* m, const char* dir, char* err, size_t errsz) {
  return mg_recorder_open_format(m, dir, 0, err, errsz);
}

mgRecorder* mg_recorder_open_format(const mgModel* m, const char* dir, unsigned formats, char* err,
                                    size_t errsz) {
  if (!formats) formats = m->opt.format ? m->opt.format : MG_FORMAT_CSV;
  unsigned missing = formats & ~mg_format_available();
  if (formats & ~MG_FORMAT_ALL) {
    snprintf(err, errsz, "unknown output format mask %#x", formats);
    return NULL;
  }
  if (missing) {
    snprintf(err, errsz, "format %s: this maglev was built without %s", mg_format_name(missing & -missing),
             (missing & MG_FORMAT_HDF5) ? "HDF5 (libhdf5-dev)" : "MAT support (libmatio-dev)");
    return NULL;
  }
  mgRecorder* r = calloc(1, sizeof(*r));
  if (!r) return NULL;
  r->m = m;
  r->formats = formats;
  size_t nc = (size_t)m->nchan + 1;
  r->sel = malloc(nc * sizeof(int));
  r->mn = malloc(nc * sizeof(double));
  r->mx = malloc(nc * sizeof(double));
  r->sum2 = calloc(nc, sizeof(double));
  r->sum2s = calloc(nc, sizeof(double));
  r->tmn = calloc(nc, sizeof(double));
  r->tmx = calloc(nc, sizeof(double));
  r->od.lock_fd = -1;
  r->row = malloc(nc * sizeof(double));
  if (!r->sel || !r->mn || !r->mx || !r->sum2 || !r->sum2s || !r->tmn || !r->tmx || !r->row) {
    snprintf(err, errsz, "%s: out of memory for %d channels", dir, m->nchan);
    rec_free(r);
    return NULL;
  }
  const char* pat[MG_RECORDER_MAX_PATTERNS] = {NULL};
  int np = m->z.npattern < MG_RECORDER_MAX_PATTERNS ? m->z.npattern : MG_RECORDER_MAX_PATTERNS;
  for (int i = 0; i < np; i++) pat[i] = m->pattern[i];
  r->n = mg_channels_select(m, np, pat, r->sel);
  if (np > 0 && r->n == 0) {
    snprintf(err, errsz, "%s: scenario.output: no channel matches the given patterns",
             m->file[0] ? m->file : "model");
    rec_free(r);
    return NULL;
  }
  for (int i = 0; i < r->n; i++) {
    r->mn[i] = INFINITY;
    r->mx[i] = -INFINITY;
  }
  if (mg_outdir_open(&r->od, dir, err, errsz)) {
    rec_free(r);
    return NULL;
  }
  if (formats & ~MG_FORMAT_CSV) {
    r->spool = mg_outdir_tmp(&r->od, NULL, &r->spool_path, err, errsz);
    if (!r->spool) {
      rec_free(r);
      return NULL;
    }
  }
  if (!(formats & MG_FORMAT_CSV)) return r;
  r->f = mg_outdir_tmp(&r->od, mg_format_file(MG_FORMAT_CSV), &r->csv_tmp, err, errsz);
  if (!r->f) {
    rec_free(r);
    return NULL;
  }
  fprintf(r->f, "t[s]");
  for (int i = 0; i < r->n; i++) {
    const mgChannel* c = &m->chan[r->sel[i]];
    fprintf(r->f, ",%s[%s]", c->name, c->unit);
  }
  fputc('\n', r->f);
  return r;
}

int mg_recorder_nchannels(const mgRecorder* r) { return r->n; }

void mg_recorder_set_extra(mgRecorder* r, const char* json_members) {
  free(r->extra);
  r->extra = NULL;
  if (json_members) {
    r->extra = malloc(strlen(json_members) + 1);
    if (r->extra) strcpy(r->extra, json_members);
  }
}

int mg_recorder_sample(const mgModel* m, const mgData* d, void* ctx) {
  mgRecorder* r = ctx;
  /* a row is formatted completely before it is written */
  char row[1 << 15];
  size_t cap = sizeof(row);
  int len = fmt_exact(row, cap, d->t);
  FILE* f = r->f;
  r->row[0] = d->t;
  for (int i = 0; i < r->n; i++) {
    double v = mg_channel_value(m, d, r->sel[i]);
    r->row[i + 1] = v;
    if (v < r->mn[i]) {
      r->mn[i] = v;
      r->tmn[i] = d->t;
    }
    if (v > r->mx[i]) {
      r->mx[i] = v;
      r->tmx[i] = d->t;
    }
    r->sum2[i] += v * v;
    r->sum2s[i] += (v * MG_RMS_SCALE) * (v * MG_RMS_SCALE);
    if (!f) continue;
    if ((size_t)len + MGU_FMT_G17_MAX + 8 >= cap) {
      fwrite(row, 1, (size_t)len, f);
      len = 0;
    }
    row[len++] = ',';
    len += mgu_fmt_g17(row + len, v); /* the bytes of %.17g, ~7x faster */
  }
  row[len++] = '\n';
  if (f && !r->io_error && fwrite(row, 1, (size_t)len, f) != (size_t)len)
    r->io_error = errno ? errno : EIO;
  if (r->spool && !r->io_error &&
      fwrite(r->row, sizeof(double), (size_t)r->n + 1, r->spool) != (size_t)r->n + 1)
    r->io_error = errno ? errno : EIO;
  r->rows++;
  return r->io_error ? -1 : 0; /* a full disk stops the run (the close reports it) */
}

static void json_str(FILE* f, const char* s) {
  fputc('"', f);
  for (; s && *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\')
      fprintf(f, "\\%c", c);
    else if (c < 0x20)
      fprintf(f, "\\u%04x", c);
    else
      fputc(c, f);
  }
  fputc('"', f);
}

static void json_num(FILE* f, double v) {
  if (isfinite(v))
    fprintf(f, "%.10g", v);
  else
    fprintf(f, "null");
}

/* the summary's members (without the closing brace and the file list) */
static void summary_body(FILE* f, const mgRecorder* r, const mgData* d, int status,
                         const char* msg, const mgSimStats* st, double wall_s) {
  const mgModel* m = r->m;
  fprintf(f, "{\n  \"model\": ");
  json_str(f, m->file);
  fprintf(f, ",\n  \"status\": ");
  json_str(f, mg_status_key(status));
  fprintf(f, ",\n  \"ok\": %s,\n  \"message\": ", status >= 0 ? "true" : "false");
  json_str(f, msg ? msg : "");
  fprintf(f, ",\n  \"t_end\": ");
  json_num(f, st->t_end);
  fprintf(f, ",\n  \"rows\": %ld,\n  \"wall_time_s\": ", r->rows);
  json_num(f, wall_s);
  fprintf(f,
          ",\n  \"states\": %d,\n  \"dof\": %d,\n  \"solver\": {\"steps\": %ld, \"rhs_evals\": %ld, "
          "\"jac_evals\": %ld, \"lin_setups\": %ld, \"err_test_fails\": %ld, "
          "\"nonlin_iters\": %ld, \"nonlin_conv_fails\": %ld, \"roots\": %ld, \"last_step\": ",
          m->z.nx, m->z.ndof, st->steps, st->rhs_evals, st->jac_evals, st->lin_setups, st->err_fails,
          st->nonlin_iters, st->nonlin_fails, st->roots);
  json_num(f, st->last_step);
  fprintf(f, "}");
  if (st->cpl_steps > 0) {
    fprintf(f,
            ",\n  \"coupling\": {\"method\": \"partitioned\", \"vehicle_integrator\": \"%s\", "
            "\"steps\": %ld, \"iterations\": %ld, \"iterations_per_step\": ",
            m->opt.solver.vehicle_integrator == MG_VEHINT_PIM ? "pim" : "cvode", st->cpl_steps,
            st->cpl_iters);
    json_num(f, (double)st->cpl_iters / (double)st->cpl_steps);
    fprintf(f, ", \"iterations_max\": %d, \"residual_max_m\": ", st->cpl_iters_max);
    json_num(f, st->cpl_res_max);
    fprintf(f, ", \"nonconverged_steps\": %ld, \"wall_vehicle_s\": ", st->cpl_nonconv);
    json_num(f, st->cpl_t_vehicle);
    fprintf(f, ", \"wall_structure_s\": ");
    json_num(f, st->cpl_t_structure);
    fprintf(f, ", \"pim_blocks\": %d, \"pim_distinct\": %d}", st->cpl_pim_blocks,
            st->cpl_pim_distinct);
  } else if (m->st) {
    fprintf(f, ",\n  \"coupling\": {\"method\": \"monolithic\", \"structure_dof\": %d}", m->z.nsd);
  }
  /* counted warnings: number, first and last time, element, value */
  fprintf(f, ",\n  \"warnings\": [");
  int nw = 0;
  for (int w = 0; d && w < MG_NWARN; w++) {
    const mgWarningStat* ws = &d->warning[w];
    if (ws->number == 0) continue;
    fprintf(f, "%s\n    {\"kind\": ", nw++ ? "," : "");
    json_str(f, mg_warning_key(w));
    fprintf(f, ", \"text\": ");
    json_str(f, mg_warning_text(w));
    fprintf(f, ", \"count\": %ld, \"t_first\": ", ws->number);
    json_num(f, ws->first_t);
    fprintf(f, ", \"t_last\": ");
    json_num(f, ws->last_t);
    fprintf(f, ", \"element\": ");
    json_str(f, mg_warning_element(m, w, ws->last_index));
    fprintf(f, ", \"value\": ");
    json_num(f, ws->last_value);
    fprintf(f, "}");
  }
  fprintf(f, "%s]", nw ? "\n  " : "");
  if (r->extra && r->extra[0]) fprintf(f, ",\n  %s", r->extra);
  fprintf(f, ",\n  \"channels\": {");
  for (int i = 0; i < r->n; i++) {
    const mgChannel* c = &m->chan[r->sel[i]];
    fprintf(f, "%s\n    ", i ? "," : "");
    json_str(f, c->name);
    fprintf(f, ": {\"unit\": ");
    json_str(f, c->unit);
    fprintf(f, ", \"min\": ");
    json_num(f, r->rows ? r->mn[i] : NAN);
    fprintf(f, ", \"max\": ");
    json_num(f, r->rows ? r->mx[i] : NAN);
    fprintf(f, ", \"rms\": ");
    json_num(f, r->rows ? rms(r->sum2[i], r->sum2s[i], r->rows) : NAN);
    fprintf(f, ", \"t_min\": ");
    json_num(f, r->tmn[i]);
    fprintf(f, ", \"t_max\": ");
    json_num(f, r->tmx[i]);
    fprintf(f, "}");
  }
  fprintf(f, "\n  }");
}

/* Finish (docs/reliability.md, "Outputs"): every data file complete in its
 * temporary, then summary.json (which lists them with their sizes) in its
 * own, and only then all renamed into place, the summary last; the first
 * error is reported and on any error nothing is renamed and the temporaries
 * are removed (the directory keeps its earlier outputs). */
int mg_recorder_close(mgRecorder* r, const mgData* d, int status, const char* msg,
                      const mgSimStats* st, double wall_s, char* err, size_t errsz) {
  const mgModel* m = r->m;
  int rc = 0;
  char e[1024];
  e[0] = 0;
  if (r->f) {
    FILE* f = r->f;
    r->f = NULL;
    if (r->io_error) {
      fclose(f);
      snprintf(e, sizeof(e), "%s/%s: write failed: %s", r->od.dir, mg_format_file(MG_FORMAT_CSV),
               strerror(r->io_error > 0 ? r->io_error : EIO));
      rc = -1;
    } else if (mg_outdir_finish(&r->od, f, r->csv_tmp, e, sizeof(e))) {
      rc = -1;
    }
  }
  if (r->spool) {
    FILE* f = r->spool;
    r->spool = NULL;
    if (mg_outdir_finish(&r->od, f, r->spool_path, rc ? NULL : e, rc ? 0 : sizeof(e))) rc = -1;
  }
  /* the summary, first in memory: the binary formats embed it */
  char* body = NULL;
  size_t blen = 0;
  FILE* mf = rc ? NULL : open_memstream(&body, &blen);
  if (!rc && !mf) {
    snprintf(e, sizeof(e), "%s/summary.json: out of memory", r->od.dir);
    rc = -1;
  }
  if (mf) {
    summary_body(mf, r, d, status, msg, st, wall_s);
    if (fclose(mf) || !body) {
      snprintf(e, sizeof(e), "%s/summary.json: out of memory", r->od.dir);
      rc = -1;
    }
  }
  if (!rc && r->spool_path && (r->formats & ~MG_FORMAT_CSV)) {
    /* the embedded summary: the members and the closing brace (the file
     * list of summary.json cannot be inside the files it lists) */
    size_t el = blen + 4;
    char* emb = malloc(el);
    if (!emb) {
      snprintf(e, sizeof(e), "%s: out of memory", r->od.dir);
      rc = -1;
    } else {
      snprintf(emb, el, "%s\n}\n", body);
      if (mg_results_write_binary(m, &r->od, r->formats, r->spool_path, r->n, r->sel, r->rows,
                                  mg_status_key(status), emb, e, sizeof(e)))
        rc = -1;
      free(emb);
    }
  }
  if (!rc) {
    const char* jpath = NULL;
    FILE* f = mg_outdir_tmp(&r->od, "summary.json", &jpath, e, sizeof(e));
    if (!f) {
      rc = -1;
    } else {
      fputs(body, f);
      /* the manifest: every file of the run with its size (and rows) */
      fprintf(f, ",\n  \"files\": {");
      int nf = 0;
      for (int i = 0; i < r->od.n; i++) {
        const char* nm = r->od.name[i];
        if (!nm[0] || !strcmp(nm, "summary.json") || !r->od.tmp[i][0]) continue;
        fprintf(f, "%s\n    ", nf++ ? "," : "");
        json_str(f, nm);
        fprintf(f, ": {\"bytes\": %lld, \"rows\": %ld}", mg_outdir_size(r->od.tmp[i]), r->rows);
      }
      fprintf(f, "%s}\n}\n", nf ? "\n  " : "");
      if (mg_outdir_finish(&r->od, f, jpath, e, sizeof(e))) rc = -1;
    }
  }
  free(body);
  /* the formats this run does not write go with the earlier summary */
  const char* stale[4];
  int ns = 0;
  for (unsigned bit = 1; bit <= MG_FORMAT_MAT; bit <<= 1)
    if (!(r->formats & bit)) stale[ns++] = mg_format_file(bit);
  stale[ns] = NULL;
  if (!rc && mg_outdir_commit(&r->od, "summary.json", stale, e, sizeof(e))) rc = -1;
  if (rc) snprintf(err, errsz, "%s", e[0] ? e : "output: write failed");
  rec_free(r);
  return rc;
}
