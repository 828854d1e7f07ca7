// torquesize: model lifetime and the derivation of fixed transforms and effective bodies.
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model_check.h"
#include "spatial.h"
#include "torquesize/model.h"

static void joint_defaults(ts_joint* j) {
  memset(j, 0, sizeof *j);
  j->type = TS_JOINT_REVOLUTE;
  j->kin = TS_KIN_DH;
  j->axis[2] = 1.0;
  j->shape = TS_SHAPE_NONE;
  j->density = NAN;
  j->act.peak = NAN;
  j->act.continuous = NAN;
  j->act.max_speed = NAN;
  j->act.gear_ratio = 1.0;
  j->act.efficiency = 1.0;
  ts_drivetrain_defaults(&j->train);
  j->range[0] = j->range[1] = NAN;
}

ts_model* ts_model_create(int n) {
  if (n < 1 || n > TS_MAX_DOF) return NULL;
  ts_model* m = calloc(1, sizeof *m);
  if (!m) return NULL;
  m->joints = calloc((size_t)n, sizeof *m->joints);
  if (!m->joints) {
    free(m);
    return NULL;
  }
  m->n = n;
  strcpy(m->name, "model");
  m->gravity[2] = -9.81;
  ts_bus_defaults(&m->bus);
  for (int i = 0; i < n; i++) joint_defaults(&m->joints[i]);
  return m;
}

void ts_model_destroy(ts_model* m) {
  if (!m) return;
  free(m->joints);
  free(m->source);
  free(m->warnings);
  free(m->overlay);
  free(m);
}

static char* dup_or_null(const char* s, int* fail) {
  if (!s) return NULL;
  size_t len = strlen(s) + 1;
  char* d = malloc(len);
  if (!d) {
    *fail = 1;
    return NULL;
  }
  memcpy(d, s, len);
  return d;
}

ts_model* ts_model_clone(const ts_model* m) {
  if (!m) return NULL;
  ts_model* c = ts_model_create(m->n);
  if (!c) return NULL;
  ts_joint* joints = c->joints;
  *c = *m;
  c->joints = joints;
  memcpy(c->joints, m->joints, (size_t)m->n * sizeof *m->joints);
  int fail = 0;
  c->source = dup_or_null(m->source, &fail);
  c->warnings = dup_or_null(m->warnings, &fail);
  c->overlay = dup_or_null(m->overlay, &fail);
  if (fail) {
    ts_model_destroy(c);
    return NULL;
  }
  return c;
}

ts_status ts_model_assign(ts_model* dst, const ts_model* src) {
  if (!dst || !src || dst->n != src->n) return TS_ERR_USAGE;
  ts_joint* joints = dst->joints;
  char *source = dst->source, *warnings = dst->warnings, *overlay = dst->overlay;
  *dst = *src;
  dst->joints = joints;
  dst->source = source;
  dst->warnings = warnings;
  dst->overlay = overlay;
  memcpy(joints, src->joints, (size_t)src->n * sizeof *joints);
  return TS_OK;
}

int ts_model_joint_index(const ts_model* m, const char* name) {
  for (int i = 0; i < m->n; i++) {
    if (strcmp(m->joints[i].name, name) == 0) return i;
  }
  return -1;
}

double ts_joint_carried_mass(const ts_joint* j) {
  const ts_drivetrain* t = &j->train;
  return j->act.mass + t->gear.mass + t->motor.mass + t->brake.mass;
}

const char* ts_ext_frame_name(ts_ext_frame f) {
  switch (f) {
    case TS_EXT_BASE: return "base";
    case TS_EXT_TOOL: return "tool";
    default: return NULL;
  }
}

const char* ts_joint_effort_unit(ts_joint_type t) { return t == TS_JOINT_PRISMATIC ? "N" : "N*m"; }

// nominal material values (README "Link geometry" names the sources)
static const struct {
  const char* name;
  double density, youngs_modulus;
} k_materials[] = {
    {"aluminium", 2700.0, 68.9e9},  // 6061-T6
    {"steel", 7850.0, 210e9},       // structural steel, EN 1993-1-1 3.2.6
    {"carbon", 1600.0, 130e9},      // standard-grade carbon/epoxy, unidirectional, 60 % fibre
};

const char* ts_material_name(ts_material mat) {
  if (mat == TS_MAT_CUSTOM) return "custom";
  if ((int)mat < 0 || (int)mat >= TS_MAT_CUSTOM) return NULL;
  return k_materials[mat].name;
}

ts_material ts_material_parse(const char* name) {
  for (int i = 0; name && i < TS_MAT_CUSTOM; i++) {
    if (strcmp(name, k_materials[i].name) == 0) return (ts_material)i;
  }
  if (name && strcmp(name, "aluminum") == 0) return TS_MAT_ALUMINIUM;  // the US spelling
  return TS_MAT_COUNT;
}

ts_status ts_material_props(ts_material mat, double* density, double* youngs_modulus) {
  if ((int)mat < 0 || (int)mat >= TS_MAT_CUSTOM) return TS_ERR_USAGE;
  if (density) *density = k_materials[mat].density;
  if (youngs_modulus) *youngs_modulus = k_materials[mat].youngs_modulus;
  return TS_OK;
}

//------------------------------------------------------------------------------------------------
// Derivation
//------------------------------------------------------------------------------------------------

// a joint's transform split as T = A * motion * B, motion about / along `axis` of the A frame
typedef struct split {
  double A_R[9], A_p[3], axis[3], B_R[9], B_p[3];
} split;

static void split_joint(split* s, const ts_joint* j) {
  double Rz[9], Rx[9];
  switch (j->kin) {
    case TS_KIN_DH:
      // T = Rz(theta + q) Tz(d) Tx(a) Rx(alpha) = Rz(q) [Rz(theta) Tz(d) Tx(a) Rx(alpha)]
      ts_m3_identity(s->A_R);
      memset(s->A_p, 0, sizeof s->A_p);
      ts_m3_rotz(Rz, j->theta);
      ts_m3_rotx(Rx, j->alpha);
      ts_m3_mul(s->B_R, Rz, Rx);
      s->B_p[0] = j->a * cos(j->theta);
      s->B_p[1] = j->a * sin(j->theta);
      s->B_p[2] = j->d;
      s->axis[0] = 0, s->axis[1] = 0, s->axis[2] = 1;
      break;
    case TS_KIN_MDH:
      // T = [Rx(alpha) Tx(a)] Rz(q) [Rz(theta) Tz(d)]
      ts_m3_rotx(s->A_R, j->alpha);
      s->A_p[0] = j->a, s->A_p[1] = 0, s->A_p[2] = 0;
      ts_m3_rotz(s->B_R, j->theta);
      s->B_p[0] = 0, s->B_p[1] = 0, s->B_p[2] = j->d;
      s->axis[0] = 0, s->axis[1] = 0, s->axis[2] = 1;
      break;
    default: {
      // T = Txyz Rz(yaw) Ry(pitch) Rx(roll) R(axis, q)
      ts_m3_rpy(s->A_R, j->rpy);
      memcpy(s->A_p, j->xyz, sizeof s->A_p);
      ts_m3_identity(s->B_R);
      memset(s->B_p, 0, sizeof s->B_p);
      ts_v3_unit(s->axis, j->axis);
      break;
    }
  }
}

// a rotation Q whose third column is the unit vector u (so that Q e_z = u); identity for u = z
static void frame_from_axis(double Q[9], const double u[3]) {
  if (u[0] == 0.0 && u[1] == 0.0 && u[2] > 0.0) {
    ts_m3_identity(Q);
    return;
  }
  // e1 is perpendicular to u, built from the coordinate axis least aligned with u
  double ref[3] = {0, 0, 0};
  int k = 0;
  for (int i = 1; i < 3; i++) {
    if (fabs(u[i]) < fabs(u[k])) k = i;
  }
  ref[k] = 1.0;
  double e1[3], e2[3];
  ts_v3_cross(e1, ref, u);
  double n1 = ts_v3_norm(e1);
  for (int i = 0; i < 3; i++) e1[i] /= n1;
  ts_v3_cross(e2, u, e1);
  for (int i = 0; i < 3; i++) {
    Q[3 * i] = e1[i];
    Q[3 * i + 1] = e2[i];
    Q[3 * i + 2] = u[i];
  }
}

static ts_status fail(char* err, size_t err_sz, const ts_model* m, const ts_joint* j,
                      const char* fmt, ...) {
  if (err && err_sz) {
    char msg[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    const char* src = m->source ? m->source : "<model>";
    if (j && j->line > 0 && j->col > 0) {
      snprintf(err, err_sz, "%s:%d:%d: error: joint '%s': %s", src, j->line, j->col, j->name, msg);
    } else if (j && j->line > 0) {
      snprintf(err, err_sz, "%s:%d: error: joint '%s': %s", src, j->line, j->name, msg);
    } else if (j) {
      snprintf(err, err_sz, "%s: error: joint '%s': %s", src, j->name, msg);
    } else {
      snprintf(err, err_sz, "%s: error: %s", src, msg);
    }
  }
  return TS_ERR_INPUT;
}

// add a rigid body (m, COM c, inertia Ic about the COM, all in frame F) to (mass, h, I_o)
static void body_add(double* mass, double h[3], double I_o[9], double m, const double c[3],
                     const double Ic6[6]) {
  double Ic[9];
  ts_m3_from_inertia6(Ic, Ic6);
  // parallel axis: I_o = Ic + m (|c|^2 1 - c c')
  double cc = ts_v3_dot(c, c);
  for (int i = 0; i < 3; i++) {
    for (int k = 0; k < 3; k++) I_o[3 * i + k] += Ic[3 * i + k] - m * c[i] * c[k];
    I_o[4 * i] += m * cc;
    h[i] += m * c[i];
  }
  *mass += m;
}

// the inverse of body_add for one body: (mass, h, I_o about the origin) -> mass, COM, inertia
// about the COM (a massless body keeps its inertia about the origin, its COM at the origin)
static void inertial_from_origin(ts_inertial* out, double mass, const double h[3],
                                 const double I_o[9]) {
  double c[3] = {0, 0, 0};
  if (mass > 0) {
    for (int k = 0; k < 3; k++) c[k] = h[k] / mass;
  }
  double Ic[9];
  double cc = ts_v3_dot(c, c);
  for (int i = 0; i < 3; i++) {
    for (int k = 0; k < 3; k++) Ic[3 * i + k] = I_o[3 * i + k] + mass * c[i] * c[k];
    Ic[4 * i] -= mass * cc;
  }
  out->mass = mass;
  memcpy(out->com, c, sizeof c);
  out->inertia[0] = Ic[0], out->inertia[1] = Ic[4], out->inertia[2] = Ic[8];
  out->inertia[3] = Ic[1], out->inertia[4] = Ic[2], out->inertia[5] = Ic[5];
}

static const double k_pi = 3.14159265358979323846;

// a hollow tube along the segment seg0 -> seg1 (see ts_tube in model.h): its inertial parameters
// (link frame) and its bending stiffness E I
static void tube_inertial(ts_inertial* out, double* EI, const ts_tube* t, const double seg0[3],
                          const double seg1[3]) {
  double u[3], e[3];
  for (int k = 0; k < 3; k++) u[k] = seg1[k] - seg0[k];
  double L = ts_v3_norm(u);
  for (int k = 0; k < 3; k++) e[k] = u[k] / L;
  double ro = 0.5 * t->outer_diameter, ri = ro - t->wall;
  if (ri < 0) ri = 0;
  double r2 = ro * ro + ri * ri;
  double mass = t->density * k_pi * (ro * ro - ri * ri) * L;
  double Ia = 0.5 * mass * r2;                   // about the tube's axis
  double It = mass * (3.0 * r2 + L * L) / 12.0;  // across it, through the COM
  // I = It 1 + (Ia - It) e e'
  double d = Ia - It;
  out->mass = mass;
  for (int k = 0; k < 3; k++) out->com[k] = 0.5 * (seg0[k] + seg1[k]);
  out->inertia[0] = It + d * e[0] * e[0];
  out->inertia[1] = It + d * e[1] * e[1];
  out->inertia[2] = It + d * e[2] * e[2];
  out->inertia[3] = d * e[0] * e[1];
  out->inertia[4] = d * e[0] * e[2];
  out->inertia[5] = d * e[1] * e[2];
  *EI = t->youngs_modulus * 0.25 * k_pi * (ro * ro * ro * ro - ri * ri * ri * ri);
}

// eigenvalues (ascending) of the symmetric inertia [ixx ixy ixz; ixy iyy iyz; ixz iyz izz] by
// cyclic Jacobi rotations
static void inertia_eig(double ev[3], const double in[6]) {
  double a[3][3] = {{in[0], in[3], in[4]}, {in[3], in[1], in[5]}, {in[4], in[5], in[2]}};
  for (int sweep = 0; sweep < 64; sweep++) {
    double off = fabs(a[0][1]) + fabs(a[0][2]) + fabs(a[1][2]);
    if (off == 0.0) break;
    for (int p = 0; p < 2; p++) {
      for (int q = p + 1; q < 3; q++) {
        if (a[p][q] == 0.0) continue;
        // rotation J in the (p, q) plane zeroing a[p][q]: a <- J' a J
        double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        double t = 1.0 / (fabs(theta) + sqrt(theta * theta + 1.0));
        if (theta < 0) t = -t;
        double c = 1.0 / sqrt(t * t + 1.0), s = t * c;
        double b[3][3];
        for (int i = 0; i < 3; i++) {
          for (int j = 0; j < 3; j++) b[i][j] = a[i][j];
        }
        for (int k = 0; k < 3; k++) {
          b[k][p] = c * a[k][p] - s * a[k][q];
          b[k][q] = s * a[k][p] + c * a[k][q];
        }
        for (int k = 0; k < 3; k++) {
          a[p][k] = c * b[p][k] - s * b[q][k];
          a[q][k] = s * b[p][k] + c * b[q][k];
          if (k != p && k != q) a[k][p] = b[k][p], a[k][q] = b[k][q];
        }
        a[p][q] = a[q][p] = 0.0;
      }
    }
  }
  ev[0] = a[0][0], ev[1] = a[1][1], ev[2] = a[2][2];
  // sort ascending
  for (int i = 0; i < 2; i++) {
    for (int j = 0; j < 2 - i; j++) {
      if (ev[j] > ev[j + 1]) {
        double tmp = ev[j];
        ev[j] = ev[j + 1];
        ev[j + 1] = tmp;
      }
    }
  }
}

int ts_inertia_classify(const double in[6], double mass, double ev[3]) {
  inertia_eig(ev, in);
  double tol = 1e-9 * (fabs(in[0]) + fabs(in[1]) + fabs(in[2]));
  if (ev[0] < -tol) return -1;
  if (mass > 0 && ev[2] > ev[0] + ev[1] + tol) return 1;
  return 0;
}

static int all_finite(const double* v, int k) {
  for (int i = 0; i < k; i++) {
    if (!isfinite(v[i])) return 0;
  }
  return 1;
}

// a limit is absent (NAN) or a positive finite number
static int limit_ok(double v) { return isnan(v) || (v > 0 && isfinite(v)); }

// the physical rules of SPEC.md that an edited model (a sweep, the optimiser) must still meet;
// the loader checks the same with file positions first
static ts_status check_joint(const ts_model* m, const ts_joint* j, char* err, size_t err_sz) {
  const ts_actuator* a = &j->act;
  double kin[4] = {j->a, j->alpha, j->d, j->theta};
  if (!all_finite(kin, 4) || !all_finite(j->xyz, 3) || !all_finite(j->rpy, 3) ||
      !all_finite(j->axis, 3) || !all_finite(j->link.com, 3) || !all_finite(j->link.inertia, 6)) {
    return fail(err, err_sz, m, j, "a kinematic or inertial value is not finite");
  }
  if (j->kin == TS_KIN_ORIGIN && j->axis[0] == 0 && j->axis[1] == 0 && j->axis[2] == 0) {
    return fail(err, err_sz, m, j, "the joint axis is zero");
  }
  if (!(j->link.mass >= 0 && isfinite(j->link.mass)) || !(a->mass >= 0 && isfinite(a->mass))) {
    return fail(err, err_sz, m, j, "a mass must be finite and >= 0");
  }
  if (!isnan(j->density) && !(j->density > 0 && isfinite(j->density))) {
    return fail(err, err_sz, m, j, "density must be positive");
  }
  if (j->shape == TS_SHAPE_TUBE) {
    const ts_tube* t = &j->tube;
    if (!(t->outer_diameter > 0 && isfinite(t->outer_diameter))) {
      return fail(err, err_sz, m, j, "the tube's outer_diameter must be positive, got %g",
                  t->outer_diameter);
    }
    if (!(t->wall > 0 && t->wall <= 0.5 * t->outer_diameter)) {
      return fail(err, err_sz, m, j,
                  "the tube's wall %g must be positive and at most half its outer_diameter %g",
                  t->wall, t->outer_diameter);
    }
    if (!(t->density > 0 && isfinite(t->density)) ||
        !(t->youngs_modulus > 0 && isfinite(t->youngs_modulus))) {
      return fail(err, err_sz, m, j, "the tube's density and youngs_modulus must be positive");
    }
  }
  if (j->n_add < 0 || j->n_add > TS_ADD_MAX) {
    return fail(err, err_sz, m, j, "a link carries 0 to %d added bodies", TS_ADD_MAX);
  }
  for (int k = 0; k < j->n_add; k++) {
    const ts_inertial* b = &j->add[k];
    if (!(b->mass >= 0 && isfinite(b->mass)) || !all_finite(b->com, 3) ||
        !all_finite(b->inertia, 6)) {
      return fail(err, err_sz, m, j, "added body %d: its mass must be >= 0 and its values finite",
                  k + 1);
    }
  }
  if (!(j->viscous >= 0 && j->coulomb >= 0 && j->stiffness >= 0) || !all_finite(&j->viscous, 1) ||
      !all_finite(&j->coulomb, 1) || !all_finite(&j->stiffness, 1) || !isfinite(j->rest)) {
    return fail(err, err_sz, m, j, "friction and spring values must be finite and >= 0");
  }
  if (!limit_ok(a->peak) || !limit_ok(a->continuous) || !limit_ok(a->max_speed)) {
    return fail(err, err_sz, m, j, "a limit (peak, continuous, max_speed) must be positive");
  }
  if (!(a->efficiency > 0 && a->efficiency <= 1)) {
    return fail(err, err_sz, m, j, "efficiency must be in (0, 1]");
  }
  if (!(a->gear_ratio > 0 && isfinite(a->gear_ratio)) ||
      !(a->rotor_inertia >= 0 && isfinite(a->rotor_inertia))) {
    return fail(err, err_sz, m, j, "gear_ratio must be > 0 and rotor_inertia >= 0");
  }
  if (a->n_envelope < 0 || a->n_envelope > TS_ENVELOPE_MAX || a->n_envelope == 1) {
    return fail(err, err_sz, m, j, "an envelope needs 2 to %d points", TS_ENVELOPE_MAX);
  }
  for (int k = 0; k < a->n_envelope; k++) {
    const double* e = a->envelope[k];
    if (!all_finite(e, 2) || e[0] < 0 || e[1] < 0 || (k > 0 && !(e[0] > a->envelope[k - 1][0]))) {
      return fail(err, err_sz, m, j, "envelope speeds must increase from >= 0, torques be >= 0");
    }
  }
  return TS_OK;
}

// a rating is absent (NAN) or a positive finite number
static int rating_ok(double v) { return limit_ok(v); }

static int nonneg_ok(double v) { return v >= 0 && isfinite(v); }

// the drive train's rules (the loader checks them first, with file positions)
static ts_status check_train(const ts_model* m, const ts_joint* j, char* err, size_t err_sz) {
  const ts_drivetrain* t = &j->train;
  const ts_gear* g = &t->gear;
  if (g->type != TS_GEAR_NONE) {
    if (!(g->ratio > 0 && isfinite(g->ratio))) {
      return fail(err, err_sz, m, j, "gear.ratio must be positive, got %g", g->ratio);
    }
    if (!(g->efficiency > 0 && g->efficiency <= 1)) {
      return fail(err, err_sz, m, j, "gear.efficiency must be in (0, 1], got %g", g->efficiency);
    }
    for (int k = 0; k < g->n_efficiency; k++) {
      const double* e = g->efficiency_curve[k];
      if (!(e[1] > 0 && e[1] <= 1) || !(e[0] >= 0 && isfinite(e[0])) ||
          (k > 0 && !(e[0] > g->efficiency_curve[k - 1][0]))) {
        return fail(err, err_sz, m, j,
                    "gear.efficiency curve: speeds must increase from >= 0, efficiencies be in "
                    "(0, 1]");
      }
    }
    double r[] = {
        g->stiffness,       g->rated_torque,           g->rated_input_speed,    g->rated_life,
        g->life_exponent,   g->repeated_peak,          g->average_torque_limit, g->momentary_peak,
        g->max_input_speed, g->max_average_input_speed};
    for (size_t k = 0; k < sizeof r / sizeof r[0]; k++) {
      if (!rating_ok(r[k])) return fail(err, err_sz, m, j, "a gear rating must be positive");
    }
    if (!nonneg_ok(g->input_inertia) || !nonneg_ok(g->mass)) {
      return fail(err, err_sz, m, j, "gear input_inertia and mass must be >= 0");
    }
  }
  const ts_bearing* b = &t->bearing;
  if (!isfinite(b->offset) || !rating_ok(b->max_tilting_moment) || !rating_ok(b->max_axial_load) ||
      !rating_ok(b->max_radial_load)) {
    return fail(err, err_sz, m, j, "bearing ratings must be positive and its offset finite");
  }
  const ts_motor* mo = &t->motor;
  double r[] = {mo->torque_constant,    mo->back_emf_constant,     mo->resistance,
                mo->continuous_torque,  mo->peak_torque,           mo->max_speed,
                mo->thermal_resistance, mo->thermal_time_constant, mo->max_winding_temperature};
  for (size_t k = 0; k < sizeof r / sizeof r[0]; k++) {
    if (!rating_ok(r[k])) return fail(err, err_sz, m, j, "a motor rating must be positive");
  }
  if (!nonneg_ok(mo->inductance) || !nonneg_ok(mo->rotor_inertia) || !nonneg_ok(mo->mass) ||
      !nonneg_ok(t->brake.inertia) || !nonneg_ok(t->brake.mass)) {
    return fail(err, err_sz, m, j, "inductances, inertias and masses must be >= 0");
  }
  if (!rating_ok(t->brake.holding_torque) || !rating_ok(t->brake.engage_time) ||
      !rating_ok(t->drive.bus_voltage) || !rating_ok(t->drive.peak_current) ||
      !rating_ok(t->drive.continuous_current)) {
    return fail(err, err_sz, m, j, "brake and drive ratings must be positive");
  }
  if (!isnan(j->range[0]) &&
      !(isfinite(j->range[0]) && isfinite(j->range[1]) && j->range[0] < j->range[1])) {
    return fail(err, err_sz, m, j, "range must be [lo, hi] with lo < hi");
  }
  return TS_OK;
}

// where a gear, motor or brake is given, the lumped actuator's ratio, input-side inertia and
// efficiency come from them
static void derive_actuator(ts_joint* j) {
  const ts_drivetrain* t = &j->train;
  if (t->gear.type != TS_GEAR_NONE) {
    j->act.gear_ratio = t->gear.ratio;
    j->act.has_gear_ratio = 1;
    j->act.efficiency = t->gear.n_efficiency ? ts_gear_efficiency(&t->gear, 0) : t->gear.efficiency;
  }
  if (t->gear.type != TS_GEAR_NONE || t->motor.given || t->brake.given) {
    j->act.rotor_inertia = t->motor.rotor_inertia + t->gear.input_inertia + t->brake.inertia;
  }
}

// origin of the joint frame of s at q = 0, in the previous link frame: A_p + A_R B_p
static void origin_at_zero(double p[3], const split* s) {
  ts_m3_mulv(p, s->A_R, s->B_p);
  for (int k = 0; k < 3; k++) p[k] += s->A_p[k];
}

ts_status ts_model_update(ts_model* m, char* err, size_t err_sz) {
  if (m->n < 1 || m->n > TS_MAX_DOF) {
    return fail(err, err_sz, m, NULL, "a model needs 1 to %d joints, not %d", TS_MAX_DOF, m->n);
  }
  if (!(m->payload.mass >= 0)) {
    return fail(err, err_sz, m, NULL, "the payload mass must be >= 0, got %g", m->payload.mass);
  }
  const ts_bus* bus = &m->bus;
  if (!rating_ok(bus->voltage) || !rating_ok(bus->capacitance) || !rating_ok(bus->max_voltage)) {
    return fail(err, err_sz, m, NULL, "bus values must be positive");
  }
  for (int i = -1; i < m->n && !isnan(bus->max_voltage); i++) {
    double V = i < 0 ? bus->voltage : m->joints[i].train.drive.bus_voltage;
    if (!isnan(V) && !(bus->max_voltage > V)) {
      return fail(err, err_sz, m, i < 0 ? NULL : &m->joints[i],
                  "bus.max_voltage %g must be above the bus voltage %g", bus->max_voltage, V);
    }
  }
  if (!isfinite(m->payload.mass) || !all_finite(m->payload.com, 3) ||
      !all_finite(m->payload.inertia, 6) || !all_finite(m->gravity, 3) ||
      !all_finite(m->tool_xyz, 3) || !all_finite(m->tool_rpy, 3)) {
    return fail(err, err_sz, m, NULL, "payload, gravity and tool values must be finite");
  }
  split sp[TS_MAX_DOF];
  double Q[TS_MAX_DOF][9];
  for (int i = 0; i < m->n; i++) {
    ts_joint* j = &m->joints[i];
    ts_status st = check_train(m, j, err, err_sz);
    if (st != TS_OK) return st;
    derive_actuator(j);
    st = check_joint(m, j, err, err_sz);
    if (st != TS_OK) return st;
    split_joint(&sp[i], j);
    frame_from_axis(Q[i], sp[i].axis);
  }

  for (int i = 0; i < m->n; i++) {
    ts_joint* j = &m->joints[i];
    ts_joint_derived* dv = &j->dv;
    const split* s = &sp[i];

    // Y_i = Q_i' B_i, so that L_i = F_i Y_i; X_i = Y_(i-1) A_i Q_i (Y_(-1) = identity)
    ts_m3_tmul(dv->Y_R, Q[i], s->B_R);
    ts_m3_tmulv(dv->Y_p, Q[i], s->B_p);
    double YA_R[9], YA_p[3];
    if (i == 0) {
      memcpy(YA_R, s->A_R, sizeof YA_R);
      memcpy(YA_p, s->A_p, sizeof YA_p);
    } else {
      const ts_joint_derived* prev = &m->joints[i - 1].dv;
      ts_m3_mul(YA_R, prev->Y_R, s->A_R);
      ts_m3_mulv(YA_p, prev->Y_R, s->A_p);
      for (int k = 0; k < 3; k++) YA_p[k] += prev->Y_p[k];
    }
    ts_m3_mul(dv->X_R, YA_R, Q[i]);
    memcpy(dv->X_p, YA_p, sizeof YA_p);

    // the link segment, in the link frame at q = 0
    if (j->kin == TS_KIN_DH) {
      // from the previous frame's origin (B^-1 applied to 0) to this frame's origin
      double t[3];
      ts_m3_tmulv(t, s->B_R, s->B_p);
      for (int k = 0; k < 3; k++) dv->seg0[k] = -t[k], dv->seg1[k] = 0.0;
    } else {
      // from this joint's origin to the next joint's origin (A_p + A_R B_p; 0 for a dh joint,
      // whose axis passes through this frame's origin) or to the tool frame's origin
      memset(dv->seg0, 0, sizeof dv->seg0);
      if (i + 1 < m->n) {
        if (m->joints[i + 1].kin == TS_KIN_DH) {
          memset(dv->seg1, 0, sizeof dv->seg1);
        } else {
          origin_at_zero(dv->seg1, &sp[i + 1]);
        }
      } else {
        memcpy(dv->seg1, m->tool_xyz, sizeof dv->seg1);
      }
    }
    double u[3];
    for (int k = 0; k < 3; k++) u[k] = dv->seg1[k] - dv->seg0[k];
    dv->length = ts_v3_norm(u);

    // the link's own inertial parameters
    dv->link = j->link;
    dv->tube_mass = 0, dv->bending = 0;
    if (j->shape != TS_SHAPE_NONE && !(dv->length > 1e-12)) {
      return fail(err, err_sz, m, j,
                  "%s: %s needs a link segment of non-zero length (this one is 0)",
                  j->shape == TS_SHAPE_TUBE ? "tube" : "shape",
                  j->shape == TS_SHAPE_ROD    ? "rod"
                  : j->shape == TS_SHAPE_TUBE ? "a tube"
                                              : "point");
    }
    if (j->shape == TS_SHAPE_TUBE) {
      tube_inertial(&dv->link, &dv->bending, &j->tube, dv->seg0, dv->seg1);
      dv->tube_mass = dv->link.mass;
    } else if (j->shape != TS_SHAPE_NONE) {
      if (!isnan(j->density)) dv->link.mass = j->density * dv->length;
      double L = dv->length, mass = dv->link.mass;
      memset(dv->link.inertia, 0, sizeof dv->link.inertia);
      if (j->shape == TS_SHAPE_POINT) {
        memcpy(dv->link.com, dv->seg1, sizeof dv->link.com);
      } else {
        // uniform rod: COM mid-segment, m L^2/12 (1 - e e') about the COM, e along the segment
        double e[3] = {0, 0, 0};
        if (L > 0) {
          for (int k = 0; k < 3; k++) e[k] = u[k] / L;
        }
        double I0 = mass * L * L / 12.0;
        for (int k = 0; k < 3; k++) dv->link.com[k] = 0.5 * (dv->seg0[k] + dv->seg1[k]);
        dv->link.inertia[0] = I0 * (1 - e[0] * e[0]);
        dv->link.inertia[1] = I0 * (1 - e[1] * e[1]);
        dv->link.inertia[2] = I0 * (1 - e[2] * e[2]);
        dv->link.inertia[3] = -I0 * e[0] * e[1];
        dv->link.inertia[4] = -I0 * e[0] * e[2];
        dv->link.inertia[5] = -I0 * e[1] * e[2];
      }
    }

    // the bodies mounted on the link join it
    if (j->n_add > 0) {
      double lm = 0, lh[3] = {0, 0, 0}, lI[9] = {0};
      body_add(&lm, lh, lI, dv->link.mass, dv->link.com, dv->link.inertia);
      for (int k = 0; k < j->n_add; k++) {
        body_add(&lm, lh, lI, j->add[k].mass, j->add[k].com, j->add[k].inertia);
      }
      inertial_from_origin(&dv->link, lm, lh, lI);
    }

    // effective body in the link frame: the link, the next joint's actuator, the payload
    double mass = 0, h[3] = {0, 0, 0}, I_o[9] = {0};
    body_add(&mass, h, I_o, dv->link.mass, dv->link.com, dv->link.inertia);
    if (i + 1 < m->n && ts_joint_carried_mass(&m->joints[i + 1]) > 0) {
      // dh: on the next joint's axis at this frame's origin; mdh / origin: at the next joint
      // frame's origin
      static const double zero6[6] = {0};
      double at[3] = {0, 0, 0};
      if (m->joints[i + 1].kin != TS_KIN_DH) origin_at_zero(at, &sp[i + 1]);
      body_add(&mass, h, I_o, ts_joint_carried_mass(&m->joints[i + 1]), at, zero6);
    }
    if (i + 1 == m->n &&
        m->payload.mass + m->payload.inertia[0] + m->payload.inertia[1] + m->payload.inertia[2] >
            0) {
      // the payload is given in the tool frame: move its COM and inertia into the link frame
      double Rt[9], c[3], Ic[9], RIR[9], I6[6];
      ts_m3_rpy(Rt, m->tool_rpy);
      ts_m3_mulv(c, Rt, m->payload.com);
      for (int k = 0; k < 3; k++) c[k] += m->tool_xyz[k];
      ts_m3_from_inertia6(Ic, m->payload.inertia);
      ts_m3_rotate_sym(RIR, Rt, Ic);
      I6[0] = RIR[0], I6[1] = RIR[4], I6[2] = RIR[8];
      I6[3] = RIR[1], I6[4] = RIR[2], I6[5] = RIR[5];
      body_add(&mass, h, I_o, m->payload.mass, c, I6);
    }
    // into the joint frame F_i, whose pose relative to L_i is Y^-1: L = F Y, so the link frame's
    // pose in F is (Y_R, Y_p)
    dv->mass = mass;
    ts_body_transform(dv->h, dv->I_o, mass, h, I_o, dv->Y_R, dv->Y_p);
  }
  return TS_OK;
}
