/* maglev: the whole public API in one include.
 *
 * Tiers: spec.h (the editable description, mg_spec_load) -> model.h
 * (mg_compile: the immutable model) -> data.h (run-time data, the forward
 * pass) -> sim.h (time simulation); toolkits: structure.h, irregularity.h,
 * track_geometry.h, newmark.h, pim.h, jacobian.h; analysis: equilibrium.h,
 * linear.h, magnet_theory.h, timings.h; outputs: recorder.h (CSV, HDF5, MAT),
 * results.h (reading them back), plot.h; files.h (the kinds of input files);
 * suggest.h ("did you mean" hints);
 * the pluggable parts: magnet.h, control.h. Ownership: every _create/_load/
 * _compile result is the caller's and is released by its _free. */
#ifndef MAGLEV_MAGLEV_H
#define MAGLEV_MAGLEV_H

#include "maglev/band.h"
#include "maglev/comfort.h"
#include "maglev/comfort_run.h"
#include "maglev/control.h"
#include "maglev/data.h"
#include "maglev/equilibrium.h"
#include "maglev/files.h"
#include "maglev/irregularity.h"
#include "maglev/jacobian.h"
#include "maglev/linear.h"
#include "maglev/magnet.h"
#include "maglev/magnet_theory.h"
#include "maglev/model.h"
#include "maglev/modes_named.h"
#include "maglev/newmark.h"
#include "maglev/pim.h"
#include "maglev/plot.h"
#include "maglev/recorder.h"
#include "maglev/results.h"
#include "maglev/sim.h"
#include "maglev/spec.h"
#include "maglev/statespace.h"
#include "maglev/status.h"
#include "maglev/structure.h"
#include "maglev/struct_modes.h"
#include "maglev/suggest.h"
#include "maglev/timings.h"
#include "maglev/track_geometry.h"

#endif
