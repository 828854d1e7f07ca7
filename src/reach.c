// torquesize: the reach of an arm (see reach.h).
#include "torquesize/reach.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "search_util.h"
#include "torquesize/dynamics.h"
#include "torquesize/worst.h"

static const double PI = 3.14159265358979323846;

struct ts_reach_ws {
  int n;
  ts_reach_settings s;
  ts_dyn_ws* w;
  double *grid_f, *cand_f, *cand_x;
  // the search under way
  const ts_model* m;
  double z0[3], p0[3];                    // the first joint's axis and a point on it (base)
  double lo[TS_MAX_DOF], hi[TS_MAX_DOF];  // the joint ranges (rad or m)
  double q0[TS_MAX_DOF];                  // where a joint that does not matter is held
  unsigned primes[TS_MAX_DOF];            // Halton bases
  int nv, var[TS_MAX_DOF];                // the joints searched
  double vlo[TS_MAX_DOF], vhi[TS_MAX_DOF];
  double q[TS_MAX_DOF];  // the pose evaluated
  int evals, ncand;
  double best_f, best_x[TS_MAX_DOF];  // the best evaluation of r^2
};

const char* ts_reach_method_name(ts_reach_method m) {
  static const char* const names[TS_REACH_METHOD_COUNT] = {"constant", "closed-form", "grid",
                                                           "global", "local"};
  return (unsigned)m < TS_REACH_METHOD_COUNT ? names[m] : NULL;
}

ts_reach_settings ts_reach_default_settings(void) {
  ts_reach_settings s = {721, 181, 20000, 4000, 8, 4000, 1e-10, 1u};
  return s;
}

//------------------------------------------------------------------------------------------------
// Workspace
//------------------------------------------------------------------------------------------------

ts_status ts_reach_ws_create(ts_reach_ws** out, const ts_model* m, const ts_reach_settings* s) {
  if (!out) return TS_ERR_USAGE;
  *out = NULL;
  if (!m || m->n < 1 || m->n > TS_MAX_DOF) return TS_ERR_USAGE;
  ts_reach_settings st = s ? *s : ts_reach_default_settings();
  if (st.grid_1d < 3 || st.grid_2d < 3 || st.grid_2d > 4096 || st.max_evaluations < 1 ||
      st.samples < 0 || st.starts < 1 || st.polish_evaluations < 1 || !(st.xtol > 0)) {
    return TS_ERR_USAGE;
  }
  ts_reach_ws* W = calloc(1, sizeof *W);
  if (!W) return TS_ERR_NOMEM;
  W->n = m->n;
  W->s = st;
  ts_search_primes(W->primes, TS_MAX_DOF);
  size_t ng = (size_t)st.grid_2d * (size_t)st.grid_2d;
  if (ng < (size_t)st.grid_1d) ng = (size_t)st.grid_1d;
  W->w = ts_dyn_ws_create(m);
  W->grid_f = malloc(ng * sizeof *W->grid_f);
  W->cand_f = malloc((size_t)(st.starts + 1) * sizeof *W->cand_f);
  W->cand_x = malloc((size_t)(st.starts + 1) * TS_MAX_DOF * sizeof *W->cand_x);
  if (!W->w || !W->grid_f || !W->cand_f || !W->cand_x) {
    ts_reach_ws_destroy(W);
    return TS_ERR_NOMEM;
  }
  *out = W;
  return TS_OK;
}

void ts_reach_ws_destroy(ts_reach_ws* w) {
  if (!w) return;
  ts_dyn_ws_destroy(w->w);
  free(w->grid_f);
  free(w->cand_f);
  free(w->cand_x);
  free(w);
}

//------------------------------------------------------------------------------------------------
// The function searched
//------------------------------------------------------------------------------------------------

// the first joint's axis z0 and origin p0 in the base frame: joint frame F_0 = X_0 Jz(q_0), and
// Jz moves along or about z through the origin, so z0 is X_R's third column and p0 is X_p
static void first_axis(const ts_model* m, double z0[3], double p0[3]) {
  const ts_joint_derived* d = &m->joints[0].dv;
  for (int r = 0; r < 3; r++) z0[r] = d->X_R[3 * r + 2], p0[r] = d->X_p[r];
  double l = sqrt(z0[0] * z0[0] + z0[1] * z0[1] + z0[2] * z0[2]);
  for (int r = 0; r < 3; r++) z0[r] /= l;
}

// r^2 = |v x z0|^2, v = p - p0
static double dist2(const double p[3], const double p0[3], const double z0[3]) {
  double v[3] = {p[0] - p0[0], p[1] - p0[1], p[2] - p0[2]};
  double c[3] = {v[1] * z0[2] - v[2] * z0[1], v[2] * z0[0] - v[0] * z0[2],
                 v[0] * z0[1] - v[1] * z0[0]};
  return c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
}

// r^2 at the pose W->q
static double eval_pose(ts_reach_ws* W) {
  double p[3];
  W->evals++;
  ts_dyn_link_pose(W->m, W->w, NULL, p, W->m->n, W->q);
  return dist2(p, W->p0, W->z0);
}

double ts_reach_distance(const ts_model* m, ts_reach_ws* w, const double* q) {
  double z0[3], p0[3], p[3];
  first_axis(m, z0, p0);
  ts_dyn_link_pose(m, w->w, NULL, p, m->n, q);
  return sqrt(dist2(p, p0, z0));
}

static void set_vars(ts_reach_ws* W, const double* x) {
  for (int k = 0; k < W->nv; k++) W->q[W->var[k]] = x[k];
}

// evaluate at x, keeping the best point of the search
static double eval_x(ts_reach_ws* W, const double* x) {
  set_vars(W, x);
  double f = eval_pose(W);
  if (f > W->best_f) {
    W->best_f = f;
    memcpy(W->best_x, x, (size_t)W->nv * sizeof *x);
  }
  return f;
}

static double nl_objective(unsigned nx, const double* x, double* grad, void* ctx) {
  if (grad) memset(grad, 0, nx * sizeof *grad);  // (derivative-free methods only)
  return eval_x(ctx, x);
}

// Fill W->var with the joints (after the first) r depends on: at 4 Halton poses over the box,
// each joint is moved to 3 other values; a change above rounding marks it.
static void find_vars(ts_reach_ws* W) {
  int n = W->m->n, dep[TS_MAX_DOF] = {0};
  W->nv = 0;
  for (int k = 1; k < n; k++) W->var[W->nv++] = k;
  static const double moves[3] = {0.17, 0.5, 0.83};
  double x[TS_MAX_DOF];
  for (unsigned p = 1; p <= 4; p++) {
    for (int c = 0; c < W->nv; c++) {
      int k = W->var[c];
      x[c] = W->lo[k] + (W->hi[k] - W->lo[k]) * ts_search_halton(p, W->primes[c]);
    }
    set_vars(W, x);
    double f0 = eval_pose(W);
    for (int c = 0; c < W->nv; c++) {
      int k = W->var[c];
      if (dep[c]) continue;
      double keep = x[c];
      for (int t = 0; t < 3 && !dep[c]; t++) {
        x[c] = W->lo[k] + (W->hi[k] - W->lo[k]) * moves[t];
        set_vars(W, x);
        dep[c] = fabs(eval_pose(W) - f0) > 1e-12 * (1 + f0);
      }
      x[c] = keep;
      set_vars(W, x);
    }
  }
  int nv = 0;
  for (int c = 0; c < W->nv; c++) {
    if (!dep[c]) continue;
    int k = W->var[c];
    W->var[nv] = k;
    W->vlo[nv] = W->lo[k], W->vhi[nv] = W->hi[k];
    nv++;
  }
  W->nv = nv;
}

//------------------------------------------------------------------------------------------------
// Searches
//------------------------------------------------------------------------------------------------

// the search under way as search_util sees it
static ts_search search_of(ts_reach_ws* W) {
  ts_search S = {W->nv,
                 W->vlo,
                 W->vhi,
                 W->primes,
                 W->grid_f,
                 W->cand_f,
                 W->cand_x,
                 &W->ncand,
                 TS_MAX_DOF,
                 W->s.starts,
                 W->s.polish_evaluations,
                 W->s.xtol,
                 W->s.seed,
                 nl_objective,
                 W,
                 &W->best_f,
                 W->best_x};
  return S;
}

// one angle t: p is affine in (cos t, sin t), so r^2 = c + a1 cos t + b1 sin t + a2 cos 2t +
// b2 sin 2t; its maximum over [lo, hi] is at an end or where the derivative
// -a1 sin t + b1 cos t - 2 a2 sin 2t + 2 b2 cos 2t changes sign. 1 when the fit does not hold.
static int closed_form(ts_reach_ws* W) {
  double lo = W->vlo[0], hi = W->vhi[0];
  // r^2 at five angles 72 deg apart: the discrete Fourier coefficients are exact for degree 2
  double c = 0, a1 = 0, b1 = 0, a2 = 0, b2 = 0, scale = 0;
  for (int k = 0; k < 5; k++) {
    double t = lo + 2 * PI * k / 5;
    double f = eval_x(W, &t);
    c += f / 5, a1 += 2 * f * cos(t) / 5, b1 += 2 * f * sin(t) / 5;
    a2 += 2 * f * cos(2 * t) / 5, b2 += 2 * f * sin(2 * t) / 5;
    scale = fmax(scale, f);
  }
  for (int k = 0; k < 2; k++) {
    double t = lo + (hi - lo) * (k ? 0.71 : 0.37);
    double f = eval_x(W, &t);
    double g = c + a1 * cos(t) + b1 * sin(t) + a2 * cos(2 * t) + b2 * sin(2 * t);
    if (fabs(f - g) > 1e-10 * (1 + scale)) return 1;
  }
  eval_x(W, &lo);
  eval_x(W, &hi);
  // bracket the derivative's sign changes on a grid of at most 0.25 deg, then bisect
  int N = (int)ceil((hi - lo) / (PI / 720));
  if (N < 1) N = 1;
  double ta = lo, da = -a1 * sin(ta) + b1 * cos(ta) - 2 * a2 * sin(2 * ta) + 2 * b2 * cos(2 * ta);
  for (int k = 1; k <= N; k++) {
    double tb = k == N ? hi : lo + (hi - lo) * k / N;
    double db = -a1 * sin(tb) + b1 * cos(tb) - 2 * a2 * sin(2 * tb) + 2 * b2 * cos(2 * tb);
    if (da > 0 && db <= 0) {
      // a maximum in [ta, tb]
      double u = ta, v = tb;
      for (int it = 0; it < 200 && v - u > 0; it++) {
        double mid = 0.5 * (u + v);
        if (mid <= u || mid >= v) break;
        double dm = -a1 * sin(mid) + b1 * cos(mid) - 2 * a2 * sin(2 * mid) + 2 * b2 * cos(2 * mid);
        if (dm > 0) {
          u = mid;
        } else {
          v = mid;
        }
      }
      eval_x(W, &u);
      eval_x(W, &v);
    }
    ta = tb, da = db;
  }
  return 0;
}

// the bound of reach.h: o_i the origins of the joint frames F_i = F_(i-1) X_i Jz(q_i) at q
static double upper_bound(const ts_model* m, ts_reach_ws* W, const double* q) {
  int n = m->n;
  for (int i = 1; i < n; i++) {
    if (m->joints[i].type != TS_JOINT_REVOLUTE) return NAN;
  }
  double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, o[3] = {0, 0, 0}, prev[3] = {0, 0, 0};
  double b = 0;
  for (int i = 0; i < n; i++) {
    const ts_joint_derived* d = &m->joints[i].dv;
    // F = F X_i: o += R X_p, R = R X_R
    double Rn[9], on[3];
    for (int r = 0; r < 3; r++) {
      on[r] = o[r] + R[3 * r] * d->X_p[0] + R[3 * r + 1] * d->X_p[1] + R[3 * r + 2] * d->X_p[2];
      for (int c = 0; c < 3; c++) {
        Rn[3 * r + c] =
            R[3 * r] * d->X_R[c] + R[3 * r + 1] * d->X_R[3 + c] + R[3 * r + 2] * d->X_R[6 + c];
      }
    }
    // then Jz(q_i): a rotation about z (the origin stays), or a move along z (i = 0 only)
    if (m->joints[i].type == TS_JOINT_PRISMATIC) {
      for (int r = 0; r < 3; r++) on[r] += Rn[3 * r + 2] * q[i];
    } else {
      double cq = cos(q[i]), sq = sin(q[i]);
      for (int r = 0; r < 3; r++) {
        double x = Rn[3 * r], y = Rn[3 * r + 1];
        Rn[3 * r] = x * cq + y * sq, Rn[3 * r + 1] = -x * sq + y * cq;
      }
    }
    memcpy(R, Rn, sizeof R);
    memcpy(o, on, sizeof o);
    if (i == 1) b += sqrt(dist2(o, W->p0, W->z0));
    if (i >= 2) {
      double e[3] = {o[0] - prev[0], o[1] - prev[1], o[2] - prev[2]};
      b += sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    }
    memcpy(prev, o, sizeof o);
  }
  double p[3];
  ts_dyn_link_pose(m, W->w, NULL, p, n, q);
  if (n == 1) return sqrt(dist2(p, W->p0, W->z0));
  double e[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
  return b + sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
}

// the search's set-up for m: its first axis and the joints' ranges (and where the first joint is
// held); TS_ERR_INPUT (message in err) for a prismatic joint without a range
static ts_status setup(const ts_model* m, ts_reach_ws* W, char* err, size_t err_sz) {
  int n = m->n;
  W->m = m;
  first_axis(m, W->z0, W->p0);
  // the ranges; the first joint's is not needed (it does not change r)
  for (int k = 0; k < n; k++) {
    double r[2];
    if (ts_worst_range(&m->joints[k], r) != TS_OK) {
      if (k == 0) {
        r[0] = r[1] = 0;
      } else {
        if (err && err_sz) {
          snprintf(err, err_sz,
                   "joint '%s' is prismatic and has no range: reach needs its travel "
                   "(range: [lo, hi] in m)",
                   m->joints[k].name);
        }
        return TS_ERR_INPUT;
      }
    }
    W->lo[k] = r[0], W->hi[k] = r[1];
    W->q0[k] = r[0] <= 0 && 0 <= r[1] ? 0.0 : 0.5 * (r[0] + r[1]);
  }
  return TS_OK;
}

// the result at the pose W->q
static void result(const ts_model* m, ts_reach_ws* W, ts_reach_method method, int evals,
                   ts_reach_result* out) {
  int n = m->n;
  memset(out, 0, sizeof *out);
  ts_dyn_link_pose(m, W->w, NULL, out->p, n, W->q);
  out->reach = sqrt(dist2(out->p, W->p0, W->z0));
  memcpy(out->q, W->q, (size_t)n * sizeof *out->q);
  out->bound = upper_bound(m, W, W->q);
  out->proven = !isnan(out->bound) && out->reach >= out->bound - 1e-9;
  out->method = method;
  out->vars = W->nv;
  out->evaluations = evals + 1;
}

ts_status ts_reach_track(const ts_model* m, ts_reach_ws* W, const double* q_start,
                         ts_reach_result* out, char* err, size_t err_sz) {
  if (err && err_sz) err[0] = 0;
  if (!m || !W || !q_start || !out || m->n != W->n) return TS_ERR_USAGE;
  ts_status st = setup(m, W, err, err_sz);
  if (st != TS_OK) return st;
  int n = m->n;
  memcpy(W->q, W->q0, (size_t)n * sizeof *W->q);
  W->evals = 0;
  W->best_f = -1;
  // every joint after the first (which changes nothing), from q_start clamped to the ranges
  W->nv = 0;
  double x[TS_MAX_DOF];
  for (int k = 1; k < n; k++) {
    W->var[W->nv] = k;
    W->vlo[W->nv] = W->lo[k], W->vhi[W->nv] = W->hi[k];
    x[W->nv] = fmin(fmax(q_start[k], W->lo[k]), W->hi[k]);
    if (W->hi[k] > W->lo[k]) W->nv++;
  }
  if (W->nv > 0) {
    (void)eval_x(W, x);  // the start itself: the result is never below it
    ts_search S = search_of(W);
    st = ts_search_nlopt(&S, W->nv == 1 ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA, x,
                         W->s.polish_evaluations);
    if (st != TS_OK) return st;
    set_vars(W, W->best_x);
  }
  result(m, W, W->nv == 0 ? TS_REACH_CONSTANT : TS_REACH_LOCAL, W->evals, out);
  return TS_OK;
}

ts_status ts_reach(const ts_model* m, ts_reach_ws* W, ts_reach_result* out, char* err,
                   size_t err_sz) {
  if (err && err_sz) err[0] = 0;
  if (!m || !W || !out || m->n != W->n) return TS_ERR_USAGE;
  int n = m->n;
  ts_status st0 = setup(m, W, err, err_sz);
  if (st0 != TS_OK) return st0;
  memcpy(W->q, W->q0, (size_t)n * sizeof *W->q);
  W->evals = 0;
  W->ncand = 0;
  W->best_f = -1;
  find_vars(W);
  memcpy(W->q, W->q0, (size_t)n * sizeof *W->q);
  W->best_f = -1;
  ts_status st = TS_OK;
  ts_reach_method method;
  if (W->nv == 0) {
    method = TS_REACH_CONSTANT;
  } else if (W->nv == 1 && m->joints[W->var[0]].type == TS_JOINT_REVOLUTE && closed_form(W) == 0) {
    method = TS_REACH_CLOSED_FORM;
  } else if (W->nv <= 2) {
    method = TS_REACH_GRID;
    ts_search S = search_of(W);
    st = ts_search_grid(&S, W->nv == 1 ? W->s.grid_1d : W->s.grid_2d);
  } else {
    method = TS_REACH_GLOBAL;
    ts_search S = search_of(W);
    st = ts_search_global(&S, W->s.samples, W->s.max_evaluations);
  }
  if (st != TS_OK) return st;
  // the best point, evaluated once more
  if (W->nv > 0) set_vars(W, W->best_x);
  result(m, W, method, W->evals, out);
  return TS_OK;
}
