/* Conformance of every registered controller type (control.h), each on a
 * magnet model it can drive: parameter table sanity, compile of a test set,
 * state counts and names, finite initial states, the nominal point (the
 * drive holds the nominal current, zero state derivatives), the sign of the
 * gap feedback (a growing gap raises the drive), the uses_accel and
 * has_rate_estimate flags against the behaviour, finite channels, and the
 * type-object lookups. A type registered without a row in `cases` fails. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "magnet/unit_testutil.h"
#include "maglev/control.h"
#include "maglev/magnet.h"

#define MAXKV 16
#define MAXPT 4
#define MAXZ 64

typedef struct {
  const char* key;
  double value;
} kv;

typedef struct {
  const char* ctrl;   /* controller type */
  const char* magnet; /* a magnet model it drives */
  double S0, F0;
  int npoint;
  kv param[MAXKV];    /* magnet and controller values (combined keys) */
} testcase;

static const testcase cases[] = {
    {"pd_ia",
     "single_pole",
     0.0102,
     10791.0,
     1,
     {{"kappa", 0.0113}, {"R", 1.07}, {"Us", 2000}, {"Uv", 820}, {"Uis", 31.7}, {"Ua", 4.1},
      {"Umax", 1000}}},
    {"observer_pd",
     "linear_ems",
     0.0100,
     7787.178,
     2,
     {{"A0", 0.383}, {"N0", 660}, {"R0", 1.6}, {"ka", 240}, {"kv", 1.02e4}, {"kd", 1.98e5},
      {"L1", 280}, {"L2", 4e4}, {"d0", 0.164}}},
    /* TR08 standard magnet (F0 per equivalent full pole, docs/tr08-parameters.md §3) */
    {"mpc", "tr08_coarse", 0.0100, 6658.0, 2, {{"horizon", 7}, {"q_gap", 2.3e8}, {"T_eddy", 0.0213}}},
    {"pid", "tr08_coarse", 0.0100, 6658.0, 2, {{"omega", 43.7}, {"T_eddy", 0.0213}}},
    {"pid_current",
     "em_circuit",
     0.0102,
     10791.0,
     2,
     {{"a", 0.0283}, {"b", 1.17}, {"w1", 0.061}, {"h", 0.097}, {"N", 310}, {"mu_r", 1870},
      {"R", 0.93}, {"kp", 2.17e4}, {"kd", 310}, {"ki", 1.9e3}, {"K_I", 47}, {"Umax", 900}}},
    /* the seed-001 module of models/sc/vehicle.yaml */
    {"preview_lqr",
     "sc_hybrid",
     0.040,
     20092.0,
     2,
     {{"Am", 0.0789}, {"nm", 2}, {"Nsc", 250}, {"Nn", 100}, {"Isc", 99.86}, {"Rc", 0.5},
      {"q_gap", 1.7e6}, {"q_acc", 0.021}, {"q_int", 3.1e3}, {"r_volt", 1.3e-4}, {"preview", 0.012},
      {"period", 1e-3}}},
};
#define NCASE ((int)(sizeof(cases) / sizeof(cases[0])))

static const char* const common_keys[] = {
    "name",    "model",  "body",   "point",  "points",        "point_names", "axis",
    "lateral", "cant",   "S0",     "F0",     "length",        "lateral_shift", "line",
    "enabled", "accel",  "sensor", "repeat", "rail",          "compensate_curve",
    "compensate_gravity", "controller", "type", "gap", NULL};

static void check_table(const mgControllerType* c, const mgMagnetType* mt) {
  char w[256];
  int ok = c->nparam >= 0 && c->nparam <= MG_CTRL_PARAM_MAX && (c->nparam == 0 || c->param);
  for (int k = 0; ok && k < c->nparam; k++) {
    const mgMagnetParam* p = &c->param[k];
    if (!p->key || !p->key[0] || !p->unit || !p->doc || !p->doc[0]) {
      ok = 0;
      printf("  %s: parameter %d lacks key, unit or doc\n", c->name, k);
      continue;
    }
    if (mg_controller_param_index(c, p->key) != k) {
      ok = 0;
      printf("  %s: duplicate key %s\n", c->name, p->key);
    }
    for (int j = 0; common_keys[j]; j++)
      if (!strcmp(p->key, common_keys[j])) {
        ok = 0;
        printf("  %s: key %s clashes with a common magnet key\n", c->name, p->key);
      }
    if (mg_magnet_param_index(mt, p->key) >= 0) {
      ok = 0;
      printf("  %s: key %s clashes with a key of magnet model %s\n", c->name, p->key, mt->name);
    }
    double d = p->def;
    if (!(p->flags & MG_PARAM_REQUIRED) && !isnan(d) &&
        (((p->flags & MG_PARAM_POSITIVE) && !(d > 0)) ||
         ((p->flags & MG_PARAM_NONNEG) && !(d >= 0)))) {
      ok = 0;
      printf("  %s: default of %s = %g violates its flags\n", c->name, p->key, d);
    }
  }
  snprintf(w, sizeof w, "%s: parameter table (unique keys, units, docs, defaults; no clash with "
           "the common keys or %s's)", c->name, mt->name);
  check_true(w, ok);
}

static void nominal(const TSpec* s, mgMagnetKin* kin) {
  for (int i = 0; i < s->npoint; i++) {
    memset(&kin[i], 0, sizeof(kin[i]));
    kin[i].gap = s->S0;
  }
}

/* the controller's drive (coil 0) for the kinematics kin and states z;
 * a sampled type first takes its first sample of these measurements into
 * a fresh discrete memory (as the driver does at t0) */
static double drive(const TSpec* s, const mgMagnetKin* kin, const double* z, double* rate,
                    int* rc) {
  mgMagnetUnit mu;
  mgControllerUnit mc;
  tu_units(s, &mu, &mc);
  double cur[TU_MAXC], u[TU_MAXC];
  static double disc[8192];
  if (mu.type->current) mu.type->current(&mu, z, cur);
  mgControlInput in = {0, mu.npoint, kin, mu.ncoil, cur, NULL, 0, NULL};
  const double* zc = z + tu_nzm(&mu);
  if (mc.type->period && mc.type->period(&mc) > 0) {
    int nd = mc.type->ndisc ? mc.type->ndisc(&mc, &mu) : 0;
    if (nd > 8192) {
      *rc = -99;
      return NAN;
    }
    memset(disc, 0, sizeof disc);
    *rc = mc.type->sample(&mc, &mu, &in, zc, disc);
    if (*rc) return NAN;
    in.disc = disc;
  }
  *rc = mc.type->output(&mc, &mu, &in, zc, u, rate, NULL);
  return u[0];
}

static void check_case(const mgControllerType* c, const testcase* tc) {
  char w[256], msg[256] = "";
  const mgMagnetType* mt = mg_magnet_type_find(tc->magnet);
  snprintf(w, sizeof w, "%s: test magnet model %s exists and takes its drive", c->name, tc->magnet);
  if (!check_true(w, mt && (c->drives & mt->drive))) return;
  check_table(c, mt);
  TSpec s;
  tu_init(&s, mt, c, tc->npoint, tc->S0, tc->F0);
  for (int j = 0; j < MAXKV && tc->param[j].key; j++) {
    int k = tu_p(&s, tc->param[j].key);
    snprintf(w, sizeof w, "%s: test key %s exists", c->name, tc->param[j].key);
    if (!check_true(w, k >= 0)) return;
    s.param[k] = tc->param[j].value;
  }
  int bad = -2;
  snprintf(w, sizeof w, "%s on %s[%d]: compile accepts the test set", c->name, mt->name,
           tc->npoint);
  if (!check_true(w, tu_validate(&s, &bad, msg, sizeof msg) == 0)) {
    printf("  message: %s\n", msg);
    return;
  }
  mgMagnetUnit mu;
  mgControllerUnit mc;
  tu_units(&s, &mu, &mc);
  int nzm = tu_nzm(&mu), nzc = tu_nzc(&mc, &mu), nz = nzm + nzc;
  snprintf(w, sizeof w, "%s: %d controller states (fits the test)", c->name, nzc);
  if (!check_true(w, nzc >= 0 && nz <= MAXZ)) return;
  int named = 1;
  for (int k = 0; k < nzc; k++) {
    const char* n = c->state_name ? c->state_name(&mc, &mu, k) : NULL;
    named &= n && n[0];
  }
  snprintf(w, sizeof w, "%s: every controller state has a name", c->name);
  check_true(w, nzc == 0 || named);
  double z[MAXZ], zd[MAXZ];
  for (int k = 0; k < MAXZ; k++) z[k] = NAN;
  tu_initial(&s, z);
  int fin = 1;
  for (int k = 0; k < nz; k++) fin &= isfinite(z[k]);
  snprintf(w, sizeof w, "%s: init gives finite states", c->name);
  check_true(w, fin);

  /* the nominal point: the drive holds the nominal current */
  mgMagnetKin kin[MAXPT];
  nominal(&s, kin);
  int rc;
  double rate[MAXPT] = {NAN, NAN, NAN, NAN};
  double u0 = drive(&s, kin, z, c->has_rate_estimate ? rate : NULL, &rc);
  double uref = mt->drive == MG_DRIVE_VOLTAGE ? mu.u_nom : 0.0;
  if (c->period && c->period(&mc) > 0) {
    snprintf(w, sizeof w, "%s: sampled: period %.4g s > 0 with sample() and ndisc()", c->name,
             c->period(&mc));
    check_true(w, c->sample && c->ndisc && c->ndisc(&mc, &mu) > 0);
  }
  snprintf(w, sizeof w, "%s: drive at the nominal point (V)", c->name);
  check_abs(w, u0, uref, 1e-9 * (1 + fabs(uref)));
  snprintf(w, sizeof w, "%s: output() returns 0 at the nominal point", c->name);
  check_int(w, rc, 0);
  if (c->has_rate_estimate) {
    int rfin = 1;
    for (int i = 0; i < tc->npoint; i++) rfin &= isfinite(rate[i]) && rate[i] == 0;
    snprintf(w, sizeof w, "%s: has_rate_estimate: zero gap-rate estimates at the nominal point",
             c->name);
    check_true(w, rfin);
  }
  snprintf(w, sizeof w, "%s: unit derivatives at the nominal point return 0", c->name);
  check_int(w, tu_deriv(&s, 0, kin, z, zd), 0);
  double worst = 0;
  for (int k = 0; k < nz; k++) worst = fmax(worst, fabs(zd[k]) / fmax(1, fabs(z[k])));
  snprintf(w, sizeof w, "%s: zero state derivatives at the nominal point", c->name);
  check_abs(w, worst, 0, 1e-9);

  /* gap feedback: a larger gap raises the drive (the magnet pulls harder);
   * observer-based types see the gap through their estimates: let the
   * estimator settle on the new gap first */
  double ds = 1e-3 * s.S0, zp[MAXZ];
  memcpy(zp, z, sizeof(double) * (size_t)nz);
  nominal(&s, kin);
  for (int i = 0; i < tc->npoint; i++) kin[i].gap = s.S0 + ds;
  if (c->has_rate_estimate)
    for (int i = 0; i < tc->npoint; i++) zp[nzm + 2 * i] = ds; /* settled estimate */
  double up = drive(&s, kin, zp, c->has_rate_estimate ? rate : NULL, &rc);
  snprintf(w, sizeof w, "%s: drive rises with the gap (du/dS = %.4g V/m > 0)", c->name,
           (up - u0) / ds);
  check_true(w, up > u0);

  /* uses_accel: the drive depends on the measured acceleration only with the flag */
  nominal(&s, kin);
  for (int i = 0; i < tc->npoint; i++) kin[i].accel = 0.71;
  double ua = drive(&s, kin, z, c->has_rate_estimate ? rate : NULL, &rc);
  snprintf(w, sizeof w, "%s: uses_accel = %d agrees with output()", c->name, c->uses_accel);
  check_true(w, (ua != u0) == (c->uses_accel != 0));

  /* channels */
  if (c->nchannel > 0) {
    int ok = c->channel && c->channels;
    for (int k = 0; ok && k < c->nchannel; k++)
      ok = c->channel[k].suffix && c->channel[k].suffix[0] && c->channel[k].unit;
    snprintf(w, sizeof w, "%s: %d channels named with units", c->name, c->nchannel);
    if (check_true(w, ok)) {
      double out[TU_MAXC];
      for (int k = 0; k < TU_MAXC; k++) out[k] = NAN;
      nominal(&s, kin);
      tu_channels(&s, 0, kin, z, out);
      int cf = 1;
      for (int k = 0; k < tu_nchannel(&s); k++) cf &= isfinite(out[k]);
      snprintf(w, sizeof w, "%s: channels finite at the nominal point", c->name);
      check_true(w, cf);
    }
  }
}

int main(void) {
  int n = mg_controller_type_count();
  check_true("at least one controller type is registered", n >= 1);
  check_true("mg_controller_type_get(-1) and (count) are NULL",
             !mg_controller_type_get(-1) && !mg_controller_type_get(n));
  check_true("mg_controller_type_find(\"no_such\") is NULL", !mg_controller_type_find("no_such"));
  const char* const* names = mg_controller_type_names();
  int nn = 0;
  while (names[nn]) nn++;
  check_int("mg_controller_type_names lists every type", nn, n);
  for (int k = 0; k < n; k++) {
    const mgControllerType* c = mg_controller_type_get(k);
    char w[256];
    snprintf(w, sizeof w, "type %d has a name, doc, output() and a drive", k);
    if (!check_true(w, c && c->name && c->name[0] && c->doc && c->output && c->drives)) continue;
    printf("-- %s: %s\n", c->name, c->doc);
    snprintf(w, sizeof w, "%s: found by name and listed", c->name);
    check_true(w, mg_controller_type_find(c->name) == c && !strcmp(names[k], c->name));
    const testcase* tc = NULL;
    for (int j = 0; j < NCASE; j++)
      if (!strcmp(cases[j].ctrl, c->name)) tc = &cases[j];
    snprintf(w, sizeof w, "%s: has test values in test_controller_conformance.c", c->name);
    if (check_true(w, tc != NULL)) check_case(c, tc);
  }
  /* every magnet type's default controller exists and drives it */
  for (int k = 0; k < mg_magnet_type_count(); k++) {
    const mgMagnetType* t = mg_magnet_type_get(k);
    char w[256];
    const mgControllerType* c = t->controller ? mg_controller_type_find(t->controller) : NULL;
    snprintf(w, sizeof w, "magnet %s: default controller %s exists and can drive it", t->name,
             t->controller ? t->controller : "(none)");
    check_true(w, t->drive == MG_DRIVE_NONE ? t->controller == NULL
                                            : c && (c->drives & t->drive));
  }
  return mg_check_done();
}
