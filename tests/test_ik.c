// torquesize tests: inverse kinematics of the tool frame and Cartesian tasks. Reference values are
// closed forms written here (the planar 2R arm's two elbow branches, the distance of a point
// beyond its reach or inside the annulus its elbow range leaves, its forward kinematics
// x = l1 cos q1 + l2 cos(q1 + q2), y = l1 sin q1 + l2 sin(q1 + q2)), or round trips through the
// forward kinematics (UR5e), never output of the code under test.
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test_main.h"
#include "test_shell.h"
#include "torquesize/dynamics.h"
#include "torquesize/ik.h"
#include "torquesize/model.h"
#include "torquesize/waypoints.h"

#define ERR_SZ 1024
#define PI 3.14159265358979323846
#define L1 1.0  // data/planar2r_point.yaml
#define L2 0.8

//------------------------------------------------------------------------------------------------
// Helpers
//------------------------------------------------------------------------------------------------

static ts_model* load_model(const char* rel) {
  char path[512], err[ERR_SZ] = "";
  snprintf(path, sizeof path, "%s/%s", TS_SOURCE_DIR, rel);
  ts_model* m = NULL;
  if (ts_model_load(&m, path, err, sizeof err) != TS_OK) fail_msg("%s", err);
  return m;
}

static ts_model* model_string(const char* text) {
  char err[ERR_SZ] = "";
  ts_model* m = NULL;
  if (ts_model_load_string(&m, text, strlen(text), "test.yaml", err, sizeof err) != TS_OK) {
    fail_msg("%s", err);
  }
  return m;
}

// a planar 2R arm (l1 = 1, l2 = 0.8) whose elbow travels [lo, hi]
static ts_model* planar_ranged(double lo, double hi) {
  char text[1024];
  snprintf(text, sizeof text,
           "name: p2r\n"
           "joints:\n"
           "  - {name: shoulder, type: revolute, dh: {a: 1.0, alpha: 0, d: 0, theta: 0},\n"
           "     link: {shape: point, mass: 2.0}}\n"
           "  - {name: elbow, type: revolute, dh: {a: 0.8, alpha: 0, d: 0, theta: 0},\n"
           "     link: {shape: point, mass: 1.5}, range: [%.17g, %.17g]}\n",
           lo, hi);
  return model_string(text);
}

// write text to a new temporary file; its path goes to path (64 bytes)
static void write_tmp(char path[64], const char* text) {
  snprintf(path, 64, "/tmp/ts_ik_test_XXXXXX");
  int fd = mkstemp(path);
  assert_true(fd >= 0);
  FILE* f = fdopen(fd, "wb");
  assert_non_null(f);
  fputs(text, f);
  assert_int_equal(fclose(f), 0);
}

static ts_waypoints* spec_string(const char* text) {
  char path[64], err[ERR_SZ] = "";
  write_tmp(path, text);
  ts_waypoints* w = NULL;
  ts_status st = ts_waypoints_load(&w, path, err, sizeof err);
  unlink(path);
  if (st != TS_OK) fail_msg("%s", err);
  return w;
}

static void assert_near(double a, double b, double tol) {
  if (!(fabs(a - b) <= tol))
    fail_msg("%.17g differs from %.17g by %.3g (tol %g)", a, b, a - b, tol);
}

// uniform in [lo, hi) from a 64-bit LCG (Knuth's MMIX constants)
static double urand(unsigned long long* s, double lo, double hi) {
  *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
  return lo + (hi - lo) * (double)(*s >> 11) / 9007199254740992.0;
}

//------------------------------------------------------------------------------------------------
// Planar 2R: both elbow branches against the closed form
//------------------------------------------------------------------------------------------------

static void planar_closed_form(void** state) {
  (void)state;
  ts_model* m = load_model("data/planar2r_point.yaml");
  ts_ik_ws* w = ts_ik_ws_create(m);
  assert_non_null(w);
  static const double pts[][2] = {{1.2, 0.5}, {0.3, -1.1}, {-0.3, 1.2}, {1.5, 0.2}, {0.6, 0.4}};
  for (size_t k = 0; k < sizeof pts / sizeof pts[0]; k++) {
    double x = pts[k][0], y = pts[k][1];
    for (int br = -1; br <= 1; br += 2) {
      // q2 = +-acos((x^2 + y^2 - l1^2 - l2^2) / (2 l1 l2)),
      // q1 = atan2(y, x) - atan2(l2 sin q2, l1 + l2 cos q2)
      double q2 = br * acos((x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2));
      double q1 = atan2(y, x) - atan2(L2 * sin(q2), L1 + L2 * cos(q2));
      // the seed picks the branch: the elbow bent the same way, the shoulder at the target
      double q[2] = {atan2(y, x), br * 1.0}, p[3] = {x, y, 0};
      ts_ik_result r;
      assert_int_equal(ts_ik_solve(m, w, NULL, q, &r, p, NULL), TS_OK);
      assert_int_equal(r.status, TS_IK_CONVERGED);
      assert_true(r.pos_err <= 1e-12);
      assert_true(r.iterations > 0 && r.iterations < 100);
      assert_near(q[0], q1, 1e-9);
      assert_near(q[1], q2, 1e-9);
      // with the orientation it must have (yaw q1 + q2), the 6-row error reaches the same q
      double R[9], rpy[3] = {0, 0, q1 + q2}, q6[2] = {atan2(y, x), br * 1.0};
      ts_ik_rpy_matrix(R, rpy);
      assert_int_equal(ts_ik_solve(m, w, NULL, q6, &r, p, R), TS_OK);
      assert_int_equal(r.status, TS_IK_CONVERGED);
      assert_true(r.rot_err <= 1e-12);
      assert_near(q6[0], q1, 1e-9);
      assert_near(q6[1], q2, 1e-9);
    }
  }
  ts_ik_ws_destroy(w);
  ts_model_destroy(m);
}

// a point beyond the reach: the arm stretches towards it and misses by |p| - (l1 + l2)
static void planar_far_point(void** state) {
  (void)state;
  ts_model* m = load_model("data/planar2r_point.yaml");
  ts_ik_ws* w = ts_ik_ws_create(m);
  static const double pts[][2] = {{2.4, 1.0}, {-0.5, -3.0}, {1.0, 1.6}};
  for (size_t k = 0; k < sizeof pts / sizeof pts[0]; k++) {
    double p[3] = {pts[k][0], pts[k][1], 0}, q[2] = {0.3, -0.4};
    ts_ik_result r;
    assert_int_equal(ts_ik_solve(m, w, NULL, q, &r, p, NULL), TS_OK);
    assert_int_equal(r.status, TS_IK_UNREACHABLE);
    double dist = hypot(p[0], p[1]) - (L1 + L2);
    assert_near(r.pos_err, dist, 1e-6);
    // stretched out along the target's direction
    assert_near(q[1], 0.0, 1e-3);
    assert_near(q[0], atan2(p[1], p[0]), 1e-3);
  }
  ts_ik_ws_destroy(w);
  ts_model_destroy(m);
}

// an elbow range [0, 0.5] rad leaves the annulus r in [sqrt(l1^2 + l2^2 + 2 l1 l2 cos 0.5),
// l1 + l2]: a point needing |q2| = 1.2 lies inside it and is missed by the inner radius minus |p|
static void planar_range_unreachable(void** state) {
  (void)state;
  ts_model* m = planar_ranged(0.0, 0.5);
  ts_ik_ws* w = ts_ik_ws_create(m);
  double r_in = sqrt(L1 * L1 + L2 * L2 + 2 * L1 * L2 * cos(0.5));
  double r_t = sqrt(L1 * L1 + L2 * L2 + 2 * L1 * L2 * cos(1.2));
  double p[3] = {r_t * cos(0.7), r_t * sin(0.7), 0}, q[2] = {0.0, 0.2};
  ts_ik_result r;
  assert_int_equal(ts_ik_solve(m, w, NULL, q, &r, p, NULL), TS_OK);
  assert_int_equal(r.status, TS_IK_UNREACHABLE);
  assert_near(r.pos_err, r_in - r_t, 1e-6);
  assert_near(q[1], 0.5, 1e-12);  // held on its bound
  assert_true(q[1] <= 0.5);
  // the same elbow with range [-2, 0.5] reaches it on the q2 = -1.2 branch
  ts_model* m2 = planar_ranged(-2.0, 0.5);
  double q2[2] = {0.0, -0.5};
  assert_int_equal(ts_ik_solve(m2, w, NULL, q2, &r, p, NULL), TS_OK);
  assert_int_equal(r.status, TS_IK_CONVERGED);
  assert_near(q2[1], -1.2, 1e-9);
  // a task names the waypoint and the distance
  ts_waypoints* spec = spec_string(
      "joints: [shoulder, elbow]\nrate: 100\nprofile: quintic\n"
      "waypoints:\n"
      "  - {t: 0, q: [0, 0.2]}\n"
      "  - {t: 1, xyz: [0.9, 0.7, 0]}\n");
  ts_task* task = NULL;
  char err[ERR_SZ] = "";
  assert_int_equal(ts_task_create(&task, spec, m, err, sizeof err), TS_OK);
  ts_traj* tr = NULL;
  assert_int_equal(ts_task_solve(task, m, &tr, err, sizeof err), TS_ERR_INPUT);
  assert_null(tr);
  double d = r_in - hypot(0.9, 0.7);
  char want[256];
  snprintf(want, sizeof want,
           ":6:5: error: waypoint 2: the tool pose is unreachable: it misses by %.4g m", d);
  assert_contains(err, want);
  ts_task_destroy(task);
  ts_waypoints_destroy(spec);
  ts_model_destroy(m2);
  ts_ik_ws_destroy(w);
  ts_model_destroy(m);
}

// a prismatic joint without a range cannot be solved; a revolute one without a range is clamped
// into [-pi, pi]
static void ranges_and_inputs(void** state) {
  (void)state;
  ts_model* m = model_string(
      "name: rp\njoints:\n"
      "  - {name: turn, type: revolute, dh: {a: 0.5, alpha: 0, d: 0, theta: 0}}\n"
      "  - {name: slide, type: prismatic, dh: {a: 0, alpha: 0, d: 0, theta: 0}}\n");
  ts_ik_ws* w = ts_ik_ws_create(m);
  double lh[2], q[2] = {7.0, 0}, p[3] = {0.5, 0, 0};
  char err[ERR_SZ] = "";
  assert_int_equal(ts_ik_joint_range(m, 0, lh, NULL, 0), TS_OK);
  assert_near(lh[0], -PI, 0);
  assert_near(lh[1], PI, 0);
  assert_int_equal(ts_ik_joint_range(m, 1, lh, err, sizeof err), TS_ERR_INPUT);
  assert_contains(err, "error: joint 'slide' is prismatic and has no range");
  assert_int_equal(ts_ik_solve(m, w, NULL, q, NULL, p, NULL), TS_ERR_INPUT);
  ts_ik_ws_destroy(w);
  ts_model_destroy(m);
  // a seed outside the range is projected first: q1 = 7 -> pi
  m = load_model("data/planar2r_point.yaml");
  w = ts_ik_ws_create(m);
  double q1[2] = {7.0, 0.0}, far[3] = {-1.8, 0, 0};
  ts_ik_result r;
  ts_ik_settings s = ts_ik_default_settings();
  s.max_iter = 1;
  assert_int_equal(ts_ik_solve(m, w, &s, q1, &r, far, NULL), TS_OK);
  assert_true(q1[0] <= PI && q1[0] >= -PI);
  double pnan[3] = {NAN, 0, 0};
  assert_int_equal(ts_ik_solve(m, w, NULL, q1, &r, pnan, NULL), TS_ERR_INPUT);
  ts_ik_ws_destroy(w);
  ts_model_destroy(m);
}

//------------------------------------------------------------------------------------------------
// UR5e: forward then inverse kinematics
//------------------------------------------------------------------------------------------------

static void ur5e_round_trip(void** state) {
  (void)state;
  ts_model* m = load_model("data/ur5e.yaml");
  ts_ik_ws* w = ts_ik_ws_create(m);
  ts_dyn_ws* dw = ts_dyn_ws_create(m);
  unsigned long long seed = 17;
  int worst_it = 0;
  for (int trial = 0; trial < 200; trial++) {
    double q0[6], q[6], R[9], p[3], R1[9], p1[3];
    // random q in the ranges ([-pi, pi]: the model gives none), kept 0.1 rad inside them
    for (int j = 0; j < 6; j++) q0[j] = urand(&seed, -PI + 0.1, PI - 0.1);
    ts_dyn_link_pose(m, dw, R, p, 6, q0);
    // a nearby seed
    for (int j = 0; j < 6; j++) q[j] = q0[j] + urand(&seed, -0.1, 0.1);
    ts_ik_result r;
    assert_int_equal(ts_ik_solve(m, w, NULL, q, &r, p, R), TS_OK);
    if (r.status != TS_IK_CONVERGED) {
      fail_msg("trial %d: %s after %d iterations, %.3g m, %.3g rad", trial,
               ts_ik_status_name(r.status), r.iterations, r.pos_err, r.rot_err);
    }
    if (r.iterations > worst_it) worst_it = r.iterations;
    // the same pose, by the forward kinematics of the solution
    ts_dyn_link_pose(m, dw, R1, p1, 6, q);
    double dp = 0, dR = 0;
    for (int k = 0; k < 3; k++) dp = fmax(dp, fabs(p1[k] - p[k]));
    for (int k = 0; k < 9; k++) dR = fmax(dR, fabs(R1[k] - R[k]));
    assert_true(dp <= 1e-9);
    assert_true(dR <= 1e-9);
    assert_true(r.pos_err <= 1e-9 && r.rot_err <= 1e-9);
  }
  assert_true(worst_it < 100);
  // position only: 3 rows for 6 joints, the redundancy left to the damping
  for (int trial = 0; trial < 50; trial++) {
    double q0[6], q[6], p[3], p1[3];
    for (int j = 0; j < 6; j++) q0[j] = urand(&seed, -PI + 0.1, PI - 0.1);
    ts_dyn_link_pose(m, dw, NULL, p, 6, q0);
    for (int j = 0; j < 6; j++) q[j] = q0[j] + urand(&seed, -0.2, 0.2);
    ts_ik_result r;
    assert_int_equal(ts_ik_solve(m, w, NULL, q, &r, p, NULL), TS_OK);
    assert_int_equal(r.status, TS_IK_CONVERGED);
    assert_true(r.rot_err == 0.0);
    ts_dyn_link_pose(m, dw, NULL, p1, 6, q);
    for (int k = 0; k < 3; k++) assert_near(p1[k], p[k], 1e-9);
  }
  ts_dyn_ws_destroy(dw);
  ts_ik_ws_destroy(w);
  ts_model_destroy(m);
}

// the rotation vector of Rz(theta) R_axis, near 0 and near pi
static void rotation_vector(void** state) {
  (void)state;
  static const double ang[] = {0.0, 1e-9, 0.3, 2.0, PI - 1e-7, PI};
  double a[3] = {0.48, -0.6, 0.64};  // unit
  for (size_t k = 0; k < sizeof ang / sizeof ang[0]; k++) {
    // Rodrigues: R = I + sin t [a]x + (1 - cos t) [a]x^2
    double t = ang[k], s = sin(t), c = 1 - cos(t);
    double K[9] = {0, -a[2], a[1], a[2], 0, -a[0], -a[1], a[0], 0}, R[9], om[3];
    for (int i = 0; i < 3; i++) {
      for (int j = 0; j < 3; j++) {
        double K2 = 0;
        for (int l = 0; l < 3; l++) K2 += K[3 * i + l] * K[3 * l + j];
        R[3 * i + j] = (i == j) + s * K[3 * i + j] + c * K2;
      }
    }
    ts_ik_rotation_vector(om, R);
    for (int i = 0; i < 3; i++) assert_near(om[i], t * a[i], 1e-9);
  }
}

//------------------------------------------------------------------------------------------------
// Tasks: a length change keeps the tool on its points
//------------------------------------------------------------------------------------------------

static const char* k_task_spec =
    "joints: [shoulder, elbow]\n"
    "rate: 100\n"
    "profile: quintic\n"
    "seed: [1.0, -2.0]\n"
    "waypoints:\n"
    "  - {t: 0.0, xyz: [0.95, 0.15, 0]}\n"
    "  - {t: 0.5, xyz: [1.2, -0.35, 0]}\n"
    "  - {t: 1.0, q: [0.1715, -1.4706]}\n"
    "  - {t: 1.5, xyz: [0.55, -1.2, 0]}\n"
    "  - {t: 2.0, xyz: [0.95, 0.15, 0]}\n";

// the sample at time t (on the grid)
static size_t sample_at(const ts_traj* tr, double t) {
  for (size_t k = 0; k < tr->ns; k++) {
    if (fabs(tr->t[k] - t) < 1e-12) return k;
  }
  fail_msg("no sample at t = %g", t);
  return 0;
}

static void task_check_points(const ts_waypoints* spec, const ts_traj* tr, double l1, double l2) {
  for (int i = 0; i < spec->nw; i++) {
    if (isnan(spec->xyz[3 * i])) continue;
    const double* q = &tr->q[sample_at(tr, spec->t[i]) * 2];
    // x = l1 cos q1 + l2 cos(q1 + q2), y = l1 sin q1 + l2 sin(q1 + q2)
    double x = l1 * cos(q[0]) + l2 * cos(q[0] + q[1]);
    double y = l1 * sin(q[0]) + l2 * sin(q[0] + q[1]);
    assert_near(x, spec->xyz[3 * i], 1e-9);
    assert_near(y, spec->xyz[3 * i + 1], 1e-9);
    assert_true(q[1] < 0);  // the branch of the seed, kept
  }
}

static void task_length_change(void** state) {
  (void)state;
  ts_model* m = load_model("data/planar2r_point.yaml");
  ts_waypoints* spec = spec_string(k_task_spec);
  assert_int_equal(spec->ncart, 4);
  ts_task* task = NULL;
  char err[ERR_SZ] = "";
  assert_int_equal(ts_task_create(&task, spec, m, err, sizeof err), TS_OK);
  ts_traj* tr = NULL;
  if (ts_task_solve(task, m, &tr, err, sizeof err) != TS_OK) fail_msg("%s", err);
  assert_int_equal(tr->ns, 201);
  task_check_points(spec, tr, L1, L2);
  // the joint waypoint keeps its q
  assert_near(ts_task_q(task)[4], 0.1715, 0);
  assert_near(ts_task_q(task)[5], -1.4706, 0);
  assert_int_equal(ts_task_result(task, 2).iterations, 0);
  double q1_before = ts_task_q(task)[2];
  // the upper arm 10 % longer, the forearm 5 % shorter: solved again into the same trajectory
  const ts_traj* same = tr;
  for (int step = 1; step <= 3; step++) {
    m->joints[0].a = L1 * (1 + 0.1 * step / 3);
    m->joints[1].a = L2 * (1 - 0.05 * step / 3);
    assert_int_equal(ts_model_update(m, err, sizeof err), TS_OK);
    if (ts_task_solve(task, m, &tr, err, sizeof err) != TS_OK) fail_msg("%s", err);
    assert_ptr_equal(tr, same);
    task_check_points(spec, tr, m->joints[0].a, m->joints[1].a);
    // seeded from the last design: few iterations, a small move
    for (int i = 0; i < spec->nw; i++) {
      if (!isnan(spec->xyz[3 * i])) assert_true(ts_task_result(task, i).iterations <= 10);
    }
  }
  assert_true(fabs(ts_task_q(task)[2] - q1_before) < 0.3);
  // an arm too short for the first point: the error, the trajectory and solution unchanged
  double before = tr->q[10];
  m->joints[0].a = 0.3;
  m->joints[1].a = 0.3;
  assert_int_equal(ts_model_update(m, err, sizeof err), TS_OK);
  assert_int_equal(ts_task_solve(task, m, &tr, err, sizeof err), TS_ERR_INPUT);
  assert_contains(err, ":6:5: error: waypoint 1: the tool pose is unreachable: it misses by");
  char want[64];
  snprintf(want, sizeof want, "misses by %.4g m", hypot(0.95, 0.15) - 0.6);
  assert_contains(err, want);
  assert_ptr_equal(tr, same);
  assert_near(tr->q[10], before, 0);
  ts_traj_destroy(tr);
  ts_task_destroy(task);
  ts_waypoints_destroy(spec);
  ts_model_destroy(m);
}

// the task's joints must be the model's; trapezoidal profiles get a new trajectory when the
// count changes
static void task_joints_and_untimed(void** state) {
  (void)state;
  ts_model* m = load_model("data/planar2r_point.yaml");
  char err[ERR_SZ] = "";
  ts_task* task = NULL;
  ts_waypoints* bad = spec_string(
      "joints: [shoulder, wrist]\nrate: 100\nprofile: quintic\n"
      "waypoints:\n  - {t: 0, xyz: [1, 1, 0]}\n  - {t: 1, xyz: [1, 0.5, 0]}\n");
  assert_int_equal(ts_task_create(&task, bad, m, err, sizeof err), TS_ERR_INPUT);
  assert_null(task);
  assert_contains(err, ":1:9: error: joints[1]: model 'planar2r-point' has no joint 'wrist'");
  ts_waypoints_destroy(bad);
  bad = spec_string(
      "joints: [elbow]\nrate: 100\nprofile: quintic\n"
      "waypoints:\n  - {t: 0, xyz: [1, 1, 0]}\n  - {t: 1, xyz: [1, 0.5, 0]}\n");
  assert_int_equal(ts_task_create(&task, bad, m, err, sizeof err), TS_ERR_INPUT);
  assert_contains(err, ":1:9: error: joints: joint 'shoulder' of model 'planar2r-point' is not");
  ts_waypoints_destroy(bad);
  // columns in another order than the model's
  ts_waypoints* sw = spec_string(
      "joints: [elbow, shoulder]\nrate: 50\nprofile: trapezoidal\n"
      "seed: [-2.0, 1.0]\n"
      "limits: {velocity: [1, 1], acceleration: [4, 4]}\n"
      "waypoints:\n  - {xyz: [0.95, 0.15, 0]}\n  - {xyz: [1.2, -0.35, 0]}\n");
  assert_int_equal(ts_task_create(&task, sw, m, err, sizeof err), TS_OK);
  ts_traj* tr = NULL;
  if (ts_task_solve(task, m, &tr, err, sizeof err) != TS_OK) fail_msg("%s", err);
  const double* q = &tr->q[(tr->ns - 1) * 2];
  double x = L1 * cos(q[1]) + L2 * cos(q[0] + q[1]), y = L1 * sin(q[1]) + L2 * sin(q[0] + q[1]);
  assert_near(x, 1.2, 1e-9);
  assert_near(y, -0.35, 1e-9);
  // the closed form's elbow-down branch of (0.95, 0.15), column 0 the elbow
  double q2 = -acos((0.95 * 0.95 + 0.15 * 0.15 - L1 * L1 - L2 * L2) / (2 * L1 * L2));
  assert_near(tr->q[0], q2, 1e-9);
  // a longer forearm changes the move's time and so the count: a new trajectory
  size_t ns0 = tr->ns;
  m->joints[1].a = 1.2;
  assert_int_equal(ts_model_update(m, err, sizeof err), TS_OK);
  if (ts_task_solve(task, m, &tr, err, sizeof err) != TS_OK) fail_msg("%s", err);
  assert_true(tr->ns != ns0);
  ts_traj_destroy(tr);
  ts_task_destroy(task);
  ts_waypoints_destroy(sw);
  ts_model_destroy(m);
}

//------------------------------------------------------------------------------------------------
// Loading Cartesian waypoints
//------------------------------------------------------------------------------------------------

static void expect_load_error(const char* text, const char* want) {
  char path[64], err[ERR_SZ] = "";
  write_tmp(path, text);
  ts_waypoints* w = NULL;
  ts_status st = ts_waypoints_load(&w, path, err, sizeof err);
  unlink(path);
  assert_int_equal(st, TS_ERR_INPUT);
  assert_null(w);
  assert_contains(err, want);
}

static void load_cartesian(void** state) {
  (void)state;
  ts_waypoints* w = spec_string(
      "joints: [a, b]\nrate: 10\nprofile: quintic\n"
      "waypoints:\n"
      "  - {t: 0, xyz: [1, 2, 3], rpy: [\"90 deg\", 0, 0.5]}\n"
      "  - {t: 1, q: [0, 1]}\n"
      "  - {t: 2, xyz: [0.5, 0, 0]}\n");
  assert_int_equal(w->ncart, 2);
  assert_near(w->xyz[2], 3, 0);
  assert_near(w->rpy[0], PI / 2, 1e-15);
  assert_true(isnan(w->xyz[3]) && isnan(w->rpy[6]) && isnan(w->q[0]));
  assert_int_equal(w->line[2], 7);
  assert_int_equal(w->col[2], 5);
  // without a model the spec cannot be sampled
  char err[ERR_SZ] = "";
  ts_traj* tr = NULL;
  assert_int_equal(ts_waypoints_generate(w, &tr, err, sizeof err), TS_ERR_INPUT);
  assert_contains(err, ":5:5: error: waypoints[0] gives a tool pose (xyz)");
  ts_waypoints_destroy(w);
  static const char* head = "joints: [a, b]\nrate: 10\nprofile: quintic\n";
  char text[512];
  snprintf(text, sizeof text,
           "%swaypoints:\n  - {t: 0, q: [0, 0], xyz: [1, 2, 3]}\n"
           "  - {t: 1, q: [0, 1]}\n",
           head);
  expect_load_error(text, ":5:28: error: waypoints[0] gives both q and xyz");
  snprintf(text, sizeof text, "%swaypoints:\n  - {t: 0, xyz: [1, 2]}\n  - {t: 1, q: [0, 1]}\n",
           head);
  expect_load_error(text, ":5:17: error: waypoints[0].xyz");
  snprintf(text, sizeof text, "%swaypoints:\n  - {t: 0, rpy: [1, 2, 3]}\n  - {t: 1, q: [0, 1]}\n",
           head);
  expect_load_error(text, ":5:17: error: waypoints[0].rpy needs xyz");
  snprintf(text, sizeof text, "%swaypoints:\n  - {t: 0}\n  - {t: 1, q: [0, 1]}\n", head);
  expect_load_error(text, ":5:5: error: waypoints[0] needs q (joint angles) or xyz");
  snprintf(text, sizeof text,
           "%swaypoints:\n  - {t: 0, xyz: [1, 0, 0], qd: [0, 0]}\n  - {t: 1, q: [0, 1]}\n", head);
  expect_load_error(text, "waypoints[0].qd: waypoint velocities need q");
  snprintf(text, sizeof text,
           "%sseed: [0, 0]\nwaypoints:\n  - {t: 0, q: [0, 0]}\n"
           "  - {t: 1, xyz: [1, 0, 0]}\n",
           head);
  expect_load_error(text, ":4:7: error: seed is the IK start of waypoints[0]");
  snprintf(text, sizeof text,
           "%sseed: [0]\nwaypoints:\n  - {t: 0, xyz: [1, 0, 0]}\n"
           "  - {t: 1, q: [0, 1]}\n",
           head);
  expect_load_error(text, ":4:7: error: seed");
}

//------------------------------------------------------------------------------------------------
// CLI: traj --model
//------------------------------------------------------------------------------------------------

// the bundled Cartesian spec of the README: every tool point met by the CSV's q
static void cli_traj_cartesian(void** state) {
  (void)state;
  assert_int_equal(run("%s traj %s/trajectories/planar2r_cartesian.yaml --model "
                       "%s/data/planar2r_point.yaml -o out.csv",
                       TS_CLI, TS_SOURCE_DIR, TS_SOURCE_DIR),
                   0);
  ts_waypoints* spec = NULL;
  char path[512], err[ERR_SZ] = "";
  snprintf(path, sizeof path, "%s/trajectories/planar2r_cartesian.yaml", TS_SOURCE_DIR);
  assert_int_equal(ts_waypoints_load(&spec, path, err, sizeof err), TS_OK);
  FILE* f = fopen(path_in("out.csv"), "r");
  assert_non_null(f);
  char line[1024];
  int rows = 0, hits = 0;
  while (fgets(line, sizeof line, f)) {
    double t, q1, q2;
    if (sscanf(line, "%lf,%lf,%lf", &t, &q1, &q2) != 3) continue;
    rows++;
    for (int i = 0; i < spec->nw; i++) {
      if (isnan(spec->xyz[3 * i]) || fabs(t - spec->t[i]) > 1e-12) continue;
      assert_near(L1 * cos(q1) + L2 * cos(q1 + q2), spec->xyz[3 * i], 1e-9);
      assert_near(L1 * sin(q1) + L2 * sin(q1 + q2), spec->xyz[3 * i + 1], 1e-9);
      hits++;
    }
  }
  fclose(f);
  assert_int_equal(rows, 5001);
  assert_int_equal(hits, 7);
  ts_waypoints_destroy(spec);
  // the UR5e's, with orientations
  assert_int_equal(
      run("%s traj %s/trajectories/ur5e_cartesian.yaml --model %s/data/ur5e.yaml -o u.csv", TS_CLI,
          TS_SOURCE_DIR, TS_SOURCE_DIR),
      0);
  assert_true(exists("u.csv"));
}

static void cli_traj_cartesian_errors(void** state) {
  (void)state;
  // no model
  assert_int_equal(
      run("%s traj %s/trajectories/planar2r_cartesian.yaml -o out.csv", TS_CLI, TS_SOURCE_DIR), 2);
  assert_contains(slurp("stderr.txt"),
                  "planar2r_cartesian.yaml:12:5: error: waypoints[1] gives a tool pose (xyz): "
                  "solving it needs a robot model (traj --model MODEL)");
  assert_false(exists("out.csv"));
  // unreachable
  write_file("far.yaml",
             "joints: [shoulder, elbow]\nrate: 100\nprofile: quintic\nseed: [0.5, -1]\n"
             "waypoints:\n"
             "  - {t: 0, xyz: [1.0, 0.5, 0]}\n"
             "  - {t: 1, xyz: [2.0, 1.5, 0]}\n");
  assert_int_equal(
      run("%s traj far.yaml --model %s/data/planar2r_point.yaml -o out.csv", TS_CLI, TS_SOURCE_DIR),
      2);
  assert_contains(
      slurp("stderr.txt"),
      "far.yaml:7:5: error: waypoint 2: the tool pose is unreachable: it misses by 0.7 m");
  assert_false(exists("out.csv"));
  // unreachable with an orientation: a planar arm cannot tilt its tool
  write_file("tilt.yaml",
             "joints: [shoulder, elbow]\nrate: 100\nprofile: quintic\n"
             "waypoints:\n"
             "  - {t: 0, q: [0.5, -1]}\n"
             "  - {t: 1, xyz: [1.0, 0.5, 0], rpy: [\"30 deg\", 0, 0]}\n");
  assert_int_equal(run("%s traj tilt.yaml --model %s/data/planar2r_point.yaml -o out.csv", TS_CLI,
                       TS_SOURCE_DIR),
                   2);
  assert_contains(slurp("stderr.txt"),
                  "tilt.yaml:6:5: error: waypoint 2: the tool pose is "
                  "unreachable: it misses by ");
  assert_contains(slurp("stderr.txt"), " m and ");
  assert_contains(slurp("stderr.txt"), " deg\n");
  assert_false(exists("out.csv"));
  // a bad xyz
  write_file("bad.yaml",
             "joints: [shoulder, elbow]\nrate: 100\nprofile: quintic\n"
             "waypoints:\n"
             "  - {t: 0, q: [0.5, -1]}\n"
             "  - {t: 1, xyz: [1.0, 0.5]}\n");
  assert_int_equal(
      run("%s traj bad.yaml --model %s/data/planar2r_point.yaml -o out.csv", TS_CLI, TS_SOURCE_DIR),
      2);
  assert_contains(slurp("stderr.txt"), "bad.yaml:6:17: error: waypoints[1].xyz");
  assert_false(exists("out.csv"));
  // a missing model file
  assert_int_equal(run("%s traj far.yaml --model nowhere.yaml -o out.csv", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "nowhere.yaml");
  assert_false(exists("out.csv"));
  // a model whose joints are not the spec's
  assert_int_equal(run("%s traj %s/trajectories/planar2r_cartesian.yaml --model %s/data/ur5e.yaml "
                       "-o out.csv",
                       TS_CLI, TS_SOURCE_DIR, TS_SOURCE_DIR),
                   2);
  assert_contains(slurp("stderr.txt"),
                  "planar2r_cartesian.yaml:7:9: error: joints: joint "
                  "'shoulder_pan_joint' of model 'ur5e' is not in the spec");
  // model-loading options without a model
  assert_int_equal(run("%s traj bad.yaml --actuators x.yaml", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "need --model");
}

// a joint-waypoint spec gives the same bytes with and without --model
static void cli_traj_joint_spec_same(void** state) {
  (void)state;
  assert_int_equal(
      run("%s traj %s/trajectories/planar2r_pick_place.yaml -o a.csv", TS_CLI, TS_SOURCE_DIR), 0);
  assert_int_equal(run("%s traj %s/trajectories/planar2r_pick_place.yaml --model "
                       "%s/data/planar2r_point.yaml -o b.csv",
                       TS_CLI, TS_SOURCE_DIR, TS_SOURCE_DIR),
                   0);
  assert_int_equal(run("cmp a.csv b.csv"), 0);
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(planar_closed_form),
    cmocka_unit_test(planar_far_point),
    cmocka_unit_test(planar_range_unreachable),
    cmocka_unit_test(ranges_and_inputs),
    cmocka_unit_test(ur5e_round_trip),
    cmocka_unit_test(rotation_vector),
    cmocka_unit_test(task_length_change),
    cmocka_unit_test(task_joints_and_untimed),
    cmocka_unit_test(load_cartesian),
    cmocka_unit_test_setup_teardown(cli_traj_cartesian, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_traj_cartesian_errors, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_traj_joint_spec_same, setup, teardown),
};

TS_TEST_MAIN(tests)
