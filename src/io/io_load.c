/* The loader of the io module (src/io/io_module.h): mg_plot_write,
 * mg_plot_write_panels and the HDF5/MAT writers of libmaglev, which load
 * libmaglev_io.so (PLplot, HDF5, matio) the first time one of them is
 * called. Where the module is looked for, in order: $MAGLEV_IO_MODULE (a
 * path); beside the running program and in ../LIBDIR/maglev from it (an
 * installed maglev); beside and in maglev/ under the object holding this
 * code (a shared libmaglev, the Python extension); the build tree and the
 * configured install directory. */
#define _GNU_SOURCE /* dladdr */
#include <dlfcn.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "io/io_module.h"
#include "maglev/status.h"

static const mgIoModule* g_mod;
static char g_why[600];
static pthread_once_t g_once = PTHREAD_ONCE_INIT;

/* dlopen dir/file; 1 when the table was found */
static int try_path(const char* path) {
  void* h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    if (!g_why[0]) snprintf(g_why, sizeof g_why, "%s", dlerror());
    return 0;
  }
  const mgIoModule* t = (const mgIoModule*)dlsym(h, MG_IO_MODULE_SYMBOL);
  if (!t || t->abi != MG_IO_MODULE_ABI) {
    snprintf(g_why, sizeof g_why, "%s: no table of ABI %d", path, MG_IO_MODULE_ABI);
    dlclose(h);
    return 0;
  }
  g_mod = t;
  return 1;
}

static int try_dir(const char* dir, const char* sub) {
  char p[PATH_MAX];
  if (snprintf(p, sizeof p, "%s%s/%s", dir, sub, MG_IO_MODULE_FILE) >= (int)sizeof p) return 0;
  if (access(p, R_OK) != 0) return 0;
  return try_path(p);
}

static void dir_of(const char* file, char* dir, size_t n) {
  snprintf(dir, n, "%s", file);
  char* s = strrchr(dir, '/');
  if (s) *s = 0;
  else snprintf(dir, n, ".");
}

static void load(void) {
  const char* env = getenv("MAGLEV_IO_MODULE");
  if (env && env[0] && try_path(env)) return;
  char exe[PATH_MAX], dir[PATH_MAX];
  ssize_t len = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (len > 0) {
    exe[len] = 0;
    dir_of(exe, dir, sizeof dir);
    if (try_dir(dir, "") || try_dir(dir, "/../" MG_IO_MODULE_LIBDIR "/maglev")) return;
  }
  Dl_info info;
  if (dladdr((const void*)g_why, &info) && info.dli_fname && info.dli_fname[0] == '/') {
    dir_of(info.dli_fname, dir, sizeof dir);
    if (try_dir(dir, "") || try_dir(dir, "/maglev")) return;
  }
  if (try_dir(MG_IO_MODULE_BUILD_DIR, "") || try_dir(MG_IO_MODULE_INSTALL_DIR, "")) return;
  if (!g_why[0]) snprintf(g_why, sizeof g_why, "%s not found", MG_IO_MODULE_FILE);
}

/* the module, or NULL with the reason in err */
static const mgIoModule* module(char* err, size_t errsz) {
  pthread_once(&g_once, load);
  if (!g_mod)
    snprintf(err, errsz, "cannot load the plotting/HDF5/MAT module %s (set MAGLEV_IO_MODULE): %s",
             MG_IO_MODULE_FILE, g_why);
  return g_mod;
}

int mg_plot_write(const char* path, const mgPlotSpec* spec, int nseries,
                  const mgPlotSeries* series, char* err, size_t errsz) {
  const mgIoModule* m = module(err, errsz);
  return m ? m->plot_write(path, spec, nseries, series, err, errsz) : -1;
}

int mg_plot_write_panels(const char* path, const char* title, int npanel,
                         const mgPlotPanel* panel, char* err, size_t errsz) {
  const mgIoModule* m = module(err, errsz);
  return m ? m->plot_write_panels(path, title, npanel, panel, err, errsz) : -1;
}

int mg_mat_write(const char* path, int nvar, const mgMatVar* v, char* err, size_t errsz) {
  const mgIoModule* m = module(err, errsz);
  return m ? m->mat_write(path, nvar, v, err, errsz) : -1;
}

int mg_tables_write_hdf5(const char* path, int ntab, const mgTable* tab, int nattr,
                         const char* const* attr, char* err, size_t errsz) {
  const mgIoModule* m = module(err, errsz);
  return m ? m->tables_write_hdf5(path, ntab, tab, nattr, attr, err, errsz) : MG_ERR_IO;
}

static int write_h5(const char* path, const mgResultsData* r, char* err, size_t errsz) {
  const mgIoModule* m = module(err, errsz);
  return m ? m->hdf5->write(path, r, err, errsz) : -1;
}
static int read_h5(const char* path, mgResults** out, char* err, size_t errsz) {
  const mgIoModule* m = module(err, errsz);
  return m ? m->hdf5->read(path, out, err, errsz) : -1;
}
static int write_mat(const char* path, const mgResultsData* r, char* err, size_t errsz) {
  const mgIoModule* m = module(err, errsz);
  return m ? m->mat->write(path, r, err, errsz) : -1;
}
static int read_mat(const char* path, mgResults** out, char* err, size_t errsz) {
  const mgIoModule* m = module(err, errsz);
  return m ? m->mat->read(path, out, err, errsz) : -1;
}

const mgResultsWriter mg_results_hdf5 = {MG_FORMAT_HDF5, "hdf5", "timeseries.h5", write_h5, read_h5};
const mgResultsWriter mg_results_mat = {MG_FORMAT_MAT, "mat", "timeseries.mat", write_mat, read_mat};
