/* Table-valued magnet parameters: the B-H curves `bh` and `bh_stator` of
 * the TR08 magnet types given in the model file (issue #10: "a B-H curve
 * given in the model file"). A one-magnet model (a standard magnet,
 * tr08_coarse and tr08_fine, PID) is loaded with tables written here, and
 *  (a) the unit's nominal current I0 equals the kernel's with the same
 *      curve built directly (include/maglev/tr08_magnet.h: the table
 *      reaches the kernel intact), and the kernel's default table in the
 *      file gives the same bits as no table;
 *  (b) a softer iron (B scaled by 0.8) needs more current, a separate,
 *      softer stator curve too;
 *  (c) the compiled model does not point into the spec: freed spec, a
 *      spec copy compiled after its original was freed, the same forces;
 *  (d) bad tables are rejected at their key (file:line:col): a row of 3,
 *      an empty list, a non-increasing B, more than 64 rows. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/maglev.h"
#include "maglev/tr08_magnet.h"

/* the kernel's default curve (tr08_params.c), to write into the files */
static const double dH[18] = {0,    100,  200,  300,  400,   500,   700,   1000,  1500,
                              2000, 3000, 5000, 8000, 12000, 20000, 40000, 80000, 160000};
static const double dB[18] = {0,    0.30, 0.65, 0.90, 1.05, 1.15, 1.27, 1.37, 1.46,
                              1.52, 1.59, 1.67, 1.74, 1.80, 1.88, 1.98, 2.08, 2.20};

/* "[[H, B], ...]" of the default curve with B scaled by f (n rows) */
static void table_text(char* buf, size_t n, double f, int rows) {
  size_t o = (size_t)snprintf(buf, n, "[");
  for (int i = 0; i < rows && o < n; i++)
    o += (size_t)snprintf(buf + o, n - o, "%s[%.17g, %.17g]", i ? ", " : "", dH[i % 18],
                          f * dB[i % 18]);
  snprintf(buf + o, n - o, "]");
}

/* write a one-magnet model with the given extra magnet keys; returns the path */
static const char* write_model(const char* name, const char* model, const char* extra) {
  static char path[256];
  snprintf(path, sizeof path, "tr08_bh_%s.yaml", name);
  FILE* f = fopen(path, "w");
  if (!f) return NULL;
  int fine = !strcmp(model, "tr08_fine");
  fprintf(f,
          "parameters:\n  tau: 0.258\n  c: 0.25*0.120\n  xs: (15.25*tau - 0.5*c)/5.5\n"
          "bodies:\n  - name: mag\n    mass: 7479\n    inertia: [10, 6000, 6000]\n"
          "    dof: [z, pitch]\n"
          "magnets:\n  - name: m\n    model: %s\n    body: mag\n    points:\n",
          model);
  if (fine) {
    fprintf(f, "      - [(-5.5)*tau + c, 0, 0]\n");
    for (int k = 1; k < 11; k++) fprintf(f, "      - [(%g)*tau, 0, 0]\n", k - 5.5);
    fprintf(f, "      - [(5.5)*tau - c, 0, 0]\n");
  }
  fprintf(f,
          "      - [-xs, 0, 0]\n      - [xs, 0, 0]\n    axis: z\n    S0: 0.010\n    F0: 6658\n"
          "    controller: {type: pid, omega: 40}\n%s"
          "scenario:\n  duration: 0.01\n  rate: 1000\n  speed: {mode: zero}\n",
          extra);
  fclose(f);
  return path;
}

/* I0 of the kernel with iron curve (H, B*f) and stator curve (H, B*fs) */
static double kernel_I0(double f, double fs) {
  mgTr08MagnetParams p;
  mg_tr08_magnet_defaults(&p, 0);
  double B[18], Bs[18];
  for (int i = 0; i < 18; i++) B[i] = f * dB[i], Bs[i] = fs * dB[i];
  p.iron = (mgTr08BH){18, dH, B, 0};
  p.stator = (mgTr08BH){18, dH, Bs, 0};
  p.band_solver = MG_TR08_BUILTIN; /* the types' default (builtin: 1) */
  mgTr08Coarse* c = NULL;
  char err[256];
  double I0 = NAN;
  if (mg_tr08_coarse_create(&p, &c, err, sizeof err) == MG_OK)
    mg_tr08_coarse_current(c, 0, 6658.0 * mg_tr08_group_poles(&p, 0) / 2, 0.010, &I0);
  else
    printf("  kernel: %s\n", err);
  mg_tr08_coarse_free(c);
  return I0;
}

static mgModel* compile_file(const char* path, mgSpec** sp, char* err, size_t n) {
  *sp = mg_spec_load(path, 0, NULL, err, n);
  return *sp ? mg_compile(*sp, err, n) : NULL;
}

/* the unit's I0 and its point forces at the initial state (F[2]) */
static int unit_values(const mgModel* m, double* I0, double* F) {
  mgData* d = mg_data_create(m);
  if (!d) return -1;
  int r = mg_eval(m, d, 0, d->x, d->xdot);
  *I0 = m->mag_unit[0].i_nom;
  F[0] = d->fa[m->mag_pt0[0]];
  F[1] = d->fa[m->mag_pt0[0] + 1];
  mg_data_free(d);
  return r;
}

static void check_I0(const char* what, const char* model, const char* extra, double ref) {
  char err[512], w[200];
  mgSpec* s = NULL;
  mgModel* m = compile_file(write_model(what, model, extra), &s, err, sizeof err);
  if (!m) printf("  %s\n", err);
  double I0 = NAN, F[2];
  if (m) unit_values(m, &I0, F);
  snprintf(w, sizeof w, "(a, b) %s, %s: I0 vs the kernel with the same curves (A)", model, what);
  check_rel(w, I0, ref, 1e-14);
  mg_model_free(m);
  mg_spec_free(s);
}

static void check_bad(const char* what, const char* extra, const char* expect) {
  char err[512], w[200];
  mgSpec* s = NULL;
  mgModel* m = compile_file(write_model(what, "tr08_coarse", extra), &s, err, sizeof err);
  printf("  %s: %s\n", what, m ? "(accepted)" : err);
  snprintf(w, sizeof w, "(d) %s rejected at its key (%s)", what, expect);
  check_true(w, !m && strstr(err, expect) != NULL && strstr(err, "tr08_bh_") != NULL);
  mg_model_free(m);
  mg_spec_free(s);
}

int main(void) {
  char t1[4096], t08[4096], extra[9000];
  table_text(t1, sizeof t1, 1.0, 18);
  table_text(t08, sizeof t08, 0.8, 18);
  double I_def = kernel_I0(1.0, 1.0), I_soft = kernel_I0(0.8, 0.8), I_st = kernel_I0(1.0, 0.8);
  printf("kernel I0: default %.12g A, iron and stator B x 0.8 %.12g A, stator only %.12g A\n",
         I_def, I_soft, I_st);
  check_true("(b) softer iron needs more current: I0(0.8 B) > I0(stator 0.8 B) > I0(B)",
             I_soft > I_st && I_st > I_def);
  for (int fine = 0; fine < 2; fine++) {
    const char* model = fine ? "tr08_fine" : "tr08_coarse";
    check_I0("none", model, "", I_def);
    snprintf(extra, sizeof extra, "    bh: %s\n", t1);
    check_I0("default", model, extra, I_def);
    snprintf(extra, sizeof extra, "    bh: %s\n", t08);
    check_I0("soft", model, extra, I_soft);
    snprintf(extra, sizeof extra, "    bh: %s\n    bh_stator: %s\n", t1, t08);
    check_I0("soft_stator", model, extra, I_st);
  }
  /* (a) the default curve in the file: the same bits as no table */
  char err[512];
  mgSpec *s0 = NULL, *s1 = NULL;
  mgModel* m0 = compile_file(write_model("n0", "tr08_fine", ""), &s0, err, sizeof err);
  snprintf(extra, sizeof extra, "    bh: %s\n", t1);
  mgModel* m1 = compile_file(write_model("n1", "tr08_fine", extra), &s1, err, sizeof err);
  double I0a = NAN, I0b = NAN, Fa[2] = {NAN, NAN}, Fb[2] = {NAN, NAN};
  if (m0 && m1) unit_values(m0, &I0a, Fa), unit_values(m1, &I0b, Fb);
  check_true("(a) tr08_fine: the kernel's curve in the file gives the same forces, bit for bit",
             Fa[0] == Fb[0] && Fa[1] == Fb[1] && I0a == I0b && isfinite(Fa[0]));
  mg_model_free(m0);
  mg_spec_free(s0);
  /* (c) the model does not point into the spec */
  mgSpec* cp = mg_spec_copy(s1, err, sizeof err);
  mg_spec_free(s1);
  double I0c = NAN, Fc[2] = {NAN, NAN};
  if (m1) unit_values(m1, &I0c, Fc);
  snprintf(extra, sizeof extra, "    bh: %s\n", t08);
  mgSpec* s2 = NULL;
  mgModel* m2 = compile_file(write_model("n2", "tr08_fine", extra), &s2, err, sizeof err);
  mgSpec* cp2 = s2 ? mg_spec_copy(s2, err, sizeof err) : NULL;
  mg_spec_free(s2);
  mgModel* m3 = cp2 ? mg_compile(cp2, err, sizeof err) : NULL;
  mg_spec_free(cp2);
  double I0d = NAN, Fd[2] = {NAN, NAN}, I0e = NAN, Fe[2] = {NAN, NAN};
  if (m2 && m3) unit_values(m2, &I0d, Fd), unit_values(m3, &I0e, Fe);
  check_true("(c) forces after the spec is freed: unchanged", Fc[0] == Fb[0] && Fc[1] == Fb[1]);
  check_true("(c) a spec copy compiled after its original was freed: the same unit",
             cp && m3 && I0e == I0d && Fe[0] == Fd[0] && Fe[1] == Fd[1] && I0d != I0b);
  mg_spec_free(cp);
  mg_model_free(m1);
  mg_model_free(m2);
  mg_model_free(m3);
  /* (d) bad tables */
  check_bad("row3", "    bh: [[0, 0, 1], [100, 0.3]]\n", "bh: row 1: expected 2 numbers");
  check_bad("empty", "    bh: []\n", "bh: empty table");
  check_bad("decreasing", "    bh: [[0, 0], [100, 0.5], [200, 0.4], [160000, 2.2]]\n",
            "bh: tr08 magnet: iron: B-H: H and B must increase strictly");
  check_bad("stator", "    bh_stator: [[0, 0], [100, 0.5], [200, 0.4], [160000, 2.2]]\n",
            "bh_stator: tr08 magnet: stator: B-H");
  char t65[8192];
  table_text(t65, sizeof t65, 1.0, 65);
  snprintf(extra, sizeof extra, "    bh: %s\n", t65);
  check_bad("long", extra, "bh: at most 64 rows, got 65");
  return mg_check_done();
}
