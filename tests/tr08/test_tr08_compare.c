/* The seed-003 comparison as a test (docs/tr08-validation.md §5): the TR08
 * at 300 km/h with coarse and fine magnets under MPC, and the PID baseline,
 * over T seconds (argument; default 4 s, the short form CI runs; the
 * `long` label runs 62 s, the paper's run: -DMAGLEV_LONG_TESTS=ON,
 * ctest -L long). Checks: every run completes T (no gap leaves [0, 2 S0]);
 * over t >= 1.5 s (the whole train on the girders) the fine-coarse
 * differences are below the paper's: chassis z_LC < 0.43 mm and < 2.1 % of
 * its largest amplitude, car bodies z_CB < 0.24 mm and < 1.5 %, the
 * midspan deflection w_mid of ring span 0 while it carries the train
 * < 0.07 mm and < 1.2 % of the static deflection under the vehicle (5.8 mm,
 * docs/tr08-parameters.md §7); and the bow magnets' group currents stay
 * within 0.5..1.5 I_nom in every run (the two faults of the first pass,
 * docs/tr08-validation.md §6: the unbalanced suspension ran the rear group
 * at 1.4-1.9 I_nom, the three integrators drove the PID's middle group to
 * 2.6 A by 3.5 s). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/maglev.h"

#define RATE 250.0
#define T0 1.5
#define V (300 / 3.6)
#define LEAD 100.0
#define SPAN 24.768
#define NRING 6
#define X_FRONT (23 * 3.096 + 0.258 + 1.2304) /* foremost coarse force (mg22.3), vehicle frame */
enum { NCH = 7 };
static const char* const chans[NCH] = {"ch0.z", "ch5.z", "ch8.z", "cb0.z", "cb1.z", "cb2.z",
                                       "gw.mid0.z"};

enum { NBOW = 6 };
static const char* const bowch[NBOW] = {"mg0.I1", "mg0.I2", "mg0.I3", "mg22.I1", "mg22.I2", "mg22.I3"};

typedef struct {
  int n, cap, k[NCH], kb[NBOW];
  double* v; /* (cap x NCH) */
  double gmin, gmax, imin, imax; /* gaps (m), bow-magnet currents / I_nom */
} Rec;

static int rec_fn(const mgModel* m, const mgData* d, void* ctx) {
  Rec* r = ctx;
  if (r->n < r->cap) {
    for (int i = 0; i < NCH; i++) r->v[(size_t)r->n * NCH + i] = mg_channel_value(m, d, r->k[i]);
    r->n++;
  }
  for (int p = 0; p < m->z.nmagpt; p++) {
    r->gmin = fmin(r->gmin, d->kin[p].gap);
    r->gmax = fmax(r->gmax, d->kin[p].gap);
  }
  for (int i = 0; i < NBOW; i++) {
    double in = m->mag_unit[mg_name2id(m, MG_OBJ_MAGNET, i < 3 ? "mg0" : "mg22")].i_nom;
    double x = mg_channel_value(m, d, r->kb[i]) / in;
    r->imin = fmin(r->imin, x);
    r->imax = fmax(r->imax, x);
  }
  return 0;
}

static int run(const char* file, double t1, Rec* r) {
  char path[512], err[512];
  snprintf(path, sizeof path, "%s/models/tr08/%s", MG_SOURCE_DIR, file);
  mgSpec* s = mg_spec_load(path, 0, NULL, err, sizeof err);
  mgModel* m = s ? mg_compile(s, err, sizeof err) : NULL;
  if (!m) {
    printf("  %s\n", err);
    mg_spec_free(s);
    return -1;
  }
  r->n = 0;
  r->gmin = r->imin = INFINITY, r->gmax = r->imax = -INFINITY;
  for (int i = 0; i < NCH; i++) r->k[i] = mg_channel_find(m, chans[i]);
  for (int i = 0; i < NBOW; i++) r->kb[i] = mg_channel_find(m, bowch[i]);
  mgData* d = mg_data_create(m);
  mgSimOptions o;
  mg_sim_options_default(m, &o);
  o.t1 = t1;
  o.rate = RATE;
  mgSimStats st;
  int rc = mg_simulate(m, d, &o, rec_fn, r, &st, err, sizeof err);
  if (rc) printf("  %s\n", err);
  printf("  %s: %.3f s simulated, gaps %.3f .. %.3f mm, bow-magnet currents %.3f .. %.3f I_nom\n",
         file, st.t_end, 1e3 * r->gmin, 1e3 * r->gmax, r->imin, r->imax);
  mg_data_free(d);
  mg_model_free(m);
  mg_spec_free(s);
  return rc;
}

int main(int argc, char** argv) {
  double T = argc > 1 ? atof(argv[1]) : 4.0;
  int cap = (int)(T * RATE) + 2;
  Rec r[3];
  const char* files[3] = {"tr08_coarse_mpc.yaml", "tr08_fine_mpc.yaml", "tr08_coarse_pid.yaml"};
  char w[200];
  int ok = 1;
  for (int k = 0; k < 3; k++) {
    r[k].cap = cap;
    r[k].v = calloc((size_t)cap * NCH, sizeof(double));
    int rc = r[k].v ? run(files[k], T, &r[k]) : -1;
    snprintf(w, sizeof w, "%s: %g s without levitation loss", files[k], T);
    ok &= check_true(w, rc == 0 && r[k].n == cap - 1);
    snprintf(w, sizeof w, "%s: bow-magnet group currents within 0.5 .. 1.5 I_nom", files[k]);
    check_true(w, rc == 0 && r[k].imin > 0.5 && r[k].imax < 1.5);
  }
  if (ok) {
    const Rec *c = &r[0], *f = &r[1];
    int k0 = (int)(T0 * RATE);
    for (int i = 0; i < NCH; i++) {
      double dmax = 0, amp = 0;
      for (int k = k0; k < c->n; k++) {
        double t = k / RATE;
        if (i == NCH - 1) { /* w_mid: ring span 0 while it carries the train */
          double xf = V * t + X_FRONT - LEAD, xr = fmod(xf, NRING * SPAN);
          if (!(xf > 0 && xr < SPAN + X_FRONT - 2.2)) continue;
        }
        double a = c->v[(size_t)k * NCH + i], b = f->v[(size_t)k * NCH + i];
        dmax = fmax(dmax, fabs(a - b));
        amp = fmax(amp, fabs(a));
      }
      int cb = i >= 3 && i < 6, wm = i == NCH - 1;
      double babs = wm ? 0.07e-3 : cb ? 0.24e-3 : 0.43e-3, brel = wm ? 0.012 : cb ? 0.015 : 0.021;
      double ref = wm ? 5.8e-3 : amp; /* w_mid: of the static deflection */
      snprintf(w, sizeof w, "%s: max |fine - coarse| (m), seed 003: < %g mm", chans[i],
               1e3 * babs);
      check_abs(w, dmax, 0, babs);
      snprintf(w, sizeof w, "%s: max |fine - coarse| / %s, seed 003: < %g %%", chans[i],
               wm ? "static deflection 5.8 mm" : "max amplitude", 100 * brel);
      check_abs(w, dmax / ref, 0, brel);
    }
  }
  for (int k = 0; k < 3; k++) free(r[k].v);
  return mg_check_done();
}
