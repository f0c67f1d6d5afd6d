/* Shared electrical and controller dynamics of single-pole EMS magnets
 * (seed 004 §29.6.2), used by single_pole and the U-shaped models A/B
 * (seed 004 §29.6.3). Internal to libmaglev.
 *
 * Per force point the states are z[0] = I (A) and z[1] = int dS dt (m s):
 *   L = 2 kappa / S,
 *   L dI/dt = -R I + (L I / S) dS/dt + U,
 *   U = U0 + Us dS + Uv dS/dt + Uis int(dS) dt - Ua Z'',  |U| <= Umax,
 * dS = S - S0, Z'' the acceleration of the magnet along its axis.
 * The force law F(I, S, y) is the caller's; `shape0` is F/(kappa (I/S)^2) at
 * the nominal point (S = S0, y = 0), which fixes the nominal current. */
#ifndef MAGLEV_SRC_MAGNET_SINGLE_POLE_CORE_H
#define MAGLEV_SRC_MAGNET_SINGLE_POLE_CORE_H

#include <math.h>
#include <stddef.h>

#include "maglev/magnet.h"

/* parameter indices; a model using the core lists these first in its table */
enum {
  MG_SP_KAPPA,
  MG_SP_R,
  MG_SP_U0,
  MG_SP_US,
  MG_SP_UV,
  MG_SP_UIS,
  MG_SP_UA,
  MG_SP_UMAX,
  MG_SP_MASS,
  MG_SP_I0,
  MG_SP_NP
};

/* The single-pole parameter entries, for a designated initialiser list. */
#define MG_SP_PARAM_ENTRIES                                                                 \
  [MG_SP_KAPPA] = {"kappa", "N m^2/A^2", 0, MG_PARAM_REQUIRED | MG_PARAM_POSITIVE,          \
                   "magnet constant, F = kappa (I/S)^2"},                                   \
  [MG_SP_R] = {"R", "Ohm", 0, MG_PARAM_REQUIRED | MG_PARAM_NONNEG, "coil resistance"},      \
  [MG_SP_U0] = {"U0", "V", NAN, 0, "stationary voltage (default: nominal R I0)"},           \
  [MG_SP_US] = {"Us", "V/m", 0, 0, "gap (proportional) control factor"},                    \
  [MG_SP_UV] = {"Uv", "V s/m", 0, 0, "gap velocity (differential) control factor"},         \
  [MG_SP_UIS] = {"Uis", "V/(m s)", 0, 0, "integral control factor"},                        \
  [MG_SP_UA] = {"Ua", "V s^2/m", 0, 0, "acceleration control factor"},                      \
  [MG_SP_UMAX] = {"Umax", "V", INFINITY, MG_PARAM_POSITIVE, "maximum voltage magnitude"},   \
  [MG_SP_MASS] = {"mass", "kg", NAN, MG_PARAM_POSITIVE,                                     \
                  "mass carried by the magnet for the stability estimates (default F0/g)"}, \
  [MG_SP_I0] = {"I_init", "A", NAN, 0, "initial current (default: nominal I0)"}

/* Nominal current I0 = S0 sqrt(F0 / (kappa shape0)) (seed 004 §29.6.2). */
double mg_sp_nominal_current(const mgSpecMagnet* m, double shape0);

/* Stationary voltage U0 (parameter, default R I0). */
double mg_sp_stationary_voltage(const mgSpecMagnet* m, double i0);

/* Checks F0 > 0 and Umax > |U0|; `model` names the type in the message. */
int mg_sp_validate(const mgSpecMagnet* m, double i0, const char* model, int* bad, char* msg,
                   size_t n);

/* Name of state k (current, gap_integral, repeating per point). */
const char* mg_sp_state_name(int k);

/* Initial states of all points (I_init or I0, zero integrals). */
void mg_sp_init(const mgSpecMagnet* m, double i0, double* z);

/* Clamped voltage of one point with states zi; comp (5 or NULL) receives the
 * components [U0, Us dS, Uv dS', Uis int, -Ua Z'']. */
double mg_sp_voltage(const mgSpecMagnet* m, double i0, const mgMagnetKin* k, const double* zi,
                     double* comp);

/* Derivatives of all points; 1 if a gap is closed (recoverable). */
int mg_sp_deriv(const mgSpecMagnet* m, double i0, const mgMagnetKin* kin, const double* z,
                double* zdot);

/* The channel list and values (first point of the unit). */
#define MG_SP_PI 3.14159265358979323846

#define MG_SP_NCHANNEL 7
extern const mgMagnetChannel mg_sp_channel_list[MG_SP_NCHANNEL];
void mg_sp_channels(const mgSpecMagnet* m, double i0, const mgMagnetKin* kin, const double* z,
                    double* out);

#endif
