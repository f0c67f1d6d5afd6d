/* YAML structure sections: the shipped validation models load and match
 * the closed forms; every bad-input path gives its own located message. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "parse/structure_yaml.h"
#include "parse/expr.h"
#include "parse/ynode.h"
#include "maglev/status.h"

/* evaluate a `parameters:` map in order */
static int load_params(mgExpr* ex, mgYNode* map, mgParamTable* t) {
  if (!map) return 0;
  for (int i = 0; i < map->n; i++) {
    double v;
    char msg[256];
    if (mg_expr_eval(ex, map->item[i]->str, t, &v, msg, sizeof(msg))) {
      printf("parameter %s: %s\n", map->key[i], msg);
      return -1;
    }
    mg_param_set(t, map->key[i], v);
  }
  return 0;
}

static void shipped(const char* file, double alpha) {
  char path[512], err[1024];
  snprintf(path, sizeof(path), "%s/models/validation/%s", MG_SOURCE_DIR, file);
  mgYDoc* doc = mg_ydoc_load(path, err, sizeof(err));
  check_true(file, doc != NULL);
  if (!doc) {
    printf("%s\n", err);
    return;
  }
  mgParamTable t = {0};
  mgScope sc = {NULL, &t, NULL, NULL};
  check_true("evaluator created", mg_expr_create(&sc.ex) == MG_OK);
  check_true("parameters evaluate",
             load_params(sc.ex, mg_ymap_get(doc->root, "parameters"), &t) == 0);
  mgYNode* track = mg_ymap_get(doc->root, "track");
  mgNewmarkOptions o;
  int rc;
  mgStructure* st = mg_struct_from_yaml(track ? mg_ymap_get(track, "structure") : NULL, &sc, &o,
                                        &rc, err, sizeof(err));
  if (!st) printf("%s\n", err);
  check_true("structure compiles", st != NULL);
  if (st) {
    double L = t.value[mg_param_find(&t, "L")], v = t.value[mg_param_find(&t, "v")];
    double w1 = mg_struct_omega(st, 0, NULL);
    check_rel("alpha = v / v_cr from the model", v / (w1 * L / M_PI), alpha, 1e-12);
    check_true("output point 'mid' at L/2", mg_struct_output_find(st, "mid") == 0);
    check_true("newmark options read", o.gamma == 0.5 && o.beta == 0.25);
    mg_struct_free(st);
  }
  mg_param_free(&t);
  mg_expr_free(sc.ex);
  mg_ydoc_free(doc);
}

/* parse text; expect failure with `expect` in the message */
static void bad(const char* what, const char* text, const char* expect) {
  char err[1024] = "", perr[256];
  mgYDoc* doc = mg_ydoc_parse(text, strlen(text), "bad.yaml", perr, sizeof(perr));
  if (!doc) {
    printf("yaml: %s\n", perr);
    check_true(what, 0);
    return;
  }
  int rc;
  mgStructure* st = mg_struct_from_yaml(doc->root, NULL, NULL, &rc, err, sizeof(err));
  int ok = st == NULL && rc < 0 && strstr(err, expect) != NULL && strncmp(err, "bad.yaml:", 9) == 0;
  printf("  %s\n", err);
  check_true(what, ok);
  mg_struct_free(st);
  mg_ydoc_free(doc);
}

int main(void) {
  shipped("moving_force_a025.yaml", 0.25);
  shipped("moving_force_a050.yaml", 0.5);
  shipped("moving_force_a100.yaml", 1.0);

  // a full FE girder section: CME-like 85 + 110 + 85 m, two lines, haunch
  const char* fe =
      "type: fe_girder\n"
      "spans: [85, 110, 85]\n"
      "element_length: 5\n"
      "sections:\n"
      "  - {x: 0, A: 9.2, Iy: 12.4, Iz: 60.1, J: 25.3, E: 3.45e10, G: 1.44e10, rho: 2600}\n"
      "  - {x: 280, A: 9.6, Iy: 13.1, Iz: 61.0, J: 26.0, E: 3.45e10, G: 1.44e10, rho: 2600, "
      "mass_extra: 1.2e4}\n"
      "depth_law: {type: parabolic, h_pier: 6.5, h_mid: 3.5, p: 2.2}\n"
      "supports:\n"
      "  - {x: 0, type: roller}\n"
      "  - {x: 85, type: pinned}\n"
      "  - {x: 195, type: roller}\n"
      "  - {x: 280, type: spring, fix: [uy, uz, rx], k: {ux: 1e8}}\n"
      "damping: {zeta: 0.03}\n"
      "lines:\n"
      "  - {name: left, ey: -2.05, ez: -1.4}\n"
      "  - {name: right, ey: 2.05, ez: -1.4}\n"
      "outputs:\n"
      "  - {name: P3, line: left, s: 140}\n";
  char err[1024], perr[256];
  mgYDoc* doc = mg_ydoc_parse(fe, strlen(fe), "fe.yaml", perr, sizeof(perr));
  int rc = -99;
  mgStructure* st = doc ? mg_struct_from_yaml(doc->root, NULL, NULL, &rc, err, sizeof(err)) : NULL;
  if (!st) printf("%s\n", doc ? err : perr);
  check_true("FE girder from YAML compiles", st != NULL);
  if (st) {
    check_true("FE girder: 2 lines",
               mg_struct_nline(st) == 2 && mg_struct_line_find(st, "right") == 1);
    check_true("FE girder: output P3", mg_struct_output_find(st, "P3") == 0);
    printf("  FE girder: %d DOF, f1 = %.4f Hz\n", mg_struct_ndof(st),
           mg_struct_omega(st, 0, NULL) / (2 * M_PI));
    mg_struct_free(st);
  }
  mg_ydoc_free(doc);

  bad("zero span length", "type: modal_spans\nspans: [25, 0]\nEI: 1e9\nmass: 100\n",
      "length must be positive");
  bad("unknown key with suggestion", "type: modal_spans\nspans: [25]\nEI: 1e9\nmas: 100\n",
      "did you mean 'mass'");
  bad("mechanism names the DOF",
      "type: fe_girder\nspans: [30]\nelement_length: 3\n"
      "section: {A: 1, Iy: 1, Iz: 1, J: 1, E: 3e10, G: 1e10, rho: 2500}\n"
      "supports:\n  - {x: 0, type: roller}\n  - {x: 30, type: roller}\n",
      "DOF ux");
  bad("mechanism: torsion free",
      "type: fe_girder\nspans: [30]\nelement_length: 3\n"
      "section: {A: 1, Iy: 1, Iz: 1, J: 1, E: 3e10, G: 1e10, rho: 2500}\n"
      "supports:\n  - {x: 0, fix: [ux, uy, uz]}\n  - {x: 30, fix: [uy, uz]}\n",
      "DOF rx");
  bad("non-positive section property",
      "type: fe_girder\nspans: [30]\n"
      "section: {A: 1, Iy: -2, Iz: 1, J: 1, E: 3e10, G: 1e10, rho: 2500}\nsupports: auto\n",
      "Iy: section property must be positive");
  bad("negative Rayleigh coefficient",
      "type: fe_girder\nspans: [30]\n"
      "section: {A: 1, Iy: 1, Iz: 1, J: 1, E: 3e10, G: 1e10, rho: 2500}\nsupports: auto\n"
      "damping: {zeta: [0.01, 0.2], freqs: [1, 2]}\n",
      "negative Rayleigh coefficient alpha");
  bad("negative Rayleigh at the default (vertical) frequencies",
      "type: fe_girder\nspans: [30]\n"
      "section: {A: 1, Iy: 1, Iz: 1, J: 1, E: 3e10, G: 1e10, rho: 2500}\nsupports: auto\n"
      "damping: {zeta: [0.2, 0.001]}\n",
      "negative or undefined Rayleigh");
  bad("Newmark outside the stable range",
      "type: modal_spans\nspans: [25]\nEI: 1e9\nmass: 100\nnewmark: {gamma: 0.5, beta: 0.15}\n",
      "not unconditionally stable");
  bad("undefined parameter", "type: modal_spans\nspans: [Lspan]\nEI: 1e9\nmass: 100\n",
      "undefined parameter 'Lspan'");
  bad("unknown structure type", "type: modal_span\nspans: [25]\n", "did you mean 'modal_spans'");
  bad("FE key in a modal structure",
      "type: modal_spans\nspans: [25]\nEI: 1e9\nmass: 100\nsupports: auto\n",
      "not a key of a modal_spans");
  bad("output outside",
      "type: modal_spans\nspans: [25]\nEI: 1e9\nmass: 100\noutputs: [{name: a, s: 26}]\n",
      "outside the structure");
  bad("spring support without k",
      "type: fe_girder\nspans: [30]\n"
      "section: {A: 1, Iy: 1, Iz: 1, J: 1, E: 3e10, G: 1e10, rho: 2500}\n"
      "supports:\n  - {x: 0, type: spring}\n",
      "spring support needs k");
  // override accepted
  const char* ov =
      "type: modal_spans\nspans: [25]\nEI: 1e9\nmass: 100\nnewmark: {gamma: 0.5, beta: 0.15, "
      "allow_unstable: true}\n";
  doc = mg_ydoc_parse(ov, strlen(ov), "ov.yaml", perr, sizeof(perr));
  mgNewmarkOptions o;
  st = mg_struct_from_yaml(doc->root, NULL, &o, &rc, err, sizeof(err));
  check_true("Newmark override accepted", st != NULL && o.allow_unstable == 1 && o.beta == 0.15);
  mg_struct_free(st);
  mg_ydoc_free(doc);
  return mg_check_done();
}
