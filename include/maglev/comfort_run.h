/* maglev: ride-comfort indices of a model's comfort points over a run.
 *
 * A model file's `comfort_points:` name points fixed to bodies; their
 * accelerations are the output channels NAME.ax, .ay, .az (x forward, y to
 * the left, z up, track-following frame). An mgComfortRun is an output
 * callback (mgOutputFn of sim.h) that pushes those accelerations, sample by
 * sample at the output rate, into the meters of comfort.h and gives, per
 * point, the indices below: unweighted peak and r.m.s. (with a moving
 * window), ISO 2631-1 weighted r.m.s. (Wd for x, y; Wk for z), MTVV and VDV,
 * the vector sum a_v (k = 1, 1, 1), Sperling's Wz lateral and vertical (filter
 * form and classical spectral form) and the EN 12299 mean comfort N_MV and
 * continuous comfort Cc. `maglev run` writes them into summary.json
 * ("comfort"), `maglev sweep --metric POINT:INDEX` into sweep.csv, the
 * Python module into Result.summary["comfort"] (docs/comfort.md,
 * "Comfort points"). Everything is allocated by *_create; the sample
 * callback allocates nothing. */
#ifndef MAGLEV_COMFORT_RUN_H
#define MAGLEV_COMFORT_RUN_H

#include <stddef.h>

#include "maglev/data.h"
#include "maglev/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The indices of one comfort point (mg_comfort_index_name gives their keys). */
typedef enum mgtComfortIndex {
  MG_CI_PEAK_X = 0, MG_CI_PEAK_Y, MG_CI_PEAK_Z, /* m/s^2, max |a|, unweighted */
  MG_CI_RMS_X, MG_CI_RMS_Y, MG_CI_RMS_Z,        /* m/s^2, r.m.s., unweighted */
  MG_CI_RMSW_X, MG_CI_RMSW_Y, MG_CI_RMSW_Z,     /* m/s^2, max moving r.m.s. over `window` */
  MG_CI_AW_X, MG_CI_AW_Y, MG_CI_AW_Z,           /* m/s^2, ISO 2631-1 a_w (Wd, Wd, Wk) */
  MG_CI_MTVV_X, MG_CI_MTVV_Y, MG_CI_MTVV_Z,     /* m/s^2, ISO 2631-1 MTVV (1 s running r.m.s.) */
  MG_CI_VDV_X, MG_CI_VDV_Y, MG_CI_VDV_Z,        /* m/s^1.75, ISO 2631-1 VDV */
  MG_CI_AV,                                     /* m/s^2, vector sum of the a_w, k = 1, 1, 1 */
  MG_CI_WZ_Y, MG_CI_WZ_Z,                       /* 1, Sperling Wz, filter form (y: lateral) */
  MG_CI_WZS_Y, MG_CI_WZS_Z,                     /* 1, Sperling Wz, classical spectral form */
  MG_CI_NMV,                                    /* 1, EN 12299 N_MV (NaN: < one 5 s block) */
  MG_CI_CC_X, MG_CI_CC_Y, MG_CI_CC_Z,           /* m/s^2, EN 12299 max Cc (5 s running r.m.s.) */
  MG_CI_DURATION,                               /* s, evaluated time (after settle) */
  MG_NCI
} mgtComfortIndex;

/* Key of index i ("peak_x", ..., "wz_z", "nmv", "duration"), NULL out of range. */
const char* mg_comfort_index_name(int i);

/* Unit of index i ("m/s^2", "m/s^1.75", "1", "s"), NULL out of range. */
const char* mg_comfort_index_unit(int i);

/* Index of a key, or -1. */
int mg_comfort_index_find(const char* key);

typedef struct mgComfortRun mgComfortRun;

/* Meters for every comfort point of m at output rate fs [Hz] for at most
 * nmax samples (duration x rate + 1; later samples are evaluated by every
 * meter except the spectral Sperling form, whose record is then truncated),
 * with the model's settle and window (scenario.comfort). A model without
 * comfort points gives a run that does nothing. A rate too low for a
 * weighting (a corner at or above fs/2: Wk's 12.5 Hz needs fs > 25 Hz) leaves
 * the weighted indices out (NaN, null in the JSON with a "note"); the
 * unweighted ones and the spectral Sperling form are still evaluated.
 * Returns MG_OK, MG_ERR_INPUT (fs <= 0) or MG_ERR_MEMORY, reason in err. */
int mg_comfort_run_create(const mgModel* m, double fs, long nmax, mgComfortRun** out, char* err,
                          size_t errsz);

/* Free (NULL allowed). */
void mg_comfort_run_free(mgComfortRun* r);

/* Forget every sample (the designs are kept). */
void mg_comfort_run_reset(mgComfortRun* r);

/* mgOutputFn: push the comfort-point accelerations of the sample d (after
 * mg_forward_outputs). ctx is the mgComfortRun. Returns 0. */
int mg_comfort_run_sample(const mgModel* m, const mgData* d, void* ctx);

/* Number of comfort points. */
int mg_comfort_run_npoints(const mgComfortRun* r);

/* Evaluate the indices of every point (after the last sample; may be called
 * again after more samples). Returns MG_OK, or MG_ERR_MEMORY (the spectral
 * form's FFT buffers). Indices that cannot be computed (no sample after
 * settle, N_MV without a complete block) are NaN. */
int mg_comfort_run_evaluate(mgComfortRun* r, char* err, size_t errsz);

/* Value of index i of point k after mg_comfort_run_evaluate (NaN when out of range). */
double mg_comfort_run_value(const mgComfortRun* r, int k, int i);

/* Write the JSON member `"comfort": {...}` (no braces around it, for
 * mg_recorder_set_extra) into buf (n bytes) after mg_comfort_run_evaluate:
 * settle, window, rate and per point its body, point and every index
 * (null for NaN). Returns the length, or -1 when buf is too small. */
int mg_comfort_run_json(const mgComfortRun* r, char* buf, size_t n);

#ifdef __cplusplus
}
#endif
#endif
