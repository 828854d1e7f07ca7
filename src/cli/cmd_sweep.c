// torquesize sweep MODEL TRAJ --vary PATH=START:STOP:STEP ... [--speed-vary START:STOP:STEP]
//                  [-o CSV] [--threads N] [--shard K/N] [--budget YAML] [--margin F]
//                  [--method le|rne]
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <time.h>
#include <unistd.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_run.h"
#include "cli_util.h"
#include "plot.h"
#include "torquesize/sweep.h"

static const char* usage =
    "usage: torquesize sweep MODEL TRAJ --vary PATH=START:STOP:STEP ... [--speed-vary "
    "START:STOP:STEP]\n"
    "                        [-o CSV] [--threads N] [--shard K/N] [--budget YAML] [--margin F]\n"
    "                        [--plot FILE] [--method le|rne]\n"
    "\n"
    "Evaluates the model over the full grid of the varied values and writes one CSV row per\n"
    "point: the varied values, then per joint peak.<joint>, rms.<joint> and util.<joint> (the\n"
    "largest utilisation of that joint's limits, nan without limits), then pass (1 when every\n"
    "limit holds with the margin, as `check`). Ranges are inclusive; a STEP that does not divide\n"
    "the span stops at the last value <= STOP. The first --vary changes slowest, the last "
    "fastest,\n"
    "--speed-vary fastest of all. Rows stream out in order; the same rows whatever --threads.\n"
    "A point the model refuses is written with nan metrics and pass 0 (and a warning).\n"
    "\n"
    "  --vary PATH=START:STOP:STEP   a model value by path (e.g. shoulder.length, payload.mass,\n"
    "                                elbow.actuator.peak); repeat for more axes\n"
    "  --speed-vary START:STOP:STEP  also vary the trajectory speed factor (column 'speed')\n"
    "  -o CSV                        output file (default standard output)\n"
    "  --threads N                   worker threads (default: every core)\n"
    "  --shard K/N                   only the rows whose index is K mod N (K from 0); only shard "
    "0\n"
    "                                writes the header, so the shards' outputs concatenated hold\n"
    "                                the full table (rows grouped by shard)\n"
    "  --budget YAML                 limits and margin overriding the model's (as `check`)\n"
    "  --margin F                    required headroom in [0, 1), overrides the budget's\n"
    "  --plot FILE                   .svg or .png: utilisation per joint for one axis, a heat map\n"
    "                                of the largest utilisation with the pass/fail line for two\n"
    "  --method le|rne               dynamics method (default le)\n"
    "\n" TS_CLI_MODEL_USAGE;

typedef struct sweep_writer {
  FILE* f;
  int naxes, n;
  // the plot: every row's values (rows x naxes) and utilisations (rows x n), or NULL
  double *pv, *pu;
  size_t rows;
  // progress on a terminal: total points, start and last report (s)
  size_t total;
  int tty;
  double t0, last;
} sweep_writer;

static void put_double(FILE* f, double x, int comma) {
  char b[40];
  ts_fmt_double(b, x);
  if (comma) fputc(',', f);
  fputs(b, f);
}

static int write_row(void* ctx, const ts_sweep_row* r) {
  sweep_writer* W = ctx;
  for (int i = 0; i < W->naxes; i++) put_double(W->f, r->values[i], i > 0);
  for (int j = 0; j < W->n; j++) {
    put_double(W->f, r->peak[j], 1);
    put_double(W->f, r->rms[j], 1);
    put_double(W->f, r->util[j], 1);
  }
  fprintf(W->f, ",%d\n", r->pass);
  if (W->pv) {
    memcpy(W->pv + W->rows * (size_t)W->naxes, r->values, (size_t)W->naxes * sizeof(double));
    memcpy(W->pu + W->rows * (size_t)W->n, r->util, (size_t)W->n * sizeof(double));
  }
  W->rows++;
  // a progress line when stderr is a terminal and the sweep has run for a second
  if (W->tty) {
    double t = ts_cli_now();
    if (t - W->t0 > 1.0 && t - W->last > 0.2) {
      fprintf(stderr, "\rsweep: %zu / %zu points (%.0f%%)", W->rows, W->total,
              100.0 * (double)W->rows / (double)W->total);
      W->last = t;
    }
  }
  return ferror(W->f) ? -1 : 0;
}

// an axis label with its unit where the path says it: "payload.mass (kg)", "j2.length (m)"
static void axis_label(char* out, size_t sz, const ts_sweep_axis* a) {
  const char* t = a->path.text;
  size_t n = strlen(t);
  const char* unit = "";
  if (a->is_speed) unit = " (factor)";
  if (n >= 5 && strcmp(t + n - 5, ".mass") == 0) unit = " (kg)";
  if (n >= 7 && strcmp(t + n - 7, ".length") == 0) unit = " (m)";
  snprintf(out, sz, "%s%s", a->is_speed ? "speed" : t, unit);
}

// --plot: one axis, a line per joint of its utilisation against the value; two axes, a heat map
// of the largest utilisation over the joints with the line at 1 - margin. Written under a
// temporary name and renamed.
static int write_plot(const char* path, const sweep_writer* W, const ts_sweep_axis* ax,
                      const ts_model* m, double margin) {
  size_t len = strlen(path);
  const char* ext = len > 4 && (strcmp(path + len - 4, ".png") == 0) ? ".png" : ".svg";
  char* tmp = malloc(len + 16);
  if (!tmp) return TS_EXIT_INTERNAL;
  snprintf(tmp, len + 16, "%s.part%s", path, ext);
  ts_status st;
  if (W->naxes == 1) {
    ts_plot_series series[TS_MAX_DOF];
    double* y = malloc(W->rows * (size_t)W->n * sizeof(double));
    double* x = malloc(W->rows * sizeof(double));
    if (!x || !y) {
      free(x), free(y), free(tmp);
      return TS_EXIT_INTERNAL;
    }
    for (size_t r = 0; r < W->rows; r++) {
      x[r] = W->pv[r];
      for (int j = 0; j < W->n; j++) y[(size_t)j * W->rows + r] = 100 * W->pu[r * W->n + j];
    }
    for (int j = 0; j < W->n; j++) {
      series[j] = (ts_plot_series){m->joints[j].name, x, y + (size_t)j * W->rows, W->rows};
    }
    ts_plot_hline h[2] = {{"limit", 100.0}, {"1 - margin", 100 * (1 - margin)}};
    char xl[TS_PATH_MAX + 16];
    axis_label(xl, sizeof xl, &ax[0]);
    st = ts_plot_lines(tmp, "Largest utilisation per joint", xl, "utilisation (%)", series, W->n, h,
                       margin > 0 ? 2 : 1, 860, 480);
    free(x), free(y);
  } else {
    size_t nx = ax[1].count, ny = ax[0].count;
    double* x = malloc(nx * sizeof(double));
    double* y = malloc(ny * sizeof(double));
    double* z = malloc(nx * ny * sizeof(double));
    if (!x || !y || !z) {
      free(x), free(y), free(z), free(tmp);
      return TS_EXIT_INTERNAL;
    }
    for (size_t i = 0; i < nx; i++) x[i] = ts_sweep_axis_value(&ax[1], i);
    for (size_t i = 0; i < ny; i++) y[i] = ts_sweep_axis_value(&ax[0], i);
    // row index = i0 * nx + i1: the first axis gives the rows, the second the columns
    for (size_t r = 0; r < nx * ny; r++) {
      double u = NAN;
      for (int j = 0; j < W->n; j++) {
        double v = W->pu[r * W->n + j];
        if (!isnan(v) && !(v <= u)) u = v;
      }
      z[r] = u;
    }
    char xl[TS_PATH_MAX + 16], yl[TS_PATH_MAX + 16];
    axis_label(xl, sizeof xl, &ax[1]);
    axis_label(yl, sizeof yl, &ax[0]);
    st = ts_plot_heatmap(tmp, "Largest utilisation over the joints", xl, yl,
                         "utilisation (1 = at the limit)", x, (int)nx, y, (int)ny, z, 1 - margin,
                         860, 640);
    free(x), free(y), free(z);
  }
  int rc = TS_EXIT_OK;
  if (st != TS_OK || rename(tmp, path) != 0) {
    fprintf(stderr, "%s: error: cannot write the plot\n", path);
    unlink(tmp);
    rc = st == TS_ERR_USAGE ? TS_EXIT_INPUT : TS_EXIT_INTERNAL;
  }
  free(tmp);
  return rc;
}

int ts_cmd_sweep(int argc, char** argv) {
  // --vary repeats: take those out before the common parser sees the rest
  const char** vary;
  char** rest;
  int nvary, nrest;
  int rc0 = ts_cli_take_repeated(argc, argv, "--vary", "PATH=START:STOP:STEP", usage, &vary, &nvary,
                                 &rest, &nrest);
  if (rc0 != TS_EXIT_OK) return rc0;

  const char *pos[2] = {NULL, NULL}, *out_path = "-", *budget_path = NULL;
  const char *speed_vary = NULL, *threads_s = NULL, *shard_s = NULL, *plot_path = NULL;
  ts_cli_common o = ts_cli_common_defaults();
  const ts_cli_valued valued[] = {{"-o", &out_path},
                                  {"--budget", &budget_path},
                                  {"--speed-vary", &speed_vary},
                                  {"--threads", &threads_s},
                                  {"--shard", &shard_s},
                                  {"--plot", &plot_path},
                                  {NULL, NULL}};
  const ts_cli_spec spec = {usage, "mg" TS_CLI_MODEL_OPTS,      valued, NULL, pos,
                            2,     "sweep needs MODEL and TRAJ"};
  int rc;
  int stop = ts_cli_parse(nrest, rest, &spec, &o, &rc);
  free(rest);
  if (stop) {
    free(vary);
    return rc;
  }
  if (nvary == 0) {
    free(vary);
    ts_cli_error("sweep needs at least one --vary PATH=START:STOP:STEP\n%s",
                 ts_cli_help_hint(usage));
    return TS_EXIT_INPUT;
  }
  if (nvary + (speed_vary != NULL) > TS_SWEEP_AXIS_MAX) {
    free(vary);
    ts_cli_error("at most %d axes", TS_SWEEP_AXIS_MAX);
    return TS_EXIT_INPUT;
  }
  ts_sweep_settings set = ts_sweep_default_settings();
  set.method = o.method;
  unsigned long long v;
  if (threads_s) {
    if (ts_cli_parse_count(threads_s, 1, 4096, &v) != 0) {
      free(vary);
      ts_cli_error("--threads must be a whole number in 1 .. 4096, not '%s'", threads_s);
      return TS_EXIT_INPUT;
    }
    set.threads = (int)v;
  }
  if (shard_s) {
    int bad = ts_cli_parse_shard(shard_s, &set.shard_k, &set.shard_n);
    if (bad == -1) {
      free(vary);
      ts_cli_error("--shard must be K/N with whole numbers 0 <= K < N, not '%s'", shard_s);
      return TS_EXIT_INPUT;
    }
    if (bad == -2) {
      free(vary);
      ts_cli_error("--shard %s: K must be below N (K counts from 0)", shard_s);
      return TS_EXIT_INPUT;
    }
  }

  ts_model* m = NULL;
  ts_traj* tr = NULL;
  ts_waypoints* task = NULL;
  ts_budget* budget = NULL;
  ts_sweep* sw = NULL;
  ts_sweep_axis axes[TS_SWEEP_AXIS_MAX];
  int naxes = 0;
  char err[1024];
  ts_out out = {0};
  int out_open = 0;
  rc = ts_cli_load_model(&m, pos[0], &o);
  if (rc != TS_EXIT_OK) goto done;
  for (int i = 0; i < nvary; i++) {
    if (ts_sweep_axis_parse(&axes[naxes++], m, vary[i], err, sizeof err) != TS_OK) {
      ts_cli_error("%s", err);
      rc = TS_EXIT_INPUT;
      goto done;
    }
    if (axes[naxes - 1].path.rule) {
      fprintf(stderr, "torquesize: warning: --vary %s: %s\n", axes[naxes - 1].path.text,
              axes[naxes - 1].path.rule);
    }
  }
  if (speed_vary && ts_sweep_speed_parse(&axes[naxes++], speed_vary, err, sizeof err) != TS_OK) {
    ts_cli_error("%s", err);
    rc = TS_EXIT_INPUT;
    goto done;
  }
  if ((rc = ts_cli_load_budget(&budget, budget_path, m)) != TS_EXIT_OK) goto done;
  set.budget = budget;
  set.margin = ts_cli_margin(&o, budget);
  // TRAJ: a CSV, or a waypoint spec whose Cartesian waypoints are a task held at every point
  ts_status st = ts_cli_load_traj_or_task(&tr, &task, pos[1], m, err, sizeof err);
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
  set.task = task;
  for (int i = 0; i < naxes && !task; i++) {
    // as optimize: a joint-space trajectory with a geometry axis moves the tool's path
    if (!axes[i].is_speed && axes[i].path.geometry) {
      fprintf(stderr,
              "torquesize: warning: --vary %s changes the arm's geometry under a joint trajectory, "
              "which moves the tool's path with every point; to hold the task, give TRAJ as a "
              "waypoint spec with tool poses (README \"Cartesian waypoints\")\n",
              axes[i].path.text);
      break;
    }
  }
  st = ts_sweep_create(&sw, m, tr, axes, naxes, &set, err, sizeof err);
  if (st != TS_OK) {
    if (st == TS_ERR_NOMEM) {
      ts_cli_error("out of memory");
    } else {
      ts_cli_error("%s", err);
    }
    rc = ts_cli_exit_code(st);
    goto done;
  }
  if (ts_out_open(&out, out_path) != 0) {
    rc = TS_EXIT_INPUT;
    goto done;
  }
  out_open = 1;
  const ts_sweep_axis* ax = ts_sweep_axes(sw, &naxes);
  sweep_writer W = {
      out.f,        naxes, m->n, NULL, NULL, 0, ts_sweep_shard_points(sw), isatty(STDERR_FILENO),
      ts_cli_now(), 0};
  if (plot_path) {
    if (naxes > 2 || set.shard_n > 1) {
      ts_cli_error("--plot needs one or two axes and no --shard");
      rc = TS_EXIT_INPUT;
      goto done;
    }
    size_t pts = ts_sweep_points(sw);
    W.pv = malloc(pts * (size_t)naxes * sizeof(double));
    W.pu = malloc(pts * (size_t)m->n * sizeof(double));
    if (!W.pv || !W.pu) {
      free(W.pv), free(W.pu);
      ts_cli_error("out of memory");
      rc = TS_EXIT_INTERNAL;
      goto done;
    }
  }
  if (set.shard_k == 0) {
    for (int i = 0; i < naxes; i++) fprintf(out.f, "%s%s", i ? "," : "", ax[i].path.text);
    for (int j = 0; j < m->n; j++) {
      const char* nm = m->joints[j].name;
      fprintf(out.f, ",peak.%s,rms.%s,util.%s", nm, nm, nm);
    }
    fputs(",pass\n", out.f);
  }
  size_t refused = 0;
  st = ts_sweep_run(sw, write_row, &W, &refused, err, sizeof err);
  if (st != TS_OK) {
    int e = errno ? errno : EIO;
    free(W.pv), free(W.pu);
    if (st == TS_ERR_IO) {
      fprintf(stderr, "%s: error: cannot write the output: %s (nothing was written)\n",
              strcmp(out_path, "-") == 0 ? "<stdout>" : out_path, strerror(e));
      rc = TS_EXIT_INPUT;
    } else {
      ts_cli_error("the sweep failed: %s", ts_status_str(st));
      rc = TS_EXIT_INTERNAL;
    }
    goto done;
  }
  if (refused) {
    fprintf(stderr,
            "torquesize: warning: the model refused %zu of %zu points (nan rows); first: %s\n",
            refused, ts_sweep_shard_points(sw), err);
  }
  if (W.tty && W.last > 0) fputc('\n', stderr);
  if (plot_path) {
    rc = write_plot(plot_path, &W, ax, m, set.margin);
    free(W.pv), free(W.pu);
    if (rc != TS_EXIT_OK) goto done;
  }
  out_open = 0;
  rc = ts_out_commit(&out) == 0 ? TS_EXIT_OK : TS_EXIT_INPUT;

done:
  if (out_open) ts_out_abort(&out);
  ts_sweep_destroy(sw);
  ts_traj_destroy(tr);
  ts_waypoints_destroy(task);
  ts_budget_destroy(budget);
  ts_model_destroy(m);
  free(vary);
  return rc;
}
