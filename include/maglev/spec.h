/* maglev: the parsed, editable model description (mgSpec).
 *
 * A model file is loaded into an mgSpec (all expressions evaluated, repeats
 * and includes expanded, every element carrying its source location); the
 * spec is compiled into an immutable mgModel (model.h). Programs may also
 * build or edit a spec directly. SI units throughout. */
#ifndef MAGLEV_SPEC_H
#define MAGLEV_SPEC_H

#include <stddef.h>

#include "maglev/control.h"
#include "maglev/longitudinal.h"
#include "maglev/magnet.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MG_NAME_MAX 64        /* element names, including the terminating 0 */
#define MG_TRACK_BODY (-1)    /* body index meaning "the track / guideway" */

/* Source location of an element (file owned by the spec). */
typedef struct mgSrcLoc {
  const char* file;
  int line, col;
} mgSrcLoc;

/* Degrees of freedom of a rigid body relative to the track-following frame. */
typedef enum mgtDof { MG_DOF_X = 0, MG_DOF_Y, MG_DOF_Z, MG_DOF_ROLL, MG_DOF_PITCH, MG_DOF_YAW } mgtDof;

/* Rotation kinematics of a root body: small angles (linear point maps, the
 * rotational velocities are the angle rates) or exact (seed 001 eqs 2,
 * 14-19: roll-pitch-yaw matrix, Euler's equations with the gyroscopic terms;
 * the rotational velocity states are the body-axis rates omega_x, y, z). */
typedef enum mgtRotations { MG_ROT_SMALL = 0, MG_ROT_EXACT = 1 } mgtRotations;

typedef struct mgSpecBody {
  char name[MG_NAME_MAX];
  double mass;            /* kg */
  double inertia[3];      /* kg m^2, principal moments about the CG (x, y, z) */
  double pos[3];          /* m, CG in the vehicle frame at the nominal state */
  unsigned char free[6];  /* 1 = DOF free: x y z roll pitch yaw */
  double q0[6];           /* m, rad: initial offset from the nominal state */
  double v0[6];           /* m/s, rad/s: initial velocity (exact: body rates) */
  int rotations;          /* mgtRotations */
  int vehicle;            /* index into mgSpec.vehicle */
  int group;              /* top-level include instance (a car of a train), -1: main file */
  mgSrcLoc loc;
} mgSpecBody;

typedef enum mgtConnType { MG_CONN_SPRING_DAMPER = 0, MG_CONN_RIGID = 1 } mgtConnType;

/* A linear spring-damper between a point of body1 and a point of body2, or a
 * rigid attachment of body2 to body1. With d = u2(p2) - u1(p1) (displacement of
 * the body2 point relative to the body1 point, vehicle axes) the force on
 * body2 is F = f0 - k.d - c.d' (per axis), and -F acts on body1; likewise the
 * moment from the relative rotation. body1 may be MG_TRACK_BODY. */
typedef struct mgSpecConnection {
  char name[MG_NAME_MAX];
  int type;               /* mgtConnType */
  int body1, body2;       /* body indices (body1 may be MG_TRACK_BODY) */
  double p1[3], p2[3];    /* m, attachment points in the body frames (from CG) */
  double k[3], c[3];      /* N/m, N s/m per translational axis */
  double kr[3], cr[3];    /* N m/rad, N m s/rad per rotational axis */
  double f0[3];           /* N, preload on body2 at zero deflection */
  mgSrcLoc loc;
} mgSpecConnection;

/* How a magnet's gap is measured: axis: the projection of the relative
 * displacement on the nominal axis, the force along the axis; vector: seed
 * 001 eqs (1), (7), (8): the length of the lateral-vertical part of the
 * vector from the magnet point to the displaced rail point (S0 along the
 * axis at the nominal state), the force along that vector. */
typedef enum mgtGapModel { MG_GAP_AXIS = 0, MG_GAP_VECTOR = 1 } mgtGapModel;

typedef enum mgtRail { MG_RAIL_AUTO = 0, MG_RAIL_LEFT = 1, MG_RAIL_RIGHT = 2 } mgtRail;

/* A magnet unit: one magnet model instance acting at one or more force points
 * of a body (points of one unit share the unit's internal states, e.g. two
 * adjacent magnets sharing one current and controller), with its controller. */
typedef struct mgSpecMagnet {
  char name[MG_NAME_MAX];
  const struct mgMagnetType* type; /* magnet model (magnet.h) */
  int enabled;            /* 0: the magnet produces no force */
  int body;               /* body index */
  int npoint;             /* number of force points (>= 1) */
  double* point;          /* (npoint x 3) m, force points in the body frame */
  char (*point_name)[MG_NAME_MAX]; /* (npoint) channel names of the points */
  double axis[3];         /* unit force direction on the body (gap closes along it) */
  double lateral[3];      /* unit lateral direction (U-shaped magnets) */
  double S0;              /* m, nominal gap */
  double F0;              /* N, nominal force per point */
  double length;          /* m, magnet length for distributed loads (0: point) */
  double lateral_shift;   /* m, staggered lateral offset of the magnet */
  double cant;            /* rad, cant angle about the vehicle x axis (already applied to axis/lateral) */
  int line;               /* guideway line index */
  int rail;    /* mgtRail: which rail's irregularity the magnet sees */
  int gap_model;          /* mgtGapModel */
  int accel;              /* mgtAccelModel for acceleration feedback */
  double sensor_mass;     /* kg, accelerometer proof mass */
  double sensor_freq;     /* Hz, accelerometer natural frequency */
  double sensor_zeta;     /* accelerometer damping ratio */
  int compensate_curve;   /* 1: v^2 kappa removed from the lateral acceleration feedback (seed 004 Fig. 29.45) */
  int compensate_gravity; /* 1: the gravity component of the sensor's roll removed (seed 004 Fig. 29.45) */
  double param[MG_MAGNET_PARAM_MAX]; /* model parameters, order of type->param */
  int table_n[MG_MAGNET_TABLE_MAX];  /* rows of each table parameter, order of type->table (0: not given) */
  double* table[MG_MAGNET_TABLE_MAX]; /* (table_n x type->table[t].ncol) row-major, owned; NULL: not given */
  const struct mgControllerType* ctrl; /* its controller (control.h), NULL: none */
  double ctrl_param[MG_CTRL_PARAM_MAX]; /* controller parameters, order of ctrl->param */
  mgSrcLoc loc;
  mgSrcLoc param_loc[MG_MAGNET_PARAM_MAX];
  mgSrcLoc table_loc[MG_MAGNET_TABLE_MAX];
  mgSrcLoc ctrl_loc;                    /* the controller key, or the magnet */
  mgSrcLoc ctrl_param_loc[MG_CTRL_PARAM_MAX];
} mgSpecMagnet;

/* Unilateral points-plane contact with the track (skids, bumpstops). The plane
 * has unit normal n (pointing to the free side) and lies `gap` below each point
 * at the nominal state: penetration = -gap - n.u(p). */
typedef struct mgSpecContact {
  char name[MG_NAME_MAX];
  int body;
  int npoint;
  double* point;          /* (npoint x 3) m, contact points in the body frame */
  double normal[3];       /* unit plane normal (vehicle axes) */
  double gap;             /* m, clearance at the nominal state */
  double k, c;            /* N/m, N s/m normal stiffness and damping per point */
  double mu;              /* Coulomb friction coefficient */
  double v_slip;          /* m/s, friction regularisation velocity */
  int enabled;
  mgSrcLoc loc;
} mgSpecContact;

/* Time shapes of a disturbance load (seed 001 §2.1.3: cross-wind gusts). */
typedef enum mgtDistShape {
  MG_DIST_COSINE = 0, /* (1 - cos(2 pi (t - t0)/T))/2 for t0 <= t <= t0 + T, else 0 */
  MG_DIST_STEP = 1,   /* 0 before t0, then a linear rise over T (T = 0: a jump) to 1 */
  MG_DIST_TABLE = 2   /* a table g(t), linear between its points, held outside */
} mgtDistShape;

/* An external load on a body's CG (seed 001 eqs 12, 16: the cross-wind side
 * force F_w and yaw moment M_w): force(t) = g(t) force, moment(t) = g(t)
 * moment, g the shape. The force is in vehicle axes; the moment acts on the
 * rotational coordinates (carbody axes of an exact body, as eq. 16). */
typedef struct mgSpecDisturbance {
  char name[MG_NAME_MAX];
  int body;               /* body index */
  int shape;              /* mgtDistShape */
  double t0;              /* s, start */
  double T;               /* s, gust length (cosine) or rise time (step) */
  double force[3];        /* N, peak force (vehicle axes) */
  double moment[3];       /* N m, peak moment (roll, pitch, yaw) */
  int ntab;               /* table points (MG_DIST_TABLE) */
  double* tab_t;          /* (ntab) s, increasing */
  double* tab_g;          /* (ntab) factor */
  mgSrcLoc loc;
} mgSpecDisturbance;

/* A comfort point: a named point fixed to a body whose accelerations are
 * output channels (NAME.ax, .ay, .az) and whose ride-comfort indices
 * (comfort.h) are evaluated per run (docs/comfort.md, "Comfort points"). */
typedef struct mgSpecComfort {
  char name[MG_NAME_MAX];
  int body;
  double point[3];        /* m, the point in the body frame from its CG */
  mgSrcLoc loc;
} mgSpecComfort;

/* zero, constant, profile: prescribed chainage (seed 004 §29.8.5); free: the
 * chainage and the speed are states driven by forces (longitudinal.h) */
typedef enum mgtSpeedMode {
  MG_SPEED_ZERO = 0,
  MG_SPEED_CONSTANT = 1,
  MG_SPEED_PROFILE = 2,
  MG_SPEED_FREE = 3
} mgtSpeedMode;

/* A vehicle: a group of bodies moving together along one guideway line. */
typedef struct mgSpecVehicle {
  char name[MG_NAME_MAX];
  int line;               /* guideway line index */
  int direction;          /* +1 along the chainage, -1 against it */
  int speed_mode;         /* mgtSpeedMode */
  double speed;           /* m/s, for MG_SPEED_CONSTANT; the initial speed for MG_SPEED_FREE */
  int nprofile;           /* speed profile points (MG_SPEED_PROFILE) */
  double* profile_t;      /* (nprofile) s */
  double* profile_v;      /* (nprofile) m/s */
  double x0;              /* m, chainage of the vehicle frame origin at t = 0 */
  mgSrcLoc loc;
} mgSpecVehicle;

/* rigid: no structure; flexible: track.structure is set */
typedef enum mgtTrackType { MG_TRACK_RIGID = 0, MG_TRACK_FLEXIBLE = 1 } mgtTrackType;

struct mgIrrRailSpec;
struct mgStructSpec;
struct mgGeomSpec;

typedef struct mgSpecLine {
  char name[MG_NAME_MAX];
  double y, z;            /* m, lateral and vertical offset of the line */
  struct mgIrrRailSpec* irr; /* irregularities of the line's four levels, NULL: smooth */
  mgSrcLoc loc;
} mgSpecLine;

typedef struct mgSpecTrack {
  int type;               /* mgtTrackType */
  int nline;
  mgSpecLine* line;       /* (nline), at least one */
  struct mgStructSpec* structure;     /* flexible guideway (structure.h), NULL: rigid */
  double structure_origin;            /* m, track chainage of the structure's s = 0 */
  double newmark_gamma, newmark_beta; /* Newmark parameters (partitioned coupling) */
  int newmark_allow_unstable;
  struct mgGeomSpec* geometry;        /* designed alignment, a description (track_geometry.h, owned;
                                         compiled with the model), NULL: straight level */
  int geometry_at_magnets;            /* 1: the alignment at every magnet point enters its gap
                                         (versine, twist; docs/longitudinal.md), 0: at the CGs */
  mgSrcLoc loc;
  mgSrcLoc structure_loc;
  mgSrcLoc geometry_loc;
} mgSpecTrack;

/* CVODE BDF / Adams, or the fixed-step classical Runge-Kutta stepper (ARKODE
 * ERKStep, step solver.dt; monolithic coupling or rigid guideway) */
/* bdf, adams: CVODE; rk4, rk2, rk3: fixed-step explicit Runge-Kutta
 * (stepper_erk.c); erk: adaptive ARKODE ERKStep; exp: exponential Runge-Kutta */
typedef enum mgtMethod {
  MG_METHOD_BDF = 0,   /* CVODE, backward differentiation formulas */
  MG_METHOD_ADAMS = 1, /* CVODE, Adams-Moulton */
  MG_METHOD_RK4 = 2,   /* ARKODE, classical RK4 at the fixed step dt */
  MG_METHOD_ERK = 3,   /* ARKODE, adaptive explicit Runge-Kutta (erk_order) */
  MG_METHOD_AUTO = 4,  /* chosen from the model (docs/model-format.md, solver) */
  MG_METHOD_EXP = 5,   /* exponential Runge-Kutta: exact linear structure block, step doubling */
  MG_METHOD_RK2 = 6,   /* fixed-step explicit Runge-Kutta, order 2 (Heun) at dt */
  MG_METHOD_RK3 = 7    /* fixed-step explicit Runge-Kutta, order 3 at dt */
} mgtMethod;
typedef enum mgtCoupling { MG_COUPLING_MONOLITHIC = 0, MG_COUPLING_PARTITIONED = 1 } mgtCoupling;
typedef enum mgtVehicleIntegrator { MG_VEHINT_CVODE = 0, MG_VEHINT_PIM = 1 } mgtVehicleIntegrator;
typedef enum mgtRelax { MG_RELAX_NONE = 0, MG_RELAX_FIXED = 1, MG_RELAX_AITKEN = 2 } mgtRelax;
typedef enum mgtLinSol { MG_LINSOL_DENSE = 0, MG_LINSOL_BAND = 1 } mgtLinSol;

typedef struct mgSpecSolver {
  int method;             /* mgtMethod */
  int erk_order;          /* MG_METHOD_ERK: 5, 6 or 8 (0: 8 if rtol <= 1e-7, else 5) */
  int linsol;             /* mgtLinSol */
  double rtol, atol;      /* relative and absolute tolerances */
  double max_step;        /* s, 0 = unlimited */
  double init_step;       /* s, 0 = solver's choice */
  long max_steps;         /* internal steps per output interval */
  /* vehicle-guideway coupling (flexible structures) */
  int coupling;           /* mgtCoupling */
  int vehicle_integrator; /* mgtVehicleIntegrator (partitioned) */
  double dt;              /* s, time step of the partitioned solution */
  double coupling_tol;    /* m, guideway displacement change that ends the iteration */
  int coupling_maxit;     /* iterations per step */
  int relaxation;         /* mgtRelax */
  double omega;           /* fixed relaxation factor / Aitken start */
  int coupling_warn;      /* 1: continue with a counted warning when not converged */
  mgSrcLoc loc;
} mgSpecSolver;

typedef struct mgSpecScenario {
  double duration;        /* s */
  double rate;            /* Hz, output sample rate */
  double gravity;         /* m/s^2 */
  double stop_kinetic;    /* J; > 0: stop when kinetic energy falls below it */
  double stop_min_time;   /* s, earliest time of the kinetic-energy stop */
  int stop_on_touchdown;  /* 1: a contact point touching down ends the run */
  int nchannel;           /* output channel patterns (glob); 0 = all */
  char** channel;         /* (nchannel) */
  mgSrcLoc* channel_loc;  /* (nchannel) where each pattern is written */
  unsigned format;        /* output file formats (MG_FORMAT_* of recorder.h), 0: CSV */
  double comfort_settle;  /* s, initial time not evaluated by the comfort indices (0) */
  double comfort_window;  /* s, moving window of the unweighted peak and r.m.s. (1) */
  int start_equilibrium;  /* 1: start every vehicle in its static equilibrium on the track
                             under it at t0 (irregularities, guideway deflection) */
  double settle_time;     /* s, run from t0 - settle_time (vehicles that far behind), record from t0 (0) */
  mgSrcLoc loc;
} mgSpecScenario;

/* A propulsion unit of a free vehicle (longitudinal.h): its type, the
 * magnet units whose mean coil current is the excitation current I_e and
 * over whose force points the thrust is spread (none: at the CG of `body`),
 * and its speed controller. */
typedef struct mgSpecPropulsion {
  char name[MG_NAME_MAX];
  const struct mgPropulsionType* type;
  int body;               /* body carrying the thrust when nmag = 0 (else the magnets' body) */
  int nmag;
  int* mag;               /* (nmag) magnet unit indices (owned) */
  double param[MG_PROP_PARAM_MAX];        /* order of type->param */
  double target_offset;   /* m, the control centre's target is read this far ahead of the
                             vehicle origin (the train's head for a trailing section) */
  const struct mgSpeedControllerType* ctrl;
  double ctrl_param[MG_SPEED_PARAM_MAX];  /* order of ctrl->param */
  mgSrcLoc loc;
  mgSrcLoc ctrl_loc;
  mgSrcLoc param_loc[MG_PROP_PARAM_MAX];
  mgSrcLoc ctrl_param_loc[MG_SPEED_PARAM_MAX];
} mgSpecPropulsion;

/* Running resistance of a body of a free vehicle: the Davis law
 * F = A tanh(V / v_static) + B V + C V |V| at its CG, and the eddy-current
 * drag of magnets, eddy_ratio |F_magnet| 2 (V/v_e) / (1 + (V/v_e)^2) at each
 * of their force points. */
typedef struct mgSpecResistance {
  char name[MG_NAME_MAX];
  int body;
  double A;               /* N */
  double B;               /* N s/m */
  double C;               /* N s^2/m^2 (aerodynamic: rho c_d A_f / 2) */
  double v_static;        /* m/s, > 0 */
  int nmag;
  int* mag;               /* (nmag) magnet unit indices (owned) */
  double eddy_ratio;      /* peak eddy drag / magnet force */
  double eddy_speed;      /* m/s, v_e, > 0 */
  mgSrcLoc loc;
} mgSpecResistance;

/* The command-and-control centre (seed 002 §2): a speed limit per guideway
 * segment, platform marks to stop at, the braking rate of the targets. */
typedef struct mgSpecControlCentre {
  int nseg;
  double* seg;            /* (nseg x 3): from, to (m, chainage), v_max (m/s) (owned) */
  int nstop;
  double* stop;           /* (nstop) m, platform marks (owned) */
  double decel;           /* m/s^2, b of the braking curves */
  double capture;         /* m, a mark this far behind the vehicle still holds it */
  double approach;        /* m/s, v_c of the stopping curves sqrt(2 b d + v_c^2) - v_c */
  mgSrcLoc loc;
} mgSpecControlCentre;

/* The whole description (a pointer member added here needs its line in
 * mg_spec_copy, src/parse/spec_copy.c, and in mg_spec_free). */
typedef struct mgSpec {
  char* file;             /* the model file */
  int nparam;
  char** param_name;      /* (nparam) evaluated parameters, definition order */
  double* param_value;    /* (nparam) */
  int nbody;
  mgSpecBody* body;
  int nconn;
  mgSpecConnection* conn;
  int nmag;
  mgSpecMagnet* mag;
  int ncontact;
  mgSpecContact* contact;
  int ncomfort;
  mgSpecComfort* comfort; /* (ncomfort) comfort points */
  int ngroup;             /* top-level include instances (cars) */
  char (*group_name)[MG_NAME_MAX]; /* (ngroup) their prefixes without the final '.' */
  int nvehicle;
  mgSpecVehicle* vehicle; /* at least one */
  int nprop;
  mgSpecPropulsion* prop; /* propulsion units (free vehicles) */
  int nres;
  mgSpecResistance* res;  /* running resistances (free vehicles) */
  int ndist;
  mgSpecDisturbance* dist; /* disturbance loads (cross-wind gusts) */
  mgSpecControlCentre ccc; /* the control centre (nseg = nstop = 0: none) */
  mgSpecTrack track;
  mgSpecScenario scenario;
  mgSpecSolver solver;
  void* arena;            /* internal storage owned by the spec */
} mgSpec;

/* Load a model file. `set` holds nset overrides "name=value" (value may be an
 * expression of the parameters of the file that defines the name) applied to
 * the parameters sections: `name` sets a parameter of the main file, or, if
 * the main file has none of that name, that parameter of every included file
 * that has it; `PREFIX.name` sets the parameter of one include instance
 * (its prefix without the final '.', e.g. left.car1.kv); see
 * docs/model-format.md, "parameters". Returns NULL on failure with
 * `file:line:column: key: message` in err. The spec records, for every value
 * computed from parameters, how to compute it again (mg_spec_set). */
mgSpec* mg_spec_load(const char* path, int nset, const char* const* set, char* err,
                     size_t errsz);

/* Deep copy of a spec: every array, the structure, irregularity and
 * geometry descriptions, the file names of the source locations and the
 * parameter bindings of mg_spec_set, so that a program can load a model
 * once, copy it, edit values (by hand or with mg_spec_set) and compile each
 * copy (mg_compile keeps nothing of its spec). Returns NULL with a message
 * in err when out of memory. */
mgSpec* mg_spec_copy(const mgSpec* spec, char* err, size_t errsz);

/* Change the value of a model-file parameter of a loaded spec (or a copy)
 * without reading the file again: `name` is resolved as a --set name of
 * mg_spec_load (so it may set the parameter in every include instance),
 * and every value of the spec that depends on it, directly or through
 * other parameters, is computed again from its expression (also inside the
 * structure, irregularity and geometry descriptions), with the loader's
 * checks (positive values, the magnet's and controller's compile()). The
 * result equals, bit for bit, a fresh mg_spec_load with `--set
 * name=value`. Returns MG_OK; MG_ERR_INPUT with a message in err for an
 * unknown name, for a value the loader would refuse (its `file:line:col:
 * key: message`), and for a parameter that shapes the spec (a repeat count,
 * an integer, a name substitution, a boolean, a direction, a speed-profile
 * time: the message names that use, and the caller loads the file again
 * with --set); MG_ERR_MEMORY. On error the spec is unchanged. A value the
 * program edited by hand that depends on the parameter is overwritten; a
 * spec whose element arrays were resized refuses. Not thread-safe for one
 * spec (copies are independent). */
int mg_spec_set(mgSpec* spec, const char* name, double value, char* err, size_t errsz);

/* As mg_spec_set with "name=expression": the parameter's definition is
 * replaced by the expression, evaluated with the parameters of the file
 * that defines it (as --set "name=expression"). */
int mg_spec_set_expr(mgSpec* spec, const char* assignment, char* err, size_t errsz);

/* How `name` addresses the parameters of a loaded spec (as mg_spec_set):
 * the number of parameter instances it sets (0: unknown, with the message
 * mg_spec_set would give in err), and in *structural (may be NULL) 1 when
 * mg_spec_set would refuse it because it shapes the spec. */
int mg_spec_param_find(const mgSpec* spec, const char* name, int* structural, char* err,
                       size_t errsz);

/* Free a spec (NULL allowed). */
void mg_spec_free(mgSpec* spec);

/* Index of a body by name, or -1. */
int mg_spec_body_find(const mgSpec* spec, const char* name);

#ifdef __cplusplus
}
#endif
#endif
