// torquesize: what-if sweeps (SPEC.md "Sweep CSV"): a full grid of model values (by path, see
// path.h) and, optionally, trajectory speed factors, each point evaluated over a whole trajectory.
//
// Axes. An axis is PATH=START:STOP:STEP (or, for the speed factor, START:STOP:STEP). Ranges are
// inclusive: the values are START + i * STEP for i = 0, 1, ... while they do not pass STOP. A STEP
// that does not divide the span stops at the last value <= STOP (>= STOP for a descending range,
// STEP < 0). A value within 1e-9 * |STEP| of STOP counts as STOP (and is written as STOP), so
// 0.1:0.3:0.1 has three values. STEP must be non-zero and have the sign of STOP - START (any
// non-zero STEP when START = STOP: one value). Speed factors must be positive.
//
// Order. Point index p runs over the full grid with the first axis slowest and the last fastest;
// the speed axis, when present, always comes last (fastest of all). Row p is the same whatever the
// thread count or the block size.
//
// Evaluation. Each point starts from the model as given to ts_sweep_create() (a fresh copy of its
// fields, so no point depends on another), sets every path axis in order, calls ts_model_update(),
// scales the trajectory by the speed factor (ts_traj_scale_speed), computes the metrics exactly as
// ts_metrics_traj() does and checks them with ts_check_limits() against the budget and margin. A
// budget limit overrides the model's, even when an axis varies that limit. A point the model
// refuses (ts_path_set or ts_model_update fails) gets NAN metrics and pass = 0, and is counted.
//
// Threads. Points are computed in blocks (of `block` points) over `threads` pthreads, each owning
// a model copy, dynamics workspace, metrics accumulator and trajectory buffer created once; nothing
// allocates per point. Rows are handed to the callback in order on the calling thread, block by
// block, so memory does not grow with the grid.
//
// Shards. With shard_n > 1 only the points whose index is shard_k mod shard_n are evaluated and
// handed on, in index order: row r of shard K is point K + r * N. The N shards together hold every
// row of the full table exactly once; taking row r of shard (p mod N) for p = 0, 1, ... restores
// its order. (`torquesize sweep` writes the CSV header in shard 0 only, so `cat` of the shard files
// is the full table's header and rows, its rows grouped by shard.)
#ifndef TORQUESIZE_SWEEP_H
#define TORQUESIZE_SWEEP_H

#include <stddef.h>

#include "torquesize/dynamics.h"
#include "torquesize/export.h"
#include "torquesize/model.h"
#include "torquesize/path.h"
#include "torquesize/sizing.h"
#include "torquesize/status.h"
#include "torquesize/trajectory.h"
#include "torquesize/waypoints.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TS_SWEEP_AXIS_MAX 32  // axes of one sweep (the speed axis included)

// One axis of the grid.
typedef struct ts_sweep_axis {
  int is_speed;  // 1 for the trajectory speed factor, 0 for a model path
  ts_path path;  // the model path (is_speed = 0); path.text is "speed" for the speed axis
  double start, stop, step;
  size_t count;  // number of values, >= 1
  int decimals;  // digits after the point of START and STEP as written, the most of the two:
                 // the values start + i step are rounded to them (0.35, not 0.35009999999999997);
                 // -1 (no rounding) when either has an exponent or more than 15
} ts_sweep_axis;

// Parse "START:STOP:STEP" into a (the path is left as it is; count is set). TS_ERR_INPUT with a
// message in err for bad syntax, a non-finite number, a zero step or one of the wrong sign, or
// more than 2^40 values.
TS_API ts_status ts_sweep_range_parse(ts_sweep_axis* a, const char* range, char* err,
                                      size_t err_sz);
// Parse "PATH=START:STOP:STEP" against m (path.h). TS_ERR_INPUT with a message for bad syntax or
// an unknown path.
TS_API ts_status ts_sweep_axis_parse(ts_sweep_axis* a, const ts_model* m, const char* text,
                                     char* err, size_t err_sz);
// The speed axis from "START:STOP:STEP"; START and STOP must be positive.
TS_API ts_status ts_sweep_speed_parse(ts_sweep_axis* a, const char* range, char* err,
                                      size_t err_sz);
// Value i of an axis (0 <= i < count).
TS_API double ts_sweep_axis_value(const ts_sweep_axis* a, size_t i);

typedef struct ts_sweep_settings {
  ts_method method;          // TS_METHOD_LE by default
  const ts_budget* budget;   // may be NULL; borrowed
  double margin;             // 0 by default; in (-inf, 1)
  int threads;               // 0: every online core (sysconf)
  size_t block;              // points per block; 0: 256
  size_t shard_k, shard_n;   // shard_n = 1 (default): every point
  int fast;                  // 1 (default): use the linear fast path when every axis allows it
  const ts_waypoints* task;  // a Cartesian task (ik.h) held fixed, or NULL: every point solves
                             // the joint trajectory again (from the spec's seeds, as `traj
                             // --model` does); tr must then be the task solved for m, and the
                             // profile timed (quintic, spline). A point whose pose is unreachable
                             // is refused. With only mass axes the fast path keeps tr. Borrowed.
} ts_sweep_settings;

TS_API ts_sweep_settings ts_sweep_default_settings(void);

// One row: values (naxes), then per joint (n) peak |tau|, RMS tau and the largest utilisation of
// its limits (ts_joint_check.max_util; NAN when the joint has no limit), pass 1/0.
typedef struct ts_sweep_row {
  size_t index;          // the point's index in the full grid
  const double* values;  // (naxes)
  const double* peak;    // (n)
  const double* rms;     // (n)
  const double* util;    // (n)
  int pass;
  int refused;  // 1 when the model refused the point (metrics NAN, pass 0)
} ts_sweep_row;

// Called for every row in order; non-zero stops the run (ts_sweep_run returns TS_ERR_IO).
typedef int (*ts_sweep_row_fn)(void* ctx, const ts_sweep_row* row);

typedef struct ts_sweep ts_sweep;

// A sweep of model m over trajectory tr (m->n joints, >= 2 samples) along axes (1 ..
// TS_SWEEP_AXIS_MAX; at most one speed axis, which is moved to the end; each path at most once).
// m, tr and axes are copied or borrowed: tr and settings->budget must outlive the sweep. The only
// call that allocates. TS_ERR_USAGE (message in err) for bad settings (shard_k >= shard_n, ...).
TS_API ts_status ts_sweep_create(ts_sweep** out, const ts_model* m, const ts_traj* tr,
                                 const ts_sweep_axis* axes, int naxes,
                                 const ts_sweep_settings* settings, char* err, size_t err_sz);

// The fast path. Joint torques are affine in every body's inertial parameters, so where every
// axis is a mass (a link's mass or density with its shape, an actuator's mass, the payload's
// mass), tau(x) = tau(x0) + sum_k (x_k - x0_k) g_k exactly, with g_k the torque of one unit of
// axis k: the trajectory's dynamics run 1 + naxes times at creation and each point costs only
// the sums and the metrics. A model with a drive train takes the full path (its checks need every
// station, the reaction wrench and the winding's temperature). 1 when the sweep s uses it.
TS_API int ts_sweep_is_fast(const ts_sweep* s);
TS_API void ts_sweep_destroy(ts_sweep* s);

// The axes in grid order (speed last) and their number.
TS_API const ts_sweep_axis* ts_sweep_axes(const ts_sweep* s, int* naxes);
// Points of the full grid (product of the counts) and of this shard.
TS_API size_t ts_sweep_points(const ts_sweep* s);
TS_API size_t ts_sweep_shard_points(const ts_sweep* s);
// The axis values of point index (naxes).
TS_API void ts_sweep_point_values(const ts_sweep* s, size_t index, double* values);

// Evaluate every point of the shard, handing the rows to fn in order. TS_ERR_NOMEM when a thread
// cannot start, TS_ERR_IO when fn stops the run. *refused (may be NULL) counts refused points and
// first_err (may be NULL) gets the first refusal's message.
TS_API ts_status ts_sweep_run(ts_sweep* s, ts_sweep_row_fn fn, void* ctx, size_t* refused,
                              char* first_err, size_t err_sz);

#ifdef __cplusplus
}
#endif

#endif  // TORQUESIZE_SWEEP_H
