/* maglev check FILE: recognise the kind of a file maglev reads and validate
 * it; for a model print its size, static loads and stability. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check_files.h"
#include "cli_common.h"
#include "commands.h"
#include "maglev/files.h"
#include "linear_report.h"
#include "maglev/data.h"
#include "maglev/model.h"
#include "maglev/equilibrium.h"
#include "maglev/status.h"

/* largest model (states) for the eigen-analysis in check: dense O(n^3) */
#define CHECK_LINEAR_MAX_STATES 600

/* linear analysis summary; the unstable eigenvalues as warnings on stderr.
 * Returns 0 when every mode is stable (Re < -tol), 1 with unstable or
 * marginal modes (zeros included), 2 when the analysis was skipped. */
static int check_linear(const mgModel* m) {
  if (m->z.nx > CHECK_LINEAR_MAX_STATES) {
    printf("linear analysis: skipped (%d states > %d; use maglev linear)\n", m->z.nx,
           CHECK_LINEAR_MAX_STATES);
    return 2;
  }
  mgData* d = mg_data_create(m);
  if (!d) {
    printf("linear analysis: skipped (out of memory)\n");
    return 2;
  }
  int res = 2;
  mgLinearReport rep;
  char err[1024];
  if (mg_cli_linear_analyse(m, d, MG_EQ_NEWTON, MG_MODE_SORT_REAL, &rep, err, sizeof(err))) {
    printf("linear analysis: skipped (%s; see maglev linear --equilibrium integrate)\n", err);
  } else {
    res = rep.nmarginal > 0;
    double mx = -INFINITY;
    int nzero = 0; /* |Re| and |Im| within the stability tolerance */
    for (int i = 0; i < rep.n; i++) {
      mx = fmax(mx, rep.wr[i]);
      nzero += fabs(rep.wr[i]) <= rep.tol && fabs(rep.wi[i]) <= rep.tol;
    }
    printf("linear analysis: %d eigenvalues, largest real part %.6g 1/s: %s\n", rep.n, mx,
           rep.nunstable ? "UNSTABLE" : "stable");
    if (nzero)
      printf("  %d eigenvalue%s at 0 (|lambda| <= %.3g): free coordinates without stiffness or "
             "states no equation feeds back on (e.g. unused gap integrators); counted as stable\n",
             nzero, nzero > 1 ? "s" : "", rep.tol);
    if (m->st && m->opt.solver.coupling == MG_COUPLING_PARTITIONED)
      printf("  partitioned coupling: the eigen-analysis covers the vehicles on a guideway at rest "
             "(the %d structure unknowns are not in it)\n",
             m->z.nsd);
    if (rep.nunstable) mg_cli_linear_warn(stderr, m, &rep);
    /* the modes at or right of the imaginary axis, named (readable modes) */
    for (int k = 0, shown = 0; k < rep.nmodes && shown < 20; k++) {
      const mgMode* md = &rep.modes[k];
      if (md->re < -rep.tol) continue;
      printf("  %s mode %.6g %+.6gi 1/s (%.4g Hz): %s\n", md->re > rep.tol ? "unstable" : "marginal",
             md->re, md->im, md->freq_hz, rep.labels ? rep.labels[k].text : "");
      shown++;
    }
  }
  mg_cli_linear_report_free(&rep);
  mg_data_free(d);
  return res;
}

static void help(void) {
  printf(
      "usage: maglev check FILE [--set name=value]... [--strict]\n\n"
      "Recognises the kind of FILE from its content and validates it: a model\n"
      "(below), an irregularity spec (loads it, synthesises a realisation and prints\n"
      "the rms of the PSD over its band and of the realisation), a track geometry\n"
      "file (range, end point, smallest radius), a PSD table (points, rms), an\n"
      "irregularity profile or a run's timeseries.csv (rows, range).\n\n"
      "For a model it prints the number of bodies, degrees of freedom and\n"
      "states (mechanical, magnet/controller/observer, sensor), the total mass,\n"
      "and the static load of every magnet point and contact point at the static\n"
      "equilibrium of the mechanics (Newton on the static equations with the\n"
      "magnet, controller and sensor states held at their initial values).\n\n"
      "Then the linear analysis of `maglev linear` (Newton equilibrium of the full\n"
      "state equations, linearisation, eigenvalues): a one-line summary, and a\n"
      "warning listing the unstable eigenvalues on stderr if there are any. It is\n"
      "skipped (with a note) above %d states or when Newton finds no equilibrium.\n"
      "Modes at or right of the imaginary axis are listed with their names (motion\n"
      "or subsystem, docs/linear-analysis.md).\n\n"
      "--strict: exit 4 when a mode is unstable or marginal (Re >= -tol, exact\n"
      "zeros included) or the linear analysis was skipped, for CI.\n",
      CHECK_LINEAR_MAX_STATES);
}

int cmd_check(int argc, char** argv) {
  static const char* const options[] = {"--set", "--strict", "--help", NULL};
  mgCliModelOpts o = {0};
  int strict = 0;
  for (int i = 1; i < argc; i++) {
    int r = mg_cli_take_set(argc, argv, &i, &o);
    if (r < 0) return MG_EXIT_USAGE;
    if (r) continue;
    if (strcmp(argv[i], "--strict") == 0) {
      strict = 1;
      continue;
    }
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      help();
      return MG_EXIT_OK;
    }
    if (mg_cli_take_model("check", argv[i], &o, options)) return MG_EXIT_USAGE;
  }
  if (!o.model) {
    fprintf(stderr, "usage: maglev check FILE [--set name=value]...\n");
    return MG_EXIT_USAGE;
  }
  char err[1024];
  int kind = mg_file_kind(o.model, err, sizeof(err));
  if (kind < 0 || kind == MG_FILE_UNKNOWN) {
    fprintf(stderr, "%s\n", err);
    return MG_EXIT_INPUT;
  }
  if (kind != MG_FILE_MODEL) {
    if (o.nset) {
      fprintf(stderr, "maglev check: %s is a %s: --set applies to models only\n", o.model,
              mg_file_kind_name(kind));
      return MG_EXIT_USAGE;
    }
    return mg_cli_check_file(o.model, kind);
  }
  mgModel* m = mg_model_load(o.model, o.nset, o.set, err, sizeof(err));
  if (!m) {
    fprintf(stderr, "%s\n", err);
    return MG_EXIT_INPUT;
  }
  const mgModelSizes* z = &m->z;
  int nroot = 0;
  for (int b = 0; b < z->nbody; b++) nroot += m->body_root[b] == b;
  int nzmag = 0;
  for (int u = 0; u < z->nmag; u++) nzmag += m->mag_nz[u] + m->mag_nzc[u];
  double mass = mg_model_total_mass(m);
  printf("model: %s\n", o.model);
  printf("bodies: %d (%d independent)\n", z->nbody, nroot);
  printf("degrees of freedom: %d\n", z->ndof);
  printf("states: %d = %d positions + %d velocities + %d magnet/controller + %d sensor", z->nx,
         z->ndof, z->ndof, nzmag, 2 * z->nsensor);
  if (m->st_x >= 0) printf(" + %d structure", 2 * z->nsd);
  if (z->nlonx) printf(" + %d longitudinal", z->nlonx);
  printf("\n");
  if (m->st)
    printf("structure: %d unknowns (%s coupling)\n", z->nsd,
           m->opt.solver.coupling == MG_COUPLING_PARTITIONED ? "partitioned" : "monolithic");
  printf("total mass: %.6g kg (weight %.6g N)\n", mass, mass * m->opt.gravity);
  printf("magnet units: %d, force points: %d; contacts: %d, contact points: %d\n", z->nmag,
         z->nmagpt, z->ncontact, z->ncpt);
  printf("output channels: %d\n", m->nchan);
  mgData* d = mg_data_create(m);
  if (!d) {
    fprintf(stderr, "maglev check: out of memory\n");
    mg_model_free(m);
    return MG_EXIT_IO;
  }
  mgEquilibriumOptions eo;
  mg_equilibrium_options_default(&eo);
  eo.method = MG_EQ_NEWTON;
  eo.problem = MG_EQP_MECHANICS;
  eo.maxit = 200;
  mgEquilibriumInfo info;
  char emsg[512];
  int st = mg_equilibrium_solve(m, d, &eo, &info, emsg, sizeof(emsg));
  if (st == MG_OK)
    printf("static equilibrium: converged in %d Newton iterations (residual %.3g g)\n",
           info.iterations, info.residual);
  else
    printf("static equilibrium: %s after %d iterations (residual %.3g g); loads below are at the "
           "last iterate\n",
           mg_strerror(st), info.iterations, info.residual);
  if (z->nmagpt) {
    printf("static loads per magnet point:\n");
    double tot = 0;
    for (int p = 0; p < z->nmagpt; p++) {
      int u = m->pt_mag[p];
      const mgMagnetUnit* mu = &m->mag_unit[u];
      tot += d->fa[p] * m->mag_axis[3 * u + 2];
      printf("  %-24s %-14s F0 = %10.6g N   static = %10.6g N   gap = %.6g m%s\n", m->pt_name[p],
             mu->type->name, mu->F0, d->fa[p], d->kin[p].gap,
             m->mag_enabled[u] ? "" : "   (disabled)");
    }
    printf("  vertical sum: %.6g N\n", tot);
  }
  if (z->ncpt) {
    printf("static loads per contact point:\n");
    for (int k = 0; k < z->ncpt; k++) {
      const mgChannel* c = NULL;
      for (int j = 0; j < m->nchan; j++)
        if (m->chan[j].kind == MG_CH_CONTACT_N && m->chan[j].index == k) c = &m->chan[j];
      printf("  %-24s N = %10.6g N\n", c ? c->name : "?", d->contact_N[k]);
    }
  }
  mg_data_free(d);
  int lin = check_linear(m);
  mg_model_free(m);
  if (strict && lin) {
    fprintf(stderr, "maglev check --strict: %s\n",
            lin == 1 ? "unstable or marginal modes (listed above)" : "linear analysis skipped");
    return MG_EXIT_RUN;
  }
  return MG_EXIT_OK;
}
