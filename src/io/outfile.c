/* Output directories whose files never lie (outfile.h). */
#include "io/outfile.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#define TMP_PREFIX ".maglev-"

static int mkdir_p(const char* path) {
  char buf[MG_OUTDIR_PATH];
  snprintf(buf, sizeof(buf), "%s", path);
  for (char* p = buf + 1; *p; p++)
    if (*p == '/') {
      *p = 0;
      if (mkdir(buf, 0777) && errno != EEXIST) return -1;
      *p = '/';
    }
  if (mkdir(buf, 0777) && errno != EEXIST) return -1;
  struct stat st;
  if (stat(buf, &st)) return -1;
  if (!S_ISDIR(st.st_mode)) {
    errno = ENOTDIR;
    return -1;
  }
  return 0;
}

/* temporaries of runs that ended without cleaning up (killed): the lock is
 * ours, so no other run is writing them; also the fixed names of older
 * versions (.timeseries.csv.tmp, ...) */
static void remove_stale(const char* dir) {
  DIR* d = opendir(dir);
  if (!d) return;
  struct dirent* e;
  char path[MG_OUTDIR_PATH + 256];
  while ((e = readdir(d)) != NULL) {
    const char* n = e->d_name;
    size_t len = strlen(n);
    int ours = strncmp(n, TMP_PREFIX, strlen(TMP_PREFIX)) == 0;
    int old = n[0] == '.' && len > 4 && strcmp(n + len - 4, ".tmp") == 0 &&
              (strncmp(n, ".timeseries.", 12) == 0 || strncmp(n, ".summary.", 9) == 0);
    if (!ours && !old) continue;
    snprintf(path, sizeof(path), "%s/%s", dir, n);
    unlink(path);
  }
  closedir(d);
}

int mg_outdir_open(mgOutDir* od, const char* dir, char* err, size_t errsz) {
  memset(od, 0, sizeof(*od));
  od->lock_fd = -1;
  if (strlen(dir) + 300 >= MG_OUTDIR_PATH) {
    snprintf(err, errsz, "%.80s...: output directory name too long", dir);
    return -1;
  }
  snprintf(od->dir, sizeof(od->dir), "%s", dir);
  if (mkdir_p(dir)) {
    snprintf(err, errsz, "%s: cannot create output directory: %s", dir, strerror(errno));
    return -1;
  }
  /* the lock is on the directory itself (no lock file to race on or to
   * leave behind); the kernel releases it however the process ends */
  int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    snprintf(err, errsz, "%s: cannot open the output directory: %s", dir, strerror(errno));
    return -1;
  }
  if (flock(fd, LOCK_EX | LOCK_NB)) {
    snprintf(err, errsz,
             "%s: in use by another maglev run (the directory is locked; its outputs are not "
             "touched)",
             dir);
    close(fd);
    return -1;
  }
  od->lock_fd = fd;
  remove_stale(dir);
  return 0;
}

FILE* mg_outdir_tmp(mgOutDir* od, const char* name, const char** path, char* err, size_t errsz) {
  if (od->n == MG_OUTDIR_MAXFILES) {
    snprintf(err, errsz, "%s: too many output files", od->dir);
    return NULL;
  }
  char* p = od->tmp[od->n];
  /* a unique name, created exclusively (mode 0666 & ~umask, as any output) */
  static unsigned long seq;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; attempt++) {
    unsigned long r = (unsigned long)getpid() * 2654435761ul ^ (unsigned long)(size_t)p ^
                      (++seq * 40503ul) ^ (unsigned long)attempt * 97ul;
    char buf[MG_OUTDIR_PATH + 400];
    int len = snprintf(buf, sizeof(buf), "%s/%s%s.%ld.%06lx", od->dir, TMP_PREFIX,
                       name && name[0] ? name : "scratch", (long)getpid(), r & 0xffffff);
    if (len < 0 || len >= MG_OUTDIR_PATH) {
      errno = ENAMETOOLONG;
      break;
    }
    memcpy(p, buf, (size_t)len + 1);
    fd = open(p, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    snprintf(err, errsz, "%s/%s: cannot write: %s", od->dir, name && name[0] ? name : "scratch",
             strerror(errno));
    p[0] = 0;
    return NULL;
  }
  FILE* f = fdopen(fd, "wb");
  if (!f) {
    snprintf(err, errsz, "%s: cannot write: %s", p, strerror(errno));
    close(fd);
    unlink(p);
    p[0] = 0;
    return NULL;
  }
  snprintf(od->name[od->n], sizeof(od->name[0]), "%s", name ? name : "");
  od->n++;
  if (path) *path = p;
  return f;
}

/* the final name of a temporary, for messages */
static const char* final_name(const mgOutDir* od, const char* path, char* buf, size_t n) {
  for (int i = 0; i < od->n; i++)
    if (!strcmp(od->tmp[i], path)) {
      snprintf(buf, n, "%s/%s", od->dir, od->name[i][0] ? od->name[i] : "(scratch)");
      return buf;
    }
  return path;
}

int mg_outdir_finish(mgOutDir* od, FILE* f, const char* path, char* err, size_t errsz) {
  int bad = ferror(f), e = bad ? EIO : 0;
  if (!bad && fflush(f)) bad = 1, e = errno;
  if (!bad && fsync(fileno(f))) bad = 1, e = errno;
  if (fclose(f) && !bad) bad = 1, e = errno;
  if (bad) {
    char buf[MG_OUTDIR_PATH + 300];
    snprintf(err, errsz, "%s: write failed: %s", final_name(od, path, buf, sizeof(buf)),
             strerror(e ? e : EIO));
    return -1;
  }
  return 0;
}

int mg_outdir_sync_path(const char* path, char* err, size_t errsz) {
  int fd = open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0 || fsync(fd)) {
    snprintf(err, errsz, "%s: write failed: %s", path, strerror(errno));
    if (fd >= 0) close(fd);
    return -1;
  }
  close(fd);
  return 0;
}

long long mg_outdir_size(const char* path) {
  struct stat st;
  return stat(path, &st) ? -1 : (long long)st.st_size;
}

int mg_outdir_commit(mgOutDir* od, const char* last, const char* const* stale, char* err,
                     size_t errsz) {
  char fin[MG_OUTDIR_PATH + 300];
  int rc = 0, ilast = -1;
  /* the manifest goes first (a directory without one holds nothing complete) */
  if (last) {
    snprintf(fin, sizeof(fin), "%s/%s", od->dir, last);
    if (unlink(fin) && errno != ENOENT) {
      snprintf(err, errsz, "%s: cannot replace: %s", fin, strerror(errno));
      rc = -1;
    }
  }
  for (int i = 0; rc == 0 && stale && stale[i]; i++) {
    snprintf(fin, sizeof(fin), "%s/%s", od->dir, stale[i]);
    if (unlink(fin) && errno != ENOENT) {
      snprintf(err, errsz, "%s: cannot remove the earlier run's file: %s", fin, strerror(errno));
      rc = -1;
    }
  }
  for (int pass = 0; pass < 2 && rc == 0; pass++)
    for (int i = 0; i < od->n && rc == 0; i++) {
      if (!od->tmp[i][0] || !od->name[i][0]) continue;
      int is_last = last && !strcmp(od->name[i], last);
      if (is_last) ilast = i;
      if (is_last != (pass == 1)) continue;
      snprintf(fin, sizeof(fin), "%s/%s", od->dir, od->name[i]);
      if (rename(od->tmp[i], fin)) {
        snprintf(err, errsz, "%s: cannot rename into place: %s", fin, strerror(errno));
        rc = -1;
        break;
      }
      od->tmp[i][0] = 0;
    }
  (void)ilast;
  /* scratch files and whatever was not renamed */
  for (int i = 0; i < od->n; i++)
    if (od->tmp[i][0]) {
      unlink(od->tmp[i]);
      od->tmp[i][0] = 0;
    }
  return rc;
}

void mg_outdir_close(mgOutDir* od) {
  for (int i = 0; i < od->n; i++)
    if (od->tmp[i][0]) {
      unlink(od->tmp[i]);
      od->tmp[i][0] = 0;
    }
  od->n = 0;
  if (od->lock_fd >= 0) close(od->lock_fd); /* releases the lock */
  od->lock_fd = -1;
}
