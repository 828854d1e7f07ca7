// torquesize report MODEL TRAJ [--catalog CSV] [-o DIR] [--budget YAML] [--margin F]
//                   [--by mass|price] [--speed S] [--method le|rne] [--find-speed-scale-dwells]
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_run.h"
#include "cli_util.h"

static const char* usage =
    "usage: torquesize report MODEL TRAJ [--catalog CSV] [-o DIR] [--budget YAML] [--margin F]\n"
    "                         [--by mass|price] [--gears PATH --motors PATH] [--speed S]\n"
    "                         [--method le|rne] [--stop 0|1] [--find-speed-scale-dwells]\n"
    "\n"
    "Actuator sizing report: DIR/report.html (one self-contained page with plots),\n"
    "DIR/report.md and DIR/report.json (the check JSON). With --catalog it also selects an\n"
    "actuator per joint, as `select` does, and reports the choice. Exit 0 when every limit\n"
    "holds (and, with a catalogue, every joint has an actuator), 1 when not (the report is\n"
    "written either way), 2 for bad input.\n"
    "\n"
    "  -o DIR           output folder (default: report)\n"
    "  --catalog CSV    select actuators from this catalogue\n"
    "  --budget YAML    limits and margin overriding the model's, the gears' life, ambient\n"
    "  --gears PATH     with --motors: choose a gear and a motor per joint (select --gears)\n"
    "                   and report the selected design, the input model as a second section\n"
    "  --motors PATH    the motor catalogue(s) for --gears\n"
    "  --margin F       required headroom in [0, 1) (default: the budget's, else 0)\n"
    "  --by mass|price  what the selection minimises (default mass)\n"
    "  --speed S        run the trajectory S times faster\n"
    "  --method le|rne  dynamics method (default le)\n"
    "  --stop 0|1       also run an emergency stop of that category from every sample (see\n"
    "                   stop) and report it: stopping times, distances, gear torques\n"
    "  --find-speed-scale-dwells\n"
    "                   the fastest speed factor reported runs every sample faster, the\n"
    "                   dwells too (as --speed); by default the motion between rests runs\n"
    "                   faster and every dwell keeps its length (check --find-speed)\n"
    "\n" TS_CLI_MODEL_USAGE;

int ts_cmd_report(int argc, char** argv) {
  const char *pos[2] = {NULL, NULL}, *cat_path = NULL, *dir = "report", *budget_path = NULL;
  const char* stop_s = NULL;
  const char *gears_path = NULL, *motors_path = NULL;
  int scale_dwells = 0;
  ts_cli_common o = ts_cli_common_defaults();
  const ts_cli_flag flags[] = {{"--find-speed-scale-dwells", &scale_dwells}, {NULL, NULL}};
  const ts_cli_valued valued[] = {{"--catalog", &cat_path},
                                  {"-o", &dir},
                                  {"--budget", &budget_path},
                                  {"--gears", &gears_path},
                                  {"--motors", &motors_path},
                                  {"--stop", &stop_s},
                                  {NULL, NULL}};
  const ts_cli_spec spec = {usage, "smgb" TS_CLI_MODEL_OPTS,     valued, flags, pos,
                            2,     "report needs MODEL and TRAJ"};
  int rc;
  if (ts_cli_parse(argc, argv, &spec, &o, &rc)) return rc;
  if (stop_s && strcmp(stop_s, "0") != 0 && strcmp(stop_s, "1") != 0) {
    ts_cli_error("--stop '%s': the stop category, 0 or 1", stop_s);
    return TS_EXIT_INPUT;
  }
  const char *model_path = pos[0], *traj_path = pos[1];
  if ((gears_path || motors_path) && (!gears_path || !motors_path || cat_path)) {
    ts_cli_error("report takes --gears and --motors together, without --catalog");
    return TS_EXIT_INPUT;
  }

  char err[1024] = "";
  ts_parts* parts = NULL;
  ts_parts_selection psel;
  memset(&psel, 0, sizeof psel);
  ts_model* input = NULL;  // with --gears: the model as given (m becomes the selected design)
  ts_joint_metrics* ijm = NULL;
  ts_joint_check* ijc = NULL;
  ts_arm_metrics iarm;
  int ipass = 0;
  ts_model* m = NULL;
  ts_model* chosen = NULL;
  ts_traj* tr = NULL;
  ts_catalog* cat = NULL;
  ts_budget* budget = NULL;
  ts_dyn_ws* w = NULL;
  double *tau = NULL, *terms = NULL;
  ts_joint_metrics* jm = NULL;
  ts_joint_check* jc = NULL;
  ts_stop_worst* stop_w = NULL;
  ts_selection sel;
  rc = ts_cli_load_model(&m, model_path, &o);
  if (rc != TS_EXIT_OK) return rc;
  ts_status st = ts_traj_load(&tr, traj_path, m, err, sizeof err);
  if (st == TS_OK && budget_path) st = ts_budget_load(&budget, budget_path, m, err, sizeof err);
  if (st == TS_OK && cat_path) st = ts_catalog_load(&cat, cat_path, err, sizeof err);
  if (st != TS_OK) {
    fprintf(stderr, "%s\n", err);
    rc = ts_cli_exit_code(st);
    goto done;
  }
  double speed = o.speed;
  ts_method method = o.method;
  ts_select_by by = o.by;
  if (cat && ts_cli_check_priced(cat, by) != 0) {
    rc = TS_EXIT_INPUT;
    goto done;
  }
  double margin = ts_cli_margin(&o, budget);
  ts_traj_scale_speed(tr, speed);
  size_t n = (size_t)m->n;
  if (gears_path && o.by == TS_SELECT_PRICE) {
    ts_cli_error(
        "--by price: the gear and motor catalogues have no prices (--by mass or "
        "inertia_ratio)");
    rc = TS_EXIT_INPUT;
    goto done;
  }
  if (gears_path) {
    // the input model's own check, then the selected design takes its place
    parts = ts_parts_create();
    ts_dyn_ws* iw = ts_dyn_ws_create(m);
    ijm = calloc(n, sizeof *ijm);
    ijc = calloc(n, sizeof *ijc);
    if (!parts || !iw || !ijm || !ijc) {
      ts_dyn_ws_destroy(iw);
      ts_cli_error("out of memory");
      rc = TS_EXIT_INTERNAL;
      goto done;
    }
    st = ts_parts_load_gears(parts, gears_path, err, sizeof err);
    if (st == TS_OK) st = ts_parts_load_motors(parts, motors_path, err, sizeof err);
    if (st == TS_OK) {
      st = ts_metrics_traj_at(m, iw, method, tr, ts_budget_ambient(budget), ijm, &iarm);
      if (st == TS_OK) ipass = ts_check_limits(m, budget, margin, ijm, ijc);
      if (st != TS_OK)
        snprintf(err, sizeof err, "%s: error: the input model's check failed", traj_path);
    }
    ts_model* picked = NULL;
    if (st == TS_OK) {
      ts_parts_options popt = {NULL, 0, 0,
                               o.by == TS_SELECT_INERTIA ? TS_SELECT_INERTIA : TS_SELECT_MASS};
      st = ts_select_parts_with(m, tr, method, parts, budget, margin, &popt, &picked, &psel);
      if (st != TS_OK) snprintf(err, sizeof err, "%s: error: the selection failed", traj_path);
    }
    ts_dyn_ws_destroy(iw);
    if (st != TS_OK) {
      fprintf(stderr, "%s\n", err);
      rc = ts_cli_exit_code(st);
      goto done;
    }
    input = m;
    m = picked;
  }
  w = ts_dyn_ws_create(m);
  tau = malloc(tr->ns * n * sizeof *tau);
  terms = malloc(tr->ns * n * TS_TERM_COUNT * sizeof *terms);
  jm = calloc(n, sizeof *jm);
  jc = calloc(n, sizeof *jc);
  if (!w || !tau || !terms || !jm || !jc) {
    ts_cli_error("out of memory");
    rc = TS_EXIT_INTERNAL;
    goto done;
  }
  ts_dyn_traj(m, w, method, tau, terms, tr);
  for (size_t i = 0; i < tr->ns * n; i++) {
    if (!isfinite(tau[i])) {
      fprintf(stderr, "%s: error: sample %zu: the torque is not a finite number\n", traj_path,
              i / n + 1);
      rc = TS_EXIT_INPUT;
      goto done;
    }
  }
  // report --stop: the emergency stops from every sample of the (sped-up) trajectory
  ts_stop_summary stop_sum;
  if (stop_s) {
    ts_stop_options so = ts_stop_default_options();
    so.category = stop_s[0] == '1' ? TS_STOP_1 : TS_STOP_0;
    stop_w = calloc((size_t)m->n, sizeof *stop_w);
    if (!stop_w) {
      ts_cli_error("out of memory");
      rc = TS_EXIT_INTERNAL;
      goto done;
    }
    if ((st = ts_stop_check(m, &so, err, sizeof err)) != TS_OK) {
      fprintf(stderr, "%s: error: --stop: %s\n", m->overlay ? m->overlay : model_path, err);
      rc = TS_EXIT_INPUT;
      goto done;
    }
    if ((st = ts_stop_study(m, &so, tr, 0, stop_w, &stop_sum)) != TS_OK) {
      ts_cli_error("the stop simulation failed: %s", ts_status_str(st));
      rc = ts_cli_exit_code(st);
      goto done;
    }
  }
  ts_arm_metrics arm;
  if ((st = ts_metrics_traj_at(m, w, method, tr, ts_budget_ambient(budget), jm, &arm)) != TS_OK) {
    fprintf(stderr, "%s: error: at --speed %g the times are no longer increasing\n", traj_path,
            speed);
    rc = TS_EXIT_INPUT;
    goto done;
  }
  int pass = ts_check_limits(m, budget, margin, jm, jc);
  // the fastest the cycle could run, relative to the trajectory as given (as check
  // --find-speed): the one at --speed run back at 1 / speed, its dwells their length again
  double factor = NAN, max_cycle = NAN, dwell = NAN, searched = NAN;
  char binding[TS_NAME_MAX + 40] = "";
  ts_speed_rule rule = scale_dwells ? TS_SPEED_SCALE_ALL : TS_SPEED_KEEP_DWELLS;
  {
    int bj;
    ts_limit bl;
    ts_traj* given = speed != 1.0 ? ts_traj_create(tr->ndof, tr->ns) : NULL;
    if (speed != 1.0 && (!given || (tr->wrench && ts_traj_alloc_wrench(given) != TS_OK))) {
      ts_traj_destroy(given);
      ts_cli_error("out of memory");
      rc = TS_EXIT_INTERNAL;
      goto done;
    }
    if (given) ts_traj_copy_scaled(given, tr, 1.0 / speed);
    const ts_traj* base = given ? given : tr;
    if (ts_find_speed_rule(m, w, method, base, budget, margin, rule, &factor, &bj, &bl,
                           &max_cycle) == TS_OK) {
      snprintf(binding, sizeof binding, "%s.%s", m->joints[bj].name, ts_limit_name(bl));
      dwell = ts_traj_dwell_time(base);
      searched = base->t[base->ns - 1] - base->t[0];
    } else {
      factor = NAN;
    }
    ts_traj_destroy(given);
  }
  if (cat && (st = ts_select(m, tr, method, cat, by, margin, &chosen, &sel)) != TS_OK) {
    if (st == TS_ERR_INPUT) {
      fprintf(stderr, "%s: error: at --speed %g the times are no longer increasing\n", traj_path,
              speed);
      rc = TS_EXIT_INPUT;
      goto done;
    }
    ts_cli_error("selection failed: %s", ts_status_str(st));
    rc = ts_cli_exit_code(st);
    goto done;
  }
  ts_check_result res = {m,
                         method,
                         speed,
                         margin,
                         &arm,
                         jm,
                         jc,
                         pass,
                         factor,
                         binding[0] ? binding : NULL,
                         cat,
                         cat ? &sel : NULL,
                         budget,
                         input ? parts : NULL,
                         input ? &psel : NULL,
                         rule,
                         max_cycle,
                         dwell,
                         searched};
  ts_check_result ires = {input, method, speed, margin, &iarm,  ijm,  ijc,  ipass,
                          NAN,   NULL,   NULL,  NULL,   budget, NULL, NULL, TS_SPEED_KEEP_DWELLS,
                          NAN,   NAN,    NAN};
  char psrc[600];
  snprintf(psrc, sizeof psrc, "%s, %s", gears_path ? gears_path : "",
           motors_path ? motors_path : "");
  ts_report_input in = {&res,
                        tr,
                        tau,
                        terms,
                        model_path,
                        traj_path,
                        input ? &ires : NULL,
                        parts,
                        input ? &psel : NULL,
                        input ? psrc : NULL,
                        stop_s ? &stop_sum : NULL};
  if (stop_s) pass &= ts_stop_pass(m, &stop_sum, margin);
  st = ts_report_write(dir, &in, err, sizeof err);
  if (st != TS_OK) {
    fprintf(stderr, "%s\n", err);
    rc = st == TS_ERR_IO ? TS_EXIT_INPUT : TS_EXIT_INTERNAL;
    goto done;
  }
  int ok = pass && (!cat || sel.all_fit) && (!input || psel.all_fit);
  int limits = ts_check_limit_count(jc, m->n);
  printf("%s: %s/report.html, %s/report.md, %s/report.json\n",
         !limits && !cat && !input ? "NO LIMITS (nothing was checked)"
         : ok                      ? "PASS"
                                   : (pass ? "FAIL (no actuator selection holds)" : "FAIL"),
         dir, dir, dir);
  rc = ok ? TS_EXIT_OK : TS_EXIT_LIMIT;
done:
  free(tau), free(terms), free(jm), free(jc), free(stop_w);
  free(ijm), free(ijc);
  ts_parts_selection_free(&psel);
  ts_parts_destroy(parts);
  ts_model_destroy(input);
  ts_dyn_ws_destroy(w);
  ts_model_destroy(chosen);
  ts_catalog_destroy(cat);
  ts_budget_destroy(budget);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
  return rc;
}
