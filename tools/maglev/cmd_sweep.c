/* maglev sweep MODEL --vary NAME=LIST [--zip NAME=LIST] ... [--seeds N]: a
 * parameter study and Monte Carlo over irregularity seeds (docs/cli.md
 * "sweep"). This file reads the options, checks them against the model
 * (loaded once, before any run) and drives the parts of sweep.h: the grid,
 * the ledger of rows (resume, the deterministic merge), the execution on
 * worker processes and MPI ranks, the statistics over realisations. */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli_common.h"
#include "commands.h"
#include "maglev/model.h"
#include "maglev/spec.h"
#include "maglev/status.h"
#include "sweep.h"

static void help(void) {
  printf(
      "usage: maglev sweep MODEL [--vary NAME=LIST [--zip NAME=LIST]...]... [--seeds N] [options]\n"
      "       mpirun -n R maglev sweep ...   (the same, over R ranks)\n\n"
      "One simulation per point of the grid: the product of the --vary axes (the\n"
      "first varies slowest); a --zip parameter steps with the --vary before it\n"
      "(same number of values); --seeds N adds N realisations of the\n"
      "irregularities per point (the fastest axis). Run k writes DIR/run_<k>/ as\n"
      "`maglev run`; DIR/sweep.csv gets one row per run in run order: run, each\n"
      "varied parameter, status, one column per --metric, message. The table is\n"
      "the same bytes for any number of processes or ranks.\n\n"
      "LIST: v1,v2,...   explicit values\n"
      "      a:b:n       n >= 1 equally spaced values from a to b (linspace)\n\n"
      "options:\n"
      "  --set name=value      override a parameter in every run (repeatable)\n"
      "  --seeds N             N realisations: the parameter of --seed-param takes\n"
      "                        base, base+1, ..., base+N-1 (base: its value in the model)\n"
      "  --seed-param NAME     the seed parameter (default seed)\n"
      "  --seed-base B         first seed (default: the parameter's value)\n"
      "  --metric CHANNEL:STAT min, max, absmax, rms or mean of an output channel over\n"
      "                        all samples of a run, e.g. cabin.az:rms (repeatable)\n"
      "  --metric POINT:INDEX  a ride-comfort index of a comfort point, e.g.\n"
      "                        floor_mid:wz_z, floor_mid:aw_z, floor_mid:nmv\n"
      "  --metric-from T       the metrics read only the samples at t >= T (s;\n"
      "                        not the comfort indices: scenario.comfort.settle)\n"
      "  --limit METRIC<X      exceedance probability per point (with --seeds), e.g.\n"
      "  --limit METRIC>X      'mag.gap:min<0.004' (repeatable; Wilson interval)\n"
      "  --percentiles P,...   percentiles of the statistics (default 5,50,95)\n"
      "  --confidence C        level of the confidence intervals (default 0.95)\n"
      "  --resume              continue the sweep in --out: compute only the runs\n"
      "                        without a row, and the crashed ones again (the same\n"
      "                        definition is required)\n"
      "  --merge               as --resume, but run nothing: write the tables of the\n"
      "                        rows there are (the others not_run), e.g. of a sweep\n"
      "                        still running or killed\n"
      "  --jobs N              worker processes per rank (default: the online cores;\n"
      "                        1 under mpirun)\n"
      "  --out DIR             output directory (default out/<model name>_sweep)\n"
      "  --duration T          simulated time per run (default: the model's)\n"
      "  --rate HZ             output rate (default: the model's)\n"
      "  --format F[,F...]     run outputs csv, hdf5, mat (default: the model's);\n"
      "                        hdf5 also writes DIR/sweep.h5 (table and statistics)\n\n"
      "With --seeds: DIR/sweep_stats.csv (per point and metric: n, n_failed,\n"
      "n_not_run, mean, std, t interval of the mean, min, max, percentiles) and\n"
      "DIR/sweep_exceed.csv\n"
      "(per point and limit: k of n, p, Wilson interval).\n\n"
      "exit codes: 0 all runs ok, 2 usage, 3 invalid model/parameter/channel,\n"
      "4 at least one run failed (its status and message are in sweep.csv), 5 output error.\n");
  printf("\nthis maglev: %s\n", sw_exec_has_mpi() ? "built with MPI (mpirun -n R maglev sweep ...)"
                                                  : "built without MPI (this machine's cores only)");
}

/* "a,b,c" numbers into v (at most max); count or -1 */
static int parse_numbers(const char* s, double* v, int max) {
  int n = 0;
  while (*s) {
    char* e;
    double x = strtod(s, &e);
    if (e == s || n == max || !isfinite(x) || (*e && *e != ',')) return -1;
    v[n++] = x;
    s = *e ? e + 1 : e;
  }
  return n;
}

/* --limit METRIC<X or METRIC>X: its metric (added if new) */
static int parse_limit(Sweep* S, const char* a) {
  const char* op = strrchr(a, '<');
  const char* gt = strrchr(a, '>');
  if (!op || (gt && gt > op)) op = gt;
  char* e = NULL;
  double x = op ? strtod(op + 1, &e) : 0;
  if (!op || op == a || e == op + 1 || *e || !isfinite(x)) {
    fprintf(stderr, "maglev sweep: --limit %s: expected CHANNEL:STAT<VALUE or CHANNEL:STAT>VALUE\n", a);
    return -1;
  }
  size_t len = (size_t)(op - a);
  int j = 0;
  while (j < S->nm && (strlen(S->mt[j].spec) != len || strncmp(S->mt[j].spec, a, len))) j++;
  if (j == S->nm) {
    if (S->nm == SW_MAX_METRIC) {
      fprintf(stderr, "maglev sweep: at most %d metrics\n", SW_MAX_METRIC);
      return -1;
    }
    char* spec = malloc(len + 1); /* lives as long as the process (the column name) */
    if (!spec) return -1;
    memcpy(spec, a, len);
    spec[len] = 0;
    if (sw_metric_parse(spec, &S->mt[S->nm])) {
      free(spec);
      return -1;
    }
    S->nm++;
  }
  S->lim[S->nlim++] = (SwLimit){a, j, *op, x};
  return 0;
}

static const char* const options[] = {
    "--set",         "--vary",       "--zip",   "--seeds",    "--seed-param", "--seed-base",
    "--metric",      "--metric-from", "--limit",      "--percentiles", "--confidence", "--resume", "--merge", "--jobs",
    "--out",         "--duration",   "--rate",  "--format",   "--help",       NULL};

/* check the varied names, the seed parameter and the metric channels against
 * the model (loaded with --set); sets S->spec (NULL: reload per run) */
static int check_model(Sweep* S, const mgCliModelOpts* o, const char* seed_param, int nseeds,
                       const double* seed_base) {
  char err[8192];
  mgSpec* spec = mg_spec_load(o->model, o->nset, o->set, err, sizeof(err));
  mgModel* m0 = spec ? mg_compile(spec, err, sizeof(err)) : NULL;
  if (!m0) {
    fprintf(stderr, "%s\n", err);
    mg_spec_free(spec);
    return MG_EXIT_INPUT;
  }
  int rc = MG_EXIT_OK, reload = 0;
  if (nseeds > 0) {
    double base = seed_base ? *seed_base : NAN;
    for (int p = 0; !seed_base && p < spec->nparam; p++)
      if (!strcmp(spec->param_name[p], seed_param)) base = spec->param_value[p];
    if (mg_spec_param_find(spec, seed_param, NULL, err, sizeof(err)) == 0) {
      fprintf(stderr,
              "maglev sweep: %s: --seeds: %s (give the irregularities `seed: %s` and the "
              "parameter, or name another with --seed-param)\n",
              o->model, err, seed_param);
      rc = MG_EXIT_INPUT;
    } else if (!isfinite(base)) {
      fprintf(stderr, "maglev sweep: --seeds: %s is not a parameter of the main file: give --seed-base\n",
              seed_param);
      rc = MG_EXIT_USAGE;
    } else if (sw_grid_add_seeds(S, seed_param, nseeds, base)) {
      rc = MG_EXIT_USAGE;
    }
  }
  for (int i = 0; i < S->npar && rc == MG_EXIT_OK; i++) {
    int structural = 0;
    if (mg_spec_param_find(spec, S->par[i].name, &structural, err, sizeof(err)) == 0) {
      fprintf(stderr, "maglev sweep: %s: --vary %s: %s\n", o->model, S->par[i].name, err);
      rc = MG_EXIT_INPUT;
    }
    reload |= structural; /* e.g. a repeat count: each run loads the file */
    size_t len = strlen(S->par[i].name);
    for (int s = 0; s < o->nset && rc == MG_EXIT_OK; s++)
      if (!strncmp(o->set[s], S->par[i].name, len) && o->set[s][len] == '=' &&
          S->par[i].axis != S->seed_axis) {
        fprintf(stderr, "maglev sweep: %s is both varied and set with --set\n", S->par[i].name);
        rc = MG_EXIT_USAGE;
      }
  }
  for (int j = 0; j < S->nm && rc == MG_EXIT_OK; j++) {
    if (S->mt[j].type == SW_METRIC_COMFORT) {
      if (mg_name2id(m0, MG_OBJ_COMFORT, S->mt[j].chan) >= 0) continue;
      fprintf(stderr, "maglev sweep: --metric %s: no comfort point '%s' in %s (%d comfort points)\n",
              S->mt[j].spec, S->mt[j].chan, o->model, m0->z.ncomfort);
      rc = MG_EXIT_INPUT;
      continue;
    }
    if (mg_channel_find(m0, S->mt[j].chan) >= 0) continue;
    char hint[MG_CHAN_NAME_MAX + 32];
    mg_cli_channel_hint(m0, S->mt[j].chan, hint, sizeof(hint));
    fprintf(stderr,
            "maglev sweep: --metric %s: no channel '%s' in %s%s; `maglev channels %s` lists the "
            "%d channels\n",
            S->mt[j].spec, S->mt[j].chan, o->model, hint, o->model, m0->nchan);
    rc = MG_EXIT_INPUT;
  }
  mg_model_free(m0);
  if (reload || rc != MG_EXIT_OK) {
    mg_spec_free(spec);
    spec = NULL;
  }
  S->spec = spec;
  return rc;
}

int cmd_sweep(int argc, char** argv) {
  static Sweep S; /* large: not on the stack */
  memset(&S, 0, sizeof(S));
  S.seed_axis = -1;
  S.confidence = 0.95;
  S.npct = 3;
  S.pct[0] = 5, S.pct[1] = 50, S.pct[2] = 95;
  S.duration = S.rate = -1;
  mgCliModelOpts o = {0};
  int rc = MG_EXIT_OK, resume = 0, merge_only = 0, nseeds = 0, has_base = 0, saved_err = -1;
  long jobs = 0;
  int nlimit = 0;
  const char* limit[SW_MAX_LIMIT];
  double seed_base = 0;
  const char* seed_param = "seed";
  const char** set = NULL;
  unsigned char* done = NULL;
  if (sw_exec_init(&S, &argc, &argv)) return MG_EXIT_USAGE;
  if (S.rank > 0) { /* the checks are the same on every rank: rank 0 reports them */
    fflush(stderr);
    saved_err = dup(2);
    int nul = open("/dev/null", O_WRONLY);
    if (nul >= 0) dup2(nul, 2), close(nul);
  }
  for (int i = 1; i < argc && rc == MG_EXIT_OK; i++) {
    int r = mg_cli_take_set(argc, argv, &i, &o);
    if (r < 0) rc = MG_EXIT_USAGE;
    if (r) continue;
    const char* a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : NULL;
    double x;
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
      if (S.rank == 0) help();
      goto done;
    } else if ((!strcmp(a, "--vary") || !strcmp(a, "--zip")) && v) {
      i++;
      if (sw_grid_add(&S, v, a[2] == 'z')) rc = MG_EXIT_USAGE;
    } else if (!strcmp(a, "--seeds") && v) {
      i++;
      if (mg_cli_double(a, v, &x) || x < 1 || x > SW_MAX_VALUES || x != floor(x)) {
        fprintf(stderr, "maglev sweep: --seeds: an integer 1..%d\n", SW_MAX_VALUES);
        rc = MG_EXIT_USAGE;
      }
      nseeds = (int)x;
    } else if (!strcmp(a, "--seed-param") && v) {
      seed_param = argv[++i];
    } else if (!strcmp(a, "--seed-base") && v) {
      i++;
      if (mg_cli_double(a, v, &seed_base) || seed_base < 0 || seed_base != floor(seed_base)) {
        fprintf(stderr, "maglev sweep: --seed-base: a non-negative integer\n");
        rc = MG_EXIT_USAGE;
      }
      has_base = 1;
    } else if (!strcmp(a, "--metric") && v) {
      i++;
      if (S.nm == SW_MAX_METRIC) {
        fprintf(stderr, "maglev sweep: at most %d metrics\n", SW_MAX_METRIC);
        rc = MG_EXIT_USAGE;
      } else if (sw_metric_parse(v, &S.mt[S.nm])) {
        rc = MG_EXIT_USAGE;
      } else {
        for (int j = 0; j < S.nm; j++)
          if (!strcmp(S.mt[j].spec, v)) {
            fprintf(stderr, "maglev sweep: --metric %s given twice\n", v);
            rc = MG_EXIT_USAGE;
          }
        S.nm++;
      }
    } else if (!strcmp(a, "--metric-from") && v) {
      i++;
      if (mg_cli_double(a, v, &S.metric_from) || !(S.metric_from >= 0) || !isfinite(S.metric_from)) {
        fprintf(stderr, "maglev sweep: --metric-from: a time >= 0 (s)\n");
        rc = MG_EXIT_USAGE;
      }
    } else if (!strcmp(a, "--limit") && v) {
      i++;
      if (nlimit == SW_MAX_LIMIT) {
        fprintf(stderr, "maglev sweep: at most %d --limit options\n", SW_MAX_LIMIT);
        rc = MG_EXIT_USAGE;
      } else {
        limit[nlimit++] = v;
      }
    } else if (!strcmp(a, "--percentiles") && v) {
      i++;
      S.npct = parse_numbers(v, S.pct, SW_MAX_PCT);
      for (int j = 0; j < S.npct; j++)
        if (!(S.pct[j] >= 0 && S.pct[j] <= 100)) S.npct = -1;
      if (S.npct < 0) {
        fprintf(stderr, "maglev sweep: --percentiles %s: up to %d numbers in [0, 100], comma-separated\n",
                v, SW_MAX_PCT);
        rc = MG_EXIT_USAGE;
      }
    } else if (!strcmp(a, "--confidence") && v) {
      i++;
      if (mg_cli_double(a, v, &S.confidence) || !(S.confidence > 0 && S.confidence < 1)) {
        fprintf(stderr, "maglev sweep: --confidence: a number in (0, 1), e.g. 0.95\n");
        rc = MG_EXIT_USAGE;
      }
    } else if (!strcmp(a, "--resume")) {
      resume = 1;
    } else if (!strcmp(a, "--merge")) {
      resume = merge_only = 1;
    } else if (!strcmp(a, "--jobs") && v) {
      i++;
      if (mg_cli_double(a, v, &x) || x < 1 || x > 4096 || x != floor(x)) {
        fprintf(stderr, "maglev sweep: --jobs: an integer 1..4096\n");
        rc = MG_EXIT_USAGE;
      }
      jobs = (long)x;
    } else if (!strcmp(a, "--out") && v) {
      S.outdir = argv[++i];
    } else if (!strcmp(a, "--duration") && v) {
      i++;
      if (mg_cli_positive("sweep", a, v, &S.duration)) rc = MG_EXIT_USAGE;
    } else if (!strcmp(a, "--rate") && v) {
      i++;
      if (mg_cli_positive("sweep", a, v, &S.rate)) rc = MG_EXIT_USAGE;
    } else if (!strcmp(a, "--format") && v) {
      i++;
      if (mg_cli_format("sweep", v, &S.formats)) rc = MG_EXIT_USAGE;
    } else if (mg_cli_take_model("sweep", a, &o, options)) {
      rc = MG_EXIT_USAGE;
    }
  }
  for (int l = 0; l < nlimit && rc == MG_EXIT_OK; l++) /* after every --metric */
    if (parse_limit(&S, limit[l])) rc = MG_EXIT_USAGE;
  if (rc != MG_EXIT_OK) goto done;
  if (!o.model || (S.naxis == 0 && nseeds == 0)) {
    fprintf(stderr, "usage: maglev sweep MODEL --vary NAME=LIST [--vary ...] [--seeds N] [options] (see --help)\n");
    rc = MG_EXIT_USAGE;
    goto done;
  }
  if (nlimit > 0 && nseeds == 0) {
    fprintf(stderr, "maglev sweep: --limit needs --seeds (a probability over realisations)\n");
    rc = MG_EXIT_USAGE;
    goto done;
  }
  rc = check_model(&S, &o, seed_param, nseeds, has_base ? &seed_base : NULL);
  if (rc != MG_EXIT_OK) goto done;
  S.nrun = sw_grid_count(&S);
  if (S.nrun < 0) {
    fprintf(stderr, "maglev sweep: more than %d runs\n", SW_MAX_RUNS);
    rc = MG_EXIT_USAGE;
    goto done;
  }
  S.npoint = S.nrun / (nseeds > 0 ? nseeds : 1);
  S.model = o.model;
  set = malloc(((size_t)o.nset + S.npar + 1) * sizeof(char*));
  done = calloc((size_t)S.nrun, 1);
  if (!set || !done) {
    fprintf(stderr, "maglev sweep: out of memory\n");
    rc = MG_EXIT_IO;
    goto done;
  }
  /* the runs' --set list; a --set of the seed parameter only gave the base */
  S.nset = 0;
  size_t sl = strlen(seed_param);
  for (int s = 0; s < o.nset; s++)
    if (!(nseeds > 0 && !strncmp(o.set[s], seed_param, sl) && o.set[s][sl] == '=')) set[S.nset++] = o.set[s];
  S.set = set;
  char defdir[1024];
  if (!S.outdir) {
    const char* base = strrchr(o.model, '/');
    base = base ? base + 1 : o.model;
    snprintf(defdir, sizeof(defdir), "out/%s", base);
    char* dot = strrchr(defdir, '.');
    if (dot && dot > defdir + 4) *dot = 0;
    strncat(defdir, "_sweep", sizeof(defdir) - strlen(defdir) - 1);
    S.outdir = defdir;
  }
  if (saved_err >= 0) { /* the checks passed: every rank speaks again */
    fflush(stderr);
    dup2(saved_err, 2);
    close(saved_err);
    saved_err = -1;
  }

  /* rank 0 prepares DIR and finds the runs already done */
  long ndone = 0;
  if (S.rank == 0) rc = sw_ledger_prepare(&S, merge_only ? 2 : resume, done, &ndone);
  rc = sw_exec_share(&S, rc);
  if (rc != MG_EXIT_OK) goto done;
  sw_exec_barrier(&S); /* every rank ready before the queue opens */
  if (jobs <= 0) jobs = S.nrank > 1 ? 1 : sysconf(_SC_NPROCESSORS_ONLN);
  if (jobs < 1) jobs = 1;
  if (S.nrank == 1 && jobs > S.nrun - ndone && S.nrun > ndone) jobs = S.nrun - ndone;
  double w0 = mg_cli_now();
  if (S.rank == 0) {
    fprintf(stderr, "maglev sweep: %ld runs", S.nrun);
    if (ndone) fprintf(stderr, " (%ld done, %ld to run)", ndone, S.nrun - ndone);
    fprintf(stderr, ", %ld jobs", jobs);
    if (S.nrank > 1) fprintf(stderr, " x %d ranks", S.nrank);
    fprintf(stderr, " -> %s/\n", S.outdir);
  }
  int xrc = merge_only ? 0 : sw_exec_run(&S, done, jobs);
  sw_exec_barrier(&S); /* every rank's rows are in its file */
  long nfail = 0, nnotrun = 0;
  if (S.rank == 0) {
    rc = sw_ledger_merge(&S, &nfail, &nnotrun);
    if (xrc && rc == MG_EXIT_OK) rc = MG_EXIT_IO;
    fprintf(stderr, "maglev sweep: %ld runs, %ld failed", S.nrun, nfail - nnotrun);
    if (nnotrun > 0) fprintf(stderr, ", %ld not run", nnotrun);
    fprintf(stderr, ", %.3f s wall -> %s/sweep.csv\n", mg_cli_now() - w0, S.outdir);
  }
  rc = sw_exec_share(&S, rc);
  if (S.rank > 0 && xrc && rc == MG_EXIT_OK) rc = MG_EXIT_IO;
done:
  if (saved_err >= 0) {
    dup2(saved_err, 2);
    close(saved_err);
  }
  mg_spec_free(S.spec);
  sw_grid_free(&S);
  free(set);
  free(done);
  sw_exec_finalize(&S);
  return rc;
}
