// torquesize: static deflection of the tool and the joints' stiffness (see stiffness.h).
#include "torquesize/stiffness.h"

#include <math.h>
#include <string.h>

#include "spatial.h"

// the gear's torsional stiffness of joint i, 0 when not given
static double gear_stiffness(const ts_joint* j) {
  const ts_gear* g = &j->train.gear;
  return g->type != TS_GEAR_NONE && g->stiffness > 0 && isfinite(g->stiffness) ? g->stiffness : 0.0;
}

double ts_stiff_joint(const ts_model* m, int i) {
  const ts_joint* j = &m->joints[i];
  double kg = gear_stiffness(j), k = 0;
  if (kg > 0) {
    double c = 1.0 / kg;
    const ts_joint_derived* dv = &j->dv;
    if (j->shape == TS_SHAPE_TUBE && dv->bending > 0 && dv->length > 0) {
      // the segment's direction in the joint frame, whose z is the axis: |e x z|^2 = ex^2 + ey^2
      double u[3], e[3];
      for (int k3 = 0; k3 < 3; k3++) u[k3] = (dv->seg1[k3] - dv->seg0[k3]) / dv->length;
      ts_m3_mulv(e, dv->Y_R, u);
      double s2 = e[0] * e[0] + e[1] * e[1];
      if (j->type == TS_JOINT_REVOLUTE) c += dv->length / (3.0 * dv->bending) * s2;
    }
    k = 1.0 / c;
  }
  return k + j->stiffness;
}

// a point load: force P (N) at c (m), couple C (N m), base frame, on a tube from P0 along e
// (length L, bending stiffness EI): adds the end's rotation th and displacement de
static void point_load(double th[3], double de[3], const double P0[3], const double e[3], double L,
                       double EI, const double c[3], const double P[3], const double C[3]) {
  double r[3];
  for (int k = 0; k < 3; k++) r[k] = c[k] - P0[k];
  double a = ts_v3_dot(r, e);
  a = a < 0 ? 0 : a > L ? L : a;
  // the couple about the loaded point on the segment: C + (c - (P0 + a e)) x P
  double off[3], Mx[3];
  for (int k = 0; k < 3; k++) off[k] = r[k] - a * e[k];
  ts_v3_cross(Mx, off, P);
  for (int k = 0; k < 3; k++) Mx[k] += C ? C[k] : 0.0;
  // transverse parts
  double Pe = ts_v3_dot(P, e), Me = ts_v3_dot(Mx, e), Pt[3], Mt[3];
  for (int k = 0; k < 3; k++) Pt[k] = P[k] - Pe * e[k], Mt[k] = Mx[k] - Me * e[k];
  double eP[3], Me_[3];
  ts_v3_cross(eP, e, P);
  ts_v3_cross(Me_, Mt, e);
  double fa = 0.5 * a * a / EI, fd = a * a * (3.0 * L - a) / (6.0 * EI);
  double ma = a / EI, md = (a * L - 0.5 * a * a) / EI;
  for (int k = 0; k < 3; k++) {
    th[k] += eP[k] * fa + Mt[k] * ma;
    de[k] += Pt[k] * fd + Me_[k] * md;
  }
}

void ts_stiff_deflection(const ts_model* m, ts_dyn_ws* w, const double* q, ts_deflection* out) {
  int n = m->n;
  memset(out, 0, sizeof *out);
  // gears: dq = -tau / k, d = J_v dq
  double G[TS_MAX_DOF], te[TS_MAX_DOF], J[6 * TS_MAX_DOF], dq[TS_MAX_DOF];
  int any_gear = 0;
  for (int i = 0; i < n; i++) any_gear |= gear_stiffness(&m->joints[i]) > 0;
  double dg[3] = {0, 0, 0}, dt[3] = {0, 0, 0};
  if (any_gear) {
    ts_dyn_gravity(m, w, G, q);
    ts_dyn_external(m, w, te, q, NULL);
    ts_dyn_jacobian(m, w, J, q);
    for (int i = 0; i < n; i++) {
      double k = gear_stiffness(&m->joints[i]);
      dq[i] = k > 0 ? -(G[i] + te[i]) / k : 0.0;
    }
    for (int r = 0; r < 3; r++) {
      for (int i = 0; i < n; i++) dg[r] += J[r * n + i] * dq[i];
    }
  }
  // tubes
  int any_tube = 0;
  for (int i = 0; i < n; i++) any_tube |= m->joints[i].shape == TS_SHAPE_TUBE;
  if (any_tube) {
    double RL[TS_MAX_DOF + 1][9], pL[TS_MAX_DOF + 1][3], cb[TS_MAX_DOF][3];
    for (int i = 0; i <= n; i++) ts_dyn_link_pose(m, w, RL[i], pL[i], i, q);
    // each body's COM in the base frame: F = L Y^-1, c = p_F + R_F h / mass
    for (int i = 0; i < n; i++) {
      const ts_joint_derived* dv = &m->joints[i].dv;
      double RF[9], t[3], hc[3] = {0, 0, 0};
      for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++) {
          RF[3 * r + c] = RL[i][3 * r] * dv->Y_R[3 * c] + RL[i][3 * r + 1] * dv->Y_R[3 * c + 1] +
                          RL[i][3 * r + 2] * dv->Y_R[3 * c + 2];
        }
      }
      ts_m3_mulv(t, RF, dv->Y_p);
      if (dv->mass > 0) {
        double hm[3] = {dv->h[0] / dv->mass, dv->h[1] / dv->mass, dv->h[2] / dv->mass};
        ts_m3_mulv(hc, RF, hm);
      }
      for (int k = 0; k < 3; k++) cb[i][k] = pL[i][k] - t[k] + hc[k];
    }
    // the external wrench at the tool point: the surroundings push back with -f, -n
    double fe[3] = {0, 0, 0}, ne[3] = {0, 0, 0};
    if (m->external.given) {
      if (m->external.frame == TS_EXT_TOOL) {
        ts_m3_mulv(fe, RL[n], m->external.force);
        ts_m3_mulv(ne, RL[n], m->external.moment);
      } else {
        memcpy(fe, m->external.force, sizeof fe);
        memcpy(ne, m->external.moment, sizeof ne);
      }
      for (int k = 0; k < 3; k++) fe[k] = -fe[k], ne[k] = -ne[k];
    }
    const double* g = m->gravity;
    for (int i = 0; i < n; i++) {
      const ts_joint* j = &m->joints[i];
      const ts_joint_derived* dv = &j->dv;
      if (j->shape != TS_SHAPE_TUBE || !(dv->bending > 0) || !(dv->length > 0)) continue;
      double P0[3], P1[3], e[3], L = dv->length, EI = dv->bending;
      ts_m3_mulv(P0, RL[i], dv->seg0);
      ts_m3_mulv(P1, RL[i], dv->seg1);
      for (int k = 0; k < 3; k++) {
        P0[k] += pL[i][k], P1[k] += pL[i][k];
        e[k] = (P1[k] - P0[k]) / L;
      }
      double th[3] = {0, 0, 0}, de[3] = {0, 0, 0}, P[3], c[3];
      // own weight, uniform along the tube
      double wl[3], ew[3];
      for (int k = 0; k < 3; k++) wl[k] = dv->tube_mass * g[k] / L;
      ts_v3_cross(ew, e, wl);
      double we = ts_v3_dot(wl, e);
      for (int k = 0; k < 3; k++) {
        th[k] += ew[k] * L * L * L / (6.0 * EI);
        de[k] += (wl[k] - we * e[k]) * L * L * L * L / (8.0 * EI);
      }
      // the bodies mounted on it
      for (int a = 0; a < j->n_add; a++) {
        ts_m3_mulv(c, RL[i], j->add[a].com);
        for (int k = 0; k < 3; k++) c[k] += pL[i][k], P[k] = j->add[a].mass * g[k];
        point_load(th, de, P0, e, L, EI, c, P, NULL);
      }
      // the next joint's actuator: on its axis at this frame's origin (dh) or at its joint's
      // origin, the segment's end (mdh, origin)
      if (i + 1 < n) {
        double ma = ts_joint_carried_mass(&m->joints[i + 1]);
        const double* at = m->joints[i + 1].kin == TS_KIN_DH ? pL[i] : P1;
        for (int k = 0; k < 3; k++) P[k] = ma * g[k];
        if (ma > 0) point_load(th, de, P0, e, L, EI, at, P, NULL);
      } else if (m->payload.mass > 0) {
        ts_m3_mulv(c, RL[n], m->payload.com);
        for (int k = 0; k < 3; k++) c[k] += pL[n][k], P[k] = m->payload.mass * g[k];
        point_load(th, de, P0, e, L, EI, c, P, NULL);
      }
      // the bodies beyond, and the external wrench at the tool point
      for (int b = i + 1; b < n; b++) {
        for (int k = 0; k < 3; k++) P[k] = m->joints[b].dv.mass * g[k];
        point_load(th, de, P0, e, L, EI, cb[b], P, NULL);
      }
      if (m->external.given) point_load(th, de, P0, e, L, EI, pL[n], fe, ne);
      // at the tool point: the end's displacement and its rotation about the end
      double arm[3], ta[3];
      for (int k = 0; k < 3; k++) arm[k] = pL[n][k] - P1[k];
      ts_v3_cross(ta, th, arm);
      for (int k = 0; k < 3; k++) dt[k] += de[k] + ta[k];
    }
  }
  for (int k = 0; k < 3; k++) out->d[k] = dg[k] + dt[k];
  out->norm = ts_v3_norm(out->d);
  out->gears = ts_v3_norm(dg);
  out->tubes = ts_v3_norm(dt);
}
