/* Test 5 and load/sample consistency:
 *  - three-span continuous beam 85 + 110 + 85 m, point load at mid-main-span,
 *    against the three-moment equation (Clapeyron);
 *  - eccentric load twists a simply supported torsion span: rx = T L/(4 G J);
 *  - Hermite load/sample reciprocity on a continuous girder with varying
 *    section, depth law and offset lines;
 *  - modal spans: distributed load -> point load as the length -> 0, and the
 *    analytic generalised force of a load straddling a support against
 *    numerical quadrature. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "guideway/struct_testutil.h"
#include "maglev/status.h"

/* static response of a load; returns the solution in a new array */
static double* static_response(const mgStructure* st, int line, double s, double len, double Fz,
                               double Fy) {
  int n = mg_struct_ndof(st);
  double* f = calloc((size_t)n, sizeof(double));
  double* w = malloc(mg_struct_static_work(st) * sizeof(double));
  mg_struct_load(st, line, s, len, Fz, Fy, f);
  int rc = mg_struct_static_solve(st, f, w);
  if (rc) printf("static solve failed: %d\n", rc);
  free(w);
  return f;
}

static void three_span(void) {
  double L1 = 85, L2 = 110, E = 3.45e10, I = 8.37, P = 1.234e6;
  mgStructSpec sp;
  mgStructure* st = NULL;
  char err[256];
  mg_struct_spec_default(&sp);
  sp.kind = MG_STRUCT_FE_GIRDER;
  sp.nspan = 3;
  sp.span[0].length = L1, sp.span[1].length = L2, sp.span[2].length = L1;
  sp.element_length = 5.0;
  sp.nsec = 1;
  uniform_section(&sp.sec[0], E, I, 19.6, 11.8, 1.4e10, 41500);
  mg_struct_spec_span_supports(&sp);
  int rc = mg_struct_compile(&sp, &st, err, sizeof(err));
  if (rc) printf("%s\n", err);
  check_true("compile 85+110+85 girder", rc == MG_OK);
  if (!st) return;
  double* Y = static_response(st, 0, L1 + L2 / 2, 0.0, P, 0.0);
  // three-moment equation at the interior supports (symmetric, M1 = M2 = -H):
  // 2 M1 (L1 + L2) + M2 L2 = -6 A x/L2 = -3 P L2^2 / 8
  double H = 3 * P * L2 * L2 / (8 * (2 * L1 + 3 * L2));
  double w_main = P * L2 * L2 * L2 / (48 * E * I) - H * L2 * L2 / (8 * E * I);
  double w_side = -H * L1 * L1 / (16 * E * I);  // upward at mid side span
  double z[3];
  mg_struct_sample(st, 0, L1 + L2 / 2, 0.0, Y, z, NULL);
  check_rel("mid-main-span deflection vs three-moment", z[0], w_main, 1e-4);
  mg_struct_sample(st, 0, L1 / 2, 0.0, Y, z, NULL);
  check_rel("mid-side-span deflection vs three-moment", z[0], w_side, 1e-4);
  // curvature at the interior support: w'' = -M/EI = H/EI (hogging, z down)
  mg_struct_sample(st, 0, L1 - 1e-9, 0.0, Y, z, NULL);
  check_rel("curvature at interior support vs -M/EI", z[2], H / (E * I), 1e-4);
  free(Y);
  mg_struct_free(st);
}

static void torsion(void) {
  double L = 30.4, G = 1.37e10, J = 6.1, E = 3.3e10, Iy = 4.4, F = 8.75e5, ey = 1.85, ez = -0.9;
  mgStructSpec sp;
  mgStructure* st = NULL;
  char err[256];
  mg_struct_spec_default(&sp);
  sp.kind = MG_STRUCT_FE_GIRDER;
  sp.nspan = 1;
  sp.span[0].length = L;
  sp.element_length = L / 16;
  sp.nsec = 1;
  uniform_section(&sp.sec[0], E, Iy, 15.0, J, G, 30000);
  mg_struct_spec_span_supports(&sp);
  sp.nline = 2;
  sp.line[0] = (mgStructLine){"left", ey, ez};
  sp.line[1] = (mgStructLine){"axis", 0.0, 0.0};
  int rc = mg_struct_compile(&sp, &st, err, sizeof(err));
  if (rc) printf("%s\n", err);
  check_true("compile torsion span", rc == MG_OK);
  if (!st) return;
  double* Y = static_response(st, 0, L / 2, 0.0, F, 0.0);
  double zl[3], yl[3], za[3], ya[3];
  mg_struct_sample(st, 0, L / 2, 0.0, Y, zl, yl);
  mg_struct_sample(st, 1, L / 2, 0.0, Y, za, ya);
  double rx = (zl[0] - za[0]) / ey, rx_ref = ey * F * L / (4 * G * J);
  check_rel("eccentric load: rx = T L/(4GJ), T = ey Fz", rx, rx_ref, 1e-10);
  check_true("torsion sign: loaded side (ey > 0, load down) goes down most", zl[0] > za[0]);
  check_rel("axis deflection F L^3/(48 E Iy)", za[0], F * L * L * L / (48 * E * Iy), 1e-10);
  check_rel("line lateral displacement -ez rx", yl[0], -ez * rx_ref, 1e-10);
  free(Y);
  mg_struct_free(st);
}

static void reciprocity(void) {
  mgStructSpec sp;
  mgStructure* st = NULL;
  char err[256];
  mg_struct_spec_default(&sp);
  sp.kind = MG_STRUCT_FE_GIRDER;
  sp.nspan = 3;
  sp.span[0].length = 41.3, sp.span[1].length = 57.9, sp.span[2].length = 38.6;
  sp.element_length = 3.7;
  sp.nsec = 3;
  uniform_section(&sp.sec[0], 3.4e10, 6.2, 14.1, 8.3, 1.4e10, 2500);
  sp.sec[1] = sp.sec[0], sp.sec[2] = sp.sec[0];
  sp.sec[0].A = 7.5, sp.sec[1].x = 60.0, sp.sec[1].A = 9.1, sp.sec[1].Iy = 8.8;
  sp.sec[2].x = 137.8, sp.sec[2].J = 6.4;
  sp.depth = (mgStructDepthLaw){1, 4.8, 2.9, 2.0};
  mg_struct_spec_span_supports(&sp);
  sp.nline = 2;
  sp.line[0] = (mgStructLine){"left", -2.05, -1.3};
  sp.line[1] = (mgStructLine){"right", 2.05, -1.3};
  int rc = mg_struct_compile(&sp, &st, err, sizeof(err));
  if (rc) printf("%s\n", err);
  check_true("compile varying girder", rc == MG_OK);
  if (!st) return;
  double s1 = 23.77, s2 = 88.31, len = 3.1;
  double z[3], y[3], z2[3], y2[3];
  double* Ya = static_response(st, 0, s1, 0.0, 1.0, 0.0);  // vertical unit at s1 on left
  double* Yb = static_response(st, 1, s2, 0.0, 1.0, 0.0);  // vertical unit at s2 on right
  // torsion is restrained at every support: the cross check stays in span 1
  double s4 = 30.2;
  double* Yc = static_response(st, 1, s4, 0.0, 0.0, 1.0);  // lateral unit at s4 on right
  mg_struct_sample(st, 1, s2, 0.0, Ya, z, y);
  mg_struct_sample(st, 0, s1, 0.0, Yb, z2, y2);
  check_rel("reciprocity vertical(s2, right | s1, left)", z[0], z2[0], 1e-10);
  mg_struct_sample(st, 1, s4, 0.0, Ya, z, y);
  mg_struct_sample(st, 0, s1, 0.0, Yc, z2, y2);
  check_rel("reciprocity lateral(s4, right | vertical s1, left)", y[0], z2[0], 1e-10);
  check_true("eccentric vertical load couples into lateral", fabs(y[0]) > 0);
  free(Ya), free(Yb), free(Yc);
  // distributed load vs averaged sample (same operator), straddling a support
  double s3 = 41.3 + 0.4;
  Ya = static_response(st, 0, s3, len, 1.0, 0.0);
  Yb = static_response(st, 1, s1, 0.0, 1.0, 0.0);
  mg_struct_sample(st, 1, s1, 0.0, Ya, z, NULL);
  mg_struct_sample(st, 0, s3, len, Yb, z2, NULL);
  check_rel("reciprocity distributed load vs averaged sample", z[0], z2[0], 1e-10);
  // derivative of the averaged sample by central differences
  double zp[3], zm[3], h = 1e-3;
  mg_struct_sample(st, 0, s1 + h, len, Ya, zp, NULL);
  mg_struct_sample(st, 0, s1 - h, len, Ya, zm, NULL);
  mg_struct_sample(st, 0, s1, len, Ya, z, NULL);
  check_rel("averaged d/ds vs central difference", z[1], (zp[0] - zm[0]) / (2 * h), 1e-6);
  mg_struct_sample(st, 0, s1 + 0.37, 0.0, Ya, zp, NULL);
  mg_struct_sample(st, 0, s1 + 0.37 - 2 * h, 0.0, Ya, zm, NULL);
  mg_struct_sample(st, 0, s1 + 0.37 - h, 0.0, Ya, z, NULL);
  check_rel("point d/ds vs central difference", z[1], (zp[0] - zm[0]) / (2 * h), 1e-6);
  free(Ya), free(Yb);
  mg_struct_free(st);
}

static void modal_distributed(void) {
  mgStructSpec sp;
  mgStructure* st = NULL;
  char err[256];
  mg_struct_spec_default(&sp);
  sp.nspan = 2;
  sp.span[0] = (mgStructSpan){.length = 24.8, .EI = 2.1e10, .mass = 3100, .nmodes = 8};
  sp.span[1] = (mgStructSpan){.length = 31.2, .EI = 2.6e10, .mass = 3400, .nmodes = 6};
  if (mg_struct_compile(&sp, &st, err, sizeof(err)) != MG_OK) {
    printf("%s\n", err);
    check_true("compile modal spans", 0);
    return;
  }
  int n = mg_struct_ndof(st);
  double q0[14] = {0}, q[14], s = 24.8 + 0.63;
  mg_struct_load(st, 0, s, 0.0, 1.0e5, 0.0, q0);
  double prev = 1e300;
  int mono = 1;
  for (int k = 0; k < 3; k++) {
    double len = 1.0 / pow(10.0, k), d = 0, nrm = 0;
    for (int i = 0; i < n; i++) q[i] = 0;
    mg_struct_load(st, 0, s, len, 1.0e5, 0.0, q);
    for (int i = 0; i < n; i++) d += (q[i] - q0[i]) * (q[i] - q0[i]), nrm += q0[i] * q0[i];
    d = sqrt(d / nrm);
    printf("distributed vs point, len = %g m: relative difference %.3e\n", len, d);
    if (!(d < prev / 50)) mono = 0;  // ~ len^2
    prev = d;
  }
  check_true("distributed -> point as len -> 0 (order 2)", mono);
  check_abs("distributed vs point at len = 0.01 m", prev, 0.0, 1e-5);
  // straddling a support: analytic vs midpoint quadrature of q sin(j pi xi)
  double len = 4.2, x1 = s - len / 2, qz = 1.0e5 / len;
  for (int i = 0; i < n; i++) q[i] = 0;
  mg_struct_load(st, 0, s, len, 1.0e5, 0.0, q);
  double ref0 = 0, ref1 = 0;  // span 1 mode 3 and span 2 mode 2
  int N = 200000;
  for (int i = 0; i < N; i++) {
    double x = x1 + (i + 0.5) * len / N;
    if (x < 24.8)
      ref0 += qz * sin(3 * M_PI * x / 24.8) * len / N;
    else
      ref1 += qz * sin(2 * M_PI * (x - 24.8) / 31.2) * len / N;
  }
  check_rel("straddling load: span 1 mode 3 force vs quadrature", q[2], ref0, 1e-8);
  check_rel("straddling load: span 2 mode 2 force vs quadrature", q[9], ref1, 1e-8);
  // averaged deflection vs quadrature of the point samples
  double Y[14];
  for (int i = 0; i < n; i++) Y[i] = 1e-3 * sin(1.7 * i + 0.3);
  double z[3], zq = 0, zz[3];
  mg_struct_sample(st, 0, s, len, Y, z, NULL);
  for (int i = 0; i < 20000; i++) {
    mg_struct_sample(st, 0, x1 + (i + 0.5) * len / 20000, 0.0, Y, zz, NULL);
    zq += zz[0] / 20000;
  }
  check_rel("averaged deflection (eq. 38) vs quadrature", z[0], zq, 1e-7);
  mg_struct_free(st);
}

/* depth law against its documented formula: the same girder with explicit
 * stations at every element midpoint carrying hand-scaled properties */
static void depth_law(void) {
  double L1 = 42.0, L2 = 56.0, hp = 5.1, hm = 2.7, p = 2.3, le = 3.5;
  mgStructSpec a, b;
  mgStructure *sa = NULL, *sb = NULL;
  char err[256];
  mg_struct_spec_default(&a);
  a.kind = MG_STRUCT_FE_GIRDER;
  a.nspan = 2;
  a.span[0].length = L1, a.span[1].length = L2;
  a.element_length = le;
  a.nsec = 1;
  uniform_section(&a.sec[0], 3.3e10, 5.5, 18.0, 9.0, 1.35e10, 2600);
  a.sec[0].A = 7.2, a.sec[0].mass_extra = 9000;
  a.depth = (mgStructDepthLaw){1, hp, hm, p};
  mg_struct_spec_span_supports(&a);
  b = a;
  b.depth.enabled = 0;
  b.nsec = 0;
  // element midpoints: 12 elements of 3.5 m in span 1, 16 in span 2
  for (int k = 0; k < 2; k++) {
    double x0 = k ? L1 : 0.0, L = k ? L2 : L1;
    int ne = (int)ceil(L / le - 1e-9);
    for (int e = 0; e < ne; e++) {
      double xi = (e + 0.5) / ne, x = x0 + xi * L;
      int pier = xi < 0.5 ? (k == 1) : (k == 0);  // the middle support
      double d = xi < 0.5 ? 1 - 2 * xi : 2 * xi - 1, h = hm + (pier ? (hp - hm) * d * d : 0.0);
      double r = h / hm;
      mgStructSection* s = &b.sec[b.nsec++];
      *s = a.sec[0];
      s->x = x, s->A *= r, s->Iz *= r, s->mass_extra *= r, s->J *= r * r, s->Iy *= pow(r, p);
      s->Ip = (a.sec[0].Iy + a.sec[0].Iz) * pow(r, p);
    }
  }
  int ra = mg_struct_compile(&a, &sa, err, sizeof(err));
  int rb = mg_struct_compile(&b, &sb, err, sizeof(err));
  check_true("compile depth law and explicit stations", ra == MG_OK && rb == MG_OK);
  if (sa && sb) {
    double* Ya = static_response(sa, 0, 47.3, 0.0, 1e6, 2e5);
    double* Yb = static_response(sb, 0, 47.3, 0.0, 1e6, 2e5);
    double za[3], zb[3], ya[3], yb[3];
    mg_struct_sample(sa, 0, 61.7, 0.0, Ya, za, ya);
    mg_struct_sample(sb, 0, 61.7, 0.0, Yb, zb, yb);
    check_rel("depth law: vertical deflection = explicit stations", za[0], zb[0], 1e-12);
    check_rel("depth law: lateral deflection = explicit stations", ya[0], yb[0], 1e-12);
    check_rel("depth law: omega1 = explicit stations", mg_struct_omega(sa, 0, NULL),
              mg_struct_omega(sb, 0, NULL), 1e-12);
    // and the haunch stiffens: less deflection than the uniform h_mid girder
    mgStructSpec c = a;
    mgStructure* sc = NULL;
    c.depth.enabled = 0;
    mg_struct_compile(&c, &sc, err, sizeof(err));
    double* Yc = static_response(sc, 0, 47.3, 0.0, 1e6, 2e5);
    double zc[3];
    mg_struct_sample(sc, 0, 61.7, 0.0, Yc, zc, NULL);
    check_true("haunched girder deflects less than the uniform one", za[0] < zc[0]);
    free(Ya), free(Yb), free(Yc);
    mg_struct_free(sc);
  }
  mg_struct_free(sa);
  mg_struct_free(sb);
}

int main(void) {
  three_span();
  depth_law();
  torsion();
  reciprocity();
  modal_distributed();
  return mg_check_done();
}
