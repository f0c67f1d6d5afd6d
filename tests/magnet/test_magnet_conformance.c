/* Conformance of every registered magnet model (type objects, magnet.h),
 * each with its default controller (control.h; the controllers' own
 * conformance is tests/control/test_controller_conformance.c): parameter
 * table sanity, state counts and names, finite initial states, equilibrium
 * at the nominal point (fa = F0, zero state derivatives), the sign of the
 * gap stiffness, closed-gap handling, validation errors and channels. A
 * model registered without a row in `cases` below fails. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "maglev/magnet.h"
#include "magnet/unit_testutil.h"

#define MAXKV 16
#define MAXPT 17
#define MAXZ 64

typedef struct {
  const char* key;
  double value;
} kv;

typedef struct {
  const char* name;
  double S0, F0;  /* nominal gap (m) and force (N) */
  int dfds_sign;  /* expected sign of dfa/dS at fixed states: -1 attractive, +1 spring */
  int gap_closed; /* 1: force() must return > 0 for gap <= 0 */
  int rejects_f0; /* 1: validate() must reject F0 < 0 */
  kv param[MAXKV];
} testcase;

/* plausible parameter sets (SI) per model; unlisted keys take the defaults */
static const testcase cases[] = {
    {"spring_damper", 0.0102, 10791.0, +1, 0, 0, {{"kp", 2.385e5}, {"cp", 1.735e3}}},
    {"single_pole",
     0.0102,
     10791.0,
     -1,
     1,
     1,
     {{"kappa", 0.0113},
      {"R", 1.07},
      {"Us", 2000},
      {"Uv", 820},
      {"Uis", 31.7},
      {"Ua", 4.1},
      {"Umax", 1000}}},
    {"u_shaped_a",
     0.0081,
     9563.0,
     -1,
     1,
     1,
     {{"kappa", 0.0113},
      {"R", 1.07},
      {"Us", 2000},
      {"Uv", 820},
      {"Ua", 4.1},
      {"Umax", 1000},
      {"lambda", 0.3}}},
    {"u_shaped_b",
     0.0081,
     9563.0,
     -1,
     1,
     1,
     {{"kappa", 0.0113},
      {"R", 1.07},
      {"Us", 2000},
      {"Uv", 820},
      {"Ua", 4.1},
      {"Umax", 1000},
      {"lambda", 0.37}}},
    {"linear_ems",
     0.0100,
     7787.178,
     -1,
     1,
     1,
     {{"A0", 0.383},
      {"N0", 660},
      {"R0", 1.6},
      {"ka", 240},
      {"kv", 1.02e4},
      {"kd", 1.98e5},
      {"L1", 280},
      {"L2", 4e4},
      {"d0", 0.164}}},
    {"sc_hybrid",
     0.0253,
     41370.0,
     -1,
     1,
     1,
     {{"Am", 0.0817},
      {"nm", 2},
      {"Nsc", 1210},
      {"Nn", 97},
      {"Rc", 0.43},
      {"Us", 3.1e3},
      {"Uv", 41},
      {"Uis", 12},
      {"Ua", 0.9},
      {"Umax", 400}}},
    /* TR08: F0 is the force per equivalent full pole (both sides),
     * docs/tr08-parameters.md §3: 174.4 t g / 257 poles = 6658 N */
    {"tr08_coarse", 0.0100, 6658.0, -1, 1, 1, {{"T_eddy", 0.0213}, {"turns", 251}}},
    {"tr08_fine", 0.0100, 6658.0, -1, 1, 1, {{"T_eddy", 0.0213}, {"turns", 251}}},
    {"em_circuit",
     0.0102,
     10791.0,
     -1,
     1,
     1,
     {{"a", 0.0283},
      {"b", 1.17},
      {"w1", 0.061},
      {"h", 0.097},
      {"N", 310},
      {"mu_r", 1870},
      {"R", 0.93},
      {"kp", 2.17e4},
      {"kd", 310},
      {"ki", 1.9e3},
      {"K_I", 47},
      {"Umax", 900}}},
};
#define NCASE ((int)(sizeof(cases) / sizeof(cases[0])))

static const testcase* find_case(const char* name) {
  for (int k = 0; k < NCASE; k++)
    if (strcmp(cases[k].name, name) == 0) return &cases[k];
  return NULL;
}

/* fill a unit (magnet + default controller) from the defaults and the
 * case's values; 0 ok */
static int make_spec(const mgMagnetType* t, const testcase* c, int npoint, TSpec* m) {
  tu_init(m, t, NULL, npoint, c->S0, c->F0);
  for (int j = 0; j < MAXKV && c->param[j].key; j++) {
    int k = tu_p(m, c->param[j].key);
    if (k < 0) return -1;
    m->param[k] = c->param[j].value;
  }
  for (int k = 0; k < tu_nparam(m); k++) {
    int found = 0;
    for (int j = 0; j < MAXKV && c->param[j].key; j++)
      if (strcmp(c->param[j].key, tu_param(m, k)->key) == 0) found = 1;
    if ((tu_param(m, k)->flags & MG_PARAM_REQUIRED) && !found) return -2;
  }
  return 0;
}

static void nominal(const TSpec* m, mgMagnetKin* kin) {
  for (int i = 0; i < m->npoint; i++) {
    memset(&kin[i], 0, sizeof(kin[i]));
    kin[i].gap = m->S0;
  }
}

/* the loader's common magnet keys (mirror of src/parse/spec_load_magnets.c):
 * a model key must not shadow one of them */
static const char* const common_keys[] = {
    "name",    "model", "body",   "point",  "points", "point_names",   "axis",
    "lateral", "cant",  "S0",     "F0",     "length", "lateral_shift", "line",
    "enabled", "accel", "sensor", "repeat", "rail",   "compensate_curve",
    "compensate_gravity", "controller", "gap", NULL};

static void check_params(const mgMagnetType* t) {
  char w[256];
  snprintf(w, sizeof w, "%s: nparam %d within 0..%d", t->name, t->nparam, MG_MAGNET_PARAM_MAX);
  check_true(w, t->nparam >= 0 && t->nparam <= MG_MAGNET_PARAM_MAX && (t->nparam == 0 || t->param));
  int ok = 1;
  for (int k = 0; k < t->nparam; k++) {
    const mgMagnetParam* p = &t->param[k];
    if (!p->key || !p->key[0] || !p->unit || !p->doc || !p->doc[0]) {
      ok = 0;
      printf("  %s: parameter %d lacks key, unit or doc\n", t->name, k);
      continue;
    }
    if (mg_magnet_param_index(t, p->key) != k) {
      ok = 0;
      printf("  %s: duplicate key %s\n", t->name, p->key);
    }
    for (int j = 0; common_keys[j]; j++)
      if (strcmp(p->key, common_keys[j]) == 0) {
        ok = 0;
        printf("  %s: key %s clashes with a common magnet key\n", t->name, p->key);
      }
    if (strlen(p->key) >= 16) {
      ok = 0;
      printf("  %s: key %s longer than 15 characters\n", t->name, p->key);
    }
    double d = p->def;
    if (!(p->flags & MG_PARAM_REQUIRED) && !isnan(d) &&
        (((p->flags & MG_PARAM_POSITIVE) && !(d > 0)) ||
         ((p->flags & MG_PARAM_NONNEG) && !(d >= 0)))) {
      ok = 0;
      printf("  %s: default of %s = %g violates its flags\n", t->name, p->key, d);
    }
  }
  snprintf(w, sizeof w,
           "%s: parameter table (keys unique, short, not common keys; units, docs, defaults)",
           t->name);
  check_true(w, ok);
}

static void check_point_count(const mgMagnetType* t, const testcase* c, int np) {
  char w[256];
  TSpec m;
  mgMagnetKin kin[MAXPT];
  double z[MAXZ], z2[MAXZ], zd[MAXZ], fa[MAXPT], fl[MAXPT], fa2[MAXPT], fl2[MAXPT];
  int bad = -2;
  char msg[256] = "";
  if (make_spec(t, c, np, &m)) {
    snprintf(w, sizeof w, "%s: test values match the parameter table", t->name);
    check_true(w, 0);
    return;
  }
  snprintf(w, sizeof w, "%s[%d]: compile accepts the test set (with controller %s)", t->name, np,
           m.ctrl ? m.ctrl->name : "none");
  check_true(w, tu_validate(&m, &bad, msg, sizeof msg) == 0);
  snprintf(w, sizeof w, "%s: the default controller %s exists and drives it", t->name,
           t->controller ? t->controller : "(none)");
  check_true(w, t->drive == MG_DRIVE_NONE ? !t->controller
                                          : m.ctrl && (m.ctrl->drives & t->drive) != 0);
  if (msg[0]) printf("  message: %s\n", msg);

  int nz = tu_nstate(&m);
  snprintf(w, sizeof w, "%s[%d]: nstate = %d >= 0 (and fits the test)", t->name, np, nz);
  if (!check_true(w, nz >= 0 && nz <= MAXZ)) return;
  if (nz > 0) {
    snprintf(w, sizeof w, "%s[%d]: init, deriv and state_name defined", t->name, np);
    if (!check_true(w, t->init && t->deriv && t->state_name)) return;
    int named = 1;
    for (int k = 0; k < nz; k++) {
      const char* s = tu_state_name(&m, k);
      if (!s || !s[0]) named = 0;
    }
    snprintf(w, sizeof w, "%s[%d]: every state has a name", t->name, np);
    check_true(w, named);
  }
  for (int k = 0; k < MAXZ; k++) z[k] = NAN;
  tu_initial(&m, z);
  int finite = 1;
  for (int k = 0; k < nz; k++) finite &= isfinite(z[k]);
  snprintf(w, sizeof w, "%s[%d]: init gives finite states", t->name, np);
  check_true(w, finite);

  /* equilibrium consistency at the nominal point (types with unequal
   * point forces declare them: nominal()) */
  double f0[MAXPT];
  for (int i = 0; i < np; i++) f0[i] = m.F0;
  if (t->nominal) {
    mgMagnetUnit mu0;
    mgControllerUnit mc0;
    tu_units(&m, &mu0, &mc0);
    t->nominal(&mu0, f0);
  }
  nominal(&m, kin);
  snprintf(w, sizeof w, "%s[%d]: force() at nominal returns 0", t->name, np);
  check_true(w, tu_force(&m, 0, kin, z, fa, fl) == 0);
  for (int i = 0; i < np; i++) {
    snprintf(w, sizeof w, "%s[%d]: point %d fa = %s at the nominal point", t->name, np, i,
             t->nominal ? "nominal()" : "F0");
    if (f0[i] == 0)
      check_abs(w, fa[i], 0, 0);
    else
      check_rel(w, fa[i], f0[i], 1e-9);
    snprintf(w, sizeof w, "%s[%d]: point %d fl = 0 at zero shift", t->name, np, i);
    check_abs(w, fl[i], 0, 1e-9 * m.F0);
  }
  if (nz > 0) {
    snprintf(w, sizeof w, "%s[%d]: deriv() at nominal returns 0", t->name, np);
    check_true(w, tu_deriv(&m, 0, kin, z, zd) == 0);
    double worst = 0;
    for (int k = 0; k < nz; k++) worst = fmax(worst, fabs(zd[k]) / fmax(1, fabs(z[k])));
    snprintf(w, sizeof w, "%s[%d]: zero state derivatives at the nominal point", t->name, np);
    check_abs(w, worst, 0, 1e-9);
  }

  /* gap stiffness at fixed states, per point (others stay nominal) */
  if (c->dfds_sign != 0) {
    int sign_ok = 1, independent = 1;
    double ds = 1e-3 * m.S0;
    for (int i = 0; i < np; i++) {
      if (f0[i] == 0) continue; /* a sensor point without force */
      nominal(&m, kin);
      kin[i].gap = m.S0 + ds;
      tu_force(&m, 0, kin, z, fa, fl);
      kin[i].gap = m.S0 - ds;
      tu_force(&m, 0, kin, z, fa2, fl2);
      double d = (fa[i] - fa2[i]) / (2 * ds);
      if (!(isfinite(d) && d * c->dfds_sign > 0)) sign_ok = 0;
      for (int j = 0; j < np; j++)
        if (j != i && fabs(fa[j] - fa2[j]) > 1e-9 * m.F0) independent = 0;
    }
    snprintf(w, sizeof w, "%s[%d]: dfa/dS has sign %+d near S0", t->name, np, c->dfds_sign);
    check_true(w, sign_ok);
    snprintf(w, sizeof w, "%s[%d]: a point's gap changes %s", t->name, np,
             t->coupled_points ? "other points' forces too (coupled_points)"
                               : "only its own force");
    check_true(w, t->coupled_points ? !independent : independent);
  }

  /* finite outputs away from the nominal point */
  {
    nominal(&m, kin);
    for (int i = 0; i < np; i++) {
      kin[i].gap = m.S0 * (1.1 + 0.05 * i);
      kin[i].gapdot = 0.0137;
      kin[i].accel = -0.71;
      kin[i].track_acc = 0.23;
      kin[i].shift = 1.3e-3;
      kin[i].shiftdot = 0.011;
    }
    for (int k = 0; k < nz; k++) z2[k] = z[k] * 1.03 + 1e-5;
    int rc = tu_force(&m, 0, kin, z2, fa, fl);
    int fin = rc == 0;
    for (int i = 0; i < np; i++) fin &= isfinite(fa[i]) && isfinite(fl[i]);
    if (nz > 0) {
      fin &= tu_deriv(&m, 0, kin, z2, zd) == 0;
      for (int k = 0; k < nz; k++) fin &= isfinite(zd[k]);
    }
    snprintf(w, sizeof w, "%s[%d]: finite force and derivatives off the nominal point", t->name,
             np);
    check_true(w, fin);
  }

  /* has_lateral: restoring lateral force at a shift, none without the flag */
  {
    nominal(&m, kin);
    for (int i = 0; i < np; i++) kin[i].shift = 1.3e-3 * (i % 2 ? -1 : 1);
    tu_force(&m, 0, kin, z, fa, fl);
    int none = 1, restoring = 1;
    for (int i = 0; i < np; i++) {
      if (fl[i] != 0) none = 0;
      if (!(fl[i] * kin[i].shift < 0)) restoring = 0;
    }
    snprintf(w, sizeof w, "%s[%d]: has_lateral = %d agrees with fl at a shift (restoring)", t->name,
             np, t->has_lateral);
    check_true(w, t->has_lateral ? restoring : none);
  }

  /* uses_accel: deriv() depends on the measured acceleration only with the flag */
  if (nz > 0) {
    double zd2[MAXZ];
    nominal(&m, kin);
    tu_deriv(&m, 0, kin, z, zd);
    for (int i = 0; i < np; i++) kin[i].accel = 0.71;
    tu_deriv(&m, 0, kin, z, zd2);
    int differs = 0;
    for (int k = 0; k < nz; k++)
      if (zd[k] != zd2[k]) differs = 1;
    /* a sampled controller reads the acceleration in sample(), not here */
    mgMagnetUnit mu1;
    mgControllerUnit mc1;
    tu_units(&m, &mu1, &mc1);
    int sampled = m.ctrl && m.ctrl->period && m.ctrl->period(&mc1) > 0;
    int ua = m.ctrl && m.ctrl->uses_accel && !sampled;
    snprintf(w, sizeof w, "%s[%d]: the controller's uses_accel = %d agrees with deriv()", t->name,
             np, ua);
    check_true(w, differs == ua);
  }

  /* closed gap: recoverable error, no NaN */
  if (c->gap_closed) {
    nominal(&m, kin);
    kin[np - 1].gap = 0;
    snprintf(w, sizeof w, "%s[%d]: force() returns > 0 for a closed gap", t->name, np);
    check_true(w, tu_force(&m, 0, kin, z, fa, fl) > 0);
    if (nz > 0) {
      snprintf(w, sizeof w, "%s[%d]: deriv() returns > 0 for a closed gap", t->name, np);
      check_true(w, tu_deriv(&m, 0, kin, z, zd) > 0);
    }
  }

  /* channels */
  if (t->nchannel > 0) {
    int ok = t->channel && t->channels;
    for (int k = 0; ok && k < t->nchannel; k++)
      ok = t->channel[k].suffix && t->channel[k].suffix[0] && t->channel[k].unit;
    snprintf(w, sizeof w, "%s[%d]: %d channels named with units", t->name, np, t->nchannel);
    if (check_true(w, ok)) {
      double out[64];
      nominal(&m, kin);
      for (int k = 0; k < 64; k++) out[k] = NAN;
      tu_channels(&m, 0, kin, z, out);
      int nch = tu_nchannel(&m);
      int fin = nch <= 64;
      for (int k = 0; fin && k < nch; k++) fin = isfinite(out[k]);
      snprintf(w, sizeof w, "%s[%d]: channels finite at the nominal point", t->name, np);
      check_true(w, fin);
    }
  }

  /* validation errors */
  if (c->rejects_f0) {
    TSpec mb = m;
    mb.F0 = -m.F0;
    msg[0] = 0;
    snprintf(w, sizeof w, "%s[%d]: compile rejects F0 < 0 with a message", t->name, np);
    check_true(w, t->compile && tu_validate(&mb, &bad, msg, sizeof msg) < 0 && msg[0]);
    printf("  message: %s\n", msg);
  }
}

int main(void) {
  int n = mg_magnet_type_count();
  check_true("at least the two reference models are registered", n >= 2);
  check_true("mg_magnet_type_get(-1) and (count) are NULL",
             !mg_magnet_type_get(-1) && !mg_magnet_type_get(n));
  check_true("mg_magnet_type_find(\"no_such\") is NULL", !mg_magnet_type_find("no_such"));
  const char* const* names = mg_magnet_type_names();
  int nn = 0;
  while (names[nn]) nn++;
  check_true("mg_magnet_type_names lists every model", nn == n);

  for (int k = 0; k < n; k++) {
    const mgMagnetType* t = mg_magnet_type_get(k);
    char w[256];
    snprintf(w, sizeof w, "model %d has a name, doc, force()", k);
    if (!check_true(w, t && t->name && t->name[0] && t->doc && t->force)) continue;
    printf("-- %s: %s\n", t->name, t->doc);
    snprintf(w, sizeof w, "%s: found by name and listed", t->name);
    check_true(w, mg_magnet_type_find(t->name) == t && strcmp(names[k], t->name) == 0);
    for (int j = 0; j < k; j++) {
      snprintf(w, sizeof w, "%s: name distinct from model %d", t->name, j);
      if (strcmp(mg_magnet_type_get(j)->name, t->name) == 0) check_true(w, 0);
    }
    snprintf(w, sizeof w, "%s: 1 <= min_points %d <= max_points %d", t->name, t->min_points,
             t->max_points);
    check_true(w, t->min_points >= 1 && t->min_points <= t->max_points);
    check_params(t);
    const testcase* c = find_case(t->name);
    snprintf(w, sizeof w, "%s: has test values in test_magnet_conformance.c", t->name);
    if (!check_true(w, c != NULL)) continue;
    check_point_count(t, c, t->min_points);
    int np2 = t->max_points < 3 ? t->max_points : 3;
    if (np2 > t->min_points && np2 <= MAXPT) check_point_count(t, c, np2);
    /* layouts fixed by the point count (TR08: standard and bow magnets) */
    if (t->nominal && t->max_points > t->min_points && t->max_points > np2 &&
        t->max_points <= MAXPT)
      check_point_count(t, c, t->max_points);
  }
  return mg_check_done();
}
