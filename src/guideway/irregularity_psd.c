/* PSD models of guideway irregularities, one-sided in Omega [rad/m]. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "guideway/irregularity_internal.h"

/* bytes identical on every machine: no fused multiply-add contraction
 * (GCC in ISO C mode does not contract; clang needs the pragma) */
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

static const char* const model_names[] = {"fryba_vertical", "fryba_crosslevel",
                                          "fryba_alignment", "fryba_gauge",
                                          "maglev_a_omega2", "shanghai",
                                          "table", NULL};

const char* mg_irr_model_name(int model) {
  return model >= 0 && model < MG_IRR_NMODEL ? model_names[model] : "unknown";
}

int mg_irr_model_find(const char* name) {
  for (int i = 0; i < MG_IRR_NMODEL; i++)
    if (strcmp(name, model_names[i]) == 0) return i;
  return -1;
}

const char* const* mg_irr_model_names(void) { return model_names; }

void mg_irr_psd_default(mgIrrPsd* psd, int model) {
  memset(psd, 0, sizeof(*psd));
  psd->model = model;
  /* seed 000 after eq. (51): cut-off frequencies and roughness constants */
  psd->Omega1 = 0.8246;
  psd->Omega2 = 0.0206;
  psd->Omega3 = 0.438;
  psd->bh = 1.0;
  switch (model) {
    case MG_IRR_FRYBA_VERTICAL:
    case MG_IRR_FRYBA_CROSSLEVEL: psd->C = 1.5e-7; break;
    case MG_IRR_FRYBA_ALIGNMENT: psd->C = 0.6e-7; break;
    case MG_IRR_FRYBA_GAUGE: psd->C = 14e-8; break;
    default: break;
  }
  /* seed 004 sect. 29.5.2: A_s = 1.5e-7 m for a very smooth guideway */
  psd->A = 1.5e-7;
  psd->m = 2.0;
}

/* W^m: repeated products for integer m (portable), else exp(m log W) */
static double powm(double w, double m) {
  if (m == floor(m) && fabs(m) <= 16) {
    double p = 1.0, b = m < 0 ? 1.0 / w : w;
    for (int i = 0; i < (int)fabs(m); i++) p *= b;
    return p;
  }
  return mgu_exp(m * mgu_log(w));
}

static double table_eval(const mgIrrPsd* p, double w) {
  const double* t = p->tab;
  int n = p->ntab;
  if (n < 2 || w < t[0] || w > t[2 * (n - 1)]) return 0.0;
  int lo = 0, hi = n - 1; /* bisection: t[2lo] <= w <= t[2hi] */
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (t[2 * mid] <= w)
      lo = mid;
    else
      hi = mid;
  }
  double w0 = t[2 * lo], w1 = t[2 * hi], s0 = t[2 * lo + 1], s1 = t[2 * hi + 1];
  if (w1 == w0) return s0;
  if (s0 > 0 && s1 > 0 && w0 > 0) {
    /* straight line in log-log coordinates */
    double u = (mgu_log(w) - mgu_log(w0)) / (mgu_log(w1) - mgu_log(w0));
    return mgu_exp(mgu_log(s0) + u * (mgu_log(s1) - mgu_log(s0)));
  }
  return s0 + (s1 - s0) * (w - w0) / (w1 - w0);
}

double mg_irr_psd_eval(const mgIrrPsd* p, double w) {
  double w2 = w * w, o1 = p->Omega1 * p->Omega1, o2 = p->Omega2 * p->Omega2,
         o3 = p->Omega3 * p->Omega3;
  switch (p->model) {
    case MG_IRR_FRYBA_VERTICAL: /* seed 000 eq. (48) */
    case MG_IRR_FRYBA_ALIGNMENT: /* seed 000 eq. (50) */
      return p->C * o1 / ((w2 + o2) * (w2 + o1));
    case MG_IRR_FRYBA_CROSSLEVEL: /* seed 000 eq. (49) */
      return p->C / (p->bh * p->bh) * o1 * w2 / ((w2 + o1) * (w2 + o2) * (w2 + o3));
    case MG_IRR_FRYBA_GAUGE: /* seed 000 eq. (51) */
      return p->C * o1 * w2 / ((w2 + o1) * (w2 + o2) * (w2 + o3));
    case MG_IRR_A_OMEGA2: /* seed 004 sect. 29.5.2: S = A / Omega^m */
      return w > 0 ? p->A / powm(w, p->m) : 0.0;
    case MG_IRR_SHANGHAI: { /* seed 004 sect. 29.5.2, as printed */
      const double* k = p->coef;
      double num = k[0] * (w2 + k[1] * w2 * w + k[2]);
      double den = w2 * w2 + k[3] * w2 * w + k[4] * w2 + k[5] * w + k[6];
      return num / den;
    }
    case MG_IRR_TABLE: return table_eval(p, w);
    default: return 0.0;
  }
}

double mg_irr_psd_integral(const mgIrrPsd* p, double lo, double hi) {
  if (!(hi > lo)) return 0.0;
  /* composite Simpson on a logarithmic grid (the models vary by decades) */
  int n = 20000;
  int uselog = lo > 0;
  double a = uselog ? log(lo) : lo, b = uselog ? log(hi) : hi, h = (b - a) / n, sum = 0;
  for (int i = 0; i <= n; i++) {
    double u = a + i * h, w = uselog ? exp(u) : u;
    double f = mg_irr_psd_eval(p, w) * (uselog ? w : 1.0);
    sum += f * (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2));
  }
  return sum * h / 3.0;
}

int mg_irr_psd_check(const mgIrrPsd* p, char* err, size_t errsz) {
  switch (p->model) {
    case MG_IRR_FRYBA_CROSSLEVEL:
    case MG_IRR_FRYBA_GAUGE:
      if (!(p->Omega3 > 0)) {
        snprintf(err, errsz, "Omega3: must be > 0 (got %g)", p->Omega3);
        return -1;
      }
      if (p->model == MG_IRR_FRYBA_CROSSLEVEL && !(p->bh > 0)) {
        snprintf(err, errsz, "b_h: must be > 0 (got %g)", p->bh);
        return -1;
      }
      /* fall through */
    case MG_IRR_FRYBA_VERTICAL:
    case MG_IRR_FRYBA_ALIGNMENT:
      if (!(p->C >= 0)) {
        snprintf(err, errsz, "C: roughness constant must be >= 0 (got %g)", p->C);
        return -1;
      }
      if (!(p->Omega1 > 0) || !(p->Omega2 > 0)) {
        snprintf(err, errsz, "Omega1: cut-off frequencies must be > 0 (got %g, %g)", p->Omega1,
                 p->Omega2);
        return -1;
      }
      return 0;
    case MG_IRR_A_OMEGA2:
      if (!(p->A >= 0)) {
        snprintf(err, errsz, "A: must be >= 0 (got %g)", p->A);
        return -1;
      }
      if (!isfinite(p->m)) {
        snprintf(err, errsz, "m: must be finite");
        return -1;
      }
      return 0;
    case MG_IRR_SHANGHAI:
      for (int i = 0; i < 7; i++)
        if (!isfinite(p->coef[i])) {
          snprintf(err, errsz, "%c: must be finite", 'A' + i);
          return -1;
        }
      return 0;
    case MG_IRR_TABLE:
      if (p->ntab < 2 || !p->tab) {
        snprintf(err, errsz, "table: needs at least 2 points");
        return -1;
      }
      for (int i = 0; i < p->ntab; i++) {
        if (!(p->tab[2 * i] >= 0) || !isfinite(p->tab[2 * i])) {
          snprintf(err, errsz, "table: point %d: Omega must be >= 0 (got %g)", i + 1,
                   p->tab[2 * i]);
          return -1;
        }
        if (!(p->tab[2 * i + 1] >= 0) || !isfinite(p->tab[2 * i + 1])) {
          snprintf(err, errsz, "table: point %d: negative PSD value %g at Omega %g", i + 1,
                   p->tab[2 * i + 1], p->tab[2 * i]);
          return -1;
        }
        if (i > 0 && !(p->tab[2 * i] > p->tab[2 * i - 2])) {
          snprintf(err, errsz, "table: point %d: Omega must increase (%g after %g)", i + 1,
                   p->tab[2 * i], p->tab[2 * i - 2]);
          return -1;
        }
      }
      return 0;
    default: snprintf(err, errsz, "model: unknown PSD model %d", p->model); return -1;
  }
}

void mg_irr_psd_free(mgIrrPsd* p) {
  free(p->tab);
  p->tab = NULL;
  p->ntab = 0;
}

int mg_irr_psd_copy(mgIrrPsd* dst, const mgIrrPsd* src) {
  *dst = *src;
  dst->tab = NULL;
  if (src->tab && src->ntab > 0) {
    dst->tab = malloc((size_t)src->ntab * 2 * sizeof(double));
    if (!dst->tab) return -1;
    memcpy(dst->tab, src->tab, (size_t)src->ntab * 2 * sizeof(double));
  }
  return 0;
}
