// torquesize: natural frequencies of the arm about a pose (SPEC.md Part 2, "modes").
//
// Small motions dq about a pose q at rest obey M(q) ddq + K dq = 0, with
//   K = diag(k_i) + dG/dq(q),
// k_i the joint's stiffness (ts_stiff_joint, stiffness.h): its gear's torsional stiffness (the
// motor side held still, as a position-controlled drive holds it) in series with the bending of
// a tube link it moves, plus its spring's stiffness;
// dG/dq the gravity stiffness (by central differences of G). The modes solve the symmetric
// generalized eigenproblem K v = w^2 M v (LAPACKE dsygv). A joint without stiffness and without
// gravity stiffness gives a mode of frequency 0 (it moves freely); a negative w^2 is a pose that
// gravity tips over (unstable), reported as such.
#ifndef TORQUESIZE_MODES_H
#define TORQUESIZE_MODES_H

#include "torquesize/dynamics.h"
#include "torquesize/export.h"
#include "torquesize/model.h"
#include "torquesize/status.h"

#ifdef __cplusplus
extern "C" {
#endif

// The joint stiffness matrix of m at q (n x n, row-major): diag(gear stiffness + spring) + dG/dq.
TS_API void ts_modes_stiffness(const ts_model* m, ts_dyn_ws* w, double* K, const double* q);

// The modes about q: w2 (n) the eigenvalues w^2 ((rad/s)^2) in increasing order, and, when shapes
// is not NULL, the mode shapes (n x n, row k the shape of mode k, M-normalised: v' M v = 1).
// work holds 4 n^2 doubles (caller-owned); nothing is allocated. TS_ERR_INTERNAL when LAPACK fails
// (M not positive definite: a joint that moves no inertia).
TS_API ts_status ts_modes(const ts_model* m, ts_dyn_ws* w, double* w2, double* shapes, double* work,
                          const double* q);

// What mode k of the eigenvalues w2 (n, increasing) is: held by a stiffness, free (|w^2| within
// 1e-8 of the largest |w^2|, or of 1: nothing holds it at this pose) or unstable (w^2 < 0:
// gravity tips the pose over).
typedef enum ts_mode_state { TS_MODE_HELD, TS_MODE_FREE, TS_MODE_UNSTABLE } ts_mode_state;

// The frequency of mode k in Hz, sqrt(w^2) / 2 pi, and its state (may be NULL); 0 when the mode
// is free or unstable.
TS_API double ts_modes_frequency(const double* w2, int n, int k, ts_mode_state* state);

#ifdef __cplusplus
}
#endif

#endif  // TORQUESIZE_MODES_H
