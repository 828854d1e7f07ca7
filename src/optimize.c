// torquesize: design search with NLopt (see optimize.h for the method).
#include "torquesize/optimize.h"

#include <math.h>
#include <nlopt.h>
#include <stdlib.h>
#include <string.h>

#include "torquesize/ik.h"
#include "torquesize/modes.h"
#include "torquesize/reach.h"
#include "torquesize/sizing.h"
#include "torquesize/stiffness.h"
#include "yaml_doc.h"

static const char* const k_objective_names[TS_OBJ_COUNT] = {
    "min_peak_utilization", "min_mass", "max_reach", "max_payload", "min_max_utilization"};
static const char* const k_algorithm_names[TS_ALG_COUNT] = {"cobyla", "slsqp", "mma", "isres"};

const char* ts_opt_objective_name(ts_opt_objective o) {
  return (o >= 0 && o < TS_OBJ_COUNT) ? k_objective_names[o] : NULL;
}

ts_opt_objective ts_opt_objective_parse(const char* name) {
  for (int i = 0; name && i < TS_OBJ_COUNT; i++) {
    if (strcmp(name, k_objective_names[i]) == 0) return (ts_opt_objective)i;
  }
  return TS_OBJ_COUNT;
}

const char* ts_opt_algorithm_name(ts_opt_algorithm a) {
  return (a >= 0 && a < TS_ALG_COUNT) ? k_algorithm_names[a] : NULL;
}

ts_opt_algorithm ts_opt_algorithm_parse(const char* name) {
  for (int i = 0; name && i < TS_ALG_COUNT; i++) {
    if (strcmp(name, k_algorithm_names[i]) == 0) return (ts_opt_algorithm)i;
  }
  return TS_ALG_COUNT;
}

ts_opt_settings ts_opt_default_settings(void) {
  ts_opt_settings s;
  s.method = TS_METHOD_LE;
  s.xtol = 1e-9;
  s.fd_step = 1e-6;
  s.binding_tol = 1e-3;
  s.seed = 1;
  return s;
}

// set every variable of d to x[i] on dst, a copy of base; then ts_model_update
static ts_status apply_design(ts_model* dst, const ts_model* base, const ts_design* d,
                              const double* x, char* err, size_t err_sz) {
  (void)ts_model_assign(dst, base);
  for (int i = 0; i < d->nvar; i++) {
    if (ts_path_set(dst, &d->var[i].path, x[i]) != TS_OK) {
      if (err && err_sz) snprintf(err, err_sz, "%s cannot be set to %g", d->var[i].path.text, x[i]);
      return TS_ERR_INPUT;
    }
  }
  return ts_model_update(dst, err, err_sz);
}

//------------------------------------------------------------------------------------------------
// Design search (YAML)
//------------------------------------------------------------------------------------------------

static const char* const k_top_keys[] = {"variables", "objective",       "constraints", "algorithm",
                                         "starts",    "max_evaluations", NULL};
static const char* const k_var_keys[] = {"path", "min", "max", NULL};
static const char* const k_con_keys[] = {"margin",        "reach_min",      "mass_max",
                                         "frequency_min", "deflection_max", NULL};

// the message of a ts_model_update() failure without its "FILE:LINE:COL: error: " head
static const char* model_msg(const char* err) {
  const char* p = strstr(err, "error: ");
  return p ? p + 7 : err;
}

// an integer in [1, 1e9]
static int opt_count(ts_yld* L, const ts_yn* root, const char* key, int* out) {
  double v = 0;
  const ts_yn* node = NULL;
  int rc = ts_yd_opt_num(L, root, "", key, &v, &node);
  if (rc <= 0) return rc;
  if (!(v >= 1 && v <= 1e9 && floor(v) == v)) {
    return ts_yd_fail(L, node, "%s must be a whole number >= 1, got %g", key, v);
  }
  *out = (int)v;
  return 1;
}

// nodes kept for messages after the first pass
typedef struct var_nodes {
  const ts_yn *path, *min, *max;
} var_nodes;

static int parse_variables(ts_yld* L, const ts_yn* vars, const ts_model* m, ts_design* d,
                           var_nodes* vn) {
  char kb[96];
  if (vars->kind != TS_YN_SEQ || vars->n == 0) {
    return ts_yd_fail(
        L, vars, "variables must be a non-empty sequence of {path, min, max}, got %s",
        vars->kind == TS_YN_SEQ ? "an empty one" : ts_yd_kind_name(kb, sizeof kb, vars));
  }
  if (vars->n > TS_OPT_VAR_MAX) {
    return ts_yd_fail(L, vars->kids[TS_OPT_VAR_MAX], "more than %d variables", TS_OPT_VAR_MAX);
  }
  d->nvar = vars->n;
  for (int i = 0; i < vars->n; i++) {
    const ts_yn* v = vars->kids[i];
    ts_opt_var* ov = &d->var[i];
    char where[64];
    snprintf(where, sizeof where, "variables[%d]", i);
    if (ts_yd_check_map(L, v, where, where, k_var_keys)) return -1;
    for (int k = 0; k < 3; k++) {
      if (!ts_yd_map_get(v, k_var_keys[k])) {
        return ts_yd_fail(L, v, "%s needs '%s' (give path, min and max)", where, k_var_keys[k]);
      }
    }
    const ts_yn* pn = ts_yd_map_get(v, "path");
    const char* text = NULL;
    char p[96];
    ts_yd_join(p, sizeof p, where, "path");
    if (ts_yd_text(L, pn, p, &text)) return -1;
    char msg[1024];
    if (ts_path_parse(&ov->path, m, text, msg, sizeof msg) != TS_OK) {
      // the message quotes the path, which may hold a newline (a folded plain scalar): one line
      for (char* c = msg; *c; c++) {
        if ((unsigned char)*c < 0x20 || *c == 0x7f) *c = '?';
      }
      return ts_yd_fail(L, pn, "%s", msg);
    }
    for (int k = 0; k < i; k++) {
      if (strcmp(d->var[k].path.text, text) == 0) {
        return ts_yd_fail(L, pn, "%s: '%s' is already variables[%d]", where, text, k);
      }
    }
    ov->line = pn->line, ov->col = pn->col;
    vn[i].path = pn;
    vn[i].min = ts_yd_map_get(v, "min");
    vn[i].max = ts_yd_map_get(v, "max");
    ts_yd_join(p, sizeof p, where, "min");
    if ((ov->path.angle ? ts_yd_angle(L, vn[i].min, p, &ov->min)
                        : ts_yd_num(L, vn[i].min, p, &ov->min))) {
      return -1;
    }
    ts_yd_join(p, sizeof p, where, "max");
    if ((ov->path.angle ? ts_yd_angle(L, vn[i].max, p, &ov->max)
                        : ts_yd_num(L, vn[i].max, p, &ov->max))) {
      return -1;
    }
    if (!(ov->min < ov->max)) {
      return ts_yd_fail(L, vn[i].min, "%s (%s): min %g must be less than max %g", where, text,
                        ov->min, ov->max);
    }
    // the search runs in [0, 1] per variable with a step tolerance of 1e-9 of the box: a box
    // over many orders of magnitude cannot resolve an optimum near its small end
    double lo = fabs(d->var[i].min), hi = fabs(d->var[i].max);
    if (fmin(lo, hi) > 0 && fmax(lo, hi) / fmin(lo, hi) > 1e6) {
      return ts_yd_fail(L, vn[i].max,
                        "%s (%s): the bounds span more than 6 orders of magnitude "
                        "(%g to %g): narrow them",
                        where, text, d->var[i].min, d->var[i].max);
    }
    if (ov->path.kind == TS_PATH_LENGTH && ov->min < 0) {
      return ts_yd_fail(L, vn[i].min, "%s (%s): a length cannot be negative, got min %g", where,
                        text, ov->min);
    }
    double v0 = ts_path_get(m, &ov->path);
    ov->start = isnan(v0) ? 0.5 * (ov->min + ov->max) : fmin(fmax(v0, ov->min), ov->max);
  }
  return 0;
}

// bounds must give models the model rules accept; two variables must not change the same field
static int check_bounds(ts_yld* L, const ts_model* m, const ts_design* d, const var_nodes* vn) {
  ts_model* w = ts_model_clone(m);
  if (!w) return ts_yd_nomem(L);
  double x[TS_OPT_VAR_MAX];
  char msg[1024];
  int rc = 0;
  // each variable at its min and at its max, the others at their start
  for (int i = 0; i < d->nvar && rc == 0; i++) {
    for (int side = 0; side < 2 && rc == 0; side++) {
      for (int k = 0; k < d->nvar; k++) x[k] = d->var[k].start;
      x[i] = side ? d->var[i].max : d->var[i].min;
      if (apply_design(w, m, d, x, msg, sizeof msg) != TS_OK) {
        rc = ts_yd_fail(L, side ? vn[i].max : vn[i].min,
                        "variables[%d] (%s) at its %s %g gives a model that is refused: %s", i,
                        d->var[i].path.text, side ? "max" : "min", x[i], model_msg(msg));
      }
    }
  }
  // all at their min, all at their max
  for (int side = 0; side < 2 && rc == 0; side++) {
    for (int k = 0; k < d->nvar; k++) x[k] = side ? d->var[k].max : d->var[k].min;
    if (apply_design(w, m, d, x, msg, sizeof msg) != TS_OK) {
      rc = ts_yd_fail(L, side ? vn[0].max : vn[0].min,
                      "every variable at its %s gives a model that is refused: %s",
                      side ? "max" : "min", model_msg(msg));
    }
  }
  // set every variable to an unremarkable value inside its bounds and read it back: a value that
  // moved was changed by a later variable (e.g. shoulder.length and shoulder.dh.a)
  if (rc == 0) {
    for (int k = 0; k < d->nvar; k++) {
      double f = 0.25 + 0.5 * fmod(0.6180339887498949 * (k + 1), 1.0);
      x[k] = d->var[k].min + f * (d->var[k].max - d->var[k].min);
    }
    if (apply_design(w, m, d, x, msg, sizeof msg) == TS_OK) {
      for (int k = 0; k < d->nvar && rc == 0; k++) {
        double got = ts_path_get(w, &d->var[k].path);
        if (!isfinite(got)) {
          rc = ts_yd_fail(L, vn[k].max,
                          "variables[%d] (%s): the model's values overflow inside "
                          "these bounds",
                          k, d->var[k].path.text);
        } else if (!(fabs(got - x[k]) <= 1e-9 * (d->var[k].max - d->var[k].min))) {
          rc =
              ts_yd_fail(L, vn[k].path,
                         "variables[%d] (%s) is also changed by another variable: vary one of them",
                         k, d->var[k].path.text);
        }
      }
    }
  }
  ts_model_destroy(w);
  return rc;
}

// does joint i have limit k (ts_limit) at the design's start?
static int has_limit(const ts_model* w, int i, int k) {
  const ts_actuator* a = &w->joints[i].act;
  switch (k) {
    case TS_LIMIT_PEAK: return !isnan(a->peak);
    case TS_LIMIT_CONTINUOUS: return !isnan(a->continuous);
    case TS_LIMIT_SPEED: return !isnan(a->max_speed);
    default: return a->n_envelope > 0;
  }
}

static int parse_design(ts_yld* L, const ts_yn* root, const ts_model* m, ts_design* d) {
  char kb[96];
  if (ts_yd_check_map(L, root, "a design search", "", k_top_keys)) return -1;
  ts_yn* key = NULL;
  const ts_yn* vars = ts_yd_map_get2(root, "variables", &key);
  if (!vars) return ts_yd_fail(L, root, "a design search needs 'variables'");
  var_nodes vn[TS_OPT_VAR_MAX];
  if (parse_variables(L, vars, m, d, vn)) return -1;

  const ts_yn* on = ts_yd_map_get(root, "objective");
  if (on) {
    const char* s = NULL;
    if (ts_yd_text(L, on, "objective", &s)) return -1;
    d->objective = ts_opt_objective_parse(s);
    if (d->objective == TS_OBJ_COUNT) {
      return ts_yd_fail(L, on,
                        "unknown objective %s (min_peak_utilization, min_mass, max_reach, "
                        "max_payload)",
                        ts_yd_kind_name(kb, sizeof kb, on));
    }
  }
  const ts_yn* an = ts_yd_map_get(root, "algorithm");
  if (an) {
    const char* s = NULL;
    if (ts_yd_text(L, an, "algorithm", &s)) return -1;
    d->algorithm = ts_opt_algorithm_parse(s);
    if (d->algorithm == TS_ALG_COUNT) {
      return ts_yd_fail(L, an, "unknown algorithm %s (cobyla, slsqp, mma, isres)",
                        ts_yd_kind_name(kb, sizeof kb, an));
    }
  }
  if (opt_count(L, root, "starts", &d->starts) < 0) return -1;
  if (opt_count(L, root, "max_evaluations", &d->max_evaluations) < 0) return -1;
  // the start, and one finite-difference gradient, at least
  if (d->max_evaluations < 2 * d->nvar + 2) {
    const ts_yn* me = ts_yd_map_get(root, "max_evaluations");
    return ts_yd_fail(L, me ? me : root, "max_evaluations must be at least %d for %d variables",
                      2 * d->nvar + 2, d->nvar);
  }

  const ts_yn* cn = ts_yd_map_get(root, "constraints");
  if (cn) {
    if (ts_yd_check_map(L, cn, "constraints", "constraints", k_con_keys)) return -1;
    const ts_yn* node = NULL;
    int rc = ts_yd_opt_num(L, cn, "constraints", "margin", &d->margin, &node);
    if (rc < 0) return -1;
    if (rc == 1 && !(d->margin >= 0 && d->margin < 1)) {
      return ts_yd_fail(L, node, "constraints.margin must be in [0, 1), got %g", d->margin);
    }
    rc = ts_yd_opt_num(L, cn, "constraints", "reach_min", &d->reach_min, &node);
    if (rc < 0) return -1;
    if (rc == 1 && !(d->reach_min > 0)) {
      return ts_yd_fail(L, node, "constraints.reach_min must be positive, got %g", d->reach_min);
    }
    rc = ts_yd_opt_num(L, cn, "constraints", "mass_max", &d->mass_max, &node);
    if (rc < 0) return -1;
    if (rc == 1 && !(d->mass_max > 0)) {
      return ts_yd_fail(L, node, "constraints.mass_max must be positive, got %g", d->mass_max);
    }
    rc = ts_yd_opt_num(L, cn, "constraints", "frequency_min", &d->frequency_min, &node);
    if (rc < 0) return -1;
    if (rc == 1 && !(d->frequency_min > 0)) {
      return ts_yd_fail(L, node, "constraints.frequency_min must be positive (Hz), got %g",
                        d->frequency_min);
    }
    rc = ts_yd_opt_num(L, cn, "constraints", "deflection_max", &d->deflection_max, &node);
    if (rc < 0) return -1;
    if (rc == 1 && !(d->deflection_max > 0)) {
      return ts_yd_fail(L, node, "constraints.deflection_max must be positive (m), got %g",
                        d->deflection_max);
    }
  }

  if (check_bounds(L, m, d, vn)) return -1;

  // the objective must have something to work on
  const ts_yn* at = on ? on : root;
  if (d->objective == TS_OBJ_MAX_PAYLOAD) {
    int found = 0;
    for (int i = 0; i < d->nvar; i++) {
      found |= d->var[i].path.kind == TS_PATH_MODEL_FIELD &&
               d->var[i].path.offset == offsetof(ts_model, payload.mass);
    }
    if (!found) return ts_yd_fail(L, at, "max_payload needs the variable payload.mass");
  }
  if (d->objective == TS_OBJ_MIN_PEAK_UTILIZATION) {
    ts_model* w = ts_model_clone(m);
    if (!w) return ts_yd_nomem(L);
    double x[TS_OPT_VAR_MAX];
    for (int k = 0; k < d->nvar; k++) x[k] = d->var[k].start;
    int any = 0;
    if (apply_design(w, m, d, x, NULL, 0) == TS_OK) {
      for (int i = 0; i < w->n; i++) any |= has_limit(w, i, TS_LIMIT_PEAK);
    }
    ts_model_destroy(w);
    if (!any) {
      return ts_yd_fail(L, at,
                        "min_peak_utilization needs a joint with an actuator peak limit (the "
                        "model has none)");
    }
  }
  return 0;
}

typedef struct design_ctx {
  const ts_model* m;
  ts_design* d;
} design_ctx;

static int walk_design(ts_yld* L, const ts_yn* root, void* ctx) {
  design_ctx* c = ctx;
  return parse_design(L, root, c->m, c->d);
}

ts_status ts_design_load_string(ts_design** out, const char* text, size_t len, const char* fname,
                                const ts_model* m, char* err, size_t err_sz) {
  if (!out) return TS_ERR_USAGE;
  *out = NULL;
  if (!text || !fname || !m) return TS_ERR_USAGE;
  ts_yld L = {fname, "design", err, err_sz, TS_OK, NULL, 0, 0};
  ts_design* d = calloc(1, sizeof *d);
  size_t fl = strlen(fname) + 1;
  if (d) d->source = malloc(fl);
  if (!d || !d->source) {
    free(d);
    ts_yd_nomem(&L);
    return TS_ERR_NOMEM;
  }
  memcpy(d->source, fname, fl);
  d->objective = TS_OBJ_MIN_PEAK_UTILIZATION;
  d->algorithm = TS_ALG_COBYLA;
  d->reach_min = NAN;
  d->mass_max = NAN;
  d->frequency_min = NAN;
  d->deflection_max = NAN;
  d->starts = 1;
  d->max_evaluations = 2000;
  design_ctx ctx = {m, d};
  ts_status st = ts_yd_walk(&L, text, len, walk_design, &ctx);
  free(L.warn);
  if (st != TS_OK) {
    ts_design_destroy(d);
    return st;
  }
  *out = d;
  return TS_OK;
}

ts_status ts_design_load(ts_design** out, const char* path, const ts_model* m, char* err,
                         size_t err_sz) {
  if (!out) return TS_ERR_USAGE;
  *out = NULL;
  if (!path || !m) return TS_ERR_USAGE;
  char* text = NULL;
  size_t len = 0;
  const char* fname = NULL;
  ts_status st = ts_yd_read_file(path, "design", &text, &len, &fname, err, err_sz);
  if (st != TS_OK) return st;
  st = ts_design_load_string(out, text, len, fname, m, err, err_sz);
  free(text);
  return st;
}

void ts_design_destroy(ts_design* d) {
  if (!d) return;
  free(d->source);
  free(d);
}

//------------------------------------------------------------------------------------------------
// The optimiser
//------------------------------------------------------------------------------------------------

#define BIG 1e10  // objective and constraint values of a design the model refuses

enum { CON_REACH = -1, CON_MASS = -2, CON_FREQ = -3, CON_DEFL = -4 };

// what constraint k is: a joint's limit, or reach_min / mass_max
typedef struct con_def {
  int joint;  // joint index, or CON_REACH / CON_MASS / CON_FREQ
  int limit;  // ts_limit (joint constraints)
} con_def;

struct ts_opt {
  const ts_design* d;
  const ts_traj* tr;  // the trajectory of the last evaluation (the given one, or ttraj)
  ts_task* task;      // a Cartesian task, re-solved for every design, or NULL
  ts_traj* ttraj;     // (task) the joint trajectory of the last evaluated design
  ts_traj* btraj;     // (task) the best design's
  double speed;       // (task) the speed factor applied to every solved trajectory
  ts_opt_settings s;
  ts_model* base;  // the model as given
  ts_model* work;  // every evaluation
  ts_model* best;  // the result's model
  ts_dyn_ws* ws;
  ts_metrics* acc;       // accumulator bound to work
  ts_joint_metrics* jm;  // (n)
  double tau[TS_MAX_DOF];
  double terms[TS_TERM_COUNT * TS_MAX_DOF];
  double* mwork;  // (4 n^2) ts_modes() for frequency_min, else NULL
  double w2[TS_MAX_DOF];
  double fmin;       // Hz, the lowest natural frequency of the last evaluation
  ts_reach_ws* rws;  // the reach's workspace when reach_min or max_reach needs it, else NULL
  double reach_q[TS_MAX_DOF];  // the pose of the reach found for the last design
  int defl;                    // 1 when deflection_max is a constraint
  double dmax;  // m, the largest static deflection of the tool in the last evaluation

  int nv;         // design variables
  int nu;         // NLopt variables: nv, plus t for the epigraph
  int epi;        // 1 when the epigraph variable t is in use (gradient methods, peak utilisation)
  int ncon;       // named constraints
  int nepi;       // epigraph entries util_e - t: per joint its peak (min_peak_utilization) or
                  // every limit (min_max_utilization)
  int ng;         // ncon + nepi
  con_def* def;   // (ncon)
  int* ep_joint;  // (nepi) the joint of each epigraph entry
  int* ep_limit;  // (nepi) and its limit
  double* util;   // (nepi) their utilisation at the last evaluation
  ts_joint_check* jc;  // (n) the limits checked at the last evaluation
  double fsign;        // +1 to minimise, -1 to maximise
  double fscale;       // |objective| at the start (1 when that is 0)

  // scratch
  double* x;               // (nv) natural units
  double* G;               // (ng) normalised constraints
  ts_opt_constraint* con;  // (ncon)
  double *ua, *Ga, *Gb;    // (nu), (ng), (ng): finite differences

  // cache of the last NLopt point and of the last gradient
  int cvalid, gvalid;
  double *cu, cF, *cG;   // (nu), (ng)
  double *gu, *gF, *gG;  // (nu), (nu), (ng x nu)

  // the best design so far
  int have_best, best_feas;
  double best_f;                // objective (natural unit)
  double best_viol;             // largest normalised excess
  double best_vsum;             // sum of the normalised violations (> 0 parts)
  double* best_x;               // (nv)
  ts_opt_constraint* best_con;  // (ncon)

  int evals, cap;
  nlopt_opt cur;
  int phase1;        // minimising the total violation, without constraints
  double last_vsum;  // total violation of the last evaluation
};

void ts_opt_destroy(ts_opt* o) {
  if (!o) return;
  ts_model_destroy(o->base);
  ts_model_destroy(o->work);
  ts_model_destroy(o->best);
  ts_task_destroy(o->task);
  ts_reach_ws_destroy(o->rws);
  ts_traj_destroy(o->ttraj);
  ts_traj_destroy(o->btraj);
  ts_dyn_ws_destroy(o->ws);
  ts_metrics_destroy(o->acc);
  free(o->jm);
  free(o->mwork);
  free(o->def);
  free(o->ep_joint);
  free(o->ep_limit);
  free(o->util);
  free(o->jc);
  free(o->x);
  free(o->G);
  free(o->con);
  free(o->ua), free(o->Ga), free(o->Gb);
  free(o->cu), free(o->cG);
  free(o->gu), free(o->gF), free(o->gG);
  free(o->best_x);
  free(o->best_con);
  free(o);
}

int ts_opt_num_constraints(const ts_opt* o) { return o ? o->ncon : 0; }

static void con_name(char* out, size_t sz, const ts_model* m, const con_def* c) {
  if (c->joint == CON_REACH) {
    snprintf(out, sz, "reach_min");
  } else if (c->joint == CON_MASS) {
    snprintf(out, sz, "mass_max");
  } else if (c->joint == CON_FREQ) {
    snprintf(out, sz, "frequency_min");
  } else if (c->joint == CON_DEFL) {
    snprintf(out, sz, "deflection_max");
  } else {
    snprintf(out, sz, "%s.%s", m->joints[c->joint].name, ts_limit_name((ts_limit)c->limit));
  }
}

// the work model over tr: the metrics into o->jm and every limit as `check` tests it (the lumped
// actuator's and the drive train's) into o->jc; 0, or -1 when a metric is not finite. (No
// mass-matrix diagonal: its only use, the largest inertia seen, is checked nowhere.) No allocation.
static int traj_limits(ts_opt* o, const ts_traj* tr) {
  ts_model* w = o->work;
  size_t n = (size_t)w->n;
  ts_metrics_reset(o->acc);
  for (size_t k = 0; k < tr->ns; k++) {
    const double *q = tr->q + k * n, *qd = tr->qd + k * n, *qdd = tr->qdd + k * n;
    const double* wr = tr->wrench ? tr->wrench + 6 * k : NULL;
    ts_dyn_inverse_ext(w, o->ws, o->s.method, o->tau, o->terms, q, qd, qdd, wr);
    ts_metrics_add_ext(o->acc, tr->t[k], q, qd, qdd, o->tau, o->terms, NULL, wr);
  }
  if (ts_metrics_result(o->acc, o->jm, NULL) != TS_OK) return -1;
  (void)ts_check_limits(w, NULL, o->d->margin, o->jm, o->jc);
  return 0;
}

// Evaluate design x (natural units) on the work model: *fnat the objective in its own unit,
// G (ng) the normalised constraints (the epigraph ones without t: peak utilisations go to util),
// con (ncon, may be NULL) the constraints in full. Updates the best design. Returns 0, or -1 when
// the model refuses x (fnat and G are then BIG). No allocation.
static int eval_design(ts_opt* o, const double* x, double* fnat, double* G, ts_opt_constraint* con,
                       char* err, size_t err_sz) {
  const ts_design* d = o->d;
  ts_model* w = o->work;
  o->evals++;
  int ok = apply_design(w, o->base, d, x, err, err_sz) == TS_OK;
  if (ok && o->task) {
    // the task held: its joint trajectory solved again for this design (an unreachable pose
    // refuses the design)
    ts_task_reset(o->task);  // solved as `traj --model` solves it: from the spec's seeds
    ok = ts_task_solve(o->task, w, &o->ttraj, err, err_sz) == TS_OK;
    if (ok && o->speed != 1.0) ts_traj_scale_speed(o->ttraj, o->speed);
    if (ok) o->tr = o->ttraj;
  }
  const ts_traj* tr = o->tr;
  if (ok) {
    // the trajectory through the dynamics and the metrics, as ts_metrics_traj() does it
    size_t n = (size_t)w->n;
    ok = traj_limits(o, tr) == 0;
    // the lowest natural frequency over the poses (free and unstable modes count as 0)
    o->fmin = INFINITY;
    // (a singular M, a joint that moves nothing, counts as 0 too)
    for (size_t k = 0; ok && o->mwork && k < tr->ns; k++) {
      int got = ts_modes(w, o->ws, o->w2, NULL, o->mwork, tr->q + k * n) == TS_OK;
      o->fmin = fmin(o->fmin, got ? ts_modes_frequency(o->w2, w->n, 0, NULL) : 0.0);
    }
    // the largest static deflection of the tool over the poses
    o->dmax = 0;
    for (size_t k = 0; ok && o->defl && k < tr->ns; k++) {
      ts_deflection dfl;
      ts_stiff_deflection(w, o->ws, tr->q + k * n, &dfl);
      o->dmax = fmax(o->dmax, dfl.norm);
    }
    for (int i = 0; ok && i < w->n; i++) ok = isfinite(o->jm[i].peak) && isfinite(o->jm[i].rms);
    if (!ok && err && err_sz) snprintf(err, err_sz, "a torque is not a finite number");
  }
  if (!ok) {
    *fnat = o->fsign * BIG;
    for (int k = 0; k < o->ng; k++) G[k] = BIG;
    for (int e = 0; e < o->nepi; e++) o->util[e] = BIG;
    o->last_vsum = BIG;
    return -1;
  }

  // objective
  double reach = 0, mass = 0;
  for (int i = 0; i < w->n; i++) mass += w->joints[i].dv.link.mass;
  if (o->rws) {
    // the largest distance from the first joint's axis to the tool point over the ranges,
    // tracked from the last design's pose (never above the reach: a reach_min it meets holds)
    ts_reach_result rr;
    if (ts_reach_track(w, o->rws, o->reach_q, &rr, NULL, 0) != TS_OK) {
      rr.reach = 0;
    } else {
      memcpy(o->reach_q, rr.q, (size_t)w->n * sizeof *rr.q);
    }
    reach = rr.reach;
  }
  double umax = 0;
  for (int e = 0; e < o->nepi; e++) {
    double u = o->jc[o->ep_joint[e]].util[o->ep_limit[e]];
    o->util[e] = isfinite(u) ? u : BIG;
    if (e == 0 || o->util[e] > umax) umax = o->util[e];
  }
  switch (d->objective) {
    case TS_OBJ_MIN_PEAK_UTILIZATION:
    case TS_OBJ_MIN_MAX_UTILIZATION: *fnat = umax; break;
    case TS_OBJ_MIN_MASS: *fnat = mass; break;
    case TS_OBJ_MAX_REACH: *fnat = reach; break;
    default: *fnat = w->payload.mass; break;
  }

  // constraints: excess = value - (1 - margin) limit, as ts_check_limits() compares them
  double viol = -INFINITY, vsum = 0;
  for (int k = 0; k < o->ncon; k++) {
    const con_def* c = &o->def[k];
    double value, limit, bound, excess;
    int lower = 0;
    if (c->joint == CON_REACH) {
      value = reach, limit = bound = d->reach_min, lower = 1;
      excess = bound - value;
    } else if (c->joint == CON_MASS) {
      value = mass, limit = bound = d->mass_max;
      excess = value - bound;
    } else if (c->joint == CON_FREQ) {
      value = o->fmin, limit = bound = d->frequency_min, lower = 1;
      excess = bound - value;
    } else if (c->joint == CON_DEFL) {
      value = o->dmax, limit = bound = d->deflection_max;
      excess = value - bound;
    } else if (c->limit <= TS_LIMIT_ENVELOPE) {
      // the lumped actuator's: value <= (1 - margin) limit in the value's unit
      const ts_joint_check* jc = &o->jc[c->joint];
      value = jc->value[c->limit], limit = jc->limit[c->limit];
      bound = (1.0 - d->margin) * limit;
      excess = value - bound;
    } else {
      // a drive-train check, as a utilisation: util <= 1 - margin (the gear's life and the
      // winding's temperature are not ratios of value to limit)
      value = o->jc[c->joint].util[c->limit], limit = 1.0;
      bound = 1.0 - d->margin;
      excess = value - bound;
    }
    double g = excess / limit;
    G[k] = isfinite(g) ? fmin(g, BIG) : BIG;
    if (G[k] > viol) viol = G[k];
    if (G[k] > 0) vsum += G[k];
    if (con) {
      ts_opt_constraint* r = &con[k];
      con_name(r->name, sizeof r->name, w, c);
      r->value = value, r->bound = bound, r->limit = limit, r->lower = lower;
      r->excess = excess;
      r->holds = excess <= 0;
      r->binding = r->holds && -excess <= o->s.binding_tol * limit;
    }
  }
  for (int e = 0; e < o->nepi; e++) G[o->ncon + e] = o->util[e];
  if (o->ncon == 0) viol = 0;
  int feas = viol <= 0;
  o->last_vsum = vsum;

  // the best so far: feasible beats infeasible; then the objective, or the total violation
  double fcmp = o->fsign * *fnat;
  int better = !o->have_best || (feas && !o->best_feas) ||
               (feas && o->best_feas && fcmp < o->fsign * o->best_f) ||
               (!feas && !o->best_feas && vsum < o->best_vsum);
  if (better) {
    o->have_best = 1;
    o->best_feas = feas;
    o->best_f = *fnat;
    o->best_viol = viol;
    o->best_vsum = vsum;
    memcpy(o->best_x, x, (size_t)o->nv * sizeof *x);
  }
  return 0;
}

// evaluate the NLopt point u (nu, scaled to [0, 1]; the epigraph t last): F and G (ng)
static void eval_u(ts_opt* o, const double* u, double* F, double* G) {
  const ts_design* d = o->d;
  for (int i = 0; i < o->nv; i++) {
    double ui = fmin(fmax(u[i], 0.0), 1.0);
    const ts_opt_var* v = &d->var[i];
    o->x[i] = ui >= 1.0 ? v->max : v->min + ui * (v->max - v->min);
  }
  double fnat;
  int rc = eval_design(o, o->x, &fnat, G, NULL, NULL, 0);
  if (o->phase1) {
    *F = o->last_vsum;
  } else if (o->epi) {
    double t = u[o->nv];
    *F = t;
    for (int e = 0; e < o->nepi; e++) G[o->ncon + e] = o->util[e] - t;
  } else {
    *F = rc == 0 ? o->fsign * fnat / o->fscale : BIG;
  }
}

// the cached values at u
static void point(ts_opt* o, const double* u) {
  size_t bytes = (size_t)o->nu * sizeof *u;
  if (o->cvalid && memcmp(o->cu, u, bytes) == 0) return;
  memcpy(o->cu, u, bytes);
  eval_u(o, u, &o->cF, o->cG);
  o->cvalid = 1;
}

// central differences of F and G at u, one-sided at a bound; t analytically
static void gradient_u(ts_opt* o, const double* u) {
  size_t bytes = (size_t)o->nu * sizeof *u;
  if (o->gvalid && memcmp(o->gu, u, bytes) == 0) return;
  memcpy(o->gu, u, bytes);
  int nu = o->nu, ng = o->ng;
  double h = o->s.fd_step;
  for (int i = 0; i < o->nv; i++) {
    double Fp, Fm;
    memcpy(o->ua, u, bytes);
    double up = fmin(u[i] + h, 1.0), um = fmax(u[i] - h, 0.0);
    o->ua[i] = up;
    eval_u(o, o->ua, &Fp, o->Ga);
    o->ua[i] = um;
    eval_u(o, o->ua, &Fm, o->Gb);
    double dd = up - um;
    o->gF[i] = (Fp - Fm) / dd;
    for (int k = 0; k < ng; k++) o->gG[k * nu + i] = (o->Ga[k] - o->Gb[k]) / dd;
  }
  if (o->epi) {
    // F = t; g_e = util_e - t
    o->gF[o->nv] = 1.0;
    for (int k = 0; k < ng; k++) o->gG[k * nu + o->nv] = k >= o->ncon ? -1.0 : 0.0;
  }
  o->gvalid = 1;
}

static void check_cap(ts_opt* o) {
  if (o->cur && o->evals >= o->cap) nlopt_force_stop(o->cur);
}

static double nl_objective(unsigned n, const double* u, double* grad, void* data) {
  ts_opt* o = data;
  point(o, u);
  if (grad) {
    gradient_u(o, u);
    memcpy(grad, o->gF, n * sizeof *grad);
  }
  check_cap(o);
  return o->cF;
}

static void nl_constraints(unsigned m, double* res, unsigned n, const double* u, double* grad,
                           void* data) {
  ts_opt* o = data;
  point(o, u);
  memcpy(res, o->cG, m * sizeof *res);
  if (grad) {
    gradient_u(o, u);
    memcpy(grad, o->gG, (size_t)m * n * sizeof *grad);
  }
  check_cap(o);
}

// calloc of count elements (at least one) into p; true on success
#define ALLOC(p, count) (((p) = calloc(alloc_count((size_t)(count)), sizeof *(p))) != NULL)

static size_t alloc_count(size_t n) { return n > 0 ? n : 1; }

static ts_status opt_create(ts_opt** out, const ts_model* m, const ts_traj* tr, ts_task* task,
                            ts_traj* ttraj, double speed, const ts_design* d,
                            const ts_opt_settings* settings, char* err, size_t err_sz) {
  ts_opt* o = calloc(1, sizeof *o);
  if (!o) {
    ts_task_destroy(task);
    ts_traj_destroy(ttraj);
    return TS_ERR_NOMEM;
  }
  o->d = d;
  o->tr = tr;
  o->task = task;
  o->ttraj = ttraj;
  o->speed = speed;
  o->s = settings ? *settings : ts_opt_default_settings();
  o->nv = d->nvar;
  o->epi =
      (d->algorithm == TS_ALG_SLSQP || d->algorithm == TS_ALG_MMA) &&
      (d->objective == TS_OBJ_MIN_PEAK_UTILIZATION || d->objective == TS_OBJ_MIN_MAX_UTILIZATION);
  o->nu = o->nv + o->epi;
  o->fsign = d->objective == TS_OBJ_MAX_REACH || d->objective == TS_OBJ_MAX_PAYLOAD ? -1.0 : 1.0;
  o->fscale = 1.0;
  o->base = ts_model_clone(m);
  o->work = ts_model_clone(m);
  o->best = ts_model_clone(m);
  if (!o->base || !o->work || !o->best) goto nomem;
  o->ws = ts_dyn_ws_create(m);
  o->acc = ts_metrics_create(o->work);
  if (!o->ws || !o->acc || !ALLOC(o->jm, m->n) || !ALLOC(o->x, o->nv) || !ALLOC(o->jc, m->n)) {
    goto nomem;
  }
  // the drive trains' record sized once: the evaluations' sample loops allocate nothing
  if (ts_metrics_reserve(o->acc, tr->ns) != TS_OK) goto nomem;

  // the constraint set, from the limits present at the start design
  double x0[TS_OPT_VAR_MAX];
  for (int i = 0; i < o->nv; i++) x0[i] = d->var[i].start;
  ts_status st = apply_design(o->work, o->base, d, x0, err, err_sz);
  if (st != TS_OK) {
    ts_opt_destroy(o);
    return st;
  }
  if (!ALLOC(o->def, m->n * TS_LIMIT_COUNT + 4) || !ALLOC(o->ep_joint, m->n * TS_LIMIT_COUNT) ||
      !ALLOC(o->ep_limit, m->n * TS_LIMIT_COUNT) || !ALLOC(o->util, m->n * TS_LIMIT_COUNT)) {
    goto nomem;
  }
  // which limits are set: those `check` finds at the start design (a drive-train rating given)
  if (traj_limits(o, tr) != 0) {
    if (err && err_sz) snprintf(err, err_sz, "a torque is not a finite number");
    ts_opt_destroy(o);
    return TS_ERR_INPUT;
  }
  for (int i = 0; i < m->n; i++) {
    for (int k = 0; k < TS_LIMIT_COUNT; k++) {
      if (isnan(o->jc[i].limit[k])) continue;
      o->def[o->ncon++] = (con_def){i, k};
      if (d->objective == TS_OBJ_MIN_MAX_UTILIZATION ||
          (k == TS_LIMIT_PEAK && d->objective == TS_OBJ_MIN_PEAK_UTILIZATION)) {
        o->ep_joint[o->nepi] = i, o->ep_limit[o->nepi++] = k;
      }
    }
  }
  if (d->objective == TS_OBJ_MIN_MAX_UTILIZATION && o->nepi == 0) {
    if (err && err_sz)
      snprintf(err, err_sz, "min_max_utilization needs a limit (the model has none)");
    ts_opt_destroy(o);
    return TS_ERR_INPUT;
  }
  if (!isnan(d->reach_min)) o->def[o->ncon++] = (con_def){CON_REACH, 0};
  if (!isnan(d->reach_min) || d->objective == TS_OBJ_MAX_REACH) {
    // reach as SPEC.md defines it: searched in full for the start design, then tracked from
    // design to design by a local polish (ts_reach_track), and searched in full again for the
    // result
    ts_reach_settings rs = ts_reach_default_settings();
    rs.polish_evaluations = 300;  // each tracking step starts near its maximum
    rs.xtol = 1e-8;
    st = ts_reach_ws_create(&o->rws, m, &rs);
    if (st != TS_OK) goto nomem;
    ts_reach_result rr;
    st = ts_reach(o->work, o->rws, &rr, err, err_sz);
    if (st != TS_OK) {
      ts_opt_destroy(o);
      return st;
    }
    memcpy(o->reach_q, rr.q, (size_t)m->n * sizeof *rr.q);
  }
  if (!isnan(d->mass_max)) o->def[o->ncon++] = (con_def){CON_MASS, 0};
  if (!isnan(d->frequency_min)) {
    o->def[o->ncon++] = (con_def){CON_FREQ, 0};
    if (!ALLOC(o->mwork, 4 * m->n * m->n)) goto nomem;
  }
  if (!isnan(d->deflection_max)) {
    o->def[o->ncon++] = (con_def){CON_DEFL, 0};
    o->defl = 1;
  }
  // the epigraph's constraints exist only with the epigraph; util[] is filled either way
  o->ng = o->ncon + (o->epi ? o->nepi : 0);
  int ngall = o->ncon + o->nepi;
  if (!ALLOC(o->G, ngall) || !ALLOC(o->con, o->ncon) || !ALLOC(o->ua, o->nu) ||
      !ALLOC(o->Ga, ngall) || !ALLOC(o->Gb, ngall) || !ALLOC(o->cu, o->nu) ||
      !ALLOC(o->cG, ngall) || !ALLOC(o->gu, o->nu) || !ALLOC(o->gF, o->nu) ||
      !ALLOC(o->gG, ngall * o->nu) || !ALLOC(o->best_x, o->nv) || !ALLOC(o->best_con, o->ncon)) {
    goto nomem;
  }

  // the start design must evaluate; its objective scales the one NLopt sees
  double f0;
  if (eval_design(o, x0, &f0, o->G, NULL, err, err_sz) != 0) {
    ts_opt_destroy(o);
    return TS_ERR_INPUT;
  }
  if (fabs(f0) > 0) o->fscale = fabs(f0);
  if (o->task && !(o->btraj = ts_traj_create(o->ttraj->ndof, o->ttraj->ns))) goto nomem;
  o->evals = 0;
  o->have_best = 0;
  *out = o;
  return TS_OK;

nomem:
  ts_opt_destroy(o);
  if (err && err_sz) snprintf(err, err_sz, "out of memory");
  return TS_ERR_NOMEM;
}

ts_status ts_opt_create(ts_opt** out, const ts_model* m, const ts_traj* tr, const ts_design* d,
                        const ts_opt_settings* settings, char* err, size_t err_sz) {
  if (!out) return TS_ERR_USAGE;
  *out = NULL;
  if (!m || !tr || !d || d->nvar < 1 || d->nvar > TS_OPT_VAR_MAX || tr->ndof != m->n ||
      tr->ns < 2) {
    return TS_ERR_USAGE;
  }
  return opt_create(out, m, tr, NULL, NULL, 1.0, d, settings, err, err_sz);
}

ts_status ts_opt_create_task(ts_opt** out, const ts_model* m, const ts_waypoints* task,
                             double speed, const ts_design* d, const ts_opt_settings* settings,
                             char* err, size_t err_sz) {
  if (!out) return TS_ERR_USAGE;
  *out = NULL;
  if (!m || !task || !d || d->nvar < 1 || d->nvar > TS_OPT_VAR_MAX || task->ndof != m->n ||
      !(speed > 0)) {
    return TS_ERR_USAGE;
  }
  for (int j = 0; j < m->n; j++) {
    if (strcmp(task->names[j], m->joints[j].name) != 0) {
      if (err && err_sz) {
        snprintf(err, err_sz,
                 "%s: error: the task's joints must be the model's, in its order (%s "
                 "where the model has %s)",
                 task->source ? task->source : "task", task->names[j], m->joints[j].name);
      }
      return TS_ERR_INPUT;
    }
  }
  ts_task* t = NULL;
  ts_traj* tr = NULL;
  ts_status st = ts_task_create(&t, task, m, err, err_sz);
  if (st == TS_OK) st = ts_task_solve(t, m, &tr, err, err_sz);
  if (st == TS_OK && tr->ns < 2) st = TS_ERR_INPUT;
  if (st != TS_OK) {
    ts_task_destroy(t);
    ts_traj_destroy(tr);
    return st;
  }
  if (speed != 1.0) ts_traj_scale_speed(tr, speed);
  return opt_create(out, m, tr, t, tr, speed, d, settings, err, err_sz);
}

// dst (a trajectory of the right shape, or replaced by one) = src; 0, or -1 out of memory
static int traj_copy(ts_traj** dst, const ts_traj* src) {
  if (!*dst || (*dst)->ns != src->ns || (*dst)->ndof != src->ndof ||
      (!(*dst)->wrench) != (!src->wrench)) {
    ts_traj_destroy(*dst);
    *dst = ts_traj_create(src->ndof, src->ns);
    if (!*dst || (src->wrench && ts_traj_alloc_wrench(*dst) != TS_OK)) return -1;
  }
  size_t nn = src->ns * (size_t)src->ndof;
  memcpy((*dst)->t, src->t, src->ns * sizeof *src->t);
  memcpy((*dst)->q, src->q, nn * sizeof *src->q);
  memcpy((*dst)->qd, src->qd, nn * sizeof *src->qd);
  memcpy((*dst)->qdd, src->qdd, nn * sizeof *src->qdd);
  if (src->wrench) memcpy((*dst)->wrench, src->wrench, 6 * src->ns * sizeof *src->wrench);
  return 0;
}

ts_status ts_opt_evaluate(ts_opt* o, const double* x, double* objective, ts_opt_constraint* con,
                          char* err, size_t err_sz) {
  if (!o || !x || !objective) return TS_ERR_USAGE;
  // the epigraph constraints are not reported; G has room for all of them
  return eval_design(o, x, objective, o->G, con, err, err_sz) == 0 ? TS_OK : TS_ERR_INPUT;
}

ts_status ts_opt_gradient(ts_opt* o, const double* x, double* dobj, double* dg) {
  if (!o || !x) return TS_ERR_USAGE;
  // central differences in the variables' units, with the same step as the NLopt gradient
  for (int i = 0; i < o->nv; i++) {
    const ts_opt_var* v = &o->d->var[i];
    double h = o->s.fd_step * (v->max - v->min);
    double xp[TS_OPT_VAR_MAX], xm[TS_OPT_VAR_MAX];
    memcpy(xp, x, (size_t)o->nv * sizeof *x);
    memcpy(xm, x, (size_t)o->nv * sizeof *x);
    xp[i] = fmin(x[i] + h, v->max);
    xm[i] = fmax(x[i] - h, v->min);
    double fp, fm;
    if (eval_design(o, xp, &fp, o->Ga, NULL, NULL, 0) != 0) return TS_ERR_INPUT;
    if (eval_design(o, xm, &fm, o->Gb, NULL, NULL, 0) != 0) return TS_ERR_INPUT;
    double dd = xp[i] - xm[i];
    if (dobj) dobj[i] = (fp - fm) / dd;
    for (int k = 0; dg && k < o->ncon; k++) dg[k * o->nv + i] = (o->Ga[k] - o->Gb[k]) / dd;
  }
  return TS_OK;
}

// radical inverse of k in base b: the Halton coordinate
static double halton(unsigned k, unsigned b) {
  double f = 1.0, r = 0.0;
  while (k > 0) {
    f /= b;
    r += f * (double)(k % b);
    k /= b;
  }
  return r;
}

static unsigned nth_prime(int i) {
  unsigned p = 2;
  for (int c = 0;; p++) {
    int prime = 1;
    for (unsigned q = 2; q * q <= p; q++) prime &= p % q != 0;
    if (prime && c++ == i) return p;
  }
}

// one NLopt run from u (nu; overwritten with NLopt's final point) until evaluation cap
static ts_status run_nlopt(ts_opt* o, nlopt_algorithm alg, double* u, int cap, unsigned seed,
                           int* code) {
  nlopt_opt opt = nlopt_create(alg, (unsigned)o->nu);
  if (!opt) return TS_ERR_NOMEM;
  double lb[TS_OPT_VAR_MAX + 1], ub[TS_OPT_VAR_MAX + 1], xt[TS_OPT_VAR_MAX + 1];
  for (int i = 0; i < o->nu; i++) {
    lb[i] = 0.0, ub[i] = 1.0, xt[i] = o->s.xtol;
  }
  if (o->epi) ub[o->nv] = 1e3;  // t: a peak utilisation
  // phase 1 stops at the first design that meets every constraint
  int ok = nlopt_set_lower_bounds(opt, lb) > 0 && nlopt_set_upper_bounds(opt, ub) > 0 &&
           nlopt_set_min_objective(opt, nl_objective, o) > 0 && nlopt_set_xtol_abs(opt, xt) > 0 &&
           nlopt_set_maxeval(opt, cap - o->evals > 1 ? cap - o->evals : 1) > 0;
  if (ok && o->phase1) ok = nlopt_set_stopval(opt, 0.0) > 0;
  if (ok && o->ng > 0) {
    double tol[TS_MAX_DOF * TS_LIMIT_COUNT + 2 + TS_MAX_DOF];
    memset(tol, 0, sizeof tol);
    ok = nlopt_add_inequality_mconstraint(opt, (unsigned)o->ng, nl_constraints, o, tol) > 0;
  }
  if (ok && alg == NLOPT_LN_COBYLA) {
    double step[TS_OPT_VAR_MAX + 1];
    for (int i = 0; i < o->nu; i++) step[i] = 0.1;
    ok = nlopt_set_initial_step(opt, step) > 0;
  }
  if (!ok) {
    nlopt_destroy(opt);
    return TS_ERR_INTERNAL;
  }
  for (int i = 0; i < o->nu; i++) u[i] = fmin(fmax(u[i], lb[i]), ub[i]);
  o->cap = cap;
  o->cur = opt;
  o->cvalid = o->gvalid = 0;
  nlopt_srand(seed);
  double f = 0;
  nlopt_result res = nlopt_optimize(opt, u, &f);
  o->cur = NULL;
  nlopt_destroy(opt);
  *code = (int)res;
  if (res == NLOPT_INVALID_ARGS) return TS_ERR_INTERNAL;
  if (res == NLOPT_OUT_OF_MEMORY) return TS_ERR_NOMEM;
  return TS_OK;
}

// u (nu) at the best design so far; the epigraph's t at its peak utilisation (the objective)
static void u_at_best(const ts_opt* o, double* u) {
  for (int i = 0; i < o->nv; i++) {
    const ts_opt_var* v = &o->d->var[i];
    u[i] = (o->best_x[i] - v->min) / (v->max - v->min);
  }
  if (o->epi) u[o->nv] = fmin(o->best_f, 1e3);
}

// is the best design better than (feas0, f0, v0) by more than rounding?
static int improved(const ts_opt* o, int had, int feas0, double f0, double v0) {
  if (!had || (o->best_feas && !feas0)) return o->have_best;
  if (feas0) return o->fsign * (f0 - o->best_f) > 1e-9 * fmax(fabs(f0), 1e-300);
  return v0 - o->best_vsum > 1e-12;
}

// a local search from u, restarted from the best design (with a fresh trust region or
// approximation) while a round improves it: NLopt's local methods can stop on a short step
// before they have converged
static ts_status local_rounds(ts_opt* o, nlopt_algorithm alg, double* u, int cap, unsigned seed,
                              int* code) {
  for (int round = 0; round < 10 && o->evals < cap; round++) {
    int had = o->have_best, feas0 = o->best_feas;
    double f0 = o->best_f, v0 = o->best_vsum;
    ts_status st = run_nlopt(o, alg, u, cap, seed, code);
    if (st != TS_OK) return st;
    if (!improved(o, had, feas0, f0, v0)) break;
    u_at_best(o, u);
  }
  return TS_OK;
}

ts_status ts_opt_run(ts_opt* o, ts_opt_result* r) {
  if (!o || !r) return TS_ERR_USAGE;
  const ts_design* d = o->d;
  memset(r, 0, sizeof *r);
  o->evals = 0;
  o->have_best = 0;

  // the model's own design: the first start, and the "before" of the report
  double u[TS_OPT_VAR_MAX + 1];
  for (int i = 0; i < o->nv; i++) {
    const ts_opt_var* v = &d->var[i];
    o->x[i] = v->start;
  }
  double f0;
  eval_design(o, o->x, &f0, o->G, NULL, NULL, 0);
  r->start_objective = f0;
  int from_best = 0;
  if (!o->best_feas) {
    // phase 1: the model's design breaks a constraint; minimise the total violation (sum of
    // excess / limit over the violated constraints) with cobyla, within the bounds only, until a
    // design meets every constraint (the first start then begins there) or a quarter of the
    // budget is spent (then it is the least violating design the search knows)
    int nu = o->nu, ng = o->ng, epi = o->epi;
    o->nu = o->nv, o->ng = 0, o->epi = 0, o->phase1 = 1;
    for (int i = 0; i < o->nv; i++) {
      const ts_opt_var* v = &d->var[i];
      u[i] = (v->start - v->min) / (v->max - v->min);
    }
    ts_status st1 = local_rounds(o, NLOPT_LN_COBYLA, u, o->evals + d->max_evaluations / 4,
                                 o->s.seed, &r->nlopt_code);
    o->nu = nu, o->ng = ng, o->epi = epi, o->phase1 = 0;
    if (st1 != TS_OK) return st1;
    from_best = o->best_feas;
  }

  nlopt_algorithm alg = d->algorithm == TS_ALG_SLSQP   ? NLOPT_LD_SLSQP
                        : d->algorithm == TS_ALG_MMA   ? NLOPT_LD_MMA
                        : d->algorithm == TS_ALG_ISRES ? NLOPT_GN_ISRES
                                                       : NLOPT_LN_COBYLA;
  ts_status st = TS_OK;
  for (int s = 0; s < d->starts && st == TS_OK && o->evals < d->max_evaluations; s++) {
    int share = (d->max_evaluations - o->evals) / (d->starts - s);
    if (share < 1) share = 1;
    int cap = o->evals + share;
    // the start point: the model's values (or phase 1's feasible design), then the Halton
    // points 1, 2, ...
    for (int i = 0; i < o->nv; i++) {
      const ts_opt_var* v = &d->var[i];
      u[i] = s == 0 ? (from_best ? (o->best_x[i] - v->min) / (v->max - v->min)
                                 : (v->start - v->min) / (v->max - v->min))
                    : halton((unsigned)s, nth_prime(i));
    }
    if (o->epi) {
      // t starts at the largest peak utilisation there
      double F, umax = 0;
      eval_u(o, u, &F, o->G);
      for (int e = 0; e < o->nepi; e++) umax = fmax(umax, o->util[e]);
      u[o->nv] = fmin(umax, 1e3);
    }
    unsigned seed = o->s.seed + (unsigned)s;
    if (alg == NLOPT_GN_ISRES) {
      // the global search, then a local polish from the best design found so far
      int global_cap = o->evals + (3 * share) / 4;
      st = run_nlopt(o, alg, u, global_cap, seed, &r->nlopt_code);
      if (st == TS_OK && o->evals < cap) {
        u_at_best(o, u);
        st = local_rounds(o, NLOPT_LN_COBYLA, u, cap, seed, &r->nlopt_code);
      }
    } else {
      st = local_rounds(o, alg, u, cap, seed, &r->nlopt_code);
    }
    r->starts++;
  }
  if (st != TS_OK) return st;

  // the best design, evaluated once more for its constraints and model
  int evals = o->evals;
  double fb;
  memcpy(r->x, o->best_x, (size_t)o->nv * sizeof *r->x);
  if (eval_design(o, r->x, &fb, o->G, o->best_con, NULL, 0) != 0) return TS_ERR_INTERNAL;
  (void)ts_model_assign(o->best, o->work);
  if (o->task && traj_copy(&o->btraj, o->ttraj) != 0) return TS_ERR_NOMEM;
  if (o->rws) {
    // the result's reach searched in full: at least the tracked one
    ts_reach_result rr;
    if (ts_reach(o->best, o->rws, &rr, NULL, 0) == TS_OK) {
      for (int k = 0; k < o->ncon; k++) {
        ts_opt_constraint* c = &o->best_con[k];
        if (o->def[k].joint != CON_REACH || !(rr.reach > c->value)) continue;
        c->value = rr.reach;
        c->excess = c->bound - c->value;
        c->holds = c->excess <= 0;
        c->binding = c->holds && fabs(c->excess) <= o->s.binding_tol * c->limit;
      }
      if (d->objective == TS_OBJ_MAX_REACH && rr.reach > fb) fb = rr.reach;
    }
  }
  r->traj = o->task ? o->btraj : o->tr;
  r->feasible = o->best_feas;
  r->objective = fb;
  r->max_violation = o->best_viol;
  r->evaluations = evals;
  r->model = o->best;
  r->ncon = o->ncon;
  r->con = o->best_con;
  return TS_OK;
}

//------------------------------------------------------------------------------------------------
// Pareto front
//------------------------------------------------------------------------------------------------

// one search of the series: design dd on m (and the task), its result into *pt
static ts_status pareto_run(const ts_model* m, const ts_traj* tr, const ts_waypoints* task,
                            double speed, const ts_design* dd, const ts_opt_settings* settings,
                            ts_opt_pareto_point* pt, char* err, size_t err_sz) {
  ts_opt* o = NULL;
  ts_status st = task ? ts_opt_create_task(&o, m, task, speed, dd, settings, err, err_sz)
                      : ts_opt_create(&o, m, tr, dd, settings, err, err_sz);
  if (st != TS_OK) return st;
  ts_opt_result r;
  st = ts_opt_run(o, &r);
  if (st == TS_OK) {
    pt->mass = 0;
    for (int i = 0; i < r.model->n; i++) pt->mass += r.model->joints[i].dv.link.mass;
    pt->feasible = r.feasible;
    pt->mass_max = isnan(dd->mass_max) ? INFINITY : dd->mass_max;
    memcpy(pt->x, r.x, (size_t)dd->nvar * sizeof *r.x);
    pt->util = r.objective;
    if (dd->objective != TS_OBJ_MIN_MAX_UTILIZATION) pt->util = NAN;  // filled in by the caller
  }
  ts_opt_destroy(o);
  return st;
}

ts_status ts_opt_pareto(const ts_model* m, const ts_traj* tr, const ts_waypoints* task,
                        double speed, const ts_design* d, const ts_opt_settings* settings,
                        int points, ts_opt_pareto_point* out, int* nout, char* err, size_t err_sz) {
  if (!m || (!tr && !task) || !d || !out || !nout || points < 3 || points > 64) {
    return TS_ERR_USAGE;
  }
  *nout = 0;
  ts_design dd = *d;  // a shallow copy: the variables and the source stay d's
  dd.mass_max = NAN;
  // the lightest design, and its utilisation by a min_max_utilization evaluation
  ts_opt_pareto_point lo, hi;
  dd.objective = TS_OBJ_MIN_MASS;
  ts_status st = pareto_run(m, tr, task, speed, &dd, settings, &lo, err, err_sz);
  if (st != TS_OK) return st;
  dd.objective = TS_OBJ_MIN_MAX_UTILIZATION;
  {
    ts_opt* o = NULL;
    st = task ? ts_opt_create_task(&o, m, task, speed, &dd, settings, err, err_sz)
              : ts_opt_create(&o, m, tr, &dd, settings, err, err_sz);
    if (st == TS_OK) st = ts_opt_evaluate(o, lo.x, &lo.util, NULL, err, err_sz);
    ts_opt_destroy(o);
    if (st != TS_OK) return st;
  }
  // the least utilised design
  st = pareto_run(m, tr, task, speed, &dd, settings, &hi, err, err_sz);
  if (st != TS_OK) return st;
  int n = 0;
  out[n++] = lo;
  for (int i = 1; i + 1 < points; i++) {
    double eps = lo.mass + (hi.mass - lo.mass) * (double)i / (double)(points - 1);
    if (!(eps > lo.mass * (1 + 1e-12))) break;  // the two ends weigh the same
    dd.mass_max = eps;
    ts_opt_pareto_point pt;
    st = pareto_run(m, tr, task, speed, &dd, settings, &pt, err, err_sz);
    if (st != TS_OK) return st;
    out[n++] = pt;
  }
  // (the least utilised design may be the lightest too: then the front is one point)
  // (within 1e-9 relative: the searches' rounding, the IK's seeds)
  const double tol = 1e-9;
  if (!(fabs(out[0].mass - hi.mass) <= tol * fabs(hi.mass) &&
        fabs(out[0].util - hi.util) <= tol * fabs(hi.util))) {
    out[n++] = hi;
  }
  for (int i = 0; i < n; i++) {
    out[i].dominated = 0;
    double dm = tol * fabs(out[i].mass), du = tol * fabs(out[i].util);
    for (int k = 0; k < n && !out[i].dominated && out[i].feasible; k++) {
      out[i].dominated = k != i && out[k].feasible && out[k].mass <= out[i].mass + dm &&
                         out[k].util <= out[i].util + du &&
                         (out[k].mass < out[i].mass - dm || out[k].util < out[i].util - du);
    }
  }
  *nout = n;
  return TS_OK;
}
