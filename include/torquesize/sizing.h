// torquesize: sizing metrics of a trajectory's torques, per joint and for the whole arm.
//
// Metrics accumulate sample by sample (ts_metrics_add), so a trajectory of any length can be
// streamed; ts_metrics_traj() evaluates a loaded trajectory in one call. Integrals over time use
// the trapezoid rule over the trajectory's duration T = t_last - t_first.
#ifndef TORQUESIZE_SIZING_H
#define TORQUESIZE_SIZING_H

#include <stddef.h>

#include "torquesize/dynamics.h"
#include "torquesize/export.h"
#include "torquesize/model.h"
#include "torquesize/status.h"
#include "torquesize/trajectory.h"

#ifdef __cplusplus
extern "C" {
#endif

//------------------------------------------------------------------------------------------------
// Metrics
//------------------------------------------------------------------------------------------------

// A joint's drive train over a trajectory (see drivetrain.h for the stations); NAN where a part
// it needs is absent.
typedef struct ts_train_metrics {
  int has;                   // 1 when the joint has any drive-train part
  double flange_peak;        // max |tau_out| (N m or N): the gear's repeated peak
  double flange_peak_time;   // s
  double torque_av;          // (integral |w_m| |tau_out|^p dt / integral |w_m| dt)^(1/p), p the
                             // gear's life exponent: the gear's average (life-weighted) torque
  double input_speed_av;     // (1/T) integral |w_m| dt (rad/s)
  double input_speed_max;    // max |w_m| (rad/s)
  double life;               // the gear's L10 life for this cycle repeated (h), ts_gear_life()
  double tilting_peak;       // max |moment about the axes perpendicular to the joint axis| at the
                             // bearing centre (N m)
  double axial_peak;         // max |force along the joint axis| (N)
  double radial_peak;        // max |force across the joint axis| (N)
  double tilting_time;       // s, of tilting_peak
  double motor_peak;         // max |tau_m| (N m)
  double motor_rms;          // RMS of tau_m (N m)
  double current_peak;       // max |i| (A)
  double current_rms;        // RMS of i (A)
  double voltage_peak;       // max |u| (V), with R at the reference temperature (see README)
  double voltage_peak_time;  // s
  double voltage_speed;      // w_m where the voltage peaked (rad/s)
  double winding_max;        // hottest winding temperature (C) of the cycle repeated until periodic
  double winding_start;      // the periodic cycle's temperature at its start (= at its end) (C)
  double settle_time;        // time from ambient until the rise is within 1 % of periodic (s)
  double copper_loss_av;     // time-average copper loss of the periodic cycle (W)
  double energy_used;        // integral of max(0, u i) dt (J)
  double energy_returned;    // integral of min(0, u i) dt (J, <= 0)
} ts_train_metrics;

// One joint over a trajectory. Efforts in N m (revolute) or N (prismatic); NAN where a metric
// does not apply (no envelope, no gear ratio, no rotor inertia).
typedef struct ts_joint_metrics {
  double peak;             // max |tau|
  double peak_time;        // t at the first sample where |tau| = peak (s)
  ts_term peak_term;       // the term of largest magnitude at that sample
  double rms;              // sqrt((1/T) integral tau^2 dt)
  double max_speed;        // max |qd| (rad/s or m/s)
  double peak_power;       // max |tau qd| (W)
  double gravity_peak;     // max |G_i(q)|: the holding torque, for brakes
  double cubic_mean;       // (integral |qd| |tau|^3 dt / integral |qd| dt)^(1/3): the
                           // speed-weighted mean load that gear makers rate life by; NAN at rest
  double mean_speed;       // (1/T) integral |qd| dt
  double envelope_util;    // max over samples of ts_envelope_use() (> 1 outside the curve);
                           // NAN without an envelope
  double envelope_time;    // t of that worst operating point (s)
  double envelope_speed;   // |qd| there
  double envelope_torque;  // |tau| there
  double inertia_ratio;    // max M_ii(q) / (N^2 Jm): load to reflected rotor inertia; NAN when
                           // Jm = 0
  double motor_peak;       // max |motor-side torque| (N m) where a gear ratio is set, else NAN
  double motor_rms;        // RMS of the motor-side torque, else NAN
  double energy_returned;  // integral of min(0, tau qd) dt (J, <= 0): energy fed back
  ts_train_metrics train;  // the drive train's stations (train.has = 0 without one)
} ts_joint_metrics;

// The whole arm over a trajectory. Its bus power P is the sum over joints of the electrical
// power u i where a joint has a motor, else of the motor-side mechanical power tau_m w_m (the
// joint-side power through the gear's efficiency; tau qd for a joint without a gear).
typedef struct ts_arm_metrics {
  size_t samples;
  double duration;         // T (s)
  double peak_power;       // max over samples of P (W): the DC bus's peak draw
  double peak_power_time;  // t of it (s)
  double energy_returned;  // integral of min(0, P) dt (J, <= 0) per cycle
  double energy_used;      // integral of max(0, P) dt (J, >= 0) per cycle
  double regen_peak;       // max of -P (W, >= 0): the peak regenerated power
  double bus_absorb;       // energy the bus capacitors take from nominal to max voltage,
                           // C (V_max^2 - V^2) / 2 (J); NAN without a bus block
  double braking_energy;   // energy the braking resistor burns per cycle, the cycle repeated
                           // until periodic (J); NAN without a bus block
  double braking_peak;     // its peak power (W); NAN without a bus block
} ts_arm_metrics;

// Largest torque available at speed |qd| on a torque-speed envelope (linear between points,
// 0 beyond the last speed). With no envelope, INFINITY.
TS_API double ts_envelope_torque(const ts_actuator* a, double speed);

// Use of the envelope by the operating point (speed, torque) (both >= 0, n_envelope >= 2):
// torque / ts_envelope_torque() where the curve gives torque; where it gives none (beyond its
// end, or past the speed where it reaches zero torque) speed / that speed, at least 1 when
// torque > 0. Finite, and > 1 exactly when the point is outside the curve.
TS_API double ts_envelope_use(const ts_actuator* a, double speed, double torque);

//------------------------------------------------------------------------------------------------
// Accumulation
//------------------------------------------------------------------------------------------------

typedef struct ts_metrics ts_metrics;

// An accumulator for model m (which must outlive it); NULL on failure.
TS_API ts_metrics* ts_metrics_create(const ts_model* m);
// Free; accepts NULL.
TS_API void ts_metrics_destroy(ts_metrics* a);
// Start again from no samples.
TS_API void ts_metrics_reset(ts_metrics* a);
// Room for ns samples in the per-sample record that the winding and bus models keep (models with
// a drive train or a bus): ts_metrics_add then allocates nothing up to ns samples; beyond, the
// record doubles. Kept across ts_metrics_reset. TS_ERR_NOMEM when it cannot grow.
TS_API ts_status ts_metrics_reserve(ts_metrics* a, size_t ns);

// The ambient temperature (C) of the winding-temperature model (default TS_AMBIENT_DEFAULT, 25);
// set it before the first sample.
TS_API void ts_metrics_set_ambient(ts_metrics* a, double ambient);

// Add one sample at time t (strictly after the previous one): q, qd, qdd (n), its torque tau (n),
// its terms (TS_TERM_COUNT x n, as ts_dyn_inverse writes them) and the diagonal of M(q) (n; may
// be NULL, then the inertia ratio is NAN).
TS_API void ts_metrics_add(ts_metrics* a, double t, const double* q, const double* qd,
                           const double* qdd, const double* tau, const double* terms,
                           const double* M_diag);

// ts_metrics_add with the sample's wrench at the tool (6, base-frame axes, as ts_traj's wrench
// rows; NULL for none), which the bearings' reaction wrench then carries (ts_dyn_wrench_ext).
TS_API void ts_metrics_add_ext(ts_metrics* a, double t, const double* q, const double* qd,
                               const double* qdd, const double* tau, const double* terms,
                               const double* M_diag, const double* wrench);

// The metrics so far: joints (n) and arm (may be NULL). Needs at least 2 samples
// (TS_ERR_USAGE otherwise); TS_ERR_INPUT when a sample's t, qd, qdd or tau was not finite or the
// samples span no time (no metric would be right); TS_ERR_NOMEM when the per-sample record the
// thermal and bus models keep could not grow.
TS_API ts_status ts_metrics_result(const ts_metrics* a, ts_joint_metrics* joints,
                                   ts_arm_metrics* arm);

// Evaluate a whole trajectory: inverse dynamics by method, then every metric.
TS_API ts_status ts_metrics_traj(const ts_model* m, ts_dyn_ws* w, ts_method method,
                                 const ts_traj* tr, ts_joint_metrics* joints, ts_arm_metrics* arm);

//------------------------------------------------------------------------------------------------
// Limits and the check
//------------------------------------------------------------------------------------------------

// Every limit a joint is checked against: the lumped actuator's, then the drive train's, part by
// part (SPEC.md Part 2). Utilisation is value / limit except where noted; a limit holds when the
// utilisation is <= 1 - margin.
typedef enum ts_limit {
  TS_LIMIT_PEAK,                // max |tau| against actuator.peak
  TS_LIMIT_CONTINUOUS,          // RMS of tau against actuator.continuous
  TS_LIMIT_SPEED,               // max |qd| against actuator.max_speed
  TS_LIMIT_ENVELOPE,            // worst |tau| / envelope(|qd|) against 1
  TS_LIMIT_GEAR_PEAK,           // max |tau_out| against gear.repeated_peak
  TS_LIMIT_GEAR_AVERAGE,        // cubic-mean tau_out against gear.average_torque_limit
  TS_LIMIT_GEAR_INPUT_SPEED,    // max |w_m| against gear.max_input_speed
  TS_LIMIT_GEAR_AVERAGE_SPEED,  // mean |w_m| against gear.max_average_input_speed
  TS_LIMIT_GEAR_LIFE,           // L10 (h) against the budget's life: utilisation required / L10
  TS_LIMIT_BEARING_TILTING,     // tilting moment against bearing.max_tilting_moment
  TS_LIMIT_BEARING_AXIAL,       // axial force against bearing.max_axial_load
  TS_LIMIT_BEARING_RADIAL,      // radial force against bearing.max_radial_load
  TS_LIMIT_MOTOR_PEAK,          // max |tau_m| against motor.peak_torque
  TS_LIMIT_MOTOR_CONTINUOUS,    // RMS tau_m against motor.continuous_torque
  TS_LIMIT_MOTOR_SPEED,         // max |w_m| against motor.max_speed
  TS_LIMIT_MOTOR_VOLTAGE,       // max |u| against the drive's bus voltage
  TS_LIMIT_MOTOR_TEMPERATURE,   // hottest winding (C) against motor.max_winding_temperature:
                                // utilisation (T - T_amb) / (T_max - T_amb)
  TS_LIMIT_DRIVE_PEAK,          // max |i| against drive.peak_current
  TS_LIMIT_DRIVE_CONTINUOUS,    // RMS i against drive.continuous_current
  TS_LIMIT_COUNT
} ts_limit;

#define TS_LIMIT_LUMPED 4  // the first TS_LIMIT_LUMPED limits are the lumped actuator's

// "peak", "continuous", "max_speed", "envelope" for the lumped actuator; "part.limit" for the
// drive train: "gear.repeated_peak", "gear.average_torque", "gear.max_input_speed",
// "gear.average_input_speed", "gear.life", "bearing.tilting_moment", "bearing.axial_load",
// "bearing.radial_load", "motor.peak_torque", "motor.continuous_torque", "motor.max_speed",
// "motor.voltage", "motor.winding_temperature", "drive.peak_current", "drive.continuous_current".
TS_API const char* ts_limit_name(ts_limit l);

// The unit of a limit's value for a joint of type t: "N*m", "N", "rad/s", "m/s", "h", "V", "C",
// "A", or "" (the envelope's share).
TS_API const char* ts_limit_unit(ts_limit l, ts_joint_type t);

// 1 when joint j has the part that limit l belongs to (always for the lumped limits).
TS_API int ts_limit_applies(const ts_joint* j, ts_limit l);

// A torque budget (YAML): overrides of the model's limits and a margin.
//   margin: 0.1
//   life: 20000          # h: every gear's L10 life must reach it
//   ambient: 40          # C: the winding-temperature model's ambient
//   joints:
//     shoulder: {peak: 40, continuous: 15, max_speed: 3.0}
typedef struct ts_budget {
  double margin;                // NAN when the budget gives none
  double life;                  // required gear life (h), NAN when none is required
  double ambient;               // ambient temperature (C), NAN for the default (25)
  double limit[TS_MAX_DOF][3];  // peak, continuous, max_speed per model joint; NAN = keep
  char* source;                 // the file it came from (owned)
} ts_budget;

// Load a budget for model m ("-" standard input). A joint or limit the model does not have is
// an error (FILE:LINE:COL: error: ...), as is a value that is not positive. Caller owns *out.
TS_API ts_status ts_budget_load(ts_budget** out, const char* path, const ts_model* m, char* err,
                                size_t err_sz);
TS_API void ts_budget_destroy(ts_budget* b);

// The rating limit l of joint i is checked against (the model's, over the budget's; the life the
// budget requires), whatever the value: NAN when it is unknown.
TS_API double ts_limit_rating(const ts_model* m, int i, const ts_budget* b, ts_limit l);

// One joint's check. Absent limits are NAN and pass.
typedef struct ts_joint_check {
  double value[TS_LIMIT_COUNT];  // peak |tau|, RMS, max |qd|, worst envelope utilisation
  double limit[TS_LIMIT_COUNT];  // the limit in force (budget over model), NAN when absent
  double util[TS_LIMIT_COUNT];   // value / limit, NAN when absent
  int pass[TS_LIMIT_COUNT];      // value <= (1 - margin) * limit, or no limit
  int ok;                        // every limit passes
  double max_util;               // the largest utilisation (0 when no limit is set)
  ts_limit binding;              // the limit of max_util (TS_LIMIT_COUNT when none)
} ts_joint_check;

// Check metrics against the limits of the model, overridden by budget (may be NULL), with the
// margin in (-inf, 1): a limit passes when value <= (1 - margin) * limit. out has n entries;
// returns 1 when every joint passes, else 0.
TS_API int ts_check_limits(const ts_model* m, const ts_budget* budget, double margin,
                           const ts_joint_metrics* jm, ts_joint_check* out);

// How many limits the checks c (n joints) tested: 0 when nothing was set, so that a verdict of
// "every limit holds" would say nothing ("NO LIMITS").
TS_API int ts_check_limit_count(const ts_joint_check* c, int n);

//------------------------------------------------------------------------------------------------
// The fastest the trajectory can run
//------------------------------------------------------------------------------------------------

// The ambient temperature a budget asks for (C): its ambient, else TS_AMBIENT_DEFAULT.
TS_API double ts_budget_ambient(const ts_budget* b);

// ts_metrics_traj at an ambient temperature (C) for the winding model.
TS_API ts_status ts_metrics_traj_at(const ts_model* m, ts_dyn_ws* w, ts_method method,
                                    const ts_traj* tr, double ambient, ts_joint_metrics* joints,
                                    ts_arm_metrics* arm);

// The largest speed factor S (see ts_traj_scale_speed) for which every limit of the model (over
// the budget, may be NULL) still holds with the margin, by a bracketed search: S doubles (or
// halves) from 1 until the verdict changes, then bisection until the bracket is within 1e-4
// relative. *S is the largest factor found to pass; *joint and *limit the joint and limit of
// the largest utilisation there (the one that binds). tr is left as it was. TS_ERR_INPUT when
// no factor in [2^-30, 2^30] passes or every one does (no limit binds).
TS_API ts_status ts_find_speed(const ts_model* m, ts_dyn_ws* w, ts_method method, const ts_traj* tr,
                               const ts_budget* budget, double margin, double* S, int* joint,
                               ts_limit* limit);

// How a speed factor S runs the trajectory faster.
typedef enum ts_speed_rule {
  TS_SPEED_KEEP_DWELLS,  // the motion between rests S times faster, every dwell (the gripper's
                         // time at a pick or place) its length: ts_traj_copy_keep_dwells
  TS_SPEED_SCALE_ALL,    // every sample: t / S, dwells too (ts_traj_copy_scaled, --speed)
  TS_SPEED_RULE_COUNT
} ts_speed_rule;

// "keep_dwells", "scale_all".
TS_API const char* ts_speed_rule_name(ts_speed_rule r);

// ts_find_speed with the trajectory run faster by rule: the same search and tolerance for the
// largest S that passes. *cycle (may be NULL) gets the duration of the trajectory run at *S by
// the rule (s): T_move / S + T_dwell keeping the dwells, T / S scaling all. ts_find_speed is
// this with TS_SPEED_SCALE_ALL.
TS_API ts_status ts_find_speed_rule(const ts_model* m, ts_dyn_ws* w, ts_method method,
                                    const ts_traj* tr, const ts_budget* budget, double margin,
                                    ts_speed_rule rule, double* S, int* joint, ts_limit* limit,
                                    double* cycle);

#ifdef __cplusplus
}
#endif

#endif  // TORQUESIZE_SIZING_H
