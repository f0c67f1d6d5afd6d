/* The inputs of the reliability trial (/work/shared/reports/reliability-
 * trial.md, copied to tests/data/reliability/): each crashed, hung, filled
 * the memory or was read wrongly. Each must now fail to load or compile
 * with `file:line:col: key: ...` at the offending key and the limit it
 * exceeds (docs/reliability.md), or load with the right value. Large inputs
 * of the trial (10^5 parameters, a reversed chain of parameters) are written
 * here. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/model.h"
#include "maglev/spec.h"

#define DIR MG_SOURCE_DIR "/tests/data/reliability/"

/* load and compile; the message (without the data directory) in err */
static int load(const char* path, char* err, size_t errsz, mgModel** out) {
  *out = NULL;
  mgSpec* s = mg_spec_load(path, 0, NULL, err, errsz);
  if (!s) return -1;
  *out = mg_compile(s, err, errsz);
  mg_spec_free(s);
  return *out ? 0 : -1;
}

static void strip(char* s, const char* dir) {
  size_t dl = strlen(dir);
  char* p;
  while ((p = strstr(s, dir)) != NULL) memmove(p, p + dl, strlen(p + dl) + 1);
}

/* expect a failure whose message starts with `prefix` and contains `part` */
static void expect(const char* file, const char* prefix, const char* part) {
  char path[1024], err[1024], what[1200];
  snprintf(path, sizeof(path), "%s%s", DIR, file);
  mgModel* m = NULL;
  int rc = load(path, err, sizeof(err), &m);
  mg_model_free(m);
  strip(err, DIR);
  snprintf(what, sizeof(what), "%s: refused", file);
  check_true(what, rc != 0);
  snprintf(what, sizeof(what), "%s: message '%s' starts with '%s'", file, err, prefix);
  check_true(what, rc != 0 && strncmp(err, prefix, strlen(prefix)) == 0);
  snprintf(what, sizeof(what), "%s: message names '%s'", file, part);
  check_true(what, rc != 0 && strstr(err, part) != NULL);
}

static void write_file(const char* path, const char* text) {
  FILE* f = fopen(path, "w");
  if (f) {
    fputs(text, f);
    fclose(f);
  }
}

int main(void) {
  /* 1. heap overflows from integer overflow in structure sizing */
  expect("crashes/crash_modal_modes_wrap.yaml", "crashes/crash_modal_modes_wrap.yaml:6:32: modes: ",
         "exceeding the limit of 100000 (MG_LIMIT_STRUCT_DOF)");
  expect("cases/modes_ovf3.yaml", "cases/modes_ovf3.yaml:5:32: modes: ", "MG_LIMIT_STRUCT_DOF");
  expect("cases/modes_huge.yaml", "cases/modes_huge.yaml:5:33: modes: ", "MG_LIMIT_STRUCT_DOF");
  expect("crashes/crash_fe_element_wrap.yaml",
         "crashes/crash_fe_element_wrap.yaml:8:21: element_length: ",
         "4.295e+09 nodes, exceeding the limit of 2000 (MG_LIMIT_FE_NODES)");
  expect("cases/fe_el_tiny.yaml", "cases/fe_el_tiny.yaml:6:21: element_length: ",
         "MG_LIMIT_FE_NODES");
  expect("cases/irr_length_huge.yaml", "cases/irr_length_huge.yaml:4:38: length: ",
         "1e+13 samples, exceeding the limit of 10000000 (MG_LIMIT_IRR_SAMPLES)");
  expect("cases/irr_dx_tiny.yaml", "cases/irr_dx_tiny.yaml:4:39: length: ",
         "MG_LIMIT_IRR_SAMPLES");
  expect("cases/irr_discrete_tiny.yaml", "cases/irr_discrete_tiny.yaml:4:79: span: ",
         "pillars, exceeding the limit of 10000000 (MG_LIMIT_PILLARS)");
  expect("cases/geom_clothoid_huge.yaml", "cases/geom_clothoid_huge.yaml:7:26: length: ",
         "exceeds the limit of 1e+07 m (MG_LIMIT_GEOM_LENGTH)");
  /* ... and the expression library's recursion on a 200 000-term expression */
  expect("crashes/crash_expr_200k_terms.yaml", "crashes/crash_expr_200k_terms.yaml:3:26: mass: ",
         "(399999 characters)': longer than 9999 characters");

  /* 4. unbounded work from small files */
  expect("hangs/hang_repeat_nested.yaml", "hangs/hang_repeat_nested.yaml:4:41: count: ",
         "too large (got 1e+06, max 100000)");
  expect("cases/repeat_nested_product.yaml", "cases/repeat_nested_product.yaml:4:66: count: ",
         "exceed the limit of 100000 instances in total (MG_LIMIT_INSTANCES)");
  expect("cases/include_repeat_bomb.yaml", "cases/inc/leaf.yaml:2:36: count: ",
         "MG_LIMIT_INSTANCES");
  expect("hangs/membomb_include_devzero.yaml", "hangs/membomb_include_devzero.yaml:3:11: file: ",
         "/dev/zero: larger than the limit of 67108864 bytes");
  expect("cases/geom_devzero.yaml", "cases/geom_devzero.yaml:4:20: file: ",
         "/dev/zero: larger than the limit of 67108864 bytes");
  expect("hangs/hang_irr_file_devzero.yaml", "hangs/hang_irr_file_devzero.yaml:4:3: irregularities: ",
         "/dev/zero: line 1: longer than 65536 bytes");
  expect("cases/rate_bomb.yaml", "cases/rate_bomb.yaml:3:11: rate: ",
         "1e+09 output rows, exceeding the limit of 100000000 (MG_LIMIT_ROWS)");
  expect("cases/dt_tiny.yaml", "cases/dt_tiny.yaml:5:9: dt: ",
         "1e+10 steps, exceeding the limit of 1000000000 (MG_LIMIT_FIXED_STEPS)");

  /* 6. messages: reader errors at the offending byte, includes at their entry */
  expect("cases/non_utf8.yaml", "cases/non_utf8.yaml:5:8: YAML syntax error: ",
         "invalid leading UTF-8 octet");
  expect("cases/nul_byte.yaml", "cases/nul_byte.yaml:5:15: YAML syntax error: ",
         "control characters are not allowed");
  expect("cases/latin1_comment.yaml", "cases/latin1_comment.yaml:1:7: YAML syntax error: ",
         "invalid trailing UTF-8 octet");
  expect("cases/include_dir.yaml", "cases/include_dir.yaml:2:11: file: ", "inc: is a directory");

  /* a valid expression of 40 calls is accepted (the trial's "nested too deeply") */
  char path[1200], err[1024];
  mgModel* m = NULL;
  snprintf(path, sizeof(path), "%scases/floor_many.yaml", DIR);
  int rc = load(path, err, sizeof(err), &m);
  check_true("floor_many: 40 floor() calls load", rc == 0);
  /* 40 x floor(60): 2400 exactly */
  check_abs("floor_many: mass = 40 floor(60)", m ? m->body_mass[0] : NAN, 2400.0, 0.0);
  mg_model_free(m);

  /* the trial's repeat_1e6: 10^6 bodies took an hour (a linear scan per
   * name); the limit is now 10^5 instances in total, and a repeat at the
   * limit loads and compiles (hashed names); one more is refused */
  const char* rep = MG_BINARY_DIR "/reliability_repeat.yaml";
  write_file(rep, "bodies:\n  - repeat: {count: 100000, index: i}\n    name: \"b{i}\"\n"
                  "    mass: 2.385 + i\n    dof: none\nscenario: {duration: 1}\n");
  rc = load(rep, err, sizeof(err), &m);
  if (rc) printf("load failed: %s\n", err);
  check_int("repeat of 10^5 bodies: bodies compiled", m ? m->z.nbody : -1, 100000);
  /* the index runs from 1 (docs/model-format.md): the last body is i = 10^5 */
  check_abs("repeat of 10^5 bodies: mass of the last = 2.385 + 10^5", m ? m->body_mass[99999] : NAN,
            2.385 + 100000, 1e-9);
  mg_model_free(m);
  write_file(rep, "bodies:\n  - repeat: {count: 100001, index: i}\n    name: \"b{i}\"\n"
                  "    mass: 2.385\n    dof: none\nscenario: {duration: 1}\n");
  rc = load(rep, err, sizeof(err), &m);
  mg_model_free(m);
  strip(err, MG_BINARY_DIR "/");
  printf("10^5 + 1 bodies: %s\n", err);
  check_true("repeat of 10^5 + 1 bodies refused at the count",
             rc != 0 && strstr(err, "reliability_repeat.yaml:2:21: count: too large (got 100001, max 100000)"));
  remove(rep);

  /* the trial's spans_many: 10^6 spans (a node grown one item at a time
   * was quadratic): refused at the key, quickly */
  const char* sp = MG_BINARY_DIR "/reliability_spans.yaml";
  FILE* fs = fopen(sp, "w");
  if (fs) {
    fputs("track:\n  structure:\n    type: modal_spans\n    modes: 20\n    EI: 8.323e9\n"
          "    mass: 2303\n    spans: [24.768", fs);
    for (int i = 1; i < 1000000; i++) fputs(", 24.768", fs);
    fputs("]\nbodies: [{name: b, mass: 1, dof: none}]\nscenario: {duration: 1}\n", fs);
    fclose(fs);
  }
  rc = load(sp, err, sizeof(err), &m);
  mg_model_free(m);
  strip(err, MG_BINARY_DIR "/");
  printf("10^6 spans: %s\n", err);
  check_true("10^6 spans refused at the key",
             rc != 0 && strstr(err, "reliability_spans.yaml:7:12: spans: at most 64 spans"));
  remove(sp);

  /* 10^5 parameters (O(n^2) duplicate-key and lookup scans before) and a
   * chain of 20 000 parameters defined in reverse order (O(n^2) passes) */
  char* text = malloc(8u << 20);
  if (!text) return 1;
  size_t o = (size_t)sprintf(text, "parameters:\n");
  const int np = 100000;
  for (int i = 0; i < np; i++) o += (size_t)sprintf(text + o, "  p%d: %d.5 + 1.25\n", i, i);
  const int nc = 20000;
  for (int i = 0; i < nc - 1; i++) o += (size_t)sprintf(text + o, "  c%d: c%d + 1\n", i, i + 1);
  o += (size_t)sprintf(text + o, "  c%d: 2.385\n", nc - 1);
  sprintf(text + o,
          "bodies: [{name: b, mass: p%d + c0, dof: none}]\nscenario: {duration: 1}\n", np - 1);
  const char* big = MG_BINARY_DIR "/reliability_many_params.yaml";
  write_file(big, text);
  free(text);
  mgSpec* s = mg_spec_load(big, 0, NULL, err, sizeof(err));
  if (!s) printf("load failed: %s\n", err);
  check_true("10^5 + 2 10^4 parameters load", s != NULL);
  /* closed form: p_{np-1} = np - 1 + 1.75, c0 = 2.385 + (nc - 1) */
  check_abs("mass = p99999 + c0", s ? s->body[0].mass : NAN, (np - 1) + 1.75 + 2.385 + (nc - 1),
            1e-7);
  check_int("parameters in the spec", s ? s->nparam : -1, 1 + np + nc);
  mg_spec_free(s);
  remove(big);
  return mg_check_done();
}
