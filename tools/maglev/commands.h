/* maglev CLI: subcommands. Each returns the process exit code (see docs/cli.md). */
#ifndef MAGLEV_TOOLS_COMMANDS_H
#define MAGLEV_TOOLS_COMMANDS_H

/* exit codes */
#define MG_EXIT_OK 0
#define MG_EXIT_USAGE 2       /* bad command line */
#define MG_EXIT_INPUT 3       /* invalid model or input file */
#define MG_EXIT_RUN 4         /* the simulation stopped on a failure (status in summary.json) */
#define MG_EXIT_IO 5          /* output could not be written */

int cmd_check(int argc, char** argv);
int cmd_run(int argc, char** argv);
int cmd_linear(int argc, char** argv);
int cmd_sweep(int argc, char** argv);
int cmd_irregularity(int argc, char** argv);
int cmd_psd(int argc, char** argv);
int cmd_channels(int argc, char** argv);
int cmd_plot(int argc, char** argv);
int cmd_modes(int argc, char** argv);

#endif
