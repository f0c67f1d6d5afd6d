/* Test 4: natural frequencies of FE girders against closed forms:
 * three equal continuous spans (vertical frequency parameters 3.1416,
 * 3.5564, 4.2975; Blevins, "Formulas for natural frequency and mode shape",
 * table 8-4), and torsion / lateral / axial modes of a single span. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "guideway/struct_testutil.h"
#include "maglev/status.h"

/* k-th (0-based) mode of a kind, or NAN */
static double nth_mode(const mgStructure* st, mgtModeKind want, int k) {
  for (int i = 0; i < mg_struct_nfreq(st); i++) {
    mgtModeKind kind;
    double w = mg_struct_omega(st, i, &kind);
    if (kind == want && k-- == 0) return w;
  }
  return NAN;
}

int main(void) {
  char err[256];
  mgStructSpec sp;
  mgStructure* st = NULL;
  // three equal spans, 12 elements per span
  double L = 32.6, E = 3.45e10, Iy = 7.85, m = 38150.0;
  mg_struct_spec_default(&sp);
  sp.kind = MG_STRUCT_FE_GIRDER;
  sp.nspan = 3;
  for (int k = 0; k < 3; k++) sp.span[k].length = L;
  sp.element_length = L / 12;
  sp.nsec = 1;
  uniform_section(&sp.sec[0], E, Iy, 21.3, 14.2, 1.44e10, m);
  mg_struct_spec_span_supports(&sp);
  int rc = mg_struct_compile(&sp, &st, err, sizeof(err));
  if (rc) printf("%s\n", err);
  check_true("compile 3-span girder", rc == MG_OK);
  if (!st) return mg_check_done();
  const double lam_ref[3] = {3.1416, 3.5564, 4.2975};
  for (int k = 0; k < 3; k++) {
    double w = nth_mode(st, MG_MODE_VERTICAL, k);
    double lam = L * pow(w * w * m / (E * Iy), 0.25);
    char what[96];
    snprintf(what, sizeof(what), "3-span vertical lambda_%d", k + 1);
    check_rel(what, lam, lam_ref[k], 2e-3);
  }
  double alpha, beta;
  mg_struct_rayleigh(st, &alpha, &beta);
  double w1 = nth_mode(st, MG_MODE_VERTICAL, 0), w2 = nth_mode(st, MG_MODE_VERTICAL, 1);
  check_rel("Rayleigh zeta at vertical mode 1", alpha / (2 * w1) + beta * w1 / 2, 0.03, 1e-10);
  check_rel("Rayleigh zeta at vertical mode 2", alpha / (2 * w2) + beta * w2 / 2, 0.03, 1e-10);
  mg_struct_free(st);
  st = NULL;

  // single span, 40 elements: torsion, lateral and axial closed forms
  double Ls = 38.7, Iz = 12.4, J = 9.3, G = 1.38e10, rho = 2550.0, A = 8.1, Ip = 11.9;
  mg_struct_spec_default(&sp);
  sp.kind = MG_STRUCT_FE_GIRDER;
  sp.nspan = 1;
  sp.span[0].length = Ls;
  sp.element_length = Ls / 40;
  sp.nsec = 1;
  sp.sec[0] =
      (mgStructSection){.A = A, .Iy = 5.2, .Iz = Iz, .J = J, .Ip = Ip, .E = E, .G = G, .rho = rho};
  mg_struct_spec_span_supports(&sp);
  rc = mg_struct_compile(&sp, &st, err, sizeof(err));
  if (rc) printf("%s\n", err);
  check_true("compile single-span girder", rc == MG_OK);
  if (!st) return mg_check_done();
  double wt = (M_PI / Ls) * sqrt(G * J / (rho * Ip));
  double wl = (M_PI / Ls) * (M_PI / Ls) * sqrt(E * Iz / (rho * A));
  double wv = (M_PI / Ls) * (M_PI / Ls) * sqrt(E * 5.2 / (rho * A));
  double wa = (M_PI / (2 * Ls)) * sqrt(E / rho);  // fixed-free axial bar
  check_rel("torsion omega1 = (pi/L) sqrt(GJ/(rho Ip))", nth_mode(st, MG_MODE_TORSION, 0), wt,
            1e-3);
  // linear torsion elements, consistent mass: omega_h/omega - 1 = (k h)^2/24 = 1.03e-3 here
  check_rel("torsion omega2 = 2 omega1", nth_mode(st, MG_MODE_TORSION, 1), 2 * wt, 1.5e-3);
  check_rel("lateral omega1 = (pi/L)^2 sqrt(E Iz/(rho A))", nth_mode(st, MG_MODE_LATERAL, 0), wl,
            1e-4);
  check_rel("vertical omega1 = (pi/L)^2 sqrt(E Iy/(rho A))", nth_mode(st, MG_MODE_VERTICAL, 0), wv,
            1e-4);
  check_rel("axial omega1 = (pi/2L) sqrt(E/rho)", nth_mode(st, MG_MODE_AXIAL, 0), wa, 1e-3);
  mg_struct_free(st);
  st = NULL;

  // modal reduction keeps the lowest modes and their frequencies
  sp.nmodes_reduce = 6;
  rc = mg_struct_compile(&sp, &st, err, sizeof(err));
  check_true("compile reduced girder", rc == MG_OK && mg_struct_ndof(st) == 6);
  if (st) {
    mgBandSystem sys;
    mg_struct_system(st, &sys);
    check_true("reduced system is diagonal", sys.kd == 0);
    check_rel("reduced K[0] = omega1^2", sys.K[0],
              mg_struct_omega(st, 0, NULL) * mg_struct_omega(st, 0, NULL), 1e-12);
    mg_struct_free(st);
  }

  // modal spans: frequencies of two different spans, sorted
  mg_struct_spec_default(&sp);
  sp.nspan = 2;
  sp.span[0] = (mgStructSpan){.length = 24.8, .EI = 2.1e10, .mass = 3100, .nmodes = 3};
  sp.span[1] = (mgStructSpan){.length = 31.2, .EI = 2.6e10, .mass = 3400, .nmodes = 2};
  st = NULL;
  check_true("compile modal spans", mg_struct_compile(&sp, &st, err, sizeof(err)) == MG_OK);
  if (st) {
    double wref = (M_PI / 31.2) * (M_PI / 31.2) * sqrt(2.6e10 / 3400);
    check_rel("modal spans lowest omega (longer span)", mg_struct_omega(st, 0, NULL), wref, 1e-12);
    check_true("modal spans ndof = 5", mg_struct_ndof(st) == 5);
    check_str("dof name", mg_struct_dof_name(st, 4), "span2.b2");
    mg_struct_free(st);
  }
  return mg_check_done();
}
