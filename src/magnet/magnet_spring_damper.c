/* Spring-damper magnet: F = F0 + kp (S - S0) + cp dS/dt (seed 004 §29.6.1). */
#include <stdio.h>

#include "maglev/magnet.h"

enum { P_KP, P_CP, NP };

static const mgMagnetParam params[NP] = {
    [P_KP] = {"kp", "N/m", 0, MG_PARAM_REQUIRED | MG_PARAM_NONNEG, "spring constant"},
    [P_CP] = {"cp", "N s/m", 0, MG_PARAM_NONNEG, "damper constant"},
};

static int validate(const mgSpecMagnet* mag, int* bad, char* msg, size_t n) {
  (void)mag;
  (void)msg;
  (void)n;
  *bad = -1;
  return 0;
}

static int nstate(const mgSpecMagnet* mag) {
  (void)mag;
  return 0;
}

static int force(const mgSpecMagnet* mag, double t, const mgMagnetKin* kin, const double* z,
                 double* fa, double* fl) {
  (void)t;
  (void)z;
  for (int i = 0; i < mag->npoint; i++) {
    fa[i] = mag->F0 + mag->param[P_KP] * (kin[i].gap - mag->S0) + mag->param[P_CP] * kin[i].gapdot;
    fl[i] = 0;
  }
  return 0;
}

const mgMagnetType mg_magnet_spring_damper = {
    .name = "spring_damper",
    .doc = "linear spring-damper magnet F = F0 + kp (S - S0) + cp dS/dt",
    .nparam = NP,
    .param = params,
    .min_points = 1,
    .max_points = 1 << 20,
    .validate = validate,
    .nstate = nstate,
    .force = force,
};
