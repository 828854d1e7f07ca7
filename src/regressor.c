// torquesize: the inertial-parameter regressor of a trajectory (see regressor.h).
#include "torquesize/regressor.h"

#include <stdlib.h>
#include <string.h>

#include "torquesize/dynamics.h"

struct ts_regressor {
  int n;         // joints
  size_t ns;     // samples
  double* Y;     // (10 n) columns of (ns x n): column c at Y + c ns n
  double* tau0;  // (ns x n)
};

void ts_reg_params(double* pi, const ts_model* m) {
  for (int i = 0; i < m->n; i++) {
    const ts_joint_derived* d = &m->joints[i].dv;
    double* p = pi + TS_REG_BODY * i;
    p[0] = d->mass;
    p[1] = d->h[0], p[2] = d->h[1], p[3] = d->h[2];
    // I_o row-major: xx xy xz / yx yy yz / zx zy zz
    p[4] = d->I_o[0], p[5] = d->I_o[1], p[6] = d->I_o[2];
    p[7] = d->I_o[4], p[8] = d->I_o[5], p[9] = d->I_o[8];
  }
}

// body i of m gets the parameters p (10)
static void set_body(ts_model* m, int i, const double* p) {
  ts_joint_derived* d = &m->joints[i].dv;
  d->mass = p[0];
  d->h[0] = p[1], d->h[1] = p[2], d->h[2] = p[3];
  double I[9] = {p[4], p[5], p[6], p[5], p[7], p[8], p[6], p[8], p[9]};
  memcpy(d->I_o, I, sizeof I);
}

ts_status ts_reg_create(ts_regressor** out, const ts_model* m, const ts_traj* tr) {
  if (!out) return TS_ERR_USAGE;
  *out = NULL;
  if (!m || !tr || tr->ndof != m->n || tr->ns < 1) return TS_ERR_USAGE;
  size_t n = (size_t)m->n, ns = tr->ns, per = ns * n, nc = TS_REG_BODY * n;
  ts_regressor* r = calloc(1, sizeof *r);
  ts_model* c = ts_model_clone(m);
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  if (r) {
    r->n = m->n;
    r->ns = ns;
    r->Y = malloc(nc * per * sizeof(double));
    r->tau0 = malloc(per * sizeof(double));
  }
  if (!r || !c || !w || !r->Y || !r->tau0) {
    ts_reg_destroy(r);
    ts_model_destroy(c);
    ts_dyn_ws_destroy(w);
    return TS_ERR_NOMEM;
  }
  // tau_0: every term of the inverse dynamics with every body empty
  const double zero[TS_REG_BODY] = {0};
  for (size_t i = 0; i < n; i++) set_body(c, (int)i, zero);
  for (size_t k = 0; k < ns; k++) {
    ts_dyn_inverse_ext(c, w, TS_METHOD_RNE, r->tau0 + k * n, NULL, tr->q + k * n, tr->qd + k * n,
                       tr->qdd + k * n, tr->wrench ? tr->wrench + 6 * k : NULL);
  }
  // column b 10 + p: the rigid-body torques of parameter p of body b alone
  for (size_t b = 0; b < n; b++) {
    for (int p = 0; p < TS_REG_BODY; p++) {
      double unit[TS_REG_BODY] = {0};
      unit[p] = 1.0;
      set_body(c, (int)b, unit);
      double* col = r->Y + (b * TS_REG_BODY + (size_t)p) * per;
      for (size_t k = 0; k < ns; k++) {
        ts_dyn_rne(c, w, col + k * n, tr->q + k * n, tr->qd + k * n, tr->qdd + k * n);
      }
    }
    set_body(c, (int)b, zero);
  }
  ts_model_destroy(c);
  ts_dyn_ws_destroy(w);
  *out = r;
  return TS_OK;
}

void ts_reg_destroy(ts_regressor* r) {
  if (!r) return;
  free(r->Y);
  free(r->tau0);
  free(r);
}

size_t ts_reg_samples(const ts_regressor* r) { return r->ns; }
int ts_reg_joints(const ts_regressor* r) { return r->n; }
const double* ts_reg_column(const ts_regressor* r, int c) {
  return r->Y + (size_t)c * r->ns * (size_t)r->n;
}
const double* ts_reg_tau0(const ts_regressor* r) { return r->tau0; }

void ts_reg_torques(const ts_regressor* r, double* tau, const double* pi) {
  size_t per = r->ns * (size_t)r->n, nc = TS_REG_BODY * (size_t)r->n;
  memcpy(tau, r->tau0, per * sizeof(double));
  // tau += Y_c pi_c, column by column (each column contiguous)
  for (size_t c = 0; c < nc; c++) {
    const double* y = r->Y + c * per;
    double p = pi[c];
    for (size_t k = 0; k < per; k++) tau[k] += y[k] * p;
  }
}

void ts_reg_torques_delta(const ts_regressor* r, double* tau, const double* tau_ref,
                          const double* dpi) {
  size_t per = r->ns * (size_t)r->n, nc = TS_REG_BODY * (size_t)r->n;
  if (tau != tau_ref) memcpy(tau, tau_ref, per * sizeof(double));
  for (size_t c = 0; c < nc; c++) {
    double p = dpi[c];
    if (p == 0.0) continue;
    const double* y = r->Y + c * per;
    for (size_t k = 0; k < per; k++) tau[k] += y[k] * p;
  }
}
