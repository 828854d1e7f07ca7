// torquesize (private): global search then polish (see search_util.h).
#include "search_util.h"

#include <math.h>
#include <string.h>

double ts_search_halton(unsigned k, unsigned base) {
  double f = 1, r = 0;
  for (; k > 0; k /= base) {
    f /= base;
    r += f * (double)(k % base);
  }
  return r;
}

void ts_search_primes(unsigned* primes, int count) {
  for (unsigned p = 2, c = 0; c < (unsigned)count; p++) {
    int prime = 1;
    for (unsigned d = 2; d * d <= p; d++) prime &= p % d != 0;
    if (prime) primes[c++] = p;
  }
}

void ts_search_offer(const ts_search* S, double f, const double* x) {
  int nv = S->nv, K = S->starts, L = S->stride;
  double *cf = S->cand_f, *cx = S->cand_x;
  int* nc = S->ncand;
  for (int c = 0; c < *nc; c++) {
    double d = 0;
    for (int k = 0; k < nv; k++) d = fmax(d, fabs(x[k] - cx[c * L + k]) / (S->vhi[k] - S->vlo[k]));
    if (d < 0.05) {
      if (f <= cf[c]) return;
      // the better point replaces its neighbour
      for (int e = c; e + 1 < *nc; e++) {
        cf[e] = cf[e + 1];
        memcpy(&cx[e * L], &cx[(e + 1) * L], (size_t)L * sizeof(double));
      }
      (*nc)--;
      c--;
    }
  }
  // insert in decreasing order
  int at = *nc;
  while (at > 0 && cf[at - 1] < f) at--;
  if (at >= K) return;
  int last = *nc < K ? *nc : K - 1;
  for (int e = last; e > at; e--) {
    cf[e] = cf[e - 1];
    memcpy(&cx[e * L], &cx[(e - 1) * L], (size_t)L * sizeof(double));
  }
  cf[at] = f;
  memcpy(&cx[at * L], x, (size_t)nv * sizeof *x);
  if (*nc < K) (*nc)++;
}

ts_status ts_search_nlopt(const ts_search* S, nlopt_algorithm alg, double* x, int maxeval) {
  unsigned nv = (unsigned)S->nv;
  nlopt_opt opt = nlopt_create(alg, nv);
  if (!opt) return TS_ERR_NOMEM;
  double step[TS_SEARCH_VAR_MAX];
  // initial steps 5 % of the box, x moved into it
  for (int k = 0; k < S->nv; k++) {
    step[k] = 0.05 * (S->vhi[k] - S->vlo[k]);
    x[k] = fmin(fmax(x[k], S->vlo[k]), S->vhi[k]);
  }
  int ok = nlopt_set_lower_bounds(opt, S->vlo) > 0 && nlopt_set_upper_bounds(opt, S->vhi) > 0 &&
           nlopt_set_max_objective(opt, S->f, S->ctx) > 0 && nlopt_set_maxeval(opt, maxeval) > 0;
  if (ok && alg != NLOPT_GN_DIRECT_L) {
    ok = nlopt_set_xtol_abs1(opt, S->xtol) > 0 && nlopt_set_initial_step(opt, step) > 0;
  }
  if (!ok) {
    nlopt_destroy(opt);
    return TS_ERR_INTERNAL;
  }
  nlopt_srand(S->seed);
  double f;
  nlopt_result r = nlopt_optimize(opt, x, &f);
  nlopt_destroy(opt);
  if (r == NLOPT_OUT_OF_MEMORY) return TS_ERR_NOMEM;
  if (r == NLOPT_INVALID_ARGS) return TS_ERR_INTERNAL;
  return TS_OK;
}

ts_status ts_search_polish(const ts_search* S) {
  nlopt_algorithm alg = S->nv == 1 ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA;
  double x[TS_SEARCH_VAR_MAX];
  for (int c = 0; c < *S->ncand; c++) {
    memcpy(x, &S->cand_x[c * S->stride], (size_t)S->nv * sizeof *x);
    ts_status st = ts_search_nlopt(S, alg, x, S->polish_evaluations);
    if (st != TS_OK) return st;
  }
  return TS_OK;
}

ts_status ts_search_grid(const ts_search* S, int N) {
  int nv = S->nv, NB = nv == 2 ? N : 1;
  const double *vlo = S->vlo, *vhi = S->vhi;
  double x[2];
  for (int a = 0; a < N; a++) {
    for (int b = 0; b < NB; b++) {
      x[0] = vlo[0] + (vhi[0] - vlo[0]) * a / (N - 1);
      if (nv == 2) x[1] = vlo[1] + (vhi[1] - vlo[1]) * b / (N - 1);
      S->grid_f[a * NB + b] = S->f((unsigned)nv, x, NULL, S->ctx);
    }
  }
  // local maxima of the grid (no neighbour larger)
  for (int a = 0; a < N; a++) {
    for (int b = 0; b < NB; b++) {
      double f = S->grid_f[a * NB + b];
      int peak = 1;
      for (int da = -1; da <= 1 && peak; da++) {
        for (int db = (nv == 2 ? -1 : 0); db <= (nv == 2 ? 1 : 0) && peak; db++) {
          int aa = a + da, bb = b + db;
          if ((da || db) && aa >= 0 && aa < N && bb >= 0 && bb < NB) {
            peak = S->grid_f[aa * NB + bb] <= f;
          }
        }
      }
      if (!peak) continue;
      x[0] = vlo[0] + (vhi[0] - vlo[0]) * a / (N - 1);
      if (nv == 2) x[1] = vlo[1] + (vhi[1] - vlo[1]) * b / (N - 1);
      ts_search_offer(S, f, x);
    }
  }
  return ts_search_polish(S);
}

ts_status ts_search_global(const ts_search* S, int samples, int max_evaluations) {
  int nv = S->nv;
  double x[TS_SEARCH_VAR_MAX];
  for (int p = 1; p <= samples; p++) {
    for (int k = 0; k < nv; k++) {
      x[k] = S->vlo[k] + (S->vhi[k] - S->vlo[k]) * ts_search_halton((unsigned)p, S->primes[k]);
    }
    ts_search_offer(S, S->f((unsigned)nv, x, NULL, S->ctx), x);
  }
  for (int k = 0; k < nv; k++) x[k] = 0.5 * (S->vlo[k] + S->vhi[k]);
  ts_status st = ts_search_nlopt(S, NLOPT_GN_DIRECT_L, x, max_evaluations);
  if (st != TS_OK) return st;
  // the best point so far (DIRECT's or the sample's) is always polished
  int* nc = S->ncand;
  if (*nc == S->starts) (*nc)--;  // in place of the sample's last
  S->cand_f[*nc] = *S->best_f;
  memcpy(&S->cand_x[*nc * S->stride], S->best_x, (size_t)nv * sizeof *x);
  (*nc)++;
  return ts_search_polish(S);
}
