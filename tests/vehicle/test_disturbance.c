/* Disturbance loads (seed 001 §2.1.3, eqs 12 and 16; tests/data/sc/
 * gust_bodies.yaml): free bodies under a 1 - cosine gust, a ramped step, a
 * table from a CSV file, an inline table, and a yaw-moment gust on a body with
 * exact rotations, against the closed-form velocity and displacement at the
 * end of the run; and the loader's messages for bad disturbances. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/model.h"
#include "maglev/sim.h"
#include "maglev/status.h"

#define DIR MG_SOURCE_DIR "/tests/data/sc/"

static double param(const mgModel* m, const char* name) {
  return m->param_value[mg_name2id(m, MG_OBJ_PARAM, name)];
}

/* y(t1), v(t1) of a unit-acceleration-factor table g (piecewise linear,
 * held outside), by the exact segment integrals */
static void table_motion(int n, const double* t, const double* g, double t1, double* y, double* v) {
  double Y = 0, V = 0, tc = 0;
  /* before the first point: g[0] held from 0 */
  if (t[0] > 0) {
    Y += 0.5 * g[0] * t[0] * t[0];
    V += g[0] * t[0];
    tc = t[0];
  }
  for (int i = 0; i + 1 < n; i++) {
    double h = t[i + 1] - t[i];
    Y += V * h + h * h * (2 * g[i] + g[i + 1]) / 6;
    V += 0.5 * h * (g[i] + g[i + 1]);
    tc = t[i + 1];
  }
  double h = t1 - tc; /* after the last point: g[n-1] held */
  Y += V * h + 0.5 * g[n - 1] * h * h;
  V += g[n - 1] * h;
  *y = Y;
  *v = V;
}

static void motions(void) {
  char err[1024];
  mgModel* m = mg_model_load(DIR "gust_bodies.yaml", 0, NULL, err, sizeof(err));
  if (!check_true("gust_bodies.yaml loads", m != NULL)) {
    printf("%s\n", err);
    return;
  }
  check_int("disturbances", m->z.ndist, 5);
  mgData* d = mg_data_create(m);
  mgSimOptions o;
  mg_sim_options_default(m, &o);
  mgSimStats st;
  char msg[512];
  check_status("run", mg_simulate(m, d, &o, NULL, NULL, &st, msg, sizeof(msg)), MG_OK);
  const double* x = d->x;
  int nd = m->z.ndof;
  double mb = param(m, "m_b"), Fw = param(m, "Fw"), Mw = param(m, "Mw"), T = param(m, "Tg");
  double tg = param(m, "t_g"), t1 = o.t1, a = Fw / mb;
  /* 1 - cosine: int g = T/2, double integral over the gust T^2/4 */
  double tau = t1 - tg - T;
  check_rel("cosine gust: v(t1) = F T / (2 m)", x[nd + 0], a * T / 2, 1e-8);
  check_rel("cosine gust: y(t1)", x[0], a * (T * T / 4 + T / 2 * tau), 1e-8);
  /* ramped step over Tr */
  double Tr = 0.25, s = t1 - tg - Tr;
  check_rel("step: v(t1) = a (t1 - t0 - Tr/2)", x[nd + 1], a * (Tr / 2 + s), 1e-8);
  check_rel("step: y(t1)", x[1], a * (Tr * Tr / 6 + Tr * s / 2 + s * s / 2), 1e-8);
  /* the CSV table and the inline table */
  const double tf[5] = {0, 0.1, 0.35, 0.6, 0.9}, gf[5] = {0, 0.5, 1.0, 0.25, 0};
  const double ti[4] = {0, 0.2, 0.5, 0.8}, gi[4] = {0, 1.3, 0.4, 0};
  double y, v;
  table_motion(5, tf, gf, t1, &y, &v);
  check_rel("table file: v(t1)", x[nd + 2], a * v, 1e-8);
  check_rel("table file: y(t1)", x[2], a * y, 1e-8);
  table_motion(4, ti, gi, t1, &y, &v);
  check_rel("inline table: v(t1)", x[nd + 3], a * v, 1e-8);
  check_rel("inline table: y(t1)", x[3], a * y, 1e-8);
  /* exact body: the yaw moment on omega_z (eq. 16) */
  double Iz = m->body_inertia[3 * 4 + 2];
  check_rel("yaw gust, exact body: omega_z(t1) = M T / (2 I_z)", x[nd + 6], Mw * T / (2 * Iz), 1e-8);
  check_rel("yaw gust, exact body: psi(t1)", x[6], Mw / Iz * (T * T / 4 + T / 2 * tau), 1e-8);
  check_abs("yaw gust, exact body: roll stays 0", x[4], 0, 1e-14);
  mg_data_free(d);
  mg_model_free(m);
}

/* a bad file: its message must contain `want` */
static void bad(const char* what, const char* text, const char* want) {
  const char* path = "test_disturbance_bad.yaml";
  FILE* f = fopen(path, "w");
  if (!f) return;
  fprintf(f,
          "bodies:\n  - {name: a, mass: 10, dof: [y]}\n%s\nscenario:\n  duration: 1\n"
          "  speed: {mode: zero}\n",
          text);
  fclose(f);
  char err[1024] = "";
  mgSpec* s = mg_spec_load(path, 0, NULL, err, sizeof(err));
  int ok = !s && strstr(err, want) != NULL;
  printf("  %s: %s\n", what, err);
  check_true(what, ok);
  mg_spec_free(s);
  remove(path);
}

/* mg_spec_set reaches the disturbance numbers */
static void bindings(void) {
  char err[1024];
  mgSpec* s = mg_spec_load(DIR "gust_bodies.yaml", 0, NULL, err, sizeof(err));
  if (!check_true("spec loads", s != NULL)) return;
  check_status("mg_spec_set Fw", mg_spec_set(s, "Fw", 4.123e4, err, sizeof(err)), MG_OK);
  check_status("mg_spec_set Tg", mg_spec_set(s, "Tg", 0.913, err, sizeof(err)), MG_OK);
  check_status("mg_spec_set t_g", mg_spec_set(s, "t_g", 0.071, err, sizeof(err)), MG_OK);
  check_rel("gust force after mg_spec_set", s->dist[0].force[1], 4.123e4, 1e-15);
  check_rel("gust length after mg_spec_set", s->dist[0].T, 0.913, 1e-15);
  check_rel("gust start after mg_spec_set", s->dist[4].t0, 0.071, 1e-15);
  mg_spec_free(s);
}

int main(void) {
  motions();
  bindings();
  bad("cosine without T", "disturbances:\n  - {name: g, body: a, force: [0, 1, 0]}",
      "a cosine gust needs T > 0");
  bad("table times not increasing",
      "disturbances:\n  - {name: g, body: a, shape: table, table: [[0, 0], [0, 1]]}",
      "table times must increase");
  bad("table without data", "disturbances:\n  - {name: g, body: a, shape: table}",
      "needs exactly one of file: and table:");
  bad("missing table file", "disturbances:\n  - {name: g, body: a, shape: table, file: no.csv}",
      "cannot open");
  bad("unknown shape", "disturbances:\n  - {name: g, body: a, shape: cosin, T: 1}", "cosin");
  bad("unknown body", "disturbances:\n  - {name: g, body: b, T: 1}", "b");
  bad("table with a cosine", "disturbances:\n  - {name: g, body: a, T: 1, table: [[0, 1]]}",
      "only shape: table reads a table");
  return mg_check_done();
}
