// torquesize: the reach of an arm (SPEC.md "Design studies that stay physical").
//
// Reach is the largest distance from the first joint's axis to the tool point over the joint
// ranges:
//   r(q)  = |(p(q) - p0) x z0|                                           (m)
//   reach = max r(q),  q_k in [lo_k, hi_k]
// with p(q) the tool frame's origin (ts_dyn_link_pose(m, w, R, p, m->n, q)), z0 the first joint's
// axis (the z axis of its joint frame) and p0 its origin, in the base frame. For a base joint
// about a vertical axis it is the largest horizontal distance of the tool point from that axis.
// The first joint never changes r: a revolute one turns the arm about z0 and a prismatic one
// moves it along its line of motion z0 (so for a prismatic first joint reach is the distance
// from that line, and the joint needs no range). It is held at 0 (or at the middle of a range
// that excludes 0). The other joints range over their ranges; a revolute joint without one over
// [-pi, pi]; a prismatic joint (after the first) without one is an error.
//
// How the maximum is found depends on how many joints r depends on (found by evaluating it at
// fixed quasi-random poses with each joint moved in turn, as in worst.h):
//   none      TS_REACH_CONSTANT     one evaluation
//   one angle TS_REACH_CLOSED_FORM  r^2 is a trigonometric polynomial of degree 2 in the angle
//                                   (p is affine in cos q, sin q): its 5 coefficients from 5
//                                   evaluations, checked at 2 more; the maximum is at a range end
//                                   or a root of its derivative, bracketed on a 0.25 deg grid and
//                                   bisected to rounding (exact to rounding, save a maximum and
//                                   a minimum closer than 0.25 deg, which could be missed)
//   1 or 2    TS_REACH_GRID         a dense grid over the ranges (ends included), then NLopt
//                                   LN_BOBYQA (LN_COBYLA for one variable) from the grid's best
//                                   local maxima, within the bounds
//   3 or more TS_REACH_GLOBAL       NLopt GN_DIRECT_L and a Halton sample, then LN_BOBYQA from
//                                   DIRECT's best point and from the sample's best points
// Every method is deterministic (no random numbers; NLopt's generator is seeded all the same).
//
// An upper bound that holds over any ranges, when every joint after the first is revolute: with
// o_i the origin of joint frame i (a point on axis i, fixed in links i-1 and i),
//   reach <= |(o_1 - p0) x z0| + sum_{i=1}^{n-2} |o_(i+1) - o_i| + |p - o_(n-1)|
// (every term is constant over q; the triangle inequality). When the maximum found attains it
// (to 1e-9 m), the result is proven to be the maximum whatever the method: a chain whose links
// can all line up radially, such as a planar arm with full ranges.
#ifndef TORQUESIZE_REACH_H
#define TORQUESIZE_REACH_H

#include <stddef.h>

#include "torquesize/export.h"
#include "torquesize/model.h"
#include "torquesize/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum ts_reach_method {
  TS_REACH_CONSTANT,     // depends on no joint: one evaluation (exact)
  TS_REACH_CLOSED_FORM,  // depends on one angle: a degree-2 trigonometric polynomial (exact)
  TS_REACH_GRID,         // 1 or 2 variables: dense grid + local polish
  TS_REACH_GLOBAL,       // 3 or more: DIRECT-L and a Halton sample + local polish
  TS_REACH_LOCAL,        // ts_reach_track: a local polish from a given pose (a lower bound)
  TS_REACH_METHOD_COUNT
} ts_reach_method;

// "constant", "closed-form", "grid", "global", "local"; NULL for an out-of-range value.
TS_API const char* ts_reach_method_name(ts_reach_method m);

typedef struct ts_reach_settings {
  int grid_1d;             // grid points over one variable's range (default 721)
  int grid_2d;             // grid points per variable over two (default 181)
  int max_evaluations;     // DIRECT-L evaluations (default 20000)
  int samples;             // Halton points (default 4000)
  int starts;              // local polishes from the best points found (default 8)
  int polish_evaluations;  // evaluations of each local polish (default 4000)
  double xtol;             // local polish tolerance (rad or m) (default 1e-10)
  unsigned seed;           // NLopt's random seed (default 1)
} ts_reach_settings;

// The defaults above.
TS_API ts_reach_settings ts_reach_default_settings(void);

typedef struct ts_reach_result {
  double reach;            // the largest distance found from the first joint's axis (m)
  double q[TS_MAX_DOF];    // the pose where it occurs (n) (rad or m)
  double p[3];             // the tool point there, base frame (m)
  double bound;            // the upper bound above (m); NAN when a joint after the first is
                           // prismatic
  int proven;              // 1 when reach >= bound - 1e-9 m: reach is the maximum
  ts_reach_method method;  // how it was found
  int vars;                // how many joints it depends on (the dimension searched)
  int evaluations;         // evaluations of r spent
} ts_reach_result;

//------------------------------------------------------------------------------------------------
// Workspace
//------------------------------------------------------------------------------------------------

typedef struct ts_reach_ws ts_reach_ws;

// A workspace for models of m's number of joints (it keeps no pointer to m: an optimiser edits
// its model and calls ts_reach() per design); s may be NULL for the defaults. TS_ERR_USAGE for
// bad settings or n out of 1 .. TS_MAX_DOF; TS_ERR_NOMEM. The caller owns *out and frees it with
// ts_reach_ws_destroy(). Every allocation of ts_reach() happens here, except NLopt's own state,
// which it allocates once per local or global search.
TS_API ts_status ts_reach_ws_create(ts_reach_ws** out, const ts_model* m,
                                    const ts_reach_settings* s);

// Free a workspace; accepts NULL.
TS_API void ts_reach_ws_destroy(ts_reach_ws* w);

//------------------------------------------------------------------------------------------------
// Reach
//------------------------------------------------------------------------------------------------

// The reach of m over its joint ranges (see the top of this file) into out. TS_ERR_INPUT with a
// message naming the joint (into err, may be NULL) when a prismatic joint after the first has no
// range; TS_ERR_USAGE when w was made for another number of joints or an argument is NULL.
TS_API ts_status ts_reach(const ts_model* m, ts_reach_ws* w, ts_reach_result* out, char* err,
                          size_t err_sz);

// The reach tracked from a pose: a local polish (LN_BOBYQA, LN_COBYLA for one joint) of r over
// the ranges from q_start (n; clamped into the ranges), so that its result is at least
// r(q_start) and at most the reach. For a search over designs (the optimiser): seeded with the
// previous design's pose, it follows the maximum as long as the design changes smoothly, for a
// few hundred evaluations instead of ts_reach's thousands. Errors as ts_reach.
TS_API ts_status ts_reach_track(const ts_model* m, ts_reach_ws* w, const double* q_start,
                                ts_reach_result* out, char* err, size_t err_sz);

// r(q) = |(p(q) - p0) x z0| (m), the distance of the tool point from the first joint's axis at q
// (n). Allocates nothing.
TS_API double ts_reach_distance(const ts_model* m, ts_reach_ws* w, const double* q);

#ifdef __cplusplus
}
#endif

#endif  // TORQUESIZE_REACH_H
