/* Output directories whose files never lie (docs/reliability.md, "Outputs").
 *
 * A run's outputs are written into one directory by one writer at a time:
 * the directory is locked (flock on the directory: released by the kernel
 * however the process ends), temporaries left by an earlier run that died
 * are removed, every file is written to a unique temporary name
 * (DIR/.maglev-NAME.XXXXXX), synced, and only when all of them are complete
 * they are renamed into place with the manifest (summary.json) last, after
 * the old manifest is removed: a directory with a summary.json holds the
 * files it lists, complete; without one, nothing is complete. On every
 * failure path the temporaries are removed and the earlier outputs are left
 * as they were. */
#ifndef MAGLEV_IO_OUTFILE_H
#define MAGLEV_IO_OUTFILE_H

#include <stddef.h>
#include <stdio.h>

#define MG_OUTDIR_MAXFILES 8
#define MG_OUTDIR_PATH 4096

typedef struct mgOutDir {
  char dir[MG_OUTDIR_PATH];
  int lock_fd;                                /* -1: not locked */
  int n;                                      /* temporaries */
  char tmp[MG_OUTDIR_MAXFILES][MG_OUTDIR_PATH];   /* their paths */
  char name[MG_OUTDIR_MAXFILES][256];         /* final names in dir ("" for scratch files) */
} mgOutDir;

/* Create dir (and its parents), lock it and remove stale temporaries.
 * Returns 0, or -1 with a message (another run holds the lock: "DIR: in use
 * by another maglev run (pid N)"). */
int mg_outdir_open(mgOutDir* od, const char* dir, char* err, size_t errsz);

/* A new temporary for DIR/name (name "" or NULL: scratch, never renamed),
 * created exclusively with a unique name; its path in *path (valid until
 * close). Returns the open file (mode "wb"), or NULL with a message. */
FILE* mg_outdir_tmp(mgOutDir* od, const char* name, const char** path, char* err, size_t errsz);

/* Flush, sync and close a temporary file written through f; 0, or -1 with
 * "DIR/name: write failed: reason" (the first error: a full disk shows at
 * the flush or the sync). */
int mg_outdir_finish(mgOutDir* od, FILE* f, const char* path, char* err, size_t errsz);

/* Sync a temporary written by a library through its path (HDF5, MAT). */
int mg_outdir_sync_path(const char* path, char* err, size_t errsz);

/* Size in bytes of a file, -1 if it cannot be read. */
long long mg_outdir_size(const char* path);

/* Rename every named temporary into place, `last` (the manifest) last after
 * removing its old copy and the files of `stale` (NULL-terminated names of
 * an earlier run's files that this one does not replace); scratch
 * temporaries are removed. 0, or -1 with a message (the temporaries not yet
 * renamed are removed). */
int mg_outdir_commit(mgOutDir* od, const char* last, const char* const* stale, char* err,
                     size_t errsz);

/* Remove every temporary still registered and release the lock (safe after
 * a commit, on a directory that failed to open, twice). */
void mg_outdir_close(mgOutDir* od);

#endif
