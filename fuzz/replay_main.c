/* Replays inputs through a libFuzzer harness without libFuzzer: the
 * regression test of every finding (docs/reliability.md, "Fuzzing"). Each
 * argument is a file or a directory of files (read in name order); each
 * input goes through LLVMFuzzerTestOneInput once, and a crash, a sanitizer
 * report or a harness property (abort) fails the test. Built by
 * fuzz/CMakeLists.txt as replay_<harness> and run by ctest as
 * fuzz.replay_<harness> over tests/data/fuzz/<harness>/. */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

#define REPLAY_MAX_FILES 4096
#define REPLAY_MAX_BYTES (16L << 20)

static int replay_file(const char* path) {
  FILE* f = fopen(path, "rb");
  if (!f) {
    printf("FAIL %s: cannot open\n", path);
    return 1;
  }
  uint8_t* buf = malloc(REPLAY_MAX_BYTES);
  size_t n = buf ? fread(buf, 1, REPLAY_MAX_BYTES, f) : 0;
  fclose(f);
  if (!buf) return 1;
  fflush(stdout);
  LLVMFuzzerTestOneInput(buf, n);
  free(buf);
  printf("PASS %s: %zu bytes: no crash, no sanitizer report, every failure with a message\n", path,
         n);
  return 0;
}

static int by_name(const void* a, const void* b) {
  return strcmp(*(char* const*)a, *(char* const*)b);
}

int main(int argc, char** argv) {
  int fail = 0, count = 0;
  for (int i = 1; i < argc; i++) {
    struct stat st;
    if (stat(argv[i], &st) != 0) {
      printf("FAIL %s: no such file or directory\n", argv[i]);
      fail = 1;
      continue;
    }
    if (!S_ISDIR(st.st_mode)) {
      fail |= replay_file(argv[i]);
      count++;
      continue;
    }
    DIR* d = opendir(argv[i]);
    if (!d) continue;
    char* names[REPLAY_MAX_FILES];
    int n = 0;
    struct dirent* e;
    while ((e = readdir(d)) != NULL && n < REPLAY_MAX_FILES)
      if (e->d_name[0] != '.') names[n++] = strdup(e->d_name);
    closedir(d);
    qsort(names, (size_t)n, sizeof(*names), by_name);
    for (int k = 0; k < n; k++) {
      char path[4096];
      snprintf(path, sizeof(path), "%s/%s", argv[i], names[k]);
      fail |= replay_file(path);
      count++;
      free(names[k]);
    }
  }
  printf("%s %d inputs replayed\n", fail || count == 0 ? "FAIL" : "PASS", count);
  return fail || count == 0;
}
