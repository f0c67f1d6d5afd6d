/* Synthesis of random profiles: harmonic superposition (seed 000 eq. 52) and
 * its FFT form on the DFT frequency grid (FFTW), tabulated with analytic
 * first and second derivatives (needed by seed 000 eqs. 46-47). */
#include <fftw3.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "guideway/irregularity_internal.h"
#include "maglev/limits.h"

/* bytes identical on every machine: no fused multiply-add contraction
 * (GCC in ISO C mode does not contract; clang needs the pragma) */
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

#define TWO_PI 6.283185307179586476925
#define BLOCK 512 /* nodes per block of the harmonic kernel (three buffers fit L1) */
#define LANES 8   /* independent rotation chains per harmonic */

void mg_irr_spec_default(mgIrrSpec* s) {
  memset(s, 0, sizeof(*s));
  mg_irr_psd_default(&s->psd, MG_IRR_FRYBA_VERTICAL);
  s->lambda_min = 1.0;
  s->lambda_max = 100.0;
  s->harmonics = 3000;
  s->method = MG_IRR_HARMONIC;
  s->dx = 0.1;
  s->length = 1000.0;
  s->factor = 1.0;
  s->seed = 1;
}

void mg_irr_spec_free(mgIrrSpec* s) { mg_irr_psd_free(&s->psd); }

int mg_irr_spec_check(const mgIrrSpec* s, char* err, size_t errsz) {
  if (mg_irr_psd_check(&s->psd, err, errsz)) return -1;
  if (!(s->lambda_min > 0) || !isfinite(s->lambda_max)) {
    snprintf(err, errsz, "lambda_min: must be > 0 (got %g)", s->lambda_min);
    return -1;
  }
  if (!(s->lambda_min < s->lambda_max)) {
    snprintf(err, errsz, "lambda_min: must be < lambda_max (got %g >= %g)", s->lambda_min,
             s->lambda_max);
    return -1;
  }
  if (!(s->dx > 0)) {
    snprintf(err, errsz, "dx: must be > 0 (got %g)", s->dx);
    return -1;
  }
  if (!(s->dx < 0.5 * s->lambda_min)) {
    snprintf(err, errsz, "dx: must be < lambda_min/2 = %g (got %g)", 0.5 * s->lambda_min, s->dx);
    return -1;
  }
  if (!(s->length > 0) || !isfinite(s->length)) {
    snprintf(err, errsz, "length: must be > 0 (got %g)", s->length);
    return -1;
  }
  double ns = s->length / s->dx + 1; /* samples, in floating point before any cast */
  if (!(ns <= (double)MG_LIMIT_IRR_SAMPLES)) {
    snprintf(err, errsz,
             "length: %g m at dx = %g m gives %.4g samples, exceeding the limit of %ld "
             "(MG_LIMIT_IRR_SAMPLES)",
             s->length, s->dx, ns, MG_LIMIT_IRR_SAMPLES);
    return -1;
  }
  if (s->method == MG_IRR_HARMONIC && (s->harmonics < 1 || s->harmonics > 10000000)) {
    snprintf(err, errsz, "harmonics: must be in 1..1e7 (got %d)", s->harmonics);
    return -1;
  }
  if (s->method == MG_IRR_HARMONIC && !((double)s->harmonics * ns <= MG_LIMIT_IRR_WORK)) {
    snprintf(err, errsz,
             "harmonics: %d harmonics on %.4g samples (%.3g terms) exceed the limit of %.3g "
             "terms of the harmonic synthesis (MG_LIMIT_IRR_WORK; method: fft needs none)",
             s->harmonics, ns, (double)s->harmonics * ns, MG_LIMIT_IRR_WORK);
    return -1;
  }
  if (s->method != MG_IRR_HARMONIC && s->method != MG_IRR_FFT) {
    snprintf(err, errsz, "method: must be harmonic or fft");
    return -1;
  }
  if (!(s->factor > 0) || !isfinite(s->factor)) {
    snprintf(err, errsz, "factor: must be > 0 (got %g)", s->factor);
    return -1;
  }
  const mgIrrDiscrete* d = &s->discrete;
  if (!(d->span >= 0) || !(d->pillar_sigma >= 0) || !(d->stator_length >= 0) ||
      !(d->stator_tol >= 0)) {
    snprintf(err, errsz, "discrete: lengths and tolerances must be >= 0");
    return -1;
  }
  /* the PSD must be non-negative over the band */
  double wlo = TWO_PI / s->lambda_max, whi = TWO_PI / s->lambda_min;
  if (s->psd.model == MG_IRR_TABLE &&
      (wlo < s->psd.tab[0] || whi > s->psd.tab[2 * (s->psd.ntab - 1)])) {
    snprintf(err, errsz,
             "lambda_min: band %g..%g rad/m is not covered by the table (%g..%g rad/m)", wlo, whi,
             s->psd.tab[0], s->psd.tab[2 * (s->psd.ntab - 1)]);
    return -1;
  }
  for (int i = 0; i <= 1000; i++) {
    double w = wlo * pow(whi / wlo, i / 1000.0);
    double v = mg_irr_psd_eval(&s->psd, w);
    if (!(v >= 0) || !isfinite(v)) {
      snprintf(err, errsz, "parameters: PSD is negative or not finite (%g at Omega %g rad/m)", v,
               w);
      return -1;
    }
  }
  return 0;
}

mgIrregularity* mgi_irr_alloc(double x0, double dx, int n) {
  mgIrregularity* r = calloc(1, sizeof(*r));
  if (!r) return NULL;
  r->x0 = x0;
  r->dx = dx;
  r->n = n;
  r->tab = calloc((size_t)n * 3, sizeof(double));
  if (!r->tab) {
    free(r);
    return NULL;
  }
  return r;
}

void mg_irr_free(mgIrregularity* r) {
  if (!r) return;
  free(r->tab);
  free(r->amp);
  free(r->omega);
  free(r->phase);
  free(r->pillar);
  free(r->stator);
  free(r);
}

static int alloc_harmonics(mgIrregularity* r, int nh) {
  r->nh = nh;
  r->amp = malloc((size_t)nh * sizeof(double));
  r->omega = malloc((size_t)nh * sizeof(double));
  r->phase = malloc((size_t)nh * sizeof(double));
  return r->amp && r->omega && r->phase ? 0 : -1;
}

/* Harmonic kernel: tab += sum_k a_k cos(W_k x + th_k) and its derivatives,
 * seed 000 eq. (52). Per block of nodes, each harmonic starts from one
 * sin/cos and advances by exact rotations on LANES interleaved chains. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
/* AVX2 clone where available (no FMA contraction in ISO C mode: same bytes) */
__attribute__((target_clones("avx2", "default")))
#endif
static void harmonic_tabulate(mgIrregularity* r) {
  int nh = r->nh, n = r->n;
  double vb[BLOCK], d1b[BLOCK], d2b[BLOCK];
  for (int j0 = 0; j0 < n; j0 += BLOCK) {
    int nb = n - j0 < BLOCK ? n - j0 : BLOCK;
    int nstep = (nb + LANES - 1) / LANES;
    memset(vb, 0, sizeof(vb));
    memset(d1b, 0, sizeof(d1b));
    memset(d2b, 0, sizeof(d2b));
    double xb = r->x0 + j0 * r->dx;
    for (int k = 0; k < nh; k++) {
      double w = r->omega[k], a = r->amp[k], aw = a * w, aww = aw * w;
      double c[LANES], s[LANES], c1, s1, cL, sL;
      mgu_sincos(w * xb + r->phase[k], &s[0], &c[0]);
      mgu_sincos(w * r->dx, &s1, &c1);
      mgu_sincos(w * r->dx * LANES, &sL, &cL);
      for (int l = 1; l < LANES; l++) {
        c[l] = c[l - 1] * c1 - s[l - 1] * s1;
        s[l] = s[l - 1] * c1 + c[l - 1] * s1;
      }
      for (int m = 0; m < nstep; m++) {
        double* v = vb + m * LANES;
        double* d1 = d1b + m * LANES;
        double* d2 = d2b + m * LANES;
        for (int l = 0; l < LANES; l++) {
          v[l] += a * c[l];
          d1[l] -= aw * s[l];
          d2[l] -= aww * c[l];
          double cn = c[l] * cL - s[l] * sL;
          s[l] = s[l] * cL + c[l] * sL;
          c[l] = cn;
        }
      }
    }
    for (int j = 0; j < nb; j++) {
      r->tab[3 * (j0 + j)] += vb[j];
      r->tab[3 * (j0 + j) + 1] += d1b[j];
      r->tab[3 * (j0 + j) + 2] += d2b[j];
    }
  }
}

static int good_size(int n) {
  /* smallest even 2^a 3^b 5^c >= n */
  for (int m = n + (n & 1);; m += 2) {
    int q = m;
    while (q % 2 == 0) q /= 2;
    while (q % 3 == 0) q /= 3;
    while (q % 5 == 0) q /= 5;
    if (q == 1) return m;
  }
}

/* FFT form of eq. (52): the harmonics sit on the DFT grid W_k = 2 pi k/(M dx)
 * inside the band, amplitudes sqrt(2 S(W_k) dW), random phases; one complex-
 * to-real transform each for the value and the two derivatives. */
static int fft_tabulate(mgIrregularity* r, const mgIrrSpec* s, mguRng* rng, char* err,
                        size_t errsz) {
  int M = good_size(r->n);
  double dw = TWO_PI / (M * r->dx);
  double wlo = TWO_PI / s->lambda_max, whi = TWO_PI / s->lambda_min;
  int k0 = (int)ceil(wlo / dw), k1 = (int)floor(whi / dw);
  if (k0 < 1) k0 = 1;
  if (k1 > M / 2 - 1) k1 = M / 2 - 1;
  if (k1 < k0) {
    snprintf(err, errsz, "length: too short for the FFT method in this band");
    return -1;
  }
  if (alloc_harmonics(r, k1 - k0 + 1)) {
    snprintf(err, errsz, "out of memory");
    return -1;
  }
  int nc = M / 2 + 1;
  fftw_complex* X = fftw_malloc(sizeof(fftw_complex) * (size_t)nc);
  double* y = fftw_malloc(sizeof(double) * (size_t)M);
  if (!X || !y) {
    fftw_free(X);
    fftw_free(y);
    snprintf(err, errsz, "out of memory");
    return -1;
  }
  fftw_plan plan = fftw_plan_dft_c2r_1d(M, X, y, FFTW_ESTIMATE);
  for (int k = k0; k <= k1; k++) {
    double w = k * dw;
    int h = k - k0;
    r->omega[h] = w;
    r->amp[h] = sqrt(2.0 * mg_irr_psd_eval(&s->psd, w) * dw) / s->factor;
    /* phase relative to x = 0; the table starts at x0 */
    r->phase[h] = TWO_PI * mgu_rng_uniform(rng);
  }
  for (int d = 0; d < 3; d++) {
    memset(X, 0, sizeof(fftw_complex) * (size_t)nc);
    for (int h = 0; h < r->nh; h++) {
      double w = r->omega[h], sn, cs;
      mgu_sincos(w * r->x0 + r->phase[h], &sn, &cs);
      double re = 0.5 * r->amp[h] * cs, im = 0.5 * r->amp[h] * sn;
      if (d == 1) { /* times i W */
        double t = re;
        re = -w * im;
        im = w * t;
      } else if (d == 2) { /* times -W^2 */
        re *= -w * w;
        im *= -w * w;
      }
      X[k0 + h][0] = re;
      X[k0 + h][1] = im;
    }
    fftw_execute(plan);
    for (int j = 0; j < r->n; j++) r->tab[3 * j + d] += y[j];
  }
  fftw_destroy_plan(plan);
  fftw_free(X);
  fftw_free(y);
  return 0;
}

/* discrete parts: pillar heights (girder linear between pillars) and stator
 * pack steps, seed 003 "applied in a statistical manner" */
static int draw_discrete(mgIrregularity* r, const mgIrrDiscrete* d, double factor, uint64_t seed,
                         uint64_t stream, char* err, size_t errsz) {
  double len = (r->n - 1) * r->dx;
  /* the counts in floating point against their limit before any cast */
  double np = d->span > 0 && d->pillar_sigma > 0 ? ceil(len / d->span) + 2 : 0;
  double nst = d->stator_length > 0 && d->stator_tol > 0 ? ceil(len / d->stator_length) + 2 : 0;
  if (!(np <= (double)MG_LIMIT_PILLARS) || !(nst <= (double)MG_LIMIT_PILLARS)) {
    int pil = !(np <= (double)MG_LIMIT_PILLARS);
    snprintf(err, errsz,
             "%s: %g m over %g m gives %.4g %s, exceeding the limit of %ld (MG_LIMIT_PILLARS)",
             pil ? "span" : "stator_length", pil ? d->span : d->stator_length, len,
             pil ? np : nst, pil ? "pillars" : "stator packs", MG_LIMIT_PILLARS);
    return -1;
  }
  mguRng rng;
  mgu_rng_init(&rng, seed, stream ^ 0x5EED0D15C0000000ull);
  if (d->span > 0 && d->pillar_sigma > 0) {
    r->span = d->span;
    r->npillar = (int)ceil(len / d->span) + 2;
    r->pillar = malloc((size_t)r->npillar * sizeof(double));
    if (!r->pillar) return snprintf(err, errsz, "out of memory (%d pillars)", r->npillar), -1;
    for (int i = 0; i < r->npillar; i++) r->pillar[i] = d->pillar_sigma * mgu_rng_normal(&rng) / factor;
  }
  if (d->stator_length > 0 && d->stator_tol > 0) {
    r->stator_length = d->stator_length;
    r->nstator = (int)ceil(len / d->stator_length) + 2;
    r->stator = malloc((size_t)r->nstator * sizeof(double));
    if (!r->stator) return snprintf(err, errsz, "out of memory (%d stator packs)", r->nstator), -1;
    for (int i = 0; i < r->nstator; i++)
      r->stator[i] = d->stator_tol * (2.0 * mgu_rng_uniform(&rng) - 1.0) / factor;
  }
  return 0;
}

void mgi_irr_discrete_add(const mgIrregularity* r, double x, double out[3]) {
  double u = x - r->x0;
  if (r->npillar > 0) {
    double q = u / r->span;
    int i = (int)floor(q);
    if (i < 0) i = 0;
    if (i > r->npillar - 2) i = r->npillar - 2;
    double t = q - i;
    out[0] += r->pillar[i] + t * (r->pillar[i + 1] - r->pillar[i]);
    out[1] += (r->pillar[i + 1] - r->pillar[i]) / r->span;
  }
  if (r->nstator > 0) {
    int i = (int)floor(u / r->stator_length);
    if (i < 0) i = 0;
    if (i > r->nstator - 1) i = r->nstator - 1;
    out[0] += r->stator[i];
  }
}

mgIrregularity* mg_irr_create(const mgIrrSpec* s, char* err, size_t errsz) {
  if (mg_irr_spec_check(s, err, errsz)) return NULL;
  int n = (int)ceil(s->length / s->dx - 1e-9) + 1;
  mgIrregularity* r = mgi_irr_alloc(s->x0, s->dx, n);
  if (!r) {
    snprintf(err, errsz, "out of memory (%d nodes)", n);
    return NULL;
  }
  mguRng rng;
  mgu_rng_init(&rng, s->seed, s->stream);
  if (s->method == MG_IRR_HARMONIC) {
    int nh = s->harmonics;
    if (alloc_harmonics(r, nh)) {
      mg_irr_free(r);
      snprintf(err, errsz, "out of memory");
      return NULL;
    }
    /* seed 000 eq. (52): N harmonics over [W_min, W_max], midpoints of
     * bands of width dW (or a random point inside each band with jitter) */
    double wlo = TWO_PI / s->lambda_max, whi = TWO_PI / s->lambda_min, dw = (whi - wlo) / nh;
    for (int k = 0; k < nh; k++) {
      double u = s->jitter ? mgu_rng_uniform(&rng) : 0.5;
      double w = wlo + (k + u) * dw;
      r->omega[k] = w;
      r->amp[k] = sqrt(2.0 * mg_irr_psd_eval(&s->psd, w) * dw) / s->factor;
      r->phase[k] = TWO_PI * mgu_rng_uniform(&rng);
    }
    harmonic_tabulate(r);
  } else if (fft_tabulate(r, s, &rng, err, errsz)) {
    mg_irr_free(r);
    return NULL;
  }
  if (draw_discrete(r, &s->discrete, s->factor, s->seed, s->stream, err, errsz)) {
    mg_irr_free(r);
    return NULL;
  }
  return r;
}

/* quintic Hermite interpolation of (value, slope, curvature) between nodes */
int mg_irr_eval(const mgIrregularity* r, double x, double out[3]) {
  double q = (x - r->x0) / r->dx;
  if (!(q >= 0) || q > (double)(r->n - 1)) {
    out[0] = out[1] = out[2] = 0.0;
    return 1;
  }
  int j = (int)q;
  if (j > r->n - 2) j = r->n - 2;
  double t = q - j, h = r->dx;
  const double* p0 = r->tab + 3 * j;
  const double* p1 = p0 + 3;
  /* represent on t in [0,1]: f0, f0' h, f0'' h^2 and likewise at 1 */
  double f0 = p0[0], g0 = p0[1] * h, k0 = p0[2] * h * h;
  double f1 = p1[0], g1 = p1[1] * h, k1 = p1[2] * h * h;
  /* p(t) = f0 + g0 t + k0/2 t^2 + c3 t^3 + c4 t^4 + c5 t^5 */
  double df = f1 - f0 - g0 - 0.5 * k0, dg = g1 - g0 - k0, dk = k1 - k0;
  double c3 = 10 * df - 4 * dg + 0.5 * dk;
  double c4 = -15 * df + 7 * dg - dk;
  double c5 = 6 * df - 3 * dg + 0.5 * dk;
  double v = f0 + t * (g0 + t * (0.5 * k0 + t * (c3 + t * (c4 + t * c5))));
  double d1 = g0 + t * (k0 + t * (3 * c3 + t * (4 * c4 + t * 5 * c5)));
  double d2 = k0 + t * (6 * c3 + t * (12 * c4 + t * 20 * c5));
  out[0] = v;
  out[1] = d1 / h;
  out[2] = d2 / (h * h);
  if (r->npillar || r->nstator) mgi_irr_discrete_add(r, x, out);
  return 0;
}

int mg_irr_eval_direct(const mgIrregularity* r, double x, double out[3]) {
  if (r->nh == 0) return -1;
  double v = 0, d1 = 0, d2 = 0;
  for (int k = 0; k < r->nh; k++) {
    double s, c, w = r->omega[k];
    mgu_sincos(w * x + r->phase[k], &s, &c);
    v += r->amp[k] * c;
    d1 -= r->amp[k] * w * s;
    d2 -= r->amp[k] * w * w * c;
  }
  out[0] = v;
  out[1] = d1;
  out[2] = d2;
  if (r->npillar || r->nstator) mgi_irr_discrete_add(r, x, out);
  return 0;
}

void mg_irr_grid(const mgIrregularity* r, double* x0, double* dx, int* n) {
  if (x0) *x0 = r->x0;
  if (dx) *dx = r->dx;
  if (n) *n = r->n;
}

const double* mg_irr_table(const mgIrregularity* r) { return r->tab; }

int mg_irr_harmonics(const mgIrregularity* r, const double** amp, const double** omega,
                     const double** phase) {
  if (amp) *amp = r->amp;
  if (omega) *omega = r->omega;
  if (phase) *phase = r->phase;
  return r->nh;
}

/* copy of a realization (table, harmonics and discrete parts) */
static mgIrregularity* irr_clone(const mgIrregularity* r) {
  mgIrregularity* c = mgi_irr_alloc(r->x0, r->dx, r->n);
  if (!c) return NULL;
  memcpy(c->tab, r->tab, (size_t)r->n * 3 * sizeof(double));
  if (r->nh) {
    if (alloc_harmonics(c, r->nh)) {
      mg_irr_free(c);
      return NULL;
    }
    memcpy(c->amp, r->amp, (size_t)r->nh * sizeof(double));
    memcpy(c->omega, r->omega, (size_t)r->nh * sizeof(double));
    memcpy(c->phase, r->phase, (size_t)r->nh * sizeof(double));
  }
  c->span = r->span;
  c->stator_length = r->stator_length;
  if (r->npillar) {
    c->pillar = malloc((size_t)r->npillar * sizeof(double));
    if (!c->pillar) {
      mg_irr_free(c);
      return NULL;
    }
    memcpy(c->pillar, r->pillar, (size_t)r->npillar * sizeof(double));
    c->npillar = r->npillar;
  }
  if (r->nstator) {
    c->stator = malloc((size_t)r->nstator * sizeof(double));
    if (!c->stator) {
      mg_irr_free(c);
      return NULL;
    }
    memcpy(c->stator, r->stator, (size_t)r->nstator * sizeof(double));
    c->nstator = r->nstator;
  }
  return c;
}

mgIrregularity* mg_irr_add_discrete(const mgIrregularity* r, const mgIrrDiscrete* d,
                                    uint64_t seed, uint64_t stream, char* err, size_t errsz) {
  if (!(d->span >= 0) || !(d->pillar_sigma >= 0) || !(d->stator_length >= 0) ||
      !(d->stator_tol >= 0)) {
    snprintf(err, errsz, "discrete: lengths and tolerances must be >= 0");
    return NULL;
  }
  if ((r->npillar && d->span > 0 && d->pillar_sigma > 0) ||
      (r->nstator && d->stator_length > 0 && d->stator_tol > 0)) {
    snprintf(err, errsz, "discrete: realization already has these discrete parts");
    return NULL;
  }
  mgIrregularity* c = irr_clone(r);
  if (!c) {
    snprintf(err, errsz, "out of memory");
    return NULL;
  }
  if (draw_discrete(c, d, 1.0, seed, stream, err, errsz)) {
    mg_irr_free(c);
    return NULL;
  }
  return c;
}

mgIrregularity* mg_irr_combine(int np, const mgIrregularity* const* part, const double* coef,
                               char* err, size_t errsz) {
  if (np < 1 || !part[0]) {
    snprintf(err, errsz, "combine: no parts");
    return NULL;
  }
  const mgIrregularity* g = part[0];
  if (np == 1 && coef[0] == 1.0) {
    mgIrregularity* c = irr_clone(g);
    if (!c) snprintf(err, errsz, "out of memory");
    return c;
  }
  mgIrregularity* r = mgi_irr_alloc(g->x0, g->dx, g->n);
  if (!r) {
    snprintf(err, errsz, "out of memory");
    return NULL;
  }
  for (int i = 0; i < np; i++) {
    const mgIrregularity* p = part[i];
    if (!p || coef[i] == 0.0) continue;
    int same = p->n == g->n && p->dx == g->dx && p->x0 == g->x0 && !p->npillar && !p->nstator;
    for (int j = 0; j < g->n; j++) {
      double o[3];
      if (same) {
        o[0] = p->tab[3 * j];
        o[1] = p->tab[3 * j + 1];
        o[2] = p->tab[3 * j + 2];
      } else if (mg_irr_eval(p, g->x0 + j * g->dx, o)) {
        mg_irr_free(r);
        snprintf(err, errsz, "combine: part %d does not cover chainage %g", i + 1,
                 g->x0 + j * g->dx);
        return NULL;
      }
      for (int d = 0; d < 3; d++) r->tab[3 * j + d] += coef[i] * o[d];
    }
  }
  return r;
}
