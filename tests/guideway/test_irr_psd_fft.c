/* The FFT synthesis (harmonics on the DFT grid, FFTW): 20 km realizations of
 * the Fryba vertical and A/Omega^2 PSDs, Welch PSD within +-15 % of the
 * target in every 1/3-octave band inside the synthesis band, sample variance
 * within 3 % of the integral of S (irr_psd_common.h). */
#include "guideway/irr_psd_common.h"

int main(void) {
  run_model("fryba_vertical (fft)", MG_IRR_FRYBA_VERTICAL, MG_IRR_FFT);
  run_model("maglev_a_omega2 (fft)", MG_IRR_A_OMEGA2, MG_IRR_FFT);
  return mg_check_done();
}
