/* maglev CLI: linear analysis of a model and its text/JSON reports
 * (shared by `maglev linear` and `maglev check`). */
#ifndef MAGLEV_TOOLS_LINEAR_REPORT_H
#define MAGLEV_TOOLS_LINEAR_REPORT_H

#include <stddef.h>
#include <stdio.h>

#include "maglev/linear.h"
#include "maglev/equilibrium.h"
#include "maglev/magnet_theory.h"
#include "maglev/model.h"
#include "maglev/modes_named.h"

typedef struct mgLinearReport {
  mgEquilibriumInfo eq;
  int n;
  double* A;          /* (n x n) column-major */
  mgMode* modes;
  int nmodes;
  double *wr, *wi;    /* (n) eigenvalues */
  double tol;         /* 1/s, real part above which an eigenvalue is unstable */
  int nunstable;
  int* unstable;      /* (n) indices into wr/wi */
  int ntheory;
  mgMagnetTheory* theory; /* single-pole magnet estimates */
  int* theory_mag;        /* magnet unit of each */
  mgModeLabel* labels;    /* (nmodes) readable names, NULL when they failed */
  int nmarginal;          /* modes with Re >= -tol (zeros included; --strict) */
} mgLinearReport;

/* Equilibrium, linearisation and modes. Returns 0, or -1 with err. */
int mg_cli_linear_analyse(const mgModel* m, mgData* d, int method, int sort, mgLinearReport* r,
                          char* err, size_t errsz);
void mg_cli_linear_report_free(mgLinearReport* r);
void mg_cli_linear_write_text(FILE* f, const mgModel* m, const mgLinearReport* r);
/* JSON members (no braces): "equilibrium", "states", "modes", "unstable", "magnets" */
void mg_cli_linear_write_json(FILE* f, const mgModel* m, const mgLinearReport* r);
/* "warning: unstable eigenvalues ..." lines */
void mg_cli_linear_warn(FILE* f, const mgModel* m, const mgLinearReport* r);

#endif
