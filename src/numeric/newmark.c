/* Newmark-beta integration of M y'' + C y' + K y = f in band storage.
 *
 * Newmark (1959); constants as in Bathe, "Finite Element Procedures", 9.2.4:
 *   a0 = 1/(beta dt^2), a1 = gamma/(beta dt), a2 = 1/(beta dt),
 *   a3 = 1/(2 beta) - 1, a4 = gamma/beta - 1, a5 = dt/2 (gamma/beta - 2),
 *   a6 = dt (1 - gamma), a7 = gamma dt,
 *   (K + a0 M + a1 C) Y+ = f+ + M (a0 Y + a2 V + a3 A) + C (a1 Y + a4 V + a5 A),
 *   A+ = a0 (Y+ - Y) - a2 V - a3 A,  V+ = V + a6 A + a7 A+. */
#include "maglev/newmark.h"

#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/status.h"

struct mgNewmark {
  mgBandSystem sys;  // borrowed matrices
  double dt, gamma, beta;
  double a[8];
  double* keff;          // (ldab x n) Cholesky factor of the effective stiffness
  double* mfac;          // (ldab x n) Cholesky factor of M
  double* buf;           // (11 n) storage of the vectors below (commit swaps pointers)
  double *kinv, *minv;   // (n) reciprocal diagonals of the two factors
  double *Y, *V, *A;     // committed state (n)
  double *Yt, *Vt, *At;  // trial state (n)
  double *r, *t;         // scratch (n)
  double* mc;            // (n) M (a0 Y + a2 V + a3 A) + C (a1 Y + a4 V + a5 A) of the
                         // committed state: the same for every predict of a step
  int mc_valid;
  int have_trial;
  long steps;
};

void mg_newmark_options_default(mgNewmarkOptions* opt) {
  opt->gamma = 0.5;
  opt->beta = 0.25;
  opt->allow_unstable = 0;
}

int mg_newmark_check_options(const mgNewmarkOptions* opt, char* err, size_t errsz) {
  if (!(opt->beta > 0) || !(opt->gamma > 0) || !isfinite(opt->beta) || !isfinite(opt->gamma)) {
    if (err)
      snprintf(err, errsz, "newmark: gamma = %g, beta = %g must be positive", opt->gamma,
               opt->beta);
    return MG_ERR_INPUT;
  }
  double bmin = 0.25 * (opt->gamma + 0.5) * (opt->gamma + 0.5);
  // tolerance: accept the boundary (beta = 1/4 at gamma = 1/2) within roundoff
  if (!opt->allow_unstable && (opt->gamma < 0.5 || opt->beta < bmin * (1.0 - 1e-12))) {
    if (err)
      snprintf(err, errsz,
               "newmark: (gamma, beta) = (%g, %g) is not unconditionally stable (needs gamma >= "
               "0.5 and beta >= (gamma + 1/2)^2/4 = %g); set allow_unstable to override",
               opt->gamma, opt->beta, bmin);
    return MG_ERR_INPUT;
  }
  return MG_OK;
}

void mg_newmark_free(mgNewmark* nm) {
  if (!nm) return;
  free(nm->keff);
  free(nm->mfac);
  free(nm->buf);
  free(nm);
}

int mg_newmark_create(const mgBandSystem* sys, double dt, const mgNewmarkOptions* opt,
                      mgNewmark** out, char* err, size_t errsz) {
  mgNewmarkOptions o;
  if (opt)
    o = *opt;
  else
    mg_newmark_options_default(&o);
  *out = NULL;
  int rc = mg_newmark_check_options(&o, err, errsz);
  if (rc) return rc;
  if (!(dt > 0) || !isfinite(dt) || sys->n <= 0 || sys->kd < 0 || sys->ldab < sys->kd + 1) {
    if (err)
      snprintf(err, errsz, "newmark: invalid dt = %g or system (n = %d, kd = %d)", dt, sys->n,
               sys->kd);
    return MG_ERR_INPUT;
  }
  mgNewmark* nm = calloc(1, sizeof(*nm));
  if (!nm) {
    if (err) snprintf(err, errsz, "newmark: out of memory (workspace)");
    return MG_ERR_MEMORY;
  }
  int n = sys->n;
  size_t nb = (size_t)sys->ldab * (size_t)n;
  nm->sys = *sys;
  nm->dt = dt;
  nm->gamma = o.gamma;
  nm->beta = o.beta;
  nm->keff = malloc(nb * sizeof(double));
  nm->mfac = malloc(nb * sizeof(double));
  nm->buf = nm->Y = calloc(11 * (size_t)n, sizeof(double));
  if (!nm->keff || !nm->mfac || !nm->buf) {
    if (err) snprintf(err, errsz, "newmark: out of memory (n = %d, kd = %d)", n, sys->kd);
    mg_newmark_free(nm);
    return MG_ERR_MEMORY;
  }
  nm->V = nm->Y + n;
  nm->A = nm->Y + 2 * n;
  nm->Yt = nm->Y + 3 * n;
  nm->Vt = nm->Y + 4 * n;
  nm->At = nm->Y + 5 * n;
  nm->r = nm->Y + 6 * n;
  nm->t = nm->Y + 7 * n;
  nm->kinv = nm->Y + 8 * n;
  nm->minv = nm->Y + 9 * n;
  nm->mc = nm->Y + 10 * n;
  double g = o.gamma, b = o.beta;
  double* a = nm->a;
  a[0] = 1.0 / (b * dt * dt);
  a[1] = g / (b * dt);
  a[2] = 1.0 / (b * dt);
  a[3] = 1.0 / (2.0 * b) - 1.0;
  a[4] = g / b - 1.0;
  a[5] = 0.5 * dt * (g / b - 2.0);
  a[6] = dt * (1.0 - g);
  a[7] = g * dt;
  // effective stiffness, factorised once
  for (size_t i = 0; i < nb; i++) nm->keff[i] = sys->K[i] + a[0] * sys->M[i] + a[1] * sys->C[i];
  lapack_int info = LAPACKE_dpbtrf(LAPACK_COL_MAJOR, 'U', n, sys->kd, nm->keff, sys->ldab);
  if (info != 0) {
    if (err)
      snprintf(err, errsz, "newmark: effective stiffness not positive definite (dpbtrf info %d)",
               (int)info);
    mg_newmark_free(nm);
    return info > 0 ? MG_ERR_SINGULAR : MG_ERR_LAPACK;
  }
  memcpy(nm->mfac, sys->M, nb * sizeof(double));
  info = LAPACKE_dpbtrf(LAPACK_COL_MAJOR, 'U', n, sys->kd, nm->mfac, sys->ldab);
  if (info != 0) {
    if (err)
      snprintf(err, errsz, "newmark: mass matrix not positive definite (dpbtrf info %d)",
               (int)info);
    mg_newmark_free(nm);
    return info > 0 ? MG_ERR_SINGULAR : MG_ERR_LAPACK;
  }
  for (int j = 0; j < n; j++) {
    nm->kinv[j] = 1.0 / nm->keff[sys->kd + (size_t)j * sys->ldab];
    nm->minv[j] = 1.0 / nm->mfac[sys->kd + (size_t)j * sys->ldab];
  }
  *out = nm;
  return MG_OK;
}

int mg_newmark_set_state(mgNewmark* nm, const double* Y, const double* V, const double* f) {
  const mgBandSystem* s = &nm->sys;
  int n = s->n;
  for (int i = 0; i < n; i++) {
    nm->Y[i] = Y ? Y[i] : 0.0;
    nm->V[i] = V ? V[i] : 0.0;
    nm->A[i] = f ? f[i] : 0.0;
  }
  // M A = f - C V - K Y
  mgu_band_symv(n, s->kd, s->ldab, s->C, -1.0, nm->V, 1.0, nm->A);
  mgu_band_symv(n, s->kd, s->ldab, s->K, -1.0, nm->Y, 1.0, nm->A);
  mgu_band_cholsolve(n, s->kd, s->ldab, nm->mfac, nm->minv, nm->A);
  nm->have_trial = 0;
  nm->steps = 0;
  nm->mc_valid = 0;
  for (int i = 0; i < n; i++)
    if (!isfinite(nm->A[i])) return MG_ERR_NONFINITE;
  return MG_OK;
}

void mg_newmark_set_state_exact(mgNewmark* nm, const double* Y, const double* V, const double* A) {
  for (int i = 0; i < nm->sys.n; i++) {
    nm->Y[i] = Y ? Y[i] : 0.0;
    nm->V[i] = V ? V[i] : 0.0;
    nm->A[i] = A ? A[i] : 0.0;
  }
  nm->have_trial = 0;
}

int mg_newmark_predict(mgNewmark* nm, const double* f_next, double* Y_next) {
  // seed 000 eq. (40) advanced by Newmark's scheme (constants above)
  const mgBandSystem* s = &nm->sys;
  const double* a = nm->a;
  int n = s->n;
  double *r = nm->r, *t = nm->t;
  // r = f+ + M (a0 Y + a2 V + a3 A) + C (a1 Y + a4 V + a5 A); the products
  // depend on the committed state only: once per step (the coupling
  // iterations of a step change f+ alone)
  if (!nm->mc_valid) {
    for (int i = 0; i < n; i++) t[i] = a[0] * nm->Y[i] + a[2] * nm->V[i] + a[3] * nm->A[i];
    mgu_band_symv(n, s->kd, s->ldab, s->M, 1.0, t, 0.0, nm->mc);
    for (int i = 0; i < n; i++) t[i] = a[1] * nm->Y[i] + a[4] * nm->V[i] + a[5] * nm->A[i];
    mgu_band_symv(n, s->kd, s->ldab, s->C, 1.0, t, 1.0, nm->mc);
    nm->mc_valid = 1;
  }
  for (int i = 0; i < n; i++) r[i] = (f_next ? f_next[i] : 0.0) + nm->mc[i];
  // pre-factored banded solve (same as dpbtrs, cheaper for one column)
  mgu_band_cholsolve(n, s->kd, s->ldab, nm->keff, nm->kinv, r);
  int bad = 0;
  for (int i = 0; i < n; i++) {
    bad |= !isfinite(r[i]);
    nm->Yt[i] = r[i];
    nm->At[i] = a[0] * (r[i] - nm->Y[i]) - a[2] * nm->V[i] - a[3] * nm->A[i];
    nm->Vt[i] = nm->V[i] + a[6] * nm->A[i] + a[7] * nm->At[i];
  }
  if (bad) {
    nm->have_trial = 0;  // the committed state is untouched
    return MG_ERR_NONFINITE;
  }
  if (Y_next) memcpy(Y_next, nm->Yt, (size_t)n * sizeof(double));
  nm->have_trial = 1;
  return MG_OK;
}

int mg_newmark_zero_range(mgNewmark* nm, int first, int count) {
  if (first < 0 || count < 0 || first + count > nm->sys.n) return MG_ERR_INPUT;
  for (int i = first; i < first + count; i++) nm->Y[i] = nm->V[i] = nm->A[i] = 0.0;
  nm->have_trial = 0;
  nm->mc_valid = 0;
  return MG_OK;
}

int mg_newmark_commit(mgNewmark* nm) {
  if (!nm->have_trial) return MG_ERR_INPUT;
  double* p;
  p = nm->Y, nm->Y = nm->Yt, nm->Yt = p;
  p = nm->V, nm->V = nm->Vt, nm->Vt = p;
  p = nm->A, nm->A = nm->At, nm->At = p;
  nm->have_trial = 0;
  nm->mc_valid = 0;
  nm->steps++;
  return MG_OK;
}

const double* mg_newmark_Y(const mgNewmark* nm) { return nm->Y; }
const double* mg_newmark_V(const mgNewmark* nm) { return nm->V; }
const double* mg_newmark_A(const mgNewmark* nm) { return nm->A; }
const double* mg_newmark_trial_Y(const mgNewmark* nm) { return nm->Yt; }
const double* mg_newmark_trial_V(const mgNewmark* nm) { return nm->Vt; }
const double* mg_newmark_trial_A(const mgNewmark* nm) { return nm->At; }
long mg_newmark_steps(const mgNewmark* nm) { return nm->steps; }
double mg_newmark_dt(const mgNewmark* nm) { return nm->dt; }

double mg_newmark_energy(const mgNewmark* nm) {
  const mgBandSystem* s = &nm->sys;
  int n = s->n;
  double e = 0.0;
  mgu_band_symv(n, s->kd, s->ldab, s->M, 1.0, nm->V, 0.0, nm->t);
  for (int i = 0; i < n; i++) e += 0.5 * nm->V[i] * nm->t[i];
  mgu_band_symv(n, s->kd, s->ldab, s->K, 1.0, nm->Y, 0.0, nm->t);
  for (int i = 0; i < n; i++) e += 0.5 * nm->Y[i] * nm->t[i];
  return e;
}
