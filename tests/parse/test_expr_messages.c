/* The expression evaluator (src/parse/expr.c): floor, ceil, round and mod
 * with closed-form references, scoped names that shadow and pop, and the
 * exact message of every kind of error (undefined name, syntax error with
 * its token and position, wrong argument count, unknown function, mod by
 * zero, non-finite value). */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "maglev/status.h"
#include "parse/expr.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#ifndef M_E
#define M_E 2.7182818284590452354
#endif

static mgExpr* ex;

static double ev(const mgParamTable* t, const char* text) {
  double v = NAN;
  char msg[256];
  if (mg_expr_eval(ex, text, t, &v, msg, sizeof(msg))) printf("  eval '%s': %s\n", text, msg);
  return v;
}

static void expect_msg(const mgParamTable* t, const char* text, const char* expected) {
  double v;
  char msg[256] = "";
  int rc = mg_expr_eval(ex, text, t, &v, msg, sizeof(msg));
  check_str(text, rc ? msg : "(no error)", expected);
}

static void expect_missing(const mgParamTable* t, const char* text, int rc_ref, const char* name) {
  char got[64] = "";
  int rc = mg_expr_missing(ex, text, t, got, sizeof(got));
  char what[128];
  snprintf(what, sizeof(what), "missing name of '%s' (status %d)", text, rc);
  check_str(what, rc == rc_ref ? got : "(wrong status)", name);
}

int main(void) {
  check_true("evaluator created", mg_expr_create(&ex) == MG_OK);
  mgParamTable t = {0};
  mg_param_set(&t, "q", 3);
  mg_param_set(&t, "L", 24.75);
  check_abs("floor((q+1)/2)", ev(&t, "floor((q+1)/2)"), 2, 0);
  check_abs("ceil(q/2)", ev(&t, "ceil(q/2)"), 2, 0);
  check_abs("round(2.5) (half away from zero)", ev(&t, "round(2.5)"), 3, 0);
  check_abs("mod(q, 2)", ev(&t, "mod(q, 2)"), 1, 0);
  check_abs("mod(-1, 3) (floored)", ev(&t, "mod(-1, 3)"), 2, 0);
  check_abs("nested floor(mod(7, 4)/2)*10", ev(&t, "floor(mod(7, 4)/2)*10"), 10, 0);
  check_abs("two calls", ev(&t, "floor(L) + ceil(-L)"), 0, 0);
  check_rel("pi and e built in", ev(&t, "pi*e"), M_PI * M_E, 1e-15);
  check_rel("exponent number 1e-3*q", ev(&t, "1e-3*q"), 3e-3, 1e-15);
  check_abs("unary minus binds below ^: -q^2", ev(&t, "-q^2"), -9, 0);
  check_abs("^ is right-associative: 2^3^2", ev(&t, "2^3^2"), 512, 0);
  check_abs("min of three", ev(&t, "min(L, q, 7.25)"), 3, 0);
  check_abs("max of two", ev(&t, "max(L, q)"), 24.75, 0);
  check_abs("plain number with spaces", ev(NULL, " 2.385 "), 2.385, 0);

  /* messages */
  expect_msg(&t, "floor(kz/2)", "undefined parameter 'kz' in 'floor(kz/2)'");
  expect_msg(&t, "zz + aa", "undefined parameter 'zz' in 'zz + aa'");
  expect_msg(&t, "mod(q)", "cannot parse expression 'mod(q)': mod takes 2 arguments");
  expect_msg(&t, "sin(q, 2)", "cannot parse expression 'sin(q, 2)': sin takes 1 argument");
  expect_msg(&t, "mod(q, 0)", "mod by zero in 'mod(q, 0)'");
  expect_msg(&t, "3 +* 4", "cannot parse expression '3 +* 4': unexpected '*' at position 4");
  expect_msg(&t, "floor(2 +)", "cannot parse expression 'floor(2 +)': unexpected ')' at position 10");
  expect_msg(&t, "12 kg",
             "cannot parse expression '12 kg': unexpected 'kg' at position 4 (units are not "
             "written: every value is a number in SI units, docs/model-format.md \"Values\")");
  expect_msg(&t, "2*(q + 1", "cannot parse expression '2*(q + 1': missing ')'");
  expect_msg(&t, "q +", "cannot parse expression 'q +': unexpected end");
  expect_msg(&t, "q, 2", "cannot parse expression 'q, 2': unexpected ',' at position 2");
  expect_msg(&t, "1e*q", "cannot parse expression '1e*q': unexpected '1e' at position 1");
  expect_msg(&t, "sqr(q)",
             "cannot parse expression 'sqr(q)': unknown function 'sqr' (did you mean 'sqrt'?)");
  expect_msg(&t, "q(2)", "cannot parse expression 'q(2)': unexpected '(' at position 2");
  expect_msg(&t, "log(q - 3)", "expression 'log(q - 3)' is not finite (-inf)");
  expect_msg(&t, "1e999", "value '1e999' is not finite");
  expect_missing(&t, "zz*q + aa", 1, "zz");
  expect_missing(&t, "L*q", 0, "");
  expect_missing(&t, "3 +* 4", -1, "");

  /* scoped names shadow and pop */
  mg_param_push(&t, "q", 7);
  check_abs("pushed q shadows", ev(&t, "q"), 7, 0);
  mg_param_pop(&t, 1);
  check_abs("popped q", ev(&t, "q"), 3, 0);
  mg_param_free(&t);
  mg_expr_free(ex);
  return mg_check_done();
}
