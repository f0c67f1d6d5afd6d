/* maglev: command-line interface. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"

typedef struct {
  const char* name;
  const char* summary;
  int (*fn)(int, char**);
} Command;

static const Command commands[] = {
    {"check", "validate a model (DOF, states, mass, static loads) or any other maglev file", cmd_check},
    {"run", "simulate a model; write timeseries.csv (or .h5, .mat) and summary.json", cmd_run},
    {"linear", "equilibrium, linearisation, eigenvalues, root locus", cmd_linear},
    {"irregularity", "synthesize a guideway irregularity from a PSD spec to CSV", cmd_irregularity},
    {"psd", "Welch PSD of an irregularity CSV or of a recorded channel, with a plot", cmd_psd},
    {"sweep", "parameter study: parallel runs over value lists; sweep.csv", cmd_sweep},
    {"channels", "list a model's output channels with unit and meaning", cmd_channels},
    {"modes", "natural modes of the guideway structure (frequencies, damping, shapes)", cmd_modes},
    {"plot", "plot recorded channels of one or more runs (PNG, SVG, PDF)", cmd_plot},
};
#define NCMD ((int)(sizeof(commands) / sizeof(commands[0])))

static void usage(FILE* f) {
  fprintf(f,
          "usage: maglev COMMAND [options]\n\n"
          "maglev simulates maglev vehicle-guideway dynamics from YAML model files.\n\n"
          "commands:\n");
  for (int i = 0; i < NCMD; i++) fprintf(f, "  %-14s %s\n", commands[i].name, commands[i].summary);
  fprintf(f,
          "\n'maglev COMMAND --help' describes a command; docs/cli.md all of them.\n"
          "'maglev --version' prints the version. Exit codes: 0 success, 2 usage,\n"
          "3 invalid input, 4 simulation failure (see summary.json), 5 output error.\n");
}

/* OpenBLAS: the matrices here are small; its threads only slow them down
 * (bench/README.md). MAGLEV_BLAS_THREADS=N overrides. */
void openblas_set_num_threads(int num_threads);

int main(int argc, char** argv) {
  /* a file size limit (ulimit -f) makes writes fail (EFBIG) instead of
   * killing the process, so that outputs are cleaned up and reported */
  signal(SIGXFSZ, SIG_IGN);
  const char* bt = getenv("MAGLEV_BLAS_THREADS");
  openblas_set_num_threads(bt ? atoi(bt) : 1);
  if (argc < 2 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? MG_EXIT_USAGE : MG_EXIT_OK;
  }
  if (strcmp(argv[1], "--version") == 0) {
    printf("maglev 0.1.0\n");
    return MG_EXIT_OK;
  }
  for (int i = 0; i < NCMD; i++)
    if (strcmp(argv[1], commands[i].name) == 0) return commands[i].fn(argc - 1, argv + 1);
  fprintf(stderr, "maglev: unknown command '%s'\n\n", argv[1]);
  usage(stderr);
  return MG_EXIT_USAGE;
}
