// torquesize CLI (private): one loop that evaluates a trajectory for every command.
#ifndef TS_CLI_RUN_H
#define TS_CLI_RUN_H

#include <stddef.h>

#include "cli_util.h"
#include "torquesize/torquesize.h"

// A trajectory evaluation: every sample's torque and terms, handed to on_sample in order.
// A trajectory with every velocity and acceleration column streams in chunks (memory does not
// grow with its length); one without is loaded whole for the spline.
typedef struct ts_cli_run {
  const ts_model* m;
  ts_method method;
  double speed;  // --speed S: t / S, qd * S, qdd * S^2
  int terms;     // 1: on_sample gets every term; 0: terms is NULL (faster)
  // after the trajectory's header was read and before the first sample (to open outputs);
  // may be NULL; a non-zero return is the exit code to stop with
  int (*on_open)(void* ctx);
  // every sample, its inputs after --speed; terms is (TS_TERM_COUNT x n) or NULL (see terms);
  // non-zero stops
  int (*on_sample)(void* ctx, size_t k, double t, const double* q, const double* qd,
                   const double* qdd, const double* tau, const double* terms);
  void* ctx;
  // may be NULL: set before on_open to 1 when the trajectory has the wrench columns fx..mz (the
  // external term then includes them), else 0
  int* has_wrench;
  // may be NULL; when set, called instead of on_sample, with the sample's wrench at the tool too
  // (6: fx..mz of the trajectory, base-frame axes; NULL when the trajectory has none)
  int (*on_sample_wrench)(void* ctx, size_t k, double t, const double* q, const double* qd,
                          const double* qdd, const double* tau, const double* terms,
                          const double* wrench);
} ts_cli_run;

// Evaluate traj_path ("-" standard input); prints messages, returns the exit code. A sample whose
// torque is not finite stops with exit 2 and names the sample.
int ts_cli_run_traj(const ts_cli_run* r, const char* traj_path);

// Set when a run stopped on an error while its reader thread was blocked in a read: the process
// must then end with _exit() after flushing its outputs, as exit() would wait for that read (it
// holds the input stream's lock).
extern int ts_cli_reader_abandoned;

// Load a model with the loading options of c (--tip, --effort-as, --actuators; c may be NULL),
// print its warnings; on failure print the message and return the exit code.
int ts_cli_load_model(ts_model** m, const char* path, const ts_cli_common* c);

// Load a budget when path is not NULL (else *b stays NULL); on failure print the message and
// return the exit code.
int ts_cli_load_budget(ts_budget** b, const char* path, const ts_model* m);

// TRAJ of optimize and sweep: a trajectory CSV, or a waypoint spec (a path ending in .yaml or
// .yml). A spec whose waypoints are all joint positions is sampled into *tr; one with tool poses
// (Cartesian waypoints) is returned in *task (owned by the caller, ts_waypoints_destroy), *tr
// then holds its joint trajectory for m (owned too). Errors (FILE:LINE:COL) in err.
ts_status ts_cli_load_traj_or_task(ts_traj** tr, ts_waypoints** task, const char* path,
                                   const ts_model* m, char* err, size_t err_sz);

// Print a warning (FILE:LINE:COL, at the waypoint) when the last solve of t left joints free:
// the pose then depends on the IK's seed.
void ts_cli_warn_free_joints(const ts_task* t, const ts_waypoints* spec);

#endif  // TS_CLI_RUN_H
