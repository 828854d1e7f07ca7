// torquesize optimize MODEL TRAJ --design YAML [-o YAML] [--json FILE] [--margin F]
//                     [--speed S] [--method le|rne]
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_run.h"
#include "cli_util.h"
#include "plot.h"
#include "text_util.h"
#include "torquesize/optimize.h"

static const char* usage =
    "usage: torquesize optimize MODEL TRAJ --design YAML [-o YAML] [--json FILE]\n"
    "                           [--margin F] [--speed S] [--method le|rne]\n"
    "       torquesize optimize MODEL TRAJ --design YAML --pareto mass,utilization\n"
    "                           [--points K] [-o CSV] [--plot FILE]\n"
    "\n"
    "Searches the design variables of the design file (link lengths and masses, payload.mass,\n"
    "any numeric model field by path) with NLopt, keeping every joint's peak and RMS torque (and\n"
    "speed and envelope, where set) within (1 - margin) of its limits. Prints the design before\n"
    "and after; exit 0 when a feasible design was found, 1 when none was (the least violating\n"
    "one and its violated constraints are shown), 2 for bad input. TRAJ may be a waypoint spec\n"
    "(.yaml): its Cartesian waypoints are then a task held for every design (solved again by\n"
    "inverse kinematics).\n"
    "\n"
    "With --pareto mass,utilization: the trade-off between the arm's mass and its largest\n"
    "utilisation (epsilon-constraint: min_mass, min_max_utilization, and K - 2 searches of\n"
    "min_max_utilization under mass_max bounds evenly between them), the design's other\n"
    "constraints kept; the front as a table, -o CSV and --plot FILE (SVG, or PNG by name).\n"
    "\n"
    "  --design YAML    variables, objective, constraints, algorithm (see README)\n"
    "  -o YAML          write the optimised model (only when it is feasible)\n"
    "  --json FILE      the result as JSON ('-' for standard output, instead of the summary)\n"
    "  --margin F       overrides the design's constraints.margin, in [0, 1)\n"
    "  --speed S        run the trajectory S times faster\n"
    "  --method le|rne  dynamics method of every evaluation (default le)\n"
    "  --pareto mass,utilization  the front instead of one optimum\n"
    "  --points K       searches of the front, 3 to 64 (default 7)\n"
    "  --plot FILE      the front as a plot (with --pareto)\n"
    "\n" TS_CLI_MODEL_USAGE;

// the unit of a constraint's value
static const char* con_unit(const ts_model* m, const char* name) {
  if (strcmp(name, "reach_min") == 0) return "m";
  if (strcmp(name, "mass_max") == 0) return "kg";
  if (strcmp(name, "frequency_min") == 0) return "Hz";
  if (strcmp(name, "deflection_max") == 0) return "m";
  const char* dot = strrchr(name, '.');
  if (!dot) return "";
  char joint[TS_NAME_MAX];
  size_t len = (size_t)(dot - name) < sizeof joint - 1 ? (size_t)(dot - name) : sizeof joint - 1;
  memcpy(joint, name, len);
  joint[len] = 0;
  int i = ts_model_joint_index(m, joint);
  if (i < 0) return "";
  const ts_joint* j = &m->joints[i];
  if (strcmp(dot + 1, "max_speed") == 0) return j->type == TS_JOINT_PRISMATIC ? "m/s" : "rad/s";
  if (strcmp(dot + 1, "envelope") == 0) return "of the curve";
  return ts_joint_effort_unit(j->type);
}

static const char* objective_unit(ts_opt_objective o) {
  return o == TS_OBJ_MIN_PEAK_UTILIZATION || o == TS_OBJ_MIN_MAX_UTILIZATION ? ""
         : o == TS_OBJ_MAX_REACH                                             ? "m"
                                                                             : "kg";
}

// "at min" / "at max" / "" for a variable's value
static const char* at_bound(const ts_opt_var* v, double x) {
  double tol = 1e-6 * (v->max - v->min);
  if (x <= v->min + tol) return "min";
  if (x >= v->max - tol) return "max";
  return "";
}

// every metric and the check of model m (the design before or after)
typedef struct eval_full {
  ts_joint_metrics* jm;
  ts_joint_check* jc;
  ts_arm_metrics arm;
  int pass;
} eval_full;

static ts_status evaluate_full(eval_full* e, const ts_model* m, const ts_traj* tr, ts_method method,
                               double margin) {
  e->jm = calloc((size_t)m->n, sizeof *e->jm);
  e->jc = calloc((size_t)m->n, sizeof *e->jc);
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  ts_status st = (!e->jm || !e->jc || !w) ? TS_ERR_NOMEM : TS_OK;
  if (st == TS_OK) st = ts_metrics_traj(m, w, method, tr, e->jm, &e->arm);
  if (st == TS_OK) e->pass = ts_check_limits(m, NULL, margin, e->jm, e->jc);
  ts_dyn_ws_destroy(w);
  return st;
}

static void print_summary(const ts_model* m0, const ts_design* d, const ts_opt_result* r,
                          const eval_full* before, const eval_full* after) {
  const char* ou = objective_unit(d->objective);
  printf("optimize %s: %s with %s, %d variable%s, %d start%s, %d evaluations\n", m0->name,
         ts_opt_objective_name(d->objective), ts_opt_algorithm_name(d->algorithm), d->nvar,
         d->nvar == 1 ? "" : "s", r->starts, r->starts == 1 ? "" : "s", r->evaluations);
  if (d->objective == TS_OBJ_MIN_PEAK_UTILIZATION || d->objective == TS_OBJ_MIN_MAX_UTILIZATION) {
    printf("%s: %s utilisation %.2f%% (start %.2f%%)\n", r->feasible ? "feasible" : "INFEASIBLE",
           d->objective == TS_OBJ_MIN_PEAK_UTILIZATION ? "peak" : "largest", 100 * r->objective,
           100 * r->start_objective);
  } else {
    printf("%s: %s %.6g %s (start %.6g %s)\n", r->feasible ? "feasible" : "INFEASIBLE",
           ts_opt_objective_name(d->objective), r->objective, ou, r->start_objective, ou);
  }
  printf("\n%-28s %13s %13s %13s %13s\n", "variable", "start", "optimum", "min", "max");
  for (int i = 0; i < d->nvar; i++) {
    const ts_opt_var* v = &d->var[i];
    const char* b = at_bound(v, r->x[i]);
    printf("%-28s %13.6g %13.6g %13.6g %13.6g%s%s\n", v->path.text, v->start, r->x[i], v->min,
           v->max, b[0] ? "  at " : "", b);
  }
  const int W = ts_cli_name_width(m0);
  printf("\n%-*s %16s %8s %16s %8s\n", W, "joint", "peak before", "util", "peak after", "util");
  for (int i = 0; i < m0->n; i++) {
    const char* u = ts_joint_effort_unit(m0->joints[i].type);
    char pb[32], pa[32], ub[16] = "-", ua[16] = "-";
    snprintf(pb, sizeof pb, "%.4g %s", before->jm[i].peak, u);
    snprintf(pa, sizeof pa, "%.4g %s", after->jm[i].peak, u);
    if (before->jc[i].binding < TS_LIMIT_COUNT) {
      snprintf(ub, sizeof ub, "%.1f%%", 100 * before->jc[i].max_util);
    }
    if (after->jc[i].binding < TS_LIMIT_COUNT) {
      snprintf(ua, sizeof ua, "%.1f%%", 100 * after->jc[i].max_util);
    }
    printf("%-*s %16s %8s %16s %8s\n", W, m0->joints[i].name, pb, ub, pa, ua);
  }
  printf("(util: the joint's largest utilisation over its limits)\n");
  // the arm's own constraints (reach, mass, stiffness), each with its value at the optimum
  int header = 0;
  for (int k = 0; k < r->ncon; k++) {
    const ts_opt_constraint* c = &r->con[k];
    if (strchr(c->name, '.')) continue;
    if (!header) printf("\n%-16s %14s %16s\n", "constraint", "optimum", "allowed");
    header = 1;
    const char* u = con_unit(r->model, c->name);
    char v[48], bnd[48];
    snprintf(v, sizeof v, "%.6g %s", c->value, u);
    snprintf(bnd, sizeof bnd, "%s %.6g %s", c->lower ? ">=" : "<=", c->bound, u);
    printf("%-16s %14s %16s%s\n", c->name, v, bnd,
           c->binding ? "  binding"
           : c->holds ? ""
                      : "  VIOLATED");
  }
  int nb = 0;
  for (int k = 0; k < r->ncon; k++) nb += r->con[k].binding;
  if (nb) {
    printf("binding:");
    for (int k = 0; k < r->ncon; k++) {
      if (r->con[k].binding) printf(" %s", r->con[k].name);
    }
    printf("\n");
  }
  if (!r->feasible) {
    printf("INFEASIBLE: no design meets every constraint; the least violating one above breaks:\n");
    for (int k = 0; k < r->ncon; k++) {
      const ts_opt_constraint* c = &r->con[k];
      if (c->holds) continue;
      const char* u = con_unit(r->model, c->name);
      printf("  %-20s %.6g %s %s %.6g %s allowed, by %.4g %s (%.1f%% of the limit)\n", c->name,
             c->value, u, c->lower ? "<" : ">", c->bound, u, c->excess, u,
             100 * c->excess / c->limit);
    }
  }
}

static void json_num(FILE* f, double x) {
  char b[32];
  if (isfinite(x)) {
    fputs(ts_fmt_shortest(b, x), f);
  } else {
    fputs("null", f);
  }
}

// the optimise JSON: the search's result, then every key of the check JSON of the design found
static ts_status write_json(FILE* f, const ts_design* d, const ts_opt_result* r,
                            const ts_check_result* check) {
  // the check JSON goes to a temporary file first, then follows our keys in the same object
  FILE* tmp = tmpfile();
  if (!tmp) return TS_ERR_IO;
  ts_status st = ts_report_write_json(tmp, check);
  if (st != TS_OK) {
    fclose(tmp);
    return st;
  }
  fprintf(f,
          "{\n  \"status\": \"%s\",\n  \"objective\": ", r->feasible ? "feasible" : "infeasible");
  json_num(f, r->objective);
  fprintf(f, ",\n  \"objective_kind\": \"%s\",\n  \"objective_start\": ",
          ts_opt_objective_name(d->objective));
  json_num(f, r->start_objective);
  fprintf(f, ",\n  \"algorithm\": \"%s\",\n  \"design\": ", ts_opt_algorithm_name(d->algorithm));
  ts_json_string(f, d->source);
  fputs(",\n  \"variables\": {", f);
  for (int i = 0; i < d->nvar; i++) {
    fputs(i ? ", " : "", f);
    ts_json_string(f, d->var[i].path.text);
    fputs(": ", f);
    json_num(f, r->x[i]);
  }
  fputs("},\n  \"start\": {", f);
  for (int i = 0; i < d->nvar; i++) {
    fputs(i ? ", " : "", f);
    ts_json_string(f, d->var[i].path.text);
    fputs(": ", f);
    json_num(f, d->var[i].start);
  }
  fputs("},\n  \"at_bounds\": {", f);
  int first = 1;
  for (int i = 0; i < d->nvar; i++) {
    const char* b = at_bound(&d->var[i], r->x[i]);
    if (!b[0]) continue;
    fputs(first ? "" : ", ", f);
    ts_json_string(f, d->var[i].path.text);
    fprintf(f, ": \"%s\"", b);
    first = 0;
  }
  fprintf(f, "},\n  \"evaluations\": %d,\n  \"starts\": %d,\n  \"binding\": [", r->evaluations,
          r->starts);
  first = 1;
  for (int k = 0; k < r->ncon; k++) {
    if (!r->con[k].binding) continue;
    fputs(first ? "" : ", ", f);
    ts_json_string(f, r->con[k].name);
    first = 0;
  }
  fputs("],\n  \"constraints\": [", f);
  for (int k = 0; k < r->ncon; k++) {
    const ts_opt_constraint* c = &r->con[k];
    fputs(k ? ",\n    " : "\n    ", f);
    fputs("{\"name\": ", f);
    ts_json_string(f, c->name);
    fputs(", \"value\": ", f);
    json_num(f, c->value);
    fputs(", \"bound\": ", f);
    json_num(f, c->bound);
    fputs(", \"limit\": ", f);
    json_num(f, c->limit);
    fprintf(f, ", \"type\": \"%s\", \"excess\": ", c->lower ? "min" : "max");
    json_num(f, c->excess);
    fprintf(f, ", \"holds\": %s, \"binding\": %s}", c->holds ? "true" : "false",
            c->binding ? "true" : "false");
  }
  fputs(r->ncon ? "\n  ],\n  \"violated\": [" : "],\n  \"violated\": [", f);
  first = 1;
  for (int k = 0; k < r->ncon; k++) {
    if (r->con[k].holds) continue;
    fputs(first ? "" : ", ", f);
    ts_json_string(f, r->con[k].name);
    first = 0;
  }
  fputs("],\n", f);
  // the check JSON without its opening "{\n"
  rewind(tmp);
  int c0 = fgetc(tmp), c1 = fgetc(tmp);
  if (c0 != '{' || c1 != '\n') st = TS_ERR_INTERNAL;
  char buf[4096];
  size_t got;
  while (st == TS_OK && (got = fread(buf, 1, sizeof buf, tmp)) > 0) {
    if (fwrite(buf, 1, got, f) != got) st = TS_ERR_IO;
  }
  if (st == TS_OK && ferror(tmp)) st = TS_ERR_IO;
  fclose(tmp);
  if (st == TS_OK && ferror(f)) st = TS_ERR_IO;
  return st;
}

// the front: a table on stdout, -o CSV, --plot FILE
static int run_pareto(const ts_model* m, const ts_traj* tr, const ts_waypoints* task, double speed,
                      const ts_design* d, const ts_opt_settings* s, int points,
                      const char* out_path, const char* plot_path) {
  ts_opt_pareto_point pts[64];
  int n = 0;
  char err[1024];
  ts_status st = ts_opt_pareto(m, tr, task, speed, d, s, points, pts, &n, err, sizeof err);
  if (st != TS_OK) {
    if (st == TS_ERR_INPUT) {
      fprintf(stderr, "%s: error: the starting design cannot be evaluated: %s\n", d->source, err);
    } else {
      ts_cli_error("%s", err[0] ? err : ts_status_str(st));
    }
    return ts_cli_exit_code(st);
  }
  printf("pareto front of %s: mass against largest utilisation, %d searches (epsilon-constraint)\n",
         m->name, points);
  printf("%13s %11s %12s  %s\n", "mass_max (kg)", "mass (kg)", "utilisation", "design");
  for (int i = 0; i < n; i++) {
    char b[32];
    if (isinf(pts[i].mass_max)) {
      snprintf(b, sizeof b, "-");
    } else {
      snprintf(b, sizeof b, "%.6g", pts[i].mass_max);
    }
    if (!pts[i].feasible) {
      printf("%13s %11s %12s  no feasible design found under this bound\n", b, "-", "-");
      continue;
    }
    printf("%13s %11.6g %11.2f%% ", b, pts[i].mass, 100 * pts[i].util);
    for (int k = 0; k < d->nvar; k++) printf(" %s=%.6g", d->var[k].path.text, pts[i].x[k]);
    printf("%s\n", pts[i].dominated ? "  (dominated)" : "");
  }
  int nfeas = 0;
  for (int i = 0; i < n; i++) nfeas += pts[i].feasible;
  if (nfeas == 0) printf("no search found a feasible design\n");
  if (out_path) {
    ts_out out;
    if (ts_out_open(&out, out_path) != 0) return TS_EXIT_INPUT;
    fprintf(out.f, "mass_max,mass,utilization,feasible,dominated");
    for (int k = 0; k < d->nvar; k++) fprintf(out.f, ",%s", d->var[k].path.text);
    fputc('\n', out.f);
    for (int i = 0; i < n; i++) {
      char b[32];
      ts_fmt_double(b, pts[i].mass_max);
      fprintf(out.f, "%s,", isinf(pts[i].mass_max) ? "inf" : b);
      ts_fmt_double(b, pts[i].mass);
      fprintf(out.f, "%s,", b);
      ts_fmt_double(b, pts[i].util);
      fprintf(out.f, "%s,%d,%d", b, pts[i].feasible, pts[i].dominated);
      for (int k = 0; k < d->nvar; k++) {
        ts_fmt_double(b, pts[i].x[k]);
        fprintf(out.f, ",%s", b);
      }
      fputc('\n', out.f);
    }
    if (ferror(out.f)) return ts_out_fail(&out);
    if (ts_out_commit(&out) != 0) return TS_EXIT_INPUT;
  }
  if (plot_path && nfeas > 0) {
    double x[64], y[64];
    int k = 0;
    for (int i = 0; i < n; i++) {
      if (pts[i].dominated || !pts[i].feasible) continue;
      int at = k++;  // in increasing mass
      while (at > 0 && x[at - 1] > pts[i].mass) x[at] = x[at - 1], y[at] = y[at - 1], at--;
      x[at] = pts[i].mass, y[at] = 100 * pts[i].util;
    }
    ts_plot_series ser = {"non-dominated designs", x, y, (size_t)k};
    st = ts_plot_lines(plot_path, "Pareto front: mass against largest utilisation",
                       "mass of the links (kg)", "largest utilisation (%)", &ser, 1, NULL, 0, 860,
                       480);
    if (st != TS_OK) {
      ts_cli_error("%s: cannot write the plot: %s", plot_path, ts_status_str(st));
      return ts_cli_exit_code(st);
    }
  }
  return nfeas > 0 ? TS_EXIT_OK : TS_EXIT_LIMIT;
}

int ts_cmd_optimize(int argc, char** argv) {
  const char *pos[2] = {NULL, NULL}, *design_path = NULL, *out_path = NULL, *json_path = NULL;
  ts_cli_common o = ts_cli_common_defaults();
  const char *pareto = NULL, *points_s = NULL, *plot_path = NULL;
  const ts_cli_valued valued[] = {{"--design", &design_path},
                                  {"-o", &out_path},
                                  {"--json", &json_path},
                                  {"--pareto", &pareto},
                                  {"--points", &points_s},
                                  {"--plot", &plot_path},
                                  {NULL, NULL}};
  const ts_cli_spec spec = {usage,
                            "smg" TS_CLI_MODEL_OPTS,
                            valued,
                            NULL,
                            pos,
                            2,
                            "optimize needs MODEL, TRAJ and --design YAML"};
  int rc;
  if (ts_cli_parse(argc, argv, &spec, &o, &rc)) return rc;
  const char *model_path = pos[0], *traj_path = pos[1];
  if (!design_path) {
    ts_cli_error("optimize needs MODEL, TRAJ and --design YAML\n%s", ts_cli_help_hint(usage));
    return TS_EXIT_INPUT;
  }
  int points = 7;
  if (pareto && strcmp(pareto, "mass,utilization") != 0 &&
      strcmp(pareto, "utilization,mass") != 0) {
    ts_cli_error("--pareto takes mass,utilization (the one front there is), not '%s'", pareto);
    return TS_EXIT_INPUT;
  }
  if (points_s) {
    char* end = NULL;
    long v = strtol(points_s, &end, 10);
    if (!pareto || end == points_s || *end || v < 3 || v > 64) {
      ts_cli_error(pareto ? "--points must be a whole number from 3 to 64, not '%s'"
                          : "--points goes with --pareto (got '%s')",
                   points_s);
      return TS_EXIT_INPUT;
    }
    points = (int)v;
  }
  if ((plot_path && !pareto) || (pareto && json_path)) {
    ts_cli_error(plot_path ? "--plot goes with --pareto"
                           : "--pareto writes no --json (use -o CSV)");
    return TS_EXIT_INPUT;
  }
  int stdin_uses = (strcmp(model_path, "-") == 0) + (strcmp(traj_path, "-") == 0) +
                   (strcmp(design_path, "-") == 0);
  if (stdin_uses > 1) {
    ts_cli_error("only one of MODEL, TRAJ and --design can be '-' (standard input)");
    return TS_EXIT_INPUT;
  }

  char err[1024];
  ts_model* m = NULL;
  ts_traj* tr = NULL;
  ts_design* d = NULL;
  ts_waypoints* task = NULL;
  ts_opt* opt = NULL;
  eval_full before = {0}, after = {0};
  rc = ts_cli_load_model(&m, model_path, &o);
  if (rc != TS_EXIT_OK) return rc;
  // TRAJ: a trajectory CSV, or a waypoint spec (YAML) whose Cartesian waypoints are a task the
  // optimiser holds fixed, solving the joint trajectory again for every design
  ts_status st = ts_cli_load_traj_or_task(&tr, &task, traj_path, m, err, sizeof err);
  if (st == TS_OK) st = ts_design_load(&d, design_path, m, err, sizeof err);
  if (st != TS_OK) {
    fprintf(stderr, "%s\n", err);
    rc = ts_cli_exit_code(st);
    goto done;
  }
  if (!isnan(o.margin)) d->margin = o.margin;
  for (int i = 0; i < d->nvar; i++) {
    if (d->var[i].path.rule) {
      fprintf(stderr, "%s:%d:%d: warning: %s: %s\n", d->source, d->var[i].line, d->var[i].col,
              d->var[i].path.text, d->var[i].path.rule);
    }
  }
  for (int i = 0; i < d->nvar && !task; i++) {
    // a joint-space trajectory with a kinematic variable: the tool's path moves with the design
    const ts_path* p = &d->var[i].path;
    if (p->geometry) {
      fprintf(stderr,
              "%s:%d:%d: warning: %s changes the arm's geometry under a joint trajectory, which "
              "moves the tool's path with every design; to hold the task, give TRAJ as a "
              "waypoint spec with tool poses (README \"Cartesian waypoints\")\n",
              d->source, d->var[i].line, d->var[i].col, p->text);
      break;
    }
  }
  ts_traj_scale_speed(tr, o.speed);  // (a task's trajectory: scaled again after every solve)
  ts_opt_settings s = ts_opt_default_settings();
  s.method = o.method;
  if (pareto) {
    rc = run_pareto(m, tr, task, o.speed, d, &s, points, out_path, plot_path);
    goto done;
  }
  st = task ? ts_opt_create_task(&opt, m, task, o.speed, d, &s, err, sizeof err)
            : ts_opt_create(&opt, m, tr, d, &s, err, sizeof err);
  if (st != TS_OK) {
    if (st == TS_ERR_INPUT) {
      fprintf(stderr, "%s: error: the starting design cannot be evaluated: %s\n", d->source, err);
    } else {
      ts_cli_error("%s", err);
    }
    rc = ts_cli_exit_code(st);
    goto done;
  }
  ts_opt_result r;
  st = ts_opt_run(opt, &r);
  if (st != TS_OK) {
    ts_cli_error("the optimiser failed: %s", ts_status_str(st));
    rc = ts_cli_exit_code(st);
    goto done;
  }

  // every metric of the design before and after, as `check` reports them
  st = evaluate_full(&before, m, tr, o.method, d->margin);
  if (st == TS_OK) st = evaluate_full(&after, r.model, r.traj, o.method, d->margin);
  if (st != TS_OK) {
    ts_cli_error("evaluating the result failed: %s", ts_status_str(st));
    rc = ts_cli_exit_code(st);
    goto done;
  }
  int json_stdout = json_path && strcmp(json_path, "-") == 0;
  if (!json_stdout) print_summary(m, d, &r, &before, &after);
  if (json_path) {
    ts_check_result cr = {
        r.model, o.method, o.speed, d->margin, &after.arm, after.jm, after.jc, after.pass,
        NAN,     NULL,     NULL,    NULL,      NULL,       NULL,     NULL,     TS_SPEED_KEEP_DWELLS,
        NAN,     NAN,      NAN};
    ts_out out;
    if (ts_out_open(&out, json_path) != 0) {
      rc = TS_EXIT_INPUT;
      goto done;
    }
    if (write_json(out.f, d, &r, &cr) != TS_OK) {
      rc = ts_out_fail(&out);
      goto done;
    }
    if (ts_out_commit(&out) != 0) {
      rc = TS_EXIT_INPUT;
      goto done;
    }
  }
  if (out_path && r.feasible) {
    ts_out out;
    if (ts_out_open(&out, out_path) != 0) {
      rc = TS_EXIT_INPUT;
      goto done;
    }
    if (ts_model_write_yaml(r.model, out.f) != TS_OK) {
      rc = ts_out_fail(&out);
      goto done;
    }
    if (ts_out_commit(&out) != 0) {
      rc = TS_EXIT_INPUT;
      goto done;
    }
  } else if (out_path && !json_stdout) {
    printf("no model written to %s: the design is not feasible\n", out_path);
  }
  rc = r.feasible ? TS_EXIT_OK : TS_EXIT_LIMIT;

done:
  free(before.jm), free(before.jc), free(after.jm), free(after.jc);
  ts_opt_destroy(opt);
  ts_design_destroy(d);
  ts_waypoints_destroy(task);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
  return rc;
}
