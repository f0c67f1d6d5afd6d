/* peers_export_structure: write the guideway structure of a maglev model
 * file as plain text for the SciPy and Octave peers of bench/peers (they
 * use maglev's FE girder instead of re-assembling it).
 *
 *   peers_export_structure MODEL.yaml OUTDIR [--set name=value]...
 *
 * Public API only: mg_spec_load (spec.h), mg_struct_compile,
 * mg_struct_system, mg_struct_sample, mg_struct_load (structure.h). Files:
 *   info.txt       ndof nline nelem length
 *   M.txt C.txt K.txt   (ndof x ndof) dense system matrices, kg, N s/m, N/m
 *   nodes.txt      (nelem + 1) m, element ends
 *   lines.txt      one line per guideway line: name ey ez (m)
 *   outputs.txt    one line per output point: name line s (m)
 *   line<k>_z.txt, line<k>_y.txt   (4 nelem x ndof): vertical / lateral
 *                  displacement of line k (structure axes, z down, y right)
 *                  per unit DOF, as a cubic in dx = s - nodes[e] on element
 *                  e: rows 4e + j hold the coefficient of dx^j.
 * The element ends follow the documented mesh rule (docs/structure-format.md:
 * breakpoints at span ends and supports, each segment divided uniformly into
 * ceil(length / element_length) elements). The cubics are fitted from
 * mg_struct_sample and then checked against mg_struct_sample (value, d/ds,
 * d2/ds2) and mg_struct_load at points inside every element; the largest
 * relative deviations are printed and a deviation above 1e-9 is an error, so
 * a wrong mesh cannot pass unnoticed. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "maglev/band.h"
#include "maglev/spec.h"
#include "maglev/status.h"
#include "maglev/structure.h"

static int cmp_dbl(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

/* element ends of an FE girder by the documented mesh rule (nodes has room
 * for the result; returns the number of nodes) */
static int fe_nodes(const mgStructSpec* sp, double L, double* nodes, int cap) {
  double bp[2 * MG_STRUCT_MAXSPAN + MG_STRUCT_MAXSUP + 2], x = 0, tol = 1e-9 * L;
  int nbp = 0;
  bp[nbp++] = 0;
  for (int k = 0; k < sp->nspan; k++) bp[nbp++] = (x += sp->span[k].length);
  for (int i = 0; i < sp->nsup; i++) bp[nbp++] = fmin(fmax(sp->sup[i].x, 0.0), L);
  qsort(bp, (size_t)nbp, sizeof(double), cmp_dbl);
  int m = 0;
  for (int i = 0; i < nbp; i++)
    if (m == 0 || bp[i] - bp[m - 1] > tol) bp[m++] = bp[i];
  int n = 0;
  nodes[n++] = 0;
  for (int i = 0; i + 1 < m; i++) {
    int ne = (int)ceil((bp[i + 1] - bp[i]) / sp->element_length - 1e-9);
    for (int e = 1; e <= ne && n < cap; e++)
      nodes[n++] = e == ne ? bp[i + 1] : bp[i] + (bp[i + 1] - bp[i]) * e / ne;
  }
  return n;
}

static FILE* open_out(const char* dir, const char* name) {
  char path[1024];
  snprintf(path, sizeof(path), "%s/%s", dir, name);
  FILE* f = fopen(path, "w");
  if (!f) fprintf(stderr, "peers_export_structure: cannot write %s\n", path);
  return f;
}

static int write_dense(const char* dir, const char* name, int n, int kd, int ldab,
                       const double* ab) {
  FILE* f = open_out(dir, name);
  if (!f) return -1;
  for (int i = 0; i < n; i++) {
    for (int j = 0; j < n; j++)
      fprintf(f, j ? " %.17g" : "%.17g", abs(i - j) <= kd ? mgu_band_get(kd, ldab, ab, i, j) : 0.0);
    fputc('\n', f);
  }
  return fclose(f);
}

int main(int argc, char** argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: peers_export_structure MODEL.yaml OUTDIR [--set name=value]...\n");
    return 2;
  }
  const char* set[64];
  int nset = 0;
  for (int i = 3; i < argc; i++) {
    if (strcmp(argv[i], "--set") == 0 && i + 1 < argc && nset < 64) {
      set[nset++] = argv[++i];
    } else {
      fprintf(stderr, "peers_export_structure: unknown argument '%s'\n", argv[i]);
      return 2;
    }
  }
  char err[1024];
  mgSpec* spec = mg_spec_load(argv[1], nset, set, err, sizeof(err));
  if (!spec) {
    fprintf(stderr, "%s\n", err);
    return 3;
  }
  const mgStructSpec* sp = spec->track.structure;
  if (!sp || sp->kind != MG_STRUCT_FE_GIRDER) {
    fprintf(stderr, "peers_export_structure: %s has no fe_girder structure\n", argv[1]);
    mg_spec_free(spec);
    return 3;
  }
  mgStructure* st = NULL;
  if (mg_struct_compile(sp, &st, err, sizeof(err)) != MG_OK) {
    fprintf(stderr, "structure: %s\n", err);
    mg_spec_free(spec);
    return 3;
  }
  mkdir(argv[2], 0777);
  const char* dir = argv[2];
  int n = mg_struct_ndof(st), nl = mg_struct_nline(st);
  double L = mg_struct_length(st);
  int cap = 100000;
  double* nodes = malloc((size_t)cap * sizeof(double));
  double* Y = calloc((size_t)n, sizeof(double));
  double* cz = malloc((size_t)4 * n * sizeof(double));
  double* cy = malloc((size_t)4 * n * sizeof(double));
  double* f = malloc((size_t)n * sizeof(double));
  if (!nodes || !Y || !cz || !cy || !f) return 1;
  int nn = fe_nodes(sp, L, nodes, cap), ne = nn - 1, rc = 0;

  mgBandSystem sys;
  mg_struct_system(st, &sys);
  rc |= write_dense(dir, "M.txt", n, sys.kd, sys.ldab, sys.M);
  rc |= write_dense(dir, "C.txt", n, sys.kd, sys.ldab, sys.C);
  rc |= write_dense(dir, "K.txt", n, sys.kd, sys.ldab, sys.K);
  FILE* fi = open_out(dir, "info.txt");
  FILE* fn = open_out(dir, "nodes.txt");
  FILE* fl = open_out(dir, "lines.txt");
  FILE* fo = open_out(dir, "outputs.txt");
  if (!fi || !fn || !fl || !fo) return 5;
  fprintf(fi, "%d %d %d %.17g\n", n, nl, ne, L);
  for (int a = 0; a < nn; a++) fprintf(fn, "%.17g\n", nodes[a]);
  for (int k = 0; k < nl; k++)
    fprintf(fl, "%s %.17g %.17g\n", sp->line[k].name, sp->line[k].ey, sp->line[k].ez);
  for (int k = 0; k < sp->nout; k++)
    fprintf(fo, "%s %d %.17g\n", sp->out[k].name, sp->out[k].line, sp->out[k].s);
  rc |= fclose(fi) | fclose(fn) | fclose(fl) | fclose(fo);

  /* cubic coefficients per element from samples at dx = Le/4 and 3 Le/4:
   * w'' = 2 c2 + 6 c3 dx is linear, then w' and w give c1 and c0 */
  double dev_sample = 0, dev_load = 0;
  for (int k = 0; k < nl && rc == 0; k++) {
    char nz[64], ny[64];
    snprintf(nz, sizeof(nz), "line%d_z.txt", k);
    snprintf(ny, sizeof(ny), "line%d_y.txt", k);
    FILE* gz = open_out(dir, nz);
    FILE* gy = open_out(dir, ny);
    if (!gz || !gy) return 5;
    for (int e = 0; e < ne; e++) {
      double x0 = nodes[e], Le = nodes[e + 1] - x0, d1 = 0.25 * Le, d2 = 0.75 * Le;
      for (int i = 0; i < n; i++) {
        double za[3], ya[3], zb[3], yb[3];
        Y[i] = 1;
        mg_struct_sample(st, k, x0 + d1, 0, Y, za, ya);
        mg_struct_sample(st, k, x0 + d2, 0, Y, zb, yb);
        Y[i] = 0;
        double* c[2] = {&cz[i], &cy[i]};
        const double* a[2] = {za, ya};
        const double* b[2] = {zb, yb};
        for (int p = 0; p < 2; p++) {
          double c3 = (b[p][2] - a[p][2]) / (6 * (d2 - d1));
          double c2 = 0.5 * (a[p][2] - 6 * c3 * d1);
          double c1 = a[p][1] - 2 * c2 * d1 - 3 * c3 * d1 * d1;
          double c0 = a[p][0] - c1 * d1 - c2 * d1 * d1 - c3 * d1 * d1 * d1;
          c[p][0] = c0, c[p][n] = c1, c[p][2 * n] = c2, c[p][3 * n] = c3;
        }
      }
      for (int j = 0; j < 4; j++) {
        for (int i = 0; i < n; i++) {
          fprintf(gz, i ? " %.17g" : "%.17g", cz[j * n + i]);
          fprintf(gy, i ? " %.17g" : "%.17g", cy[j * n + i]);
        }
        fputc('\n', gz);
        fputc('\n', gy);
      }
      /* check: value and derivatives at 5 inner points, loads at the same;
       * deviations relative to the largest entry over the DOFs */
      for (int q = 1; q <= 5; q++) {
        double dx = Le * (0.0137 + 0.2431 * (q - 1)), s = x0 + dx;
        for (int p = 0; p < 2; p++) {
          const double* c = p == 0 ? cz : cy;
          double dmax[3] = {0, 0, 0}, rmax[3] = {1e-300, 1e-300, 1e-300};
          for (int i = 0; i < n; i++) {
            double z[3], y[3];
            Y[i] = 1;
            mg_struct_sample(st, k, s, 0, Y, z, y);
            Y[i] = 0;
            const double* r = p == 0 ? z : y;
            double c0 = c[i], c1 = c[n + i], c2 = c[2 * n + i], c3 = c[3 * n + i];
            double v[3] = {c0 + dx * (c1 + dx * (c2 + dx * c3)), c1 + dx * (2 * c2 + 3 * c3 * dx),
                           2 * c2 + 6 * c3 * dx};
            for (int dd = 0; dd < 3; dd++) {
              dmax[dd] = fmax(dmax[dd], fabs(v[dd] - r[dd]));
              rmax[dd] = fmax(rmax[dd], fabs(r[dd]));
            }
          }
          for (int dd = 0; dd < 3; dd++) dev_sample = fmax(dev_sample, dmax[dd] / rmax[dd]);
          memset(f, 0, (size_t)n * sizeof(double));
          mg_struct_load(st, k, s, 0, p == 0 ? 1.0 : 0.0, p == 1 ? 1.0 : 0.0, f);
          double fm = 1e-300, dm = 0;
          for (int i = 0; i < n; i++) {
            double v = c[i] + dx * (c[n + i] + dx * (c[2 * n + i] + dx * c[3 * n + i]));
            dm = fmax(dm, fabs(v - f[i]));
            fm = fmax(fm, fabs(f[i]));
          }
          dev_load = fmax(dev_load, dm / fm);
        }
      }
    }
    rc |= fclose(gz) | fclose(gy);
  }
  printf("exported %s: %d DOF, %d lines, %d elements, %.6g m -> %s\n", argv[1], n, nl, ne, L, dir);
  printf("check: cubic tables vs mg_struct_sample: max relative deviation %.3g (tolerance 1e-9)\n",
         dev_sample);
  printf("check: cubic tables vs mg_struct_load:   max relative deviation %.3g (tolerance 1e-9)\n",
         dev_load);
  if (dev_sample > 1e-9 || dev_load > 1e-9) {
    fprintf(stderr, "peers_export_structure: tables do not reproduce the structure\n");
    rc = 4;
  }
  free(nodes), free(Y), free(cz), free(cy), free(f);
  mg_struct_free(st);
  mg_spec_free(spec);
  return rc ? (rc == 4 ? 4 : 5) : 0;
}
