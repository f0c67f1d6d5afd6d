/* maglev CLI: the state-space part of `maglev linear`: B, C, D with named
 * inputs and outputs (text and .mat), Bode diagrams and output PSDs
 * (docs/linear-analysis.md). */
#ifndef MAGLEV_TOOLS_LINEAR_SS_H
#define MAGLEV_TOOLS_LINEAR_SS_H

#include "maglev/data.h"
#include "maglev/model.h"
#include "maglev/spec.h"

#define MG_SS_CLI_MAX 32 /* patterns, Bode pairs and PSD channels per option */

typedef struct mgSSCli {
  int nin, nout, nbode, npsd;
  const char* in[MG_SS_CLI_MAX + 2];  /* input patterns (+ the Bode/PSD ones) */
  const char* out[MG_SS_CLI_MAX + 2]; /* output patterns */
  const char* bode[MG_SS_CLI_MAX];    /* "INPUT:OUTPUT" */
  const char* psd[MG_SS_CLI_MAX];     /* output channels */
  double fmin, fmax;                  /* Hz */
  int nfreq;
  const char* bode_out;  /* CSV */
  const char* bode_plot; /* PNG/SVG/PDF or NULL */
  const char* psd_out;
  const char* psd_plot;
  const char* psd_vehicle; /* NULL: the first */
} mgSSCli;

/* Defaults (0.1 .. 100 Hz, 400 frequencies, bode.csv, psd.csv). */
void mg_ss_cli_default(mgSSCli* o);

/* Take one option of argv at *i (advancing *i past its value): 1 taken,
 * 0 not one of these, -1 usage error (printed). */
int mg_ss_cli_take(int argc, char** argv, int* i, mgSSCli* o);

/* 1 when any of the options asks for the state space. */
int mg_ss_cli_wanted(const mgSSCli* o);

/* Build the state space about d->x and write what was asked: matrices into
 * matdir (NULL: none; B.txt, C.txt, D.txt, inputs.txt, outputs.txt,
 * linear.mat), the Bode CSV/plot, the PSD CSV/plot. Messages on stderr.
 * Returns a CLI exit code. A is written as given (the report's). */
int mg_ss_cli_run(const mgModel* m, const mgSpec* spec, mgData* d, const double* A,
                  const mgSSCli* o, const char* matdir);

#endif
