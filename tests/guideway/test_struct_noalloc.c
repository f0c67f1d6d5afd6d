/* The per-step functions (load, sample, output, Newmark predict/commit)
 * allocate nothing: count malloc/calloc/realloc over 10 000 steps of a
 * moving 8-magnet load on an FE girder and on its modal reduction.
 * (glibc interposition; skipped under AddressSanitizer.) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "guideway/struct_testutil.h"
#include "maglev/newmark.h"
#include "maglev/status.h"

#if defined(__SANITIZE_ADDRESS__)
#define MG_COUNT_ALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MG_COUNT_ALLOC 0
#endif
#endif
#ifndef MG_COUNT_ALLOC
#if defined(__GLIBC__) || defined(__linux__)
#define MG_COUNT_ALLOC 1
#else
#define MG_COUNT_ALLOC 0
#endif
#endif

static long nalloc = 0;
#if MG_COUNT_ALLOC
extern void* __libc_malloc(size_t);
extern void* __libc_calloc(size_t, size_t);
extern void* __libc_realloc(void*, size_t);
void* malloc(size_t n) {
  nalloc++;
  return __libc_malloc(n);
}
void* calloc(size_t a, size_t b) {
  nalloc++;
  return __libc_calloc(a, b);
}
void* realloc(void* p, size_t n) {
  nalloc++;
  return __libc_realloc(p, n);
}
#endif

static long run(const mgStructure* st) {
  mgBandSystem sys;
  mg_struct_system(st, &sys);
  mgNewmark* nm = NULL;
  char err[256];
  if (mg_newmark_create(&sys, 2e-3, NULL, &nm, err, sizeof(err))) return -1;
  double* f = calloc((size_t)sys.n, sizeof(double));
  mg_newmark_set_state(nm, NULL, NULL, NULL);
  long before = nalloc;
  double sink = 0;
  for (int k = 0; k < 10000; k++) {
    double x = -10.0 + 0.004 * k * 1.1;
    memset(f, 0, (size_t)sys.n * sizeof(double));
    for (int j = 0; j < 8; j++) mg_struct_load(st, 0, x + 1.3 * j, 1.2, 3e4, 100.0, f);
    mg_newmark_predict(nm, f, NULL);
    mg_newmark_commit(nm);
    double z[3], y[3], out[6];
    for (int j = 0; j < 8; j++) mg_struct_sample(st, 0, x + 1.3 * j, 1.2, mg_newmark_Y(nm), z, y);
    mg_struct_output_eval(st, 0, mg_newmark_Y(nm), mg_newmark_V(nm), mg_newmark_A(nm), out);
    sink += z[0] + out[0];
  }
  long used = nalloc - before;
  free(f);
  mg_newmark_free(nm);
  return sink == sink ? used : -2;
}

int main(void) {
  if (!MG_COUNT_ALLOC) {
    printf("allocation counting unavailable in this build (sanitizer); skipped\n");
    return mg_check_done();
  }
  mgStructSpec sp;
  mgStructure* st = NULL;
  char err[256];
  biggs_fe(&sp, 24);
  sp.span[0].length = 2 * BIGGS_L;
  sp.nspan = 1;
  sp.nsup = 0;
  mg_struct_spec_span_supports(&sp);
  long n0 = nalloc;
  check_true("compile FE girder", mg_struct_compile(&sp, &st, err, sizeof(err)) == MG_OK);
  check_true("allocation counter sees the compile's allocations", nalloc > n0);
  check_abs("allocations in 10000 FE steps", (double)run(st), 0.0, 0.0);
  mg_struct_free(st);
  sp.nmodes_reduce = 12;
  check_true("compile reduced girder", mg_struct_compile(&sp, &st, err, sizeof(err)) == MG_OK);
  check_abs("allocations in 10000 reduced steps", (double)run(st), 0.0, 0.0);
  mg_struct_free(st);
  biggs_modal(&sp, 10);
  check_true("compile modal span", mg_struct_compile(&sp, &st, err, sizeof(err)) == MG_OK);
  check_abs("allocations in 10000 modal-span steps", (double)run(st), 0.0, 0.0);
  mg_struct_free(st);
  return mg_check_done();
}
