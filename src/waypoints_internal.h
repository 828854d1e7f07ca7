// torquesize (private): the waypoint sampler with its scratch kept by the caller, so that a task
// (ik.h) samples again and again without allocating.
#ifndef TS_WAYPOINTS_INTERNAL_H
#define TS_WAYPOINTS_INTERNAL_H

#include "torquesize/waypoints.h"

typedef struct ts_wp_prof ts_wp_prof;

// what ts_wp_sample works in, sized for one spec's nw and ndof
typedef struct ts_wp_scratch {
  double* S;       // segment start times (s) (nw - 1)
  double* T;       // segment motion times (s) (nw - 1)
  ts_wp_prof* pr;  // trapezoidal and scurve plans ((nw - 1) x ndof), NULL for timed profiles
  double* M;       // spline moments (nw x ndof + 2 (nw - 1) x ndof), NULL unless spline
  double* work;    // spline elimination (2 nw), NULL unless spline
} ts_wp_scratch;

// allocate the scratch for w; TS_ERR_NOMEM (s zeroed) on failure
ts_status ts_wp_scratch_init(ts_wp_scratch* s, const ts_waypoints* w);
// free it; a zeroed scratch is fine
void ts_wp_scratch_free(ts_wp_scratch* s);

// ts_waypoints_generate's sampling of w (every q row given) into *io: the caller's trajectory is
// filled in place when it has w->ndof joints and the sample count, else a new one replaces it
// (the old one is destroyed). On failure *io is left as it was (its samples possibly overwritten).
ts_status ts_wp_sample(const ts_waypoints* w, ts_wp_scratch* s, ts_traj** io, char* err,
                       size_t err_sz);

#endif  // TS_WAYPOINTS_INTERNAL_H
