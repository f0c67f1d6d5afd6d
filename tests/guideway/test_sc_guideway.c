/* The seed-001 vehicle over simply supported spans (models/sc/guideway.yaml,
 * seed 001 §2.3, eqs 26-38):
 * (a) monolithic and partitioned coupling give the same gap and mid-span
 *     deflection histories;
 * (b) the module loads distributed over l_m converge to point loads as
 *     l_m -> 0 (the difference falls with l_m^2: the modal load of a
 *     uniform load is the point load times sinc(j pi l_m / (2 L_s))). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/model.h"
#include "maglev/sim.h"
#include "maglev/status.h"

#define MODEL MG_SOURCE_DIR "/models/sc/guideway.yaml"
#define NCH 2

typedef struct {
  int n, cap, ch[NCH];
  double* v; /* (cap x NCH) */
} Trace;

static int record(const mgModel* m, const mgData* d, void* ctx) {
  Trace* tr = ctx;
  if (tr->n == tr->cap) return 1;
  for (int k = 0; k < NCH; k++) tr->v[tr->n * NCH + k] = mg_channel_value(m, d, tr->ch[k]);
  tr->n++;
  return 0;
}

/* run with the coupling and the module length len (< 0: as in the file) */
static int run(int coupling, double len, Trace* tr) {
  char err[1024];
  mgSpec* s = mg_spec_load(MODEL, 0, NULL, err, sizeof(err));
  if (!s) {
    printf("%s\n", err);
    return -1;
  }
  s->solver.coupling = coupling;
  s->solver.dt = 5e-4;
  s->solver.coupling_tol = 1e-10;
  if (len >= 0)
    for (int u = 0; u < s->nmag; u++) s->mag[u].length = len;
  mgModel* m = mg_compile(s, err, sizeof(err));
  mg_spec_free(s);
  if (!m) {
    printf("%s\n", err);
    return -1;
  }
  mgData* d = mg_data_create(m);
  tr->ch[0] = mg_channel_find(m, "mod1_1.gap");
  tr->ch[1] = mg_channel_find(m, "gw.mid2.z");
  mgSimOptions o;
  mg_sim_options_default(m, &o);
  tr->cap = (int)((o.t1 - o.t0) * o.rate) + 10;
  tr->n = 0;
  tr->v = malloc((size_t)tr->cap * NCH * sizeof(double));
  mgSimStats st;
  char msg[512];
  int r = mg_simulate(m, d, &o, record, tr, &st, msg, sizeof(msg));
  if (r) printf("%s\n", msg);
  mg_data_free(d);
  mg_model_free(m);
  return r;
}

/* max |a - b| of channel k over the common samples / the excursion of b */
static double diff(const Trace* a, const Trace* b, int k, double ref) {
  int n = a->n < b->n ? a->n : b->n;
  double e = 0, lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < n; i++) {
    double vb = b->v[i * NCH + k];
    e = fmax(e, fabs(a->v[i * NCH + k] - vb));
    lo = fmin(lo, vb - ref);
    hi = fmax(hi, vb - ref);
  }
  return e / fmax(fabs(lo), fabs(hi));
}

int main(void) {
  Trace mono, part;
  check_status("monolithic run", run(MG_COUPLING_MONOLITHIC, -1, &mono), MG_OK);
  check_status("partitioned run", run(MG_COUPLING_PARTITIONED, -1, &part), MG_OK);
  check_int("same number of samples", part.n, mono.n);
  /* partitioned: Newmark at dt = 0.5 ms against CVODE at rtol 1e-7 */
  check_abs("gap mod1_1: partitioned vs monolithic / excursion", diff(&part, &mono, 0, 0.040), 0,
            1e-3);
  check_abs("mid-span deflection: partitioned vs monolithic / peak", diff(&part, &mono, 1, 0), 0,
            1e-3);

  /* (b) l_m, l_m/2, l_m/4 against the point loads */
  Trace pt, tl[3];
  check_status("point-load run", run(MG_COUPLING_MONOLITHIC, 0.0, &pt), MG_OK);
  double e[3];
  for (int k = 0; k < 3; k++) {
    check_status("distributed-load run", run(MG_COUPLING_MONOLITHIC, 2.4 / (1 << k), &tl[k]),
                 MG_OK);
    e[k] = diff(&tl[k], &pt, 1, 0);
    printf("info: l_m = %.2f m: mid-span deflection vs point loads, max diff / peak = %.4g\n",
           2.4 / (1 << k), e[k]);
  }
  check_abs("l_m/4: distributed vs point loads / peak", e[2], 0, 1e-3);
  check_rel("convergence ratio e(l_m/2)/e(l_m/4) (second order: 4)", e[1] / e[2], 4.0, 0.15);
  free(mono.v);
  free(part.v);
  free(pt.v);
  for (int k = 0; k < 3; k++) free(tl[k].v);
  return mg_check_done();
}
