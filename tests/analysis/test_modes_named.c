/* Readable eigenmodes (modes_named.h):
 * (a) tests/data/models/two_mass_chain.yaml, two bodies in a chain: the
 *     frequencies and the kinetic-energy shares m_i phi_i^2 / sum m phi^2
 *     of the closed-form mode shapes phi = (1, r), r = (k1 + k2 - w^2 m1)/k2,
 *     the label naming the body with the larger share, and the double zero
 *     of the free coordinate upper.x explained as a free rigid-body DOF;
 * (b) the UM bogie (models/um/bogie_6dof.yaml, skids off): its unused gap
 *     integrators (Uis = 0) give one zero each, explained as integrators
 *     without feedback, and the frame's free x a free rigid-body DOF;
 *     participation factors sum to 1;
 * (c) tests/data/models/comfort_points.yaml (decoupled heave and pitch):
 *     each mode 100 % on its axis. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/equilibrium.h"
#include "maglev/linear.h"
#include "maglev/model.h"
#include "maglev/modes_named.h"
#include "maglev/status.h"

typedef struct {
  mgModel* m;
  int n, nmodes;
  mgMode* modes;
  mgModeLabel* lab;
} Labels;

static int analyse(const char* path, int nset, const char** set, Labels* L) {
  char err[1024];
  memset(L, 0, sizeof(*L));
  L->m = mg_model_load(path, nset, set, err, sizeof(err));
  if (!L->m) return printf("%s\n", err), -1;
  int n = L->n = L->m->z.nx;
  mgData* d = mg_data_create(L->m);
  mgEquilibriumInfo info;
  double* A = malloc((size_t)n * n * sizeof(double));
  double* w = malloc(mg_modes_work_size(n) * sizeof(double));
  L->modes = malloc((size_t)n * sizeof(mgMode));
  L->lab = malloc((size_t)n * sizeof(mgModeLabel));
  int rc = mg_equilibrium(L->m, d, MG_EQ_AUTO, &info, err, sizeof(err));
  if (rc == MG_OK) rc = mg_linearize(L->m, d, A);
  if (rc == MG_OK) rc = mg_modes_compute(n, A, MG_MODE_SORT_FREQ, L->modes, &L->nmodes, NULL, NULL, w);
  double mx = 0;
  for (int k = 0; k < L->nmodes; k++) mx = fmax(mx, hypot(L->modes[k].re, L->modes[k].im));
  if (rc == MG_OK)
    rc = mg_modes_label(L->m, n, A, L->modes, L->nmodes, 1e-8 * (1 + mx), L->lab, err, sizeof(err));
  if (rc != MG_OK) printf("%s: %s (%s)\n", path, mg_strerror(rc), err);
  for (int k = 0; k < L->nmodes; k++)
    printf("  mode %2d %10.5g %+10.5gi: %s\n", k + 1, L->modes[k].re, L->modes[k].im, L->lab[k].text);
  free(A);
  free(w);
  mg_data_free(d);
  return rc;
}

static void done(Labels* L) {
  mg_model_free(L->m);
  free(L->modes);
  free(L->lab);
}

static double param(const mgModel* m, const char* name) {
  return m->param_value[mg_name2id(m, MG_OBJ_PARAM, name)];
}

int main(void) {
  Labels L;
  /* (a) two-mass chain */
  if (check_status("two_mass_chain analysed", analyse(MG_SOURCE_DIR "/tests/data/models/two_mass_chain.yaml", 0, NULL, &L), MG_OK)) {
    const mgModel* m = L.m;
    double m1 = param(m, "m1"), m2 = param(m, "m2"), k1 = param(m, "k1"), k2 = param(m, "k2");
    /* det(K - w^2 M) = 0: m1 m2 w^4 - (m1 k2 + m2 (k1 + k2)) w^2 + k1 k2 = 0 */
    double b = m1 * k2 + m2 * (k1 + k2), disc = sqrt(b * b - 4 * m1 * m2 * k1 * k2);
    double w2[2] = {(b - disc) / (2 * m1 * m2), (b + disc) / (2 * m1 * m2)};
    int body_upper = mg_name2id(m, MG_OBJ_BODY, "upper"), body_lower = mg_name2id(m, MG_OBJ_BODY, "lower");
    int k = 0;
    for (int q = 0; q < L.nmodes; q++) {
      if (!(L.modes[q].im > 0)) continue;
      double w = sqrt(w2[k]);
      double r = (k1 + k2 - w2[k] * m1) / k2;
      double share_up = m2 * r * r / (m1 + m2 * r * r);
      char what[128];
      snprintf(what, sizeof what, "mode %d frequency = closed form", k + 1);
      check_rel(what, L.modes[q].im, w, 1e-8);
      int up = share_up > 0.5;
      snprintf(what, sizeof what, "mode %d named by the body with the larger KE share (%s)", k + 1,
               up ? "upper" : "lower");
      check_true(what, L.lab[q].kind == MG_MK_MECH && L.lab[q].body == (up ? body_upper : body_lower) &&
                           L.lab[q].axis == 2);
      snprintf(what, sizeof what, "mode %d KE share m_i phi_i^2 / sum m phi^2", k + 1);
      check_rel(what, L.lab[q].ke_share, up ? share_up : 1 - share_up, 1e-6);
      k++;
    }
    int nfree = 0;
    for (int q = 0; q < L.nmodes; q++)
      nfree += L.lab[q].kind == MG_MK_ZERO_FREE && strstr(L.lab[q].text, "upper.x") != NULL;
    check_int("double zero of upper.x explained as a free rigid-body coordinate", nfree, 2);
  }
  done(&L);

  /* (b) the UM bogie: unused integrators and a free x */
  const char* set[] = {"contacts_on=0"};
  if (check_status("bogie analysed", analyse(MG_SOURCE_DIR "/models/um/bogie_6dof.yaml", 1, set, &L), MG_OK)) {
    const mgModel* m = L.m;
    int nint = 0;
    for (int i = 0; i < m->z.nx; i++) nint += strstr(m->state_name[i], "gap_integral") != NULL;
    int zi = 0, zf = 0, named = 0;
    double worst = 0;
    for (int q = 0; q < L.nmodes; q++) {
      zi += L.lab[q].kind == MG_MK_ZERO_INTEGRATOR && strstr(L.lab[q].text, "gap_integral");
      zf += L.lab[q].kind == MG_MK_ZERO_FREE && strstr(L.lab[q].text, "frame.x");
      named += L.lab[q].text[0] != 0;
      double s = 0;
      for (int g = 0; g < MG_NSG; g++) s += L.lab[q].part[g];
      worst = fmax(worst, fabs(s - 1));
    }
    check_int("zeros explained as integrators without feedback = gap integrators (Uis = 0)", zi, nint);
    check_int("zeros of frame.x explained as a free rigid-body coordinate (x, vx)", zf, 2);
    check_int("every mode named", named, L.nmodes);
    check_abs("participation factors sum to 1 (max deviation)", worst, 0, 1e-9);
  }
  done(&L);

  /* (c) decoupled heave and pitch */
  if (check_status("comfort_points analysed", analyse(MG_SOURCE_DIR "/tests/data/models/comfort_points.yaml", 0, NULL, &L), MG_OK)) {
    int heave = 0, pitch = 0;
    for (int q = 0; q < L.nmodes; q++) {
      if (L.lab[q].kind != MG_MK_MECH) continue;
      if (L.lab[q].axis == 2) heave++, check_rel("heave mode KE share", L.lab[q].ke_share, 1, 1e-9);
      if (L.lab[q].axis == 4) pitch++, check_rel("pitch mode KE share", L.lab[q].ke_share, 1, 1e-9);
    }
    check_true("one heave and one pitch mode", heave == 1 && pitch == 1);
  }
  done(&L);
  return mg_check_done();
}
