// torquesize: Monte Carlo design studies (SPEC.md "Design studies that stay physical"): model
// values (by path, see path.h) drawn from distributions, each draw evaluated over a whole
// trajectory as `check` does, and the share of draws that pass.
//
// Variables. A variable is PATH=normal(MEAN,SD) (SD >= 0) or PATH=uniform(LO,HI) (LO < HI).
//
// Random numbers. Draw i's value of variable v does not depend on any other draw, so the results
// are the same whatever the thread count, the block size or the shard: with the 64-bit mixer
// splitmix64 (Steele, Lea and Flood 2014; the finaliser of Vigna's splitmix64 generator),
//   key(seed, i, v, s) = mix(mix(mix(seed) ^ i) ^ (2 v + s))          (s = 0, 1: two streams)
//   u(seed, i, v, s)   = ((key >> 11) + 0.5) 2^-53                    in (0, 1), never 0 or 1
//   uniform(LO,HI):  LO + (HI - LO) u(seed, i, v, 0)
//   normal(MEAN,SD): MEAN + SD sqrt(-2 ln u0) cos(2 pi u1)            (Box-Muller, first output)
//
// A draw the model refuses (ts_path_set or ts_model_update fails: a normal draw that makes a
// mass negative, a density that is not positive) is not truncated and not drawn again: it is
// counted as refused, its utilisations are NAN and it does not pass. The pass share therefore
// estimates P(the draw is physical and passes); the summary says how many were refused.
//
// Evaluation. Each draw starts from a copy of the model as given, sets every variable in order,
// calls ts_model_update() and is evaluated as sweep.h's points are: inverse dynamics, the metrics
// as ts_metrics_traj() computes them and ts_check_limits() against the budget and margin. The
// regressor fast path (regressor.h) is taken where every variable is inertial (a link's mass,
// COM, inertia or density, an actuator's mass, the payload's mass, COM or inertia) and no joint
// has a drive train: the torques are tau = tau_nominal + Y (pi_draw - pi_nominal), pi_draw taken
// from the updated model's derived fields, with the peak, RMS, speed and envelope use as the
// sweep's fast path computes them. The two paths agree to rounding (tested to 1e-9).
//
// Threads and shards. Draws are computed in blocks over `threads` pthreads and handed on in index
// order. With shard_n > 1 only the draws with index mod shard_n == shard_k are evaluated; their
// rows are the same as the unsharded run's rows of those indices, bit for bit.
//
// Summary (ts_mc_summary): from rows in any order (so from merged shard files):
//   pass share p = passed / draws with the Wilson score interval at 95 % (z = 1.959963984540054):
//     (p + z^2/2N -/+ z sqrt(p (1 - p)/N + z^2/4N^2)) / (1 + z^2/N)
//   per joint the 5, 50, 95 and 99 % quantiles of its utilisation over the draws where it is not
//   NAN: sorted x_0 <= ... <= x_(N-1), h = (N - 1) p, x_floor(h) + (h - floor(h)) (x_floor(h)+1 -
//   x_floor(h)) (linear between order statistics, Hyndman and Fan's type 7);
//   the K failing draws of largest utilisation (the largest over the joints), ties by draw index.
#ifndef TORQUESIZE_MONTECARLO_H
#define TORQUESIZE_MONTECARLO_H

#include <stddef.h>
#include <stdint.h>

#include "torquesize/dynamics.h"
#include "torquesize/export.h"
#include "torquesize/model.h"
#include "torquesize/path.h"
#include "torquesize/sizing.h"
#include "torquesize/status.h"
#include "torquesize/trajectory.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TS_MC_VAR_MAX 32  // variables of one study
#define TS_MC_NQ 4        // quantiles in the summary: TS_MC_QUANTILE

// the quantiles of the summary (probabilities)
#define TS_MC_QUANTILE \
  { 0.05, 0.50, 0.95, 0.99 }

typedef enum ts_mc_dist {
  TS_MC_NORMAL,   // a = mean, b = standard deviation (>= 0)
  TS_MC_UNIFORM,  // a = lower end, b = upper end (a < b)
  TS_MC_DIST_COUNT
} ts_mc_dist;

// One uncertain model value.
typedef struct ts_mc_var {
  ts_path path;  // the model path (path.h)
  ts_mc_dist dist;
  double a, b;  // the distribution's parameters (see ts_mc_dist), in the path's unit
} ts_mc_var;

// Parse "PATH=normal(MEAN,SD)" or "PATH=uniform(LO,HI)" against m. TS_ERR_INPUT with a message in
// err for bad syntax, an unknown path, a distribution other than normal or uniform, a number that
// is not finite, SD < 0 or LO >= HI.
TS_API ts_status ts_mc_var_parse(ts_mc_var* v, const ts_model* m, const char* text, char* err,
                                 size_t err_sz);

// u(seed, draw, var, stream) in (0, 1) and variable v's value in draw `draw` (var: its index in
// the study), as the header says.
TS_API double ts_mc_uniform01(uint64_t seed, uint64_t draw, int var, int stream);
TS_API double ts_mc_value(const ts_mc_var* v, uint64_t seed, uint64_t draw, int var);

typedef struct ts_mc_settings {
  ts_method method;         // TS_METHOD_LE by default (the full path's dynamics)
  const ts_budget* budget;  // may be NULL; borrowed
  double margin;            // 0 by default; in (-inf, 1)
  int threads;              // 0: every online core
  size_t block;             // draws per block; 0: 256
  size_t shard_k, shard_n;  // shard_n = 1 (default): every draw
  uint64_t seed;            // 0 by default
  size_t draws;             // 1000 by default
  int fast;                 // 1 (default): the regressor path where every variable allows it
} ts_mc_settings;

TS_API ts_mc_settings ts_mc_default_settings(void);

// One draw: the variables' values (nvars) and per joint (n) the largest utilisation of its limits
// (NAN without limits or when refused).
typedef struct ts_mc_row {
  size_t index;          // the draw's index, 0 .. draws - 1
  const double* values;  // (nvars)
  const double* util;    // (n)
  int pass;              // 1 when every limit holds with the margin
  int refused;           // 1 when the model refused the values (util NAN, pass 0)
} ts_mc_row;

// Called for every row in index order; non-zero stops the run (ts_mc_run returns TS_ERR_IO).
typedef int (*ts_mc_row_fn)(void* ctx, const ts_mc_row* row);

typedef struct ts_mc ts_mc;

// A study of model m over trajectory tr (m->n joints, >= 2 samples) with nvars variables (1 ..
// TS_MC_VAR_MAX, each path at most once). tr and settings->budget are borrowed and must outlive
// the study. The only call that allocates (the regressor's 80 n^2 ns bytes on the fast path).
// TS_ERR_USAGE (message in err) for bad settings, TS_ERR_NOMEM.
TS_API ts_status ts_mc_create(ts_mc** out, const ts_model* m, const ts_traj* tr,
                              const ts_mc_var* vars, int nvars, const ts_mc_settings* settings,
                              char* err, size_t err_sz);
// Free; accepts NULL.
TS_API void ts_mc_destroy(ts_mc* s);
// 1 when the study takes the regressor fast path.
TS_API int ts_mc_is_fast(const ts_mc* s);
// Draws of this shard.
TS_API size_t ts_mc_shard_draws(const ts_mc* s);

// Evaluate every draw of the shard, handing the rows to fn in index order. TS_ERR_NOMEM when a
// thread cannot start, TS_ERR_IO when fn stops the run. *refused (may be NULL) counts refused
// draws and first_err (may be NULL) gets the first refusal's message.
TS_API ts_status ts_mc_run(ts_mc* s, ts_mc_row_fn fn, void* ctx, size_t* refused, char* first_err,
                           size_t err_sz);

//------------------------------------------------------------------------------------------------
// Summary
//------------------------------------------------------------------------------------------------

typedef struct ts_mc_summary ts_mc_summary;

// The statistics of the rows added (see the header for the rules).
typedef struct ts_mc_stats {
  size_t draws, passed, refused;
  double share;                           // passed / draws (NAN without draws)
  double ci_lo, ci_hi;                    // the 95 % Wilson score interval of the share
  double quantile[TS_MAX_DOF][TS_MC_NQ];  // per joint, at TS_MC_QUANTILE (NAN: no utilisation)
  size_t nworst;                          // failing draws listed, <= the K asked for
} ts_mc_stats;

// An empty summary of rows with nvars values and n joints; NULL when out of memory.
TS_API ts_mc_summary* ts_mc_summary_create(int nvars, int n);
TS_API void ts_mc_summary_destroy(ts_mc_summary* s);
// Add a row (copied). TS_ERR_NOMEM when the summary cannot grow.
TS_API ts_status ts_mc_summary_add(ts_mc_summary* s, const ts_mc_row* row);
// Rows added.
TS_API size_t ts_mc_summary_rows(const ts_mc_summary* s);
// Row r (0 .. rows - 1) in draw-index order; valid after ts_mc_summary_finish.
TS_API ts_mc_row ts_mc_summary_row(const ts_mc_summary* s, size_t r);
// Sort the rows by draw index and compute the statistics with the `worst` failing draws of
// largest utilisation. TS_ERR_INPUT (message in err) when a draw index is there twice;
// TS_ERR_NOMEM.
TS_API ts_status ts_mc_summary_finish(ts_mc_summary* s, size_t worst, ts_mc_stats* out, char* err,
                                      size_t err_sz);
// Failing draw k (0 .. nworst - 1) of largest utilisation, its largest utilisation and the joint
// that has it.
TS_API ts_mc_row ts_mc_summary_worst(const ts_mc_summary* s, size_t k, double* util, int* joint);

// The Wilson score interval at z of x successes in n trials (n > 0).
TS_API void ts_mc_wilson(double* lo, double* hi, size_t x, size_t n, double z);
// The p-quantile (0 <= p <= 1) of sorted x (n >= 1), linear between order statistics.
TS_API double ts_mc_quantile(const double* sorted, size_t n, double p);

#ifdef __cplusplus
}
#endif

#endif  // TORQUESIZE_MONTECARLO_H
