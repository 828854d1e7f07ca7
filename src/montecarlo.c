// torquesize: Monte Carlo design studies (see montecarlo.h).
#include "torquesize/montecarlo.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design_eval.h"
#include "torquesize/regressor.h"

//------------------------------------------------------------------------------------------------
// Variables and random numbers
//------------------------------------------------------------------------------------------------

ts_status ts_mc_var_parse(ts_mc_var* v, const ts_model* m, const char* text, char* err,
                          size_t err_sz) {
  if (!v || !m || !text) return TS_ERR_USAGE;
  const char* eq = strchr(text, '=');
  if (!eq || eq == text) {
    ts_de_err(err, err_sz, "'%s' is not PATH=normal(MEAN,SD) or PATH=uniform(LO,HI)", text);
    return TS_ERR_INPUT;
  }
  size_t pl = (size_t)(eq - text);
  char path[TS_PATH_MAX];
  if (pl >= sizeof path) {
    ts_de_err(err, err_sz, "the path of '%s' is too long", text);
    return TS_ERR_INPUT;
  }
  memcpy(path, text, pl);
  path[pl] = 0;
  const char* d = eq + 1;
  ts_mc_dist dist;
  const char* p;
  if (strncmp(d, "normal(", 7) == 0) {
    dist = TS_MC_NORMAL, p = d + 7;
  } else if (strncmp(d, "uniform(", 8) == 0) {
    dist = TS_MC_UNIFORM, p = d + 8;
  } else {
    ts_de_err(err, err_sz, "%s: unknown distribution '%s' (normal(MEAN,SD) or uniform(LO,HI))",
              path, d);
    return TS_ERR_INPUT;
  }
  double a, b;
  if (ts_de_read_number(p, ',', &a, &p) != 0 || ts_de_read_number(p + 1, ')', &b, &p) != 0 ||
      p[1] != 0) {
    ts_de_err(err, err_sz, "%s: '%s' is not %s with two finite numbers", path, d,
              dist == TS_MC_NORMAL ? "normal(MEAN,SD)" : "uniform(LO,HI)");
    return TS_ERR_INPUT;
  }
  if (dist == TS_MC_NORMAL && b < 0) {
    ts_de_err(err, err_sz, "%s: the standard deviation must be >= 0, not %g", path, b);
    return TS_ERR_INPUT;
  }
  if (dist == TS_MC_UNIFORM && !(a < b)) {
    ts_de_err(err, err_sz, "%s: uniform(LO,HI) needs LO < HI, not %g >= %g", path, a, b);
    return TS_ERR_INPUT;
  }
  char perr[256];
  if (ts_path_parse(&v->path, m, path, perr, sizeof perr) != TS_OK) {
    ts_de_err(err, err_sz, "%s", perr);
    return TS_ERR_INPUT;
  }
  v->dist = dist;
  v->a = a;
  v->b = b;
  return TS_OK;
}

// splitmix64's finaliser: a bijection of 64-bit words with full avalanche
static uint64_t mix(uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double ts_mc_uniform01(uint64_t seed, uint64_t draw, int var, int stream) {
  uint64_t key = mix(mix(mix(seed) ^ draw) ^ (2 * (uint64_t)var + (uint64_t)stream));
  // the top 53 bits, centred in their cell: (0, 1) exactly
  return ((double)(key >> 11) + 0.5) * 0x1p-53;
}

double ts_mc_value(const ts_mc_var* v, uint64_t seed, uint64_t draw, int var) {
  double u0 = ts_mc_uniform01(seed, draw, var, 0);
  if (v->dist == TS_MC_UNIFORM) return v->a + (v->b - v->a) * u0;
  // box-muller: z = sqrt(-2 ln u0) cos(2 pi u1) is standard normal
  double u1 = ts_mc_uniform01(seed, draw, var, 1);
  double z = sqrt(-2.0 * log(u0)) * cos(6.283185307179586 * u1);
  return v->a + v->b * z;
}

//------------------------------------------------------------------------------------------------
// The study
//------------------------------------------------------------------------------------------------

typedef struct worker {
  ts_de_worker d;  // model copy, metrics, fast path's torques of the draw (ns x n)
  struct ts_mc* s;
  double* dpi;  // fast path: pi_draw - pi_nominal (10 n)
} worker;

struct ts_mc {
  ts_model* base;
  const ts_traj* tr;
  int n, nvars;
  ts_mc_var vars[TS_MC_VAR_MAX];
  ts_mc_settings set;
  size_t shard_draws;
  // fast path: the regressor, pi and torques of the model as given
  ts_regressor* reg;
  double *pi0, *tau_nom;
  double max_speed[TS_MAX_DOF];  // max |qd| per joint over the trajectory
  // workers and the block's rows
  worker* workers;
  int nworkers;
  double *values, *util;  // (block x nvars), (block x n)
  int *pass, *refused;    // (block)
};

ts_mc_settings ts_mc_default_settings(void) {
  ts_mc_settings s = {TS_METHOD_LE, NULL, 0.0, 0, 256, 0, 1, 0, 1000, 1};
  return s;
}

// a path the torques depend on only through the bodies' inertial parameters
static int var_is_inertial(const ts_path* p) {
  if (p->kind == TS_PATH_MASS) return 1;
  if (p->kind == TS_PATH_MODEL_FIELD) {
    return p->offset >= offsetof(ts_model, payload) &&
           p->offset < offsetof(ts_model, payload) + sizeof(ts_inertial);
  }
  if (p->kind != TS_PATH_JOINT_FIELD) return 0;
  if (p->offset >= offsetof(ts_joint, link) &&
      p->offset < offsetof(ts_joint, link) + sizeof(ts_inertial)) {
    return 1;
  }
  return p->offset == offsetof(ts_joint, act.mass) || p->offset == offsetof(ts_joint, density);
}

static void worker_free(worker* w) {
  ts_de_free(&w->d);
  free(w->dpi);
}

void ts_mc_destroy(ts_mc* s) {
  if (!s) return;
  for (int i = 0; s->workers && i < s->nworkers; i++) worker_free(&s->workers[i]);
  free(s->workers);
  ts_reg_destroy(s->reg);
  free(s->pi0), free(s->tau_nom);
  ts_model_destroy(s->base);
  free(s->values), free(s->util), free(s->pass), free(s->refused);
  free(s);
}

int ts_mc_is_fast(const ts_mc* s) { return s->reg != NULL; }
size_t ts_mc_shard_draws(const ts_mc* s) { return s->shard_draws; }

// the regressor path where every variable is inertial and no joint has a drive train: 0 when
// not taken, -1 when out of memory
static int fast_setup(ts_mc* s) {
  const ts_model* m = s->base;
  if (!s->set.fast) return 0;
  for (int i = 0; i < m->n; i++) {
    if (ts_drivetrain_any(&m->joints[i].train)) return 0;
  }
  for (int i = 0; i < s->nvars; i++) {
    if (!var_is_inertial(&s->vars[i].path)) return 0;
  }
  size_t per = s->tr->ns * (size_t)s->n, nc = TS_REG_BODY * (size_t)s->n;
  if (per * (nc + 1) > ((size_t)1 << 27)) return 0;  // over 1 GiB: the full path instead
  if (ts_reg_create(&s->reg, m, s->tr) != TS_OK) return -1;
  s->pi0 = malloc(nc * sizeof(double));
  s->tau_nom = malloc(per * sizeof(double));
  int ok = s->pi0 && s->tau_nom;
  for (int i = 0; ok && i < s->nworkers; i++) {
    s->workers[i].d.tau = malloc(per * sizeof(double));
    s->workers[i].dpi = malloc(nc * sizeof(double));
    ok = s->workers[i].d.tau && s->workers[i].dpi;
  }
  if (!ok) return -1;
  ts_reg_params(s->pi0, m);
  ts_reg_torques(s->reg, s->tau_nom, s->pi0);
  ts_de_max_speed(s->max_speed, s->tr);
  return 1;
}

ts_status ts_mc_create(ts_mc** out, const ts_model* m, const ts_traj* tr, const ts_mc_var* vars,
                       int nvars, const ts_mc_settings* settings, char* err, size_t err_sz) {
  if (!out) return TS_ERR_USAGE;
  *out = NULL;
  if (!m || !tr || !vars) return TS_ERR_USAGE;
  ts_mc_settings set = settings ? *settings : ts_mc_default_settings();
  if (nvars < 1 || nvars > TS_MC_VAR_MAX) {
    ts_de_err(err, err_sz, "a study needs 1 to %d variables, not %d", TS_MC_VAR_MAX, nvars);
    return TS_ERR_USAGE;
  }
  ts_status st0 = ts_de_check_setup(m, tr, set.shard_k, set.shard_n, set.margin, err, err_sz);
  if (st0 != TS_OK) return st0;
  for (int i = 0; i < nvars; i++) {
    for (int j = 0; j < i; j++) {
      const ts_path *a = &vars[j].path, *b = &vars[i].path;
      if (ts_de_same_path(a, b)) {
        ts_de_err(err, err_sz, "%s is varied twice", b->text);
        return TS_ERR_USAGE;
      }
    }
  }
  if (set.block == 0) set.block = 256;
  set.threads = ts_de_threads(set.threads);
  ts_mc* s = calloc(1, sizeof *s);
  if (!s) return TS_ERR_NOMEM;
  s->tr = tr;
  s->n = m->n;
  s->nvars = nvars;
  memcpy(s->vars, vars, (size_t)nvars * sizeof *vars);
  s->set = set;
  s->shard_draws = set.draws > set.shard_k ? (set.draws - set.shard_k - 1) / set.shard_n + 1 : 0;
  size_t B = set.block, n = (size_t)m->n;
  s->nworkers = (size_t)set.threads < B ? set.threads : (int)B;
  s->base = ts_model_clone(m);
  s->workers = calloc((size_t)s->nworkers, sizeof *s->workers);
  s->values = malloc(B * (size_t)nvars * sizeof(double));
  s->util = malloc(B * n * sizeof(double));
  s->pass = malloc(B * sizeof(int));
  s->refused = malloc(B * sizeof(int));
  int fail = !s->base || !s->workers || !s->values || !s->util || !s->pass || !s->refused;
  for (int i = 0; !fail && i < s->nworkers; i++) {
    s->workers[i].s = s;
    fail = ts_de_init(&s->workers[i].d, m, set.budget, tr->ns) != 0;
  }
  if (fail || fast_setup(s) < 0) {
    ts_mc_destroy(s);
    return TS_ERR_NOMEM;
  }
  *out = s;
  return TS_OK;
}

// evaluate draw `index` into block slot b
static void eval_draw(ts_de_worker* d, size_t index, size_t b) {
  worker* w = (worker*)d;
  ts_mc* s = w->s;
  size_t n = (size_t)s->n;
  double* v = s->values + b * (size_t)s->nvars;
  double* util = s->util + b * n;
  for (int i = 0; i < s->nvars; i++) v[i] = ts_mc_value(&s->vars[i], s->set.seed, index, i);
  (void)ts_model_assign(d->m, s->base);
  char err[512] = "";
  int refused = 0;
  for (int i = 0; i < s->nvars && !refused; i++) {
    if (ts_path_set(d->m, &s->vars[i].path, v[i]) != TS_OK) {
      snprintf(err, sizeof err, "draw %zu: %s = %.17g is refused", index, s->vars[i].path.text,
               v[i]);
      refused = 1;
    }
  }
  char uerr[400];
  if (!refused && ts_model_update(d->m, uerr, sizeof uerr) != TS_OK) {
    snprintf(err, sizeof err, "draw %zu: %s", index, uerr);
    refused = 1;
  }
  const ts_model* m = d->m;
  if (!refused && s->reg) {
    // tau = tau_nominal + Y (pi - pi_nominal), the columns of unchanged parameters skipped
    ts_reg_params(w->dpi, m);
    for (size_t c = 0; c < TS_REG_BODY * n; c++) w->dpi[c] -= s->pi0[c];
    ts_reg_torques_delta(s->reg, d->tau, s->tau_nom, w->dpi);
    ts_de_metrics_series(d, m, s->tr, s->max_speed);
  } else if (!refused && ts_de_metrics_full(d, s->set.method, s->tr) != TS_OK) {
    snprintf(err, sizeof err, "draw %zu: the metrics failed (a torque is not finite)", index);
    refused = 1;
  }
  int pass = 0;
  if (!refused) {
    pass = ts_de_check(d, m, s->set.budget, s->set.margin, NULL, NULL, util);
  } else {
    for (size_t j = 0; j < n; j++) util[j] = NAN;
    ts_de_refuse(d, index, err);
  }
  s->pass[b] = pass;
  s->refused[b] = refused;
}

typedef struct mc_emit {
  ts_mc* s;
  ts_mc_row_fn fn;
  void* ctx;
} mc_emit;

static int emit_row(void* owner, size_t index, size_t b) {
  const mc_emit* e = owner;
  const ts_mc* s = e->s;
  size_t n = (size_t)s->n;
  ts_mc_row r = {index, s->values + b * (size_t)s->nvars, s->util + b * n, s->pass[b],
                 s->refused[b]};
  return e->fn(e->ctx, &r);
}

ts_status ts_mc_run(ts_mc* s, ts_mc_row_fn fn, void* ctx, size_t* refused, char* first_err,
                    size_t err_sz) {
  if (!s || !fn) return TS_ERR_USAGE;
  mc_emit e = {s, fn, ctx};
  return ts_de_run(s->workers, sizeof *s->workers, s->nworkers, s->shard_draws, s->set.block,
                   s->set.shard_k, s->set.shard_n, eval_draw, emit_row, &e, s->refused, refused,
                   first_err, err_sz);
}

//------------------------------------------------------------------------------------------------
// Summary
//------------------------------------------------------------------------------------------------

struct ts_mc_summary {
  int nvars, n;
  size_t rows, cap;
  size_t* index;   // (cap)
  double* values;  // (cap x nvars)
  double* util;    // (cap x n)
  int *pass, *refused;
  size_t* order;  // after finish: the failing rows, worst first
  size_t nworst;
  double* worst_u;  // (rows) the largest utilisation of each row (NAN: none)
  int* worst_j;     // (rows) its joint
};

ts_mc_summary* ts_mc_summary_create(int nvars, int n) {
  if (nvars < 0 || nvars > TS_MC_VAR_MAX || n < 1 || n > TS_MAX_DOF) return NULL;
  ts_mc_summary* s = calloc(1, sizeof *s);
  if (!s) return NULL;
  s->nvars = nvars;
  s->n = n;
  return s;
}

void ts_mc_summary_destroy(ts_mc_summary* s) {
  if (!s) return;
  free(s->index), free(s->values), free(s->util), free(s->pass), free(s->refused);
  free(s->order), free(s->worst_u), free(s->worst_j);
  free(s);
}

// grow to hold at least one more row; 0 on success
static int summary_grow(ts_mc_summary* s) {
  if (s->rows < s->cap) return 0;
  size_t cap = s->cap ? 2 * s->cap : 1024, nv = (size_t)s->nvars, n = (size_t)s->n;
  size_t* index = realloc(s->index, cap * sizeof *index);
  if (index) s->index = index;
  double* values = realloc(s->values, cap * (nv ? nv : 1) * sizeof *values);
  if (values) s->values = values;
  double* util = realloc(s->util, cap * n * sizeof *util);
  if (util) s->util = util;
  int* pass = realloc(s->pass, cap * sizeof *pass);
  if (pass) s->pass = pass;
  int* refused = realloc(s->refused, cap * sizeof *refused);
  if (refused) s->refused = refused;
  if (!index || !values || !util || !pass || !refused) return -1;
  s->cap = cap;
  return 0;
}

ts_status ts_mc_summary_add(ts_mc_summary* s, const ts_mc_row* row) {
  if (!s || !row) return TS_ERR_USAGE;
  if (summary_grow(s) != 0) return TS_ERR_NOMEM;
  size_t r = s->rows++, nv = (size_t)s->nvars, n = (size_t)s->n;
  s->index[r] = row->index;
  memcpy(s->values + r * nv, row->values, nv * sizeof(double));
  memcpy(s->util + r * n, row->util, n * sizeof(double));
  s->pass[r] = row->pass;
  s->refused[r] = row->refused;
  return TS_OK;
}

size_t ts_mc_summary_rows(const ts_mc_summary* s) { return s->rows; }

ts_mc_row ts_mc_summary_row(const ts_mc_summary* s, size_t r) {
  ts_mc_row row = {s->index[r], s->values + r * (size_t)s->nvars, s->util + r * (size_t)s->n,
                   s->pass[r], s->refused[r]};
  return row;
}

void ts_mc_wilson(double* lo, double* hi, size_t x, size_t n, double z) {
  double N = (double)n, p = (double)x / N, z2 = z * z;
  double centre = (p + z2 / (2 * N)) / (1 + z2 / N);
  double half = z / (1 + z2 / N) * sqrt(p * (1 - p) / N + z2 / (4 * N * N));
  *lo = fmax(0.0, centre - half);
  *hi = fmin(1.0, centre + half);
}

double ts_mc_quantile(const double* x, size_t n, double p) {
  double h = (double)(n - 1) * p;
  size_t lo = (size_t)floor(h);
  if (lo + 1 >= n) return x[n - 1];
  return x[lo] + (h - (double)lo) * (x[lo + 1] - x[lo]);
}

static int cmp_double(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

// sort context for qsort (no globals: the keys travel with the indices)
typedef struct sort_key {
  size_t index;  // draw index
  double u;      // largest utilisation (worst order)
  size_t row;    // row in the summary
} sort_key;

static int cmp_index(const void* a, const void* b) {
  const sort_key *x = a, *y = b;
  return (x->index > y->index) - (x->index < y->index);
}

static int cmp_worst(const void* a, const void* b) {
  const sort_key *x = a, *y = b;
  if (x->u != y->u) return x->u < y->u ? 1 : -1;
  return (x->index > y->index) - (x->index < y->index);
}

ts_status ts_mc_summary_finish(ts_mc_summary* s, size_t worst, ts_mc_stats* out, char* err,
                               size_t err_sz) {
  if (!s || !out) return TS_ERR_USAGE;
  size_t R = s->rows, nv = (size_t)s->nvars, n = (size_t)s->n;
  memset(out, 0, sizeof *out);
  sort_key* keys = malloc((R ? R : 1) * sizeof *keys);
  double* col = malloc((R ? R : 1) * sizeof *col);
  if (!keys || !col) {
    free(keys), free(col);
    return TS_ERR_NOMEM;
  }
  // the rows in draw-index order: permute every array by the sorted keys
  for (size_t r = 0; r < R; r++) keys[r] = (sort_key){s->index[r], 0, r};
  qsort(keys, R, sizeof *keys, cmp_index);
  for (size_t r = 1; r < R; r++) {
    if (keys[r].index == keys[r - 1].index) {
      ts_de_err(err, err_sz, "draw %zu is there twice", keys[r].index);
      free(keys), free(col);
      return TS_ERR_INPUT;
    }
  }
  size_t* index = malloc((R ? R : 1) * sizeof *index);
  double* values = malloc((R ? R : 1) * (nv ? nv : 1) * sizeof *values);
  double* util = malloc((R ? R : 1) * n * sizeof *util);
  int* pass = malloc((R ? R : 1) * sizeof *pass);
  int* refused = malloc((R ? R : 1) * sizeof *refused);
  double* wu = malloc((R ? R : 1) * sizeof *wu);
  int* wj = malloc((R ? R : 1) * sizeof *wj);
  size_t* order = malloc((R ? R : 1) * sizeof *order);
  if (!index || !values || !util || !pass || !refused || !wu || !wj || !order) {
    free(index), free(values), free(util), free(pass), free(refused), free(wu), free(wj);
    free(order), free(keys), free(col);
    return TS_ERR_NOMEM;
  }
  for (size_t r = 0; r < R; r++) {
    size_t o = keys[r].row;
    index[r] = s->index[o];
    memcpy(values + r * nv, s->values + o * nv, nv * sizeof(double));
    memcpy(util + r * n, s->util + o * n, n * sizeof(double));
    pass[r] = s->pass[o];
    refused[r] = s->refused[o];
  }
  free(s->index), free(s->values), free(s->util), free(s->pass), free(s->refused);
  free(s->order), free(s->worst_u), free(s->worst_j);
  s->index = index, s->values = values, s->util = util, s->pass = pass, s->refused = refused;
  s->worst_u = wu, s->worst_j = wj, s->order = order;
  s->cap = R ? R : 1;

  // pass share and its interval
  out->draws = R;
  for (size_t r = 0; r < R; r++) out->passed += (size_t)pass[r], out->refused += (size_t)refused[r];
  if (R) {
    out->share = (double)out->passed / (double)R;
    ts_mc_wilson(&out->ci_lo, &out->ci_hi, out->passed, R, 1.959963984540054);
  } else {
    out->share = out->ci_lo = out->ci_hi = NAN;
  }
  // quantiles of each joint's utilisation over the draws where it is a number
  const double qp[TS_MC_NQ] = TS_MC_QUANTILE;
  for (size_t j = 0; j < n; j++) {
    size_t c = 0;
    for (size_t r = 0; r < R; r++) {
      double u = util[r * n + j];
      if (!isnan(u)) col[c++] = u;
    }
    qsort(col, c, sizeof *col, cmp_double);
    for (int k = 0; k < TS_MC_NQ; k++)
      out->quantile[j][k] = c ? ts_mc_quantile(col, c, qp[k]) : NAN;
  }
  // the failing evaluated draws, largest utilisation first, ties by index
  size_t nf = 0;
  for (size_t r = 0; r < R; r++) {
    double u = NAN;
    int jbest = -1;
    for (size_t j = 0; j < n; j++) {
      double x = util[r * n + j];
      if (!isnan(x) && !(x <= u)) u = x, jbest = (int)j;
    }
    wu[r] = u;
    wj[r] = jbest;
    if (!pass[r] && !refused[r] && !isnan(u)) keys[nf++] = (sort_key){index[r], u, r};
  }
  qsort(keys, nf, sizeof *keys, cmp_worst);
  s->nworst = nf < worst ? nf : worst;
  for (size_t k = 0; k < s->nworst; k++) order[k] = keys[k].row;
  out->nworst = s->nworst;
  free(keys), free(col);
  return TS_OK;
}

ts_mc_row ts_mc_summary_worst(const ts_mc_summary* s, size_t k, double* util, int* joint) {
  size_t r = s->order[k];
  if (util) *util = s->worst_u[r];
  if (joint) *joint = s->worst_j[r];
  return ts_mc_summary_row(s, r);
}
