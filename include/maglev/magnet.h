/* maglev: magnet models as type objects.
 *
 * A magnet model is a const table (mgMagnetType) chosen by name in the model
 * file: its parameter list (used by the loader for validation and unknown-key
 * checks), its number of internal states (currents, integrators, controller
 * and observer states) and two evaluation functions split so that the
 * acceleration feedback needs no algebraic loop:
 *   force(): forces of the unit's points from the gaps and the states;
 *   deriv(): state derivatives, given also the measured accelerations.
 * Adding a model is adding one file and one entry in magnet_registry.c. */
#ifndef MAGLEV_MAGNET_H
#define MAGLEV_MAGNET_H

#include <stddef.h>

#include "maglev/spec.h"

#ifdef __cplusplus
extern "C" {
#endif

/* parameter flags */
#define MG_PARAM_POSITIVE 1u  /* value > 0 */
#define MG_PARAM_NONNEG 2u    /* value >= 0 */
#define MG_PARAM_REQUIRED 4u  /* no default */

typedef struct mgMagnetParam {
  const char* key;        /* model-file key */
  const char* unit;       /* SI unit, "" if none */
  double def;             /* default value (ignored when REQUIRED) */
  unsigned flags;         /* MG_PARAM_* */
  const char* doc;        /* one-line description */
} mgMagnetParam;

/* Kinematics of one force point, computed by the multibody layer. */
typedef struct mgMagnetKin {
  double gap;             /* m, S (includes guideway motion and irregularity) */
  double gapdot;          /* m/s, dS/dt */
  double accel;           /* m/s^2, measured acceleration along the axis (ideal or sensor) */
  double disp;            /* m, displacement of the point along the axis */
  double track;           /* m, guideway displacement + irregularity along the axis */
  double track_acc;       /* m/s^2, second time derivative of `track` */
  double shift;           /* m, lateral shift relative to the rail (U-shaped magnets) */
  double shiftdot;        /* m/s */
} mgMagnetKin;

/* One output channel of a magnet unit beyond gap/force. */
typedef struct mgMagnetChannel {
  const char* suffix;     /* channel name after "UNIT." */
  const char* unit;       /* SI unit */
} mgMagnetChannel;

typedef struct mgMagnetType {
  const char* name;       /* model-file name, e.g. "single_pole" */
  const char* doc;        /* one-line description */
  int nparam;
  const mgMagnetParam* param;
  int min_points, max_points; /* allowed number of force points per unit */
  int has_lateral;        /* 1: the model produces lateral forces (fl) */
  int uses_accel;         /* 1: deriv() uses the measured acceleration */
  /* Cross-parameter checks after defaults; 0 ok, else -1 with msg and the index
   * of the offending parameter in *bad (-1: S0/F0/general). */
  int (*validate)(const mgSpecMagnet* mag, int* bad, char* msg, size_t msgsz);
  /* number of internal states of the unit */
  int (*nstate)(const mgSpecMagnet* mag);
  /* names of the internal states (for eigenvector reports); k < nstate */
  const char* (*state_name)(const mgSpecMagnet* mag, int k);
  /* nominal initial states */
  void (*init)(const mgSpecMagnet* mag, double* z);
  /* forces of the points: fa along the axis, fl along the lateral direction */
  int (*force)(const mgSpecMagnet* mag, double t, const mgMagnetKin* kin, const double* z,
               double* fa, double* fl);
  /* derivatives of the internal states */
  int (*deriv)(const mgSpecMagnet* mag, double t, const mgMagnetKin* kin, const double* z,
               double* zdot);
  /* extra unit channels (current, voltage, ...) */
  int nchannel;
  const mgMagnetChannel* channel;
  void (*channels)(const mgSpecMagnet* mag, double t, const mgMagnetKin* kin, const double* z,
                   double* out);
} mgMagnetType;

/* Magnet model by name, or NULL. */
const mgMagnetType* mg_magnet_type_find(const char* name);

/* NULL-terminated list of all magnet model names (for did-you-mean). */
const char* const* mg_magnet_type_names(void);

/* Number of registered models and the k-th one. */
int mg_magnet_type_count(void);
const mgMagnetType* mg_magnet_type_get(int k);

/* Index of a parameter key in a model's list, or -1. */
int mg_magnet_param_index(const mgMagnetType* type, const char* key);

#ifdef __cplusplus
}
#endif
#endif
