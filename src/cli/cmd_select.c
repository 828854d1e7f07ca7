// torquesize select MODEL TRAJ --catalog CSV [-o YAML] [--by mass|price] [--margin F]
//                   [--speed S] [--method le|rne]
#define _POSIX_C_SOURCE 200809L  // strtok_r
#include <fnmatch.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_run.h"
#include "cli_util.h"
#include "text_util.h"

static const char* usage =
    "usage: torquesize select MODEL TRAJ --catalog CSV [-o YAML] [--by mass|price]\n"
    "                         [--margin F] [--speed S] [--method le|rne]\n"
    "       torquesize select MODEL TRAJ --gears CSV|DIR --motors CSV|DIR [-o YAML]\n"
    "                         [--budget YAML] [--json FILE] [--only JOINT:KEY=VALUE,...]\n"
    "                         [--masses-included] [--margin F] [--speed S] [--method le|rne]\n"
    "\n"
    "Picks for each joint the lightest (or cheapest) catalogue actuator of its type whose peak,\n"
    "continuous and speed ratings hold with the margin, counting the actuators' own masses and\n"
    "rotor inertias; re-checks the result. Exit 0 when every joint has one, 1 when some joint\n"
    "has none (the closest candidate and its shortfall are shown), 2 for bad input.\n"
    "With --gears and --motors it picks a gear and a motor per joint together: the lightest pair\n"
    "that passes every drive-train limit (gear, gear unit's bearing, motor, drive).\n"
    "\n"
    "  --catalog CSV    the actuator catalogue (see data/actuators/)\n"
    "  --gears PATH     a gear catalogue, or a folder of them (data/gears/)\n"
    "  --motors PATH    a motor catalogue, or a folder of them (data/motors/)\n"
    "  --budget YAML    the gears' required life and the windings' ambient (with --gears)\n"
    "  --json FILE      the choice and every pair considered, with its binding limit and use\n"
    "  --only J:K=V,..  restrict joints matching the glob J: K is type (a gear type), gear or\n"
    "                   motor (a glob on the catalogue name); may be given more than once\n"
    "  --masses-included  the model's link masses already hold the drives: the parts' masses\n"
    "                   rank the pairs but are not added\n"
    "  -o YAML          write the model with the chosen actuators (only when all fit)\n"
    "  --by mass|price|inertia_ratio  what to minimise (default mass; inertia_ratio, the load\n"
    "                   to reflected rotor inertia, with --gears and --motors)\n"
    "  --margin F       required headroom in [0, 1) (default 0)\n"
    "  --speed S        run the trajectory S times faster\n"
    "  --method le|rne  dynamics method (default le)\n"
    "\n" TS_CLI_MODEL_USAGE;

static const char* unit_of(const ts_joint* j, int k) {
  if (k == 2) return j->type == TS_JOINT_PRISMATIC ? "m/s" : "rad/s";
  return ts_joint_effort_unit(j->type);
}

// a selection that failed: the message and the exit code
static int selection_failed(ts_status st, const char* traj_path, double speed) {
  if (st == TS_ERR_INPUT) {
    fprintf(stderr, "%s: error: at --speed %g the times are no longer finite and increasing\n",
            traj_path, speed);
    return TS_EXIT_INPUT;
  }
  ts_cli_error("selection failed: %s", ts_status_str(st));
  return ts_cli_exit_code(st);
}

// a model written to path (or nothing when path is NULL); the exit code
static int write_model(const ts_model* m, const char* path) {
  if (!path) return TS_EXIT_OK;
  ts_out out;
  if (ts_out_open(&out, path) != 0) return TS_EXIT_INPUT;
  if (ts_model_write_yaml(m, out.f) != TS_OK) return ts_out_fail(&out);
  return ts_out_commit(&out) == 0 ? TS_EXIT_OK : TS_EXIT_INPUT;
}

// a limit's name as the selection shows it: the joint's own (lumped) limits say so
static void limit_label(char* b, size_t sz, ts_limit k) {
  if (k >= TS_LIMIT_COUNT) {
    snprintf(b, sz, "-");
  } else if (k < TS_LIMIT_LUMPED) {
    snprintf(b, sz, "joint's %s", ts_limit_name(k));
  } else {
    snprintf(b, sz, "%s", ts_limit_name(k));
  }
}

// --only JOINT:KEY=VALUE[,KEY=VALUE]: into f (the strings point into text, which is modified)
static int parse_only(char* text, ts_parts_filter* f) {
  memset(f, 0, sizeof *f);
  f->type = TS_GEAR_NONE;
  char* colon = strchr(text, ':');
  if (!colon || colon == text) {
    ts_cli_error("--only %s: give JOINT:KEY=VALUE (KEY type, gear or motor)", text);
    return -1;
  }
  *colon = '\0';
  f->joint = text;
  char* save = NULL;
  for (char* kv = strtok_r(colon + 1, ",", &save); kv; kv = strtok_r(NULL, ",", &save)) {
    char* eq = strchr(kv, '=');
    if (!eq || eq == kv || !eq[1]) {
      ts_cli_error("--only %s: '%s' is not KEY=VALUE", text, kv);
      return -1;
    }
    *eq = '\0';
    const char* v = eq + 1;
    if (strcmp(kv, "type") == 0) {
      for (int t = TS_GEAR_NONE + 1; t < TS_GEAR_COUNT; t++) {
        if (strcmp(v, ts_gear_type_name((ts_gear_type)t)) == 0) f->type = (ts_gear_type)t;
      }
      if (f->type == TS_GEAR_NONE) {
        ts_cli_error(
            "--only %s: type must be strain_wave, planetary, cycloidal, belt or direct, got '%s'",
            text, v);
        return -1;
      }
    } else if (strcmp(kv, "gear") == 0) {
      f->gear = v;
    } else if (strcmp(kv, "motor") == 0) {
      f->motor = v;
    } else {
      ts_cli_error("--only %s: unknown key '%s' (type, gear or motor)", text, kv);
      return -1;
    }
  }
  return 0;
}

static void json_pair(FILE* f, const ts_parts* p, int g, int mo) {
  if (g < 0) {
    fputs("null", f);
    return;
  }
  fputs("{\"gear\": ", f);
  ts_json_string(f, p->gears[g].name);
  fputs(", \"motor\": ", f);
  ts_json_string(f, p->motors[mo].name);
  fputc('}', f);
}

static void json_num(FILE* f, double x) {
  if (isfinite(x)) {
    fprintf(f, "%.17g", x);
  } else {
    fputs("null", f);
  }
}

static void json_limit(FILE* f, ts_limit l) {
  if (l < TS_LIMIT_COUNT) {
    ts_json_string(f, ts_limit_name(l));
  } else {
    fputs("null", f);
  }
}

// the choice and every candidate, as JSON
static ts_status write_parts_json(FILE* f, const ts_model* m, const ts_parts* p,
                                  const ts_parts_selection* sel, double margin) {
  fputs("{\"model\": ", f);
  ts_json_string(f, m->name);
  fputs(", \"margin\": ", f);
  json_num(f, margin);
  fprintf(f,
          ", \"passes\": %d, \"all_fit\": %s,\n \"units\": {\"mass\": \"kg\", "
          "\"utilization\": \"share of the limit\"},\n \"joints\": [\n",
          sel->passes, sel->all_fit ? "true" : "false");
  for (int i = 0; i < m->n; i++) {
    const ts_parts_choice* c = &sel->joint[i];
    fputs("  {\"name\": ", f);
    ts_json_string(f, m->joints[i].name);
    fputs(", \"chosen\": ", f);
    json_pair(f, p, c->gear, c->motor);
    fprintf(f, ", \"fits\": %s, \"utilization\": ", c->fits ? "true" : "false");
    json_num(f, c->max_util);
    fputs(", \"binding\": ", f);
    json_limit(f, c->binding);
    fputs(", \"mass\": ", f);
    json_num(f, c->mass);
    fputs(", \"runner_up\": ", f);
    json_pair(f, p, c->runner_gear, c->runner_motor);
    fprintf(f, ", \"considered\": %d, \"passing\": %d,\n   \"candidates\": [", c->candidates,
            c->passing);
    for (int k = 0; k < sel->n_cand[i]; k++) {
      const ts_parts_candidate* x = &sel->cand[i][k];
      fputs(k ? ",\n    " : "\n    ", f);
      fputs("{\"gear\": ", f);
      ts_json_string(f, p->gears[x->gear].name);
      fputs(", \"motor\": ", f);
      ts_json_string(f, p->motors[x->motor].name);
      fputs(", \"utilization\": ", f);
      json_num(f, x->max_util);
      fputs(", \"binding\": ", f);
      json_limit(f, x->binding);
      fputs(", \"mass\": ", f);
      json_num(f, x->mass);
      fprintf(f, ", \"pass\": %s}", x->pass ? "true" : "false");
    }
    fprintf(f, "]}%s\n", i + 1 < m->n ? "," : "");
  }
  fputs(" ]\n}\n", f);
  return ferror(f) ? TS_ERR_IO : TS_OK;
}

// select --gears --motors
static int select_parts(const ts_model* m, ts_traj* tr, const ts_cli_common* o, const char* gears,
                        const char* motors, const char* budget_path, const char* traj_path,
                        const char* out_path, const char* json_path, const ts_parts_options* popt) {
  ts_parts_selection sel;
  memset(&sel, 0, sizeof sel);
  char err[1024];
  ts_parts* parts = ts_parts_create();
  ts_budget* budget = NULL;
  ts_model* chosen = NULL;
  int rc = TS_EXIT_OK;
  if (!parts) {
    ts_cli_error("out of memory");
    return TS_EXIT_INTERNAL;
  }
  ts_status st = ts_parts_load_gears(parts, gears, err, sizeof err);
  if (st == TS_OK) st = ts_parts_load_motors(parts, motors, err, sizeof err);
  if (st != TS_OK) {
    fprintf(stderr, "%s\n", err);
    rc = ts_cli_exit_code(st);
    goto done;
  }
  if ((rc = ts_cli_load_budget(&budget, budget_path, m)) != TS_EXIT_OK) goto done;
  for (int k = 0; popt && k < popt->n_filters; k++) {
    const char* g = popt->filters[k].joint;
    int hit = 0;
    for (int i = 0; i < m->n && !hit; i++) hit = fnmatch(g, m->joints[i].name, 0) == 0;
    if (!hit) {
      char names[512] = "";
      size_t nl = 0;
      for (int i = 0; i < m->n && nl < sizeof names; i++) {
        nl += (size_t)snprintf(names + nl, sizeof names - nl, "%s%s", i ? ", " : "",
                               m->joints[i].name);
      }
      ts_cli_error("--only %s:...: no joint of the model matches '%s' (its joints: %s)", g, g,
                   names);
      rc = TS_EXIT_INPUT;
      goto done;
    }
  }
  double margin = ts_cli_margin(o, budget);
  st = ts_select_parts_with(m, tr, o->method, parts, budget, margin, popt, &chosen, &sel);
  if (st != TS_OK) {
    rc = selection_failed(st, traj_path, o->speed);
    goto done;
  }
  const int W = ts_cli_name_width(m);
  printf("%-*s %-24s %-34s %7s  %-26s %8s  %s\n", W, "joint", "gear", "motor", "use", "binding",
         "mass", "runner-up");
  double total = 0;
  for (int i = 0; i < m->n; i++) {
    const ts_parts_choice* c = &sel.joint[i];
    const ts_joint* j = &m->joints[i];
    if (c->gear < 0) {
      printf("%-*s (no gear and motor pair to consider)\n", W, j->name);
      continue;
    }
    char runner[160] = "-";
    if (c->runner_gear >= 0) {
      snprintf(runner, sizeof runner, "%s + %s", parts->gears[c->runner_gear].name,
               parts->motors[c->runner_motor].name);
    }
    char bind[48];
    limit_label(bind, sizeof bind, c->binding);
    char mass[24];
    snprintf(mass, sizeof mass, "%.2fkg%s", c->mass, c->mass_unknown ? "+?" : "");
    printf("%-*s %-24s %-34s %6.1f%%  %-26s %9s  %s%s\n", W, j->name, parts->gears[c->gear].name,
           parts->motors[c->motor].name, 100 * c->max_util, bind, mass, runner,
           c->fits ? "" : "  (does not pass: the closest pair)");
    total += c->mass;
  }
  int unknown_mass = 0;
  for (int i = 0; i < m->n; i++) unknown_mass |= sel.joint[i].mass_unknown;
  printf("gears and motors: %.2f kg%s; %d pass%s from the tip to the base\n", total,
         unknown_mass ? " and the masses a catalogue does not give (+?)" : "", sel.passes,
         sel.passes == 1 ? "" : "es");
  // per joint: the pairs judged, what the chosen parts leave unchecked, and why a joint fails
  for (int i = 0; i < m->n; i++) {
    const ts_parts_choice* c = &sel.joint[i];
    const char* jn = m->joints[i].name;
    if (c->candidates == 0) {
      printf("%s: no pair to consider (%s)\n", jn,
             popt && popt->n_filters ? "the --only filters leave no gear or motor for it"
                                     : "no gear of a type it can take (a prismatic joint takes "
                                       "belts), or no motor with a known continuous capability");
      continue;
    }
    if (c->unchecked) {
      printf("%s: not checked, the catalogue gives no rating:", jn);
      for (int k = 0; k < TS_LIMIT_COUNT; k++) {
        if (c->unchecked & (1u << k)) printf(" %s", ts_limit_name((ts_limit)k));
      }
      printf("\n");
    }
    if (!c->fits && c->binding == TS_LIMIT_SPEED) {
      printf(
          "%s: its own %s limit (the model's, not a part's) fails at %.1f%%: no gear and "
          "motor can change that\n",
          jn, ts_limit_name(c->binding), 100 * c->max_util);
    } else if (!c->fits && c->binding < TS_LIMIT_LUMPED) {
      printf(
          "%s: its own %s limit (the model's, not a part's) fails at %.1f%% with the closest "
          "pair (its rotor's reflected inertia counts there)\n",
          jn, ts_limit_name(c->binding), 100 * c->max_util);
    } else if (!c->fits && c->gear >= 0) {
      printf("%s: nothing passes; the closest pair, %s + %s, is at %.1f%% of %s (%.1f%% allowed)\n",
             jn, parts->gears[c->gear].name, parts->motors[c->motor].name, 100 * c->max_util,
             ts_limit_name(c->binding), 100 * (1 - margin));
    }
  }
  if (json_path) {
    ts_out jo;
    if (ts_out_open(&jo, json_path) != 0) {
      rc = TS_EXIT_INPUT;
      goto done;
    }
    if (write_parts_json(jo.f, m, parts, &sel, margin) != TS_OK) {
      rc = ts_out_fail(&jo);
      goto done;
    }
    if (ts_out_commit(&jo) != 0) {
      rc = TS_EXIT_INPUT;
      goto done;
    }
  }
  if (!sel.all_fit) {
    printf("FAIL: no selection passes every limit with margin %g\n", margin);
    rc = TS_EXIT_LIMIT;
    goto done;
  }
  printf("PASS: re-checked with the chosen parts in the model, margin %g\n", margin);
  rc = write_model(chosen, out_path);
done:
  ts_parts_selection_free(&sel);
  ts_model_destroy(chosen);
  ts_budget_destroy(budget);
  ts_parts_destroy(parts);
  return rc;
}

int ts_cmd_select(int argc, char** argv) {
  // --only may repeat: take them out before the common parser sees the rest
  ts_parts_filter filters[32];
  int nf = 0, masses_included = 0;
  char* args[256];
  int na = 0;
  for (int k = 0; k < argc && na < 256; k++) {
    if (strcmp(argv[k], "--only") == 0) {
      if (k + 1 >= argc) {
        ts_cli_error("--only needs JOINT:KEY=VALUE");
        return TS_EXIT_INPUT;
      }
      if (nf == 32) {
        ts_cli_error("at most 32 --only filters");
        return TS_EXIT_INPUT;
      }
      if (parse_only(argv[++k], &filters[nf++]) != 0) return TS_EXIT_INPUT;
      continue;
    }
    args[na++] = argv[k];
  }
  argc = na, argv = args;
  const char *pos[2] = {NULL, NULL}, *cat_path = NULL, *out_path = NULL;
  const char *gears_path = NULL, *motors_path = NULL, *budget_path = NULL, *json_path = NULL;
  ts_cli_common o = ts_cli_common_defaults();
  const ts_cli_valued valued[] = {{"--catalog", &cat_path},
                                  {"-o", &out_path},
                                  {"--gears", &gears_path},
                                  {"--motors", &motors_path},
                                  {"--budget", &budget_path},
                                  {"--json", &json_path},
                                  {NULL, NULL}};
  const ts_cli_flag flags[] = {{"--masses-included", &masses_included}, {NULL, NULL}};
  const ts_cli_spec spec = {usage,
                            "smgb" TS_CLI_MODEL_OPTS,
                            valued,
                            flags,
                            pos,
                            2,
                            "select needs MODEL, TRAJ and --catalog CSV"};
  int rc;
  if (ts_cli_parse(argc, argv, &spec, &o, &rc)) return rc;
  const char *model_path = pos[0], *traj_path = pos[1];
  int parts_mode = gears_path || motors_path;
  if (parts_mode && (!gears_path || !motors_path || cat_path)) {
    ts_cli_error("select takes --gears and --motors together, without --catalog\n%s",
                 ts_cli_help_hint(usage));
    return TS_EXIT_INPUT;
  }
  if (!parts_mode && !cat_path) {
    ts_cli_error("select needs MODEL, TRAJ and --catalog CSV (or --gears and --motors)\n%s",
                 ts_cli_help_hint(usage));
    return TS_EXIT_INPUT;
  }
  if (!parts_mode && o.by == TS_SELECT_INERTIA) {
    ts_cli_error("--by inertia_ratio goes with --gears and --motors");
    return TS_EXIT_INPUT;
  }
  if (!parts_mode && (budget_path || json_path || nf || masses_included)) {
    ts_cli_error("--budget, --json, --only and --masses-included go with --gears and --motors");
    return TS_EXIT_INPUT;
  }
  if (parts_mode) {
    ts_model* pm = NULL;
    ts_traj* ptr = NULL;
    char perr[1024];
    rc = ts_cli_load_model(&pm, model_path, &o);
    if (rc != TS_EXIT_OK) return rc;
    ts_status pst = ts_traj_load(&ptr, traj_path, pm, perr, sizeof perr);
    if (pst != TS_OK) {
      fprintf(stderr, "%s\n", perr);
      ts_model_destroy(pm);
      return ts_cli_exit_code(pst);
    }
    ts_traj_scale_speed(ptr, o.speed);
    if (o.by == TS_SELECT_PRICE) {
      ts_cli_error(
          "--by price: the gear and motor catalogues have no prices (--by mass or "
          "inertia_ratio)");
      ts_traj_destroy(ptr);
      ts_model_destroy(pm);
      return TS_EXIT_INPUT;
    }
    ts_parts_options popt = {filters, nf, masses_included, o.by};
    rc = select_parts(pm, ptr, &o, gears_path, motors_path, budget_path, traj_path, out_path,
                      json_path, &popt);
    ts_traj_destroy(ptr);
    ts_model_destroy(pm);
    return rc;
  }

  char err[1024];
  ts_model* m = NULL;
  ts_model* chosen = NULL;
  ts_traj* tr = NULL;
  ts_catalog* cat = NULL;
  rc = ts_cli_load_model(&m, model_path, &o);
  if (rc != TS_EXIT_OK) return rc;
  ts_status st = ts_catalog_load(&cat, cat_path, err, sizeof err);
  if (st == TS_OK) st = ts_traj_load(&tr, traj_path, m, err, sizeof err);
  if (st != TS_OK) {
    fprintf(stderr, "%s\n", err);
    rc = ts_cli_exit_code(st);
    goto done;
  }
  double speed = o.speed, margin = ts_cli_margin(&o, NULL);
  ts_select_by by = o.by;
  ts_traj_scale_speed(tr, speed);
  ts_selection sel;
  if (ts_cli_check_priced(cat, by) != 0) {
    rc = TS_EXIT_INPUT;
    goto done;
  }
  st = ts_select(m, tr, o.method, cat, by, margin, &chosen, &sel);
  if (st != TS_OK) {
    rc = selection_failed(st, traj_path, speed);
    goto done;
  }

  const int W = ts_cli_name_width(m);
  printf("%-*s %-22s %8s %8s %8s %8s %9s\n", W, "joint", "actuator", "peak", "rms", "speed", "mass",
         "price");
  double total_mass = 0, total_price = 0;
  int unpriced = 0;
  for (int i = 0; i < m->n; i++) {
    const ts_select_joint* s = &sel.joint[i];
    const ts_joint* j = &m->joints[i];
    if (s->best < 0) {
      printf("%-*s (no %s actuator in the catalogue)\n", W, j->name,
             j->type == TS_JOINT_PRISMATIC ? "prismatic" : "revolute");
      continue;
    }
    const ts_catalog_entry* e = &cat->entries[s->best];
    double lim[3] = {e->peak, e->continuous, e->max_speed};
    char price[32] = "-";
    if (!isnan(e->price)) snprintf(price, sizeof price, "%.0f", e->price);
    printf("%-*s %-22s %7.1f%% %7.1f%% %7.1f%% %6.2fkg %9s%s\n", W, j->name, e->name,
           100 * s->value[0] / lim[0], 100 * s->value[1] / lim[1], 100 * s->value[2] / lim[2],
           e->mass, price, s->entry < 0 ? "  (does not hold)" : "");
    total_mass += e->mass;
    if (isnan(e->price)) {
      unpriced++;
    } else {
      total_price += e->price;
    }
  }
  printf("actuators: %.2f kg", total_mass);
  if (unpriced < m->n)
    printf(", %.0f USD%s", total_price, unpriced ? " (some without a price)" : "");
  printf("; %d pass%s from the tip to the base\n", sel.passes, sel.passes == 1 ? "" : "es");
  for (int i = 0; i < m->n; i++) {
    const ts_select_joint* s = &sel.joint[i];
    if (s->entry >= 0 || s->best < 0) continue;
    const ts_joint* j = &m->joints[i];
    static const char* req[3] = {"peak", "continuous", "max_speed"};
    printf(
        "%s: nothing in %s holds: the closest, %s, has %s %.4g %s where %.4g %s is needed "
        "(short by %.1f%%)\n",
        j->name, cat->path, cat->entries[s->best].name, req[s->binding], s->have,
        unit_of(j, s->binding), s->need, unit_of(j, s->binding), 100 * (s->need / s->have - 1));
  }
  if (!sel.all_fit) {
    printf("FAIL: no selection holds every limit with margin %g\n", margin);
    rc = TS_EXIT_LIMIT;
    goto done;
  }
  printf("PASS: re-checked with the chosen actuators in the model, margin %g\n", margin);
  rc = write_model(chosen, out_path);
done:
  ts_model_destroy(chosen);
  ts_catalog_destroy(cat);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
  return rc;
}
