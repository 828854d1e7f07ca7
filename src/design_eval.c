// torquesize (private): one design evaluated over a trajectory, and the block driver (see
// design_eval.h).
#define _POSIX_C_SOURCE 200809L  // sysconf, pthreads
#include "design_eval.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

//------------------------------------------------------------------------------------------------
// Settings
//------------------------------------------------------------------------------------------------

void ts_de_err(char* err, size_t err_sz, const char* fmt, ...) {
  if (!err || !err_sz) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(err, err_sz, fmt, ap);
  va_end(ap);
}

int ts_de_read_number(const char* s, char stop_char, double* out, const char** end) {
  // strtod would skip blanks; a number must start where s does
  if (!*s || *s == ' ') return -1;
  char* e;
  errno = 0;
  double v = strtod(s, &e);
  if (e == s || *e != stop_char || errno == ERANGE || !isfinite(v)) return -1;
  *out = v;
  *end = e;
  return 0;
}

ts_status ts_de_check_setup(const ts_model* m, const ts_traj* tr, size_t shard_k, size_t shard_n,
                            double margin, char* err, size_t err_sz) {
  if (tr->ndof != m->n || tr->ns < 2) {
    ts_de_err(err, err_sz, "the trajectory needs %d joints and at least 2 samples", m->n);
    return TS_ERR_USAGE;
  }
  if (shard_n < 1 || shard_k >= shard_n) {
    ts_de_err(err, err_sz, "shard %zu/%zu: K must be in 0 .. N-1", shard_k, shard_n);
    return TS_ERR_USAGE;
  }
  if (!(margin < 1.0)) {
    ts_de_err(err, err_sz, "the margin must be below 1");
    return TS_ERR_USAGE;
  }
  return TS_OK;
}

int ts_de_threads(int threads) {
  if (threads > 0) return threads;
  long nc = sysconf(_SC_NPROCESSORS_ONLN);
  return nc > 0 ? (int)(nc > 1024 ? 1024 : nc) : 1;
}

int ts_de_same_path(const ts_path* a, const ts_path* b) {
  return a->kind == b->kind && a->joint == b->joint && a->offset == b->offset;
}

//------------------------------------------------------------------------------------------------
// One thread's evaluator
//------------------------------------------------------------------------------------------------

int ts_de_init(ts_de_worker* d, const ts_model* m, const ts_budget* budget, size_t ns) {
  size_t n = (size_t)m->n;
  d->m = ts_model_clone(m);
  d->w = d->m ? ts_dyn_ws_create(d->m) : NULL;
  d->acc = d->m ? ts_metrics_create(d->m) : NULL;
  if (d->acc) ts_metrics_set_ambient(d->acc, ts_budget_ambient(budget));
  d->jm = calloc(n, sizeof *d->jm);
  d->jc = calloc(n, sizeof *d->jc);
  if (!d->m || !d->w || !d->acc || !d->jm || !d->jc) return -1;
  // the record sized once: the rows' sample loops allocate nothing
  return ts_metrics_reserve(d->acc, ns) == TS_OK ? 0 : -1;
}

void ts_de_free(ts_de_worker* d) {
  ts_model_destroy(d->m);
  ts_dyn_ws_destroy(d->w);
  ts_metrics_destroy(d->acc);
  free(d->jm), free(d->jc), free(d->tau);
}

ts_status ts_de_metrics_full(ts_de_worker* d, ts_method method, const ts_traj* tr) {
  const ts_model* m = d->m;
  size_t n = (size_t)m->n;
  ts_metrics_reset(d->acc);
  double tau[TS_MAX_DOF], terms[TS_TERM_COUNT * TS_MAX_DOF], Md[TS_MAX_DOF];
  for (size_t k = 0; k < tr->ns; k++) {
    const double *q = tr->q + k * n, *qd = tr->qd + k * n, *qdd = tr->qdd + k * n;
    const double* wr = tr->wrench ? tr->wrench + 6 * k : NULL;
    ts_dyn_inverse_ext(m, d->w, method, tau, terms, q, qd, qdd, wr);
    ts_dyn_mass_diag(m, d->w, Md, q);
    ts_metrics_add_ext(d->acc, tr->t[k], q, qd, qdd, tau, terms, Md, wr);
  }
  return ts_metrics_result(d->acc, d->jm, NULL);
}

// samples outer, joints inner, so the series is read once in order
void ts_de_metrics_series(ts_de_worker* d, const ts_model* m, const ts_traj* tr,
                          const double* max_speed) {
  size_t n = (size_t)m->n, ns = tr->ns;
  const double* series = d->tau;
  double pk[TS_MAX_DOF], integral[TS_MAX_DOF], prev[TS_MAX_DOF], env[TS_MAX_DOF];
  int any_env = 0;
  for (size_t j = 0; j < n; j++) {
    integral[j] = 0;
    env[j] = m->joints[j].act.n_envelope > 0 ? 0 : NAN;
    any_env |= m->joints[j].act.n_envelope > 0;
    prev[j] = series[j] * series[j];
    pk[j] = fabs(series[j]);
  }
  // peak = max_k |tau_k|, integral = sum_k (tau_{k-1}^2 + tau_k^2) (t_k - t_{k-1}) / 2
  for (size_t k = 1; k < ns; k++) {
    const double* tau = series + k * n;
    double h = 0.5 * (tr->t[k] - tr->t[k - 1]);
    for (size_t j = 0; j < n; j++) {
      double at = fabs(tau[j]), f = tau[j] * tau[j];
      if (at > pk[j]) pk[j] = at;
      integral[j] += (prev[j] + f) * h;
      prev[j] = f;
    }
  }
  if (any_env) {
    for (size_t k = 0; k < ns; k++) {
      for (size_t j = 0; j < n; j++) {
        const ts_actuator* act = &m->joints[j].act;
        if (act->n_envelope == 0) continue;
        double u = ts_envelope_use(act, fabs(tr->qd[k * n + j]), fabs(series[k * n + j]));
        if (u > env[j]) env[j] = u;
      }
    }
  }
  // rms = sqrt(integral / T)
  double T = tr->t[ns - 1] - tr->t[0];
  for (size_t j = 0; j < n; j++) {
    memset(&d->jm[j], 0, sizeof d->jm[j]);
    d->jm[j].peak = pk[j];
    d->jm[j].rms = sqrt(integral[j] / T);
    d->jm[j].max_speed = max_speed[j];
    d->jm[j].envelope_util = env[j];
  }
}

void ts_de_max_speed(double* max_speed, const ts_traj* tr) {
  size_t n = (size_t)tr->ndof;
  for (size_t j = 0; j < n; j++) {
    double v = 0;
    for (size_t k = 0; k < tr->ns; k++) v = fmax(v, fabs(tr->qd[k * n + j]));
    max_speed[j] = v;
  }
}

int ts_de_check(ts_de_worker* d, const ts_model* m, const ts_budget* budget, double margin,
                double* peak, double* rms, double* util) {
  int pass = ts_check_limits(m, budget, margin, d->jm, d->jc);
  for (int j = 0; j < m->n; j++) {
    if (peak) peak[j] = d->jm[j].peak;
    if (rms) rms[j] = d->jm[j].rms;
    util[j] = d->jc[j].binding == TS_LIMIT_COUNT ? NAN : d->jc[j].max_util;
  }
  return pass;
}

void ts_de_refuse(ts_de_worker* d, size_t index, const char* err) {
  if (d->refused_index != SIZE_MAX) return;
  d->refused_index = index;
  snprintf(d->err, sizeof d->err, "%s", err);
}

//------------------------------------------------------------------------------------------------
// The block driver
//------------------------------------------------------------------------------------------------

static void* worker_main(void* arg) {
  ts_de_worker* d = arg;
  for (size_t b = d->first; b < d->nrows; b += d->stride) {
    d->eval(d, d->shard_k + (d->row0 + b) * d->shard_n, b);
  }
  return NULL;
}

ts_status ts_de_run(void* workers, size_t wsize, int nworkers, size_t rows, size_t block,
                    size_t shard_k, size_t shard_n, ts_de_eval_fn eval, ts_de_row_fn row,
                    void* owner, const int* refused, size_t* nref, char* first_err, size_t err_sz) {
  size_t first_ref = SIZE_MAX, count = 0;
  if (first_err && err_sz) first_err[0] = 0;
#define WORKER(i) ((ts_de_worker*)((char*)workers + (size_t)(i)*wsize))
  for (int i = 0; i < nworkers; i++) {
    WORKER(i)->eval = eval;
    WORKER(i)->shard_k = shard_k;
    WORKER(i)->shard_n = shard_n;
  }
  ts_status st = TS_OK;
  for (size_t row0 = 0; row0 < rows && st == TS_OK; row0 += block) {
    size_t nrows = rows - row0 < block ? rows - row0 : block;
    int T = (size_t)nworkers < nrows ? nworkers : (int)nrows;
    for (int i = 0; i < T; i++) {
      ts_de_worker* d = WORKER(i);
      d->first = (size_t)i;
      d->stride = (size_t)T;
      d->nrows = nrows;
      d->row0 = row0;
      d->refused_index = SIZE_MAX;
    }
    // threads 1 .. T-1 started, thread 0 is this one
    int started = 0;
    for (int i = 1; i < T; i++, started++) {
      if (pthread_create(&WORKER(i)->thread, NULL, worker_main, WORKER(i)) != 0) break;
    }
    if (started == T - 1) worker_main(WORKER(0));
    for (int i = 1; i <= started; i++) pthread_join(WORKER(i)->thread, NULL);
    if (started != T - 1) return TS_ERR_NOMEM;
    for (int i = 0; i < T; i++) {
      const ts_de_worker* d = WORKER(i);
      if (d->refused_index < first_ref) {
        first_ref = d->refused_index;
        if (first_err && err_sz) snprintf(first_err, err_sz, "%s", d->err);
      }
    }
    for (size_t b = 0; b < nrows; b++) {
      count += (size_t)refused[b];
      if (row(owner, shard_k + (row0 + b) * shard_n, b) != 0) {
        st = TS_ERR_IO;
        break;
      }
    }
  }
#undef WORKER
  if (nref) *nref = count;
  return st;
}
