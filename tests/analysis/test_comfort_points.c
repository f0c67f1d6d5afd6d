/* Comfort points of a model run (tests/data/models/comfort_points.yaml): a
 * rigid frame on two springs at +-a, heave and pitch decoupled, undamped.
 * (a) the channels floor.ax, .az against the closed-form free vibration
 *     z = z0 cos(w_z t), theta = p0 cos(w_p t): a_z(P) = z'' - x_P theta'',
 *     a_x(P) = z_P theta'' (small rotations);
 * (b) the indices of the point at the CG (a pure sinusoid A cos(w_z t),
 *     A = w_z^2 z0, f_z = 46/35 Hz so the evaluated 35 s hold 46 periods)
 *     against closed forms: r.m.s. A/sqrt 2, peak A, moving r.m.s. over tau
 *     A sqrt(1/2 + |sin(w tau)|/(2 w tau)), a_w = |Wk(f)| A/sqrt 2, MTVV
 *     likewise with tau = 1 s, VDV = |Wk| A (3T/8)^(1/4), Sperling's Wz from
 *     the harmonic formula 0.896 (a^3 F(f)/f)^(1/10) (spectral form) and
 *     (100 |B(f)| A)^0.3 (filter form), N_MV = 6 |Wb(f)| A/sqrt 2;
 * (c) a comfort point with a body's name is refused at compile time. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/comfort.h"
#include "maglev/comfort_run.h"
#include "maglev/model.h"
#include "maglev/sim.h"
#include "maglev/spec.h"
#include "maglev/status.h"

#define MODEL MG_SOURCE_DIR "/tests/data/models/comfort_points.yaml"

typedef struct {
  mgComfortRun* run;
  int ax, az;
  double z0, p0, wz, wp, xp, zp;
  double err_az, err_ax, amp_az, amp_ax;
} Ctx;

static int on_sample(const mgModel* m, const mgData* d, void* ctx) {
  Ctx* c = ctx;
  double t = d->t;
  double zdd = -c->wz * c->wz * c->z0 * cos(c->wz * t);
  double pdd = -c->wp * c->wp * c->p0 * cos(c->wp * t);
  double az = zdd - c->xp * pdd, ax = c->zp * pdd;
  c->err_az = fmax(c->err_az, fabs(mg_channel_value(m, d, c->az) - az));
  c->err_ax = fmax(c->err_ax, fabs(mg_channel_value(m, d, c->ax) - ax));
  c->amp_az = fmax(c->amp_az, fabs(az));
  c->amp_ax = fmax(c->amp_ax, fabs(ax));
  return mg_comfort_run_sample(m, d, c->run);
}

static double param(const mgModel* m, const char* name) {
  int i = mg_name2id(m, MG_OBJ_PARAM, name);
  return i >= 0 ? m->param_value[i] : NAN;
}

/* max over t of the running r.m.s. over tau of cos(w t), relative to 1 */
static double running_rms_max(double w, double tau) {
  return sqrt(0.5 + fabs(sin(w * tau)) / (2 * w * tau));
}

int main(void) {
  char err[1024];
  const char* set[] = {"f_z=46/35"};
  mgModel* m = mg_model_load(MODEL, 1, set, err, sizeof(err));
  if (!check_true("model loads", m != NULL)) {
    printf("%s\n", err);
    return mg_check_done();
  }
  check_int("comfort points", m->z.ncomfort, 2);
  int kf = mg_name2id(m, MG_OBJ_COMFORT, "floor"), kc = mg_name2id(m, MG_OBJ_COMFORT, "centre");
  check_true("comfort points found by name", kf == 0 && kc == 1);
  Ctx c;
  memset(&c, 0, sizeof(c));
  c.ax = mg_channel_find(m, "floor.ax");
  c.az = mg_channel_find(m, "floor.az");
  check_true("channels floor.ax, floor.az exist", c.ax >= 0 && c.az >= 0);
  double mass = param(m, "m"), k = param(m, "k"), a = param(m, "a"), Iy = param(m, "Iy");
  c.z0 = param(m, "z0");
  c.p0 = param(m, "p0");
  c.wz = sqrt(k / mass);
  c.wp = sqrt(k * a * a / Iy);
  c.xp = 2.385;
  c.zp = -0.2;
  mgSimOptions opt;
  mg_sim_options_default(m, &opt);
  long nmax = (long)((opt.t1 - opt.t0) * opt.rate) + 2;
  if (!check_status("comfort run created",
                    mg_comfort_run_create(m, opt.rate, nmax, &c.run, err, sizeof(err)), MG_OK)) {
    printf("%s\n", err);
    mg_model_free(m);
    return mg_check_done();
  }
  mgData* d = mg_data_create(m);
  mgSimStats st;
  int rc = mg_simulate(m, d, &opt, on_sample, &c, &st, err, sizeof(err));
  check_status("run", rc, MG_OK);

  /* (a) kinematics of a body-fixed point */
  check_abs("floor.az vs closed form (max error / amplitude)", c.err_az / c.amp_az, 0, 1e-5);
  check_abs("floor.ax vs closed form (max error / amplitude)", c.err_ax / c.amp_ax, 0, 1e-5);

  /* (b) indices of a sinusoid */
  check_status("evaluate", mg_comfort_run_evaluate(c.run, err, sizeof(err)), MG_OK);
  double f = c.wz / (2 * M_PI), A = c.wz * c.wz * c.z0, T = opt.t1 - m->opt.comfort_settle;
  double wk = mgu_comfort_weight_mag(MG_COMFORT_WK, f), wb = mgu_comfort_weight_mag(MG_COMFORT_WB, f);
  printf("f = %.6f Hz, A = %.6g m/s^2, T = %g s, |Wk| = %.6f, |Wb| = %.6f\n", f, A, T, wk, wb);
  double v;
  v = mg_comfort_run_value(c.run, kc, MG_CI_RMS_Z);
  check_rel("rms_z = A/sqrt(2)", v, A / sqrt(2), 1e-3);
  v = mg_comfort_run_value(c.run, kc, MG_CI_PEAK_Z);
  check_rel("peak_z = A", v, A, 1e-4);
  v = mg_comfort_run_value(c.run, kc, MG_CI_RMSW_Z);
  check_rel("rmsw_z (window 2 s) = A sqrt(1/2 + |sin w tau|/(2 w tau))", v,
            A * running_rms_max(c.wz, m->opt.comfort_window), 1e-3);
  v = mg_comfort_run_value(c.run, kc, MG_CI_AW_Z);
  check_rel("aw_z = |Wk(f)| A/sqrt(2)", v, wk * A / sqrt(2), 5e-3);
  v = mg_comfort_run_value(c.run, kc, MG_CI_MTVV_Z);
  check_rel("mtvv_z (tau 1 s) = |Wk| A sqrt(1/2 + |sin w|/(2 w))", v, wk * A * running_rms_max(c.wz, 1),
            5e-3);
  v = mg_comfort_run_value(c.run, kc, MG_CI_VDV_Z);
  check_rel("vdv_z = |Wk| A (3T/8)^(1/4)", v, wk * A * pow(3 * T / 8, 0.25), 5e-3);
  double wz_ref = mgu_comfort_sperling_wz1(MG_COMFORT_SPERLING_V, f, A);
  v = mg_comfort_run_value(c.run, kc, MG_CI_WZ_Z);
  double bv = mgu_comfort_weight_mag(MG_COMFORT_SPERLING_V, f);
  check_rel("wz_z (filter form) = (sqrt(2) 100 |B(f)| A/sqrt(2))^0.3", v,
            mgu_comfort_sperling_from_rms(bv * A / sqrt(2)), 5e-3);
  check_rel("wz_z (filter form) vs 0.896 (a^3 F(f)/f)^0.1 (fit of B to F, docs/comfort.md)", v, wz_ref,
            3e-2);
  v = mg_comfort_run_value(c.run, kc, MG_CI_WZS_Z);
  check_rel("wz_spectral_z = 0.896 (a^3 F(f)/f)^0.1", v, wz_ref, 5e-3);
  v = mg_comfort_run_value(c.run, kc, MG_CI_NMV);
  check_rel("nmv = 6 |Wb(f)| A/sqrt(2)", v, 6 * wb * A / sqrt(2), 5e-3);
  v = mg_comfort_run_value(c.run, kc, MG_CI_AV);
  check_rel("av = aw_z (no x, y motion at the CG)", v, wk * A / sqrt(2), 5e-3);
  check_abs("aw_y = 0 at the CG", mg_comfort_run_value(c.run, kc, MG_CI_AW_Y), 0, 1e-15);
  check_rel("duration = T", mg_comfort_run_value(c.run, kc, MG_CI_DURATION), T, 1e-3);
  char js[8192];
  int n = mg_comfort_run_json(c.run, js, sizeof(js));
  check_true("JSON names both points and the indices",
             n > 0 && strstr(js, "\"floor\": {\"body\": \"frame\"") && strstr(js, "\"nmv\": ") &&
                 strstr(js, "\"centre\""));
  check_int("JSON into a short buffer", mg_comfort_run_json(c.run, js, 40), -1);
  check_true("index names round-trip",
             mg_comfort_index_find("wz_spectral_z") == MG_CI_WZS_Z &&
                 mg_comfort_index_find(mg_comfort_index_name(MG_CI_NMV)) == MG_CI_NMV &&
                 mg_comfort_index_find("wz") == -1);
  mg_comfort_run_free(c.run);
  mg_data_free(d);

  /* a rate too low for the weightings: the run goes on without them */
  mgComfortRun* r2 = NULL;
  check_status("rate 20 Hz accepted", mg_comfort_run_create(m, 20, 200, &r2, err, sizeof(err)), MG_OK);
  if (r2) {
    mgData* d2 = mg_data_create(m);
    for (int i = 0; i < 200; i++) { /* 10 s: 5 s after the settle */
      d2->t = i / 20.0;
      mg_eval(m, d2, d2->t, d2->x, d2->xdot);
      mg_comfort_run_sample(m, d2, r2);
    }
    mg_comfort_run_evaluate(r2, err, sizeof(err));
    check_true("20 Hz: weighted index aw_z NaN, unweighted peak_z finite",
               isnan(mg_comfort_run_value(r2, kc, MG_CI_AW_Z)) &&
                   isfinite(mg_comfort_run_value(r2, kc, MG_CI_PEAK_Z)));
    char js2[8192];
    check_true("20 Hz: the JSON has a note", mg_comfort_run_json(r2, js2, sizeof(js2)) > 0 &&
                                                 strstr(js2, "\"note\": \"output rate 20 Hz") != NULL);
    mg_data_free(d2);
    mg_comfort_run_free(r2);
  }
  check_status("rate 0 refused", mg_comfort_run_create(m, 0, 100, &r2, err, sizeof(err)), MG_ERR_INPUT);
  mg_model_free(m);

  /* (c) a comfort point named like a body */
  mgSpec* s = mg_spec_load(MODEL, 0, NULL, err, sizeof(err));
  if (check_true("spec loads", s != NULL)) {
    snprintf(s->comfort[0].name, MG_NAME_MAX, "frame");
    mgModel* m2 = mg_compile(s, err, sizeof(err));
    check_true("comfort point named like a body refused", m2 == NULL &&
                                                              strstr(err, "has the name of a body"));
    printf("  (%s)\n", err);
    mg_model_free(m2);
    mg_spec_free(s);
  }
  return mg_check_done();
}
