/* maglev: readable eigenmodes: each mode of the linearised model named by
 * the subsystem it lives in and, for a mechanical mode, by its physical
 * motion (docs/linear-analysis.md, "Readable modes").
 *
 * Subsystem: the participation factors p_i = |v_i w_i| of the right and left
 * eigenvectors (w = row of V^-1, so sum_i v_i w_i = 1; unit-free, unlike the
 * raw eigenvector entries), summed over the state groups: mechanics
 * (positions and velocities), magnet (coil) states, controller and observer
 * states, accelerometer states, structure states.
 * Motion: the kinetic-energy shares of the mechanical part of the right
 * eigenvector, T_ba = 1/2 M_ba |u'_ba|^2 with u' = lambda u the velocity of
 * body b along axis a (x, y, z with the mass, roll, pitch, yaw with the
 * principal inertia), summed over the bodies of one family (names equal up
 * to their digits: bogie1_1 ... bogie5_2 -> bogie*_*). A zero eigenvalue is
 * explained by its largest participation: a position coordinate with no
 * stiffness (a free rigid-body DOF) or a controller state no equation
 * feeds back on (an integrator without feedback). */
#ifndef MAGLEV_MODES_NAMED_H
#define MAGLEV_MODES_NAMED_H

#include <stddef.h>

#include "maglev/linear.h"
#include "maglev/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* state groups */
typedef enum mgtStateGroup {
  MG_SG_MECH = 0,  /* positions and velocities */
  MG_SG_MAGNET,    /* magnet model states (coil currents, fluxes) */
  MG_SG_CONTROL,   /* controller states (integrators, observers) */
  MG_SG_SENSOR,    /* accelerometer states */
  MG_SG_STRUCTURE, /* structure displacements and velocities (monolithic) */
  MG_NSG
} mgtStateGroup;

/* Group of state i of m. */
int mg_state_group(const mgModel* m, int i);

/* Name of a group ("mechanics", "magnet", "controller", "sensor", "structure"). */
const char* mg_state_group_name(int g);

typedef enum mgtModeLabelKind {
  MG_MK_MECH = 0,       /* mechanics participate most: named by motion */
  MG_MK_OTHER,          /* a magnet, controller, sensor or structure mode */
  MG_MK_ZERO_FREE,      /* lambda = 0, a free rigid-body coordinate */
  MG_MK_ZERO_INTEGRATOR,/* lambda = 0, a state without feedback */
  MG_MK_ZERO_OTHER
} mgtModeLabelKind;

typedef struct mgModeLabel {
  int kind;                 /* mgtModeLabelKind */
  char text[192];           /* e.g. "cabin heave 93%", "bogie*_* lateral 96% (10 bodies)" */
  double part[MG_NSG];      /* participation per state group, sum 1 */
  int body;                 /* body of the largest KE share (mech), -1 */
  int axis;                 /* its axis 0..5, -1 */
  double ke_share;          /* its family's KE share on that axis */
  int state;                /* state of the largest participation */
} mgModeLabel;

/* Labels for the nmodes modes of A (n x n, the same A that gave the modes
 * with mg_modes_compute; eig_index refers to its eigenvalues), into
 * labels (nmodes). zero_tol (1/s): |lambda| below it is a zero eigenvalue.
 * Allocates its own scratch (O(n^2) complex). Returns MG_OK, MG_ERR_MEMORY,
 * MG_ERR_LAPACK or MG_ERR_SINGULAR (defective eigenvector matrix: labels by
 * the right eigenvector only). */
int mg_modes_label(const mgModel* m, int n, const double* A, const mgMode* modes, int nmodes,
                   double zero_tol, mgModeLabel* labels, char* err, size_t errsz);

/* Words of a motion axis 0..5: "longitudinal", "lateral", "heave", "roll", "pitch", "yaw". */
const char* mg_motion_name(int axis);

#ifdef __cplusplus
}
#endif
#endif
