/* maglev: the linear state-space model of a vehicle model about its
 * operating point, x' = A x + B u, y = C x + D u, with named inputs and
 * outputs, its frequency response and the output PSD under random
 * guideway irregularities (docs/linear-analysis.md).
 *
 * Inputs (names, glob-selectable):
 *   POINT.lev, POINT.lev_rate, POINT.lev_acc   guideway displacement under a
 *       magnet point, vertical (vehicle z, up), and its first and second
 *       time derivatives (irregularity plus structure: mgGuideway.u w_z, w_z',
 *       w_z''); m, m/s, m/s^2
 *   POINT.gui, POINT.gui_rate, POINT.gui_acc   the same lateral (vehicle y)
 *   BODY.fx, .fy, .fz, .mx, .my, .mz   force and moment at a body's CG in
 *       vehicle axes (a gust is BODY.fy of the car body); N, N m
 *   POINT.gap_ref   offset of the gap reference of the point's controller
 *       (the controller sees gap - gap_ref); m
 * Outputs: any output channel (channels.md), y = the channel's value.
 *
 * The model is linearised at t = 0 about the state d->x (the equilibrium:
 * equilibrium.h) on the smooth guideway at rest (every input 0), by central
 * differences of mg_forward + mg_forward_outputs: one Jacobian of
 * (x, u) -> (x', y). Guideway inputs need a model without structure states
 * in x (a rigid guideway, or a flexible one in partitioned coupling, whose
 * structure is then held at rest).
 *
 * Frequency response: H(j w) = C (j w I - A)^-1 B + D (LAPACK zgesv per
 * frequency). A random irregularity r(s) seen by every point p of the
 * vehicle at the time shift x_p / v enters as the sum over the points of
 * (H_lev + j w H_lev_rate + (j w)^2 H_lev_acc) e^{j w x_p / v}; the output
 * PSD is the sum over the independent PSD components of |H_c|^2 S_c. */
#ifndef MAGLEV_STATESPACE_H
#define MAGLEV_STATESPACE_H

#include <stddef.h>

#include "maglev/data.h"
#include "maglev/irregularity.h"
#include "maglev/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Kinds of inputs. */
typedef enum mgtSSInput {
  MG_SS_IN_LEV = 0, /* index: point, order 0..2: w_z, w_z', w_z'' */
  MG_SS_IN_GUI,     /* index: point, order 0..2: w_y, w_y', w_y'' */
  MG_SS_IN_FORCE,   /* index: body * 6 + axis (fx fy fz mx my mz) */
  MG_SS_IN_GAPREF   /* index: point */
} mgtSSInput;

typedef struct mgSSInput {
  char name[MG_CHAN_NAME_MAX];
  const char* unit; /* static */
  int kind;         /* mgtSSInput */
  int index;
  int order;        /* time derivative of the guideway inputs (0 value, 1 rate, 2 acceleration) */
} mgSSInput;

/* A linear model: dense, column-major. */
typedef struct mgStateSpace {
  int nx, nu, ny;
  double* A;        /* (nx x nx) 1/s */
  double* B;        /* (nx x nu) */
  double* C;        /* (ny x nx) */
  double* D;        /* (ny x nu) */
  mgSSInput* in;    /* (nu) the inputs */
  int* out;         /* (ny) channel index of each output */
  const mgModel* m; /* the model (names of the states and channels) */
} mgStateSpace;

/* Every input a model offers, into list (up to max); returns their number
 * (may exceed max). */
int mg_ss_inputs_all(const mgModel* m, mgSSInput* list, int max);

/* Build the state-space model of m about the state d->x (t = 0) with the
 * inputs matching any of nin glob patterns (nin 0: none, B and D empty)
 * and the outputs matching any of nout channel patterns (nout 0: none). A
 * pattern that matches nothing is an error naming it. Returns MG_OK,
 * MG_ERR_INPUT (message in err), MG_ERR_MEMORY or the status of a failed
 * evaluation. The caller frees *out with mg_ss_free. */
int mg_ss_build(const mgModel* m, mgData* d, int nin, const char* const* in_pat, int nout,
                const char* const* out_pat, mgStateSpace** out, char* err, size_t errsz);

/* Free (NULL allowed). */
void mg_ss_free(mgStateSpace* ss);

/* Index of an input or output by name, or -1. */
int mg_ss_input_find(const mgStateSpace* ss, const char* name);
int mg_ss_output_find(const mgStateSpace* ss, const char* name);

/* Frequency response of the outputs to the inputs at nf frequencies f [Hz]:
 * H (ny x nu x nf, column-major per frequency: H[(i + j ny) + k ny nu] of
 * output i, input j at f[k]) as real and imaginary parts hr, hi. Returns
 * MG_OK, MG_ERR_MEMORY, MG_ERR_SINGULAR (j w I - A singular: a pole at f)
 * or MG_ERR_INPUT. */
int mg_ss_freqresp(const mgStateSpace* ss, int nf, const double* f, double* hr, double* hi,
                   char* err, size_t errsz);

/* One independent random component of the guideway irregularity: a profile
 * r(s) with one-sided PSD S(Omega) [m^2/(rad/m)] band-limited to
 * [omega_lo, omega_hi] rad/m, divided by `factor`, entering level l of line
 * `line` with coefficient coef[l] (seed 000 eqs 53-56: vertical R1 into
 * lev_left and lev_right with 1, 1; cross level R2 with b_h, -b_h; ...). */
typedef struct mgSSIrrComponent {
  int line;
  mgIrrPsd psd;
  double omega_lo, omega_hi; /* rad/m */
  double factor;
  double coef[MG_IRR_NLEVEL];
} mgSSIrrComponent;

/* The independent components of line `line`'s irregularities as specified
 * in the spec (components or levels, coherent rails, factor, band), up to
 * max; returns their number (0: a smooth line), or -1 with err (a CSV
 * source has no PSD). */
int mg_ss_irr_components(const mgSpec* s, int line, mgSSIrrComponent* c, int max, char* err,
                         size_t errsz);

/* Output PSD [unit^2/Hz, one-sided] of output `iy` at nf frequencies f [Hz]
 * under the ncomp independent components (each through the points of
 * vehicle `vehicle` on the component's line, at the vehicle's speed v > 0),
 * from the lev/gui inputs of ss (all three orders where present; an order
 * not among the inputs counts as zero: build ss with "*.lev*" and "*.gui*").
 * The profile PSD in time is S_t(f) = S(2 pi f / v) 2 pi / v. Returns
 * MG_OK, MG_ERR_INPUT, MG_ERR_MEMORY or as mg_ss_freqresp. */
int mg_ss_output_psd(const mgStateSpace* ss, int iy, int vehicle, double v, int ncomp,
                     const mgSSIrrComponent* comp, int nf, const double* f, double* psd,
                     char* err, size_t errsz);

#ifdef __cplusplus
}
#endif
#endif
