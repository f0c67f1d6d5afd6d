/* maglev run MODEL: time simulation writing DIR/timeseries.csv (or .h5, .mat)
 * and DIR/summary.json. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_common.h"
#include "commands.h"
#include "maglev/comfort_run.h"
#include "maglev/equilibrium.h"
#include "maglev/model.h"
#include "maglev/recorder.h"
#include "maglev/sim.h"
#include "maglev/status.h"
#include "maglev/timings.h"

static void help(void) {
  printf(
      "usage: maglev run MODEL [--out DIR] [--set name=value]... [--duration T] [--rate HZ]\n"
      "                        [--format csv|hdf5|mat[,...]]\n\n"
      "Simulates MODEL with CVODE and writes DIR/timeseries.csv (a header row naming\n"
      "every channel with its unit, one row per output sample, numbers that read back\n"
      "exactly) and DIR/summary.json (status, message, wall time, solver statistics,\n"
      "min/max/RMS per channel). --format (or the scenario's `format:`) writes\n"
      "timeseries.h5 (HDF5) or timeseries.mat (MATLAB) instead of, or with, the CSV.\n"
      "Default DIR: out/<model name>. A failed run still leaves complete rows up to\n"
      "the failure and its status in summary.json; the exit code is then 4.\n");
}

typedef struct {
  mgRecorder* rec;
  mgComfortRun* comfort; /* NULL: no comfort points */
  mgProgress prog;
  double t_rec;          /* s, first recorded time (after the settle phase) */
} RunCtx;

static int on_sample(const mgModel* m, const mgData* d, void* ctx) {
  RunCtx* c = ctx;
  mg_progress_update(&c->prog, d->t);
  if (d->t < c->t_rec - 1e-9) return 0; /* settle phase: not recorded */
  if (c->comfort) mg_comfort_run_sample(m, d, c->comfort);
  return mg_recorder_sample(m, d, c->rec);
}

static const char* const options[] = {"--out", "--set", "--duration", "--rate", "--format", "--help", NULL};

int cmd_run(int argc, char** argv) {
  mgCliModelOpts o = {0};
  const char* outdir = NULL;
  double duration = -1, rate = -1;
  unsigned formats = 0;
  for (int i = 1; i < argc; i++) {
    int r = mg_cli_take_set(argc, argv, &i, &o);
    if (r < 0) return MG_EXIT_USAGE;
    if (r) continue;
    const char* a = argv[i];
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      help();
      return MG_EXIT_OK;
    } else if (strcmp(a, "--out") == 0 && i + 1 < argc) {
      outdir = argv[++i];
    } else if (strcmp(a, "--duration") == 0 && i + 1 < argc) {
      if (mg_cli_positive("run", a, argv[++i], &duration)) return MG_EXIT_USAGE;
    } else if (strcmp(a, "--rate") == 0 && i + 1 < argc) {
      if (mg_cli_positive("run", a, argv[++i], &rate)) return MG_EXIT_USAGE;
    } else if (strcmp(a, "--format") == 0 && i + 1 < argc) {
      if (mg_cli_format("run", argv[++i], &formats)) return MG_EXIT_USAGE;
    } else if (mg_cli_take_model("run", a, &o, options)) {
      return MG_EXIT_USAGE;
    }
  }
  if (!o.model) {
    fprintf(stderr, "usage: maglev run MODEL [--out DIR] [--set name=value]... [--duration T]\n");
    return MG_EXIT_USAGE;
  }
  char defdir[1024];
  if (!outdir) {
    const char* base = strrchr(o.model, '/');
    base = base ? base + 1 : o.model;
    snprintf(defdir, sizeof(defdir), "out/%s", base);
    char* dot = strrchr(defdir, '.');
    if (dot && dot > defdir + 4) *dot = 0;
    outdir = defdir;
  }
  double w0 = mg_cli_now();
  char err[1024];
  mgModel* m = mg_model_load(o.model, o.nset, o.set, err, sizeof(err));
  if (!m) {
    fprintf(stderr, "%s\n", err);
    return MG_EXIT_INPUT;
  }
  mgData* d = mg_data_create(m);
  mgRecorder* rec = d ? mg_recorder_open_format(m, outdir, formats, err, sizeof(err)) : NULL;
  if (!rec) {
    fprintf(stderr, "%s\n", d ? err : "maglev run: out of memory");
    mg_data_free(d);
    mg_model_free(m);
    return MG_EXIT_IO;
  }
  mgSimOptions opt;
  mg_sim_options_default(m, &opt);
  if (duration > 0) opt.t1 = duration;
  if (rate > 0) opt.rate = rate;
  RunCtx ctx;
  memset(&ctx, 0, sizeof(ctx));
  ctx.rec = rec;
  /* scenario settle_time: run the vehicles over the track before t0 unrecorded */
  ctx.t_rec = opt.t0;
  opt.t0 -= mg_sim_settle_time(m, opt.rate);
  if (m->z.ncomfort > 0 &&
      mg_comfort_run_create(m, opt.rate, (long)((opt.t1 - opt.t0) * opt.rate) + 2, &ctx.comfort, err,
                            sizeof(err)) != MG_OK) {
    fprintf(stderr, "%s: %s\n", o.model, err);
    mg_recorder_close(rec, d, MG_ERR_INPUT, err, &(mgSimStats){0}, 0, err, sizeof(err));
    mg_data_free(d);
    mg_model_free(m);
    return MG_EXIT_INPUT;
  }
  mg_progress_init(&ctx.prog, opt.t1);
  mgSimStats st;
  char msg[1024];
  int status = MG_OK;
  /* scenario start: equilibrium: the static equilibrium on the track at t0 */
  if (m->opt.start_equilibrium) {
    char em[900];
    status = mg_start_equilibrium(m, d, opt.t0, em, sizeof(em));
    if (status != MG_OK) {
      snprintf(msg, sizeof(msg), "start: equilibrium: %s", em);
      memset(&st, 0, sizeof(st));
    }
  }
  if (status == MG_OK) status = mg_simulate(m, d, &opt, on_sample, &ctx, &st, msg, sizeof(msg));
  mg_progress_done(&ctx.prog);
  double wall = mg_cli_now() - w0;
  int rc = status >= 0 ? MG_EXIT_OK : MG_EXIT_RUN;
  char tim[8192];
  char* extra = NULL;
  int nt = mg_timings_json(m, opt.t1, tim, sizeof(tim));
  if (ctx.comfort && mg_comfort_run_evaluate(ctx.comfort, err, sizeof(err)) == MG_OK) {
    size_t cap = 4096 + (size_t)m->z.ncomfort * 2048;
    extra = malloc(cap + sizeof(tim));
    int nc = extra ? mg_comfort_run_json(ctx.comfort, extra, cap) : -1;
    if (nc > 0 && nt > 0) snprintf(extra + nc, sizeof(tim) + 4, ",\n  %s", tim);
    if (nc > 0) mg_recorder_set_extra(rec, extra);
  } else if (nt > 0) {
    mg_recorder_set_extra(rec, tim);
  }
  free(extra);
  mg_comfort_run_free(ctx.comfort);
  if (mg_recorder_close(rec, d, status, msg, &st, wall, err, sizeof(err))) {
    fprintf(stderr, "%s\n", err);
    rc = MG_EXIT_IO;
  }
  if (status < 0)
    fprintf(stderr, "maglev run: %s: %s\n", mg_status_key(status), msg);
  else if (st.cpl_steps > 0) /* partitioned: the coupling steps (seed 000 §4) */
    fprintf(stderr,
            "maglev run: %s (t = %.6g s, %ld coupling steps, %ld iterations, %ld samples, %.3f s "
            "wall) -> %s/\n",
            mg_status_key(status), st.t_end, st.cpl_steps, st.cpl_iters, st.samples, wall, outdir);
  else
    fprintf(stderr, "maglev run: %s (t = %.6g s, %ld steps, %ld samples, %.3f s wall) -> %s/\n",
            mg_status_key(status), st.t_end, st.steps, st.samples, wall, outdir);
  mg_data_free(d);
  mg_model_free(m);
  return rc;
}
