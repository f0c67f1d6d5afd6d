/* Internal interface of the loadable io module (libmaglev_io.so): the
 * parts of src/io that need PLplot, HDF5 or matio, built apart so that a
 * command that neither plots nor writes those formats does not load them
 * (and their ~45 dependent libraries) at start-up. The module exports one
 * table; src/io/io_load.c loads it on first use (dlopen) and forwards
 * mg_plot_write, mg_plot_write_panels, the HDF5/MAT writers and
 * mg_mat_write and mg_tables_write_hdf5 (sweep.h5) to it.
 * With -DMAGLEV_IO_MODULE=OFF these files are linked into libmaglev as
 * before and neither this table nor the loader is built. */
#ifndef MAGLEV_IO_MODULE_H
#define MAGLEV_IO_MODULE_H

#include "io/results_writer.h"
#include "maglev/plot.h"
#include "maglev/results.h"
#include "maglev/table.h"

#define MG_IO_MODULE_ABI 3
#define MG_IO_MODULE_FILE "libmaglev_io.so"
#define MG_IO_MODULE_SYMBOL "mg_io_module_table"

typedef struct mgIoModule {
  int abi; /* MG_IO_MODULE_ABI */
  int (*plot_write)(const char* path, const mgPlotSpec* spec, int nseries,
                    const mgPlotSeries* series, char* err, size_t errsz);
  int (*plot_write_panels)(const char* path, const char* title, int npanel,
                           const mgPlotPanel* panel, char* err, size_t errsz);
  const mgResultsWriter* hdf5;
  const mgResultsWriter* mat;
  int (*mat_write)(const char* path, int nvar, const mgMatVar* v, char* err, size_t errsz);
  int (*tables_write_hdf5)(const char* path, int ntab, const mgTable* tab, int nattr,
                           const char* const* attr, char* err, size_t errsz);
} mgIoModule;

#endif
