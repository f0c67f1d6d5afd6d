/* One conformance test run against every structure type object (modal
 * spans, FE girder, FE girder reduced to 40 modes): load/sample reciprocity
 * through the static solution, averaged-sample derivatives against central
 * differences, len -> 0 limit, loads beyond the ends, argument errors. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "guideway/struct_testutil.h"
#include "maglev/status.h"

static double* respond(const mgStructure* st, int line, double s, double len, double Fz,
                       double Fy) {
  int n = mg_struct_ndof(st);
  double* f = calloc((size_t)n, sizeof(double));
  double* w = malloc(mg_struct_static_work(st) * sizeof(double));
  mg_struct_load(st, line, s, len, Fz, Fy, f);
  mg_struct_static_solve(st, f, w);
  free(w);
  return f;
}

static void conform(const char* label, const mgStructure* st, const double frac[3]) {
  char what[160];
  int n = mg_struct_ndof(st), nl = mg_struct_nline(st);
  double L = mg_struct_length(st), s1 = frac[0] * L, s2 = frac[1] * L, len = 0.043 * L;
  int l2 = nl > 1 ? 1 : 0;
  double z1[3], z2[3], y1[3], y2[3];
  // reciprocity, point and distributed/averaged
  for (int d = 0; d < 2; d++) {
    double ln = d ? len : 0.0;
    double* Ya = respond(st, 0, s1, ln, 1.0, 0.0);
    double* Yb = respond(st, l2, s2, ln, 1.0, 0.0);
    mg_struct_sample(st, l2, s2, ln, Ya, z1, y1);
    mg_struct_sample(st, 0, s1, ln, Yb, z2, y2);
    snprintf(what, sizeof(what), "%s: reciprocity (%s)", label,
             d ? "distributed/averaged" : "point");
    check_rel(what, z1[0], z2[0], 1e-9);
    snprintf(what, sizeof(what), "%s: response is not trivially zero", label);
    check_true(what, fabs(z1[0]) > 0);
    free(Ya), free(Yb);
  }
  // derivatives of point and averaged samples vs central differences
  double* Y = respond(st, 0, s1, len, 1e6, 3e5);
  for (int d = 0; d < 2; d++) {
    double ln = d ? len : 0.0, h = 1e-4 * L, x = frac[2] * L, zp[3], zm[3], z0[3];
    mg_struct_sample(st, 0, x + h, ln, Y, zp, NULL);
    mg_struct_sample(st, 0, x - h, ln, Y, zm, NULL);
    mg_struct_sample(st, 0, x, ln, Y, z0, NULL);
    snprintf(what, sizeof(what), "%s: d/ds (%s) vs central difference", label,
             d ? "averaged" : "point");
    check_rel(what, z0[1], (zp[0] - zm[0]) / (2 * h), 1e-5);
    snprintf(what, sizeof(what), "%s: d2/ds2 (%s) vs central difference", label,
             d ? "averaged" : "point");
    check_rel(what, z0[2], (zp[1] - zm[1]) / (2 * h), 2e-3);
  }
  // len -> 0
  double* f0 = calloc((size_t)n, sizeof(double));
  double* f1 = calloc((size_t)n, sizeof(double));
  mg_struct_load(st, 0, s2, 0.0, 1.0, 0.0, f0);
  mg_struct_load(st, 0, s2, 1e-4 * L, 1.0, 0.0, f1);
  double dmax = 0, fmax_ = 0;
  for (int i = 0; i < n; i++)
    dmax = fmax(dmax, fabs(f1[i] - f0[i])), fmax_ = fmax(fmax_, fabs(f0[i]));
  // O((k len)^2) for the highest mode / shortest element
  snprintf(what, sizeof(what), "%s: distributed load -> point load (len = 1e-4 L)", label);
  check_abs(what, dmax / fmax_, 0.0, 1e-4);
  // beyond the ends: nothing
  memset(f1, 0, (size_t)n * sizeof(double));
  mg_struct_load(st, 0, -0.5 * len - 1e-9, len, 1.0, 1.0, f1);
  mg_struct_load(st, 0, L + 0.5 * len + 1e-9, len, 1.0, 1.0, f1);
  mg_struct_load(st, 0, L + 1.0, 0.0, 1.0, 1.0, f1);
  dmax = 0;
  for (int i = 0; i < n; i++) dmax = fmax(dmax, fabs(f1[i]));
  snprintf(what, sizeof(what), "%s: loads beyond the ends carry nothing", label);
  check_abs(what, dmax, 0.0, 0.0);
  mg_struct_sample(st, 0, L + 2.0, 0.0, Y, z1, y1);
  snprintf(what, sizeof(what), "%s: sample beyond the end is rigid ground", label);
  check_true(what, z1[0] == 0 && z1[1] == 0 && y1[0] == 0);
  snprintf(what, sizeof(what), "%s: bad line / negative length rejected", label);
  check_true(what, mg_struct_load(st, nl, s1, 0, 1, 0, f1) == MG_ERR_INPUT &&
                       mg_struct_sample(st, 0, s1, -1.0, Y, z1, y1) == MG_ERR_INPUT &&
                       mg_struct_sample(st, -1, s1, 0, Y, z1, y1) == MG_ERR_INPUT);
  snprintf(what, sizeof(what), "%s: frequencies positive and ascending", label);
  int ok = mg_struct_nfreq(st) > 0;
  for (int i = 1; i < mg_struct_nfreq(st); i++)
    ok &= mg_struct_omega(st, i, NULL) >= mg_struct_omega(st, i - 1, NULL) &&
          mg_struct_omega(st, 0, NULL) > 0;
  check_true(what, ok);
  snprintf(what, sizeof(what), "%s: DOF names", label);
  check_true(what, mg_struct_dof_name(st, 0) && mg_struct_dof_name(st, n - 1) &&
                       !mg_struct_dof_name(st, n));
  free(f0), free(f1), free(Y);
}

int main(void) {
  mgStructSpec sp;
  mgStructure* st = NULL;
  char err[256];
  // modal spans: 3 unequal spans
  mg_struct_spec_default(&sp);
  sp.nspan = 3;
  sp.span[0] = (mgStructSpan){.length = 44.8, .EI = 2.1e10, .mass = 3100, .nmodes = 30};
  sp.span[1] = (mgStructSpan){.length = 31.2, .EI = 2.6e10, .mass = 3400, .nmodes = 30};
  sp.span[2] = (mgStructSpan){.length = 19.7, .EI = 1.7e10, .mass = 2900, .nmodes = 30};
  if (mg_struct_compile(&sp, &st, err, sizeof(err)) == MG_OK)
    conform("modal_spans", st, (const double[3]){0.12, 0.27, 0.2});
  else
    check_true(err, 0);
  check_str("type name", mg_struct_type_name(st), "modal_spans");
  mg_struct_free(st);
  // FE girder with two offset lines
  mg_struct_spec_default(&sp);
  sp.kind = MG_STRUCT_FE_GIRDER;
  sp.nspan = 2;
  sp.span[0].length = 33.4, sp.span[1].length = 41.9;
  sp.element_length = 1.9;
  sp.nsec = 1;
  uniform_section(&sp.sec[0], 3.4e10, 6.2, 14.1, 8.3, 1.4e10, 2500);
  mg_struct_spec_span_supports(&sp);
  sp.nline = 2;
  sp.line[0] = (mgStructLine){"left", -2.05, -1.3};
  sp.line[1] = (mgStructLine){"right", 2.05, -1.3};
  st = NULL;
  if (mg_struct_compile(&sp, &st, err, sizeof(err)) == MG_OK)
    conform("fe_girder", st, (const double[3]){0.231, 0.687, 0.412});
  else
    check_true(err, 0);
  check_str("type name", mg_struct_type_name(st), "fe_girder");
  mg_struct_free(st);
  // the same girder reduced to its lowest 40 modes
  sp.nmodes_reduce = 40;
  st = NULL;
  if (mg_struct_compile(&sp, &st, err, sizeof(err)) == MG_OK)
    conform("fe_girder reduced", st, (const double[3]){0.231, 0.687, 0.412});
  else
    check_true(err, 0);
  mg_struct_free(st);
  return mg_check_done();
}
