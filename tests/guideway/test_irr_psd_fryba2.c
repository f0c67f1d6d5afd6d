/* Fryba's alignment and gauge PSDs (seed 000 eqs. 50-51): 20 km realizations, Welch PSD
 * within +-15 % of the target in every 1/3-octave band inside the synthesis
 * band, sample variance within 3 % of the integral of S (irr_psd_common.h). */
#include "guideway/irr_psd_common.h"

int main(void) {
  run_model("fryba_alignment", MG_IRR_FRYBA_ALIGNMENT, MG_IRR_HARMONIC);
  run_model("fryba_gauge", MG_IRR_FRYBA_GAUGE, MG_IRR_HARMONIC);
  return mg_check_done();
}
