// torquesize worst MODEL [--speeds V...] [--accelerations A...] [--json FILE]
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_run.h"
#include "cli_util.h"
#include "text_util.h"

static const char* usage =
    "usage: torquesize worst MODEL [--speeds V...] [--accelerations A...] [--json FILE]\n"
    "                        [--actuators YAML] [--tip LINK] [--effort-as peak|continuous]\n"
    "\n"
    "The worst case of each joint before any trajectory exists, for sizing brakes and gears.\n"
    "Holding torque: the largest |G_i(q) + k_i (q_i - q_rest)| (gravity with the payload, and the\n"
    "joint's spring) over the joint ranges (a revolute joint without a range: [-180, 180] deg; a\n"
    "prismatic joint needs one), and the pose where it occurs. With --speeds and/or\n"
    "--accelerations also the largest |tau_i| of the full inverse dynamics (rotor inertia,\n"
    "friction, springs) over every state with q in the ranges, |qd_j| <= V_j, |qdd_j| <= A_j:\n"
    "tau is linear in qdd, so max over qdd is |b_i(q, qd)| + sum_j |M_ij + N^2 Jm delta_ij| A_j\n"
    "exactly, and q, qd are searched. Each value says how it was found: constant (it depends on\n"
    "no joint), closed-form (one angle: a cos q + b sin q + c), grid (one or two variables: a\n"
    "dense grid, then a local polish) or global (NLopt DIRECT-L and a Halton sample, then\n"
    "LN_BOBYQA); every search is deterministic. Exit 0, or 1 when a worst torque exceeds the\n"
    "joint's peak (actuator peak) or a holding torque its brake (brake holding_torque x gear\n"
    "ratio), 2 for bad input.\n"
    "\n"
    "  --speeds V...          the largest |qd| per joint (rad/s, m/s): one value for every joint "
    "or\n"
    "                         one per joint, separated by blanks or commas (default 0)\n"
    "  --accelerations A...   the largest |qdd| per joint (rad/s^2, m/s^2), likewise (default 0)\n"
    "  --json FILE            the results as JSON ('-' for standard output, instead of the table)\n"
    "\n" TS_CLI_MODEL_USAGE;

// a list of numbers: blank-separated arguments, each possibly comma-separated
typedef struct num_list {
  int given, count;
  double v[TS_MAX_DOF];
  const char* name;
} num_list;

// read the numbers of one argument into L; 1 when it is not a list of numbers
static int read_numbers(const char* s, num_list* L) {
  if (!*s) return 1;
  for (const char* c = s; *c; c++) {
    if (!strchr("0123456789.eE+-,", *c)) return 1;
  }
  const char* p = s;
  while (*p) {
    char* end;
    errno = 0;
    double x = strtod(p, &end);
    if (end == p || errno || (*end && *end != ',')) return 1;
    if (L->count < TS_MAX_DOF) L->v[L->count] = x;
    L->count++;
    p = *end ? end + 1 : end;
    if (*end && !*p) return 1;  // a trailing comma
  }
  return 0;
}

// the bounds for the model's n joints: one value for all or one each, >= 0
static int bounds_for(const num_list* L, int n, double* out, const char* unit) {
  if (!L->given) {
    for (int k = 0; k < n; k++) out[k] = 0;
    return 0;
  }
  if (L->count != 1 && L->count != n) {
    ts_cli_error("%s: %d value%s given; give one for every joint or one per joint (%d)", L->name,
                 L->count, L->count == 1 ? "" : "s", n);
    return -1;
  }
  for (int k = 0; k < n; k++) {
    double x = L->v[L->count == 1 ? 0 : k];
    if (!(x >= 0) || !isfinite(x)) {
      ts_cli_error("%s: %g is not a bound on |%s|: give a finite number >= 0", L->name, x, unit);
      return -1;
    }
    out[k] = x;
  }
  return 0;
}

static void print_vec(FILE* f, const double* v, int n) {
  fputc('[', f);
  for (int k = 0; k < n; k++) fprintf(f, "%s%.5g", k ? ", " : "", fabs(v[k]) < 5e-13 ? 0.0 : v[k]);
  fputc(']', f);
}

static void json_vec(FILE* f, const double* v, int n) {
  char b[32];
  fputc('[', f);
  for (int k = 0; k < n; k++) fprintf(f, "%s%s", k ? ", " : "", ts_fmt_shortest(b, v[k]));
  fputc(']', f);
}

static void json_num(FILE* f, double x) {
  char b[32];
  fputs(isfinite(x) ? ts_fmt_shortest(b, x) : "null", f);
}

// use of a limit as text ("57.6%" or "-")
static void use_text(char* out, size_t sz, double value, double limit) {
  if (isnan(limit)) {
    snprintf(out, sz, "-");
  } else {
    snprintf(out, sz, "%.1f%%", 100 * value / limit);
  }
}

static int within(double value, double limit) { return isnan(limit) || value <= limit; }

static void write_json(FILE* f, const ts_model* m, const double* lohi, const ts_worst_joint* h,
                       const ts_worst_check* wc, const ts_worst_joint* d, const double* V,
                       const double* A, int pass) {
  int n = m->n;
  fputs("{\n  \"model\": ", f);
  ts_json_string(f, m->name);
  fputs(",\n  \"holding\": [\n", f);
  for (int i = 0; i < n; i++) {
    const ts_joint* j = &m->joints[i];
    fputs("    {\"name\": ", f);
    ts_json_string(f, j->name);
    fprintf(f, ", \"unit\": \"%s\", \"range\": ", ts_joint_effort_unit(j->type));
    json_vec(f, &lohi[2 * i], 2);
    fputs(", \"value\": ", f);
    json_num(f, h[i].value);
    fputs(", \"tau\": ", f);
    json_num(f, h[i].tau);
    fputs(", \"q\": ", f);
    json_vec(f, h[i].q, n);
    fprintf(f, ",\n     \"method\": \"%s\", \"vars\": %d, \"evaluations\": %d, \"limits\": {",
            ts_worst_method_name(h[i].method), h[i].vars, h[i].evaluations);
    static const char* const keys[TS_WORST_LIMIT_COUNT] = {"peak", "gear_peak", "brake"};
    for (int k = 0; k < TS_WORST_LIMIT_COUNT; k++) {
      fprintf(f, "%s\"%s\": ", k ? ", " : "", keys[k]);
      json_num(f, wc[i].limit[k]);
    }
    fprintf(f, "}, \"pass\": %s}%s\n", wc[i].ok ? "true" : "false", i + 1 < n ? "," : "");
  }
  fputs("  ],\n  \"dynamic\": ", f);
  if (!d) {
    fputs("null", f);
  } else {
    fputs("{\"speeds\": ", f);
    json_vec(f, V, n);
    fputs(", \"accelerations\": ", f);
    json_vec(f, A, n);
    fputs(", \"joints\": [\n", f);
    for (int i = 0; i < n; i++) {
      const ts_joint* j = &m->joints[i];
      fputs("    {\"name\": ", f);
      ts_json_string(f, j->name);
      fputs(", \"value\": ", f);
      json_num(f, d[i].value);
      fputs(", \"tau\": ", f);
      json_num(f, d[i].tau);
      fputs(", \"q\": ", f);
      json_vec(f, d[i].q, n);
      fputs(", \"qd\": ", f);
      json_vec(f, d[i].qd, n);
      fputs(", \"qdd\": ", f);
      json_vec(f, d[i].qdd, n);
      fprintf(f, ",\n     \"method\": \"%s\", \"vars\": %d, \"evaluations\": %d, \"peak\": ",
              ts_worst_method_name(d[i].method), d[i].vars, d[i].evaluations);
      json_num(f, j->act.peak);
      fprintf(f, ", \"pass\": %s}%s\n", within(d[i].value, j->act.peak) ? "true" : "false",
              i + 1 < n ? "," : "");
    }
    fputs("  ]}", f);
  }
  fprintf(f, ",\n  \"pass\": %s\n}\n", pass ? "true" : "false");
}

int ts_cmd_worst(int argc, char** argv) {
  // --speeds and --accelerations take one or more arguments: read them here, and hand the rest
  // to the common parser
  num_list sp = {0, 0, {0}, "--speeds"}, ac = {0, 0, {0}, "--accelerations"};
  char** rest = malloc(((size_t)argc + 1) * sizeof *rest);
  if (!rest) {
    ts_cli_error("out of memory");
    return TS_EXIT_INTERNAL;
  }
  int nrest = 0;
  for (int i = 0; i < argc; i++) {
    num_list* L = strcmp(argv[i], "--speeds") == 0          ? &sp
                  : strcmp(argv[i], "--accelerations") == 0 ? &ac
                                                            : NULL;
    if (!L || i == 0) {
      rest[nrest++] = argv[i];
      continue;
    }
    if (L->given) {
      ts_cli_error("%s given twice\n%s", L->name, ts_cli_help_hint(usage));
      free(rest);
      return TS_EXIT_INPUT;
    }
    L->given = 1;
    while (i + 1 < argc) {
      num_list t = *L;
      if (read_numbers(argv[i + 1], &t) != 0) break;
      *L = t;
      i++;
    }
    if (L->count == 0) {
      ts_cli_error("%s needs one or more numbers\n%s", L->name, ts_cli_help_hint(usage));
      free(rest);
      return TS_EXIT_INPUT;
    }
  }
  rest[nrest] = NULL;
  const char *pos[1] = {NULL}, *json_path = NULL;
  ts_cli_common o = ts_cli_common_defaults();
  const ts_cli_valued valued[] = {{"--json", &json_path}, {NULL, NULL}};
  const ts_cli_spec spec = {usage, TS_CLI_MODEL_OPTS, valued, NULL, pos, 1, "worst needs MODEL"};
  int rc;
  if (ts_cli_parse(nrest, rest, &spec, &o, &rc)) {
    free(rest);
    return rc;
  }
  free(rest);
  ts_model* m = NULL;
  rc = ts_cli_load_model(&m, pos[0], &o);
  if (rc != TS_EXIT_OK) return rc;
  int n = m->n, dynamic = sp.given || ac.given;
  double V[TS_MAX_DOF], A[TS_MAX_DOF], lohi[2 * TS_MAX_DOF];
  ts_worst* W = NULL;
  ts_worst_joint* h = calloc((size_t)n, sizeof *h);
  ts_worst_joint* d = dynamic ? calloc((size_t)n, sizeof *d) : NULL;
  if (!h || (dynamic && !d)) {
    ts_cli_error("out of memory");
    rc = TS_EXIT_INTERNAL;
    goto done;
  }
  if (bounds_for(&sp, n, V, "qd") != 0 || bounds_for(&ac, n, A, "qdd") != 0) {
    rc = TS_EXIT_INPUT;
    goto done;
  }
  char err[512];
  ts_status st = ts_worst_create(&W, m, NULL, err, sizeof err);
  if (st == TS_OK) st = ts_worst_holding(W, h);
  if (st == TS_OK && dynamic) st = ts_worst_dynamic(W, d, V, A);
  if (st != TS_OK) {
    if (st == TS_ERR_INPUT) {
      fprintf(stderr, "%s: error: %s\n", pos[0], err);
    } else {
      ts_cli_error("the worst-case search failed: %s", ts_status_str(st));
    }
    rc = ts_cli_exit_code(st);
    goto done;
  }
  for (int i = 0; i < n; i++) (void)ts_worst_range(&m->joints[i], &lohi[2 * i]);

  // the verdict: holding torques against the peak and the brake, dynamic ones against the peak
  ts_worst_check wc[TS_MAX_DOF];
  int pass = ts_worst_check_limits(m, NULL, 0.0, h, wc);
  for (int i = 0; dynamic && i < n; i++) pass &= within(d[i].value, m->joints[i].act.peak);
  int json_stdout = json_path && strcmp(json_path, "-") == 0;
  if (!json_stdout) {
    int wn = ts_cli_name_width(m);
    printf(
        "worst holding torque of %s over the joint ranges (gravity, payload, springs; at rest)\n",
        m->name);
    printf("%-*s  %-18s  %12s %-4s  %8s  %8s  %9s  %-6s  %-11s  %s\n", wn, "joint", "range",
           "holding", "", "peak use", "gear use", "brake use", "status", "method",
           "pose q (rad, m)");
    for (int i = 0; i < n; i++) {
      const ts_joint* j = &m->joints[i];
      char range[48], use[TS_WORST_LIMIT_COUNT][16];
      int rev = j->type == TS_JOINT_REVOLUTE;
      double s = rev ? 180 / 3.14159265358979323846 : 1;
      snprintf(range, sizeof range, "[%.4g, %.4g] %s", lohi[2 * i] * s, lohi[2 * i + 1] * s,
               rev ? "deg" : "m");
      for (int k = 0; k < TS_WORST_LIMIT_COUNT; k++) {
        use_text(use[k], sizeof use[k], h[i].value, wc[i].limit[k]);
      }
      printf("%-*s  %-18s  %12.6g %-4s  %8s  %8s  %9s  %-6s  %-11s  ", wn, j->name, range,
             h[i].value, ts_joint_effort_unit(j->type), use[0], use[1], use[2],
             wc[i].ok ? "pass" : "FAIL", ts_worst_method_name(h[i].method));
      print_vec(stdout, h[i].q, n);
      printf("\n");
    }
    if (dynamic) {
      printf(
          "\nworst torque with |qd| <= V, |qdd| <= A (inverse dynamics with rotors, friction, "
          "springs)\n");
      printf("%-*s  %10s  %10s  %12s %-4s  %8s  %-6s  %-11s  %s\n", wn, "joint", "V", "A", "torque",
             "", "peak use", "status", "method", "state q; qd; qdd");
      for (int i = 0; i < n; i++) {
        const ts_joint* j = &m->joints[i];
        char up[16];
        use_text(up, sizeof up, d[i].value, j->act.peak);
        printf("%-*s  %10.4g  %10.4g  %12.6g %-4s  %8s  %-6s  %-11s  ", wn, j->name, V[i], A[i],
               d[i].value, ts_joint_effort_unit(j->type), up,
               within(d[i].value, j->act.peak) ? "pass" : "FAIL",
               ts_worst_method_name(d[i].method));
        print_vec(stdout, d[i].q, n);
        printf("; ");
        print_vec(stdout, d[i].qd, n);
        printf("; ");
        print_vec(stdout, d[i].qdd, n);
        printf("\n");
      }
    }
    if (pass) {
      printf("PASS: every worst torque is within its joint's limits\n");
    } else {
      printf("FAIL:");
      for (int i = 0; i < n; i++) {
        const ts_joint* j = &m->joints[i];
        double b = ts_worst_brake_limit(j);
        if (!within(h[i].value, j->act.peak)) {
          printf(" %s holding %.4g > peak %.4g;", j->name, h[i].value, j->act.peak);
        }
        if (!within(h[i].value, b))
          printf(" %s holding %.4g > brake %.4g;", j->name, h[i].value, b);
        if (dynamic && !within(d[i].value, j->act.peak)) {
          printf(" %s dynamic %.4g > peak %.4g;", j->name, d[i].value, j->act.peak);
        }
      }
      printf("\n");
    }
  }
  if (json_path) {
    ts_out out;
    if (ts_out_open(&out, json_path) != 0) {
      rc = TS_EXIT_INPUT;
      goto done;
    }
    write_json(out.f, m, lohi, h, wc, d, V, A, pass);
    if (ferror(out.f)) {
      rc = ts_out_fail(&out);
      goto done;
    }
    if (ts_out_commit(&out) != 0) {
      rc = TS_EXIT_INPUT;
      goto done;
    }
  }
  rc = pass ? TS_EXIT_OK : TS_EXIT_LIMIT;
done:
  ts_worst_destroy(W);
  free(h);
  free(d);
  ts_model_destroy(m);
  return rc;
}
