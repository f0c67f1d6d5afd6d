/* Internal layout of a compiled structure and its type objects. */
#ifndef MAGLEV_GUIDEWAY_STRUCTURE_IMPL_H
#define MAGLEV_GUIDEWAY_STRUCTURE_IMPL_H

#include <stddef.h>

#include "maglev/structure.h"

/* Type object: point kernels and integral kernels over [x1, x2] (inside the
 * structure); the public functions clip and dispatch. */
typedef struct mgStructType {
  const char* name;
  // value, d/dx, d2/dx2 of line displacement at x (0 <= x <= length)
  void (*point)(const mgStructure* st, int line, double x, const double* Y, double z[3],
                double y[3]);
  // integral over [x1, x2] of the line displacement (vertical *iz, lateral *iy)
  void (*integral)(const mgStructure* st, int line, double x1, double x2, const double* Y,
                   double* iz, double* iy);
  // point() of three DOF vectors at once (NULL: three point() calls)
  void (*point3)(const mgStructure* st, int line, double x, const double* const Y[3],
                 double z[3][3], double y[3][3]);
  // add the force of a point load at x
  void (*load_point)(const mgStructure* st, int line, double x, double Fz, double Fy, double* f);
  // add the force of a uniform load (N/m) over [x1, x2]
  void (*load_uniform)(const mgStructure* st, int line, double x1, double x2, double qz, double qy,
                       double* f);
} mgStructType;

extern const mgStructType mg_struct_type_modal;
extern const mgStructType mg_struct_type_fe;

typedef char mgDofName[24];

struct mgStructure {
  const mgStructType* type;
  mgtStructKind kind;
  char name[MG_STRUCT_NAMELEN];
  int ndof, kd, ldab;
  double *M, *C, *K;   // (ldab x ndof) band storage
  mgDofName* dofname;  // (ndof)
  int nfreq;
  double* omega;       // (nfreq) rad/s ascending
  int* modekind;       // (nfreq) mgtModeKind
  double alpha, beta;  // Rayleigh coefficients (FE)
  double length;       // m
  int nline;
  mgStructLine line[MG_STRUCT_MAXLINE];
  int nout;
  mgStructOutput out[MG_STRUCT_MAXOUT];
  // modal spans
  int ring;  // recycled spans (seed 003)
  int nspan;
  double span_x0[MG_STRUCT_MAXSPAN + 1];  // m, span start chainages (+ end)
  double span_L[MG_STRUCT_MAXSPAN];
  int span_nm[MG_STRUCT_MAXSPAN];
  int span_off[MG_STRUCT_MAXSPAN];  // first DOF of each span
  // FE girder
  int nnode;
  double* node_x;  // (nnode) m
  int* eq;         // (nnode x 6) equation number of each node DOF, -1 = restrained
  int nfull;       // number of FE equations (before reduction)
  int nred;        // 0, or number of retained modes
  double* phi;     // (nfull x nred) mass-normalised mode shapes, column major
};

int mg_struct_compile_modal(const mgStructSpec* spec, mgStructure* st, char* err, size_t errsz);
int mg_struct_compile_fe(const mgStructSpec* spec, mgStructure* st, char* err, size_t errsz);

#endif
