/* The state-space model with named inputs and outputs
 * (tests/data/models/psd_body.yaml: a body in heave and pitch on two
 * spring-damper magnets at x = +-a, over a vertical Fryba profile):
 * (a) A against mg_linearize (a second linearisation path);
 * (b) H(j w) from mag1.lev, mag1.lev_rate to frame.az and mag1.gap against
 *     the closed form of the 2-DOF equations of motion
 *     (K + j w C - w^2 M) q = (k + j w c) [1, -x_1]^T r;
 * (c) H from a force frame.fz to frame.az: -w^2 [M - ...]^-1 (closed form);
 * (d) the output PSD of frame.az and mag1.gap predicted by the spectral
 *     method (seed 000 eq. 48 through the points' time shifts) against the
 *     Welch PSD (FFTW, Hann, 50 % overlap) of a 400 s time-domain run of
 *     the same model: band powers and the total variance. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/equilibrium.h"
#include "maglev/irregularity.h"
#include "maglev/model.h"
#include "maglev/sim.h"
#include "maglev/spec.h"
#include "maglev/statespace.h"
#include "maglev/status.h"

#define MODEL MG_SOURCE_DIR "/tests/data/models/psd_body.yaml"
#define NSEG 1024
#define T_SKIP 20.0 /* s, start transient not used by the Welch estimate */

static double param(const mgModel* m, const char* name) {
  int i = mg_name2id(m, MG_OBJ_PARAM, name);
  return i >= 0 ? m->param_value[i] : NAN;
}

typedef struct {
  int n, cap;
  double* y[2];
  int ch[2];
} Rec;

static int record(const mgModel* m, const mgData* d, void* ctx) {
  Rec* r = ctx;
  if (d->t < T_SKIP - 1e-9) return 0;
  if (r->n == r->cap) return 1;
  for (int i = 0; i < 2; i++) r->y[i][r->n] = mg_channel_value(m, d, r->ch[i]);
  r->n++;
  return 0;
}

/* closed form of the 2-DOF body: z (up) and pitch theta, magnet i at x_i,
 * vertical force k (r_i - z_i) + c (r_i' - z_i'), z_i = z - x_i theta */
static void closed_form(double w, double mass, double Iy, double k, double c, double a,
                        double complex F[2], double complex q[2]) {
  double x[2] = {a, -a};
  double complex kc = k + I * w * c;
  double complex K00 = 0, K01 = 0, K11 = 0;
  for (int i = 0; i < 2; i++) {
    K00 += kc;
    K01 += -kc * x[i];
    K11 += kc * x[i] * x[i];
  }
  K00 -= w * w * mass;
  K11 -= w * w * Iy;
  double complex det = K00 * K11 - K01 * K01;
  q[0] = (K11 * F[0] - K01 * F[1]) / det;
  q[1] = (K00 * F[1] - K01 * F[0]) / det;
}

int main(void) {
  char err[1024];
  mgSpec* spec = mg_spec_load(MODEL, 0, NULL, err, sizeof(err));
  mgModel* m = spec ? mg_compile(spec, err, sizeof(err)) : NULL;
  if (!check_true("model loads", m != NULL)) {
    printf("%s\n", err);
    return mg_check_done();
  }
  mgData* d = mg_data_create(m);
  mgEquilibriumInfo info;
  check_status("equilibrium", mg_equilibrium(m, d, MG_EQ_AUTO, &info, err, sizeof(err)), MG_OK);
  const char* in[] = {"*.lev*", "frame.fz"};
  const char* out[] = {"frame.az", "mag1.gap", "floor.az"};
  mgStateSpace* ss = NULL;
  int rc = mg_ss_build(m, d, 2, in, 3, out, &ss, err, sizeof(err));
  if (!check_status("state space built", rc, MG_OK)) {
    printf("%s\n", err);
    return mg_check_done();
  }
  check_int("inputs: 2 points x 3 orders + frame.fz", ss->nu, 7);
  check_int("outputs", ss->ny, 3);
  int nx = ss->nx;

  /* (a) A against mg_linearize */
  double* A2 = malloc((size_t)nx * nx * sizeof(double));
  check_status("mg_linearize", mg_linearize(m, d, A2), MG_OK);
  double da = 0, amax = 0;
  for (int i = 0; i < nx * nx; i++) {
    da = fmax(da, fabs(ss->A[i] - A2[i]));
    amax = fmax(amax, fabs(A2[i]));
  }
  check_abs("A vs mg_linearize (max difference / max |a_ij|)", da / amax, 0, 1e-7);
  free(A2);

  /* (b), (c) frequency response against the closed form */
  double mass = param(m, "m"), Iy = param(m, "Iy"), k = param(m, "k"), c = param(m, "c"),
         a = param(m, "a"), v = param(m, "v");
  int jl = mg_ss_input_find(ss, "mag1.lev"), jr = mg_ss_input_find(ss, "mag1.lev_rate");
  int jf = mg_ss_input_find(ss, "frame.fz");
  int iaz = mg_ss_output_find(ss, "frame.az"), igap = mg_ss_output_find(ss, "mag1.gap");
  check_true("inputs and outputs found by name", jl >= 0 && jr >= 0 && jf >= 0 && iaz >= 0 && igap >= 0);
  const double fq[4] = {0.73, 1.61, 2.385, 7.9};
  double hr[3 * 7 * 4], hi[3 * 7 * 4];
  check_status("freqresp", mg_ss_freqresp(ss, 4, fq, hr, hi, err, sizeof(err)), MG_OK);
  double e_az = 0, e_gap = 0, e_f = 0;
  for (int kf = 0; kf < 4; kf++) {
    double w = 2 * M_PI * fq[kf];
    /* the irregularity r at magnet 1 (x = +a) with r' = j w r: lev + j w lev_rate */
    double complex kc = k + I * w * c, F[2] = {kc, -kc * a}, q[2];
    closed_form(w, mass, Iy, k, c, a, F, q);
    double complex az = -w * w * q[0];
    double complex gap = 1.0 - (q[0] - a * q[1]); /* gap = S0 - z_1 + r */
    size_t base = (size_t)kf * 3 * 7;
#define H(i, j) (hr[base + (i) + 3 * (j)] + I * hi[base + (i) + 3 * (j)])
    double complex haz = H(iaz, jl) + I * w * H(iaz, jr);
    double complex hgap = H(igap, jl) + I * w * H(igap, jr);
    e_az = fmax(e_az, cabs(haz - az) / cabs(az));
    e_gap = fmax(e_gap, cabs(hgap - gap) / cabs(gap));
    double complex Ff[2] = {1, 0}, qf[2];
    closed_form(w, mass, Iy, k, c, a, Ff, qf);
    e_f = fmax(e_f, cabs(H(iaz, jf) - (-w * w * qf[0])) / cabs(w * w * qf[0]));
#undef H
  }
  check_abs("H(mag1 irregularity -> frame.az) vs closed form, 4 frequencies (max rel.)", e_az, 0, 1e-5);
  check_abs("H(mag1 irregularity -> mag1.gap) vs closed form (max rel.)", e_gap, 0, 1e-5);
  check_abs("H(frame.fz -> frame.az) vs closed form (max rel.)", e_f, 0, 1e-5);

  /* (d) output PSD: spectral method vs Welch of a long run */
  mgSSIrrComponent comp[4];
  int ncomp = mg_ss_irr_components(spec, 0, comp, 4, err, sizeof(err));
  check_int("irregularity components of line 0 (vertical only)", ncomp, 1);
  mgSimOptions opt;
  mg_sim_options_default(m, &opt);
  Rec r = {0, (int)((opt.t1 - T_SKIP) * opt.rate) + 4, {NULL, NULL}, {ss->out[iaz], ss->out[igap]}};
  r.y[0] = malloc((size_t)r.cap * sizeof(double));
  r.y[1] = malloc((size_t)r.cap * sizeof(double));
  mg_data_reset(m, d);
  mgSimStats st;
  check_status("time-domain run", mg_simulate(m, d, &opt, record, &r, &st, err, sizeof(err)), MG_OK);
  printf("run: %d samples after %g s at %g Hz\n", r.n, T_SKIP, opt.rate);
  int nb = NSEG / 2 + 1;
  double* om = malloc((size_t)nb * sizeof(double));
  double* Sw = malloc((size_t)nb * sizeof(double));
  double* fk = malloc((size_t)nb * sizeof(double));
  double* Sp = malloc((size_t)nb * sizeof(double));
  const char* oname[2] = {"frame.az", "mag1.gap"};
  int oidx[2] = {iaz, igap};
  static const double band[][2] = {{0.4, 0.9}, {0.9, 1.4}, {1.4, 1.9}, {1.9, 2.6}, {2.6, 4.0},
                                   {4.0, 7.0}, {7.0, 11.5}};
  const int nband = (int)(sizeof(band) / sizeof(band[0]));
  for (int o = 0; o < 2; o++) {
    int nsg = mg_irr_welch(r.y[o], r.n, 1.0 / opt.rate, NSEG, om, Sw, err, sizeof(err));
    check_true("Welch estimate", nsg > 10);
    for (int i = 0; i < nb; i++) {
      fk[i] = om[i] / (2 * M_PI);
      Sw[i] *= 2 * M_PI; /* per rad/s -> per Hz */
    }
    fk[0] = 1e-6;
    rc = mg_ss_output_psd(ss, oidx[o], 0, v, ncomp, comp, nb, fk, Sp, err, sizeof(err));
    check_status("predicted PSD", rc, MG_OK);
    double df = fk[2] - fk[1], vw = 0, vp = 0;
    for (int b = 0; b < nband; b++) {
      double pw = 0, pp = 0;
      for (int i = 1; i < nb; i++)
        if (fk[i] >= band[b][0] && fk[i] < band[b][1]) pw += Sw[i] * df, pp += Sp[i] * df;
      char what[160];
      snprintf(what, sizeof(what), "%s: band power %.1f-%.1f Hz, Welch of the run vs spectral method",
               oname[o], band[b][0], band[b][1]);
      check_rel(what, pw, pp, 0.15);
      vw += pw;
      vp += pp;
    }
    char what[160];
    snprintf(what, sizeof(what), "%s: variance 0.4-11.5 Hz, Welch vs spectral", oname[o]);
    check_rel(what, vw, vp, 0.06);
  }
  free(om);
  free(Sw);
  free(fk);
  free(Sp);
  free(r.y[0]);
  free(r.y[1]);
  /* errors */
  mgStateSpace* bad = NULL;
  const char* nope[] = {"nothing.*"};
  check_status("input pattern matching nothing", mg_ss_build(m, d, 1, nope, 0, NULL, &bad, err, sizeof(err)),
               MG_ERR_INPUT);
  printf("  (%s)\n", err);
  check_status("output pattern matching nothing", mg_ss_build(m, d, 0, NULL, 1, nope, &bad, err, sizeof(err)),
               MG_ERR_INPUT);
  printf("  (%s)\n", err);
  mg_ss_free(ss);
  mg_data_free(d);
  mg_model_free(m);
  mg_spec_free(spec);
  return mg_check_done();
}
