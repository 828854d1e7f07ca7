// torquesize: inverse kinematics of the tool frame, and Cartesian tasks (waypoint specs whose
// waypoints give tool poses) solved into joint trajectories.
//
// Method: damped least squares (Levenberg-Marquardt) on the weighted pose error
//   e = [p_t - p(q); w_r omega],  omega = log(R_t R(q)')  (the rotation vector, base-frame axes),
//   F(q) = 1/2 e' e,
// with the tool point's geometric Jacobian J (dynamics.h, rows scaled alike: [J_v; w_r J_w]).
// Each iteration solves (J' J + lambda I) h = J' e by Cholesky and tries q + h, projected into
// the joint ranges. The damping adapts by the gain ratio rho = (F(q) - F(q + h)) / (h' g -
// 1/2 h' J'J h), g = J' e (Madsen, Nielsen, Tingleff, "Methods for non-linear least squares
// problems", 2004, sec. 3.2): a step with rho > 0 is taken and lambda *= max(1/3, 1 - (2 rho -
// 1)^3); otherwise lambda *= nu, nu *= 2. lambda starts at 1e-3 max diag(J' J). A step is
// shortened (its direction kept) to at most 0.5 rad (or m) per joint, so that a far target does
// not throw the arm into another basin of F.
// Weighting: w_r (m/rad, ts_ik_settings.rot_weight, default 1) converts orientation error into a
// length: 1 mrad of orientation weighs as much as 1 mm of position. It only matters where the
// pose cannot be reached (the compromise found); a reachable pose is met in both.
// Position only: with no target rotation the error is the 3 position rows alone.
// Joint ranges: every iterate stays in [lo, hi] (model.h `range`; a revolute joint without one
// ranges over [-pi, pi], as SPEC.md says, so a continuous joint is not wrapped; a prismatic joint
// without one is an error). A joint on a bound whose step points out of the range is held there
// for the step (its column is left out), so the search slides along the bound.
// The search is local: it finds the solution the seed leads to (the elbow branch of the seed), or
// the nearest local minimum of F when the pose is out of reach (then reported unreachable with
// the remaining errors: for a point beyond an arm's reach, |p_t| - reach).
#ifndef TORQUESIZE_IK_H
#define TORQUESIZE_IK_H

#include <stddef.h>

#include "torquesize/export.h"
#include "torquesize/model.h"
#include "torquesize/status.h"
#include "torquesize/trajectory.h"
#include "torquesize/waypoints.h"

#ifdef __cplusplus
extern "C" {
#endif

//------------------------------------------------------------------------------------------------
// Tool pose
//------------------------------------------------------------------------------------------------

// The tool pose is ts_dyn_link_pose(m, w, R, p, m->n, q) (dynamics.h): R (9, row-major), p (3).

// Rotation from roll, pitch, yaw (rad): R = Rz(y) Ry(p) Rx(r) (9, row-major), as the model's rpy.
TS_API void ts_ik_rpy_matrix(double R[9], const double rpy[3]);

// The rotation vector omega = theta a (rad) (3) of a rotation R (9, row-major): R = exp([omega]x),
// |omega| = theta in [0, pi]; exact near 0 and near pi.
TS_API void ts_ik_rotation_vector(double omega[3], const double R[9]);

//------------------------------------------------------------------------------------------------
// Solver
//------------------------------------------------------------------------------------------------

typedef enum ts_ik_status {
  TS_IK_CONVERGED,    // both errors within the tolerances
  TS_IK_UNREACHABLE,  // the search stopped (a local minimum, or max_iter) with an error left
  TS_IK_STATUS_COUNT
} ts_ik_status;

// "converged" / "unreachable"; "?" out of range. Never NULL.
TS_API const char* ts_ik_status_name(ts_ik_status s);

typedef struct ts_ik_settings {
  int max_iter;       // iterations (each one Jacobian; rejected tries count), > 0
  double tol_pos;     // converged when |p_t - p| <= tol_pos (m)
  double tol_rot;     // and |omega| <= tol_rot (rad) (ignored for position only)
  double rot_weight;  // w_r (m/rad): the orientation error's weight against the position's
} ts_ik_settings;

// max_iter 500, tol_pos 1e-12 m, tol_rot 1e-12 rad, rot_weight 1 m/rad.
TS_API ts_ik_settings ts_ik_default_settings(void);

typedef struct ts_ik_result {
  ts_ik_status status;
  int iterations;  // iterations used
  double pos_err;  // |p_t - p(q)| (m) at the returned q
  double rot_err;  // |log(R_t R(q)')| (rad) at the returned q; 0 for position only
} ts_ik_result;

typedef struct ts_ik_ws ts_ik_ws;

// A workspace for models of m->n joints (the dynamics workspace it needs included); NULL when out
// of memory or m->n is out of 1 .. TS_MAX_DOF. The caller owns it (ts_ik_ws_destroy).
TS_API ts_ik_ws* ts_ik_ws_create(const ts_model* m);

// Free a workspace; accepts NULL.
TS_API void ts_ik_ws_destroy(ts_ik_ws* w);

// The range IK uses for joint i: lo_hi = the joint's range, [-pi, pi] for a revolute joint
// without one. TS_ERR_INPUT, with "joint 'NAME' is prismatic and has no range: ..." in err (may be
// NULL), for a prismatic joint without one.
TS_API ts_status ts_ik_joint_range(const ts_model* m, int i, double lo_hi[2], char* err,
                                   size_t err_sz);

// Inverse kinematics of the tool frame: q (n) holds the seed on entry (projected into the
// ranges first) and the solution on return (in the ranges, also when unreachable: the best q
// found); res (may be NULL) the status, iterations and remaining errors. p_target (3, m) is the
// tool point in the base frame; R_target (9, row-major) its rotation, or NULL for position only.
// s NULL means ts_ik_default_settings(). Allocates nothing. Returns TS_OK whether or not the pose
// is reached (res says), TS_ERR_INPUT for a prismatic joint without a range or a target that is
// not finite, TS_ERR_USAGE for a workspace made for another joint count.
TS_API ts_status ts_ik_solve(const ts_model* m, ts_ik_ws* w, const ts_ik_settings* s, double* q,
                             ts_ik_result* res, const double p_target[3], const double* R_target);

//------------------------------------------------------------------------------------------------
// Cartesian tasks: a waypoint spec with tool poses, solved for a model
//------------------------------------------------------------------------------------------------

// The joint waypoints of a spec for a model and the trajectory through them. Joint waypoints keep
// their q; each Cartesian waypoint is solved by ts_ik_solve seeded from the waypoint before it
// (its given or solved q), the first from the spec's `seed` or, without one, from q = 0 projected
// into the ranges. A task remembers its last solution: the next ts_task_solve (a new design of
// the optimiser or the sweep, a changed length) seeds each Cartesian waypoint from its own
// previous solution, so the joint trajectory moves continuously with the design and stays on the
// same branch.
typedef struct ts_task ts_task;

// A task for spec (which must outlive the task and stay unchanged) and models shaped like m: the
// spec's joints must be m's joints, each once, in any order (columns map by name). Allocates the
// workspaces and the sampler's scratch. On failure *out is NULL and err holds "FILE:LINE:COL:
// error: message" (TS_ERR_INPUT: a joint name the model lacks or a model joint the spec lacks, a
// prismatic joint without a range; TS_ERR_NOMEM).
TS_API ts_status ts_task_create(ts_task** out, const ts_waypoints* spec, const ts_model* m,
                                char* err, size_t err_sz);

// Free a task; accepts NULL.
TS_API void ts_task_destroy(ts_task* t);

// Solve every Cartesian waypoint for m (same joints as at ts_task_create; lengths may differ) by
// ts_ik_solve with ts_ik_default_settings() and the seeds above, then sample the trajectory into
// *traj (spec->ndof joints, the spec's column order). *traj may be NULL or a trajectory from an
// earlier call: it is filled in place when its sample count is right, which for the timed
// profiles (quintic, spline) it always is (their times do not depend on q), so after the first
// call they allocate nothing; trapezoidal and scurve move as long as the limits need for the
// solved q, and a new trajectory replaces *traj (the old one destroyed) when the count changes.
// On an unreachable pose TS_ERR_INPUT with
// "FILE:LINE:COL: error: waypoint K: the tool pose is unreachable: it misses by D m (and A deg)"
// (K from 1, the location that of the waypoint; "and A deg" only where an orientation is asked
// for); *traj and the remembered solution are then unchanged. The sampler's errors are
// ts_waypoints_generate's (*traj's samples may then be overwritten; the solution is unchanged).
TS_API ts_status ts_task_solve(ts_task* t, const ts_model* m, ts_traj** traj, char* err,
                               size_t err_sz);

// The joint waypoints of the last successful solve (nw x ndof, the spec's column order), or the
// seeds before any; owned by the task.
TS_API const double* ts_task_q(const ts_task* t);

// Forget the last solution: the next solve seeds as the first one does (the spec's `seed`, each
// waypoint from the one before), exactly as `traj --model` solves the spec. The optimiser and the
// sweep reset before every design, so that a design's trajectory does not depend on the designs
// solved before it and is the one `traj --model` writes for it (with a task that leaves joints
// free, see ts_task_free_joints, any other seeding gives another pose).
TS_API void ts_task_reset(ts_task* t);

// The most joints a Cartesian waypoint of the last solve leaves free (the model's joints less the
// rank of the Jacobian rows it constrains: position, and orientation where it gives rpy), and
// that waypoint (from 0; -1 when none leaves any) in *waypoint (may be NULL). Above 0 the task is
// redundant: the pose the IK finds depends on its seed (a planar 3R arm given tool positions
// only); give rpy, or joint waypoints, to fix it.
TS_API int ts_task_free_joints(const ts_task* t, int* waypoint);

// Seed the next solve with the joint waypoints q (nw x ndof, the spec's column order, as
// ts_task_q gives them), as if a solve had found them. The sweep seeds every point from the base
// design's solution, so that a row does not depend on the points a thread solved before it.
TS_API void ts_task_seed(ts_task* t, const double* q);

// The IK result of Cartesian waypoint i (0 <= i < nw) in the last solve; a joint waypoint's is
// converged with zero errors.
TS_API ts_ik_result ts_task_result(const ts_task* t, int i);

#ifdef __cplusplus
}
#endif

#endif  // TORQUESIZE_IK_H
