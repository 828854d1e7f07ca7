// torquesize: joint trajectories generated from waypoints (the YAML spec of `torquesize traj`).
//
// Profiles, per segment (waypoint i to waypoint i + 1), all evaluated analytically (q, qd and qdd
// come from the same closed form, never from differences):
//   quintic      timed. Quintic Hermite with the waypoints' qd (0 where not given) and zero
//                acceleration at both ends: with tau = (t - t_i) / T, T = t_(i+1) - t_i,
//                q = q0 + (q1 - q0) s(tau) + T (qd0 h2(tau) + qd1 h3(tau)),
//                s = 10 tau^3 - 15 tau^4 + 6 tau^5, h2 = tau - 6 tau^3 + 8 tau^4 - 3 tau^5,
//                h3 = -4 tau^3 + 7 tau^4 - 3 tau^5.
//   trapezoidal  untimed, rest to rest. Each joint's time-optimal trapezoid under its velocity
//                and acceleration limits: T_j = D/v + v/a when D > v^2/a, else 2 sqrt(D/a).
//                The segment lasts T = max_j T_j; every other joint keeps its acceleration limit
//                and cruises slower: vc = 2 D / (T + sqrt(T^2 - 4 D / a)) (the root of
//                D = vc (T - vc / a)), accelerating for vc / a at each end.
//   scurve       untimed, rest to rest. Each joint's time-optimal symmetric 7-phase jerk-limited
//                profile (jerk +j, 0, -j; cruise; -j, 0, +j) under velocity, acceleration and jerk
//                limits, including the cases where the acceleration or velocity limit is not
//                reached: with Tj = a/j, T_j = D/v + v/a + a/j when v >= a^2/j and
//                D >= v (v/a + a/j); the peak velocity is lowered otherwise. The segment lasts
//                T = max_j T_j; every other joint is uniformly time-scaled by lambda = T / T_j
//                (q(t) = p(t / lambda)), which scales its velocity, acceleration and jerk by
//                1/lambda, 1/lambda^2, 1/lambda^3.
//   spline       timed. The C2 interpolating cubic spline through all waypoints with clamped
//                ends, qd = 0 at the first and the last waypoint (rest to rest).
// dwell (s) adds a rest at every waypoint after the first (the last included); for timed
// profiles waypoint i is reached at t_i + (i - 1) dwell. With dwell > 0 a spline stops at every
// waypoint: it is split into one clamped cubic per segment (qdd jumps at the rests).
// Samples are taken at t_0 + k / rate (t_0 = the first waypoint's t for timed profiles, else 0),
// plus a final sample at the exact end time (the last grid sample is moved there when it is within
// 1e-6 / rate of it).
#ifndef TORQUESIZE_WAYPOINTS_H
#define TORQUESIZE_WAYPOINTS_H

#include <stddef.h>

#include "torquesize/export.h"
#include "torquesize/model.h"
#include "torquesize/status.h"
#include "torquesize/trajectory.h"

#ifdef __cplusplus
extern "C" {
#endif

//------------------------------------------------------------------------------------------------
// Waypoint spec
//------------------------------------------------------------------------------------------------

typedef enum ts_wp_profile {
  TS_WP_QUINTIC,
  TS_WP_TRAPEZOIDAL,
  TS_WP_SCURVE,
  TS_WP_SPLINE,
  TS_WP_PROFILE_COUNT
} ts_wp_profile;

// "quintic", "trapezoidal", "scurve", "spline"; "?" out of range. Never NULL.
TS_API const char* ts_wp_profile_name(ts_wp_profile p);

// A loaded waypoint spec; plain data, validated at load.
typedef struct ts_waypoints {
  int ndof;                             // joints (1 .. TS_MAX_DOF)
  char names[TS_MAX_DOF][TS_NAME_MAX];  // joint names, in column order (ndof), unique
  double rate;                          // output samples per second (1/s), > 0
  ts_wp_profile profile;                // profile of every segment
  int nw;                               // waypoints (>= 2)
  double* t;                            // waypoint times (s) (nw), increasing; NAN where not given
  double* q;                            // waypoint positions (rad or m) (nw x ndof)
  double* qd;               // waypoint velocities (rad/s or m/s) (nw x ndof), 0 if not given
  double vmax[TS_MAX_DOF];  // velocity limits (rad/s or m/s) (ndof), > 0; NAN if not given
  double amax[TS_MAX_DOF];  // acceleration limits (rad/s^2 or m/s^2) (ndof); NAN likewise
  double jmax[TS_MAX_DOF];  // jerk limits (rad/s^3 or m/s^3) (ndof); NAN likewise
  double dwell;             // rest at each waypoint after the first (s), >= 0
  char* source;             // file name used in messages
  // Cartesian waypoints (ik.h): a waypoint gives the tool pose instead of q
  int ncart;     // waypoints that give a tool pose (0: every waypoint gives q)
  double* xyz;   // tool positions (m) (nw x 3) in the base frame; NAN rows for joint waypoints
  double* rpy;   // tool orientations roll, pitch, yaw (rad) (nw x 3), R = Rz(y) Ry(p) Rx(r);
                 // NAN rows where not given (joint waypoints, position-only tool poses)
  int* line;     // where each waypoint's mapping starts in source (nw), 1-based
  int* col;      // (nw), 1-based
  int has_seed;  // 1 when the spec gives `seed`
  double seed[TS_MAX_DOF];      // IK start of waypoints[0] when it gives xyz (rad or m) (ndof)
  int joints_line, joints_col;  // where `joints` is in source
} ts_waypoints;

// Load a waypoint spec ("-" reads standard input); the caller owns *out (ts_waypoints_destroy).
// Keys: joints (names), rate, profile, waypoints ({t?, q[ndof], qd?[ndof]}; q accepts angles
// such as "30 deg"), limits {velocity[ndof], acceleration[ndof], jerk[ndof]} (required by
// trapezoidal: velocity and acceleration; scurve: all three; checked > 0 whenever given), dwell.
// t is required (and strictly increasing) for quintic and spline, ignored otherwise; qd only
// with quintic and dwell 0. A waypoint may give the tool pose {t?, xyz[3], rpy?[3]} instead of q
// (rpy angles such as "90 deg"; without rpy only the position is asked for); its q row is then
// NAN until a task (ik.h) solves it. Joint and Cartesian waypoints may be mixed in one spec;
// `seed: [ndof]` (angles as q) starts the IK of waypoints[0], only when that gives xyz. On failure
// *out is NULL, TS_ERR_INPUT (or TS_ERR_IO / TS_ERR_NOMEM) is returned and err holds
// "FILE:LINE:COL: error: message".
TS_API ts_status ts_waypoints_load(ts_waypoints** out, const char* path, char* err, size_t err_sz);

// Free a spec; accepts NULL.
TS_API void ts_waypoints_destroy(ts_waypoints* w);

// Duration of the motion from waypoint i to i + 1 (s), without the dwell: t_(i+1) - t_i for
// timed profiles, the slowest joint's minimum time for trapezoidal and scurve. 0 <= i < nw - 1.
TS_API double ts_waypoints_segment_time(const ts_waypoints* w, int i);

// Sample the trajectory of w (see the top of this header) into a new trajectory *out (owned by
// the caller, ts_traj_destroy) of w->ndof joints. On failure *out is NULL and err holds
// "FILE: error: message" (TS_ERR_INPUT: no motion, more than 1e7 samples, or a profile that is not
// finite; TS_ERR_NOMEM). A spec with Cartesian waypoints (ncart > 0) needs a model: this call
// refuses it with "FILE:LINE:COL: error: ..." at its first one; ts_task_solve() (ik.h) samples it.
TS_API ts_status ts_waypoints_generate(const ts_waypoints* w, ts_traj** out, char* err,
                                       size_t err_sz);

#ifdef __cplusplus
}
#endif

#endif  // TORQUESIZE_WAYPOINTS_H
