/* maglev linear MODEL: equilibrium, linearisation, eigenvalues, root locus and
 * the single-pole magnet estimates (seed 004 §29.8.2, §29.9). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli_common.h"
#include "commands.h"
#include "linear_report.h"
#include "linear_ss.h"
#include "maglev/linear.h"
#include "maglev/equilibrium.h"
#include "maglev/magnet_theory.h"
#include "maglev/model.h"
#include "maglev/status.h"

static void help(void) {
  printf(
      "usage: maglev linear MODEL [--set name=value]... [options]\n\n"
      "Finds the equilibrium (Newton on the static equations, else integration at\n"
      "v = 0 until the kinetic energy is small), linearises the full state equations\n"
      "(vehicle, magnet, controller, observer and sensor states) about it, and prints\n"
      "the eigenvalues with frequency, damping ratio and dominant states, the\n"
      "unstable ones, and for each single-pole magnet the estimated values of\n"
      "seed 004 Fig. 29.48 (I0 U0 L0 T Ti Us* Uv* Ua* ks kv ka kv*).\n\n"
      "options:\n"
      "  --equilibrium auto|newton|integrate|none   (default auto)\n"
      "  --sort freq|real|damping                   mode order (default freq)\n"
      "  --json                                     print one JSON object instead of text\n"
      "  --matrices DIR                             write DIR/A.txt (MATLAB load), DIR/A.mtx,\n"
      "                                             DIR/states.txt (state names)\n"
      "  --vary NAME --from A --to B --count N      root locus over parameter NAME\n"
      "  --locus-out FILE.csv                       root-locus CSV (default rootlocus.csv)\n"
      "  --plot FILE.svg|FILE.png|FILE.pdf          root-locus plot\n\n"
      "state space x' = A x + B u, y = C x + D u (docs/linear-analysis.md):\n"
      "  --inputs PAT[,PAT...]    inputs: POINT.lev, POINT.lev_rate, POINT.lev_acc, POINT.gui...\n"
      "                           (guideway at a magnet point), BODY.fx ... BODY.mz (force at\n"
      "                           the CG, e.g. a gust), POINT.gap_ref (controller reference)\n"
      "  --outputs PAT[,PAT...]   outputs: any channel (`maglev channels MODEL`)\n"
      "                           with --matrices: DIR/B.txt, C.txt, D.txt, inputs.txt,\n"
      "                           outputs.txt and DIR/linear.mat (A, B, C, D and the names)\n"
      "  --bode INPUT:OUTPUT      frequency response (repeatable) -> --bode-out FILE.csv\n"
      "                           (default bode.csv), --bode-plot FILE.png|svg|pdf\n"
      "  --psd CHANNEL            output PSD under the model's random irregularities\n"
      "                           (spectral method, repeatable) -> --psd-out FILE.csv\n"
      "                           (default psd.csv), --psd-plot FILE; --psd-vehicle NAME\n"
      "  --fmin HZ --fmax HZ --nfreq N   log-spaced frequencies (0.1, 100, 400)\n");
}

typedef struct {
  const char* model;
  mgSpec* spec; /* the loaded spec, edited for each value; NULL: load the file each time */
  int nset;
  const char** set;
  const char* name;
  int method;
  int n;
  char setbuf[256];
} LocusCtx;

/* the state matrix at parameter value p: the spec edited with mg_spec_set
 * and compiled (the file loaded again with --set only when the parameter
 * shapes the model) */
static int build_A(double p, double* A, void* ctx) {
  LocusCtx* c = ctx;
  char err[1024];
  mgModel* m = NULL;
  if (c->spec) {
    if (mg_spec_set(c->spec, c->name, p, err, sizeof(err)) == MG_OK)
      m = mg_compile(c->spec, err, sizeof(err));
  } else {
    snprintf(c->setbuf, sizeof(c->setbuf), "%s=%.17g", c->name, p);
    c->set[c->nset] = c->setbuf;
    m = mg_model_load(c->model, c->nset + 1, c->set, err, sizeof(err));
  }
  if (!m) return -1;
  int r = -1;
  mgData* d = mg_data_create(m);
  if (d && m->z.nx == c->n) {
    mgEquilibriumInfo info;
    char msg[512];
    if (mg_equilibrium(m, d, c->method, &info, msg, sizeof(msg)) == MG_OK &&
        mg_linearize(m, d, A) == MG_OK)
      r = 0;
  }
  mg_data_free(d);
  mg_model_free(m);
  return r;
}

static int parse_method(const char* s) {
  if (!strcmp(s, "auto")) return MG_EQ_AUTO;
  if (!strcmp(s, "newton")) return MG_EQ_NEWTON;
  if (!strcmp(s, "integrate")) return MG_EQ_INTEGRATE;
  if (!strcmp(s, "none")) return MG_EQ_NONE;
  return -1;
}

static const char* const options[] = {
    "--set",    "--equilibrium", "--sort",      "--json",      "--matrices", "--vary",
    "--from",   "--to",          "--count",     "--locus-out", "--plot",     "--inputs",
    "--outputs", "--bode",       "--bode-out",  "--bode-plot", "--psd",      "--psd-out",
    "--psd-plot", "--psd-vehicle", "--fmin",    "--fmax",      "--nfreq",    "--help",
    NULL};

int cmd_linear(int argc, char** argv) {
  mgCliModelOpts o = {0};
  int method = MG_EQ_AUTO, json = 0, sort = MG_MODE_SORT_FREQ, count = 0;
  const char *matdir = NULL, *vary = NULL, *locus_out = "rootlocus.csv", *plot = NULL;
  double from = NAN, to = NAN;
  mgSSCli sso;
  mg_ss_cli_default(&sso);
  for (int i = 1; i < argc; i++) {
    int r = mg_cli_take_set(argc, argv, &i, &o);
    if (r < 0) return MG_EXIT_USAGE;
    if (r) continue;
    r = mg_ss_cli_take(argc, argv, &i, &sso);
    if (r < 0) return MG_EXIT_USAGE;
    if (r) continue;
    const char* a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
      help();
      return MG_EXIT_OK;
    } else if (!strcmp(a, "--json")) {
      json = 1;
    } else if (!strcmp(a, "--equilibrium") && v) {
      method = parse_method(v);
      i++;
      if (method < 0) {
        fprintf(stderr, "maglev linear: --equilibrium: expected auto|newton|integrate|none\n");
        return MG_EXIT_USAGE;
      }
    } else if (!strcmp(a, "--sort") && v) {
      i++;
      sort = !strcmp(v, "freq") ? MG_MODE_SORT_FREQ
             : !strcmp(v, "real") ? MG_MODE_SORT_REAL
             : !strcmp(v, "damping") ? MG_MODE_SORT_DAMPING
                                     : -1;
      if (sort < 0) {
        fprintf(stderr, "maglev linear: --sort: expected freq|real|damping\n");
        return MG_EXIT_USAGE;
      }
    } else if (!strcmp(a, "--matrices") && v) {
      matdir = argv[++i];
    } else if (!strcmp(a, "--vary") && v) {
      vary = argv[++i];
    } else if (!strcmp(a, "--from") && v) {
      if (mg_cli_double(a, argv[++i], &from)) return MG_EXIT_USAGE;
    } else if (!strcmp(a, "--to") && v) {
      if (mg_cli_double(a, argv[++i], &to)) return MG_EXIT_USAGE;
    } else if (!strcmp(a, "--count") && v) {
      double c;
      if (mg_cli_double(a, argv[++i], &c) || c < 2 || c != floor(c)) {
        fprintf(stderr, "maglev linear: --count: an integer >= 2\n");
        return MG_EXIT_USAGE;
      }
      count = (int)c;
    } else if (!strcmp(a, "--locus-out") && v) {
      locus_out = argv[++i];
    } else if (!strcmp(a, "--plot") && v) {
      plot = argv[++i];
    } else if (mg_cli_take_model("linear", a, &o, options)) {
      return MG_EXIT_USAGE;
    }
  }
  if (!o.model) {
    fprintf(stderr, "usage: maglev linear MODEL [options] (see --help)\n");
    return MG_EXIT_USAGE;
  }
  if (vary && (!isfinite(from) || !isfinite(to) || count < 2)) {
    fprintf(stderr, "maglev linear: --vary needs --from, --to and --count\n");
    return MG_EXIT_USAGE;
  }
  char err[1024];
  mgSpec* spec = mg_spec_load(o.model, o.nset, o.set, err, sizeof(err));
  mgModel* m = spec ? mg_compile(spec, err, sizeof(err)) : NULL;
  if (!m) {
    fprintf(stderr, "%s\n", err);
    mg_spec_free(spec);
    return MG_EXIT_INPUT;
  }
  int structural = 0;
  if (vary && mg_spec_param_find(spec, vary, &structural, err, sizeof(err)) == 0) {
    fprintf(stderr, "maglev linear: %s: --vary %s: %s\n", o.model, vary, err);
    mg_spec_free(spec);
    mg_model_free(m);
    return MG_EXIT_INPUT;
  }
  mgData* d = mg_data_create(m);
  mgLinearReport rep;
  int rc = mg_cli_linear_analyse(m, d, method, sort, &rep, err, sizeof(err));
  if (rc) {
    fprintf(stderr, "maglev linear: %s\n", err);
    mg_data_free(d);
    mg_model_free(m);
    mg_spec_free(spec);
    return MG_EXIT_RUN;
  }
  if (matdir) {
    mkdir(matdir, 0777);
    char p[2048];
    snprintf(p, sizeof(p), "%s/A.txt", matdir);
    int r1 = mg_matrix_write_txt(p, m->z.nx, m->z.nx, rep.A, err, sizeof(err));
    snprintf(p, sizeof(p), "%s/A.mtx", matdir);
    int r2 = r1 ? r1 : mg_matrix_write_mtx(p, m->z.nx, m->z.nx, rep.A, err, sizeof(err));
    snprintf(p, sizeof(p), "%s/states.txt", matdir);
    FILE* f = r2 ? NULL : fopen(p, "w");
    if (f) {
      for (int i = 0; i < m->z.nx; i++) fprintf(f, "%s\n", m->state_name[i]);
      fclose(f);
    }
    if (r1 || r2 || !f) {
      fprintf(stderr, "maglev linear: %s\n", r1 || r2 ? err : "cannot write states.txt");
      rc = MG_EXIT_IO;
    }
  }
  /* the state space: B, C, D, Bode diagrams, output PSDs */
  if (rc == 0 && mg_ss_cli_wanted(&sso)) rc = mg_ss_cli_run(m, spec, d, rep.A, &sso, matdir);
  /* root locus */
  mgRootLocus* rl = NULL;
  int found = 0, dir = 0;
  double pc = NAN;
  if (vary && rc == 0) {
    const char** set = malloc(((size_t)o.nset + 2) * sizeof(char*));
    for (int i = 0; i < o.nset; i++) set[i] = o.set[i];
    LocusCtx lc = {o.model, structural ? NULL : spec, o.nset, set, vary, method, m->z.nx, {0}};
    int r = mg_rootlocus_create(m->z.nx, count, &rl);
    if (r == MG_OK) r = mg_rootlocus_sweep(rl, build_A, &lc, from, to);
    if (r == MG_OK) {
      double tol = 1e-7 * fmax(fabs(from), fabs(to));
      r = mg_rootlocus_crossing(rl, build_A, &lc, tol, &found, &pc, &dir);
    }
    if (r == MG_OK) {
      FILE* f = fopen(locus_out, "w");
      if (!f || mg_rootlocus_write_csv(rl, f) != MG_OK) {
        fprintf(stderr, "maglev linear: cannot write %s\n", locus_out);
        rc = MG_EXIT_IO;
      }
      if (f) fclose(f);
      if (plot && mg_rootlocus_plot(rl, plot, vary, err, sizeof(err)) != MG_OK) {
        fprintf(stderr, "maglev linear: %s\n", err);
        rc = MG_EXIT_IO;
      }
    } else {
      fprintf(stderr, "maglev linear: root locus over %s failed (%s)\n", vary, mg_strerror(r));
      rc = MG_EXIT_RUN;
    }
    free(set);
  }
  if (json) {
    printf("{");
    mg_cli_linear_write_json(stdout, m, &rep);
    if (vary && rl) {
      printf(",\n\"root_locus\": {\"parameter\": \"%s\", \"from\": %.17g, \"to\": %.17g, "
             "\"count\": %d, \"csv\": \"%s\", \"crossing\": ",
             vary, from, to, count, locus_out);
      if (found)
        printf("{\"value\": %.17g, \"direction\": \"%s\"}}", pc,
               dir > 0 ? "stable_to_unstable" : "unstable_to_stable");
      else
        printf("null}");
    }
    printf("\n}\n");
  } else {
    mg_cli_linear_write_text(stdout, m, &rep);
    if (vary && rl) {
      printf("root locus over %s from %g to %g (%d values) -> %s\n", vary, from, to, count,
             locus_out);
      if (found)
        printf("  largest real part crosses zero at %s = %.9g (%s)\n", vary, pc,
               dir > 0 ? "stable to unstable" : "unstable to stable");
      else
        printf("  largest real part does not cross zero in the range\n");
    }
  }
  if (rep.nunstable) mg_cli_linear_warn(stderr, m, &rep);
  mg_rootlocus_free(rl);
  mg_cli_linear_report_free(&rep);
  mg_data_free(d);
  mg_model_free(m);
  mg_spec_free(spec);
  return rc;
}
