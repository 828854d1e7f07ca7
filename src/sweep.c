// torquesize: what-if sweeps over a grid of model values and speed factors (see sweep.h).
#include "torquesize/sweep.h"

#include "design_eval.h"
#include "torquesize/ik.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SWEEP_TOL 1e-9  // of a step: a value this close to STOP is STOP
#define SWEEP_COUNT_MAX (1ull << 40)

//------------------------------------------------------------------------------------------------
// Axes
//------------------------------------------------------------------------------------------------

ts_status ts_sweep_range_parse(ts_sweep_axis* a, const char* range, char* err, size_t err_sz) {
  if (!a || !range) return TS_ERR_USAGE;
  double v[3];
  const char* p = range;
  for (int k = 0; k < 3; k++) {
    if (ts_de_read_number(p, k < 2 ? ':' : '\0', &v[k], &p) != 0) {
      ts_de_err(err, err_sz, "'%s' is not START:STOP:STEP (three finite numbers)", range);
      return TS_ERR_INPUT;
    }
    if (k < 2) p++;
  }
  double start = v[0], stop = v[1], step = v[2];
  if (step == 0.0) {
    ts_de_err(err, err_sz, "'%s': the step must not be 0", range);
    return TS_ERR_INPUT;
  }
  if ((stop > start && step < 0) || (stop < start && step > 0)) {
    ts_de_err(err, err_sz,
              "'%s': the step %g goes away from STOP (it needs the sign of STOP - START)", range,
              step);
    return TS_ERR_INPUT;
  }
  double span = (stop - start) / step;  // >= 0
  if (!isfinite(span) || span + 1 > (double)SWEEP_COUNT_MAX) {
    ts_de_err(err, err_sz, "'%s' has too many values (at most 2^40)", range);
    return TS_ERR_INPUT;
  }
  a->start = start;
  a->stop = stop;
  a->step = step;
  a->count = (size_t)floor(span + SWEEP_TOL) + 1;
  // the decimals of START and STEP as written (STOP only ends the range)
  a->decimals = 0;
  const char* fields[2] = {range, NULL};
  const char* c2 = strchr(range, ':');
  fields[1] = c2 ? strchr(c2 + 1, ':') : NULL;
  for (int k = 0; k < 2; k++) {
    const char* f = fields[k] ? fields[k] + (k ? 1 : 0) : NULL;
    size_t len = f ? strcspn(f, ":") : 0;
    const char* dot = f ? memchr(f, '.', len) : NULL;
    if (f && (memchr(f, 'e', len) || memchr(f, 'E', len))) a->decimals = -1;
    if (dot && a->decimals >= 0) {
      int d = (int)(len - (size_t)(dot - f) - 1);
      if (d > a->decimals) a->decimals = d;
    }
  }
  if (a->decimals > 15) a->decimals = -1;
  return TS_OK;
}

ts_status ts_sweep_axis_parse(ts_sweep_axis* a, const ts_model* m, const char* text, char* err,
                              size_t err_sz) {
  if (!a || !m || !text) return TS_ERR_USAGE;
  memset(a, 0, sizeof *a);
  const char* eq = strchr(text, '=');
  if (!eq || eq == text) {
    ts_de_err(err, err_sz, "'%s' is not PATH=START:STOP:STEP", text);
    return TS_ERR_INPUT;
  }
  size_t len = (size_t)(eq - text);
  if (len >= TS_PATH_MAX) {
    ts_de_err(err, err_sz, "the path of '%s' is too long", text);
    return TS_ERR_INPUT;
  }
  char path[TS_PATH_MAX];
  memcpy(path, text, len);
  path[len] = 0;
  char perr[512];
  if (ts_path_parse(&a->path, m, path, perr, sizeof perr) != TS_OK) {
    ts_de_err(err, err_sz, "--vary %s: %s", path, perr);
    return TS_ERR_INPUT;
  }
  char rerr[512];
  if (ts_sweep_range_parse(a, eq + 1, rerr, sizeof rerr) != TS_OK) {
    ts_de_err(err, err_sz, "--vary %s: %s", path, rerr);
    return TS_ERR_INPUT;
  }
  a->is_speed = 0;
  return TS_OK;
}

ts_status ts_sweep_speed_parse(ts_sweep_axis* a, const char* range, char* err, size_t err_sz) {
  if (!a || !range) return TS_ERR_USAGE;
  memset(a, 0, sizeof *a);
  char rerr[512];
  if (ts_sweep_range_parse(a, range, rerr, sizeof rerr) != TS_OK) {
    ts_de_err(err, err_sz, "--speed-vary: %s", rerr);
    return TS_ERR_INPUT;
  }
  double last = ts_sweep_axis_value(a, a->count - 1);
  if (!(a->start > 0) || !(last > 0)) {
    ts_de_err(err, err_sz, "--speed-vary %s: speed factors must be positive", range);
    return TS_ERR_INPUT;
  }
  a->is_speed = 1;
  snprintf(a->path.text, sizeof a->path.text, "speed");
  a->path.joint = -1;
  return TS_OK;
}

double ts_sweep_axis_value(const ts_sweep_axis* a, size_t i) {
  double v = a->start + (double)i * a->step;
  if (i + 1 == a->count && fabs(v - a->stop) <= SWEEP_TOL * fabs(a->step)) v = a->stop;
  if (a->decimals >= 0) {
    // to the decimals the range was written with, where that is only rounding's correction
    double scale = pow(10.0, a->decimals), r = round(v * scale) / scale;
    if (fabs(r - v) <= 1e-9 * fabs(a->step)) v = r;
  }
  return v;
}

//------------------------------------------------------------------------------------------------
// The sweep
//------------------------------------------------------------------------------------------------

typedef struct worker {
  ts_de_worker d;  // model copy, metrics, fast path's torques of the point (ns x n)
  struct ts_sweep* s;
  ts_traj* tr;     // scaled copy of the trajectory (speed axis only), else NULL
  ts_task* task;   // the Cartesian task (settings.task), this thread's, else NULL
  ts_traj* ttraj;  // the task solved for the point
} worker;

struct ts_sweep {
  ts_model* base;
  const ts_traj* tr;
  int naxes, n;
  ts_sweep_axis axes[TS_SWEEP_AXIS_MAX];
  ts_sweep_settings set;
  size_t points, shard_points;
  int nworkers;
  worker* workers;
  // block results: values (block x naxes), peak, rms, util (block x n), pass, refused (block)
  double *values, *peak, *rms, *util;
  int *pass, *refused;
  // the fast path: base torques (ns x n), per-unit torques of each axis (naxes x ns x n), base
  // values x0 (naxes); NULL when not used
  double *tau0, *g, *x0;
  double max_speed[TS_MAX_DOF];  // fast path: max |qd| per joint over the trajectory
};

// an axis the torques are affine in: a mass, or a shaped link's density
static int axis_is_linear(const ts_sweep_axis* a, const ts_model* m) {
  if (a->is_speed) return 0;
  const ts_path* p = &a->path;
  if (p->kind == TS_PATH_MASS) return 1;
  if (p->kind == TS_PATH_MODEL_FIELD) return p->offset == offsetof(ts_model, payload.mass);
  if (p->kind != TS_PATH_JOINT_FIELD) return 0;
  if (p->offset == offsetof(ts_joint, link.mass) || p->offset == offsetof(ts_joint, act.mass)) {
    return 1;
  }
  return p->offset == offsetof(ts_joint, density) && m->joints[p->joint].shape != TS_SHAPE_NONE;
}

// torques of the whole trajectory for model m into tau (ns x n)
static void traj_torques(const ts_model* m, ts_dyn_ws* w, ts_method method, const ts_traj* tr,
                         double* tau) {
  size_t n = (size_t)m->n;
  for (size_t k = 0; k < tr->ns; k++) {
    ts_dyn_inverse_ext(m, w, method, tau + k * n, NULL, tr->q + k * n, tr->qd + k * n,
                       tr->qdd + k * n, tr->wrench ? tr->wrench + 6 * k : NULL);
  }
}

// set up the fast path: 0 when it is not used (an axis is not linear, or the series would be
// too large), -1 when out of memory
static int fast_setup(ts_sweep* s) {
  const ts_model* m = s->base;
  if (!s->set.fast) return 0;
  // the drive trains' checks need every station, the wrench and the winding: the full path
  for (int i = 0; i < m->n; i++) {
    if (ts_drivetrain_any(&m->joints[i].train)) return 0;
  }
  for (int i = 0; i < s->naxes; i++) {
    if (!axis_is_linear(&s->axes[i], m)) return 0;
  }
  size_t per = s->tr->ns * (size_t)s->n, na = (size_t)s->naxes;
  if (per * (na + 1) > ((size_t)1 << 27)) return 0;  // 1 GiB of series: the full path instead
  s->tau0 = malloc(per * sizeof(double));
  s->g = malloc(per * na * sizeof(double));
  s->x0 = malloc(na * sizeof(double));
  ts_model* c = ts_model_clone(m);
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  int ok = s->tau0 && s->g && s->x0 && c && w;
  if (ok) {
    traj_torques(m, w, s->set.method, s->tr, s->tau0);
    for (size_t i = 0; i < na && ok; i++) {
      const ts_path* p = &s->axes[i].path;
      s->x0[i] = ts_path_get(m, p);
      // one unit more of this axis alone; g = tau(x0 + e_i) - tau(x0)
      (void)ts_model_assign(c, m);
      ok = ts_path_set(c, p, s->x0[i] + 1.0) == TS_OK && ts_model_update(c, NULL, 0) == TS_OK;
      if (!ok) break;
      double* g = s->g + i * per;
      traj_torques(c, w, s->set.method, s->tr, g);
      for (size_t k = 0; k < per; k++) g[k] -= s->tau0[k];
    }
  }
  ts_model_destroy(c);
  ts_dyn_ws_destroy(w);
  if (!ok) {
    free(s->tau0), free(s->g), free(s->x0);
    s->tau0 = s->g = s->x0 = NULL;
    return (c && w) ? 0 : -1;
  }
  ts_de_max_speed(s->max_speed, s->tr);
  for (int i = 0; i < s->nworkers; i++) {
    s->workers[i].d.tau = malloc(per * sizeof(double));
    if (!s->workers[i].d.tau) return -1;
  }
  return 1;
}

int ts_sweep_is_fast(const ts_sweep* s) { return s->tau0 != NULL; }

ts_sweep_settings ts_sweep_default_settings(void) {
  ts_sweep_settings s = {TS_METHOD_LE, NULL, 0.0, 0, 256, 0, 1, 1, NULL};
  return s;
}

static void worker_free(worker* w) {
  ts_de_free(&w->d);
  ts_traj_destroy(w->tr);
  ts_task_destroy(w->task);
  ts_traj_destroy(w->ttraj);
}

void ts_sweep_destroy(ts_sweep* s) {
  if (!s) return;
  free(s->tau0), free(s->g), free(s->x0);
  for (int i = 0; s->workers && i < s->nworkers; i++) worker_free(&s->workers[i]);
  free(s->workers);
  ts_model_destroy(s->base);
  free(s->values), free(s->peak), free(s->rms), free(s->util), free(s->pass), free(s->refused);
  free(s);
}

ts_status ts_sweep_create(ts_sweep** out, const ts_model* m, const ts_traj* tr,
                          const ts_sweep_axis* axes, int naxes, const ts_sweep_settings* settings,
                          char* err, size_t err_sz) {
  if (!out) return TS_ERR_USAGE;
  *out = NULL;
  if (!m || !tr || !axes) return TS_ERR_USAGE;
  ts_sweep_settings set = settings ? *settings : ts_sweep_default_settings();
  if (naxes < 1 || naxes > TS_SWEEP_AXIS_MAX) {
    ts_de_err(err, err_sz, "a sweep needs 1 to %d axes, not %d", TS_SWEEP_AXIS_MAX, naxes);
    return TS_ERR_USAGE;
  }
  ts_status st0 = ts_de_check_setup(m, tr, set.shard_k, set.shard_n, set.margin, err, err_sz);
  if (st0 != TS_OK) return st0;
  if (set.block == 0) set.block = 256;
  set.threads = ts_de_threads(set.threads);
  ts_sweep* s = calloc(1, sizeof *s);
  if (!s) return TS_ERR_NOMEM;
  s->tr = tr;
  s->n = m->n;
  s->set = set;
  // the speed axis last; every path at most once
  int nspeed = 0, k = 0;
  for (int i = 0; i < naxes; i++) {
    if (axes[i].count < 1) {
      ts_de_err(err, err_sz, "axis %s has no values", axes[i].path.text);
      ts_sweep_destroy(s);
      return TS_ERR_USAGE;
    }
    if (axes[i].is_speed) {
      nspeed++;
      continue;
    }
    for (int j = 0; j < k; j++) {
      const ts_path *a = &s->axes[j].path, *b = &axes[i].path;
      if (ts_de_same_path(a, b)) {
        ts_de_err(err, err_sz, "%s is varied twice", b->text);
        ts_sweep_destroy(s);
        return TS_ERR_USAGE;
      }
    }
    s->axes[k++] = axes[i];
  }
  if (nspeed > 1) {
    ts_de_err(err, err_sz, "at most one speed axis");
    ts_sweep_destroy(s);
    return TS_ERR_USAGE;
  }
  for (int i = 0; i < naxes; i++) {
    if (axes[i].is_speed) s->axes[k++] = axes[i];
  }
  s->naxes = naxes;
  s->points = 1;
  for (int i = 0; i < naxes; i++) {
    if (s->axes[i].count > SIZE_MAX / s->points) {
      ts_de_err(err, err_sz, "the grid has too many points");
      ts_sweep_destroy(s);
      return TS_ERR_USAGE;
    }
    s->points *= s->axes[i].count;
  }
  s->shard_points = s->points > set.shard_k ? (s->points - set.shard_k - 1) / set.shard_n + 1 : 0;

  size_t B = set.block, n = (size_t)m->n;
  s->nworkers = (size_t)set.threads < B ? set.threads : (int)B;
  s->base = ts_model_clone(m);
  s->workers = calloc((size_t)s->nworkers, sizeof *s->workers);
  s->values = malloc(B * (size_t)naxes * sizeof(double));
  s->peak = malloc(B * n * sizeof(double));
  s->rms = malloc(B * n * sizeof(double));
  s->util = malloc(B * n * sizeof(double));
  s->pass = malloc(B * sizeof(int));
  s->refused = malloc(B * sizeof(int));
  int fail = !s->base || !s->workers || !s->values || !s->peak || !s->rms || !s->util || !s->pass ||
             !s->refused;
  for (int i = 0; !fail && i < s->nworkers; i++) {
    worker* w = &s->workers[i];
    w->s = s;
    fail = ts_de_init(&w->d, m, s->set.budget, tr->ns) != 0;
    w->tr = nspeed ? ts_traj_create(tr->ndof, tr->ns) : NULL;
    if (w->tr && tr->wrench && ts_traj_alloc_wrench(w->tr) != TS_OK) fail = 1;
    fail = fail || (nspeed && !w->tr);
  }
  if (fail || fast_setup(s) < 0) {
    ts_sweep_destroy(s);
    return TS_ERR_NOMEM;
  }
  if (set.task && !s->tau0) {
    // every thread its own task; the base design's solution seeds every point
    const ts_waypoints* sp = set.task;
    ts_status st = TS_OK;
    if (sp->profile != TS_WP_QUINTIC && sp->profile != TS_WP_SPLINE) {
      ts_de_err(
          err, err_sz,
          "%s: a sweep holds a Cartesian task with a timed profile (quintic or spline), whose "
          "samples do not change with the design",
          sp->source ? sp->source : "task");
      ts_sweep_destroy(s);
      return TS_ERR_INPUT;
    }
    for (int i = 0; st == TS_OK && i < s->nworkers; i++) {
      worker* w = &s->workers[i];
      st = ts_task_create(&w->task, sp, m, err, err_sz);
      if (st == TS_OK) st = ts_task_solve(w->task, m, &w->ttraj, err, err_sz);
      if (st == TS_OK && (w->ttraj->ns != tr->ns || w->ttraj->ndof != tr->ndof)) {
        ts_de_err(err, err_sz, "the trajectory given is not the task's for the model");
        st = TS_ERR_USAGE;
      }
    }
    if (st != TS_OK) {
      ts_sweep_destroy(s);
      return st;
    }
  }
  *out = s;
  return TS_OK;
}

const ts_sweep_axis* ts_sweep_axes(const ts_sweep* s, int* naxes) {
  if (naxes) *naxes = s->naxes;
  return s->axes;
}

size_t ts_sweep_points(const ts_sweep* s) { return s->points; }
size_t ts_sweep_shard_points(const ts_sweep* s) { return s->shard_points; }

void ts_sweep_point_values(const ts_sweep* s, size_t index, double* values) {
  for (int i = s->naxes - 1; i >= 0; i--) {
    size_t c = s->axes[i].count;
    values[i] = ts_sweep_axis_value(&s->axes[i], index % c);
    index /= c;
  }
}

// a point on the fast path: tau = tau0 + sum_i (v_i - x0_i) g_i, then peak, RMS, speed and
// envelope use as ts_metrics computes them, checked against the base model's limits (masses
// change no limit); a negative mass is refused as the full path refuses it
static void eval_point_fast(worker* w, const double* v, size_t index, size_t b) {
  ts_de_worker* d = &w->d;
  ts_sweep* s = w->s;
  const ts_model* m = s->base;
  size_t n = (size_t)s->n, per = s->tr->ns * n;
  double *peak = s->peak + b * n, *rms = s->rms + b * n, *util = s->util + b * n;
  int refused = 0;
  for (int i = 0; i < s->naxes; i++) {
    // as ts_model_update: masses >= 0, a density > 0
    int density = s->axes[i].path.offset == offsetof(ts_joint, density) &&
                  s->axes[i].path.kind == TS_PATH_JOINT_FIELD;
    refused |= density ? !(v[i] > 0) : !(v[i] >= 0);
  }
  if (refused) {
    for (size_t j = 0; j < n; j++) peak[j] = rms[j] = util[j] = NAN;
    s->pass[b] = 0;
    s->refused[b] = 1;
    char err[128];
    snprintf(err, sizeof err, "point %zu: a mass must be >= 0 (a density > 0)", index);
    ts_de_refuse(d, index, err);
    return;
  }
  double dx[TS_SWEEP_AXIS_MAX];
  for (int i = 0; i < s->naxes; i++) dx[i] = v[i] - s->x0[i];
  for (size_t k = 0; k < per; k++) {
    double tau = s->tau0[k];
    for (int i = 0; i < s->naxes; i++) tau += dx[i] * s->g[(size_t)i * per + k];
    d->tau[k] = tau;
  }
  ts_de_metrics_series(d, m, s->tr, s->max_speed);
  s->pass[b] = ts_de_check(d, m, s->set.budget, s->set.margin, peak, rms, util);
  s->refused[b] = 0;
}

// evaluate point `index` into block slot b
static void eval_point(ts_de_worker* d, size_t index, size_t b) {
  worker* w = (worker*)d;
  ts_sweep* s = w->s;
  size_t n = (size_t)s->n;
  int na = s->naxes;
  double* v = s->values + b * (size_t)na;
  double *peak = s->peak + b * n, *rms = s->rms + b * n, *util = s->util + b * n;
  ts_sweep_point_values(s, index, v);
  if (s->tau0) {
    eval_point_fast(w, v, index, b);
    return;
  }
  (void)ts_model_assign(d->m, s->base);
  const ts_traj* tr = s->tr;
  char err[512] = "";
  int refused = 0, speed = -1;
  for (int i = 0; i < na && !refused; i++) {
    const ts_sweep_axis* a = &s->axes[i];
    if (a->is_speed) {
      speed = i;
    } else if (ts_path_set(d->m, &a->path, v[i]) != TS_OK) {
      snprintf(err, sizeof err, "%s = %.17g is refused", a->path.text, v[i]);
      refused = 1;
    }
  }
  char uerr[400];
  if (!refused && ts_model_update(d->m, uerr, sizeof uerr) != TS_OK) {
    snprintf(err, sizeof err, "point %zu: %s", index, uerr);
    refused = 1;
  }
  if (!refused && w->task) {
    // the task held: solved again for this point as `traj --model` solves it, from the spec's
    // seeds (so that a row depends neither on what this thread solved before nor on its order)
    ts_task_reset(w->task);
    if (ts_task_solve(w->task, d->m, &w->ttraj, uerr, sizeof uerr) != TS_OK) {
      snprintf(err, sizeof err, "point %zu: %s", index, uerr);
      refused = 1;
    } else {
      tr = w->ttraj;
    }
  }
  if (!refused && speed >= 0) {
    ts_traj_copy_scaled(w->tr, tr, v[speed]);
    tr = w->tr;
  }
  int pass = 0;
  if (!refused && ts_de_metrics_full(d, s->set.method, tr) != TS_OK) {
    snprintf(err, sizeof err, "point %zu: the metrics failed", index);
    refused = 1;
  } else if (!refused) {
    pass = ts_de_check(d, d->m, s->set.budget, s->set.margin, peak, rms, util);
  }
  if (refused) {
    for (size_t j = 0; j < n; j++) peak[j] = rms[j] = util[j] = NAN;
    pass = 0;
    ts_de_refuse(d, index, err);
  }
  s->pass[b] = pass;
  s->refused[b] = refused;
}

typedef struct sweep_emit {
  ts_sweep* s;
  ts_sweep_row_fn fn;
  void* ctx;
} sweep_emit;

static int emit_row(void* owner, size_t index, size_t b) {
  const sweep_emit* e = owner;
  const ts_sweep* s = e->s;
  size_t n = (size_t)s->n;
  ts_sweep_row r = {index,           s->values + b * (size_t)s->naxes,
                    s->peak + b * n, s->rms + b * n,
                    s->util + b * n, s->pass[b],
                    s->refused[b]};
  return e->fn(e->ctx, &r);
}

ts_status ts_sweep_run(ts_sweep* s, ts_sweep_row_fn fn, void* ctx, size_t* refused, char* first_err,
                       size_t err_sz) {
  if (!s || !fn) return TS_ERR_USAGE;
  sweep_emit e = {s, fn, ctx};
  return ts_de_run(s->workers, sizeof *s->workers, s->nworkers, s->shard_points, s->set.block,
                   s->set.shard_k, s->set.shard_n, eval_point, emit_row, &e, s->refused, refused,
                   first_err, err_sz);
}
