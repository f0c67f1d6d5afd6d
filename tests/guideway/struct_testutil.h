/* Shared builders for the structure tests. */
#ifndef MAGLEV_TESTS_STRUCT_TESTUTIL_H
#define MAGLEV_TESTS_STRUCT_TESTUTIL_H

#include <math.h>
#include <string.h>

#include "maglev/structure.h"

/* Biggs beam (Biggs 1964, Fryba 1972 example) */
#define BIGGS_L 25.0
#define BIGGS_E 2.87e9
#define BIGGS_I 2.9
#define BIGGS_M 2303.0
#define BIGGS_P (5750.0 * 9.81)

static inline void biggs_modal(mgStructSpec* sp, int nmodes) {
  mg_struct_spec_default(sp);
  sp->kind = MG_STRUCT_MODAL_SPANS;
  sp->nspan = 1;
  sp->span[0].length = BIGGS_L;
  sp->span[0].EI = BIGGS_E * BIGGS_I;
  sp->span[0].mass = BIGGS_M;
  sp->span[0].nmodes = nmodes;
  sp->nout = 1;
  strcpy(sp->out[0].name, "mid");
  sp->out[0].s = 0.5 * BIGGS_L;
}

/* uniform section with mass per length m (A = 1 m^2, rho = m) */
static inline void uniform_section(mgStructSection* s, double E, double Iy, double Iz, double J,
                                   double G, double m) {
  memset(s, 0, sizeof(*s));
  s->A = 1.0, s->Iy = Iy, s->Iz = Iz, s->J = J, s->E = E, s->G = G, s->rho = m;
}

static inline void biggs_fe(mgStructSpec* sp, int nelem) {
  mg_struct_spec_default(sp);
  sp->kind = MG_STRUCT_FE_GIRDER;
  sp->nspan = 1;
  sp->span[0].length = BIGGS_L;
  sp->element_length = BIGGS_L / nelem;
  sp->nsec = 1;
  uniform_section(&sp->sec[0], BIGGS_E, BIGGS_I, 1.7 * BIGGS_I, 3.1, 1.2e9, BIGGS_M);
  mg_struct_spec_span_supports(sp);
  sp->damping.explicit_ab = 1;  // undamped
  sp->nout = 1;
  strcpy(sp->out[0].name, "mid");
  sp->out[0].s = 0.5 * BIGGS_L;
}

#endif
