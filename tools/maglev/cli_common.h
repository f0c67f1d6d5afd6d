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
 * (only one), else an unknown option (with the closest of the
 * NULL-terminated list `known`, may be NULL, as a hint; a known option here
 * lacks its value). Prints the error; returns 0 or -1. */
int mg_cli_take_model(const char* cmd, const char* arg, mgCliModelOpts* o,
                      const char* const* known);

/* The error for an argument starting with '-' that no branch took (as
 * mg_cli_take_model). */
void mg_cli_bad_option(const char* cmd, const char* arg, const char* const* known);

/* Parse a double option value; prints an error and returns -1 if malformed. */
int mg_cli_double(const char* opt, const char* s, double* out);

/* A number > 0 (durations, rates): prints `maglev CMD: OPT: must be a
 * number > 0 (got S)` and returns -1 otherwise. */
int mg_cli_positive(const char* cmd, const char* opt, const char* s, double* out);

/* --format csv|hdf5|mat[,...]: the mask, or an error printed (also for a
 * format this build lacks) and -1. */
int mg_cli_format(const char* cmd, const char* s, unsigned* mask);

/* "did you mean" for a channel name of a model: prints ` (did you mean
 * 'X'?)` or nothing into buf. */
struct mgModel;
void mg_cli_channel_hint(const struct mgModel* m, const char* name, char* buf, size_t bufsz);

/* The same for a model-file parameter name. */
void mg_cli_param_hint(const struct mgModel* m, const char* name, char* buf, size_t bufsz);

/* SIGINT and SIGTERM set mg_cli_signal (the signal number) instead of
 * ending the process, once: a second one ends it. A run reads the flag after
 * every step (mgSimOptions.interrupt) and ends with status interrupted. */
#include <signal.h>
extern volatile sig_atomic_t mg_cli_signal;
void mg_cli_catch_signals(void);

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
