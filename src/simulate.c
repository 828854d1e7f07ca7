// torquesize: simulation of a torque profile (see simulate.h).
#include "torquesize/simulate.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "csv_util.h"
#include "torquesize/trajectory.h"

//------------------------------------------------------------------------------------------------
// Profiles
//------------------------------------------------------------------------------------------------

ts_torque_profile* ts_torque_profile_create(int ndof, size_t ns) {
  if (ndof < 1 || ndof > TS_MAX_DOF || ns < 1 || ns > ((size_t)-1) / (8 * (size_t)TS_MAX_DOF)) {
    return NULL;
  }
  ts_torque_profile* p = calloc(1, sizeof *p);
  if (!p) return NULL;
  p->ndof = ndof;
  p->ns = ns;
  p->t = calloc(ns, sizeof *p->t);
  p->tau = calloc(ns * (size_t)ndof, sizeof *p->tau);
  p->q0 = calloc((size_t)ndof, sizeof *p->q0);
  p->qd0 = calloc((size_t)ndof, sizeof *p->qd0);
  if (!p->t || !p->tau || !p->q0 || !p->qd0) {
    ts_torque_profile_destroy(p);
    return NULL;
  }
  return p;
}

void ts_torque_profile_destroy(ts_torque_profile* p) {
  if (!p) return;
  free(p->t);
  free(p->tau);
  free(p->q0);
  free(p->qd0);
  free(p->rest);
  free(p->wrench);
  free(p);
}

//------------------------------------------------------------------------------------------------
// Reading a profile
//------------------------------------------------------------------------------------------------

enum { COL_IGNORED, COL_T, COL_TAU, COL_Q, COL_QD, COL_W };

static const char* const k_wrench[6] = {"fx", "fy", "fz", "mx", "my", "mz"};

// the other column prefixes `torque` writes, which a profile may carry
static const char* const k_ignored[] = {
    "qdd",    "inertial", "coriolis", "gravity", "rotor", "friction", "spring", "external", "motor",
    "flange", "current",  "voltage",  "fx",      "fy",    "fz",       "mx",     "my",       "mz"};

static int joint_index(const ts_model* m, const char* s) {
  for (int j = 0; j < m->n; j++) {
    if (strcmp(m->joints[j].name, s) == 0) return j;
  }
  return -1;
}

// the joint names "a, b, c" for a message
static void joint_list(const ts_model* m, char* out, size_t sz) {
  size_t len = 0;
  out[0] = '\0';
  for (int j = 0; j < m->n && len + 4 < sz; j++) {
    int w = snprintf(out + len, sz - len, "%s%s", j ? ", " : "", m->joints[j].name);
    if (w < 0 || (size_t)w >= sz - len) break;
    len += (size_t)w;
  }
}

typedef struct prof_header {
  int ncol;
  int* kind;   // COL_* per column
  int* joint;  // joint per column, -1 for t and ignored ones
} prof_header;

static ts_status parse_header(ts_csv* P, const ts_model* m, prof_header* H, int* has_q, int* has_qd,
                              int* has_w) {
  int n = m->n;
  int seen_t = 0, seen[3][TS_MAX_DOF], seen_w[6] = {0};
  memset(seen, 0, sizeof seen);
  char shown[TS_SHOW_MAX + 4], names[512];
  for (int c = 0; c < P->nf; c++) {
    const ts_csv_field* f = &P->f[c];
    ts_csv_show(shown, f->s, f->len);
    H->joint[c] = -1;
    H->kind[c] = COL_IGNORED;
    if (strcmp(f->s, "t") == 0) {
      if (seen_t) {
        ts_csv_fail(P, P->line, f->col, "duplicate column 't'");
        return TS_ERR_INPUT;
      }
      seen_t = 1;
      H->kind[c] = COL_T;
      continue;
    }
    int wk = -1;
    for (int k = 0; k < 6; k++) {
      if (strcmp(f->s, k_wrench[k]) == 0) wk = k;
    }
    if (wk >= 0) {
      if (seen_w[wk]) {
        ts_csv_fail(P, P->line, f->col, "duplicate column '%s'", shown);
        return TS_ERR_INPUT;
      }
      seen_w[wk] = 1;
      H->kind[c] = COL_W;
      H->joint[c] = wk;
      continue;
    }
    const char* dot = strchr(f->s, '.');
    if (!dot) {
      ts_csv_fail(P, P->line, f->col,
                  "unknown column '%s' (expected t, tau.<joint>, optionally q.<joint> and "
                  "qd.<joint>, or another column that `torque` writes)",
                  shown);
      return TS_ERR_INPUT;
    }
    size_t plen = (size_t)(dot - f->s);
    int kind = -1;
    if (plen == 3 && strncmp(f->s, "tau", 3) == 0) kind = COL_TAU;
    if (plen == 1 && f->s[0] == 'q') kind = COL_Q;
    if (plen == 2 && strncmp(f->s, "qd", 2) == 0) kind = COL_QD;
    if (kind < 0) {
      for (size_t k = 0; k < sizeof k_ignored / sizeof *k_ignored; k++) {
        if (strlen(k_ignored[k]) == plen && strncmp(f->s, k_ignored[k], plen) == 0) {
          kind = COL_IGNORED;
        }
      }
    }
    if (kind < 0) {
      ts_csv_fail(P, P->line, f->col,
                  "unknown column '%s' (expected t, tau.<joint>, optionally q.<joint> and "
                  "qd.<joint>, or another column that `torque` writes)",
                  shown);
      return TS_ERR_INPUT;
    }
    int j = joint_index(m, dot + 1);
    if (j < 0) {
      joint_list(m, names, sizeof names);
      ts_csv_fail(P, P->line, f->col, "column '%s' names no joint of the model (joints: %s)", shown,
                  names);
      return TS_ERR_INPUT;
    }
    if (kind == COL_IGNORED) continue;
    if (seen[kind - COL_TAU][j]) {
      ts_csv_fail(P, P->line, f->col, "duplicate column '%s'", shown);
      return TS_ERR_INPUT;
    }
    seen[kind - COL_TAU][j] = 1;
    H->kind[c] = kind;
    H->joint[c] = j;
  }
  if (!seen_t) {
    ts_csv_fail(P, P->line, 0, "missing column 't' (time)");
    return TS_ERR_INPUT;
  }
  int any_w = 0;
  for (int k = 0; k < 6; k++) any_w |= seen_w[k];
  for (int k = 0; k < 6 && any_w; k++) {
    if (!seen_w[k]) {
      ts_csv_fail(P, P->line, 0,
                  "missing column '%s' (the external wrench is given by all of fx, fy, fz, mx, "
                  "my, mz or by none)",
                  k_wrench[k]);
      return TS_ERR_INPUT;
    }
  }
  *has_w = any_w;
  static const char* const what[3] = {"tau", "q", "qd"};
  for (int k = 0; k < 3; k++) {
    int any = 0;
    for (int j = 0; j < n; j++) any |= seen[k][j];
    for (int j = 0; j < n; j++) {
      if (!seen[k][j] && (k == 0 || any)) {
        ts_csv_fail(P, P->line, 0, "missing column '%s.%s'%s", what[k], m->joints[j].name,
                    k == 0 ? " (the torque of every joint)"
                           : " (initial-state columns are given for every joint or for none)");
        return TS_ERR_INPUT;
      }
    }
    if (k == 1) *has_q = any;
    if (k == 2) *has_qd = any;
  }
  return TS_OK;
}

static ts_status get_number(ts_csv* P, const ts_csv_field* f, double* v) {
  char shown[TS_SHOW_MAX + 4];
  ts_csv_show(shown, f->s, f->len);
  if (f->len == 0) {
    ts_csv_fail(P, P->line, f->col, "empty field (a number is required)");
    return TS_ERR_INPUT;
  }
  if (ts_csv_is_special(f->s)) {
    ts_csv_fail(P, P->line, f->col, "'%s' is not a finite number", shown);
    return TS_ERR_INPUT;
  }
  if (!ts_csv_is_decimal(f->s)) {
    ts_csv_fail(P, P->line, f->col, "'%s' is not a number", shown);
    return TS_ERR_INPUT;
  }
  *v = strtod(f->s, NULL);
  if (!isfinite(*v)) {
    ts_csv_fail(P, P->line, f->col, "'%s' is out of range", shown);
    return TS_ERR_INPUT;
  }
  return TS_OK;
}

// rows grow into these buffers
typedef struct prof_rows {
  size_t ns, cap;
  double *t, *tau, *w;
  unsigned char* rest;
} prof_rows;

static ts_status parse_text(ts_csv* P, const ts_model* m, char* text, size_t len,
                            ts_torque_profile** out) {
  int n = m->n;
  prof_header H = {0, NULL, NULL};
  prof_rows R = {0, 0, NULL, NULL, NULL, NULL};
  int has_header = 0, has_q = 0, has_qd = 0, has_w = 0;
  double q0[TS_MAX_DOF] = {0}, qd0[TS_MAX_DOF] = {0};
  long header_line = 0;
  ts_status st = TS_OK;
  size_t pos = 0, ln = 0;
  char* s = NULL;
  int got;
  while (st == TS_OK && (got = ts_csv_next_line(P, text, len, &pos, &s, &ln)) != 0) {
    if (got < 0) {
      st = TS_ERR_INPUT;
      break;
    }
    if (ts_csv_skip_line(s)) continue;
    st = ts_csv_split(P, s, ln);
    if (st != TS_OK) break;
    if (!has_header) {
      H.ncol = P->nf;
      H.kind = malloc((size_t)H.ncol * sizeof *H.kind);
      H.joint = malloc((size_t)H.ncol * sizeof *H.joint);
      if (!H.kind || !H.joint) {
        ts_csv_fail(P, P->line, 0, "out of memory");
        st = TS_ERR_NOMEM;
        break;
      }
      st = parse_header(P, m, &H, &has_q, &has_qd, &has_w);
      has_header = 1;
      header_line = P->line;
      continue;
    }
    if (P->nf != H.ncol) {
      ts_csv_fail(P, P->line, 0, "%d fields, but the header has %d", P->nf, H.ncol);
      st = TS_ERR_INPUT;
      break;
    }
    if (R.ns == R.cap) {
      size_t nc = R.cap ? 2 * R.cap : 1024;
      double* nt = realloc(R.t, nc * sizeof *nt);
      if (nt) R.t = nt;
      double* nu = nt ? realloc(R.tau, nc * (size_t)n * sizeof *nu) : NULL;
      if (nu) R.tau = nu;
      unsigned char* nr = nu ? realloc(R.rest, nc * (size_t)n) : NULL;
      if (nr) R.rest = nr;
      double* nw = nr ? realloc(R.w, nc * 6 * sizeof *nw) : NULL;
      if (nw) R.w = nw;
      if (!nt || !nu || !nr || !nw) {
        ts_csv_fail(P, P->line, 0, "out of memory");
        st = TS_ERR_NOMEM;
        break;
      }
      R.cap = nc;
    }
    for (int c = 0; c < H.ncol && st == TS_OK; c++) {
      if (H.kind[c] == COL_IGNORED) continue;
      double v = 0;
      st = get_number(P, &P->f[c], &v);
      if (st != TS_OK) break;
      int j = H.joint[c];
      switch (H.kind[c]) {
        case COL_T:
          if (R.ns > 0 && !(v > R.t[R.ns - 1])) {
            ts_csv_fail(P, P->line, P->f[c].col,
                        "time %.17g does not increase (the previous row has %.17g)", v,
                        R.t[R.ns - 1]);
            st = TS_ERR_INPUT;
          }
          R.t[R.ns] = v;
          break;
        case COL_TAU: R.tau[R.ns * (size_t)n + (size_t)j] = v; break;
        case COL_Q:
          if (R.ns == 0) q0[j] = v;
          break;
        case COL_QD:
          if (R.ns == 0) qd0[j] = v;
          R.rest[R.ns * (size_t)n + (size_t)j] = v == 0;
          break;
        case COL_W: R.w[R.ns * 6 + (size_t)j] = v; break;
        default: break;
      }
    }
    if (st == TS_OK) R.ns++;
  }
  if (st == TS_OK && !has_header) {
    ts_csv_fail(P, P->line > 0 ? P->line : 1, 0,
                "no header line (expected a line such as 't,tau.%s,...')", m->joints[0].name);
    st = TS_ERR_INPUT;
  }
  if (st == TS_OK && R.ns < 2) {
    ts_csv_fail(P, header_line, 0, "a torque profile needs at least 2 rows, it has %zu", R.ns);
    st = TS_ERR_INPUT;
  }
  if (st == TS_OK) {
    ts_torque_profile* p = ts_torque_profile_create(n, R.ns);
    if (!p) {
      ts_csv_fail(P, 0, 0, "out of memory");
      st = TS_ERR_NOMEM;
    } else {
      memcpy(p->t, R.t, R.ns * sizeof *p->t);
      memcpy(p->tau, R.tau, R.ns * (size_t)n * sizeof *p->tau);
      memcpy(p->q0, q0, (size_t)n * sizeof *q0);
      memcpy(p->qd0, qd0, (size_t)n * sizeof *qd0);
      p->has_q0 = has_q;
      p->has_qd0 = has_qd;
      if (has_qd) {
        p->rest = R.rest;
        R.rest = NULL;
      }
      if (has_w) {
        p->wrench = R.w;
        R.w = NULL;
      }
      *out = p;
    }
  }
  free(R.t);
  free(R.tau);
  free(R.rest);
  free(R.w);
  free(H.kind);
  free(H.joint);
  return st;
}

ts_status ts_torque_profile_load(ts_torque_profile** out, const char* path, const ts_model* m,
                                 char* err, size_t err_sz) {
  if (err && err_sz) err[0] = '\0';
  if (!out || !path || !m) return TS_ERR_USAGE;
  *out = NULL;
  ts_csv P;
  memset(&P, 0, sizeof P);
  P.err = err;
  P.err_sz = err_sz;
  int is_stdin = strcmp(path, "-") == 0;
  P.fname = is_stdin ? "<stdin>" : path;
  FILE* f = is_stdin ? stdin : fopen(path, "rb");
  if (!f) {
    int e = errno;
    ts_csv_fail(&P, 0, 0, "cannot open the torque profile: %s", strerror(e));
    return TS_ERR_IO;
  }
  size_t len = 0;
  ts_status st = TS_OK;
  char* text = ts_csv_read_all(f, &len, &P, &st);
  if (!is_stdin) fclose(f);
  if (!text) return st;
  st = parse_text(&P, m, text, len, out);
  free(text);
  free(P.f);
  return st;
}

//------------------------------------------------------------------------------------------------
// Actuator limits
//------------------------------------------------------------------------------------------------

double ts_sim_torque_limit(const ts_model* m, int j, double qd, double tau) {
  const ts_joint* jt = &m->joints[j];
  double lim = isnan(jt->act.peak) ? INFINITY : jt->act.peak;
  const ts_motor* mo = &jt->train.motor;
  if (!mo->given) return lim;
  double N = jt->act.gear_ratio, eta = jt->act.efficiency;
  int drives = tau * qd >= 0;
  double T = isnan(mo->peak_torque) ? INFINITY : mo->peak_torque;
  double kt = mo->torque_constant;
  const ts_drive* dr = &jt->train.drive;
  if (!isnan(kt) && dr->given && !isnan(dr->peak_current)) T = fmin(T, kt * dr->peak_current);
  double V = dr->given && !isnan(dr->bus_voltage) ? dr->bus_voltage : m->bus.voltage;
  double ke = mo->back_emf_constant, R = mo->resistance;
  if (!isnan(kt) && !isnan(ke) && !isnan(R) && R > 0 && !isnan(V)) {
    double wm = fabs(N * qd);
    double line = kt * (drives ? V - ke * wm : V + ke * wm) / R;
    T = fmin(T, fmax(line, 0.0));
  }
  if (isinf(T)) return lim;
  return fmin(lim, drives ? N * eta * T : N * T / eta);
}

//------------------------------------------------------------------------------------------------
// Running
//------------------------------------------------------------------------------------------------

typedef struct sim_input {
  const ts_model* m;
  const ts_torque_profile* p;
  const double* coef;  // per interval and joint the cubic c0 + c1 s + c2 s^2 + c3 s^3 (ns x n x 4)
  size_t k;            // the interval last used
  int saturate;
  const ts_sim_options* o;  // the reference motion and gains
  ts_dyn_ws* dyn;           // for the Jacobian of a profile's wrench
} sim_input;

// the reference motion at s in [0, 1] of interval k (length h): the quintic Hermite curve through
// the two samples' q, qd, qdd
static void reference(const ts_sim_options* o, int n, size_t k, double s, double h, int j,
                      double* q, double* qd) {
  const double *q0 = o->ref_q + k * n, *v0 = o->ref_qd + k * n, *a0 = o->ref_qdd + k * n;
  const double *q1 = q0 + n, *v1 = v0 + n, *a1 = a0 + n;
  double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  // the quintic Hermite basis and its derivatives (per unit s)
  double H0 = 1 - 10 * s3 + 15 * s4 - 6 * s5, H1 = s - 6 * s3 + 8 * s4 - 3 * s5;
  double H2 = 0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5, H5 = 10 * s3 - 15 * s4 + 6 * s5;
  double H4 = -4 * s3 + 7 * s4 - 3 * s5, H3 = 0.5 * s3 - s4 + 0.5 * s5;
  double D0 = -30 * s2 + 60 * s3 - 30 * s4, D1 = 1 - 18 * s2 + 32 * s3 - 15 * s4;
  double D2 = s - 4.5 * s2 + 6 * s3 - 2.5 * s4, D5 = -D0;
  double D4 = -12 * s2 + 28 * s3 - 15 * s4, D3 = 1.5 * s2 - 4 * s3 + 2.5 * s4;
  *q = H0 * q0[j] + H1 * h * v0[j] + H2 * h * h * a0[j] + H5 * q1[j] + H4 * h * v1[j] +
       H3 * h * h * a1[j];
  *qd = (D0 * q0[j] + D1 * h * v0[j] + D2 * h * h * a0[j] + D5 * q1[j] + D4 * h * v1[j] +
         D3 * h * h * a1[j]) /
        h;
}

// The torque between samples: on each interval a cubic through four consecutive samples chosen
// by ENO (essentially non-oscillatory interpolation), so that a kink or a jump (a segment's end,
// where the jerk switches; Coulomb friction switching on as a joint leaves rest) stays on its side
// instead of spreading into the neighbouring intervals as a spline's would. Of the stencils that
// hold the interval (k-2..k+1, k-1..k+2, k..k+3) the one with the smallest third divided
// difference is taken.
static double third_difference(const ts_torque_profile* p, long a, int j) {
  int n = p->ndof;
  double x[4], y[4];
  for (int i = 0; i < 4; i++) x[i] = p->t[a + i], y[i] = p->tau[(size_t)(a + i) * n + j];
  for (int lev = 1; lev < 4; lev++) {
    for (int i = 3; i >= lev; i--) y[i] = (y[i] - y[i - 1]) / (x[i] - x[i - lev]);
  }
  return fabs(y[3]);
}

static void eno_coefficients(const ts_torque_profile* p, double* coef) {
  int n = p->ndof;
  size_t ns = p->ns;
  const double* t = p->t;
  for (size_t k = 0; k + 1 < ns; k++) {
    for (int j = 0; j < n; j++) {
      long best_a = -1;
      double best = INFINITY;
      const unsigned char* rest = p->rest;
      int one_sided = 0;
      if (rest && rest[k * n + j] != rest[(k + 1) * n + j]) {
        // the joint leaves rest at k (or comes to it at k + 1): the four samples in motion
        long a = rest[k * n + j] ? (long)k + 1 : (long)k - 3;
        if (a >= 0 && (size_t)(a + 3) < ns) best_a = a, one_sided = 1;
      }
      for (long a = (long)k - 2; !one_sided && a <= (long)k; a++) {
        if (a < 0 || (size_t)(a + 3) >= ns) continue;
        double d = third_difference(p, a, j);
        // a stencil that mixes rest and motion is the last choice
        int mixed = 0;
        for (int i = 0; rest && i < 4; i++)
          mixed |= rest[(size_t)(a + i) * n + j] != rest[k * n + j];
        if (mixed) d = INFINITY;
        if (d < best || best_a < 0) best = d, best_a = a;
      }
      double* c = coef + (k * (size_t)n + (size_t)j) * 4;
      double y0 = p->tau[k * n + j], y1 = p->tau[(k + 1) * n + j];
      if (best_a < 0) {
        // fewer than 4 samples: the straight line
        c[0] = y0, c[1] = y1 - y0, c[2] = c[3] = 0;
        continue;
      }
      // the cubic through the stencil, in s = (t - t_k) / h, by Newton's divided differences
      double h = t[k + 1] - t[k];
      double x[4], y[4];
      for (int i = 0; i < 4; i++) {
        x[i] = (t[best_a + i] - t[k]) / h;
        y[i] = p->tau[(size_t)(best_a + i) * n + j];
      }
      for (int lev = 1; lev < 4; lev++) {
        for (int i = 3; i >= lev; i--) y[i] = (y[i] - y[i - 1]) / (x[i] - x[i - lev]);
      }
      // expand y0 + y1 (s - x0) + y2 (s - x0)(s - x1) + y3 (s - x0)(s - x1)(s - x2)
      double e[4] = {y[3], 0, 0, 0};  // Horner from the top: e holds coefficients in s
      int deg = 0;
      for (int i = 2; i >= 0; i--) {
        // e = e * (s - x[i]) + y[i]
        for (int d = deg + 1; d >= 1; d--) e[d] = e[d - 1] - x[i] * e[d];
        e[0] = -x[i] * e[0];
        deg++;
        e[0] += y[i];
      }
      memcpy(c, e, sizeof e);
    }
  }
}

// the torque at t (clamped to the profile's span), clipped when saturating
static void profile_torque(void* ctx, double t, const double* q, const double* qd, double* tau,
                           double* band) {
  (void)band;
  sim_input* S = ctx;
  const ts_torque_profile* p = S->p;
  int n = p->ndof;
  size_t k = S->k;
  while (k + 2 < p->ns && t > p->t[k + 1]) k++;
  while (k > 0 && t < p->t[k]) k--;
  S->k = k;
  double s = (t - p->t[k]) / (p->t[k + 1] - p->t[k]);
  s = s < 0 ? 0 : s > 1 ? 1 : s;
  const double* c = S->coef + k * (size_t)n * 4;
  double h = p->t[k + 1] - p->t[k];
  double ext[TS_MAX_DOF] = {0};
  if (p->wrench) {
    // J' w with w linear between the samples
    double wr[6], J[6 * TS_MAX_DOF];
    for (int e = 0; e < 6; e++)
      wr[e] = (1 - s) * p->wrench[k * 6 + e] + s * p->wrench[k * 6 + 6 + e];
    ts_dyn_jacobian(S->m, S->dyn, J, q);
    for (int j = 0; j < n; j++) {
      for (int e = 0; e < 6; e++) ext[j] += J[e * n + j] * wr[e];
    }
  }
  for (int j = 0; j < n; j++, c += 4) {
    tau[j] = c[0] + s * (c[1] + s * (c[2] + s * c[3])) - ext[j];
    if (S->o->ref_q) {
      double qr, qdr;
      reference(S->o, n, k, s, h, j, &qr, &qdr);
      tau[j] += S->o->kp[j] * (qr - q[j]) + S->o->kd[j] * (qdr - qd[j]);
    }
    if (S->saturate) {
      double lim = ts_sim_torque_limit(S->m, j, qd[j], tau[j]);
      if (tau[j] > lim) tau[j] = lim;
      if (tau[j] < -lim) tau[j] = -lim;
    }
  }
}

size_t ts_sim_samples(const ts_torque_profile* p, const ts_sim_options* o) {
  if (!o || !(o->dt > 0)) return p->ns;
  double span = p->t[p->ns - 1] - p->t[0], k = floor(span / o->dt * (1 + 1e-12));
  return k >= 0 && k < 1e9 ? (size_t)k + 1 : 0;
}

// m steps of h from (q, qd) at t
static size_t steps(const ts_model* m, ts_fwd_ws* w, sim_input* S, double t, double h, int nstep,
                    double* q, double* qd) {
  for (int k = 0; k < nstep; k++)
    ts_fwd_rk4(m, w, TS_FWD_ABA, profile_torque, S, t + k * h, h, q, qd, NULL);
  return (size_t)nstep;
}

ts_status ts_sim_run(const ts_model* m, const ts_torque_profile* p, const ts_sim_options* o,
                     const double* q0, const double* qd0, double* t_out, double* q, double* qd,
                     double* qdd, unsigned char* sat, ts_sim_stats* stats) {
  if (!m || !p || p->ndof != m->n || p->ns < 2 || ts_sim_samples(p, o) == 0) return TS_ERR_USAGE;
  ts_sim_options opt = o ? *o : (ts_sim_options){0};
  double tol = opt.tol > 0 ? opt.tol : 1e-10;
  int max_steps = opt.max_steps > 0 ? opt.max_steps : 1024;
  int n = m->n;
  size_t ns = p->ns, nout = ts_sim_samples(p, &opt);
  ts_fwd_ws* w = ts_fwd_ws_create(m);
  double* coef = malloc(4 * ns * (size_t)n * sizeof *coef);
  if (!w || !coef) {
    ts_fwd_ws_destroy(w);
    free(coef);
    return TS_ERR_NOMEM;
  }
  eno_coefficients(p, coef);
  if (opt.ref_q && (!opt.ref_qd || !opt.ref_qdd || !opt.kp || !opt.kd)) {
    ts_fwd_ws_destroy(w);
    free(coef);
    return TS_ERR_USAGE;
  }
  ts_dyn_ws* dyn = p->wrench ? ts_dyn_ws_create(m) : NULL;
  if (p->wrench && !dyn) {
    ts_fwd_ws_destroy(w);
    free(coef);
    return TS_ERR_NOMEM;
  }
  sim_input S = {m, p, coef, 0, opt.saturate, &opt, dyn};
  ts_sim_stats st = {0, 0, max_steps, 0, 0, 0, 0};
  double y[TS_MAX_DOF], yd[TS_MAX_DOF], a[TS_MAX_DOF], ad[TS_MAX_DOF], b[TS_MAX_DOF],
      bd[TS_MAX_DOF];
  memcpy(y, q0 ? q0 : p->q0, (size_t)n * sizeof *y);
  memcpy(yd, qd0 ? qd0 : p->qd0, (size_t)n * sizeof *yd);
  int msub = 1;
  for (size_t k = 0; k < nout; k++) {
    double tk = opt.dt > 0 ? p->t[0] + (double)k * opt.dt : p->t[k];
    if (k > 0) {
      double tp = t_out[k - 1], span = tk - tp;
      // the coarse result, then finer ones until the estimate is within tol
      memcpy(a, y, sizeof a), memcpy(ad, yd, sizeof ad);
      st.steps += steps(m, w, &S, tp, span / msub, msub, a, ad);
      double est;
      for (;;) {
        memcpy(b, y, sizeof b), memcpy(bd, yd, sizeof bd);
        st.steps += steps(m, w, &S, tp, span / (2 * msub), 2 * msub, b, bd);
        est = 0;
        for (int j = 0; j < n; j++) {
          // a result that is not finite (a step too long for the dynamics) is an infinite error
          double d = fabs(b[j] - a[j]) / 15;
          if (!isfinite(b[j]) || !isfinite(bd[j]) || !isfinite(d)) d = INFINITY;
          est = fmax(est, d);
        }
        if (est <= tol || 2 * msub >= max_steps) break;
        msub *= 2;
        memcpy(a, b, sizeof a), memcpy(ad, bd, sizeof ad);
      }
      memcpy(y, b, sizeof y), memcpy(yd, bd, sizeof yd);
      if (!(est <= tol)) st.missed++;
      st.err_max = fmax(st.err_max, est);
      st.err_sum += est;
      if (2 * msub < st.steps_min) st.steps_min = 2 * msub;
      if (2 * msub > st.steps_max) st.steps_max = 2 * msub;
      if (est < tol / 32 && msub > 1) msub /= 2;
    }
    t_out[k] = tk;
    double tau[TS_MAX_DOF], band[TS_MAX_DOF] = {0}, raw[TS_MAX_DOF];
    S.saturate = 0;
    profile_torque(&S, tk, y, yd, raw, band);
    S.saturate = opt.saturate;
    profile_torque(&S, tk, y, yd, tau, band);
    ts_fwd_accel(m, w, TS_FWD_ABA, qdd + k * (size_t)n, NULL, y, yd, tau, NULL);
    memcpy(q + k * (size_t)n, y, (size_t)n * sizeof *q);
    memcpy(qd + k * (size_t)n, yd, (size_t)n * sizeof *qd);
    int any = 0;
    for (int j = 0; j < n; j++) {
      int c = tau[j] != raw[j];
      any |= c;
      if (sat) sat[k * (size_t)n + (size_t)j] = (unsigned char)c;
    }
    st.saturated += (size_t)any;
  }
  if (st.steps_min > st.steps_max) st.steps_min = st.steps_max;
  if (stats) *stats = st;
  ts_fwd_ws_destroy(w);
  ts_dyn_ws_destroy(dyn);
  free(coef);
  return TS_OK;
}
