/* libFuzzer harness: the track geometry reader (mg_geom_spec_load,
 * mg_geom_create) and evaluations along the alignment and beyond its ends. */
#include "fuzz_common.h"
#include "maglev/track_geometry.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const char* path = fuzz_file(data, size, "geom.yaml");
  char err[1024];
  err[0] = 0;
  mgGeomSpec* sp = mg_geom_spec_load(path, err, sizeof(err));
  if (!sp) {
    fuzz_need_message("mg_geom_spec_load", err);
    return 0;
  }
  err[0] = 0;
  mgGeometry* g = mg_geom_create(sp, err, sizeof(err));
  if (g) {
    double s0, s1;
    mg_geom_range(g, &s0, &s1);
    mgGeomPoint p;
    for (int k = -1; k <= 9; k++) mg_geom_eval(g, s0 + (s1 - s0) * k / 8.0, &p);
    mg_geom_free(g);
  } else {
    fuzz_need_message("mg_geom_create", err);
  }
  mg_geom_spec_free(sp);
  return 0;
}
