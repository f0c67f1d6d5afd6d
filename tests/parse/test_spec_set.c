/* mg_spec_set (spec.h): a parameter of a loaded spec edited without reading
 * the file again. The reference of every comparison is a second method: a
 * fresh mg_spec_load of the file with the same --set (the whole loader), and
 * for a few values the closed form of the model file's expressions.
 *
 * - every parameter of the UM bogie, the CME car and tests/data/good/
 *   set_chain.yaml (which reaches every kind of binding: include offsets
 *   and overrides, connection points between placed bodies, a cant, the
 *   default vehicle speed in km/h, a profile, the default gravity, solver
 *   omega, a structure, irregularities and a geometry), edited on a copy:
 *   the compiled model equals the freshly loaded one in every field of its
 *   buffer, every structure frequency, every irregularity sample and the
 *   geometry (bit for bit); the same edit to an invalid value fails with the
 *   loader's message and leaves the spec as it was;
 * - a structural parameter (a repeat count, directly and through another
 *   parameter; a boolean) is refused with the place that uses it;
 * - `--set PREFIX.name` of an included file's parameter, an unqualified
 *   name for every instance, the message for a wrong qualifier;
 * - `extends:` keeps the base's scenario and solver keys it does not set;
 * - timing: 50 x (copy + mg_spec_set + mg_compile) of the CME car against
 *   50 x mg_spec_load of its file. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "check.h"
#include "maglev/irregularity.h"
#include "maglev/model.h"
#include "maglev/spec.h"
#include "maglev/status.h"
#include "maglev/structure.h"
#include "maglev/track_geometry.h"

#define MODELS MG_SOURCE_DIR "/models/"
#define GOOD MG_SOURCE_DIR "/tests/data/good/"
#define BAD MG_SOURCE_DIR "/tests/data/bad/"

static void strip_dir(char* s) {
  const char* dirs[] = {MODELS, GOOD, BAD};
  for (int k = 0; k < 3; k++) {
    size_t dl = strlen(dirs[k]);
    char* p;
    while ((p = strstr(s, dirs[k])) != NULL) memmove(p, p + dl, strlen(p + dl) + 1);
  }
}

/* ---- comparing compiled models */

/* two compiled magnet units (field by field: no padding, no instance data) */
static int unit_differs(const mgMagnetUnit* a, const mgMagnetUnit* b) {
  return a->type != b->type || a->npoint != b->npoint || a->ncoil != b->ncoil ||
         memcmp(&a->S0, &b->S0, sizeof(double)) || memcmp(&a->F0, &b->F0, sizeof(double)) ||
         memcmp(a->param, b->param, sizeof(a->param)) || memcmp(a->cst, b->cst, sizeof(a->cst)) ||
         memcmp(&a->i_nom, &b->i_nom, sizeof(double)) || memcmp(&a->u_nom, &b->u_nom, sizeof(double));
}

static int ctrl_differs(const mgControllerUnit* a, const mgControllerUnit* b) {
  return a->type != b->type || memcmp(a->param, b->param, sizeof(a->param)) ||
         memcmp(a->cst, b->cst, sizeof(a->cst));
}

/* fields of one array: names as strings, units field by field, everything
 * else bytewise */
static int field_differs(const void* a, const void* b, size_t n, size_t sz, const char* type) {
  if (!strcmp(type, "mgMagnetUnit")) {
    for (size_t i = 0; i < n; i++)
      if (unit_differs((const mgMagnetUnit*)a + i, (const mgMagnetUnit*)b + i)) return 1;
    return 0;
  }
  if (!strcmp(type, "mgControllerUnit")) {
    for (size_t i = 0; i < n; i++)
      if (ctrl_differs((const mgControllerUnit*)a + i, (const mgControllerUnit*)b + i)) return 1;
    return 0;
  }
  if (!strcmp(type, "mgName") || !strcmp(type, "mgChanName") || !strcmp(type, "mgPattern")) {
    for (size_t i = 0; i < n; i++)
      if (strncmp((const char*)a + i * sz, (const char*)b + i * sz, sz)) return 1;
    return 0;
  }
  return memcmp(a, b, n * sz) != 0;
}

/* number of differences between two models (sizes, array fields, structure
 * frequencies, irregularity samples, geometry samples); the first in where */
static long model_diff(const mgModel* a, const mgModel* b, char* where, size_t n) {
  where[0] = 0;
  if (memcmp(&a->z, &b->z, sizeof(a->z))) {
    snprintf(where, n, "sizes");
    return 1;
  }
  const mgModelSizes z = a->z;
  long nd = 0;
#define MG_CMP(type, name, count, doc)                                         \
  if (strcmp(#name, "irr") && (count) > 0 &&                                   \
      field_differs(a->name, b->name, (size_t)(count), sizeof(type), #type)) { \
    nd++;                                                                      \
    if (!where[0]) snprintf(where, n, "%s", #name);                            \
  }
  MG_MODEL_FIELDS(MG_CMP)
#undef MG_CMP
  (void)z;
  /* the options (scalars of the scenario and solver) */
  const mgModelOptions *oa = &a->opt, *ob = &b->opt;
  double sa[] = {oa->duration,      oa->rate,         oa->gravity,     oa->structure_origin,
                 oa->newmark_gamma, oa->newmark_beta, oa->solver.rtol, oa->solver.atol,
                 oa->solver.omega,  oa->solver.dt};
  double sb[] = {ob->duration,      ob->rate,         ob->gravity,     ob->structure_origin,
                 ob->newmark_gamma, ob->newmark_beta, ob->solver.rtol, ob->solver.atol,
                 ob->solver.omega,  ob->solver.dt};
  if (memcmp(sa, sb, sizeof(sa))) {
    nd++;
    if (!where[0]) snprintf(where, n, "options");
  }
  /* the structure */
  if (!a->st != !b->st) {
    nd++;
    if (!where[0]) snprintf(where, n, "structure");
  } else if (a->st) {
    int nf = mg_struct_nfreq(a->st);
    double la = mg_struct_length(a->st), lb = mg_struct_length(b->st);
    int d = nf != mg_struct_nfreq(b->st) || memcmp(&la, &lb, sizeof(la));
    for (int i = 0; !d && i < nf; i++) {
      mgtModeKind ka, kb;
      double wa = mg_struct_omega(a->st, i, &ka), wb = mg_struct_omega(b->st, i, &kb);
      d = memcmp(&wa, &wb, sizeof(wa)) || ka != kb;
    }
    if (d) {
      nd++;
      if (!where[0]) snprintf(where, n, "structure frequencies");
    }
  }
  /* the irregularities: 400 samples of each level of each line */
  for (int l = 0; l < a->z.nline; l++)
    for (int v = 0; v < MG_IRR_NLEVEL; v++) {
      const mgIrregularity *ra = a->irr[l].level[v], *rb = b->irr[l].level[v];
      int d = !ra != !rb;
      for (int i = 0; !d && ra && i < 400; i++) {
        double ya[3], yb[3], x = -50 + 0.3875 * i;
        mg_irr_eval(ra, x, ya);
        mg_irr_eval(rb, x, yb);
        d = memcmp(ya, yb, sizeof(ya)) != 0;
      }
      if (d) {
        nd++;
        if (!where[0]) snprintf(where, n, "irregularity of line %d", l);
      }
    }
  /* the geometry: 50 points */
  if (!a->geom != !b->geom) {
    nd++;
    if (!where[0]) snprintf(where, n, "geometry");
  } else if (a->geom) {
    double s0, s1;
    mg_geom_range(a->geom, &s0, &s1);
    int d = 0;
    for (int i = 0; !d && i < 50; i++) {
      mgGeomPoint pa, pb;
      memset(&pa, 0, sizeof(pa));
      memset(&pb, 0, sizeof(pb));
      double s = s0 + (s1 - s0) * i / 49.0;
      mg_geom_eval(a->geom, s, &pa);
      mg_geom_eval(b->geom, s, &pb);
      d = memcmp(&pa, &pb, sizeof(pa)) != 0;
    }
    if (d) {
      nd++;
      if (!where[0]) snprintf(where, n, "geometry");
    }
  }
  return nd;
}

/* a copy of base edited with name = v against a fresh load with --set:
 * 1 both compiled and equal, 0 different (printed), -1 both refused with the
 * same message, -2 refused as structural, -3 refused differently */
static int edit_vs_load(const char* path, const mgSpec* base, const char* name, double v, int nset,
                        const char* const* set, int verbose) {
  char err[2048], err2[2048], sv[256];
  mgSpec* c = mg_spec_copy(base, err, sizeof(err));
  int rc = c ? mg_spec_set(c, name, v, err, sizeof(err)) : MG_ERR_MEMORY;
  snprintf(sv, sizeof(sv), "%s=%.17g", name, v);
  const char* sets[16];
  for (int i = 0; i < nset && i < 15; i++) sets[i] = set[i];
  sets[nset] = sv;
  mgSpec* f = mg_spec_load(path, nset + 1, sets, err2, sizeof(err2));
  int res;
  if (rc != MG_OK) {
    if (strstr(err, "shapes the model"))
      res = -2;
    else
      res = !f && !strcmp(err, err2) ? -1 : -3;
    if (res == -3) printf("  %s = %g: edit: %s | load: %s\n", name, v, err, f ? "ok" : err2);
  } else if (!f) {
    res = -3;
    printf("  %s = %g: edit ok, load: %s\n", name, v, err2);
  } else {
    mgModel* ma = mg_compile(c, err, sizeof(err));
    mgModel* mb = mg_compile(f, err2, sizeof(err2));
    if (!ma || !mb) {
      res = !ma && !mb && !strcmp(err, err2) ? -1 : -3;
      if (res == -3)
        printf("  %s = %g: compile: %s | %s\n", name, v, ma ? "ok" : err, mb ? "ok" : err2);
    } else {
      char where[128];
      long d = model_diff(ma, mb, where, sizeof(where));
      res = d == 0;
      if (d || verbose)
        printf("  %s = %.17g: %ld differences (%s)\n", name, v, d, d ? where : "none");
    }
    mg_model_free(ma);
    mg_model_free(mb);
  }
  mg_spec_free(f);
  mg_spec_free(c);
  return res;
}

/* every parameter of a file, scaled by factor (0 -> 0.00731): counts */
static void every_parameter(const char* file, double factor, int nstruct_ref, int ninvalid_min) {
  char path[1024], err[2048];
  snprintf(path, sizeof(path), "%s", file);
  mgSpec* s = mg_spec_load(path, 0, NULL, err, sizeof(err));
  const char* f = strrchr(file, '/');
  printf("%s: every parameter x %g\n", f ? f + 1 : file, factor);
  if (!check_true("loads", s != NULL)) {
    printf("  %s\n", err);
    return;
  }
  int same = 0, refused = 0, st = 0, bad = 0;
  for (int i = 0; i < s->nparam; i++) {
    double v = s->param_value[i];
    double nv = v == 0 ? 0.00731 : v * factor;
    int structural = 0;
    mg_spec_param_find(s, s->param_name[i], &structural, err, sizeof(err));
    int r = edit_vs_load(path, s, s->param_name[i], nv, 0, NULL, 0);
    same += r == 1;
    refused += r == -1;
    st += r == -2;
    bad += r == 0 || r == -3 || (r == -2) != structural;
  }
  char what[160];
  snprintf(what, sizeof(what), "parameters whose edit differs from a fresh load (of %d)",
           s->nparam);
  check_int(what, bad, 0);
  check_int("parameters refused as structural", st, nstruct_ref);
  snprintf(what, sizeof(what),
           "edits equal to a fresh load, bit for bit (%d), or refused with its message (%d)", same,
           refused);
  check_int(what, same + refused, s->nparam - nstruct_ref);
  if (ninvalid_min > 0)
    check_true("some edits are invalid values (refused as the loader does)",
               refused >= ninvalid_min);
  mg_spec_free(s);
}

/* value of a magnet's controller (or model) parameter by key */
static double mag_param(const mgSpecMagnet* g, const char* key) {
  for (int i = 0; g->ctrl && i < g->ctrl->nparam; i++)
    if (!strcmp(g->ctrl->param[i].key, key)) return g->ctrl_param[i];
  for (int i = 0; i < g->type->nparam; i++)
    if (!strcmp(g->type->param[i].key, key)) return g->param[i];
  return NAN;
}

static int find_mag(const mgSpec* s, const char* name) {
  for (int i = 0; i < s->nmag; i++)
    if (!strcmp(s->mag[i].name, name)) return i;
  return -1;
}

static int find_conn(const mgSpec* s, const char* name) {
  for (int i = 0; i < s->nconn; i++)
    if (!strcmp(s->conn[i].name, name)) return i;
  return -1;
}

/* ---- the required cases */

static void bogie_and_car(void) {
  char err[2048];
  printf("UM bogie: Ul_v\n");
  mgSpec* b = mg_spec_load(MODELS "um/bogie_6dof.yaml", 0, NULL, err, sizeof(err));
  if (!check_true("bogie loads", b != NULL)) return;
  mgSpec* c = mg_spec_copy(b, err, sizeof(err));
  check_status("mg_spec_set(Ul_v = 252.385)", mg_spec_set(c, "Ul_v", 252.385, err, sizeof(err)),
               MG_OK);
  const char* set[] = {"Ul_v=252.385"};
  mgSpec* f = mg_spec_load(MODELS "um/bogie_6dof.yaml", 1, set, err, sizeof(err));
  int k = find_mag(c, "LMagnet_L1");
  if (check_true("LMagnet_L1 in both", k >= 0 && f && find_mag(f, "LMagnet_L1") == k)) {
    check_rel("LMagnet_L1 Uv after the edit = fresh load --set Ul_v=252.385",
              mag_param(&c->mag[k], "Uv"), mag_param(&f->mag[k], "Uv"), 0);
    check_rel("LMagnet_L1 Uv = 252.385 (the model file's Uv: Ul_v)", mag_param(&c->mag[k], "Uv"),
              252.385, 0);
    check_rel("the original keeps Uv = 235", mag_param(&b->mag[k], "Uv"), 235, 0);
  }
  mg_spec_free(c);
  mg_spec_free(f);
  check_int("bogie: Ul_v edit = fresh load in every model field (1 = equal)",
            edit_vs_load(MODELS "um/bogie_6dof.yaml", b, "Ul_v", 252.385, 0, NULL, 1), 1);
  mg_spec_free(b);

  printf("CME car: kv (control gain), p_mod (geometry)\n");
  mgSpec* s = mg_spec_load(MODELS "cme/car.yaml", 0, NULL, err, sizeof(err));
  if (!check_true("car loads", s != NULL)) return;
  c = mg_spec_copy(s, err, sizeof(err));
  check_status("mg_spec_set(kv = 1.4385e4)", mg_spec_set(c, "kv", 1.4385e4, err, sizeof(err)),
               MG_OK);
  check_status("mg_spec_set(p_mod = 3.0137)", mg_spec_set(c, "p_mod", 3.0137, err, sizeof(err)),
               MG_OK);
  const char* set2[] = {"kv=1.4385e4", "p_mod=3.0137"};
  f = mg_spec_load(MODELS "cme/car.yaml", 2, set2, err, sizeof(err));
  k = find_mag(c, "ems5_2_2");
  int bi = mg_spec_body_find(c, "bogie1_2"), ci = find_conn(c, "arb2_1_2");
  if (check_true("ems5_2_2, bogie1_2, arb2_1_2 found", f && k >= 0 && bi >= 0 && ci >= 0)) {
    check_rel("ems5_2_2 kv = fresh load", mag_param(&c->mag[k], "kv"), mag_param(&f->mag[k], "kv"),
              0);
    check_rel("ems5_2_2 kv = 1.4385e4", mag_param(&c->mag[k], "kv"), 1.4385e4, 0);
    /* position: [(3 - j)*p_mod, (3 - 2*s)*b_rail, z_b], j = 1 */
    check_rel("bogie1_2 x = fresh load", c->body[bi].pos[0], f->body[bi].pos[0], 0);
    check_rel("bogie1_2 x = (3 - 1)*p_mod", c->body[bi].pos[0], (3 - 1) * 3.0137, 0);
    /* point: [(3 - j)*p_mod + (3 - 2*k)*a_arb, ...] - pos(bogie2_1), j = 2, k = 1 */
    check_rel("arb2_1_2 p1.x = fresh load", c->conn[ci].p1[0], f->conn[ci].p1[0], 0);
    check_rel("arb2_1_2 p1.x = (3 - 2)*p_mod + a_arb - (3 - 2)*p_mod", c->conn[ci].p1[0],
              ((3 - 2) * 3.0137 + (3 - 2 * 1) * 0.65) - (3 - 2) * 3.0137, 0);
    /* p_mod = (41/6 - x_mag2)/2 no longer: the outer magnets at 2 p_mod + x_mag2 */
    check_rel("the original keeps p_mod's definition", s->body[bi].pos[0],
              2 * ((41.0 / 6 - 3 * 2.6 / 8) / 2), 1e-15);
  }
  mg_spec_free(c);
  mg_spec_free(f);
  check_int("car: kv edit = fresh load in every model field",
            edit_vs_load(MODELS "cme/car.yaml", s, "kv", 1.4385e4, 0, NULL, 1), 1);
  check_int("car: p_mod edit = fresh load in every model field",
            edit_vs_load(MODELS "cme/car.yaml", s, "p_mod", 3.0137, 0, NULL, 1), 1);
  mg_spec_free(s);
}

static void chain(void) {
  char err[2048];
  printf("derived parameters: set_chain.yaml\n");
  mgSpec* s = mg_spec_load(GOOD "set_chain.yaml", 0, NULL, err, sizeof(err));
  if (!check_true("set_chain.yaml loads", s != NULL)) {
    printf("  %s\n", err);
    return;
  }
  mgSpec* c = mg_spec_copy(s, err, sizeof(err));
  double a = 3.0731;
  check_status("mg_spec_set(a = 3.0731)", mg_spec_set(c, "a", a, err, sizeof(err)), MG_OK);
  /* b = 2a, c = b^2/10 + a, m_c = 500 b; car z = 0.1 c; structure L1 = 12 c */
  double b = 2 * a, cc = b * b / 10 + a;
  int car = mg_spec_body_find(c, "car");
  check_rel("car mass = 500*b, b = 2*a", c->body[car].mass, 500 * b, 0);
  check_rel("car z = 0.1*c, c = b^2/10 + a", c->body[car].pos[2], 0.1 * cc, 0);
  check_rel("structure span 1 = L1 = 12*c", c->track.structure->span[0].length, 12 * cc, 0);
  check_rel("vehicle 'first' speed = (100 + a)/3.6 (scenario v_kmh)", c->vehicle[0].speed,
            (100 + a) / 3.6, 0);
  check_rel("vehicle 'other' profile v[1] = b", c->vehicle[1].profile_v[1], b, 0);
  check_rel("solver omega = a/5", c->solver.omega, a / 5, 0);
  int p2 = mg_spec_body_find(c, "p2.frame");
  double h = 0.05 + (100 * cc + 2) / 1e4; /* m_part = 100 c + k (include override), k = 2 */
  check_rel("p2.frame x = offset d_off*(2 - 1.5) = 0.75 a/2", c->body[p2].pos[0],
            0.75 * a * (2 - 1.5) + 0, 0);
  check_rel("p2.frame mass = include override 100*c + 2", c->body[p2].mass, 100 * cc + 2, 0);
  check_rel("p2.frame z = h = 0.05 + m_part/1e4", c->body[p2].pos[2], h, 0);
  int sec = find_conn(c, "sec2");
  check_rel("sec2 p2.x = d_off*(2 - 1.5) - p2.frame x (= 0)", c->conn[sec].p2[0], 0, 0);
  check_rel("sec2 p1.z = 0.04*c - car z", c->conn[sec].p1[2], 0.04 * cc - 0.1 * cc, 0);
  mg_spec_free(c);
  mg_spec_free(s);
  every_parameter(GOOD "set_chain.yaml", 1.0137, 4, 0);
  every_parameter(GOOD "set_chain.yaml", -1.25, 4, 10);
  every_parameter(MODELS "cme/car.yaml", 1.0137, 0, 0);
  every_parameter(MODELS "cme/car.yaml", -0.5, 0, 10);
  every_parameter(MODELS "um/bogie_6dof.yaml", 1.0137, 2, 0);
  every_parameter(MODELS "um/bogie_6dof.yaml", -0.5, 2, 5);
}

static void structural(void) {
  char err[2048];
  printf("structural parameters\n");
  mgSpec* s = mg_spec_load(MODELS "cme/double_line_3car_irregular.yaml", 0, NULL, err, sizeof(err));
  if (!check_true("double_line_3car_irregular.yaml loads", s != NULL)) return;
  int st = 0;
  check_int("ncar addresses 1 parameter", mg_spec_param_find(s, "ncar", &st, err, sizeof(err)), 1);
  check_int("mg_spec_param_find: ncar is structural", st, 1);
  int nb = s->nbody;
  check_status("mg_spec_set(ncar = 2) refused", mg_spec_set(s, "ncar", 2, err, sizeof(err)),
               MG_ERR_INPUT);
  strip_dir(err);
  /* the position of the first "count: ncar" in the file, found here */
  int line = 0, col = 0;
  FILE* f = fopen(MODELS "cme/double_line_3car_irregular.yaml", "r");
  char buf[512];
  for (int ln = 1; f && !line && fgets(buf, sizeof buf, f); ln++) {
    char* p = strstr(buf, "count: ncar");
    if (p) line = ln, col = (int)(p - buf) + 8;
  }
  if (f) fclose(f);
  char want[512];
  snprintf(want, sizeof want,
           "ncar: shapes the model: cme/double_line_3car_irregular.yaml:%d:%d: count uses it, "
           "which a loaded spec cannot change (load the file again with --set ncar=...)",
           line, col);
  check_str("the message names the repeat count", err, want);
  check_int("the spec keeps its bodies", s->nbody, nb);
  check_int("t_lead is not structural (it sets x0)",
            mg_spec_param_find(s, "t_lead", &st, err, sizeof(err)) == 1 && !st, 1);
  mg_spec_free(s);
  s = mg_spec_load(GOOD "set_chain.yaml", 0, NULL, err, sizeof(err));
  if (!s) return;
  check_status("set_chain: n refused", mg_spec_set(s, "n", 3, err, sizeof(err)), MG_ERR_INPUT);
  strip_dir(err);
  strip_dir(err);
  check_str("n shapes it (a repeat count)", err,
            "n: shapes the model: set_chain.yaml:78:21: count uses it, which a loaded spec "
            "cannot change (load the file again with --set n=...)");
  check_status("set_chain: n_w refused", mg_spec_set(s, "n_w", 3, err, sizeof(err)), MG_ERR_INPUT);
  strip_dir(err);
  check_str("n_w shapes it through nw (a repeat count)", err,
            "n_w: shapes the model: set_chain.yaml:92:21: count uses it (through 'nw'), which a "
            "loaded spec cannot change (load the file again with --set n_w=...)");
  check_status("set_chain: mag_on refused", mg_spec_set(s, "mag_on", 0, err, sizeof(err)),
               MG_ERR_INPUT);
  strip_dir(err);
  check_str("mag_on shapes it (a boolean)", err,
            "mag_on: shapes the model: set_chain.yaml:118:14: enabled uses it, which a loaded spec "
            "cannot change (load the file again with --set mag_on=...)");
  mg_spec_free(s);
}

static void invalid(void) {
  char err[2048], err2[2048];
  printf("invalid values\n");
  mgSpec* s = mg_spec_load(MODELS "cme/car.yaml", 0, NULL, err, sizeof(err));
  if (!s) return;
  mgModel* m0 = mg_compile(s, err, sizeof(err));
  struct {
    const char* name;
    double v;
  } cases[] = {{"m_b", -846}, {"R0", -1.6}, {"L2", -4e4}, {"h0", 0}};
  for (int i = 0; i < 4; i++) {
    char set[64], what[160];
    snprintf(set, sizeof(set), "%s=%.17g", cases[i].name, cases[i].v);
    const char* sets[] = {set};
    mgSpec* f = mg_spec_load(MODELS "cme/car.yaml", 1, sets, err2, sizeof(err2));
    int rc = mg_spec_set(s, cases[i].name, cases[i].v, err, sizeof(err));
    strip_dir(err);
    strip_dir(err2);
    snprintf(what, sizeof(what), "%s = %g: refused as the loader refuses --set %s", cases[i].name,
             cases[i].v, set);
    check_true(what, rc == MG_ERR_INPUT && !f);
    snprintf(what, sizeof(what), "%s = %g: the loader's message", cases[i].name, cases[i].v);
    check_str(what, err, err2);
    mg_spec_free(f);
  }
  mgModel* m1 = mg_compile(s, err, sizeof(err));
  char where[128];
  check_abs("after the refused edits the spec compiles to the same model (differences)",
            m0 && m1 ? (double)model_diff(m0, m1, where, sizeof(where)) : -1, 0, 0);
  mg_model_free(m0);
  mg_model_free(m1);
  mg_spec_free(s);
}

static void includes(void) {
  char err[2048];
  printf("parameters of included files\n");
  const char* path = MODELS "cme/double_line_1car_smooth.yaml";
  const char* s1[] = {"left.car1.kv=1.4385e4"};
  mgSpec* s = mg_spec_load(path, 1, s1, err, sizeof(err));
  if (!check_true("--set left.car1.kv loads", s != NULL)) {
    printf("  %s\n", err);
    return;
  }
  int kl = find_mag(s, "left.car1.ems3_1_2"), kr = find_mag(s, "right.car1.ems3_1_2");
  if (check_true("both cars' ems3_1_2", kl >= 0 && kr >= 0)) {
    check_rel("left.car1.ems3_1_2 kv = 1.4385e4", mag_param(&s->mag[kl], "kv"), 1.4385e4, 0);
    check_rel("right.car1.ems3_1_2 kv = 1.3e4 (car.yaml)", mag_param(&s->mag[kr], "kv"), 1.3e4, 0);
  }
  mg_spec_free(s);
  const char* s2[] = {"kv=1.4385e4", "v=25.385"};
  s = mg_spec_load(path, 2, s2, err, sizeof(err));
  if (check_true("--set kv (only in car.yaml) and v (also in the main file) load", s != NULL)) {
    int all = 1;
    for (int i = 0; i < s->nmag; i++) all &= mag_param(&s->mag[i], "kv") == 1.4385e4;
    check_int("kv = 1.4385e4 in every magnet of both cars", all, 1);
    check_rel("v sets the main file's v (vehicle speed)", s->vehicle[0].speed, 25.385, 0);
    int k = -1;
    for (int i = 0; i < s->nparam; i++)
      if (!strcmp(s->param_name[i], "left.car1.v")) k = i;
    check_rel("... not car.yaml's v (left.car1.v stays 27.78)", k >= 0 ? s->param_value[k] : 0,
              27.78, 0);
  }
  mg_spec_free(s);
  const char* s3[] = {"car1.kv=1"};
  s = mg_spec_load(path, 1, s3, err, sizeof(err));
  check_true("--set car1.kv fails", s == NULL);
  check_str(
      "the message names the qualified names", err,
      "--set: unknown parameter 'car1.kv': 'kv' is a parameter of the included file car.yaml: "
      "use --set left.car1.kv=... (2 instances: left.car1.kv ... right.car1.kv)");
  mg_spec_free(s);
  const char* s4[] = {"kvv=1"};
  s = mg_spec_load(path, 1, s4, err, sizeof(err));
  check_str("a typo suggests the included parameter", err,
            "--set: unknown parameter 'kvv' (did you mean 'kv'?)");
  mg_spec_free(s);
  /* mg_spec_set of a qualified name = fresh load */
  s = mg_spec_load(path, 0, NULL, err, sizeof(err));
  if (s) {
    check_int("mg_spec_param_find(kv): 2 instances",
              mg_spec_param_find(s, "kv", NULL, err, sizeof(err)), 2);
    check_int("mg_spec_set(left.car1.kv) = fresh load --set left.car1.kv (1 = equal)",
              edit_vs_load(path, s, "left.car1.kv", 1.4385e4, 0, NULL, 1), 1);
    check_int("mg_spec_set(kv) = fresh load --set kv (both cars)",
              edit_vs_load(path, s, "kv", 1.4385e4, 0, NULL, 1), 1);
    check_status("mg_spec_set(car1.kv) refused", mg_spec_set(s, "car1.kv", 1, err, sizeof(err)),
                 MG_ERR_INPUT);
    check_str("with the qualified names", err,
              "unknown parameter 'car1.kv': 'kv' is a parameter of the included file car.yaml: use "
              "'left.car1.kv' (2 instances: left.car1.kv ... right.car1.kv)");
  }
  mg_spec_free(s);
  /* an include entry's parameters: overridden by --set PREFIX.name */
  const char* s5[] = {"p1.m_part=321.5"};
  s = mg_spec_load(GOOD "set_chain.yaml", 1, s5, err, sizeof(err));
  if (check_true("set_chain.yaml --set p1.m_part", s != NULL)) {
    check_rel("p1.frame mass = 321.5 (over the include entry's 100*c + k)",
              s->body[mg_spec_body_find(s, "p1.frame")].mass, 321.5, 0);
    double a = 2.385, b = 2 * a, c = b * b / 10 + a;
    check_rel("p2.frame mass = the include entry's 100*c + 2",
              s->body[mg_spec_body_find(s, "p2.frame")].mass, 100 * c + 2, 0);
    check_rel("q.frame mass = the part's own 250", s->body[mg_spec_body_find(s, "q.frame")].mass,
              250, 0);
  }
  mg_spec_free(s);
}

static void extends(void) {
  char err[2048];
  printf("extends\n");
  mgSpec* w = mg_spec_load(GOOD "extends_bogie.yaml", 0, NULL, err, sizeof(err));
  if (!check_true("extends_bogie.yaml loads", w != NULL)) {
    printf("  %s\n", err);
    return;
  }
  check_rel("scenario duration: the wrapper's 1.5 s", w->scenario.duration, 1.5, 0);
  check_rel("scenario rate: the base's 500 Hz", w->scenario.rate, 500, 0);
  check_int("scenario output: the base's 5 patterns", w->scenario.nchannel, 5);
  check_str("first pattern", w->scenario.nchannel ? w->scenario.channel[0] : NULL, "frame.*");
  check_rel("solver rtol: the base's 1e-8", w->solver.rtol, 1e-8, 0);
  check_rel("solver atol: the wrapper's 2.5e-11", w->solver.atol, 2.5e-11, 0);
  int k = find_mag(w, "LMagnet_L1");
  check_rel("Ul_v: the wrapper's 250 (in LMagnet_L1's Uv)",
            k >= 0 ? mag_param(&w->mag[k], "Uv") : 0, 250, 0);
  check_true("a body of the base keeps the base file as its location",
             w->nbody > 0 && strstr(w->body[0].loc.file, "models/um/bogie_6dof.yaml") != NULL);
  const char* set[] = {"Ul_v=250"};
  mgSpec* f = mg_spec_load(MODELS "um/bogie_6dof.yaml", 1, set, err, sizeof(err));
  if (f) { /* the same model but for the wrapper's scenario and solver keys */
    f->scenario.duration = 1.5;
    f->solver.atol = 2.5e-11;
    mgModel* ma = mg_compile(w, err, sizeof(err));
    mgModel* mb = mg_compile(f, err, sizeof(err));
    char where[128];
    check_abs("the model = bogie --set Ul_v=250 with those two keys (differences)",
              ma && mb ? (double)model_diff(ma, mb, where, sizeof(where)) : -1, 0, 0);
    mg_model_free(ma);
    mg_model_free(mb);
  }
  mg_spec_free(f);
  /* --set and mg_spec_set act on the merged parameters */
  check_int("mg_spec_set(Ul_v) on the wrapper = its fresh load --set",
            edit_vs_load(GOOD "extends_bogie.yaml", w, "Ul_v", 262.385, 0, NULL, 0), 1);
  mg_spec_free(w);
  struct {
    const char* file;
    const char* msg;
  } bad[] = {
      {"extends_key.yaml",
       "extends_key.yaml:4:3: rat: unknown key in scenario (did you mean 'rate'?)"},
      {"extends_cycle_a.yaml",
       "extends_cycle_b.yaml:2:10: extends: extends cycle through 'extends_cycle_a.yaml'"},
      {"extends_missing.yaml", "extends_missing.yaml:2:10: extends: cannot open 'nothere.yaml'"},
  };
  for (int i = 0; i < 3; i++) {
    char path[1024];
    snprintf(path, sizeof(path), "%s%s", BAD, bad[i].file);
    mgSpec* s = mg_spec_load(path, 0, NULL, err, sizeof(err));
    strip_dir(err);
    check_true(bad[i].file, s == NULL);
    check_str(bad[i].file, err, bad[i].msg);
    mg_spec_free(s);
  }
}

static void api(void) {
  char err[2048];
  printf("copies, expressions, errors\n");
  mgSpec* s = mg_spec_load(MODELS "cme/car.yaml", 0, NULL, err, sizeof(err));
  if (!s) return;
  int k = find_mag(s, "ems1_1_1");
  mgSpec* c1 = mg_spec_copy(s, err, sizeof(err));
  mg_spec_set(c1, "kv", 1.1e4, err, sizeof(err));
  mgSpec* c2 = mg_spec_copy(c1, err, sizeof(err));
  mg_spec_set(c2, "kv", 1.2e4, err, sizeof(err));
  check_rel("the original keeps kv", mag_param(&s->mag[k], "kv"), 1.3e4, 0);
  check_rel("copy 1 has its edit", mag_param(&c1->mag[k], "kv"), 1.1e4, 0);
  check_rel("copy 2 (of copy 1) has its own", mag_param(&c2->mag[k], "kv"), 1.2e4, 0);
  mg_spec_free(c2);
  mg_spec_free(c1);
  /* an expression, then a parameter it uses */
  c1 = mg_spec_copy(s, err, sizeof(err));
  check_status("mg_spec_set_expr(kv = 0.08*kd + 238.5)",
               mg_spec_set_expr(c1, " kv = 0.08*kd + 238.5", err, sizeof(err)), MG_OK);
  check_rel("kv = 0.08*kd + 238.5", mag_param(&c1->mag[k], "kv"), 0.08 * 1.6e5 + 238.5, 0);
  check_status("mg_spec_set(kd = 1.7e5)", mg_spec_set(c1, "kd", 1.7e5, err, sizeof(err)), MG_OK);
  check_rel("kv follows kd", mag_param(&c1->mag[k], "kv"), 0.08 * 1.7e5 + 238.5, 0);
  const char* set[] = {"kv=0.08*kd + 238.5", "kd=1.7e5"};
  mgSpec* f = mg_spec_load(MODELS "cme/car.yaml", 2, set, err, sizeof(err));
  mgModel* ma = mg_compile(c1, err, sizeof(err));
  mgModel* mb = f ? mg_compile(f, err, sizeof(err)) : NULL;
  char where[128];
  check_abs("= fresh load with both --set (differences)",
            ma && mb ? (double)model_diff(ma, mb, where, sizeof(where)) : -1, 0, 0);
  mg_model_free(ma);
  mg_model_free(mb);
  mg_spec_free(f);
  check_status("kd = 2*kv refused", mg_spec_set_expr(c1, "kd=2*kv", err, sizeof(err)),
               MG_ERR_INPUT);
  check_str("a cycle", err, "kd: circular parameter definition kd -> kv -> kd");
  check_status("kv = kv + 1 refused", mg_spec_set_expr(c1, "kv=kv + 1", err, sizeof(err)),
               MG_ERR_INPUT);
  check_str("a cycle", err, "kv: circular parameter definition kv -> kv");
  check_status("kv = 2*zz refused", mg_spec_set_expr(c1, "kv=2*zz", err, sizeof(err)),
               MG_ERR_INPUT);
  check_str("undefined name", err, "kv: undefined parameter 'zz' in '2*zz'");
  check_rel("kv still follows kd after the refused edits", mag_param(&c1->mag[k], "kv"),
            0.08 * 1.7e5 + 238.5, 0);
  check_status("kv = -1e300 * 1e300 (not finite)",
               mg_spec_set(c1, "kv", INFINITY, err, sizeof(err)), MG_ERR_INPUT);
  check_status("unknown name", mg_spec_set(c1, "kvx", 1, err, sizeof(err)), MG_ERR_INPUT);
  check_str("unknown name: did you mean", err, "unknown parameter 'kvx' (did you mean 'kv'?)");
  check_status("no assignment", mg_spec_set_expr(c1, "kv", err, sizeof(err)), MG_ERR_INPUT);
  mg_spec_free(c1);
  /* a spec built in memory has no parameters; a resized spec refuses */
  mgSpec* h = calloc(1, sizeof(*h));
  check_status("a spec built in memory", mg_spec_set(h, "kv", 1, err, sizeof(err)), MG_ERR_INPUT);
  check_int("... mg_spec_param_find = 0", mg_spec_param_find(h, "kv", NULL, err, sizeof(err)), 0);
  free(h);
  s->nbody--;
  check_status("a spec whose body array shrank", mg_spec_set(s, "kv", 1, err, sizeof(err)),
               MG_ERR_INPUT);
  check_str("says so", err, "kv: the spec's element arrays changed since it was loaded");
  s->nbody++;
  mg_spec_free(s);
}

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void timing(void) {
  char err[2048];
  printf("timing: CME car\n");
  const char* path = MODELS "cme/car.yaml";
  mgSpec* s = mg_spec_load(path, 0, NULL, err, sizeof(err));
  if (!s) return;
  int ok = 1;
  double t0 = now();
  for (int i = 0; i < 50; i++) {
    mgSpec* f = mg_spec_load(path, 0, NULL, err, sizeof(err));
    ok &= f != NULL;
    mg_spec_free(f);
  }
  double tp = now() - t0;
  t0 = now();
  for (int i = 0; i < 50; i++) {
    mgSpec* c = mg_spec_copy(s, err, sizeof(err));
    ok &= c && mg_spec_set(c, "kv", 1.2e4 + 23.85 * i, err, sizeof(err)) == MG_OK;
    mgModel* m = c ? mg_compile(c, err, sizeof(err)) : NULL;
    ok &= m != NULL;
    mg_model_free(m);
    mg_spec_free(c);
  }
  double tr = now() - t0;
  check_true("all loads, edits and compiles succeed", ok);
  printf(
      "  50 x mg_spec_load: %.1f ms; 50 x (mg_spec_copy + mg_spec_set + mg_compile): %.1f ms; "
      "ratio %.1f\n",
      1e3 * tp, 1e3 * tr, tp / tr);
  char what[200];
  snprintf(what, sizeof(what), "recompile total %.1f ms < parse total %.1f ms", 1e3 * tr, 1e3 * tp);
  check_true(what, tr < tp);
  mg_spec_free(s);
}

int main(void) {
  bogie_and_car();
  chain();
  structural();
  invalid();
  includes();
  extends();
  api();
  timing();
  return mg_check_done();
}
