// torquesize: forward dynamics (see forward.h).
#include "torquesize/forward.h"

#include <lapacke.h>
#undef I  // complex.h, through lapacke.h
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "spatial.h"

// a 6 x 6 symmetric spatial inertia [A B; B' C] in [angular; linear] order, A and C symmetric
typedef struct sp_inertia {
  double A[9], B[9], C[9];
} sp_inertia;

struct ts_fwd_ws {
  int n;
  ts_dyn_ws* dyn;
  // articulated-body algorithm, in the base frame about its origin
  double (*S)[6];   // joint axis as a spatial motion
  double (*v)[6];   // body velocity
  double (*c)[6];   // velocity-product acceleration v x S qd
  double (*pA)[6];  // articulated bias force
  sp_inertia* I0;   // the rigid body's own spatial inertia (pass 1)
  double (*p0)[6];  // its bias force v x* I v (pass 1)
  double* U;        // (6 n) IA S
  double* D;        // (n) S' IA S + N^2 Jm
  double* u;        // (n) tau - f - S' pA
  // the active set and the Cholesky route
  double* tnet;  // (n) tau - b qd - k (q - q_rest)
  double* fix;   // (n) the friction of the joints that move (fixed for the solve)
  unsigned char* held;
  double* M;     // (n x n)
  double* Mf;    // (n x n) the rows and columns of the moving joints
  double* rhs;   // (n)
  double* bias;  // (n) C qd + G
  // rk4 stages
  double* st;  // (12 n)
};

const char* ts_fwd_method_name(ts_fwd_method m) {
  switch (m) {
    case TS_FWD_ABA: return "aba";
    case TS_FWD_CHOLESKY: return "cholesky";
    default: return NULL;
  }
}

ts_fwd_ws* ts_fwd_ws_create(const ts_model* m) {
  if (!m || m->n < 1 || m->n > TS_MAX_DOF) return NULL;
  size_t n = (size_t)m->n;
  size_t per = 6 + 6 + 6 + 6 + 27 + 6 + 6 + 1 + 1 + 1 + 1 + n + n + 1 + 1 + 12;
  ts_fwd_ws* w = calloc(1, sizeof *w + per * n * sizeof(double) + n);
  if (!w) return NULL;
  w->dyn = ts_dyn_ws_create(m);
  if (!w->dyn) {
    free(w);
    return NULL;
  }
  w->n = m->n;
  double* b = (double*)(w + 1);
#define TS_TAKE(field, k) \
  w->field = (void*)b;    \
  b += (k)*n
  TS_TAKE(S, 6);
  TS_TAKE(v, 6);
  TS_TAKE(c, 6);
  TS_TAKE(pA, 6);
  TS_TAKE(I0, 27);
  TS_TAKE(p0, 6);
  TS_TAKE(U, 6);
  TS_TAKE(D, 1);
  TS_TAKE(u, 1);
  TS_TAKE(tnet, 1);
  TS_TAKE(fix, 1);
  TS_TAKE(M, n);
  TS_TAKE(Mf, n);
  TS_TAKE(rhs, 1);
  TS_TAKE(bias, 1);
  TS_TAKE(st, 12);
#undef TS_TAKE
  w->held = (unsigned char*)b;
  return w;
}

void ts_fwd_ws_destroy(ts_fwd_ws* w) {
  if (!w) return;
  ts_dyn_ws_destroy(w->dyn);
  free(w);
}

//------------------------------------------------------------------------------------------------
// Small 3 x 3 helpers
//------------------------------------------------------------------------------------------------

// [r]x, the cross-product matrix: [r]x v = r x v
static void skew(double S[9], const double r[3]) {
  S[0] = 0, S[1] = -r[2], S[2] = r[1];
  S[3] = r[2], S[4] = 0, S[5] = -r[0];
  S[6] = -r[1], S[7] = r[0], S[8] = 0;
}

static double dot6(const double a[6], const double b[6]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5];
}

static double sgn(double x) { return (x > 0) - (x < 0); }

//------------------------------------------------------------------------------------------------
// Articulated-body algorithm, in the base frame
//------------------------------------------------------------------------------------------------
//
// Every spatial quantity is in base-frame axes about the base origin, so that articulated
// inertias and bias forces pass from a body to its parent by plain addition (no transform); the
// joint axes S_i are then the columns of the base-frame Jacobian ([z; p x z] revolute, [0; z]
// prismatic).

// ts_body_transform (spatial.h) for the symmetric result: h' = R h + m p, I' = R I R' +
// (2 h_A . p + m |p|^2) 1 - (h_A p' + p h_A' + m p p') with h_A = R h, six entries computed
static inline void body_at_origin(double h_out[3], double I_out[9], double m, const double h[3],
                                  const double I[9], const double R[9], const double p[3]) {
  double hA[3];
  ts_m3_rotate_sym(I_out, R, I);
  ts_m3_mulv(hA, R, h);
  double d = 2.0 * ts_v3_dot(hA, p) + m * ts_v3_dot(p, p);
  for (int i = 0; i < 3; i++) {
    for (int j = i; j < 3; j++) {
      I_out[3 * i + j] -= hA[i] * p[j] + p[i] * hA[j] + m * p[i] * p[j];
    }
    I_out[4 * i] += d;
  }
  I_out[3] = I_out[1], I_out[6] = I_out[2], I_out[7] = I_out[5];
  for (int i = 0; i < 3; i++) h_out[i] = hA[i] + m * p[i];
}

// pass 1: each joint frame's pose, its axis, the body's velocity and velocity-product
// acceleration c = v x S qd, its spatial inertia and its bias force v x* (I v)
static void aba_outward(const ts_model* m, ts_fwd_ws* w, const double* q, const double* qd) {
  int n = m->n;
  double Rp[9], pp[3] = {0, 0, 0}, vp[6] = {0, 0, 0, 0, 0, 0};
  ts_m3_identity(Rp);
  for (int i = 0; i < n; i++) {
    const ts_joint* j = &m->joints[i];
    const ts_joint_derived* d = &j->dv;
    double R[9], p[3], *S = w->S[i];
    double t[3];
    ts_m3_mul(R, Rp, d->X_R);
    ts_m3_mulv(t, Rp, d->X_p);
    for (int k = 0; k < 3; k++) p[k] = pp[k] + t[k];
    if (j->type == TS_JOINT_REVOLUTE) {
      double c, sn;
      ts_sincos(q[i], &sn, &c);
      ts_m3_mul_rotz(R, R, c, sn);
    } else {
      p[0] += R[2] * q[i], p[1] += R[5] * q[i], p[2] += R[8] * q[i];
    }
    double z[3] = {R[2], R[5], R[8]};
    if (j->type == TS_JOINT_REVOLUTE) {
      memcpy(S, z, sizeof z);
      ts_v3_cross(S + 3, p, z);
    } else {
      S[0] = S[1] = S[2] = 0;
      memcpy(S + 3, z, sizeof z);
    }
    // v = v_parent + S qd; c = v x (S qd) (S x S = 0)
    double* v = w->v[i];
    for (int k = 0; k < 6; k++) v[k] = vp[k] + S[k] * qd[i];
    double* c = w->c[i];
    double a1[3], a2[3], a3[3];
    ts_v3_cross(a1, v, S);
    ts_v3_cross(a2, v, S + 3);
    ts_v3_cross(a3, v + 3, S);
    for (int k = 0; k < 3; k++) c[k] = a1[k] * qd[i], c[3 + k] = (a2[k] + a3[k]) * qd[i];
    // the body at the base origin: h = R h_F + m p, I about the origin
    double h[3];
    sp_inertia* I = &w->I0[i];
    body_at_origin(h, I->A, d->mass, d->h, d->I_o, R, p);
    skew(I->B, h);
    memset(I->C, 0, sizeof I->C);
    I->C[0] = I->C[4] = I->C[8] = d->mass;
    // I v = [I_o w + h x vl; m vl - h x w], bias v x* (I v) = [w x n + vl x f; w x f]
    double Iv[6];
    ts_m3_mulv(Iv, I->A, v);
    ts_v3_cross(a1, h, v + 3);
    ts_v3_cross(a2, h, v);
    for (int k = 0; k < 3; k++) Iv[k] += a1[k], Iv[3 + k] = d->mass * v[3 + k] - a2[k];
    double* pb = w->p0[i];
    ts_v3_cross(a1, v, Iv);
    ts_v3_cross(a2, v + 3, Iv + 3);
    ts_v3_cross(a3, v, Iv + 3);
    for (int k = 0; k < 3; k++) pb[k] = a1[k] + a2[k], pb[3 + k] = a3[k];
    memcpy(Rp, R, sizeof Rp);
    memcpy(pp, p, sizeof pp);
    memcpy(vp, v, sizeof vp);
  }
}

// passes 2 and 3 for the current held set: accelerations, and for the held joints the friction
// that holds them (into f). Pass 2 starts from the bodies' own inertias and bias forces (pass 1's
// I0, p0), so that it can run again for another held set.
static void aba_solve(const ts_model* m, ts_fwd_ws* w, double* qdd, double* f) {
  int n = m->n;
  // pass 2, inwards: IA_i = I0_i + the child's Ia (a chain: one child), the same for pA; IA itself
  // is not needed after its joint, so one running value serves (cur, then the parent's share)
  sp_inertia cur;
  double pa[6] = {0, 0, 0, 0, 0, 0};
  for (int i = n - 1; i >= 0; i--) {
    const ts_joint* j = &m->joints[i];
    double* p = w->pA[i];
    const sp_inertia* I0 = &w->I0[i];
    if (i == n - 1) {
      cur = *I0;
      memcpy(p, w->p0[i], sizeof w->p0[i]);
    } else {
      for (int k = 0; k < 9; k++) {
        cur.A[k] += I0->A[k], cur.B[k] += I0->B[k], cur.C[k] += I0->C[k];
      }
      for (int e = 0; e < 6; e++) p[e] = w->p0[i][e] + pa[e];
    }
    const double *S = w->S[i], *c = w->c[i];
    double* U = w->U + 6 * i;
    // U = IA S and IA c together, one pass over IA
    double Ic[6];
    for (int r = 0; r < 3; r++) {
      const double *Ar = cur.A + 3 * r, *Br = cur.B + 3 * r, *Cr = cur.C + 3 * r;
      double b0 = cur.B[r], b1 = cur.B[3 + r], b2 = cur.B[6 + r];
      U[r] =
          Ar[0] * S[0] + Ar[1] * S[1] + Ar[2] * S[2] + Br[0] * S[3] + Br[1] * S[4] + Br[2] * S[5];
      Ic[r] =
          Ar[0] * c[0] + Ar[1] * c[1] + Ar[2] * c[2] + Br[0] * c[3] + Br[1] * c[4] + Br[2] * c[5];
      U[3 + r] = b0 * S[0] + b1 * S[1] + b2 * S[2] + Cr[0] * S[3] + Cr[1] * S[4] + Cr[2] * S[5];
      Ic[3 + r] = b0 * c[0] + b1 * c[1] + b2 * c[2] + Cr[0] * c[3] + Cr[1] * c[4] + Cr[2] * c[5];
    }
    for (int e = 0; e < 6; e++) pa[e] = p[e] + Ic[e];
    if (!w->held[i]) {
      double N = j->act.gear_ratio;
      w->D[i] = dot6(S, U) + N * N * j->act.rotor_inertia;
      w->u[i] = w->tnet[i] - w->fix[i] - dot6(S, p);
      // pa = pA + Ia c + U u / D with Ia = IA - U U' / D
      double uD = (w->u[i] - dot6(U, c)) / w->D[i];
      for (int e = 0; e < 6; e++) pa[e] += U[e] * uD;
      if (i > 0) {
        // the parent's share Ia = IA - U U' / D (A and C stay symmetric)
        double iD = 1 / w->D[i];
        for (int a = 0; a < 3; a++) {
          double ua = U[a] * iD, va = U[3 + a] * iD;
          for (int b = a; b < 3; b++) {
            cur.A[3 * a + b] -= ua * U[b];
            cur.C[3 * a + b] -= va * U[3 + b];
          }
          for (int b = 0; b < 3; b++) cur.B[3 * a + b] -= ua * U[3 + b];
        }
        cur.A[3] = cur.A[1], cur.A[6] = cur.A[2], cur.A[7] = cur.A[5];
        cur.C[3] = cur.C[1], cur.C[6] = cur.C[2], cur.C[7] = cur.C[5];
      }
    }
  }
  // pass 3, outwards; the base accelerates at -g, which puts gravity on every body
  double a[6] = {0, 0, 0, -m->gravity[0], -m->gravity[1], -m->gravity[2]};
  for (int i = 0; i < n; i++) {
    const double *S = w->S[i], *U = w->U + 6 * i, *c = w->c[i];
    for (int e = 0; e < 6; e++) a[e] += c[e];
    double Ua = dot6(U, a);
    if (w->held[i]) {
      qdd[i] = 0;
      // what holds it: tau_net - f = S' (IA a + pA) with qdd = 0
      f[i] = w->tnet[i] - (Ua + dot6(S, w->pA[i]));
    } else {
      qdd[i] = (w->u[i] - Ua) / w->D[i];
      for (int e = 0; e < 6; e++) a[e] += S[e] * qdd[i];
      f[i] = w->fix[i];
    }
  }
}

//------------------------------------------------------------------------------------------------
// Cholesky route
//------------------------------------------------------------------------------------------------

static void chol_solve(const ts_model* m, ts_fwd_ws* w, double* qdd, double* f) {
  int n = m->n;
  int nf = 0;
  int idx[TS_MAX_DOF];
  for (int i = 0; i < n; i++) {
    if (!w->held[i]) idx[nf++] = i;
  }
  for (int a = 0; a < nf; a++) {
    for (int b = 0; b < nf; b++) w->Mf[a * nf + b] = w->M[idx[a] * n + idx[b]];
    w->rhs[a] = w->tnet[idx[a]] - w->bias[idx[a]] - w->fix[idx[a]];
  }
  if (nf > 0) {
    // Mf is symmetric, so its row-major storage is column-major too (row-major would make
    // LAPACKE allocate a transposed copy)
    lapack_int info = LAPACKE_dposv_work(LAPACK_COL_MAJOR, 'L', nf, 1, w->Mf, nf, w->rhs, nf);
    if (info != 0) {
      for (int a = 0; a < nf; a++) w->rhs[a] = NAN;
    }
  }
  for (int i = 0; i < n; i++) qdd[i] = 0;
  for (int a = 0; a < nf; a++) qdd[idx[a]] = w->rhs[a];
  for (int i = 0; i < n; i++) {
    if (!w->held[i]) {
      f[i] = w->fix[i];
      continue;
    }
    double s = 0;
    for (int b = 0; b < n; b++) s += w->M[i * n + b] * qdd[b];
    f[i] = w->tnet[i] - w->bias[i] - s;
  }
}

//------------------------------------------------------------------------------------------------
// The set-valued friction law
//------------------------------------------------------------------------------------------------

// the law with, where dir is not NULL, the direction of each joint's dry friction fixed where dir
// is not 0 (an RK4 step keeps the direction its joints start the step with: its stages are then
// a smooth problem, and a zero of qd inside the step is found as an event)
static int accel_dir(const ts_model* m, ts_fwd_ws* w, ts_fwd_method method, double* qdd, double* f,
                     const double* q, const double* qd, const double* tau, const double* band,
                     const signed char* dir) {
  int n = m->n;
  double fbuf[TS_MAX_DOF];
  if (!f) f = fbuf;
  // the smooth joint terms and the model's external wrench (J' w) go to the applied side; the
  // moving joints' dry friction is fixed
  int nheld = 0;
  double ext[TS_MAX_DOF];
  if (m->external.given) {
    ts_dyn_external(m, w->dyn, ext, q, NULL);
  } else {
    for (int i = 0; i < n; i++) ext[i] = 0;
  }
  for (int i = 0; i < n; i++) {
    const ts_joint* j = &m->joints[i];
    double bt = j->coulomb + (band ? band[i] : 0.0);
    w->tnet[i] = tau[i] - j->viscous * qd[i] - j->stiffness * (q[i] - j->rest) - ext[i];
    double d = dir && dir[i] ? dir[i] : sgn(qd[i]);
    // a velocity that is not a number is no rest (it gives NaN accelerations, as it should)
    w->held[i] = d == 0 && bt > 0 && qd[i] == 0;
    w->fix[i] = bt * d;
    nheld += w->held[i];
  }
  unsigned char from_rest[TS_MAX_DOF], reheld[TS_MAX_DOF];
  for (int i = 0; i < n; i++) from_rest[i] = w->held[i], reheld[i] = 0;
  // the rigid bodies' inertias and bias forces (ABA pass 1), or M and C qd + G
  if (method == TS_FWD_ABA) {
    aba_outward(m, w, q, qd);
  } else {
    ts_dyn_mass_matrix(m, w->dyn, w->M, q);
    for (int i = 0; i < n; i++) {
      double N = m->joints[i].act.gear_ratio;
      w->M[i * n + i] += N * N * m->joints[i].act.rotor_inertia;
    }
    ts_dyn_rne(m, w->dyn, w->bias, q, qd, NULL);
  }
  // release, one at a time, the held joint whose holding torque exceeds its band the most; once
  // every held joint is within its band, hold again a joint let go whose acceleration goes
  // against its friction (f resists the motion, so a joint that slides has qdd f >= 0; another
  // release can make it so), each at most once, so that the search ends
  for (int iter = 0; iter <= 3 * n + 2; iter++) {
    if (method == TS_FWD_ABA) {
      aba_solve(m, w, qdd, f);
    } else {
      chol_solve(m, w, qdd, f);
    }
    int worst = -1;
    double worst_excess = 0;
    for (int i = 0; i < n; i++) {
      if (!w->held[i]) continue;
      double bt = m->joints[i].coulomb + (band ? band[i] : 0.0);
      double excess = fabs(f[i]) - bt;
      if (excess > 1e-12 * fmax(bt, fabs(w->tnet[i])) && excess > worst_excess) {
        worst = i, worst_excess = excess;
      }
    }
    if (worst >= 0) {
      double bt = m->joints[worst].coulomb + (band ? band[worst] : 0.0);
      w->held[worst] = 0;
      w->fix[worst] = bt * sgn(f[worst]);
      nheld--;
      continue;
    }
    int back = -1;
    for (int i = 0; i < n && back < 0; i++) {
      if (from_rest[i] && !w->held[i] && !reheld[i] && qdd[i] * w->fix[i] < 0) back = i;
    }
    if (back < 0) break;
    w->held[back] = 1, reheld[back] = 1;
    nheld++;
  }
  return nheld;
}

int ts_fwd_accel(const ts_model* m, ts_fwd_ws* w, ts_fwd_method method, double* qdd, double* f,
                 const double* q, const double* qd, const double* tau, const double* band) {
  return accel_dir(m, w, method, qdd, f, q, qd, tau, band, NULL);
}

//------------------------------------------------------------------------------------------------
// Runge-Kutta
//------------------------------------------------------------------------------------------------

// derivative of the state at (t, q, qd): dq = qd, dqd = qdd
static void deriv(const ts_model* m, ts_fwd_ws* w, ts_fwd_method method, ts_fwd_input in, void* ctx,
                  double t, const double* q, const double* qd, double* qdd,
                  const signed char* dir) {
  int n = m->n;
  double tau[TS_MAX_DOF], band[TS_MAX_DOF];
  for (int i = 0; i < n; i++) tau[i] = 0, band[i] = 0;
  if (in) in(ctx, t, q, qd, tau, band);
  accel_dir(m, w, method, qdd, NULL, q, qd, tau, band, dir);
}

// one plain RK4 step of length h from (q0, qd0) into (q1, qd1)
static void rk4_plain(const ts_model* m, ts_fwd_ws* w, ts_fwd_method method, ts_fwd_input in,
                      void* ctx, double t, double h, const double* q0, const double* qd0,
                      double* q1, double* qd1) {
  int n = m->n;
  double *k1 = w->st, *k2 = k1 + n, *k3 = k2 + n, *k4 = k3 + n;
  double *qs = k4 + n, *qds = qs + n;
  double *v2 = qds + n, *v3 = v2 + n, *v4 = v3 + n;
  // each moving joint's friction keeps the direction it has at the step's start
  signed char dir[TS_MAX_DOF] = {0};
  for (int i = 0; i < n; i++) dir[i] = (signed char)sgn(qd0[i]);
  deriv(m, w, method, in, ctx, t, q0, qd0, k1, dir);
  for (int i = 0; i < n; i++)
    qs[i] = q0[i] + 0.5 * h * qd0[i], v2[i] = qds[i] = qd0[i] + 0.5 * h * k1[i];
  deriv(m, w, method, in, ctx, t + 0.5 * h, qs, qds, k2, dir);
  for (int i = 0; i < n; i++)
    qs[i] = q0[i] + 0.5 * h * v2[i], v3[i] = qds[i] = qd0[i] + 0.5 * h * k2[i];
  deriv(m, w, method, in, ctx, t + 0.5 * h, qs, qds, k3, dir);
  for (int i = 0; i < n; i++) qs[i] = q0[i] + h * v3[i], v4[i] = qds[i] = qd0[i] + h * k3[i];
  deriv(m, w, method, in, ctx, t + h, qs, qds, k4, dir);
  for (int i = 0; i < n; i++) {
    q1[i] = q0[i] + h / 6 * (qd0[i] + 2 * v2[i] + 2 * v3[i] + v4[i]);
    qd1[i] = qd0[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
}

// the step length hc (from the guess hc, at most hs) at which joint j's velocity reaches zero: its
// friction's direction is held through the step, so qd_j is smooth in it; regula falsi from the
// step's start, at most 6 times. (q1, qd1) are left at the step of that length.
static double zero_step(const ts_model* m, ts_fwd_ws* w, ts_fwd_method method, ts_fwd_input in,
                        void* ctx, double t, double hc, double hs, int j, const double* q,
                        const double* qd, double* q1, double* qd1) {
  for (int it = 0; it < 6; it++) {
    rk4_plain(m, w, method, in, ctx, t, hc, q, qd, q1, qd1);
    double v1 = qd1[j];
    if (v1 == 0 || fabs(v1) < 1e-12 * fabs(qd[j])) break;
    // qd_j is roughly linear in the step length near its zero
    double hn = hc * qd[j] / (qd[j] - v1);
    if (!(hn > 0) || hn > hs) break;
    hc = hn;
  }
  rk4_plain(m, w, method, in, ctx, t, hc, q, qd, q1, qd1);
  return hc;
}

double ts_fwd_rk4(const ts_model* m, ts_fwd_ws* w, ts_fwd_method method, ts_fwd_input in, void* ctx,
                  double t, double h, double* q, double* qd, double* t_rest) {
  int n = m->n;
  double t_end = t + h;
  double q1[TS_MAX_DOF], qd1[TS_MAX_DOF];
  double tau[TS_MAX_DOF], band[TS_MAX_DOF];
  // at most one cut per joint and a few more: a joint that stops is held or turns round
  for (int cuts = 0; cuts <= n + 2 && t < t_end; cuts++) {
    double hs = t_end - t;
    rk4_plain(m, w, method, in, ctx, t, hs, q, qd, q1, qd1);
    // which joints with dry friction change direction in the step, and the earliest zero
    for (int i = 0; i < n; i++) tau[i] = 0, band[i] = 0;
    if (in) in(ctx, t, q, qd, tau, band);
    int first = -1;
    double s_first = 1;
    for (int i = 0; i < n; i++) {
      double bt = m->joints[i].coulomb + band[i];
      if (bt <= 0 || qd[i] == 0 || qd[i] * qd1[i] > 0) continue;
      double s = qd[i] / (qd[i] - qd1[i]);
      if (s < s_first || first < 0) first = i, s_first = s;
    }
    if (first < 0 || cuts == n + 2) {
      memcpy(q, q1, (size_t)n * sizeof *q);
      memcpy(qd, qd1, (size_t)n * sizeof *qd);
      return t_end;
    }
    double hc = zero_step(m, w, method, in, ctx, t, s_first * hs, hs, first, q, qd, q1, qd1);
    // another joint whose velocity curves to zero sooner than its straight line said: take its
    // zero instead (a shorter step), as many times as there are joints
    for (int again = 0; again < n; again++) {
      int other = -1;
      double s_other = 1;
      for (int i = 0; i < n; i++) {
        double bt = m->joints[i].coulomb + band[i];
        if (i == first || bt <= 0 || qd[i] == 0 || qd[i] * qd1[i] >= 0) continue;
        double s = qd[i] / (qd[i] - qd1[i]);
        if (other < 0 || s < s_other) other = i, s_other = s;
      }
      if (other < 0) break;
      first = other;
      hc = zero_step(m, w, method, in, ctx, t, hc * s_other, hs, first, q, qd, q1, qd1);
    }
    memcpy(q, q1, (size_t)n * sizeof *q);
    memcpy(qd, qd1, (size_t)n * sizeof *qd);
    qd[first] = 0;
    t += hc;
    if (t_rest) t_rest[first] = t;
  }
  return t_end;
}
