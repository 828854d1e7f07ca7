// Tests of the worst pose and state (worst.h) against closed forms worked by hand here:
// - planar 2R arms in a vertical plane (data/planar2r_point.yaml, data/planar2r_rod.yaml): the
//   shoulder's worst holding torque is the arm outstretched horizontally,
//   g (m1 l1 + m2 (l1 + l2)) for point masses, g (m1 l1 / 2 + m2 (l1 + l2 / 2)) for rods, the
//   elbow's g m2 l2 (or g m2 l2 / 2);
// - ranges that exclude the horizontal: the worst is at the range end nearest it, a sum of cosines;
// - the pendulum (data/pendulum.yaml) m g l; with a spring k q: the stationary point of
//   m g l sin q + k q, sqrt((m g l)^2 - k^2) + k acos(-k / (m g l));
// - the pendulum with speed and acceleration bounds, a rotor and friction:
//   (m l^2 + N^2 Jm) A + m g l + b V + tc;
// - the PUMA 560's global search against a brute-force grid over q2..q5 (refined twice), within
//   0.1 %;
// - the CLI: the table's numbers, usage errors (exit 2), over-limit (exit 1), check --worst.
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"
#include "test_load.h"
#include "test_close.h"
#include "test_shell.h"
#include "test_readme.h"
#include "torquesize/torquesize.h"

static const double G = 9.81, PI = 3.14159265358979323846;

// the worst holding torques of m (out: n)
static void holding_of(const ts_model* m, ts_worst_joint* out) {
  ts_worst* w = NULL;
  char err[256];
  assert_int_equal(ts_worst_create(&w, m, NULL, err, sizeof err), TS_OK);
  assert_int_equal(ts_worst_holding(w, out), TS_OK);
  ts_worst_destroy(w);
}

// the holding torque at the reported pose is the reported value (the pose is where it occurs)
static void assert_at_pose(const ts_model* m, const ts_worst_joint* r, int i) {
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  double g[TS_MAX_DOF];
  ts_dyn_gravity(m, w, g, r->q);
  const ts_joint* j = &m->joints[i];
  assert_close(g[i] + j->stiffness * (r->q[i] - j->rest), r->tau, 1e-12);
  assert_close(fabs(r->tau), r->value, 1e-12);
  ts_dyn_ws_destroy(w);
}

// the angle a, reduced to (-pi, pi]
static double wrap(double a) {
  a = fmod(a, 2 * PI);
  if (a > PI) a -= 2 * PI;
  if (a <= -PI) a += 2 * PI;
  return a;
}

static void planar_outstretched(void** state) {
  (void)state;
  // point masses m1 = 2.0 kg at l1 = 1.0 m, m2 = 1.5 kg at l1 + l2 = 1.8 m
  ts_model* m = load_file("data/planar2r_point.yaml");
  ts_worst_joint r[2];
  holding_of(m, r);
  assert_close(r[0].value, G * (2.0 * 1.0 + 1.5 * (1.0 + 0.8)), 1e-9);  // 46.107 N m
  assert_close(r[1].value, G * 1.5 * 0.8, 1e-9);                        // 11.772 N m
  // outstretched horizontally: q1 = 0 or pi, q2 = 0; the forearm horizontal: q1 + q2 = 0 or pi
  assert_true(fabs(sin(r[0].q[0])) < 1e-6 && fabs(wrap(r[0].q[1])) < 1e-6);
  assert_true(fabs(sin(r[1].q[0] + r[1].q[1])) < 1e-6);
  assert_int_equal(r[0].method, TS_WORST_GRID);
  assert_int_equal(r[0].vars, 2);
  for (int i = 0; i < 2; i++) assert_at_pose(m, &r[i], i);
  ts_model_destroy(m);

  // rods: the COMs at mid-link, m1 g l1 / 2 + m2 g (l1 + l2 / 2)
  m = load_file("data/planar2r_rod.yaml");
  holding_of(m, r);
  assert_close(r[0].value, G * (2.0 * 0.5 + 1.5 * (1.0 + 0.4)), 1e-9);  // 30.411 N m
  assert_close(r[1].value, G * 1.5 * 0.4, 1e-9);                        // 5.886 N m
  ts_model_destroy(m);
}

static const char* ranged_2r =
    "name: ranged\n"
    "gravity: [0, -9.81, 0]\n"
    "joints:\n"
    "  - name: shoulder\n"
    "    type: revolute\n"
    "    dh: {a: 1.0, alpha: 0, d: 0, theta: 0}\n"
    "    link: {shape: point, mass: 2.0}\n"
    "    range: [0.5, 1.2]\n"
    "  - name: elbow\n"
    "    type: revolute\n"
    "    dh: {a: 0.8, alpha: 0, d: 0, theta: 0}\n"
    "    link: {shape: point, mass: 1.5}\n"
    "    range: [-0.3, 0.3]\n";

static void range_excludes_horizontal(void** state) {
  (void)state;
  // q1 in [0.5, 1.2], q1 + q2 in [0.2, 1.5]: every cosine positive and falling, so the worst is
  // the lowest arm: q1 = 0.5, q2 = -0.3
  //   shoulder: g (m1 l1 cos q1 + m2 (l1 cos q1 + l2 cos(q1 + q2)))
  //   elbow:    g m2 l2 cos(q1 + q2)
  ts_model* m = load_text(ranged_2r);
  ts_worst_joint r[2];
  holding_of(m, r);
  assert_close(r[0].value, G * (2.0 * cos(0.5) + 1.5 * (cos(0.5) + 0.8 * cos(0.2))), 1e-9);
  assert_close(r[1].value, G * 1.5 * 0.8 * cos(0.2), 1e-9);
  assert_close(r[0].q[0], 0.5, 1e-6);
  assert_close(r[0].q[1], -0.3, 1e-6);
  assert_close(r[1].q[0] + r[1].q[1], 0.2, 1e-6);
  ts_model_destroy(m);

  // one angle with a range: m g l sin q over [-1, 0.5] is worst at q = -1 (closed form)
  m = load_file("data/pendulum.yaml");
  m->joints[0].range[0] = -1.0, m->joints[0].range[1] = 0.5;
  holding_of(m, r);
  assert_close(r[0].value, 1.5 * G * 0.8 * sin(1.0), 1e-12);
  assert_close(r[0].q[0], -1.0, 1e-12);
  assert_int_equal(r[0].method, TS_WORST_CLOSED_FORM);
  ts_model_destroy(m);
}

static void pendulum(void** state) {
  (void)state;
  ts_model* m = load_file("data/pendulum.yaml");
  ts_worst_joint r[1];
  holding_of(m, r);
  // m g l, level with the pivot
  assert_close(r[0].value, 1.5 * G * 0.8, 1e-12);  // 11.772 N m
  assert_close(fabs(r[0].q[0]), PI / 2, 1e-9);
  assert_int_equal(r[0].method, TS_WORST_CLOSED_FORM);
  assert_int_equal(r[0].vars, 1);
  // with a spring k q (rest 0): H = mgl sin q + k q; H' = mgl cos q + k = 0 at
  // q* = acos(-k / mgl), where H = sqrt(mgl^2 - k^2) + k q*, above the ends' k pi
  double k = 2.0, mgl = 1.5 * G * 0.8;
  m->joints[0].stiffness = k;
  holding_of(m, r);
  double qs = acos(-k / mgl);
  assert_close(r[0].value, sqrt(mgl * mgl - k * k) + k * qs, 1e-12);
  assert_close(fabs(r[0].q[0]), qs, 1e-9);  // H is odd: -q* as bad
  assert_int_equal(r[0].method, TS_WORST_CLOSED_FORM);
  assert_at_pose(m, &r[0], 0);
  // a spring so stiff that the end wins: k pi + 0 at q = +-pi (k > mgl: no stationary point)
  m->joints[0].stiffness = 20.0;
  holding_of(m, r);
  assert_close(r[0].value, 20.0 * PI, 1e-12);
  ts_model_destroy(m);
}

static const char* rotor_pendulum =
    "name: rotor-pendulum\n"
    "gravity: [0, -9.81, 0]\n"
    "joints:\n"
    "  - name: pivot\n"
    "    type: revolute\n"
    "    dh: {a: 0.8, alpha: 0, d: 0, theta: \"-90 deg\"}\n"
    "    link: {mass: 1.5, com: [0, 0, 0], inertia: [0, 0, 0, 0, 0, 0]}\n"
    "    friction: {viscous: 0.3, coulomb: 0.7}\n"
    "    actuator: {peak: 25, gear_ratio: 50, rotor_inertia: 2.0e-5}\n";

static void pendulum_dynamic(void** state) {
  (void)state;
  // tau = (m l^2 + N^2 Jm) qdd + m g l sin q + b qd + tc sign(qd); every term at its bound with
  // one sign: (0.96 + 2500 * 2e-5) A + 11.772 + 0.3 V + 0.7
  ts_model* m = load_text(rotor_pendulum);
  double V = 2.0, A = 3.0;
  double want = (1.5 * 0.8 * 0.8 + 50.0 * 50.0 * 2.0e-5) * A + 1.5 * G * 0.8 + 0.3 * V + 0.7;
  ts_worst* w = NULL;
  assert_int_equal(ts_worst_create(&w, m, NULL, NULL, 0), TS_OK);
  ts_worst_joint r[1];
  assert_int_equal(ts_worst_dynamic(w, r, &V, &A), TS_OK);
  assert_close(r[0].value, want, 1e-12);  // 15.502 N m
  // the state: level, full speed and acceleration, all the same way
  assert_close(fabs(r[0].q[0]), PI / 2, 1e-6);
  assert_close(fabs(r[0].qd[0]), V, 1e-12);
  assert_close(fabs(r[0].qdd[0]), A, 1e-12);
  assert_true(r[0].q[0] * r[0].qd[0] > 0 && r[0].qd[0] * r[0].qdd[0] > 0);
  // the full inverse dynamics at that state give the same torque
  ts_dyn_ws* ws = ts_dyn_ws_create(m);
  double tau;
  ts_dyn_inverse(m, ws, TS_METHOD_LE, &tau, NULL, r[0].q, r[0].qd, r[0].qdd);
  assert_close(tau, r[0].tau, 1e-9);
  assert_close(fabs(tau), want, 1e-9);
  // without bounds the dynamic worst is the holding torque plus the Coulomb friction (the limit
  // qd -> 0+-)
  double zero = 0;
  assert_int_equal(ts_worst_dynamic(w, r, &zero, NULL), TS_OK);
  assert_close(r[0].value, 1.5 * G * 0.8 + 0.7, 1e-12);
  // a negative bound is a usage error
  double neg = -1;
  assert_int_equal(ts_worst_dynamic(w, r, &neg, NULL), TS_ERR_USAGE);
  ts_dyn_ws_destroy(ws);
  ts_worst_destroy(w);
  ts_model_destroy(m);
}

// the dynamic worst is never beaten by random states, and is what the inverse dynamics give there
static void planar_dynamic_random(void** state) {
  (void)state;
  ts_model* m = load_file("data/planar2r_rod.yaml");
  m->joints[0].viscous = 0.5, m->joints[0].coulomb = 1.0;
  m->joints[1].viscous = 0.2, m->joints[1].coulomb = 0.4;
  double V[2] = {1.5, 2.0}, A[2] = {4.0, 6.0};
  ts_worst* w = NULL;
  assert_int_equal(ts_worst_create(&w, m, NULL, NULL, 0), TS_OK);
  ts_worst_joint r[2];
  assert_int_equal(ts_worst_dynamic(w, r, V, A), TS_OK);
  ts_dyn_ws* ws = ts_dyn_ws_create(m);
  srand(7);
  for (int s = 0; s < 20000; s++) {
    double q[2], qd[2], qdd[2], tau[2];
    for (int k = 0; k < 2; k++) {
      q[k] = PI * (2.0 * rand() / RAND_MAX - 1);
      qd[k] = V[k] * (2.0 * rand() / RAND_MAX - 1);
      qdd[k] = A[k] * (rand() % 2 ? 1 : -1);  // the corners of the acceleration box
    }
    ts_dyn_inverse(m, ws, TS_METHOD_RNE, tau, NULL, q, qd, qdd);
    for (int i = 0; i < 2; i++) {
      if (fabs(tau[i]) > r[i].value * (1 + 1e-9)) {
        fail_msg("joint %d: %.17g at a random state beats the worst %.17g", i, tau[i], r[i].value);
      }
    }
  }
  for (int i = 0; i < 2; i++) {
    double tau[2];
    ts_dyn_inverse(m, ws, TS_METHOD_LE, tau, NULL, r[i].q, r[i].qd, r[i].qdd);
    // (where qd_i = 0 the reported value is the limit qd_i -> 0+-, one Coulomb more)
    if (r[i].qd[i] != 0) assert_close(tau[i], r[i].tau, 1e-9);
  }
  ts_dyn_ws_destroy(ws);
  ts_worst_destroy(w);
  ts_model_destroy(m);
}

// largest |G_i| over a grid of q2..q5 (q1 and q6 do not move any mass against gravity: joint 1's
// axis is vertical, link 6's COM is on joint 6's axis), centred at c with half-width h, cut to
// the joint ranges (or [-pi, pi]), N points a side: best and where (at, 4)
static void puma_grid(const ts_model* m, ts_dyn_ws* w, const double c[4], double h, int N,
                      int joint, double* best, double at[4]) {
  double q[6] = {0}, g[6], lo[4], hi[4];
  for (int k = 0; k < 4; k++) {
    const ts_joint* j = &m->joints[k + 1];
    double rl = isnan(j->range[0]) ? -PI : j->range[0], rh = isnan(j->range[0]) ? PI : j->range[1];
    lo[k] = fmax(rl, c[k] - h), hi[k] = fmin(rh, c[k] + h);
  }
  int idx[4];
  for (idx[0] = 0; idx[0] < N; idx[0]++) {
    for (idx[1] = 0; idx[1] < N; idx[1]++) {
      for (idx[2] = 0; idx[2] < N; idx[2]++) {
        for (idx[3] = 0; idx[3] < N; idx[3]++) {
          for (int k = 0; k < 4; k++) q[k + 1] = lo[k] + (hi[k] - lo[k]) * idx[k] / (N - 1);
          ts_dyn_gravity(m, w, g, q);
          if (fabs(g[joint]) > *best) {
            *best = fabs(g[joint]);
            for (int k = 0; k < 4; k++) at[k] = q[k + 1];
          }
        }
      }
    }
  }
}

// the global search of joints 2..5 against the grids: 15 deg over the ranges, then +-15 deg at
// 1.5 deg, then +-1.5 deg at 0.15 deg; the search finds at least what the grids find, and not
// more than is there (the finest grid is within (0.075 deg)^2 of its peak: far below 0.1 %)
static void puma_against_grid(const ts_model* m, const ts_worst_joint* r) {
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  for (int i = 1; i <= 4; i++) {
    double c[4] = {0, 0, 0, 0}, at[4] = {0, 0, 0, 0}, best = 0;
    puma_grid(m, w, c, PI, 25, i, &best, at);
    double coarse = best;
    memcpy(c, at, sizeof c);
    puma_grid(m, w, c, PI / 12, 21, i, &best, at);
    memcpy(c, at, sizeof c);
    puma_grid(m, w, c, PI / 120, 21, i, &best, at);
    if (!(r[i].value >= best * (1 - 1e-3) && r[i].value <= best * (1 + 1e-3))) {
      fail_msg("j%d: search %.10g, grid %.10g (coarse %.10g)", i + 1, r[i].value, best, coarse);
    }
    assert_int_equal(r[i].method, TS_WORST_GLOBAL);
    assert_at_pose(m, &r[i], i);
    for (int k = 0; k < 6; k++) {
      const ts_joint* j = &m->joints[k];
      if (!isnan(j->range[0])) assert_true(r[i].q[k] >= j->range[0] && r[i].q[k] <= j->range[1]);
    }
  }
  ts_dyn_ws_destroy(w);
}

static void puma_global_vs_grid(void** state) {
  (void)state;
  ts_model* m = load_file("data/puma560.yaml");
  ts_worst_joint r[6];
  holding_of(m, r);
  // joints 1 and 6 hold nothing in any pose (see puma_grid)
  assert_true(r[0].value < 1e-9 && r[5].value < 1e-9);
  assert_int_equal(r[0].method, TS_WORST_CONSTANT);
  puma_against_grid(m, r);
  ts_model_destroy(m);
}

// ranges that keep the shoulder and elbow away from the worst pose of the full turns: the worst
// is then on the boundary of the box
static void puma_ranges_vs_grid(void** state) {
  (void)state;
  ts_model* m = load_file("data/puma560.yaml");
  m->joints[1].range[0] = -0.5, m->joints[1].range[1] = 1.0;
  m->joints[2].range[0] = -1.0, m->joints[2].range[1] = 0.5;
  m->joints[4].range[0] = -1.7, m->joints[4].range[1] = 1.7;
  ts_worst_joint r[6];
  holding_of(m, r);
  puma_against_grid(m, r);
  ts_model_destroy(m);
}

static void prismatic_needs_range(void** state) {
  (void)state;
  ts_model* m = load_file("data/spring_mass.yaml");
  ts_worst* w = NULL;
  char err[256];
  assert_int_equal(ts_worst_create(&w, m, NULL, err, sizeof err), TS_ERR_INPUT);
  assert_null(w);
  assert_non_null(strstr(err, "joint 'x' is prismatic and has no range"));
  // with a range [-0.2, 0.3] m the worst is the spring at the far end, k x = 50 * 0.3 (gravity is
  // across the axis)
  m->joints[0].range[0] = -0.2, m->joints[0].range[1] = 0.3;
  ts_worst_joint r[1];
  holding_of(m, r);
  assert_close(r[0].value, 50.0 * 0.3, 1e-9);
  assert_close(r[0].q[0], 0.3, 1e-9);
  ts_model_destroy(m);
}

static const char* braked =
    "name: braked\n"
    "gravity: [0, -9.81, 0]\n"
    "joints:\n"
    "  - name: pivot\n"
    "    type: revolute\n"
    "    dh: {a: 0.8, alpha: 0, d: 0, theta: \"-90 deg\"}\n"
    "    link: {mass: 1.5, com: [0, 0, 0], inertia: [0, 0, 0, 0, 0, 0]}\n"
    "    actuator: {peak: 25, continuous: 12, max_speed: 3, gear_ratio: 100}\n"
    "    brake: {holding_torque: 0.11, engage_time: 0.02}\n";

static void limits(void** state) {
  (void)state;
  // the brake holds 0.11 N m x 100 = 11 N m < m g l = 11.772 N m
  ts_model* m = load_text(braked);
  ts_worst_joint r[1];
  holding_of(m, r);
  ts_worst_check c[1];
  assert_int_equal(ts_worst_check_limits(m, NULL, 0.0, r, c), 0);
  assert_close(c[0].limit[TS_WORST_LIMIT_BRAKE], 11.0, 1e-12);
  assert_close(c[0].util[TS_WORST_LIMIT_BRAKE], 11.772 / 11.0, 1e-12);
  assert_false(c[0].pass[TS_WORST_LIMIT_BRAKE]);
  assert_true(c[0].pass[TS_WORST_LIMIT_PEAK]);
  assert_true(isnan(c[0].limit[TS_WORST_LIMIT_GEAR_PEAK]));
  // a margin: 11.772 > (1 - 0.6) 25 = 10 fails the peak too
  assert_int_equal(ts_worst_check_limits(m, NULL, 0.6, r, c), 0);
  assert_false(c[0].pass[TS_WORST_LIMIT_PEAK]);
  ts_model_destroy(m);
}

static void cli_worst(void** state) {
  (void)state;
  const char* S = TS_SOURCE_DIR;
  // the table: the closed forms above
  assert_int_equal(run("%s worst %s/data/planar2r_point.yaml", TS_CLI, S), 0);
  const char* out = slurp("stdout.txt");
  assert_contains(out, "shoulder      [-180, 180] deg           46.107 N*m      57.6%");
  assert_contains(out, "elbow         [-180, 180] deg           11.772 N*m      58.9%");
  assert_contains(out, "PASS");
  // the pendulum with bounds: 0.96 * 3 + 11.772 = 14.652 N m (no friction, no rotor)
  assert_int_equal(
      run("%s worst %s/data/pendulum.yaml --speeds 2 --accelerations 3 --json w.json", TS_CLI, S),
      0);
  out = slurp("stdout.txt");
  assert_contains(out, "11.772 N*m");
  assert_contains(out, "closed-form");
  assert_contains(out, "14.652 N*m");
  out = slurp("w.json");
  assert_contains(out, "\"method\": \"closed-form\"");
  assert_contains(out, "\"value\": 14.652");
  assert_contains(out, "\"pass\": true\n}");
  // blank- or comma-separated lists, one per joint
  assert_int_equal(
      run("%s worst %s/data/planar2r_point.yaml --speeds 1 2 --accelerations 1,2", TS_CLI, S), 0);
  // over a limit: the brake (11 N m) does not hold 11.772 N m
  write_file("braked.yaml", braked);
  assert_int_equal(run("%s worst braked.yaml", TS_CLI), 1);
  assert_contains(slurp("stdout.txt"), "FAIL: pivot holding 11.77 > brake 11;");
  // the peak: 25 N m does not hold 14.652 + ... at 20 rad/s^2: 0.96 * 20 + 11.772 = 30.97 N m
  assert_int_equal(run("%s worst %s/data/pendulum.yaml --accelerations 20", TS_CLI, S), 1);
  assert_contains(slurp("stdout.txt"), "pivot dynamic 30.97 > peak 25;");
  // usage errors
  const char* bad[] = {"",
                       "--speeds",
                       "--speeds 1 2",
                       "--speeds -1",
                       "--speeds 1,",
                       "--speeds 1 --speeds 2",
                       "--accelerations nan",
                       "--frobnicate",
                       "extra.yaml"};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    int rc = i == 0 ? run("%s worst", TS_CLI)
                    : run("%s worst %s/data/pendulum.yaml %s", TS_CLI, S, bad[i]);
    if (rc != 2) fail_msg("'%s': exit %d, not 2", bad[i], rc);
  }
  assert_int_equal(run("%s worst %s/data/pendulum.yaml --speeds 1 2", TS_CLI, S), 2);
  assert_contains(slurp("stderr.txt"), "--speeds: 2 values given");
  assert_int_equal(run("%s worst %s/data/spring_mass.yaml", TS_CLI, S), 2);
  assert_contains(slurp("stderr.txt"), "joint 'x' is prismatic and has no range");
  assert_int_equal(run("%s worst --help", TS_CLI), 0);
}

static void cli_check_worst(void** state) {
  (void)state;
  const char* S = TS_SOURCE_DIR;
  // the swing passes every limit of the trajectory; the brake does not hold the level pendulum
  write_file("braked.yaml", braked);
  assert_int_equal(
      run("%s check braked.yaml %s/trajectories/pendulum_swing.csv --json a.json", TS_CLI, S), 0);
  assert_null(strstr(slurp("a.json"), "worst"));
  assert_null(strstr(slurp("stdout.txt"), "worst"));
  assert_int_equal(run("%s check braked.yaml %s/trajectories/pendulum_swing.csv --worst --json "
                       "b.json --junit b.xml",
                       TS_CLI, S),
                   1);
  const char* out = slurp("stdout.txt");
  assert_contains(out, "worst_holding_peak           11.77 N*m         25 N*m    47.1%  pass");
  assert_contains(out, "worst_holding_brake          11.77 N*m         11 N*m   107.0%  FAIL");
  assert_contains(out, "FAIL: the worst holding torques exceed a limit");
  out = slurp("b.json");
  assert_contains(out, "\"worst_holding\": [");
  assert_contains(out, "\"limits\": {\"peak\": 25, \"gear_peak\": null, \"brake\": 11}");
  assert_contains(out, "\"pass\": false,\n");
  out = slurp("b.xml");
  assert_contains(out,
                  "name=\"worst_holding_brake\" time=\"0\"><failure message=\"pivot worst "
                  "holding torque 11.772");
  // the planar arm: its pick-and-place and worst holding torques pass
  assert_int_equal(run("%s check %s/data/planar2r_point.yaml "
                       "%s/trajectories/planar2r_pick_place.csv --worst",
                       TS_CLI, S, S),
                   0);
  assert_contains(
      slurp("stdout.txt"),
      "shoulder     worst_holding_peak           46.11 N*m         80 N*m    57.6%  pass");
}

// the README's examples print what it shows (the numbers' closed forms are tested above)
static void readme_examples(void** state) {
  (void)state;
  const char* S = TS_SOURCE_DIR;
  assert_int_equal(
      run("%s worst %s/data/ur5e.yaml --actuators %s/data/ur5e_drives.yaml", TS_CLI, S, S), 0);
  assert_prints_readme_block(slurp("stdout.txt"),
                             readme_block("torquesize worst data/ur5e.yaml --actuators"), 5);
  assert_int_equal(
      run("%s worst %s/data/planar2r_point.yaml --speeds 2 --accelerations 5", TS_CLI, S), 1);
  assert_prints_readme_block(
      slurp("stdout.txt"), readme_block("torquesize worst data/planar2r_point.yaml --speeds 2"), 9);
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(planar_outstretched),
    cmocka_unit_test(range_excludes_horizontal),
    cmocka_unit_test(pendulum),
    cmocka_unit_test(pendulum_dynamic),
    cmocka_unit_test(planar_dynamic_random),
    cmocka_unit_test(puma_global_vs_grid),
    cmocka_unit_test(puma_ranges_vs_grid),
    cmocka_unit_test(prismatic_needs_range),
    cmocka_unit_test(limits),
    cmocka_unit_test_setup_teardown(cli_worst, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_check_worst, setup, teardown),
    cmocka_unit_test_setup_teardown(readme_examples, setup, teardown),
};

TS_TEST_MAIN(tests)
