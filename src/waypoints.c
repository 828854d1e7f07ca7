// torquesize: trajectories from waypoints (see waypoints.h for the profiles).
#include "torquesize/waypoints.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "waypoints_internal.h"
#include "yaml_doc.h"

static const char* const k_top_keys[] = {"joints", "rate",  "profile", "waypoints",
                                         "limits", "dwell", "seed",    NULL};
static const char* const k_wp_keys[] = {"t", "q", "qd", "xyz", "rpy", NULL};
static const char* const k_limit_keys[] = {"velocity", "acceleration", "jerk", NULL};
static const char* const k_profile_names[TS_WP_PROFILE_COUNT] = {"quintic", "trapezoidal", "scurve",
                                                                 "spline"};

#define TS_WP_MAX_SAMPLES 10000000.0  // 1e7 samples: 1.5 GB for 6 joints

const char* ts_wp_profile_name(ts_wp_profile p) {
  return (int)p >= 0 && p < TS_WP_PROFILE_COUNT ? k_profile_names[p] : "?";
}

static int timed(ts_wp_profile p) { return p == TS_WP_QUINTIC || p == TS_WP_SPLINE; }

//------------------------------------------------------------------------------------------------
// Loader
//------------------------------------------------------------------------------------------------

// the value of a required key, or NULL after a message at the mapping
static const ts_yn* need(ts_yld* L, const ts_yn* m, const char* key) {
  const ts_yn* v = ts_yd_map_get(m, key);
  if (!v) ts_yd_fail(L, m, "a waypoint spec needs '%s'", key);
  return v;
}

static int parse_joints(ts_yld* L, const ts_yn* root, ts_waypoints* w) {
  const ts_yn* n = need(L, root, "joints");
  if (!n) return -1;
  if (n->kind != TS_YN_SEQ || n->n < 1) {
    return ts_yd_fail(L, n, "joints must be a non-empty sequence of joint names");
  }
  if (n->n > TS_MAX_DOF) {
    return ts_yd_fail(L, n, "joints has %d names, at most %d are supported", n->n, TS_MAX_DOF);
  }
  w->ndof = n->n;
  w->joints_line = n->line, w->joints_col = n->col;
  for (int i = 0; i < n->n; i++) {
    char p[32], name[TS_NAME_MAX];
    const char* s = NULL;
    snprintf(p, sizeof p, "joints[%d]", i);
    if (ts_yd_text(L, n->kids[i], p, &s)) return -1;
    ts_yd_clip(name, sizeof name, s, n->kids[i]->len);
    if (n->kids[i]->len >= TS_NAME_MAX) {
      return ts_yd_fail(L, n->kids[i], "%s '%s...' is longer than %d bytes", p, name,
                        TS_NAME_MAX - 1);
    }
    for (int k = 0; k < i; k++) {
      if (strcmp(w->names[k], name) == 0) {
        return ts_yd_fail(L, n->kids[i], "joint '%s' is repeated (joints[%d] and joints[%d])", name,
                          k, i);
      }
    }
    memcpy(w->names[i], name, sizeof name);
  }
  return 0;
}

static int parse_limits(ts_yld* L, const ts_yn* root, ts_waypoints* w) {
  const ts_yn* lim = ts_yd_map_get(root, "limits");
  double* dst[3] = {w->vmax, w->amax, w->jmax};
  if (lim) {
    if (ts_yd_check_map(L, lim, "limits", "limits", k_limit_keys)) return -1;
    for (int k = 0; k < 3; k++) {
      const ts_yn* v = ts_yd_map_get(lim, k_limit_keys[k]);
      if (!v) continue;
      char p[64];
      snprintf(p, sizeof p, "limits.%s", k_limit_keys[k]);
      if (ts_yd_vec(L, v, p, w->ndof, dst[k], 0)) return -1;
      for (int j = 0; j < w->ndof; j++) {
        if (!(dst[k][j] > 0)) {
          return ts_yd_fail(L, v->kids[j], "%s[%d] (joint '%s') must be positive, got %g", p, j,
                            w->names[j], dst[k][j]);
        }
      }
    }
  }
  // which limits each profile needs
  int needs = w->profile == TS_WP_TRAPEZOIDAL ? 2 : w->profile == TS_WP_SCURVE ? 3 : 0;
  for (int k = 0; k < needs; k++) {
    if (isnan(dst[k][0])) {
      return ts_yd_fail(L, lim ? lim : root, "profile %s needs limits.%s",
                        ts_wp_profile_name(w->profile), k_limit_keys[k]);
    }
  }
  return 0;
}

// the tool pose of Cartesian waypoint i: xyz (m), rpy (rad, optional); its q row becomes NAN
static int parse_pose(ts_yld* L, const ts_yn* wp, const char* where, const ts_yn* xyz,
                      const ts_yn* rpy, ts_waypoints* w, int i) {
  (void)wp;
  char p[48];
  if (!w->xyz) {
    w->xyz = malloc((size_t)w->nw * 3 * sizeof *w->xyz);
    w->rpy = malloc((size_t)w->nw * 3 * sizeof *w->rpy);
    if (!w->xyz || !w->rpy) return ts_yd_nomem(L);
    for (size_t k = 0; k < (size_t)w->nw * 3; k++) w->xyz[k] = w->rpy[k] = NAN;
  }
  snprintf(p, sizeof p, "%s.xyz", where);
  if (ts_yd_vec(L, xyz, p, 3, &w->xyz[(size_t)i * 3], 0)) return -1;
  if (rpy) {
    snprintf(p, sizeof p, "%s.rpy", where);
    if (ts_yd_vec(L, rpy, p, 3, &w->rpy[(size_t)i * 3], 1)) return -1;
  }
  for (int j = 0; j < w->ndof; j++) w->q[(size_t)i * w->ndof + j] = NAN;
  w->ncart++;
  return 0;
}

static int parse_waypoints(ts_yld* L, const ts_yn* root, ts_waypoints* w) {
  const ts_yn* n = need(L, root, "waypoints");
  if (!n) return -1;
  if (n->kind != TS_YN_SEQ || n->n < 2) {
    return ts_yd_fail(L, n, "waypoints must be a sequence of at least 2 waypoints");
  }
  w->nw = n->n;
  size_t nq = (size_t)w->nw * (size_t)w->ndof;
  w->t = malloc((size_t)w->nw * sizeof *w->t);
  w->q = calloc(nq, sizeof *w->q);
  w->qd = calloc(nq, sizeof *w->qd);
  w->line = calloc((size_t)w->nw, sizeof *w->line);
  w->col = calloc((size_t)w->nw, sizeof *w->col);
  if (!w->t || !w->q || !w->qd || !w->line || !w->col) return ts_yd_nomem(L);
  for (int i = 0; i < w->nw; i++) {
    const ts_yn* wp = n->kids[i];
    char where[32], p[48];
    snprintf(where, sizeof where, "waypoints[%d]", i);
    if (ts_yd_check_map(L, wp, where, where, k_wp_keys)) return -1;
    w->line[i] = wp->line, w->col[i] = wp->col;
    const ts_yn* q = ts_yd_map_get(wp, "q");
    const ts_yn* xyz = ts_yd_map_get(wp, "xyz");
    const ts_yn* rpy = ts_yd_map_get(wp, "rpy");
    if (q && xyz) return ts_yd_fail(L, xyz, "%s gives both q and xyz: give one of them", where);
    if (rpy && !xyz) return ts_yd_fail(L, rpy, "%s.rpy needs xyz (the tool position)", where);
    if (!q && !xyz) {
      return ts_yd_fail(L, wp, "%s needs q (joint angles) or xyz (a tool pose)", where);
    }
    if (q) {
      snprintf(p, sizeof p, "%s.q", where);
      if (ts_yd_vec(L, q, p, w->ndof, &w->q[(size_t)i * w->ndof], 1)) return -1;
    } else if (parse_pose(L, wp, where, xyz, rpy, w, i)) {
      return -1;
    }
    const ts_yn* qd = ts_yd_map_get(wp, "qd");
    if (qd && xyz) {
      return ts_yd_fail(L, qd, "%s.qd: waypoint velocities need q, not a tool pose", where);
    }
    if (qd) {
      if (w->profile != TS_WP_QUINTIC) {
        return ts_yd_fail(L, qd, "%s.qd: waypoint velocities need profile quintic, not %s", where,
                          ts_wp_profile_name(w->profile));
      }
      if (w->dwell > 0) {
        return ts_yd_fail(L, qd, "%s.qd: waypoint velocities cannot be combined with dwell > 0",
                          where);
      }
      snprintf(p, sizeof p, "%s.qd", where);
      if (ts_yd_vec(L, qd, p, w->ndof, &w->qd[(size_t)i * w->ndof], 0)) return -1;
    }
    const ts_yn* tn = NULL;
    w->t[i] = NAN;
    int rc = ts_yd_opt_num(L, wp, where, "t", &w->t[i], &tn);
    if (rc < 0) return -1;
    if (!timed(w->profile)) {
      w->t[i] = NAN;  // ignored: the limits set the times
      continue;
    }
    if (rc == 0) {
      return ts_yd_fail(L, wp, "%s needs t (profile %s)", where, ts_wp_profile_name(w->profile));
    }
    if (i > 0 && !(w->t[i] > w->t[i - 1])) {
      return ts_yd_fail(L, tn, "%s.t = %g must be greater than the previous waypoint's t = %g",
                        where, w->t[i], w->t[i - 1]);
    }
  }
  return 0;
}

static int parse_spec(ts_yld* L, const ts_yn* root, ts_waypoints* w) {
  if (ts_yd_check_map(L, root, "a waypoint spec", "", k_top_keys)) return -1;
  if (parse_joints(L, root, w)) return -1;
  const ts_yn* n = need(L, root, "rate");
  if (!n || ts_yd_num(L, n, "rate", &w->rate)) return -1;
  if (!(w->rate > 0)) return ts_yd_fail(L, n, "rate must be positive, got %g", w->rate);
  n = need(L, root, "profile");
  const char* s = NULL;
  if (!n || ts_yd_text(L, n, "profile", &s)) return -1;
  int p = 0;
  while (p < TS_WP_PROFILE_COUNT && strcmp(s, k_profile_names[p]) != 0) p++;
  if (p == TS_WP_PROFILE_COUNT) {
    char name[64];
    ts_yd_clip(name, sizeof name, s, n->len);
    return ts_yd_fail(
        L, n, "unknown profile '%s' (expected quintic, trapezoidal, scurve or spline)", name);
  }
  w->profile = (ts_wp_profile)p;
  const ts_yn* dn = NULL;
  int rc = ts_yd_opt_num(L, root, "", "dwell", &w->dwell, &dn);
  if (rc < 0) return -1;
  if (rc == 1 && !(w->dwell >= 0)) {
    return ts_yd_fail(L, dn, "dwell must be >= 0 s, got %g", w->dwell);
  }
  if (parse_limits(L, root, w)) return -1;
  if (parse_waypoints(L, root, w)) return -1;
  const ts_yn* sn = ts_yd_map_get(root, "seed");
  if (sn) {
    if (ts_yd_vec(L, sn, "seed", w->ndof, w->seed, 1)) return -1;
    if (!w->xyz || isnan(w->xyz[0])) {
      return ts_yd_fail(L, sn, "seed is the IK start of waypoints[0], which gives q, not xyz");
    }
    w->has_seed = 1;
  }
  return 0;
}

ts_status ts_waypoints_load(ts_waypoints** out, const char* path, char* err, size_t err_sz) {
  *out = NULL;
  char* text = NULL;
  size_t len = 0;
  const char* fname = NULL;
  ts_status st = ts_yd_read_file(path, "waypoint spec", &text, &len, &fname, err, err_sz);
  if (st != TS_OK) return st;
  ts_waypoints* w = calloc(1, sizeof *w);
  size_t fl = strlen(fname) + 1;
  if (w) w->source = malloc(fl);
  if (!w || !w->source) {
    free(w);
    free(text);
    if (err && err_sz) snprintf(err, err_sz, "%s: error: out of memory", fname);
    return TS_ERR_NOMEM;
  }
  memcpy(w->source, fname, fl);
  w->dwell = 0.0;
  for (int j = 0; j < TS_MAX_DOF; j++) w->vmax[j] = w->amax[j] = w->jmax[j] = NAN;
  ts_yld L = {fname, "waypoint spec", err, err_sz, TS_OK, NULL, 0, 0};
  ts_ytree tree;
  memset(&tree, 0, sizeof tree);
  tree.L = &L;
  ts_yn* root = ts_yd_parse(&tree, text, len);
  if (root) parse_spec(&L, root, w);
  ts_yd_close(&tree);
  free(L.warn);
  free(text);
  if (!root || L.st != TS_OK) {
    ts_waypoints_destroy(w);
    return L.st != TS_OK ? L.st : TS_ERR_INPUT;
  }
  *out = w;
  return TS_OK;
}

void ts_waypoints_destroy(ts_waypoints* w) {
  if (!w) return;
  free(w->t);
  free(w->q);
  free(w->qd);
  free(w->xyz);
  free(w->rpy);
  free(w->line);
  free(w->col);
  free(w->source);
  free(w);
}

//------------------------------------------------------------------------------------------------
// Symmetric rest-to-rest profiles (trapezoidal: Tj = 0)
//------------------------------------------------------------------------------------------------

// one joint's move of one segment
typedef struct ts_wp_prof {
  double D;    // distance |q1 - q0|
  double sgn;  // direction, +-1
  double Tj;   // duration of each jerk phase (s), 0 for trapezoidal
  double Ta;   // duration of the acceleration (s), jerk phases included
  double Tp;   // duration of the unscaled profile (s)
  double vp;   // peak velocity
  double ap;   // peak acceleration
  double jk;   // jerk of the jerk phases
  double lam;  // time scale: the joint follows p(t / lam)
} ts_wp_prof;
typedef ts_wp_prof prof;

// minimum time of a trapezoidal move of D under v, a
static double trap_time(double D, double v, double a) {
  return D > v * v / a ? D / v + v / a : 2.0 * sqrt(D / a);
}

// the trapezoid of D lasting T >= trap_time(D, v, a) with acceleration a:
// D = vc (T - vc / a)  ->  vc = 2 D / (T + sqrt(T^2 - 4 D / a))
static prof trap_plan(double D, double a, double T) {
  prof p = {D, 1.0, 0.0, 0.0, T, 0.0, a, 0.0, 1.0};
  if (D <= 0) return p;
  double disc = T * T - 4.0 * D / a;
  p.vp = 2.0 * D / (T + sqrt(disc > 0 ? disc : 0.0));
  p.Ta = p.vp / a;
  return p;
}

// the time-optimal symmetric 7-phase move of D under v, a, j
static prof scurve_plan(double D, double v, double a, double j) {
  prof p = {D, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, j, 1.0};
  if (D <= 0) return p;
  // accelerate to v: the acceleration limit is reached when v >= a^2 / j
  double Tj, Ta, vp = v;
  if (v * j >= a * a) {
    Tj = a / j;
    Ta = Tj + v / a;
  } else {
    Tj = sqrt(v / j);
    Ta = 2.0 * Tj;
  }
  double T;
  if (D >= vp * Ta) {
    // v reached: cruise for D / v - Ta
    T = Ta + D / vp;
  } else if (D >= 2.0 * a * a * a / (j * j)) {
    // a reached, v not: vp (vp / a + a / j) = D
    Tj = a / j;
    vp = 0.5 * a * (sqrt(a * a / (j * j) + 4.0 * D / a) - a / j);
    Ta = Tj + vp / a;
    T = 2.0 * Ta;
  } else {
    // neither: D = 2 j Tj^3, four jerk phases
    Tj = cbrt(D / (2.0 * j));
    vp = j * Tj * Tj;
    Ta = 2.0 * Tj;
    T = 4.0 * Tj;
  }
  p.Tj = Tj;
  p.Ta = Ta;
  p.Tp = T;
  p.vp = vp;
  p.ap = j * Tj;
  return p;
}

// the acceleration half from rest, then the cruise: position s, velocity v, acceleration a at tau
static void prof_half(const prof* p, double tau, double* s, double* v, double* a) {
  double Tj = p->Tj, Ta = p->Ta, j = p->jk, ap = p->ap, vp = p->vp;
  if (tau < Tj) {
    // jerk +j from rest
    *a = j * tau;
    *v = 0.5 * j * tau * tau;
    *s = j * tau * tau * tau / 6.0;
  } else if (tau < Ta - Tj) {
    // constant acceleration ap
    double d = tau - Tj, v1 = 0.5 * j * Tj * Tj, s1 = j * Tj * Tj * Tj / 6.0;
    *a = ap;
    *v = v1 + ap * d;
    *s = s1 + v1 * d + 0.5 * ap * d * d;
  } else if (tau < Ta) {
    // jerk -j, u before the end of the acceleration at vp, s = vp Ta / 2
    double u = Ta - tau;
    *a = j * u;
    *v = vp - 0.5 * j * u * u;
    *s = 0.5 * vp * Ta - vp * u + j * u * u * u / 6.0;
  } else {
    *a = 0.0;
    *v = vp;
    *s = 0.5 * vp * Ta + vp * (tau - Ta);
  }
}

// a joint's move at time t of its segment; the second half mirrors the first about Tp / 2
static void prof_eval(const prof* p, double q0, double q1, double t, double* q, double* qd,
                      double* qdd) {
  if (p->D <= 0) {
    *q = q0, *qd = 0.0, *qdd = 0.0;
    return;
  }
  double tau = t / p->lam, s, v, a;
  tau = tau < 0 ? 0 : tau > p->Tp ? p->Tp : tau;
  if (tau <= 0.5 * p->Tp) {
    prof_half(p, tau, &s, &v, &a);
    *q = q0 + p->sgn * s;
  } else {
    // s(tau) = D - s_half(Tp - tau)
    prof_half(p, p->Tp - tau, &s, &v, &a);
    *q = q1 - p->sgn * s;
    a = -a;
  }
  *qd = p->sgn * v / p->lam;
  *qdd = p->sgn * a / (p->lam * p->lam);
}

// plan segment i of a trapezoidal or scurve spec into pr (ndof); returns its duration
static double plan_segment(const ts_waypoints* w, int i, prof* pr) {
  int n = w->ndof;
  const double *q0 = &w->q[(size_t)i * n], *q1 = q0 + n;
  double T = 0.0;
  for (int j = 0; j < n; j++) {
    double D = fabs(q1[j] - q0[j]);
    if (w->profile == TS_WP_SCURVE) {
      pr[j] = scurve_plan(D, w->vmax[j], w->amax[j], w->jmax[j]);
    } else {
      pr[j] = trap_plan(D, w->amax[j], trap_time(D, w->vmax[j], w->amax[j]));
    }
    pr[j].sgn = q1[j] >= q0[j] ? 1.0 : -1.0;
    if (pr[j].Tp > T) T = pr[j].Tp;
  }
  // stretch every joint to the slowest: trapezoids cruise slower, S-curves are time-scaled
  for (int j = 0; j < n; j++) {
    if (pr[j].D <= 0) continue;
    if (w->profile == TS_WP_SCURVE) {
      pr[j].lam = T / pr[j].Tp;
    } else {
      double sgn = pr[j].sgn;
      pr[j] = trap_plan(pr[j].D, w->amax[j], T);
      pr[j].sgn = sgn;
    }
  }
  return T;
}

double ts_waypoints_segment_time(const ts_waypoints* w, int i) {
  if (timed(w->profile)) return w->t[i + 1] - w->t[i];
  prof pr[TS_MAX_DOF];
  return plan_segment(w, i, pr);
}

//------------------------------------------------------------------------------------------------
// Quintic and spline segments
//------------------------------------------------------------------------------------------------

// quintic Hermite with zero end accelerations over T, at tau = t / T
static void quintic_eval(double T, double q0, double q1, double v0, double v1, double t, double* q,
                         double* qd, double* qdd) {
  double tau = t / T, D = q1 - q0;
  tau = tau < 0 ? 0 : tau > 1 ? 1 : tau;
  double t2 = tau * tau, t3 = t2 * tau;
  // s = tau^3 (10 + tau (-15 + 6 tau)) and its derivatives in tau
  double s = t3 * (10 + tau * (-15 + 6 * tau));
  double s1 = t2 * (30 + tau * (-60 + 30 * tau));
  double s2 = tau * (60 + tau * (-180 + 120 * tau));
  *q = q0 + D * s;
  *qd = D * s1 / T;
  *qdd = D * s2 / (T * T);
  if (v0 != 0.0 || v1 != 0.0) {
    // h2 = tau - 6 tau^3 + 8 tau^4 - 3 tau^5, h3 = -4 tau^3 + 7 tau^4 - 3 tau^5
    double h2 = tau + t3 * (-6 + tau * (8 - 3 * tau));
    double h2d = 1 + t2 * (-18 + tau * (32 - 15 * tau));
    double h2dd = tau * (-36 + tau * (96 - 60 * tau));
    double h3 = t3 * (-4 + tau * (7 - 3 * tau));
    double h3d = t2 * (-12 + tau * (28 - 15 * tau));
    double h3dd = tau * (-24 + tau * (84 - 60 * tau));
    *q += T * (v0 * h2 + v1 * h3);
    *qd += v0 * h2d + v1 * h3d;
    *qdd += (v0 * h2dd + v1 * h3dd) / T;
  }
}

// second derivatives M (stride ndof) of the clamped (qd = 0 at both ends) cubic spline through
// (t[k], y[k * stride]), k < n; work holds 2 n doubles. Moment equations:
// 2 h0 M0 + h0 M1 = 6 (y1 - y0) / h0,
// h_(k-1) M_(k-1) + 2 (h_(k-1) + h_k) M_k + h_k M_(k+1) = 6 (d_k - d_(k-1)), d_k = (y_(k+1) -
// y_k)/h_k, h_(n-2) M_(n-2) + 2 h_(n-2) M_(n-1) = -6 d_(n-2); solved by the Thomas algorithm.
static void spline_clamped(double* M, const double* t, const double* y, int n, int stride,
                           double* work) {
  double *c = work, *r = work + n;
  for (int k = 0; k < n; k++) {
    double hl = k > 0 ? t[k] - t[k - 1] : 0.0, hr = k < n - 1 ? t[k + 1] - t[k] : 0.0;
    double dl = k > 0 ? (y[k * stride] - y[(k - 1) * stride]) / hl : 0.0;
    double dr = k < n - 1 ? (y[(k + 1) * stride] - y[k * stride]) / hr : 0.0;
    double diag = 2.0 * (hl + hr), rhs = 6.0 * (dr - dl);
    // forward elimination: row k is hl M_(k-1) + diag M_k + hr M_(k+1) = rhs
    if (k > 0) {
      diag -= hl * c[k - 1];
      rhs -= hl * r[k - 1];
    }
    c[k] = hr / diag;
    r[k] = rhs / diag;
  }
  M[(n - 1) * stride] = r[n - 1];
  for (int k = n - 2; k >= 0; k--) M[k * stride] = r[k] - c[k] * M[(k + 1) * stride];
}

// the cubic with end moments M0, M1 over h at b = t from its start (a = h - b)
static void cubic_eval(double h, double y0, double y1, double M0, double M1, double b, double* q,
                       double* qd, double* qdd) {
  b = b < 0 ? 0 : b > h ? h : b;
  double a = h - b;
  double c0 = y0 / h - M0 * h / 6.0, c1 = y1 / h - M1 * h / 6.0;
  *q = (M0 * a * a * a + M1 * b * b * b) / (6.0 * h) + c0 * a + c1 * b;
  *qd = (M1 * b * b - M0 * a * a) / (2.0 * h) - c0 + c1;
  *qdd = (M0 * a + M1 * b) / h;
}

//------------------------------------------------------------------------------------------------
// Sampling
//------------------------------------------------------------------------------------------------

static ts_status gen_fail(const ts_waypoints* w, ts_status st, char* err, size_t err_sz,
                          const char* fmt, ...) __attribute__((format(printf, 5, 6)));
static ts_status gen_fail(const ts_waypoints* w, ts_status st, char* err, size_t err_sz,
                          const char* fmt, ...) {
  char msg[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  if (err && err_sz) snprintf(err, err_sz, "%s: error: %s", w->source ? w->source : "?", msg);
  return st;
}

void ts_wp_scratch_free(ts_wp_scratch* s) {
  free(s->S), free(s->T), free(s->pr), free(s->M), free(s->work);
  memset(s, 0, sizeof *s);
}

ts_status ts_wp_scratch_init(ts_wp_scratch* s, const ts_waypoints* w) {
  memset(s, 0, sizeof *s);
  int n = w->ndof, nseg = w->nw - 1;
  size_t nq = (size_t)w->nw * (size_t)n;
  s->S = malloc((size_t)nseg * sizeof *s->S);
  s->T = malloc((size_t)nseg * sizeof *s->T);
  if (!timed(w->profile)) s->pr = malloc((size_t)nseg * (size_t)n * sizeof *s->pr);
  if (w->profile == TS_WP_SPLINE) {
    s->M = malloc((nq + 2 * (size_t)nseg * n) * sizeof *s->M);
    s->work = malloc(2 * (size_t)w->nw * sizeof *s->work);
  }
  if (!s->S || !s->T || (!timed(w->profile) && !s->pr) ||
      (w->profile == TS_WP_SPLINE && (!s->M || !s->work))) {
    ts_wp_scratch_free(s);
    return TS_ERR_NOMEM;
  }
  return TS_OK;
}

ts_status ts_waypoints_generate(const ts_waypoints* w, ts_traj** out, char* err, size_t err_sz) {
  *out = NULL;
  if (w->ncart > 0) {
    int i = 0;
    while (i < w->nw && !isnan(w->q[(size_t)i * w->ndof])) i++;
    if (err && err_sz) {
      snprintf(err, err_sz,
               "%s:%d:%d: error: waypoints[%d] gives a tool pose (xyz): solving it needs a robot "
               "model (traj --model MODEL)",
               w->source ? w->source : "?", i < w->nw ? w->line[i] : 1, i < w->nw ? w->col[i] : 1,
               i);
    }
    return TS_ERR_INPUT;
  }
  ts_wp_scratch sc;
  if (ts_wp_scratch_init(&sc, w) != TS_OK) {
    return gen_fail(w, TS_ERR_NOMEM, err, err_sz, "out of memory");
  }
  ts_status st = ts_wp_sample(w, &sc, out, err, err_sz);
  ts_wp_scratch_free(&sc);
  return st;
}

ts_status ts_wp_sample(const ts_waypoints* w, ts_wp_scratch* sc, ts_traj** io, char* err,
                       size_t err_sz) {
  int n = w->ndof, nseg = w->nw - 1;
  size_t nq = (size_t)w->nw * (size_t)n;
  double* S = sc->S;        // segment start times (s) (nseg)
  double* T = sc->T;        // segment motion times (s) (nseg)
  prof* pr = sc->pr;        // trapezoidal/scurve plans (nseg x ndof)
  double* M = sc->M;        // spline moments (nw x ndof), then per segment ends (2 nseg x ndof)
  double* work = sc->work;  // (2 nw)
  ts_traj* tr = NULL;
  ts_status st = TS_OK;
  if (timed(w->profile)) {
    for (int i = 0; i < nseg; i++) T[i] = w->t[i + 1] - w->t[i];
  } else {
    for (int i = 0; i < nseg; i++) T[i] = plan_segment(w, i, &pr[(size_t)i * n]);
  }
  if (w->profile == TS_WP_SPLINE) {
    // moments at the start and end of each segment: Ms[(2 i) n + j], Ms[(2 i + 1) n + j]
    double* Ms = M + nq;
    // one spline through all waypoints, or one clamped cubic per segment between dwells
    int run = w->dwell > 0 ? 2 : w->nw;
    for (int k0 = 0; k0 + 1 < w->nw; k0 += run - 1) {
      for (int j = 0; j < n; j++) {
        spline_clamped(&M[(size_t)k0 * n + j], &w->t[k0], &w->q[(size_t)k0 * n + j], run, n, work);
      }
      for (int i = k0; i < k0 + run - 1; i++) {
        memcpy(&Ms[(size_t)(2 * i) * n], &M[(size_t)i * n], (size_t)n * sizeof *M);
        memcpy(&Ms[(size_t)(2 * i + 1) * n], &M[(size_t)(i + 1) * n], (size_t)n * sizeof *M);
      }
    }
  }
  // waypoint i + 1 is reached at S_i + T_i, left at S_(i+1) = S_i + T_i + dwell
  double t0 = timed(w->profile) ? w->t[0] : 0.0;
  for (int i = 0; i < nseg; i++) {
    S[i] = timed(w->profile) ? w->t[i] + i * w->dwell : (i ? S[i - 1] + T[i - 1] + w->dwell : 0.0);
  }
  double tend = S[nseg - 1] + T[nseg - 1] + w->dwell;
  double dur = tend - t0;
  if (!(dur > 0)) {
    st = gen_fail(w, TS_ERR_INPUT, err, err_sz, "the waypoints give no motion (duration 0 s)");
    goto done;
  }
  if (!(dur * w->rate < TS_WP_MAX_SAMPLES)) {
    st = gen_fail(w, TS_ERR_INPUT, err, err_sz,
                  "more than 1e7 samples (%.3g s at %g samples/s): lower the rate", dur, w->rate);
    goto done;
  }
  // timed profiles must keep the limits the spec gives: check each segment densely (201
  // points of its analytic profile) and name the first that cannot meet its time
  if (timed(w->profile)) {
    for (int seg = 0; seg < nseg; seg++) {
      for (int j = 0; j < n; j++) {
        double vl = w->vmax[j], al = w->amax[j];
        if (isnan(vl) && isnan(al)) continue;
        const double* a0 = &w->q[(size_t)seg * n];
        double vpk = 0, apk = 0;  // the segment's peaks over 201 points of the profile
        for (int k = 0; k <= 200; k++) {
          double loc = T[seg] * k / 200.0, qv, qdv, qddv;
          if (w->profile == TS_WP_QUINTIC) {
            quintic_eval(T[seg], a0[j], a0[n + j], w->qd[(size_t)seg * n + j],
                         w->qd[(size_t)(seg + 1) * n + j], loc, &qv, &qdv, &qddv);
          } else {
            cubic_eval(T[seg], a0[j], a0[n + j], M[nq + (size_t)(2 * seg) * n + j],
                       M[nq + (size_t)(2 * seg + 1) * n + j], loc, &qv, &qdv, &qddv);
          }
          vpk = fmax(vpk, fabs(qdv)), apk = fmax(apk, fabs(qddv));
        }
        int over_v = !isnan(vl) && vpk > vl * (1 + 1e-9);
        int over_a = !isnan(al) && apk > al * (1 + 1e-9);
        if (over_v || over_a) {
          char msg[384];
          snprintf(msg, sizeof msg,
                   "segment %d (waypoints %d to %d, %g s) cannot meet its time within the "
                   "limits: joint '%s' needs |%s| = %.4g, its limit is %.4g; give it more time",
                   seg + 1, seg + 1, seg + 2, T[seg], w->names[j], over_v ? "qd" : "qdd",
                   over_v ? vpk : apk, over_v ? vl : al);
          st = gen_fail(w, TS_ERR_INPUT, err, err_sz, "%s", msg);
          goto done;
        }
      }
    }
  }
  // grid t0 + k / rate, k <= K, and the exact end
  size_t K = (size_t)floor(dur * w->rate);
  while (K > 0 && t0 + (double)K / w->rate > tend) K--;
  int snap = tend - (t0 + (double)K / w->rate) < 1e-6 / w->rate;
  size_t ns = K + (snap ? 1 : 2);
  if (snap && K == 0) ns = 2;
  // fill the caller's trajectory when it has the size, else a new one
  ts_traj* into = *io && (*io)->ndof == n && (*io)->ns == ns ? *io : NULL;
  tr = into ? into : ts_traj_create(n, ns);
  if (!tr) goto nomem;
  int i = 0;
  for (size_t k = 0; k < ns; k++) {
    double t = k + 1 == ns ? tend : t0 + (double)k / w->rate;
    // the segment whose span [S_i, S_(i+1)) holds t, the last one up to the end
    while (i < nseg - 1 && t >= S[i + 1]) i++;
    double loc = t - S[i];
    const double *q0 = &w->q[(size_t)i * n], *q1 = q0 + n;
    double *q = &tr->q[k * n], *qd = &tr->qd[k * n], *qdd = &tr->qdd[k * n];
    tr->t[k] = t;
    for (int j = 0; j < n; j++) {
      if (loc > T[i]) {
        // dwelling at waypoint i + 1
        q[j] = q1[j], qd[j] = 0.0, qdd[j] = 0.0;
      } else if (w->profile == TS_WP_QUINTIC) {
        quintic_eval(T[i], q0[j], q1[j], w->qd[(size_t)i * n + j], w->qd[(size_t)(i + 1) * n + j],
                     loc, &q[j], &qd[j], &qdd[j]);
      } else if (w->profile == TS_WP_SPLINE) {
        cubic_eval(T[i], q0[j], q1[j], M[nq + (size_t)(2 * i) * n + j],
                   M[nq + (size_t)(2 * i + 1) * n + j], loc, &q[j], &qd[j], &qdd[j]);
      } else {
        prof_eval(&pr[(size_t)i * n + j], q0[j], q1[j], loc, &q[j], &qd[j], &qdd[j]);
      }
      // waypoints near the largest double overflow the profile: refuse, never write inf
      if (!isfinite(q[j]) || !isfinite(qd[j]) || !isfinite(qdd[j])) {
        st = gen_fail(w, TS_ERR_INPUT, err, err_sz,
                      "joint '%s' at t = %g s: the profile is not a finite number (waypoints or "
                      "limits out of range)",
                      w->names[j], t);
        goto done;
      }
    }
  }
  if (!into) {
    ts_traj_destroy(*io);
    *io = tr;
  }
  return TS_OK;
nomem:
  st = gen_fail(w, TS_ERR_NOMEM, err, err_sz, "out of memory");
done:
  if (tr != *io) ts_traj_destroy(tr);
  return st;
}
