// torquesize: inverse kinematics by damped least squares, and Cartesian tasks (see ik.h).
#include "torquesize/ik.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spatial.h"
#include "torquesize/dynamics.h"
#include "waypoints_internal.h"

#define TS_IK_PI 3.14159265358979323846
#define TS_IK_STEP_MAX 0.5  // largest step of one joint in one iteration (rad or m)

static const char* const k_ik_status_names[TS_IK_STATUS_COUNT] = {"converged", "unreachable"};

const char* ts_ik_status_name(ts_ik_status s) {
  return (int)s >= 0 && s < TS_IK_STATUS_COUNT ? k_ik_status_names[s] : "?";
}

ts_ik_settings ts_ik_default_settings(void) {
  ts_ik_settings s = {500, 1e-12, 1e-12, 1.0};
  return s;
}

//------------------------------------------------------------------------------------------------
// Rotations
//------------------------------------------------------------------------------------------------

void ts_ik_rpy_matrix(double R[9], const double rpy[3]) { ts_m3_rpy(R, rpy); }

void ts_ik_rotation_vector(double omega[3], const double R[9]) {
  // cos theta = (tr R - 1) / 2, sin theta a = vee(R - R') / 2
  double c = 0.5 * (R[0] + R[4] + R[8] - 1.0);
  double v[3] = {0.5 * (R[7] - R[5]), 0.5 * (R[2] - R[6]), 0.5 * (R[3] - R[1])};
  double s = ts_v3_norm(v);
  double theta = atan2(s, c);
  if (c > -0.5 || s > 1e-3) {
    // theta / sin theta is well conditioned away from pi (it tends to 1 at 0)
    double k = s > 1e-300 ? theta / s : 1.0;
    for (int i = 0; i < 3; i++) omega[i] = k * v[i];
    return;
  }
  // near pi: (R + R') / 2 = c I + (1 - c) a a'; a from the column of the largest diagonal,
  // its sign from v (which is sin theta a)
  double B[9];
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) B[3 * i + j] = 0.5 * (R[3 * i + j] + R[3 * j + i]);
    B[4 * i] -= c;
  }
  int k = B[0] >= B[4] && B[0] >= B[8] ? 0 : B[4] >= B[8] ? 1 : 2;
  double a[3] = {B[k], B[3 + k], B[6 + k]};
  double na = ts_v3_norm(a);
  for (int i = 0; i < 3; i++) a[i] /= na;
  if (ts_v3_dot(a, v) < 0) {
    for (int i = 0; i < 3; i++) a[i] = -a[i];
  }
  for (int i = 0; i < 3; i++) omega[i] = theta * a[i];
}

//------------------------------------------------------------------------------------------------
// Workspace
//------------------------------------------------------------------------------------------------

struct ts_ik_ws {
  int n;
  ts_dyn_ws* dyn;
  double* J;   // tool Jacobian, orientation rows scaled by w_r (6 x n)
  double* A;   // J' J over the error rows (n x n)
  double* L;   // Cholesky factor of A + lambda I over the free joints (n x n)
  double* g;   // J' e (n)
  double* h;   // step (n)
  double* qn;  // trial q (n)
  double* lo;  // ranges (n)
  double* hi;
  int* held;  // joint held on its bound for this step (n)
};

ts_ik_ws* ts_ik_ws_create(const ts_model* m) {
  if (!m || m->n < 1 || m->n > TS_MAX_DOF) return NULL;
  size_t n = (size_t)m->n;
  ts_ik_ws* w = calloc(1, sizeof *w + (6 * n + 2 * n * n + 5 * n) * sizeof(double));
  if (!w) return NULL;
  w->held = calloc(n, sizeof *w->held);
  w->dyn = ts_dyn_ws_create(m);
  if (!w->held || !w->dyn) {
    ts_ik_ws_destroy(w);
    return NULL;
  }
  w->n = m->n;
  double* b = (double*)(w + 1);
  w->J = b, b += 6 * n;
  w->A = b, b += n * n;
  w->L = b, b += n * n;
  w->g = b, b += n;
  w->h = b, b += n;
  w->qn = b, b += n;
  w->lo = b, b += n;
  w->hi = b;
  return w;
}

void ts_ik_ws_destroy(ts_ik_ws* w) {
  if (!w) return;
  ts_dyn_ws_destroy(w->dyn);
  free(w->held);
  free(w);
}

ts_status ts_ik_joint_range(const ts_model* m, int i, double lo_hi[2], char* err, size_t err_sz) {
  const ts_joint* j = &m->joints[i];
  if (!isnan(j->range[0]) && !isnan(j->range[1])) {
    lo_hi[0] = j->range[0], lo_hi[1] = j->range[1];
    return TS_OK;
  }
  if (j->type == TS_JOINT_REVOLUTE) {
    lo_hi[0] = -TS_IK_PI, lo_hi[1] = TS_IK_PI;
    return TS_OK;
  }
  if (err && err_sz) {
    snprintf(err, err_sz,
             "%s:%d:%d: error: joint '%s' is prismatic and has no range: inverse kinematics "
             "needs one (range: [lo, hi] in m)",
             m->source ? m->source : "model", j->line > 0 ? j->line : 1, j->col > 0 ? j->col : 1,
             j->name);
  }
  return TS_ERR_INPUT;
}

//------------------------------------------------------------------------------------------------
// Solver
//------------------------------------------------------------------------------------------------

// the weighted error e = [p_t - p; w_r omega] (3 or 6 rows) at q, its position and orientation
// parts; returns F = 1/2 e' e
static double pose_error(const ts_model* m, ts_ik_ws* w, double e[6], double* pe, double* re,
                         const double* q, const double pt[3], const double* Rt, double wr) {
  double R[9], p[3];
  ts_dyn_link_pose(m, w->dyn, R, p, m->n, q);
  for (int k = 0; k < 3; k++) e[k] = pt[k] - p[k];
  *pe = ts_v3_norm(e);
  double F = 0.5 * ts_v3_dot(e, e);
  *re = 0.0;
  if (Rt) {
    // omega = log(R_t R'), the rotation that takes the tool onto the target, base-frame axes
    double Re[9], om[3];
    for (int i = 0; i < 3; i++) {
      for (int j = 0; j < 3; j++) {
        Re[3 * i + j] =
            Rt[3 * i] * R[3 * j] + Rt[3 * i + 1] * R[3 * j + 1] + Rt[3 * i + 2] * R[3 * j + 2];
      }
    }
    ts_ik_rotation_vector(om, Re);
    *re = ts_v3_norm(om);
    for (int k = 0; k < 3; k++) e[3 + k] = wr * om[k];
    F += 0.5 * wr * wr * ts_v3_dot(om, om);
  }
  return F;
}

// J (rows scaled), A = J' J and g = J' e over nr rows at q
static void linearise(const ts_model* m, ts_ik_ws* w, const double* q, const double* e, int nr,
                      double wr) {
  int n = w->n;
  ts_dyn_jacobian(m, w->dyn, w->J, q);
  for (int k = 3 * n; k < 6 * n; k++) w->J[k] *= wr;
  for (int i = 0; i < n; i++) {
    double gi = 0.0;
    for (int r = 0; r < nr; r++) gi += w->J[r * n + i] * e[r];
    w->g[i] = gi;
    for (int j = 0; j <= i; j++) {
      double a = 0.0;
      for (int r = 0; r < nr; r++) a += w->J[r * n + i] * w->J[r * n + j];
      w->A[i * n + j] = w->A[j * n + i] = a;
    }
  }
}

// solve (A + lambda I) h = g over the joints not held (h = 0 for held ones) by Cholesky;
// -1 when the matrix is not positive definite
static int damped_step(ts_ik_ws* w, double lambda) {
  int n = w->n;
  double *L = w->L, *h = w->h;
  for (int i = 0; i < n; i++) {
    for (int j = 0; j <= i; j++) {
      double a = w->held[i] || w->held[j] ? (i == j ? 1.0 : 0.0) : w->A[i * n + j];
      if (i == j && !w->held[i]) a += lambda;
      for (int k = 0; k < j; k++) a -= L[i * n + k] * L[j * n + k];
      if (i == j) {
        if (!(a > 0)) return -1;
        L[i * n + i] = sqrt(a);
      } else {
        L[i * n + j] = a / L[j * n + j];
      }
    }
  }
  // L y = g, then L' h = y
  for (int i = 0; i < n; i++) {
    double y = w->held[i] ? 0.0 : w->g[i];
    for (int k = 0; k < i; k++) y -= L[i * n + k] * h[k];
    h[i] = y / L[i * n + i];
  }
  for (int i = n - 1; i >= 0; i--) {
    double x = h[i];
    for (int k = i + 1; k < n; k++) x -= L[k * n + i] * h[k];
    h[i] = x / L[i * n + i];
  }
  return 0;
}

static double clampd(double x, double lo, double hi) { return x < lo ? lo : x > hi ? hi : x; }

ts_status ts_ik_solve(const ts_model* m, ts_ik_ws* w, const ts_ik_settings* s, double* q,
                      ts_ik_result* res, const double p_target[3], const double* R_target) {
  ts_ik_settings set = s ? *s : ts_ik_default_settings();
  int n = m->n;
  if (!w || w->n != n) return TS_ERR_USAGE;
  for (int k = 0; k < 3; k++) {
    if (!isfinite(p_target[k])) return TS_ERR_INPUT;
  }
  for (int k = 0; R_target && k < 9; k++) {
    if (!isfinite(R_target[k])) return TS_ERR_INPUT;
  }
  for (int i = 0; i < n; i++) {
    double r[2];
    if (ts_ik_joint_range(m, i, r, NULL, 0) != TS_OK) return TS_ERR_INPUT;
    w->lo[i] = r[0], w->hi[i] = r[1];
    q[i] = clampd(isfinite(q[i]) ? q[i] : 0.0, r[0], r[1]);
  }
  double wr = set.rot_weight, e[6], en[6], pe, re, pen, ren;
  int nr = R_target ? 6 : 3;
  double F = pose_error(m, w, e, &pe, &re, q, p_target, R_target, wr);
  linearise(m, w, q, e, nr, wr);
  // lambda_0 = 1e-3 max diag(J' J)
  double amax = 0.0;
  for (int i = 0; i < n; i++) amax = fmax(amax, w->A[i * n + i]);
  double lambda = 1e-3 * (amax > 0 ? amax : 1.0), nu = 2.0;
  int it = 0, done = 0;
  while (!done && it < set.max_iter) {
    if (pe <= set.tol_pos && (!R_target || re <= set.tol_rot)) break;
    // a joint on a bound whose descent direction g points out of its range is held there
    double gmax = 0.0;
    for (int i = 0; i < n; i++) {
      w->held[i] = (q[i] <= w->lo[i] && w->g[i] < 0) || (q[i] >= w->hi[i] && w->g[i] > 0);
      if (!w->held[i]) gmax = fmax(gmax, fabs(w->g[i]));
    }
    // stationary: no free joint can lower F
    if (!(gmax > 0)) break;
    it++;
    if (damped_step(w, lambda) != 0) {
      lambda *= nu, nu *= 2.0;
      continue;
    }
    // at most TS_IK_STEP_MAX per joint (the direction kept), so that a far target does not
    // throw the arm into another basin; trial q_n = clamp(q + h), the step taken h_e = q_n - q
    double hmax = 0.0, hh = 0.0, qq = 0.0;
    for (int i = 0; i < n; i++) hmax = fmax(hmax, fabs(w->h[i]));
    double sc = hmax > TS_IK_STEP_MAX ? TS_IK_STEP_MAX / hmax : 1.0;
    for (int i = 0; i < n; i++) {
      w->qn[i] = clampd(q[i] + sc * w->h[i], w->lo[i], w->hi[i]);
      w->h[i] = w->qn[i] - q[i];
      hh += w->h[i] * w->h[i], qq += q[i] * q[i];
    }
    // the step no longer moves q: a minimum of F (within the ranges)
    if (sqrt(hh) <= 1e-15 * (sqrt(qq) + 1e-15)) break;
    double Fn = pose_error(m, w, en, &pen, &ren, w->qn, p_target, R_target, wr);
    // predicted decrease of the linear model: h_e' g - 1/2 h_e' A h_e
    double pred = 0.0;
    for (int i = 0; i < n; i++) {
      double Ah = 0.0;
      for (int j = 0; j < n; j++) Ah += w->A[i * n + j] * w->h[j];
      pred += w->h[i] * (w->g[i] - 0.5 * Ah);
    }
    double rho = pred > 0 ? (F - Fn) / pred : Fn < F ? 0.5 : -1.0;
    if (rho > 0) {
      memcpy(q, w->qn, (size_t)n * sizeof *q);
      memcpy(e, en, sizeof e);
      F = Fn, pe = pen, re = ren;
      linearise(m, w, q, e, nr, wr);
      double r3 = 2.0 * rho - 1.0;
      lambda *= fmax(1.0 / 3.0, 1.0 - r3 * r3 * r3);
      nu = 2.0;
    } else {
      lambda *= nu, nu *= 2.0;
      // no step of any length lowers F: a minimum that the model cannot resolve further
      if (!(lambda < 1e250)) done = 1;
    }
  }
  if (res) {
    res->status =
        pe <= set.tol_pos && (!R_target || re <= set.tol_rot) ? TS_IK_CONVERGED : TS_IK_UNREACHABLE;
    res->iterations = it;
    res->pos_err = pe;
    res->rot_err = re;
  }
  return TS_OK;
}

//------------------------------------------------------------------------------------------------
// Cartesian tasks
//------------------------------------------------------------------------------------------------

struct ts_task {
  const ts_waypoints* spec;
  ts_waypoints wq;      // the spec with q = qw, as the sampler sees it
  int n;                // model joints (= spec->ndof)
  int map[TS_MAX_DOF];  // model joint of spec column j
  int solved;           // 1 after a successful solve: q holds its solution
  double* q;            // joint waypoints of the last solve (nw x ndof, spec order)
  double* qw;           // this solve's (nw x ndof)
  ts_ik_result* res;    // per waypoint (nw)
  ts_ik_result* resw;   // this solve's (nw)
  ts_ik_ws* ik;
  ts_wp_scratch sc;
  int free_joints;  // the most joints a Cartesian waypoint of the last solve leaves free
  int free_at;      // that waypoint (from 0), -1 when none leaves any
};

void ts_task_destroy(ts_task* t) {
  if (!t) return;
  free(t->q), free(t->qw), free(t->res), free(t->resw);
  ts_ik_ws_destroy(t->ik);
  ts_wp_scratch_free(&t->sc);
  free(t);
}

static ts_status task_fail(const ts_waypoints* s, int line, int col, char* err, size_t err_sz,
                           const char* msg) {
  if (err && err_sz) {
    snprintf(err, err_sz, "%s:%d:%d: error: %s", s->source ? s->source : "?", line, col, msg);
  }
  return TS_ERR_INPUT;
}

ts_status ts_task_create(ts_task** out, const ts_waypoints* spec, const ts_model* m, char* err,
                         size_t err_sz) {
  *out = NULL;
  char msg[512];
  // the spec's joints are the model's, each once
  if (spec->ndof != m->n) {
    for (int i = 0; i < m->n; i++) {
      int found = 0;
      for (int j = 0; j < spec->ndof; j++) found |= strcmp(spec->names[j], m->joints[i].name) == 0;
      if (!found) {
        snprintf(msg, sizeof msg,
                 "joints: joint '%s' of model '%s' is not in the spec (a task moves every joint "
                 "of its model: list all %d)",
                 m->joints[i].name, m->name, m->n);
        return task_fail(spec, spec->joints_line, spec->joints_col, err, err_sz, msg);
      }
    }
  }
  ts_task* t = calloc(1, sizeof *t);
  if (!t) goto nomem;
  t->spec = spec;
  t->n = m->n;
  for (int j = 0; j < spec->ndof; j++) {
    t->map[j] = ts_model_joint_index(m, spec->names[j]);
    if (t->map[j] < 0) {
      snprintf(msg, sizeof msg, "joints[%d]: model '%s' has no joint '%s'", j, m->name,
               spec->names[j]);
      ts_task_destroy(t);
      return task_fail(spec, spec->joints_line, spec->joints_col, err, err_sz, msg);
    }
  }
  for (int i = 0; i < m->n; i++) {
    double r[2];
    if (ts_ik_joint_range(m, i, r, err, err_sz) != TS_OK) {
      ts_task_destroy(t);
      return TS_ERR_INPUT;
    }
  }
  size_t nq = (size_t)spec->nw * (size_t)spec->ndof;
  t->q = malloc(nq * sizeof *t->q);
  t->qw = malloc(nq * sizeof *t->qw);
  t->res = calloc((size_t)spec->nw, sizeof *t->res);
  t->resw = calloc((size_t)spec->nw, sizeof *t->resw);
  t->ik = ts_ik_ws_create(m);
  if (!t->q || !t->qw || !t->res || !t->resw || !t->ik) goto nomem;
  if (ts_wp_scratch_init(&t->sc, spec) != TS_OK) goto nomem;
  memcpy(t->q, spec->q, nq * sizeof *t->q);
  t->wq = *spec;
  t->wq.q = t->qw;
  t->wq.ncart = 0;
  *out = t;
  return TS_OK;
nomem:
  ts_task_destroy(t);
  if (err && err_sz) snprintf(err, err_sz, "%s: error: out of memory", spec->source);
  return TS_ERR_NOMEM;
}

const double* ts_task_q(const ts_task* t) { return t->q; }

ts_ik_result ts_task_result(const ts_task* t, int i) { return t->res[i]; }

void ts_task_reset(ts_task* t) { t->solved = 0; }

int ts_task_free_joints(const ts_task* t, int* waypoint) {
  if (waypoint) *waypoint = t->free_at;
  return t->free_joints;
}

// the rank of the r x n matrix J (row-major, r <= 6): that of J J' by Cholesky with diagonal
// pivoting, a pivot below 1e-10 of the largest diagonal counting as zero
static int jacobian_rank(const double* J, int r, int n) {
  double G[36];
  for (int a = 0; a < r; a++) {
    for (int b = 0; b < r; b++) {
      double sum = 0;
      for (int k = 0; k < n; k++) sum += J[a * n + k] * J[b * n + k];
      G[a * 6 + b] = sum;
    }
  }
  double big = 0;
  for (int a = 0; a < r; a++) big = fmax(big, G[a * 6 + a]);
  int rank = 0, used[6] = {0};
  for (int step = 0; step < r; step++) {
    int p = -1;
    for (int a = 0; a < r; a++) {
      if (!used[a] && (p < 0 || G[a * 6 + a] > G[p * 6 + p])) p = a;
    }
    if (!(G[p * 6 + p] > 1e-10 * big)) break;
    used[p] = 1;
    rank++;
    double d = G[p * 6 + p];
    for (int a = 0; a < r; a++) {
      for (int b = 0; b < r; b++) {
        if (!used[a] && !used[b]) G[a * 6 + b] -= G[a * 6 + p] * G[p * 6 + b] / d;
      }
    }
  }
  return rank;
}

void ts_task_seed(ts_task* t, const double* q) {
  memcpy(t->q, q, (size_t)t->spec->nw * (size_t)t->spec->ndof * sizeof *t->q);
  t->solved = 1;
}

ts_status ts_task_solve(ts_task* t, const ts_model* m, ts_traj** traj, char* err, size_t err_sz) {
  const ts_waypoints* s = t->spec;
  int nd = s->ndof;
  if (m->n != t->n) return TS_ERR_USAGE;
  for (int i = 0; i < s->nw; i++) {
    double* qi = &t->qw[(size_t)i * nd];
    const double* qs = &s->q[(size_t)i * nd];
    ts_ik_result* r = &t->resw[i];
    if (!s->xyz || isnan(s->xyz[(size_t)i * 3])) {
      // a joint waypoint
      memcpy(qi, qs, (size_t)nd * sizeof *qi);
      r->status = TS_IK_CONVERGED, r->iterations = 0, r->pos_err = r->rot_err = 0.0;
      continue;
    }
    // the seed: this waypoint's last solution, else the waypoint before, else `seed` or 0
    const double* seed = t->solved     ? &t->q[(size_t)i * nd]
                         : i > 0       ? &t->qw[(size_t)(i - 1) * nd]
                         : s->has_seed ? s->seed
                                       : NULL;
    double qm[TS_MAX_DOF];
    for (int j = 0; j < nd; j++) qm[t->map[j]] = seed ? seed[j] : 0.0;
    const double* rpy = &s->rpy[(size_t)i * 3];
    double R[9];
    int orient = !isnan(rpy[0]);
    if (orient) ts_ik_rpy_matrix(R, rpy);
    ts_status st = ts_ik_solve(m, t->ik, NULL, qm, r, &s->xyz[(size_t)i * 3], orient ? R : NULL);
    if (st != TS_OK) {
      return task_fail(s, s->line[i], s->col[i], err, err_sz,
                       "the model cannot be solved for a tool pose (a prismatic joint without a "
                       "range, or a pose that is not finite)");
    }
    if (r->status != TS_IK_CONVERGED) {
      char msg[256];
      if (orient) {
        snprintf(msg, sizeof msg,
                 "waypoint %d: the tool pose is unreachable: it misses by %.4g m and %.4g deg",
                 i + 1, r->pos_err, r->rot_err * 180.0 / TS_IK_PI);
      } else {
        snprintf(msg, sizeof msg, "waypoint %d: the tool pose is unreachable: it misses by %.4g m",
                 i + 1, r->pos_err);
      }
      return task_fail(s, s->line[i], s->col[i], err, err_sz, msg);
    }
    for (int j = 0; j < nd; j++) qi[j] = qm[t->map[j]];
  }
  // the joints a waypoint leaves free: the model's joints less the rank of the Jacobian rows it
  // asks for (position, and orientation with rpy) at its solution
  t->free_joints = 0, t->free_at = -1;
  for (int i = 0; i < s->nw && s->xyz; i++) {
    if (isnan(s->xyz[(size_t)i * 3])) continue;
    double qm[TS_MAX_DOF];
    for (int j = 0; j < nd; j++) qm[t->map[j]] = t->qw[(size_t)i * nd + j];
    ts_dyn_jacobian(m, t->ik->dyn, t->ik->J, qm);
    int rows = isnan(s->rpy[(size_t)i * 3]) ? 3 : 6;
    int f = m->n - jacobian_rank(t->ik->J, rows, m->n);
    if (f > t->free_joints) t->free_joints = f, t->free_at = i;
  }
  ts_status st = ts_wp_sample(&t->wq, &t->sc, traj, err, err_sz);
  if (st != TS_OK) return st;
  size_t nq = (size_t)s->nw * (size_t)nd;
  memcpy(t->q, t->qw, nq * sizeof *t->q);
  memcpy(t->res, t->resw, (size_t)s->nw * sizeof *t->res);
  t->solved = 1;
  return TS_OK;
}
