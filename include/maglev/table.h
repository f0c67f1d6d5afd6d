/* maglev: named tables of columns written as one HDF5 file (the sweep
 * table and its statistics, `maglev sweep --format hdf5`: DIR/sweep.h5,
 * docs/cli.md "sweep"). Each table is a group, each column a 1-D dataset of
 * float64 or of variable-length UTF-8 strings, in column order (link
 * creation order tracked, so h5py lists them in that order). */
#ifndef MAGLEV_TABLE_H
#define MAGLEV_TABLE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* One column: exactly one of num and str is set. */
typedef struct mgTableColumn {
  const char* name;       /* dataset name ('/' is written as '_'); the "name" attribute keeps it */
  const char* unit;       /* SI unit or "" (attribute "unit") */
  const double* num;      /* (nrow) values, or NULL */
  const char* const* str; /* (nrow) strings, or NULL */
} mgTableColumn;

typedef struct mgTable {
  const char* name;          /* group name */
  long nrow;
  int ncol;
  const mgTableColumn* col;  /* (ncol) */
} mgTable;

/* Write ntab tables to the HDF5 file `path` (replaced as a whole: written to
 * path.tmp, then renamed), with the root attributes creator = "maglev" and
 * the nattr pairs attr[2 i] = attr[2 i + 1] (strings). Returns MG_OK, or
 * MG_ERR_IO with a message in err (also when maglev was built without
 * HDF5). HDF5's error printing is off while it runs. */
int mg_tables_write_hdf5(const char* path, int ntab, const mgTable* tab, int nattr,
                         const char* const* attr, char* err, size_t errsz);

#ifdef __cplusplus
}
#endif
#endif
