/* Ride-comfort indices of the comfort points of a model over a run: the
 * meters of comfort.h fed sample by sample from the channels NAME.ax, .ay,
 * .az (comfort_run.h; docs/comfort.md, "Comfort points"). */
#include "maglev/comfort_run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/comfort.h"
#include "maglev/status.h"

/* Sperling's range of the classical spectral form, Hz (docs/comfort.md) */
#define MG_SPERLING_FMIN 0.5
#define MG_SPERLING_FMAX 30.0

static const struct {
  const char* key;
  const char* unit;
} index_table[MG_NCI] = {
    {"peak_x", "m/s^2"},   {"peak_y", "m/s^2"},  {"peak_z", "m/s^2"},  {"rms_x", "m/s^2"},
    {"rms_y", "m/s^2"},    {"rms_z", "m/s^2"},   {"rmsw_x", "m/s^2"},  {"rmsw_y", "m/s^2"},
    {"rmsw_z", "m/s^2"},   {"aw_x", "m/s^2"},    {"aw_y", "m/s^2"},    {"aw_z", "m/s^2"},
    {"mtvv_x", "m/s^2"},   {"mtvv_y", "m/s^2"},  {"mtvv_z", "m/s^2"},  {"vdv_x", "m/s^1.75"},
    {"vdv_y", "m/s^1.75"}, {"vdv_z", "m/s^1.75"}, {"av", "m/s^2"},     {"wz_y", "1"},
    {"wz_z", "1"},         {"wz_spectral_y", "1"}, {"wz_spectral_z", "1"}, {"nmv", "1"},
    {"cc_x", "m/s^2"},     {"cc_y", "m/s^2"},    {"cc_z", "m/s^2"},    {"duration", "s"},
};

const char* mg_comfort_index_name(int i) { return i >= 0 && i < MG_NCI ? index_table[i].key : NULL; }

const char* mg_comfort_index_unit(int i) { return i >= 0 && i < MG_NCI ? index_table[i].unit : NULL; }

int mg_comfort_index_find(const char* key) {
  for (int i = 0; key && i < MG_NCI; i++)
    if (strcmp(index_table[i].key, key) == 0) return i;
  return -1;
}

typedef struct {
  int chan[3];              /* channel of ax, ay, az */
  mgComfortWindow* win[3];  /* unweighted peak and moving r.m.s. */
  mgComfortIso* iso[3];     /* Wd, Wd, Wk */
  mgComfortIso* sperl[2];   /* Sperling B lateral (y), vertical (z) */
  mgComfortEn12299* en;     /* N_MV and Cc */
  double* rec[2];           /* (nmax) y and z after settle, for the spectral form */
  long nrec;
  double value[MG_NCI];
} Point;

struct mgComfortRun {
  const mgModel* m;
  double fs, settle, window;
  char note[256];        /* why the weighted indices are missing ("": they are not) */
  long nmax, nsettle, n; /* samples kept, skipped, pushed */
  int np;
  Point* p;
};

static void point_free(Point* p) {
  for (int a = 0; a < 3; a++) {
    mg_comfort_window_free(p->win[a]);
    mg_comfort_iso_free(p->iso[a]);
  }
  for (int a = 0; a < 2; a++) {
    mg_comfort_iso_free(p->sperl[a]);
    free(p->rec[a]);
  }
  mg_comfort_en12299_free(p->en);
}

void mg_comfort_run_free(mgComfortRun* r) {
  if (!r) return;
  for (int k = 0; k < r->np; k++) point_free(&r->p[k]);
  free(r->p);
  free(r);
}

/* a weighted meter that cannot be designed at this rate (a corner above
 * fs/2) is left out with a note, the run goes on: MG_OK; other failures pass */
static int weighted(mgComfortRun* r, int rc, const char* why) {
  if (rc != MG_ERR_INPUT) return rc;
  if (!r->note[0])
    snprintf(r->note, sizeof(r->note), "output rate %g Hz: weighted indices not evaluated (%s)", r->fs,
             why);
  return MG_OK;
}

int mg_comfort_run_create(const mgModel* m, double fs, long nmax, mgComfortRun** out, char* err,
                          size_t errsz) {
  *out = NULL;
  if (!(fs > 0) || nmax < 1) {
    snprintf(err, errsz, "comfort points: rate must be > 0 and samples >= 1 (got %g Hz, %ld)", fs,
             nmax);
    return MG_ERR_INPUT;
  }
  mgComfortRun* r = calloc(1, sizeof(*r));
  if (!r) return snprintf(err, errsz, "out of memory"), MG_ERR_MEMORY;
  r->m = m;
  r->fs = fs;
  r->settle = m->opt.comfort_settle;
  r->window = m->opt.comfort_window;
  r->nmax = nmax;
  r->nsettle = (long)floor(r->settle * fs + 0.5);
  r->np = m->z.ncomfort;
  r->p = calloc((size_t)(r->np ? r->np : 1), sizeof(Point));
  if (!r->p) {
    free(r);
    return snprintf(err, errsz, "out of memory"), MG_ERR_MEMORY;
  }
  mgComfortIsoOptions io;
  mg_comfort_iso_options_default(&io);
  io.settle = r->settle;
  mgComfortEn12299Options eo;
  mg_comfort_en12299_options_default(&eo);
  eo.settle = r->settle;
  static const int wt[3] = {MG_COMFORT_WD, MG_COMFORT_WD, MG_COMFORT_WK};
  static const int ws[2] = {MG_COMFORT_SPERLING_L, MG_COMFORT_SPERLING_V};
  static const char* const ax[3] = {"ax", "ay", "az"};
  char e[512] = "";
  int rc = MG_OK;
  for (int k = 0; k < r->np && rc == MG_OK; k++) {
    Point* p = &r->p[k];
    for (int a = 0; a < 3 && rc == MG_OK; a++) {
      char nm[MG_CHAN_NAME_MAX + 8];
      snprintf(nm, sizeof(nm), "%s.%s", m->cft_name[k], ax[a]);
      p->chan[a] = mg_channel_find(m, nm);
      if (p->chan[a] < 0) {
        snprintf(e, sizeof(e), "no channel %s", nm);
        rc = MG_ERR_INPUT;
        break;
      }
      rc = mg_comfort_window_create(&p->win[a], fs, r->window, e, sizeof(e));
      if (rc == MG_OK) rc = weighted(r, mg_comfort_iso_create(&p->iso[a], wt[a], fs, &io, e, sizeof(e)), e);
    }
    for (int a = 0; a < 2 && rc == MG_OK; a++) {
      rc = weighted(r, mg_comfort_iso_create(&p->sperl[a], ws[a], fs, &io, e, sizeof(e)), e);
      if (rc == MG_OK && !(p->rec[a] = malloc((size_t)nmax * sizeof(double)))) {
        snprintf(e, sizeof(e), "out of memory");
        rc = MG_ERR_MEMORY;
      }
    }
    if (rc == MG_OK) rc = weighted(r, mg_comfort_en12299_create(&p->en, fs, &eo, e, sizeof(e)), e);
    if (rc != MG_OK) snprintf(err, errsz, "comfort point '%s': %s", m->cft_name[k], e);
  }
  if (rc != MG_OK) {
    mg_comfort_run_free(r);
    return rc;
  }
  mg_comfort_run_reset(r);
  *out = r;
  return MG_OK;
}

void mg_comfort_run_reset(mgComfortRun* r) {
  r->n = 0;
  for (int k = 0; k < r->np; k++) {
    Point* p = &r->p[k];
    for (int a = 0; a < 3; a++) {
      mg_comfort_window_reset(p->win[a]);
      if (p->iso[a]) mg_comfort_iso_reset(p->iso[a]);
    }
    for (int a = 0; a < 2; a++)
      if (p->sperl[a]) mg_comfort_iso_reset(p->sperl[a]);
    if (p->en) mg_comfort_en12299_reset(p->en);
    p->nrec = 0;
    for (int i = 0; i < MG_NCI; i++) p->value[i] = NAN;
  }
}

int mg_comfort_run_npoints(const mgComfortRun* r) { return r ? r->np : 0; }

int mg_comfort_run_sample(const mgModel* m, const mgData* d, void* ctx) {
  mgComfortRun* r = ctx;
  int eval = r->n >= r->nsettle; /* the windows and the record skip the settle time */
  for (int k = 0; k < r->np; k++) {
    Point* p = &r->p[k];
    double a[3];
    for (int i = 0; i < 3; i++) {
      a[i] = mg_channel_value(m, d, p->chan[i]);
      if (p->iso[i]) mg_comfort_iso_push(p->iso[i], &a[i], 1, NULL);
      if (eval) mg_comfort_window_push(p->win[i], &a[i], 1, NULL, NULL);
    }
    if (p->sperl[0]) mg_comfort_iso_push(p->sperl[0], &a[1], 1, NULL);
    if (p->sperl[1]) mg_comfort_iso_push(p->sperl[1], &a[2], 1, NULL);
    if (p->en) mg_comfort_en12299_push(p->en, &a[0], &a[1], &a[2], 1, NULL, NULL, NULL);
    if (eval && p->nrec < r->nmax) {
      p->rec[0][p->nrec] = a[1];
      p->rec[1][p->nrec] = a[2];
      p->nrec++;
    }
  }
  r->n++;
  return 0;
}

int mg_comfort_run_evaluate(mgComfortRun* r, char* err, size_t errsz) {
  char e[256];
  for (int k = 0; k < r->np; k++) {
    Point* p = &r->p[k];
    double* v = p->value;
    for (int i = 0; i < MG_NCI; i++) v[i] = NAN;
    double aw[3] = {NAN, NAN, NAN};
    for (int a = 0; a < 3; a++) {
      mgComfortWindowResult w;
      mg_comfort_window_result(p->win[a], &w);
      if (w.n > 0) {
        v[MG_CI_PEAK_X + a] = w.peak;
        v[MG_CI_RMS_X + a] = w.rms;
        v[MG_CI_RMSW_X + a] = w.rms_max;
      }
      if (w.n > 0) v[MG_CI_DURATION] = (double)w.n / r->fs;
      mgComfortIsoResult ir;
      if (p->iso[a] && mg_comfort_iso_result(p->iso[a], &ir, e, sizeof(e)) == MG_OK) {
        aw[a] = v[MG_CI_AW_X + a] = ir.aw;
        v[MG_CI_MTVV_X + a] = ir.mtvv;
        v[MG_CI_VDV_X + a] = ir.vdv;
        v[MG_CI_DURATION] = ir.duration;
      }
    }
    double kf[3];
    mg_comfort_k_factors(MG_COMFORT_K_COMFORT_SEAT, kf);
    if (isfinite(aw[0]) && isfinite(aw[1]) && isfinite(aw[2]))
      v[MG_CI_AV] = mgu_comfort_vector_sum(aw, kf);
    static const int dir[2] = {MG_COMFORT_SPERLING_L, MG_COMFORT_SPERLING_V};
    for (int a = 0; a < 2; a++) {
      mgComfortIsoResult ir;
      if (p->sperl[a] && mg_comfort_iso_result(p->sperl[a], &ir, e, sizeof(e)) == MG_OK)
        v[MG_CI_WZ_Y + a] = mgu_comfort_sperling_from_rms(ir.aw);
      double wz;
      if (p->nrec >= 2) {
        int rc = mg_comfort_sperling_spectral(dir[a], p->rec[a], (int)p->nrec, r->fs, MG_SPERLING_FMIN,
                                              MG_SPERLING_FMAX, &wz, e, sizeof(e));
        if (rc == MG_ERR_MEMORY) return snprintf(err, errsz, "%s", e), rc;
        if (rc == MG_OK) v[MG_CI_WZS_Y + a] = wz;
      }
    }
    mgComfortEn12299Result er;
    if (p->en && mg_comfort_en12299_result(p->en, &er, NULL, 0, e, sizeof(e)) == MG_OK) {
      v[MG_CI_NMV] = er.nmv;
      for (int a = 0; a < 3; a++) v[MG_CI_CC_X + a] = er.cc_max[a];
    }
  }
  return MG_OK;
}

double mg_comfort_run_value(const mgComfortRun* r, int k, int i) {
  if (!r || k < 0 || k >= r->np || i < 0 || i >= MG_NCI) return NAN;
  return r->p[k].value[i];
}

/* append to buf at *len; -1 once it does not fit */
static int put(char* buf, size_t n, size_t* len, const char* fmt, double v, const char* s) {
  if (*len >= n) return -1;
  int w;
  if (s)
    w = snprintf(buf + *len, n - *len, fmt, s);
  else if (isfinite(v))
    w = snprintf(buf + *len, n - *len, fmt, v);
  else
    w = snprintf(buf + *len, n - *len, "null");
  if (w < 0 || (size_t)w >= n - *len) return -1;
  *len += (size_t)w;
  return 0;
}

int mg_comfort_run_json(const mgComfortRun* r, char* buf, size_t n) {
  size_t len = 0;
  int bad = 0;
  const mgModel* m = r->m;
  bad |= put(buf, n, &len, "\"comfort\": {\"settle_s\": %.10g", r->settle, NULL);
  bad |= put(buf, n, &len, ", \"window_s\": %.10g", r->window, NULL);
  bad |= put(buf, n, &len, ", \"rate_hz\": %.10g", r->fs, NULL);
  if (r->note[0]) {
    char note[300];
    size_t o = 0;
    for (const char* c = r->note; *c && o + 2 < sizeof(note); c++)
      if (*c != '"' && *c != '\\') note[o++] = *c;
    note[o] = 0;
    bad |= put(buf, n, &len, ", \"note\": \"%s\"", 0, note);
  }
  bad |= put(buf, n, &len, "%s", 0, ", \"points\": {");
  for (int k = 0; k < r->np && !bad; k++) {
    const double* pt = &m->cft_point[3 * k];
    bad |= put(buf, n, &len, k ? ",\n    \"%s\": {\"body\": " : "\n    \"%s\": {\"body\": ", 0,
               m->cft_name[k]);
    bad |= put(buf, n, &len, "\"%s\", \"point\": [", 0, m->body_name[m->cft_body[k]]);
    for (int a = 0; a < 3; a++) bad |= put(buf, n, &len, a ? ", %.10g" : "%.10g", pt[a], NULL);
    bad |= put(buf, n, &len, "%s", 0, "]");
    for (int i = 0; i < MG_NCI; i++) {
      bad |= put(buf, n, &len, ", \"%s\": ", 0, index_table[i].key);
      bad |= put(buf, n, &len, "%.10g", r->p[k].value[i], NULL);
    }
    bad |= put(buf, n, &len, "%s", 0, "}");
  }
  bad |= put(buf, n, &len, "%s", 0, r->np ? "\n  }}" : "}}");
  return bad ? -1 : (int)len;
}
