/* TR08 magnet types: what tr08_coarse and tr08_fine share (magnet_tr08.h).
 * A unit is one levitation magnet of the 2-D model (both sides summed:
 * forces times `sides`, one circuit per side, the same voltage on both).
 * Its layout follows from the number of points: coarse 2 (standard magnet)
 * or 3 (bow magnet) points, one per coil group at the group's centre, which
 * is also where the group's gap measurement unit (GMU) measures; fine 12 + 2
 * or 14 + 3 points, one per pole, then one GMU point per group (zero force).
 * States: the magnetizing current Im per group (tr08_magnet.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "magnet/magnet_tr08.h"
#include "magnet/tr08_internal.h"
#include "maglev/status.h"

const mgMagnetParam mg_tr08_type_param[TR_NP] = {
    {"sides", "", 2, MG_PARAM_POSITIVE, "magnets summed in the 2-D model (left + right: 2)"},
    {"turns", "", 250, MG_PARAM_POSITIVE, "turns per full pole"},
    {"R_pole", "Ohm", 0.352, MG_PARAM_POSITIVE, "resistance of one full-pole coil"},
    {"T_eddy", "s", 0.020, MG_PARAM_NONNEG, "eddy-current flux lag at I_ref and S0 (0: none)"},
    {"I_ref", "A", 25, MG_PARAM_POSITIVE, "reference current of T_eddy"},
    {"tau", "m", 0.258, MG_PARAM_POSITIVE, "pole pitch"},
    {"w_pole", "m", 0.120, MG_PARAM_POSITIVE, "pole-face width along x"},
    {"w_core", "m", 0.090, MG_PARAM_POSITIVE, "pole-core width along x"},
    {"l_core", "m", 0.185, MG_PARAM_POSITIVE, "core and face length across the track"},
    {"h_core", "m", 0.120, MG_PARAM_POSITIVE, "pole-core height"},
    {"h_yoke", "m", 0.060, MG_PARAM_POSITIVE, "yoke thickness"},
    {"h_stator", "m", 0.045, MG_PARAM_POSITIVE, "stator-pack yoke height"},
    {"l_stator", "m", 0.185, MG_PARAM_POSITIVE, "stator-pack width across the track"},
    {"slot_pitch", "m", 0.086, MG_PARAM_POSITIVE, "stator slot pitch (Carter factor)"},
    {"slot_width", "m", 0.043, MG_PARAM_NONNEG, "stator slot opening (0: smooth stator)"},
    {"h_fringe", "m", 0.010, MG_PARAM_NONNEG, "pole side height open to fringing flux"},
    {"h_leak", "m", 0.060, MG_PARAM_NONNEG, "height of the core-to-core leakage path"},
    {"mu_r", "", 0, MG_PARAM_NONNEG, "0: the B-H table of tr08_params.c; > 0: linear iron"},
    {"builtin", "", 1, MG_PARAM_NONNEG, "1: built-in solver (fine: banded Cholesky; coarse: cell by cell), 0: LAPACK dpbtrf"},
    {"newton_tol", "", 1e-10, MG_PARAM_POSITIVE, "network flux-balance tolerance (relative)"},
};

const mgMagnetTableParam mg_tr08_type_table[TT_N] = {
    {"bh", 2, "A/m, T",
     "B-H curve of the magnet iron, rows [H, B] from [0, 0], both strictly increasing "
     "(absent: the kernel's 1010-type steel, tr08_params.c; mu_r > 0: linear iron)"},
    {"bh_stator", 2, "A/m, T", "B-H curve of the stator packs (absent: that of the magnet iron)"},
};

const mgMagnetChannel mg_tr08_channel_list[MG_TR08_NCHANNEL] = {
    {"I1", "A", "current of coil group 1"},
    {"I2", "A", "current of coil group 2 (0 if the magnet has fewer groups)"},
    {"I3", "A", "current of coil group 3 (0 if the magnet has fewer groups)"},
    {"F1", "N", "magnet force of coil group 1"},
    {"F2", "N", "magnet force of coil group 2 (0 if the magnet has fewer groups)"},
    {"F3", "N", "magnet force of coil group 3 (0 if the magnet has fewer groups)"},
};

/* table t of u as a B-H curve with its columns in cols (0, -1: too long) */
static int bh_table(const mgMagnetUnit* u, int t, mgTr08BHCols* cols, mgTr08BH* out) {
  const mgMagnetTable* tb = &u->table[t];
  if (tb->n > TR_BH_MAX) return -1;
  for (int i = 0; i < tb->n; i++) {
    cols->H[t][i] = tb->v[2 * i];
    cols->B[t][i] = tb->v[2 * i + 1];
  }
  out->n = tb->n;
  out->H = cols->H[t];
  out->B = cols->B[t];
  out->mu_r = 0;
  return 0;
}

int mg_tr08_unit_params(const mgMagnetUnit* u, int fine, int bow, mgTr08MagnetParams* p,
                        mgTr08BHCols* cols) {
  (void)fine;
  const double* v = u->param;
  mg_tr08_magnet_defaults(p, bow);
  /* model-file B-H curves: bh for the magnet iron and, unless bh_stator is
   * given, the stator (the default pairing of tr08_params.c) */
  if (u->table[TT_BH].n > 0) {
    if (bh_table(u, TT_BH, cols, &p->iron)) return -1;
    p->stator = p->iron;
  }
  if (u->table[TT_BH_STATOR].n > 0 && bh_table(u, TT_BH_STATOR, cols, &p->stator)) return -1;
  p->turns = v[TR_TURNS];
  p->R_pole = v[TR_RPOLE];
  p->T_eddy = v[TR_TEDDY];
  p->I_ref = v[TR_IREF];
  p->s_ref = u->S0;
  p->tau = v[TR_TAU];
  p->w_pole = v[TR_WPOLE];
  p->w_core = v[TR_WCORE];
  p->l_core = v[TR_LCORE];
  p->h_core = v[TR_HCORE];
  p->h_yoke = v[TR_HYOKE];
  p->h_stator = v[TR_HSTATOR];
  p->l_stator = v[TR_LSTATOR];
  p->slot_pitch = v[TR_SLOTP];
  p->slot_width = v[TR_SLOTW];
  p->h_fringe = v[TR_HFRINGE];
  p->h_leak = v[TR_HLEAK];
  if (v[TR_MUR] > 0) {
    p->iron.n = p->stator.n = 0;
    p->iron.mu_r = p->stator.mu_r = v[TR_MUR];
  }
  p->band_solver = v[TR_BUILTIN] != 0 ? MG_TR08_BUILTIN : MG_TR08_LAPACK;
  p->newton_tol = v[TR_NEWTON];
  return 0;
}

/* layout from the point count: 0 ok (bow, nf, ng set), -1 otherwise */
static int layout(int fine, int npoint, int* bow, int* nf, int* ng) {
  if (fine ? npoint == 14 : npoint == 2) *bow = 0;
  else if (fine ? npoint == 17 : npoint == 3) *bow = 1;
  else return -1;
  *ng = *bow ? 3 : 2;
  *nf = fine ? (*bow ? 14 : 12) : *ng;
  return 0;
}

int mg_tr08_compile(mgMagnetUnit* u, int fine, int* bad, char* msg, size_t n) {
  int bow, nf, ng;
  *bad = -1;
  if (layout(fine, u->npoint, &bow, &nf, &ng)) {
    snprintf(msg, n, "%s needs %s points (standard magnet) or %s (bow magnet), got %d",
             fine ? "tr08_fine" : "tr08_coarse", fine ? "12 poles + 2 GMU = 14" : "2",
             fine ? "14 + 3 = 17" : "3", u->npoint);
    return -1;
  }
  if (!(u->S0 > 0) || !(u->F0 > 0) || !isfinite(u->S0) || !isfinite(u->F0)) {
    snprintf(msg, n, "tr08 magnet needs S0 > 0 and F0 > 0 (force per equivalent full pole), got "
             "S0 = %g, F0 = %g", u->S0, u->F0);
    return -1;
  }
  if (u->param[TR_BUILTIN] != 0 && u->param[TR_BUILTIN] != 1) {
    *bad = TR_BUILTIN;
    snprintf(msg, n, "builtin must be 0 or 1, got %g", u->param[TR_BUILTIN]);
    return -1;
  }
  mgTr08MagnetParams p;
  mgTr08BHCols cols;
  for (int t = 0; t < TT_N; t++)
    if (u->table[t].n > TR_BH_MAX) {
      *bad = TR_NP + t;
      snprintf(msg, n, "at most %d rows, got %d", TR_BH_MAX, u->table[t].n);
      return -1;
    }
  mg_tr08_unit_params(u, fine, bow, &p, &cols);
  mgTr08Coarse* c = NULL;
  char err[256];
  int st = mg_tr08_coarse_create(&p, &c, err, sizeof err);
  if (st != MG_OK) {
    /* a rejected B-H table points at its key (the kernel names the curve:
     * "iron: B-H: ..." or "stator: B-H: ..."; the stator's is bh's unless
     * bh_stator is given) */
    int tb = -1;
    if (strstr(err, "iron: ") && u->table[TT_BH].n > 0) tb = TT_BH;
    if (strstr(err, "stator: "))
      tb = u->table[TT_BH_STATOR].n > 0 ? TT_BH_STATOR : u->table[TT_BH].n > 0 ? TT_BH : -1;
    if (tb >= 0) *bad = TR_NP + tb;
    snprintf(msg, n, "%s", err);
    return -1;
  }
  /* I0 per group: the current that gives the group its share, F0 per
   * equivalent full pole, at S0 (the groups of a bow magnet differ in their
   * edge fringing, so equal currents would load them unequally by ~1 %) */
  for (int g = 0; g < ng; g++) {
    double I0 = 0, neq = mg_tr08_group_poles(&p, g);
    st = mg_tr08_coarse_current(c, g, u->F0 * neq / u->param[TR_SIDES], u->S0, &I0);
    if (st != MG_OK) {
      mg_tr08_coarse_free(c);
      snprintf(msg, n, "group %d: no current gives F0 = %g N per pole at S0 = %g m (%s)", g + 1,
               u->F0, u->S0, mg_strerror(st));
      return -1;
    }
    u->cst[TC_I0 + g] = I0;
  }
  mg_tr08_coarse_free(c);
  u->cst[TC_FINE] = fine;
  u->cst[TC_BOW] = bow;
  u->cst[TC_NF] = nf;
  u->cst[TC_NG] = ng;
  u->ncoil = ng;
  u->i_nom = u->cst[TC_I0];
  u->u_nom = mg_tr08_group_resistance(&p, 0) * u->i_nom;
  return 0;
}

void mg_tr08_work_free(void* work) {
  mgTr08Work* w = work;
  if (!w) return;
  mg_tr08_fine_free(w->kf);
  mg_tr08_coarse_free(w->kc);
  free(w);
}

int mg_tr08_work_create(const mgMagnetUnit* u, void** work) {
  *work = NULL;
  mgTr08Work* w = calloc(1, sizeof(*w));
  if (!w) return MG_ERR_MEMORY;
  w->fine = (int)u->cst[TC_FINE];
  w->nf = (int)u->cst[TC_NF];
  w->ng = (int)u->cst[TC_NG];
  w->npt = u->npoint;
  w->sides = u->param[TR_SIDES];
  mgTr08MagnetParams p;
  mgTr08BHCols cols;
  if (mg_tr08_unit_params(u, w->fine, (int)u->cst[TC_BOW], &p, &cols)) {
    mg_tr08_work_free(w);
    return MG_ERR_INPUT;
  }
  char err[256];
  int st = w->fine ? mg_tr08_fine_create(&p, &w->kf, err, sizeof err)
                   : mg_tr08_coarse_create(&p, &w->kc, err, sizeof err);
  if (st != MG_OK) {
    mg_tr08_work_free(w);
    return st < 0 ? st : MG_ERR_INPUT;
  }
  w->Ge = w->fine ? mg_tr08_fine_eddy_conductance(w->kf) : mg_tr08_coarse_eddy_conductance(w->kc);
  for (int g = 0; g < w->ng; g++) w->R[g] = mg_tr08_group_resistance(&p, g);
  for (int k = 0; k < w->nf; k++) w->group[k] = w->fine ? p.group[k] : k;
  *work = w;
  return MG_OK;
}

int mg_tr08_solve(mgTr08Work* w, const double* Im, const mgMagnetKin* kin) {
  int same = w->valid;
  for (int k = 0; k < w->npt; k++) /* sensor points too: the magnet touches there */
    if (!(kin[k].gap > 0)) return 1; /* gap closed: recoverable */
  for (int k = 0; k < w->nf; k++) same = same && kin[k].gap == w->s[k];
  for (int g = 0; g < w->ng; g++) same = same && Im[g] == w->Im[g];
  if (same) return 0;
  w->valid = 0;
  for (int k = 0; k < w->nf; k++) w->s[k] = kin[k].gap;
  for (int g = 0; g < w->ng; g++) w->Im[g] = Im[g];
  mgTr08Result r = {.force = w->force, .L = w->L, .dpsi_ds = w->dpsi};
  int st = w->fine ? mg_tr08_fine_static(w->kf, w->Im, w->s, &r)
                   : mg_tr08_coarse_static(w->kc, w->Im, w->s, &r);
  if (st != MG_OK) return st;
  w->valid = 1;
  return 0;
}

int mg_tr08_nstate(const mgMagnetUnit* u) { return (int)u->cst[TC_NG]; }

const char* mg_tr08_state_name(const mgMagnetUnit* u, int k) {
  static const char* const nm[TR_MAXG] = {"Im1", "Im2", "Im3"};
  return k >= 0 && k < (int)u->cst[TC_NG] ? nm[k] : NULL;
}

void mg_tr08_init(const mgMagnetUnit* u, double* z) {
  for (int g = 0; g < (int)u->cst[TC_NG]; g++) z[g] = u->cst[TC_I0 + g];
}

void mg_tr08_current(const mgMagnetUnit* u, const double* z, double* cur) {
  for (int g = 0; g < (int)u->cst[TC_NG]; g++) cur[g] = z[g];
}

int mg_tr08_force(const mgMagnetUnit* u, double t, const mgMagnetKin* kin, const double* z,
                  double* fa, double* fl) {
  (void)t;
  mgTr08Work* w = kin[0].work;
  if (!w) return MG_ERR_INPUT; /* no per-data workspace (mg_data_create makes it) */
  int r = mg_tr08_solve(w, z, kin);
  if (r) return r;
  for (int k = 0; k < u->npoint; k++) {
    fa[k] = k < w->nf ? w->sides * w->force[k] : 0.0;
    fl[k] = 0;
  }
  return 0;
}

int mg_tr08_deriv(const mgMagnetUnit* u, double t, const mgMagnetKin* kin, const double* z,
                  const mgCoilDrive* drive, double* zdot) {
  (void)t;
  (void)u;
  mgTr08Work* w = kin[0].work;
  if (!w) return MG_ERR_INPUT;
  int r = mg_tr08_solve(w, z, kin);
  if (r) return r;
  double sdot[TR_MAXF];
  for (int k = 0; k < w->nf; k++) sdot[k] = kin[k].gapdot;
  r = mg_tr08_electrical(w->ng, w->nf, w->R, w->Ge, z, drive->u, w->L, w->dpsi, sdot, zdot, NULL,
                         w->work);
  return r == MG_OK ? 0 : r;
}

void mg_tr08_channels(const mgMagnetUnit* u, double t, const mgMagnetKin* kin, const double* z,
                      double* out) {
  (void)t;
  mgTr08Work* w = kin[0].work;
  int ok = w && mg_tr08_solve(w, z, kin) == 0;
  int ng = (int)u->cst[TC_NG];
  for (int g = 0; g < TR_MAXG; g++) {
    out[g] = g < ng ? z[g] : 0.0;
    out[TR_MAXG + g] = 0.0;
  }
  if (!ok) {
    for (int g = 0; g < ng; g++) out[TR_MAXG + g] = NAN;
    return;
  }
  for (int k = 0; k < w->nf; k++) out[TR_MAXG + w->group[k]] += w->sides * w->force[k];
}

/* a temporary workspace solved at the nominal point: gaps S0 (optionally
 * shifted by ds on group g's points), currents I0 */
static int nominal_solve(const mgMagnetUnit* u, mgTr08Work** out, int g, double ds) {
  void* wv;
  int st = mg_tr08_work_create(u, &wv);
  if (st) return st;
  mgTr08Work* w = wv;
  mgMagnetKin kin[TR_MAXF + TR_MAXG];
  double Im[TR_MAXG];
  memset(kin, 0, sizeof kin);
  for (int k = 0; k < u->npoint; k++) kin[k].gap = u->S0 + (k < w->nf && w->group[k] == g ? ds : 0);
  for (int h = 0; h < w->ng; h++) Im[h] = u->cst[TC_I0 + h];
  st = mg_tr08_solve(w, Im, kin);
  if (st) {
    mg_tr08_work_free(w);
    return st < 0 ? st : MG_ERR_INPUT;
  }
  *out = w;
  return 0;
}

void mg_tr08_nominal(const mgMagnetUnit* u, double* fa0) {
  mgTr08Work* w = NULL;
  for (int k = 0; k < u->npoint; k++) fa0[k] = NAN;
  if (nominal_solve(u, &w, -1, 0)) return;
  for (int k = 0; k < u->npoint; k++) fa0[k] = k < w->nf ? w->sides * w->force[k] : 0.0;
  mg_tr08_work_free(w);
}

int mg_tr08_sensor_point(const mgMagnetUnit* u, int coil) {
  return (int)u->cst[TC_FINE] ? (int)u->cst[TC_NF] + coil : coil;
}

/* the group's force (both sides) */
static double group_force(const mgTr08Work* w, int g) {
  double f = 0;
  for (int k = 0; k < w->nf; k++)
    if (w->group[k] == g) f += w->sides * w->force[k];
  return f;
}

int mg_tr08_coil_model(const mgMagnetUnit* u, int coil, mgCoilModel* out) {
  memset(out, 0, sizeof(*out));
  int ng = (int)u->cst[TC_NG];
  if (coil < 0 || coil >= ng) return MG_ERR_INPUT;
  mgTr08Work *w = NULL, *wp = NULL, *wm = NULL;
  double h = 1e-5 * u->S0; /* central difference: error ~ h^2 F''' / 6 ~ 1e-10 relative */
  int st = nominal_solve(u, &w, -1, 0);
  if (!st) st = nominal_solve(u, &wp, coil, h);
  if (!st) st = nominal_solve(u, &wm, coil, -h);
  if (!st) {
    out->i0 = u->cst[TC_I0 + coil];
    out->R = w->R[coil];
    out->u0 = out->R * out->i0;
    out->L = w->L[coil + coil * ng];
    out->Ge = w->Ge[coil];
    out->F0 = group_force(w, coil);
    out->F_s = (group_force(wp, coil) - group_force(wm, coil)) / (2 * h);
    double ps = 0;
    for (int k = 0; k < w->nf; k++)
      if (w->group[k] == coil) ps += w->dpsi[coil + k * ng];
    out->psi_s = ps;
    out->F_i = -w->sides * ps; /* reciprocity dF_k/dI_g = -dpsi_g/ds_k (per side) */
  }
  mg_tr08_work_free(w);
  mg_tr08_work_free(wp);
  mg_tr08_work_free(wm);
  return st;
}
