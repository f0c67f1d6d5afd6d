/* Registry of controller types (type objects, control.h). */
#include <stdio.h>
#include <string.h>

#include "maglev/control.h"

extern const mgControllerType mg_controller_pd_ia;
extern const mgControllerType mg_controller_observer_pd;
extern const mgControllerType mg_controller_mpc;
extern const mgControllerType mg_controller_pid;
extern const mgControllerType mg_controller_pid_current;
extern const mgControllerType mg_controller_preview_lqr;

static const mgControllerType* const registry[] = {
    &mg_controller_pd_ia,
    &mg_controller_observer_pd,
    &mg_controller_mpc,
    &mg_controller_pid,
    &mg_controller_pid_current,
    &mg_controller_preview_lqr,
};
#define NREG ((int)(sizeof(registry) / sizeof(registry[0])))

/* registry names, NULL-terminated, in registry order (checked by the
 * conformance test against the tables) */
static const char* const names[NREG + 1] = {"pd_ia", "observer_pd", "mpc", "pid", "pid_current",
                                            "preview_lqr", NULL};

int mg_controller_type_count(void) { return NREG; }

const mgControllerType* mg_controller_type_get(int k) {
  return k >= 0 && k < NREG ? registry[k] : NULL;
}

const mgControllerType* mg_controller_type_find(const char* name) {
  for (int i = 0; i < NREG; i++)
    if (strcmp(registry[i]->name, name) == 0) return registry[i];
  return NULL;
}

const char* const* mg_controller_type_names(void) { return names; }

int mg_controller_param_index(const mgControllerType* type, const char* key) {
  for (int i = 0; i < type->nparam; i++)
    if (strcmp(type->param[i].key, key) == 0) return i;
  return -1;
}

int mg_controller_unit_init(mgControllerUnit* c, const mgControllerType* type,
                            const double* param, const mgMagnetUnit* mag, int* bad, char* msg,
                            size_t msgsz) {
  memset(c, 0, sizeof(*c));
  *bad = -1;
  if (!type || type->nparam > MG_CTRL_PARAM_MAX) {
    snprintf(msg, msgsz, "invalid controller type");
    return -1;
  }
  if (!(type->drives & mag->type->drive)) {
    snprintf(msg, msgsz, "controller %s cannot drive magnet model %s (it needs %s)", type->name,
             mag->type->name,
             mag->type->drive == MG_DRIVE_DVOLTAGE ? "a voltage fluctuation" : "a coil voltage");
    return -1;
  }
  c->type = type;
  for (int i = 0; i < type->nparam; i++) c->param[i] = param[i];
  return type->compile ? type->compile(c, mag, bad, msg, msgsz) : 0;
}

void mg_controller_unit_release(mgControllerUnit* c) {
  if (c && c->type && c->type->free && c->data) c->type->free(c);
  if (c) c->data = NULL;
}
