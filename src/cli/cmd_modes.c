// torquesize modes MODEL (TRAJ | --at POSE) [--min-frequency HZ]
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_run.h"
#include "cli_util.h"
#include "torquesize/stiffness.h"

static const char* usage =
    "usage: torquesize modes MODEL (TRAJ | --at POSE) [--min-frequency HZ] [--speed S]\n"
    "                        [--actuators YAML] [--tip LINK] [--effort-as peak|continuous]\n"
    "\n"
    "The natural frequencies of the arm about a pose at rest: M(q) ddq + K dq = 0 with\n"
    "K = diag(gear stiffness + joint spring) + dG/dq, solved as K v = w^2 M v. The motor side\n"
    "of each gear is held still (a position-controlled drive), so the rotors do not take part.\n"
    "With --at, the modes at one pose, the joint each moves most and the mode shapes; with TRAJ,\n"
    "each mode's lowest and highest frequency over the cycle's poses and where the lowest is.\n"
    "A joint with neither a gear stiffness, a spring nor gravity stiffness moves freely (0 Hz);\n"
    "a pose gravity tips over is unstable. Where a gear gives a stiffness or a link is a tube,\n"
    "the tool's static deflection under gravity (and the model's external wrench) follows, at\n"
    "the pose or the largest over the cycle (README \"Stiffness\"). Exit 0, or 1 when the lowest "
    "frequency is below\n"
    "--min-frequency (a free or unstable mode counts as 0), 2 for bad input.\n"
    "\n"
    "  --at POSE            joint positions, comma-separated, rad or m (\"0,-1.57,1.2,...\")\n"
    "  --min-frequency HZ   the design's lowest allowed natural frequency\n"
    "  --speed S            TRAJ time scale, as for torque (the poses do not change)\n"
    "\n" TS_CLI_MODEL_USAGE;

static const double TWO_PI = 6.283185307179586;  // rad/s per Hz

typedef struct modes_ctx {
  const ts_model* m;
  ts_dyn_ws* w;
  double *w2, *shapes, *work, *mdiag;
  // over a trajectory: per mode the lowest and highest frequency (Hz), the time of the lowest,
  // and the mode's state at the lowest
  double *fmin, *fmax, *tmin;
  ts_mode_state* state;
  size_t samples;
  int stiff;           // 1 when a gear gives a stiffness or a link is a tube
  ts_deflection dmax;  // the largest static deflection of the tool over the poses
  double tdmax;        // and when
} modes_ctx;

// a model whose tool can give under static load (a gear stiffness or a tube)
static int has_compliance(const ts_model* m) {
  for (int i = 0; i < m->n; i++) {
    const ts_joint* j = &m->joints[i];
    if (j->shape == TS_SHAPE_TUBE) return 1;
    if (j->train.gear.type != TS_GEAR_NONE && j->train.gear.stiffness > 0) return 1;
  }
  return 0;
}

static void print_deflection(const ts_deflection* d, const char* when) {
  printf("static deflection of the tool%s: %.4g mm (gears %.4g mm, tubes %.4g mm)\n", when,
         1e3 * d->norm, 1e3 * d->gears, 1e3 * d->tubes);
}

static int on_sample(void* vctx, size_t k, double t, const double* q, const double* qd,
                     const double* qdd, const double* tau, const double* terms) {
  (void)k, (void)qd, (void)qdd, (void)tau, (void)terms;
  modes_ctx* c = vctx;
  int n = c->m->n;
  if (ts_modes(c->m, c->w, c->w2, NULL, c->work, q) != TS_OK) {
    ts_cli_error("%s: at t = %g s the inertia matrix is singular (a joint moves no inertia)",
                 c->m->name, t);
    return TS_EXIT_INPUT;
  }
  for (int i = 0; i < n; i++) {
    ts_mode_state st;
    double f = ts_modes_frequency(c->w2, n, i, &st);
    if (c->samples == 0 || f < c->fmin[i]) c->fmin[i] = f, c->tmin[i] = t, c->state[i] = st;
    if (c->samples == 0 || f > c->fmax[i]) c->fmax[i] = f;
  }
  if (c->stiff) {
    ts_deflection d;
    ts_stiff_deflection(c->m, c->w, q, &d);
    if (c->samples == 0 || d.norm > c->dmax.norm) c->dmax = d, c->tdmax = t;
  }
  c->samples++;
  return 0;
}

// what a free or unstable mode is, at this pose or at the pose of a cycle's lowest
static const char* state_text(ts_mode_state st, int lowest) {
  static const char* const text[2][3] = {
      {"", "  free (no stiffness at this pose)", "  unstable (gravity tips it)"},
      {"", "  lowest: free (no stiffness at that pose)",
       "  lowest: unstable (gravity tips it there)"}};
  return text[lowest][st];
}

// parse POSE into q (n values); 0 on success
static int parse_pose(const char* s, const ts_model* m, double* q) {
  size_t len = strlen(s);
  int k = 0;
  for (const char* p = s; len > 0 && s[len - 1] != ','; k++) {
    char* end;
    errno = 0;
    double v = strtod(p, &end);
    if (end == p || errno || !isfinite(v) || (*end && *end != ',')) break;
    if (k < m->n) q[k] = v;
    if (!*end) {
      k = -k - 1;  // done: -(count) - 1 marks a full parse
      break;
    }
    p = end + 1;
  }
  if (k >= 0) {
    ts_cli_error("--at '%s': not a comma-separated list of numbers", s);
    return -1;
  }
  k = -k;
  if (k != m->n) {
    ts_cli_error("--at '%s': %s has %d joint%s", s, m->name, m->n, m->n == 1 ? "" : "s");
    return -1;
  }
  return 0;
}

int ts_cmd_modes(int argc, char** argv) {
  const char *pos[2] = {NULL, NULL}, *at = NULL, *fmin_s = NULL;
  int with_at = 0;
  for (int i = 1; i < argc; i++) with_at |= strcmp(argv[i], "--at") == 0;
  ts_cli_common o = ts_cli_common_defaults();
  const ts_cli_valued valued[] = {{"--at", &at}, {"--min-frequency", &fmin_s}, {NULL, NULL}};
  const ts_cli_spec spec = {usage,
                            "s" TS_CLI_MODEL_OPTS,
                            valued,
                            NULL,
                            pos,
                            with_at ? 1 : 2,
                            "modes needs MODEL and TRAJ, or MODEL and --at POSE"};
  int rc;
  if (ts_cli_parse(argc, argv, &spec, &o, &rc)) return rc;
  double fmin_req = NAN;
  if (fmin_s && ts_parse_positive(fmin_s, &fmin_req) != 0) {
    ts_cli_error("--min-frequency '%s': not a positive number (Hz)", fmin_s);
    return TS_EXIT_INPUT;
  }
  if (at && o.speed != 1.0) {
    ts_cli_error("--speed scales a trajectory's time; with --at there is none");
    return TS_EXIT_INPUT;
  }
  ts_model* m = NULL;
  rc = ts_cli_load_model(&m, pos[0], &o);
  if (rc != TS_EXIT_OK) return rc;
  int n = m->n;
  modes_ctx c = {.m = m, .w = ts_dyn_ws_create(m), .stiff = has_compliance(m)};
  double* buf = calloc((size_t)n * n * 5 + (size_t)n * 6, sizeof *buf);
  c.state = calloc((size_t)n, sizeof *c.state);
  double q[TS_MAX_DOF];
  if (!c.w || !buf || !c.state) {
    ts_cli_error("out of memory");
    rc = TS_EXIT_INTERNAL;
    goto done;
  }
  c.work = buf;
  c.shapes = buf + (size_t)n * n * 4;
  c.w2 = c.shapes + (size_t)n * n;
  c.mdiag = c.w2 + n;
  c.fmin = c.mdiag + n;
  c.fmax = c.fmin + n;
  c.tmin = c.fmax + n;
  double lowest;
  int wn = ts_cli_name_width(m);
  if (at) {
    if (parse_pose(at, m, q) != 0) {
      rc = TS_EXIT_INPUT;
      goto done;
    }
    if (ts_modes(m, c.w, c.w2, c.shapes, c.work, q) != TS_OK) {
      ts_dyn_mass_diag(m, c.w, c.mdiag, q);
      int i = 0;
      while (i < n - 1 && c.mdiag[i] > 0) i++;
      ts_cli_error("%s: the inertia matrix at this pose is singular (joint '%s' moves %s)", pos[0],
                   m->joints[i].name, c.mdiag[i] > 0 ? "too little inertia" : "no inertia");
      rc = TS_EXIT_INPUT;
      goto done;
    }
    ts_dyn_mass_diag(m, c.w, c.mdiag, q);
    printf("modes of %s at q = [%s] (rad, m); motor sides held\n", m->name, at);
    printf("mode  %10s  %10s  %-*s  share\n", "f (Hz)", "w (rad/s)", wn, "moves most");
    for (int k = 0; k < n; k++) {
      ts_mode_state st;
      double f = ts_modes_frequency(c.w2, n, k, &st);
      // the joint with the largest share of the mode's kinetic energy (v_i^2 M_ii)
      double sum = 0, best = -1;
      int bi = 0;
      for (int i = 0; i < n; i++) {
        double e = c.shapes[k * n + i] * c.shapes[k * n + i] * c.mdiag[i];
        sum += e;
        if (e > best) best = e, bi = i;
      }
      printf("%4d  %10.4g  %10.4g  %-*s  %4.0f%%%s\n", k + 1, f, TWO_PI * f, wn, m->joints[bi].name,
             sum > 0 ? 100 * best / sum : 0.0, state_text(st, 0));
    }
    // the shapes, a column per mode, each scaled so that its largest component is +1
    printf("\nshapes (rad, m; each mode scaled to its largest component, +1)\n%-*s", wn, "joint");
    for (int k = 0; k < n; k++) printf("  %7d", k + 1);
    for (int k = 0; k < n; k++) {
      double big = 0;
      for (int i = 0; i < n; i++) {
        if (fabs(c.shapes[k * n + i]) > fabs(big)) big = c.shapes[k * n + i];
      }
      for (int i = 0; i < n; i++) c.shapes[k * n + i] = big != 0 ? c.shapes[k * n + i] / big : 0;
    }
    for (int i = 0; i < n; i++) {
      printf("\n%-*s", wn, m->joints[i].name);
      for (int k = 0; k < n; k++) {
        double v = c.shapes[k * n + i];
        printf("  %7.3f", fabs(v) < 5e-4 ? 0.0 : v);  // no -0.000
      }
    }
    printf("\n");
    if (c.stiff) {
      ts_deflection d;
      ts_stiff_deflection(m, c.w, q, &d);
      print_deflection(&d, "");
    }
    lowest = ts_modes_frequency(c.w2, n, 0, NULL);
  } else {
    ts_cli_run r = {
        .m = m, .method = o.method, .speed = o.speed, .on_sample = on_sample, .ctx = &c};
    rc = ts_cli_run_traj(&r, pos[1]);
    if (rc != TS_EXIT_OK) goto done;
    printf("modes of %s over %s (%zu poses); motor sides held\n", m->name, pos[1], c.samples);
    printf("mode  %12s  %10s  %12s\n", "lowest (Hz)", "at t (s)", "highest (Hz)");
    for (int k = 0; k < n; k++) {
      printf("%4d  %12.4g  %10.4g  %12.4g%s\n", k + 1, c.fmin[k], c.tmin[k], c.fmax[k],
             state_text(c.state[k], 1));
    }
    if (c.stiff) {
      char when[48];
      snprintf(when, sizeof when, " at t = %.4g s", c.tdmax);
      print_deflection(&c.dmax, when);
    }
    lowest = c.fmin[0];
  }
  if (!isnan(fmin_req)) {
    int ok = lowest >= fmin_req;
    printf("lowest frequency %.4g Hz %s the required %.4g Hz\n", lowest, ok ? ">=" : "<", fmin_req);
    if (!ok) rc = TS_EXIT_LIMIT;
  }
  if (fflush(stdout) != 0 || ferror(stdout)) rc = TS_EXIT_INPUT;
done:
  free(c.state);
  free(buf);
  ts_dyn_ws_destroy(c.w);
  ts_model_destroy(m);
  return rc;
}
