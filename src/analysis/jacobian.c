/* Numerical Jacobian by central differences (see include/maglev/linear.h). */
#include <math.h>
#include <string.h>

#include "maglev/linear.h"
#include "maglev/status.h"

size_t mg_jacobian_fd_work_size(int n) { return n > 0 ? 3 * (size_t)n : 0; }

int mg_jacobian_fd(mgRhsFn f, void* ctx, double t, int n, const double* x0, const double* xscale,
                   double rel_step, double* A, double* work) {
  if (!f || n <= 0 || !x0 || !A || !work || !isfinite(t)) return MG_ERR_INPUT;
  if (!(rel_step > 0)) rel_step = MG_JACOBIAN_REL_STEP;
  double* x = work;
  double* fp = work + n;
  double* fm = work + 2 * (size_t)n;
  memcpy(x, x0, sizeof(double) * (size_t)n);
  for (int j = 0; j < n; j++) {
    double xj = x0[j];
    double scale = xscale ? xscale[j] : 1.0;
    if (!isfinite(xj) || !(scale >= 0) || !isfinite(scale)) return MG_ERR_INPUT;
    /* h_j = rel_step * max(|x_j|, typical scale): truncation ~ h^2, rounding ~ eps/h */
    double h = rel_step * fmax(fabs(xj), scale);
    if (!(h > 0)) return MG_ERR_INPUT;
    /* use the representable steps actually taken */
    double xp = xj + h, xm = xj - h;
    double width = xp - xm;
    x[j] = xp;
    if (f(t, x, fp, ctx) != 0) return MG_ERR_CALLBACK;
    x[j] = xm;
    if (f(t, x, fm, ctx) != 0) return MG_ERR_CALLBACK;
    x[j] = xj;
    for (int i = 0; i < n; i++) {
      double d = (fp[i] - fm[i]) / width;
      if (!isfinite(d)) return MG_ERR_NONFINITE;
      A[(size_t)j * n + i] = d;
    }
  }
  return MG_OK;
}
