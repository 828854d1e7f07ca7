// Tests of the fastest-speed search with the dwells kept (ts_find_speed_rule,
// ts_traj_copy_keep_dwells) against closed forms of a pure-inertia joint, and of check
// --find-speed on a bundled cycle.
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"
#include "test_readme.h"
#include "test_shell.h"
#include "torquesize/torquesize.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

// one revolute joint, its link a point mass m at l, no gravity: tau = I qdd, I = m l^2
static const double MASS = 1.5, LEN = 0.8;
static const double INERTIA = 1.5 * 0.8 * 0.8;

static ts_model* flywheel(void) {
  ts_model* m = ts_model_create(1);
  m->gravity[0] = 0, m->gravity[1] = 0, m->gravity[2] = 0;
  ts_joint* j = &m->joints[0];
  strcpy(j->name, "wheel");
  j->a = LEN, j->theta = -M_PI / 2;
  j->link.mass = MASS;
  j->act.peak = NAN, j->act.continuous = NAN, j->act.max_speed = NAN;
  assert_int_equal(ts_model_update(m, NULL, 0), TS_OK);
  return m;
}

// the synthetic cycle: a quintic move 0 -> H in TM s, a rest of TD s at H, a quintic move back,
// N intervals per move and 1 ms steps in the dwell. Returns the sample indices where the dwell
// starts (the first move's last sample) and ends (the move back's first).
static const double H = 1.0, TM = 1.0, TD = 0.5;
static const size_t N = 1000, ND = 500;

static void quintic(double s, double* q, double* qd, double* qdd) {
  // q = H (10 s^3 - 15 s^4 + 6 s^5), s = t / TM
  *q = H * s * s * s * (10 - 15 * s + 6 * s * s);
  *qd = H / TM * 30 * s * s * (1 - s) * (1 - s);
  *qdd = H / (TM * TM) * 60 * s * (1 - s) * (1 - 2 * s);
}

static ts_traj* move_dwell_back(size_t* dwell_a, size_t* dwell_b) {
  size_t ns = 2 * N + ND + 1;
  ts_traj* tr = ts_traj_create(1, ns);
  size_t k = 0;
  for (size_t i = 0; i <= N; i++, k++) {
    tr->t[k] = TM * (double)i / (double)N;
    quintic((double)i / (double)N, &tr->q[k], &tr->qd[k], &tr->qdd[k]);
  }
  *dwell_a = k - 1;
  for (size_t i = 1; i <= ND; i++, k++) {
    tr->t[k] = TM + TD * (double)i / (double)ND;
    tr->q[k] = H, tr->qd[k] = 0, tr->qdd[k] = 0;
  }
  *dwell_b = k - 1;
  for (size_t i = 1; i <= N; i++, k++) {
    double q, qd, qdd;
    quintic((double)i / (double)N, &q, &qd, &qdd);
    tr->t[k] = TM + TD + TM * (double)i / (double)N;
    tr->q[k] = H - q, tr->qd[k] = -qd, tr->qdd[k] = -qdd;
  }
  assert_int_equal(k, ns);
  return tr;
}

static void assert_close(double got, double want, double rel) {
  if (!(fabs(got - want) <= rel * fmax(fabs(want), 1e-300))) {
    fail_msg("got %.17g want %.17g", got, want);
  }
}

// S found by a search that ends with the bracket within 1e-4 relative, the largest passing
// factor below the exact one: want (1 - 1e-4) <= S <= want (rounding aside)
static void assert_found(double S, double want) {
  if (!(S <= want * (1 + 1e-12) && S >= want * (1 - 1e-4))) {
    fail_msg("found %.17g, the closed form %.17g", S, want);
  }
}

// the retimed cycle: the dwell keeps its samples' span, each move lasts TM / S, qd and qdd scale
static void keep_dwells_retimes_the_moves_only(void** state) {
  (void)state;
  size_t a, b;
  ts_traj* tr = move_dwell_back(&a, &b);
  ts_traj* c = ts_traj_create(1, tr->ns);
  assert_close(ts_traj_dwell_time(tr), TD, 1e-12);
  const double S = 1.37;
  ts_traj_copy_keep_dwells(c, tr, S);
  assert_close(c->t[0], 0.0, 0.0);
  assert_close(c->t[a] - c->t[0], TM / S, 1e-12);
  assert_close(c->t[b] - c->t[a], TD, 1e-12);
  assert_close(c->t[tr->ns - 1] - c->t[b], TM / S, 1e-12);
  assert_close(ts_traj_dwell_time(c), TD, 1e-12);
  for (size_t k = 1; k < tr->ns; k++) assert_true(c->t[k] > c->t[k - 1]);
  // a moving sample: t' = t / S in the first move, qd S, qdd S^2; q as it was
  size_t k = N / 3;
  assert_close(c->t[k], tr->t[k] / S, 1e-15);
  assert_close(c->qd[k], tr->qd[k] * S, 1e-15);
  assert_close(c->qdd[k], tr->qdd[k] * S * S, 1e-15);
  assert_close(c->q[k], tr->q[k], 0);
  // in the move back, t' = TM / S + TD + (t - TM - TD) / S
  k = b + N / 4;
  assert_close(c->t[k], TM / S + TD + (tr->t[k] - TM - TD) / S, 1e-12);
  // scaling every sample shrinks the dwell too
  ts_traj_copy_scaled(c, tr, S);
  assert_close(c->t[b] - c->t[a], TD / S, 1e-12);
  // a rest is every joint within TS_REST_TOL of the largest |qd| and |qdd| (15/8 H/TM and
  // 10 / sqrt(3) H/TM^2 here, to the sampling): noise 1e-3 of the tolerance still rests, 10
  // times the tolerance moves
  double vmax = 0;
  for (size_t i = 0; i < tr->ns; i++) vmax = fmax(vmax, fabs(tr->qd[i]));
  assert_close(vmax, 15.0 / 8.0 * H / TM, 1e-6);
  tr->qd[a + ND / 2] = 1e-3 * TS_REST_TOL * vmax;
  assert_close(ts_traj_dwell_time(tr), TD, 1e-12);
  tr->qd[a + ND / 2] = 10 * TS_REST_TOL * vmax;  // one sample moves: its two intervals do not rest
  assert_close(ts_traj_dwell_time(tr), TD - 2 * TD / (double)ND, 1e-12);
  ts_traj_destroy(c);
  ts_traj_destroy(tr);
}

// a peak limit: tau = I qdd S^2 peaks at I qdd_max S^2, so S* = sqrt(P / (I qdd_max)) under
// either rule; the cycle is 2 TM / S + TD keeping the dwell, (2 TM + TD) / S scaling it
static void peak_binds_alike_cycle_differs(void** state) {
  (void)state;
  ts_model* m = flywheel();
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  size_t a, b;
  ts_traj* tr = move_dwell_back(&a, &b);
  double qdd_max = 0;
  for (size_t k = 0; k < tr->ns; k++) qdd_max = fmax(qdd_max, fabs(tr->qdd[k]));
  // the quintic's largest acceleration, 10 / sqrt(3) H / TM^2 = 5.7735, to the sampling
  assert_close(qdd_max, 10.0 / sqrt(3.0) * H / (TM * TM), 1e-5);
  const double P = 10.0;
  m->joints[0].act.peak = P;
  double want = sqrt(P / (INERTIA * qdd_max));  // 1.3427
  double Sk, Sa, ck, ca;
  int jk, ja;
  ts_limit lk, la;
  assert_int_equal(ts_find_speed_rule(m, w, TS_METHOD_LE, tr, NULL, 0.0, TS_SPEED_KEEP_DWELLS, &Sk,
                                      &jk, &lk, &ck),
                   TS_OK);
  assert_int_equal(
      ts_find_speed_rule(m, w, TS_METHOD_LE, tr, NULL, 0.0, TS_SPEED_SCALE_ALL, &Sa, &ja, &la, &ca),
      TS_OK);
  assert_found(Sk, want);
  assert_found(Sa, want);
  assert_int_equal(lk, TS_LIMIT_PEAK);
  assert_int_equal(la, TS_LIMIT_PEAK);
  assert_close(Sk, Sa, 1e-12);  // the same peaks at the same factor: the same search
  assert_close(ck, 2 * TM / Sk + TD, 1e-12);
  assert_close(ca, (2 * TM + TD) / Sa, 1e-12);
  assert_close(ck - ca, TD * (1 - 1 / Sk), 1e-10);  // 1.9895 s against 1.8619 s
  // ts_find_speed is the old rule, bit for bit
  double S0;
  int j0;
  ts_limit l0;
  assert_int_equal(ts_find_speed(m, w, TS_METHOD_LE, tr, NULL, 0.0, &S0, &j0, &l0), TS_OK);
  assert_true(S0 == Sa);
  // the factor found passes with the dwell kept, and 1e-4 faster fails
  ts_traj* c = ts_traj_create(1, tr->ns);
  ts_joint_metrics jm;
  ts_joint_check jc;
  ts_traj_copy_keep_dwells(c, tr, Sk);
  assert_int_equal(ts_metrics_traj(m, w, TS_METHOD_LE, c, &jm, NULL), TS_OK);
  assert_int_equal(ts_check_limits(m, NULL, 0.0, &jm, &jc), 1);
  assert_close(jm.peak, INERTIA * qdd_max * Sk * Sk, 1e-12);
  ts_traj_copy_keep_dwells(c, tr, Sk * (1 + 1.01e-4));
  assert_int_equal(ts_metrics_traj(m, w, TS_METHOD_LE, c, &jm, NULL), TS_OK);
  assert_int_equal(ts_check_limits(m, NULL, 0.0, &jm, &jc), 0);
  ts_traj_destroy(c);
  ts_traj_destroy(tr);
  ts_dyn_ws_destroy(w);
  ts_model_destroy(m);
}

// an RMS limit: with A = integral qdd^2 dt over both moves at S = 1 (trapezoid; the quintic's
// 120 H^2 / (7 TM^3) each) and the dwell at tau = 0,
//   keeping the dwell: RMS^2 = I^2 A S^3 / (2 TM / S + TD) = I^2 A S^4 / (2 TM + S TD)
//   scaling it:        RMS^2 = I^2 A S^3 / ((2 TM + TD) / S) = I^2 A S^4 / (2 TM + TD).
// With the limit C chosen so that (1 - margin) C binds at S = 1.7 keeping the dwell,
//   (0.9 C)^2 = I^2 A 1.7^4 / (2 TM + 1.7 TD),
// scaling it binds at S = 1.7 ((2 TM + 1.7 TD) / (2 TM + TD))^(-1/4) = 1.6451: the rest kept in
// the average lets the motion run faster
static void rms_binds_higher_with_the_dwell_kept(void** state) {
  (void)state;
  ts_model* m = flywheel();
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  size_t a, b;
  ts_traj* tr = move_dwell_back(&a, &b);
  double A = 0;
  for (size_t k = 1; k < tr->ns; k++) {
    A += 0.5 * (tr->qdd[k - 1] * tr->qdd[k - 1] + tr->qdd[k] * tr->qdd[k]) *
         (tr->t[k] - tr->t[k - 1]);
  }
  assert_close(A, 2 * 120.0 / 7.0 * H * H / (TM * TM * TM), 1e-5);
  const double Tm = 2 * TM, margin = 0.1, Sk_want = 1.7;
  double C = INERTIA * sqrt(A * pow(Sk_want, 4) / (Tm + Sk_want * TD)) / (1 - margin);
  double Sa_want =
      pow((1 - margin) * (1 - margin) * C * C * (Tm + TD) / (INERTIA * INERTIA * A), 0.25);
  assert_close(Sa_want, Sk_want * pow((Tm + Sk_want * TD) / (Tm + TD), -0.25), 1e-14);
  m->joints[0].act.continuous = C;
  double Sk, Sa, ck;
  int j;
  ts_limit l;
  assert_int_equal(ts_find_speed_rule(m, w, TS_METHOD_LE, tr, NULL, margin, TS_SPEED_KEEP_DWELLS,
                                      &Sk, &j, &l, &ck),
                   TS_OK);
  assert_int_equal(l, TS_LIMIT_CONTINUOUS);
  assert_found(Sk, Sk_want);
  assert_close(ck, Tm / Sk + TD, 1e-12);  // 1.6765 s
  assert_int_equal(ts_find_speed_rule(m, w, TS_METHOD_RNE, tr, NULL, margin, TS_SPEED_SCALE_ALL,
                                      &Sa, &j, &l, NULL),
                   TS_OK);
  assert_int_equal(l, TS_LIMIT_CONTINUOUS);
  assert_found(Sa, Sa_want);
  assert_true(Sk > Sa * 1.03);
  // the RMS there, against the closed form
  ts_traj* c = ts_traj_create(1, tr->ns);
  ts_joint_metrics jm;
  ts_traj_copy_keep_dwells(c, tr, Sk);
  assert_int_equal(ts_metrics_traj(m, w, TS_METHOD_LE, c, &jm, NULL), TS_OK);
  assert_close(jm.rms, INERTIA * sqrt(A * pow(Sk, 4) / (Tm + Sk * TD)), 1e-12);
  ts_traj_destroy(c);
  ts_traj_destroy(tr);
  ts_dyn_ws_destroy(w);
  ts_model_destroy(m);
}

// no dwell (a rest at the ends only, single samples): both rules are the same search
static void no_dwell_same_as_scaling(void** state) {
  (void)state;
  ts_model* m = flywheel();
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  ts_traj* tr = ts_traj_create(1, N + 1);
  for (size_t i = 0; i <= N; i++) {
    tr->t[i] = TM * (double)i / (double)N;
    quintic((double)i / (double)N, &tr->q[i], &tr->qd[i], &tr->qdd[i]);
  }
  assert_true(ts_traj_dwell_time(tr) == 0);
  m->joints[0].act.continuous = 2.0;
  double Sk, Sa, ck, ca;
  int j;
  ts_limit l;
  assert_int_equal(
      ts_find_speed_rule(m, w, TS_METHOD_LE, tr, NULL, 0.0, TS_SPEED_KEEP_DWELLS, &Sk, &j, &l, &ck),
      TS_OK);
  assert_int_equal(
      ts_find_speed_rule(m, w, TS_METHOD_LE, tr, NULL, 0.0, TS_SPEED_SCALE_ALL, &Sa, &j, &l, &ca),
      TS_OK);
  assert_close(Sk, Sa, 1e-12);
  assert_close(ck, TM / Sk, 1e-12);
  assert_close(ca, ck, 1e-12);
  // an unknown rule is a usage error
  assert_int_equal(
      ts_find_speed_rule(m, w, TS_METHOD_LE, tr, NULL, 0.0, TS_SPEED_RULE_COUNT, &Sk, &j, &l, NULL),
      TS_ERR_USAGE);
  assert_string_equal(ts_speed_rule_name(TS_SPEED_KEEP_DWELLS), "keep_dwells");
  assert_string_equal(ts_speed_rule_name(TS_SPEED_SCALE_ALL), "scale_all");
  ts_traj_destroy(tr);
  ts_dyn_ws_destroy(w);
  ts_model_destroy(m);
}

// a number after key in a JSON text
static double json_num(const char* js, const char* key) {
  char k[128];
  snprintf(k, sizeof k, "\"%s\": ", key);
  const char* at = strstr(js, k);
  if (!at) fail_msg("no %s in the JSON", key);
  return strtod(at + strlen(k), NULL);
}

// the bundled UR5e cycle (0.6 s of dwells in 5.4 s) with its drive trains, which exceeds (exit
// 1) the shoulder motor's continuous torque: the README's example; keeping the dwells allows a
// faster motion than scaling them; the cycle times are T_move / S + T_dwell and T / S; the old
// rule's factor pasted back as --speed passes and 0.1 % faster fails
static void cli_find_speed_keeps_dwells(void** state) {
  (void)state;
  const char* U =
      "%s check %s/data/ur5e.urdf %s/trajectories/ur5e_pick_place.csv --actuators "
      "%s/data/ur5e_drives.yaml --margin 0.1 %s";
  const char* S_ = TS_SOURCE_DIR;
  assert_int_equal(run(U, TS_CLI, S_, S_, S_, "--find-speed --json k.json"), 1);
  assert_prints_readme_block(slurp("stdout.txt"),
                             readme_block("trajectories/ur5e_pick_place.csv --actuators "
                                          "data/ur5e_drives.yaml --margin 0.1 --find-speed\n"),
                             2);
  const char* js = slurp("k.json");
  assert_contains(js, "\"speed_rule\": \"keep_dwells\"");
  assert_contains(js, "\"binding\": \"shoulder_lift_joint.motor.continuous_torque\"");
  double Sk = json_num(js, "max_speed_factor"), ck = json_num(js, "max_speed_cycle_time");
  assert_close(json_num(js, "dwell_time"), 0.6, 1e-9);
  assert_close(json_num(js, "search_cycle_time"), 5.4, 1e-12);
  assert_close(ck, (5.4 - 0.6) / Sk + 0.6, 1e-9);
  assert_int_equal(run(U, TS_CLI, S_, S_, S_, "--find-speed-scale-dwells --json a.json"), 1);
  assert_prints_readme_block(slurp("stdout.txt"),
                             readme_block("--margin 0.1 --find-speed-scale-dwells\n"), 1);
  js = slurp("a.json");
  assert_contains(js, "\"speed_rule\": \"scale_all\"");
  double Sa = json_num(js, "max_speed_factor"), ca = json_num(js, "max_speed_cycle_time");
  assert_close(ca, 5.4 / Sa, 1e-9);
  assert_true(Sk > Sa * 1.01);  // 0.91003 against 0.89202
  assert_true(ck < ca);         // 5.8745 s against 6.0536 s
  char extra[64];
  snprintf(extra, sizeof extra, "--speed %.17g", Sa);
  assert_int_equal(run(U, TS_CLI, S_, S_, S_, extra), 0);
  snprintf(extra, sizeof extra, "--speed %.17g", Sa * 1.001);
  assert_int_equal(run(U, TS_CLI, S_, S_, S_, extra), 1);
  // check at --speed 2 searches the trajectory as given: the same factor
  assert_int_equal(run(U, TS_CLI, S_, S_, S_, "--speed 2 --find-speed --json k2.json"), 1);
  assert_true(json_num(slurp("k2.json"), "max_speed_factor") == Sk);
}

// report finds the same factor by the same rule as check, at --speed 2 relative to the
// trajectory as given too
static void cli_report_find_speed(void** state) {
  (void)state;
  const char* S_ = TS_SOURCE_DIR;
  const char* U =
      "%s %s %s/data/puma560.yaml %s/trajectories/puma560_pick_place.csv --margin 0.1 %s";
  assert_int_equal(run(U, TS_CLI, "check", S_, S_, "--find-speed --json c.json"), 0);
  double Sc = json_num(slurp("c.json"), "max_speed_factor");
  assert_int_equal(run(U, TS_CLI, "report", S_, S_, "--speed 2 -o rep"), 1);
  const char* js = slurp("rep/report.json");
  assert_contains(js, "\"speed_rule\": \"keep_dwells\"");
  assert_close(json_num(js, "max_speed_factor"), Sc, 2e-4);
  assert_close(json_num(js, "max_speed_cycle_time"), (3.25 - 0.3) / Sc + 0.3, 2e-4);
  assert_contains(slurp("rep/report.html"), "the dwells (0.3 s) kept");
  assert_int_equal(run(U, TS_CLI, "report", S_, S_, "--find-speed-scale-dwells -o rep2"), 0);
  assert_contains(slurp("rep2/report.json"), "\"speed_rule\": \"scale_all\"");
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(keep_dwells_retimes_the_moves_only),
    cmocka_unit_test(peak_binds_alike_cycle_differs),
    cmocka_unit_test(rms_binds_higher_with_the_dwell_kept),
    cmocka_unit_test(no_dwell_same_as_scaling),
    cmocka_unit_test_setup_teardown(cli_find_speed_keeps_dwells, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_report_find_speed, setup, teardown),
};

TS_TEST_MAIN(tests)
