/* The library checks every field of mgSimOptions (sim.h) itself, whatever
 * the caller (the trial's `--rate inf` wrote t = 0 rows until the disk was
 * full, `--duration inf` exited 0 with one row): each non-finite, negative
 * or out-of-range value is MG_ERR_INPUT with the field named, before any
 * output sample; the run budget (rows, fixed steps) likewise; a run of the
 * spring-mass model with valid options succeeds; an interrupt flag set
 * before the run ends it with MG_ERR_INTERRUPT after the first sample. */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "maglev/model.h"
#include "maglev/sim.h"
#include "maglev/status.h"

static int nsample;
static int count(const mgModel* m, const mgData* d, void* ctx) {
  (void)m, (void)d, (void)ctx;
  nsample++;
  return 0;
}
static int noop_ckpt(const mgSim* s, void* ctx) {
  (void)s, (void)ctx;
  return 0;
}

/* one bad field: MG_ERR_INPUT from mg_sim_options_check and from a run
 * (no sample reported), the message naming `field` */
static void bad(const mgModel* m, const mgSimOptions* o, const char* what, const char* field) {
  char msg[512], w[700];
  int st = mg_sim_options_check(o, msg, sizeof(msg));
  snprintf(w, sizeof(w), "%s: options check = input_error (%s)", what, msg);
  check_status(w, st, MG_ERR_INPUT);
  snprintf(w, sizeof(w), "%s: message names '%s'", what, field);
  check_true(w, strncmp(msg, field, strlen(field)) == 0);
  mgData* d = mg_data_create(m);
  mgSimStats ss;
  nsample = 0;
  st = mg_simulate(m, d, o, count, NULL, &ss, msg, sizeof(msg));
  snprintf(w, sizeof(w), "%s: the run refuses it before any sample", what);
  check_true(w, st == MG_ERR_INPUT && nsample == 0);
  mg_data_free(d);
}

int main(void) {
  char err[1024], msg[512];
  mgModel* m = mg_model_load(MG_SOURCE_DIR "/models/basic/spring_mass.yaml", 0, NULL, err,
                             sizeof(err));
  if (!m) {
    printf("FAIL load: %s\n", err);
    return 1;
  }
  mgSimOptions def, o;
  mg_sim_options_default(m, &def);
  check_status("the model's defaults pass", mg_sim_options_check(&def, msg, sizeof(msg)), MG_OK);

  const double nonfinite[3] = {NAN, INFINITY, -INFINITY};
  const char* nfname[3] = {"nan", "inf", "-inf"};
  char what[128];
  for (int k = 0; k < 3; k++) {
    o = def, o.t0 = nonfinite[k];
    snprintf(what, sizeof(what), "t0 = %s", nfname[k]), bad(m, &o, what, "t0");
    o = def, o.t1 = nonfinite[k];
    snprintf(what, sizeof(what), "t1 = %s", nfname[k]), bad(m, &o, what, "t0, t1");
    o = def, o.rate = nonfinite[k];
    snprintf(what, sizeof(what), "rate = %s", nfname[k]), bad(m, &o, what, "rate");
    o = def, o.stop_kinetic = nonfinite[k];
    snprintf(what, sizeof(what), "stop_kinetic = %s", nfname[k]), bad(m, &o, what, "stop_kinetic");
    o = def, o.stop_min_time = nonfinite[k];
    snprintf(what, sizeof(what), "stop_min_time = %s", nfname[k]),
        bad(m, &o, what, "stop_min_time");
    o = def, o.checkpoint_every = nonfinite[k], o.checkpoint = noop_ckpt;
    snprintf(what, sizeof(what), "checkpoint_every = %s", nfname[k]),
        bad(m, &o, what, "checkpoint_every");
  }
  o = def, o.t1 = def.t0 - 2.385, bad(m, &o, "t1 < t0", "t0, t1");
  o = def, o.rate = 0, bad(m, &o, "rate = 0", "rate");
  o = def, o.rate = -2385, bad(m, &o, "rate < 0", "rate");
  o = def, o.rate = 2.385e9, bad(m, &o, "rate x duration over MG_LIMIT_ROWS", "rate");
  o = def, o.stop_kinetic = -0.5, bad(m, &o, "stop_kinetic < 0", "stop_kinetic");
  o = def, o.stop_on_gap = 2, bad(m, &o, "stop_on_gap = 2", "stop_on_gap");
  o = def, o.stop_on_gap = -1, bad(m, &o, "stop_on_gap = -1", "stop_on_gap");
  o = def, o.stop_on_touchdown = 3, bad(m, &o, "stop_on_touchdown = 3", "stop_on_touchdown");
  o = def, o.checkpoint_every = -1, o.checkpoint = noop_ckpt;
  bad(m, &o, "checkpoint_every < 0", "checkpoint_every");
  o = def, o.checkpoint_every = 0.25 / def.rate, o.checkpoint = noop_ckpt;
  bad(m, &o, "checkpoint_every shorter than the output interval", "checkpoint_every");
  o = def, o.checkpoint_every = 0.5;
  bad(m, &o, "checkpoint_every without a checkpoint function", "checkpoint_every");
  check_status("no options at all", mg_sim_options_check(NULL, msg, sizeof(msg)), MG_ERR_INPUT);

  /* valid options run: every sample of [0, 0.0485] s at the model's rate */
  o = def, o.t1 = 0.0485;
  mgData* d = mg_data_create(m);
  mgSimStats ss;
  nsample = 0;
  int st = mg_simulate(m, d, &o, count, NULL, &ss, msg, sizeof(msg));
  check_status("a valid run", st, MG_OK);
  check_int("its samples: 0.0485 s x rate + 1", nsample, lround(0.0485 * def.rate) + 1);
  /* an interrupt flag already set: the first sample, then interrupted */
  volatile sig_atomic_t flag = 1;
  o = def, o.interrupt = &flag;
  nsample = 0;
  st = mg_simulate(m, d, &o, count, NULL, &ss, msg, sizeof(msg));
  check_status("interrupt flag set: interrupted", st, MG_ERR_INTERRUPT);
  check_int("interrupted after the initial sample", nsample, 1);
  check_true("the message says so", strstr(msg, "interrupted by a signal") != NULL);
  mg_data_free(d);
  mg_model_free(m);
  return mg_check_done();
}
