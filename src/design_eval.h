// torquesize (private): one design evaluated over a trajectory, and the block/thread driver that
// evaluates many of them. Shared by the sweep (grid points) and the Monte Carlo study (draws).
//
// A row (a point, a draw) is evaluated on the full path, the trajectory's dynamics on the
// thread's model copy into ts_metrics as ts_metrics_traj() does, or on a fast path that has the
// row's torque series already (tau0 plus a linear correction) and takes its metrics directly;
// either way ts_check_limits() gives the pass and each joint's utilisation.
#ifndef TS_DESIGN_EVAL_H
#define TS_DESIGN_EVAL_H

#include <pthread.h>
#include <stddef.h>

#include "torquesize/dynamics.h"
#include "torquesize/model.h"
#include "torquesize/path.h"
#include "torquesize/sizing.h"
#include "torquesize/status.h"
#include "torquesize/trajectory.h"

//------------------------------------------------------------------------------------------------
// Settings
//------------------------------------------------------------------------------------------------

// a message into err (err_sz bytes; nothing when err is NULL)
void ts_de_err(char* err, size_t err_sz, const char* fmt, ...)
    __attribute__((format(printf, 3, 4)));

// a finite number at s, no blank first, ending at *end == stop_char; 0 on success
int ts_de_read_number(const char* s, char stop_char, double* out, const char** end);

// what a sweep and a study check alike: tr has m's joints and at least 2 samples, 0 <= K < N
// for shard K/N, margin < 1. TS_OK, else TS_ERR_USAGE with the message in err (may be NULL).
ts_status ts_de_check_setup(const ts_model* m, const ts_traj* tr, size_t shard_k, size_t shard_n,
                            double margin, char* err, size_t err_sz);

// worker threads: threads when > 0, else every core online (1 .. 1024)
int ts_de_threads(int threads);

// 1 when a and b name the same model value
int ts_de_same_path(const ts_path* a, const ts_path* b);

//------------------------------------------------------------------------------------------------
// One thread's evaluator
//------------------------------------------------------------------------------------------------

struct ts_de_worker;

// evaluate row index into block slot b
typedef void (*ts_de_eval_fn)(struct ts_de_worker* d, size_t index, size_t b);

// a worker thread's state; a module's own worker struct holds it as its first member
typedef struct ts_de_worker {
  ts_model* m;           // this thread's model copy
  ts_dyn_ws* w;          // its dynamics workspace
  ts_metrics* acc;       // its metrics accumulator (full path)
  ts_joint_metrics* jm;  // the row's metrics (n)
  ts_joint_check* jc;    // the row's checks (n)
  double* tau;           // fast path: the row's torque series (ns x n), else NULL
  // set by the driver
  size_t first, stride, nrows, row0;  // block rows first, first + stride, ... < nrows
  size_t refused_index;               // first refused row index of the block, SIZE_MAX: none
  char err[512];                      // its message
  ts_de_eval_fn eval;                 // what evaluates a row
  size_t shard_k, shard_n;            // row r of the shard is index shard_k + r shard_n
  pthread_t thread;
} ts_de_worker;

// a copy of m, its workspace, metrics (ambient from budget, may be NULL) reserved for ns samples
// and jm, jc; tau is left NULL. 0 on success, -1 when out of memory (free with ts_de_free).
int ts_de_init(ts_de_worker* d, const ts_model* m, const ts_budget* budget, size_t ns);

// free what ts_de_init and the caller (tau) allocated; the struct stays
void ts_de_free(ts_de_worker* d);

// full path: the dynamics of tr on d->m by method into d->jm, as ts_metrics_traj() without its
// allocation. TS_OK, or the status of ts_metrics_result (a torque is not finite).
ts_status ts_de_metrics_full(ts_de_worker* d, ts_method method, const ts_traj* tr);

// fast path: the metrics of the torque series d->tau (ns x n) into d->jm: peak |tau|, RMS by
// the trapezoid rule over the duration, max_speed (the trajectory's, given (n)) and the worst
// envelope use of m's actuators (NAN without an envelope); the other fields 0
void ts_de_metrics_series(ts_de_worker* d, const ts_model* m, const ts_traj* tr,
                          const double* max_speed);

// max |qd| of each joint over tr into max_speed (n)
void ts_de_max_speed(double* max_speed, const ts_traj* tr);

// d->jm checked against m's limits (budget, margin) into d->jc; each joint's largest
// utilisation into util (n) (NAN where no limit binds), and peak, rms (n) when not NULL.
// 1 when every limit holds.
int ts_de_check(ts_de_worker* d, const ts_model* m, const ts_budget* budget, double margin,
                double* peak, double* rms, double* util);

// a refused row: its first refusal in the block is kept with its message
void ts_de_refuse(ts_de_worker* d, size_t index, const char* err);

//------------------------------------------------------------------------------------------------
// The block driver
//------------------------------------------------------------------------------------------------

// hand block slot b (row index) on; nonzero stops the run
typedef int (*ts_de_row_fn)(void* owner, size_t index, size_t b);

// the shard's rows (shard_k + r shard_n for r < rows) in blocks of `block`: each block's rows
// evaluated by up to nworkers threads (workers: nworkers structs of wsize bytes, each starting
// with a ts_de_worker), then handed to row in order; refused (block) is the block's refusals.
// *nref counts them, first_err (may be NULL) gets the message of the lowest refused index.
// TS_ERR_NOMEM when a thread does not start, TS_ERR_IO when row stops the run.
ts_status ts_de_run(void* workers, size_t wsize, int nworkers, size_t rows, size_t block,
                    size_t shard_k, size_t shard_n, ts_de_eval_fn eval, ts_de_row_fn row,
                    void* owner, const int* refused, size_t* nref, char* first_err, size_t err_sz);

#endif
