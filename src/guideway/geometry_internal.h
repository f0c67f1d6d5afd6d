/* Compiled track geometry. */
#ifndef MAGLEV_GUIDEWAY_GEOMETRY_INTERNAL_H
#define MAGLEV_GUIDEWAY_GEOMETRY_INTERNAL_H

#include "maglev/track_geometry.h"

typedef struct mgiGeomH {
  double s0, len;         /* m, start chainage and length */
  double k0, dk;          /* 1/m, 1/m^2: curvature k(t) = k0 + dk t */
  double x0, y0, th0;     /* start point and heading */
} mgiGeomH;

typedef struct mgiGeomV {
  double s0, len;         /* m */
  double z0, g0, c;       /* start height, start grade, d2z/ds2 */
} mgiGeomV;

struct mgGeometry {
  int nh, nv, nramp;
  mgiGeomH* h;            /* (nh) */
  mgiGeomV* v;            /* (nv + 1): the last entry continues the end grade */
  mgGeomRamp* ramp;       /* (nramp) */
};

#endif
