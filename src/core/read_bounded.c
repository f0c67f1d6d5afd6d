/* Bounded file readers (limits.h): a whole file, or line by line, never
 * more than a given number of bytes and never a line longer than
 * MG_LIMIT_LINE_BYTES, so that an endless device or a huge file is an error
 * and not a memory bomb or a hang. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "maglev/limits.h"

/* open for reading: not a directory (fopen succeeds on one) */
static FILE* open_file(const char* path, char* err, size_t errsz) {
  FILE* f = fopen(path, "rb");
  if (!f) {
    snprintf(err, errsz, "cannot open file: %s", strerror(errno));
    return NULL;
  }
  struct stat st;
  if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
    snprintf(err, errsz, "is a directory");
    fclose(f);
    return NULL;
  }
  return f;
}

int mgu_read_file(const char* path, long max, char** text, size_t* len, char* err, size_t errsz) {
  *text = NULL;
  *len = 0;
  FILE* f = open_file(path, err, errsz);
  if (!f) return -1;
  struct stat st;
  if (fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > max) {
    snprintf(err, errsz, "%lld bytes exceed the limit of %ld bytes", (long long)st.st_size, max);
    fclose(f);
    return -1;
  }
  size_t cap = 1 << 16, n = 0;
  char* buf = malloc(cap + 1);
  int rc = 0;
  while (buf) {
    size_t r = fread(buf + n, 1, cap - n, f);
    n += r;
    if (n > (size_t)max) {
      snprintf(err, errsz, "larger than the limit of %ld bytes", max);
      rc = -1;
      break;
    }
    if (n < cap) break;
    size_t ncap = 2 * cap > (size_t)max + 1 ? (size_t)max + 1 : 2 * cap;
    char* nb = realloc(buf, ncap + 1);
    if (!nb) {
      snprintf(err, errsz, "out of memory reading %zu bytes", ncap);
      rc = -1;
      break;
    }
    buf = nb;
    cap = ncap;
  }
  if (!buf) {
    snprintf(err, errsz, "out of memory");
    rc = -1;
  } else if (rc == 0 && ferror(f)) {
    snprintf(err, errsz, "read error: %s", strerror(errno));
    rc = -1;
  }
  fclose(f);
  if (rc) {
    free(buf);
    return -1;
  }
  buf[n] = 0;
  *text = buf;
  *len = n;
  return 0;
}

int mgu_lines_open(mguLines* r, const char* path, long max, char* err, size_t errsz) {
  memset(r, 0, sizeof(*r));
  r->max = max;
  r->f = open_file(path, err, errsz);
  if (!r->f) return -1;
  r->buf = malloc((size_t)MG_LIMIT_LINE_BYTES + 2);
  if (!r->buf) {
    snprintf(err, errsz, "out of memory");
    mgu_lines_close(r);
    return -1;
  }
  return 0;
}

int mgu_lines_next(mguLines* r, char* err, size_t errsz) {
  const size_t cap = (size_t)MG_LIMIT_LINE_BYTES + 1; /* one byte more shows a longer line */
  size_t n = 0;
  int c = 0;
  while (n < cap && (c = getc_unlocked(r->f)) != EOF) {
    r->buf[n++] = (char)c;
    if (c == '\n') break;
  }
  r->buf[n] = 0;
  if (n == 0) {
    if (ferror(r->f)) {
      snprintf(err, errsz, "read error: %s", strerror(errno));
      return -1;
    }
    return 0;
  }
  r->line++;
  r->bytes += (long)n;
  if (r->bytes > r->max) {
    snprintf(err, errsz, "larger than the limit of %ld bytes", r->max);
    return -1;
  }
  if (n == cap && r->buf[n - 1] != '\n') {
    snprintf(err, errsz, "line %ld: longer than %ld bytes", r->line, MG_LIMIT_LINE_BYTES);
    return -1;
  }
  if (memchr(r->buf, 0, n)) {
    snprintf(err, errsz, "line %ld: NUL byte (not a text file)", r->line);
    return -1;
  }
  return 1;
}

void mgu_lines_close(mguLines* r) {
  if (r->f) fclose(r->f);
  free(r->buf);
  r->f = NULL;
  r->buf = NULL;
}
