// torquesize: design search with NLopt (SPEC.md "Design search (YAML), for optimize").
//
// A design search varies numbers of a model by path (path.h: a joint's length or mass,
// payload.mass, any numeric field) within bounds, evaluates every candidate over a whole
// trajectory and keeps each joint's peak and RMS torque (and its speed and envelope, where those
// limits are set) within (1 - margin) of its limits:
//
//   minimise   f(x)                          one of the objectives below
//   subject to value_jl(x) <= (1 - margin) limit_jl(x)  every joint j and limit l that is set
//              reach(x) >= reach_min         the largest distance from the first joint's axis to
//                                            the tool point over the joint ranges (m, reach.h,
//                                            found afresh for every design), when given
//              mass(x)  <= mass_max          sum of link masses (kg), when given
//              f1(x)    >= frequency_min     lowest natural frequency over the trajectory's poses
//                                            (Hz, ts_modes(); free and unstable count as 0)
//              d(x)     <= deflection_max    largest static deflection of the tool point over
//                                            the trajectory's poses (m, ts_stiff_deflection())
//              min_i <= x_i <= max_i
//
// Smoothness. A peak is a maximum over the samples (and min_peak_utilization a maximum over the
// joints as well): piecewise smooth, with kinks where the sample or joint of the maximum changes.
// No smoothing (no soft-max, no epigraph over samples) is used, so a design the optimiser calls
// feasible is exactly one `check` passes:
//   - cobyla (the default) is derivative-free and works on the true maxima: the objective and one
//     inequality constraint per joint and limit, as they are.
//   - slsqp and mma are gradient-based. They get the same constraints, one per joint and limit on
//     the true peak (and RMS, ...), with gradients by central finite differences of the whole
//     evaluation (every design variable perturbed by +-h, h = fd_step * (max - min), one-sided at a
//     bound). For min_peak_utilization, whose max over joints is kinked, they minimise an extra
//     variable t subject to peak_j / limit_j <= t per joint (the epigraph over joints only).
//   - isres (global, stochastic with a fixed seed) runs on the true maxima; each start is followed
//     by a cobyla polish from the best point found so far.
// Whatever the algorithm, every evaluated design is compared with the best so far: the result is
// the best design that meets every constraint exactly (value <= (1 - margin) * limit, as `check`
// tests it), or, when none does, the least violating one: the smallest sum over the violated
// constraints of excess / limit. NLopt's local methods can stop on a short step before they have
// converged, so each local search is restarted from the best design while that improves it.
//
// Phase 1: when the model's own design breaks a constraint, cobyla first minimises the total
// violation (the sum of excess / limit over the violated constraints) within the bounds, for up
// to a quarter of max_evaluations or until a design meets every constraint; the first start then
// begins there. When the problem has no feasible design this is what finds the least violating one.
//
// Variables are scaled to [0, 1] for NLopt. `starts: N` runs N local searches: the first from the
// model's own values (clamped to the bounds; the midpoint where a value is absent), the others from
// the points 1 .. N-1 of the Halton sequence (bases 2, 3, 5, ...). max_evaluations bounds the
// design evaluations (trajectory passes, finite differences included) of all starts together,
// shared out evenly over the starts that remain (a run may pass it by one gradient, 2 nvar
// evaluations). nlopt_srand(seed) before every run: the same input gives the same output.
//
// Every evaluation runs on a copy of the model and workspaces made by ts_opt_create(); nothing
// allocates inside the NLopt callbacks.
#ifndef TORQUESIZE_OPTIMIZE_H
#define TORQUESIZE_OPTIMIZE_H

#include <stddef.h>

#include "torquesize/dynamics.h"
#include "torquesize/export.h"
#include "torquesize/model.h"
#include "torquesize/path.h"
#include "torquesize/status.h"
#include "torquesize/trajectory.h"
#include "torquesize/waypoints.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TS_OPT_VAR_MAX 64  // design variables in one search

//------------------------------------------------------------------------------------------------
// Enumerations
//------------------------------------------------------------------------------------------------

typedef enum ts_opt_objective {
  TS_OBJ_MIN_PEAK_UTILIZATION,  // min over x of max_j peak_j / peak limit_j (joints with a peak)
  TS_OBJ_MIN_MASS,              // min sum of link masses (kg)
  TS_OBJ_MAX_REACH,             // max reach (m, reach.h)
  TS_OBJ_MAX_PAYLOAD,           // max payload.mass (kg), which must be a variable
  TS_OBJ_MIN_MAX_UTILIZATION,   // min over x of the largest utilisation of every limit `check`
                                // tests: peak, RMS, speed, envelope and, where a drive train
                                // gives its ratings, the gear's, bearing's, motor's and drive's
  TS_OBJ_COUNT
} ts_opt_objective;

typedef enum ts_opt_algorithm {
  TS_ALG_COBYLA,  // NLOPT_LN_COBYLA: derivative-free, local (default)
  TS_ALG_SLSQP,   // NLOPT_LD_SLSQP: gradient-based (finite differences), local
  TS_ALG_MMA,     // NLOPT_LD_MMA: gradient-based (finite differences), local
  TS_ALG_ISRES,   // NLOPT_GN_ISRES: global evolution strategy, then a cobyla polish
  TS_ALG_COUNT
} ts_opt_algorithm;

// "min_peak_utilization", "min_mass", "max_reach", "max_payload", "min_max_utilization"; NULL
// when out of range.
TS_API const char* ts_opt_objective_name(ts_opt_objective o);
// TS_OBJ_COUNT for an unknown name.
TS_API ts_opt_objective ts_opt_objective_parse(const char* name);
// "cobyla", "slsqp", "mma", "isres"; NULL when out of range.
TS_API const char* ts_opt_algorithm_name(ts_opt_algorithm a);
// TS_ALG_COUNT for an unknown name.
TS_API ts_opt_algorithm ts_opt_algorithm_parse(const char* name);

//------------------------------------------------------------------------------------------------
// Design search (YAML)
//------------------------------------------------------------------------------------------------

// One design variable.
typedef struct ts_opt_var {
  ts_path path;   // resolved against the model
  double min;     // lower bound (the path's unit)
  double max;     // upper bound, > min
  double start;   // the model's value clamped to [min, max]; the midpoint where it is absent
  int line, col;  // position of the path in the design file (0 when unknown)
} ts_opt_var;

// A design search, as loaded from YAML:
//   variables:
//     - {path: shoulder.length, min: 0.3, max: 1.2}
//   objective: min_peak_utilization   # default
//   constraints: {margin: 0.1, reach_min: 1.2, mass_max: 10, frequency_min: 5,
//                 deflection_max: 0.001}   # each optional
//   algorithm: cobyla                 # default
//   starts: 8                         # default 1
//   max_evaluations: 2000             # default 2000
typedef struct ts_design {
  int nvar;                        // 1 .. TS_OPT_VAR_MAX
  ts_opt_var var[TS_OPT_VAR_MAX];  // (nvar)
  ts_opt_objective objective;
  double margin;          // in [0, 1); 0 when absent
  double reach_min;       // m; NAN when absent
  double mass_max;        // kg; NAN when absent
  double frequency_min;   // Hz; NAN when absent
  double deflection_max;  // m; NAN when absent
  ts_opt_algorithm algorithm;
  int starts;           // >= 1
  int max_evaluations;  // >= 1
  char* source;         // the file it came from (owned)
} ts_design;

// Load a design search for model m ("-" reads standard input). Errors are
// "FILE:LINE:COL: error: ..." in err: an unknown key, an unknown path (at the path), min >= max,
// bounds that give a model the model rules refuse (each variable at its min and at its max, the
// others at their start; all at their min; all at their max), two variables that change the same
// field, an unknown objective or algorithm, max_payload without a payload.mass variable,
// min_peak_utilization without a peak limit. The caller owns *out (ts_design_destroy()).
TS_API ts_status ts_design_load(ts_design** out, const char* path, const ts_model* m, char* err,
                                size_t err_sz);
// The same from text in memory; fname names it in messages.
TS_API ts_status ts_design_load_string(ts_design** out, const char* text, size_t len,
                                       const char* fname, const ts_model* m, char* err,
                                       size_t err_sz);
// Free; accepts NULL.
TS_API void ts_design_destroy(ts_design* d);

//------------------------------------------------------------------------------------------------
// The optimiser
//------------------------------------------------------------------------------------------------

typedef struct ts_opt_settings {
  ts_method method;    // dynamics method of every evaluation (TS_METHOD_LE, as `check`)
  double xtol;         // stop a local search when a step moves every variable by less than
                       // xtol * (max - min) (1e-9)
  double fd_step;      // central-difference step, a fraction of (max - min) (1e-6)
  double binding_tol;  // a constraint binds when |value - bound| <= binding_tol * scale (1e-3)
  unsigned seed;       // nlopt_srand seed before every NLopt run (1)
} ts_opt_settings;

// The defaults above.
TS_API ts_opt_settings ts_opt_default_settings(void);

// A constraint at one design.
typedef struct ts_opt_constraint {
  char name[TS_NAME_MAX + 16];  // "<joint>.peak", "<joint>.continuous", "<joint>.max_speed",
                                // "<joint>.envelope", "reach_min", "mass_max"
  double value;   // the design's value: N m or N, rad/s or m/s, fraction of the envelope, m, kg
  double bound;   // what is allowed: (1 - margin) * limit, reach_min, mass_max
  double limit;   // the limit itself (limit, reach_min, mass_max)
  int lower;      // 1 for value >= bound (reach_min), 0 for value <= bound
  double excess;  // value - bound (bound - value for reach_min): > 0 is violated, in value's unit
  int holds;      // excess <= 0
  int binding;    // holds, within binding_tol * limit of its bound
} ts_opt_constraint;

typedef struct ts_opt ts_opt;

// An optimiser for model m, trajectory tr (m->n joints) and design d; settings may be NULL for
// the defaults. m, tr and d are copied or borrowed: tr and d must outlive the optimiser. The only
// call that allocates. TS_ERR_INPUT (message in err) when the starting design is refused.
TS_API ts_status ts_opt_create(ts_opt** out, const ts_model* m, const ts_traj* tr,
                               const ts_design* d, const ts_opt_settings* settings, char* err,
                               size_t err_sz);
// An optimiser that holds a Cartesian task fixed (ik.h): the joint trajectory is solved again for
// every design by ts_task_solve, from the spec's seeds as `traj --model` solves it (ts_task_reset:
// a design's trajectory depends on nothing evaluated before it), run `speed` times faster, and a design for which a pose is
// unreachable is refused (it counts as infeasible, as a model the rules refuse does). task's
// joints must be m's, in m's order; task must outlive the optimiser. Where the profile's duration
// depends on q (trapezoidal, scurve) an evaluation may allocate a new trajectory.
TS_API ts_status ts_opt_create_task(ts_opt** out, const ts_model* m, const ts_waypoints* task,
                                    double speed, const ts_design* d,
                                    const ts_opt_settings* settings, char* err, size_t err_sz);

// Free; accepts NULL.
TS_API void ts_opt_destroy(ts_opt* o);

// Number of constraints (one per joint and limit that is set, then reach_min, mass_max).
TS_API int ts_opt_num_constraints(const ts_opt* o);

// Evaluate the design x (nvar, the variables' units): *objective in the objective's own unit
// (utilisation, kg, m, kg) and, when con is not NULL, every constraint (ncon). Counts as one
// evaluation. TS_ERR_INPUT when the model refuses x (err says why; may be NULL).
TS_API ts_status ts_opt_evaluate(ts_opt* o, const double* x, double* objective,
                                 ts_opt_constraint* con, char* err, size_t err_sz);

// The central-difference gradients that slsqp and mma get, in the variables' units:
// dobj (nvar) = d objective / dx and dg (ncon x nvar, row-major) = d g_k / dx of the normalised
// constraint functions g_k = excess_k / limit_k (<= 0 where the constraint holds). Each call costs
// 2 nvar evaluations. Either output may be NULL.
TS_API ts_status ts_opt_gradient(ts_opt* o, const double* x, double* dobj, double* dg);

// The outcome of a search.
typedef struct ts_opt_result {
  int feasible;              // every constraint holds at x
  double objective;          // at x, in the objective's unit
  double start_objective;    // at the model's own design (the first start point)
  double x[TS_OPT_VAR_MAX];  // (nvar) the best feasible design, else the least violating
                             // (smallest sum of excess / limit over violated constraints)
  double max_violation;      // largest excess_k / limit_k at x (<= 0 when feasible)
  int evaluations;           // design evaluations in all (finite differences included)
  int starts;                // local searches run
  int nlopt_code;            // nlopt_result of the last NLopt run (diagnostics)
  const ts_model* model;     // the model at x, updated; owned by the optimiser
  const ts_traj* traj;       // the trajectory at x: the given one, or the task solved for x
  int ncon;
  const ts_opt_constraint* con;  // (ncon) the constraints at x; owned by the optimiser
} ts_opt_result;

// Run the search. The pointers in r stay valid until the next run or ts_opt_destroy().
// TS_ERR_INTERNAL when NLopt fails to start (an invalid argument: a bug).
TS_API ts_status ts_opt_run(ts_opt* o, ts_opt_result* r);

//------------------------------------------------------------------------------------------------
// Pareto front of mass and utilisation
//------------------------------------------------------------------------------------------------

// One design of the front.
typedef struct ts_opt_pareto_point {
  double mass;               // sum of the link masses (kg), as min_mass counts them
  double util;               // the largest utilisation of every limit (min_max_utilization)
  double mass_max;           // the epsilon bound it was found under (kg; INFINITY: none)
  int feasible;              // every constraint of the design search holds
  int dominated;             // another point is no heavier and no more utilised, one strictly
  double x[TS_OPT_VAR_MAX];  // the design
} ts_opt_pareto_point;

// The trade-off between the arm's mass and its largest utilisation by the epsilon-constraint
// method: the lightest design (min_mass) and the least utilised one (min_max_utilization) are
// the ends; between them, points - 2 searches minimise the utilisation with mass_max at evenly
// spaced values between the two ends' masses. Every search keeps d's other constraints (margin,
// frequency_min, deflection_max, reach_min) and its algorithm, starts and max_evaluations; d's own
// objective and mass_max are not used. task (may be NULL) holds a Cartesian task as
// ts_opt_create_task does (tr is then ignored and may be NULL). out has room for points
// (3 .. 64) entries, in increasing mass_max, *nout of them filled (the two ends as one when they
// agree): a search that found no feasible design has feasible = 0 (its least violating design);
// among the feasible, dominated points are flagged, not dropped.
TS_API ts_status ts_opt_pareto(const ts_model* m, const ts_traj* tr, const ts_waypoints* task,
                               double speed, const ts_design* d, const ts_opt_settings* settings,
                               int points, ts_opt_pareto_point* out, int* nout, char* err,
                               size_t err_sz);

#ifdef __cplusplus
}
#endif

#endif  // TORQUESIZE_OPTIMIZE_H
