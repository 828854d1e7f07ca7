// Tests of the design optimiser and of model paths against answers derived independently of the
// optimiser: closed forms of the point-mass pendulum (tau = m L^2 qdd + m g L sin q with
// m = rho L), a fine 1-D scan of that closed form, and a brute-force grid over the same bounds.
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "test_main.h"
#include "torquesize/optimize.h"
#include "torquesize/path.h"
#include "torquesize/sizing.h"
#include "torquesize/torquesize.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const double G = 9.81;
static const double RHO = 2.0;    // kg/m
static const double PEAK = 25.0;  // N m

static void assert_close(double got, double want, double rel) {
  if (!(fabs(got - want) <= rel * fmax(fabs(want), 1e-300))) {
    fail_msg("got %.17g want %.17g (rel %.3g)", got, want, fabs(got - want) / fabs(want));
  }
}

static ts_model* load_model(const char* text) {
  ts_model* m = NULL;
  char err[1024] = "";
  ts_status st = ts_model_load_string(&m, text, strlen(text), "model.yaml", err, sizeof err);
  if (st != TS_OK) fail_msg("model: %s", err);
  return m;
}

static ts_design* load_design(const ts_model* m, const char* text) {
  ts_design* d = NULL;
  char err[1024] = "";
  ts_status st = ts_design_load_string(&d, text, strlen(text), "design.yaml", m, err, sizeof err);
  if (st != TS_OK) fail_msg("design: %s", err);
  return d;
}

// the one-link pendulum: a point mass rho L at the end of a link of length L, q = 0 hanging down
// (theta = -pi/2), gravity -y; peak limit `peak`
static ts_model* pendulum(double peak) {
  char text[1024];
  snprintf(text, sizeof text,
           "name: pendulum\n"
           "gravity: [0, -9.81, 0]\n"
           "joints:\n"
           "  - name: pivot\n"
           "    type: revolute\n"
           "    dh: {a: 1.0, alpha: 0, d: 0, theta: -1.5707963267948966}\n"
           "    link: {shape: point, density: %.17g}\n"
           "    actuator: {peak: %.17g}\n",
           RHO, peak);
  return load_model(text);
}

// holding the pendulum horizontal (q = 90 deg) for a second
static ts_traj* static_hold(void) {
  ts_traj* tr = ts_traj_create(1, 2);
  tr->t[0] = 0, tr->t[1] = 1;
  tr->q[0] = tr->q[1] = M_PI / 2;
  return tr;
}

// quintic rest-to-rest s(u) = 10u^3 - 15u^4 + 6u^5 of every joint from 0 to A[j] in T seconds
static ts_traj* quintic(int ndof, const double* A, double T, size_t ns) {
  ts_traj* tr = ts_traj_create(ndof, ns);
  for (size_t k = 0; k < ns; k++) {
    double t = T * (double)k / (double)(ns - 1), u = t / T;
    tr->t[k] = t;
    for (int j = 0; j < ndof; j++) {
      size_t i = k * (size_t)ndof + (size_t)j;
      tr->q[i] = A[j] * u * u * u * (10 + u * (-15 + 6 * u));
      tr->qd[i] = A[j] * u * u * (30 + u * (-60 + 30 * u)) / T;
      tr->qdd[i] = A[j] * u * (60 + u * (-180 + 120 * u)) / (T * T);
    }
  }
  return tr;
}

static ts_opt_result run_opt(ts_opt** o, const ts_model* m, const ts_traj* tr, const ts_design* d) {
  char err[1024] = "";
  ts_status st = ts_opt_create(o, m, tr, d, NULL, err, sizeof err);
  if (st != TS_OK) fail_msg("ts_opt_create: %s", err);
  ts_opt_result r;
  assert_int_equal(ts_opt_run(*o, &r), TS_OK);
  return r;
}

//------------------------------------------------------------------------------------------------
// Known answers
//------------------------------------------------------------------------------------------------

// static hold: tau = (rho L) g L, so the largest L under the peak is sqrt((1 - margin) P / (rho g))
static void pendulum_max_reach_static(void** state) {
  (void)state;
  static const char* algs[] = {"cobyla", "slsqp", "mma", "isres"};
  static const double margins[] = {0.0, 0.1};
  ts_model* m = pendulum(PEAK);
  ts_traj* tr = static_hold();
  for (int a = 0; a < 4; a++) {
    for (int k = 0; k < 2; k++) {
      char text[512];
      snprintf(text, sizeof text,
               "variables:\n  - {path: pivot.length, min: 0.1, max: 3.0}\n"
               "objective: max_reach\nconstraints: {margin: %g}\nalgorithm: %s\n"
               "max_evaluations: 3000\n",
               margins[k], algs[a]);
      ts_design* d = load_design(m, text);
      ts_opt* o = NULL;
      ts_opt_result r = run_opt(&o, m, tr, d);
      double want = sqrt((1 - margins[k]) * PEAK / (RHO * G));
      assert_true(r.feasible);
      assert_close(r.x[0], want, 1e-4);
      assert_close(r.objective, want, 1e-4);
      assert_close(r.model->joints[0].dv.link.mass, RHO * want, 1e-4);
      // the peak constraint is the binding one
      assert_int_equal(r.ncon, 1);
      assert_string_equal(r.con[0].name, "pivot.peak");
      assert_true(r.con[0].holds && r.con[0].binding);
      ts_opt_destroy(o);
      ts_design_destroy(d);
    }
  }
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

// the longest pendulum whose lowest natural frequency over a swing from 0 to 0.3 rad stays at
// f0 or above: at the swing's end w^2 = g cos(0.3) / L is lowest, so L = g cos(0.3) / (2 pi f0)^2
// (the peak limit far away)
static void pendulum_frequency_min(void** state) {
  (void)state;
  static const char* algs[] = {"cobyla", "slsqp"};
  ts_model* m = pendulum(1e6);
  double A = 0.3, f0 = 0.6;
  ts_traj* tr = quintic(1, &A, 2.0, 201);
  for (int a = 0; a < 2; a++) {
    char text[512];
    snprintf(text, sizeof text,
             "variables:\n  - {path: pivot.length, min: 0.2, max: 3.0}\n"
             "objective: max_reach\nconstraints: {frequency_min: %g}\nalgorithm: %s\n"
             "max_evaluations: 3000\n",
             f0, algs[a]);
    ts_design* d = load_design(m, text);
    ts_opt* o = NULL;
    ts_opt_result r = run_opt(&o, m, tr, d);
    double want = G * cos(A) / ((2 * M_PI * f0) * (2 * M_PI * f0));  // 0.6594 m
    assert_true(r.feasible);
    assert_close(r.x[0], want, 1e-4);
    assert_int_equal(r.ncon, 2);
    assert_string_equal(r.con[1].name, "frequency_min");
    assert_true(r.con[1].lower && r.con[1].holds && r.con[1].binding);
    assert_close(r.con[1].value, f0, 1e-4);
    ts_opt_destroy(o);
    ts_design_destroy(d);
  }
  // a negative or missing bound is refused
  ts_design* d = NULL;
  char err[512];
  const char* bad =
      "variables:\n  - {path: pivot.length, min: 0.2, max: 3.0}\n"
      "constraints: {frequency_min: -1}\n";
  assert_int_equal(ts_design_load_string(&d, bad, strlen(bad), "design.yaml", m, err, sizeof err),
                   TS_ERR_INPUT);
  if (!strstr(err, "design.yaml:3:30: error: constraints.frequency_min must be positive")) {
    fail_msg("%s", err);
  }
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

// peak |tau| over the quintic swing by the closed form tau = rho L^3 qdd + rho g L^2 sin q
static double swing_peak(const ts_traj* tr, double L) {
  double p = 0;
  for (size_t k = 0; k < tr->ns; k++) {
    double tau = RHO * L * L * L * tr->qdd[k] + RHO * G * L * L * sin(tr->q[k]);
    p = fmax(p, fabs(tau));
  }
  return p;
}

// a quintic swing: the optimiser's largest feasible L against a fine scan of the closed form
static void pendulum_swing_vs_scan(void** state) {
  (void)state;
  const double P = 40.0, A = M_PI / 2, T = 0.6;
  ts_model* m = pendulum(P);
  ts_traj* tr = quintic(1, &A, T, 601);
  // scan L in [0.1, 3] by 1e-4 for the largest L that holds, then bisect the crossing
  double best = NAN;
  for (int i = 0; i <= 29000; i++) {
    double L = 0.1 + 1e-4 * i;
    if (swing_peak(tr, L) <= P) best = L;
  }
  assert_false(isnan(best));
  double lo = best, hi = best + 1e-4;
  for (int it = 0; it < 60; it++) {
    double mid = 0.5 * (lo + hi);
    if (swing_peak(tr, mid) <= P) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  static const char* algs[] = {"cobyla", "slsqp"};
  for (int a = 0; a < 2; a++) {
    char text[512];
    snprintf(text, sizeof text,
             "variables:\n  - {path: pivot.length, min: 0.1, max: 3.0}\n"
             "objective: max_reach\nalgorithm: %s\nstarts: 2\n",
             algs[a]);
    ts_design* d = load_design(m, text);
    ts_opt* o = NULL;
    ts_opt_result r = run_opt(&o, m, tr, d);
    assert_true(r.feasible);
    assert_close(r.x[0], lo, 1e-4);
    assert_true(r.x[0] <= hi);
    ts_opt_destroy(o);
    ts_design_destroy(d);
  }
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

static const char* k_planar2r =
    "name: planar2r\n"
    "gravity: [0, -9.81, 0]\n"
    "joints:\n"
    "  - name: shoulder\n"
    "    type: revolute\n"
    "    dh: {a: 1.0, alpha: 0, d: 0, theta: 0}\n"
    "    link: {shape: point, mass: 2.0}\n"
    "    actuator: {peak: 80, continuous: 50, max_speed: 3.0}\n"
    "  - name: elbow\n"
    "    type: revolute\n"
    "    dh: {a: 0.8, alpha: 0, d: 0, theta: 0}\n"
    "    link: {shape: point, mass: 1.5}\n"
    "    actuator: {peak: 20, continuous: 12, max_speed: 3.5}\n";

static const char* k_planar2r_design =
    "variables:\n"
    "  - {path: shoulder.length, min: 0.6, max: 1.4}\n"
    "  - {path: elbow.length, min: 0.4, max: 1.2}\n"
    "  - {path: shoulder.mass, min: 1.0, max: 3.0}\n"
    "  - {path: payload.mass, min: 0.0, max: 5.0}\n"
    "objective: max_payload\n"
    "constraints: {margin: 0.1, reach_min: 1.8}\n"
    "algorithm: %s\n"
    "starts: 4\n"
    "max_evaluations: 3000\n";

static ts_traj* planar_motion(void) {
  static const double A[2] = {1.2, -0.8};
  return quintic(2, A, 2.0, 101);
}

// does every limit of model m hold with the margin, by an evaluation of its own?
static int passes(const ts_model* m, const ts_traj* tr, double margin) {
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  ts_joint_metrics jm[2];
  ts_joint_check jc[2];
  assert_int_equal(ts_metrics_traj(m, w, TS_METHOD_RNE, tr, jm, NULL), TS_OK);
  ts_dyn_ws_destroy(w);
  return ts_check_limits(m, NULL, margin, jm, jc);
}

// 4 variables against a brute-force grid over the same bounds: at least as good as its best
static void planar2r_vs_grid(void** state) {
  (void)state;
  ts_model* m = load_model(k_planar2r);
  ts_traj* tr = planar_motion();
  char text[1024];
  snprintf(text, sizeof text, k_planar2r_design, "cobyla");
  ts_design* d = load_design(m, text);
  ts_opt* o = NULL;
  char err[256];
  assert_int_equal(ts_opt_create(&o, m, tr, d, NULL, err, sizeof err), TS_OK);
  int ncon = ts_opt_num_constraints(o);
  assert_int_equal(ncon, 7);  // 2 joints x (peak, continuous, max_speed), reach_min
  ts_opt_constraint con[8];
  double grid_best = -1, x[4];
  for (int i = 0; i < 7; i++) {
    for (int j = 0; j < 7; j++) {
      for (int k = 0; k < 5; k++) {
        for (int l = 0; l < 21; l++) {
          x[0] = 0.6 + 0.8 * i / 6.0, x[1] = 0.4 + 0.8 * j / 6.0;
          x[2] = 1.0 + 2.0 * k / 4.0, x[3] = 5.0 * l / 20.0;
          double f;
          assert_int_equal(ts_opt_evaluate(o, x, &f, con, NULL, 0), TS_OK);
          int ok = 1;
          for (int c = 0; c < ncon; c++) ok &= con[c].holds;
          if (ok && f > grid_best) grid_best = f;
        }
      }
    }
  }
  assert_true(grid_best > 0);
  ts_opt_result r;
  assert_int_equal(ts_opt_run(o, &r), TS_OK);
  assert_true(r.feasible);
  assert_true(r.objective >= grid_best * (1 - 1e-9));
  assert_true(passes(r.model, tr, 0.1));
  assert_true(r.x[0] + r.x[1] >= 1.8 * (1 - 1e-12));
  ts_opt_destroy(o);
  ts_design_destroy(d);

  // the gradient-based and the global method find the same optimum
  double cobyla = r.objective;
  static const char* algs[] = {"slsqp", "isres"};
  for (int a = 0; a < 2; a++) {
    snprintf(text, sizeof text, k_planar2r_design, algs[a]);
    d = load_design(m, text);
    d->max_evaluations = 1500;
    ts_opt_result r2 = run_opt(&o, m, tr, d);
    assert_true(r2.feasible);
    assert_true(r2.objective >= grid_best * (1 - 1e-9));
    assert_close(r2.objective, cobyla, 1e-4);
    ts_opt_destroy(o);
    ts_design_destroy(d);
  }
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

// min_peak_utilization through the epigraph (slsqp) and directly (cobyla): same answer
static void planar2r_min_utilization(void** state) {
  (void)state;
  ts_model* m = load_model(k_planar2r);
  ts_traj* tr = planar_motion();
  double obj[2];
  static const char* algs[] = {"cobyla", "slsqp"};
  for (int a = 0; a < 2; a++) {
    char text[512];
    snprintf(text, sizeof text,
             "variables:\n"
             "  - {path: shoulder.length, min: 0.6, max: 1.4}\n"
             "  - {path: elbow.length, min: 0.4, max: 1.2}\n"
             "objective: min_peak_utilization\n"
             "constraints: {reach_min: 1.7}\n"
             "algorithm: %s\nstarts: 3\n",
             algs[a]);
    ts_design* d = load_design(m, text);
    ts_opt* o = NULL;
    ts_opt_result r = run_opt(&o, m, tr, d);
    assert_true(r.feasible);
    assert_true(r.objective < r.start_objective);
    obj[a] = r.objective;
    ts_opt_destroy(o);
    ts_design_destroy(d);
  }
  assert_close(obj[1], obj[0], 1e-3);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

// no design holds: the least violating one (the shortest link) and its excess
static void pendulum_infeasible(void** state) {
  (void)state;
  ts_model* m = pendulum(PEAK);
  ts_traj* tr = static_hold();
  ts_design* d = load_design(m,
                             "variables:\n  - {path: pivot.length, min: 1.5, max: 3.0}\n"
                             "objective: max_reach\n");
  ts_opt* o = NULL;
  ts_opt_result r = run_opt(&o, m, tr, d);
  assert_false(r.feasible);
  assert_close(r.x[0], 1.5, 1e-9);
  assert_int_equal(r.ncon, 1);
  assert_false(r.con[0].holds);
  assert_close(r.con[0].excess, RHO * G * 1.5 * 1.5 - PEAK, 1e-9);
  assert_close(r.max_violation, (RHO * G * 1.5 * 1.5 - PEAK) / PEAK, 1e-9);
  ts_opt_destroy(o);
  ts_design_destroy(d);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

//------------------------------------------------------------------------------------------------
// Gradients
//------------------------------------------------------------------------------------------------

// the finite-difference gradient against d(rho g L^2)/dL = 2 rho g L, and against a central
// difference of its own with a 100 times larger step on the 2-link arm
static void gradient_check(void** state) {
  (void)state;
  ts_model* m = pendulum(PEAK);
  ts_traj* tr = static_hold();
  ts_design* d = load_design(m,
                             "variables:\n  - {path: pivot.length, min: 0.1, max: 3.0}\n"
                             "objective: max_reach\nalgorithm: slsqp\n");
  ts_opt* o = NULL;
  char err[256];
  assert_int_equal(ts_opt_create(&o, m, tr, d, NULL, err, sizeof err), TS_OK);
  static const double Ls[] = {0.3, 1.0, 1.7, 2.9};
  for (int i = 0; i < 4; i++) {
    double dobj, dg;
    assert_int_equal(ts_opt_gradient(o, &Ls[i], &dobj, &dg), TS_OK);
    assert_close(dobj, 1.0, 1e-8);
    // g = (rho g L^2 - P) / P
    assert_close(dg, 2 * RHO * G * Ls[i] / PEAK, 1e-7);
  }
  ts_opt_destroy(o);
  ts_design_destroy(d);
  ts_traj_destroy(tr);
  ts_model_destroy(m);

  m = load_model(k_planar2r);
  tr = planar_motion();
  char text[1024];
  snprintf(text, sizeof text, k_planar2r_design, "slsqp");
  d = load_design(m, text);
  assert_int_equal(ts_opt_create(&o, m, tr, d, NULL, err, sizeof err), TS_OK);
  static const double pts[3][4] = {
      {0.9, 0.9, 2.0, 1.0}, {1.2, 0.7, 1.3, 3.0}, {0.7, 1.1, 2.6, 0.4}};
  int ncon = ts_opt_num_constraints(o);
  for (int p = 0; p < 3; p++) {
    double dobj[4], dg[8 * 4];
    assert_int_equal(ts_opt_gradient(o, pts[p], dobj, dg), TS_OK);
    for (int i = 0; i < 4; i++) {
      double h = 1e-4 * (d->var[i].max - d->var[i].min);
      double xp[4], xm[4], fp, fm;
      ts_opt_constraint cp[8], cm[8];
      memcpy(xp, pts[p], sizeof xp);
      memcpy(xm, pts[p], sizeof xm);
      xp[i] += h, xm[i] -= h;
      assert_int_equal(ts_opt_evaluate(o, xp, &fp, cp, NULL, 0), TS_OK);
      assert_int_equal(ts_opt_evaluate(o, xm, &fm, cm, NULL, 0), TS_OK);
      double want = (fp - fm) / (2 * h);
      assert_true(fabs(dobj[i] - want) <= 1e-6 * (1 + fabs(want)));
      for (int k = 0; k < ncon; k++) {
        want = (cp[k].excess / cp[k].limit - cm[k].excess / cm[k].limit) / (2 * h);
        double got = dg[k * 4 + i];
        if (!(fabs(got - want) <= 1e-4 * (1 + fabs(want)))) {
          fail_msg("point %d, d %s / d %s: %.10g, central difference %.10g", p, cp[k].name,
                   d->var[i].path.text, got, want);
        }
      }
    }
  }
  ts_opt_destroy(o);
  ts_design_destroy(d);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

//------------------------------------------------------------------------------------------------
// Determinism and the written model
//------------------------------------------------------------------------------------------------

static void same_input_same_output(void** state) {
  (void)state;
  ts_model* m = load_model(k_planar2r);
  ts_traj* tr = planar_motion();
  char text[1024];
  snprintf(text, sizeof text, k_planar2r_design, "isres");
  ts_design* d = load_design(m, text);
  d->max_evaluations = 600;
  double x[2][4];
  int evals[2];
  for (int k = 0; k < 2; k++) {
    ts_opt* o = NULL;
    ts_opt_result r = run_opt(&o, m, tr, d);
    memcpy(x[k], r.x, sizeof x[k]);
    evals[k] = r.evaluations;
    ts_opt_destroy(o);
  }
  assert_memory_equal(x[0], x[1], sizeof x[0]);
  assert_int_equal(evals[0], evals[1]);
  ts_design_destroy(d);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

// the optimised model, written as YAML and loaded back, has the same variables and metrics
static void written_model_round_trip(void** state) {
  (void)state;
  ts_model* m = load_model(k_planar2r);
  ts_traj* tr = planar_motion();
  char text[1024];
  snprintf(text, sizeof text, k_planar2r_design, "cobyla");
  ts_design* d = load_design(m, text);
  ts_opt* o = NULL;
  ts_opt_result r = run_opt(&o, m, tr, d);
  assert_true(r.feasible);
  FILE* f = tmpfile();
  assert_non_null(f);
  assert_int_equal(ts_model_write_yaml(r.model, f), TS_OK);
  long len = ftell(f);
  rewind(f);
  char* buf = malloc((size_t)len + 1);
  assert_int_equal(fread(buf, 1, (size_t)len, f), (size_t)len);
  buf[len] = 0;
  fclose(f);
  ts_model* back = load_model(buf);
  free(buf);
  for (int i = 0; i < d->nvar; i++) {
    double v;
    assert_int_equal(ts_model_get_path(back, d->var[i].path.text, &v), TS_OK);
    assert_close(v, r.x[i], 1e-14);
  }
  ts_joint_metrics a[2], b[2];
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  assert_int_equal(ts_metrics_traj(r.model, w, TS_METHOD_LE, tr, a, NULL), TS_OK);
  assert_int_equal(ts_metrics_traj(back, w, TS_METHOD_LE, tr, b, NULL), TS_OK);
  for (int i = 0; i < 2; i++) {
    assert_true(a[i].peak == b[i].peak);
    assert_true(a[i].rms == b[i].rms);
  }
  // the result's constraints are those of the written model
  assert_close(r.con[0].value, b[0].peak, 1e-15);
  assert_true(passes(back, tr, 0.1));
  ts_dyn_ws_destroy(w);
  ts_model_destroy(back);
  ts_opt_destroy(o);
  ts_design_destroy(d);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

//------------------------------------------------------------------------------------------------
// Paths
//------------------------------------------------------------------------------------------------

static const char* k_mixed =
    "name: mixed\n"
    "joints:\n"
    "  - name: a\n"
    "    type: revolute\n"
    "    dh: {a: 0.3, alpha: 0, d: 0.4, theta: 0}\n"
    "    link: {shape: rod, mass: 1.0}\n"
    "    actuator: {peak: 10}\n"
    "  - name: b\n"
    "    type: revolute\n"
    "    mdh: {a: 0.0, alpha: 0, d: 0.1, theta: 0}\n"
    "    link: {mass: 1.0, com: [0.1, 0, 0], inertia: [0, 0, 0, 0, 0, 0]}\n"
    "  - name: c\n"
    "    type: revolute\n"
    "    mdh: {a: 0.6, alpha: 0, d: 0.8, theta: 0}\n"
    "    link: {shape: rod, density: 2.0}\n"
    "  - name: d\n"
    "    type: prismatic\n"
    "    origin: {xyz: [0.3, 0, 0.4], rpy: [0, 0, 0]}\n"
    "    axis: [1, 0, 0]\n"
    "    link: {shape: point, mass: 0.5}\n"
    "tool: {xyz: [0, 0.6, 0.8]}\n";

static void paths_get_set(void** state) {
  (void)state;
  ts_model* m = load_model(k_mixed);
  char err[512];
  double v;
  // lengths of every kind of segment, from the as-given fields and as ts_model_update sees them
  static const char* len_paths[] = {"a.length", "b.length", "c.length", "d.length"};
  static const double len0[] = {0.5, 1.0, 0.5, 1.0};
  for (int i = 0; i < 4; i++) {
    assert_int_equal(ts_model_get_path(m, len_paths[i], &v), TS_OK);
    assert_close(v, len0[i], 1e-15);
    assert_close(m->joints[i].dv.length, len0[i], 1e-15);
    assert_int_equal(ts_model_set_path(m, len_paths[i], 2.0 * len0[i], err, sizeof err), TS_OK);
    assert_close(m->joints[i].dv.length, 2.0 * len0[i], 1e-15);
  }
  // dh scales its own a and d; mdh the next joint's a and d; origin the next xyz or the tool
  assert_close(m->joints[0].a, 0.6, 1e-15);
  assert_close(m->joints[0].d, 0.8, 1e-15);
  assert_close(m->joints[2].a, 1.2, 1e-15);  // b.length
  assert_close(m->joints[2].d, 1.6, 1e-15);
  assert_close(m->joints[3].xyz[0], 0.6, 1e-15);  // c.length
  assert_close(m->joints[3].xyz[2], 0.8, 1e-15);
  assert_close(m->tool_xyz[1], 1.2, 1e-15);  // d.length
  // a rod's COM follows its segment; a density's mass follows its length
  assert_close(m->joints[0].dv.link.com[2], -0.4, 1e-15);
  assert_close(m->joints[2].dv.link.mass, 2.0 * 1.0, 1e-15);
  // plain fields, model fields, indices
  assert_int_equal(ts_model_set_path(m, "a.actuator.peak", 12.5, err, sizeof err), TS_OK);
  assert_true(m->joints[0].act.peak == 12.5);
  assert_int_equal(ts_model_get_path(m, "b.actuator.peak", &v), TS_OK);
  assert_true(isnan(v));
  assert_int_equal(ts_model_set_path(m, "gravity[2]", -3.7, err, sizeof err), TS_OK);
  assert_true(m->gravity[2] == -3.7);
  assert_int_equal(ts_model_set_path(m, "b.link.com[0]", 0.25, err, sizeof err), TS_OK);
  assert_true(m->joints[1].link.com[0] == 0.25);
  assert_int_equal(ts_model_set_path(m, "payload.mass", 1.5, err, sizeof err), TS_OK);
  assert_close(m->joints[3].dv.mass, 0.5 + 1.5, 1e-15);
  assert_int_equal(ts_model_set_path(m, "b.mass", 3.0, err, sizeof err), TS_OK);
  assert_true(m->joints[1].link.mass == 3.0);
  assert_int_equal(ts_model_set_path(m, "c.link.density", 3.0, err, sizeof err), TS_OK);
  assert_int_equal(ts_model_set_path(m, "b.mdh.d", 0.2, err, sizeof err), TS_OK);
  assert_int_equal(ts_model_set_path(m, "d.origin.rpy[2]", 0.1, err, sizeof err), TS_OK);
  assert_int_equal(ts_model_set_path(m, "a.actuator.gear_ratio", 50, err, sizeof err), TS_OK);
  assert_true(m->joints[0].act.has_gear_ratio);

  // refused: unknown, wrong form, index, shape/density, out-of-range values
  static const struct {
    const char* path;
    const char* says;
  } bad[] = {
      {"z.length", "no joint 'z'"},
      {"a.lenght", "unknown path"},
      {"a.mdh.a", "given by dh, not mdh"},
      {"gravity[3]", "out of range"},
      {"gravity", "needs an index"},
      {"a.actuator.peak[0]", "takes no index"},
      {"a.link.com[0]", "shape"},
      {"c.mass", "density"},
      {"c.link.mass", "density"},
      {"a.link.density", "no density"},
      {"a.actuator.envelope[0][0]", "no envelope"},
      {"payload.weight", "unknown path"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    err[0] = 0;
    assert_int_equal(ts_model_set_path(m, bad[i].path, 1.0, err, sizeof err), TS_ERR_INPUT);
    if (!strstr(err, bad[i].says)) fail_msg("%s: '%s' lacks '%s'", bad[i].path, err, bad[i].says);
    assert_int_equal(ts_model_get_path(m, bad[i].path, &v), TS_ERR_INPUT);
  }
  // a value the model rules refuse
  assert_int_equal(ts_model_set_path(m, "a.link.mass", -1.0, err, sizeof err), TS_ERR_INPUT);
  assert_non_null(strstr(err, "mass"));
  ts_model_destroy(m);

  // a zero-length segment has no direction: PUMA-like dh a = d = 0
  m = load_model(
      "joints:\n  - {name: j1, type: revolute, dh: {a: 0, alpha: 0, d: 0, theta: 0},\n"
      "     link: {mass: 0, com: [0, 0, 0], inertia: [0, 0, 0.3, 0, 0, 0]}}\n");
  assert_int_equal(ts_model_set_path(m, "j1.length", 0.1, err, sizeof err), TS_ERR_INPUT);
  assert_non_null(strstr(err, "zero length"));
  assert_non_null(strstr(err, "j1.dh.a"));
  ts_model_destroy(m);
}

//------------------------------------------------------------------------------------------------
// Design loader errors
//------------------------------------------------------------------------------------------------

static void design_errors(void** state) {
  (void)state;
  ts_model* m = load_model(k_planar2r);
  static const struct {
    const char* text;
    const char* where;  // FILE:LINE:COL
    const char* says;
  } cases[] = {
      {"variables:\n  - {path: elbow.lenght, min: 0.3, max: 1}\n",
       "design.yaml:2:12:", "unknown path 'elbow.lenght'"},
      {"variables:\n  - {path: elbow.length, min: 0.1, max: 1e10}\n",
       "design.yaml:2:41:", "more than 6 orders of magnitude"},
      {"variables:\n  - {path: elbow.length, min: 0.3, max: 1}\nmax_evaluations: 3\n",
       "design.yaml:3:18:", "max_evaluations must be at least 4"},
      {"variables:\n  - {path: wrist.length, min: 0.3, max: 1}\n",
       "design.yaml:2:12:", "no joint 'wrist'"},
      {"variables:\n  - {path: elbow.length, min: 1.0, max: 1.0}\n",
       "design.yaml:2:31:", "min 1 must be less than max 1"},
      {"variables:\n  - {path: elbow.length, min: 2.0, max: 1.0}\n",
       "design.yaml:2:31:", "must be less than"},
      {"variables:\n  - {path: elbow.length, min: 0.3, max: 1}\nalgoritm: cobyla\n",
       "design.yaml:3:1:", "algoritm"},
      {"variables:\n  - {path: elbow.length, min: 0.3, max: 1, step: 2}\n",
       "design.yaml:2:44:", "step"},
      {"variables:\n  - {path: elbow.length, min: 0.3, max: 1}\nalgorithm: bfgs\n",
       "design.yaml:3:12:", "unknown algorithm"},
      {"variables:\n  - {path: elbow.length, min: 0.3, max: 1}\nobjective: min_cost\n",
       "design.yaml:3:12:", "unknown objective"},
      {"variables:\n  - {path: elbow.length, min: 0.3, max: 1}\nobjective: max_payload\n",
       "design.yaml:3:12:", "payload.mass"},
      {"variables:\n  - {path: elbow.mass, min: -1, max: 1}\n", "design.yaml:2:29:", "refused"},
      {"variables:\n  - {path: elbow.length, min: -1, max: 1}\n", "design.yaml:2:31:", "negative"},
      {"variables:\n  - {path: elbow.length, min: 0.3, max: 1}\n"
       "  - {path: elbow.dh.a, min: 0.3, max: 1}\n",
       "design.yaml:2:12:", "also changed by another variable"},
      {"variables:\n  - {path: elbow.mass, min: 0.3, max: 1}\n"
       "  - {path: elbow.mass, min: 0.3, max: 1}\n",
       "design.yaml:3:12:", "already variables[0]"},
      {"variables:\n  - {path: elbow.length, min: 0.3, max: 1}\nstarts: 0\n",
       "design.yaml:3:9:", "whole number"},
      {"variables:\n  - {path: elbow.length, min: 0.3, max: 1}\nconstraints: {margin: 1.5}\n",
       "design.yaml:3:23:", "margin"},
      {"variables:\n  - {path: elbow.length, min: 0.3}\n", "design.yaml:2:5:", "needs 'max'"},
      {"variables: []\n", "design.yaml:1:12:", "non-empty"},
      {"objective: max_reach\n", "design.yaml:1:1:", "needs 'variables'"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    ts_design* d = NULL;
    char err[1024] = "";
    ts_status st = ts_design_load_string(&d, cases[i].text, strlen(cases[i].text), "design.yaml", m,
                                         err, sizeof err);
    if (st != TS_ERR_INPUT || strncmp(err, cases[i].where, strlen(cases[i].where)) != 0 ||
        !strstr(err, "error: ") || !strstr(err, cases[i].says)) {
      fail_msg("case %zu: status %d, message '%s' (want '%s' ... '%s')", i, (int)st, err,
               cases[i].where, cases[i].says);
    }
    assert_null(d);
  }
  // min_peak_utilization needs a peak limit somewhere
  ts_model* bare = load_model(
      "joints:\n  - {name: j, type: revolute, dh: {a: 1, alpha: 0, d: 0, theta: 0},\n"
      "     link: {shape: point, mass: 1}}\n");
  ts_design* d = NULL;
  char err[1024] = "";
  const char* text = "variables:\n  - {path: j.length, min: 0.3, max: 1}\n";
  assert_int_equal(
      ts_design_load_string(&d, text, strlen(text), "design.yaml", bare, err, sizeof err),
      TS_ERR_INPUT);
  assert_non_null(strstr(err, "peak limit"));
  // ... which a variable can provide
  text = "variables:\n  - {path: j.actuator.peak, min: 10, max: 20}\n";
  assert_int_equal(
      ts_design_load_string(&d, text, strlen(text), "design.yaml", bare, err, sizeof err), TS_OK);
  assert_close(d->var[0].start, 15, 1e-15);
  ts_design_destroy(d);
  ts_model_destroy(bare);
  // a missing file
  assert_int_equal(ts_design_load(&d, "/nonexistent/design.yaml", m, err, sizeof err), TS_ERR_IO);
  ts_model_destroy(m);
}

// the bundled design files load against their models
static void bundled_designs_load(void** state) {
  (void)state;
  static const char* pairs[][2] = {{"planar2r_point.yaml", "planar2r_design.yaml"},
                                   {"puma560.yaml", "puma560_design.yaml"}};
  for (int i = 0; i < 2; i++) {
    char mp[512], dp[512], err[1024] = "";
    snprintf(mp, sizeof mp, "%s/data/%s", TS_SOURCE_DIR, pairs[i][0]);
    snprintf(dp, sizeof dp, "%s/data/%s", TS_SOURCE_DIR, pairs[i][1]);
    ts_model* m = NULL;
    ts_design* d = NULL;
    assert_int_equal(ts_model_load(&m, mp, err, sizeof err), TS_OK);
    if (ts_design_load(&d, dp, m, err, sizeof err) != TS_OK) fail_msg("%s", err);
    assert_true(d->nvar >= 4);
    ts_design_destroy(d);
    ts_model_destroy(m);
  }
}

//------------------------------------------------------------------------------------------------
// The command
//------------------------------------------------------------------------------------------------

#ifdef TS_CLI
static char g_dir[256];

static void put_file(const char* name, const char* text) {
  char path[512];
  snprintf(path, sizeof path, "%s/%s", g_dir, name);
  FILE* f = fopen(path, "w");
  assert_non_null(f);
  fputs(text, f);
  fclose(f);
}

static char* get_file(const char* name) {
  char path[512];
  snprintf(path, sizeof path, "%s/%s", g_dir, name);
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  static char buf[1 << 20];
  size_t got = fread(buf, 1, sizeof buf - 1, f);
  buf[got] = 0;
  fclose(f);
  return buf;
}

static int run_cli(const char* args) {
  char cmd[2048];
  snprintf(cmd, sizeof cmd, "cd '%s' && '%s' optimize %s >stdout.txt 2>stderr.txt", g_dir, TS_CLI,
           args);
  int st = system(cmd);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// another command of the CLI, in the same folder
static int run_cli_cmd(const char* command, const char* args) {
  char cmd[2048];
  snprintf(cmd, sizeof cmd, "cd '%s' && '%s' %s %s >stdout.txt 2>stderr.txt", g_dir, TS_CLI,
           command, args);
  int st = system(cmd);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static const char* k_hold_csv =
    "t,q.pivot,qd.pivot,qdd.pivot\n0,1.5707963267948966,0,0\n"
    "1,1.5707963267948966,0,0\n";

// exit 0 with a model that checks; exit 1 for an infeasible search, no model, the violation named
static void cli_optimize(void** state) {
  (void)state;
  snprintf(g_dir, sizeof g_dir, "/tmp/ts_test_optimize_XXXXXX");
  assert_non_null(mkdtemp(g_dir));
  char text[1024];
  snprintf(text, sizeof text,
           "name: pendulum\ngravity: [0, -9.81, 0]\njoints:\n  - name: pivot\n    type: revolute\n"
           "    dh: {a: 1.0, alpha: 0, d: 0, theta: -1.5707963267948966}\n"
           "    link: {shape: point, density: %.17g}\n    actuator: {peak: %.17g}\n",
           RHO, PEAK);
  put_file("model.yaml", text);
  put_file("hold.csv", k_hold_csv);
  put_file("ok.yaml",
           "variables:\n  - {path: pivot.length, min: 0.1, max: 3}\nobjective: max_reach\n");
  put_file("bad.yaml",
           "variables:\n  - {path: pivot.length, min: 1.5, max: 3}\nobjective: max_reach\n");
  put_file("typo.yaml", "variables:\n  - {path: pivot.lenght, min: 1.5, max: 3}\n");

  assert_int_equal(run_cli("model.yaml hold.csv --design ok.yaml -o out.yaml --json out.json"), 0);
  char* json = get_file("out.json");
  assert_non_null(json);
  assert_non_null(strstr(json, "\"status\": \"feasible\""));
  assert_non_null(strstr(json, "\"binding\": [\"pivot.peak\"]"));
  assert_non_null(strstr(json, "\"joints\": ["));
  assert_non_null(get_file("out.yaml"));
  ts_model* m = NULL;
  char path[512], err[1024];
  snprintf(path, sizeof path, "%s/out.yaml", g_dir);
  assert_int_equal(ts_model_load(&m, path, err, sizeof err), TS_OK);
  assert_close(m->joints[0].dv.length, sqrt(PEAK / (RHO * G)), 1e-4);
  ts_model_destroy(m);
  // the written model passes `check` on its own, and its JSON peak is the optimiser's, exactly
  assert_int_equal(run_cli_cmd("check", "out.yaml hold.csv --json chk.json"), 0);
  char* chk = get_file("chk.json");  // (get_file reuses one buffer: read the number first)
  assert_non_null(chk);
  const char* pk = strstr(chk, "\"peak\": ");
  assert_non_null(pk);
  double checked_peak = strtod(pk + 8, NULL);
  json = get_file("out.json");
  const char* po = strstr(strstr(json, "\"joints\": ["), "\"peak\": ");
  assert_non_null(po);
  assert_true(checked_peak == strtod(po + 8, NULL));

  assert_int_equal(run_cli("model.yaml hold.csv --design bad.yaml -o bad_out.yaml --json bad.json"),
                   1);
  json = get_file("bad.json");
  assert_non_null(json);
  assert_non_null(strstr(json, "\"status\": \"infeasible\""));
  assert_non_null(strstr(json, "\"violated\": [\"pivot.peak\"]"));
  assert_null(get_file("bad_out.yaml"));
  char* out = get_file("stdout.txt");
  assert_non_null(strstr(out, "INFEASIBLE"));
  assert_non_null(strstr(out, "pivot.peak"));

  assert_int_equal(run_cli("model.yaml hold.csv --design typo.yaml"), 2);
  assert_non_null(strstr(get_file("stderr.txt"), "typo.yaml:2:12: error: unknown path"));
  assert_int_equal(run_cli("model.yaml hold.csv"), 2);

  char cmd[600];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
  assert_int_equal(system(cmd), 0);
}
#endif

// min_max_utilization over a drive train's limits: a 1 kg m^2 disc on a gear of ratio N driven
// by a motor of peak torque Tm and top speed wm (no rotor inertia, efficiency 1, no gravity
// torque). The motor's torque use tau / (N Tm) falls with N and its speed use N qd / wm rises:
// the largest is least where they meet, N* = sqrt(tau wm / (Tm qd)), both then at
// sqrt(tau qd / (Tm wm)). min_peak_utilization (the joint-side peak, which N does not change)
// cannot see it.
static void min_max_utilization_gear_ratio(void** state) {
  (void)state;
  ts_model* m = load_model(
      "gravity: [0, 0, -9.81]\n"
      "joints:\n"
      "  - name: j\n"
      "    type: revolute\n"
      "    dh: {a: 0}\n"
      "    link: {mass: 0, com: [0, 0, 0], inertia: [0, 0, 1.0, 0, 0, 0]}\n"
      "    gear: {type: planetary, ratio: 50, efficiency: 1}\n"
      "    motor: {peak_torque: 0.5, max_speed: 600, rotor_inertia: 0}\n"
      "    actuator: {peak: 100}\n");
  double A[1] = {2.0};
  ts_traj* tr = quintic(1, A, 1.0, 2001);
  double tau = 0, qd = 0;
  for (size_t k = 0; k < tr->ns; k++) {
    tau = fmax(tau, fabs(tr->qdd[k]));  // I = 1
    qd = fmax(qd, fabs(tr->qd[k]));
  }
  double Tm = 0.5, wm = 600, Nstar = sqrt(tau * wm / (Tm * qd));
  ts_design* d = load_design(m,
                             "variables: [{path: j.gear.ratio, min: 5, max: 200}]\n"
                             "objective: min_max_utilization\n");
  ts_opt* o = NULL;
  ts_opt_result r = run_opt(&o, m, tr, d);
  assert_true(r.feasible);
  assert_close(r.x[0], Nstar, 1e-4);
  assert_close(r.objective, sqrt(tau * qd / (Tm * wm)), 1e-6);
  // the objective is the largest utilisation check finds
  ts_joint_metrics jm;
  ts_joint_check jc;
  ts_dyn_ws* w = ts_dyn_ws_create(r.model);
  assert_int_equal(ts_metrics_traj(r.model, w, TS_METHOD_LE, tr, &jm, NULL), TS_OK);
  ts_check_limits(r.model, NULL, 0, &jm, &jc);
  assert_close(r.objective, jc.max_util, 1e-9);
  assert_close(jc.util[TS_LIMIT_MOTOR_PEAK], jc.util[TS_LIMIT_MOTOR_SPEED], 1e-4);
  // the motor's two limits are constraints too: with margin 0.6 at N = 50 both hold, and the
  // summary names them
  int seen = 0;
  for (int k = 0; k < r.ncon; k++) {
    seen += strcmp(r.con[k].name, "j.motor.peak_torque") == 0 ||
            strcmp(r.con[k].name, "j.motor.max_speed") == 0;
  }
  assert_int_equal(seen, 2);
  ts_dyn_ws_destroy(w);
  ts_opt_destroy(o);
  ts_design_destroy(d);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

// the Pareto front of a counterweighted arm held horizontal: a payload m_p at L, a counterweight
// m_c (the link's mass, the variable) at c behind the pivot; the holding torque
// g (m_p L - m_c c) falls as the arm gets heavier, so the front is the line
// util(mass) = g (m_p L - mass c) / peak, from the lightest (m_c = 0) to the bound m_c = 0.8 m_p L
// / c
static void pareto_counterweight(void** state) {
  (void)state;
  const double mp = 2.0, L = 0.5, c = 0.25, P = 20.0, g = 9.81;
  char text[1024];
  snprintf(text, sizeof text,
           "gravity: [0, -9.81, 0]\n"
           "joints:\n"
           "  - name: j\n"
           "    type: revolute\n"
           "    dh: {a: %g}\n"
           "    link: {mass: 1, com: [%g, 0, 0], inertia: [0, 0, 0, 0, 0, 0]}\n"
           "    actuator: {peak: %g}\n"
           "payload: {mass: %g}\n",
           L, -(L + c), P, mp);
  ts_model* m = load_model(text);
  ts_traj* tr = ts_traj_create(1, 2);  // held at q = 0 (horizontal) for a second
  tr->t[1] = 1;
  double hi = 0.8 * mp * L / c;
  snprintf(text, sizeof text,
           "variables: [{path: j.mass, min: 0, max: %.17g}]\nobjective: min_mass\n"
           "max_evaluations: 400\n",
           hi);
  ts_design* d = load_design(m, text);
  ts_opt_pareto_point pts[5];
  int n = 0;
  char err[512];
  assert_int_equal(ts_opt_pareto(m, tr, NULL, 1.0, d, NULL, 5, pts, &n, err, sizeof err), TS_OK);
  assert_int_equal(n, 5);
  for (int i = 0; i < n; i++) {
    double want_mass = hi * i / 4.0;
    if (!(fabs(pts[i].mass - want_mass) <= 1e-6 * hi)) {
      fail_msg("point %d: mass %.17g, want %.17g", i, pts[i].mass, want_mass);
    }
    assert_close(pts[i].util, g * (mp * L - pts[i].mass * c) / P, 1e-9);
    assert_false(pts[i].dominated);
    assert_true(pts[i].feasible);
    if (i > 0) assert_true(pts[i].util < pts[i - 1].util);
  }
  assert_true(isinf(pts[0].mass_max) && isinf(pts[4].mass_max));
  assert_close(pts[2].mass_max, hi / 2, 1e-12);
  ts_design_destroy(d);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(pareto_counterweight),
    cmocka_unit_test(min_max_utilization_gear_ratio),
    cmocka_unit_test(pendulum_max_reach_static),
    cmocka_unit_test(pendulum_frequency_min),
    cmocka_unit_test(pendulum_swing_vs_scan),
    cmocka_unit_test(planar2r_vs_grid),
    cmocka_unit_test(planar2r_min_utilization),
    cmocka_unit_test(pendulum_infeasible),
    cmocka_unit_test(gradient_check),
    cmocka_unit_test(same_input_same_output),
    cmocka_unit_test(written_model_round_trip),
    cmocka_unit_test(paths_get_set),
    cmocka_unit_test(design_errors),
    cmocka_unit_test(bundled_designs_load),
#ifdef TS_CLI
    cmocka_unit_test(cli_optimize),
#endif
};

TS_TEST_MAIN(tests)
