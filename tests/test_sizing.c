// Tests of the sizing metrics against closed forms evaluated independently of the dynamics.
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test_main.h"
#include "torquesize/torquesize.h"
#include "yaml_doc.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const double MASS = 1.5, LEN = 0.8, G = 9.81;

// the pendulum of the lecture: tau = m l^2 qdd + m g l sin q, plus a geared actuator
static ts_model* pendulum(double N, double Jm, double eta) {
  ts_model* m = ts_model_create(1);
  m->gravity[0] = 0, m->gravity[1] = -G, m->gravity[2] = 0;
  ts_joint* j = &m->joints[0];
  strcpy(j->name, "swing");
  j->a = LEN, j->theta = -M_PI / 2;
  j->link.mass = MASS;
  j->act.gear_ratio = N, j->act.has_gear_ratio = N != 1;
  j->act.rotor_inertia = Jm, j->act.efficiency = eta;
  assert_int_equal(ts_model_update(m, NULL, 0), TS_OK);
  return m;
}

static void assert_close(double got, double want, double rel) {
  if (!(fabs(got - want) <= rel * fmax(fabs(want), 1e-300))) {
    fail_msg("got %.17g want %.17g", got, want);
  }
}

// a swing q = A sin(w t) over one period on non-uniform samples
static ts_traj* swing(size_t ns, double A, double w) {
  ts_traj* tr = ts_traj_create(1, ns);
  double T = 2 * M_PI / w;
  for (size_t k = 0; k < ns; k++) {
    double u = (double)k / (double)(ns - 1);
    double t = T * (u + 0.05 * sin(2 * M_PI * u) / (2 * M_PI));  // non-uniform, increasing
    tr->t[k] = t;
    tr->q[k] = A * sin(w * t);
    tr->qd[k] = A * w * cos(w * t);
    tr->qdd[k] = -A * w * w * sin(w * t);
  }
  return tr;
}

// peak, RMS (trapezoid), speed, power, holding torque, energy: from the closed form
static void pendulum_swing_metrics(void** state) {
  (void)state;
  const double A = 1.2, w = 3.0, N = 80, Jm = 1e-5, eta = 0.85;
  ts_model* m = pendulum(N, Jm, eta);
  ts_dyn_ws* ws = ts_dyn_ws_create(m);
  ts_traj* tr = swing(2001, A, w);
  ts_joint_metrics jm;
  ts_arm_metrics am;
  assert_int_equal(ts_metrics_traj(m, ws, TS_METHOD_LE, tr, &jm, &am), TS_OK);

  // the same quantities straight from tau = (m l^2 + N^2 Jm) qdd + m g l sin q
  double peak = 0, peak_t = 0, i2 = 0, ispeed = 0, ineg = 0, ipos = 0, gpk = 0, ppk = 0;
  double mpk = 0, im2 = 0, prev[7] = {0}, abs_tau[2001], bneg = 0, bpos = 0;
  for (size_t k = 0; k < tr->ns; k++) {
    double q = tr->q[k], qd = tr->qd[k], qdd = tr->qdd[k];
    double grav = MASS * G * LEN * sin(q);
    double tau_g = MASS * LEN * LEN * qdd + grav, tau = tau_g + N * N * Jm * qdd, p = tau * qd;
    // the rotor is on the motor side: only tau_g crosses the gearbox
    double motor = (tau_g * qd >= 0 ? tau_g / (N * eta) : tau_g * eta / N) + N * Jm * qdd;
    if (fabs(tau) > peak) peak = fabs(tau), peak_t = tr->t[k];
    abs_tau[k] = fabs(tau);
    gpk = fmax(gpk, fabs(grav));
    ppk = fmax(ppk, fabs(p));
    mpk = fmax(mpk, fabs(motor));
    // the bus supplies the motor side's power tau_m w_m, the gear's losses included
    double pm = motor * N * qd;
    double f[7] = {tau * tau,     fabs(qd),    fmin(p, 0), fmax(p, 0),
                   motor * motor, fmin(pm, 0), fmax(pm, 0)};
    if (k > 0) {
      double dt = tr->t[k] - tr->t[k - 1];
      i2 += 0.5 * (f[0] + prev[0]) * dt;
      ispeed += 0.5 * (f[1] + prev[1]) * dt;
      ineg += 0.5 * (f[2] + prev[2]) * dt;
      ipos += 0.5 * (f[3] + prev[3]) * dt;
      im2 += 0.5 * (f[4] + prev[4]) * dt;
      bneg += 0.5 * (f[5] + prev[5]) * dt;
      bpos += 0.5 * (f[6] + prev[6]) * dt;
    }
    memcpy(prev, f, sizeof f);
  }
  double T = tr->t[tr->ns - 1] - tr->t[0];
  assert_close(jm.peak, peak, 1e-12);
  // the swing has two equal peaks to rounding: peak_time is at one of them
  (void)peak_t;
  int at = -1;
  for (size_t k = 0; k < tr->ns; k++) at = tr->t[k] == jm.peak_time ? (int)k : at;
  assert_true(at >= 0);
  assert_close(abs_tau[at], peak, 1e-12);
  assert_close(jm.rms, sqrt(i2 / T), 1e-12);
  assert_close(jm.max_speed, A * w, 1e-6);  // qd = A w at t = 0
  assert_close(jm.gravity_peak, gpk, 1e-12);
  assert_close(jm.peak_power, ppk, 1e-12);
  assert_close(jm.mean_speed, ispeed / T, 1e-12);
  assert_close(jm.energy_returned, ineg, 1e-10);
  assert_close(am.energy_returned, bneg, 1e-10);
  assert_close(am.energy_used, bpos, 1e-10);
  assert_close(jm.motor_peak, mpk, 1e-12);
  assert_close(jm.motor_rms, sqrt(im2 / T), 1e-12);
  // over a whole period the joint side's energy fed in equals the energy returned (a
  // conservative system), to the accuracy of the trapezoid rule; the bus pays the gear's losses
  // both ways, so it draws more than it gets back
  assert_true(fabs(ipos + ineg) < 1e-4 * ipos);
  assert_true(am.energy_used > ipos && -am.energy_returned < -ineg);
  // the load inertia is m l^2 at every q: ratio to the reflected rotor inertia
  assert_close(jm.inertia_ratio, MASS * LEN * LEN / (N * N * Jm), 1e-12);
  assert_true(isnan(jm.envelope_util));
  assert_int_equal(am.samples, 2001);
  assert_close(am.duration, T, 1e-15);
  ts_traj_destroy(tr);
  ts_dyn_ws_destroy(ws);
  ts_model_destroy(m);
}

// constant speed: the speed-weighted cubic mean is the time mean of |tau|^3, cube-rooted;
// the dominant term of the peak is gravity
static void cubic_mean_at_constant_speed(void** state) {
  (void)state;
  ts_model* m = pendulum(1, 0, 1);
  ts_dyn_ws* ws = ts_dyn_ws_create(m);
  const double w = 2.0;
  size_t ns = 4001;
  ts_traj* tr = ts_traj_create(1, ns);
  for (size_t k = 0; k < ns; k++) {
    double t = 3.0 * (double)k / (double)(ns - 1);
    tr->t[k] = t, tr->q[k] = w * t, tr->qd[k] = w, tr->qdd[k] = 0;
  }
  ts_joint_metrics jm;
  assert_int_equal(ts_metrics_traj(m, ws, TS_METHOD_RNE, tr, &jm, NULL), TS_OK);
  double i3 = 0, T = 3.0, prev = 0;
  for (size_t k = 0; k < ns; k++) {
    double f = pow(fabs(MASS * G * LEN * sin(tr->q[k])), 3);
    if (k > 0) i3 += 0.5 * (f + prev) * (tr->t[k] - tr->t[k - 1]);
    prev = f;
  }
  assert_close(jm.cubic_mean, cbrt(i3 / T), 1e-12);
  assert_close(jm.mean_speed, w, 1e-14);
  assert_int_equal(jm.peak_term, TS_TERM_GRAVITY);
  assert_true(isnan(jm.motor_peak));  // no gear ratio given
  assert_true(isnan(jm.inertia_ratio));
  ts_traj_destroy(tr);
  ts_dyn_ws_destroy(ws);
  ts_model_destroy(m);
}

// the torque-speed envelope: linear between points, zero beyond the last
static void envelope_interpolation_and_worst_point(void** state) {
  (void)state;
  ts_model* m = pendulum(1, 0, 1);
  ts_actuator* a = &m->joints[0].act;
  double env[3][2] = {{0, 40}, {2.0, 40}, {3.14, 20}};
  memcpy(a->envelope, env, sizeof env);
  a->n_envelope = 3;
  assert_close(ts_envelope_torque(a, 1.0), 40, 1e-15);
  assert_close(ts_envelope_torque(a, 2.57), 30, 1e-14);
  assert_true(ts_envelope_torque(a, 3.2) == 0);
  // beyond the curve no torque is left: the use is the speed over the curve's end, >= 1
  assert_close(ts_envelope_use(a, 2.57, 15), 0.5, 1e-14);
  assert_close(ts_envelope_use(a, 3.6, 5), 3.6 / 3.14, 1e-15);
  assert_close(ts_envelope_use(a, 3.2, 0), 3.2 / 3.14, 1e-15);
  double env0[3][2] = {{0, 25}, {2, 25}, {3, 0}};  // a curve that falls to zero at 3 rad/s
  ts_actuator b = *a;
  memcpy(b.envelope, env0, sizeof env0);
  assert_close(ts_envelope_use(&b, 2.5, 6.25), 0.5, 1e-14);  // 12.5 N m available
  assert_close(ts_envelope_use(&b, 3.0, 1.0), 1.0, 1e-15);   // at the end, torque demanded
  assert_close(ts_envelope_use(&b, 4.5, 1.0), 1.5, 1e-15);
  // two samples: (0.5 rad/s, 10 N m) uses 10/40; (2.57 rad/s, 15 N m) uses 15/30 = 0.5
  ts_metrics* acc = ts_metrics_create(m);
  double q = 0, zero_terms[TS_TERM_COUNT] = {0};
  double qd1 = 0.5, tau1 = 10, qd2 = -2.57, tau2 = 15;
  ts_metrics_add(acc, 0.0, &q, &qd1, &q, &tau1, zero_terms, NULL);
  ts_joint_metrics jm;
  assert_int_equal(ts_metrics_result(acc, &jm, NULL), TS_ERR_USAGE);  // one sample
  ts_metrics_add(acc, 0.1, &q, &qd2, &q, &tau2, zero_terms, NULL);
  assert_int_equal(ts_metrics_result(acc, &jm, NULL), TS_OK);
  assert_close(jm.envelope_util, 0.5, 1e-14);
  assert_true(jm.envelope_time == 0.1);
  assert_close(jm.envelope_speed, 2.57, 1e-15);
  assert_close(jm.envelope_torque, 15, 1e-15);
  assert_close(jm.rms, sqrt((100 + 225) / 2.0), 1e-14);
  ts_metrics_destroy(acc);
  ts_model_destroy(m);
}

// limits: the budget overrides the model; a limit holds when value <= (1 - margin) limit
static void check_limits_budget_and_margin(void** state) {
  (void)state;
  ts_model* m = pendulum(1, 0, 1);
  m->joints[0].act.peak = 10, m->joints[0].act.max_speed = 2;
  ts_joint_metrics jm;
  memset(&jm, 0, sizeof jm);
  jm.peak = 9, jm.rms = 4, jm.max_speed = 1.5, jm.envelope_util = NAN;
  ts_joint_check c;
  assert_int_equal(ts_check_limits(m, NULL, 0.0, &jm, &c), 1);
  assert_close(c.util[TS_LIMIT_PEAK], 0.9, 1e-15);
  assert_true(isnan(c.limit[TS_LIMIT_CONTINUOUS]) && c.pass[TS_LIMIT_CONTINUOUS]);
  assert_int_equal(c.binding, TS_LIMIT_PEAK);
  // 9 > (1 - 0.2) * 10: fails with a 20 % margin
  assert_int_equal(ts_check_limits(m, NULL, 0.2, &jm, &c), 0);
  assert_false(c.pass[TS_LIMIT_PEAK]);
  assert_true(c.pass[TS_LIMIT_SPEED]);  // 1.5 <= 0.8 * 2
  // a budget: continuous 5 added, peak raised to 20
  char path[] = "/tmp/ts_budget_XXXXXX";
  int fd = mkstemp(path);
  FILE* f = fdopen(fd, "w");
  fputs("margin: 0.2\njoints:\n  swing: {peak: 20, continuous: 5}\n", f);
  fclose(f);
  ts_budget* b = NULL;
  char err[512];
  assert_int_equal(ts_budget_load(&b, path, m, err, sizeof err), TS_OK);
  assert_close(b->margin, 0.2, 1e-15);
  assert_int_equal(ts_check_limits(m, b, b->margin, &jm, &c), 1);
  assert_close(c.limit[TS_LIMIT_PEAK], 20, 0);
  assert_close(c.util[TS_LIMIT_CONTINUOUS], 0.8, 1e-15);
  assert_close(c.limit[TS_LIMIT_SPEED], 2, 0);  // not in the budget: the model's
  assert_int_equal(c.binding, TS_LIMIT_CONTINUOUS);
  ts_budget_destroy(b);
  unlink(path);
  ts_model_destroy(m);
}

// every budget error names the place: unknown joint, unknown limit, bad values
static void budget_errors(void** state) {
  (void)state;
  ts_model* m = pendulum(1, 0, 1);
  struct {
    const char* text;
    const char* want;
  } cases[] = {
      {"joints:\n  elbow: {peak: 3}\n", ":2:3: error: the model has no joint 'elbow'"},
      {"joints:\n  swing: {torque: 3}\n", ":2:11: error: unknown key 'torque'"},
      {"joints:\n  swing: {peak: -3}\n", ":2:17: error: joint 'swing' peak must be positive"},
      {"margin: 1.5\n", ":1:9: error: margin must be in [0, 1)"},
      {"limits: {}\n", ":1:1: error: unknown key 'limits'"},
      {"joints:\n  swing: {peak: ten}\n", ":2:17: error:"},
      {"joints: [1, 2\n", "error: YAML syntax error"},
  };
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
    char path[] = "/tmp/ts_budget_XXXXXX";
    int fd = mkstemp(path);
    FILE* f = fdopen(fd, "w");
    fputs(cases[k].text, f);
    fclose(f);
    ts_budget* b = (ts_budget*)1;
    char err[512] = "";
    assert_int_equal(ts_budget_load(&b, path, m, err, sizeof err), TS_ERR_INPUT);
    assert_null(b);
    if (!strstr(err, cases[k].want) || strncmp(err, path, strlen(path)) != 0) {
      fail_msg("case %zu: '%s' lacks '%s'", k, err, cases[k].want);
    }
    unlink(path);
  }
  ts_model_destroy(m);
}

// the JSON has SPEC's fields and reads back through the baseline loader
static void json_round_trip(void** state) {
  (void)state;
  ts_model* m = pendulum(80, 1e-5, 0.85);
  m->joints[0].act.peak = 30;
  ts_dyn_ws* ws = ts_dyn_ws_create(m);
  ts_traj* tr = swing(501, 1.0, 3.0);
  ts_joint_metrics jm;
  ts_arm_metrics am;
  ts_joint_check jc;
  assert_int_equal(ts_metrics_traj(m, ws, TS_METHOD_LE, tr, &jm, &am), TS_OK);
  int pass = ts_check_limits(m, NULL, 0.1, &jm, &jc);
  ts_check_result r = {m,   TS_METHOD_LE, 1.0,  0.1,  &am,  &jm,  &jc,  pass,
                       NAN, NULL,         NULL, NULL, NULL, NULL, NULL, TS_SPEED_KEEP_DWELLS,
                       NAN, NAN,          NAN};
  char path[] = "/tmp/ts_json_XXXXXX";
  int fd = mkstemp(path);
  FILE* f = fdopen(fd, "w");
  assert_int_equal(ts_report_write_json(f, &r), TS_OK);
  fclose(f);
  ts_baseline* b = NULL;
  char err[512];
  assert_int_equal(ts_baseline_load(&b, path, err, sizeof err), TS_OK);
  assert_int_equal(b->n, 1);
  assert_string_equal(b->name[0], "swing");
  assert_true(b->util[0][TS_LIMIT_PEAK] == jc.util[TS_LIMIT_PEAK]);  // shortest round trip
  assert_true(isnan(b->util[0][TS_LIMIT_CONTINUOUS]));
  ts_baseline_destroy(b);
  // parsed back (JSON is YAML): the values are the numbers, exactly
  {
    char text2[16384];
    FILE* g = fopen(path, "r");
    size_t n2 = fread(text2, 1, sizeof text2 - 1, g);
    fclose(g);
    text2[n2] = 0;
    ts_yld L = {path, "check", err, sizeof err, TS_OK, NULL, 0, 0};
    ts_ytree t;
    memset(&t, 0, sizeof t);
    t.L = &L;
    ts_yn* root = ts_yd_parse(&t, text2, n2);
    assert_non_null(root);
    double v;
    assert_int_equal(ts_yd_num(&L, ts_yd_map_get(root, "margin"), "margin", &v), 0);
    assert_true(v == 0.1);
    const ts_yn* tj = ts_yd_map_get(root, "trajectory");
    assert_int_equal(ts_yd_num(&L, ts_yd_map_get(tj, "samples"), "samples", &v), 0);
    assert_true(v == 501);
    const ts_yn* j0 = ts_yd_map_get(root, "joints")->kids[0];
    assert_int_equal(ts_yd_num(&L, ts_yd_map_get(j0, "peak"), "peak", &v), 0);
    assert_true(v == jm.peak);
    assert_int_equal(ts_yd_num(&L, ts_yd_map_get(j0, "rms"), "rms", &v), 0);
    assert_true(v == jm.rms);
    assert_int_equal(ts_yd_num(&L, ts_yd_map_get(j0, "gravity_peak"), "g", &v), 0);
    assert_true(v == jm.gravity_peak);
    const ts_yn* lim = ts_yd_map_get(j0, "limits");
    assert_true(ts_yd_map_get(lim, "continuous")->null);
    assert_int_equal(ts_yd_num(&L, ts_yd_map_get(lim, "peak"), "peak", &v), 0);
    assert_true(v == 30);
    assert_true(ts_yd_scalar_is(ts_yd_map_get(j0, "pass"), pass ? "true" : "false"));
    ts_yd_close(&t);
    free(L.warn);
  }
  // SPEC's keys are there
  f = fopen(path, "r");
  char text[8192];
  size_t len = fread(text, 1, sizeof text - 1, f);
  text[len] = 0;
  fclose(f);
  const char* keys[] = {"\"model\": \"model\"", "\"method\": \"le\"",
                        "\"samples\": 501",     "\"margin\": 0.1",
                        "\"pass\": ",           "\"unit\": \"N*m\"",
                        "\"peak_time\"",        "\"gravity_peak\"",
                        "\"peak_power\"",       "\"limits\": {\"peak\": 30",
                        "\"continuous\": null", "\"utilization\""};
  for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
    if (!strstr(text, keys[k])) fail_msg("no %s in\n%s", keys[k], text);
  }
  unlink(path);
  ts_traj_destroy(tr);
  ts_dyn_ws_destroy(ws);
  ts_model_destroy(m);
}

// an analytic sine: spring-mass x = A sin(w t) gives F = (k - m w^2) A sin(w t), so over whole
// periods peak = |k - m w^2| A and RMS = |k - m w^2| A / sqrt(2)
static void sine_peak_and_rms(void** state) {
  (void)state;
  const double mass = 2.0, k = 50.0, A = 0.1, w = 2 * M_PI * 1.3;
  ts_model* m = ts_model_create(1);
  ts_joint* j = &m->joints[0];
  j->type = TS_JOINT_PRISMATIC, j->kin = TS_KIN_ORIGIN;
  j->axis[0] = 1, j->axis[2] = 0;
  j->link.mass = mass, j->stiffness = k;
  assert_int_equal(ts_model_update(m, NULL, 0), TS_OK);
  size_t ns = 20001;
  double T = 3 * 2 * M_PI / w;  // three periods
  ts_traj* tr = ts_traj_create(1, ns);
  for (size_t i = 0; i < ns; i++) {
    double t = T * (double)i / (double)(ns - 1);
    tr->t[i] = t, tr->q[i] = A * sin(w * t), tr->qd[i] = A * w * cos(w * t);
    tr->qdd[i] = -A * w * w * sin(w * t);
  }
  ts_dyn_ws* ws = ts_dyn_ws_create(m);
  ts_joint_metrics jm;
  ts_arm_metrics am;
  assert_int_equal(ts_metrics_traj(m, ws, TS_METHOD_RNE, tr, &jm, &am), TS_OK);
  double amp = fabs(k - mass * w * w) * A;
  assert_close(jm.peak, amp, 1e-7);             // the samples come within 1e-7 of the crest
  assert_close(jm.rms, amp / sqrt(2.0), 1e-7);  // trapezoid rule, O(h^2)
  assert_close(jm.max_speed, A * w, 1e-12);     // qd = A w at t = 0
  assert_close(am.duration, T, 1e-15);
  ts_traj_destroy(tr);
  ts_dyn_ws_destroy(ws);
  ts_model_destroy(m);
}

// the margin boundary: value = (1 - margin) limit passes; a hair above fails
static void margin_boundary(void** state) {
  (void)state;
  ts_model* m = pendulum(1, 0, 1);
  m->joints[0].act.peak = 10;
  ts_joint_metrics jm;
  memset(&jm, 0, sizeof jm);
  jm.envelope_util = NAN;
  ts_joint_check c;
  const double margin = 0.25;
  jm.peak = (1 - margin) * 10;  // 7.5 exactly
  assert_int_equal(ts_check_limits(m, NULL, margin, &jm, &c), 1);
  jm.peak = nextafter(7.5, 8);
  assert_int_equal(ts_check_limits(m, NULL, margin, &jm, &c), 0);
  jm.peak = nextafter(7.5, 7);
  assert_int_equal(ts_check_limits(m, NULL, margin, &jm, &c), 1);
  ts_model_destroy(m);
}

// the fastest speed factor: without gravity the torque is (m l^2 + N^2 Jm) qdd, which grows as
// S^2, so the peak binds at S = sqrt((1 - margin) P / peak(1)); with a speed limit that binds
// first, S = (1 - margin) v / max |qd|; with gravity, against a direct scan
static void find_speed_closed_forms_and_scan(void** state) {
  (void)state;
  ts_model* m = pendulum(1, 0, 1);
  ts_dyn_ws* ws = ts_dyn_ws_create(m);
  ts_traj* tr = swing(801, 1.0, 2.0);
  ts_joint_metrics jm;
  assert_int_equal(ts_metrics_traj(m, ws, TS_METHOD_LE, tr, &jm, NULL), TS_OK);
  double S, margin = 0.1;
  int joint;
  ts_limit limit;
  // gravity off: inertial only
  m->gravity[1] = 0;
  assert_int_equal(ts_model_update(m, NULL, 0), TS_OK);
  assert_int_equal(ts_metrics_traj(m, ws, TS_METHOD_LE, tr, &jm, NULL), TS_OK);
  double peak1 = jm.peak;
  m->joints[0].act.peak = 3.0;
  assert_int_equal(ts_find_speed(m, ws, TS_METHOD_LE, tr, NULL, margin, &S, &joint, &limit), TS_OK);
  double want = sqrt(0.9 * 3.0 / peak1);
  assert_true(S <= want && S > want * (1 - 1.1e-4));
  assert_int_equal(limit, TS_LIMIT_PEAK);
  // a speed limit that binds first
  m->joints[0].act.max_speed = 0.5 * jm.max_speed * want;
  assert_int_equal(ts_find_speed(m, ws, TS_METHOD_LE, tr, NULL, margin, &S, &joint, &limit), TS_OK);
  want = 0.9 * m->joints[0].act.max_speed / jm.max_speed;
  assert_true(S <= want && S > want * (1 - 1.1e-4));
  assert_int_equal(limit, TS_LIMIT_SPEED);
  // with gravity: the largest passing factor of a fine scan lies within the bracket
  m->gravity[1] = -G;
  m->joints[0].act.max_speed = NAN;
  m->joints[0].act.peak = 14.0;  // m g l = 11.77 N m holds the bob; the swing adds to it
  assert_int_equal(ts_model_update(m, NULL, 0), TS_OK);
  assert_int_equal(ts_find_speed(m, ws, TS_METHOD_LE, tr, NULL, 0.0, &S, &joint, &limit), TS_OK);
  ts_traj* c = ts_traj_create(1, tr->ns);
  double scan = 0;
  ts_joint_check jc;
  for (double f = 0.5; f < 4.0; f += 1e-3) {
    ts_traj_copy_scaled(c, tr, f);
    assert_int_equal(ts_metrics_traj(m, ws, TS_METHOD_RNE, c, &jm, NULL), TS_OK);
    if (ts_check_limits(m, NULL, 0.0, &jm, &jc)) scan = f;
  }
  assert_true(fabs(S - scan) < 1.1e-3);
  // a limit that fails however slowly: gravity alone exceeds it
  m->joints[0].act.peak = 5.0;
  assert_int_equal(ts_model_update(m, NULL, 0), TS_OK);
  assert_int_equal(ts_find_speed(m, ws, TS_METHOD_LE, tr, NULL, 0.0, &S, &joint, &limit),
                   TS_ERR_INPUT);
  ts_traj_destroy(c);
  ts_traj_destroy(tr);
  ts_dyn_ws_destroy(ws);
  ts_model_destroy(m);
}

// the bundled pendulum and its quintic swing (0 -> 90 deg -> 0): the speed factor found
// against a direct scan of factors 1e-3 apart
static void find_speed_pendulum_quintic_scan(void** state) {
  (void)state;
  char err[1024];
  ts_model* m = NULL;
  ts_traj* tr = NULL;
  assert_int_equal(ts_model_load(&m, TS_SOURCE_DIR "/data/pendulum.yaml", err, sizeof err), TS_OK);
  assert_int_equal(
      ts_traj_load(&tr, TS_SOURCE_DIR "/trajectories/pendulum_swing.csv", m, err, sizeof err),
      TS_OK);
  m->joints[0].act.max_speed = NAN;  // let the torque limits bind
  assert_int_equal(ts_model_update(m, NULL, 0), TS_OK);
  ts_dyn_ws* ws = ts_dyn_ws_create(m);
  double S;
  int joint;
  ts_limit limit;
  assert_int_equal(ts_find_speed(m, ws, TS_METHOD_LE, tr, NULL, 0.0, &S, &joint, &limit), TS_OK);
  ts_traj* c = ts_traj_create(1, tr->ns);
  ts_joint_metrics jm;
  ts_joint_check jc;
  double scan = 0;
  for (double f = 0.2; f < 5.0; f += 1e-3) {
    ts_traj_copy_scaled(c, tr, f);
    assert_int_equal(ts_metrics_traj(m, ws, TS_METHOD_RNE, c, &jm, NULL), TS_OK);
    if (ts_check_limits(m, NULL, 0.0, &jm, &jc)) scan = f;
  }
  assert_true(scan > 0.2);
  assert_true(fabs(S - scan) < 1.1e-3);
  ts_traj_destroy(c);
  ts_traj_destroy(tr);
  ts_dyn_ws_destroy(ws);
  ts_model_destroy(m);
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(pendulum_swing_metrics),
    cmocka_unit_test(cubic_mean_at_constant_speed),
    cmocka_unit_test(envelope_interpolation_and_worst_point),
    cmocka_unit_test(check_limits_budget_and_margin),
    cmocka_unit_test(budget_errors),
    cmocka_unit_test(json_round_trip),
    cmocka_unit_test(sine_peak_and_rms),
    cmocka_unit_test(margin_boundary),
    cmocka_unit_test(find_speed_closed_forms_and_scan),
    cmocka_unit_test(find_speed_pendulum_quintic_scan),
};

TS_TEST_MAIN(tests)
