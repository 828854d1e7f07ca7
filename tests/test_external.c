// Tests of the external wrench at the tool (SPEC.md Part 2, "Load cases beyond the trajectory"):
// the tool point's Jacobian and J' w against central differences of the tool pose (virtual work:
// tau_i = f . dp/dq_i + n . omega_i), a planar 2R arm pressing on a surface against the hand
// closed form, the model/overlay block and the trajectory columns with broken input, the batch
// and threaded paths bit for bit, `torque --terms`, and the README's pressing example against an
// independent forward kinematics of the UR5e written out here from its DH table.
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"
#include "test_shell.h"
#include "test_readme.h"
#include "torquesize/torquesize.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

//------------------------------------------------------------------------------------------------
// helpers
//------------------------------------------------------------------------------------------------

static uint64_t rng = 0x9E3779B97F4A7C15ULL;
static double urand(double lo, double hi) {
  rng ^= rng << 13;
  rng ^= rng >> 7;
  rng ^= rng << 17;
  return lo + (hi - lo) * (double)(rng >> 11) / 9007199254740992.0;
}

static void assert_near(double got, double want, double tol) {
  if (!(fabs(got - want) <= tol)) {
    fail_msg("got %.17g want %.17g (diff %.3g, tol %.3g)", got, want, fabs(got - want), tol);
  }
}

static ts_model* load_file(const char* path) {
  ts_model* m = NULL;
  char err[1024];
  if (ts_model_load(&m, path, err, sizeof err) != TS_OK) fail_msg("load %s: %s", path, err);
  return m;
}

static ts_model* load_text(const char* text) {
  ts_model* m = NULL;
  char err[1024];
  if (ts_model_load_string(&m, text, strlen(text), "<string>", err, sizeof err) != TS_OK) {
    fail_msg("load: %s", err);
  }
  return m;
}

// the error of loading text, in a static buffer ("" when it loads)
static const char* load_error(const char* text) {
  static char err[1024];
  ts_model* m = NULL;
  err[0] = 0;
  ts_status st = ts_model_load_string(&m, text, strlen(text), "<string>", err, sizeof err);
  ts_model_destroy(m);
  if (st == TS_OK) err[0] = 0;
  return err;
}

// The tool pose's partial derivatives by central differences of the forward kinematics
// (ts_dyn_link_pose of the tool frame): dp[3 i + r] = d p_r / d q_i, om[3 i + r] the tool's
// angular velocity per unit qd_i, vee((dR/dq_i) R'), in the base frame.
static void pose_differences(const ts_model* m, ts_dyn_ws* w, double* dp, double* om,
                             const double* q) {
  int n = m->n;
  double R0[9], qq[TS_MAX_DOF];
  ts_dyn_link_pose(m, w, R0, NULL, n, q);
  for (int i = 0; i < n; i++) {
    double h = 1e-6, Rp[9], Rm[9], pp[3], pm[3], dR[9];
    memcpy(qq, q, (size_t)n * sizeof *qq);
    qq[i] = q[i] + h;
    ts_dyn_link_pose(m, w, Rp, pp, n, qq);
    qq[i] = q[i] - h;
    ts_dyn_link_pose(m, w, Rm, pm, n, qq);
    for (int r = 0; r < 3; r++) dp[3 * i + r] = (pp[r] - pm[r]) / (2 * h);
    for (int k = 0; k < 9; k++) dR[k] = (Rp[k] - Rm[k]) / (2 * h);
    // W = dR R' is skew: W = [0 -wz wy; wz 0 -wx; -wy wx 0]
    double W[9];
    for (int a = 0; a < 3; a++) {
      for (int b = 0; b < 3; b++) {
        W[3 * a + b] =
            dR[3 * a] * R0[3 * b] + dR[3 * a + 1] * R0[3 * b + 1] + dR[3 * a + 2] * R0[3 * b + 2];
      }
    }
    om[3 * i] = 0.5 * (W[7] - W[5]);
    om[3 * i + 1] = 0.5 * (W[2] - W[6]);
    om[3 * i + 2] = 0.5 * (W[3] - W[1]);
  }
}

// J and J' w of m against the pose differences at random poses, with a random wrench per pose
// and, where the model has one, its constant wrench (in base or tool axes)
static void check_against_differences(const ts_model* m, int poses) {
  int n = m->n;
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  assert_non_null(w);
  for (int s = 0; s < poses; s++) {
    double q[TS_MAX_DOF], J[6 * TS_MAX_DOF], dp[3 * TS_MAX_DOF], om[3 * TS_MAX_DOF];
    for (int i = 0; i < n; i++) {
      q[i] = m->joints[i].type == TS_JOINT_REVOLUTE ? urand(-M_PI, M_PI) : urand(-0.3, 0.3);
    }
    pose_differences(m, w, dp, om, q);
    ts_dyn_jacobian(m, w, J, q);
    for (int i = 0; i < n; i++) {
      for (int r = 0; r < 3; r++) {
        assert_near(J[r * n + i], dp[3 * i + r], 1e-7);
        assert_near(J[(3 + r) * n + i], om[3 * i + r], 1e-7);
      }
      if (m->joints[i].type == TS_JOINT_PRISMATIC) {
        // [axis; 0]: a unit vector, no rotation
        double a = J[i] * J[i] + J[n + i] * J[n + i] + J[2 * n + i] * J[2 * n + i];
        assert_near(a, 1.0, 1e-12);
        for (int r = 3; r < 6; r++) assert_true(J[r * n + i] == 0.0);
      }
    }
    // virtual work: tau_i = f . dp/dq_i + n . omega_i, f and n in base axes (n about the tool
    // point), the model's wrench turned into base axes by the tool's rotation where it is `tool`
    double wr[6], f[6], tau[TS_MAX_DOF], Rt[9];
    for (int k = 0; k < 6; k++) wr[k] = urand(-100, 100);
    ts_dyn_link_pose(m, w, Rt, NULL, n, q);
    memcpy(f, wr, sizeof f);
    const ts_external* e = &m->external;
    if (e->given) {
      for (int r = 0; r < 3; r++) {
        double fr = e->force[r], mr = e->moment[r];
        if (e->frame == TS_EXT_TOOL) {
          fr = Rt[3 * r] * e->force[0] + Rt[3 * r + 1] * e->force[1] + Rt[3 * r + 2] * e->force[2];
          mr = Rt[3 * r] * e->moment[0] + Rt[3 * r + 1] * e->moment[1] +
               Rt[3 * r + 2] * e->moment[2];
        }
        f[r] += fr, f[3 + r] += mr;
      }
    }
    ts_dyn_external(m, w, tau, q, wr);
    for (int i = 0; i < n; i++) {
      double want = 0;
      for (int r = 0; r < 3; r++) want += f[r] * dp[3 * i + r] + f[3 + r] * om[3 * i + r];
      assert_near(tau[i], want, 1e-5);
    }
    // the same through the Jacobian the library gives
    for (int i = 0; i < n; i++) {
      double jt = 0;
      for (int r = 0; r < 6; r++) jt += J[r * n + i] * f[r];
      assert_near(tau[i], jt, 1e-9 * (1 + fabs(jt)));
    }
  }
  ts_dyn_ws_destroy(w);
}

//------------------------------------------------------------------------------------------------
// The Jacobian and J' w against the tool pose's differences
//------------------------------------------------------------------------------------------------

static void jacobian_matches_pose_differences_puma560(void** state) {
  (void)state;
  ts_model* m = load_file(TS_SOURCE_DIR "/data/puma560.yaml");
  check_against_differences(m, 25);
  // a tool offset and a constant wrench in tool axes
  const double xyz[3] = {0.05, -0.02, 0.12}, rpy[3] = {0.3, -0.2, 0.7};
  memcpy(m->tool_xyz, xyz, sizeof xyz);
  memcpy(m->tool_rpy, rpy, sizeof rpy);
  m->external = (ts_external){1, {3, -40, 25}, {1.5, 0.5, -2}, TS_EXT_TOOL};
  assert_int_equal(ts_model_update(m, NULL, 0), TS_OK);
  check_against_differences(m, 25);
  m->external.frame = TS_EXT_BASE;
  check_against_differences(m, 10);
  ts_model_destroy(m);
}

// revolute, prismatic along a tilted axis, revolute, and a fixed tool link
static const char* k_slide_urdf =
    "<?xml version=\"1.0\"?>\n"
    "<robot name=\"slide\">\n"
    "  <link name=\"base\"/>\n"
    "  <joint name=\"turn\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/>\n"
    "    <origin xyz=\"0 0 0.3\" rpy=\"0 0 0.2\"/><axis xyz=\"0 0 1\"/>\n"
    "    <limit effort=\"50\" velocity=\"2\" lower=\"-3\" upper=\"3\"/></joint>\n"
    "  <link name=\"a\"><inertial><origin xyz=\"0.1 0 0\"/><mass value=\"3\"/>\n"
    "    <inertia ixx=\"0.02\" ixy=\"0\" ixz=\"0\" iyy=\"0.03\" iyz=\"0\" izz=\"0.03\"/>"
    "</inertial></link>\n"
    "  <joint name=\"slide\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/>\n"
    "    <origin xyz=\"0.4 0.05 0\" rpy=\"0.3 0.1 0\"/><axis xyz=\"0.6 0 0.8\"/>\n"
    "    <limit effort=\"300\" velocity=\"0.5\" lower=\"-0.3\" upper=\"0.3\"/></joint>\n"
    "  <link name=\"b\"><inertial><origin xyz=\"0 0 0.1\"/><mass value=\"2\"/>\n"
    "    <inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.005\"/>"
    "</inertial></link>\n"
    "  <joint name=\"wrist\" type=\"revolute\"><parent link=\"b\"/><child link=\"c\"/>\n"
    "    <origin xyz=\"0 0.1 0.2\" rpy=\"0 -0.4 0\"/><axis xyz=\"1 0 0\"/>\n"
    "    <limit effort=\"20\" velocity=\"3\" lower=\"-3\" upper=\"3\"/></joint>\n"
    "  <link name=\"c\"><inertial><origin xyz=\"0 0 0.05\"/><mass value=\"0.5\"/>\n"
    "    <inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/>"
    "</inertial></link>\n"
    "  <joint name=\"flange\" type=\"fixed\"><parent link=\"c\"/><child link=\"tool0\"/>\n"
    "    <origin xyz=\"0.02 0 0.15\" rpy=\"0.5 0 0.2\"/></joint>\n"
    "  <link name=\"tool0\"/>\n"
    "</robot>\n";

static void jacobian_matches_pose_differences_prismatic_urdf(void** state) {
  (void)state;
  write_file("slide.urdf", k_slide_urdf);
  ts_model* m = load_file(path_in("slide.urdf"));
  assert_int_equal(m->n, 3);
  assert_int_equal(m->joints[1].type, TS_JOINT_PRISMATIC);
  check_against_differences(m, 25);
  m->external = (ts_external){1, {-20, 10, 60}, {0, 2, -1}, TS_EXT_TOOL};
  check_against_differences(m, 25);
  ts_model_destroy(m);
}

//------------------------------------------------------------------------------------------------
// A planar 2R arm pressing on a surface, by hand
//------------------------------------------------------------------------------------------------

// l1 = 1.0, l2 = 0.8 in the x-y plane (y up), point masses 2.0 and 1.5 kg at the link ends
static const char* k_planar =
    "name: press2r\n"
    "gravity: [0, -9.81, 0]\n"
    "joints:\n"
    "  - {name: shoulder, type: revolute, dh: {a: 1.0}, link: {shape: point, mass: 2.0}}\n"
    "  - {name: elbow, type: revolute, dh: {a: 0.8}, link: {shape: point, mass: 1.5}}\n";

// the hand's closed form: the tool point p = (l1 c1 + l2 c12, l1 s1 + l2 s12), so
//   tau1 = -(l1 s1 + l2 s12) fx + (l1 c1 + l2 c12) fy + mz
//   tau2 = -l2 s12 fx + l2 c12 fy + mz
// (fz, mx, my do no work in the plane)
static void planar_closed_form(double tau[2], const double q[2], const double w[6]) {
  double l1 = 1.0, l2 = 0.8, s1 = sin(q[0]), c1 = cos(q[0]), s12 = sin(q[0] + q[1]),
         c12 = cos(q[0] + q[1]);
  tau[0] = -(l1 * s1 + l2 * s12) * w[0] + (l1 * c1 + l2 * c12) * w[1] + w[5];
  tau[1] = -l2 * s12 * w[0] + l2 * c12 * w[1] + w[5];
}

static void planar2r_pressing_closed_form(void** state) {
  (void)state;
  char text[1024];
  snprintf(text, sizeof text, "%sexternal: {force: [0, -50, 0]}\n", k_planar);
  ts_model* m = load_text(text);
  assert_true(m->external.given);
  assert_int_equal(m->external.frame, TS_EXT_BASE);  // the default
  ts_dyn_ws* w = ts_dyn_ws_create(m);

  // shoulder up, forearm horizontal: the hand at (0.8, 1.0) presses down with 50 N. The surface
  // pushes the hand up with 50 N at 0.8 m from both axes: tau_ext = -50 * 0.8 = -40 N m each;
  // gravity holds the forearm's 1.5 kg at 0.8 m: 1.5 * 9.81 * 0.8 = 11.772 N m each
  double q[2] = {M_PI / 2, -M_PI / 2}, z[2] = {0, 0}, tau[2], T[TS_TERM_COUNT * 2];
  for (int meth = 0; meth < TS_METHOD_COUNT; meth++) {
    ts_dyn_inverse(m, w, (ts_method)meth, tau, T, q, z, z);
    for (int i = 0; i < 2; i++) {
      assert_near(T[TS_TERM_EXTERNAL * 2 + i], -40.0, 1e-12);
      assert_near(T[TS_TERM_GRAVITY * 2 + i], 11.772, 1e-12);
      assert_near(tau[i], 11.772 - 40.0, 1e-12);
      double sum = 0;
      for (int k = 0; k < TS_TERM_COUNT; k++) sum += T[k * 2 + i];
      assert_near(sum, tau[i], 1e-13);
    }
    double t2[2];
    ts_dyn_inverse(m, w, (ts_method)meth, t2, NULL, q, z, z);
    for (int i = 0; i < 2; i++) assert_near(t2[i], 11.772 - 40.0, 1e-12);
  }
  // a per-sample wrench adds to the model's: at q = (0, 0) (stretched along +x) a push of
  // fx = 30 N along the arm does no work, fy = 10 N gives 1.8 * 10 and 0.8 * 10, mz = 2 N m both
  double q0[2] = {0, 0}, wr[6] = {30, 10, 99, 7, -7, 2}, te[2];
  ts_dyn_external(m, w, te, q0, wr);
  assert_near(te[0], 1.8 * (10 - 50) + 2, 1e-12);  // -70 N m
  assert_near(te[1], 0.8 * (10 - 50) + 2, 1e-12);  // -30 N m

  // random poses and wrenches against the closed form, the model's wrench in base and in tool
  // axes: the tool frame turns by q1 + q2, so [0, -50] in tool axes is
  // (50 sin(q1 + q2), -50 cos(q1 + q2)) in the base frame
  for (int s = 0; s < 50; s++) {
    double qs[2] = {urand(-M_PI, M_PI), urand(-M_PI, M_PI)}, ws[6], want[2], got[2];
    for (int k = 0; k < 6; k++) ws[k] = urand(-80, 80);
    m->external.frame = TS_EXT_BASE;
    double tot[6];
    memcpy(tot, ws, sizeof tot);
    tot[1] -= 50;
    planar_closed_form(want, qs, tot);
    ts_dyn_external(m, w, got, qs, ws);
    for (int i = 0; i < 2; i++) assert_near(got[i], want[i], 1e-11);
    m->external.frame = TS_EXT_TOOL;
    memcpy(tot, ws, sizeof tot);
    tot[0] += 50 * sin(qs[0] + qs[1]);
    tot[1] -= 50 * cos(qs[0] + qs[1]);
    planar_closed_form(want, qs, tot);
    ts_dyn_external(m, w, got, qs, ws);
    for (int i = 0; i < 2; i++) assert_near(got[i], want[i], 1e-11);
  }
  // the Jacobian at (pi/2, -pi/2): columns [z x (p - p_i); z] with p = (0.8, 1.0)
  double J[12];
  ts_dyn_jacobian(m, w, J, q);
  const double Jw[12] = {-1.0, 0.0, 0.8, 0.8, 0, 0, 0, 0, 0, 0, 1, 1};
  for (int k = 0; k < 12; k++) assert_near(J[k], Jw[k], 1e-15);
  ts_dyn_ws_destroy(w);
  ts_model_destroy(m);
}

// a model without a wrench: the external term is zero and tau is what it was without it
static void no_wrench_changes_nothing(void** state) {
  (void)state;
  ts_model* m = load_text(k_planar);
  assert_false(m->external.given);
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  double q[2] = {0.3, -0.7}, qd[2] = {1.1, -0.4}, qdd[2] = {2.0, 3.0}, tau[2], T[TS_TERM_COUNT * 2];
  ts_dyn_inverse(m, w, TS_METHOD_RNE, tau, T, q, qd, qdd);
  assert_true(T[TS_TERM_EXTERNAL * 2] == 0.0 && T[TS_TERM_EXTERNAL * 2 + 1] == 0.0);
  double rb[2];
  ts_dyn_rne(m, w, rb, q, qd, qdd);
  for (int i = 0; i < 2; i++) assert_near(tau[i], rb[i], 1e-12);
  assert_string_equal(ts_term_name(TS_TERM_EXTERNAL), "external");
  assert_int_equal(TS_TERM_EXTERNAL, TS_TERM_COUNT - 1);
  ts_dyn_ws_destroy(w);
  ts_model_destroy(m);
}

// the joints carry the wrench: the reaction wrench at every joint includes it
static void reaction_wrench_carries_it(void** state) {
  (void)state;
  // the planar arm without gravity, at rest: only the pressing loads the joints
  ts_model* m = load_text(
      "gravity: [0, 0, 0]\n"
      "joints:\n"
      "  - {name: shoulder, type: revolute, dh: {a: 1.0}, link: {shape: point, mass: 2.0}}\n"
      "  - {name: elbow, type: revolute, dh: {a: 0.8}, link: {shape: point, mass: 1.5}}\n"
      "external: {force: [0, -50, 0]}\n");
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  double q[2] = {M_PI / 2, -M_PI / 2}, z[2] = {0, 0}, r[12];
  ts_dyn_wrench(m, w, r, q, z, z);
  // joint 1's frame is turned by q1 = 90 deg: the force (0, -50, 0) is (-50, 0, 0) there; its
  // moment about the origin is (0.8, 1, 0) x (0, -50, 0) = (0, 0, -40)
  const double w0[6] = {-50, 0, 0, 0, 0, -40};
  // joint 2's frame at (0, 1, 0), turned by q1 + q2 = 0: (0, -50, 0) and (0.8, 0, 0) x f
  const double w1[6] = {0, -50, 0, 0, 0, -40};
  for (int k = 0; k < 6; k++) {
    assert_near(r[k], w0[k], 1e-12);
    assert_near(r[6 + k], w1[k], 1e-12);
  }
  // a sample's wrench adds: 10 N along +x at the hand, 2 N m about z
  double ext[6] = {10, 0, 0, 0, 0, 2};
  ts_dyn_wrench_ext(m, w, r, q, z, z, ext);
  assert_near(r[1], -10, 1e-12);  // +x of the base is -y of joint 1's frame
  assert_near(r[5], -40 - 1.0 * 10 + 2, 1e-12);
  assert_near(r[6], 10, 1e-12);
  assert_near(r[11], -40 + 2, 1e-12);
  ts_dyn_ws_destroy(w);
  ts_model_destroy(m);

  // the PUMA 560 in motion: with the wrench, each joint's axial moment grows by its external
  // term, and the whole wrench by the tool's wrench moved to the joint
  m = load_file(TS_SOURCE_DIR "/data/puma560.yaml");
  w = ts_dyn_ws_create(m);
  for (int s = 0; s < 10; s++) {
    double qs[6], qd[6], qdd[6], wr[6], a[36], b[36], te[6];
    for (int i = 0; i < 6; i++) qs[i] = urand(-2, 2), qd[i] = urand(-1, 1), qdd[i] = urand(-3, 3);
    for (int k = 0; k < 6; k++) wr[k] = urand(-50, 50);
    ts_dyn_wrench(m, w, a, qs, qd, qdd);
    ts_dyn_wrench_ext(m, w, b, qs, qd, qdd, wr);
    ts_dyn_external(m, w, te, qs, wr);
    for (int i = 0; i < 6; i++) assert_near(b[6 * i + 5] - a[6 * i + 5], te[i], 1e-9);
    // joint 1 (DH, at the base origin, turned by q1 about base z): the force is the wrench's
    double c = cos(qs[0]), sn = sin(qs[0]);
    assert_near(b[0] - a[0], c * wr[0] + sn * wr[1], 1e-9);
    assert_near(b[1] - a[1], -sn * wr[0] + c * wr[1], 1e-9);
    assert_near(b[2] - a[2], wr[2], 1e-9);
  }
  ts_dyn_ws_destroy(w);
  ts_model_destroy(m);
}

//------------------------------------------------------------------------------------------------
// Batches and threads: bit for bit the one-sample results, per-sample wrench included
//------------------------------------------------------------------------------------------------

static void batch_and_threads_with_wrench_bit_for_bit(void** state) {
  (void)state;
  ts_model* m = load_file(TS_SOURCE_DIR "/data/puma560.yaml");
  m->external = (ts_external){1, {0, 0, -50}, {0.5, 0, 0}, TS_EXT_TOOL};
  const size_t ns = 611, n = 6, tn = TS_TERM_COUNT * 6;
  ts_traj* tr = ts_traj_create(6, ns);
  assert_non_null(tr);
  assert_int_equal(ts_traj_alloc_wrench(tr), TS_OK);
  for (size_t k = 0; k < ns; k++) {
    tr->t[k] = 0.01 * (double)k;
    for (size_t i = 0; i < n; i++) {
      tr->q[k * n + i] = urand(-2, 2), tr->qd[k * n + i] = urand(-2, 2);
      tr->qdd[k * n + i] = urand(-5, 5);
    }
    for (int c = 0; c < 6; c++) tr->wrench[6 * k + (size_t)c] = urand(-60, 60);
  }
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  double* tb = malloc(ns * n * sizeof *tb);
  double* Tb = malloc(ns * tn * sizeof *Tb);
  double* tp = malloc(ns * n * sizeof *tp);
  double* Tp = malloc(ns * tn * sizeof *Tp);
  for (int meth = 0; meth < TS_METHOD_COUNT; meth++) {
    ts_method mt = (ts_method)meth;
    ts_dyn_inverse_batch_ext(m, w, mt, ns, tb, Tb, tr->q, tr->qd, tr->qdd, tr->wrench);
    for (size_t k = 0; k < ns; k++) {
      double one[6], onet[TS_TERM_COUNT * 6], bare[6];
      const double *qk = tr->q + k * n, *qdk = tr->qd + k * n, *qddk = tr->qdd + k * n;
      ts_dyn_inverse_ext(m, w, mt, one, onet, qk, qdk, qddk, tr->wrench + 6 * k);
      assert_memory_equal(one, tb + k * n, sizeof one);
      assert_memory_equal(onet, Tb + k * tn, sizeof onet);
      // the terms sum to tau, and the external one is J' (model's + sample's)
      double ext[6];
      ts_dyn_external(m, w, ext, qk, tr->wrench + 6 * k);
      for (size_t i = 0; i < n; i++) {
        double sum = 0;
        for (int t = 0; t < TS_TERM_COUNT; t++) sum += onet[(size_t)t * n + i];
        assert_near(sum, one[i], 1e-11 * (1 + fabs(one[i])));
        assert_true(onet[TS_TERM_EXTERNAL * n + i] == ext[i]);
      }
      // without terms, and without the sample's wrench the difference is J' w of the sample
      double nt[6];
      ts_dyn_inverse_ext(m, w, mt, nt, NULL, qk, qdk, qddk, tr->wrench + 6 * k);
      ts_dyn_inverse(m, w, mt, bare, NULL, qk, qdk, qddk);
      double only[6];
      ts_external keep = m->external;
      m->external.given = 0;
      ts_dyn_external(m, w, only, qk, tr->wrench + 6 * k);
      m->external = keep;
      for (size_t i = 0; i < n; i++) {
        assert_near(nt[i], one[i], 1e-11 * (1 + fabs(one[i])));
        assert_near(nt[i] - bare[i], only[i], 1e-10 * (1 + fabs(only[i])));
      }
    }
    // the batch without terms, the whole trajectory, the threads and a pool
    double* tn1 = malloc(ns * n * sizeof *tn1);
    ts_dyn_inverse_batch_ext(m, w, mt, ns, tn1, NULL, tr->q, tr->qd, tr->qdd, tr->wrench);
    for (size_t k = 0; k < ns; k++) {
      double one[6];
      ts_dyn_inverse_ext(m, w, mt, one, NULL, tr->q + k * n, tr->qd + k * n, tr->qdd + k * n,
                         tr->wrench + 6 * k);
      assert_memory_equal(one, tn1 + k * n, sizeof one);
    }
    assert_int_equal(ts_dyn_traj(m, w, mt, tp, Tp, tr), TS_OK);
    assert_memory_equal(tp, tb, ns * n * sizeof *tp);
    assert_memory_equal(Tp, Tb, ns * tn * sizeof *Tp);
    memset(tp, 0, ns * n * sizeof *tp);
    assert_int_equal(ts_dyn_traj_parallel(m, mt, tp, Tp, tr, 2), TS_OK);
    assert_memory_equal(tp, tb, ns * n * sizeof *tp);
    assert_memory_equal(Tp, Tb, ns * tn * sizeof *Tp);
    ts_dyn_pool* pool = ts_dyn_pool_create(m, 2);
    assert_non_null(pool);
    memset(tp, 0, ns * n * sizeof *tp);
    assert_int_equal(ts_dyn_pool_traj(pool, m, mt, tp, NULL, tr), TS_OK);
    assert_memory_equal(tp, tn1, ns * n * sizeof *tp);
    ts_dyn_pool_destroy(pool);
    free(tn1);
  }
  free(tb), free(Tb), free(tp), free(Tp);
  ts_dyn_ws_destroy(w);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

//------------------------------------------------------------------------------------------------
// The model block: parse, write back, broken input; the overlay
//------------------------------------------------------------------------------------------------

static void model_external_parse_and_round_trip(void** state) {
  (void)state;
  char text[1024];
  snprintf(text, sizeof text,
           "%sexternal: {force: [1.5, -2, 3e2], moment: [0.1, -0.25, 7], frame: tool}\n", k_planar);
  ts_model* m = load_text(text);
  const ts_external* e = &m->external;
  assert_true(e->given);
  assert_int_equal(e->frame, TS_EXT_TOOL);
  assert_true(e->force[0] == 1.5 && e->force[1] == -2 && e->force[2] == 300);
  assert_true(e->moment[0] == 0.1 && e->moment[1] == -0.25 && e->moment[2] == 7);
  // written back whole, and read back bit for bit
  char* buf = NULL;
  size_t len = 0;
  FILE* f = open_memstream(&buf, &len);
  assert_int_equal(ts_model_write_yaml(m, f), TS_OK);
  fclose(f);
  assert_non_null(strstr(buf,
                         "external: {force: [1.5, -2, 300], moment: [0.1, -0.25, 7], "
                         "frame: tool}\n"));
  ts_model* back = load_text(buf);
  assert_memory_equal(&back->external, &m->external, sizeof m->external);
  free(buf);
  ts_model_destroy(back);
  ts_model_destroy(m);

  // what a block omits is zero, the frame base; no block writes nothing
  snprintf(text, sizeof text, "%sexternal: {moment: [0, 0, \"-2\"]}\n", k_planar);
  assert_non_null(
      strstr(load_error(text),
             "<string>:6:27: error: external.moment[2] must be a number, got the string"));
  snprintf(text, sizeof text, "%sexternal: {moment: [0, 0, -2]}\n", k_planar);
  m = load_text(text);
  assert_true(m->external.given && m->external.frame == TS_EXT_BASE);
  assert_true(m->external.force[0] == 0 && m->external.force[2] == 0);
  assert_true(m->external.moment[2] == -2);
  ts_model_destroy(m);
  m = load_text(k_planar);
  f = open_memstream(&buf, &len);
  assert_int_equal(ts_model_write_yaml(m, f), TS_OK);
  fclose(f);
  assert_null(strstr(buf, "external"));
  free(buf);
  assert_string_equal(ts_ext_frame_name(TS_EXT_BASE), "base");
  assert_string_equal(ts_ext_frame_name(TS_EXT_TOOL), "tool");
  assert_null(ts_ext_frame_name(TS_EXT_COUNT));
  ts_model_destroy(m);
}

static void model_external_broken_input(void** state) {
  (void)state;
  // each broken block on line 6 of the text; the message and its column
  static const struct {
    const char* block;
    const char* want;
  } cases[] = {
      {"external: {force: [1, 2]}",
       "<string>:6:19: error: external.force must have 3 elements, "
       "got 2"},
      {"external: {force: [1, 2, 3, 4]}", "<string>:6:19: error: external.force must have 3"},
      {"external: {force: [1, x, 2]}",
       "<string>:6:23: error: external.force[1] must be a number, "
       "got 'x'"},
      {"external: {moment: [1, 2, .inf]}",
       "<string>:6:27: error: external.moment[2] must be a "
       "finite number"},
      {"external: {force: 50}", "<string>:6:19: error: external.force"},
      {"external: {frame: world}",
       "<string>:6:19: error: external.frame must be 'base' or "
       "'tool', got 'world'"},
      {"external: {frame: [tool]}",
       "<string>:6:19: error: external.frame must be 'base' or "
       "'tool', got a sequence"},
      {"external: {torque: [0, 0, 1]}",
       "<string>:6:12: error: unknown key 'torque' in external "
       "(expected one of: force, moment, frame)"},
      {"external: [0, 0, -50]", "<string>:6:11: error: external must be a mapping"},
      {"external: {force: [0, 0, 1], force: [0, 0, 2]}", "<string>:6:30: error:"},
  };
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    char text[1024];
    snprintf(text, sizeof text, "%s%s\n", k_planar, cases[c].block);
    const char* err = load_error(text);
    if (!strstr(err, cases[c].want))
      fail_msg("%s: got '%s', want '%s'", cases[c].block, err, cases[c].want);
  }
}

static void overlay_external(void** state) {
  (void)state;
  ts_model* m = load_file(TS_SOURCE_DIR "/data/puma560.yaml");
  char err[1024];
  write_file("press.yaml", "# presses down\nexternal: {force: [0, 0, -50], frame: base}\n");
  assert_int_equal(ts_model_apply_overlay(m, path_in("press.yaml"), err, sizeof err), TS_OK);
  assert_true(m->external.given && m->external.frame == TS_EXT_BASE);
  assert_true(m->external.force[2] == -50 && m->external.force[0] == 0);
  // a broken overlay names its place and leaves the model as it was
  write_file("bad.yaml", "joints: {}\nexternal: {force: [0, 0, -50], frame: flange}\n");
  assert_int_equal(ts_model_apply_overlay(m, path_in("bad.yaml"), err, sizeof err), TS_ERR_INPUT);
  char want[600];
  snprintf(want, sizeof want, "%s:2:39: error: external.frame must be 'base' or 'tool'",
           path_in("bad.yaml"));
  assert_contains(err, want);
  assert_true(m->external.frame == TS_EXT_BASE && m->external.force[2] == -50);
  write_file("bad2.yaml", "external: {force: [0, 0]}\n");
  assert_int_equal(ts_model_apply_overlay(m, path_in("bad2.yaml"), err, sizeof err), TS_ERR_INPUT);
  assert_contains(err, ":1:19: error: external.force must have 3 elements, got 2");
  // an overlay's block replaces the model's whole
  write_file("tool.yaml", "external: {moment: [0, 0, 3], frame: tool}\n");
  assert_int_equal(ts_model_apply_overlay(m, path_in("tool.yaml"), err, sizeof err), TS_OK);
  assert_true(m->external.frame == TS_EXT_TOOL && m->external.force[2] == 0 &&
              m->external.moment[2] == 3);
  ts_model_destroy(m);
}

//------------------------------------------------------------------------------------------------
// The trajectory columns
//------------------------------------------------------------------------------------------------

static void traj_wrench_columns(void** state) {
  (void)state;
  ts_model* m = load_text(k_planar);
  char err[1024];
  ts_traj* tr = NULL;
  // any order, mixed with the joints' columns
  write_file("w.csv",
             "# pressing\nt,mz,q.shoulder,fx,fy,q.elbow,fz,mx,my\n"
             "0,1,0.1,2,3,0.2,4,5,6\n0.5,-1,0.2,-2,-3,0.3,-4,-5,-6\n1,0,0.3,0,0,0.4,0,0,0\n");
  assert_int_equal(ts_traj_load(&tr, path_in("w.csv"), m, err, sizeof err), TS_OK);
  assert_non_null(tr->wrench);
  const double want[18] = {2, 3, 4, 5, 6, 1, -2, -3, -4, -5, -6, -1, 0, 0, 0, 0, 0, 0};
  for (int k = 0; k < 18; k++) assert_true(tr->wrench[k] == want[k]);
  assert_true(tr->q[2] == 0.2 && tr->q[3] == 0.3);
  // --speed leaves the wrench as it is; a copy keeps it where the copy has room for one
  ts_traj* c = ts_traj_create(2, tr->ns);
  ts_traj_copy_scaled(c, tr, 2.0);
  assert_null(c->wrench);
  assert_int_equal(ts_traj_alloc_wrench(c), TS_OK);
  ts_traj_copy_scaled(c, tr, 2.0);
  assert_memory_equal(c->wrench, tr->wrench, 18 * sizeof(double));
  ts_traj_scale_speed(tr, 3.0);
  for (int k = 0; k < 18; k++) assert_true(tr->wrench[k] == want[k]);
  ts_traj_destroy(c);
  ts_traj_destroy(tr);
  tr = NULL;

  // the streaming reader
  FILE* f = fopen(path_in("w.csv"), "r");
  ts_traj_reader* rd = NULL;
  assert_int_equal(ts_traj_reader_open(&rd, f, "w.csv", m, err, sizeof err), TS_OK);
  assert_int_equal(ts_traj_reader_has_wrench(rd), 1);
  double t[4], q[8], wr[24];
  size_t got = 0;
  assert_int_equal(ts_traj_reader_read_ext(rd, 4, &got, t, q, NULL, NULL, wr, err, sizeof err),
                   TS_OK);
  assert_int_equal(got, 3);
  assert_memory_equal(wr, want, sizeof want);
  ts_traj_reader_close(rd);
  fclose(f);

  // without the columns there is no wrench
  write_file("n.csv", "t,q1,q2\n0,0,0\n1,1,1\n");
  assert_int_equal(ts_traj_load(&tr, path_in("n.csv"), m, err, sizeof err), TS_OK);
  assert_null(tr->wrench);
  ts_traj_destroy(tr);

  // all six or none: the first missing one is named; a repeated one is an error
  write_file("p.csv", "t,q1,q2,fx,fy,fz,mx,mz\n0,0,0,1,1,1,1,1\n1,1,1,1,1,1,1,1\n");
  assert_int_equal(ts_traj_load(&tr, path_in("p.csv"), m, err, sizeof err), TS_ERR_INPUT);
  assert_null(tr);
  char w1[600];
  snprintf(w1, sizeof w1, "%s:1: error: missing column 'my'", path_in("p.csv"));
  assert_contains(err, w1);
  write_file("f.csv", "t,q1,q2,fz\n0,0,0,1\n1,1,1,1\n");
  assert_int_equal(ts_traj_load(&tr, path_in("f.csv"), m, err, sizeof err), TS_ERR_INPUT);
  assert_contains(err, "missing column 'fx'");
  write_file("d.csv", "t,q1,q2,fx,fy,fz,mx,my,mz,fx\n0,0,0,1,1,1,1,1,1,1\n1,1,1,1,1,1,1,1,1,1\n");
  assert_int_equal(ts_traj_load(&tr, path_in("d.csv"), m, err, sizeof err), TS_ERR_INPUT);
  assert_contains(err, ":1:27: error: duplicate column 'fx'");
  write_file("x.csv", "t,q1,q2,fx,fy,fz,mx,my,mz\n0,0,0,1,1,nope,1,1,1\n1,1,1,1,1,1,1,1,1\n");
  assert_int_equal(ts_traj_load(&tr, path_in("x.csv"), m, err, sizeof err), TS_ERR_INPUT);
  assert_contains(err, ":2:11: error: 'nope' in column 'fz' is not a number");
  ts_model_destroy(m);
}

//------------------------------------------------------------------------------------------------
// The command: torque --terms
//------------------------------------------------------------------------------------------------

// the numbers of a CSV's rows after its header (header into hdr); rows read
static int read_rows(const char* name, double* v, int max_rows, int cols, char* hdr, size_t hsz) {
  FILE* f = fopen(path_in(name), "r");
  if (!f) return -1;
  if (!fgets(hdr, (int)hsz, f)) {
    fclose(f);
    return -1;
  }
  int r = 0;
  for (; r < max_rows; r++) {
    int c = 0;
    for (; c < cols; c++) {
      if (fscanf(f, c ? ",%lf" : "%lf", &v[r * cols + c]) != 1) break;
    }
    if (c < cols) break;
  }
  fclose(f);
  return r;
}

static void cli_torque_terms_external(void** state) {
  (void)state;
  char text[1024];
  snprintf(text, sizeof text, "%s", k_planar);
  write_file("arm.yaml", text);
  snprintf(text, sizeof text, "%sexternal: {force: [0, -50, 0]}\n", k_planar);
  write_file("press.yaml", text);
  write_file("pose.csv",
             "t,q1,q2,qd1,qd2,qdd1,qdd2,fx,fy,fz,mx,my,mz\n"
             "0,1.5707963267948966,-1.5707963267948966,0,0,0,0,0,0,0,0,0,0\n"
             "1,0,0,0.5,-0.5,1,2,30,10,0,0,0,2\n");
  write_file("bare.csv",
             "t,q1,q2,qd1,qd2,qdd1,qdd2\n"
             "0,1.5707963267948966,-1.5707963267948966,0,0,0,0\n1,0,0,0.5,-0.5,1,2\n");
  // no wrench anywhere: the columns written before the external term existed
  assert_int_equal(run("%s torque arm.yaml bare.csv --terms -o a.csv", TS_CLI), 0);
  const char* old_header =
      "t,tau.shoulder,tau.elbow,inertial.shoulder,inertial.elbow,coriolis.shoulder,"
      "coriolis.elbow,gravity.shoulder,gravity.elbow,rotor.shoulder,rotor.elbow,"
      "friction.shoulder,friction.elbow,spring.shoulder,spring.elbow\n";
  assert_non_null(slurp("a.csv"));
  assert_memory_equal(slurp("a.csv"), old_header, strlen(old_header));
  // the model's wrench and the trajectory's, with --terms and with either method
  const char* method[2] = {"le", "rne"};
  for (int mt = 0; mt < 2; mt++) {
    assert_int_equal(
        run("%s torque press.yaml pose.csv --terms --method %s -o b.csv", TS_CLI, method[mt]), 0);
    double v[2 * 17];
    char hdr[1024];
    assert_int_equal(read_rows("b.csv", v, 2, 17, hdr, sizeof hdr), 2);
    assert_string_equal(hdr,
                        "t,tau.shoulder,tau.elbow,inertial.shoulder,inertial.elbow,"
                        "coriolis.shoulder,coriolis.elbow,gravity.shoulder,gravity.elbow,"
                        "rotor.shoulder,rotor.elbow,friction.shoulder,friction.elbow,"
                        "spring.shoulder,spring.elbow,external.shoulder,external.elbow\n");
    for (int r = 0; r < 2; r++) {
      for (int i = 0; i < 2; i++) {
        double sum = 0;
        for (int k = 0; k < TS_TERM_COUNT; k++) sum += v[r * 17 + 3 + 2 * k + i];
        assert_near(sum, v[r * 17 + 1 + i], 1e-12);
      }
    }
    // row 1: -40 N m each (as planar2r_pressing_closed_form); row 2 at q = 0: the model's
    // fy = -50 and the sample's (30, 10, mz 2): 1.8 (10 - 50) + 2 = -70, 0.8 (10 - 50) + 2 = -30
    assert_near(v[15], -40, 1e-12);
    assert_near(v[16], -40, 1e-12);
    assert_near(v[17 + 15], -70, 1e-12);
    assert_near(v[17 + 16], -30, 1e-12);
    assert_near(v[1], 1.5 * 9.81 * 0.8 - 40, 1e-12);
  }
  // a wrench in the trajectory alone adds the columns too; the stream and the spline paths agree
  assert_int_equal(run("%s torque arm.yaml pose.csv --terms -o c.csv", TS_CLI), 0);
  double v[2 * 17];
  char hdr[1024];
  assert_int_equal(read_rows("c.csv", v, 2, 17, hdr, sizeof hdr), 2);
  assert_near(v[15], 0, 0);
  assert_near(v[17 + 15], 1.8 * 10 + 2, 1e-12);
  assert_near(v[17 + 16], 0.8 * 10 + 2, 1e-12);
  write_file("pos.csv",
             "t,q1,q2,fx,fy,fz,mx,my,mz\n0,0,0,30,10,0,0,0,2\n1,0.1,0.2,30,10,0,0,0,2\n"
             "2,0.3,0.1,30,10,0,0,0,2\n");
  assert_int_equal(run("%s torque arm.yaml pos.csv --terms -o d.csv", TS_CLI), 0);
  assert_int_equal(read_rows("d.csv", v, 1, 17, hdr, sizeof hdr), 1);
  assert_near(v[15], 1.8 * 10 + 2, 1e-12);
  assert_near(v[16], 0.8 * 10 + 2, 1e-12);
  // a partial set of wrench columns is refused with its place, and nothing is written
  write_file("part.csv", "t,q1,q2,fx,fy,fz\n0,0,0,1,2,3\n1,1,1,1,2,3\n");
  assert_int_equal(run("%s torque arm.yaml part.csv --terms -o e.csv", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "part.csv:1: error: missing column 'mx'");
  assert_false(exists("e.csv"));
}

//------------------------------------------------------------------------------------------------
// The README's pressing example
//------------------------------------------------------------------------------------------------

// the UR5e's flange position in the base frame, from its DH table (data/ur5e.yaml's comment:
// UR's "DH Parameters for calculations of kinematics and dynamics"), T = Rz(q) Tz(d) Tx(a) Rx(al)
static void ur5e_flange(double p[3], const double q[6]) {
  static const double a[6] = {0, -0.425, -0.3922, 0, 0, 0};
  static const double d[6] = {0.1625, 0, 0, 0.1333, 0.0997, 0.0996};
  static const double al[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  double T[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  for (int j = 0; j < 6; j++) {
    double ct = cos(q[j]), st = sin(q[j]), ca = cos(al[j]), sa = sin(al[j]);
    double A[4][4] = {{ct, -st * ca, st * sa, a[j] * ct},
                      {st, ct * ca, -ct * sa, a[j] * st},
                      {0, sa, ca, d[j]},
                      {0, 0, 0, 1}};
    double N[4][4];
    for (int r = 0; r < 4; r++) {
      for (int c = 0; c < 4; c++) {
        N[r][c] = 0;
        for (int k = 0; k < 4; k++) N[r][c] += T[r][k] * A[k][c];
      }
    }
    memcpy(T, N, sizeof T);
  }
  for (int r = 0; r < 3; r++) p[r] = T[r][3];
}

// every line of the README block is a whole line of the output (and there are `lines` of them)
static void assert_prints_block(const char* out, const char* block, int lines) {
  assert_non_null(block);
  int seen = 0;
  for (const char* l = block; *l;) {
    const char* nl = strchr(l, '\n');
    size_t n = nl ? (size_t)(nl - l) : strlen(l);
    char line[2048];
    snprintf(line, sizeof line, "%.*s\n", (int)n, l);
    if (n) {
      seen++;
      const char* at = strstr(out, line);
      if (!at || (at != out && at[-1] != '\n')) {
        fail_msg("the README shows a line the command does not print: %s", line);
      }
    }
    l += n + (nl ? 1 : 0);
  }
  assert_int_equal(seen, lines);
}

static void readme_pressing_example(void** state) {
  (void)state;
  const char* S = TS_SOURCE_DIR;
  // the pose file's wrench columns and the overlay give the same torques, which the README shows
  assert_int_equal(
      run("%s torque %s/data/ur5e.yaml %s/trajectories/ur5e_press.csv -o press.csv", TS_CLI, S, S),
      0);
  const char* block =
      readme_block("torquesize torque data/ur5e.yaml trajectories/ur5e_press.csv\n");
  assert_prints_block(slurp("press.csv"), block, 3);
  assert_int_equal(run("cut -d, -f1-7 %s/trajectories/ur5e_press.csv | %s torque "
                       "%s/data/ur5e.yaml - --actuators %s/data/ur5e_press.yaml -o over.csv",
                       S, TS_CLI, S, S),
                   0);
  assert_prints_block(slurp("over.csv"), block, 3);
  assert_int_equal(run("cut -d, -f1-7 %s/trajectories/ur5e_press.csv | %s torque "
                       "%s/data/ur5e.yaml - -o hold.csv",
                       S, TS_CLI, S),
                   0);
  assert_prints_block(slurp("hold.csv"), readme_block("| torquesize torque data/ur5e.yaml -\n"), 3);
  // pressing adds tau_i = f . dp/dq_i = -50 dz/dq_i, z the flange height, by central
  // differences of the DH chain above (not the library's kinematics)
  double with[2 * 7], without[2 * 7];
  char hdr[1024];
  assert_int_equal(read_rows("press.csv", with, 2, 7, hdr, sizeof hdr), 2);
  assert_int_equal(read_rows("hold.csv", without, 2, 7, hdr, sizeof hdr), 2);
  const double q[6] = {0.2042, -0.9495, 1.8548, -2.476, -1.5708, 0.0422};
  double p[3];
  ur5e_flange(p, q);
  // the pick point of trajectories/ur5e_pick_place.yaml, to its waypoints' rounding
  assert_near(p[0], -0.55, 2e-4);
  assert_near(p[1], -0.25, 2e-4);
  assert_near(p[2], 0.10, 2e-4);
  for (int i = 0; i < 6; i++) {
    double qp[6], qm[6], pp[3], pm[3], h = 1e-6;
    memcpy(qp, q, sizeof qp), memcpy(qm, q, sizeof qm);
    qp[i] += h, qm[i] -= h;
    ur5e_flange(pp, qp), ur5e_flange(pm, qm);
    double dz = (pp[2] - pm[2]) / (2 * h);
    assert_near(with[1 + i] - without[1 + i], -50 * dz, 1e-6);
  }
  // shoulder_lift: holding 37.26 N m, pressing 29.46 N m of it off (the numbers the README
  // explains: 50 N at the 0.589 m lever of the flange point about the shoulder_lift axis)
  assert_near(without[2], -37.2607, 1e-4);
  assert_near(with[2] - without[2], 29.4621, 1e-4);
  assert_near(with[1], 0, 1e-12);  // a vertical force about the vertical first axis

  // the cycle: what check prints is what the README shows (trailing blanks aside)
  assert_int_equal(run("%s check %s/data/ur5e.yaml %s/trajectories/ur5e_pick_place.csv "
                       "--actuators %s/data/ur5e_press.yaml | sed 's/ *$//'",
                       TS_CLI, S, S, S),
                   0);
  assert_prints_block(slurp("stdout.txt"),
                      readme_block("torquesize check data/ur5e.yaml "
                                   "trajectories/ur5e_pick_place.csv --actuators "
                                   "data/ur5e_press.yaml\n"),
                      14);
  // and every 50th sample of the cycle pressed and not: the difference is -50 dz/dq_i of the
  // DH chain above at that sample's q
  assert_int_equal(run("%s torque %s/data/ur5e.yaml %s/trajectories/ur5e_pick_place.csv "
                       "--actuators %s/data/ur5e_press.yaml -o cp.csv",
                       TS_CLI, S, S, S),
                   0);
  assert_int_equal(run("%s torque %s/data/ur5e.yaml %s/trajectories/ur5e_pick_place.csv -o c0.csv",
                       TS_CLI, S, S),
                   0);
  enum { NS = 2701 };
  static double cp[NS * 7], c0[NS * 7];
  int rows = read_rows("cp.csv", cp, NS, 7, hdr, sizeof hdr);
  assert_int_equal(read_rows("c0.csv", c0, NS, 7, hdr, sizeof hdr), rows);
  assert_true(rows > 2000);
  ts_model* m = load_file(TS_SOURCE_DIR "/data/ur5e.yaml");
  ts_traj* tr = NULL;
  char err[1024];
  assert_int_equal(
      ts_traj_load(&tr, TS_SOURCE_DIR "/trajectories/ur5e_pick_place.csv", m, err, sizeof err),
      TS_OK);
  assert_int_equal((int)tr->ns, rows);
  for (int k = 0; k < rows; k += 50) {
    const double* qk = tr->q + 6 * (size_t)k;
    for (int i = 0; i < 6; i++) {
      double qp[6], qm[6], pp[3], pm[3], h = 1e-6;
      memcpy(qp, qk, sizeof qp), memcpy(qm, qk, sizeof qm);
      qp[i] += h, qm[i] -= h;
      ur5e_flange(pp, qp), ur5e_flange(pm, qm);
      assert_near(cp[7 * k + 1 + i] - c0[7 * k + 1 + i], -50 * (pp[2] - pm[2]) / (2 * h), 1e-6);
    }
  }
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

// a sweep or design path: external.force[k] / external.moment[k]; setting one gives the wrench
static void design_path_external(void** state) {
  (void)state;
  ts_model* m = load_file(TS_SOURCE_DIR "/data/ur5e.yaml");
  assert_false(m->external.given);
  char err[512];
  assert_int_equal(ts_model_set_path(m, "external.force[2]", -100, err, sizeof err), TS_OK);
  assert_true(m->external.given && m->external.frame == TS_EXT_BASE);
  double v = 0;
  assert_int_equal(ts_model_get_path(m, "external.force[2]", &v), TS_OK);
  assert_true(v == -100);
  assert_int_equal(ts_model_get_path(m, "external.moment[0]", &v), TS_OK);
  assert_true(v == 0);
  assert_int_equal(ts_model_set_path(m, "external.forc[2]", 1, err, sizeof err), TS_ERR_INPUT);
  assert_non_null(strstr(err, "external.force[k]"));
  // -100 dz/dq_i at the pick pose, by the DH table of the README test
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  const double q[6] = {0.2042, -0.9495, 1.8548, -2.476, -1.5708, 0.0422};
  double te[6];
  ts_dyn_external(m, w, te, q, NULL);
  for (int i = 0; i < 6; i++) {
    double qp[6], qm[6], pp[3], pm[3], h = 1e-6;
    memcpy(qp, q, sizeof qp), memcpy(qm, q, sizeof qm);
    qp[i] += h, qm[i] -= h;
    ur5e_flange(pp, qp), ur5e_flange(pm, qm);
    assert_near(te[i], -100 * (pp[2] - pm[2]) / (2 * h), 1e-6);
  }
  ts_dyn_ws_destroy(w);
  ts_model_destroy(m);
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(jacobian_matches_pose_differences_puma560),
    cmocka_unit_test_setup_teardown(jacobian_matches_pose_differences_prismatic_urdf, setup,
                                    teardown),
    cmocka_unit_test(planar2r_pressing_closed_form),
    cmocka_unit_test(no_wrench_changes_nothing),
    cmocka_unit_test(reaction_wrench_carries_it),
    cmocka_unit_test(batch_and_threads_with_wrench_bit_for_bit),
    cmocka_unit_test(model_external_parse_and_round_trip),
    cmocka_unit_test(model_external_broken_input),
    cmocka_unit_test_setup_teardown(overlay_external, setup, teardown),
    cmocka_unit_test_setup_teardown(traj_wrench_columns, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_torque_terms_external, setup, teardown),
    cmocka_unit_test_setup_teardown(readme_pressing_example, setup, teardown),
    cmocka_unit_test(design_path_external),
};

TS_TEST_MAIN(tests)
