/* libFuzzer harness: the expression evaluator (src/parse/expr.c, muParser)
 * with a table of named values: every line but the last is `name = text`,
 * evaluated in order and added to the table; the last line is evaluated and
 * its names looked up (mg_expr_missing). */
#include <math.h>

#include "fuzz_common.h"
#include "maglev/status.h"
#include "parse/expr.h"

static mgExpr* ex;

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!ex && mg_expr_create(&ex) != MG_OK) abort();
  char* text = malloc(size + 1);
  if (!text) return 0;
  memcpy(text, data, size);
  text[size] = 0;
  mgParamTable t = {0};
  char msg[512], miss[128];
  char* line = text;
  for (;;) {
    char* nl = strchr(line, '\n');
    if (nl) *nl = 0;
    char* eq = nl ? strchr(line, '=') : NULL;
    double v = 0;
    if (eq) { /* name = text */
      *eq = 0;
      msg[0] = 0;
      if (mg_expr_eval(ex, eq + 1, &t, &v, msg, sizeof(msg)) == 0) {
        if (!isfinite(v)) abort(); /* the evaluator's promise: finite values only */
        mg_param_set(&t, line, v);
      } else if (!msg[0]) {
        abort();
      }
    } else if (!nl) { /* the last line */
      msg[0] = 0;
      if (mg_expr_eval(ex, line, &t, &v, msg, sizeof(msg)) == 0) {
        if (!isfinite(v)) abort();
      } else if (!msg[0]) {
        abort();
      }
      mg_expr_missing(ex, line, &t, miss, sizeof(miss));
      const int* used;
      mg_expr_used(ex, &used);
      break;
    }
    line = nl + 1;
  }
  mg_param_free(&t);
  free(text);
  return 0;
}
