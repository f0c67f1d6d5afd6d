/* maglev: the compiled, immutable model (mgModel).
 *
 * Three tiers (docs/architecture.md): a parsed, editable description (mgSpec,
 * spec.h) -> mg_compile() -> an mgModel that stands alone (it keeps no
 * pointer to the spec; every element's constants are copied into the flat
 * arrays below, laid out in one buffer) -> mg_data_create() -> mgData (data.h)
 * with the state and everything computed from it. One model serves any
 * number of data objects (threads, sweeps).
 *
 * Formulation (the railway-dynamics formulation of UM and seed 000): every
 * body has small displacements and rotations u = (x, y, z, roll, pitch, yaw)
 * of its CG relative to a frame that follows the track with the vehicle.
 * Independent ("root") bodies own generalised coordinates for their free DOFs;
 * rigidly attached bodies move with their root: u_b = T_b u_root. The
 * equations of motion are M q'' = Q(q, q', z, t) with a constant mass matrix
 * M = sum_b G_b^T diag(m, m, m, Ix, Iy, Iz) G_b, factorised once per root.
 * State vector x = [q (ndof), q' (ndof), per magnet unit: magnet states then
 * controller states, sensor states (2 per sensor), structure (monolithic:
 * displacements nsd, velocities nsd), longitudinal (from lon_x: per free
 * vehicle its chainage and speed, per propulsion unit its speed controller's
 * states and 5 energies, per resistance its dissipated energy)]. */
#ifndef MAGLEV_MODEL_H
#define MAGLEV_MODEL_H

#include <stddef.h>

#include "maglev/control.h"
#include "maglev/longitudinal.h"
#include "maglev/magnet.h"
#include "maglev/spec.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MG_CHAN_NAME_MAX 96
#define MG_PATTERN_MAX 192  /* output channel pattern length */
#define MG_PATH_MAX 1024    /* model file name kept for messages */

typedef char mgName[MG_NAME_MAX];
typedef char mgChanName[MG_CHAN_NAME_MAX];
typedef char mgPattern[MG_PATTERN_MAX];

/* Map from the 6 coordinates of a root body to a point of one of its bodies. */
typedef struct mgPointMap {
  int dof[6];             /* generalised coordinate index of each root coordinate, -1 fixed */
  double P[18];           /* (3 x 6) row-major: point displacement = P . u_root */
  double R[18];           /* (3 x 6) row-major: body rotation = R . u_root */
  int nfree;              /* number of free root coordinates (dof[j] >= 0) */
  int free[6];            /* (nfree) their indices j, ascending: the columns the kernels visit */
} mgPointMap;

/* Kinds of output channels. */
typedef enum mgtChanKind {
  MG_CH_VEH0_S = 0,   /* chainage of vehicle 0 ("vehicle.s") */
  MG_CH_VEH_V,        /* vehicle 0 speed */
  MG_CH_KINETIC,      /* kinetic energy of the vehicles */
  MG_CH_BODY_U,       /* body displacement component (index: body*6 + axis) */
  MG_CH_BODY_V,       /* body velocity component */
  MG_CH_BODY_A,       /* body acceleration component */
  MG_CH_MAG_GAP,      /* magnet point gap (index: point) */
  MG_CH_MAG_GAPDOT,
  MG_CH_MAG_FORCE,    /* axial force */
  MG_CH_MAG_LATFORCE, /* lateral force */
  MG_CH_MAG_ACCEL,    /* measured acceleration used by the controller */
  MG_CH_MAG_UNIT,     /* magnet or controller unit channel (index: offset in mgData.unit_chan) */
  MG_CH_CONTACT_N,    /* contact normal force (index: contact point) */
  MG_CH_CONN_F,       /* connection force component on body2 (index: conn*3 + axis) */
  MG_CH_CONN_D,       /* connection deflection component (index: conn*3 + axis) */
  MG_CH_MAG_IRR,      /* irregularity at a magnet point along its axis */
  MG_CH_MAG_DIRR,     /* its slope */
  MG_CH_MAG_BEAM,     /* structure displacement at a magnet point along its axis */
  MG_CH_ST_OUT,       /* structure output point (index: out*6 + component) */
  MG_CH_VEH_S,        /* chainage of vehicle `index` */
  MG_CH_TRACK_FRAME,  /* track-frame (TSC) body quantity (index: body * MG_TF_NKIND + kind) */
  MG_CH_ST_UNDER,     /* modal spans: span carrying vehicle 0 (index 0: number, 1..3: midspan z, vz, az) */
  MG_CH_LON,          /* free vehicle quantity (index: vehicle * MG_LON_NOUT + mgtLonOut) */
  MG_CH_PROP,         /* propulsion unit quantity (index: unit * MG_PROP_NOUT + mgtPropOut) */
  MG_CH_RES,          /* resistance quantity (index: resistance * 2 + 0 force, 1 power) */
  MG_CH_LON_STATE,    /* a longitudinal state (index: state - lon_x) */
  MG_CH_COMFORT_A,    /* acceleration of a comfort point (index: point*3 + axis) */
} mgtChanKind;

/* Kinds of track-frame body channels (mgChannel.index = body * MG_TF_NKIND + kind). */
typedef enum mgtTrackFrameChan {
  MG_TF_AY_UNCOMP = 0, /* m/s^2, lateral specific force in the track plane (felt by a passenger) */
  MG_TF_AY_COMP,       /* m/s^2, lateral acceleration relative to the TSC */
  MG_TF_AZ_UNCOMP,     /* m/s^2, normal specific force minus g (0 at rest on level track) */
  MG_TF_NKIND
} mgtTrackFrameChan;

/* One output channel. */
typedef struct mgChannel {
  char name[MG_CHAN_NAME_MAX]; /* e.g. "frame.z" */
  const char* unit;            /* e.g. "m" (static string) */
  int kind;                    /* mgtChanKind */
  int index;
} mgChannel;

/* Options of a model: the scenario, solver and track sections of its file. */
typedef struct mgModelOptions {
  double duration;        /* s */
  double rate;            /* Hz, output sample rate */
  double gravity;         /* m/s^2 */
  double stop_kinetic;    /* J; > 0: stop when the kinetic energy falls below it */
  double stop_min_time;   /* s, earliest time of that stop */
  int stop_on_touchdown;  /* 1: a contact point touching down ends the run (contact_touchdown) */
  unsigned format;        /* output file formats (MG_FORMAT_* of recorder.h), 0: CSV */
  double comfort_settle;  /* s, initial time the comfort indices skip */
  double comfort_window;  /* s, moving window of the unweighted peak and r.m.s. */
  int start_equilibrium;  /* 1: start in the static equilibrium on the track at t0 */
  double settle_time;     /* s, unrecorded run before t0 (mg_sim_settle_time) */
  mgSpecSolver solver;    /* the solver section (its loc is cleared) */
  double structure_origin;            /* m, track chainage of the structure's s = 0 */
  double newmark_gamma, newmark_beta; /* <= 0: defaults (newmark.h) */
  int newmark_allow_unstable;
  int geometry_at_magnets;            /* 1: the alignment at every magnet point enters its gap */
  double ccc_decel;                   /* m/s^2, braking rate of the control centre's targets */
  double ccc_capture;                 /* m, a platform mark this far behind still holds a vehicle */
  double ccc_vc;                      /* m/s, approach speed of the stopping curves */
} mgModelOptions;

/* Sizes of a model (counts of the arrays below). */
typedef struct mgModelSizes {
  int nbody, ndof, nx;    /* bodies, generalised coordinates, states */
  int nblock;             /* root bodies with free coordinates (blocks of M) */
  int nconn;              /* connections */
  int ncontact, ncpt;     /* contacts, contact points */
  int ncomfort;           /* comfort points */
  int nmag, nmagpt;       /* magnet units, magnet force points */
  int ncoil;              /* coils of all magnet units */
  int nunitch;            /* magnet and controller unit channels */
  int ndisc;              /* discrete memory of the sampled controllers */
  int nprev;              /* guideway preview values of the sampled controllers (all points) */
  int nsensor;            /* mass-spring accelerometers */
  int nvehicle, nprofile; /* vehicles, speed-profile points of all vehicles */
  int nline;              /* guideway lines */
  int ngroup;             /* top-level include instances (cars) */
  int nparam;             /* model-file parameters */
  int npattern;           /* output channel patterns (0: all channels) */
  int nsd;                /* structure unknowns (0: rigid guideway) */
  int nstband;            /* doubles of the structure mass factor (monolithic), 0 */
  int nroot;              /* event functions (gap range per enabled magnet point) */
  int nlon;               /* free vehicles (longitudinal.h) */
  int nlonx;              /* longitudinal states (the last of x, from lon_x) */
  int nprop, nprpt, nexc; /* propulsion units, their thrust points, their excitation magnets */
  int nres, nrespt;       /* resistances, their eddy-current points */
  int ndist, ndtab;       /* disturbance loads, their table points */
  int nseg, nstop;        /* control centre: speed-limit segments, platform marks */
  int ntab;               /* doubles of the magnets' table parameters */
} mgModelSizes;

/* The array fields of mgModel: X(type, name, count, doc). One buffer holds
 * them all (mg_compile lays it out from this list, mg_model_free frees it). */
#define MG_MODEL_FIELDS(X)                                                                        \
  /* bodies */                                                                                    \
  X(mgName, body_name, z.nbody, "body names")                                                     \
  X(double, body_mass, z.nbody, "kg")                                                             \
  X(double, body_inertia, 3 * z.nbody, "(nbody x 3) kg m^2, principal moments about the CG")      \
  X(double, body_pos, 3 * z.nbody, "(nbody x 3) m, CG in the vehicle frame at the nominal state") \
  X(int, body_vehicle, z.nbody, "vehicle of each body")                                           \
  X(int, body_group, z.nbody, "include instance of each body, -1 main file")                      \
  X(int, body_root, z.nbody, "root body of each body, -1 fixed to the track")                     \
  X(int, body_exact, z.nbody, "1: exact rotations (seed 001 eqs 2, 14-19), mgtRotations")          \
  X(int, root_dof, 6 * z.nbody, "(nbody x 6) coordinate of each root DOF, -1 not free")           \
  X(double, body_T, 36 * z.nbody, "(nbody x 36) row-major 6x6: u_body = T u_root")                \
  X(mgPointMap, body_cg, z.nbody, "map of each body's CG")                                        \
  /* coordinates, mass, initial state */                                                          \
  X(int, dof_body, z.ndof, "root body of each coordinate")                                        \
  X(int, dof_axis, z.ndof, "axis 0..5 of each coordinate")                                        \
  X(double, mass, z.ndof* z.ndof, "(ndof x ndof) column-major generalised mass matrix")           \
  X(int, block_n, z.nblock, "coordinates of each block of M (<= 6)")                              \
  X(int, block_q0, z.nblock, "first coordinate of each block")                                    \
  X(double, block_chol, 36 * z.nblock, "(nblock x 36) Cholesky factor 'L' of each block")         \
  X(double, x0, z.nx, "initial state")                                                            \
  X(mgChanName, state_name, z.nx, "state names")                                                  \
  /* connections (spring-dampers and rigid attachments) */                                        \
  X(mgName, conn_name, z.nconn, "connection names")                                               \
  X(int, conn_type, z.nconn, "mgtConnType")                                                       \
  X(int, conn_body, 2 * z.nconn, "(nconn x 2) body1, body2 (MG_TRACK_BODY: the track)")           \
  X(double, conn_k, 3 * z.nconn, "(nconn x 3) N/m")                                               \
  X(double, conn_c, 3 * z.nconn, "(nconn x 3) N s/m")                                             \
  X(double, conn_kr, 3 * z.nconn, "(nconn x 3) N m/rad")                                          \
  X(double, conn_cr, 3 * z.nconn, "(nconn x 3) N m s/rad")                                        \
  X(double, conn_f0, 3 * z.nconn, "(nconn x 3) N, preload on body2")                              \
  X(mgPointMap, conn_map, 2 * z.nconn, "(nconn x 2) maps of the two attachment points")           \
  /* contacts */                                                                                  \
  X(mgName, contact_name, z.ncontact, "contact names")                                            \
  X(int, contact_body, z.ncontact, "body of each contact")                                        \
  X(int, contact_enabled, z.ncontact, "0: no force")                                              \
  X(double, contact_normal, 3 * z.ncontact, "(ncontact x 3) unit plane normal")                   \
  X(double, contact_gap, z.ncontact, "m, clearance at the nominal state")                         \
  X(double, contact_k, z.ncontact, "N/m, normal stiffness per point")                             \
  X(double, contact_c, z.ncontact, "N s/m, normal damping per point")                             \
  X(double, contact_mu, z.ncontact, "Coulomb friction coefficient")                               \
  X(double, contact_vslip, z.ncontact, "m/s, friction regularisation velocity")                   \
  /* disturbance loads (seed 001 §2.1.3: cross-wind gusts) */                                    \
  X(mgName, dist_name, z.ndist, "disturbance names")                                              \
  X(int, dist_body, z.ndist, "body of each disturbance")                                          \
  X(int, dist_shape, z.ndist, "mgtDistShape")                                                     \
  X(double, dist_t0, z.ndist, "s, start")                                                         \
  X(double, dist_T, z.ndist, "s, gust length (cosine) or rise time (step)")                       \
  X(double, dist_force, 3 * z.ndist, "(ndist x 3) N, peak force at the CG (vehicle axes)")        \
  X(double, dist_moment, 3 * z.ndist, "(ndist x 3) N m, peak moment (rotational coordinates)")    \
  X(int, dist_tab0, z.ndist, "first table point of each disturbance")                             \
  X(int, dist_ntab, z.ndist, "table points of each disturbance")                                  \
  X(double, dtab_t, z.ndtab, "s, table times")                                                    \
  X(double, dtab_g, z.ndtab, "table factors")                                                     \
  X(int, cpt_contact, z.ncpt, "contact of each contact point")                                    \
  X(mgPointMap, cpt_map, z.ncpt, "map of each contact point")                                     \
  /* comfort points */                                                                            \
  X(mgName, cft_name, z.ncomfort, "comfort point names")                                          \
  X(int, cft_body, z.ncomfort, "body of each comfort point")                                      \
  X(double, cft_point, 3 * z.ncomfort, "(ncomfort x 3) m, point in its body frame from the CG")   \
  /* magnet units */                                                                              \
  X(mgName, mag_name, z.nmag, "magnet unit names")                                                \
  X(mgMagnetUnit, mag_unit, z.nmag, "compiled magnet model of each unit")                         \
  X(mgControllerUnit, mag_ctrl, z.nmag, "compiled controller of each unit")                       \
  X(double, mag_tab, z.ntab, "table parameters of the units, one after the other (their table[].v)") \
  X(int, mag_enabled, z.nmag, "0: no force")                                                      \
  X(int, mag_body, z.nmag, "body of each unit")                                                   \
  X(int, mag_line, z.nmag, "guideway line of each unit")                                          \
  X(int, mag_accel, z.nmag, "mgtAccelModel of the unit's accelerometers")                         \
  X(double, mag_axis, 3 * z.nmag, "(nmag x 3) unit force direction (gap closes along it)")        \
  X(double, mag_lateral, 3 * z.nmag, "(nmag x 3) unit lateral direction")                         \
  X(double, mag_length, z.nmag, "m, magnet length for distributed loads (0: point)")              \
  X(double, mag_lateral_shift, z.nmag, "m, staggered lateral offset")                             \
  X(int, mag_gap_model, z.nmag, "mgtGapModel: axis projection or gap vector (seed 001 eq. 7)")    \
  X(double, mag_sensor_freq, z.nmag, "Hz, accelerometer natural frequency")                       \
  X(double, mag_sensor_zeta, z.nmag, "accelerometer damping ratio")                               \
  X(int, mag_comp_curve, z.nmag, "1: v^2 kappa removed from the lateral acceleration feedback")   \
  X(int, mag_comp_gravity, z.nmag, "1: gravity component of the sensor's roll removed")           \
  X(int, mag_pt0, z.nmag, "first point of each unit")                                             \
  X(int, mag_z, z.nmag, "offset of the unit's magnet states in x")                                \
  X(int, mag_nz, z.nmag, "magnet states of the unit")                                             \
  X(int, mag_zc, z.nmag, "offset of the unit's controller states in x (follow the magnet's)")     \
  X(int, mag_nzc, z.nmag, "controller states of the unit")                                        \
  X(int, mag_coil0, z.nmag, "first coil of the unit (mgData coil arrays)")                        \
  X(int, mag_ch0, z.nmag, "offset of the unit's channels in mgData.unit_chan")                    \
  X(int, mag_disc0, z.nmag, "offset of the unit's discrete memory in mgData.disc")                 \
  X(int, mag_ndisc, z.nmag, "discrete memory of the unit's sampled controller (0: continuous)")    \
  X(int, mag_prev0, z.nmag, "first guideway preview value of the unit in mgData.preview")           \
  X(int, mag_nprev, z.nmag, "guideway preview values per point of the unit's controller (0: none)") \
  /* magnet force points */                                                                       \
  X(mgChanName, pt_name, z.nmagpt, "point names")                                                 \
  X(int, pt_mag, z.nmagpt, "unit of each point")                                                  \
  X(mgPointMap, pt_map, z.nmagpt, "map of each point")                                            \
  X(double, pt_body, 3 * z.nmagpt, "(nmagpt x 3) m, point in its body frame")                     \
  X(int, pt_sensor, z.nmagpt, "offset of the accelerometer states in x, -1 ideal")                \
  X(int, pt_vehicle, z.nmagpt, "vehicle of each point")                                           \
  X(int, pt_lev, z.nmagpt, "irregularity level (mg_irr) seen by the point's gap")                 \
  X(int, pt_gui, z.nmagpt, "irregularity level of the lateral direction")                         \
  X(double, pt_x, z.nmagpt, "m, nominal x of each point in its vehicle frame")                    \
  /* vehicles */                                                                                  \
  X(mgName, veh_name, z.nvehicle, "vehicle names")                                                \
  X(int, veh_line, z.nvehicle, "guideway line")                                                   \
  X(int, veh_dir, z.nvehicle, "+1 along the chainage, -1 against it")                             \
  X(int, veh_speed_mode, z.nvehicle, "mgtSpeedMode")                                              \
  X(double, veh_speed, z.nvehicle, "m/s, constant speed")                                         \
  X(double, veh_x0, z.nvehicle, "m, chainage of the vehicle frame origin at t = 0")               \
  X(int, veh_prof0, z.nvehicle, "first speed-profile point")                                      \
  X(int, veh_nprof, z.nvehicle, "speed-profile points")                                           \
  X(double, prof_t, z.nprofile, "s, speed-profile times")                                         \
  X(double, prof_v, z.nprofile, "m/s, speed-profile speeds")                                      \
  X(int, veh_lon, z.nvehicle, "offset of a free vehicle's chainage, speed in x; -1 prescribed")   \
  X(double, veh_mass, z.nvehicle, "kg, total mass of each vehicle's bodies")                      \
  X(int, veh_nprop, z.nvehicle, "propulsion units of each vehicle")                               \
  /* propulsion units and resistances of free vehicles (longitudinal.h) */                        \
  X(mgName, prop_name, z.nprop, "propulsion unit names")                                          \
  X(mgPropulsionUnit, prop_unit, z.nprop, "compiled propulsion type of each unit")                \
  X(mgSpeedControllerUnit, prop_ctrl, z.nprop, "compiled speed controller of each unit")         \
  X(int, prop_vehicle, z.nprop, "vehicle of each unit")                                           \
  X(int, prop_body, z.nprop, "body whose CG carries the thrust, -1: the magnet points")           \
  X(int, prop_pt0, z.nprop, "first entry of the unit in prop_pt")                                 \
  X(int, prop_npt, z.nprop, "magnet points the thrust is spread over (N_m)")                      \
  X(int, prop_pt, z.nprpt, "magnet points of the units")                                          \
  X(int, prop_exc0, z.nprop, "first entry of the unit in prop_exc")                               \
  X(int, prop_nexc, z.nprop, "excitation magnet units (0: the fixed prop_ie)")                    \
  X(int, prop_exc, z.nexc, "magnet units whose mean coil current is I_e")                         \
  X(double, prop_ie, z.nprop, "A, fixed excitation current")                                      \
  X(int, prop_x, z.nprop, "offset in x of the controller states, then the 5 energies")           \
  X(int, prop_nzc, z.nprop, "speed controller states of each unit")                               \
  X(double, prop_toff, z.nprop, "m, chainage offset (running direction) of the unit's target")    \
  X(mgName, res_name, z.nres, "resistance names")                                                 \
  X(int, res_body, z.nres, "body at whose CG the drag acts")                                      \
  X(int, res_vehicle, z.nres, "vehicle of each resistance")                                       \
  X(double, res_coef, 4 * z.nres, "(nres x 4) A N, B N s/m, C N s^2/m^2, v_static m/s")           \
  X(double, res_eddy, 2 * z.nres, "(nres x 2) eddy-current drag peak ratio, its speed m/s")      \
  X(int, res_pt0, z.nres, "first entry of the resistance in res_pt")                              \
  X(int, res_npt, z.nres, "magnet points with eddy-current drag")                                 \
  X(int, res_pt, z.nrespt, "magnet points of the resistances")                                    \
  X(int, res_x, z.nres, "offset in x of the dissipated energy")                                   \
  X(double, ccc_seg, 3 * z.nseg, "(nseg x 3) from m, to m, v_max m/s (increasing from)")          \
  X(double, ccc_stop, z.nstop, "m, platform marks")                                               \
  /* guideway lines */                                                                            \
  X(mgName, line_name, z.nline, "line names")                                                     \
  X(double, line_y, z.nline, "m, lateral offset of the line")                                     \
  X(double, line_z, z.nline, "m, vertical offset of the line")                                    \
  X(int, line_st, z.nline, "structure line of each model line, -1 none")                          \
  X(struct mgIrrRails, irr, z.nline, "irregularity levels of each line (owned)")                  \
  X(double, st_mchol, z.nstband, "banded Cholesky factor of the structure mass (monolithic)")     \
  /* groups, parameters, output patterns */                                                       \
  X(mgName, group_name, z.ngroup, "include instance names (prefix without the final '.')")        \
  X(mgName, param_name, z.nparam, "model-file parameter names, definition order")                 \
  X(double, param_value, z.nparam, "their values")                                                \
  X(mgPattern, pattern, z.npattern, "output channel patterns (glob)")

struct mgIrrRails;
struct mgStructure;
struct mgGeometry;

typedef struct mgModel {
  mgModelSizes z;          /* sizes */
  mgModelOptions opt;      /* scenario, solver and track options */
  char file[MG_PATH_MAX];  /* model file (messages), "" if built in memory */
  int st_x;                /* offset of the structure displacements in x (monolithic), -1 */
  int lon_x;               /* offset of the longitudinal states in x (the last ones), -1 none */
  double sample_period;    /* s, period of the sampled controllers (0: none) */
  struct mgStructure* st;  /* guideway structure (owned), NULL: rigid */
  const struct mgGeometry* geom; /* designed alignment (owned), NULL: straight level */
  int nchan;
  mgChannel* chan;         /* (nchan) all output channels (owned) */
  void* buffer;            /* the one buffer all array fields point into */
#define MG_MODEL_FIELD_DECL(type, name, count, doc) type* name; /* doc */
  MG_MODEL_FIELDS(MG_MODEL_FIELD_DECL)
#undef MG_MODEL_FIELD_DECL
} mgModel;

/* Compile a spec into a model. The spec is not modified, not kept, and may be
 * edited and compiled again. Returns NULL with `file:line:col: key: message`
 * in err. The caller owns the model (mg_model_free). */
mgModel* mg_compile(const mgSpec* spec, char* err, size_t errsz);

/* Load a model file, compile it and free the spec (mg_spec_load + mg_compile).
 * Returns NULL with a message in err. */
mgModel* mg_model_load(const char* path, int nset, const char* const* set, char* err,
                       size_t errsz);

/* Free a model (NULL is fine). */
void mg_model_free(mgModel* m);

/* Total mass of all bodies, kg. */
double mg_model_total_mass(const mgModel* m);

/* Kinds of named objects for mg_name2id. */
typedef enum mgtObj {
  MG_OBJ_BODY = 0,
  MG_OBJ_CONNECTION,
  MG_OBJ_CONTACT,
  MG_OBJ_MAGNET,    /* magnet unit */
  MG_OBJ_POINT,     /* magnet force point */
  MG_OBJ_VEHICLE,
  MG_OBJ_LINE,
  MG_OBJ_PARAM,
  MG_OBJ_STATE,
  MG_OBJ_CHANNEL,
  MG_OBJ_COMFORT    /* comfort point */
} mgtObj;

/* Index of the object of kind `kind` named `name`, or -1. */
int mg_name2id(const mgModel* m, int kind, const char* name);

/* Index of the output channel named `name`, or -1. */
int mg_channel_find(const mgModel* m, const char* name);

/* Indices of the channels matching any of npat glob patterns (all if npat is
 * 0) into sel (size nchan); returns their number. */
int mg_channels_select(const mgModel* m, int npat, const char* const* pat, int* sel);

/* One family of output channels (docs/channels.md): the channels of one
 * kind, their name pattern ("BODY.x, .y, ..."), unit, meaning and when a
 * model has them. Static strings. */
typedef struct mgChannelFamily {
  int kind;               /* mgtChanKind */
  const char* pattern;
  const char* unit;
  const char* meaning;
  const char* when;
} mgChannelFamily;

/* Number of channel families, and family i (NULL out of range). */
int mg_channel_family_count(void);
const mgChannelFamily* mg_channel_family_get(int i);

/* The family of channel kind `kind` (mgtChanKind), or NULL. */
const mgChannelFamily* mg_channel_family_of(int kind);

/* Meaning of output channel k in words, naming its element (e.g. "velocity
 * of body 'frame' along z (up), relative to its track-following frame"), into
 * buf. Returns 0, or -1 if k is out of range. */
int mg_channel_describe(const mgModel* m, int k, char* buf, size_t bufsz);

/* The channel name closest to `name` (edit distance at most 3, for "did you
 * mean" hints), or NULL. The string belongs to the model. */
const char* mg_channel_suggest(const mgModel* m, const char* name);

/* Name of DOF axis 0..5 ("x" .. "yaw"), "?" otherwise. */
const char* mg_dof_name(int axis);

#ifdef __cplusplus
}
#endif
#endif
