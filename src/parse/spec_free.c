/* Freeing a spec and the spec's string arena. */
#include <stdlib.h>
#include <string.h>

#include "parse/spec_internal.h"
#include "maglev/irregularity.h"
#include "maglev/spec.h"
#include "maglev/structure.h"
#include "maglev/track_geometry.h"

const char* mg_load_arena_str(mgSpec* spec, const char* s) {
  mgSpecArena* a = spec->arena;
  if (!a) {
    a = calloc(1, sizeof(*a));
    if (!a) return NULL;
    spec->arena = a;
  }
  for (int i = 0; i < a->n; i++)
    if (strcmp(a->str[i], s) == 0) return a->str[i];
  if (a->n == a->cap) {
    int cap = a->cap ? 2 * a->cap : 8;
    char** ns = realloc(a->str, (size_t)cap * sizeof(char*));
    if (!ns) return NULL;
    a->str = ns;
    a->cap = cap;
  }
  size_t len = strlen(s) + 1;
  char* d = malloc(len);
  if (!d) return NULL;
  memcpy(d, s, len);
  a->str[a->n++] = d;
  return d;
}

void mg_spec_free(mgSpec* spec) {
  if (!spec) return;
  free(spec->file);
  for (int i = 0; i < spec->nparam; i++) free(spec->param_name[i]);
  free(spec->param_name);
  free(spec->param_value);
  free(spec->body);
  free(spec->conn);
  for (int i = 0; i < spec->nmag; i++) {
    free(spec->mag[i].point);
    free(spec->mag[i].point_name);
    for (int t = 0; t < MG_MAGNET_TABLE_MAX; t++) free(spec->mag[i].table[t]);
  }
  free(spec->mag);
  for (int i = 0; i < spec->ncontact; i++) free(spec->contact[i].point);
  free(spec->contact);
  free(spec->comfort);
  for (int i = 0; i < spec->nvehicle; i++) {
    free(spec->vehicle[i].profile_t);
    free(spec->vehicle[i].profile_v);
  }
  free(spec->vehicle);
  free(spec->group_name);
  for (int i = 0; i < spec->nprop; i++) free(spec->prop[i].mag);
  free(spec->prop);
  for (int i = 0; i < spec->nres; i++) free(spec->res[i].mag);
  free(spec->res);
  for (int i = 0; i < spec->ndist; i++) {
    free(spec->dist[i].tab_t);
    free(spec->dist[i].tab_g);
  }
  free(spec->dist);
  free(spec->ccc.seg);
  free(spec->ccc.stop);
  for (int i = 0; spec->track.line && i < spec->track.nline; i++)
    if (spec->track.line[i].irr) {
      mg_irr_rails_spec_free(spec->track.line[i].irr);
      free(spec->track.line[i].irr);
    }
  free(spec->track.line);
  free(spec->track.structure); /* an mgStructSpec owns no memory */
  mg_geom_spec_free(spec->track.geometry);
  for (int i = 0; i < spec->scenario.nchannel; i++) free(spec->scenario.channel[i]);
  free(spec->scenario.channel);
  free(spec->scenario.channel_loc);
  mgSpecArena* a = spec->arena;
  if (a) {
    for (int i = 0; i < a->n; i++) free(a->str[i]);
    free(a->str);
    mg_bind_free(a->bind);
    free(a);
  }
  free(spec);
}

int mg_spec_body_find(const mgSpec* spec, const char* name) {
  if (!spec || !name) return -1;
  for (int i = 0; i < spec->nbody; i++)
    if (strcmp(spec->body[i].name, name) == 0) return i;
  return -1;
}
