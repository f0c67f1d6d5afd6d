/* maglev: the run-time data of one simulation (mgData) and the forward pass.
 *
 * mgData holds the state and everything computed from it, grouped by stage
 * (MuJoCo's mjData): the forward pass mg_forward() fills the dynamics
 * quantities and the state derivative; mg_forward_outputs() fills the
 * quantities that only output channels need (called at output samples).
 * Every array lives in one buffer allocated by mg_data_create(); nothing is
 * allocated afterwards. One mgData per thread. */
#ifndef MAGLEV_DATA_H
#define MAGLEV_DATA_H

#include <stddef.h>

#include "maglev/model.h"
#include "maglev/structure.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Warnings counted during a run (MuJoCo's mjWarningStat): X(enum, key, text). */
#define MG_WARNING_LIST(X)                                                              \
  X(MG_WARN_GAP_CLOSED, "gap_closed", "a gap closed inside a trial step (step retried)") \
  X(MG_WARN_COUPLING, "coupling_not_converged",                                          \
    "the coupling iteration did not converge in a step (continued)")

typedef enum mgtWarning {
#define MG_WARNING_ENUM(name, key, text) name,
  MG_WARNING_LIST(MG_WARNING_ENUM)
#undef MG_WARNING_ENUM
  MG_NWARN
} mgtWarning;

/* Key ("gap_closed") and description of a warning. */
const char* mg_warning_key(int w);
const char* mg_warning_text(int w);

struct mgModel;
/* Name of the element a warning's index refers to (a magnet point, ...), "" if none. */
const char* mg_warning_element(const struct mgModel* m, int w, int index);

/* One warning's statistics. */
typedef struct mgWarningStat {
  long number;            /* times it occurred */
  double first_t, last_t; /* s, when it occurred first and last */
  int last_index;         /* element of the last occurrence (point, span, ...), -1 none */
  double last_value;      /* the value that caused it (a gap, a residual, ...) */
} mgWarningStat;

/* The guideway state seen by the forward pass. */
typedef struct mgGuideway {
  const double* Y;        /* (nsd) structure displacements, NULL: at rest */
  const double* V;        /* (nsd) velocities, NULL: at rest */
  const double* A;        /* (nsd) accelerations, NULL: none */
  const double* u;        /* (nmagpt x 6) prescribed inputs at the magnet points (w_y, w_z,
                             w_y', w_z', w_y'', w_z'' in vehicle axes) instead of sampling, or NULL */
} mgGuideway;

/* Outputs of a free vehicle (mgData.lon_out, index v * MG_LON_NOUT + k). */
typedef enum mgtLonOut {
  MG_LON_SPEED = 0, /* m/s, V: speed along the track (running direction) */
  MG_LON_ACCEL,     /* m/s^2, dV/dt */
  MG_LON_TARGET,    /* m/s, the control centre's target v_d */
  MG_LON_FORCE,     /* N, sum of the x forces on the vehicle (incl. gravity) */
  MG_LON_GRADE,     /* N, the x component of gravity (grade) */
  MG_LON_KINETIC,   /* J, kinetic energy of the longitudinal motion */
  MG_LON_POTENTIAL, /* J, sum of m g z of the bodies at their chainage */
  MG_LON_ROLL,      /* rad, superelevation at the vehicle origin (seed 002 Fig. 5) */
  MG_LON_PITCH,     /* rad, grade angle, positive uphill in the running direction */
  MG_LON_YAW,       /* rad, heading of the running direction */
  MG_LON_NOUT
} mgtLonOut;

/* Outputs of a propulsion unit (mgData.prop_out, index u * MG_PROP_NOUT + k). */
typedef enum mgtPropOut {
  MG_PROP_COMMAND = 0, /* N, the speed controller's command */
  MG_PROP_FORCE,       /* N, F_prop */
  MG_PROP_BRAKE,       /* N, supplementary brake magnitude */
  MG_PROP_PCONV,       /* W, P_conv (negative: regenerating) */
  MG_PROP_PIN,         /* W, terminal power (negative: fed back) */
  MG_PROP_CURRENT,     /* A, I_A */
  MG_PROP_EMF,         /* V, E_A */
  MG_PROP_VOLTAGE,     /* V, V_P */
  MG_PROP_PSI,         /* rad */
  MG_PROP_DELTA,       /* rad, load angle */
  MG_PROP_EXCITATION,  /* A, I_e */
  MG_PROP_LIMITED,     /* 1 when the command was not delivered */
  MG_PROP_NOUT
} mgtPropOut;

/* Energy states of a propulsion unit, after its controller states. */
enum { MG_PROP_E_CONV = 0, MG_PROP_E_DRAWN, MG_PROP_E_RECOVERED, MG_PROP_E_LOSS, MG_PROP_E_BRAKE,
       MG_PROP_NENERGY };

/* The array fields of mgData: X(type, name, count, doc). */
#define MG_DATA_FIELDS(X)                                                                    \
  /* state */                                                                                \
  X(double, x, z.nx, "state")                                                                \
  X(double, xdot, z.nx, "its derivative at the last evaluation")                             \
  /* vehicle motion along the track */                                                       \
  X(double, veh_s, z.nvehicle, "m, chainage of each vehicle frame")                          \
  X(double, veh_v, z.nvehicle, "m/s")                                                        \
  X(double, veh_a, z.nvehicle, "m/s^2")                                                      \
  /* guideway at the magnet points */                                                        \
  X(double, pt_s, z.nmagpt, "m, chainage of each magnet point")                              \
  X(double, pt_w, 6 * z.nmagpt, "(nmagpt x 6) guideway inputs at each point (as mgGuideway.u)") \
  X(double, pt_irr, z.nmagpt, "m, irregularity along the magnet axis")                       \
  X(double, pt_dirr, z.nmagpt, "its slope along the track")                                  \
  X(double, pt_beam, z.nmagpt, "m, structure displacement along the magnet axis")            \
  X(mgStructLoc, pt_loc, z.nmagpt, "each point located on its structure line (reused at one s)") \
  X(double, pt_rcache, 7 * z.nmagpt, "(nmagpt x 7) s and the two rail levels' (r, r', r'') there") \
  X(double, pt_wacc, 4 * z.nmagpt, "(nmagpt x 4) m/s^2, the acceleration terms without the structure's") \
  /* forces and accelerations */                                                             \
  X(double, Q, z.ndof, "generalised force")                                                  \
  X(double, qacc, z.ndof, "generalised acceleration")                                        \
  X(mgMagnetKin, kin, z.nmagpt, "magnet point kinematics")                                   \
  X(double, fa, z.nmagpt, "N, axial magnet force")                                           \
  X(double, fl, z.nmagpt, "N, lateral magnet force")                                         \
  X(double, pt_dir, 3 * z.nmagpt, "(nmagpt x 3) unit direction of fa (vehicle axes)")        \
  X(double, coil_u, z.ncoil, "V, coil drive from the controllers")                           \
  X(double, coil_i, z.ncoil, "A, coil currents measured by the controllers")                 \
  X(double, rate_est, z.nmagpt, "m/s, controllers' gap-rate estimates")                      \
  X(double, disc, z.ndisc, "discrete memory of the sampled controllers (held drives, ...)")  \
  X(double, preview, z.nprev, "m/s^2, guideway preview of the sampled controllers (at samples)") \
  X(double, contact_N, z.ncpt, "N, contact normal forces")                                   \
  X(double, conn_f, 3 * z.nconn, "(nconn x 3) N, connection force on body2")                 \
  X(double, conn_d, 3 * z.nconn, "(nconn x 3) m, connection deflection")                     \
  X(double, st_f, z.nsd, "structure load from the magnets at the last evaluation")           \
  X(double, st_acc, z.nsd, "structure acceleration (monolithic)")                            \
  /* longitudinal dynamics of free vehicles (longitudinal.h) */                              \
  X(double, body_fx, z.nlon ? z.nbody : 0, "N, x force on each body (vehicle axes)")         \
  X(double, lon_u, z.nlon ? z.ndof : 0, "generalised acceleration per frame acceleration")  \
  X(double, pt_wslope, z.nlon ? 2 * z.nmagpt : 0, "(nmagpt x 2) d pt_w[4..5] / d veh_a")     \
  X(double, lon_out, z.nlon ? MG_LON_NOUT * z.nvehicle : 0, "(nvehicle x MG_LON_NOUT)")      \
  X(double, prop_out, MG_PROP_NOUT * z.nprop, "(nprop x MG_PROP_NOUT)")                      \
  X(double, res_out, 2 * z.nres, "(nres x 2) N drag force, W dissipated power")              \
  X(double, lon_xs, z.nlonx, "the longitudinal states at the last outputs")                  \
  /* inputs of the linear analysis (statespace.h), zero in runs */                           \
  X(double, ext_f, 6 * z.nbody, "(nbody x 6) N, N m: force and moment at each CG, vehicle axes") \
  X(double, gap_ref, z.nmagpt, "m, gap reference offset seen by the controllers")             \
  /* outputs (mg_forward_outputs) */                                                         \
  X(double, body_u, 6 * z.nbody, "(nbody x 6) body displacements")                           \
  X(double, body_v, 6 * z.nbody, "(nbody x 6) body velocities")                              \
  X(double, body_a, 6 * z.nbody, "(nbody x 6) body accelerations")                           \
  X(double, unit_chan, z.nunitch, "magnet and controller unit channels")                     \
  X(double, st_Y, z.nsd, "structure displacements at the last output")                       \
  X(double, st_V, z.nsd, "structure velocities at the last output")                          \
  X(double, st_A, z.nsd, "structure accelerations at the last output")

typedef struct mgData {
  double t;               /* s, time of the last evaluation */
  double kinetic;         /* J, kinetic energy (outputs) */
  int st_valid;           /* 1: st_Y/V/A hold the structure state of the last output */
  /* where the last evaluation failed (-1: not applicable) */
  int bad_state;          /* state with a non-finite derivative */
  int bad_point;          /* magnet point whose model or gap failed */
  int inputs_on;          /* 1: ext_f / gap_ref may be nonzero (linear analysis) */
  int static_guideway;    /* 1: guideway rates and accelerations at the magnet points are
                             taken as 0 (the static equilibrium on the track, mg_start_equilibrium) */
  mgWarningStat warning[MG_NWARN];
  void* buffer;           /* the one buffer all array fields point into */
  int nmag_work;          /* entries of mag_work (nmag) */
  void** mag_work;        /* (nmag) per-data workspaces of the magnet units
                             (mgMagnetType.work_create), NULL entries: none */
  void (**mag_work_free)(void*); /* (nmag) their destructors (type->work_free) */
#define MG_DATA_FIELD_DECL(type, name, count, doc) type* name; /* doc */
  MG_DATA_FIELDS(MG_DATA_FIELD_DECL)
#undef MG_DATA_FIELD_DECL
} mgData;

/* Count warning w (mgtWarning) at time t for element `index` with `value`. */
void mg_warning(mgData* d, int w, double t, int index, double value);

/* Allocate data for a model, initialised to the model's initial state
 * (x = x0, t = 0, no warnings). Returns NULL when out of memory. The caller
 * owns it (mg_data_free). */
mgData* mg_data_create(const mgModel* m);

/* Reset data to the model's initial state. */
void mg_data_reset(const mgModel* m, mgData* d);

/* Free data (NULL is fine). */
void mg_data_free(mgData* d);

/* The forward pass: the state derivative at (t, x) into xdot with the
 * guideway state gw (NULL: the model's own: monolithic structure states from
 * x, else at rest), filling the dynamics quantities of d (vehicle motion,
 * guideway inputs, forces, kinematics, accelerations, structure loads).
 * Returns 0, > 0 recoverable (a gap closed; d->bad_point), < 0 fatal. */
int mg_forward(const mgModel* m, mgData* d, const mgGuideway* gw, double t, const double* x,
               double* xdot);

/* The output quantities after mg_forward at the same (t, x): body motions,
 * kinetic energy, unit channels and the structure state for structure output
 * channels (copied from gw, or from x when monolithic). */
void mg_forward_outputs(const mgModel* m, mgData* d, const mgGuideway* gw, double t,
                        const double* x);

/* mg_forward + mg_forward_outputs with the model's own guideway state. */
int mg_eval(const mgModel* m, mgData* d, double t, const double* x, double* xdot);

/* The vehicle motion and the guideway inputs at the magnet points (d->veh_*,
 * d->pt_w with accelerations, pt_s, pt_irr, pt_dirr, pt_beam) at t for the
 * guideway state gw (NULL: at rest); free vehicles at their chainage and
 * speed in d->x. */
void mg_forward_guideway(const mgModel* m, mgData* d, const mgGuideway* gw, double t);

/* Only the magnet kinematics, the magnet forces and their loads on the
 * structure (d->kin, fa, fl, st_f) at (t, x) with gw: what the partitioned
 * coupling needs after each vehicle step. Returns as mg_forward. */
int mg_forward_magnet_loads(const mgModel* m, mgData* d, const mgGuideway* gw, double t,
                            const double* x);

/* Gap of magnet point p from the positions in x alone (guideway at rest and
 * smooth): S0 - axis . u(p), the event function of the gap bounds. */
double mg_gap_rigid(const mgModel* m, int p, const double* x);

/* The sample step of every sampled controller at (t, x) after mg_forward
 * there (it reads the measurements of that evaluation): updates d->disc.
 * Returns 0 or the first controller's non-zero status (d->bad_point). */
int mg_forward_sample(const mgModel* m, mgData* d, double t, const double* x);

/* After mg_forward at (t, x) and mg_forward_sample there: the magnet,
 * sensor and controller parts of xdot again with the new held drive (the
 * mechanical and structure parts do not depend on it), so that xdot is what
 * mg_forward at (t, x) would now give, bit for bit. Returns as mg_forward. */
int mg_forward_rederive(const mgModel* m, mgData* d, double t, const double* x, double* xdot);

/* Value of output channel k after mg_forward_outputs. */
double mg_channel_value(const mgModel* m, const mgData* d, int k);

/* Vehicle reference motion of vehicle v at time t: chainage, speed and
 * acceleration (seed 004 §29.8.5); a free vehicle: its initial speed held
 * (its actual chainage is a state: mg_vehicle_chainage, longitudinal.h). */
void mg_vehicle_motion(const mgModel* m, int v, double t, double* s, double* vel, double* acc);

#ifdef __cplusplus
}
#endif
#endif
