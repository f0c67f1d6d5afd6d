/* Rail sets: the four UM levels (levitation left/right, guidance left/right)
 * of one guideway line, seed 000 eqs. (53)-(56) and seed 004 sect. 29.5.2. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "guideway/irregularity_internal.h"
#include "maglev/limits.h"

static const char* const level_names[] = {"lev_left", "lev_right", "gui_left", "gui_right"};

const char* mg_irr_level_name(int level) {
  return level >= 0 && level < MG_IRR_NLEVEL ? level_names[level] : "unknown";
}

void mg_irr_rails_default(mgIrrRailSpec* rs) {
  memset(rs, 0, sizeof(*rs));
  rs->combine = 1;
  rs->half_gauge = 1.0;
  rs->factor = 1.0;
  rs->seed = 1;
  rs->dx = 0.1;
  rs->length = 1000.0;
}

void mg_irr_rails_spec_free(mgIrrRailSpec* rs) {
  for (int i = 0; i < 4; i++) mg_irr_spec_free(&rs->src[i].spec);
}

void mg_irr_rails_free(mgIrrRails* rails) {
  for (int i = 0; i < MG_IRR_NLEVEL; i++) {
    mg_irr_free(rails->level[i]);
    rails->level[i] = NULL;
  }
}

static const char* const comp_names[] = {"vertical", "crosslevel", "alignment", "gauge"};

/* realize source i on the rail-set grid (NULL with *zero = 1 for none) */
static mgIrregularity* realize(const mgIrrRailSpec* rs, int i, int* zero, char* err,
                               size_t errsz) {
  const mgIrrRailSource* s = &rs->src[i];
  const char* name = rs->combine ? comp_names[i] : level_names[i];
  char msg[1024];
  *zero = 0;
  if (s->kind == MG_IRR_SRC_NONE) {
    *zero = 1;
    return NULL;
  }
  if (s->kind == MG_IRR_SRC_CSV) {
    mgIrregularity* r = mg_irr_load_csv(s->path, msg, sizeof(msg));
    if (!r) snprintf(err, errsz, "%s: %s", name, msg);
    return r;
  }
  mgIrrSpec sp = s->spec;
  sp.x0 = rs->x0;
  sp.dx = rs->dx;
  sp.length = rs->length;
  sp.seed = rs->seed;
  sp.stream = 4u * (uint64_t)rs->line + (uint64_t)i;
  sp.factor = rs->factor;
  memset(&sp.discrete, 0, sizeof(sp.discrete));
  mgIrregularity* r = mg_irr_create(&sp, msg, sizeof(msg));
  if (!r) snprintf(err, errsz, "%s: %s", name, msg);
  return r;
}

int mg_irr_rails_create(const mgIrrRailSpec* rs, mgIrrRails* out, char* err, size_t errsz) {
  memset(out, 0, sizeof(*out));
  if (!(rs->dx > 0) || !(rs->length > 0) || !isfinite(rs->length)) {
    snprintf(err, errsz, "dx: spacing and length must be > 0");
    return -1;
  }
  double ns = rs->length / rs->dx + 1; /* samples, in floating point before any cast */
  if (!(ns <= (double)MG_LIMIT_IRR_SAMPLES)) {
    snprintf(err, errsz,
             "length: %g m at dx = %g m gives %.4g samples, exceeding the limit of %ld "
             "(MG_LIMIT_IRR_SAMPLES)",
             rs->length, rs->dx, ns, MG_LIMIT_IRR_SAMPLES);
    return -1;
  }
  if (rs->combine && !(rs->half_gauge > 0)) {
    snprintf(err, errsz, "half_gauge: must be > 0 (got %g)", rs->half_gauge);
    return -1;
  }
  mgIrregularity* src[4] = {NULL, NULL, NULL, NULL};
  const mgIrregularity* use[4];
  double scale[4];
  int zero[4];
  int rc = -1;
  /* a zero profile on the rail-set grid, for absent sources */
  int n = (int)ceil(rs->length / rs->dx - 1e-9) + 1;
  mgIrregularity* zg = mgi_irr_alloc(rs->x0, rs->dx, n);
  if (!zg) {
    snprintf(err, errsz, "out of memory");
    return -1;
  }
  for (int i = 0; i < 4; i++) {
    src[i] = realize(rs, i, &zero[i], err, errsz);
    if (!src[i] && !zero[i]) goto done;
    use[i] = zero[i] ? zg : src[i];
    /* the factor divides measured sources too (spec sources have it applied) */
    scale[i] = rs->src[i].kind == MG_IRR_SRC_CSV ? 1.0 / rs->factor : 1.0;
  }
  const mgIrregularity* part[3];
  double coef[3];
  char msg[512];
  for (int lv = 0; lv < MG_IRR_NLEVEL; lv++) {
    int np;
    if (rs->combine) {
      /* seed 000 eq. (53): R_lu = [R1 + b_h R_phi, R1 - b_h R_phi];
       * eq. (54), corrected: R_lv = [R_y - R_g/2, R_y + R_g/2] */
      int lev = lv < 2, right = lv & 1;
      part[0] = zg;
      coef[0] = 1.0;
      int c1 = lev ? MG_IRR_COMP_VERTICAL : MG_IRR_COMP_ALIGNMENT;
      int c2 = lev ? MG_IRR_COMP_CROSSLEVEL : MG_IRR_COMP_GAUGE;
      part[1] = use[c1];
      coef[1] = scale[c1];
      part[2] = use[c2];
      coef[2] = (lev ? (right ? -rs->half_gauge : rs->half_gauge) : (right ? 0.5 : -0.5)) * scale[c2];
      if (rs->coherent) coef[2] = 0.0; /* right rail = left rail */
      np = 3;
    } else {
      part[0] = zg;
      coef[0] = 1.0;
      int c1 = rs->coherent ? (lv & ~1) : lv;
      part[1] = use[c1];
      coef[1] = scale[c1];
      np = 2;
    }
    mgIrregularity* r = mg_irr_combine(np, part, coef, msg, sizeof(msg));
    if (!r) {
      snprintf(err, errsz, "%s: %s", level_names[lv], msg);
      goto done;
    }
    out->level[lv] = r;
  }
  /* discrete: pillars common to both levitation rails, stator packs per rail */
  const mgIrrDiscrete* d = &rs->discrete;
  if ((d->span > 0 && d->pillar_sigma > 0) || (d->stator_length > 0 && d->stator_tol > 0)) {
    for (int lv = MG_IRR_LEV_LEFT; lv <= MG_IRR_LEV_RIGHT; lv++) {
      mgIrrDiscrete dp = *d, ds = *d;
      dp.stator_length = 0;
      ds.span = 0;
      dp.pillar_sigma /= rs->factor; /* the factor divides every irregularity */
      ds.stator_tol /= rs->factor;
      uint64_t base = 0x1000u + 4u * (uint64_t)rs->line;
      mgIrregularity* a = mg_irr_add_discrete(out->level[lv], &dp, rs->seed, base, msg, sizeof(msg));
      mgIrregularity* b = NULL;
      if (a) {
        uint64_t st = rs->coherent ? base + 1 : base + 1 + (uint64_t)lv;
        b = mg_irr_add_discrete(a, &ds, rs->seed, st, msg, sizeof(msg));
      }
      mg_irr_free(a);
      if (!b) {
        snprintf(err, errsz, "discrete: %s", msg);
        goto done;
      }
      mg_irr_free(out->level[lv]);
      out->level[lv] = b;
    }
  }
  rc = 0;
done:
  mg_irr_free(zg);
  for (int i = 0; i < 4; i++) mg_irr_free(src[i]);
  if (rc) mg_irr_rails_free(out);
  return rc;
}
