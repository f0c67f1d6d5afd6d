/* YAML loader of a structure section (docs/structure-format.md). */
#include "parse/structure_yaml.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/limits.h"
#include "maglev/status.h"

typedef struct {
  const mgScope* sc;
  char* err;
  size_t errsz;
} mgYCtx;

/* a number (expression) at map key; absent: keep *out, return 0 */
static int get_num(mgYCtx* c, mgYNode* map, const char* key, double* out) {
  return mg_ymap_num(map, key, c->sc, out, c->err, c->errsz) < 0 ? -1 : 0;
}

static int num_of(mgYCtx* c, mgYNode* v, const char* key, double* out) {
  return mg_ynum(v, key, c->sc, out, c->err, c->errsz);
}

static int get_int(mgYCtx* c, mgYNode* map, const char* key, int* out) {
  double v = *out;
  if (get_num(c, map, key, &v)) return -1;
  if (v != floor(v) || fabs(v) > 1e9)
    return mg_yerr(mg_ymap_get(map, key), key, c->err, c->errsz, "expected an integer, got %g", v);
  *out = (int)v;
  return 0;
}

static int get_str(mgYCtx* c, mgYNode* map, const char* key, char* out, size_t sz) {
  mgYNode* v = mg_ymap_get(map, key);
  if (!v) return 0;
  if (v->kind != MG_YSCALAR) return mg_yerr(v, key, c->err, c->errsz, "expected a string");
  if (strlen(v->str) >= sz)
    return mg_yerr(v, key, c->err, c->errsz, "name longer than %d characters", (int)sz - 1);
  snprintf(out, sz, "%s", v->str);
  return 0;
}

/* a positive number check with location */
static int positive(mgYCtx* c, mgYNode* map, const char* key, double v, const char* what) {
  if (v > 0) return 0;
  return mg_yerr_key(map, key, c->err, c->errsz, "%s must be positive, got %g", what, v);
}

static const char* const dof_key[7] = {"ux", "uy", "uz", "rx", "ry", "rz", NULL};

static int parse_section(mgYCtx* c, mgYNode* m, mgStructSection* s, int station) {
  static const char* const keys[] = {"x", "A", "Iy",  "Iz",         "J", "Ip",
                                     "E", "G", "rho", "mass_extra", NULL};
  if (m->kind != MG_YMAP) return mg_yerr(m, "section", c->err, c->errsz, "expected a map");
  if (mg_ymap_check_keys(m, station ? keys : keys + 1, "section", c->err, c->errsz)) return -1;
  double* f[9] = {&s->A, &s->Iy, &s->Iz, &s->J, &s->Ip, &s->E, &s->G, &s->rho, &s->mass_extra};
  if (station && mg_ymap_find(m, "x") < 0)
    return mg_yerr(m, "x", c->err, c->errsz, "station needs x");
  if (station && get_num(c, m, "x", &s->x)) return -1;
  for (int i = 0; i < 9; i++) {
    const char* k = keys[i + 1];
    if (i < 4 || (i >= 5 && i < 8)) {
      if (mg_ymap_find(m, k) < 0)
        return mg_yerr(m, k, c->err, c->errsz, "missing section property");
    }
    if (get_num(c, m, k, f[i])) return -1;
    if (i != 4 && i != 8 && positive(c, m, k, *f[i], "section property")) return -1;
    if ((i == 4 || i == 8) && *f[i] < 0)
      return mg_yerr_key(m, k, c->err, c->errsz, "must be >= 0, got %g", *f[i]);
  }
  return 0;
}

static int parse_supports(mgYCtx* c, mgYNode* v, mgStructSpec* spec) {
  if (v->kind == MG_YSCALAR && strcmp(v->str, "auto") == 0)
    return mg_struct_spec_span_supports(spec)
               ? mg_yerr(v, "supports", c->err, c->errsz, "too many supports")
               : 0;
  if (v->kind != MG_YSEQ)
    return mg_yerr(v, "supports", c->err, c->errsz, "expected 'auto' or a list of supports");
  if (v->n > MG_STRUCT_MAXSUP)
    return mg_yerr(v, "supports", c->err, c->errsz, "at most %d supports", MG_STRUCT_MAXSUP);
  static const char* const keys[] = {"x", "type", "fix", "k", NULL};
  static const char* const types[] = {"pinned", "roller", "fixed", "spring", "free", NULL};
  for (int i = 0; i < v->n; i++) {
    mgYNode* m = v->item[i];
    mgStructSupport* s = &spec->sup[spec->nsup++];
    memset(s, 0, sizeof(*s));
    if (m->kind != MG_YMAP) return mg_yerr(m, "supports", c->err, c->errsz, "expected a map");
    if (mg_ymap_check_keys(m, keys, "support", c->err, c->errsz)) return -1;
    if (mg_ymap_find(m, "x") < 0) return mg_yerr(m, "x", c->err, c->errsz, "support needs x");
    if (get_num(c, m, "x", &s->x)) return -1;
    char type[16] = "pinned";
    if (get_str(c, m, "type", type, sizeof(type))) return -1;
    int t = -1;
    for (int j = 0; types[j]; j++)
      if (strcmp(type, types[j]) == 0) t = j;
    if (t < 0) {
      const char* dym = mg_did_you_mean(type, types);
      return mg_yerr(mg_ymap_get(m, "type"), "type", c->err, c->errsz,
                     "unknown support type '%s'%s%s%s (pinned, roller, fixed, spring, free)", type,
                     dym ? " (did you mean '" : "", dym ? dym : "", dym ? "'?)" : "");
    }
    s->fix = t == 0   ? MG_SUPPORT_PINNED
             : t == 1 ? MG_SUPPORT_ROLLER
             : t == 2 ? MG_SUPPORT_FIXED
                      : 0;
    mgYNode* fx = mg_ymap_get(m, "fix");
    if (fx) {
      if (fx->kind != MG_YSEQ)
        return mg_yerr(fx, "fix", c->err, c->errsz,
                       "expected a list of DOF names (ux uy uz rx ry rz)");
      s->fix = 0;
      for (int j = 0; j < fx->n; j++) {
        int d = -1;
        for (int q = 0; q < 6; q++)
          if (fx->item[j]->kind == MG_YSCALAR && strcmp(fx->item[j]->str, dof_key[q]) == 0) d = q;
        if (d < 0)
          return mg_yerr(fx->item[j], "fix", c->err, c->errsz, "unknown DOF (ux uy uz rx ry rz)");
        s->fix |= 1u << d;
      }
    }
    mgYNode* k = mg_ymap_get(m, "k");
    if (k) {
      if (k->kind == MG_YSEQ) {
        if (k->n != 6)
          return mg_yerr(k, "k", c->err, c->errsz,
                         "expected 6 stiffnesses (ux uy uz rx ry rz), got %d", k->n);
        for (int j = 0; j < 6; j++)
          if (num_of(c, k->item[j], "k", &s->k[j])) return -1;
      } else if (k->kind == MG_YMAP) {
        if (mg_ymap_check_keys(k, dof_key, "k", c->err, c->errsz)) return -1;
        for (int j = 0; j < 6; j++)
          if (get_num(c, k, dof_key[j], &s->k[j])) return -1;
      } else {
        return mg_yerr(k, "k", c->err, c->errsz, "expected a list of 6 or a map {ux: .., rz: ..}");
      }
      for (int j = 0; j < 6; j++)
        if (s->k[j] < 0)
          return mg_yerr(k, "k", c->err, c->errsz, "spring stiffness must be >= 0, got %g",
                         s->k[j]);
    } else if (t == 3) {
      return mg_yerr(m, "k", c->err, c->errsz, "spring support needs k");
    }
  }
  return 0;
}

static int parse_spec(mgYNode* node, const mgScope* sc, mgStructSpec* spec,
                      mgNewmarkOptions* nmopt, char* err, size_t errsz) {
  mgYCtx cc = {sc, err, errsz}, *c = &cc;
  static const char* const keys[] = {
      "type",         "name",           "spans",   "EI",       "mass",      "c",        "zeta",
      "modes",        "element_length", "section", "sections", "depth_law", "supports", "damping",
      "reduce_modes", "pivot_tol",      "lines",   "outputs",  "newmark",   "ring",     NULL};
  mg_struct_spec_default(spec);
  if (!node || node->kind != MG_YMAP)
    return mg_yerr(node, "structure", err, errsz, "expected a map");
  if (mg_ymap_check_keys(node, keys, "structure", err, errsz)) return MG_ERR_INPUT;
  char type[32] = "";
  mgYNode* tn = mg_ymap_get(node, "type");
  if (!tn)
    return mg_yerr(node, "type", err, errsz, "missing structure type (modal_spans or fe_girder)");
  if (get_str(c, node, "type", type, sizeof(type))) return MG_ERR_INPUT;
  static const char* const types[] = {"modal_spans", "fe_girder", NULL};
  if (strcmp(type, "modal_spans") == 0)
    spec->kind = MG_STRUCT_MODAL_SPANS;
  else if (strcmp(type, "fe_girder") == 0)
    spec->kind = MG_STRUCT_FE_GIRDER;
  else {
    const char* d = mg_did_you_mean(type, types);
    mg_yerr(tn, "type", err, errsz, "unknown structure type '%s'%s%s%s (modal_spans, fe_girder)",
            type, d ? " (did you mean '" : "", d ? d : "", d ? "'?)" : "");
    return MG_ERR_INPUT;
  }
  int modal = spec->kind == MG_STRUCT_MODAL_SPANS;
  // keys of the other kind are errors, not silently ignored
  static const char* const fe_only[] = {"element_length", "section",   "sections",
                                        "depth_law",      "supports",  "damping",
                                        "reduce_modes",   "pivot_tol", NULL};
  static const char* const modal_only[] = {"EI", "mass", "c", "zeta", "modes", "ring", NULL};
  const char* const* other = modal ? fe_only : modal_only;
  for (int i = 0; other[i]; i++)
    if (mg_ymap_find(node, other[i]) >= 0) {
      mg_yerr_key(node, other[i], err, errsz, "not a key of a %s structure", type);
      return MG_ERR_INPUT;
    }
  if (get_str(c, node, "name", spec->name, sizeof(spec->name))) return MG_ERR_INPUT;
  mgYNode* rn = mg_ymap_get(node, "ring");
  if (rn) {
    if (rn->kind != MG_YSCALAR || (strcmp(rn->str, "true") && strcmp(rn->str, "false")))
      return mg_yerr(rn, "ring", err, errsz, "expected true or false"), MG_ERR_INPUT;
    spec->ring = strcmp(rn->str, "true") == 0;
  }
  // span defaults (modal)
  mgStructSpan def = {0, 0, 0, 0, 0, 10};
  if (get_num(c, node, "EI", &def.EI) || get_num(c, node, "mass", &def.mass) ||
      get_num(c, node, "c", &def.c) || get_num(c, node, "zeta", &def.zeta) ||
      get_int(c, node, "modes", &def.nmodes))
    return MG_ERR_INPUT;
  mgYNode* sp = mg_ymap_get(node, "spans");
  if (!sp) return mg_yerr(node, "spans", err, errsz, "missing spans"), MG_ERR_INPUT;
  if (sp->kind != MG_YSEQ || sp->n < 1)
    return mg_yerr(sp, "spans", err, errsz, "expected a non-empty list of span lengths or maps"),
           MG_ERR_INPUT;
  if (sp->n > MG_STRUCT_MAXSPAN)
    return mg_yerr(sp, "spans", err, errsz, "at most %d spans", MG_STRUCT_MAXSPAN), MG_ERR_INPUT;
  static const char* const span_keys[] = {"length", "EI", "mass", "c", "zeta", "modes", NULL};
  spec->nspan = sp->n;
  long total_modes = 0; /* summed in a wide type, against MG_LIMIT_STRUCT_DOF */
  for (int i = 0; i < sp->n; i++) {
    mgYNode* s = sp->item[i];
    mgStructSpan* p = &spec->span[i];
    *p = def;
    if (s->kind == MG_YSCALAR) {
      if (num_of(c, s, "spans", &p->length)) return MG_ERR_INPUT;
    } else if (s->kind == MG_YMAP) {
      if (mg_ymap_check_keys(s, modal ? span_keys : span_keys + 0, "span", err, errsz))
        return MG_ERR_INPUT;
      if (!modal)
        for (int k = 1; span_keys[k]; k++)
          if (mg_ymap_find(s, span_keys[k]) >= 0)
            return mg_yerr_key(s, span_keys[k], err, errsz,
                               "span properties of fe_girder go in section/sections"),
                   MG_ERR_INPUT;
      if (mg_ymap_find(s, "length") < 0)
        return mg_yerr(s, "length", err, errsz, "span needs length"), MG_ERR_INPUT;
      if (get_num(c, s, "length", &p->length) || get_num(c, s, "EI", &p->EI) ||
          get_num(c, s, "mass", &p->mass) || get_num(c, s, "c", &p->c) ||
          get_num(c, s, "zeta", &p->zeta) || get_int(c, s, "modes", &p->nmodes))
        return MG_ERR_INPUT;
    } else {
      return mg_yerr(s, "spans", err, errsz, "expected a length or a map"), MG_ERR_INPUT;
    }
    if (!(p->length > 0))
      return mg_yerr(s, "spans", err, errsz, "span %d: length must be positive, got %g m", i + 1,
                     p->length),
             MG_ERR_INPUT;
    if (modal) {
      if (!(p->EI > 0) || !(p->mass > 0))
        return mg_yerr(s, "spans", err, errsz,
                       "span %d: EI and mass must be positive (got EI = %g, mass = %g)", i + 1,
                       p->EI, p->mass),
               MG_ERR_INPUT;
      if (p->nmodes < 1)
        return mg_yerr(s, "modes", err, errsz, "span %d: modes must be >= 1", i + 1), MG_ERR_INPUT;
      if (p->c < 0 || p->zeta < 0)
        return mg_yerr(s, "spans", err, errsz, "span %d: damping must be >= 0", i + 1),
               MG_ERR_INPUT;
      total_modes += p->nmodes;
      if (total_modes > MG_LIMIT_STRUCT_DOF) {
        mgYNode* mn = s->kind == MG_YMAP ? mg_ymap_get(s, "modes") : NULL;
        return mg_yerr(mn ? mn : mg_ymap_get(node, "modes") ? mg_ymap_get(node, "modes") : s,
                       "modes", err, errsz,
                       "span %d:%s %ld modes, exceeding the limit of %ld (MG_LIMIT_STRUCT_DOF)",
                       i + 1, i ? " with the earlier spans" : "", total_modes,
                       MG_LIMIT_STRUCT_DOF),
               MG_ERR_INPUT;
      }
    }
  }
  if (!modal) {
    if (get_num(c, node, "element_length", &spec->element_length)) return MG_ERR_INPUT;
    if (positive(c, node, "element_length", spec->element_length, "element length"))
      return MG_ERR_INPUT;
    double girder = 0;
    for (int i = 0; i < spec->nspan; i++) girder += spec->span[i].length;
    double nodes = 1 + girder / spec->element_length; /* at least (supports add more) */
    if (!(nodes <= (double)MG_LIMIT_FE_NODES))
      return mg_yerr(mg_ymap_get(node, "element_length"), "element_length", err, errsz,
                     "%g m on %g m of girder gives %.4g nodes, exceeding the limit of %ld "
                     "(MG_LIMIT_FE_NODES)",
                     spec->element_length, girder, nodes, MG_LIMIT_FE_NODES),
             MG_ERR_INPUT;
    mgYNode* s1 = mg_ymap_get(node, "section");
    mgYNode* s2 = mg_ymap_get(node, "sections");
    if (!!s1 == !!s2)
      return mg_yerr(node, "section", err, errsz,
                     "give exactly one of section (uniform) or sections (stations)"),
             MG_ERR_INPUT;
    if (s1) {
      spec->nsec = 1;
      if (parse_section(c, s1, &spec->sec[0], 0)) return MG_ERR_INPUT;
    } else {
      if (s2->kind != MG_YSEQ || s2->n < 1 || s2->n > MG_STRUCT_MAXSEC)
        return mg_yerr(s2, "sections", err, errsz, "expected a list of 1 to %d stations",
                       MG_STRUCT_MAXSEC),
               MG_ERR_INPUT;
      spec->nsec = s2->n;
      for (int i = 0; i < s2->n; i++) {
        if (parse_section(c, s2->item[i], &spec->sec[i], 1)) return MG_ERR_INPUT;
        if (i > 0 && !(spec->sec[i].x > spec->sec[i - 1].x))
          return mg_yerr(s2->item[i], "x", err, errsz, "stations must be in increasing x"),
                 MG_ERR_INPUT;
      }
    }
    mgYNode* dl = mg_ymap_get(node, "depth_law");
    if (dl) {
      static const char* const dk[] = {"type", "h_pier", "h_mid", "p", NULL};
      if (dl->kind != MG_YMAP)
        return mg_yerr(dl, "depth_law", err, errsz, "expected a map"), MG_ERR_INPUT;
      if (mg_ymap_check_keys(dl, dk, "depth_law", err, errsz)) return MG_ERR_INPUT;
      char t[32] = "parabolic";
      if (get_str(c, dl, "type", t, sizeof(t))) return MG_ERR_INPUT;
      if (strcmp(t, "parabolic") != 0)
        return mg_yerr(mg_ymap_get(dl, "type"), "type", err, errsz,
                       "only 'parabolic' is supported"),
               MG_ERR_INPUT;
      spec->depth.enabled = 1;
      spec->depth.p = 2.0;
      if (get_num(c, dl, "h_pier", &spec->depth.h_pier) ||
          get_num(c, dl, "h_mid", &spec->depth.h_mid) || get_num(c, dl, "p", &spec->depth.p))
        return MG_ERR_INPUT;
      if (positive(c, dl, "h_pier", spec->depth.h_pier, "h_pier") ||
          positive(c, dl, "h_mid", spec->depth.h_mid, "h_mid") ||
          positive(c, dl, "p", spec->depth.p, "p"))
        return MG_ERR_INPUT;
    }
    mgYNode* su = mg_ymap_get(node, "supports");
    if (!su)
      return mg_yerr(node, "supports", err, errsz,
                     "missing supports (a list, or 'auto' for pinned + rollers at span ends)"),
             MG_ERR_INPUT;
    if (parse_supports(c, su, spec)) return MG_ERR_INPUT;
    mgYNode* dm = mg_ymap_get(node, "damping");
    if (dm) {
      static const char* const dk[] = {"zeta", "freqs", "alpha", "beta", NULL};
      if (dm->kind != MG_YMAP)
        return mg_yerr(dm, "damping", err, errsz, "expected a map"), MG_ERR_INPUT;
      if (mg_ymap_check_keys(dm, dk, "damping", err, errsz)) return MG_ERR_INPUT;
      int ab = mg_ymap_find(dm, "alpha") >= 0 || mg_ymap_find(dm, "beta") >= 0;
      if (ab && (mg_ymap_find(dm, "zeta") >= 0 || mg_ymap_find(dm, "freqs") >= 0))
        return mg_yerr(dm, "damping", err, errsz, "give either zeta (+ freqs) or alpha/beta"),
               MG_ERR_INPUT;
      if (ab) {
        spec->damping.explicit_ab = 1;
        if (get_num(c, dm, "alpha", &spec->damping.alpha) ||
            get_num(c, dm, "beta", &spec->damping.beta))
          return MG_ERR_INPUT;
        if (spec->damping.alpha < 0 || spec->damping.beta < 0)
          return mg_yerr(dm, "damping", err, errsz,
                         "Rayleigh alpha = %g and beta = %g must be >= 0", spec->damping.alpha,
                         spec->damping.beta),
                 MG_ERR_INPUT;
      }
      mgYNode* z = mg_ymap_get(dm, "zeta");
      if (z) {
        if (z->kind == MG_YSEQ) {
          if (z->n != 2)
            return mg_yerr(z, "zeta", err, errsz, "expected one ratio or two"), MG_ERR_INPUT;
          if (num_of(c, z->item[0], "zeta", &spec->damping.zeta[0]) ||
              num_of(c, z->item[1], "zeta", &spec->damping.zeta[1]))
            return MG_ERR_INPUT;
        } else {
          if (num_of(c, z, "zeta", &spec->damping.zeta[0])) return MG_ERR_INPUT;
          spec->damping.zeta[1] = spec->damping.zeta[0];
        }
        if (spec->damping.zeta[0] < 0 || spec->damping.zeta[1] < 0)
          return mg_yerr(z, "zeta", err, errsz, "damping ratio must be >= 0"), MG_ERR_INPUT;
      }
      mgYNode* fq = mg_ymap_get(dm, "freqs");
      if (fq) {
        if (fq->kind != MG_YSEQ || fq->n != 2)
          return mg_yerr(fq, "freqs", err, errsz, "expected two frequencies in Hz"), MG_ERR_INPUT;
        if (num_of(c, fq->item[0], "freqs", &spec->damping.freq[0]) ||
            num_of(c, fq->item[1], "freqs", &spec->damping.freq[1]))
          return MG_ERR_INPUT;
        double f1 = spec->damping.freq[0], f2 = spec->damping.freq[1], z1 = spec->damping.zeta[0],
               z2 = spec->damping.zeta[1];
        if (!(f1 > 0) || !(f2 > 0) || f1 == f2)
          return mg_yerr(fq, "freqs", err, errsz,
                         "need two distinct positive frequencies, got %g and %g Hz", f1, f2),
                 MG_ERR_INPUT;
        // alpha = 2 w1 w2 (z1 w2 - z2 w1)/(w2^2 - w1^2), beta = 2 (z2 w2 - z1 w1)/(w2^2 - w1^2)
        double den = f2 * f2 - f1 * f1, a = (z1 * f2 - z2 * f1) / den,
               b = (z2 * f2 - z1 * f1) / den;
        if (a < 0 || b < 0)
          return mg_yerr_key(
                     dm, "zeta", err, errsz,
                     "zeta = (%g, %g) at (%g, %g) Hz gives a negative Rayleigh coefficient %s", z1,
                     z2, f1, f2, a < 0 ? "alpha" : "beta"),
                 MG_ERR_INPUT;
      }
    }
    if (get_int(c, node, "reduce_modes", &spec->nmodes_reduce)) return MG_ERR_INPUT;
    if (spec->nmodes_reduce < 0)
      return mg_yerr_key(node, "reduce_modes", err, errsz, "must be >= 0"), MG_ERR_INPUT;
    if (get_num(c, node, "pivot_tol", &spec->pivot_tol)) return MG_ERR_INPUT;
    if (positive(c, node, "pivot_tol", spec->pivot_tol, "pivot_tol")) return MG_ERR_INPUT;
  }
  mgYNode* ln = mg_ymap_get(node, "lines");
  if (ln) {
    static const char* const lk[] = {"name", "ey", "ez", NULL};
    if (ln->kind != MG_YSEQ || ln->n < 1 || ln->n > MG_STRUCT_MAXLINE)
      return mg_yerr(ln, "lines", err, errsz, "expected a list of 1 to %d lines",
                     MG_STRUCT_MAXLINE),
             MG_ERR_INPUT;
    spec->nline = ln->n;
    for (int i = 0; i < ln->n; i++) {
      mgYNode* m = ln->item[i];
      mgStructLine* l = &spec->line[i];
      memset(l, 0, sizeof(*l));
      snprintf(l->name, sizeof(l->name), "line%d", i + 1);
      if (m->kind != MG_YMAP)
        return mg_yerr(m, "lines", err, errsz, "expected a map"), MG_ERR_INPUT;
      if (mg_ymap_check_keys(m, lk, "line", err, errsz)) return MG_ERR_INPUT;
      if (get_str(c, m, "name", l->name, sizeof(l->name)) || get_num(c, m, "ey", &l->ey) ||
          get_num(c, m, "ez", &l->ez))
        return MG_ERR_INPUT;
      for (int j = 0; j < i; j++)
        if (strcmp(spec->line[j].name, l->name) == 0)
          return mg_yerr(m, "name", err, errsz, "duplicate line name '%s'", l->name), MG_ERR_INPUT;
    }
  }
  double length = 0;
  for (int i = 0; i < spec->nspan; i++) length += spec->span[i].length;
  mgYNode* on = mg_ymap_get(node, "outputs");
  if (on) {
    static const char* const ok[] = {"name", "line", "s", NULL};
    if (on->kind != MG_YSEQ || on->n > MG_STRUCT_MAXOUT)
      return mg_yerr(on, "outputs", err, errsz, "expected a list of at most %d points",
                     MG_STRUCT_MAXOUT),
             MG_ERR_INPUT;
    spec->nout = on->n;
    for (int i = 0; i < on->n; i++) {
      mgYNode* m = on->item[i];
      mgStructOutput* o = &spec->out[i];
      memset(o, 0, sizeof(*o));
      if (m->kind != MG_YMAP)
        return mg_yerr(m, "outputs", err, errsz, "expected a map"), MG_ERR_INPUT;
      if (mg_ymap_check_keys(m, ok, "output", err, errsz)) return MG_ERR_INPUT;
      if (mg_ymap_find(m, "name") < 0 || mg_ymap_find(m, "s") < 0)
        return mg_yerr(m, "outputs", err, errsz, "output point needs name and s"), MG_ERR_INPUT;
      if (get_str(c, m, "name", o->name, sizeof(o->name)) || get_num(c, m, "s", &o->s))
        return MG_ERR_INPUT;
      char lname[MG_STRUCT_NAMELEN] = "";
      if (get_str(c, m, "line", lname, sizeof(lname))) return MG_ERR_INPUT;
      if (lname[0]) {
        o->line = -1;
        for (int j = 0; j < spec->nline; j++)
          if (strcmp(spec->line[j].name, lname) == 0) o->line = j;
        if (o->line < 0)
          return mg_yerr(mg_ymap_get(m, "line"), "line", err, errsz, "unknown line '%s'", lname),
                 MG_ERR_INPUT;
      }
      if (!(o->s >= 0 && o->s <= length))
        return mg_yerr(mg_ymap_get(m, "s"), "s", err, errsz,
                       "s = %g m outside the structure (0..%g m)", o->s, length),
               MG_ERR_INPUT;
    }
  }
  mgYNode* nmn = mg_ymap_get(node, "newmark");
  if (nmn) {
    static const char* const nk[] = {"gamma", "beta", "allow_unstable", NULL};
    mgNewmarkOptions o;
    mg_newmark_options_default(&o);
    if (nmn->kind != MG_YMAP)
      return mg_yerr(nmn, "newmark", err, errsz, "expected a map"), MG_ERR_INPUT;
    if (mg_ymap_check_keys(nmn, nk, "newmark", err, errsz)) return MG_ERR_INPUT;
    if (get_num(c, nmn, "gamma", &o.gamma) || get_num(c, nmn, "beta", &o.beta)) return MG_ERR_INPUT;
    mgYNode* au = mg_ymap_get(nmn, "allow_unstable");
    if (au) {
      if (au->kind != MG_YSCALAR || (strcmp(au->str, "true") && strcmp(au->str, "false")))
        return mg_yerr(au, "allow_unstable", err, errsz, "expected true or false"), MG_ERR_INPUT;
      o.allow_unstable = strcmp(au->str, "true") == 0;
    }
    char msg[512];
    if (mg_newmark_check_options(&o, msg, sizeof(msg)))
      return mg_yerr(nmn, "newmark", err, errsz, "%s",
                     msg + (strncmp(msg, "newmark: ", 9) ? 0 : 9)),
             MG_ERR_INPUT;
    if (nmopt) *nmopt = o;
  } else if (nmopt) {
    mg_newmark_options_default(nmopt);
  }
  return MG_OK;
}

int mg_struct_spec_parse(mgYNode* node, const mgScope* sc, mgStructSpec* spec,
                         mgNewmarkOptions* nmopt, char* err, size_t errsz) {
  if (sc) return parse_spec(node, sc, spec, nmopt, err, errsz);
  mgScope own = {NULL, NULL, NULL, NULL};
  if (mg_expr_create(&own.ex) != MG_OK) {
    mg_struct_spec_default(spec);
    return mg_yerr(node, "structure", err, errsz, "out of memory"), MG_ERR_MEMORY;
  }
  int rc = parse_spec(node, &own, spec, nmopt, err, errsz);
  mg_expr_free(own.ex);
  return rc;
}

mgStructure* mg_struct_from_yaml(mgYNode* node, const mgScope* sc, mgNewmarkOptions* nmopt,
                                 int* status, char* err, size_t errsz) {
  mgStructSpec* spec = malloc(sizeof(*spec));
  mgStructure* st = NULL;
  int rc = spec ? mg_struct_spec_parse(node, sc, spec, nmopt, err, errsz) : MG_ERR_MEMORY;
  if (rc == MG_OK) {
    char msg[768];
    rc = mg_struct_compile(spec, &st, msg, sizeof(msg));
    if (rc) {
      // locate the message at the key it names ("supports: ...", "sections[2]: ...")
      char key[32];
      size_t k = strcspn(msg, ":[");
      snprintf(key, sizeof(key), "%.*s", (int)(k < sizeof(key) - 1 ? k : sizeof(key) - 1), msg);
      if (mg_ymap_find(node, key) >= 0) {
        int i = mg_ymap_find(node, key);
        snprintf(err, errsz, "%s:%d:%d: %s", node->file, node->key_line[i], node->key_col[i], msg);
      } else {
        snprintf(err, errsz, "%s:%d:%d: structure: %s", node->file, node->line, node->col, msg);
      }
    }
  }
  free(spec);
  if (status) *status = rc;
  return st;
}
