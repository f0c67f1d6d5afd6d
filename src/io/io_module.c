/* The table of the loadable io module (src/io/io_module.h); built only into
 * libmaglev_io.so, whose other symbols are hidden. */
#include "io/io_module.h"

__attribute__((visibility("default"))) const mgIoModule mg_io_module_table = {
    MG_IO_MODULE_ABI, mg_plot_write, mg_plot_write_panels, &mg_results_hdf5, &mg_results_mat,
    mg_mat_write, mg_tables_write_hdf5};
