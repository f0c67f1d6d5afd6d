/* maglev sweep: statistics over the realisations of each point (--seeds),
 * per metric (DIR/sweep_stats.csv) and per exceedance limit
 * (DIR/sweep_exceed.csv), through the library (include/maglev/stats.h:
 * Student-t interval of the mean, percentiles, Wilson score interval);
 * with --format hdf5 the sweep table and both statistics tables in
 * DIR/sweep.h5 (include/maglev/table.h). Only realisations whose run ended
 * with a status >= 0 (ok, equilibrium, event) enter the statistics; the
 * others are counted in n_failed, the realisations without a row (not_run:
 * --merge of a sweep killed or still running) in n_not_run. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/recorder.h"
#include "maglev/stats.h"
#include "maglev/status.h"
#include "maglev/table.h"
#include "sweep.h"

#define NCOL_MAX (4 + SW_MAX_PARAM + SW_MAX_METRIC + SW_MAX_PCT + 8)

/* a table being built: up to NCOL_MAX columns of nrow */
typedef struct {
  mgTable t;
  mgTableColumn col[NCOL_MAX];
  double* num[NCOL_MAX];
  const char** str[NCOL_MAX];
} Build;

static int build_col(Build* b, const char* name, int is_str) {
  if (b->t.ncol == NCOL_MAX) return -1;
  int j = b->t.ncol++;
  mgTableColumn* c = &b->col[j];
  memset(c, 0, sizeof(*c));
  c->name = name;
  c->unit = "";
  size_t n = b->t.nrow > 0 ? (size_t)b->t.nrow : 1;
  if (is_str) {
    b->str[j] = calloc(n, sizeof(char*));
    c->str = b->str[j];
  } else {
    b->num[j] = calloc(n, sizeof(double));
    c->num = b->num[j];
  }
  return (is_str ? (void*)b->str[j] : (void*)b->num[j]) ? j : -1;
}

static void build_free(Build* b) {
  for (int j = 0; j < b->t.ncol; j++) {
    free(b->num[j]);
    free(b->str[j]);
  }
}

static int has_special(const char* s) { return strpbrk(s, ",\"\n") != NULL; }

/* a table as CSV (numbers %.17g, NaN as nan; strings quoted when needed) */
static int write_csv(const char* path, const mgTable* t) {
  char tmp[2200];
  snprintf(tmp, sizeof(tmp), "%s.tmp", path);
  FILE* f = fopen(tmp, "w");
  if (!f) return -1;
  for (int j = 0; j < t->ncol; j++) fprintf(f, "%s%s", j ? "," : "", t->col[j].name);
  fputc('\n', f);
  for (long i = 0; i < t->nrow; i++) {
    for (int j = 0; j < t->ncol; j++) {
      const mgTableColumn* c = &t->col[j];
      if (j) fputc(',', f);
      if (c->num) {
        double v = c->num[i];
        if (isnan(v))
          fputs("nan", f);
        else
          fprintf(f, "%.17g", v);
      } else {
        const char* s = c->str[i] ? c->str[i] : "";
        if (!has_special(s)) {
          fputs(s, f);
        } else {
          fputc('"', f);
          for (; *s; s++) {
            if (*s == '"') fputc('"', f);
            fputc(*s == '\n' ? ' ' : *s, f);
          }
          fputc('"', f);
        }
      }
    }
    fputc('\n', f);
  }
  int bad = fflush(f) || ferror(f);
  bad |= fclose(f) != 0;
  if (bad || rename(tmp, path)) {
    remove(tmp);
    return -1;
  }
  return 0;
}

static const char* status_text(int st) {
  return st == SW_CRASHED ? "crashed" : st == SW_MISSING ? "not_run" : mg_status_key(st);
}

/* the point's parameter columns (every varied parameter but the seed) */
static int point_cols(const Sweep* S, Build* b, int* first) {
  *first = b->t.ncol;
  for (int p = 0; p < S->npar; p++) {
    if (S->par[p].axis == S->seed_axis) continue;
    if (build_col(b, S->par[p].name, 0) < 0) return -1;
  }
  return 0;
}

static void point_vals(const Sweep* S, Build* b, int first, long row, long k) {
  int j = first;
  for (int p = 0; p < S->npar; p++)
    if (S->par[p].axis != S->seed_axis) b->num[j++][row] = sw_grid_value(S, k, p);
}

int sw_stats_write(const Sweep* S, const SwTable* T, char* err, size_t errsz) {
  int with_h5 = (S->formats & MG_FORMAT_HDF5) != 0;
  int with_stats = S->seed_axis >= 0;
  if (!with_h5 && !with_stats) return 0;
  int rc = 0;
  long nr = S->nseeds > 0 ? S->nseeds : 1, np = T->nrun / nr;
  Build sw, st, ex;
  memset(&sw, 0, sizeof(sw));
  memset(&st, 0, sizeof(st));
  memset(&ex, 0, sizeof(ex));
  char pname[SW_MAX_PCT][16];
  double* x = malloc((size_t)nr * sizeof(double));
  double* work = malloc((size_t)nr * sizeof(double));
  int bad = !x || !work;

  /* the sweep table (HDF5 only: sweep.csv is the ledger's merge) */
  if (with_h5 && !bad) {
    sw.t = (mgTable){"sweep", T->nrun, 0, sw.col};
    int c_run = build_col(&sw, "run", 0), c_par = sw.t.ncol;
    for (int p = 0; p < S->npar && !bad; p++) bad = build_col(&sw, S->par[p].name, 0) < 0;
    int c_st = build_col(&sw, "status", 1), c_m = sw.t.ncol;
    for (int j = 0; j < S->nm && !bad; j++) bad = build_col(&sw, S->mt[j].spec, 0) < 0;
    int c_msg = build_col(&sw, "message", 1);
    bad = bad || c_run < 0 || c_st < 0 || c_msg < 0;
    for (long k = 0; k < T->nrun && !bad; k++) {
      sw.num[c_run][k] = (double)k;
      for (int p = 0; p < S->npar; p++) sw.num[c_par + p][k] = sw_grid_value(S, k, p);
      sw.str[c_st][k] = status_text(T->status[k]);
      for (int j = 0; j < S->nm; j++) sw.num[c_m + j][k] = T->metric[k * S->nm + j];
      sw.str[c_msg][k] = T->msg[k] ? T->msg[k] : "";
    }
  }

  /* statistics per point and metric */
  int c_pt = 0, c_pp = 0, c_met = 0, c_n = 0, c_nf = 0, c_nn = 0, c_mean = 0, c_pct = 0;
  if (with_stats && !bad) {
    st.t = (mgTable){"stats", np * S->nm, 0, st.col};
    c_pt = build_col(&st, "point", 0);
    bad = c_pt < 0 || point_cols(S, &st, &c_pp);
    c_met = build_col(&st, "metric", 1);
    c_n = build_col(&st, "n", 0);
    c_nf = build_col(&st, "n_failed", 0);
    c_nn = build_col(&st, "n_not_run", 0);
    c_mean = build_col(&st, "mean", 0);
    const char* more[] = {"std", "mean_lo", "mean_hi", "min", "max"};
    for (int i = 0; i < 5 && !bad; i++) bad = build_col(&st, more[i], 0) < 0;
    c_pct = st.t.ncol;
    for (int i = 0; i < S->npct && !bad; i++) {
      snprintf(pname[i], sizeof(pname[i]), "p%g", S->pct[i]);
      bad = build_col(&st, pname[i], 0) < 0;
    }
    bad = bad || c_met < 0 || c_n < 0 || c_nf < 0 || c_nn < 0 || c_mean < 0;
    for (long p = 0; p < np && !bad; p++)
      for (int j = 0; j < S->nm && !bad; j++) {
        long row = p * S->nm + j, n = 0, nf = 0, nn = 0;
        for (long r = 0; r < nr; r++) {
          long k = p * nr + r;
          if (T->status[k] >= 0)
            x[n++] = T->metric[k * S->nm + j];
          else if (T->status[k] == SW_MISSING)
            nn++;
          else
            nf++;
        }
        mgSampleStats s;
        double q[SW_MAX_PCT];
        if (mgu_sample_stats(x, (int)n, S->confidence, S->npct, S->pct, work, &s, q, err, errsz)) {
          bad = 2;
          break;
        }
        st.num[c_pt][row] = (double)p;
        point_vals(S, &st, c_pp, row, p * nr);
        st.str[c_met][row] = S->mt[j].spec;
        st.num[c_n][row] = s.n;
        st.num[c_nf][row] = (double)nf;
        st.num[c_nn][row] = (double)nn;
        double v[6] = {s.mean, s.std, s.mean_lo, s.mean_hi, s.min, s.max};
        for (int i = 0; i < 6; i++) st.num[c_mean + i][row] = v[i];
        for (int i = 0; i < S->npct; i++) st.num[c_pct + i][row] = q[i];
      }
  }

  /* exceedance of the limits per point */
  if (with_stats && !bad) {
    ex.t = (mgTable){"exceed", np * S->nlim, 0, ex.col};
    int e_pt = build_col(&ex, "point", 0), e_pp = 0;
    bad = e_pt < 0 || point_cols(S, &ex, &e_pp);
    int e_lim = build_col(&ex, "limit", 1), e_n = build_col(&ex, "n", 0);
    int e_nf = build_col(&ex, "n_failed", 0), e_nn = build_col(&ex, "n_not_run", 0);
    int e_k = build_col(&ex, "k", 0);
    int e_p = build_col(&ex, "p", 0), e_lo = build_col(&ex, "p_lo", 0), e_hi = build_col(&ex, "p_hi", 0);
    bad = bad || e_lim < 0 || e_n < 0 || e_nf < 0 || e_nn < 0 || e_k < 0 || e_p < 0 || e_lo < 0 || e_hi < 0;
    for (long p = 0; p < np && !bad; p++)
      for (int l = 0; l < S->nlim && !bad; l++) {
        const SwLimit* L = &S->lim[l];
        long row = p * S->nlim + l, n = 0, nf = 0, nn = 0, kx = 0;
        for (long r = 0; r < nr; r++) {
          long k = p * nr + r;
          double v = T->metric[k * S->nm + L->metric];
          if (T->status[k] < 0 || isnan(v)) {
            nf += T->status[k] < 0 && T->status[k] != SW_MISSING;
            nn += T->status[k] == SW_MISSING;
            continue;
          }
          n++;
          kx += L->op == '<' ? v < L->value : v > L->value;
        }
        double pr, lo, hi;
        if (mgu_wilson_interval(kx, n, S->confidence, &pr, &lo, &hi, err, errsz)) {
          bad = 2;
          break;
        }
        ex.num[e_pt][row] = (double)p;
        point_vals(S, &ex, e_pp, row, p * nr);
        ex.str[e_lim][row] = L->spec;
        ex.num[e_n][row] = (double)n;
        ex.num[e_nf][row] = (double)nf;
        ex.num[e_nn][row] = (double)nn;
        ex.num[e_k][row] = (double)kx;
        ex.num[e_p][row] = pr;
        ex.num[e_lo][row] = lo;
        ex.num[e_hi][row] = hi;
      }
  }

  char path[2100];
  if (bad == 1) {
    snprintf(err, errsz, "out of memory");
    rc = -1;
  } else if (bad) {
    rc = -1;
  }
  if (!rc && with_stats) {
    snprintf(path, sizeof(path), "%s/sweep_stats.csv", S->outdir);
    if (write_csv(path, &st.t)) rc = -1;
    snprintf(path, sizeof(path), "%s/sweep_exceed.csv", S->outdir);
    if (!rc && S->nlim > 0 && write_csv(path, &ex.t)) rc = -1;
    if (!rc && S->nlim == 0) remove(path); /* of an earlier merge with limits */
    if (rc) snprintf(err, errsz, "cannot write %s: %s", path, strerror(errno));
  }
  if (!rc && with_h5) {
    mgTable tabs[3] = {sw.t};
    int ntab = 1;
    if (with_stats) tabs[ntab++] = st.t;
    if (with_stats && S->nlim > 0) tabs[ntab++] = ex.t;
    char conf[32];
    snprintf(conf, sizeof(conf), "%.17g", S->confidence);
    const char* attr[] = {"model", S->model, "confidence", conf};
    snprintf(path, sizeof(path), "%s/sweep.h5", S->outdir);
    if (mg_tables_write_hdf5(path, ntab, tabs, 2, attr, err, errsz)) rc = -1;
  }
  build_free(&sw);
  build_free(&st);
  build_free(&ex);
  free(x);
  free(work);
  return rc;
}
