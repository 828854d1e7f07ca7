// torquesize montecarlo MODEL TRAJ --vary PATH=normal(MEAN,SD)|uniform(LO,HI) ... [--draws N]
//                       [--seed S] [--shard K/N] [--threads T] [--budget YAML] [--margin F]
//                       [--worst K] [-o CSV] [--json] [--full] [--method le|rne]
// torquesize montecarlo --merge CSV... [--worst K] [-o CSV] [--json]
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_run.h"
#include "cli_util.h"
#include "torquesize/montecarlo.h"

static const char* usage =
    "usage: torquesize montecarlo MODEL TRAJ --vary PATH=normal(MEAN,SD)|uniform(LO,HI) ...\n"
    "                             [--draws N] [--seed S] [--shard K/N] [--threads T]\n"
    "                             [--budget YAML] [--margin F] [--worst K] [-o CSV] [--json]\n"
    "                             [--full] [--method le|rne]\n"
    "       torquesize montecarlo --merge CSV... [--worst K] [-o CSV] [--json]\n"
    "\n"
    "Draws the varied model values N times, evaluates the trajectory for each draw as `check`\n"
    "does and prints the share of draws that pass (every limit holds with the margin) with its\n"
    "95 % Wilson score interval, the 5/50/95/99 % quantiles of each joint's largest utilisation\n"
    "(linear between order statistics) and the failing draws of largest utilisation. Draw i's\n"
    "values depend only on (seed, i, variable): the same output whatever --threads or --shard.\n"
    "A draw the model refuses (a negative mass) is counted as refused and does not pass.\n"
    "\n"
    "  --vary PATH=DIST      a model value by path (payload.mass, j2.link.com[0],\n"
    "                        j1.friction.viscous, ...): normal(MEAN,SD), SD >= 0, or\n"
    "                        uniform(LO,HI), LO < HI; repeat for more variables\n"
    "  --draws N             number of draws (default 1000)\n"
    "  --seed S              64-bit seed (default 0)\n"
    "  --shard K/N           only the draws whose index is K mod N (K from 0); only shard 0\n"
    "                        writes the CSV header; merge the CSVs with --merge\n"
    "  --threads T           worker threads (default: every core)\n"
    "  --budget YAML         limits and margin overriding the model's (as `check`)\n"
    "  --margin F            required headroom in [0, 1), overrides the budget's\n"
    "  --worst K             failing draws listed (default 5)\n"
    "  -o CSV                one row per draw in draw order: draw, the values, util.<joint>,\n"
    "                        pass, refused\n"
    "  --json                the summary as JSON on standard output\n"
    "  --full                full dynamics for every draw (no regressor fast path)\n"
    "  --method le|rne       dynamics method of the full path (default le)\n"
    "  --merge CSV...        the summary of shard CSVs (in any order) and, with -o, their rows\n"
    "                        merged in draw order: the same bytes as one unsharded run\n"
    "\n" TS_CLI_MODEL_USAGE;

static void put_double(FILE* f, double x) {
  char b[40];
  ts_fmt_double(b, x);
  fputs(b, f);
}

// a JSON number, null for NAN
static void put_json(FILE* f, double x) {
  if (isnan(x)) {
    fputs("null", f);
  } else {
    put_double(f, x);
  }
}

// the names of the columns: variables (nv) and joints (n)
typedef struct names {
  int nv, n;
  char var[TS_MC_VAR_MAX][TS_PATH_MAX];
  char joint[TS_MAX_DOF][TS_NAME_MAX];
} names;

static void write_header(FILE* f, const names* N) {
  fputs("draw", f);
  for (int i = 0; i < N->nv; i++) fprintf(f, ",%s", N->var[i]);
  for (int j = 0; j < N->n; j++) fprintf(f, ",util.%s", N->joint[j]);
  fputs(",pass,refused\n", f);
}

static void write_row(FILE* f, const names* N, const ts_mc_row* r) {
  fprintf(f, "%zu", r->index);
  for (int i = 0; i < N->nv; i++) fputc(',', f), put_double(f, r->values[i]);
  for (int j = 0; j < N->n; j++) fputc(',', f), put_double(f, r->util[j]);
  fprintf(f, ",%d,%d\n", r->pass, r->refused);
}

typedef struct run_ctx {
  FILE* csv;  // or NULL
  const names* N;
  ts_mc_summary* sum;
} run_ctx;

static int on_row(void* ctx, const ts_mc_row* r) {
  run_ctx* c = ctx;
  if (c->csv) {
    write_row(c->csv, c->N, r);
    if (ferror(c->csv)) return -1;
  }
  return ts_mc_summary_add(c->sum, r) == TS_OK ? 0 : -1;
}

// the summary: text, or JSON
static void print_summary(FILE* f, const names* N, const ts_mc_stats* st, const ts_mc_summary* s,
                          int json) {
  const double qp[TS_MC_NQ] = TS_MC_QUANTILE;
  if (json) {
    fprintf(f, "{\n  \"draws\": %zu,\n  \"passed\": %zu,\n  \"refused\": %zu,\n", st->draws,
            st->passed, st->refused);
    fputs("  \"share\": ", f), put_json(f, st->share);
    fputs(",\n  \"ci95\": [", f), put_json(f, st->ci_lo), fputs(", ", f);
    put_json(f, st->ci_hi);
    fputs("],\n  \"quantile_p\": [", f);
    for (int k = 0; k < TS_MC_NQ; k++) fputs(k ? ", " : "", f), put_double(f, qp[k]);
    fputs("],\n  \"util_quantiles\": {", f);
    for (int j = 0; j < N->n; j++) {
      fprintf(f, "%s\n    \"%s\": [", j ? "," : "", N->joint[j]);
      for (int k = 0; k < TS_MC_NQ; k++) {
        double q = st->quantile[j][k];
        fputs(k ? ", " : "", f);
        put_json(f, q);
      }
      fputc(']', f);
    }
    fputs("\n  },\n  \"worst\": [", f);
    for (size_t k = 0; k < st->nworst; k++) {
      double u;
      int j;
      ts_mc_row r = ts_mc_summary_worst(s, k, &u, &j);
      fprintf(f, "%s\n    {\"draw\": %zu, \"util\": ", k ? "," : "", r.index);
      put_double(f, u);
      fprintf(f, ", \"joint\": \"%s\", \"values\": {", N->joint[j]);
      for (int i = 0; i < N->nv; i++) {
        fprintf(f, "%s\"%s\": ", i ? ", " : "", N->var[i]);
        put_json(f, r.values[i]);
      }
      fputs("}}", f);
    }
    fputs(st->nworst ? "\n  ]\n}\n" : "]\n}\n", f);
    return;
  }
  fprintf(f, "draws: %zu (%zu refused by the model, counted as failing)\n", st->draws, st->refused);
  if (st->draws) {
    fprintf(f, "pass: %zu of %zu = %.2f %% (95 %% Wilson interval %.2f .. %.2f %%)\n", st->passed,
            st->draws, 100 * st->share, 100 * st->ci_lo, 100 * st->ci_hi);
  }
  int w = 12;
  for (int j = 0; j < N->n; j++) w = (int)strlen(N->joint[j]) > w ? (int)strlen(N->joint[j]) : w;
  fprintf(f, "\nutilisation quantiles (linear between order statistics)\n%-*s", w, "joint");
  for (int k = 0; k < TS_MC_NQ; k++) fprintf(f, " %7g %%", 100 * qp[k]);
  fputc('\n', f);
  for (int j = 0; j < N->n; j++) {
    fprintf(f, "%-*s", w, N->joint[j]);
    for (int k = 0; k < TS_MC_NQ; k++) fprintf(f, " %9.4f", st->quantile[j][k]);
    fputc('\n', f);
  }
  fprintf(f, "\nworst failing draws (largest utilisation): %zu\n", st->nworst);
  if (!st->nworst) return;
  fprintf(f, "%8s %9s  %-*s", "draw", "util", w, "joint");
  for (int i = 0; i < N->nv; i++) fprintf(f, "  %s", N->var[i]);
  fputc('\n', f);
  for (size_t k = 0; k < st->nworst; k++) {
    double u;
    int j;
    ts_mc_row r = ts_mc_summary_worst(s, k, &u, &j);
    fprintf(f, "%8zu %9.4f  %-*s", r.index, u, w, N->joint[j]);
    for (int i = 0; i < N->nv; i++) fputs("  ", f), put_double(f, r.values[i]);
    fputc('\n', f);
  }
}

// finish the summary, check the draws are 0 .. N-1 when `complete`, write the merged CSV and
// print; an exit code
static int finish(ts_mc_summary* sum, const names* N, size_t worst, int json, int complete,
                  const char* merged_csv) {
  ts_mc_stats st;
  char err[256];
  ts_status s = ts_mc_summary_finish(sum, worst, &st, err, sizeof err);
  if (s != TS_OK) {
    ts_cli_error("%s", s == TS_ERR_NOMEM ? "out of memory" : err);
    return ts_cli_exit_code(s);
  }
  if (complete) {
    for (size_t r = 0; r < st.draws; r++) {
      if (ts_mc_summary_row(sum, r).index != r) {
        ts_cli_error("draw %zu is missing (merge the CSVs of every shard)", r);
        return TS_EXIT_INPUT;
      }
    }
  }
  if (merged_csv) {
    ts_out out = {0};
    if (ts_out_open(&out, merged_csv) != 0) return TS_EXIT_INPUT;
    write_header(out.f, N);
    for (size_t r = 0; r < st.draws; r++) {
      ts_mc_row row = ts_mc_summary_row(sum, r);
      write_row(out.f, N, &row);
    }
    if (ts_out_commit(&out) != 0) return TS_EXIT_INPUT;
  }
  print_summary(stdout, N, &st, sum, json);
  return TS_EXIT_OK;
}

//------------------------------------------------------------------------------------------------
// --merge
//------------------------------------------------------------------------------------------------

// split line (modified) at commas into at most max fields; the count
static int split(char* line, char** f, int max) {
  int k = 0;
  char* p = line;
  while (k < max) {
    f[k++] = p;
    char* c = strchr(p, ',');
    if (!c) break;
    *c = 0;
    p = c + 1;
  }
  return k;
}

// the header "draw,VARS...,util.J...,pass,refused" into N; 0 on success
static int parse_header(char* line, names* N) {
  char* f[TS_MC_VAR_MAX + TS_MAX_DOF + 4];
  int k = split(line, f, (int)(sizeof f / sizeof f[0]));
  if (k < 4 || strcmp(f[0], "draw") != 0 || strcmp(f[k - 2], "pass") != 0 ||
      strcmp(f[k - 1], "refused") != 0) {
    return -1;
  }
  N->nv = N->n = 0;
  for (int i = 1; i < k - 2; i++) {
    if (strncmp(f[i], "util.", 5) == 0) {
      if (N->n >= TS_MAX_DOF || strlen(f[i] + 5) >= TS_NAME_MAX) return -1;
      snprintf(N->joint[N->n++], TS_NAME_MAX, "%s", f[i] + 5);
    } else {
      if (N->n > 0 || N->nv >= TS_MC_VAR_MAX || strlen(f[i]) >= TS_PATH_MAX) return -1;
      snprintf(N->var[N->nv++], TS_PATH_MAX, "%s", f[i]);
    }
  }
  return N->n > 0 ? 0 : -1;
}

static int cmd_merge(int argc, char** argv) {
  const char* out_path = NULL;
  unsigned long long worst = 5;
  int json = 0, nfiles = 0;
  const char** files = calloc((size_t)argc + 1, sizeof *files);
  if (!files) return TS_EXIT_INTERNAL;
  for (int i = 2; i < argc; i++) {
    if (strcmp(argv[i], "-o") == 0 && i + 1 < argc) {
      out_path = argv[++i];
    } else if (strcmp(argv[i], "--worst") == 0 && i + 1 < argc) {
      if (ts_cli_parse_count(argv[++i], 0, 1000000, &worst) != 0) {
        ts_cli_error("--worst must be a whole number in 0 .. 1000000, not '%s'", argv[i]);
        free(files);
        return TS_EXIT_INPUT;
      }
    } else if (strcmp(argv[i], "--json") == 0) {
      json = 1;
    } else if (argv[i][0] == '-' && argv[i][1]) {
      ts_cli_error("montecarlo --merge: unknown option '%s'\n%s", argv[i], ts_cli_help_hint(usage));
      free(files);
      return TS_EXIT_INPUT;
    } else {
      files[nfiles++] = argv[i];
    }
  }
  if (nfiles == 0) {
    ts_cli_error("montecarlo --merge needs the CSV files\n%s", ts_cli_help_hint(usage));
    free(files);
    return TS_EXIT_INPUT;
  }
  names N = {0};
  int have_header = 0, rc = TS_EXIT_OK;
  ts_mc_summary* sum = NULL;
  // rows of a file before the header was seen (a shard other than 0 given first)
  char* line = NULL;
  size_t cap = 0;
  for (int pass = 0; pass < 2 && rc == TS_EXIT_OK; pass++) {
    // pass 0 finds the header, pass 1 reads the rows
    for (int fi = 0; fi < nfiles && rc == TS_EXIT_OK; fi++) {
      FILE* f = fopen(files[fi], "r");
      if (!f) {
        fprintf(stderr, "%s: error: cannot open: %s\n", files[fi], strerror(errno));
        rc = TS_EXIT_INPUT;
        break;
      }
      long lineno = 0;
      ssize_t len;
      while (rc == TS_EXIT_OK && (len = getline(&line, &cap, f)) >= 0) {
        lineno++;
        while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r')) line[--len] = 0;
        if (len == 0) continue;
        if (strncmp(line, "draw,", 5) == 0) {
          names H = {0};
          if (parse_header(line, &H) != 0) {
            fprintf(stderr, "%s:%ld: error: not a montecarlo CSV header\n", files[fi], lineno);
            rc = TS_EXIT_INPUT;
          } else if (pass == 0 && !have_header) {
            N = H, have_header = 1;
          } else if (pass == 0 && memcmp(&N, &H, sizeof N) != 0) {
            fprintf(stderr, "%s:%ld: error: the columns differ from the first file's\n", files[fi],
                    lineno);
            rc = TS_EXIT_INPUT;
          }
          continue;
        }
        if (pass == 0) continue;
        char* fld[1 + TS_MC_VAR_MAX + TS_MAX_DOF + 3];
        int want = 1 + N.nv + N.n + 2;
        int k = split(line, fld, want + 1);
        unsigned long long idx;
        double v[TS_MC_VAR_MAX], u[TS_MAX_DOF];
        int bad = k != want || ts_cli_parse_count(fld[0], 0, SIZE_MAX, &idx) != 0;
        for (int i = 0; !bad && i < N.nv + N.n; i++) {
          char* e;
          double x = strtod(fld[1 + i], &e);
          bad = e == fld[1 + i] || *e != 0;
          if (i < N.nv)
            v[i] = x;
          else
            u[i - N.nv] = x;
        }
        int p = !bad ? atoi(fld[want - 2]) : 0, r = !bad ? atoi(fld[want - 1]) : 0;
        bad = bad || strlen(fld[want - 2]) != 1 || strlen(fld[want - 1]) != 1 || p < 0 || p > 1 ||
              r < 0 || r > 1;
        if (bad) {
          fprintf(stderr,
                  "%s:%ld: error: not a row of %d columns (draw, values, utilisations, "
                  "pass, refused)\n",
                  files[fi], lineno, want);
          rc = TS_EXIT_INPUT;
          break;
        }
        ts_mc_row row = {(size_t)idx, v, u, p, r};
        if (ts_mc_summary_add(sum, &row) != TS_OK) {
          ts_cli_error("out of memory");
          rc = TS_EXIT_INTERNAL;
        }
      }
      fclose(f);
    }
    if (pass == 0 && rc == TS_EXIT_OK) {
      if (!have_header) {
        ts_cli_error("no file has the header line (it is in shard 0's CSV)");
        rc = TS_EXIT_INPUT;
      } else if (!(sum = ts_mc_summary_create(N.nv, N.n))) {
        rc = TS_EXIT_INTERNAL;
      }
    }
  }
  free(line);
  free(files);
  if (rc == TS_EXIT_OK) rc = finish(sum, &N, (size_t)worst, json, 1, out_path);
  ts_mc_summary_destroy(sum);
  return rc;
}

//------------------------------------------------------------------------------------------------
// A study
//------------------------------------------------------------------------------------------------

int ts_cmd_montecarlo(int argc, char** argv) {
  if (argc > 1 && strcmp(argv[1], "--merge") == 0) return cmd_merge(argc, argv);
  // --vary repeats: take those out before the common parser sees the rest
  const char** vary;
  char** rest;
  int nvary, nrest;
  int rc0 =
      ts_cli_take_repeated(argc, argv, "--vary", "PATH=normal(MEAN,SD) or PATH=uniform(LO,HI)",
                           usage, &vary, &nvary, &rest, &nrest);
  if (rc0 != TS_EXIT_OK) return rc0;
  const char *pos[2] = {NULL, NULL}, *out_path = NULL, *budget_path = NULL;
  const char *threads_s = NULL, *shard_s = NULL, *draws_s = NULL, *seed_s = NULL, *worst_s = NULL;
  int json = 0, full = 0;
  ts_cli_common o = ts_cli_common_defaults();
  const ts_cli_valued valued[] = {{"-o", &out_path},         {"--budget", &budget_path},
                                  {"--threads", &threads_s}, {"--shard", &shard_s},
                                  {"--draws", &draws_s},     {"--seed", &seed_s},
                                  {"--worst", &worst_s},     {NULL, NULL}};
  const ts_cli_flag flags[] = {{"--json", &json}, {"--full", &full}, {NULL, NULL}};
  const ts_cli_spec spec = {usage, "mg" TS_CLI_MODEL_OPTS,           valued, flags, pos,
                            2,     "montecarlo needs MODEL and TRAJ"};
  int rc;
  int stop = ts_cli_parse(nrest, rest, &spec, &o, &rc);
  free(rest);
  if (stop) {
    free(vary);
    return rc;
  }
  if (nvary == 0 || nvary > TS_MC_VAR_MAX) {
    free(vary);
    ts_cli_error("montecarlo needs 1 to %d --vary PATH=normal(MEAN,SD)|uniform(LO,HI)\n%s",
                 TS_MC_VAR_MAX, ts_cli_help_hint(usage));
    return TS_EXIT_INPUT;
  }
  ts_mc_settings set = ts_mc_default_settings();
  set.method = o.method;
  set.fast = !full;
  unsigned long long v, worst = 5;
  const char* bad = NULL;
  if (threads_s && ts_cli_parse_count(threads_s, 1, 4096, &v) == 0)
    set.threads = (int)v;
  else if (threads_s)
    bad = "--threads must be a whole number in 1 .. 4096";
  if (draws_s && ts_cli_parse_count(draws_s, 1, 1ull << 40, &v) == 0)
    set.draws = (size_t)v;
  else if (draws_s)
    bad = "--draws must be a whole number in 1 .. 2^40";
  if (seed_s && ts_cli_parse_count(seed_s, 0, UINT64_MAX, &v) == 0)
    set.seed = (uint64_t)v;
  else if (seed_s)
    bad = "--seed must be a whole number in 0 .. 2^64-1";
  if (worst_s && ts_cli_parse_count(worst_s, 0, 1000000, &v) == 0)
    worst = v;
  else if (worst_s)
    bad = "--worst must be a whole number in 0 .. 1000000";
  if (shard_s) {
    if (ts_cli_parse_shard(shard_s, &set.shard_k, &set.shard_n) != 0) {
      bad = "--shard must be K/N with whole numbers 0 <= K < N";
    }
  }
  if (bad) {
    free(vary);
    ts_cli_error("%s", bad);
    return TS_EXIT_INPUT;
  }

  ts_model* m = NULL;
  ts_traj* tr = NULL;
  ts_budget* budget = NULL;
  ts_mc* mc = NULL;
  ts_mc_summary* sum = NULL;
  ts_mc_var vars[TS_MC_VAR_MAX];
  names N = {0};
  char err[1024];
  ts_out out = {0};
  int out_open = 0;
  rc = ts_cli_load_model(&m, pos[0], &o);
  if (rc != TS_EXIT_OK) goto done;
  for (int i = 0; i < nvary; i++) {
    if (ts_mc_var_parse(&vars[i], m, vary[i], err, sizeof err) != TS_OK) {
      ts_cli_error("--vary %s: %s", vary[i], err);
      rc = TS_EXIT_INPUT;
      goto done;
    }
    snprintf(N.var[i], TS_PATH_MAX, "%s", vars[i].path.text);
    if (vars[i].path.rule) {
      fprintf(stderr, "torquesize: warning: --vary %s: %s\n", vars[i].path.text, vars[i].path.rule);
    }
  }
  N.nv = nvary;
  N.n = m->n;
  for (int j = 0; j < m->n; j++) snprintf(N.joint[j], TS_NAME_MAX, "%s", m->joints[j].name);
  if ((rc = ts_cli_load_budget(&budget, budget_path, m)) != TS_EXIT_OK) goto done;
  set.budget = budget;
  set.margin = ts_cli_margin(&o, budget);
  ts_status st = ts_traj_load(&tr, pos[1], m, err, sizeof err);
  if (st != TS_OK) {
    fprintf(stderr, "%s\n", err);
    rc = ts_cli_exit_code(st);
    goto done;
  }
  if (tr->ns < 2) {
    ts_cli_error("%s: a trajectory needs at least 2 samples", pos[1]);
    rc = TS_EXIT_INPUT;
    goto done;
  }
  st = ts_mc_create(&mc, m, tr, vars, nvary, &set, err, sizeof err);
  sum = ts_mc_summary_create(nvary, m->n);
  if (st != TS_OK || !sum) {
    ts_cli_error("%s", st == TS_OK || st == TS_ERR_NOMEM ? "out of memory" : err);
    rc = st == TS_OK ? TS_EXIT_INTERNAL : ts_cli_exit_code(st);
    goto done;
  }
  if (out_path) {
    if (ts_out_open(&out, out_path) != 0) {
      rc = TS_EXIT_INPUT;
      goto done;
    }
    out_open = 1;
    if (set.shard_k == 0) write_header(out.f, &N);
  }
  run_ctx ctx = {out_open ? out.f : NULL, &N, sum};
  size_t refused = 0;
  st = ts_mc_run(mc, on_row, &ctx, &refused, err, sizeof err);
  if (st != TS_OK) {
    if (st == TS_ERR_IO && out_open && ferror(out.f)) {
      rc = ts_out_fail(&out);
      out_open = 0;
    } else {
      ts_cli_error("the study failed: %s", ts_status_str(st == TS_ERR_IO ? TS_ERR_NOMEM : st));
      rc = TS_EXIT_INTERNAL;
    }
    goto done;
  }
  if (refused) {
    fprintf(stderr,
            "torquesize: warning: the model refused %zu of %zu draws (counted as failing); "
            "first: %s\n",
            refused, ts_mc_shard_draws(mc), err);
  }
  if (out_open) {
    out_open = 0;
    if (ts_out_commit(&out) != 0) {
      rc = TS_EXIT_INPUT;
      goto done;
    }
  }
  rc = finish(sum, &N, (size_t)worst, json, 0, NULL);

done:
  if (out_open) ts_out_abort(&out);
  ts_mc_summary_destroy(sum);
  ts_mc_destroy(mc);
  ts_traj_destroy(tr);
  ts_budget_destroy(budget);
  ts_model_destroy(m);
  free(vary);
  return rc;
}
