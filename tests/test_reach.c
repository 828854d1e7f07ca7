// Tests of the reach (reach.h) against closed forms worked by hand here and brute force:
// - the planar 2R arm data/planar2r_point.yaml (l1 = 1.0, l2 = 0.8): with full ranges the arm
//   straight, l1 + l2 = 1.8 m, attaining the upper bound; with the elbow in [0.5, 2] (it cannot
//   straighten) the law of cosines at the range end nearest straight,
//   sqrt(l1^2 + l2^2 + 2 l1 l2 cos 0.5);
// - the UR5e (data/ur5e.yaml): the base axis is vertical through the origin, so r = hypot(x, y)
//   of the flange; the search against a 25^4 grid over q2..q5 (q6 turns the flange about its own
//   centre) and fine Nelder-Mead polishes (NLopt, not the library's BOBYQA); at UR's zero pose
//   r = sqrt((a2 + a3)^2 + (d4 + d6)^2) = 0.8497 m, UR's published 850 mm;
// - the PUMA 560 (data/puma560.yaml, tool point the wrist centre): the arm moves in a vertical
//   plane d3 from the base axis, the wrist centre at in-plane radius at most a2 + sqrt(a3^2 +
//   d4^2), so reach = sqrt((a2 + sqrt(a3^2 + d4^2))^2 + d3^2); and against a grid over q2, q3;
// - prismatic joints: one without a range is the SPEC's error; with a range, the end; a prismatic
//   first joint measures from its line of motion;
// - determinism and reuse of one workspace across a model edit (as the optimiser will);
// - the CLI.
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"
#include "test_load.h"
#include "test_shell.h"
#include "test_readme.h"
#include "torquesize/torquesize.h"

static const double PI = 3.14159265358979323846;

static void assert_close(double got, double want, double tol) {
  if (!(fabs(got - want) <= tol)) fail_msg("got %.17g want %.17g (tol %g)", got, want, tol);
}

static ts_reach_result reach_of(const ts_model* m) {
  ts_reach_ws* w = NULL;
  ts_reach_result r;
  char err[256];
  assert_int_equal(ts_reach_ws_create(&w, m, NULL), TS_OK);
  ts_status st = ts_reach(m, w, &r, err, sizeof err);
  if (st != TS_OK) fail_msg("%s", err);
  // the reported pose gives the reported reach
  assert_close(ts_reach_distance(m, w, r.q), r.reach, 1e-15);
  ts_reach_ws_destroy(w);
  return r;
}

//------------------------------------------------------------------------------------------------
// Brute force, for arms whose first axis is the base z axis: r = hypot(x, y)
//------------------------------------------------------------------------------------------------

typedef struct brute {
  const ts_model* m;
  ts_dyn_ws* w;
  double q[TS_MAX_DOF];
  int nv, var[TS_MAX_DOF];
} brute;

static double r_vertical(brute* b) {
  double p[3];
  ts_dyn_link_pose(b->m, b->w, NULL, p, b->m->n, b->q);
  return hypot(p[0], p[1]);
}

static double nm_objective(unsigned nx, const double* x, double* grad, void* ctx) {
  (void)grad;
  brute* b = ctx;
  for (unsigned k = 0; k < nx; k++) b->q[b->var[k]] = x[k];
  return r_vertical(b);
}

// a fine Nelder-Mead polish over the brute's variables in [-pi, pi] from x (nv), in place
static double polish(brute* b, double* x) {
  nlopt_opt opt = nlopt_create(NLOPT_LN_NELDERMEAD, (unsigned)b->nv);
  double lo[TS_MAX_DOF], hi[TS_MAX_DOF], f = 0;
  for (int k = 0; k < b->nv; k++) lo[k] = -PI, hi[k] = PI;
  nlopt_set_lower_bounds(opt, lo);
  nlopt_set_upper_bounds(opt, hi);
  nlopt_set_max_objective(opt, nm_objective, b);
  nlopt_set_xtol_abs1(opt, 1e-13);
  nlopt_set_maxeval(opt, 40000);
  nlopt_set_initial_step1(opt, 0.05);
  assert_true(nlopt_optimize(opt, x, &f) > 0);
  nlopt_destroy(opt);
  return f;
}

// the best of a grid of N points per variable over [-pi, pi]^nv (ends included); its point in x
static double grid_best(brute* b, int N, double* x) {
  double best = -1;
  long total = 1;
  for (int k = 0; k < b->nv; k++) total *= N;
  for (long c = 0; c < total; c++) {
    long r = c;
    for (int k = 0; k < b->nv; k++, r /= N)
      b->q[b->var[k]] = -PI + 2 * PI * (double)(r % N) / (N - 1);
    double f = r_vertical(b);
    if (f > best) {
      best = f;
      for (int k = 0; k < b->nv; k++) x[k] = b->q[b->var[k]];
    }
  }
  return best;
}

// the search's reach against the grid and polishes, for a model with a vertical base axis
static void against_brute(const ts_model* m, const int* vars, int nv, int N) {
  ts_reach_result r = reach_of(m);
  brute b = {.m = m, .w = ts_dyn_ws_create(m), .nv = nv};
  memcpy(b.var, vars, (size_t)nv * sizeof *vars);
  double x[TS_MAX_DOF];
  double g = grid_best(&b, N, x);
  double gp = polish(&b, x);
  // from the search's own pose: a fine polish finds nothing more
  for (int k = 0; k < nv; k++) x[k] = r.q[vars[k]];
  for (int k = 0; k < m->n; k++) b.q[k] = r.q[k];
  double rp = polish(&b, x);
  print_message("reach %.12f grid %.12f grid+polish %.12f own+polish %.12f (%s)\n", r.reach, g, gp,
                rp, ts_reach_method_name(r.method));
  assert_true(r.reach >= g);
  assert_close(r.reach, gp, 1e-6);
  assert_true(r.reach >= gp - 1e-9);
  assert_close(r.reach, rp, 1e-9);
  ts_dyn_ws_destroy(b.w);
}

//------------------------------------------------------------------------------------------------
// Cases
//------------------------------------------------------------------------------------------------

static void planar2r_full(void** state) {
  (void)state;
  ts_model* m = load_file("data/planar2r_point.yaml");
  ts_reach_result r = reach_of(m);
  assert_close(r.reach, 1.0 + 0.8, 1e-12);
  assert_int_equal(r.method, TS_REACH_CLOSED_FORM);
  assert_int_equal(r.vars, 1);
  assert_close(r.q[0], 0.0, 0.0);   // the first joint is held at 0
  assert_close(r.q[1], 0.0, 1e-6);  // straight (r^2 is flat there: q to sqrt of rounding)
  assert_close(r.bound, 1.8, 1e-12);
  assert_true(r.proven);
  ts_model_destroy(m);
}

static void planar2r_elbow_range(void** state) {
  (void)state;
  ts_model* m = load_file("data/planar2r_point.yaml");
  double want = sqrt(1.0 + 0.64 + 2 * 1.0 * 0.8 * cos(0.5));  // 1.7310... m
  // the elbow cannot straighten: the range end nearest straight, on either side
  const double ranges[3][2] = {{0.5, 2.0}, {-2.0, -0.5}, {0.5, 6.5}};
  const double at[3] = {0.5, -0.5, 0.5};
  for (int k = 0; k < 3; k++) {
    m->joints[1].range[0] = ranges[k][0], m->joints[1].range[1] = ranges[k][1];
    ts_reach_result r = reach_of(m);
    if (k < 2) {
      assert_close(r.reach, want, 1e-12);
      assert_close(r.q[1], at[k], 1e-12);
    } else {
      // [0.5, 6.5] holds 2 pi: straight again
      assert_close(r.reach, 1.8, 1e-12);
      assert_close(r.q[1], 2 * PI, 1e-6);
    }
    assert_int_equal(r.method, TS_REACH_CLOSED_FORM);
    assert_int_equal(r.proven, k == 2);
  }
  // a shoulder range changes nothing: the first joint turns the arm about its own axis
  m->joints[0].range[0] = 1.0, m->joints[0].range[1] = 1.5;
  m->joints[1].range[0] = 0.5, m->joints[1].range[1] = 2.0;
  ts_reach_result r = reach_of(m);
  assert_close(r.reach, want, 1e-12);
  assert_close(r.q[0], 1.25, 0.0);  // held at the middle of a range that excludes 0
  ts_model_destroy(m);
}

static void ur5e_against_grid(void** state) {
  (void)state;
  ts_model* m = load_file("data/ur5e.yaml");
  ts_reach_ws* w = NULL;
  assert_int_equal(ts_reach_ws_create(&w, m, NULL), TS_OK);
  // UR's zero pose (arm straight out, flange sideways): sqrt((a2 + a3)^2 + (d4 + d6)^2), the
  // published 850 mm
  double q0[6] = {0};
  double a = 0.425 + 0.3922, d = 0.1333 + 0.0996;
  assert_close(ts_reach_distance(m, w, q0), sqrt(a * a + d * d), 1e-12);
  assert_close(ts_reach_distance(m, w, q0), 0.850, 0.5e-3);
  ts_reach_ws_destroy(w);
  ts_reach_result r = reach_of(m);
  assert_int_equal(r.method, TS_REACH_GLOBAL);
  assert_int_equal(r.vars, 4);  // q2..q5; q6 turns the flange about its centre
  assert_false(r.proven);
  // the wrist links (d5, d6) turned outwards add 119 mm to UR's figure
  assert_close(r.reach, 0.968927, 1e-6);
  const int vars[4] = {1, 2, 3, 4};
  against_brute(m, vars, 4, 25);
  ts_model_destroy(m);
}

static void puma560_closed_form_and_grid(void** state) {
  (void)state;
  ts_model* m = load_file("data/puma560.yaml");
  double a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318;
  double x = a2 + sqrt(a3 * a3 + d4 * d4);
  ts_reach_result r = reach_of(m);
  assert_close(r.reach, sqrt(x * x + d3 * d3), 1e-9);  // 0.877009 m
  assert_int_equal(r.method, TS_REACH_GRID);
  assert_int_equal(r.vars, 2);  // the wrist centre does not move with q4..q6
  const int vars[2] = {1, 2};
  against_brute(m, vars, 2, 361);
  ts_model_destroy(m);
}

// a revolute base about z, then a slide along x 0.3 m out (tool at the slide's frame)
static const char* slide =
    "name: slide\n"
    "joints:\n"
    "  - name: base\n"
    "    type: revolute\n"
    "    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}\n"
    "    axis: [0, 0, 1]\n"
    "    link: {mass: 1.0, com: [0, 0, 0], inertia: [0.01, 0.01, 0.01, 0, 0, 0]}\n"
    "  - name: x\n"
    "    type: prismatic\n"
    "    origin: {xyz: [0.3, 0, 0.5], rpy: [0, 0, 0]}\n"
    "    axis: [1, 0, 0]\n"
    "    link: {mass: 1.0, com: [0, 0, 0], inertia: [0.01, 0.01, 0.01, 0, 0, 0]}\n";

static void prismatic_needs_range(void** state) {
  (void)state;
  ts_model* m = load_text(slide);
  ts_reach_ws* w = NULL;
  ts_reach_result r;
  char err[256];
  assert_int_equal(ts_reach_ws_create(&w, m, NULL), TS_OK);
  assert_int_equal(ts_reach(m, w, &r, err, sizeof err), TS_ERR_INPUT);
  assert_non_null(strstr(err, "joint 'x' is prismatic and has no range"));
  // with a range: |0.3 + q| largest at an end
  m->joints[1].range[0] = -0.5, m->joints[1].range[1] = 0.4;
  assert_int_equal(ts_reach(m, w, &r, err, sizeof err), TS_OK);
  assert_close(r.reach, 0.7, 1e-12);
  assert_close(r.q[1], 0.4, 0.0);
  assert_true(isnan(r.bound));
  m->joints[1].range[0] = -0.9, m->joints[1].range[1] = 0.1;
  assert_int_equal(ts_reach(m, w, &r, err, sizeof err), TS_OK);
  assert_close(r.reach, 0.6, 1e-12);
  assert_close(r.q[1], -0.9, 0.0);
  ts_reach_ws_destroy(w);
  ts_model_destroy(m);
}

// a slide along x first (no range: it does not change the distance from its line), then a
// revolute joint about z 0.2 m off the line, the tool 0.5 m out: r = |0.2 + 0.5 sin q2|
static const char* slide_first =
    "name: slide-first\n"
    "joints:\n"
    "  - name: x\n"
    "    type: prismatic\n"
    "    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}\n"
    "    axis: [1, 0, 0]\n"
    "    link: {mass: 1.0, com: [0, 0, 0], inertia: [0.01, 0.01, 0.01, 0, 0, 0]}\n"
    "  - name: turn\n"
    "    type: revolute\n"
    "    origin: {xyz: [0, 0.2, 0], rpy: [0, 0, 0]}\n"
    "    axis: [0, 0, 1]\n"
    "    link: {mass: 1.0, com: [0, 0, 0], inertia: [0.01, 0.01, 0.01, 0, 0, 0]}\n"
    "tool: {xyz: [0.5, 0, 0], rpy: [0, 0, 0]}\n";

static void prismatic_first_joint(void** state) {
  (void)state;
  ts_model* m = load_text(slide_first);
  ts_reach_result r = reach_of(m);
  assert_close(r.reach, 0.7, 1e-12);
  assert_close(r.q[1], PI / 2, 1e-6);
  assert_int_equal(r.method, TS_REACH_CLOSED_FORM);
  assert_close(r.bound, 0.7, 1e-12);  // 0.2 to the turn's axis, 0.5 out
  assert_true(r.proven);
  ts_model_destroy(m);
}

static void deterministic_and_reused(void** state) {
  (void)state;
  ts_model* m = load_file("data/ur5e.yaml");
  ts_reach_ws* w = NULL;
  ts_reach_result r1, r2;
  assert_int_equal(ts_reach_ws_create(&w, m, NULL), TS_OK);
  assert_int_equal(ts_reach(m, w, &r1, NULL, 0), TS_OK);
  assert_int_equal(ts_reach(m, w, &r2, NULL, 0), TS_OK);
  assert_memory_equal(&r1, &r2, sizeof r1);
  ts_reach_ws_destroy(w);
  ts_model_destroy(m);
  // one workspace across a design change, as an optimiser calls it
  m = load_file("data/planar2r_point.yaml");
  assert_int_equal(ts_reach_ws_create(&w, m, NULL), TS_OK);
  char err[256];
  for (int k = 0; k < 3; k++) {
    m->joints[1].a = 0.5 + 0.25 * k;
    assert_int_equal(ts_model_update(m, err, sizeof err), TS_OK);
    assert_int_equal(ts_reach(m, w, &r1, err, sizeof err), TS_OK);
    assert_close(r1.reach, 1.5 + 0.25 * k, 1e-12);
  }
  ts_model* other = load_file("data/ur5e.yaml");
  assert_int_equal(ts_reach(other, w, &r1, err, sizeof err), TS_ERR_USAGE);  // another n
  ts_model_destroy(other);
  ts_reach_ws_destroy(w);
  ts_model_destroy(m);
}

static void cli_reach(void** state) {
  (void)state;
  const char* S = TS_SOURCE_DIR;
  assert_int_equal(run("%s reach %s/data/planar2r_point.yaml", TS_CLI, S), 0);
  const char* out = slurp("stdout.txt");
  assert_contains(out, "reach 1.8 m");
  assert_contains(out, "method closed-form (1 joint searched");
  assert_contains(out, "attained, the reach is the maximum");
  assert_int_equal(run("%s reach %s/data/ur5e.yaml", TS_CLI, S), 0);
  assert_contains(slurp("stdout.txt"), "reach 0.96892");
  assert_contains(slurp("stdout.txt"), "method global (4 joints searched");
  write_file("slide.yaml", slide);
  assert_int_equal(run("%s reach slide.yaml", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "joint 'x' is prismatic and has no range");
  assert_int_equal(run("%s reach", TS_CLI), 2);
  assert_int_equal(run("%s reach --help", TS_CLI), 0);
  assert_contains(slurp("stdout.txt"), "usage: torquesize reach MODEL");
}

// the README's example prints what it shows
static void readme_example(void** state) {
  (void)state;
  assert_int_equal(run("%s reach %s/data/ur5e.yaml", TS_CLI, TS_SOURCE_DIR), 0);
  assert_prints_readme_block(slurp("stdout.txt"), readme_block("torquesize reach data/ur5e.yaml"),
                             10);
}

int main(int argc, char** argv) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(planar2r_full),
      cmocka_unit_test(planar2r_elbow_range),
      cmocka_unit_test(ur5e_against_grid),
      cmocka_unit_test(puma560_closed_form_and_grid),
      cmocka_unit_test(prismatic_needs_range),
      cmocka_unit_test(prismatic_first_joint),
      cmocka_unit_test(deterministic_and_reused),
      cmocka_unit_test_setup_teardown(cli_reach, setup, teardown),
      cmocka_unit_test_setup_teardown(readme_example, setup, teardown),
  };
  if (argc > 1) cmocka_set_test_filter(argv[1]);
  return cmocka_run_group_tests(tests, NULL, NULL);
}
