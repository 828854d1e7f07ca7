// torquesize tests: Monte Carlo studies (montecarlo.h) and the inertial regressor (regressor.h).
#define _POSIX_C_SOURCE 200809L  // mkdtemp
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"
#include "test_shell.h"
#include "torquesize/montecarlo.h"
#include "torquesize/regressor.h"
#include "torquesize/torquesize.h"

#ifndef TS_SOURCE_DIR
#define TS_SOURCE_DIR "."
#endif
#ifndef TS_CLI
#define TS_CLI "torquesize"
#endif

// the standard normal CDF
static double Phi(double x) { return 0.5 * erfc(-x / sqrt(2.0)); }

static ts_model* load_model(const char* rel) {
  char p[512], err[1024];
  snprintf(p, sizeof p, "%s/%s", TS_SOURCE_DIR, rel);
  ts_model* m = NULL;
  if (ts_model_load(&m, p, err, sizeof err) != TS_OK) fail_msg("%s", err);
  return m;
}

static ts_traj* load_traj(const char* rel, const ts_model* m) {
  char p[512], err[1024];
  snprintf(p, sizeof p, "%s/%s", TS_SOURCE_DIR, rel);
  ts_traj* tr = NULL;
  if (ts_traj_load(&tr, p, m, err, sizeof err) != TS_OK) fail_msg("%s", err);
  return tr;
}

static double urand(unsigned* s, double lo, double hi) {
  *s = *s * 1103515245u + 12345u;
  return lo + (hi - lo) * (double)((*s >> 8) & 0xFFFFFF) / (double)0xFFFFFF;
}

//------------------------------------------------------------------------------------------------
// The regressor
//------------------------------------------------------------------------------------------------

// Y pi + tau_0 against recursive Newton-Euler on random states, for the model as given and for
// a copy with other masses, COMs and a payload (only pi changes): 1e-10 relative
static void regressor_vs_rne(const char* rel) {
  ts_model* m = load_model(rel);
  int n = m->n;
  size_t ns = 40;
  ts_traj* tr = ts_traj_create(n, ns);
  assert_non_null(tr);
  unsigned seed = 12345;
  for (size_t k = 0; k < ns; k++) {
    tr->t[k] = 0.01 * (double)k;
    for (int j = 0; j < n; j++) {
      tr->q[k * n + j] = urand(&seed, -3, 3);
      tr->qd[k * n + j] = urand(&seed, -2, 2);
      tr->qdd[k * n + j] = urand(&seed, -5, 5);
    }
  }
  ts_regressor* r = NULL;
  assert_int_equal(ts_reg_create(&r, m, tr), TS_OK);
  ts_model* p = ts_model_clone(m);
  char err[512], path[128];
  assert_int_equal(ts_model_set_path(p, "payload.mass", 2.5, err, sizeof err), TS_OK);
  for (int j = 0; j < n; j++) {
    snprintf(path, sizeof path, "%s.link.mass", m->joints[j].name);
    double v;
    assert_int_equal(ts_model_get_path(p, path, &v), TS_OK);
    assert_int_equal(ts_model_set_path(p, path, v * urand(&seed, 0.5, 1.5), err, sizeof err),
                     TS_OK);
    snprintf(path, sizeof path, "%s.link.com[1]", m->joints[j].name);
    if (ts_model_get_path(p, path, &v) == TS_OK) {
      (void)ts_model_set_path(p, path, v + urand(&seed, -0.05, 0.05), err, sizeof err);
    }
  }
  double* tau = malloc(ns * (size_t)n * sizeof(double));
  double pi[TS_REG_BODY * TS_MAX_DOF];
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  const ts_model* models[2] = {m, p};
  for (int c = 0; c < 2; c++) {
    ts_reg_params(pi, models[c]);
    ts_reg_torques(r, tau, pi);
    double worst = 0;
    for (size_t k = 0; k < ns; k++) {
      double ref[TS_MAX_DOF];
      ts_dyn_inverse_ext(models[c], w, TS_METHOD_RNE, ref, NULL, tr->q + k * n, tr->qd + k * n,
                         tr->qdd + k * n, NULL);
      for (int j = 0; j < n; j++) {
        double e = fabs(tau[k * n + j] - ref[j]) / fmax(1.0, fabs(ref[j]));
        worst = fmax(worst, e);
      }
    }
    if (!(worst < 1e-10)) fail_msg("%s model %d: regressor vs rne %.3g", rel, c, worst);
  }
  free(tau);
  ts_dyn_ws_destroy(w);
  ts_model_destroy(p);
  ts_reg_destroy(r);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

static void regressor_ur5e(void** state) {
  (void)state;
  regressor_vs_rne("data/ur5e.yaml");
}

static void regressor_puma560(void** state) {
  (void)state;
  regressor_vs_rne("data/puma560.yaml");
}

//------------------------------------------------------------------------------------------------
// A held pendulum: peak = g l (m_link + m_payload), linear in the payload's mass
//------------------------------------------------------------------------------------------------

// the bob held level (q = 90 deg) for a second: |tau| = 9.81 * 0.8 * (1.5 + m_p) at every sample,
// against a peak limit of 25 N m alone
static const char* held_yaml =
    "name: held\n"
    "gravity: [0.0, -9.81, 0.0]\n"
    "joints:\n"
    "  - name: pivot\n"
    "    type: revolute\n"
    "    dh: {a: 0.8, alpha: 0.0, d: 0.0, theta: \"-90 deg\"}\n"
    "    link: {mass: 1.5, com: [0, 0, 0], inertia: [0, 0, 0, 0, 0, 0]}\n"
    "    actuator: {peak: 25.0}\n";

#define HELD_GL (9.81 * 0.8)
#define HELD_MSTAR (25.0 / HELD_GL - 1.5)  // the largest payload that passes (kg)

typedef struct held {
  ts_model* m;
  ts_traj* tr;
} held;

static held held_load(void) {
  held h;
  char err[512];
  assert_int_equal(
      ts_model_load_string(&h.m, held_yaml, strlen(held_yaml), "held", err, sizeof err), TS_OK);
  h.tr = ts_traj_create(1, 3);
  for (size_t k = 0; k < 3; k++) h.tr->t[k] = 0.5 * (double)k, h.tr->q[k] = 1.5707963267948966;
  return h;
}

static void held_free(held* h) {
  ts_traj_destroy(h->tr);
  ts_model_destroy(h->m);
}

static int add_row(void* ctx, const ts_mc_row* r) {
  return ts_mc_summary_add(ctx, r) == TS_OK ? 0 : -1;
}

// run a study of the held pendulum with one variable; its statistics
static ts_mc_stats held_study(const char* vary, size_t draws, uint64_t seed, int fast) {
  held h = held_load();
  ts_mc_var v;
  char err[512];
  if (ts_mc_var_parse(&v, h.m, vary, err, sizeof err) != TS_OK) fail_msg("%s", err);
  ts_mc_settings set = ts_mc_default_settings();
  set.draws = draws;
  set.seed = seed;
  set.fast = fast;
  ts_mc* mc = NULL;
  assert_int_equal(ts_mc_create(&mc, h.m, h.tr, &v, 1, &set, err, sizeof err), TS_OK);
  assert_int_equal(ts_mc_is_fast(mc), fast);
  ts_mc_summary* sum = ts_mc_summary_create(1, 1);
  assert_int_equal(ts_mc_run(mc, add_row, sum, NULL, NULL, 0), TS_OK);
  ts_mc_stats st;
  assert_int_equal(ts_mc_summary_finish(sum, 5, &st, err, sizeof err), TS_OK);
  // every listed worst draw fails, in order of utilisation
  double prev = INFINITY;
  for (size_t k = 0; k < st.nworst; k++) {
    double u;
    ts_mc_row r = ts_mc_summary_worst(sum, k, &u, NULL);
    assert_int_equal(r.pass, 0);
    assert_true(u <= prev && u > 1.0);
    assert_true(fabs(u - HELD_GL * (1.5 + r.values[0]) / 25.0) < 1e-12);
    prev = u;
  }
  ts_mc_summary_destroy(sum);
  ts_mc_destroy(mc);
  held_free(&h);
  return st;
}

static void expect_share(const ts_mc_stats* st, double p) {
  if (!(st->ci_lo <= p && p <= st->ci_hi)) {
    fail_msg("share %.5f, interval [%.5f, %.5f] misses %.5f", st->share, st->ci_lo, st->ci_hi, p);
  }
  // the interval is about 2 * 1.96 sqrt(p (1 - p) / N) wide
  double half = 1.959963984540054 * sqrt(p * (1 - p) / (double)st->draws);
  assert_true(fabs((st->ci_hi - st->ci_lo) / 2 - half) < 0.1 * half);
}

// P(pass) = P(m <= m*) = Phi((m* - mean) / sd); the median utilisation is g l (1.5 + mean) / 25
static void held_normal(void** state) {
  (void)state;
  for (int fast = 0; fast < 2; fast++) {
    ts_mc_stats st = held_study("payload.mass=normal(1.6,0.2)", 4000, 7, fast);
    double p = Phi((HELD_MSTAR - 1.6) / 0.2);
    assert_true(fabs(p - 0.6655) < 1e-3);  // the closed form, by hand: Phi(0.4276)
    expect_share(&st, p);
    assert_int_equal(st.refused, 0);
    assert_int_equal(st.nworst, 5);
    // quantile q of the utilisation is g l (1.5 + mean + sd z_q) / 25
    const double z[TS_MC_NQ] = {-1.6448536269514722, 0, 1.6448536269514722, 2.3263478740408408};
    for (int k = 0; k < TS_MC_NQ; k++) {
      double want = HELD_GL * (1.5 + 1.6 + 0.2 * z[k]) / 25.0;
      if (!(fabs(st.quantile[0][k] - want) < 0.01)) {
        fail_msg("quantile %d: %.5f, closed form %.5f", k, st.quantile[0][k], want);
      }
    }
  }
}

// uniform(1, 2.5): P(pass) = (m* - 1) / 1.5
static void held_uniform(void** state) {
  (void)state;
  ts_mc_stats st = held_study("payload.mass=uniform(1,2.5)", 4000, 11, 1);
  double p = (HELD_MSTAR - 1.0) / 1.5;
  expect_share(&st, p);
  // the median of uniform(1, 2.5) is 1.75
  assert_true(fabs(st.quantile[0][1] - HELD_GL * (1.5 + 1.75) / 25.0) < 0.01);
}

// normal(0.3, 0.5) makes the payload negative with P = Phi(-0.6): those draws are refused and do
// not pass, so P(pass) = Phi((m* - 0.3) / 0.5) - Phi(-0.6)
static void held_negative_mass_refused(void** state) {
  (void)state;
  for (int fast = 0; fast < 2; fast++) {
    ts_mc_stats st = held_study("payload.mass=normal(0.3,0.5)", 4000, 3, fast);
    expect_share(&st, Phi((HELD_MSTAR - 0.3) / 0.5) - Phi(-0.6));
    double lo, hi;
    ts_mc_wilson(&lo, &hi, st.refused, st.draws, 1.959963984540054);
    assert_true(lo <= Phi(-0.6) && Phi(-0.6) <= hi);
  }
}

//------------------------------------------------------------------------------------------------
// Determinism and the fast path
//------------------------------------------------------------------------------------------------

// every row of a study as exact text (hex floats)
typedef struct rows_text {
  char* buf;
  size_t len, cap;
  int nv, n;
} rows_text;

static int text_row(void* ctx, const ts_mc_row* r) {
  rows_text* t = ctx;
  char line[4096];
  int l = snprintf(line, sizeof line, "%zu", r->index);
  for (int i = 0; i < t->nv; i++)
    l += snprintf(line + l, sizeof line - (size_t)l, ",%a", r->values[i]);
  for (int j = 0; j < t->n; j++)
    l += snprintf(line + l, sizeof line - (size_t)l, ",%a", r->util[j]);
  l += snprintf(line + l, sizeof line - (size_t)l, ",%d,%d\n", r->pass, r->refused);
  if (t->len + (size_t)l + 1 > t->cap) {
    t->cap = 2 * (t->len + (size_t)l + 1);
    t->buf = realloc(t->buf, t->cap);
  }
  memcpy(t->buf + t->len, line, (size_t)l + 1);
  t->len += (size_t)l;
  return 0;
}

static const char* ur5e_vary[] = {"payload.mass=normal(9,3)",
                                  "wrist_3_joint.link.com[2]=uniform(0,0.05)",
                                  "elbow_joint.link.mass=normal(2.846,0.2)"};

static ts_mc* ur5e_study(ts_model* m, ts_traj* tr, size_t draws, int threads, size_t block,
                         size_t k, size_t nshard, int fast) {
  ts_mc_var v[3];
  char err[512];
  for (int i = 0; i < 3; i++) {
    if (ts_mc_var_parse(&v[i], m, ur5e_vary[i], err, sizeof err) != TS_OK) fail_msg("%s", err);
  }
  ts_mc_settings set = ts_mc_default_settings();
  set.draws = draws;
  set.seed = 42;
  set.threads = threads;
  set.block = block;
  set.shard_k = k;
  set.shard_n = nshard;
  set.fast = fast;
  set.margin = 0.1;
  set.method = TS_METHOD_RNE;
  ts_mc* mc = NULL;
  if (ts_mc_create(&mc, m, tr, v, 3, &set, err, sizeof err) != TS_OK) fail_msg("%s", err);
  return mc;
}

static char* ur5e_text(ts_model* m, ts_traj* tr, int threads, size_t block, size_t k, size_t N,
                       int fast) {
  ts_mc* mc = ur5e_study(m, tr, 60, threads, block, k, N, fast);
  assert_int_equal(ts_mc_is_fast(mc), fast);
  rows_text t = {NULL, 0, 0, 3, m->n};
  assert_int_equal(ts_mc_run(mc, text_row, &t, NULL, NULL, 0), TS_OK);
  ts_mc_destroy(mc);
  return t.buf;
}

// the same rows whatever the thread count and block size; shards hold the rows of their indices
static void determinism(void** state) {
  (void)state;
  ts_model* m = load_model("data/ur5e.yaml");
  ts_traj* tr = load_traj("trajectories/ur5e_pick_place.csv", m);
  char* a = ur5e_text(m, tr, 1, 256, 0, 1, 1);
  char* b = ur5e_text(m, tr, 2, 7, 0, 1, 1);
  char* c = ur5e_text(m, tr, 1, 256, 0, 1, 1);
  assert_string_equal(a, b);
  assert_string_equal(a, c);
  // shard 1 of 3 is every third row of the full table, starting at row 1
  char* s = ur5e_text(m, tr, 2, 5, 1, 3, 1);
  char* p = a;
  size_t row = 0;
  char want[1 << 16] = "";
  while (*p) {
    char* e = strchr(p, '\n');
    if (row % 3 == 1) strncat(want, p, (size_t)(e - p + 1));
    p = e + 1, row++;
  }
  assert_int_equal(row, 60);
  assert_string_equal(s, want);
  free(a), free(b), free(c), free(s);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

// the regressor path against the full dynamics: the same verdicts, utilisations to 1e-9
static void fast_matches_full(void** state) {
  (void)state;
  ts_model* m = load_model("data/ur5e.yaml");
  ts_traj* tr = load_traj("trajectories/ur5e_pick_place.csv", m);
  rows_text t[2] = {{NULL, 0, 0, 3, m->n}, {NULL, 0, 0, 3, m->n}};
  ts_mc_summary* sum[2];
  for (int f = 0; f < 2; f++) {
    ts_mc* mc = ur5e_study(m, tr, 40, 2, 16, 0, 1, f);
    assert_int_equal(ts_mc_is_fast(mc), f);
    sum[f] = ts_mc_summary_create(3, m->n);
    assert_int_equal(ts_mc_run(mc, add_row, sum[f], NULL, NULL, 0), TS_OK);
    ts_mc_destroy(mc);
  }
  ts_mc_stats st[2];
  for (int f = 0; f < 2; f++)
    assert_int_equal(ts_mc_summary_finish(sum[f], 5, &st[f], NULL, 0), TS_OK);
  assert_int_equal(st[0].passed, st[1].passed);
  assert_true(st[0].passed > 0 && st[0].passed < 40);  // some pass, some do not
  for (size_t r = 0; r < 40; r++) {
    ts_mc_row a = ts_mc_summary_row(sum[0], r), b = ts_mc_summary_row(sum[1], r);
    assert_int_equal(a.pass, b.pass);
    for (int i = 0; i < 3; i++) assert_true(a.values[i] == b.values[i]);
    for (int j = 0; j < m->n; j++) {
      if (!(fabs(a.util[j] - b.util[j]) < 1e-9)) {
        fail_msg("draw %zu joint %d: full %.17g fast %.17g", r, j, a.util[j], b.util[j]);
      }
    }
  }
  for (int f = 0; f < 2; f++) ts_mc_summary_destroy(sum[f]), free(t[f].buf);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

// the regressor path only where every variable is inertial: friction, a limit or a length take
// the full dynamics, and so does a model with a drive train
static void fast_path_choice(void** state) {
  (void)state;
  ts_model* m = load_model("data/ur5e.yaml");
  ts_traj* tr = load_traj("trajectories/ur5e_pick_place.csv", m);
  static const struct {
    const char* a;
    const char* b;
    int fast;
  } cases[] = {
      {"payload.mass=normal(3,1)", "payload.com[2]=uniform(0,0.1)", 1},
      {"elbow_joint.link.inertia[0]=uniform(0.003,0.005)",
       "wrist_1_joint.actuator.mass=normal(1,0.1)", 1},
      {"payload.mass=normal(3,1)", "elbow_joint.friction.viscous=uniform(0,2)", 0},
      {"payload.mass=normal(3,1)", "elbow_joint.actuator.peak=normal(150,5)", 0},
      {"payload.mass=normal(3,1)", "elbow_joint.length=uniform(0.38,0.4)", 0},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    ts_mc_var v[2];
    char err[512];
    if (ts_mc_var_parse(&v[0], m, cases[i].a, err, sizeof err) != TS_OK ||
        ts_mc_var_parse(&v[1], m, cases[i].b, err, sizeof err) != TS_OK) {
      fail_msg("%s", err);
    }
    ts_mc_settings set = ts_mc_default_settings();
    set.draws = 4;
    ts_mc* mc = NULL;
    assert_int_equal(ts_mc_create(&mc, m, tr, v, 2, &set, err, sizeof err), TS_OK);
    if (ts_mc_is_fast(mc) != cases[i].fast)
      fail_msg("%s, %s: fast %d", cases[i].a, cases[i].b, !cases[i].fast);
    ts_mc_destroy(mc);
  }
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

// the generator: values in (0, 1) and the first two moments of the normal
static void generator(void** state) {
  (void)state;
  ts_mc_var v = {.dist = TS_MC_NORMAL, .a = 2.0, .b = 0.5};
  double s = 0, s2 = 0;
  size_t N = 200000;
  for (size_t i = 0; i < N; i++) {
    double u = ts_mc_uniform01(9, i, 0, 0);
    assert_true(u > 0 && u < 1);
    double x = ts_mc_value(&v, 9, i, 0);
    s += x, s2 += x * x;
  }
  double mean = s / (double)N, var = s2 / (double)N - mean * mean;
  assert_true(fabs(mean - 2.0) < 4 * 0.5 / sqrt((double)N));
  assert_true(fabs(var - 0.25) < 0.01);
  // keyed, not streamed: another variable or seed is another number
  assert_true(ts_mc_uniform01(9, 5, 0, 0) != ts_mc_uniform01(9, 5, 1, 0));
  assert_true(ts_mc_uniform01(9, 5, 0, 0) != ts_mc_uniform01(10, 5, 0, 0));
  assert_true(ts_mc_uniform01(9, 5, 0, 0) == ts_mc_uniform01(9, 5, 0, 0));
}

// the quantile and interval rules on small cases worked by hand
static void rules(void** state) {
  (void)state;
  const double x[5] = {1, 2, 4, 8, 16};
  // h = 4 p: p = 0.5 -> x[2]; p = 0.95 -> x[3] + 0.8 (x[4] - x[3]) = 14.4
  assert_true(ts_mc_quantile(x, 5, 0.5) == 4);
  assert_true(fabs(ts_mc_quantile(x, 5, 0.95) - 14.4) < 1e-12);
  assert_true(ts_mc_quantile(x, 5, 1.0) == 16);
  assert_true(ts_mc_quantile(x, 5, 0.0) == 1);
  // Wilson, 8 of 10 at z = 1.96: (0.8 + 0.19208 -/+ 1.96 sqrt(0.016 + 0.009604)) / 1.38416
  double lo, hi;
  ts_mc_wilson(&lo, &hi, 8, 10, 1.96);
  double c = (0.8 + 1.96 * 1.96 / 20) / (1 + 1.96 * 1.96 / 10);
  double h = 1.96 / (1 + 1.96 * 1.96 / 10) * sqrt(0.8 * 0.2 / 10 + 1.96 * 1.96 / 400);
  assert_true(fabs(lo - (c - h)) < 1e-15 && fabs(hi - (c + h)) < 1e-15);
  assert_true(fabs(lo - 0.4902) < 1e-4 && fabs(hi - 0.9433) < 1e-4);
}

//------------------------------------------------------------------------------------------------
// The command
//------------------------------------------------------------------------------------------------

#define UR5E TS_SOURCE_DIR "/data/ur5e.yaml " TS_SOURCE_DIR "/trajectories/ur5e_pick_place.csv"
#define MC_ARGS                                                                                    \
  " --vary payload.mass='normal(9,3)' --vary 'wrist_3_joint.link.com[2]=uniform(0,0.05)' --draws " \
  "90 "                                                                                            \
  "--seed 5 --margin 0.1"

// the summary and CSV of one run equal the --merge of three shards, byte for byte, with any
// thread count; text and JSON
static void cli_shards_merge(void** state) {
  (void)state;
  assert_int_equal(
      run("{ " TS_CLI " montecarlo " UR5E MC_ARGS " --threads 1 -o full.csv > full.txt; }"), 0);
  assert_int_equal(
      run("{ " TS_CLI " montecarlo " UR5E MC_ARGS " --threads 2 -o t2.csv > t2.txt; }"), 0);
  assert_int_equal(run("cmp full.csv t2.csv && cmp full.txt t2.txt"), 0);
  assert_int_equal(run("{ " TS_CLI " montecarlo " UR5E MC_ARGS " --json > full.json; }"), 0);
  for (int k = 0; k < 3; k++) {
    assert_int_equal(run(TS_CLI " montecarlo " UR5E MC_ARGS " --shard %d/3 -o s%d.csv", k, k), 0);
  }
  // the shards in any order
  assert_int_equal(
      run("{ " TS_CLI " montecarlo --merge s2.csv s0.csv s1.csv -o merged.csv > m.txt; }"), 0);
  assert_int_equal(run("cmp full.csv merged.csv && cmp full.txt m.txt"), 0);
  assert_int_equal(run("{ " TS_CLI " montecarlo --merge s1.csv s0.csv s2.csv --json > m.json; }"),
                   0);
  assert_int_equal(run("cmp full.json m.json"), 0);
  const char* txt = slurp("full.txt");
  assert_contains(txt, "draws: 90 (0 refused");
  assert_contains(txt, "utilisation quantiles");
  // only shard 0 has the header; a missing shard is an error
  assert_int_equal(run("head -c 5 s1.csv | grep -q draw"), 1);
  assert_int_equal(run(TS_CLI " montecarlo --merge s0.csv s2.csv"), 2);
  assert_contains(slurp("stderr.txt"), "draw 1 is missing");
  assert_int_equal(run(TS_CLI " montecarlo --merge s0.csv s0.csv"), 2);
  assert_contains(slurp("stderr.txt"), "there twice");
}

// the bad --vary arguments: exit 2 with a clear message
static void cli_bad_vary(void** state) {
  (void)state;
  static const struct {
    const char* vary;
    const char* msg;
  } cases[] = {
      {"payload.mas=normal(1,2)", "payload.mas"},
      {"payload.mass=gauss(1,2)", "unknown distribution"},
      {"payload.mass=normal(1,-2)", "standard deviation must be >= 0"},
      {"payload.mass=uniform(2,1)", "LO < HI"},
      {"payload.mass=uniform(2,2)", "LO < HI"},
      {"payload.mass=normal(1,2", "two finite numbers"},
      {"payload.mass=normal(1,x)", "two finite numbers"},
      {"payload.mass", "is not PATH=normal"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    int rc = run(TS_CLI " montecarlo " UR5E " --vary '%s' --draws 10", cases[i].vary);
    if (rc != 2) fail_msg("%s: exit %d", cases[i].vary, rc);
    assert_contains(slurp("stderr.txt"), cases[i].msg);
  }
  assert_int_equal(run(TS_CLI " montecarlo " UR5E " --draws 10"), 2);
  assert_int_equal(run(TS_CLI " montecarlo " UR5E " --vary 'payload.mass=normal(1,1)' --shard 3/3"),
                   2);
  assert_int_equal(run(TS_CLI " montecarlo " UR5E " --vary 'payload.mass=normal(1,1)' --draws 0"),
                   2);
}

// the README's example: the command it shows (run here on the same files by absolute path)
// prints the output it shows
static void cli_readme_example(void** state) {
  (void)state;
  assert_int_equal(
      run(TS_CLI
          " montecarlo " UR5E
          " --vary 'payload.mass=normal(7,2)' --vary 'wrist_3_joint.link.com[2]=normal(0.03,0.01)'"
          " --draws 2000 --seed 1 --margin 0.1 --worst 3 --threads 2"),
      0);
  char out[8192];
  snprintf(out, sizeof out, "%s", slurp("stdout.txt"));
  char p[512];
  snprintf(p, sizeof p, "%s/README.md", TS_SOURCE_DIR);
  FILE* f = fopen(p, "rb");
  assert_non_null(f);
  static char readme[1 << 20];
  size_t got = fread(readme, 1, sizeof readme - 1, f);
  readme[got] = 0;
  fclose(f);
  if (!strstr(readme, out)) fail_msg("README.md does not show this output:\n%s", out);
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(regressor_ur5e),
    cmocka_unit_test(regressor_puma560),
    cmocka_unit_test(held_normal),
    cmocka_unit_test(held_uniform),
    cmocka_unit_test(held_negative_mass_refused),
    cmocka_unit_test(determinism),
    cmocka_unit_test(fast_matches_full),
    cmocka_unit_test(fast_path_choice),
    cmocka_unit_test(generator),
    cmocka_unit_test(rules),
    cmocka_unit_test_setup_teardown(cli_shards_merge, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_bad_vary, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_readme_example, setup, teardown),
};

TS_TEST_MAIN(tests)
