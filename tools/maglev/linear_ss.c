/* maglev linear: B, C, D with named inputs and outputs, Bode diagrams and
 * output PSDs from the state-space model (statespace.h). */
#include "linear_ss.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli_common.h"
#include "commands.h"
#include "maglev/linear.h"
#include "maglev/plot.h"
#include "maglev/recorder.h"
#include "maglev/results.h"
#include "maglev/statespace.h"
#include "maglev/status.h"

void mg_ss_cli_default(mgSSCli* o) {
  memset(o, 0, sizeof(*o));
  o->fmin = 0.1;
  o->fmax = 100;
  o->nfreq = 400;
  o->bode_out = "bode.csv";
  o->psd_out = "psd.csv";
}

int mg_ss_cli_wanted(const mgSSCli* o) { return o->nin || o->nout || o->nbode || o->npsd; }

/* split a comma list into list (appending) */
static int add_list(const char* opt, char* s, const char** list, int* n) {
  for (char* t = strtok(s, ","); t; t = strtok(NULL, ",")) {
    if (*n >= MG_SS_CLI_MAX) {
      fprintf(stderr, "maglev linear: %s: at most %d entries\n", opt, MG_SS_CLI_MAX);
      return -1;
    }
    list[(*n)++] = t;
  }
  return 0;
}

int mg_ss_cli_take(int argc, char** argv, int* i, mgSSCli* o) {
  const char* a = argv[*i];
  const char* v = *i + 1 < argc ? argv[*i + 1] : NULL;
  if (!v) return 0;
  if (!strcmp(a, "--inputs")) {
    ++*i;
    return add_list(a, argv[*i], o->in, &o->nin) ? -1 : 1;
  }
  if (!strcmp(a, "--outputs")) {
    ++*i;
    return add_list(a, argv[*i], o->out, &o->nout) ? -1 : 1;
  }
  if (!strcmp(a, "--bode") || !strcmp(a, "--psd")) {
    int bode = a[2] == 'b';
    int* n = bode ? &o->nbode : &o->npsd;
    if (*n >= MG_SS_CLI_MAX) {
      fprintf(stderr, "maglev linear: %s: at most %d\n", a, MG_SS_CLI_MAX);
      return -1;
    }
    if (bode && !strchr(v, ':')) {
      fprintf(stderr, "maglev linear: --bode: expected INPUT:OUTPUT (got '%s')\n", v);
      return -1;
    }
    (bode ? o->bode : o->psd)[(*n)++] = v;
    ++*i;
    return 1;
  }
  double x;
  if (!strcmp(a, "--fmin") || !strcmp(a, "--fmax") || !strcmp(a, "--nfreq")) {
    ++*i;
    if (mg_cli_positive("linear", a, v, &x)) return -1;
    if (a[4] == 'i')
      o->fmin = x;
    else if (a[4] == 'a')
      o->fmax = x;
    else if (x != floor(x) || x < 2 || x > 100000) {
      fprintf(stderr, "maglev linear: --nfreq: an integer from 2 to 100000\n");
      return -1;
    } else
      o->nfreq = (int)x;
    return 1;
  }
  const char** dst = !strcmp(a, "--bode-out")      ? &o->bode_out
                     : !strcmp(a, "--bode-plot")   ? &o->bode_plot
                     : !strcmp(a, "--psd-out")     ? &o->psd_out
                     : !strcmp(a, "--psd-plot")    ? &o->psd_plot
                     : !strcmp(a, "--psd-vehicle") ? &o->psd_vehicle
                                                   : NULL;
  if (!dst) return 0;
  *dst = v;
  ++*i;
  return 1;
}

static int write_names(const char* path, int n, const char* const* names, const char* const* units) {
  FILE* f = fopen(path, "w");
  if (!f) return -1;
  for (int i = 0; i < n; i++) fprintf(f, units ? "%s %s\n" : "%s\n", names[i], units ? units[i] : "");
  return fclose(f) ? -1 : 0;
}

static int write_matrices(const mgStateSpace* ss, const double* A, const char* dir) {
  char p[2048], err[1024];
  const mgModel* m = ss->m;
  int nx = ss->nx, nu = ss->nu, ny = ss->ny;
  const char** un = malloc(((size_t)nu + 1) * sizeof(char*));
  const char** uu = malloc(((size_t)nu + 1) * sizeof(char*));
  const char** yn = malloc(((size_t)ny + 1) * sizeof(char*));
  const char** yu = malloc(((size_t)ny + 1) * sizeof(char*));
  const char** xn = malloc(((size_t)nx + 1) * sizeof(char*));
  int rc = !un || !uu || !yn || !yu || !xn;
  for (int j = 0; !rc && j < nu; j++) un[j] = ss->in[j].name, uu[j] = ss->in[j].unit;
  for (int i = 0; !rc && i < ny; i++) yn[i] = m->chan[ss->out[i]].name, yu[i] = m->chan[ss->out[i]].unit;
  for (int i = 0; !rc && i < nx; i++) xn[i] = m->state_name[i];
  struct {
    const char* name;
    int r, c;
    const double* M;
  } mats[3] = {{"B", nx, nu, ss->B}, {"C", ny, nx, ss->C}, {"D", ny, nu, ss->D}};
  for (int k = 0; !rc && k < 3; k++) {
    snprintf(p, sizeof(p), "%s/%s.txt", dir, mats[k].name);
    rc = mg_matrix_write_txt(p, mats[k].r, mats[k].c, mats[k].M, err, sizeof(err)) != MG_OK;
    if (rc) fprintf(stderr, "maglev linear: %s\n", err);
  }
  snprintf(p, sizeof(p), "%s/inputs.txt", dir);
  if (!rc && write_names(p, nu, un, uu)) rc = 1, fprintf(stderr, "maglev linear: cannot write %s\n", p);
  snprintf(p, sizeof(p), "%s/outputs.txt", dir);
  if (!rc && write_names(p, ny, yn, yu)) rc = 1, fprintf(stderr, "maglev linear: cannot write %s\n", p);
  if (!rc && (mg_format_available() & MG_FORMAT_MAT)) {
    mgMatVar v[9] = {{"A", nx, nx, A, NULL},           {"B", nx, nu, ss->B, NULL},
                     {"C", ny, nx, ss->C, NULL},       {"D", ny, nu, ss->D, NULL},
                     {"states", nx, 1, NULL, xn},      {"inputs", nu, 1, NULL, un},
                     {"input_units", nu, 1, NULL, uu}, {"outputs", ny, 1, NULL, yn},
                     {"output_units", ny, 1, NULL, yu}};
    snprintf(p, sizeof(p), "%s/linear.mat", dir);
    if (mg_mat_write(p, 9, v, err, sizeof(err))) rc = 1, fprintf(stderr, "maglev linear: %s\n", err);
  }
  free(un);
  free(uu);
  free(yn);
  free(yu);
  free(xn);
  return rc ? MG_EXIT_IO : MG_EXIT_OK;
}

/* log-spaced frequencies */
static void freqs(const mgSSCli* o, double* f) {
  for (int k = 0; k < o->nfreq; k++)
    f[k] = o->fmin * pow(o->fmax / o->fmin, (double)k / (double)(o->nfreq - 1));
}

/* "POINT.irr_lev" / "POINT.irr_gui": the profile r(t) under the point, i.e.
 * the inputs lev, lev_rate, lev_acc (or gui...) driven by r, r', r'' */
static int profile_input(const mgStateSpace* ss, const char* name, int j3[3]) {
  size_t n = strlen(name);
  if (n < 9 || (strcmp(name + n - 8, ".irr_lev") && strcmp(name + n - 8, ".irr_gui"))) return -1;
  static const char* const suf[3] = {"", "_rate", "_acc"};
  char nm[MG_CHAN_NAME_MAX * 2];
  for (int o = 0; o < 3; o++) {
    snprintf(nm, sizeof(nm), "%.*s.%s%s", (int)(n - 8), name, name + n - 3, suf[o]);
    j3[o] = mg_ss_input_find(ss, nm);
  }
  return j3[0] >= 0 ? 0 : -1;
}

static int bode(const mgStateSpace* ss, const mgSSCli* o) {
  int nf = o->nfreq, nb = o->nbode;
  int ju[MG_SS_CLI_MAX], iy[MG_SS_CLI_MAX], jp[MG_SS_CLI_MAX][3];
  char inname[MG_SS_CLI_MAX][MG_CHAN_NAME_MAX * 2];
  for (int b = 0; b < nb; b++) {
    char* in = inname[b];
    snprintf(in, sizeof(inname[b]), "%s", o->bode[b]);
    char* c = strrchr(in, ':');
    *c = 0;
    ju[b] = mg_ss_input_find(ss, in);
    jp[b][0] = -1;
    if (ju[b] < 0 && profile_input(ss, in, jp[b]) == 0) ju[b] = jp[b][0];
    iy[b] = mg_ss_output_find(ss, c + 1);
    if (ju[b] < 0 || iy[b] < 0) {
      fprintf(stderr, "maglev linear: --bode %s: no %s '%s'\n", o->bode[b], ju[b] < 0 ? "input" : "output",
              ju[b] < 0 ? in : c + 1);
      return MG_EXIT_INPUT;
    }
  }
  size_t nh = (size_t)ss->ny * ss->nu;
  double* f = malloc((size_t)nf * sizeof(double));
  double* hr = malloc(nh * (size_t)nf * sizeof(double));
  double* hi = malloc(nh * (size_t)nf * sizeof(double));
  double* mag = malloc((size_t)nf * nb * sizeof(double));
  double* ph = malloc((size_t)nf * nb * sizeof(double));
  char err[1024];
  int rc = MG_EXIT_OK;
  if (!f || !hr || !hi || !mag || !ph) {
    fprintf(stderr, "maglev linear: out of memory\n");
    rc = MG_EXIT_RUN;
  }
  if (!rc) {
    freqs(o, f);
    if (mg_ss_freqresp(ss, nf, f, hr, hi, err, sizeof(err)) != MG_OK) {
      fprintf(stderr, "maglev linear: %s\n", err);
      rc = MG_EXIT_RUN;
    }
  }
  FILE* out = rc ? NULL : fopen(o->bode_out, "w");
  if (!rc && !out) {
    fprintf(stderr, "maglev linear: cannot write %s\n", o->bode_out);
    rc = MG_EXIT_IO;
  }
  if (out) {
    fprintf(out, "input,output,freq_hz,re,im,magnitude,phase_deg,unit\n");
    for (int b = 0; b < nb; b++) {
      const mgSSInput* in = &ss->in[ju[b]];
      const mgChannel* ch = &ss->m->chan[ss->out[iy[b]]];
      double unwrap = 0, prev = 0;
      for (int k = 0; k < nf; k++) {
        size_t at = (size_t)iy[b] + (size_t)ju[b] * ss->ny + (size_t)k * nh;
        double re = hr[at], im = hi[at];
        if (jp[b][0] >= 0) { /* H_lev + j w H_rate + (j w)^2 H_acc */
          double w = 2 * M_PI * f[k];
          for (int q = 1; q < 3; q++) {
            if (jp[b][q] < 0) continue;
            size_t a2 = (size_t)iy[b] + (size_t)jp[b][q] * ss->ny + (size_t)k * nh;
            double cr = q == 1 ? 0 : -w * w, ci = q == 1 ? w : 0;
            re += cr * hr[a2] - ci * hi[a2];
            im += cr * hi[a2] + ci * hr[a2];
          }
        }
        double p = atan2(im, re) * 180 / M_PI;
        if (k > 0) unwrap += p - prev - 360 * round((p - prev) / 360);
        else unwrap = p;
        prev = p;
        mag[(size_t)b * nf + k] = hypot(re, im);
        ph[(size_t)b * nf + k] = unwrap;
        fprintf(out, "%s,%s,%.10g,%.10g,%.10g,%.10g,%.6f,%s/%s\n", inname[b], ch->name, f[k], re, im,
                hypot(re, im), unwrap, ch->unit, in->unit);
      }
    }
    if (fclose(out)) rc = MG_EXIT_IO;
  }
  if (!rc && o->bode_plot) {
    mgPlotSeries sm[MG_SS_CLI_MAX], sp[MG_SS_CLI_MAX];
    for (int b = 0; b < nb; b++) {
      sm[b] = (mgPlotSeries){o->bode[b], nf, f, &mag[(size_t)b * nf], 0};
      sp[b] = (mgPlotSeries){NULL, nf, f, &ph[(size_t)b * nf], 0};
    }
    mgPlotPanel pn[2] = {{{"magnitude", "f [Hz]", "|H| [output unit / input unit]", 1, 1}, nb, sm, NULL, 1},
                         {{"phase", "f [Hz]", "phase [deg]", 1, 0}, nb, sp, NULL, 0}};
    if (mg_plot_write_panels(o->bode_plot, "Bode diagram (maglev linear)", 2, pn, err, sizeof(err))) {
      fprintf(stderr, "maglev linear: %s\n", err);
      rc = MG_EXIT_IO;
    }
  }
  free(f);
  free(hr);
  free(hi);
  free(mag);
  free(ph);
  return rc;
}

static int psd(const mgStateSpace* ss, const mgSpec* spec, const mgSSCli* o) {
  const mgModel* m = ss->m;
  int veh = o->psd_vehicle ? mg_name2id(m, MG_OBJ_VEHICLE, o->psd_vehicle) : 0;
  if (veh < 0) {
    fprintf(stderr, "maglev linear: --psd-vehicle: no vehicle '%s'\n", o->psd_vehicle);
    return MG_EXIT_INPUT;
  }
  if (m->veh_speed_mode[veh] != 1 || !(m->veh_speed[veh] > 0)) {
    fprintf(stderr, "maglev linear: --psd: vehicle '%s' needs a constant speed > 0\n", m->veh_name[veh]);
    return MG_EXIT_INPUT;
  }
  double v = m->veh_speed[veh];
  char err[1024];
  mgSSIrrComponent comp[8];
  int line = m->veh_line[veh];
  int nc = mg_ss_irr_components(spec, line, comp, 8, err, sizeof(err));
  if (nc < 0 || nc > 8) {
    fprintf(stderr, "maglev linear: --psd: %s\n", nc < 0 ? err : "too many components");
    return MG_EXIT_INPUT;
  }
  if (nc == 0) {
    fprintf(stderr, "maglev linear: --psd: line '%s' has no random irregularities\n", m->line_name[line]);
    return MG_EXIT_INPUT;
  }
  int nf = o->nfreq, np = o->npsd, rc = MG_EXIT_OK;
  int iy[MG_SS_CLI_MAX];
  for (int k = 0; k < np; k++)
    if ((iy[k] = mg_ss_output_find(ss, o->psd[k])) < 0) {
      fprintf(stderr, "maglev linear: --psd: no channel '%s'\n", o->psd[k]);
      return MG_EXIT_INPUT;
    }
  double* f = malloc((size_t)nf * sizeof(double));
  double* S = malloc((size_t)nf * np * sizeof(double));
  if (!f || !S) {
    free(f);
    free(S);
    return MG_EXIT_RUN;
  }
  freqs(o, f);
  for (int k = 0; k < np && !rc; k++)
    if (mg_ss_output_psd(ss, iy[k], veh, v, nc, comp, nf, f, &S[(size_t)k * nf], err, sizeof(err)) != MG_OK) {
      fprintf(stderr, "maglev linear: --psd %s: %s\n", o->psd[k], err);
      rc = MG_EXIT_RUN;
    }
  FILE* out = rc ? NULL : fopen(o->psd_out, "w");
  if (!rc && !out) {
    fprintf(stderr, "maglev linear: cannot write %s\n", o->psd_out);
    rc = MG_EXIT_IO;
  }
  if (out) {
    fprintf(out, "channel,freq_hz,psd,unit\n");
    for (int k = 0; k < np; k++) {
      const mgChannel* ch = &m->chan[ss->out[iy[k]]];
      double var = 0;
      for (int i = 0; i < nf; i++) {
        fprintf(out, "%s,%.10g,%.10g,(%s)^2/Hz\n", ch->name, f[i], S[(size_t)k * nf + i], ch->unit);
        if (i) var += 0.5 * (S[(size_t)k * nf + i] + S[(size_t)k * nf + i - 1]) * (f[i] - f[i - 1]);
      }
      fprintf(stderr, "maglev linear: predicted r.m.s. of %s over %g-%g Hz (speed %g m/s, %d irregularity components): %.6g %s\n",
             ch->name, o->fmin, o->fmax, v, nc, sqrt(var), ch->unit);
    }
    if (fclose(out)) rc = MG_EXIT_IO;
  }
  if (!rc && o->psd_plot) {
    mgPlotSeries s[MG_SS_CLI_MAX];
    for (int k = 0; k < np; k++) s[k] = (mgPlotSeries){o->psd[k], nf, f, &S[(size_t)k * nf], 0};
    mgPlotSpec ps = {"output PSD from the irregularity PSD (maglev linear)", "f [Hz]",
                     "PSD [unit^2/Hz]", 1, 1};
    if (mg_plot_write(o->psd_plot, &ps, np, s, err, sizeof(err))) {
      fprintf(stderr, "maglev linear: %s\n", err);
      rc = MG_EXIT_IO;
    }
  }
  free(f);
  free(S);
  return rc;
}

int mg_ss_cli_run(const mgModel* m, const mgSpec* spec, mgData* d, const double* A,
                  const mgSSCli* o0, const char* matdir) {
  mgSSCli o = *o0;
  if (!(o.fmin < o.fmax)) {
    fprintf(stderr, "maglev linear: --fmin must be below --fmax\n");
    return MG_EXIT_USAGE;
  }
  /* the Bode pairs' inputs and outputs, the PSD's guideway inputs and channels */
  char pairs[MG_SS_CLI_MAX][2 * MG_CHAN_NAME_MAX];
  for (int b = 0; b < o.nbode; b++) {
    snprintf(pairs[b], sizeof(pairs[b]), "%s", o.bode[b]);
    char* c = strrchr(pairs[b], ':');
    *c = 0;
    size_t n = strlen(pairs[b]);
    if (n > 8 && (!strcmp(pairs[b] + n - 8, ".irr_lev") || !strcmp(pairs[b] + n - 8, ".irr_gui"))) {
      /* the profile input: POINT.lev* or POINT.gui* */
      memmove(pairs[b] + n - 8 + 1, pairs[b] + n - 3, 3);
      pairs[b][n - 8 + 4] = '*';
      pairs[b][n - 8 + 5] = 0;
    }
    if (o.nin < MG_SS_CLI_MAX + 2) o.in[o.nin++] = pairs[b];
    if (o.nout < MG_SS_CLI_MAX + 2) o.out[o.nout++] = c + 1;
  }
  const char* extra_in[2] = {"*.lev*", "*.gui*"};
  char* ins[3 * MG_SS_CLI_MAX + 4];
  const char* outs[3 * MG_SS_CLI_MAX + 4];
  int ni = 0, no = 0;
  for (int i = 0; i < o.nin; i++) ins[ni++] = (char*)o.in[i];
  for (int i = 0; i < o.nout; i++) outs[no++] = o.out[i];
  if (o.npsd) {
    for (int i = 0; i < 2; i++) ins[ni++] = (char*)extra_in[i];
    for (int i = 0; i < o.npsd; i++) outs[no++] = o.psd[i];
  }
  char err[1024];
  mgStateSpace* ss = NULL;
  if (mg_ss_build(m, d, ni, (const char* const*)ins, no, outs, &ss, err, sizeof(err)) != MG_OK) {
    fprintf(stderr, "maglev linear: %s\n", err);
    return MG_EXIT_INPUT;
  }
  fprintf(stderr, "maglev linear: state space: %d states, %d inputs, %d outputs\n", ss->nx, ss->nu, ss->ny);
  int rc = MG_EXIT_OK;
  if (matdir) rc = write_matrices(ss, A, matdir);
  if (!rc && o.nbode) rc = bode(ss, &o);
  if (!rc && o.npsd) rc = psd(ss, spec, &o);
  mg_ss_free(ss);
  return rc;
}
