/* The maglev A/Omega^2, Shanghai and tabulated PSDs (seed 004 sect. 29.5.2)
 * (harmonic synthesis): 20 km realizations, Welch PSD within +-15 % of the
 * target in every 1/3-octave band inside the synthesis band, sample variance
 * within 3 % of the integral of S (irr_psd_common.h). */
#include "guideway/irr_psd_common.h"

int main(void) {
  run_model("maglev_a_omega2", MG_IRR_A_OMEGA2, MG_IRR_HARMONIC);
  run_model("shanghai", MG_IRR_SHANGHAI, MG_IRR_HARMONIC);
  run_model("table", MG_IRR_TABLE, MG_IRR_HARMONIC);
  return mg_check_done();
}
