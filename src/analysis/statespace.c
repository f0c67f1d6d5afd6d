/* The linear state-space model (A, B, C, D) with named inputs and outputs,
 * its frequency response and the output PSD under random irregularities
 * (statespace.h; docs/linear-analysis.md). */
#include "maglev/statespace.h"

#include <complex.h>
#include <fnmatch.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "maglev/equilibrium.h"
#include "maglev/jacobian.h"
#include "maglev/spec.h"
#include "maglev/status.h"

/* typical magnitudes of the inputs for the difference steps */
#define MG_SS_SCALE_W 1e-3   /* m: guideway displacement, gap reference */
#define MG_SS_SCALE_F 1e3    /* N, N m: forces and moments */
#define MG_SS_SCALE_X 1e-3   /* state floor, as mg_linearize (equilibrium.c) */

static const char* const order_suffix[3] = {"", "_rate", "_acc"};
static const char* const order_unit[3] = {"m", "m/s", "m/s^2"};
static const char* const force_name[6] = {"fx", "fy", "fz", "mx", "my", "mz"};

int mg_ss_inputs_all(const mgModel* m, mgSSInput* list, int max) {
  int n = 0;
#define MG_SS_ADD(K, I, O, U, ...)                                  \
  do {                                                              \
    if (n < max) {                                                  \
      snprintf(list[n].name, sizeof(list[n].name), __VA_ARGS__);    \
      list[n].kind = K, list[n].index = I, list[n].order = O;       \
      list[n].unit = U;                                             \
    }                                                               \
    n++;                                                            \
  } while (0)
  for (int p = 0; p < m->z.nmagpt; p++)
    for (int o = 0; o < 3; o++)
      MG_SS_ADD(MG_SS_IN_LEV, p, o, order_unit[o], "%s.lev%s", m->pt_name[p], order_suffix[o]);
  for (int p = 0; p < m->z.nmagpt; p++)
    for (int o = 0; o < 3; o++)
      MG_SS_ADD(MG_SS_IN_GUI, p, o, order_unit[o], "%s.gui%s", m->pt_name[p], order_suffix[o]);
  for (int b = 0; b < m->z.nbody; b++)
    for (int a = 0; a < 6; a++)
      MG_SS_ADD(MG_SS_IN_FORCE, 6 * b + a, 0, a < 3 ? "N" : "N m", "%s.%s", m->body_name[b],
                force_name[a]);
  for (int p = 0; p < m->z.nmagpt; p++)
    if (m->mag_ctrl[m->pt_mag[p]].type) MG_SS_ADD(MG_SS_IN_GAPREF, p, 0, "m", "%s.gap_ref", m->pt_name[p]);
#undef MG_SS_ADD
  return n;
}

void mg_ss_free(mgStateSpace* ss) {
  if (!ss) return;
  free(ss->A);
  free(ss->B);
  free(ss->C);
  free(ss->D);
  free(ss->in);
  free(ss->out);
  free(ss);
}

/* the evaluation (x, u) -> (x', y) */
typedef struct {
  const mgModel* m;
  mgData* d;
  const mgStateSpace* ss;
  double* w;    /* (nmagpt x 6) guideway inputs */
  double* xdot; /* (nx) */
} EvalCtx;

static int eval(double t, const double* z, double* out, void* ctx) {
  EvalCtx* c = ctx;
  const mgModel* m = c->m;
  mgData* d = c->d;
  const mgStateSpace* ss = c->ss;
  int nx = m->z.nx;
  memset(c->w, 0, 6 * (size_t)m->z.nmagpt * sizeof(double));
  memset(d->ext_f, 0, 6 * (size_t)m->z.nbody * sizeof(double));
  memset(d->gap_ref, 0, (size_t)m->z.nmagpt * sizeof(double));
  static const int lev_slot[3] = {1, 3, 5}, gui_slot[3] = {0, 2, 4};
  for (int j = 0; j < ss->nu; j++) {
    const mgSSInput* in = &ss->in[j];
    double v = z[nx + j];
    switch (in->kind) {
      case MG_SS_IN_LEV: c->w[6 * in->index + lev_slot[in->order]] += v; break;
      case MG_SS_IN_GUI: c->w[6 * in->index + gui_slot[in->order]] += v; break;
      case MG_SS_IN_FORCE: d->ext_f[in->index] += v; break;
      default: d->gap_ref[in->index] += v; break;
    }
  }
  d->inputs_on = 1;
  mgGuideway gw = {NULL, NULL, NULL, c->w};
  int r = mg_forward(m, d, m->st_x >= 0 ? NULL : &gw, t, z, c->xdot);
  if (r == 0) mg_forward_outputs(m, d, m->st_x >= 0 ? NULL : &gw, t, z);
  d->inputs_on = 0;
  if (r) return r;
  memcpy(out, c->xdot, (size_t)nx * sizeof(double));
  for (int i = 0; i < ss->ny; i++) out[nx + i] = mg_channel_value(m, d, ss->out[i]);
  return 0;
}

static int any_match(const char* name, int n, const char* const* pat) {
  for (int i = 0; i < n; i++)
    if (fnmatch(pat[i], name, 0) == 0) return 1;
  return 0;
}

int mg_ss_build(const mgModel* m, mgData* d, int nin, const char* const* in_pat, int nout,
                const char* const* out_pat, mgStateSpace** out, char* err, size_t errsz) {
  *out = NULL;
  int nall = mg_ss_inputs_all(m, NULL, 0);
  mgSSInput* all = malloc((size_t)(nall ? nall : 1) * sizeof(*all));
  mgStateSpace* ss = calloc(1, sizeof(*ss));
  if (!all || !ss) {
    free(all);
    free(ss);
    return snprintf(err, errsz, "out of memory"), MG_ERR_MEMORY;
  }
  mg_ss_inputs_all(m, all, nall);
  /* every pattern must match something */
  for (int i = 0; i < nin; i++) {
    int hit = 0;
    for (int j = 0; j < nall && !hit; j++) hit = fnmatch(in_pat[i], all[j].name, 0) == 0;
    if (!hit) {
      snprintf(err, errsz,
               "input pattern '%s' matches no input (POINT.lev[_rate|_acc], POINT.gui[...], "
               "BODY.fx ... .mz, POINT.gap_ref: docs/linear-analysis.md)",
               in_pat[i]);
      free(all);
      free(ss);
      return MG_ERR_INPUT;
    }
  }
  int nu = 0;
  for (int j = 0; j < nall; j++)
    if (any_match(all[j].name, nin, in_pat)) all[nu++] = all[j];
  for (int j = 0; j < nu; j++)
    if ((all[j].kind == MG_SS_IN_LEV || all[j].kind == MG_SS_IN_GUI) && m->st_x >= 0) {
      snprintf(err, errsz,
               "input %s: guideway inputs need a model without structure states (rigid guideway "
               "or partitioned coupling)",
               all[j].name);
      free(all);
      free(ss);
      return MG_ERR_INPUT;
    }
  int* sel = malloc(((size_t)m->nchan + 1) * sizeof(int));
  if (!sel) {
    free(all);
    free(ss);
    return snprintf(err, errsz, "out of memory"), MG_ERR_MEMORY;
  }
  for (int i = 0; i < nout; i++)
    if (mg_channels_select(m, 1, &out_pat[i], sel) == 0) {
      snprintf(err, errsz, "output pattern '%s' matches no channel (`maglev channels MODEL`)",
               out_pat[i]);
      free(sel);
      free(all);
      free(ss);
      return MG_ERR_INPUT;
    }
  int ny = nout ? mg_channels_select(m, nout, out_pat, sel) : 0;
  int nx = m->z.nx, nz = nx + nu, nf = nx + ny;
  ss->nx = nx, ss->nu = nu, ss->ny = ny, ss->m = m;
  ss->in = all;
  ss->out = sel;
  ss->A = malloc(((size_t)nx * nx + 1) * sizeof(double));
  ss->B = malloc(((size_t)nx * nu + 1) * sizeof(double));
  ss->C = malloc(((size_t)ny * nx + 1) * sizeof(double));
  ss->D = malloc(((size_t)ny * nu + 1) * sizeof(double));
  double* z = malloc((size_t)nz * sizeof(double) + 8);
  double* col = malloc((size_t)nf * sizeof(double) + 8);
  double* work = malloc((size_t)nf * sizeof(double) + 8);
  double* xs = malloc((size_t)nz * sizeof(double) + 8);
  EvalCtx c = {m, d, ss, malloc(6 * (size_t)m->z.nmagpt * sizeof(double) + 8),
               malloc((size_t)nx * sizeof(double) + 8)};
  int rc = MG_OK;
  if (!ss->A || !ss->B || !ss->C || !ss->D || !z || !col || !work || !xs || !c.w || !c.xdot) {
    snprintf(err, errsz, "out of memory");
    rc = MG_ERR_MEMORY;
  }
  if (rc == MG_OK) {
    memcpy(z, d->x, (size_t)nx * sizeof(double));
    for (int i = 0; i < nx; i++) xs[i] = MG_SS_SCALE_X;
    for (int j = 0; j < nu; j++) {
      z[nx + j] = 0;
      xs[nx + j] = ss->in[j].kind == MG_SS_IN_FORCE ? MG_SS_SCALE_F : MG_SS_SCALE_W;
    }
    mgFdOptions fo = {1, 0, 1, xs, 1};
    for (int j = 0; j < nz && rc == MG_OK; j++) {
      int fret = 0;
      rc = mg_jacobian_fd_column(eval, &c, 0, nz, z, nf, NULL, j, &fo, col, work, &fret);
      if (rc != MG_OK) {
        snprintf(err, errsz, "linearisation failed at %s %d (%s)", j < nx ? "state" : "input",
                 j < nx ? j : j - nx, mg_strerror(rc));
        break;
      }
      double* top = j < nx ? &ss->A[(size_t)j * nx] : &ss->B[(size_t)(j - nx) * nx];
      double* bot = j < nx ? &ss->C[(size_t)j * ny] : &ss->D[(size_t)(j - nx) * ny];
      memcpy(top, col, (size_t)nx * sizeof(double));
      memcpy(bot, col + nx, (size_t)ny * sizeof(double));
    }
    /* leave d at the operating point */
    double* xd = c.xdot;
    mg_eval(m, d, 0, d->x, xd);
  }
  free(z);
  free(col);
  free(work);
  free(xs);
  free(c.w);
  free(c.xdot);
  if (rc != MG_OK) {
    mg_ss_free(ss);
    return rc;
  }
  *out = ss;
  return MG_OK;
}

int mg_ss_input_find(const mgStateSpace* ss, const char* name) {
  for (int j = 0; ss && name && j < ss->nu; j++)
    if (strcmp(ss->in[j].name, name) == 0) return j;
  return -1;
}

int mg_ss_output_find(const mgStateSpace* ss, const char* name) {
  for (int i = 0; ss && name && i < ss->ny; i++)
    if (strcmp(ss->m->chan[ss->out[i]].name, name) == 0) return i;
  return -1;
}

int mg_ss_freqresp(const mgStateSpace* ss, int nf, const double* f, double* hr, double* hi,
                   char* err, size_t errsz) {
  int n = ss->nx, nu = ss->nu, ny = ss->ny;
  if (nf < 0 || (nf > 0 && (!f || !hr || !hi))) return snprintf(err, errsz, "bad arguments"), MG_ERR_INPUT;
  if (nu == 0 || ny == 0) return MG_OK;
  double complex* M = malloc(((size_t)n * n + 1) * sizeof(double complex));
  double complex* X = malloc(((size_t)n * nu + 1) * sizeof(double complex));
  lapack_int* piv = malloc(((size_t)n + 1) * sizeof(lapack_int));
  if (!M || !X || !piv) {
    free(M);
    free(X);
    free(piv);
    return snprintf(err, errsz, "out of memory"), MG_ERR_MEMORY;
  }
  int rc = MG_OK;
  for (int k = 0; k < nf && rc == MG_OK; k++) {
    double w = 2 * M_PI * f[k];
    /* (j w I - A) X = B */
    for (size_t i = 0; i < (size_t)n * n; i++) M[i] = -ss->A[i];
    for (int i = 0; i < n; i++) M[(size_t)i * n + i] += I * w;
    for (size_t i = 0; i < (size_t)n * nu; i++) X[i] = ss->B[i];
    lapack_int info = n ? LAPACKE_zgesv(LAPACK_COL_MAJOR, n, nu, (lapack_complex_double*)M, n, piv,
                                        (lapack_complex_double*)X, n)
                        : 0;
    if (info > 0) {
      snprintf(err, errsz, "j w I - A is singular at f = %g Hz (a pole on the imaginary axis)", f[k]);
      rc = MG_ERR_SINGULAR;
      break;
    }
    if (info < 0) {
      snprintf(err, errsz, "LAPACKE_zgesv failed (%d)", (int)info);
      rc = MG_ERR_LAPACK;
      break;
    }
    /* H = C X + D */
    for (int j = 0; j < nu; j++)
      for (int i = 0; i < ny; i++) {
        double complex h = ss->D[(size_t)j * ny + i];
        for (int l = 0; l < n; l++) h += ss->C[(size_t)l * ny + i] * X[(size_t)j * n + l];
        size_t o = (size_t)i + (size_t)j * ny + (size_t)k * ny * nu;
        hr[o] = creal(h);
        hi[o] = cimag(h);
      }
  }
  free(M);
  free(X);
  free(piv);
  return rc;
}

int mg_ss_irr_components(const mgSpec* s, int line, mgSSIrrComponent* c, int max, char* err,
                         size_t errsz) {
  if (line < 0 || line >= s->track.nline) return snprintf(err, errsz, "no line %d", line), -1;
  const mgIrrRailSpec* rs = s->track.line[line].irr;
  if (!rs) return 0;
  int n = 0;
  for (int i = 0; i < 4; i++) {
    const mgIrrRailSource* src = &rs->src[i];
    if (src->kind == MG_IRR_SRC_NONE) continue;
    if (src->kind != MG_IRR_SRC_SPEC) {
      snprintf(err, errsz, "line %d: source %d is a measured profile (a CSV file): no PSD", line, i);
      return -1;
    }
    double coef[MG_IRR_NLEVEL] = {0, 0, 0, 0};
    if (rs->combine) { /* seed 000 eqs (53)-(56) as irregularity_rails.c */
      switch (i) {
        case MG_IRR_COMP_VERTICAL: coef[0] = coef[1] = 1; break;
        case MG_IRR_COMP_CROSSLEVEL:
          coef[0] = rs->coherent ? 0 : rs->half_gauge;
          coef[1] = rs->coherent ? 0 : -rs->half_gauge;
          break;
        case MG_IRR_COMP_ALIGNMENT: coef[2] = coef[3] = 1; break;
        default:
          coef[2] = rs->coherent ? 0 : -0.5;
          coef[3] = rs->coherent ? 0 : 0.5;
          break;
      }
    } else if (rs->coherent) {
      if (i & 1) continue; /* the right levels repeat the left ones */
      coef[i] = coef[i + 1] = 1;
    } else {
      coef[i] = 1;
    }
    if (n < max) {
      c[n].line = line;
      c[n].psd = src->spec.psd;
      c[n].psd.tab = src->spec.psd.tab; /* borrowed */
      c[n].omega_lo = 2 * M_PI / src->spec.lambda_max;
      c[n].omega_hi = 2 * M_PI / src->spec.lambda_min;
      c[n].factor = rs->factor > 0 ? rs->factor : 1;
      memcpy(c[n].coef, coef, sizeof(coef));
    }
    n++;
  }
  return n;
}

int mg_ss_output_psd(const mgStateSpace* ss, int iy, int vehicle, double v, int ncomp,
                     const mgSSIrrComponent* comp, int nf, const double* f, double* psd,
                     char* err, size_t errsz) {
  const mgModel* m = ss->m;
  int nu = ss->nu, ny = ss->ny;
  if (iy < 0 || iy >= ny || vehicle < 0 || vehicle >= m->z.nvehicle || !(v > 0))
    return snprintf(err, errsz, "output PSD: bad output, vehicle or speed (v = %g)", v), MG_ERR_INPUT;
  double* hr = malloc(((size_t)ny * nu + 1) * sizeof(double));
  double* hi = malloc(((size_t)ny * nu + 1) * sizeof(double));
  if (!hr || !hi) {
    free(hr);
    free(hi);
    return snprintf(err, errsz, "out of memory"), MG_ERR_MEMORY;
  }
  int rc = MG_OK;
  for (int k = 0; k < nf && rc == MG_OK; k++) {
    psd[k] = 0;
    rc = mg_ss_freqresp(ss, 1, &f[k], hr, hi, err, errsz);
    if (rc != MG_OK) break;
    double w = 2 * M_PI * f[k];
    double complex jw = I * w;
    for (int c = 0; c < ncomp; c++) {
      const mgSSIrrComponent* cp = &comp[c];
      double Om = w / v;
      if (!(Om >= cp->omega_lo && Om <= cp->omega_hi)) continue;
      /* sum over the points of the component's line and the vehicle */
      double complex h = 0;
      for (int j = 0; j < nu; j++) {
        const mgSSInput* in = &ss->in[j];
        if (in->kind != MG_SS_IN_LEV && in->kind != MG_SS_IN_GUI) continue;
        int p = in->index, u = m->pt_mag[p];
        if (m->pt_vehicle[p] != vehicle || m->mag_line[u] != cp->line) continue;
        int lev = in->kind == MG_SS_IN_LEV ? m->pt_lev[p] : m->pt_gui[p];
        double cf = cp->coef[lev];
        if (cf == 0) continue;
        /* guidance inputs are in vehicle y: dir * the track's (left) y */
        if (in->kind == MG_SS_IN_GUI) cf *= m->veh_dir[vehicle];
        double complex hp = hr[(size_t)iy + (size_t)j * ny] + I * hi[(size_t)iy + (size_t)j * ny];
        double complex der = in->order == 0 ? 1 : in->order == 1 ? jw : jw * jw;
        /* the point sees r(s) x_p / v earlier than the vehicle origin */
        h += cf * hp * der * cexp(jw * m->pt_x[p] / v);
      }
      double St = mg_irr_psd_eval(&cp->psd, Om) * 2 * M_PI / v / (cp->factor * cp->factor);
      psd[k] += creal(h * conj(h)) * St;
    }
  }
  free(hr);
  free(hi);
  return rc;
}
