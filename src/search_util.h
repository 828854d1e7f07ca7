// torquesize (private): a bounded global search for a maximum, then local polishes from the best
// start points kept (NLopt). Shared by the reach (r^2 over the joints) and the worst case (|H_i|
// over the state).
#ifndef TS_SEARCH_UTIL_H
#define TS_SEARCH_UTIL_H

#include <nlopt.h>

#include "torquesize/model.h"
#include "torquesize/status.h"

#define TS_SEARCH_VAR_MAX (2 * TS_MAX_DOF)  // variables of a search at most

// a search under way: a view of its owner's state, built for each call
typedef struct ts_search {
  int nv;                   // variables searched
  const double *vlo, *vhi;  // their bounds (nv)
  const unsigned* primes;   // Halton bases (nv)
  double* grid_f;           // grid values (N x N, or N for one variable)
  double *cand_f, *cand_x;  // start points kept: values (starts), points (starts + 1 x stride)
  int* ncand;               // how many are kept
  int stride, starts;       // row length of cand_x (>= nv), most start points kept
  int polish_evaluations;   // evaluations of one polish
  double xtol;              // absolute x tolerance of a polish
  unsigned seed;            // NLopt's seed
  nlopt_func f;             // the objective, maximised; it keeps the best point itself
  void* ctx;                // its context
  const double* best_f;     // the owner's best value and point (nv), read by ts_search_global
  const double* best_x;
} ts_search;

// the radical inverse of k in base: the k-th Halton coordinate in [0, 1)
double ts_search_halton(unsigned k, unsigned base);

// the first count primes (2, 3, 5, ...) into primes
void ts_search_primes(unsigned* primes, int count);

// offer a start point for a polish: the best S->starts kept, at most one within 5 % of the box
// (in each variable) of another
void ts_search_offer(const ts_search* S, double f, const double* x);

// one NLopt run of alg from x (nv) within the bounds, at most maxeval evaluations
ts_status ts_search_nlopt(const ts_search* S, nlopt_algorithm alg, double* x, int maxeval);

// a local polish (COBYLA for one variable, else BOBYQA) from every start point kept
ts_status ts_search_polish(const ts_search* S);

// one or two variables: a grid of N values per variable, its local maxima offered, then
// polishes
ts_status ts_search_grid(const ts_search* S, int N);

// three or more variables: a Halton sample of `samples` points offered, DIRECT-L from the
// centre for max_evaluations, the best point so far kept in any case, then polishes
ts_status ts_search_global(const ts_search* S, int samples, int max_evaluations);

#endif
