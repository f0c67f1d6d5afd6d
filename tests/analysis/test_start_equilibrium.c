/* The start in the static equilibrium on the actual (irregular) track
 * (scenario start: equilibrium, mg_start_equilibrium) and the settle phase
 * (scenario settle_time) against a run with a long lead-in
 * (tests/data/models/start_body.yaml): the lead-in run starts 30 s (36 decay
 * times 1/(zeta w) of the slowest mode) earlier at the nominal state, so at
 * the chainage 0 it carries no start transient. Over the first 3 s after
 * the chainage 0:
 *  - the equilibrium start is the static equilibrium there (residual);
 *  - it halves the nominal start's difference to the lead-in run: what is
 *    left is the dynamic response to the track before t0, which no static
 *    state holds (seen at t0 in the gap);
 *  - with settle_time 5 s (6 decay times) and the equilibrium start the
 *    recorded run equals the lead-in run to 1 % of its range (no start
 *    transient). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/equilibrium.h"
#include "maglev/model.h"
#include "maglev/sim.h"
#include "maglev/spec.h"
#include "maglev/status.h"

#define MODEL MG_SOURCE_DIR "/tests/data/models/start_body.yaml"
#define T_LEAD 30.0
#define T_CMP 3.0
#define NS 301 /* samples over T_CMP at 100 Hz */

typedef struct {
  double t0;  /* s, time of chainage 0 */
  int ch[2];  /* frame.z, mag1.gap */
  double y[2][NS];
  int n;
} Rec;

static int record(const mgModel* m, const mgData* d, void* ctx) {
  Rec* r = ctx;
  double tr = d->t - r->t0;
  if (tr < -1e-9 || r->n >= NS) return 0;
  for (int k = 0; k < 2; k++) r->y[k][r->n] = mg_channel_value(m, d, r->ch[k]);
  r->n++;
  return 0;
}

/* run the model with the vehicle at x0 (m) at t = 0, `start` 0 nominal, 1
 * equilibrium, settle phase `settle` s */
static int run(double x0, double t1, int start, double settle, double t0, Rec* r, double* resid) {
  char err[1024];
  mgSpec* s = mg_spec_load(MODEL, 0, NULL, err, sizeof(err));
  if (!s) return printf("%s\n", err), -1;
  s->vehicle[0].x0 = x0;
  s->scenario.duration = t1;
  s->scenario.start_equilibrium = start;
  s->scenario.settle_time = settle;
  mgModel* m = mg_compile(s, err, sizeof(err));
  mg_spec_free(s);
  if (!m) return printf("%s\n", err), -1;
  mgData* d = mg_data_create(m);
  r->t0 = t0;
  r->n = 0;
  r->ch[0] = mg_channel_find(m, "frame.z");
  r->ch[1] = mg_channel_find(m, "mag1.gap");
  mgSimOptions opt;
  mg_sim_options_default(m, &opt);
  opt.t0 -= mg_sim_settle_time(m, opt.rate); /* as maglev run */
  int rc = MG_OK;
  if (m->opt.start_equilibrium) {
    rc = mg_start_equilibrium(m, d, opt.t0, err, sizeof(err));
    if (rc != MG_OK) printf("start: %s\n", err);
    /* the static residual at t0 (the track at rest, zero velocities): |q''| / g */
    double* xs = malloc((size_t)m->z.nx * sizeof(double));
    double* xd = malloc((size_t)m->z.nx * sizeof(double));
    memcpy(xs, d->x, (size_t)m->z.nx * sizeof(double));
    for (int i = 0; i < m->z.ndof; i++) xs[m->z.ndof + i] = 0;
    d->static_guideway = 1;
    mg_forward(m, d, NULL, opt.t0, xs, xd);
    d->static_guideway = 0;
    double res = 0;
    for (int i = 0; i < m->z.ndof; i++) res = fmax(res, fabs(xd[m->z.ndof + i]) / m->opt.gravity);
    *resid = res;
    free(xs);
    free(xd);
  }
  mgSimStats st;
  if (rc == MG_OK) rc = mg_simulate(m, d, &opt, record, r, &st, err, sizeof(err));
  if (rc != MG_OK) printf("run: %s\n", err);
  mg_data_free(d);
  mg_model_free(m);
  return rc;
}

static double maxdiff(const double* a, const double* b, int i0, int n) {
  double e = 0;
  for (int i = i0; i < n; i++) e = fmax(e, fabs(a[i] - b[i]));
  return e;
}

int main(void) {
  static Rec lead, eq, nom, set;
  double v = 23.85, resid = NAN, dummy;
  check_status("lead-in run (30 s before the chainage 0)", run(-v * T_LEAD, T_LEAD + T_CMP, 0, 0, T_LEAD, &lead, &dummy), MG_OK);
  check_status("equilibrium start at the chainage 0", run(0, T_CMP, 1, 0, 0, &eq, &resid), MG_OK);
  check_status("nominal start at the chainage 0", run(0, T_CMP, 0, 0, 0, &nom, &dummy), MG_OK);
  check_status("equilibrium start 5 s before, settle_time 5", run(0, T_CMP, 1, 5, 0, &set, &dummy), MG_OK);
  check_true("301 recorded samples each", lead.n == NS && eq.n == NS && nom.n == NS && set.n == NS);
  check_abs("static equilibrium at t0 (track at rest, q' = 0): max |q''|/g (the start tolerance)", resid, 0, 1e-8);
  /* response size: the lead-in run's frame.z and gap range */
  double amp[2];
  for (int k = 0; k < 2; k++) {
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < NS; i++) lo = fmin(lo, lead.y[k][i]), hi = fmax(hi, lead.y[k][i]);
    amp[k] = hi - lo;
  }
  const char* nm[2] = {"frame.z", "mag1.gap"};
  for (int k = 0; k < 2; k++) {
    double de = maxdiff(eq.y[k], lead.y[k], 0, NS), dn = maxdiff(nom.y[k], lead.y[k], 0, NS);
    char what[160];
    printf("%s: range of the lead-in run %.4g m, max difference: equilibrium start %.4g, nominal start %.4g\n",
           nm[k], amp[k], de, dn);
    snprintf(what, sizeof what, "%s: equilibrium start vs lead-in, relative to the nominal start's difference", nm[k]);
    check_abs(what, de / dn, 0, 0.5);
    snprintf(what, sizeof what, "%s: settle 5 s + equilibrium start vs lead-in (/ range)", nm[k]);
    check_abs(what, maxdiff(set.y[k], lead.y[k], 0, NS) / amp[k], 0, 0.01);
  }
  return mg_check_done();
}
