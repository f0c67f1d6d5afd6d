/* YAML loaders of irregularity specs (schema: docs/track-format.md).
 * The node-level parsers serve the model loader (`track: irregularities:`);
 * the file loader serves `maglev irregularity SPEC.yaml`. Errors are
 * `file:line:column: key: message`. */
#ifndef MAGLEV_GUIDEWAY_IRREGULARITY_YAML_H
#define MAGLEV_GUIDEWAY_IRREGULARITY_YAML_H

#include <stddef.h>

#include "io/expr.h"
#include "io/ynode.h"
#include "maglev/irregularity.h"

/* Parse one profile spec from a map (keys model, parameters, lambda_min, ...).
 * params may be NULL (no parameters); relative table files are resolved
 * against base_dir (NULL: current directory). Returns 0 or -1. */
int mg_irr_spec_parse(mgYNode* map, const mgParamTable* params, const char* base_dir,
                      mgIrrSpec* out, char* err, size_t errsz);

/* Parse a rail set (the value of a `rails:` key). Returns 0 or -1. */
int mg_irr_rails_parse(mgYNode* map, const mgParamTable* params, const char* base_dir,
                       mgIrrRailSpec* out, char* err, size_t errsz);

/* A SPEC.yaml file: a single profile (root has `model`) or a rail set (root
 * has `rails`). */
typedef struct mgIrrFile {
  int is_rails;
  mgIrrSpec spec;
  mgIrrRailSpec rails;
  int has_length, has_seed; /* the file set length / seed */
} mgIrrFile;

/* Load a SPEC.yaml file. Returns 0, or -1 with the message in err. */
int mg_irr_file_load(const char* path, mgIrrFile* out, char* err, size_t errsz);

/* Free what a loaded file owns. */
void mg_irr_file_free(mgIrrFile* f);

#endif
