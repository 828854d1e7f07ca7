// torquesize: machine-readable results of a check: JSON (SPEC.md "Check and report JSON") and
// JUnit XML for CI systems.
#ifndef TORQUESIZE_REPORT_H
#define TORQUESIZE_REPORT_H

#include <stdio.h>

#include "torquesize/catalog.h"
#include "torquesize/dynamics.h"
#include "torquesize/export.h"
#include "torquesize/model.h"
#include "torquesize/select.h"
#include "torquesize/sizing.h"
#include "torquesize/status.h"
#include "torquesize/stop.h"
#include "torquesize/worst.h"

#ifdef __cplusplus
extern "C" {
#endif

// Everything a check found, borrowed from the caller.
typedef struct ts_check_result {
  const ts_model* m;
  ts_method method;
  double speed;   // --speed factor the trajectory ran at
  double margin;  // the margin in force
  const ts_arm_metrics* arm;
  const ts_joint_metrics* joint;  // (n)
  const ts_joint_check* check;    // (n)
  int pass;                       // every joint passes
  double max_speed_factor;        // the largest speed factor that passes, NAN when not searched
  const char* binding;            // "<joint>.<limit>" at that factor, or NULL
  const ts_catalog* catalog;      // with a selection: the catalogue, else NULL
  const ts_selection* selection;  // the selection made from it, or NULL
  const ts_budget* budget;        // the budget in force (its source, life, ambient), or NULL
  const ts_parts* parts;          // with a gear and motor selection: the catalogues
  const ts_parts_selection* parts_sel;  // and the choice (NULL without)
  ts_speed_rule speed_rule;             // how max_speed_factor runs the trajectory faster
  double max_speed_cycle;               // the cycle's duration at max_speed_factor by that rule (s)
  double dwell_time;       // the searched trajectory's dwell time (s) (ts_traj_dwell_time)
  double search_duration;  // the searched trajectory's duration (s): the cycle at factor 1
} ts_check_result;

// The check JSON of SPEC.md, with these additions per joint: peak_term, cubic_mean,
// mean_speed, envelope {utilization, time, speed, torque}, inertia_ratio, motor_peak,
// motor_rms, energy_returned, binding; "arm" {peak_power, peak_power_time, energy_returned,
// energy_used}; with a selection, "selection" {all_fit, passes, joints: [{name, actuator, holds,
// mass, binding, need, have}]}. Absent values are null. TS_ERR_IO when writing fails.
TS_API ts_status ts_report_write_json(FILE* f, const ts_check_result* r);

// JUnit XML: one testsuite "torquesize check <model>", one testcase per joint and limit
// (classname "<model>.<joint>", name the limit); a limit that fails has a <failure> with the
// numbers, an absent one is <skipped>. TS_ERR_IO when writing fails.
TS_API ts_status ts_report_write_junit(FILE* f, const ts_check_result* r);

// The data of an actuator selection report.
typedef struct ts_report_input {
  const ts_check_result* check;  // the check (and, optionally, the selection)
  const ts_traj* traj;           // the trajectory evaluated (after --speed)
  const double* tau;             // its torques (ns x n)
  const double* terms;           // its terms (ns x TS_TERM_COUNT x n)
  const char* model_path;        // for the page's heading
  const char* traj_path;
  // with a gear and motor selection (report --gears --motors): check, traj, tau and terms above
  // are the selected design's; input_check is the input model's own check (NULL without)
  const ts_check_result* input_check;
  const ts_parts* parts;                // the catalogues chosen from, or NULL
  const ts_parts_selection* parts_sel;  // the choice, or NULL
  const char* parts_source;             // "data/gears, data/motors", for the page
  const ts_stop_summary* stop;  // the emergency stops from every sample (report --stop), or NULL
} ts_report_input;

// Write dir/report.html (one self-contained page: tables and inline SVG plots drawn with PLplot),
// dir/report.md (the same tables) and dir/report.json (ts_report_write_json). dir is created when
// missing. Each file is written under a temporary name and renamed once all three are complete:
// on failure none of them is left behind. err gets one line "DIR: error: ...".
TS_API ts_status ts_report_write(const char* dir, const ts_report_input* in, char* err,
                                 size_t err_sz);

// The load cases beyond the trajectory that a check adds. check --worst: each joint's worst holding
// torque over the joint ranges and its limits (joint and check, or both NULL); check --stop: the
// emergency stops from every sample (stop, or NULL).
typedef struct ts_check_cases {
  const ts_worst_joint* joint;  // (n) from ts_worst_holding()
  const ts_worst_check* check;  // (n) from ts_worst_check_limits()
  const ts_stop_summary* stop;  // from ts_stop_study()
} ts_check_cases;

// The figures of a stop search (stop.h) as the members of a JSON object, each line starting with
// indent: "category", "starts", "step", "engage_time_assumed", "error", "held", "failed" (null or
// {start_time, end, joint, time}), "pass", and "joints": [{name, unit, stop_time,
// stop_time_from, distance, distance_from, flange, flange_at, flange_from, momentary_peak,
// utilization, pass}] (times in s, "from" the start's sample time, "at" after the signal).
TS_API void ts_report_write_stop_members(FILE* f, const ts_model* m, const ts_stop_summary* s,
                                         double margin, const char* indent);

// ts_report_write_json with, when w is not NULL, "worst_holding": [{name, unit, value, tau, q,
// method, limits {peak, gear_peak, brake}, utilization {...}, pass}] (one per joint, with
// w->check) and "stop": {ts_report_write_stop_members} (with w->stop) before "joints". r->pass is
// the verdict written.
TS_API ts_status ts_report_write_json_cases(FILE* f, const ts_check_result* r,
                                            const ts_check_cases* w);

// ts_report_write_junit with, when w is not NULL, a testcase per joint and worst-holding limit
// (named by ts_worst_limit_name()), skipped where the limit is absent, and with w->stop a testcase
// "stop_held" for the arm and one "stop_momentary_peak" per joint (skipped without the rating).
TS_API ts_status ts_report_write_junit_cases(FILE* f, const ts_check_result* r,
                                             const ts_check_cases* w);

// Utilisations of an earlier check, read back from its JSON (for `check --baseline`).
typedef struct ts_baseline {
  int n;
  char (*name)[TS_NAME_MAX];       // (n) joint names
  double (*util)[TS_LIMIT_COUNT];  // (n) utilisations, NAN where the JSON has null
} ts_baseline;

// Read the joints' utilisations from a check JSON; FILE:LINE:COL errors for malformed input.
TS_API ts_status ts_baseline_load(ts_baseline** out, const char* path, char* err, size_t err_sz);
TS_API void ts_baseline_destroy(ts_baseline* b);

#ifdef __cplusplus
}
#endif

#endif  // TORQUESIZE_REPORT_H
