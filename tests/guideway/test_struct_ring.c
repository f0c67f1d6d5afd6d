/* Infinite guideway by recycled spans (seed 003): a two-vehicle-load group
 * crossing 4 spans of a 2-span modal ring (the span left behind is reset and
 * placed ahead) against a plain 4-span modal structure (second method:
 * simply supported spans are independent, so the deflection under the loads
 * must be the same). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "guideway/struct_testutil.h"
#include "maglev/newmark.h"
#include "maglev/status.h"

static mgStructure* spans(int n) {
  mgStructSpec sp;
  mgStructure* st = NULL;
  char err[256];
  mg_struct_spec_default(&sp);
  sp.nspan = n;
  for (int k = 0; k < n; k++)
    sp.span[k] = (mgStructSpan){
        .length = BIGGS_L, .EI = BIGGS_E * BIGGS_I, .mass = BIGGS_M, .zeta = 0.021, .nmodes = 8};
  if (mg_struct_compile(&sp, &st, err, sizeof(err))) printf("%s\n", err);
  return st;
}

int main(void) {
  mgStructure* ring = spans(2);
  mgStructure* ref = spans(4);
  check_true("compile ring and reference", ring && ref);
  if (!ring || !ref) return mg_check_done();
  mgBandSystem sr, sf;
  mg_struct_system(ring, &sr);
  mg_struct_system(ref, &sf);
  mgNewmark *nr = NULL, *nf = NULL;
  double dt = 2e-4, v = 81.7, len = 1.9, gap = 6.3, F = 4.1e4;
  char err[256];
  mg_newmark_create(&sr, dt, NULL, &nr, err, sizeof(err));
  mg_newmark_create(&sf, dt, NULL, &nf, err, sizeof(err));
  mg_newmark_set_state(nr, NULL, NULL, NULL);
  mg_newmark_set_state(nf, NULL, NULL, NULL);
  double fr[16], ff[32], Y[16], V[16];
  int next_reset = 0, nreset = 0;
  double emax = 0, peak = 0, esl = 0;
  // front load from s = 0 until the rear load reaches the end of span 4
  int nsteps = (int)((4 * BIGGS_L - len / 2) / (v * dt));
  for (int k = 1; k <= nsteps; k++) {
    double front = v * k * dt, rear = front - gap;
    // recycle: once the rear load has left physical span q, reset its slot
    if (rear - len / 2 > (next_reset + 1) * BIGGS_L) {
      int d0, nd;
      mg_struct_span_info(ring, next_reset % 2, &d0, &nd, NULL, NULL);
      mg_newmark_zero_range(nr, d0, nd);
      next_reset++, nreset++;
    }
    memset(fr, 0, sizeof(fr));
    memset(ff, 0, sizeof(ff));
    double pos[2] = {front, rear};
    for (int j = 0; j < 2; j++) {
      if (pos[j] < len / 2)
        continue;  // loads enter at the start (no ground before s = 0 in a ring)
      mg_struct_ring_load(ring, 0, pos[j], len, F, 0.0, fr);
      mg_struct_load(ref, 0, pos[j], len, F, 0.0, ff);
    }
    mg_newmark_predict(nr, fr, NULL);
    mg_newmark_commit(nr);
    mg_newmark_predict(nf, ff, NULL);
    mg_newmark_commit(nf);
    for (int j = 0; j < 2; j++) {
      double z1[3], z2[3];
      mg_struct_ring_sample(ring, 0, pos[j], len, mg_newmark_Y(nr), z1, NULL);
      mg_struct_sample(ref, 0, pos[j], len, mg_newmark_Y(nf), z2, NULL);
      emax = fmax(emax, fabs(z1[0] - z2[0]));
      esl = fmax(esl, fabs(z1[1] - z2[1]));
      peak = fmax(peak, fabs(z2[0]));
    }
  }
  printf("resets: %d, peak deflection under the loads %.4e m\n", nreset, peak);
  check_true("spans were recycled (>= 2 resets)", nreset >= 2);
  check_abs("ring vs 4 spans: max |w| difference / peak", emax / peak, 0.0, 1e-10);
  check_abs("ring vs 4 spans: max |dw/ds| difference / (peak/L)", esl / (peak / BIGGS_L), 0.0,
            1e-9);
  // the vector form of the reset
  for (int i = 0; i < 16; i++) Y[i] = V[i] = 1.0;
  mg_struct_ring_reset_span(ring, 1, Y, V);
  check_true("ring_reset_span zeroes span 2 only", Y[7] == 1.0 && Y[8] == 0.0 && V[15] == 0.0);
  check_true("span index out of range rejected",
             mg_struct_ring_reset_span(ref, 7, Y, V) == MG_ERR_INPUT);
  check_true("zero_range out of range rejected", mg_newmark_zero_range(nr, 10, 7) == MG_ERR_INPUT);
  mg_newmark_free(nr), mg_newmark_free(nf);
  mg_struct_free(ring), mg_struct_free(ref);
  return mg_check_done();
}
