/* Fryba's vertical and cross-level PSDs (seed 000 eqs. 48-49): 20 km realizations, Welch PSD
 * within +-15 % of the target in every 1/3-octave band inside the synthesis
 * band, sample variance within 3 % of the integral of S (irr_psd_common.h). */
#include "guideway/irr_psd_common.h"

int main(void) {
  run_model("fryba_vertical", MG_IRR_FRYBA_VERTICAL, MG_IRR_HARMONIC);
  run_model("fryba_crosslevel", MG_IRR_FRYBA_CROSSLEVEL, MG_IRR_HARMONIC);
  return mg_check_done();
}
