/* maglev CLI: linear analysis of a model and its reports. */
#include "linear_report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/status.h"

static const char* method_name(int m) {
  switch (m) {
    case MG_EQ_NEWTON: return "newton";
    case MG_EQ_INTEGRATE: return "integrate";
    case MG_EQ_NONE: return "none";
    default: return "auto";
  }
}

/* single-pole magnets with the PD + I + acceleration controller of seed 004 */
static int is_single_pole(const mgModel* m, int u) {
  const mgControllerType* ct = m->mag_ctrl[u].type;
  return strcmp(m->mag_unit[u].type->name, "single_pole") == 0 && ct &&
         strcmp(ct->name, "pd_ia") == 0;
}

static double mparam(const mgModel* m, int u, const char* key) {
  const mgMagnetUnit* mu = &m->mag_unit[u];
  int k = mg_magnet_param_index(mu->type, key);
  if (k >= 0) return mu->param[k];
  const mgControllerUnit* c = &m->mag_ctrl[u];
  k = c->type ? mg_controller_param_index(c->type, key) : -1;
  return k >= 0 ? c->param[k] : NAN;
}

int mg_cli_linear_analyse(const mgModel* m, mgData* d, int method, int sort, mgLinearReport* r,
                          char* err, size_t errsz) {
  memset(r, 0, sizeof(*r));
  int n = m->z.nx;
  r->n = n;
  char msg[512];
  int st = mg_equilibrium(m, d, method, &r->eq, msg, sizeof(msg));
  if (st != MG_OK) {
    snprintf(err, errsz, "equilibrium (%s): %s: %s", method_name(method), mg_strerror(st), msg);
    return -1;
  }
  r->A = malloc((size_t)n * n * sizeof(double) + 1);
  r->modes = malloc((size_t)n * sizeof(mgMode) + 1);
  r->wr = malloc((size_t)n * sizeof(double) + 1);
  r->wi = malloc((size_t)n * sizeof(double) + 1);
  r->unstable = malloc((size_t)n * sizeof(int) + 1);
  double* w = malloc(mg_modes_work_size(n) * sizeof(double) + 1);
  if (!r->A || !r->modes || !r->wr || !r->wi || !r->unstable || !w) {
    free(w);
    snprintf(err, errsz, "out of memory");
    return -1;
  }
  st = mg_linearize(m, d, r->A);
  if (st == MG_OK) st = mg_modes_compute(n, r->A, sort, r->modes, &r->nmodes, r->wr, r->wi, w);
  free(w);
  if (st != MG_OK) {
    snprintf(err, errsz, "linearisation: %s", mg_strerror(st));
    return -1;
  }
  double mx = 0;
  for (int i = 0; i < n; i++) mx = fmax(mx, hypot(r->wr[i], r->wi[i]));
  r->tol = 1e-8 * (1 + mx);
  int nu = mg_eig_unstable(n, r->wr, r->wi, r->tol, r->unstable, n);
  r->nunstable = nu < 0 ? 0 : nu;
  for (int k = 0; k < r->nmodes; k++) r->nmarginal += r->modes[k].re >= -r->tol;
  /* readable names of the modes (participation, kinetic-energy shares) */
  r->labels = malloc(((size_t)r->nmodes + 1) * sizeof(mgModeLabel));
  char lerr[256];
  if (r->labels && mg_modes_label(m, n, r->A, r->modes, r->nmodes, r->tol, r->labels, lerr,
                                  sizeof(lerr)) != MG_OK) {
    free(r->labels);
    r->labels = NULL;
  }
  /* single-pole magnet estimates (seed 004 Fig. 29.48) */
  r->theory = malloc((size_t)(m->z.nmag + 1) * sizeof(mgMagnetTheory));
  r->theory_mag = malloc((size_t)(m->z.nmag + 1) * sizeof(int));
  if (!r->theory || !r->theory_mag) {
    snprintf(err, errsz, "out of memory");
    return -1;
  }
  double g = m->opt.gravity;
  for (int u = 0; u < m->z.nmag; u++) {
    if (!is_single_pole(m, u)) continue;
    const mgMagnetUnit* mu = &m->mag_unit[u];
    mgMagnetTheoryInput in;
    in.S0 = mu->S0;
    in.F0 = mu->F0;
    in.m = mparam(m, u, "mass");
    if (!isfinite(in.m)) in.m = mu->F0 / g;
    in.kappa = mparam(m, u, "kappa");
    in.R = mparam(m, u, "R");
    in.U0 = mparam(m, u, "U0");
    in.Us = mparam(m, u, "Us");
    in.Uv = mparam(m, u, "Uv");
    in.Ua = mparam(m, u, "Ua");
    if (mg_magnet_theory_compute(&in, &r->theory[r->ntheory]) == MG_OK)
      r->theory_mag[r->ntheory++] = u;
  }
  return 0;
}

void mg_cli_linear_report_free(mgLinearReport* r) {
  free(r->A);
  free(r->modes);
  free(r->wr);
  free(r->wi);
  free(r->unstable);
  free(r->theory);
  free(r->theory_mag);
  free(r->labels);
  memset(r, 0, sizeof(*r));
}

static void names_of(const mgModel* m, const char** names) {
  for (int i = 0; i < m->z.nx; i++) names[i] = m->state_name[i];
}

void mg_cli_linear_write_text(FILE* f, const mgModel* m, const mgLinearReport* r) {
  fprintf(f, "equilibrium: %s", method_name(r->eq.method));
  if (r->eq.method == MG_EQ_NEWTON)
    fprintf(f, ", %d iterations, residual %.3g\n", r->eq.iterations, r->eq.residual);
  else if (r->eq.method == MG_EQ_INTEGRATE)
    fprintf(f, ", settled at t = %.4g s (kinetic energy %.3g J)\n", r->eq.t_settle, r->eq.kinetic);
  else
    fprintf(f, "\n");
  fprintf(f, "states: %d\n", m->z.nx);
  const char** names = malloc((size_t)m->z.nx * sizeof(char*) + 1);
  if (r->labels) { /* readable modes: motion or subsystem (docs/linear-analysis.md) */
    fprintf(f, "%4s %14s %14s %12s %10s %12s  %s\n", "mode", "re (1/s)", "im (rad/s)", "freq (Hz)",
            "damping", "tau (s)", "mode (kinetic-energy share / participation)");
    for (int k = 0; k < r->nmodes; k++) {
      const mgMode* md = &r->modes[k];
      fprintf(f, "%4d %14.6g %14.6g %12.6g %10.4f %12.6g  %s\n", k + 1, md->re, md->im, md->freq_hz,
              md->damping, md->tau, r->labels[k].text);
    }
  } else if (names) {
    names_of(m, names);
    mg_modes_write(f, r->modes, r->nmodes, names);
  }
  free(names);
  if (r->nunstable == 0)
    fprintf(f, "unstable eigenvalues: none (Re > %.3g 1/s)\n", r->tol);
  /* one table per group of magnets with identical estimates */
  for (int t = 0; t < r->ntheory; t++) {
    int seen = 0;
    for (int s = 0; s < t && !seen; s++)
      seen = memcmp(&r->theory[s], &r->theory[t], sizeof(mgMagnetTheory)) == 0;
    if (seen) continue;
    fprintf(f, "single-pole magnet estimates (seed 004 Fig. 29.48) for");
    for (int s = t; s < r->ntheory; s++)
      if (memcmp(&r->theory[s], &r->theory[t], sizeof(mgMagnetTheory)) == 0)
        fprintf(f, " %s", m->mag_name[r->theory_mag[s]]);
    fprintf(f, ":\n");
    mg_magnet_theory_write_text(&r->theory[t], f);
  }
}

static void json_num(FILE* f, double v) {
  if (isfinite(v))
    fprintf(f, "%.17g", v);
  else
    fprintf(f, "null");
}

void mg_cli_linear_write_json(FILE* f, const mgModel* m, const mgLinearReport* r) {
  fprintf(f, "\n\"equilibrium\": {\"method\": \"%s\", \"iterations\": %d, \"residual\": ",
          method_name(r->eq.method), r->eq.iterations);
  json_num(f, r->eq.residual);
  fprintf(f, ", \"t_settle\": ");
  json_num(f, r->eq.t_settle);
  fprintf(f, "},\n\"states\": %d,\n\"modes\": [", m->z.nx);
  for (int k = 0; k < r->nmodes; k++) {
    const mgMode* md = &r->modes[k];
    fprintf(f, "%s\n  {\"re\": ", k ? "," : "");
    json_num(f, md->re);
    fprintf(f, ", \"im\": ");
    json_num(f, md->im);
    fprintf(f, ", \"freq_hz\": ");
    json_num(f, md->freq_hz);
    fprintf(f, ", \"damping\": ");
    json_num(f, md->damping);
    fprintf(f, ", \"pair\": %s, ", md->is_pair ? "true" : "false");
    if (r->labels) {
      static const char* const kinds[] = {"mechanical", "other", "zero_free", "zero_integrator",
                                          "zero_other"};
      const mgModeLabel* L = &r->labels[k];
      fprintf(f, "\"label\": \"%s\", \"kind\": \"%s\", \"participation\": {", L->text,
              kinds[L->kind]);
      for (int g = 0; g < MG_NSG; g++) {
        fprintf(f, "%s\"%s\": ", g ? ", " : "", mg_state_group_name(g));
        json_num(f, L->part[g]);
      }
      fprintf(f, "}, \"body\": ");
      if (L->body >= 0)
        fprintf(f, "\"%s\", \"motion\": \"%s\", \"ke_share\": ", m->body_name[L->body],
                mg_motion_name(L->axis));
      else
        fprintf(f, "null, \"motion\": null, \"ke_share\": ");
      json_num(f, L->body >= 0 ? L->ke_share : NAN);
      fprintf(f, ", ");
    }
    fprintf(f, "\"dominant\": [");
    for (int j = 0; j < md->ndom; j++) {
      fprintf(f, "%s{\"state\": \"%s\", \"share\": ", j ? ", " : "",
              m->state_name[md->dom_state[j]]);
      json_num(f, md->dom_share[j]);
      fprintf(f, "}");
    }
    fprintf(f, "]}");
  }
  fprintf(f, "\n],\n\"unstable\": [");
  for (int k = 0; k < r->nunstable; k++) {
    fprintf(f, "%s{\"re\": ", k ? ", " : "");
    json_num(f, r->wr[r->unstable[k]]);
    fprintf(f, ", \"im\": ");
    json_num(f, r->wi[r->unstable[k]]);
    fprintf(f, "}");
  }
  fprintf(f, "],\n\"magnets\": {");
  for (int t = 0; t < r->ntheory; t++) {
    fprintf(f, "%s\n  \"%s\": ", t ? "," : "", m->mag_name[r->theory_mag[t]]);
    char buf[2048];
    mg_magnet_theory_format_json(&r->theory[t], buf, sizeof(buf));
    fprintf(f, "%s", buf);
  }
  fprintf(f, "\n}");
}

void mg_cli_linear_warn(FILE* f, const mgModel* m, const mgLinearReport* r) {
  (void)m;
  fprintf(f, "warning: the linearised system is unstable: %d eigenvalue(s) with Re > %.3g 1/s:\n",
          r->nunstable, r->tol);
  for (int k = 0; k < r->nunstable && k < 20; k++) {
    double re = r->wr[r->unstable[k]], im = r->wi[r->unstable[k]];
    fprintf(f, "warning:   %.6g %+.6gi 1/s (%.4g Hz)\n", re, im, fabs(im) / (2 * M_PI));
  }
}
