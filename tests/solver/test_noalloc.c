/* No allocation inside the time loop: malloc/calloc/realloc are counted
 * (interposed; glibc, not under ASan) between the 10th and the last output
 * sample of runs with the CVODE driver (bogie with single-pole magnets and
 * contacts), the monolithic coupling (EMS magnet over a flexible span) and
 * the partitioned coupling (Newmark + CVODE, Newmark + PIM), the
 * exponential Runge-Kutta stepper (sprung mass on its modal beam), free
 * vehicles (a seed-002 section with its LSM and control centre; a free
 * vehicle over a span, partitioned), and over 10 000 evaluations of the
 * model equations. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/model.h"
#include "maglev/sim.h"
#include "maglev/status.h"

#include "alloc_count.h"

typedef struct {
  long samples, at10, last;
} Count;

static int sample(const mgModel* m, const mgData* d, void* ctx) {
  (void)m;
  (void)d;
  Count* c = ctx;
  c->samples++;
  if (c->samples == 10) c->at10 = mg_nalloc;
  c->last = mg_nalloc;
  return 0;
}

static void loop(const char* label, const char* path, int nset, const char** set, int coupling,
                 int vehint, int method) {
  char err[1024], msg[512];
  mgSpec* s = mg_spec_load(path, nset, set, err, sizeof(err));
  if (!s) {
    printf("FAIL %s: %s\n", path, err);
    check_true("load", 0);
    return;
  }
  if (coupling >= 0) {
    s->solver.coupling = coupling;
    s->solver.vehicle_integrator = vehint;
    s->solver.dt = 5e-4; /* divides the output interval of these models */
  }
  if (method >= 0) s->solver.method = method;
  mgModel* m = mg_compile(s, err, sizeof(err));
  mg_spec_free(s);
  mgData* d = m ? mg_data_create(m) : NULL;
  if (!d) {
    printf("FAIL compile %s: %s\n", path, err);
    check_true("compile", 0);
    mg_model_free(m);
    return;
  }
  mgSimOptions o;
  mg_sim_options_default(m, &o);
  Count c = {0, 0, 0};
  mgSimStats st;
  int r = mg_simulate(m, d, &o, sample, &c, &st, msg, sizeof(msg));
  char what[256];
  snprintf(what, sizeof(what), "%s: run succeeds (%s)", label, mg_status_key(r));
  check_true(what, r >= 0 && c.samples > 100);
  snprintf(what, sizeof(what), "%s: allocations between sample 10 and sample %ld (%ld steps)",
           label, c.samples, st.steps + st.cpl_steps);
#ifdef MG_COUNT_ALLOC
  check_abs(what, (double)(c.last - c.at10), 0, 0);
#else
  printf("SKIP %s (allocator owned by the sanitizer)\n", what);
#endif
  /* 10 000 evaluations of the equations */
  long before = mg_nalloc;
  for (int i = 0; i < 10000; i++) mg_eval(m, d, 0.001 * i, d->x, d->xdot);
  snprintf(what, sizeof(what), "%s: allocations in 10000 evaluations", label);
#ifdef MG_COUNT_ALLOC
  check_abs(what, (double)(mg_nalloc - before), 0, 0);
#else
  (void)before;
#endif
  mg_data_free(d);
  mg_model_free(m);
}

int main(void) {
  const char* bog[] = {"Ul_v=400"};
  loop("bogie (CVODE, single-pole magnets, contacts)", MG_SOURCE_DIR "/models/um/bogie_6dof.yaml",
       1, bog, -1, 0, -1);
  loop("EMS over a span (monolithic)", MG_SOURCE_DIR "/models/validation/ems_span.yaml", 0, NULL,
       MG_COUPLING_MONOLITHIC, 0, -1);
  loop("EMS over a span (partitioned, CVODE)", MG_SOURCE_DIR "/models/validation/ems_span.yaml", 0,
       NULL, MG_COUPLING_PARTITIONED, MG_VEHINT_CVODE, -1);
  loop("sprung mass (partitioned, PIM)", MG_SOURCE_DIR "/models/validation/sprung_mass_biggs.yaml",
       0, NULL, MG_COUPLING_PARTITIONED, MG_VEHINT_PIM, -1);
  loop("sprung mass (monolithic, exp)", MG_SOURCE_DIR "/models/validation/sprung_mass_biggs.yaml",
       0, NULL, MG_COUPLING_MONOLITHIC, 0, MG_METHOD_EXP);
  loop("free section: LSM, control centre, em_circuit magnets (CVODE)",
       MG_SOURCE_DIR "/models/longitudinal/section.yaml", 0, NULL, -1, 0, -1);
  loop("free vehicle over a span (partitioned, CVODE)",
       MG_SOURCE_DIR "/tests/data/models/lon_span.yaml", 0, NULL, MG_COUPLING_PARTITIONED,
       MG_VEHINT_CVODE, -1);
  return mg_check_done();
}
