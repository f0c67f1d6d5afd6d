/* Track macro profile: a clothoid's curvature varies linearly with chainage
 * and its position matches the Fresnel series; a circular curve's geometry
 * is exact (constant distance to the centre, heading = s/R); vertical
 * curves and superelevation ramps; the shipped curved-track example. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "maglev/track_geometry.h"

int main(void) {
  const double L = 237.5, R = 3812.5, Lc = 612.3;
  mgGeomElement el[4] = {{MG_GEOM_STRAIGHT, 150.0, 0, 0},
                         {MG_GEOM_CLOTHOID, L, R, 1},
                         {MG_GEOM_CURVE, Lc, R, 1},
                         {MG_GEOM_CLOTHOID, L, 0, 0}};
  mgGeomVertical ve[2] = {{MG_GEOM_GRADIENT, 300, 0.0125}, {MG_GEOM_VCURVE, 400, -0.0075}};
  mgGeomRamp ra[1] = {{150.0, L, 0.0, 0.105}};
  mgGeomSpec sp;
  memset(&sp, 0, sizeof(sp));
  sp.s0 = 1000.0;
  sp.x0 = 12.5;
  sp.y0 = -3.25;
  sp.z0 = 7.0;
  sp.heading0 = 0.3;
  sp.nh = 4;
  sp.h = el;
  sp.nv = 2;
  sp.v = ve;
  sp.nramp = 1;
  sp.ramp = ra;
  for (int i = 0; i < 1; i++) ra[i].start += sp.s0;
  char err[256];
  mgGeometry* g = mg_geom_create(&sp, err, sizeof(err));
  if (!check_true("geometry compiled", g != NULL)) {
    printf("  %s\n", err);
    return mg_check_done();
  }
  /* clothoid: curvature linear, dk = 1/(R L) */
  double s1 = sp.s0 + 150.0, emax = 0;
  mgGeomPoint p;
  for (int i = 0; i <= 50; i++) {
    double t = L * i / 50.0;
    mg_geom_eval(g, s1 + t, &p);
    emax = fmax(emax, fabs(p.curvature - t / (R * L)));
  }
  check_abs("clothoid curvature linear in chainage (1/m)", emax, 0, 1e-15);
  mg_geom_eval(g, s1 + 0.5 * L, &p);
  check_rel("clothoid dcurvature/ds = 1/(R L)", p.dcurvature, 1 / (R * L), 1e-12);
  /* clothoid position vs the Fresnel series in the local frame of its start */
  double xs, ys;
  {
    mgGeomPoint q;
    mg_geom_eval(g, s1, &q);
    xs = q.x;
    ys = q.y;
  }
  double t = 0.8 * L, A2 = R * L;
  mg_geom_eval(g, s1 + t, &p);
  double c = cos(sp.heading0), sn = sin(sp.heading0);
  double lx = (p.x - xs) * c + (p.y - ys) * sn, ly = -(p.x - xs) * sn + (p.y - ys) * c;
  double rx = t - pow(t, 5) / (40 * A2 * A2) + pow(t, 9) / (3456 * pow(A2, 4));
  double ry = pow(t, 3) / (6 * A2) - pow(t, 7) / (336 * pow(A2, 3)) + pow(t, 11) / (42240 * pow(A2, 5));
  check_abs("clothoid x vs Fresnel series (m)", lx, rx, 1e-9);
  check_abs("clothoid y vs Fresnel series (m)", ly, ry, 1e-9);
  check_abs("clothoid heading = t^2/(2 R L) (rad)", p.heading - sp.heading0, t * t / (2 * A2), 1e-13);
  /* circular curve: constant distance R to the centre, heading linear */
  double s2 = s1 + L;
  mgGeomPoint a;
  mg_geom_eval(g, s2, &a);
  double cx = a.x - R * sin(a.heading), cy = a.y + R * cos(a.heading), dmax = 0, hmax = 0;
  for (int i = 0; i <= 40; i++) {
    double u = Lc * i / 40.0;
    mg_geom_eval(g, s2 + u, &p);
    dmax = fmax(dmax, fabs(hypot(p.x - cx, p.y - cy) - R));
    hmax = fmax(hmax, fabs(p.heading - (a.heading + u / R)));
    if (fabs(p.curvature - 1 / R) > 1e-16) dmax = 1;
  }
  check_abs("circular curve: distance to the centre - R (m)", dmax, 0, 1e-9);
  check_abs("circular curve: heading = heading0 + s/R (rad)", hmax, 0, 1e-14);
  check_rel("curve entry heading = L/(2R) after the clothoid", a.heading - sp.heading0, L / (2 * R), 1e-13);
  /* second clothoid returns to a straight */
  mg_geom_eval(g, s2 + Lc + L, &p);
  check_abs("exit curvature 0", p.curvature, 0, 1e-16);
  check_rel("exit heading = L/R + Lc/R", p.heading - sp.heading0, L / R + Lc / R, 1e-12);
  /* beyond the end: tangent extrapolation, rc 1 */
  mgGeomPoint q;
  check_true("beyond the end: return 1", mg_geom_eval(g, s2 + Lc + L + 10, &q) == 1);
  check_abs("beyond the end: tangent continuation (m)", hypot(q.x - p.x, q.y - p.y), 10, 1e-9);
  /* vertical: gradient then parabolic curve */
  mg_geom_eval(g, sp.s0 + 150, &p);
  check_abs("gradient: z = z0 + g s (m)", p.z, 7.0 + 0.0125 * 150, 1e-12);
  double vc = (-0.0075 - 0.0125) / 400;
  mg_geom_eval(g, sp.s0 + 300 + 250, &p);
  check_abs("vertical curve: z (m)", p.z, 7.0 + 0.0125 * 300 + 0.0125 * 250 + 0.5 * vc * 250 * 250, 1e-12);
  check_abs("vertical curve: grade", p.grade, 0.0125 + vc * 250, 1e-15);
  check_rel("vertical curve: d2z/ds2", p.vcurvature, vc, 1e-12);
  mg_geom_eval(g, sp.s0 + 900, &p);
  check_abs("after the last element: end grade continues", p.grade, -0.0075, 1e-15);
  /* superelevation ramp and hold */
  mg_geom_eval(g, s1 + 0.25 * L, &p);
  check_abs("superelevation ramp (rad)", p.superelevation, 0.25 * 0.105, 1e-15);
  check_rel("superelevation d/ds", p.dsuperelevation, 0.105 / L, 1e-12);
  mg_geom_eval(g, s2 + 100, &p);
  check_abs("superelevation held after the ramp", p.superelevation, 0.105, 0);
  mg_geom_free(g);
  /* the shipped example loads and closes its curve consistently */
  g = mg_geom_load(MG_SOURCE_DIR "/models/track/curved_track.yaml", err, sizeof(err));
  if (check_true("models/track/curved_track.yaml loads", g != NULL)) {
    double a0, a1;
    mg_geom_range(g, &a0, &a1);
    check_abs("example: length (m)", a1 - a0, 2300, 1e-12);
    mg_geom_eval(g, a1, &p);
    check_rel("example: final heading = 250/4000 + 800/4000", p.heading, 0.0625 + 0.2, 1e-12);
    mg_geom_eval(g, 1200, &p);
    check_rel("example: curve curvature", p.curvature, 1 / 4000.0, 1e-12);
    check_abs("example: superelevation in the curve", p.superelevation, 0.12, 1e-15);
    mg_geom_free(g);
  } else {
    printf("  %s\n", err);
  }
  return mg_check_done();
}
