// Tests of the natural frequencies (modes.h) against closed forms written out here: the seed's
// pendulum w_n = sqrt(g / l) hanging and g cos(q) / l tilted, the spring-mass sqrt(k / m), a
// link on a gear of known stiffness sqrt((k_gear + k_spring) / I), two masses on springs in
// series (the quadratic of det(K - w^2 M) = 0); and identities on the UR5e: K v = w^2 M v,
// V' M V = I, and the gravity stiffness equal to the Hessian of the potential energy.
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"
#include "test_load.h"
#include "test_close.h"
#include "test_shell.h"
#include "torquesize/torquesize.h"

static ts_model* load_file_with(const char* rel, const char* overlay) {
  char path[512], over[512];
  snprintf(path, sizeof path, "%s/%s", TS_SOURCE_DIR, rel);
  ts_load_options o = {0};
  if (overlay) {
    snprintf(over, sizeof over, "%s/%s", TS_SOURCE_DIR, overlay);
    o.actuators = over;
  }
  ts_model* m = NULL;
  char err[512];
  if (ts_model_load_with(&m, path, &o, err, sizeof err) != TS_OK) fail_msg("%s", err);
  return m;
}

// the eigenvalues w^2 of m at q
static void modes_at(const ts_model* m, const double* q, double* w2, double* shapes) {
  int n = m->n;
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  double* work = malloc(4 * (size_t)n * n * sizeof *work);
  assert_int_equal(ts_modes(m, w, w2, shapes, work, q), TS_OK);
  free(work);
  ts_dyn_ws_destroy(w);
}

static void pendulum_hanging_and_tilted(void** state) {
  (void)state;
  ts_model* m = load_file_with("data/pendulum.yaml", NULL);  // 1.5 kg at l = 0.8 m, g = 9.81
  double w2, g = 9.81, l = 0.8;
  double q = 0;  // hanging at rest
  modes_at(m, &q, &w2, NULL);
  assert_close(w2, g / l, 1e-9);
  assert_close(sqrt(w2), 3.5017852589786256, 1e-9);
  // tilted by q: K = m g l cos q, M = m l^2
  q = 0.7;
  modes_at(m, &q, &w2, NULL);
  assert_close(w2, g * cos(q) / l, 1e-9);
  // beyond the horizontal gravity tips it over: w^2 < 0
  q = 2.5;
  modes_at(m, &q, &w2, NULL);
  assert_close(w2, g * cos(q) / l, 1e-9);
  assert_true(w2 < 0);
  ts_model_destroy(m);
}

static void spring_mass(void** state) {
  (void)state;
  ts_model* m = load_file_with("data/spring_mass.yaml", NULL);  // m = 2 kg, k = 50 N/m
  double q = 0.1, w2;
  modes_at(m, &q, &w2, NULL);
  assert_close(w2, 50.0 / 2.0, 1e-12);
  ts_model_destroy(m);
}

// a 2 kg point at 0.5 m on a gear of stiffness 5.7e4 N m/rad and a 300 N m/rad spring, no
// gravity: I = 0.5 kg m^2, w^2 = (5.7e4 + 300) / 0.5; the rotor does not take part
static void gear_stiffness(void** state) {
  (void)state;
  ts_model* m = load_text(
      "gravity: [0, 0, 0]\n"
      "joints:\n"
      "  - name: j\n"
      "    type: revolute\n"
      "    dh: {a: 0.5}\n"
      "    link: {mass: 2, com: [0, 0, 0], inertia: [0, 0, 0, 0, 0, 0]}\n"
      "    spring: {stiffness: 300, rest: 0}\n"
      "    gear: {type: strain_wave, ratio: 100, stiffness: 5.7e4, input_inertia: 1e-4}\n");
  assert_close(m->joints[0].act.rotor_inertia, 1e-4, 0);  // N^2 J = 1 kg m^2 of rotor, unseen
  double q = 0.3, w2;
  modes_at(m, &q, &w2, NULL);
  assert_close(w2, (5.7e4 + 300) / 0.5, 1e-12);
  ts_model_destroy(m);
}

// two carts on springs in series along x: M = [[m1 + m2, m2], [m2, m2]], K = diag(k1, k2), so
// m1 m2 w^4 - (k1 m2 + k2 (m1 + m2)) w^2 + k1 k2 = 0
static void two_carts_in_series(void** state) {
  (void)state;
  ts_model* m = load_text(
      "gravity: [0, 0, -9.81]\n"
      "joints:\n"
      "  - name: a\n"
      "    type: prismatic\n"
      "    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}\n"
      "    axis: [1, 0, 0]\n"
      "    link: {mass: 3, com: [0, 0, 0], inertia: [0, 0, 0, 0, 0, 0]}\n"
      "    spring: {stiffness: 200, rest: 0}\n"
      "  - name: b\n"
      "    type: prismatic\n"
      "    origin: {xyz: [0.4, 0, 0], rpy: [0, 0, 0]}\n"
      "    axis: [1, 0, 0]\n"
      "    link: {mass: 1.5, com: [0, 0, 0], inertia: [0, 0, 0, 0, 0, 0]}\n"
      "    spring: {stiffness: 80, rest: 0}\n");
  double m1 = 3, m2 = 1.5, k1 = 200, k2 = 80;
  double A = m1 * m2, B = -(k1 * m2 + k2 * (m1 + m2)), C = k1 * k2;
  double d = sqrt(B * B - 4 * A * C);
  double lo = (-B - d) / (2 * A), hi = (-B + d) / (2 * A);
  double q[2] = {0.05, -0.02}, w2[2], v[4];
  modes_at(m, q, w2, v);
  assert_close(w2[0], lo, 1e-12);
  assert_close(w2[1], hi, 1e-12);
  // the first shape by hand: (k2 - w^2 m2) v_b = w^2 m2 v_a
  assert_close(v[1] / v[0], lo * m2 / (k2 - lo * m2), 1e-9);
  ts_model_destroy(m);
}

// the UR5e with its drive trains at random poses: the eigen-solution solves K v = w^2 M v with
// V' M V = I, and the gravity part of K is the Hessian of the potential energy (a second route:
// the energy, not the equation of motion)
static void ur5e_identities(void** state) {
  (void)state;
  ts_model* m = load_file_with("data/ur5e.yaml", "data/ur5e_drives.yaml");
  int n = m->n;
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  double K[36], M[36], V[36], w2[6], work[4 * 36], q[6];
  srand(7);
  for (int trial = 0; trial < 5; trial++) {
    for (int i = 0; i < n; i++) q[i] = 3.0 * (2.0 * rand() / RAND_MAX - 1.0);
    assert_int_equal(ts_modes(m, w, w2, V, work, q), TS_OK);
    ts_modes_stiffness(m, w, K, q);
    ts_dyn_mass_matrix(m, w, M, q);
    double scale = fabs(w2[n - 1]);
    for (int k = 0; k < n; k++) {
      if (k) assert_true(w2[k] >= w2[k - 1]);
      const double* v = &V[k * n];
      for (int i = 0; i < n; i++) {
        double r = 0, mv = 0;
        for (int j = 0; j < n; j++) r += K[i * n + j] * v[j], mv += M[i * n + j] * v[j];
        r -= w2[k] * mv;
        if (fabs(r) > 1e-9 * scale) fail_msg("mode %d joint %d: residual %g", k, i, r);
      }
      for (int l = 0; l < n; l++) {
        double vmv = 0;
        for (int i = 0; i < n; i++) {
          for (int j = 0; j < n; j++) vmv += V[l * n + i] * M[i * n + j] * v[j];
        }
        assert_close(vmv, l == k ? 1.0 : 0.0, 1e-9);
      }
    }
    // K minus the gear stiffnesses against the Hessian of P by central second differences
    double h = 1e-4, qq[6];
    for (int a = 0; a < n; a++) {
      for (int b = 0; b < n; b++) {
        double P[4], kin;
        for (int s = 0; s < 4; s++) {
          memcpy(qq, q, sizeof qq);
          qq[a] += (s & 1) ? -h : h;
          qq[b] += (s & 2) ? -h : h;
          ts_dyn_energy(m, w, &kin, &P[s], qq, (double[6]){0});
        }
        double hess = (P[0] - P[1] - P[2] + P[3]) / (4 * h * h);
        double gear = a == b ? m->joints[a].train.gear.stiffness : 0.0;
        double g = K[a * n + b] - gear;
        if (fabs(g - hess) > 1e-5 * 100) fail_msg("K[%d][%d] = %g, Hessian %g", a, b, g, hess);
      }
    }
  }
  ts_dyn_ws_destroy(w);
  ts_model_destroy(m);
}

static void cli_modes(void** state) {
  (void)state;
  const char* S = TS_SOURCE_DIR;
  // the README's examples: the pendulum hanging, w_n = sqrt(9.81 / 0.8) = 3.502 rad/s
  assert_int_equal(run("%s modes %s/data/pendulum.yaml --at 0", TS_CLI, S), 0);
  assert_contains(slurp("stdout.txt"), "   1      0.5573       3.502  pivot          100%\n");
  assert_int_equal(run("%s modes %s/data/pendulum.yaml --at 3.14159", TS_CLI, S), 0);
  assert_contains(slurp("stdout.txt"), "unstable (gravity tips it)");
  // the two carts: f = sqrt(w^2) / 2 pi of the quadratic's roots, 0.8811 and 1.714 Hz, and the
  // shapes (k2 - w^2 m2) v_b = w^2 m2 v_a by hand: v_a / v_b = 0.7403 and -0.5403
  write_file(
      "carts.yaml",
      "gravity: [0, 0, -9.81]\n"
      "joints:\n"
      "  - {name: a, type: prismatic, origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]},\n"
      "     axis: [1, 0, 0], link: {mass: 3, com: [0, 0, 0], inertia: [0, 0, 0, 0, 0, 0]},\n"
      "     spring: {stiffness: 200, rest: 0}}\n"
      "  - {name: b, type: prismatic, origin: {xyz: [0.4, 0, 0], rpy: [0, 0, 0]},\n"
      "     axis: [1, 0, 0], link: {mass: 1.5, com: [0, 0, 0], inertia: [0, 0, 0, 0, 0, 0]},\n"
      "     spring: {stiffness: 80, rest: 0}}\n");
  assert_int_equal(run("%s modes carts.yaml --at 0,0", TS_CLI), 0);
  assert_contains(slurp("stdout.txt"), "   1      0.8811       5.536  a");
  assert_contains(slurp("stdout.txt"), "   2       1.714       10.77  b");
  assert_contains(slurp("stdout.txt"),
                  "\na               0.740   -0.540\nb               1.000    1.000\n");
  // over a trajectory: the lowest frequency is that of --at at the pose it names (an identity:
  // the same numbers by the one-pose route), and --min-frequency gates on it
  char ud[1024];
  snprintf(ud, sizeof ud, "%s modes %s/data/ur5e.yaml --actuators %s/data/ur5e_drives.yaml", TS_CLI,
           S, S);
  assert_int_equal(run("%s %s/trajectories/ur5e_pick_place.csv", ud, S), 0);
  const char* out = slurp("stdout.txt");
  assert_contains(out, "(2701 poses)");  // the CSV's samples
  double f1 = 0, t1 = -1;
  const char* row = strstr(out, "\n   1 ");
  assert_non_null(row);
  assert_int_equal(sscanf(row, " 1 %lf %lf", &f1, &t1), 2);
  assert_true(f1 > 1 && f1 < 1000);
  // the trajectory's pose at t1 (printed to 4 digits: the nearest sample)
  assert_int_equal(
      run("grep -v '^#' %s/trajectories/ur5e_pick_place.csv | awk -F, 'NR > 1 { d = $1 - "
          "%.17g; if (d < 0) d = -d; if (best == \"\" || d < best) { best = d; "
          "q = $2\",\"$3\",\"$4\",\"$5\",\"$6\",\"$7 } } END { printf \"%%s\", q }'",
          S, t1),
      0);
  char pose[512];
  snprintf(pose, sizeof pose, "%s", slurp("stdout.txt"));
  assert_int_equal(run("%s --at %s", ud, pose), 0);
  double fa = 0;
  row = strstr(slurp("stdout.txt"), "\n   1 ");
  assert_non_null(row);
  assert_int_equal(sscanf(row, " 1 %lf", &fa), 1);
  assert_close(fa, f1, 1e-12);
  assert_int_equal(
      run("%s %s/trajectories/ur5e_pick_place.csv --min-frequency %.6g", ud, S, 0.99 * f1), 0);
  assert_contains(slurp("stdout.txt"), "Hz >= the required");
  assert_int_equal(
      run("%s %s/trajectories/ur5e_pick_place.csv --min-frequency %.6g", ud, S, 1.01 * f1), 1);
  assert_contains(slurp("stdout.txt"), "Hz < the required");
  // without gear stiffness the base turns freely: 0 Hz fails any requirement
  assert_int_equal(run("%s modes %s/data/ur5e.yaml --at 0,-1.57,1.2,0,1.57,0 "
                       "--min-frequency 1",
                       TS_CLI, S),
                   1);
  assert_contains(slurp("stdout.txt"), "free (no stiffness at this pose)");
  // bad input: exit 2, a message, nothing on standard output
  const char* bad[] = {"--at 0,",
                       "--at ,0",
                       "--at 0,,1",
                       "--at x",
                       "--at 1e999",
                       "--at 0,1",
                       "--at 0 --min-frequency -3",
                       "--at 0 extra"};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    int rc = run("%s modes %s/data/pendulum.yaml %s", TS_CLI, S, bad[i]);
    if (rc != 2) fail_msg("'%s': exit %d", bad[i], rc);
    assert_contains(slurp("stderr.txt"), "error: ");
    if (i == 5) assert_contains(slurp("stderr.txt"), "--at '0,1': pendulum has 1 joint\n");
    assert_string_equal(slurp("stdout.txt"), "");
  }
  // a link without mass: the joint is named
  write_file("zero.yaml",
             "joints:\n  - {name: j, type: revolute, dh: {a: 0.5},\n"
             "     link: {mass: 0, com: [0, 0, 0], inertia: [0, 0, 0, 0, 0, 0]}}\n");
  assert_int_equal(run("%s modes zero.yaml --at 0", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"),
                  "zero.yaml: the inertia matrix at this pose is singular (joint 'j' moves no "
                  "inertia)");
  assert_string_equal(slurp("stdout.txt"), "");
  assert_int_equal(run("%s modes %s/data/pendulum.yaml --at 0 --speed 2", TS_CLI, S), 2);
  assert_contains(slurp("stderr.txt"), "with --at there is none");
  // over the swing the pendulum passes the horizontal: its lowest is free
  assert_int_equal(
      run("%s modes %s/data/pendulum.yaml %s/trajectories/pendulum_swing.csv", TS_CLI, S, S), 0);
  assert_contains(slurp("stdout.txt"), "0.5573  lowest: free (no stiffness at that pose)\n");
  assert_int_equal(run("%s modes %s/data/pendulum.yaml", TS_CLI, S), 2);
  assert_contains(slurp("stderr.txt"), "modes needs MODEL and TRAJ, or MODEL and --at POSE");
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(pendulum_hanging_and_tilted),
    cmocka_unit_test(spring_mass),
    cmocka_unit_test(gear_stiffness),
    cmocka_unit_test(two_carts_in_series),
    cmocka_unit_test(ur5e_identities),
    cmocka_unit_test_setup_teardown(cli_modes, setup, teardown),
};

TS_TEST_MAIN(tests)
