/* Allocation counter for the no-allocation tests: malloc, calloc and realloc
 * are interposed (glibc, not under ASan, which owns the allocator) and
 * counted in mg_nalloc. MG_COUNT_ALLOC is defined when counting works. */
#ifndef MAGLEV_TESTS_ALLOC_COUNT_H
#define MAGLEV_TESTS_ALLOC_COUNT_H

#include <stddef.h>

static volatile long mg_nalloc = 0;

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#define MG_COUNT_ALLOC 1
extern void* __libc_malloc(size_t n);
extern void* __libc_calloc(size_t n, size_t s);
extern void* __libc_realloc(void* p, size_t n);
void* malloc(size_t n) {
  mg_nalloc++;
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t s) {
  mg_nalloc++;
  return __libc_calloc(n, s);
}
void* realloc(void* p, size_t n) {
  mg_nalloc++;
  return __libc_realloc(p, n);
}
#endif

#endif
