/* Named tables as one HDF5 file (include/maglev/table.h), libhdf5 serial:
 *   /TABLE/COLUMN   float64 or variable-length UTF-8 string (nrow), with
 *                   attributes name, unit; groups keep creation order
 *   /TABLE          attribute nrow
 *   root            attributes creator and the caller's pairs */
#include <stdio.h>
#include <string.h>

#include "maglev/status.h"
#include "maglev/table.h"

#ifdef MG_HAVE_HDF5
#include <hdf5.h>

static hid_t str_type(void) {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

static int attr_str(hid_t obj, const char* key, const char* val) {
  hid_t t = str_type(), sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, key, t, sp, H5P_DEFAULT, H5P_DEFAULT);
  int bad = a < 0 || H5Awrite(a, t, &val) < 0;
  if (a >= 0) H5Aclose(a);
  H5Sclose(sp);
  H5Tclose(t);
  return bad ? -1 : 0;
}

static int attr_long(hid_t obj, const char* key, long v) {
  long long w = v;
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, key, H5T_STD_I64LE, sp, H5P_DEFAULT, H5P_DEFAULT);
  int bad = a < 0 || H5Awrite(a, H5T_NATIVE_LLONG, &w) < 0;
  if (a >= 0) H5Aclose(a);
  H5Sclose(sp);
  return bad ? -1 : 0;
}

static int write_column(hid_t g, long nrow, const mgTableColumn* c) {
  char key[256];
  snprintf(key, sizeof(key), "%s", c->name);
  for (char* p = key; *p; p++)
    if (*p == '/') *p = '_';
  hsize_t dim = (hsize_t)nrow;
  hid_t sp = H5Screate_simple(1, &dim, NULL);
  hid_t t = c->num ? H5Tcopy(H5T_IEEE_F64LE) : str_type();
  hid_t d = H5Dcreate2(g, key, t, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  int bad = d < 0;
  if (!bad && nrow > 0)
    bad = c->num ? H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, c->num) < 0
                 : H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, c->str) < 0;
  bad = bad || attr_str(d, "name", c->name) || attr_str(d, "unit", c->unit ? c->unit : "");
  if (d >= 0) H5Dclose(d);
  H5Tclose(t);
  H5Sclose(sp);
  return bad ? -1 : 0;
}

static int write_quiet(const char* path, int ntab, const mgTable* tab, int nattr,
                       const char* const* attr) {
  hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) return -1;
  int bad = attr_str(f, "creator", "maglev");
  for (int a = 0; !bad && a < nattr; a++) bad = attr_str(f, attr[2 * a], attr[2 * a + 1]);
  for (int i = 0; !bad && i < ntab; i++) {
    hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
    H5Pset_link_creation_order(gcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    hid_t g = H5Gcreate2(f, tab[i].name, H5P_DEFAULT, gcpl, H5P_DEFAULT);
    H5Pclose(gcpl);
    bad = g < 0 || attr_long(g, "nrow", tab[i].nrow);
    for (int j = 0; !bad && j < tab[i].ncol; j++) bad = write_column(g, tab[i].nrow, &tab[i].col[j]);
    if (g >= 0) H5Gclose(g);
  }
  if (H5Fclose(f) < 0) bad = 1;
  return bad ? -1 : 0;
}

int mg_tables_write_hdf5(const char* path, int ntab, const mgTable* tab, int nattr,
                         const char* const* attr, char* err, size_t errsz) {
  for (int i = 0; i < ntab; i++)
    for (int j = 0; j < tab[i].ncol; j++)
      if (!tab[i].col[j].num == !tab[i].col[j].str) {
        snprintf(err, errsz, "%s: table %s, column %s: set exactly one of num and str", path,
                 tab[i].name, tab[i].col[j].name);
        return MG_ERR_IO;
      }
  char tmp[4096];
  if (snprintf(tmp, sizeof(tmp), "%s.tmp", path) >= (int)sizeof(tmp)) {
    snprintf(err, errsz, "%s: path too long", path);
    return MG_ERR_IO;
  }
  H5E_auto2_t fn;
  void* data;
  H5Eget_auto2(H5E_DEFAULT, &fn, &data);
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  int bad = write_quiet(tmp, ntab, tab, nattr, attr);
  H5Eset_auto2(H5E_DEFAULT, fn, data);
  if (bad || rename(tmp, path)) {
    remove(tmp);
    snprintf(err, errsz, "%s: HDF5 write failed", path);
    return MG_ERR_IO;
  }
  return MG_OK;
}

#else
int mg_tables_write_hdf5(const char* path, int ntab, const mgTable* tab, int nattr,
                         const char* const* attr, char* err, size_t errsz) {
  (void)ntab;
  (void)tab;
  (void)nattr;
  (void)attr;
  snprintf(err, errsz, "%s: this maglev was built without HDF5 (libhdf5-dev)", path);
  return MG_ERR_IO;
}
#endif
