/* Registry of magnet models (type objects, magnet.h). */
#include <stdio.h>
#include <string.h>

#include "maglev/magnet.h"

extern const mgMagnetType mg_magnet_spring_damper;
extern const mgMagnetType mg_magnet_single_pole;
extern const mgMagnetType mg_magnet_linear_ems;
extern const mgMagnetType mg_magnet_u_shaped_a;
extern const mgMagnetType mg_magnet_u_shaped_b;
extern const mgMagnetType mg_magnet_sc_hybrid;
extern const mgMagnetType mg_magnet_tr08_coarse;
extern const mgMagnetType mg_magnet_tr08_fine;
extern const mgMagnetType mg_magnet_em_circuit;

static const mgMagnetType* const registry[] = {
    &mg_magnet_spring_damper, &mg_magnet_single_pole, &mg_magnet_linear_ems,
    &mg_magnet_u_shaped_a,    &mg_magnet_u_shaped_b,  &mg_magnet_sc_hybrid,
    &mg_magnet_tr08_coarse,   &mg_magnet_tr08_fine,
    &mg_magnet_em_circuit,
};
#define NREG ((int)(sizeof(registry) / sizeof(registry[0])))

/* registry names, NULL-terminated, in registry order (checked by the
 * conformance test against the tables) */
static const char* const names[NREG + 1] = {
    "spring_damper", "single_pole", "linear_ems", "u_shaped_a", "u_shaped_b", "sc_hybrid",
    "tr08_coarse",   "tr08_fine",   "em_circuit",  NULL,
};

int mg_magnet_type_count(void) { return NREG; }

const mgMagnetType* mg_magnet_type_get(int k) { return k >= 0 && k < NREG ? registry[k] : NULL; }

const mgMagnetType* mg_magnet_type_find(const char* name) {
  for (int i = 0; i < NREG; i++)
    if (strcmp(registry[i]->name, name) == 0) return registry[i];
  return NULL;
}

const char* const* mg_magnet_type_names(void) { return names; }

int mg_magnet_sensor_point(const mgMagnetUnit* u, int coil) {
  if (u->type && u->type->sensor_point) return u->type->sensor_point(u, coil);
  return u->ncoil == u->npoint && coil >= 0 && coil < u->npoint ? coil : 0;
}

int mg_magnet_param_index(const mgMagnetType* type, const char* key) {
  for (int i = 0; i < type->nparam; i++)
    if (strcmp(type->param[i].key, key) == 0) return i;
  return -1;
}

int mg_magnet_unit_init(mgMagnetUnit* u, const mgMagnetType* type, int npoint, double S0,
                        double F0, const double* param, int* bad, char* msg, size_t msgsz) {
  return mg_magnet_unit_init_tables(u, type, npoint, S0, F0, param, NULL, bad, msg, msgsz);
}

int mg_magnet_unit_init_tables(mgMagnetUnit* u, const mgMagnetType* type, int npoint, double S0,
                               double F0, const double* param, const mgMagnetTable* table,
                               int* bad, char* msg, size_t msgsz) {
  memset(u, 0, sizeof(*u));
  *bad = -1;
  if (!type || type->nparam > MG_MAGNET_PARAM_MAX || type->ntable < 0 ||
      type->ntable > MG_MAGNET_TABLE_MAX) {
    snprintf(msg, msgsz, "invalid magnet type");
    return -1;
  }
  u->type = type;
  u->npoint = npoint;
  u->S0 = S0;
  u->F0 = F0;
  for (int i = 0; i < type->nparam; i++) u->param[i] = param[i];
  for (int i = 0; table && i < type->ntable; i++) u->table[i] = table[i];
  return type->compile ? type->compile(u, bad, msg, msgsz) : 0;
}

int mg_magnet_table_index(const mgMagnetType* type, const char* key) {
  for (int i = 0; i < type->ntable; i++)
    if (strcmp(type->table[i].key, key) == 0) return i;
  return -1;
}
