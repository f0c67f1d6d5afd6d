/* maglev modes MODEL: the natural modes of the model's guideway structure:
 * frequencies, damping, modal masses, participation, mode shapes (CSV and
 * a plot), --json lowest first (struct_modes.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_common.h"
#include "commands.h"
#include "maglev/model.h"
#include "maglev/plot.h"
#include "maglev/status.h"
#include "maglev/struct_modes.h"
#include "maglev/structure.h"

/* modes drawn in the plot (one panel each) */
#define MODES_PLOT_MAX 8

static void help(void) {
  printf(
      "usage: maglev modes MODEL [--set name=value]... [options]\n\n"
      "The natural modes of MODEL's guideway structure (track: structure:), lowest\n"
      "first: frequency, modal damping ratio, kind (vertical, lateral, torsion,\n"
      "axial), and along one line of the structure the modal mass for a unit\n"
      "largest displacement, the participation int(phi)/int(phi^2) of a uniform\n"
      "line load and the effective mass fraction (docs/linear-analysis.md).\n\n"
      "options:\n"
      "  --count N         modes listed (default 12; 0: all)\n"
      "  --line NAME       structure line sampled (default: its first line)\n"
      "  --samples N       points along the structure (default 561)\n"
      "  --csv FILE        mode shapes: s, then z and y of every mode listed\n"
      "  --plot FILE       shapes of the lowest modes (PNG, SVG, PDF)\n"
      "  --json            {\"structure\": ..., \"modes\": [{\"freq_hz\": ..., ...}]}\n");
}

static const char* kind_name(int k) {
  static const char* const n[4] = {"vertical", "lateral", "torsion", "axial"};
  return k >= 0 && k < 4 ? n[k] : "?";
}

static void jnum(double v) {
  if (isfinite(v))
    printf("%.10g", v);
  else
    printf("null");
}

int cmd_modes(int argc, char** argv) {
  static const char* const options[] = {"--set",  "--count", "--line", "--samples",
                                        "--csv", "--plot",  "--json", "--help", NULL};
  mgCliModelOpts o = {0};
  int count = 12, ns = 561, json = 0;
  const char *line = NULL, *csv = NULL, *plot = NULL;
  for (int i = 1; i < argc; i++) {
    int r = mg_cli_take_set(argc, argv, &i, &o);
    if (r < 0) return MG_EXIT_USAGE;
    if (r) continue;
    const char* a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : NULL;
    double x;
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
      help();
      return MG_EXIT_OK;
    } else if (!strcmp(a, "--json")) {
      json = 1;
    } else if ((!strcmp(a, "--count") || !strcmp(a, "--samples")) && v) {
      i++;
      if (mg_cli_double(a, v, &x) || x != floor(x) || x < (a[2] == 'c' ? 0 : 3) || x > 1e6) {
        fprintf(stderr, "maglev modes: %s: an integer >= %d\n", a, a[2] == 'c' ? 0 : 3);
        return MG_EXIT_USAGE;
      }
      if (a[2] == 'c') count = (int)x; else ns = (int)x;
    } else if (!strcmp(a, "--line") && v) {
      line = argv[++i];
    } else if (!strcmp(a, "--csv") && v) {
      csv = argv[++i];
    } else if (!strcmp(a, "--plot") && v) {
      plot = argv[++i];
    } else if (mg_cli_take_model("modes", a, &o, options)) {
      return MG_EXIT_USAGE;
    }
  }
  if (!o.model) {
    fprintf(stderr, "usage: maglev modes MODEL [options] (see --help)\n");
    return MG_EXIT_USAGE;
  }
  char err[1024];
  mgModel* m = mg_model_load(o.model, o.nset, o.set, err, sizeof(err));
  if (!m) {
    fprintf(stderr, "%s\n", err);
    return MG_EXIT_INPUT;
  }
  if (!m->st) {
    fprintf(stderr, "maglev modes: %s has a rigid guideway (no track: structure:)\n", o.model);
    mg_model_free(m);
    return MG_EXIT_INPUT;
  }
  int li = line ? mg_struct_line_find(m->st, line) : 0;
  if (li < 0) {
    fprintf(stderr, "maglev modes: --line: the structure has no line '%s'\n", line);
    mg_model_free(m);
    return MG_EXIT_INPUT;
  }
  mgStructModes* md = NULL;
  int rc = mg_struct_modes_compute(m->st, li, count, ns, &md, err, sizeof(err));
  if (rc != MG_OK) {
    fprintf(stderr, "maglev modes: %s\n", err);
    mg_model_free(m);
    return MG_EXIT_RUN;
  }
  int ex = MG_EXIT_OK;
  if (json) {
    printf("{\"structure\": \"%s\", \"type\": \"%s\", \"unknowns\": %d, \"length_m\": ",
           mg_struct_name(m->st), mg_struct_type_name(m->st), mg_struct_ndof(m->st));
    jnum(mg_struct_length(m->st));
    printf(", \"line\": %d, \"modes\": [", li);
    for (int k = 0; k < md->nmode; k++) {
      const mgStructModeInfo* mi = &md->mode[k];
      printf("%s\n  {\"freq_hz\": ", k ? "," : "");
      jnum(mi->freq_hz);
      printf(", \"omega\": ");
      jnum(mi->omega);
      printf(", \"damping\": ");
      jnum(mi->damping);
      printf(", \"kind\": \"%s\", \"direction\": \"%s\", \"modal_mass_kg\": ", kind_name(mi->kind),
             mi->dir ? "lateral" : "vertical");
      jnum(mi->modal_mass);
      printf(", \"participation\": ");
      jnum(mi->participation);
      printf(", \"effective_mass_fraction\": ");
      jnum(mi->eff_mass);
      printf("}");
    }
    printf("\n]}\n");
  } else {
    printf("structure %s (%s, %d unknowns, %.6g m), shapes on line %d:\n", mg_struct_name(m->st),
           mg_struct_type_name(m->st), mg_struct_ndof(m->st), mg_struct_length(m->st), li);
    printf("%4s %12s %9s %-9s %-9s %14s %13s %10s\n", "mode", "freq (Hz)", "damping", "kind",
           "shape", "modal mass kg", "participation", "eff. mass");
    for (int k = 0; k < md->nmode; k++) {
      const mgStructModeInfo* mi = &md->mode[k];
      printf("%4d %12.6g %9.4f %-9s %-9s %14.6g %13.4f %10.4f\n", k + 1, mi->freq_hz, mi->damping,
             kind_name(mi->kind), mi->dir ? "lateral" : "vertical", mi->modal_mass, mi->participation,
             mi->eff_mass);
    }
  }
  if (csv) {
    FILE* f = fopen(csv, "w");
    if (!f) {
      fprintf(stderr, "maglev modes: cannot write %s\n", csv);
      ex = MG_EXIT_IO;
    } else {
      fprintf(f, "s[m]");
      for (int k = 0; k < md->nmode; k++) fprintf(f, ",mode%d.z,mode%d.y", k + 1, k + 1);
      fprintf(f, "\n");
      for (int i = 0; i < md->ns; i++) {
        fprintf(f, "%.10g", md->s[i]);
        for (int k = 0; k < md->nmode; k++)
          fprintf(f, ",%.10g,%.10g", md->z[(size_t)k * md->ns + i], md->y[(size_t)k * md->ns + i]);
        fprintf(f, "\n");
      }
      if (fclose(f)) ex = MG_EXIT_IO;
    }
  }
  if (plot && md->nmode > 0) {
    int np = md->nmode < MODES_PLOT_MAX ? md->nmode : MODES_PLOT_MAX;
    mgPlotSeries ser[2 * MODES_PLOT_MAX];
    mgPlotPanel pan[MODES_PLOT_MAX];
    char title[MODES_PLOT_MAX][96];
    for (int k = 0; k < np; k++) {
      const mgStructModeInfo* mi = &md->mode[k];
      snprintf(title[k], sizeof(title[k]), "mode %d: %.4g Hz, %s, damping %.3g", k + 1, mi->freq_hz,
               kind_name(mi->kind), mi->damping);
      ser[2 * k] = (mgPlotSeries){"vertical (down)", md->ns, md->s, &md->z[(size_t)k * md->ns], 0};
      ser[2 * k + 1] = (mgPlotSeries){"lateral (right)", md->ns, md->s, &md->y[(size_t)k * md->ns], 0};
      pan[k] = (mgPlotPanel){{title[k], k == np - 1 ? "s [m]" : NULL, "shape", 0, 0}, 2, &ser[2 * k],
                             NULL, k == 0};
    }
    if (mg_plot_write_panels(plot, "structure modes (maglev modes)", np, pan, err, sizeof(err))) {
      fprintf(stderr, "maglev modes: %s\n", err);
      ex = MG_EXIT_IO;
    }
  }
  mg_struct_modes_free(md);
  mg_model_free(m);
  return ex;
}
