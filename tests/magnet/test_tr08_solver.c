/* TR08 magnet kernels: the built-in path (MG_TR08_BUILTIN) gives the
 * results of the LAPACK path (MG_TR08_LAPACK, the second method): forces,
 * flux linkages, inductances and dpsi/ds of the fine and coarse models at a
 * saturating, unequal-gap point (Newton tolerance 1e-13: to round-off), and
 * the right-hand sides along 300 warm-started steps of a ride (the default
 * tolerance 1e-10). Fine: the same banded Cholesky written out. Coarse: the
 * groups' cells solved one by one (tr08_cell.c: its own Newton, tridiagonal
 * L D L^T) against the cells as one network through dpbtrf/dpbtrs, so the
 * ride differs by the Newton tolerance, not only by round-off. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "maglev/status.h"
#include "maglev/tr08_magnet.h"

static double rel(double a, double b) { return fabs(a - b) / fmax(fabs(b), 1e-300); }

int main(void) {
  for (int bow = 0; bow < 2; bow++) {
    mgTr08MagnetParams p, q;
    mg_tr08_magnet_defaults(&p, bow);
    p.newton_tol = 1e-13;
    q = p;
    q.band_solver = MG_TR08_BUILTIN;
    char err[256];
    mgTr08Fine *wa, *wb;
    mgTr08Coarse *ca, *cb;
    mg_tr08_fine_create(&p, &wa, err, sizeof err);
    mg_tr08_fine_create(&q, &wb, err, sizeof err);
    mg_tr08_coarse_create(&p, &ca, err, sizeof err);
    mg_tr08_coarse_create(&q, &cb, err, sizeof err);
    int np = p.npole, ng = p.ngroup;
    double cur[3] = {31.7, 19.4, 26.2}, s[14];
    for (int k = 0; k < 14; k++) s[k] = 0.0097 + 0.0011 * cos(1.9 * k);
    double fa[14], fb[14], pa[3], pb[3], La[9], Lb[9], da[42], db[42];
    mgTr08Result ra = {.force = fa, .psi = pa, .L = La, .dpsi_ds = da};
    mgTr08Result rb = {.force = fb, .psi = pb, .L = Lb, .dpsi_ds = db};
    double worst = 0;
    mg_tr08_fine_static(wa, cur, s, &ra);
    mg_tr08_fine_static(wb, cur, s, &rb);
    for (int k = 0; k < np; k++) worst = fmax(worst, rel(fb[k], fa[k]));
    for (int g = 0; g < ng; g++) worst = fmax(worst, rel(pb[g], pa[g]));
    for (int k = 0; k < ng * ng; k++) worst = fmax(worst, fabs(Lb[k] - La[k]) / La[0]);
    for (int k = 0; k < ng * np; k++) worst = fmax(worst, fabs(db[k] - da[k]) / fabs(da[0]));
    char what[160];
    snprintf(what, sizeof what, "%s fine: built-in vs LAPACK (max relative difference)",
             bow ? "bow" : "standard");
    check_abs(what, worst, 0, 1e-12);
    worst = 0;
    mg_tr08_coarse_static(ca, cur, s, &ra);
    mg_tr08_coarse_static(cb, cur, s, &rb);
    for (int g = 0; g < ng; g++)
      worst = fmax(worst, fmax(rel(fb[g], fa[g]),
                               fmax(rel(pb[g], pa[g]), rel(Lb[g * (ng + 1)], La[g * (ng + 1)]))));
    snprintf(what, sizeof what, "%s coarse: built-in vs LAPACK (max relative difference)",
             bow ? "bow" : "standard");
    check_abs(what, worst, 0, 1e-12);
    /* a ride */
    worst = 0;
    double U[3] = {50, 47, 52}, sd[14], dIa[3], dIb[3], Ia[3], Ib[3];
    for (int n = 0; n < 300; n++) {
      double t = 1e-3 * n;
      for (int k = 0; k < 14; k++) {
        s[k] = 0.010 + 0.0015 * sin(31.4 * t + 0.37 * k);
        sd[k] = 0.0015 * 31.4 * cos(31.4 * t + 0.37 * k);
      }
      for (int g = 0; g < ng; g++) cur[g] = 22.9 + 2 * sin(17 * t + g);
      mg_tr08_fine_deriv(wa, cur, U, s, sd, dIa, Ia, fa);
      mg_tr08_fine_deriv(wb, cur, U, s, sd, dIb, Ib, fb);
      for (int g = 0; g < ng; g++) worst = fmax(worst, fabs(dIb[g] - dIa[g]) / (fabs(dIa[g]) + 1));
      for (int k = 0; k < np; k++) worst = fmax(worst, rel(fb[k], fa[k]));
    }
    snprintf(what, sizeof what, "%s fine: 300 ride steps, built-in vs LAPACK (dIm/dt, forces)",
             bow ? "bow" : "standard");
    check_abs(what, worst, 0, 1e-9);
    /* the same ride for the coarse model at the default tolerance */
    mgTr08MagnetParams pc = p, qc = q;
    pc.newton_tol = qc.newton_tol = 1e-10;
    mgTr08Coarse *c1, *c2;
    mg_tr08_coarse_create(&pc, &c1, err, sizeof err);
    mg_tr08_coarse_create(&qc, &c2, err, sizeof err);
    worst = 0;
    double sg[3], sgd[3];
    for (int n = 0; n < 300; n++) {
      double t = 1e-3 * n;
      for (int g = 0; g < ng; g++) {
        sg[g] = 0.010 + 0.0015 * sin(31.4 * t + 1.13 * g);
        sgd[g] = 0.0015 * 31.4 * cos(31.4 * t + 1.13 * g);
        cur[g] = 22.9 + 2 * sin(17 * t + g);
      }
      mg_tr08_coarse_deriv(c1, cur, U, sg, sgd, dIa, Ia, fa);
      mg_tr08_coarse_deriv(c2, cur, U, sg, sgd, dIb, Ib, fb);
      for (int g = 0; g < ng; g++) {
        worst = fmax(worst, fabs(dIb[g] - dIa[g]) / (fabs(dIa[g]) + 1));
        worst = fmax(worst, rel(fb[g], fa[g]));
        worst = fmax(worst, rel(Ib[g], Ia[g]));
      }
    }
    snprintf(what, sizeof what,
             "%s coarse: 300 ride steps, cells vs LAPACK network (dIm/dt, Ic, forces)",
             bow ? "bow" : "standard");
    check_abs(what, worst, 0, 1e-9);
    mg_tr08_coarse_free(c1);
    mg_tr08_coarse_free(c2);
    mg_tr08_fine_free(wa);
    mg_tr08_fine_free(wb);
    mg_tr08_coarse_free(ca);
    mg_tr08_coarse_free(cb);
  }
  return mg_check_done();
}
