/* maglev: the natural modes of a guideway structure (maglev modes MODEL):
 * K phi = w^2 M phi (LAPACK dsbgv on the band matrices of structure.h), the
 * modal damping ratio phi^T C phi / (2 w phi^T M phi) (exact for Rayleigh or
 * modal damping), and per mode, from its shape sampled along one line
 * (vertical z down and lateral y of structure.h, scaled to a unit largest
 * displacement, signed so that int phi ds >= 0):
 *   modal mass       m_i = phi^T M phi of the scaled shape, kg;
 *   participation    G_i = int phi ds / int phi^2 ds (a uniformly
 *                    distributed load along the line: 4/pi for the first
 *                    mode of a simply supported span);
 *   effective mass   (int phi ds)^2 / (L int phi^2 ds), the fraction of a
 *                    uniform line mass that moves with the mode (8/pi^2 for
 *                    the first mode of a simply supported span).
 * The direction (vertical or lateral) of the larger sampled displacement is
 * the one used; docs/linear-analysis.md, "Structure modes". */
#ifndef MAGLEV_STRUCT_MODES_H
#define MAGLEV_STRUCT_MODES_H

#include <stddef.h>

#include "maglev/structure.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mgStructModeInfo {
  double omega;          /* rad/s */
  double freq_hz;        /* Hz */
  double damping;        /* modal damping ratio */
  int kind;              /* mgtModeKind of structure.h (vertical, lateral, torsion, axial) */
  int dir;               /* 0: vertical, 1: lateral shape used for the indices below */
  double modal_mass;     /* kg, for a unit largest displacement of the line (NaN: no motion there) */
  double participation;  /* 1, int phi / int phi^2 */
  double eff_mass;       /* 1, (int phi)^2 / (L int phi^2) */
} mgStructModeInfo;

typedef struct mgStructModes {
  int nmode;             /* modes kept (lowest first) */
  int ns;                /* samples along the line */
  int line;              /* the line sampled */
  mgStructModeInfo* mode;/* (nmode) */
  double* s;             /* (ns) m, chainage from the structure origin */
  double* z;             /* (nmode x ns) vertical shape, structure axes (down), scaled */
  double* y;             /* (nmode x ns) lateral shape (right), scaled */
} mgStructModes;

/* The lowest nmax modes (nmax <= 0: all) of st with their shapes on line
 * `line` sampled at ns >= 3 equally spaced points. Returns MG_OK,
 * MG_ERR_INPUT, MG_ERR_MEMORY or MG_ERR_LAPACK (message in err). */
int mg_struct_modes_compute(const mgStructure* st, int line, int nmax, int ns, mgStructModes** out,
                            char* err, size_t errsz);

/* Free (NULL allowed). */
void mg_struct_modes_free(mgStructModes* md);

#ifdef __cplusplus
}
#endif
#endif
