/* The binary formats at the end of a run: the spooled rows (raw doubles,
 * exactly the values of the CSV) are mapped, the run's metadata collected,
 * and each requested writer writes its file under a temporary name that is
 * renamed when complete. */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/outfile.h"
#include "io/results_writer.h"
#include "maglev/model.h"
#include "maglev/recorder.h"

/* largest model or summary file kept as metadata */
#define MG_RESULTS_TEXT_MAX (16L << 20)

/* a text file, or NULL */
static char* read_text(const char* path) {
  if (!path || !path[0]) return NULL;
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  char* b = NULL;
  if (fseek(f, 0, SEEK_END) == 0) {
    long n = ftell(f);
    if (n >= 0 && n <= MG_RESULTS_TEXT_MAX && fseek(f, 0, SEEK_SET) == 0) {
      b = malloc((size_t)n + 1);
      if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
      }
      if (b) b[n] = 0;
    }
  }
  fclose(f);
  return b;
}

int mg_results_write_binary(const mgModel* m, mgOutDir* od, unsigned formats, const char* spool,
                            int ncol, const int* sel, long nrow, const char* status,
                            const char* summary, char* err, size_t errsz) {
  int rc = 0;
  size_t bytes = (size_t)nrow * (size_t)(ncol + 1) * sizeof(double);
  const double* rows = NULL;
  void* map = MAP_FAILED;
  int fd = open(spool, O_RDONLY);
  if (fd < 0) {
    snprintf(err, errsz, "%s: cannot open: %s", spool, strerror(errno));
    return -1;
  }
  struct stat st;
  if (fstat(fd, &st) || (size_t)st.st_size < bytes) {
    snprintf(err, errsz, "%s: spooled rows incomplete", spool);
    close(fd);
    return -1;
  }
  if (bytes > 0) {
    map = mmap(NULL, bytes, PROT_READ, MAP_PRIVATE, fd, 0);
    if (map == MAP_FAILED) {
      snprintf(err, errsz, "%s: cannot map: %s", spool, strerror(errno));
      close(fd);
      return -1;
    }
    rows = map;
  }
  close(fd);
  /* metadata: names, units, meanings, model text, parameters, summary */
  const char** name = malloc((size_t)(ncol + 1) * sizeof(char*));
  const char** unit = malloc((size_t)(ncol + 1) * sizeof(char*));
  const char** desc = malloc((size_t)(ncol + 1) * sizeof(char*));
  char* dbuf = malloc((size_t)(ncol + 1) * 512);
  const char** pname = malloc((size_t)(m->z.nparam + 1) * sizeof(char*));
  char* model_text = read_text(m->file);
  if (!name || !unit || !desc || !dbuf || !pname) {
    snprintf(err, errsz, "out of memory");
    rc = -1;
  }
  for (int j = 0; rc == 0 && j < ncol; j++) {
    const mgChannel* c = &m->chan[sel[j]];
    name[j] = c->name;
    unit[j] = c->unit;
    if (mg_channel_describe(m, sel[j], dbuf + (size_t)j * 512, 512)) dbuf[(size_t)j * 512] = 0;
    desc[j] = dbuf + (size_t)j * 512;
  }
  for (int p = 0; rc == 0 && p < m->z.nparam; p++) pname[p] = m->param_name[p];
  mgResultsData r = {ncol,    nrow,  rows,        name,         unit,          desc,
                     m->file, model_text, m->z.nparam, pname, m->param_value, summary,
                     status};
  for (unsigned bit = MG_FORMAT_HDF5; rc == 0 && bit <= MG_FORMAT_MAT; bit <<= 1) {
    if (!(formats & bit)) continue;
    const mgResultsWriter* w = mg_results_writer(bit);
    const char* tmp = NULL;
    FILE* f = mg_outdir_tmp(od, w->file, &tmp, err, errsz); /* a unique name, created */
    if (!f) {
      rc = -1;
      break;
    }
    fclose(f); /* the library writes it by name (and replaces the empty file) */
    if (w->write(tmp, &r, err, errsz) || mg_outdir_sync_path(tmp, err, errsz)) rc = -1;
  }
  if (map != MAP_FAILED) munmap(map, bytes);
  free(name);
  free(unit);
  free(desc);
  free(dbuf);
  free(pname);
  free(model_text);
  return rc;
}
