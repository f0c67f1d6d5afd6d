/* libFuzzer harness: the model loader and compiler (mg_spec_load,
 * mg_compile) and one evaluation of the compiled model's equations at its
 * initial state (mg_forward, mg_forward_outputs). */
#include "fuzz_common.h"
#include "maglev/data.h"
#include "maglev/model.h"
#include "maglev/spec.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const char* path = fuzz_file(data, size, "model.yaml");
  char err[1024];
  err[0] = 0;
  mgSpec* s = mg_spec_load(path, 0, NULL, err, sizeof(err));
  if (!s) {
    fuzz_need_message("mg_spec_load", err);
    return 0;
  }
  err[0] = 0;
  mgModel* m = mg_compile(s, err, sizeof(err));
  mg_spec_free(s);
  if (!m) {
    fuzz_need_message("mg_compile", err);
    return 0;
  }
  mgData* d = mg_data_create(m);
  if (d) {
    if (mg_forward(m, d, NULL, 0.0, d->x, d->xdot) == 0) mg_forward_outputs(m, d, NULL, 0.0, d->x);
    mg_data_free(d);
  }
  mg_model_free(m);
  return 0;
}
