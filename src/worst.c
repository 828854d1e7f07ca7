// torquesize: the worst pose and the worst state of an arm (see worst.h).
#include "torquesize/worst.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "search_util.h"
#include "torquesize/dynamics.h"

static const double PI = 3.14159265358979323846;

#define VAR_MAX (2 * TS_MAX_DOF)  // search variables: q (n), then qd (n)

struct ts_worst {
  const ts_model* m;
  ts_worst_settings s;
  ts_dyn_ws* w;
  double lo[TS_MAX_DOF], hi[TS_MAX_DOF];  // the joint ranges (rad or m)
  double q0[TS_MAX_DOF];                  // where a variable that does not matter is held
  unsigned primes[VAR_MAX];               // Halton bases
  double *M, *tau, *grid_f, *cand_f, *cand_x;
  // the search under way: joint i, holding or dynamic, the Coulomb sign
  int i, dynamic, csign;
  double A[TS_MAX_DOF], V[TS_MAX_DOF];
  int nv, var[VAR_MAX];  // the variables searched: k < n is q_k, k >= n is qd_(k - n)
  double vlo[VAR_MAX], vhi[VAR_MAX];
  double q[TS_MAX_DOF], qd[TS_MAX_DOF];  // the state evaluated
  double last;                           // the signed H_i or b_i of the last evaluation
  int evals, ncand;
  double best_f, best_x[VAR_MAX];  // the best evaluation of the search
};

const char* ts_worst_method_name(ts_worst_method m) {
  static const char* const names[TS_WORST_METHOD_COUNT] = {"constant", "closed-form", "grid",
                                                           "global"};
  return (unsigned)m < TS_WORST_METHOD_COUNT ? names[m] : NULL;
}

ts_worst_settings ts_worst_default_settings(void) {
  ts_worst_settings s = {721, 181, 20000, 4000, 8, 4000, 1e-9, 1u};
  return s;
}

ts_status ts_worst_range(const ts_joint* j, double lohi[2]) {
  if (!isnan(j->range[0])) {
    lohi[0] = j->range[0], lohi[1] = j->range[1];
    return TS_OK;
  }
  if (j->type == TS_JOINT_PRISMATIC) return TS_ERR_INPUT;
  lohi[0] = -PI, lohi[1] = PI;
  return TS_OK;
}

double ts_worst_brake_limit(const ts_joint* j) {
  const ts_brake* b = &j->train.brake;
  if (!b->given || !isfinite(b->holding_torque)) return NAN;
  return b->holding_torque * j->act.gear_ratio;
}

const char* ts_worst_limit_name(ts_worst_limit k) {
  static const char* const names[TS_WORST_LIMIT_COUNT] = {
      "worst_holding_peak", "worst_holding_gear_peak", "worst_holding_brake"};
  return (unsigned)k < TS_WORST_LIMIT_COUNT ? names[k] : NULL;
}

int ts_worst_check_limits(const ts_model* m, const ts_joint_check* jc, double margin,
                          const ts_worst_joint* h, ts_worst_check* out) {
  int all = 1;
  for (int i = 0; i < m->n; i++) {
    const ts_joint* j = &m->joints[i];
    ts_worst_check* c = &out[i];
    const ts_gear* g = &j->train.gear;
    c->limit[TS_WORST_LIMIT_PEAK] = jc ? jc[i].limit[TS_LIMIT_PEAK] : j->act.peak;
    c->limit[TS_WORST_LIMIT_GEAR_PEAK] = jc                        ? jc[i].limit[TS_LIMIT_GEAR_PEAK]
                                         : g->type != TS_GEAR_NONE ? g->repeated_peak
                                                                   : NAN;
    c->limit[TS_WORST_LIMIT_BRAKE] = ts_worst_brake_limit(j);
    c->ok = 1;
    for (int k = 0; k < TS_WORST_LIMIT_COUNT; k++) {
      double l = c->limit[k];
      c->util[k] = isnan(l) ? NAN : h[i].value / l;
      c->pass[k] = isnan(l) || h[i].value <= (1.0 - margin) * l;
      c->ok &= c->pass[k];
    }
    all &= c->ok;
  }
  return all;
}

//------------------------------------------------------------------------------------------------
// Workspace
//------------------------------------------------------------------------------------------------

ts_status ts_worst_create(ts_worst** out, const ts_model* m, const ts_worst_settings* s, char* err,
                          size_t err_sz) {
  if (err && err_sz) err[0] = 0;
  if (!out) return TS_ERR_USAGE;
  *out = NULL;
  if (!m || m->n < 1 || m->n > TS_MAX_DOF) return TS_ERR_USAGE;
  ts_worst_settings st = s ? *s : ts_worst_default_settings();
  if (st.grid_1d < 3 || st.grid_2d < 3 || st.grid_2d > 4096 || st.max_evaluations < 1 ||
      st.samples < 0 || st.starts < 1 || st.polish_evaluations < 1 || !(st.xtol > 0)) {
    return TS_ERR_USAGE;
  }
  ts_worst* W = calloc(1, sizeof *W);
  if (!W) return TS_ERR_NOMEM;
  W->m = m;
  W->s = st;
  int n = m->n;
  for (int k = 0; k < n; k++) {
    double r[2];
    if (ts_worst_range(&m->joints[k], r) != TS_OK) {
      if (err && err_sz) {
        snprintf(err, err_sz,
                 "joint '%s' is prismatic and has no range: the worst case needs its travel "
                 "(range: [lo, hi] in m)",
                 m->joints[k].name);
      }
      free(W);
      return TS_ERR_INPUT;
    }
    W->lo[k] = r[0], W->hi[k] = r[1];
    W->q0[k] = r[0] <= 0 && 0 <= r[1] ? 0.0 : 0.5 * (r[0] + r[1]);
  }
  ts_search_primes(W->primes, VAR_MAX);
  size_t ng = (size_t)st.grid_2d * (size_t)st.grid_2d;
  if (ng < (size_t)st.grid_1d) ng = (size_t)st.grid_1d;
  W->w = ts_dyn_ws_create(m);
  W->M = malloc((size_t)n * n * sizeof *W->M);
  W->tau = malloc((size_t)n * sizeof *W->tau);
  W->grid_f = malloc(ng * sizeof *W->grid_f);
  W->cand_f = malloc((size_t)(st.starts + 1) * sizeof *W->cand_f);
  W->cand_x = malloc((size_t)(st.starts + 1) * VAR_MAX * sizeof *W->cand_x);
  if (!W->w || !W->M || !W->tau || !W->grid_f || !W->cand_f || !W->cand_x) {
    ts_worst_destroy(W);
    return TS_ERR_NOMEM;
  }
  *out = W;
  return TS_OK;
}

void ts_worst_destroy(ts_worst* w) {
  if (!w) return;
  ts_dyn_ws_destroy(w->w);
  free(w->M);
  free(w->tau);
  free(w->grid_f);
  free(w->cand_f);
  free(w->cand_x);
  free(w);
}

//------------------------------------------------------------------------------------------------
// The functions searched
//------------------------------------------------------------------------------------------------

// H_i(q) = G_i(q) + k_i (q_i - q_rest,i)
static double holding(ts_worst* W, const double* q) {
  const ts_joint* j = &W->m->joints[W->i];
  ts_dyn_gravity(W->m, W->w, W->tau, q);
  return W->tau[W->i] + j->stiffness * (q[W->i] - j->rest);
}

double ts_worst_dynamic_value(ts_worst* W, int i, const double* q, const double* qd,
                              const double* A, int csign) {
  const ts_model* m = W->m;
  const ts_joint* j = &m->joints[i];
  int n = m->n;
  // b_i = [C qd + G]_i + viscous qd_i + coulomb sign + k (q_i - q_rest)
  ts_dyn_rne(m, W->w, W->tau, q, qd, NULL);
  double b = W->tau[i] + j->viscous * qd[i] + j->coulomb * (csign < 0 ? -1.0 : 1.0) +
             j->stiffness * (q[i] - j->rest);
  W->last = b;
  // + sum_j |M_ij + N^2 Jm delta_ij| A_j
  double sum = 0;
  int any = 0;
  for (int k = 0; A && k < n; k++) any |= A[k] > 0;
  if (any) {
    ts_dyn_mass_matrix(m, W->w, W->M, q);
    for (int k = 0; k < n; k++) {
      double Mik = W->M[i * n + k];
      if (k == i) Mik += j->act.gear_ratio * j->act.gear_ratio * j->act.rotor_inertia;
      sum += fabs(Mik) * A[k];
    }
  }
  return fabs(b) + sum;
}

// the value searched at the current state W->q, W->qd
static double eval_state(ts_worst* W) {
  W->evals++;
  if (W->dynamic) return ts_worst_dynamic_value(W, W->i, W->q, W->qd, W->A, W->csign);
  W->last = holding(W, W->q);
  return fabs(W->last);
}

// the state for the search variables x (nv); the others keep their values
static void set_vars(ts_worst* W, const double* x) {
  int n = W->m->n;
  for (int k = 0; k < W->nv; k++) {
    int v = W->var[k];
    if (v < n) {
      W->q[v] = x[k];
    } else {
      W->qd[v - n] = x[k];
    }
  }
}

// evaluate at x, keeping the best point of the search
static double eval_x(ts_worst* W, const double* x) {
  set_vars(W, x);
  double f = eval_state(W);
  if (f > W->best_f) {
    W->best_f = f;
    memcpy(W->best_x, x, (size_t)W->nv * sizeof *x);
  }
  return f;
}

static double nl_objective(unsigned nx, const double* x, double* grad, void* ctx) {
  (void)nx;
  if (grad) memset(grad, 0, nx * sizeof *grad);  // (derivative-free methods only)
  return eval_x(ctx, x);
}

//------------------------------------------------------------------------------------------------
// Which variables matter
//------------------------------------------------------------------------------------------------

// bounds of variable v (q_k or qd_k) in the search under way
static void var_bounds(const ts_worst* W, int v, double* lo, double* hi) {
  int n = W->m->n;
  if (v < n) {
    *lo = W->lo[v], *hi = W->hi[v];
    return;
  }
  int k = v - n;
  *lo = -W->V[k], *hi = W->V[k];
  // the joint's own speed: the half of the box where its Coulomb term has the sign searched
  if (k == W->i && W->m->joints[k].coulomb != 0) {
    if (W->csign > 0) {
      *lo = 0;
    } else {
      *hi = 0;
    }
  }
}

// Fill W->var with the variables the value depends on: at 4 Halton states over the box, each
// candidate is moved to 3 other values; a change above rounding marks it.
static void find_vars(ts_worst* W) {
  int n = W->m->n, nc = 0, cand[VAR_MAX], dep[VAR_MAX];
  for (int k = 0; k < n; k++) cand[nc++] = k;
  for (int k = 0; W->dynamic && k < n; k++) {
    double lo, hi;
    var_bounds(W, n + k, &lo, &hi);
    if (hi > lo) cand[nc++] = n + k;
  }
  W->nv = nc;
  memcpy(W->var, cand, (size_t)nc * sizeof *cand);
  double x[VAR_MAX], lo[VAR_MAX], hi[VAR_MAX];
  for (int c = 0; c < nc; c++) var_bounds(W, cand[c], &lo[c], &hi[c]), dep[c] = 0;
  static const double moves[3] = {0.17, 0.5, 0.83};
  for (unsigned p = 1; p <= 4; p++) {
    for (int c = 0; c < nc; c++) x[c] = lo[c] + (hi[c] - lo[c]) * ts_search_halton(p, W->primes[c]);
    set_vars(W, x);
    double f0 = eval_state(W);
    for (int c = 0; c < nc; c++) {
      if (dep[c]) continue;
      double keep = x[c];
      for (int t = 0; t < 3 && !dep[c]; t++) {
        x[c] = lo[c] + (hi[c] - lo[c]) * moves[t];
        set_vars(W, x);
        double f = eval_state(W);
        dep[c] = fabs(f - f0) > 1e-9 * (1 + fabs(f0));
      }
      x[c] = keep;
      set_vars(W, x);
    }
  }
  W->nv = 0;
  for (int c = 0; c < nc; c++) {
    if (dep[c]) {
      W->var[W->nv] = cand[c];
      W->vlo[W->nv] = lo[c], W->vhi[W->nv] = hi[c];
      W->nv++;
    }
  }
}

//------------------------------------------------------------------------------------------------
// Searches
//------------------------------------------------------------------------------------------------

// the search under way as search_util sees it
static ts_search search_of(ts_worst* W) {
  ts_search S = {W->nv,
                 W->vlo,
                 W->vhi,
                 W->primes,
                 W->grid_f,
                 W->cand_f,
                 W->cand_x,
                 &W->ncand,
                 VAR_MAX,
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

// one angle: h(q) = H(q) - spring = a cos q + b sin q + c; the largest |H| is at a range end or
// where H' = -a sin q + b cos q + ks = 0. 1 when the fit does not hold (then a grid is used).
static int closed_form(ts_worst* W) {
  int v = W->var[0];
  const ts_joint* j = &W->m->joints[W->i];
  double ks = v == W->i ? j->stiffness : 0.0;
  double lo = W->vlo[0], hi = W->vhi[0];
  // h at three angles 120 deg apart: the discrete Fourier coefficients are exact
  double a = 0, b = 0, c = 0;
  for (int k = 0; k < 3; k++) {
    double t = lo + 2 * PI * k / 3;
    W->q[v] = t;
    eval_state(W);
    double h = W->last - ks * (t - j->rest);
    a += 2 * h * cos(t) / 3, b += 2 * h * sin(t) / 3, c += h / 3;
  }
  double R = hypot(a, b);
  for (int k = 0; k < 2; k++) {
    double t = lo + (hi - lo) * (k ? 0.71 : 0.37);
    W->q[v] = t;
    eval_state(W);
    double h = W->last - ks * (t - j->rest);
    if (fabs(h - (a * cos(t) + b * sin(t) + c)) > 1e-9 * (1 + R + fabs(c))) return 1;
  }
  // candidates: the ends, and psi +- acos(-ks / R) + 2 pi m, where -a sin q + b cos q =
  // R cos(q - psi), psi = atan2(-a, b)
  eval_x(W, &lo);
  eval_x(W, &hi);
  if (R > 0 && fabs(ks) <= R) {
    double psi = atan2(-a, b), al = acos(-ks / R);
    for (int s = -1; s <= 1; s += 2) {
      double r = psi + s * al;
      for (double t = r + 2 * PI * ceil((lo - r) / (2 * PI)); t <= hi; t += 2 * PI) {
        if (t >= lo) eval_x(W, &t);
      }
    }
  }
  return 0;
}

// the worst case of joint W->i in the search set up (dynamic, A, V, csign)
static ts_status search_joint(ts_worst* W, ts_worst_joint* r) {
  int n = W->m->n;
  memcpy(W->q, W->q0, (size_t)n * sizeof *W->q);
  memset(W->qd, 0, (size_t)n * sizeof *W->qd);
  W->evals = 0;
  W->ncand = 0;
  W->best_f = -1;
  find_vars(W);
  ts_worst_method method;
  ts_status st = TS_OK;
  // the variables that do not matter: back to their held values
  memcpy(W->q, W->q0, (size_t)n * sizeof *W->q);
  memset(W->qd, 0, (size_t)n * sizeof *W->qd);
  if (W->nv == 0) {
    method = TS_WORST_CONSTANT;
    W->best_f = eval_state(W);
  } else if (!W->dynamic && W->nv == 1 && W->var[0] < n &&
             W->m->joints[W->var[0]].type == TS_JOINT_REVOLUTE && closed_form(W) == 0) {
    method = TS_WORST_CLOSED_FORM;
  } else if (W->nv <= 2) {
    method = TS_WORST_GRID;
    ts_search S = search_of(W);
    st = ts_search_grid(&S, W->nv == 1 ? W->s.grid_1d : W->s.grid_2d);
  } else {
    method = TS_WORST_GLOBAL;
    ts_search S = search_of(W);
    st = ts_search_global(&S, W->s.samples, W->s.max_evaluations);
  }
  if (st != TS_OK) return st;
  // the best point, evaluated once more for its signed value
  if (W->nv > 0) set_vars(W, W->best_x);
  int evals = W->evals;
  r->value = eval_state(W);
  r->tau = W->last;
  r->method = method;
  r->vars = W->nv;
  r->evaluations = evals;
  memcpy(r->q, W->q, (size_t)n * sizeof *r->q);
  memcpy(r->qd, W->qd, (size_t)n * sizeof *r->qd);
  memset(r->qdd, 0, (size_t)n * sizeof *r->qdd);
  if (W->dynamic) {
    // tau_i = sign(b_i) |b_i| + sum_j (M_ij + ...) sign(b_i) sign(M_ij + ...) A_j
    double sb = W->last < 0 ? -1.0 : 1.0;
    const ts_joint* j = &W->m->joints[W->i];
    int any = 0;
    for (int k = 0; k < n; k++) any |= W->A[k] > 0;
    if (any) ts_dyn_mass_matrix(W->m, W->w, W->M, W->q);
    for (int k = 0; any && k < n; k++) {
      double Mik = W->M[W->i * n + k];
      if (k == W->i) Mik += j->act.gear_ratio * j->act.gear_ratio * j->act.rotor_inertia;
      r->qdd[k] = sb * (Mik < 0 ? -1.0 : 1.0) * W->A[k];
    }
    r->tau = sb * r->value;
  }
  return TS_OK;
}

ts_status ts_worst_holding(ts_worst* W, ts_worst_joint* out) {
  if (!W || !out) return TS_ERR_USAGE;
  W->dynamic = 0;
  W->csign = 1;
  memset(W->A, 0, sizeof W->A);
  memset(W->V, 0, sizeof W->V);
  for (int i = 0; i < W->m->n; i++) {
    W->i = i;
    ts_status st = search_joint(W, &out[i]);
    if (st != TS_OK) return st;
  }
  return TS_OK;
}

ts_status ts_worst_dynamic(ts_worst* W, ts_worst_joint* out, const double* speeds,
                           const double* accelerations) {
  if (!W || !out) return TS_ERR_USAGE;
  int n = W->m->n;
  for (int k = 0; k < n; k++) {
    W->V[k] = speeds ? speeds[k] : 0.0;
    W->A[k] = accelerations ? accelerations[k] : 0.0;
    if (!(W->V[k] >= 0 && isfinite(W->V[k]) && W->A[k] >= 0 && isfinite(W->A[k]))) {
      return TS_ERR_USAGE;
    }
  }
  W->dynamic = 1;
  for (int i = 0; i < n; i++) {
    W->i = i;
    // with Coulomb friction, each sign on its half of the joint's speeds; the larger wins
    int signs = W->m->joints[i].coulomb != 0 ? 2 : 1, evals = 0;
    ts_worst_joint r[2];
    for (int s = 0; s < signs; s++) {
      W->csign = s ? -1 : 1;
      ts_status st = search_joint(W, &r[s]);
      if (st != TS_OK) return st;
      evals += r[s].evaluations;
    }
    out[i] = signs == 2 && r[1].value > r[0].value ? r[1] : r[0];
    out[i].evaluations = evals;
  }
  return TS_OK;
}
