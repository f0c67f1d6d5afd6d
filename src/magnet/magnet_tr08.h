/* TR08 magnet types (tr08_coarse, tr08_fine), internal: the shared
 * parameter table, the kernel parameters of a unit, the per-data workspace
 * and the hooks both types share. The kernels are include/maglev/tr08_magnet.h;
 * the point layout and the gap measurement units are docs/tr08-validation.md §2. */
#ifndef MAGLEV_SRC_MAGNET_MAGNET_TR08_H
#define MAGLEV_SRC_MAGNET_MAGNET_TR08_H

#include <stddef.h>

#include "maglev/magnet.h"
#include "maglev/tr08_magnet.h"

/* parameter indices (the order of mg_tr08_type_param) */
enum {
  TR_SIDES, TR_TURNS, TR_RPOLE, TR_TEDDY, TR_IREF, TR_TAU, TR_WPOLE, TR_WCORE, TR_LCORE,
  TR_HCORE, TR_HYOKE, TR_HSTATOR, TR_LSTATOR, TR_SLOTP, TR_SLOTW, TR_HFRINGE, TR_HLEAK,
  TR_MUR, TR_BUILTIN, TR_NEWTON, TR_NP
};

/* constants (mgMagnetUnit.cst) */
/* TC_I0 + g: nominal magnetizing current of group g (A), the current that
 * gives the group its share n_g F0 at S0 (coarse kernel) */
enum { TC_FINE, TC_BOW, TC_NF, TC_NG, TC_I0, TC_N = TC_I0 + 3 };

#define TR_MAXF 14 /* poles of a bow magnet */
#define TR_MAXG 3  /* coil groups of a bow magnet */

extern const mgMagnetParam mg_tr08_type_param[TR_NP];

/* table parameters: the B-H curves of the magnet iron and the stator packs */
enum { TT_BH, TT_BH_STATOR, TT_N };
#define TR_BH_MAX 64 /* rows of a B-H table */
extern const mgMagnetTableParam mg_tr08_type_table[TT_N];

/* the columns H, B of the unit's B-H tables (kernel parameters point here) */
typedef struct mgTr08BHCols {
  double H[2][TR_BH_MAX], B[2][TR_BH_MAX];
} mgTr08BHCols;

/* per-data workspace: the kernel and its last static solution, so that
 * deriv() after force() at the same currents and gaps reuses it */
typedef struct mgTr08Work {
  int fine, nf, ng, npt;         /* kernel kind, force points, groups, unit points */
  int group[TR_MAXF];         /* group of each force point (coarse: g) */
  mgTr08Fine* kf;
  mgTr08Coarse* kc;
  const double* Ge;           /* (ng) A/V */
  double R[TR_MAXG];          /* Ohm, group resistances */
  double sides;
  int valid;                  /* the cache below holds a solution */
  double Im[TR_MAXG], s[TR_MAXF];
  double force[TR_MAXF];      /* N, one side */
  double L[TR_MAXG * TR_MAXG], dpsi[TR_MAXG * TR_MAXF];
  double work[TR_MAXG * TR_MAXG];
} mgTr08Work;

/* Kernel parameters of unit u (fine: 1 per-pole model); group map static;
 * the B-H curves from the unit's tables (their columns in cols, which must
 * outlive p) or the kernel's defaults. Returns 0, or -1 for a table of more
 * than TR_BH_MAX rows. */
int mg_tr08_unit_params(const mgMagnetUnit* u, int fine, int bow, mgTr08MagnetParams* p,
                        mgTr08BHCols* cols);

/* compile() of both types: layout from npoint, I0 from F0, ncoil, i_nom, u_nom */
int mg_tr08_compile(mgMagnetUnit* u, int fine, int* bad, char* msg, size_t n);

int mg_tr08_work_create(const mgMagnetUnit* u, void** work);
void mg_tr08_work_free(void* work);

/* the kernel's static solution at the unit's currents Im and the kinematics
 * (cached); 0, 1 (gap closed), < 0 failure */
int mg_tr08_solve(mgTr08Work* w, const double* Im, const mgMagnetKin* kin);

int mg_tr08_nstate(const mgMagnetUnit* u);
const char* mg_tr08_state_name(const mgMagnetUnit* u, int k);
void mg_tr08_init(const mgMagnetUnit* u, double* z);
void mg_tr08_current(const mgMagnetUnit* u, const double* z, double* cur);
int mg_tr08_force(const mgMagnetUnit* u, double t, const mgMagnetKin* kin, const double* z,
                  double* fa, double* fl);
int mg_tr08_deriv(const mgMagnetUnit* u, double t, const mgMagnetKin* kin, const double* z,
                  const mgCoilDrive* drive, double* zdot);
void mg_tr08_channels(const mgMagnetUnit* u, double t, const mgMagnetKin* kin, const double* z,
                      double* out);
void mg_tr08_nominal(const mgMagnetUnit* u, double* fa0);
int mg_tr08_sensor_point(const mgMagnetUnit* u, int coil);
int mg_tr08_coil_model(const mgMagnetUnit* u, int coil, mgCoilModel* out);

#define MG_TR08_NCHANNEL (2 * TR_MAXG)
extern const mgMagnetChannel mg_tr08_channel_list[MG_TR08_NCHANNEL];

#endif
