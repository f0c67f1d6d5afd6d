/* YAML loaders of irregularity specs (docs/track-format.md). */
#include "parse/irregularity_yaml.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/limits.h"
#include "maglev/status.h"

/* number at map[key]: 0 set, 1 absent, -1 error (ynode.h) */
static int get_num(mgYNode* map, const char* key, const mgScope* sc, double* out, char* err,
                   size_t errsz) {
  return mg_ymap_num(map, key, sc, out, err, errsz);
}

static int get_int(mgYNode* map, const char* key, const mgScope* sc, int* out, char* err,
                   size_t errsz) {
  double v;
  int rc = get_num(map, key, sc, &v, err, errsz);
  if (rc) return rc;
  if (v != floor(v) || fabs(v) > 2e9)
    return mg_yerr(mg_ymap_get(map, key), key, err, errsz, "expected an integer (got %g)", v);
  *out = (int)v;
  return 0;
}

static int get_bool(mgYNode* map, const char* key, int* out, char* err, size_t errsz) {
  mgYNode* nd = mg_ymap_get(map, key);
  if (!nd) return 1;
  if (nd->kind == MG_YSCALAR) {
    if (!strcmp(nd->str, "true") || !strcmp(nd->str, "yes") || !strcmp(nd->str, "1")) {
      *out = 1;
      return 0;
    }
    if (!strcmp(nd->str, "false") || !strcmp(nd->str, "no") || !strcmp(nd->str, "0")) {
      *out = 0;
      return 0;
    }
  }
  return mg_yerr(nd, key, err, errsz, "expected true or false");
}

static int get_seed(mgYNode* map, const mgScope* sc, uint64_t* out, char* err, size_t errsz) {
  mgYNode* nd = mg_ymap_get(map, "seed");
  if (!nd) return 1;
  if (nd->kind == MG_YSCALAR && nd->str[0] >= '0' && nd->str[0] <= '9' &&
      strspn(nd->str, "0123456789") == strlen(nd->str) && strlen(nd->str) <= 19) {
    *out = strtoull(nd->str, NULL, 10);
    return 0;
  }
  double v;
  int rc = get_num(map, "seed", sc, &v, err, errsz);
  if (rc) return rc;
  if (v < 0 || v != floor(v) || v > 9.0e15)
    return mg_yerr(nd, "seed", err, errsz, "expected a non-negative integer (got %g)", v);
  *out = (uint64_t)v;
  return 0;
}

static void join_path(char* out, size_t sz, const char* base, const char* rel) {
  if (rel[0] == '/' || !base || !base[0])
    snprintf(out, sz, "%s", rel);
  else
    snprintf(out, sz, "%s/%s", base, rel);
}

/* map an error "key: reason" from a check function to the key's position */
static int check_err(mgYNode* map, mgYNode* pmap, const char* msg, char* err, size_t errsz) {
  char key[64];
  const char* c = strstr(msg, ": ");
  size_t kl = c ? (size_t)(c - msg) : 0;
  if (c && kl < sizeof(key)) {
    memcpy(key, msg, kl);
    key[kl] = 0;
    if (mg_ymap_find(map, key) >= 0) return mg_yerr_key(map, key, err, errsz, "%s", c + 2);
    if (pmap && mg_ymap_find(pmap, key) >= 0)
      return mg_yerr_key(pmap, key, err, errsz, "%s", c + 2);
    if (mg_ymap_find(map, "parameters") >= 0)
      return mg_yerr_key(map, "parameters", err, errsz, "%s", msg);
  }
  return mg_yerr(map, "irregularity", err, errsz, "%s", msg);
}

static int parse_discrete(mgYNode* nd, const mgScope* sc, mgIrrDiscrete* d, char* err,
                          size_t errsz) {
  static const char* const keys[] = {"span", "pillar_sigma", "stator_length", "stator_tolerance",
                                     NULL};
  if (nd->kind != MG_YMAP) return mg_yerr(nd, "discrete", err, errsz, "expected a map");
  if (mg_ymap_check_keys(nd, keys, "discrete", err, errsz)) return -1;
  double* dst[] = {&d->span, &d->pillar_sigma, &d->stator_length, &d->stator_tol};
  for (int i = 0; keys[i]; i++) {
    if (get_num(nd, keys[i], sc, dst[i], err, errsz) < 0) return -1;
    if (!(*dst[i] >= 0))
      return mg_yerr_key(nd, keys[i], err, errsz, "must be >= 0 (got %g)", *dst[i]);
  }
  return 0;
}

/* table PSD: parameters {file: omega_S.csv} or {points: [[omega, S], ...]} */
static int parse_table(mgYNode* pm, const mgScope* sc, const char* base_dir, mgIrrPsd* psd,
                       char* err, size_t errsz) {
  static const char* const keys[] = {"file", "points", NULL};
  if (mg_ymap_check_keys(pm, keys, "table parameters", err, errsz)) return -1;
  mgYNode* fn = mg_ymap_get(pm, "file");
  mgYNode* pt = mg_ymap_get(pm, "points");
  if (!!fn == !!pt)
    return mg_yerr(pm, "parameters", err, errsz, "table needs exactly one of 'file' or 'points'");
  if (fn) {
    if (fn->kind != MG_YSCALAR) return mg_yerr(fn, "file", err, errsz, "expected a file name");
    char path[1024];
    join_path(path, sizeof(path), base_dir, fn->str);
    double *a, *b;
    int n, *ln;
    char msg[1024];
    if (mg_irr_read_columns(path, &a, &b, &ln, &n, msg, sizeof(msg)))
      return mg_yerr(fn, "file", err, errsz, "%s", msg);
    int bad = -1;
    const char* why = "";
    for (int i = 0; i < n && bad < 0; i++) {
      if (!(b[i] >= 0)) bad = i, why = "negative PSD value";
      else if (!(a[i] >= 0)) bad = i, why = "negative Omega";
      else if (i > 0 && !(a[i] > a[i - 1])) bad = i, why = "Omega does not increase";
    }
    if (bad >= 0) {
      snprintf(err, errsz, "%s:%d: %s (Omega %g, S %g)", path, ln[bad], why, a[bad], b[bad]);
      free(a);
      free(b);
      free(ln);
      return -1;
    }
    psd->tab = malloc((size_t)n * 2 * sizeof(double));
    if (!psd->tab) {
      free(a);
      free(b);
      free(ln);
      return mg_yerr(fn, "file", err, errsz, "out of memory");
    }
    for (int i = 0; i < n; i++) {
      psd->tab[2 * i] = a[i];
      psd->tab[2 * i + 1] = b[i];
    }
    psd->ntab = n;
    free(a);
    free(b);
    free(ln);
    return 0;
  }
  if (pt->kind != MG_YSEQ || pt->n < 2)
    return mg_yerr(pt, "points", err, errsz, "expected a list of at least 2 [Omega, S] pairs");
  psd->tab = malloc((size_t)pt->n * 2 * sizeof(double));
  if (!psd->tab) return mg_yerr(pt, "points", err, errsz, "out of memory");
  psd->ntab = pt->n;
  for (int i = 0; i < pt->n; i++) {
    mgYNode* it = pt->item[i];
    if (it->kind != MG_YSEQ || it->n != 2)
      return mg_yerr(it, "points", err, errsz, "expected [Omega, S]");
    for (int k = 0; k < 2; k++)
      if (mg_ynum(it->item[k], "points", sc, &psd->tab[2 * i + k], err, errsz)) return -1;
    if (!(psd->tab[2 * i + 1] >= 0))
      return mg_yerr(it, "points", err, errsz, "negative PSD value %g at Omega %g",
                     psd->tab[2 * i + 1], psd->tab[2 * i]);
    if (i > 0 && !(psd->tab[2 * i] > psd->tab[2 * i - 2]))
      return mg_yerr(it, "points", err, errsz, "Omega must increase (%g after %g)",
                     psd->tab[2 * i], psd->tab[2 * i - 2]);
  }
  return 0;
}

int mg_irr_spec_parse(mgYNode* map, const mgScope* sc, const char* base_dir, mgIrrSpec* out,
                      char* err, size_t errsz) {
  static const char* const keys[] = {"model",  "parameters", "lambda_min", "lambda_max",
                                     "harmonics", "method",  "jitter",     "dx",
                                     "x0",     "length",     "factor",     "seed",
                                     "discrete", NULL};
  mg_irr_spec_default(out);
  if (!map || map->kind != MG_YMAP)
    return mg_yerr(map, "irregularity", err, errsz, "expected a map");
  if (mg_ymap_check_keys(map, keys, "irregularity", err, errsz)) return -1;
  mgYNode* mn = mg_ymap_get(map, "model");
  if (!mn) return mg_yerr(map, "model", err, errsz, "missing PSD model");
  int model = mn->kind == MG_YSCALAR ? mg_irr_model_find(mn->str) : -1;
  if (model < 0) {
    const char* s = mn->kind == MG_YSCALAR ? mg_did_you_mean(mn->str, mg_irr_model_names()) : NULL;
    if (s) return mg_yerr(mn, "model", err, errsz, "unknown PSD model '%s' (did you mean '%s'?)", mn->str, s);
    return mg_yerr(mn, "model", err, errsz, "unknown PSD model (one of fryba_vertical, "
                   "fryba_crosslevel, fryba_alignment, fryba_gauge, maglev_a_omega2, shanghai, table)");
  }
  mg_irr_psd_default(&out->psd, model);
  mgYNode* pm = mg_ymap_get(map, "parameters");
  if (pm && pm->kind != MG_YMAP) return mg_yerr(pm, "parameters", err, errsz, "expected a map");
  if (model == MG_IRR_TABLE) {
    if (!pm) return mg_yerr_key(map, "model", err, errsz, "table needs parameters: {file: ...}");
    if (parse_table(pm, sc, base_dir, &out->psd, err, errsz)) goto fail;
  } else {
    const char* pk[8] = {NULL};
    double* pd[8] = {NULL};
    int req = 0;
    mgIrrPsd* p = &out->psd;
    switch (model) {
      case MG_IRR_FRYBA_VERTICAL:
      case MG_IRR_FRYBA_CROSSLEVEL:
        pk[0] = "C1", pd[0] = &p->C;
        break;
      case MG_IRR_FRYBA_ALIGNMENT: pk[0] = "C2", pd[0] = &p->C; break;
      case MG_IRR_FRYBA_GAUGE: pk[0] = "C3", pd[0] = &p->C; break;
      default: break;
    }
    if (model <= MG_IRR_FRYBA_GAUGE) {
      pk[1] = "Omega1", pd[1] = &p->Omega1;
      pk[2] = "Omega2", pd[2] = &p->Omega2;
      if (model == MG_IRR_FRYBA_CROSSLEVEL || model == MG_IRR_FRYBA_GAUGE)
        pk[3] = "Omega3", pd[3] = &p->Omega3;
      if (model == MG_IRR_FRYBA_CROSSLEVEL) pk[4] = "b_h", pd[4] = &p->bh;
    } else if (model == MG_IRR_A_OMEGA2) {
      pk[0] = "A", pd[0] = &p->A;
      pk[1] = "m", pd[1] = &p->m;
    } else if (model == MG_IRR_SHANGHAI) {
      static const char* const sk[] = {"A", "B", "C", "D", "E", "F", "G"};
      for (int i = 0; i < 7; i++) pk[i] = sk[i], pd[i] = &p->coef[i];
      req = 1;
    }
    if (pm && mg_ymap_check_keys(pm, pk, "parameters", err, errsz)) goto fail;
    for (int i = 0; pk[i]; i++) {
      int rc = pm ? get_num(pm, pk[i], sc, pd[i], err, errsz) : 1;
      if (rc < 0) goto fail;
      if (rc == 1 && req) {
        mg_yerr(pm ? pm : map, pk[i], err, errsz, "missing parameter of the %s model",
                mg_irr_model_name(model));
        goto fail;
      }
    }
  }
  if (get_num(map, "lambda_min", sc, &out->lambda_min, err, errsz) < 0) goto fail;
  if (get_num(map, "lambda_max", sc, &out->lambda_max, err, errsz) < 0) goto fail;
  if (get_int(map, "harmonics", sc, &out->harmonics, err, errsz) < 0) goto fail;
  mgYNode* me = mg_ymap_get(map, "method");
  if (me) {
    if (me->kind == MG_YSCALAR && !strcmp(me->str, "harmonic"))
      out->method = MG_IRR_HARMONIC;
    else if (me->kind == MG_YSCALAR && !strcmp(me->str, "fft"))
      out->method = MG_IRR_FFT;
    else {
      mg_yerr(me, "method", err, errsz, "expected harmonic or fft");
      goto fail;
    }
  }
  if (get_bool(map, "jitter", &out->jitter, err, errsz) < 0) goto fail;
  if (get_num(map, "dx", sc, &out->dx, err, errsz) < 0) goto fail;
  if (get_num(map, "x0", sc, &out->x0, err, errsz) < 0) goto fail;
  if (get_num(map, "length", sc, &out->length, err, errsz) < 0) goto fail;
  if (get_num(map, "factor", sc, &out->factor, err, errsz) < 0) goto fail;
  if (get_seed(map, sc, &out->seed, err, errsz) < 0) goto fail;
  mgYNode* dn = mg_ymap_get(map, "discrete");
  if (dn && parse_discrete(dn, sc, &out->discrete, err, errsz)) goto fail;
  char msg[512];
  if (mg_irr_spec_check(out, msg, sizeof(msg))) {
    check_err(map, pm, msg, err, errsz);
    goto fail;
  }
  return 0;
fail:
  mg_irr_spec_free(out);
  return -1;
}

static const char* const comp_keys[] = {"vertical", "crosslevel", "alignment", "gauge"};
static const char* const level_keys[] = {"lev_left", "lev_right", "gui_left", "gui_right"};

int mg_irr_rails_parse(mgYNode* map, const mgScope* sc, const char* base_dir,
                       mgIrrRailSpec* out, char* err, size_t errsz) {
  static const char* const keys[] = {
      "combine",  "half_gauge", "coherent", "factor",    "seed",      "line",
      "x0",       "dx",         "length",   "discrete",  "vertical",  "crosslevel",
      "alignment", "gauge",     "lev_left", "lev_right", "gui_left",  "gui_right", NULL};
  mg_irr_rails_default(out);
  if (!map || map->kind != MG_YMAP) return mg_yerr(map, "rails", err, errsz, "expected a map");
  if (mg_ymap_check_keys(map, keys, "rails", err, errsz)) return -1;
  mgYNode* cn = mg_ymap_get(map, "combine");
  if (cn) {
    if (cn->kind == MG_YSCALAR && !strcmp(cn->str, "components"))
      out->combine = 1;
    else if (cn->kind == MG_YSCALAR && !strcmp(cn->str, "levels"))
      out->combine = 0;
    else
      return mg_yerr(cn, "combine", err, errsz, "expected components or levels");
  }
  if (get_num(map, "half_gauge", sc, &out->half_gauge, err, errsz) < 0) return -1;
  if (!(out->half_gauge > 0))
    return mg_yerr_key(map, "half_gauge", err, errsz, "must be > 0 (got %g)", out->half_gauge);
  if (get_bool(map, "coherent", &out->coherent, err, errsz) < 0) return -1;
  if (get_num(map, "factor", sc, &out->factor, err, errsz) < 0) return -1;
  if (!(out->factor > 0))
    return mg_yerr_key(map, "factor", err, errsz, "must be > 0 (got %g)", out->factor);
  if (get_seed(map, sc, &out->seed, err, errsz) < 0) return -1;
  if (get_int(map, "line", sc, &out->line, err, errsz) < 0) return -1;
  if (out->line < 0) return mg_yerr_key(map, "line", err, errsz, "must be >= 0");
  if (get_num(map, "x0", sc, &out->x0, err, errsz) < 0) return -1;
  if (get_num(map, "dx", sc, &out->dx, err, errsz) < 0) return -1;
  if (!(out->dx > 0)) return mg_yerr_key(map, "dx", err, errsz, "must be > 0 (got %g)", out->dx);
  if (get_num(map, "length", sc, &out->length, err, errsz) < 0) return -1;
  if (!(out->length > 0))
    return mg_yerr_key(map, "length", err, errsz, "must be > 0 (got %g)", out->length);
  double ns = out->length / out->dx + 1; /* samples of every level (limits.h) */
  if (!(ns <= (double)MG_LIMIT_IRR_SAMPLES))
    return mg_yerr_key(map, mg_ymap_find(map, "length") >= 0 ? "length" : "dx", err, errsz,
                       "%g m at dx = %g m gives %.4g samples, exceeding the limit of %ld "
                       "(MG_LIMIT_IRR_SAMPLES)",
                       out->length, out->dx, ns, MG_LIMIT_IRR_SAMPLES);
  mgYNode* dn = mg_ymap_get(map, "discrete");
  if (dn && parse_discrete(dn, sc, &out->discrete, err, errsz)) return -1;
  if (dn) {
    const mgIrrDiscrete* d = &out->discrete;
    double np = d->span > 0 && d->pillar_sigma > 0 ? out->length / d->span + 2 : 0;
    double nst = d->stator_length > 0 && d->stator_tol > 0 ? out->length / d->stator_length + 2 : 0;
    if (!(np <= (double)MG_LIMIT_PILLARS))
      return mg_yerr_key(dn, "span", err, errsz,
                         "%g m over %g m gives %.4g pillars, exceeding the limit of %ld "
                         "(MG_LIMIT_PILLARS)",
                         d->span, out->length, np, MG_LIMIT_PILLARS);
    if (!(nst <= (double)MG_LIMIT_PILLARS))
      return mg_yerr_key(dn, "stator_length", err, errsz,
                         "%g m over %g m gives %.4g stator packs, exceeding the limit of %ld "
                         "(MG_LIMIT_PILLARS)",
                         d->stator_length, out->length, nst, MG_LIMIT_PILLARS);
  }
  const char* const* want = out->combine ? comp_keys : level_keys;
  const char* const* other = out->combine ? level_keys : comp_keys;
  for (int i = 0; i < 4; i++)
    if (mg_ymap_find(map, other[i]) >= 0)
      return mg_yerr_key(map, other[i], err, errsz, "not allowed with combine: %s",
                         out->combine ? "components" : "levels");
  int any = 0;
  for (int i = 0; i < 4; i++) {
    mgYNode* sn = mg_ymap_get(map, want[i]);
    if (!sn) continue;
    any = 1;
    mgIrrRailSource* s = &out->src[i];
    if (sn->kind == MG_YMAP && mg_ymap_find(sn, "file") >= 0 && sn->n == 1) {
      mgYNode* fn = mg_ymap_get(sn, "file");
      if (fn->kind != MG_YSCALAR) return mg_yerr(fn, "file", err, errsz, "expected a file name");
      s->kind = MG_IRR_SRC_CSV;
      join_path(s->path, sizeof(s->path), base_dir, fn->str);
      continue;
    }
    if (sn->kind == MG_YMAP) {
      /* grid, seed and factor come from the rail set */
      static const char* const banned[] = {"x0", "dx", "length", "seed", "factor", "discrete"};
      for (int k = 0; k < 6; k++)
        if (mg_ymap_find(sn, banned[k]) >= 0)
          return mg_yerr_key(sn, banned[k], err, errsz, "set this key on the rail set, not on %s",
                             want[i]);
    }
    /* check the component on the rail-set grid */
    if (mg_irr_spec_parse(sn, sc, base_dir, &s->spec, err, errsz)) {
      mg_irr_rails_spec_free(out);
      return -1;
    }
    s->kind = MG_IRR_SRC_SPEC;
  }
  if (!any && !dn) /* discrete irregularities alone are a source too */
    return mg_yerr(map, "rails", err, errsz, "no sources given (%s, %s, %s, %s or discrete)",
                           want[0], want[1], want[2], want[3]);
  /* the harmonic synthesis of each component on the rail-set grid */
  for (int i = 0; i < 4; i++) {
    const mgIrrSpec* sp = &out->src[i].spec;
    if (out->src[i].kind != MG_IRR_SRC_SPEC || sp->method != MG_IRR_HARMONIC) continue;
    double work = (double)sp->harmonics * ns;
    if (!(work <= MG_LIMIT_IRR_WORK)) {
      mgYNode* sn = mg_ymap_get(map, want[i]);
      int err_h = mg_yerr_key(mg_ymap_find(sn, "harmonics") >= 0 ? sn : map,
                              mg_ymap_find(sn, "harmonics") >= 0 ? "harmonics" : want[i], err,
                              errsz,
                              "%d harmonics on %.4g samples (%.3g terms) exceed the limit of %.3g "
                              "terms of the harmonic synthesis (MG_LIMIT_IRR_WORK; method: fft "
                              "needs none)",
                              sp->harmonics, ns, work, MG_LIMIT_IRR_WORK);
      mg_irr_rails_spec_free(out);
      return err_h;
    }
  }
  /* spacing against each component's band */
  for (int i = 0; i < 4; i++)
    if (out->src[i].kind == MG_IRR_SRC_SPEC && !(out->dx < 0.5 * out->src[i].spec.lambda_min)) {
      mg_irr_rails_spec_free(out);
      return mg_yerr_key(map, "dx", err, errsz, "must be < lambda_min/2 = %g of %s",
                         0.5 * out->src[i].spec.lambda_min, want[i]);
    }
  return 0;
}

int mg_irr_file_load(const char* path, mgIrrFile* out, char* err, size_t errsz) {
  memset(out, 0, sizeof(*out));
  mgScope sc = {NULL, NULL, NULL, NULL};
  if (mg_expr_create(&sc.ex) != MG_OK) {
    snprintf(err, errsz, "%s: out of memory", path);
    return -1;
  }
  mgYDoc* doc = mg_ydoc_load(path, err, errsz);
  if (!doc) {
    mg_expr_free(sc.ex);
    return -1;
  }
  char base[1024];
  snprintf(base, sizeof(base), "%s", path);
  char* sl = strrchr(base, '/');
  if (sl)
    *sl = 0;
  else
    base[0] = 0;
  mgYNode* root = doc->root;
  int rc;
  if (!root || root->kind != MG_YMAP) {
    rc = mg_yerr(root, "irregularity", err, errsz, "expected a map with 'model' or 'rails'");
  } else if (mg_ymap_find(root, "rails") >= 0) {
    static const char* const keys[] = {"rails", NULL};
    rc = mg_ymap_check_keys(root, keys, "irregularity file", err, errsz);
    if (!rc) {
      mgYNode* rn = mg_ymap_get(root, "rails");
      out->is_rails = 1;
      out->has_length = mg_ymap_find(rn, "length") >= 0;
      out->has_seed = mg_ymap_find(rn, "seed") >= 0;
      rc = mg_irr_rails_parse(rn, &sc, base, &out->rails, err, errsz);
    }
  } else {
    out->has_length = mg_ymap_find(root, "length") >= 0;
    out->has_seed = mg_ymap_find(root, "seed") >= 0;
    rc = mg_irr_spec_parse(root, &sc, base, &out->spec, err, errsz);
  }
  mg_ydoc_free(doc);
  mg_expr_free(sc.ex);
  return rc;
}

void mg_irr_file_free(mgIrrFile* f) {
  mg_irr_spec_free(&f->spec);
  mg_irr_rails_spec_free(&f->rails);
}
