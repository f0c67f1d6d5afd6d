/* Internal interface of the forward pass (src/vehicle): point-map kernels,
 * the guideway as seen by the vehicles, the moving track frame. */
#ifndef MAGLEV_VEHICLE_FORWARD_INTERNAL_H
#define MAGLEV_VEHICLE_FORWARD_INTERNAL_H

#include <stddef.h>

#include "maglev/data.h"
#include "maglev/model.h"

/* out = P . u for a 3x6 map (u indexed through dof, missing coordinates 0) */
static inline void mg_map_apply(const double* P, const int* dof, const double* q, double out[3]) {
  out[0] = out[1] = out[2] = 0;
  for (int j = 0; j < 6; j++) {
    if (dof[j] < 0) continue;
    double v = q[dof[j]];
    out[0] += P[j] * v;
    out[1] += P[6 + j] * v;
    out[2] += P[12 + j] * v;
  }
}

/* Q += P^T f */
static inline void mg_map_addT(const double* P, const int* dof, const double f[3], double* Q) {
  for (int j = 0; j < 6; j++) {
    if (dof[j] < 0) continue;
    Q[dof[j]] += P[j] * f[0] + P[6 + j] * f[1] + P[12 + j] * f[2];
  }
}

/* mg_map_apply over the free columns only (pm->free; the same operations in
 * the same order, so the same values): P is pm->P or pm->R */
static inline void mg_pmap_apply(const mgPointMap* pm, const double* P, const double* q,
                                 double out[3]) {
  double o0 = 0, o1 = 0, o2 = 0;
  for (int k = 0; k < pm->nfree; k++) {
    int j = pm->free[k];
    double v = q[pm->dof[j]];
    o0 += P[j] * v;
    o1 += P[6 + j] * v;
    o2 += P[12 + j] * v;
  }
  out[0] = o0, out[1] = o1, out[2] = o2;
}

/* mg_map_addT over the free columns only */
static inline void mg_pmap_addT(const mgPointMap* pm, const double* P, const double f[3],
                                double* Q) {
  for (int k = 0; k < pm->nfree; k++) {
    int j = pm->free[k];
    Q[pm->dof[j]] += P[j] * f[0] + P[6 + j] * f[1] + P[12 + j] * f[2];
  }
}

static inline double mg_dot3(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* y := M^-1 y (ndof) with the factors of the per-root blocks of M (mass_solve.c). */
void mg_mass_solve(const mgModel* m, double* y);

/* ---- body_exact.c: exact rotations of a root body (seed 001 eqs 1-19) */

/* Seed 001 eq. (2): T (3x3 row-major), carbody axes to vehicle (inertial)
 * axes, from roll phi, pitch theta, yaw psi (rad). */
void mg_rpy_matrix(double phi, double theta, double psi, double T[9]);

/* Displacement u (m), velocity v (m/s, may be NULL) and, with qdd, the
 * acceleration a (m/s^2) in vehicle axes of the point at arm ra (m, carbody
 * axes from the CG) of exact body b (eq. 1): u = r_c + T r_a - r_a. */
void mg_exact_point(const mgModel* m, int b, const double ra[3], const double* q,
                    const double* qd, const double* qdd, double u[3], double v[3], double a[3]);

/* Q += the generalised force of f (N, vehicle axes) at arm ra of exact body
 * b: f on the free translations, r_a x T^T f (eqs 9, 11) on the body rates. */
void mg_exact_force(const mgModel* m, int b, const double ra[3], const double* q,
                    const double f[3], double* Q);

/* Q += the gyroscopic terms of eqs (14)-(16) of every exact body. */
void mg_exact_gyro(const mgModel* m, const double* qd, double* Q);

/* qdot (ndof) of the angles of every exact body from the rates (eqs 17-19). */
void mg_exact_rates(const mgModel* m, const double* q, const double* qd, double* qdot);

/* ---- disturbance.c: time-shaped loads (seed 001 §2.1.3, cross-wind gusts) */

/* The shape factor g(t) of disturbance k (mgtDistShape). */
double mg_disturbance_factor(const mgModel* m, int k, double t);

/* Q += the disturbance loads at t: g(t) force at the CG, g(t) moment on the
 * rotational coordinates (carbody axes of an exact body). */
void mg_disturbance_forces(const mgModel* m, mgData* d, double t, const double* q, double* Q);

/* ---- guideway_inputs.c: the guideway as seen by the vehicle */

/* Chainage, speed and acceleration of every vehicle frame at t (d->veh_*);
 * free vehicles: chainage and speed from x, acceleration 0 until
 * mg_longitudinal_accel. */
void mg_guideway_vehicles(const mgModel* m, mgData* d, double t, const double* x);

/* Guideway inputs at every magnet point (d->pt_w, pt_s, pt_irr, pt_dirr,
 * pt_beam) from gw->u, or sampled from the structure state Y, V, A (any may
 * be NULL: at rest) and the irregularities; the acceleration part only when
 * with_acc. */
void mg_guideway_inputs(const mgModel* m, mgData* d, const double* u, const double* Y,
                        const double* V, const double* A, int with_acc);

/* The guideway preview of magnet point p (sampled controllers): out[k],
 * k < n, the mean acceleration along the point's axis of its rails'
 * irregularities over [t + k dt, t + (k + 1) dt] at the vehicle's speed
 * (rigid track; structure deflections are not previewed). Needs d->pt_s,
 * d->veh_v. */
void mg_guideway_preview(const mgModel* m, const mgData* d, int p, int n, double dt, double* out);

/* After mg_guideway_inputs(m, d, NULL, Y, V, A0, 0) at the same state: the
 * acceleration part of d->pt_w with the structure acceleration A (nsd),
 * what mg_guideway_inputs(m, d, NULL, Y, V, A, 1) would give, bit for bit,
 * without sampling Y and V again. */
void mg_guideway_inputs_acc(const mgModel* m, mgData* d, const double* Y, const double* V,
                            const double* A);

/* Structure load vector f (nsd) from the magnet forces d->fa, d->fl. */
int mg_guideway_loads(const mgModel* m, mgData* d, double* f);

/* Monolithic coupling: d->st_acc = M^-1 (d->st_f - C V - K Y). */
void mg_guideway_accel(const mgModel* m, mgData* d, const double* Y, const double* V);

/* Channel "<structure>.under.*" from the structure state (d->st_Y/V/A). */
double mg_guideway_under(const mgModel* m, const mgData* d, int comp);

/* ---- point_geometry.c: the alignment at the magnet points */

/* Adds the rail displacement of magnet point p from its body's track frame
 * (versines, twist; track axes: y left, z up) to wy, wz (value, rate,
 * acceleration) and the slopes d/ds_b to slope (2, or NULL). Needs m->geom,
 * d->veh_*, d->pt_s. */
void mg_point_geometry(const mgModel* m, const mgData* d, int p, double wy[3], double wz[3],
                       double slope[2]);

/* ---- longitudinal.c: free vehicles (longitudinal.h) */

/* Force f (vehicle axes) at point map pm of body b: Q += P^T f, and its x
 * component into d->body_fx[b] when the model has free vehicles. */
static inline void mg_apply_force(const mgModel* m, mgData* d, const mgPointMap* pm, int b,
                                  const double f[3], double* Q) {
  mg_pmap_addT(pm, pm->P, f, Q);
  if (m->z.nlon && b >= 0) d->body_fx[b] += f[0];
}

/* Propulsion (the speed controllers' commands, the targets of the control
 * centre) and running resistances: forces into d->Q and d->body_fx, outputs
 * into d->prop_out, d->res_out, the derivatives of the controller and energy
 * states into xdot. After the magnet forces. */
void mg_longitudinal_forces(const mgModel* m, mgData* d, double t, const double* x, double* xdot);

/* The free vehicles' accelerations from their x forces with the coupling to
 * the bodies' x coordinates (Schur complement on M q'' = Q), after the
 * accelerations q'' of the other forces: d->veh_a, d->qacc, the s'' terms of
 * d->pt_w, the vehicle outputs and the derivatives of the longitudinal
 * states into xdot. */
void mg_longitudinal_accel(const mgModel* m, mgData* d, double t, const double* x, double* xdot);

/* The output quantities of the free vehicles (kinetic and potential energy,
 * grade force, roll, pitch, yaw into d->lon_out) after an evaluation;
 * returns their longitudinal kinetic energy (mg_forward_outputs). */
double mg_longitudinal_outputs(const mgModel* m, mgData* d, const double* x);

/* ---- track_frame.c: the designed alignment in the dynamics */

/* Track frame seen by a vehicle at one chainage, in vehicle axes. */
typedef struct mgTrackFrame {
  double s;       /* m, chainage */
  double kappa;   /* 1/m, horizontal curvature, positive to the vehicle's left */
  double dkappa;  /* 1/m^2, d kappa / d(distance run) */
  double phi;     /* rad, superelevation, positive banking to the vehicle's left */
  double dphi;    /* rad/m, d phi / d(distance run) */
  double theta;   /* rad, grade angle, positive uphill in the running direction */
  double vcurv;   /* 1/m, d2z/ds2 (positive: sag) */
  double v, a;    /* m/s, m/s^2: speed and acceleration along the chainage */
  double acc[3];  /* m/s^2, acceleration of the frame origin (vehicle axes) */
  double grav[3]; /* m/s^2, gravity (vehicle axes) */
} mgTrackFrame;

/* The frame of vehicle `veh` at chainage s (needs d->veh_v, d->veh_a). */
void mg_track_frame_at(const mgModel* m, const mgData* d, int veh, double s, mgTrackFrame* tf);

/* Q += gravity and the d'Alembert forces of the moving track frame on every
 * body (straight level track: exactly f = (-m a, 0, -m g)). */
void mg_track_frame_forces(const mgModel* m, mgData* d, double t, double* Q);

/* 1 / cos(theta) at body b's CG: its distance along the track per chainage. */
double mg_track_frame_kappa(const mgModel* m, const mgData* d, int b);

/* dq += dQ/da of vehicle veh (the frame-acceleration terms of the track-frame
 * forces per unit chainage acceleration a); returns sum_b m_b / cos(theta_b),
 * the vehicle's inertia against a along the track. */
double mg_track_frame_dqda(const mgModel* m, const mgData* d, int veh, double* dq);

/* Track-frame channel `kind` (mgtTrackFrameChan) of body b after an evaluation. */
double mg_track_frame_channel(const mgModel* m, const mgData* d, int body, int kind);
/* Acceleration (m/s^2) of comfort point k along axis 0..2 (x, y, z of the
 * track-following frame): the body's CG acceleration plus alpha x r (small
 * rotations, r the point from the CG), plus the track-frame terms of
 * mg_track_frame_channel (MG_TF_AY_UNCOMP, MG_TF_AZ_UNCOMP) on a designed
 * alignment. */
double mg_comfort_point_accel(const mgModel* m, const mgData* d, int k, int axis);

/* Measured acceleration of magnet point p along its axis from the
 * acceleration `acc` relative to the frame (curve and gravity terms unless
 * compensated, seed 004 §29.8.2, Fig. 29.45). */
double mg_track_frame_accel(const mgModel* m, const mgData* d, int p, const double* x, double acc);

#endif
