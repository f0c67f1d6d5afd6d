/* maglev: gap controllers and sensors as type objects.
 *
 * Every magnet unit with coils has one controller (mgControllerType, chosen
 * in the model file with `controller:`, else the magnet type's default). A
 * controller reads the unit's measurements (mgControlInput: gap, gap rate,
 * measured acceleration and rail acceleration per point, coil currents) and
 * its own states (integrators, observers, filters) and writes the drive of
 * the coils (voltage or voltage fluctuation per coil, maglev/magnet.h); its
 * states have their own derivatives. The callbacks read only the compiled
 * unit (mgControllerUnit) and the magnet unit it drives.
 * Adding a controller is adding one file and one entry in
 * src/control/controller_registry.c (docs/architecture.md). */
#ifndef MAGLEV_CONTROL_H
#define MAGLEV_CONTROL_H

#include <stddef.h>

#include "maglev/magnet.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MG_CTRL_PARAM_MAX 32 /* parameters per controller */
#define MG_CTRL_CONST_MAX 32 /* constants a controller's compile() may derive */
#define MG_CTRL_COMP_MAX 8   /* components of the drive reported as channels */

/* Compiled constants of one controller (a row of mgModel.mag_ctrl). */
typedef struct mgControllerUnit {
  const struct mgControllerType* type;  /* NULL: the unit has no controller */
  double param[MG_CTRL_PARAM_MAX];      /* parameter values, order of type->param */
  double cst[MG_CTRL_CONST_MAX];        /* constants written by type->compile */
  void* data;                           /* instance data owned by the type (free()), or NULL */
} mgControllerUnit;

/* The measurements of one magnet unit available to its controller. */
typedef struct mgControlInput {
  double t;                 /* s */
  int npoint;
  const mgMagnetKin* kin;   /* (npoint) gap, gapdot, accel (measured), track_acc */
  int ncoil;
  const double* current;    /* (ncoil) A, coil currents */
  const double* disc;       /* (ndisc) the unit's discrete memory (sampled types), else NULL */
  int npreview;             /* preview samples per point (type->preview), 0: none */
  const double* preview;    /* (npoint x npreview) m/s^2, in sample(): the guideway's
                               acceleration along each point's axis at the sample
                               periods ahead, column-major per point (0: now) */
} mgControlInput;

typedef struct mgControllerType {
  const char* name;        /* model-file name, e.g. "pd_ia" */
  const char* doc;         /* one-line description */
  int nparam;
  const mgMagnetParam* param;
  unsigned drives;         /* MG_DRIVE_* bits the controller can produce */
  int uses_accel;          /* 1: reads the measured acceleration (adds accel channels) */
  int is_lti;              /* 1: linear time-invariant (no saturation active at nominal) */
  /* Validate and derive cst (may read the magnet unit's i_nom, u_nom, S0, ...);
   * 0 ok, else -1 with msg and the offending parameter index in *bad (-1: general). */
  int (*compile)(mgControllerUnit* c, const mgMagnetUnit* mag, int* bad, char* msg,
                 size_t msgsz);
  /* release c->data (NULL: nothing to free) */
  void (*free)(mgControllerUnit* c);
  /* number of controller states */
  int (*nstate)(const mgControllerUnit* c, const mgMagnetUnit* mag);
  const char* (*state_name)(const mgControllerUnit* c, const mgMagnetUnit* mag, int k);
  void (*init)(const mgControllerUnit* c, const mgMagnetUnit* mag, double* z);
  /* the coil drive u (ncoil), optional gap-rate estimates rate (npoint, may be
   * NULL when the type has none) and the drive's components comp (may be NULL;
   * up to MG_CTRL_COMP_MAX per coil, for channels); 0 ok */
  int (*output)(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                const double* z, double* u, double* rate, double* comp);
  /* derivatives of the controller states; 0 ok */
  int (*deriv)(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
               const double* z, double* zdot);
  /* 1 if the type writes gap-rate estimates in output() */
  int has_rate_estimate;
  /* Sampled (discrete-time) controllers, e.g. MPC: period() > 0 is the
   * sample period (s); at every sample time t_k = t0 + k T the driver
   * evaluates the model, then calls sample() with the measurements at t_k,
   * which updates the unit's discrete memory (ndisc doubles: estimates,
   * the held drive, ...); output() reads in->disc and holds its drive until
   * the next sample. NULL period: continuous. */
  double (*period)(const mgControllerUnit* c);
  int (*ndisc)(const mgControllerUnit* c, const mgMagnetUnit* mag);
  int (*sample)(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                const double* z, double* disc);
  /* Optional preview of the guideway (sampled types): the number of samples
   * per point the type wants in mgControlInput.preview at sample(), at the
   * spacing of one sample period: value k is the mean acceleration along the
   * point's axis of the guideway irregularity (rigid track) over
   * [t + k T, t + (k + 1) T] at the point's speed. NULL: none. */
  int (*npreview)(const mgControllerUnit* c, const mgMagnetUnit* mag);
  /* extra unit channels (voltage and its components, estimates, ...) */
  int nchannel;
  const mgMagnetChannel* channel;
  void (*channels)(const mgControllerUnit* c, const mgMagnetUnit* mag, const mgControlInput* in,
                   const double* z, double* out);
} mgControllerType;

/* Controller type by name, or NULL. */
const mgControllerType* mg_controller_type_find(const char* name);

/* NULL-terminated list of all controller type names. */
const char* const* mg_controller_type_names(void);

/* Number of registered controller types and the k-th one. */
int mg_controller_type_count(void);
const mgControllerType* mg_controller_type_get(int k);

/* Index of a parameter key in a controller's list, or -1. */
int mg_controller_param_index(const mgControllerType* type, const char* key);

/* Fill a controller unit from its parameter values and run compile(). Returns
 * 0, or -1 with msg and *bad as compile(). */
int mg_controller_unit_init(mgControllerUnit* c, const mgControllerType* type,
                            const double* param, const mgMagnetUnit* mag, int* bad, char* msg,
                            size_t msgsz);

/* Release what compile() attached to c (type->free), idempotent. */
void mg_controller_unit_release(mgControllerUnit* c);

/* ---- sensors ------------------------------------------------------------- */

/* Accelerometer models of a magnet point (seed 004 §29.3.3). */
typedef enum mgtAccelModel { MG_ACCEL_IDEAL = 0, MG_ACCEL_SENSOR = 1 } mgtAccelModel;

/* Measured acceleration of a mass-spring accelerometer with proof-mass
 * deflection xi and natural frequency f (Hz): a = (2 pi f)^2 (-xi). */
double mg_sensor_accel_measure(double freq, const double* z);

/* Proof-mass dynamics xi'' + 2 zeta w xi' + w^2 xi = -a_casing (seed 004 §29.3.3):
 * zdot (2) from the states z (2) and the casing acceleration a (m/s^2). */
void mg_sensor_accel_deriv(double freq, double zeta, const double* z, double a, double* zdot);

#ifdef __cplusplus
}
#endif
#endif
