/* Shared by the libFuzzer harnesses (docs/reliability.md, "Fuzzing"): the
 * library reads files by name, so each input goes through a file of its own
 * (in /dev/shm when there is one, one per process), and the properties every
 * harness checks besides the sanitizers: a failure always has a message. */
#ifndef MAGLEV_FUZZ_COMMON_H
#define MAGLEV_FUZZ_COMMON_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* write the input to a per-process file named after `name`; its path */
static const char* fuzz_file(const uint8_t* data, size_t size, const char* name) {
  static char path[256];
  struct stat st;
  const char* dir = stat("/dev/shm", &st) == 0 && S_ISDIR(st.st_mode) ? "/dev/shm" : "/tmp";
  snprintf(path, sizeof(path), "%s/maglev-fuzz-%ld-%s", dir, (long)getpid(), name);
  FILE* f = fopen(path, "wb");
  if (!f) abort();
  if (size && fwrite(data, 1, size, f) != size) abort();
  fclose(f);
  return path;
}

/* a failure without a message is a finding (the library's rule: every
 * error message non-empty and naming its element) */
static void fuzz_need_message(const char* what, const char* err) {
  if (!err[0]) {
    fprintf(stderr, "%s failed with an empty message\n", what);
    abort();
  }
}

#endif
