/* maglev sweep: one run, in a worker process. The loaded spec (this
 * process's own copy, fork) is edited to the run's values with mg_spec_set
 * and compiled; when a varied parameter shapes the model (a repeat count)
 * the file is loaded again with the values as --set. The run writes
 * DIR/run_<k>/ as `maglev run` does, and hands its status, metrics and
 * message to the parent in DIR/run_<k>/sweep_result.txt. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli_common.h"
#include "commands.h"
#include "maglev/comfort_run.h"
#include "maglev/data.h"
#include "maglev/equilibrium.h"
#include "maglev/recorder.h"
#include "maglev/sim.h"
#include "maglev/status.h"
#include "sweep.h"

typedef struct {
  mgRecorder* rec;
  SwMetricAcc* acc;
  mgComfortRun* comfort; /* the comfort points' meters, NULL: none */
  double t_rec;          /* s, first recorded time (scenario settle_time) */
} RunCtx;

static int on_sample(const mgModel* m, const mgData* d, void* ctx) {
  RunCtx* c = ctx;
  if (d->t < c->t_rec - 1e-9) return 0; /* settle phase: not recorded */
  if (c->comfort) mg_comfort_run_sample(m, d, c->comfort);
  sw_metric_acc_sample(c->acc, m, d);
  return mg_recorder_sample(m, d, c->rec);
}

static void result_path(const Sweep* S, long k, char* path, size_t sz) {
  snprintf(path, sz, "%s/run_%ld/sweep_result.txt", S->outdir, k);
}

/* the run itself; fills r (status, metrics, message), returns the exit code */
static int simulate(const Sweep* S, long k, const char* dir, SwResult* r) {
  char err[SW_MSG_MAX];
  char setbuf[SW_MAX_PARAM][MG_NAME_MAX + 40];
  double w0 = mg_cli_now();
  mgModel* m = NULL;
  if (S->spec) {
    int ok = 1;
    for (int p = 0; p < S->npar && ok; p++)
      ok = mg_spec_set(S->spec, S->par[p].name, sw_grid_value(S, k, p), err, sizeof(err)) == MG_OK;
    if (ok) m = mg_compile(S->spec, err, sizeof(err));
  } else {
    for (int p = 0; p < S->npar; p++) {
      snprintf(setbuf[p], sizeof(setbuf[p]), "%s=%.17g", S->par[p].name, sw_grid_value(S, k, p));
      S->set[S->nset + p] = setbuf[p];
    }
    m = mg_model_load(S->model, S->nset + S->npar, S->set, err, sizeof(err));
  }
  if (!m) {
    r->status = MG_ERR_INPUT;
    snprintf(r->msg, sizeof(r->msg), "%s", err);
    return MG_EXIT_INPUT;
  }
  int rc = MG_EXIT_OK;
  mgSimOptions opt;
  mg_sim_options_default(m, &opt);
  if (S->duration > 0) opt.t1 = S->duration;
  if (S->rate > 0) opt.rate = S->rate;
  mgData* d = mg_data_create(m);
  SwMetricAcc* acc = d ? sw_metric_acc_create(S, opt.rate) : NULL;
  mgRecorder* rec = acc ? mg_recorder_open_format(m, dir, S->formats, err, sizeof(err)) : NULL;
  if (!rec) {
    r->status = acc ? MG_ERR_IO : MG_ERR_MEMORY;
    snprintf(r->msg, sizeof(r->msg), "%s", acc ? err : "out of memory");
    rc = MG_EXIT_IO;
  } else {
    /* channels of this run's model (a varied repeat count changes the
     * indices); S is this worker process's own copy */
    int bad = 0;
    for (int j = 0; j < S->nm; j++) {
      const SwMetric* mt = &S->mt[j];
      ((Sweep*)S)->mt[j].k = mt->type == SW_METRIC_COMFORT ? mg_name2id(m, MG_OBJ_COMFORT, mt->chan)
                                                           : mg_channel_find(m, mt->chan);
      bad |= S->mt[j].k < 0;
    }
    RunCtx ctx = {rec, acc, NULL, opt.t0};
    opt.t0 -= mg_sim_settle_time(m, opt.rate); /* scenario settle_time, unrecorded */
    /* the comfort points' indices: in summary.json as maglev run, and for the metrics */
    if (m->z.ncomfort > 0 && !bad &&
        mg_comfort_run_create(m, opt.rate, (long)((opt.t1 - opt.t0) * opt.rate) + 2, &ctx.comfort,
                              err, sizeof(err)) != MG_OK)
      bad = 2;
    mgSimStats st;
    memset(&st, 0, sizeof(st));
    if (bad) {
      r->status = MG_ERR_INPUT;
      snprintf(r->msg, sizeof(r->msg), "%s",
               bad == 2 ? err : "a --metric channel does not exist in this run's model");
    } else {
      /* scenario start: equilibrium (its message as maglev run words it) */
      r->status = m->opt.start_equilibrium ? mg_start_equilibrium(m, d, opt.t0, err, sizeof(err))
                                           : MG_OK;
      if (r->status != MG_OK) snprintf(r->msg, sizeof(r->msg), "start: equilibrium: %.900s", err);
      if (r->status == MG_OK)
        r->status = mg_simulate(m, d, &opt, on_sample, &ctx, &st, r->msg, sizeof(r->msg));
      sw_metric_acc_finish(acc, r->metric);
    }
    if (ctx.comfort && mg_comfort_run_evaluate(ctx.comfort, err, sizeof(err)) == MG_OK) {
      for (int j = 0; j < S->nm; j++)
        if (S->mt[j].type == SW_METRIC_COMFORT)
          r->metric[j] = mg_comfort_run_value(ctx.comfort, S->mt[j].k, S->mt[j].comfort);
      size_t cap = 4096 + (size_t)m->z.ncomfort * 2048;
      char* js = malloc(cap);
      if (js && mg_comfort_run_json(ctx.comfort, js, cap) > 0) mg_recorder_set_extra(rec, js);
      free(js);
    }
    mg_comfort_run_free(ctx.comfort);
    rc = r->status >= 0 ? MG_EXIT_OK : bad ? MG_EXIT_INPUT : MG_EXIT_RUN;
    if (mg_recorder_close(rec, d, r->status, r->msg, &st, mg_cli_now() - w0, err, sizeof(err))) {
      fprintf(stderr, "maglev sweep: run %ld: %s\n", k, err);
      if (r->status >= 0) {
        r->status = MG_ERR_IO;
        snprintf(r->msg, sizeof(r->msg), "%s", err);
      }
      rc = MG_EXIT_IO;
    }
  }
  sw_metric_acc_free(acc);
  mg_data_free(d);
  mg_model_free(m);
  return rc;
}

int sw_point_run(const Sweep* S, long k) {
  char dir[2048], path[2100];
  snprintf(dir, sizeof(dir), "%s/run_%ld", S->outdir, k);
  result_path(S, k, path, sizeof(path));
  if (mkdir(dir, 0777) && errno != EEXIST) {
    fprintf(stderr, "maglev sweep: run %ld: cannot create %s: %s\n", k, dir, strerror(errno));
    return MG_EXIT_IO;
  }
  remove(path);
  SwResult r;
  memset(&r, 0, sizeof(r));
  for (int j = 0; j < S->nm; j++) r.metric[j] = NAN;
  int rc = simulate(S, k, dir, &r);
  /* one line of metrics, one line of message */
  for (char* p = r.msg; *p; p++)
    if (*p == '\n' || *p == '\r') *p = ' ';
  char tmp[2200];
  snprintf(tmp, sizeof(tmp), "%s.tmp", path);
  FILE* f = fopen(tmp, "w");
  if (!f) {
    fprintf(stderr, "maglev sweep: run %ld: cannot write %s: %s\n", k, tmp, strerror(errno));
    return MG_EXIT_IO;
  }
  fprintf(f, "%d %d\n", r.status, rc);
  for (int j = 0; j < S->nm; j++) fprintf(f, "%s%.17g", j ? " " : "", r.metric[j]);
  fprintf(f, "\n%s\n", r.msg);
  if (fclose(f) || rename(tmp, path)) return MG_EXIT_IO;
  if (r.status < 0 && r.msg[0])
    fprintf(stderr, "maglev sweep: run %ld: %s: %s\n", k, mg_status_key(r.status), r.msg);
  return rc;
}

int sw_point_result(const Sweep* S, long k, SwResult* r) {
  char path[2100];
  result_path(S, k, path, sizeof(path));
  FILE* f = fopen(path, "r");
  if (!f) return -1;
  static char line[SW_MAX_METRIC * 32 + 64];
  int ok = fgets(line, sizeof(line), f) && sscanf(line, "%d %d", &r->status, &r->exit_code) == 2;
  ok = ok && fgets(line, sizeof(line), f) && strchr(line, '\n');
  char* s = line;
  for (int j = 0; ok && j < S->nm; j++) {
    char* e;
    r->metric[j] = strtod(s, &e); /* also reads nan, inf */
    ok = e != s;
    s = e;
  }
  r->msg[0] = 0;
  ok = ok && fgets(r->msg, sizeof(r->msg), f);
  r->msg[strcspn(r->msg, "\n")] = 0;
  fclose(f);
  if (ok) remove(path);
  return ok ? 0 : -1;
}
