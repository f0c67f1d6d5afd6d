/* libFuzzer harness: the irregularity spec reader (mg_irr_file_load: a
 * single profile or a rail set), then a short realisation of what it read
 * (the grid and the harmonics capped so that one input stays fast) and
 * evaluations on and off the grid. */
#include <math.h>

#include "fuzz_common.h"
#include "maglev/irregularity.h"

#define FUZZ_SAMPLES 400.0 /* samples of a realisation */
#define FUZZ_HARMONICS 64  /* harmonics of the harmonic method */

static void cap(mgIrrSpec* s) {
  if (s->dx > 0 && s->length > FUZZ_SAMPLES * s->dx) s->length = FUZZ_SAMPLES * s->dx;
  if (s->harmonics > FUZZ_HARMONICS) s->harmonics = FUZZ_HARMONICS;
}

static void probe(const mgIrregularity* r) {
  double x0, dx, out[3];
  int n;
  mg_irr_grid(r, &x0, &dx, &n);
  const double xs[5] = {x0 - 1, x0, x0 + 0.37 * dx, x0 + 0.5 * n * dx, x0 + n * dx + 1};
  for (int i = 0; i < 5; i++) mg_irr_eval(r, xs[i], out);
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const char* path = fuzz_file(data, size, "irr.yaml");
  char err[1024];
  err[0] = 0;
  mgIrrFile f;
  if (mg_irr_file_load(path, &f, err, sizeof(err))) {
    fuzz_need_message("mg_irr_file_load", err);
    return 0;
  }
  err[0] = 0;
  if (!f.is_rails) {
    cap(&f.spec);
    mgIrregularity* r = mg_irr_create(&f.spec, err, sizeof(err));
    if (r) {
      probe(r);
      mg_irr_free(r);
    } else {
      fuzz_need_message("mg_irr_create", err);
    }
  } else {
    mgIrrRailSpec* rs = &f.rails;
    if (rs->dx > 0 && rs->length > FUZZ_SAMPLES * rs->dx) rs->length = FUZZ_SAMPLES * rs->dx;
    for (int i = 0; i < 4; i++) cap(&rs->src[i].spec);
    mgIrrRails rails;
    if (mg_irr_rails_create(rs, &rails, err, sizeof(err)) == 0) {
      for (int l = 0; l < MG_IRR_NLEVEL; l++)
        if (rails.level[l]) probe(rails.level[l]);
      mg_irr_rails_free(&rails);
    } else {
      fuzz_need_message("mg_irr_rails_create", err);
    }
  }
  mg_irr_file_free(&f);
  return 0;
}
