/* Benchmark of the precise integration method: precompute (Taylor N = 20 and
 * Pade 13 cores) and step for a 210-state system (the seed-000 car: 55 DOF x 2
 * + 20 currents + 40 observer gaps x 2, sec. 2.2.4) with 40 inputs, and for six
 * such cars stepped side by side. Usage: bench_pim [nsteps]. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "maglev/pim.h"
#include "maglev/status.h"

#define NS 210
#define NU 40
#define NCAR 6

static unsigned long long rng = 0x9E3779B97F4A7C15ULL;
static double urand(void) {
  rng ^= rng << 13;
  rng ^= rng >> 7;
  rng ^= rng << 17;
  return (double)(rng >> 11) / 9007199254740992.0 * 2.0 - 1.0;
}

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* stable random system: mechanical-like blocks [[0, I], [-K, -C]] for 2 x 85
 * states, 40 first-order states, random coupling */
static void make_system(double* A, double* B) {
  const int nd = 85, nf = NS - 2 * nd;
  for (int k = 0; k < NS * NS; k++) A[k] = 0;
  for (int i = 0; i < nd; i++) {
    A[(size_t)(nd + i) * NS + i] = 1.0;
    double w = 2 * 3.14159265 * (0.5 + 20.0 * (i + 1) / nd);
    A[(size_t)i * NS + nd + i] = -w * w;
    A[(size_t)(nd + i) * NS + nd + i] = -2 * 0.05 * w;
  }
  for (int j = 0; j < NS; j++)
    for (int i = 2 * nd; i < NS; i++) A[(size_t)j * NS + i] += 0.1 * urand();
  for (int i = 2 * nd; i < NS; i++) A[(size_t)i * NS + i] = -20.0 - 5.0 * (i - 2 * nd) / nf;
  for (int k = 0; k < NS * NU; k++) B[k] = urand();
}

int main(int argc, char** argv) {
  int nsteps = argc > 1 ? atoi(argv[1]) : 20000;
  if (nsteps < 1) nsteps = 1;
  const double dt = 1e-3;
  double* A = malloc(sizeof(double) * NS * NS);
  double* B = malloc(sizeof(double) * NS * NU);
  make_system(A, B);
  mgPim* car[NCAR];
  for (int c = 0; c < NCAR; c++)
    if (mg_pim_create(NS, NU, &car[c]) != MG_OK) return 1;
  mgPimOptions opt;
  mg_pim_options_default(&opt);

  /* precompute, both cores */
  double t0 = now();
  int rc = mg_pim_setup(car[0], A, B, dt, &opt);
  double t_taylor = now() - t0;
  opt.core = MG_PIM_PADE13;
  t0 = now();
  rc |= mg_pim_setup(car[1], A, B, dt, &opt);
  double t_pade = now() - t0;
  double diff = 0, scale = 0;
  for (int k = 0; k < NS * NS; k++) {
    diff = fmax(diff, fabs(car[0]->Phi[k] - car[1]->Phi[k]));
    scale = fmax(scale, fabs(car[0]->Phi[k]));
  }
  opt.core = MG_PIM_TAYLOR;
  t0 = now();
  for (int c = 0; c < NCAR; c++) rc |= mg_pim_setup(car[c], A, B, dt, &opt);
  double t_six = now() - t0;
  if (rc != MG_OK) return 1;

  /* steps */
  double *x = calloc(NCAR * NS, sizeof(double)), *xn = calloc(NCAR * NS, sizeof(double));
  double *u0 = calloc(NU, sizeof(double)), *u1 = calloc(NU, sizeof(double));
  double work[NU];
  for (int i = 0; i < NCAR * NS; i++) x[i] = 1e-3 * urand();
  t0 = now();
  for (int s = 0; s < nsteps; s++) {
    for (int j = 0; j < NU; j++) u1[j] = 1e-3 * sin(0.01 * (s + 1) + j);
    mg_pim_step(car[0], x, u0, u1, xn, work);
    double* tmp = x;
    x = xn;
    xn = tmp;
    for (int j = 0; j < NU; j++) u0[j] = u1[j];
  }
  double t_step1 = (now() - t0) / nsteps;
  t0 = now();
  for (int s = 0; s < nsteps; s++) {
    for (int j = 0; j < NU; j++) u1[j] = 1e-3 * sin(0.01 * (s + 1) + j);
    for (int c = 0; c < NCAR; c++) mg_pim_step(car[c], x + c * NS, u0, u1, xn + c * NS, work);
    double* tmp = x;
    x = xn;
    xn = tmp;
    for (int j = 0; j < NU; j++) u0[j] = u1[j];
  }
  double t_step6 = (now() - t0) / nsteps;
  double chk = 0;
  for (int i = 0; i < NCAR * NS; i++) chk += fabs(x[i]);

  printf("system: %d states, %d inputs, dt = %g s (augmented %d)\n", NS, NU, dt, NS + 2 * NU);
  printf("precompute Taylor (N=%d): %.3f ms\n", car[0]->nsquare_used, 1e3 * t_taylor);
  printf("precompute Pade 13:       %.3f ms\n", 1e3 * t_pade);
  printf("max |Phi_taylor - Phi_pade| / max |Phi|: %.3g\n", diff / scale);
  printf("precompute x %d (Taylor):  %.3f ms\n", NCAR, 1e3 * t_six);
  printf("step, 1 car:  %.3f us (%d steps)\n", 1e6 * t_step1, nsteps);
  printf("step, %d cars: %.3f us per step of all %d (%.3f us per car)\n", NCAR, 1e6 * t_step6, NCAR,
         1e6 * t_step6 / NCAR);
  printf("(checksum %.6g)\n", chk);
  for (int c = 0; c < NCAR; c++) mg_pim_free(car[c]);
  free(A);
  free(B);
  free(x);
  free(xn);
  free(u0);
  free(u1);
  return 0;
}
