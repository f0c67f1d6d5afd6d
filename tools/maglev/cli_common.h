/* maglev CLI: shared option handling. */
#ifndef MAGLEV_TOOLS_CLI_COMMON_H
#define MAGLEV_TOOLS_CLI_COMMON_H

#include <stddef.h>

#define MG_CLI_MAX_SET 256

/* Options every model-reading subcommand accepts. */
typedef struct mgCliModelOpts {
  const char* model;        /* MODEL file */
  int nset;
  const char* set[MG_CLI_MAX_SET]; /* --set name=value */
} mgCliModelOpts;

/* If argv[*i] is --set (or --set=...), consume it into o and return 1; on a
 * malformed value print an error and return -1; otherwise return 0. */
int mg_cli_take_set(int argc, char** argv, int* i, mgCliModelOpts* o);

/* An argument that is not a known option of command `cmd`: the MODEL
 * (only one), else an unknown option. Prints the error; returns 0 or -1. */
int mg_cli_take_model(const char* cmd, const char* arg, mgCliModelOpts* o);

/* Parse a double option value; prints an error and returns -1 if malformed. */
int mg_cli_double(const char* opt, const char* s, double* out);

/* Monotonic wall clock in seconds. */
double mg_cli_now(void);

/* Progress bar on stderr when it is a terminal and the run takes over a second. */
typedef struct mgProgress {
  double t0_wall, last_draw;
  double t_end;
  int active, enabled;
} mgProgress;
void mg_progress_init(mgProgress* p, double t_end);
void mg_progress_update(mgProgress* p, double t);
void mg_progress_done(mgProgress* p);

#endif
