// torquesize: natural frequencies about a pose (see modes.h).
#include "torquesize/modes.h"

#include "torquesize/stiffness.h"

#include <lapacke.h>
#include <math.h>
#include <string.h>

void ts_modes_stiffness(const ts_model* m, ts_dyn_ws* w, double* K, const double* q) {
  int n = m->n;
  double qp[TS_MAX_DOF], Gp[TS_MAX_DOF], Gm[TS_MAX_DOF];
  memcpy(qp, q, (size_t)n * sizeof *qp);
  // the gravity stiffness dG/dq by central differences, column by column
  for (int k = 0; k < n; k++) {
    double h = 1e-5 * fmax(1.0, fabs(q[k]));
    qp[k] = q[k] + h;
    ts_dyn_gravity(m, w, Gp, qp);
    qp[k] = q[k] - h;
    ts_dyn_gravity(m, w, Gm, qp);
    qp[k] = q[k];
    for (int i = 0; i < n; i++) K[i * n + k] = (Gp[i] - Gm[i]) / (2 * h);
  }
  // symmetric in theory (G is a gradient): keep it so
  for (int i = 0; i < n; i++) {
    for (int k = i + 1; k < n; k++) {
      double a = 0.5 * (K[i * n + k] + K[k * n + i]);
      K[i * n + k] = K[k * n + i] = a;
    }
  }
  for (int i = 0; i < n; i++) K[i * n + i] += ts_stiff_joint(m, i);
}

ts_status ts_modes(const ts_model* m, ts_dyn_ws* w, double* w2, double* shapes, double* work,
                   const double* q) {
  int n = m->n;
  double* K = work;
  double* M = work + (size_t)n * n;
  ts_modes_stiffness(m, w, K, q);
  ts_dyn_mass_matrix(m, w, M, q);
  // K v = lambda M v. K and M are symmetric, so their row-major storage is also column-major;
  // in column-major order (no transposed copies, no allocation) the eigenvectors come back as
  // the columns of K, i.e. K[k n + i] is component i of mode k: already the rows of shapes.
  double* lw = work + 2 * (size_t)n * n;  // 2 n^2 >= 3 n - 1, dsygv's least workspace
  lapack_int info = LAPACKE_dsygv_work(LAPACK_COL_MAJOR, 1, shapes ? 'V' : 'N', 'U', n, K, n, M, n,
                                       w2, lw, 2 * n * n);
  if (info != 0) return TS_ERR_INTERNAL;
  if (shapes) memcpy(shapes, K, (size_t)n * n * sizeof *shapes);
  return TS_OK;
}

double ts_modes_frequency(const double* w2, int n, int k, ts_mode_state* state) {
  double scale = 1.0;
  for (int i = 0; i < n; i++) scale = fmax(scale, fabs(w2[i]));
  ts_mode_state st = fabs(w2[k]) <= 1e-8 * scale ? TS_MODE_FREE
                     : w2[k] < 0                 ? TS_MODE_UNSTABLE
                                                 : TS_MODE_HELD;
  if (state) *state = st;
  return st == TS_MODE_HELD ? sqrt(w2[k]) / 6.283185307179586 : 0.0;
}
