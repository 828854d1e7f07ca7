// torquesize: how far the tool gives under static load, and the joints' stiffness as the modes
// see it (SPEC.md Part 2, "Design studies that stay physical": deflection_max, frequency_min).
//
// Static deflection of the tool point at a pose q, small and linear (superposed):
//   - gears: each joint whose gear gives a torsional stiffness k turns by dq_i = -tau_i / k_i,
//     tau = G(q) + J(q)' w the static joint torques (gravity, the model's external wrench w);
//     the tool point moves by J_v dq (J_v the linear rows of the tool Jacobian);
//   - tubes: each tube link is a cantilever clamped at the start of its segment (Euler-Bernoulli,
//     bending only: no shear, torsion or stretching), loaded by its own weight (uniform, w per
//     length) and by point loads: its mounted bodies, the next joint's actuator, the payload, the
//     bodies beyond it and the external wrench, each at its position's projection s = a onto
//     the segment (clamped to [0, L]), with the couple of its offset. With E I the tube's bending
//     stiffness, a transverse force P at a turns the tube's end by (e x P) a^2 / 2 E I and moves
//     it by P a^2 (3 L - a) / 6 E I (at a = L: P L^3 / 3 E I); a couple C at a turns it by
//     C a / E I and moves it by (C x e)(a L - a^2 / 2) / E I; the own weight w by
//     (e x w) L^3 / 6 E I and w L^4 / 8 E I. The tool point moves by the end's displacement
//     plus the end's rotation crossed with the arm from the end to the tool point.
// Links given by mass, COM and inertia are rigid.
//
// Joint stiffness for the modes (modes.h): a joint's gear stiffness k_g in series with the
// bending of the tube it moves, lumped as a torsional spring: 1 / k = 1 / k_g + c, where
// c = (L / 3 E I) |e x z|^2 (e along the tube, z the joint's axis) is the tube's compliance at its
// end for a force across it, seen as a rotation about the joint (exact for a tube at right angles
// to its joint's axis, as in a planar arm; a tube along the axis adds nothing). Plus the joint's
// spring. A joint whose gear gives no stiffness has none (it moves freely in the modes).
#ifndef TORQUESIZE_STIFFNESS_H
#define TORQUESIZE_STIFFNESS_H

#include "torquesize/dynamics.h"
#include "torquesize/export.h"
#include "torquesize/model.h"

#ifdef __cplusplus
extern "C" {
#endif

// The tool point's static deflection at one pose.
typedef struct ts_deflection {
  double d[3];   // displacement of the tool point (m), base frame: d = d_gears + d_tubes
  double norm;   // |d| (m)
  double gears;  // |d_gears| (m): from the gears' torsion
  double tubes;  // |d_tubes| (m): from the tubes' bending
} ts_deflection;

// The deflection of the tool point at pose q under gravity and the model's external wrench (see
// above). Allocates nothing.
TS_API void ts_stiff_deflection(const ts_model* m, ts_dyn_ws* w, const double* q,
                                ts_deflection* out);

// The stiffness of joint i as the modes use it (N m/rad or N/m, see above): its gear in series
// with its tube, plus its spring; 0 when nothing holds it.
TS_API double ts_stiff_joint(const ts_model* m, int i);

#ifdef __cplusplus
}
#endif

#endif  // TORQUESIZE_STIFFNESS_H
