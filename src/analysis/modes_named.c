/* Readable eigenmodes: participation factors per state group and the
 * kinetic-energy shares of the bodies' motions (modes_named.h). */
#include "maglev/modes_named.h"

#include <complex.h>
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "maglev/status.h"

/* a share below this is not named in a label */
#define MG_LABEL_SECOND_SHARE 0.15
/* mechanics must hold at least this participation for a motion label (and
 * this much for a motion label qualified by the other subsystem, e.g. a
 * controlled levitation mode) */
#define MG_LABEL_MECH_PART 0.5
#define MG_LABEL_MECH_MIXED 0.2

static const char* const group_names[MG_NSG] = {"mechanics", "magnet", "controller", "sensor",
                                                "structure"};
static const char* const motion_names[6] = {"longitudinal", "lateral", "heave",
                                            "roll",         "pitch",   "yaw"};

const char* mg_state_group_name(int g) { return g >= 0 && g < MG_NSG ? group_names[g] : "?"; }

const char* mg_motion_name(int axis) { return axis >= 0 && axis < 6 ? motion_names[axis] : "?"; }

int mg_state_group(const mgModel* m, int i) {
  if (i < 2 * m->z.ndof) return MG_SG_MECH;
  if (m->st_x >= 0 && i >= m->st_x) return MG_SG_STRUCTURE;
  for (int u = 0; u < m->z.nmag; u++) {
    if (i >= m->mag_z[u] && i < m->mag_z[u] + m->mag_nz[u]) return MG_SG_MAGNET;
    if (i >= m->mag_zc[u] && i < m->mag_zc[u] + m->mag_nzc[u]) return MG_SG_CONTROL;
  }
  return MG_SG_SENSOR;
}

/* body name with every run of digits replaced by '*' */
static void family(const char* name, char* out, size_t n) {
  size_t o = 0;
  for (const char* p = name; *p && o + 1 < n; p++) {
    if (isdigit((unsigned char)*p)) {
      out[o++] = '*';
      while (isdigit((unsigned char)p[1])) p++;
    } else {
      out[o++] = *p;
    }
  }
  out[o] = 0;
}

/* the label of a mechanical mode from the velocity part vq (ndof, complex) */
static void motion_label(const mgModel* m, const double complex* vq, mgModeLabel* L, char (*fam)[MG_NAME_MAX],
                         double* ke, double* fke, int* fcount) {
  int nb = m->z.nbody;
  double tot = 0;
  for (int b = 0; b < nb; b++) {
    const mgPointMap* cg = &m->body_cg[b];
    for (int a = 0; a < 6; a++) {
      const double* row = a < 3 ? &cg->P[6 * a] : &cg->R[6 * (a - 3)];
      double complex u = 0;
      for (int j = 0; j < 6; j++)
        if (cg->dof[j] >= 0) u += row[j] * vq[cg->dof[j]];
      double mass = a < 3 ? m->body_mass[b] : m->body_inertia[3 * b + a - 3];
      ke[6 * b + a] = mass * creal(u * conj(u));
      tot += ke[6 * b + a];
    }
  }
  /* shares per (family, axis) */
  for (int b = 0; b < nb; b++)
    for (int a = 0; a < 6; a++) fke[6 * b + a] = 0, fcount[6 * b + a] = 0;
  for (int b = 0; b < nb; b++) {
    int f = b; /* the first body of its family */
    for (int c = 0; c < b; c++)
      if (strcmp(fam[c], fam[b]) == 0) {
        f = c;
        break;
      }
    for (int a = 0; a < 6; a++) {
      fke[6 * f + a] += tot > 0 ? ke[6 * b + a] / tot : 0;
      fcount[6 * f + a] += ke[6 * b + a] > 0;
    }
  }
  int best = -1, second = -1;
  for (int k = 0; k < 6 * nb; k++) {
    if (best < 0 || fke[k] > fke[best]) second = best, best = k;
    else if (second < 0 || fke[k] > fke[second]) second = k;
  }
  if (best < 0 || !(fke[best] > 0)) {
    snprintf(L->text, sizeof(L->text), "mechanical (no kinetic energy)");
    return;
  }
  /* the body of the largest own share within the best family */
  int bb = best / 6, ax = best % 6;
  for (int b = 0; b < nb; b++)
    if (strcmp(fam[b], fam[best / 6]) == 0 && ke[6 * b + ax] > ke[6 * bb + ax]) bb = b;
  L->body = bb;
  L->axis = ax;
  L->ke_share = fke[best];
  char part1[96], part2[96] = "";
  int nf = fcount[best];
  if (nf > 1)
    snprintf(part1, sizeof(part1), "%s %s %.0f%% (%d bodies)", fam[best / 6], motion_names[ax],
             100 * fke[best], nf);
  else
    snprintf(part1, sizeof(part1), "%s %s %.0f%%", m->body_name[bb], motion_names[ax], 100 * fke[best]);
  if (second >= 0 && fke[second] >= MG_LABEL_SECOND_SHARE) {
    int sb = second / 6;
    if (fcount[second] > 1)
      snprintf(part2, sizeof(part2), " + %s %s %.0f%%", fam[sb], motion_names[second % 6],
               100 * fke[second]);
    else
      snprintf(part2, sizeof(part2), " + %s %s %.0f%%", m->body_name[sb], motion_names[second % 6],
               100 * fke[second]);
  }
  snprintf(L->text, sizeof(L->text), "%s%s", part1, part2);
}

/* the unit owning state i, -1 */
static int unit_of(const mgModel* m, int i) {
  for (int u = 0; u < m->z.nmag; u++)
    if ((i >= m->mag_z[u] && i < m->mag_z[u] + m->mag_nz[u]) ||
        (i >= m->mag_zc[u] && i < m->mag_zc[u] + m->mag_nzc[u]))
      return u;
  return -1;
}

int mg_modes_label(const mgModel* m, int n, const double* A, const mgMode* modes, int nmodes,
                   double zero_tol, mgModeLabel* labels, char* err, size_t errsz) {
  int nd = m->z.ndof, nb = m->z.nbody;
  double* wr = malloc(((size_t)n + 1) * sizeof(double));
  double* wi = malloc(((size_t)n + 1) * sizeof(double));
  double* vr = malloc(((size_t)n * n + 1) * sizeof(double));
  double* work = malloc((mg_eig_work_size(n) + 1) * sizeof(double));
  double complex* V = malloc(((size_t)n * n + 1) * sizeof(double complex));
  double complex* W = malloc(((size_t)n * n + 1) * sizeof(double complex));
  lapack_int* piv = malloc(((size_t)n + 1) * sizeof(lapack_int));
  char(*fam)[MG_NAME_MAX] = malloc(((size_t)nb + 1) * sizeof(*fam));
  double* ke = malloc((6 * (size_t)nb + 1) * sizeof(double));
  double* fke = malloc((6 * (size_t)nb + 1) * sizeof(double));
  int* fcount = malloc((6 * (size_t)nb + 1) * sizeof(int));
  double complex* vq = malloc(((size_t)nd + 1) * sizeof(double complex));
  char* used = calloc((size_t)n + 1, 1);
  int rc = MG_OK;
  if (!wr || !wi || !vr || !work || !V || !W || !piv || !fam || !ke || !fke || !fcount || !vq ||
      !used) {
    snprintf(err, errsz, "out of memory");
    rc = MG_ERR_MEMORY;
  }
  if (rc == MG_OK && (rc = mg_eig(n, A, wr, wi, vr, work)) != MG_OK)
    snprintf(err, errsz, "eigenvectors: %s", mg_strerror(rc));
  int have_left = 0;
  if (rc == MG_OK) {
    for (int j = 0; j < n; j++) {
      int pair = wi[j] != 0 && j + 1 < n;
      for (int i = 0; i < n; i++) {
        double re = vr[(size_t)j * n + i], im = pair ? vr[(size_t)(j + 1) * n + i] : 0;
        if (wi[j] < 0) re = vr[(size_t)(j - 1) * n + i], im = -vr[(size_t)j * n + i];
        V[(size_t)j * n + i] = re + I * im;
      }
      if (pair && wi[j] > 0) {
        for (int i = 0; i < n; i++) V[(size_t)(j + 1) * n + i] = conj(V[(size_t)j * n + i]);
        j++;
      }
    }
    memcpy(W, V, (size_t)n * n * sizeof(double complex));
    lapack_int info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, (lapack_complex_double*)W, n, piv);
    if (info == 0) info = LAPACKE_zgetri(LAPACK_COL_MAJOR, n, (lapack_complex_double*)W, n, piv);
    have_left = info == 0;
    for (int b = 0; b < nb; b++) family(m->body_name[b], fam[b], MG_NAME_MAX);
  }
  for (int k = 0; k < nmodes && rc == MG_OK; k++) {
    const mgMode* md = &modes[k];
    mgModeLabel* L = &labels[k];
    memset(L, 0, sizeof(*L));
    L->body = L->axis = L->state = -1;
    /* this mode's eigenvalue among ours: the nearest unused with Im >= 0
     * (repeated eigenvalues get distinct eigenvectors) */
    int e = -1;
    double dbest = INFINITY;
    for (int j = 0; j < n; j++) {
      if (wi[j] < 0 || used[j]) continue;
      double dd = hypot(wr[j] - md->re, wi[j] - md->im);
      if (dd < dbest) dbest = dd, e = j;
    }
    if (e < 0) continue;
    used[e] = 1;
    double psum = 0, pbest = -1;
    double p[MG_NSG] = {0};
    for (int i = 0; i < n; i++) {
      double complex v = V[(size_t)e * n + i];
      double pi = have_left ? cabs(v * W[(size_t)i * n + e]) : creal(v * conj(v));
      p[mg_state_group(m, i)] += pi;
      psum += pi;
      if (pi > pbest) pbest = pi, L->state = i;
    }
    for (int g = 0; g < MG_NSG; g++) L->part[g] = psum > 0 ? p[g] / psum : 0;
    double lam = hypot(md->re, md->im);
    if (lam <= zero_tol) {
      int s = L->state, g = mg_state_group(m, s);
      if (g == MG_SG_MECH) {
        /* a coordinate without stiffness: its position and velocity form a
         * double zero (a Jordan pair when it has no damping either) */
        L->kind = MG_MK_ZERO_FREE;
        snprintf(L->text, sizeof(L->text), "zero: free rigid-body coordinate %s (no stiffness)",
                 m->state_name[s < nd ? s : s - nd]);
      } else if (g == MG_SG_CONTROL || g == MG_SG_MAGNET) {
        L->kind = MG_MK_ZERO_INTEGRATOR;
        snprintf(L->text, sizeof(L->text), "zero: integrator %s without feedback", m->state_name[s]);
      } else {
        L->kind = MG_MK_ZERO_OTHER;
        snprintf(L->text, sizeof(L->text), "zero: state %s (%s) without feedback", m->state_name[s],
                 group_names[g]);
      }
      continue;
    }
    /* the largest non-mechanical group */
    int g = MG_SG_MAGNET;
    for (int q = MG_SG_MAGNET + 1; q < MG_NSG; q++)
      if (L->part[q] > L->part[g]) g = q;
    if (L->part[MG_SG_MECH] >= MG_LABEL_MECH_MIXED && nd > 0) {
      L->kind = MG_MK_MECH;
      for (int j = 0; j < nd; j++) vq[j] = V[(size_t)e * n + nd + j];
      motion_label(m, vq, L, fam, ke, fke, fcount);
      if (L->part[MG_SG_MECH] < MG_LABEL_MECH_PART) {
        char t[sizeof(L->text)];
        snprintf(t, sizeof(t), "%s [mechanics %.0f%%, %s %.0f%%]", L->text, 100 * L->part[MG_SG_MECH],
                 group_names[g], 100 * L->part[g]);
        memcpy(L->text, t, sizeof(t));
      }
      continue;
    }
    L->kind = MG_MK_OTHER;
    /* the largest state of that group and its unit */
    double pg = -1;
    for (int i = 0; i < n; i++) {
      if (mg_state_group(m, i) != g) continue;
      double complex v = V[(size_t)e * n + i];
      double pi = have_left ? cabs(v * W[(size_t)i * n + e]) : creal(v * conj(v));
      if (pi > pg) pg = pi, L->state = i;
    }
    int u = unit_of(m, L->state);
    snprintf(L->text, sizeof(L->text), "%s %.0f%%%s%s (largest: %s)", group_names[g], 100 * L->part[g],
             u >= 0 ? " of unit " : "", u >= 0 ? m->mag_name[u] : "", m->state_name[L->state]);
  }
  free(wr);
  free(wi);
  free(vr);
  free(work);
  free(V);
  free(W);
  free(piv);
  free(fam);
  free(ke);
  free(fke);
  free(fcount);
  free(vq);
  free(used);
  return rc;
}
