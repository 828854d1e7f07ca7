// torquesize check MODEL TRAJ [--budget YAML] [--margin F] [--json FILE] [--junit FILE]
//                  [--baseline OLD.json] [--find-speed] [--find-speed-scale-dwells] [--speed S]
//                  [--method le|rne] [--worst] [--stop 0|1]
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_run.h"
#include "cli_util.h"

static const char* usage =
    "usage: torquesize check MODEL TRAJ [--budget YAML] [--margin F] [--json FILE]\n"
    "                        [--junit FILE] [--baseline OLD.json] [--find-speed]\n"
    "                        [--find-speed-scale-dwells] [--speed S] [--method le|rne]\n"
    "                        [--worst] [--stop 0|1]\n"
    "\n"
    "Compares each joint's peak |tau|, RMS tau, peak |qd| and torque-speed envelope with its\n"
    "limits (the model's actuator limits, overridden by the budget), and where a joint has a\n"
    "drive train (gear, bearing, motor, drive: in the model or an --actuators overlay) every\n"
    "part's ratings: the gear's repeated peak, average torque, input speeds and L10 life, the\n"
    "bearing's tilting moment and loads, the motor's torques, speed, voltage and winding\n"
    "temperature, the drive's currents. A limit holds when its use (value / limit) is at most\n"
    "1 - margin. Prints a table; exit 0 when every limit holds, 1 when any is exceeded, 2 for\n"
    "bad input.\n"
    "\n"
    "  --budget YAML     limits and margin overriding the model's, the gears' required\n"
    "                    life (life: HOURS) and the windings' ambient (ambient: C; default 25)\n"
    "  --margin F        required headroom in [0, 1), overrides the budget's (default 0)\n"
    "  --json FILE       the check as JSON ('-' for standard output)\n"
    "  --junit FILE      JUnit XML, one testcase per joint and limit\n"
    "  --baseline FILE   an earlier --json output: print how each utilisation moved\n"
    "  --find-speed      also find the largest speed factor for which every limit holds,\n"
    "                    the motion between rests that many times faster and every dwell\n"
    "                    (all joints at rest) its length; prints the cycle time there\n"
    "  --find-speed-scale-dwells\n"
    "                    as --find-speed, every sample that many times faster, the dwells\n"
    "                    too (as --speed runs it)\n"
    "  --speed S         run the trajectory S times faster\n"
    "  --method le|rne   dynamics method (default le)\n"
    "  --worst           also check each joint's worst holding torque over the joint ranges\n"
    "                    (see worst) against its peak, gear repeated peak and brake\n"
    "  --stop 0|1        also run an emergency stop of that category from every sample (see\n"
    "                    stop): the arm must come to rest and every gear stay within its\n"
    "                    momentary peak (less the margin)\n"
    "\n" TS_CLI_MODEL_USAGE;

typedef struct check_job {
  const ts_model* m;
  ts_dyn_ws* w;
  ts_metrics* acc;
  double* Md;
} check_job;

static int add_sample(void* ctx, size_t k, double t, const double* q, const double* qd,
                      const double* qdd, const double* tau, const double* terms,
                      const double* wrench) {
  (void)k;
  check_job* J = ctx;
  ts_dyn_mass_diag(J->m, J->w, J->Md, q);
  ts_metrics_add_ext(J->acc, t, q, qd, qdd, tau, terms, J->Md, wrench);
  return 0;
}

// a value in its unit, speeds of the drive train also in rpm
static void fmt_value(char* out, size_t sz, double v, ts_limit k, const ts_joint* j) {
  const char* u = ts_limit_unit(k, j->type);
  if (k == TS_LIMIT_GEAR_INPUT_SPEED || k == TS_LIMIT_GEAR_AVERAGE_SPEED ||
      k == TS_LIMIT_MOTOR_SPEED) {
    snprintf(out, sz, "%.5g rpm", v * 60.0 / (2.0 * 3.14159265358979323846));
  } else if (k == TS_LIMIT_GEAR_LIFE && isinf(v)) {
    snprintf(out, sz, "unlimited");
  } else {
    snprintf(out, sz, "%.4g %s", v, u);
  }
}

static void print_table(const ts_check_result* r) {
  const ts_model* m = r->m;
  const int W = ts_cli_name_width(m);
  int LW = 10;
  for (int i = 0; i < m->n; i++) {
    for (int k = TS_LIMIT_LUMPED; k < TS_LIMIT_COUNT; k++) {
      if (!isnan(r->check[i].limit[k]) && (int)strlen(ts_limit_name((ts_limit)k)) > LW) {
        LW = (int)strlen(ts_limit_name((ts_limit)k));
      }
    }
  }
  printf("%-*s %-*s %14s %14s %8s  %-6s %s\n", W, "joint", LW, "limit", "value", "limit", "use",
         "status", "peak from");
  for (int i = 0; i < m->n; i++) {
    const ts_joint* j = &m->joints[i];
    const ts_joint_check* c = &r->check[i];
    int shown = 0;
    for (int k = 0; k < TS_LIMIT_COUNT; k++) {
      if (isnan(c->limit[k])) continue;
      char v[48], l[48];
      if (k == TS_LIMIT_ENVELOPE) {
        // the worst operating point, as a share of the torque the envelope allows there
        snprintf(v, sizeof v, "%.1f%% of curve", 100 * c->value[k]);
        snprintf(l, sizeof l, "100%%");
      } else {
        fmt_value(v, sizeof v, c->value[k], (ts_limit)k, j);
        fmt_value(l, sizeof l, c->limit[k], (ts_limit)k, j);
        if (k == TS_LIMIT_GEAR_LIFE) {
          // the life must reach the required hours
          char t[48];
          snprintf(t, sizeof t, ">= %s", l);
          snprintf(l, sizeof l, "%s", t);
        }
      }
      printf("%-*s %-*s %14s %14s %7.1f%%  %-6s %s\n", W, shown ? "" : j->name, LW,
             ts_limit_name((ts_limit)k), v, l, 100 * c->util[k], c->pass[k] ? "pass" : "FAIL",
             k == TS_LIMIT_PEAK ? ts_term_name(r->joint[i].peak_term) : "");
      shown = 1;
    }
    if (!shown) {
      printf("%-*s %-*s %11.4g %-2s %14s %8s  %-6s %s\n", W, j->name, LW, "peak", r->joint[i].peak,
             ts_joint_effort_unit(j->type), "none", "-", "-", ts_term_name(r->joint[i].peak_term));
    }
  }
  int failed = 0;
  for (int i = 0; i < m->n; i++) {
    for (int k = 0; k < TS_LIMIT_COUNT; k++) failed += !r->check[i].pass[k];
  }
  if (ts_check_limit_count(r->check, m->n) == 0) {
    printf(
        "NO LIMITS: the model sets none (actuator peak, continuous, max_speed, envelope, or a "
        "drive-train rating), so nothing was checked\n");
    fprintf(stderr, "torquesize: warning: %s sets no limit: nothing was checked\n", m->name);
  } else if (r->pass) {
    printf("PASS: every limit holds with margin %g\n", r->margin);
  } else {
    printf("FAIL: %d limit%s exceeded (margin %g):", failed, failed == 1 ? "" : "s", r->margin);
    for (int i = 0; i < m->n; i++) {
      for (int k = 0; k < TS_LIMIT_COUNT; k++) {
        if (!r->check[i].pass[k]) {
          printf(" %s.%s %.1f%%", m->joints[i].name, ts_limit_name((ts_limit)k),
                 100 * r->check[i].util[k]);
        }
      }
    }
    printf("\n");
  }
  // what binds each joint with a drive train, and the arm's bus
  int trains = 0;
  for (int i = 0; i < m->n; i++) trains += r->joint[i].train.has;
  if (!trains) return;
  for (int i = 0; i < m->n; i++) {
    const ts_joint_check* c = &r->check[i];
    if (!r->joint[i].train.has || c->binding >= TS_LIMIT_COUNT) continue;
    printf("binding %s.%s at %.1f%%\n", m->joints[i].name, ts_limit_name(c->binding),
           100 * c->max_util);
  }
  const ts_arm_metrics* a = r->arm;
  printf(
      "bus: peak draw %.4g W, peak regeneration %.4g W, per cycle %.4g J drawn, %.4g J "
      "regenerated",
      a->peak_power, a->regen_peak, a->energy_used, fabs(a->energy_returned));
  if (!isnan(a->braking_energy)) {
    printf(", braking resistor %.4g J (peak %.4g W; the capacitors absorb %.4g J)",
           a->braking_energy, a->braking_peak, a->bus_absorb);
  }
  printf("\n");
}

// how each utilisation moved against an earlier check
static void print_baseline(const ts_check_result* r, const ts_baseline* b, const char* path) {
  const int W = ts_cli_name_width(r->m);
  int LW = 10;
  for (int i = 0; i < r->m->n; i++) {
    for (int k = TS_LIMIT_LUMPED; k < TS_LIMIT_COUNT; k++) {
      if (ts_limit_applies(&r->m->joints[i], (ts_limit)k) &&
          (int)strlen(ts_limit_name((ts_limit)k)) > LW) {
        LW = (int)strlen(ts_limit_name((ts_limit)k));
      }
    }
  }
  printf("\nagainst %s:\n%-*s %-*s %8s %8s %9s\n", path, W, "joint", LW, "limit", "before", "now",
         "change");
  for (int i = 0; i < r->m->n; i++) {
    const char* name = r->m->joints[i].name;
    int bi = -1;
    for (int k = 0; k < b->n; k++) bi = strcmp(b->name[k], name) == 0 ? k : bi;
    for (int k = 0; k < TS_LIMIT_COUNT; k++) {
      double now = r->check[i].util[k], before = bi >= 0 ? b->util[bi][k] : NAN;
      if (isnan(now) && isnan(before)) continue;
      char sb[16] = "-", sn[16] = "-", sd[16] = "";
      if (!isnan(before)) snprintf(sb, sizeof sb, "%.1f%%", 100 * before);
      if (!isnan(now)) snprintf(sn, sizeof sn, "%.1f%%", 100 * now);
      if (!isnan(before) && !isnan(now)) snprintf(sd, sizeof sd, "%+.1f pt", 100 * (now - before));
      if (bi < 0) snprintf(sd, sizeof sd, "new joint");
      printf("%-*s %-*s %8s %8s %9s\n", W, name, LW, ts_limit_name((ts_limit)k), sb, sn, sd);
    }
  }
  for (int k = 0; k < b->n; k++) {
    if (ts_model_joint_index(r->m, b->name[k]) < 0) printf("%-*s (removed)\n", W, b->name[k]);
  }
}

static int write_out(const char* path, const ts_check_result* r, const ts_check_cases* w,
                     ts_status (*fn)(FILE*, const ts_check_result*, const ts_check_cases*)) {
  ts_out o;
  if (ts_out_open(&o, path) != 0) return TS_EXIT_INPUT;
  if (fn(o.f, r, w) != TS_OK) return ts_out_fail(&o);
  return ts_out_commit(&o) == 0 ? TS_EXIT_OK : TS_EXIT_INPUT;
}

// check --worst: each joint's worst holding torque against its limits; 1 when all pass
static int print_worst(const ts_model* m, const ts_check_cases* w, double margin) {
  const int W = ts_cli_name_width(m);
  int pass = 1;
  printf("\nworst holding torque over the joint ranges:\n%-*s %-23s %14s %14s %8s  %-6s %s\n", W,
         "joint", "limit", "value", "limit", "use", "status", "method");
  for (int i = 0; i < m->n; i++) {
    const ts_worst_check* c = &w->check[i];
    const char* u = ts_joint_effort_unit(m->joints[i].type);
    int shown = 0;
    for (int k = 0; k < TS_WORST_LIMIT_COUNT; k++) {
      // the limits given; a joint without any gets one row saying so
      if (isnan(c->limit[k]) && (shown || k + 1 < TS_WORST_LIMIT_COUNT)) continue;
      char v[48], l[48], use[16] = "-";
      snprintf(v, sizeof v, "%.4g %s", w->joint[i].value, u);
      snprintf(l, sizeof l, isnan(c->limit[k]) ? "none" : "%.4g %s", c->limit[k], u);
      if (!isnan(c->limit[k])) snprintf(use, sizeof use, "%.1f%%", 100 * c->util[k]);
      printf("%-*s %-23s %14s %14s %8s  %-6s %s\n", W, shown ? "" : m->joints[i].name,
             isnan(c->limit[k]) ? "worst_holding" : ts_worst_limit_name((ts_worst_limit)k), v, l,
             use,
             isnan(c->limit[k]) ? "-"
             : c->pass[k]       ? "pass"
                                : "FAIL",
             shown ? "" : ts_worst_method_name(w->joint[i].method));
      shown = 1;
    }
    pass &= c->ok;
  }
  printf("%s: the worst holding torques %s with margin %g\n", pass ? "PASS" : "FAIL",
         pass ? "hold every limit" : "exceed a limit", margin);
  return pass;
}

int ts_cmd_check(int argc, char** argv) {
  const char *pos[2] = {NULL, NULL}, *budget_path = NULL, *json_path = NULL;
  const char *junit_path = NULL, *baseline_path = NULL, *stop_s = NULL;
  int find_speed = 0, scale_dwells = 0, worst = 0;
  ts_cli_common o = ts_cli_common_defaults();
  const ts_cli_valued valued[] = {{"--budget", &budget_path}, {"--json", &json_path},
                                  {"--junit", &junit_path},   {"--baseline", &baseline_path},
                                  {"--stop", &stop_s},        {NULL, NULL}};
  const ts_cli_flag flags[] = {{"--find-speed", &find_speed},
                               {"--find-speed-scale-dwells", &scale_dwells},
                               {"--worst", &worst},
                               {NULL, NULL}};
  const ts_cli_spec spec = {usage, "smg" TS_CLI_MODEL_OPTS,     valued, flags, pos,
                            2,     "check needs MODEL and TRAJ"};
  int rc;
  if (ts_cli_parse(argc, argv, &spec, &o, &rc)) return rc;
  const char *model_path = pos[0], *traj_path = pos[1];
  int json_stdout = json_path && strcmp(json_path, "-") == 0;
  if (json_stdout && ((junit_path && strcmp(junit_path, "-") == 0) || baseline_path)) {
    ts_cli_error(
        "--json - takes standard output: give --junit a file, and --baseline "
        "prints to standard output too");
    return TS_EXIT_INPUT;
  }

  ts_stop_options so = ts_stop_default_options();
  if (stop_s && strcmp(stop_s, "0") != 0 && strcmp(stop_s, "1") != 0) {
    ts_cli_error("--stop '%s': the stop category, 0 or 1", stop_s);
    return TS_EXIT_INPUT;
  }
  if (stop_s) so.category = stop_s[0] == '1' ? TS_STOP_1 : TS_STOP_0;

  ts_model* m = NULL;
  rc = ts_cli_load_model(&m, model_path, &o);
  if (rc != TS_EXIT_OK) return rc;
  char err[1024];
  ts_stop_worst* stop_w = NULL;
  ts_stop_summary stop_sum;
  ts_traj* stop_tr = NULL;
  ts_budget* budget = NULL;
  ts_baseline* baseline = NULL;
  check_job J = {m, ts_dyn_ws_create(m), ts_metrics_create(m), malloc((size_t)m->n * 8)};
  ts_joint_metrics* jm = calloc((size_t)m->n, sizeof *jm);
  ts_joint_check* jc = calloc((size_t)m->n, sizeof *jc);
  ts_worst_joint* worst_j = worst ? calloc((size_t)m->n, sizeof *worst_j) : NULL;
  ts_worst_check* wcheck = worst ? calloc((size_t)m->n, sizeof *wcheck) : NULL;
  ts_check_cases wres = {worst_j, wcheck, NULL};
  if (stop_s) {
    ts_status st = ts_stop_check(m, &so, err, sizeof err);
    if (st != TS_OK) {
      fprintf(stderr, "%s: error: --stop: %s\n", m->overlay ? m->overlay : model_path, err);
      rc = TS_EXIT_INPUT;
      goto done;
    }
  }
  if (!J.w || !J.acc || !J.Md || !jm || !jc || (worst && (!worst_j || !wcheck))) {
    ts_cli_error("out of memory");
    rc = TS_EXIT_INTERNAL;
    goto done;
  }
  if ((rc = ts_cli_load_budget(&budget, budget_path, m)) != TS_EXIT_OK) goto done;
  if (baseline_path) {
    ts_status st = ts_baseline_load(&baseline, baseline_path, err, sizeof err);
    if (st != TS_OK) {
      fprintf(stderr, "%s\n", err);
      rc = ts_cli_exit_code(st);
      goto done;
    }
  }
  double margin = ts_cli_margin(&o, budget);
  ts_metrics_set_ambient(J.acc, ts_budget_ambient(budget));

  double max_factor = NAN, max_cycle = NAN, dwell = NAN, searched = NAN;
  char binding[TS_NAME_MAX + 40] = "";
  ts_speed_rule rule = scale_dwells ? TS_SPEED_SCALE_ALL : TS_SPEED_KEEP_DWELLS;
  find_speed |= scale_dwells;
  if (find_speed) {
    // the whole trajectory in memory: the search runs it at many speeds
    ts_traj* tr = NULL;
    ts_status st = ts_traj_load(&tr, traj_path, m, err, sizeof err);
    if (st != TS_OK) {
      fprintf(stderr, "%s\n", err);
      rc = ts_cli_exit_code(st);
      goto done;
    }
    int bj;
    ts_limit bl;
    st = ts_find_speed_rule(m, J.w, o.method, tr, budget, margin, rule, &max_factor, &bj, &bl,
                            &max_cycle);
    dwell = ts_traj_dwell_time(tr);
    searched = tr->t[tr->ns - 1] - tr->t[0];
    if (st == TS_OK) {
      snprintf(binding, sizeof binding, "%s.%s", m->joints[bj].name, ts_limit_name(bl));
    } else if (st != TS_ERR_INPUT) {
      ts_traj_destroy(tr);
      ts_cli_error("the speed search failed: %s", ts_status_str(st));
      rc = ts_cli_exit_code(st);
      goto done;
    }
    // the check itself, at --speed
    ts_traj_scale_speed(tr, o.speed);
    for (size_t k = 0; k < tr->ns; k++) {
      const double* q = tr->q + k * (size_t)m->n;
      double tau[TS_MAX_DOF], terms[TS_TERM_COUNT * TS_MAX_DOF];
      const double *qd = tr->qd + k * (size_t)m->n, *qdd = tr->qdd + k * (size_t)m->n;
      ts_dyn_inverse_ext(m, J.w, o.method, tau, terms, q, qd, qdd,
                         tr->wrench ? tr->wrench + 6 * k : NULL);
      // as ts_cli_run_traj() does on the other path: a non-finite torque is an error, not a
      // table of nonsense
      int finite = isfinite(tr->t[k]);
      for (int i = 0; i < m->n; i++) {
        finite &= isfinite(tau[i]) && isfinite(qd[i]) && isfinite(qdd[i]);
      }
      for (int i = 0; i < TS_TERM_COUNT * m->n; i++) finite &= isfinite(terms[i]);
      if (!finite) {
        fprintf(stderr,
                "%s: error: sample %zu (t = %g s): the torque is not a finite number; a value of "
                "the model or trajectory, or --speed, is out of range\n",
                strcmp(traj_path, "-") == 0 ? "<stdin>" : traj_path, k + 1, tr->t[k]);
        ts_traj_destroy(tr);
        rc = TS_EXIT_INPUT;
        goto done;
      }
      add_sample(&J, k, tr->t[k], q, qd, qdd, tau, terms, tr->wrench ? tr->wrench + 6 * k : NULL);
    }
    ts_traj_destroy(tr);
  } else {
    ts_cli_run run = {m, o.method, o.speed, 1, NULL, NULL, &J, NULL, add_sample};
    rc = ts_cli_run_traj(&run, traj_path);
    if (rc != TS_EXIT_OK) goto done;
  }
  ts_arm_metrics arm;
  ts_status rst = ts_metrics_result(J.acc, jm, &arm);
  if (rst == TS_ERR_NOMEM) {
    ts_cli_error("out of memory");
    rc = TS_EXIT_INTERNAL;
    goto done;
  }
  if (rst != TS_OK) {
    // the reader has seen 2 samples and every torque was finite: the times collapsed when
    // divided by --speed
    fprintf(stderr, "%s: error: at --speed %g the times are no longer increasing\n",
            strcmp(traj_path, "-") == 0 ? "<stdin>" : traj_path, o.speed);
    rc = TS_EXIT_INPUT;
    goto done;
  }
  int pass = ts_check_limits(m, budget, margin, jm, jc);
  ts_check_result res = {m,    o.method,  o.speed, margin,     &arm,
                         jm,   jc,        pass,    max_factor, binding[0] ? binding : NULL,
                         NULL, NULL,      budget,  NULL,       NULL,
                         rule, max_cycle, dwell,   searched};
  if (worst) {
    // the worst holding torque of each joint over its range, against the limits in force
    ts_worst* ws = NULL;
    ts_status st = ts_worst_create(&ws, m, NULL, err, sizeof err);
    if (st == TS_OK) st = ts_worst_holding(ws, worst_j);
    ts_worst_destroy(ws);
    if (st != TS_OK) {
      if (st == TS_ERR_INPUT) {
        fprintf(stderr, "%s: error: --worst: %s\n", model_path, err);
      } else {
        ts_cli_error("the worst-case search failed: %s", ts_status_str(st));
      }
      rc = ts_cli_exit_code(st);
      goto done;
    }
    (void)ts_worst_check_limits(m, jc, margin, worst_j, wcheck);
  }
  if (stop_s) {
    // the emergency stops from every sample of the trajectory, in memory
    ts_status st = ts_traj_load(&stop_tr, traj_path, m, err, sizeof err);
    if (st != TS_OK) {
      fprintf(stderr, "%s\n", err);
      rc = ts_cli_exit_code(st);
      goto done;
    }
    if (o.speed != 1.0) ts_traj_scale_speed(stop_tr, o.speed);
    stop_w = calloc((size_t)m->n, sizeof *stop_w);
    if (!stop_w) {
      ts_cli_error("out of memory");
      rc = TS_EXIT_INTERNAL;
      goto done;
    }
    st = ts_stop_study(m, &so, stop_tr, 0, stop_w, &stop_sum);
    if (st != TS_OK) {
      ts_cli_error("the stop simulation failed: %s", ts_status_str(st));
      rc = ts_cli_exit_code(st);
      goto done;
    }
    wres.stop = &stop_sum;
  }
  // JSON to standard output replaces the table there
  if (!json_stdout) print_table(&res);
  if (worst) {
    int wpass = 1;
    for (int i = 0; i < m->n; i++) wpass &= wcheck[i].ok;
    if (!json_stdout) print_worst(m, &wres, margin);
    pass &= wpass;
    res.pass = pass;
  }
  if (stop_s) {
    if (!json_stdout) {
      printf("\n");
      ts_cli_print_stop(m, &stop_sum, traj_path, margin);
    }
    pass &= ts_stop_pass(m, &stop_sum, margin);
    res.pass = pass;
  }
  if ((worst || stop_s) && !json_stdout) {
    printf("\n%s: the check as a whole (the limits%s%s)\n", pass ? "PASS" : "FAIL",
           worst ? ", the worst holding torques" : "", stop_s ? ", the emergency stops" : "");
  }
  const ts_check_cases* wp = worst || stop_s ? &wres : NULL;
  if (json_path && (rc = write_out(json_path, &res, wp, ts_report_write_json_cases)) != 0) {
    goto done;
  }
  if (junit_path && (rc = write_out(junit_path, &res, wp, ts_report_write_junit_cases)) != 0) {
    goto done;
  }
  if (baseline) print_baseline(&res, baseline, baseline_path);
  if (find_speed && !json_stdout) {
    if (isnan(max_factor)) {
      if (ts_check_limit_count(jc, m->n) == 0) {
        printf("fastest: the model sets no limit, so no speed is too fast (nothing was checked)\n");
      } else if (pass) {
        printf("fastest: no speed factor in [2^-30, 2^30] makes a limit fail\n");
      } else {
        // the search found no factor that passes: name what fails even at the slowest
        ts_joint_check wc = jc[0];
        int wj = 0;
        for (int i = 1; i < m->n; i++) {
          if (jc[i].max_util > wc.max_util) wc = jc[i], wj = i;
        }
        printf(
            "fastest: no speed factor in [2^-30, 2^30] holds every limit: %s.%s fails however "
            "slowly the cycle runs (gravity or a spring, not the motion)\n",
            m->joints[wj].name, ts_limit_name(wc.binding));
      }
    } else {
      // the factor is cut, not rounded, so that it passes when used again
      if (rule == TS_SPEED_KEEP_DWELLS) {
        printf(
            "fastest: the motion %.5g times faster, the dwells kept (%.4g s), holds every limit "
            "(binding %s): a cycle of %.5g s (from %.5g s)\n",
            ts_cli_round_down(max_factor, 5), dwell, binding, max_cycle, searched);
      } else {
        printf(
            "fastest: --speed %.5g holds every limit (binding %s): every sample scaled, the "
            "dwells too, a cycle of %.5g s (from %.5g s)\n",
            ts_cli_round_down(max_factor, 5), binding, max_cycle, searched);
      }
    }
  }
  rc = pass ? TS_EXIT_OK : TS_EXIT_LIMIT;

done:
  ts_baseline_destroy(baseline);
  ts_budget_destroy(budget);
  free(jm), free(jc), free(J.Md), free(worst_j), free(wcheck), free(stop_w);
  ts_traj_destroy(stop_tr);
  ts_metrics_destroy(J.acc);
  ts_dyn_ws_destroy(J.w);
  ts_model_destroy(m);
  return rc;
}
