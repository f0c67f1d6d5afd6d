/* Helpers shared by the compiler's sections: located errors, point maps
 * (small-rotation kinematics of rigid attachments), DOF names. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "compile/compile_internal.h"

int mg_cerr(char* err, size_t errsz, const mgSrcLoc* loc, const char* key, const char* fmt, ...) {
  char msg[768];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof(msg), fmt, ap);
  va_end(ap);
  if (loc && loc->file)
    snprintf(err, errsz, "%s:%d:%d: %s: %s", loc->file, loc->line, loc->col, key, msg);
  else
    snprintf(err, errsz, "%s: %s", key, msg);
  return -1;
}

/* A(d) = [[I, -skew(d)], [0, I]]: translation of a point offset by d from the
 * CG under a small rotation theta is t + theta x d = t - skew(d) theta. */
void mg_offset_matrix(const double d[3], double A[36]) {
  memset(A, 0, 36 * sizeof(double));
  for (int i = 0; i < 6; i++) A[i * 6 + i] = 1;
  /* -skew(d) = [[0, d2, -d1], [-d2, 0, d0], [d1, -d0, 0]] */
  A[0 * 6 + 4] = d[2];
  A[0 * 6 + 5] = -d[1];
  A[1 * 6 + 3] = -d[2];
  A[1 * 6 + 5] = d[0];
  A[2 * 6 + 3] = d[1];
  A[2 * 6 + 4] = -d[0];
}

void mg_matmul6(const double A[36], const double B[36], double C[36]) {
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) {
      double s = 0;
      for (int k = 0; k < 6; k++) s += A[i * 6 + k] * B[k * 6 + j];
      C[i * 6 + j] = s;
    }
}

void mg_point_map_make(const mgModel* m, int body, const double p[3], mgPointMap* pm) {
  if (body < 0) { /* the track: no coordinates */
    for (int j = 0; j < 6; j++) pm->dof[j] = -1;
    memset(pm->P, 0, sizeof(pm->P));
    memset(pm->R, 0, sizeof(pm->R));
    pm->nfree = 0;
    return;
  }
  const double* T = &m->body_T[36 * body];
  int root = m->body_root[body];
  double A[36], PT[36];
  mg_offset_matrix(p, A);
  mg_matmul6(A, T, PT);
  for (int j = 0; j < 6; j++) pm->dof[j] = root >= 0 ? m->root_dof[6 * root + j] : -1;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 6; j++) {
      pm->P[i * 6 + j] = pm->dof[j] >= 0 ? PT[i * 6 + j] : 0;
      pm->R[i * 6 + j] = pm->dof[j] >= 0 ? PT[(i + 3) * 6 + j] : 0;
    }
  pm->nfree = 0;
  for (int j = 0; j < 6; j++)
    if (pm->dof[j] >= 0) pm->free[pm->nfree++] = j;
}

const char* mg_dof_name(int axis) {
  static const char* const dof_names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  return axis >= 0 && axis < 6 ? dof_names[axis] : "?";
}
