/* maglev: magnet models as type objects.
 *
 * A magnet model is a const table (mgMagnetType) chosen by name in the model
 * file. It computes the forces of its force points and the dynamics of its
 * coils; the voltage (or voltage fluctuation) that drives the coils comes
 * from the unit's controller (maglev/control.h). The callbacks read only the
 * compiled unit (mgMagnetUnit): the parameter values in the order of the
 * type's parameter table and the constants its compile() hook derived from
 * them once. Three stages per evaluation, so that acceleration feedback needs
 * no algebraic loop:
 *   force(): forces of the unit's points from the gaps and the coil states;
 *   (the controller's output(): coil drive from measurements and its states);
 *   deriv(): coil state derivatives from the drive.
 * Adding a model is adding one file and one entry in magnet_registry.c
 * (docs/architecture.md); a program may also put its own type into a spec. */
#ifndef MAGLEV_MAGNET_H
#define MAGLEV_MAGNET_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define MG_MAGNET_PARAM_MAX 32 /* model-specific parameters per magnet */
#define MG_MAGNET_TABLE_MAX 2  /* table-valued parameters per magnet (e.g. B-H curves) */
#define MG_MAGNET_CONST_MAX 16 /* constants a type's compile() may derive */

/* parameter flags */
#define MG_PARAM_POSITIVE 1u  /* value > 0 */
#define MG_PARAM_NONNEG 2u    /* value >= 0 */
#define MG_PARAM_REQUIRED 4u  /* no default */

/* One parameter of a magnet or controller type. */
typedef struct mgMagnetParam {
  const char* key;        /* model-file key */
  const char* unit;       /* SI unit, "" if none */
  double def;             /* default value (ignored when REQUIRED; NaN: derived by compile) */
  unsigned flags;         /* MG_PARAM_* */
  const char* doc;        /* one-line description */
} mgMagnetParam;

/* A table-valued parameter of a magnet type (a B-H curve, ...): rows of ncol
 * numbers, given in the model file as a list of rows. */
typedef struct mgMagnetTableParam {
  const char* key;        /* model-file key */
  int ncol;               /* numbers per row */
  const char* unit;       /* units of the columns, e.g. "A/m, T" */
  const char* doc;        /* one-line description (what an absent table means) */
} mgMagnetTableParam;

/* The value of a table parameter: n rows of ncol numbers, row-major; n = 0
 * (v = NULL): not given. In a compiled model v points into the model. */
typedef struct mgMagnetTable {
  int n;
  const double* v;        /* (n x ncol) row-major, units of the parameter */
} mgMagnetTable;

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
  void* work;             /* the unit's per-data workspace (mgMagnetType.work_create), or NULL */
} mgMagnetKin;

/* One output channel of a magnet or controller unit beyond gap/force. */
typedef struct mgMagnetChannel {
  const char* suffix;     /* channel name after "UNIT." */
  const char* unit;       /* SI unit */
  const char* doc;        /* meaning, one line (`maglev channels`, docs/channels.md) */
} mgMagnetChannel;

/* What drives a magnet's coils (mgMagnetType.drive, mgControllerType.drives). */
#define MG_DRIVE_NONE 0u      /* no coils (spring_damper) */
#define MG_DRIVE_VOLTAGE 1u   /* coil voltage U (V) per coil */
#define MG_DRIVE_DVOLTAGE 2u  /* voltage fluctuation about the nominal point DU (V) per coil */

/* Compiled constants of one magnet unit (a row of mgModel.mag_unit). */
typedef struct mgMagnetUnit {
  const struct mgMagnetType* type;
  int npoint;                         /* force points of the unit */
  double S0;                          /* m, nominal gap */
  double F0;                          /* N, nominal force per point */
  double param[MG_MAGNET_PARAM_MAX];  /* parameter values, order of type->param */
  mgMagnetTable table[MG_MAGNET_TABLE_MAX]; /* table parameters, order of type->table */
  double cst[MG_MAGNET_CONST_MAX];    /* constants written by type->compile */
  int ncoil;                          /* independently driven coils (written by compile) */
  double i_nom;                       /* A, nominal coil current (written by compile) */
  double u_nom;                       /* V, voltage holding i_nom, e.g. R i_nom (compile) */
} mgMagnetUnit;

/* The drive of a unit's coils for deriv(), written by its controller. */
typedef struct mgCoilDrive {
  const double* u;        /* (ncoil) V, voltage or voltage fluctuation (type->drive) */
  const double* rate_est; /* (npoint) m/s, the controller's gap-rate estimates, or NULL */
} mgCoilDrive;

/* Small-signal model of one coil about the unit's nominal point (gap S0 at
 * every point, initial states), for model-based controllers (MPC): the
 * coil's points are taken as one half magnet with a common gap s and
 * current I,
 *   F = F0 + F_i dI + F_s ds,
 *   L dI/dt = (U - R I)/(1 + R Ge) - psi_s ds/dt   (Ge: eddy-current conductance). */
typedef struct mgCoilModel {
  double i0;    /* A, nominal current */
  double u0;    /* V, voltage holding it (R i0) */
  double R;     /* Ohm, coil resistance */
  double L;     /* H, incremental inductance dpsi/dI */
  double psi_s; /* Wb/m, dpsi/ds */
  double Ge;    /* A/V, eddy-current conductance referred to the coil (0: none) */
  double F0;    /* N, nominal force of the coil's points (sum) */
  double F_i;   /* N/A, dF/dI */
  double F_s;   /* N/m, dF/ds (< 0 for an attracting magnet) */
} mgCoilModel;

typedef struct mgMagnetType {
  const char* name;       /* model-file name, e.g. "single_pole" */
  const char* doc;        /* one-line description */
  int nparam;
  const mgMagnetParam* param;
  int min_points, max_points; /* allowed number of force points per unit */
  int has_lateral;        /* 1: the model produces lateral forces (fl) */
  int is_lti;             /* 1: force and coil equations are linear time-invariant */
  unsigned drive;         /* MG_DRIVE_*: what the controller must supply */
  const char* controller; /* default controller type (NULL: none) */
  /* Validate the parameters and derive cst, ncoil, i_nom, u_nom; 0 ok, else
   * -1 with msg and the index of the offending parameter in *bad (-1: S0/F0). */
  int (*compile)(mgMagnetUnit* u, int* bad, char* msg, size_t msgsz);
  /* number of internal (coil) states of the unit */
  int (*nstate)(const mgMagnetUnit* u);
  /* names of the internal states (for eigenvector reports); k < nstate */
  const char* (*state_name)(const mgMagnetUnit* u, int k);
  /* nominal initial states */
  void (*init)(const mgMagnetUnit* u, double* z);
  /* forces of the points: fa along the axis, fl along the lateral direction;
   * 0 ok, > 0 recoverable (a gap closed inside a trial step) */
  int (*force)(const mgMagnetUnit* u, double t, const mgMagnetKin* kin, const double* z,
               double* fa, double* fl);
  /* coil currents (ncoil) A for the controller's measurements (NULL: none) */
  void (*current)(const mgMagnetUnit* u, const double* z, double* cur);
  /* derivatives of the internal states given the coil drive; 0, > 0 recoverable */
  int (*deriv)(const mgMagnetUnit* u, double t, const mgMagnetKin* kin, const double* z,
               const mgCoilDrive* drive, double* zdot);
  /* extra unit channels (current, ...) */
  int nchannel;
  const mgMagnetChannel* channel;
  void (*channels)(const mgMagnetUnit* u, double t, const mgMagnetKin* kin, const double* z,
                   double* out);
  /* Optional per-data workspace (scratch and warm starts of an iterative
   * kernel, e.g. the TR08 reluctance network): created with every mgData
   * (mg_data_create), freed with it, and reached by force(), deriv() and
   * channels() as kin[0].work. The model stays immutable and shareable
   * between threads. work_create returns 0 or a negative MG_ERR_*. NULL:
   * none (kin[].work is NULL). */
  int (*work_create)(const mgMagnetUnit* u, void** work);
  void (*work_free)(void* work);
  /* Optional: the forces of the points (npoint, N) at the nominal gap with
   * the initial states, when they differ between points (per-pole models,
   * zero-force sensor points); NULL: F0 at every point. */
  void (*nominal)(const mgMagnetUnit* u, double* fa0);
  /* 1: a point's gap changes the forces of the unit's other points too
   * (magnetically coupled poles) */
  int coupled_points;
  /* Optional: the point whose kinematics coil c's gap sensor measures (a
   * gap measurement unit per coil); NULL: point c if ncoil == npoint, else 0. */
  int (*sensor_point)(const mgMagnetUnit* u, int coil);
  /* Optional: the small-signal model of coil c (not a per-step function: may
   * allocate); 0 ok, negative MG_ERR_* otherwise. */
  int (*coil_model)(const mgMagnetUnit* u, int coil, mgCoilModel* out);
  /* Optional table-valued parameters (at most MG_MAGNET_TABLE_MAX); compile()
   * reports a bad table as *bad = nparam + its index. */
  int ntable;
  const mgMagnetTableParam* table;
} mgMagnetType;

/* The point measured by coil c's gap sensor (type->sensor_point, else the
 * default above). */
int mg_magnet_sensor_point(const mgMagnetUnit* u, int coil);

/* Magnet model by name, or NULL. */
const mgMagnetType* mg_magnet_type_find(const char* name);

/* NULL-terminated list of all magnet model names (for did-you-mean). */
const char* const* mg_magnet_type_names(void);

/* Number of registered models and the k-th one. */
int mg_magnet_type_count(void);
const mgMagnetType* mg_magnet_type_get(int k);

/* Index of a parameter key in a model's list, or -1. */
int mg_magnet_param_index(const mgMagnetType* type, const char* key);

/* Fill a unit from its parameter values and run the type's compile():
 * type, npoint, S0, F0 and param (type->nparam values) are copied in.
 * Returns 0, or -1 with msg and *bad as compile(). */
int mg_magnet_unit_init(mgMagnetUnit* u, const mgMagnetType* type, int npoint, double S0,
                        double F0, const double* param, int* bad, char* msg, size_t msgsz);

/* mg_magnet_unit_init with table parameters: table (type->ntable values, or
 * NULL: none given) is copied in by reference, so its numbers must outlive
 * the unit (mg_compile copies them into the model first). */
int mg_magnet_unit_init_tables(mgMagnetUnit* u, const mgMagnetType* type, int npoint, double S0,
                               double F0, const double* param, const mgMagnetTable* table,
                               int* bad, char* msg, size_t msgsz);

/* Index of a table parameter key in a model's list, or -1. */
int mg_magnet_table_index(const mgMagnetType* type, const char* key);

#ifdef __cplusplus
}
#endif
#endif
