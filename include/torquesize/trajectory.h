// torquesize: joint trajectories (CSV), structure-of-arrays, and the cubic spline that derives
// velocities and accelerations where a CSV gives positions only.
#ifndef TORQUESIZE_TRAJECTORY_H
#define TORQUESIZE_TRAJECTORY_H

#include <stddef.h>
#include <stdio.h>

#include "torquesize/export.h"
#include "torquesize/model.h"
#include "torquesize/status.h"

#ifdef __cplusplus
extern "C" {
#endif

//------------------------------------------------------------------------------------------------
// Whole trajectory in memory
//------------------------------------------------------------------------------------------------

// A sampled joint trajectory; joint j of sample k is at index k * ndof + j.
typedef struct ts_traj {
  int ndof;        // joints per sample
  size_t ns;       // samples
  double* t;       // time (s) (ns), strictly increasing
  double* q;       // positions (rad or m) (ns x ndof)
  double* qd;      // velocities (rad/s or m/s) (ns x ndof)
  double* qdd;     // accelerations (rad/s^2 or m/s^2) (ns x ndof)
  double* wrench;  // (ns x 6) or NULL when the CSV has no fx..mz columns: per sample the wrench
                   // [fx, fy, fz, mx, my, mz] the tool applies to its surroundings (N, N m),
                   // base-frame axes, the moment about the tool point (owned; added to the
                   // model's constant `external` wrench, see dynamics.h)
} ts_traj;

// Allocate a trajectory of ns samples of ndof joints, zero-filled; NULL on failure.
TS_API ts_traj* ts_traj_create(int ndof, size_t ns);

// Free a trajectory; accepts NULL.
TS_API void ts_traj_destroy(ts_traj* tr);

// Give tr a zero-filled per-sample wrench (ns x 6) if it has none; TS_ERR_NOMEM on failure.
TS_API ts_status ts_traj_alloc_wrench(ts_traj* tr);

// Load a CSV trajectory for model m ("-" reads standard input). Columns are matched to the
// model's joints (q.<name>, <name> or q<i>; qd./qdd. likewise); missing velocities and
// accelerations are derived by ts_spline_derivs(). The optional columns fx, fy, fz, mx, my, mz
// (all six or none; a joint of that name takes a bare column name first) fill tr->wrench. On
// failure *out is NULL and err holds one line "FILE:LINE[:COL]: error: message" (COL the byte
// column of the bad field).
TS_API ts_status ts_traj_load(ts_traj** out, const char* path, const ts_model* m, char* err,
                              size_t err_sz);

// Run the same path S times faster: t /= S, qd *= S, qdd *= S^2 (S > 0); a wrench stays.
TS_API void ts_traj_scale_speed(ts_traj* tr, double S);

// dst (same ndof and ns, caller-owned) becomes src run S times faster; allocates nothing. src's
// wrench is copied where dst has one (ts_traj_alloc_wrench); a dst without one keeps none.
TS_API void ts_traj_copy_scaled(ts_traj* dst, const ts_traj* src, double S);

// A sample is at rest when every joint has |qd| <= TS_REST_TOL v and |qdd| <= TS_REST_TOL a,
// v and a the largest |qd| and |qdd| of any joint at any sample of the trajectory (a trajectory
// that never moves is at rest throughout). A dwell is a run of consecutive rest samples with
// non-zero duration: every interval t[k+1] - t[k] whose two samples are at rest is dwell time.
#define TS_REST_TOL 1e-9

// The trajectory's dwell time (s): the sum of the intervals between two rest samples.
TS_API double ts_traj_dwell_time(const ts_traj* tr);

// dst (same ndof and ns, caller-owned) becomes src with its motion S times faster and its dwells
// kept (S > 0): an interval between two rest samples keeps its length, every other is divided by
// S, so each moving stretch runs as ts_traj_copy_scaled would run it; qd *= S, qdd *= S^2 at every
// sample (a rest sample stays at rest within the tolerance); q, and the wrench where dst has one,
// copied. The first time is t[0] / S, as ts_traj_copy_scaled's. Duration: T_move / S + T_dwell.
// Allocates nothing.
TS_API void ts_traj_copy_keep_dwells(ts_traj* dst, const ts_traj* src, double S);

//------------------------------------------------------------------------------------------------
// Streaming reader (memory independent of the trajectory's length)
//------------------------------------------------------------------------------------------------

typedef struct ts_traj_reader ts_traj_reader;

// Open a CSV for model m and read its header. f is read from its current position and is not
// closed by the reader; fname is used in messages. The caller owns *out.
TS_API ts_status ts_traj_reader_open(ts_traj_reader** out, FILE* f, const char* fname,
                                     const ts_model* m, char* err, size_t err_sz);

// 1 when every joint has both velocity and acceleration columns (the file can be streamed).
TS_API int ts_traj_reader_complete(const ts_traj_reader* r);

// Read up to cap samples into caller buffers t (cap), q, qd, qdd (cap x ndof); qd and qdd may be
// NULL; columns a file lacks are left untouched. *got receives the count, 0 at the end.
// Checks each row (field count, finite numbers, time strictly increasing across calls).
TS_API ts_status ts_traj_reader_read(ts_traj_reader* r, size_t cap, size_t* got, double* t,
                                     double* q, double* qd, double* qdd, char* err, size_t err_sz);

// 1 when the file has the wrench columns fx, fy, fz, mx, my, mz.
TS_API int ts_traj_reader_has_wrench(const ts_traj_reader* r);

// ts_traj_reader_read that also reads the wrench columns into wrench (cap x 6, as ts_traj's)
// when it is not NULL; a file without them leaves it untouched.
TS_API ts_status ts_traj_reader_read_ext(ts_traj_reader* r, size_t cap, size_t* got, double* t,
                                         double* q, double* qd, double* qdd, double* wrench,
                                         char* err, size_t err_sz);

// Read the remaining samples of r into a new trajectory (*out, owned by the caller) and derive the
// velocities and accelerations the file lacks with ts_spline_derivs(). ts_traj_load() is
// ts_traj_reader_open() followed by this call.
TS_API ts_status ts_traj_reader_load(ts_traj_reader* r, ts_traj** out, char* err, size_t err_sz);

// Free a reader; accepts NULL.
TS_API void ts_traj_reader_close(ts_traj_reader* r);

//------------------------------------------------------------------------------------------------
// Cubic spline
//------------------------------------------------------------------------------------------------

// Derivatives of the interpolating cubic spline through (t[k], y[k * stride]), k < ns, at the
// knots: yd[k * stride], ydd[k * stride]. End conditions: not-a-knot for ns >= 4 (exact for any
// cubic), the parabola through the points for ns = 3, the straight line for ns = 2.
// work holds 4 * ns doubles (caller-owned). yd or ydd may be NULL. Requires ns >= 2.
TS_API void ts_spline_derivs(double* yd, double* ydd, const double* t, const double* y, size_t ns,
                             size_t stride, double* work);

#ifdef __cplusplus
}
#endif

#endif  // TORQUESIZE_TRAJECTORY_H
