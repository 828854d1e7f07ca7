// torquesize bench [MODEL ...] [--samples N] [--repeat R] [--threads T] [--mjcf XML]
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "bench_mujoco.h"
#include "cli.h"
#include "cli_util.h"
#include "torquesize/montecarlo.h"

static const char* usage =
    "usage: torquesize bench [MODEL ...] [--samples N] [--repeat R] [--threads T] [--mjcf XML]\n"
    "\n"
    "Speed per sample (ns) and per trajectory (us) of N random states (default 1000), the median\n"
    "of R runs (default 21): rne one sample at a time, rne batched (4 samples together), rne\n"
    "batched on T threads (a ts_dyn_pool, default: every core), le one at a time and batched, le\n"
    "with every term; then the CSV reader and writer on the same states. Without MODEL, the "
    "bundled 2-link, 6-DoF (PUMA 560)\n"
    "and 7-DoF (Panda) arms. A model with an MJCF beside it (XML, or the bundled\n"
    "tests/bench/<name>.xml) is also run through MuJoCo when the build has it: the torques are\n"
    "checked to agree (1e-9 relative), then both are timed on the rigid-body model (no rotor,\n"
    "friction or springs, which MuJoCo's routes leave out). Without MODEL it ends with the\n"
    "check of a 3000-sample cycle of the UR5e, lumped and with data/ur5e_drives.yaml, and a\n"
    "montecarlo study of 10 N draws over it (three inertial variables, every core; us/trajectory\n"
    "is per draw).\n";

// uniform in [lo, hi) from a 64-bit LCG (deterministic states, same on every machine)
static double uniform(uint64_t* s, double lo, double hi) {
  *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
  return lo + (hi - lo) * (double)(*s >> 11) * (1.0 / 9007199254740992.0);
}

typedef enum bench_case {
  CASE_RNE,        // ts_dyn_inverse, one sample at a time
  CASE_RNE_BATCH,  // ts_dyn_inverse_batch
  CASE_RNE_THREADS,
  CASE_LE,  // one sample at a time
  CASE_LE_BATCH,
  CASE_LE_TERMS,
  CASE_RIGID_RNE,  // the rigid-body model, as MuJoCo computes it
  CASE_RIGID_BATCH,
  CASE_RIGID_THREADS,
  CASE_FWD_ABA,  // ts_fwd_accel, one sample at a time, from the rne torques in B->tau2
  CASE_FWD_CHOLESKY,
  CASE_RIGID_FWD_ABA,  // the rigid-body model's, from its own torques in B->tau2
  CASE_COUNT
} bench_case;

typedef struct bench {
  const ts_model* m;
  const ts_model* rigid;
  ts_dyn_ws* w;
  ts_traj* tr;
  double *tau, *terms, *runs;
  int repeat, threads;
  ts_dyn_pool* pool;         // the threads of the threaded cases, started once
  ts_fwd_ws* fw;             // forward dynamics
  double *tau2, *tau_rigid;  // the torques the forward cases start from (ns x n)
} bench;

// one run of a case over the whole trajectory (s)
static double run_case(bench* B, bench_case c) {
  const ts_traj* tr = B->tr;
  size_t n = (size_t)tr->ndof;
  const ts_model* m = c >= CASE_RIGID_RNE ? B->rigid : B->m;
  int le = c == CASE_LE || c == CASE_LE_BATCH || c == CASE_LE_TERMS;
  ts_method method = le ? TS_METHOD_LE : TS_METHOD_RNE;
  double t0 = ts_cli_now();
  switch (c) {
    case CASE_FWD_ABA:
    case CASE_FWD_CHOLESKY:
    case CASE_RIGID_FWD_ABA: {
      const ts_model* mf = c == CASE_RIGID_FWD_ABA ? B->rigid : B->m;
      const double* tau = c == CASE_RIGID_FWD_ABA ? B->tau_rigid : B->tau2;
      ts_fwd_method fm = c == CASE_FWD_CHOLESKY ? TS_FWD_CHOLESKY : TS_FWD_ABA;
      for (size_t k = 0; k < tr->ns; k++) {
        ts_fwd_accel(mf, B->fw, fm, B->tau + k * n, NULL, tr->q + k * n, tr->qd + k * n,
                     tau + k * n, NULL);
      }
      break;
    }
    case CASE_RNE:
    case CASE_RIGID_RNE:
    case CASE_LE:  // one sample at a time
      for (size_t k = 0; k < tr->ns; k++) {
        ts_dyn_inverse(m, B->w, method, B->tau + k * n, NULL, tr->q + k * n, tr->qd + k * n,
                       tr->qdd + k * n);
      }
      break;
    case CASE_RNE_THREADS:
    case CASE_RIGID_THREADS: ts_dyn_pool_traj(B->pool, m, method, B->tau, NULL, tr); break;
    default:  // batched, with the terms for CASE_LE_TERMS
      ts_dyn_inverse_batch(m, B->w, method, tr->ns, B->tau, c == CASE_LE_TERMS ? B->terms : NULL,
                           tr->q, tr->qd, tr->qdd);
  }
  return ts_cli_now() - t0;
}

static double median(bench* B, double (*one)(bench*, int), int arg) {
  for (int r = 0; r < B->repeat; r++) B->runs[r] = one(B, arg);
  qsort(B->runs, (size_t)B->repeat, sizeof *B->runs, ts_cli_cmp_double);
  return B->runs[B->repeat / 2];
}

static double one_case(bench* B, int c) { return run_case(B, (bench_case)c); }

// the trajectory as CSV text (t, q., qd., qdd.), as `traj` writes it; the time of one pass
static char* csv_text;
static size_t csv_len, csv_cap;

static double one_format(bench* B, int unused) {
  (void)unused;
  const ts_traj* tr = B->tr;
  size_t n = (size_t)tr->ndof;
  double t0 = ts_cli_now();
  char* p = csv_text;
  p += sprintf(p, "t");
  for (size_t c = 0; c < 3; c++) {
    for (size_t j = 0; j < n; j++)
      p += sprintf(p, ",%s%s", c == 0 ? "q." : c == 1 ? "qd." : "qdd.", B->m->joints[j].name);
  }
  *p++ = '\n';
  for (size_t k = 0; k < tr->ns; k++) {
    p += ts_fmt_double(p, tr->t[k]);
    const double* col[3] = {tr->q + k * n, tr->qd + k * n, tr->qdd + k * n};
    for (int c = 0; c < 3; c++) {
      for (size_t j = 0; j < n; j++) *p++ = ',', p += ts_fmt_double(p, col[c][j]);
    }
    *p++ = '\n';
  }
  csv_len = (size_t)(p - csv_text);
  return ts_cli_now() - t0;
}

static double one_parse(bench* B, int unused) {
  (void)unused;
  size_t cap = 1024, got = 0;
  static double t[1024], q[1024 * TS_MAX_DOF], qd[1024 * TS_MAX_DOF], qdd[1024 * TS_MAX_DOF];
  char err[512];
  double t0 = ts_cli_now();
  FILE* f = fmemopen(csv_text, csv_len, "r");
  ts_traj_reader* rd = NULL;
  if (!f || ts_traj_reader_open(&rd, f, "<bench>", B->m, err, sizeof err) != TS_OK) {
    if (f) fclose(f);
    return NAN;
  }
  size_t total = 0;
  do {
    if (ts_traj_reader_read(rd, cap, &got, t, q, qd, qdd, err, sizeof err) != TS_OK) got = 0;
    total += got;
  } while (got);
  ts_traj_reader_close(rd);
  fclose(f);
  return total == B->tr->ns ? ts_cli_now() - t0 : NAN;
}

// an MJCF for the model: the one given, else tests/bench/<model name>.xml when it exists
static const char* find_mjcf(const char* given, const ts_model* m, char* buf, size_t sz) {
  if (given) return given;
  snprintf(buf, sz, "%s/%s.xml", TS_BENCH_DIR, m->name);
  return access(buf, R_OK) == 0 ? buf : NULL;
}

static void print_row(const char* model, int dof, const char* what, double s, size_t ns,
                      const char* note) {
  printf("%-16s %3d  %-22s %10.1f %14.1f  %s\n", model, dof, what, 1e9 * s / (double)ns, 1e6 * s,
         note);
}

static int bench_model(const char* path, size_t ns, int repeat, int threads, const char* mjcf) {
  char err[1024];
  ts_model* m = NULL;
  ts_status st = ts_model_load(&m, path, err, sizeof err);
  if (st != TS_OK) {
    fprintf(stderr, "%s\n", err);
    return ts_cli_exit_code(st);
  }
  size_t n = (size_t)m->n;
  bench B = {m, NULL, NULL, NULL, NULL, NULL, NULL, repeat, threads, NULL, NULL, NULL, NULL};
  ts_model* rigid = ts_model_clone(m);
  B.rigid = rigid;
  B.tr = ts_traj_create(m->n, ns);
  B.w = ts_dyn_ws_create(m);
  B.tau = malloc(ns * n * sizeof *B.tau);
  B.terms = malloc(ns * n * TS_TERM_COUNT * sizeof *B.terms);
  B.runs = malloc((size_t)repeat * sizeof *B.runs);
  B.pool = ts_dyn_pool_create(m, threads);
  B.fw = ts_fwd_ws_create(m);
  B.tau2 = malloc(ns * n * sizeof *B.tau2);
  B.tau_rigid = malloc(ns * n * sizeof *B.tau_rigid);
  csv_cap = 64 + n * 96 + ns * (1 + 3 * n) * 32;
  csv_text = malloc(csv_cap);
  int rc = TS_EXIT_OK;
  if (!rigid || !B.tr || !B.w || !B.tau || !B.terms || !B.runs || !B.pool || !csv_text || !B.fw ||
      !B.tau2 || !B.tau_rigid) {
    ts_cli_error("out of memory");
    rc = TS_EXIT_INTERNAL;
    goto done;
  }
  for (int i = 0; i < rigid->n; i++) {
    ts_joint* j = &rigid->joints[i];
    j->act.rotor_inertia = 0, j->viscous = j->coulomb = j->stiffness = 0;
  }
  if (ts_model_update(rigid, err, sizeof err) != TS_OK) {
    fprintf(stderr, "%s\n", err);
    rc = TS_EXIT_INTERNAL;
    goto done;
  }
  uint64_t seed = 12345;
  for (size_t k = 0; k < ns; k++) {
    B.tr->t[k] = 1e-3 * (double)k;
    for (size_t j = 0; j < n; j++) {
      B.tr->q[k * n + j] = uniform(&seed, -3.0, 3.0);
      B.tr->qd[k * n + j] = uniform(&seed, -2.0, 2.0);
      B.tr->qdd[k * n + j] = uniform(&seed, -5.0, 5.0);
    }
  }
  char label[64];
  snprintf(label, sizeof label, "rne batch, %d threads", ts_dyn_pool_threads(B.pool));
  const struct {
    bench_case c;
    const char* label;
  } rows[] = {{CASE_RNE, "rne"}, {CASE_RNE_BATCH, "rne batch"}, {CASE_RNE_THREADS, label},
              {CASE_LE, "le"},   {CASE_LE_BATCH, "le batch"},   {CASE_LE_TERMS, "le+terms batch"}};
  double t_rne = NAN, t_batch = NAN;
  for (size_t r = 0; r < sizeof rows / sizeof rows[0]; r++) {
    double s = median(&B, one_case, rows[r].c);
    if (rows[r].c == CASE_RNE) t_rne = s;
    char note[48] = "";
    if (rows[r].c != CASE_RNE) snprintf(note, sizeof note, "%.2fx rne", s / t_rne);
    if (rows[r].c == CASE_LE_BATCH) snprintf(note, sizeof note, "%.2fx rne batch", s / t_batch);
    if (rows[r].c == CASE_RNE_BATCH) t_batch = s;
    print_row(m->name, m->n, rows[r].label, s, ns, note);
  }
  // forward dynamics from the torques rne gives for the random states (every joint moves: no
  // joint is held by its friction)
  ts_dyn_inverse_batch(m, B.w, TS_METHOD_RNE, ns, B.tau2, NULL, B.tr->q, B.tr->qd, B.tr->qdd);
  ts_dyn_inverse_batch(rigid, B.w, TS_METHOD_RNE, ns, B.tau_rigid, NULL, B.tr->q, B.tr->qd,
                       B.tr->qdd);
  {
    double s = median(&B, one_case, CASE_FWD_ABA);
    char note[48];
    snprintf(note, sizeof note, "%.2fx rne", s / t_rne);
    print_row(m->name, m->n, "forward aba", s, ns, note);
    s = median(&B, one_case, CASE_FWD_CHOLESKY);
    snprintf(note, sizeof note, "%.2fx rne", s / t_rne);
    print_row(m->name, m->n, "forward cholesky", s, ns, note);
  }
  double sf = median(&B, one_format, 0), sp = median(&B, one_parse, 0);
  char note[64];
  snprintf(note, sizeof note, "%zu numbers a row, %.0f MB/s", 1 + 3 * n,
           (double)csv_len / sf * 1e-6);
  print_row(m->name, m->n, "csv write (t q qd qdd)", sf, ns, note);
  snprintf(note, sizeof note, "%.0f MB/s", (double)csv_len / sp * 1e-6);
  print_row(m->name, m->n, "csv read (t q qd qdd)", sp, ns, note);

  char xb[1024];
  const char* xml = find_mjcf(mjcf, m, xb, sizeof xb);
  if (xml && !ts_mj_available()) {
    printf("%-16s %3d  MuJoCo: not in this build (install libmujoco-dev and rebuild)\n", m->name,
           m->n);
  } else if (xml) {
    ts_mj* mj = NULL;
    ts_mj_info info;
    if (ts_mj_open(&mj, xml, rigid, B.tr, &info, err, sizeof err) != 0) {
      fprintf(stderr, "%s\n", err);
      rc = TS_EXIT_INPUT;
      goto done;
    }
    ts_mj_set_torques(mj, B.tau_rigid, &info);
    int agree = info.max_rel <= 1e-9;
    printf("%-16s %3d  MuJoCo %s on %s (rigid body): torques agree to %.1e over %zu samples%s\n",
           m->name, m->n, info.version, xml, info.max_rel, info.checked,
           agree ? "" : " -- NOT within 1e-9, no timing");
    printf("%-16s %3d  mj_forward from the same torques: accelerations agree to %.1e\n", m->name,
           m->n, info.fwd_rel);
    if (!agree) {
      fprintf(stderr,
              "%s: error: MuJoCo's torques differ from the model's (%.2g relative): is it "
              "the same arm?\n",
              xml, info.max_rel);
      ts_mj_close(mj);
      rc = TS_EXIT_INPUT;
      goto done;
    }
    // interleaved: every run of ours right after one of MuJoCo's rne route, so that a slower
    // spell of a shared machine slows both; each ratio is the median of the runs' ratios
    enum { NOURS = 3 };
    const struct {
      bench_case c;
      const char* label;
    } ours[NOURS] = {{CASE_RIGID_RNE, "rne (rigid)"},
                     {CASE_RIGID_BATCH, "rne batch (rigid)"},
                     {CASE_RIGID_THREADS, "rne batch+threads"}};
    // t: mj_inverse runs, the rne route's runs (NOURS per repeat), then each case's runs and
    // ratios
    size_t R = (size_t)repeat;
    double* t = malloc((1 + 3 * NOURS) * R * sizeof *t);
    if (!t) {
      ts_mj_close(mj);
      ts_cli_error("out of memory");
      rc = TS_EXIT_INTERNAL;
      goto done;
    }
    double *t_inv = t, *t_route = t + R, *t_ours = t + (1 + NOURS) * R;
    for (size_t r = 0; r < R; r++) {
      t_inv[r] = ts_mj_run(mj, TS_MJ_INVERSE);
      for (int c = 0; c < NOURS; c++) {
        double route = ts_mj_run(mj, TS_MJ_RNE), s = run_case(&B, ours[c].c);
        t_route[(size_t)c * R + r] = route;
        t_ours[2 * (size_t)c * R + r] = s;
        t_ours[(2 * (size_t)c + 1) * R + r] = s / route;
      }
    }
    // forward dynamics, interleaved too
    double* tf = malloc(3 * R * sizeof *tf);
    if (tf) {
      for (size_t r = 0; r < R; r++) {
        tf[r] = ts_mj_run(mj, TS_MJ_FORWARD);
        tf[R + r] = run_case(&B, CASE_RIGID_FWD_ABA);
        tf[2 * R + r] = tf[R + r] / tf[r];
      }
      for (size_t k = 0; k < 3; k++) qsort(tf + k * R, R, sizeof *tf, ts_cli_cmp_double);
    }
    ts_mj_close(mj);
    qsort(t_inv, R, sizeof *t, ts_cli_cmp_double);
    qsort(t_route, NOURS * R, sizeof *t, ts_cli_cmp_double);
    for (size_t k = 0; k < 2 * NOURS; k++) qsort(t_ours + k * R, R, sizeof *t, ts_cli_cmp_double);
    print_row(m->name, m->n, "mujoco mj_inverse", t_inv[R / 2], ns, "");
    print_row(m->name, m->n, "mujoco rne route", t_route[NOURS * R / 2], ns,
              "mj_kinematics, mj_comPos, mj_comVel, mj_rne");
    for (int c = 0; c < NOURS; c++) {
      snprintf(note, sizeof note, "%.3fx the mujoco rne route",
               t_ours[(2 * (size_t)c + 1) * R + R / 2]);
      print_row(m->name, m->n, ours[c].label, t_ours[2 * (size_t)c * R + R / 2], ns, note);
    }
    if (tf) {
      print_row(m->name, m->n, "mujoco mj_forward", tf[R / 2], ns, "qfrc_applied -> qacc");
      snprintf(note, sizeof note, "%.3fx mujoco mj_forward", tf[2 * R + R / 2]);
      print_row(m->name, m->n, "forward aba (rigid)", tf[R + R / 2], ns, note);
    }
    free(tf);
    free(t);
  }
done:
  free(csv_text), csv_text = NULL;
  free(B.runs), free(B.terms), free(B.tau), free(B.tau2), free(B.tau_rigid);
  ts_fwd_ws_destroy(B.fw);
  ts_dyn_pool_destroy(B.pool);
  ts_dyn_ws_destroy(B.w);
  ts_traj_destroy(B.tr);
  ts_model_destroy(rigid);
  ts_model_destroy(m);
  return rc;
}

//------------------------------------------------------------------------------------------------
// The check of a cycle, with and without drive trains
//------------------------------------------------------------------------------------------------

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

// one check as `check` runs it: le with every term, M's diagonal, the metrics, the limits (s)
static double run_check(const ts_model* m, ts_dyn_ws* w, ts_metrics* acc, const ts_traj* tr,
                        ts_joint_metrics* jm, ts_joint_check* jc) {
  size_t n = (size_t)m->n;
  double tau[TS_MAX_DOF], terms[TS_TERM_COUNT * TS_MAX_DOF], Md[TS_MAX_DOF];
  double t0 = now_s();
  ts_metrics_reset(acc);
  for (size_t k = 0; k < tr->ns; k++) {
    const double *q = tr->q + k * n, *qd = tr->qd + k * n, *qdd = tr->qdd + k * n;
    ts_dyn_inverse(m, w, TS_METHOD_LE, tau, terms, q, qd, qdd);
    ts_dyn_mass_diag(m, w, Md, q);
    ts_metrics_add(acc, tr->t[k], q, qd, qdd, tau, terms, Md);
  }
  ts_arm_metrics arm;
  ts_metrics_result(acc, jm, &arm);
  ts_check_limits(m, NULL, 0.1, jm, jc);
  return now_s() - t0;
}

// the UR5e's check over ns random states, lumped and with data/ur5e_drives.yaml; each run of one
// is timed next to one of the other, the ratio is the median of the runs' ratios
// a row of a study: counted by nobody (the bench times the study alone)
static int mc_count(void* ctx, const ts_mc_row* row) {
  (void)ctx, (void)row;
  return 0;
}

static int bench_check(size_t ns, int repeat, size_t mc_draws) {
  char err[1024], mp[1024], op[1024];
  FILE* probe = fopen(TS_DATA_DIR "/ur5e.yaml", "r");
  const char* dir = probe ? TS_DATA_DIR : TS_INSTALL_DATA_DIR;
  if (probe) fclose(probe);
  snprintf(mp, sizeof mp, "%s/ur5e.yaml", dir);
  snprintf(op, sizeof op, "%s/ur5e_drives.yaml", dir);
  ts_model *lumped = NULL, *full = NULL;
  ts_load_options lo = {NULL, TS_EFFORT_NONE, op};
  if (ts_model_load(&lumped, mp, err, sizeof err) != TS_OK ||
      ts_model_load_with(&full, mp, &lo, err, sizeof err) != TS_OK) {
    fprintf(stderr, "%s\n", err);
    ts_model_destroy(lumped);
    return TS_EXIT_INPUT;
  }
  size_t n = (size_t)full->n;
  ts_traj* tr = ts_traj_create(full->n, ns);
  ts_dyn_ws* w = ts_dyn_ws_create(full);
  ts_metrics *a0 = ts_metrics_create(lumped), *a1 = ts_metrics_create(full);
  ts_joint_metrics jm[TS_MAX_DOF];
  ts_joint_check jc[TS_MAX_DOF];
  double* runs = malloc(3 * (size_t)repeat * sizeof *runs);
  int rc = TS_EXIT_OK;
  if (!tr || !w || !a0 || !a1 || !runs) {
    ts_cli_error("out of memory");
    rc = TS_EXIT_INTERNAL;
    goto done;
  }
  uint64_t seed = 777;
  for (size_t k = 0; k < ns; k++) {
    tr->t[k] = 2e-3 * (double)k;
    for (size_t j = 0; j < n; j++) {
      tr->q[k * n + j] = uniform(&seed, -3.0, 3.0);
      tr->qd[k * n + j] = uniform(&seed, -2.0, 2.0);
      tr->qdd[k * n + j] = uniform(&seed, -5.0, 5.0);
    }
  }
  // a warm run of each (the record of the thermal and bus models grows once)
  run_check(lumped, w, a0, tr, jm, jc);
  run_check(full, w, a1, tr, jm, jc);
  double *r0 = runs, *r1 = runs + repeat, *rr = runs + 2 * repeat;
  for (int r = 0; r < repeat; r++) {
    r0[r] = run_check(lumped, w, a0, tr, jm, jc);
    r1[r] = run_check(full, w, a1, tr, jm, jc);
    rr[r] = r1[r] / r0[r];
  }
  qsort(r0, (size_t)repeat, sizeof *r0, ts_cli_cmp_double);
  qsort(r1, (size_t)repeat, sizeof *r1, ts_cli_cmp_double);
  qsort(rr, (size_t)repeat, sizeof *rr, ts_cli_cmp_double);
  print_row("ur5e", full->n, "check, lumped", r0[repeat / 2], ns, "");
  char note[64];
  snprintf(note, sizeof note, "%.2fx the lumped check", rr[repeat / 2]);
  print_row("ur5e", full->n, "check, drive trains", r1[repeat / 2], ns, note);
  {
    // emergency stops (category 0, the brakes of the drive trains) from 3000 of the states, at
    // most 1 rad/s (the cycle's speeds), on every core
    size_t nst = ns < 3000 ? ns : 3000;
    ts_traj view = *tr;
    view.ns = nst;
    for (size_t i = 0; i < nst * n; i++) tr->qd[i] *= 0.5;
    ts_stop_options so = ts_stop_default_options();
    ts_stop_worst sw[TS_MAX_DOF];
    size_t failed, runs_done = 0;
    double* rs = malloc((size_t)repeat * sizeof *rs);
    for (int r = 0; rs && r < repeat; r++) {
      double t0 = ts_cli_now();
      ts_stop_search(full, &so, &view, 1, 0, sw, &failed, NULL, &runs_done);
      rs[r] = ts_cli_now() - t0;
    }
    if (rs) {
      qsort(rs, (size_t)repeat, sizeof *rs, ts_cli_cmp_double);
      snprintf(note, sizeof note, "%zu stops run, %.3f s in all", runs_done, rs[repeat / 2]);
      print_row("ur5e", full->n, "stop search, all cores", rs[repeat / 2], nst, note);
    }
    free(rs);
  }
  {
    // a Monte Carlo study of the lumped arm over the same states on every core: payload mass,
    // its COM and a link mass uncertain, the regressor fast path (montecarlo.h)
    static const char* vary[] = {"payload.mass=normal(4,1)",
                                 "wrist_3_joint.link.com[2]=normal(0.03,0.01)",
                                 "elbow_joint.link.mass=normal(2.846,0.2)"};
    ts_mc_var v[3];
    int ok = 1;
    for (int i = 0; i < 3 && ok; i++)
      ok = ts_mc_var_parse(&v[i], lumped, vary[i], NULL, 0) == TS_OK;
    ts_mc_settings set = ts_mc_default_settings();
    set.draws = mc_draws;
    set.margin = 0.1;
    ts_mc* mc = NULL;
    double t0 = ts_cli_now();
    if (ok && ts_mc_create(&mc, lumped, tr, v, 3, &set, NULL, 0) == TS_OK &&
        ts_mc_run(mc, mc_count, NULL, NULL, NULL, 0) == TS_OK) {
      double s = ts_cli_now() - t0;
      snprintf(note, sizeof note, "%zu draws%s, %.2f s in all", mc_draws,
               ts_mc_is_fast(mc) ? " (regressor)" : "", s);
      print_row("ur5e", lumped->n, "montecarlo, all cores", s / (double)mc_draws, ns, note);
    }
    ts_mc_destroy(mc);
  }
done:
  free(runs);
  ts_metrics_destroy(a0);
  ts_metrics_destroy(a1);
  ts_dyn_ws_destroy(w);
  ts_traj_destroy(tr);
  ts_model_destroy(lumped);
  ts_model_destroy(full);
  return rc;
}

int ts_cmd_bench(int argc, char** argv) {
  const char* models[64];
  const char* mjcf = NULL;
  int nm = 0;
  double samples = 1000, repeat = 21, threads = 0;
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
      fputs(usage, stdout);
      return TS_EXIT_OK;
    } else if (strcmp(a, "--samples") == 0 || strcmp(a, "--repeat") == 0 ||
               strcmp(a, "--threads") == 0) {
      double* dst = a[2] == 's' ? &samples : a[2] == 'r' ? &repeat : &threads;
      double hi = a[2] == 's' ? 1e7 : a[2] == 'r' ? 1001 : 256;
      if (i + 1 >= argc || ts_parse_positive(argv[i + 1], dst) != 0 || *dst > hi ||
          *dst != floor(*dst)) {
        ts_cli_error("%s needs a whole number from 1 to %.0f", a, hi);
        return TS_EXIT_INPUT;
      }
      i++;
    } else if (strcmp(a, "--mjcf") == 0) {
      if (mjcf) {
        ts_cli_error("--mjcf is given twice");
        return TS_EXIT_INPUT;
      }
      if (i + 1 >= argc || !argv[i + 1][0]) {
        ts_cli_error("--mjcf needs a file");
        return TS_EXIT_INPUT;
      }
      mjcf = argv[++i];
    } else if (a[0] == '-') {
      ts_cli_error("unknown option '%s'\n%s", a, ts_cli_help_hint(usage));
      return TS_EXIT_INPUT;
    } else if (nm < 64) {
      models[nm++] = a;
    } else {
      ts_cli_error("bench takes at most 64 models");
      return TS_EXIT_INPUT;
    }
  }
  if (mjcf && nm != 1) {
    ts_cli_error("--mjcf goes with exactly one MODEL");
    return TS_EXIT_INPUT;
  }
  if (threads == 0) {
    long nc = sysconf(_SC_NPROCESSORS_ONLN);
    threads = nc > 0 ? (double)(nc < 256 ? nc : 256) : 1;
  }
  // the bundled arms: from the source tree it was built in, else where `install` put them
  static const char* names[] = {"planar2r_point.yaml", "puma560.yaml", "panda.yaml"};
  static char defaults[3][1024];
  int defaulted = nm == 0;
  if (nm == 0) {
    FILE* probe = fopen(TS_DATA_DIR "/puma560.yaml", "r");
    const char* dir = probe ? TS_DATA_DIR : TS_INSTALL_DATA_DIR;
    if (probe) fclose(probe);
    for (int i = 0; i < 3; i++) {
      snprintf(defaults[i], sizeof defaults[i], "%s/%s", dir, names[i]);
      models[nm++] = defaults[i];
    }
  }
  printf("%-16s %3s  %-22s %10s %14s\n", "model", "dof", "what", "ns/sample", "us/trajectory");
  printf("(%ld random states, median of %ld runs; one core unless threads; built %s)\n",
         (long)samples, (long)repeat, TS_BUILD_FLAGS);
  for (int i = 0; i < nm; i++) {
    int rc = bench_model(models[i], (size_t)samples, (int)repeat, (int)threads, mjcf);
    if (rc != TS_EXIT_OK) return rc;
  }
  // the drive trains' cost in a check: a 3000-sample cycle of the 6-DoF UR5e
  if (defaulted) return bench_check(3000, (int)repeat, 10 * (size_t)samples);
  return TS_EXIT_OK;
}
