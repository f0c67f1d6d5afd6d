/* The TR08 models of models/tr08 (seed 003): the vehicle has 38 bodies and
 * 76 DOF (the seed's count), 23 magnet units with 48 coarse forces (the
 * seed's count for its ref. [10]) or 280 pole forces + 48 gap sensors; the
 * force points and gap measurement units sit where the kernel puts the
 * poles and the group centres (mg_tr08_pole_x, mg_tr08_group_x; the rear
 * bow magnet mirrored); with equal gaps the fine unit's group forces agree
 * with the coarse unit's within 1 % (seed 003: "the difference is
 * negligible if the air gap is identical at all poles"), through the magnet
 * type objects with their per-data workspaces; at the static equilibrium of
 * the mechanics (the initial currents held, as `maglev check` reports it)
 * every coil group carries its share, F0 per equivalent full pole
 * (mg_tr08_group_poles), at the nominal gap (docs/tr08-parameters.md §3a). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "maglev/equilibrium.h"
#include "maglev/maglev.h"
#include "maglev/tr08_magnet.h"

static mgModel* load(const char* file, mgSpec** sp) {
  char path[512], err[512];
  snprintf(path, sizeof path, "%s/models/tr08/%s", MG_SOURCE_DIR, file);
  *sp = mg_spec_load(path, 0, NULL, err, sizeof err);
  mgModel* m = *sp ? mg_compile(*sp, err, sizeof err) : NULL;
  if (!m) printf("  %s: %s\n", file, err);
  return m;
}

/* worst |x_point - x_ref| over a unit's first n points (body frame x) */
static double worst_x(const mgModel* m, int u, int off, int n, const double* ref, double sign) {
  double w = 0;
  for (int i = 0; i < n; i++)
    w = fmax(w, fabs(m->pt_body[3 * (m->mag_pt0[u] + off + i)] - sign * ref[i]));
  return w;
}

static void check_layout(const mgModel* m, int fine) {
  mgTr08MagnetParams ps, pb;
  mg_tr08_magnet_defaults(&ps, 0);
  mg_tr08_magnet_defaults(&pb, 1);
  double xs[14], xb[14], gs[3], gb[3];
  mg_tr08_pole_x(&ps, xs);
  mg_tr08_pole_x(&pb, xb);
  mg_tr08_group_x(&ps, gs);
  mg_tr08_group_x(&pb, gb);
  double wp = 0, wg = 0;
  for (int u = 0; u < m->z.nmag; u++) {
    int bow = !strcmp(m->mag_name[u], "mg0") || !strcmp(m->mag_name[u], "mg22");
    double sg = !strcmp(m->mag_name[u], "mg0") ? -1 : 1; /* the rear bow magnet mirrored */
    int np = bow ? 14 : 12, ng = bow ? 3 : 2;
    if (fine) wp = fmax(wp, worst_x(m, u, 0, np, bow ? xb : xs, sg));
    wg = fmax(wg, worst_x(m, u, fine ? np : 0, ng, bow ? gb : gs, sg));
  }
  char w[160];
  if (fine) {
    snprintf(w, sizeof w, "fine: pole points at mg_tr08_pole_x, worst |dx| (m)");
    check_abs(w, wp, 0, 1e-12);
  }
  snprintf(w, sizeof w, "%s: %s at mg_tr08_group_x, worst |dx| (m)", fine ? "fine" : "coarse",
           fine ? "GMU points" : "force points (= GMUs)");
  check_abs(w, wg, 0, 1e-12);
}

static void check_model(const char* file, int fine) {
  mgSpec* s = NULL;
  mgModel* m = load(file, &s);
  char w[160];
  snprintf(w, sizeof w, "%s loads and compiles", file);
  if (!check_true(w, m != NULL)) {
    mg_spec_free(s);
    return;
  }
  check_int("bodies (3 car bodies + 12 chassis + 23 magnets)", m->z.nbody, 38);
  check_int("degrees of freedom (seed 003: 76)", m->z.ndof, 76);
  check_int("magnet units", m->z.nmag, 23);
  check_int(fine ? "magnet points: 280 poles + 48 GMUs" : "magnet force points (seed 003: 48)",
            m->z.nmagpt, fine ? 328 : 48);
  int ncoil = 0;
  for (int u = 0; u < m->z.nmag; u++) ncoil += m->mag_unit[u].ncoil;
  check_int("coils = half magnets (voltage, current, GMU each)", ncoil, 48);
  check_layout(m, fine);
  mg_model_free(m);
  mg_spec_free(s);
}

/* static equilibrium of the mechanics: worst |group force / (n_g F0) - 1|
 * and worst |gap - S0| over all coil groups and points */
static void check_static(const char* file, int fine, double tol_f, double tol_s) {
  mgSpec* s = NULL;
  mgModel* m = load(file, &s);
  mgData* d = m ? mg_data_create(m) : NULL;
  char w[200], msg[256];
  mgEquilibriumOptions eo;
  mg_equilibrium_options_default(&eo);
  eo.method = MG_EQ_NEWTON;
  eo.problem = MG_EQP_MECHANICS;
  eo.maxit = 200;
  mgEquilibriumInfo info;
  snprintf(w, sizeof w, "%s: static equilibrium of the mechanics", file);
  if (!check_true(w, d && mg_equilibrium_solve(m, d, &eo, &info, msg, sizeof msg) == MG_OK)) {
    mg_data_free(d);
    mg_model_free(m);
    mg_spec_free(s);
    return;
  }
  double wf = 0, ws = 0;
  for (int u = 0; u < m->z.nmag; u++) {
    int bow = m->mag_unit[u].ncoil == 3, np = bow ? 14 : 12, p0 = m->mag_pt0[u];
    mgTr08MagnetParams kp;
    mg_tr08_magnet_defaults(&kp, bow);
    double F[3] = {0, 0, 0};
    for (int k = 0; k < (fine ? np : kp.ngroup); k++) F[fine ? kp.group[k] : k] += d->fa[p0 + k];
    for (int g = 0; g < kp.ngroup; g++)
      wf = fmax(wf, fabs(F[g] / (m->mag_unit[u].F0 * mg_tr08_group_poles(&kp, g)) - 1));
    for (int k = 0; k < m->mag_unit[u].npoint; k++)
      ws = fmax(ws, fabs(d->kin[p0 + k].gap - m->mag_unit[u].S0));
  }
  snprintf(w, sizeof w, "%s: worst |static group force / (n_g F0) - 1|", file);
  check_abs(w, wf, 0, tol_f);
  snprintf(w, sizeof w, "%s: worst |static gap - S0| (m)", file);
  check_abs(w, ws, 0, tol_s);
  mg_data_free(d);
  mg_model_free(m);
  mg_spec_free(s);
}

/* the group forces of one unit at equal gaps s and currents I */
static int group_forces(const char* type, int npoint, double s, double I, double* F) {
  const mgMagnetType* t = mg_magnet_type_find(type);
  double p[MG_MAGNET_PARAM_MAX];
  for (int k = 0; k < t->nparam; k++) p[k] = t->param[k].def;
  mgMagnetUnit u;
  int bad;
  char msg[256];
  if (mg_magnet_unit_init(&u, t, npoint, 0.010, 6658.0, p, &bad, msg, sizeof msg)) return -1;
  void* work = NULL;
  if (t->work_create(&u, &work)) return -1;
  mgMagnetKin kin[17];
  memset(kin, 0, sizeof kin);
  for (int i = 0; i < npoint; i++) {
    kin[i].gap = s;
    kin[i].work = work;
  }
  double z[3] = {I, I, I}, fa[17], fl[17], out[6];
  int r = t->force(&u, 0, kin, z, fa, fl);
  t->channels(&u, 0, kin, z, out);
  for (int g = 0; g < u.ncoil; g++) F[g] = out[3 + g];
  t->work_free(work);
  return r;
}

static void check_equal_gaps(void) {
  const double gaps[3] = {0.0083, 0.0103, 0.0127}, cur[3] = {17.3, 23.9, 29.1};
  double worst = 0;
  for (int bow = 0; bow < 2; bow++)
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        double Ff[3], Fc[3];
        int rf = group_forces("tr08_fine", bow ? 17 : 14, gaps[a], cur[b], Ff);
        int rc = group_forces("tr08_coarse", bow ? 3 : 2, gaps[a], cur[b], Fc);
        if (rf || rc) worst = INFINITY;
        for (int g = 0; g < (bow ? 3 : 2); g++) worst = fmax(worst, fabs(Ff[g] / Fc[g] - 1));
      }
  check_abs("equal gaps 8.3..12.7 mm, currents 17..29 A: worst |fine group sum / coarse - 1|",
            worst, 0, 0.01);
}

int main(void) {
  check_model("tr08_coarse_mpc.yaml", 0);
  check_model("tr08_fine_mpc.yaml", 1);
  check_model("tr08_coarse_pid.yaml", 0);
  check_equal_gaps();
  /* coarse: the initial currents give each group exactly its share at S0
   * and the preloads balance every body there, so Newton's tolerance is
   * what remains; fine: its group sums differ from the coarse by < 0.2 %
   * at equal gaps (above) and the gaps adjust by ~1e-3 S0 to carry them */
  check_static("tr08_coarse_mpc.yaml", 0, 1e-9, 1e-12);
  check_static("tr08_coarse_pid.yaml", 0, 1e-9, 1e-12);
  check_static("tr08_fine_mpc.yaml", 1, 2e-3, 2e-5);
  return mg_check_done();
}
