/* maglev run MODEL: time simulation writing DIR/timeseries.csv (or .h5, .mat)
 * and DIR/summary.json; checkpoints and restarts (docs/reliability.md). */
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
      "                        [--format csv|hdf5|mat[,...]] [--checkpoint-every T]\n"
      "                        [--restart CHECKPOINT]\n\n"
      "Simulates MODEL with CVODE and writes DIR/timeseries.csv (a header row naming\n"
      "every channel with its unit, one row per output sample, numbers that read back\n"
      "exactly) and DIR/summary.json (status, message, wall time, solver statistics,\n"
      "min/max/RMS per channel, the files written with their sizes). --format (or the\n"
      "scenario's `format:`) writes timeseries.h5 (HDF5) or timeseries.mat (MATLAB)\n"
      "instead of, or with, the CSV. Default DIR: out/<model name>. The files are\n"
      "written under temporary names and renamed when all are complete, summary.json\n"
      "last; a second run into the same DIR while one runs is refused (exit 5).\n"
      "A failed run still leaves complete rows up to the failure and its status in\n"
      "summary.json; the exit code is then 4. SIGINT or SIGTERM ends the run with\n"
      "status interrupted, its rows so far kept (exit 130 or 143).\n\n"
      "--checkpoint-every T keeps the latest checkpoint of the run in DIR/checkpoint\n"
      "(every T s of simulated time, a whole number of output intervals);\n"
      "--restart DIR/checkpoint continues such a run from it: the rows after the\n"
      "checkpoint's time equal those of the run that wrote it, bit for bit.\n");
}

typedef struct {
  mgRecorder* rec;
  mgComfortRun* comfort; /* NULL: no comfort points */
  mgProgress prog;
  double t_rec;          /* s, first recorded time (after the settle phase) */
  const char* ckpt_path; /* DIR/checkpoint */
  double ckpt_t;         /* s, time of the latest checkpoint written (-1: none) */
  char ckpt_err[1024];
} RunCtx;

static int on_sample(const mgModel* m, const mgData* d, void* ctx) {
  RunCtx* c = ctx;
  mg_progress_update(&c->prog, d->t);
  if (d->t < c->t_rec - 1e-9) return 0; /* settle phase: not recorded */
  if (c->comfort) mg_comfort_run_sample(m, d, c->comfort);
  return mg_recorder_sample(m, d, c->rec);
}

static int on_checkpoint(const mgSim* sim, void* ctx) {
  RunCtx* c = ctx;
  if (mg_sim_checkpoint_write(sim, c->ckpt_path, c->ckpt_err, sizeof(c->ckpt_err))) return -1;
  mgSimStats st;
  mg_sim_stats(sim, &st);
  c->ckpt_t = st.t_end;
  return 0;
}

static const char* const options[] = {"--out",    "--set",  "--duration",         "--rate",
                                      "--format", "--help", "--checkpoint-every", "--restart",
                                      NULL};

int cmd_run(int argc, char** argv) {
  mgCliModelOpts o = {0};
  const char* outdir = NULL;
  const char* restart = NULL;
  double duration = -1, rate = -1, every = 0;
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
    } else if (strcmp(a, "--checkpoint-every") == 0 && i + 1 < argc) {
      if (mg_cli_positive("run", a, argv[++i], &every)) return MG_EXIT_USAGE;
    } else if (strcmp(a, "--restart") == 0 && i + 1 < argc) {
      restart = argv[++i];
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
  char err[1024], msg[1024];
  mgModel* m = mg_model_load(o.model, o.nset, o.set, err, sizeof(err));
  if (!m) {
    fprintf(stderr, "%s\n", err);
    return MG_EXIT_INPUT;
  }
  mgSimOptions opt;
  mg_sim_options_default(m, &opt);
  if (duration > 0) opt.t1 = duration;
  if (rate > 0) opt.rate = rate;
  RunCtx ctx;
  memset(&ctx, 0, sizeof(ctx));
  ctx.ckpt_t = -1;
  char ckpath[1100];
  snprintf(ckpath, sizeof(ckpath), "%s/checkpoint", outdir);
  ctx.ckpt_path = ckpath;
  /* a restart goes on checkpointing as the run that wrote the checkpoint
   * (its stepper is re-created at the same times: the same rows) */
  if (restart && every <= 0) {
    double tc;
    if (mg_sim_checkpoint_info(restart, &tc, &every, msg, sizeof(msg))) {
      fprintf(stderr, "maglev run: --restart: %s\n", msg);
      mg_model_free(m);
      return MG_EXIT_INPUT;
    }
  }
  if (every > 0) {
    opt.checkpoint_every = every;
    opt.checkpoint = on_checkpoint;
    opt.checkpoint_ctx = &ctx;
  }
  mg_cli_catch_signals();
  opt.interrupt = &mg_cli_signal;
  /* the options are the library's to check (before any output is made) */
  if (mg_sim_check(m, &opt, msg, sizeof(msg))) {
    fprintf(stderr, "maglev run: %s\n", msg);
    mg_model_free(m);
    return MG_EXIT_USAGE;
  }
  mgData* d = mg_data_create(m);
  if (!d) {
    fprintf(stderr, "maglev run: out of memory\n");
    mg_model_free(m);
    return MG_EXIT_IO;
  }
  mgSimStats st;
  memset(&st, 0, sizeof(st));
  mgSim* sim = NULL;
  int status = MG_OK;
  double t_restart = 0;
  if (restart) {
    /* before the outputs are opened: a checkpoint of another model, or a
     * damaged one, leaves DIR as it is (the restart reports no sample) */
    status = mg_sim_restart(m, d, &opt, restart, on_sample, &ctx, &sim, msg, sizeof(msg));
    if (status) {
      fprintf(stderr, "maglev run: --restart: %s\n", msg);
      mg_data_free(d);
      mg_model_free(m);
      return MG_EXIT_INPUT; /* the checkpoint is an input */
    }
    mg_sim_stats(sim, &st);
    t_restart = st.t_end;
  }
  mgRecorder* rec = mg_recorder_open_format(m, outdir, formats, err, sizeof(err));
  if (!rec) {
    fprintf(stderr, "%s\n", err);
    mg_sim_free(sim);
    mg_data_free(d);
    mg_model_free(m);
    return MG_EXIT_IO;
  }
  ctx.rec = rec;
  /* scenario settle_time: run the vehicles over the track before t0 unrecorded */
  ctx.t_rec = opt.t0;
  opt.t0 -= mg_sim_settle_time(m, opt.rate);
  if (m->z.ncomfort > 0 &&
      mg_comfort_run_create(m, opt.rate, (long)((opt.t1 - opt.t0) * opt.rate) + 2, &ctx.comfort, err,
                            sizeof(err)) != MG_OK) {
    fprintf(stderr, "%s: %s\n", o.model, err);
    mg_recorder_close(rec, d, MG_ERR_INPUT, err, &(mgSimStats){0}, 0, err, sizeof(err));
    mg_sim_free(sim);
    mg_data_free(d);
    mg_model_free(m);
    return MG_EXIT_INPUT;
  }
  mg_progress_init(&ctx.prog, opt.t1);
  if (!restart) {
    /* scenario start: equilibrium: the static equilibrium on the track at t0 */
    if (m->opt.start_equilibrium) {
      char em[900];
      status = mg_start_equilibrium(m, d, opt.t0, em, sizeof(em));
      if (status != MG_OK) snprintf(msg, sizeof(msg), "start: equilibrium: %s", em);
    }
    if (status == MG_OK) status = mg_sim_create(m, d, &opt, on_sample, &ctx, &sim, msg, sizeof(msg));
  }
  if (status == MG_OK) status = mg_sim_advance(sim, opt.t1, msg, sizeof(msg));
  if (sim) mg_sim_stats(sim, &st);
  mg_sim_free(sim);
  mg_progress_done(&ctx.prog);
  double wall = mg_cli_now() - w0;
  if (status == MG_ERR_IO && ctx.ckpt_err[0]) snprintf(msg, sizeof(msg), "%s", ctx.ckpt_err);
  int rc = status >= 0                                  ? MG_EXIT_OK
           : status == MG_ERR_INTERRUPT && mg_cli_signal ? 128 + (int)mg_cli_signal
           : status == MG_ERR_IO                         ? MG_EXIT_IO
                                                         : MG_EXIT_RUN;
  /* summary.json extras: comfort indices, timings, checkpoint, restart */
  size_t cap = 4096 + (size_t)m->z.ncomfort * 2048 + 9000;
  char* extra = malloc(cap);
  char tim[8192];
  size_t o2 = 0;
  if (extra) {
    extra[0] = 0;
    if (ctx.comfort && mg_comfort_run_evaluate(ctx.comfort, err, sizeof(err)) == MG_OK) {
      int nc = mg_comfort_run_json(ctx.comfort, extra, cap - 9000);
      o2 = nc > 0 ? (size_t)nc : 0;
      extra[o2] = 0;
    }
    if (mg_timings_json(m, opt.t1, tim, sizeof(tim)) > 0)
      o2 += (size_t)snprintf(extra + o2, cap - o2, "%s%s", o2 ? ",\n  " : "", tim);
    if (every > 0 && o2 < cap)
      o2 += (size_t)snprintf(extra + o2, cap - o2,
                             "%s\"checkpoint\": {\"file\": \"checkpoint\", \"every_s\": %.17g, "
                             "\"t\": %.17g}",
                             o2 ? ", " : "", every, ctx.ckpt_t);
    if (restart && o2 < cap)
      snprintf(extra + o2, cap - o2, "%s\"restart\": {\"t\": %.17g}", o2 ? ", " : "", t_restart);
    if (extra[0]) mg_recorder_set_extra(rec, extra); /* copied */
  }
  free(extra);
  mg_comfort_run_free(ctx.comfort);
  if (mg_recorder_close(rec, d, status, msg, &st, wall, err, sizeof(err))) {
    /* nothing was renamed into place: the directory keeps what it had */
    fprintf(stderr, "%s\n", err);
    if (status < 0 && (status != MG_ERR_INTERRUPT || mg_cli_signal)) /* not the write failure itself */
      fprintf(stderr, "maglev run: %s: %s\n", mg_status_key(status), msg);
    fprintf(stderr, "maglev run: io_error: the outputs could not be written (%s unchanged)\n",
            outdir);
    mg_data_free(d);
    mg_model_free(m);
    return MG_EXIT_IO;
  }
  if (every <= 0) remove(ckpath); /* an earlier run's checkpoint is not this run's */
  if (status < 0)
    fprintf(stderr, "maglev run: %s: %s (rows up to t = %.6g s kept in %s/)\n",
            mg_status_key(status), msg, st.t_end, outdir);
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
