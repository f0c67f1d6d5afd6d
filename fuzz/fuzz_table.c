/* libFuzzer harness: the CSV readers: two-column tables (PSD tables and
 * irregularity profiles, mg_irr_read_columns, mg_irr_load_csv), a PSD table
 * checked and evaluated as the `table` model does, and a run's
 * timeseries.csv (mg_results_read_csv). */
#include "fuzz_common.h"
#include "maglev/irregularity.h"
#include "maglev/results.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const char* path = fuzz_file(data, size, "table.csv");
  char err[1024];
  double *a = NULL, *b = NULL;
  int* lines = NULL;
  int n = 0;
  err[0] = 0;
  if (mg_irr_read_columns(path, &a, &b, &lines, &n, err, sizeof(err)) == 0) {
    /* as a PSD table */
    mgIrrPsd psd;
    mg_irr_psd_default(&psd, MG_IRR_TABLE);
    psd.ntab = n;
    psd.tab = malloc(2 * (size_t)n * sizeof(double));
    if (psd.tab) {
      for (int i = 0; i < n; i++) psd.tab[2 * i] = a[i], psd.tab[2 * i + 1] = b[i];
      err[0] = 0;
      if (mg_irr_psd_check(&psd, err, sizeof(err)) == 0) {
        mg_irr_psd_eval(&psd, 0.5 * (a[0] + a[n - 1]));
        mg_irr_psd_integral(&psd, a[0], a[n - 1]);
      } else {
        fuzz_need_message("mg_irr_psd_check", err);
      }
    }
    mg_irr_psd_free(&psd);
    free(a);
    free(b);
    free(lines);
  } else {
    fuzz_need_message("mg_irr_read_columns", err);
  }
  err[0] = 0;
  mgIrregularity* r = mg_irr_load_csv(path, err, sizeof(err));
  if (r) {
    double out[3];
    mg_irr_eval(r, 0.0, out);
    mg_irr_free(r);
  } else {
    fuzz_need_message("mg_irr_load_csv", err);
  }
  mgResults* res = NULL;
  err[0] = 0;
  if (mg_results_read(path, &res, err, sizeof(err)) == 0)
    mg_results_free(res);
  else
    fuzz_need_message("mg_results_read", err);
  return 0;
}
