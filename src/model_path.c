// torquesize: numeric model fields by path (see path.h).
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "drivetrain_yaml.h"
#include "spatial.h"
#include "torquesize/path.h"

// flags of a field
enum {
  F_ANGLE = 1,       // an angle (rad)
  F_ANGLE_REV = 2,   // an angle when the joint is revolute (spring.rest)
  F_NOSHAPE = 4,     // ignored when the link has a shape (com, inertia)
  F_GEAR = 8,        // actuator.gear_ratio
  F_ENVELOPE = 16,   // first index below the joint's envelope size
  F_NODENSITY = 32,  // ignored when the link has a density (link.mass)
  F_DENSITY = 64,    // only where the link has a density
  F_TUBE = 128,      // only where the link is a tube
  F_PAYLOAD = 256,   // payload.mass: its inertia scales with it
  F_GEOM = 512,      // moves the tool for given joint positions (ts_path.geometry)
};

typedef struct field {
  const char* key;  // the path after "<joint>." (or from the start for model fields)
  size_t off;       // byte offset of element [0] ([0][0])
  int dim0, dim1;   // index ranges; 0 for no index
  int kin;          // required kinematics form, -1 for any
  int flags;
} field;

#define JOFF(member) offsetof(ts_joint, member)
#define MOFF(member) offsetof(ts_model, member)

static const field k_joint_fields[] = {
    {"dh.a", JOFF(a), 0, 0, TS_KIN_DH, 0},
    {"dh.alpha", JOFF(alpha), 0, 0, TS_KIN_DH, F_ANGLE},
    {"dh.d", JOFF(d), 0, 0, TS_KIN_DH, 0},
    {"dh.theta", JOFF(theta), 0, 0, TS_KIN_DH, F_ANGLE},
    {"mdh.a", JOFF(a), 0, 0, TS_KIN_MDH, 0},
    {"mdh.alpha", JOFF(alpha), 0, 0, TS_KIN_MDH, F_ANGLE},
    {"mdh.d", JOFF(d), 0, 0, TS_KIN_MDH, 0},
    {"mdh.theta", JOFF(theta), 0, 0, TS_KIN_MDH, F_ANGLE},
    {"origin.xyz", JOFF(xyz), 3, 0, TS_KIN_ORIGIN, 0},
    {"origin.rpy", JOFF(rpy), 3, 0, TS_KIN_ORIGIN, F_ANGLE},
    {"axis", JOFF(axis), 3, 0, TS_KIN_ORIGIN, F_GEOM},
    {"link.mass", JOFF(link.mass), 0, 0, -1, F_NODENSITY},
    {"link.com", JOFF(link.com), 3, 0, -1, F_NOSHAPE},
    {"link.inertia", JOFF(link.inertia), 6, 0, -1, F_NOSHAPE},
    {"link.density", JOFF(density), 0, 0, -1, F_DENSITY},
    {"outer_diameter", JOFF(tube.outer_diameter), 0, 0, -1, F_TUBE},
    {"wall", JOFF(tube.wall), 0, 0, -1, F_TUBE},
    {"spring.stiffness", JOFF(stiffness), 0, 0, -1, 0},
    {"spring.rest", JOFF(rest), 0, 0, -1, F_ANGLE_REV},
    {"friction.viscous", JOFF(viscous), 0, 0, -1, 0},
    {"friction.coulomb", JOFF(coulomb), 0, 0, -1, 0},
    {"actuator.peak", JOFF(act.peak), 0, 0, -1, 0},
    {"actuator.continuous", JOFF(act.continuous), 0, 0, -1, 0},
    {"actuator.max_speed", JOFF(act.max_speed), 0, 0, -1, 0},
    {"actuator.gear_ratio", JOFF(act.gear_ratio), 0, 0, -1, F_GEAR},
    {"actuator.rotor_inertia", JOFF(act.rotor_inertia), 0, 0, -1, 0},
    {"actuator.efficiency", JOFF(act.efficiency), 0, 0, -1, 0},
    {"actuator.mass", JOFF(act.mass), 0, 0, -1, 0},
    {"actuator.envelope", JOFF(act.envelope), TS_ENVELOPE_MAX, 2, -1, F_ENVELOPE},
};

static const field k_model_fields[] = {
    {"gravity", MOFF(gravity), 3, 0, -1, 0},
    {"payload.mass", MOFF(payload.mass), 0, 0, -1, F_PAYLOAD},
    {"payload.com", MOFF(payload.com), 3, 0, -1, 0},
    {"payload.inertia", MOFF(payload.inertia), 6, 0, -1, 0},
    {"tool.xyz", MOFF(tool_xyz), 3, 0, -1, F_GEOM},
    {"tool.rpy", MOFF(tool_rpy), 3, 0, -1, F_ANGLE | F_GEOM},
    {"external.force", MOFF(external.force), 3, 0, -1, 0},
    {"external.moment", MOFF(external.moment), 3, 0, -1, 0},
};

#define COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))

static ts_status failf(char* err, size_t err_sz, const char* fmt, ...) {
  if (err && err_sz) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, err_sz, fmt, ap);
    va_end(ap);
  }
  return TS_ERR_INPUT;
}

static const char k_rule_length[] =
    "the link is given by mass, com and inertia: its COM moves along the segment with the "
    "length and its inertia across the segment scales as the length squared";
static const char k_rule_add[] = "the bodies mounted on the link (add) move along the segment";
static const char k_rule_mass[] =
    "the link is given by mass, com and inertia: its inertia scales with its mass";
static const char k_rule_payload[] = "the payload's inertia scales with its mass";

static int all_zero(const double* v, int k) {
  for (int i = 0; i < k; i++) {
    if (v[i] != 0) return 0;
  }
  return 1;
}

static const char* kin_name(ts_kin_type k) {
  return k == TS_KIN_DH ? "dh" : k == TS_KIN_MDH ? "mdh" : "origin";
}

//------------------------------------------------------------------------------------------------
// Link segments
//------------------------------------------------------------------------------------------------

// the as-given doubles that span joint i's link segment: *k of them at v[0..k)
//   dh: (a, d) of the joint; mdh / origin: the next joint's (a, d) or xyz, or tool.xyz
// returns 0, or -1 (with *why) when the segment is zero by definition
static int segment_fields(ts_model* m, int i, double* v[3], int* k, const char** why) {
  ts_joint* j = &m->joints[i];
  *why = NULL;
  if (j->kin == TS_KIN_DH) {
    v[0] = &j->a, v[1] = &j->d, *k = 2;
    return 0;
  }
  if (i + 1 == m->n) {
    v[0] = &m->tool_xyz[0], v[1] = &m->tool_xyz[1], v[2] = &m->tool_xyz[2], *k = 3;
    return 0;
  }
  ts_joint* nx = &m->joints[i + 1];
  if (nx->kin == TS_KIN_MDH) {
    v[0] = &nx->a, v[1] = &nx->d, *k = 2;
    return 0;
  }
  if (nx->kin == TS_KIN_ORIGIN) {
    v[0] = &nx->xyz[0], v[1] = &nx->xyz[1], v[2] = &nx->xyz[2], *k = 3;
    return 0;
  }
  *why =
      "its segment ends at the next joint, a dh joint, whose axis passes through this frame's "
      "origin: the segment is zero by definition";
  return -1;
}

// |segment| from the as-given fields: sqrt(sum v^2)
static double segment_length(const double* const v[3], int k) {
  double s = 0;
  for (int i = 0; i < k; i++) s += *v[i] * *v[i];
  return sqrt(s);
}

//------------------------------------------------------------------------------------------------
// Parsing
//------------------------------------------------------------------------------------------------

// split "key[i][j]" into the key (copied to key) and up to two indices; returns the count of
// indices, or -1 when the text after the key is not a sequence of [digits]
static int split_indices(const char* s, char* key, size_t key_sz, int idx[2]) {
  size_t kl = strcspn(s, "[");
  if (kl + 1 > key_sz) return -1;
  memcpy(key, s, kl);
  key[kl] = 0;
  const char* p = s + kl;
  int n = 0;
  while (*p == '[') {
    if (n == 2) return -1;
    p++;
    if (*p < '0' || *p > '9') return -1;
    long v = 0;
    while (*p >= '0' && *p <= '9') {
      v = v * 10 + (*p - '0');
      if (v > 1000000) return -1;
      p++;
    }
    if (*p != ']') return -1;
    p++;
    idx[n++] = (int)v;
  }
  return *p ? -1 : n;
}

static void list_keys(char* out, size_t sz, const field* f, int nf, const char* extra) {
  size_t len = (size_t)snprintf(out, sz, "%s", extra);
  for (int i = 0; i < nf && len < sz; i++) {
    len += (size_t)snprintf(out + len, sz - len, "%s%s%s", len ? ", " : "", f[i].key,
                            f[i].dim0 ? "[k]" : "");
  }
}

static ts_status resolve_field(ts_path* p, const ts_model* m, const ts_joint* j, const field* f,
                               int nf, const char* tail, const char* extra, char* err,
                               size_t err_sz) {
  char key[TS_PATH_MAX];
  int idx[2] = {0, 0};
  int ni = split_indices(tail, key, sizeof key, idx);
  const field* hit = NULL;
  for (int i = 0; i < nf && ni >= 0; i++) {
    if (strcmp(f[i].key, key) == 0) hit = &f[i];
  }
  if (!hit) {
    char keys[1024];
    list_keys(keys, sizeof keys, f, nf, extra);
    return failf(err, err_sz, "unknown path '%s' (after the %s: %s)", p->text,
                 j ? "joint name" : "start", keys);
  }
  int want = hit->dim0 ? (hit->dim1 ? 2 : 1) : 0;
  if (ni != want) {
    if (want == 0) return failf(err, err_sz, "path '%s': %s takes no index", p->text, key);
    return failf(err, err_sz, "path '%s': %s needs %s", p->text, key,
                 want == 1 ? "an index [k]" : "two indices [k][l]");
  }
  int dim0 = hit->dim0;
  if (hit->flags & F_ENVELOPE) dim0 = j->act.n_envelope;
  if (want >= 1 && idx[0] >= dim0) {
    if (dim0 == 0) return failf(err, err_sz, "path '%s': the joint has no envelope", p->text);
    return failf(err, err_sz, "path '%s': index %d is out of range [0, %d]", p->text, idx[0],
                 dim0 - 1);
  }
  if (want == 2 && idx[1] >= hit->dim1) {
    return failf(err, err_sz, "path '%s': index %d is out of range [0, %d]", p->text, idx[1],
                 hit->dim1 - 1);
  }
  if (j) {
    if (hit->kin >= 0 && (int)j->kin != hit->kin) {
      return failf(err, err_sz, "path '%s': joint '%s' is given by %s, not %s", p->text, j->name,
                   kin_name(j->kin), kin_name((ts_kin_type)hit->kin));
    }
    if ((hit->flags & F_NOSHAPE) && j->shape != TS_SHAPE_NONE) {
      return failf(err, err_sz,
                   "path '%s': joint '%s' has a link shape, which derives com and inertia from "
                   "the segment (vary %s.length)",
                   p->text, j->name, j->name);
    }
    if ((hit->flags & F_NODENSITY) && !isnan(j->density)) {
      return failf(err, err_sz,
                   "path '%s': the link of joint '%s' has a density (mass = density * length): "
                   "vary %s.link.density",
                   p->text, j->name, j->name);
    }
    if ((hit->flags & F_DENSITY) && isnan(j->density)) {
      return failf(err, err_sz, "path '%s': the link of joint '%s' has no density (vary %s.mass)",
                   p->text, j->name, j->name);
    }
    if ((hit->flags & F_TUBE) && j->shape != TS_SHAPE_TUBE) {
      return failf(err, err_sz, "path '%s': the link of joint '%s' is not a tube", p->text,
                   j->name);
    }
  }
  // (no inertia, nothing to scale: no rule to name)
  if ((hit->flags & F_PAYLOAD) && !all_zero(m->payload.inertia, 6)) p->rule = k_rule_payload;
  p->offset = hit->off + (size_t)(want >= 1 ? idx[0] : 0) * (hit->dim1 ? 2 : 1) * sizeof(double) +
              (size_t)(want == 2 ? idx[1] : 0) * sizeof(double);
  p->angle =
      (hit->flags & F_ANGLE) || ((hit->flags & F_ANGLE_REV) && j && j->type == TS_JOINT_REVOLUTE);
  p->gear = (hit->flags & F_GEAR) != 0;
  p->geometry = hit->kin >= 0 || (hit->flags & F_GEOM) != 0;
  p->kind = j ? TS_PATH_JOINT_FIELD : TS_PATH_MODEL_FIELD;
  return TS_OK;
}

ts_status ts_path_parse(ts_path* out, const ts_model* m, const char* path, char* err,
                        size_t err_sz) {
  if (!out || !m || !path) return TS_ERR_USAGE;
  memset(out, 0, sizeof *out);
  out->joint = -1;
  size_t len = strlen(path);
  if (len == 0) return failf(err, err_sz, "an empty path");
  if (len >= TS_PATH_MAX) return failf(err, err_sz, "a path longer than %d bytes", TS_PATH_MAX - 1);
  memcpy(out->text, path, len + 1);

  // the joint named by the first part, if any
  size_t hl = strcspn(path, ".[");
  char head[TS_PATH_MAX];
  memcpy(head, path, hl);
  head[hl] = 0;
  int ji = ts_model_joint_index(m, head);
  if (ji < 0) {
    ts_status st =
        resolve_field(out, m, NULL, k_model_fields, COUNT(k_model_fields), path, "", err, err_sz);
    if (st != TS_OK && strcmp(head, "gravity") != 0 && strcmp(head, "payload") != 0 &&
        strcmp(head, "tool") != 0 && strcmp(head, "external") != 0) {
      char names[512];
      size_t nl = 0;
      names[0] = 0;
      for (int i = 0; i < m->n && nl < sizeof names; i++) {
        nl += (size_t)snprintf(names + nl, sizeof names - nl, "%s%s", i ? ", " : "",
                               m->joints[i].name);
      }
      return failf(err, err_sz,
                   "unknown path '%s': the model has no joint '%s' (joints: %s) and it is not "
                   "gravity, payload, tool or external",
                   path, head, names);
    }
    return st;
  }
  const ts_joint* j = &m->joints[ji];
  out->joint = ji;
  if (path[hl] != '.') {
    return failf(err, err_sz, "path '%s': a joint's field follows its name after a '.'", path);
  }
  const char* tail = path + hl + 1;
  if (strcmp(tail, "length") == 0) {
    double* v[3];
    int k = 0;
    const char* why = NULL;
    if (segment_fields((ts_model*)m, ji, v, &k, &why) != 0) {
      return failf(err, err_sz, "path '%s': %s", path, why);
    }
    if (!(segment_length((const double* const*)v, k) > 0)) {
      // name the fields that place the segment
      char hint[2 * TS_NAME_MAX + 64];
      if (j->kin == TS_KIN_DH) {
        snprintf(hint, sizeof hint, "%s.dh.a or %s.dh.d", j->name, j->name);
      } else if (ji + 1 == m->n) {
        snprintf(hint, sizeof hint, "tool.xyz[k]");
      } else if (m->joints[ji + 1].kin == TS_KIN_MDH) {
        snprintf(hint, sizeof hint, "%s.mdh.a or %s.mdh.d", m->joints[ji + 1].name,
                 m->joints[ji + 1].name);
      } else {
        snprintf(hint, sizeof hint, "%s.origin.xyz[k]", m->joints[ji + 1].name);
      }
      return failf(err, err_sz,
                   "path '%s': the link segment of joint '%s' has zero length, so it has no "
                   "direction to scale: vary %s",
                   path, j->name, hint);
    }
    out->kind = TS_PATH_LENGTH;
    out->geometry = 1;
    out->rule = j->shape == TS_SHAPE_NONE ? k_rule_length : j->n_add > 0 ? k_rule_add : NULL;
    return TS_OK;
  }
  if (strcmp(tail, "mass") == 0) {
    if (!isnan(j->density)) {
      return failf(err, err_sz,
                   "path '%s': the link of joint '%s' has a density (mass = density * length): "
                   "vary %s.link.density",
                   path, j->name, j->name);
    }
    if (j->shape == TS_SHAPE_TUBE) {
      return failf(err, err_sz,
                   "path '%s': the link of joint '%s' is a tube, whose mass follows from its "
                   "dimensions: vary %s.outer_diameter or %s.wall",
                   path, j->name, j->name, j->name);
    }
    out->kind = TS_PATH_MASS;
    out->offset = JOFF(link.mass);
    out->rule = j->shape == TS_SHAPE_NONE && !all_zero(j->link.inertia, 6) ? k_rule_mass : NULL;
    return TS_OK;
  }
  // a mounted body's mass or COM: add[k].mass, add[k].com[i]
  if (strncmp(tail, "add[", 4) == 0) {
    char* end = NULL;
    long k = strtol(tail + 4, &end, 10);
    if (end == tail + 4 || *end != ']' || k < 0 || k >= j->n_add) {
      return failf(err, err_sz, "path '%s': joint '%s' has %d mounted bod%s (add[0] .. add[%d])",
                   path, j->name, j->n_add, j->n_add == 1 ? "y" : "ies", j->n_add - 1);
    }
    const char* f = end + 1;
    size_t base = JOFF(add) + (size_t)k * sizeof(ts_inertial);
    out->kind = TS_PATH_JOINT_FIELD;
    if (strcmp(f, ".mass") == 0) {
      out->offset = base + offsetof(ts_inertial, mass);
      return TS_OK;
    }
    if (strncmp(f, ".com[", 5) == 0 && f[5] >= '0' && f[5] <= '2' && f[6] == ']' && !f[7]) {
      out->offset = base + offsetof(ts_inertial, com) + (size_t)(f[5] - '0') * sizeof(double);
      return TS_OK;
    }
    return failf(err, err_sz, "path '%s': a mounted body's fields are mass and com[0..2]", path);
  }
  // a numeric field of a drive-train part: PART.FIELD, the part given
  for (int pi = 0; pi < TS_DT_PARTS; pi++) {
    const ts_dt_part* part = &ts_dt_parts[pi];
    size_t pl = strlen(part->name);
    if (strncmp(tail, part->name, pl) != 0 || tail[pl] != '.') continue;
    const ts_drivetrain* t = &j->train;
    int given = pi == 0   ? t->gear.type != TS_GEAR_NONE
                : pi == 1 ? t->bearing.given
                : pi == 2 ? t->motor.given
                : pi == 3 ? t->brake.given
                          : t->drive.given;
    if (!given) {
      return failf(err, err_sz, "path '%s': joint '%s' has no %s", path, j->name, part->name);
    }
    const char* key = tail + pl + 1;
    for (const ts_dt_field* f = part->fields; f->key; f++) {
      if (strcmp(f->key, key) != 0) continue;
      out->kind = TS_PATH_JOINT_FIELD;
      out->offset = JOFF(train) + part->off + f->off;
      return TS_OK;
    }
    if (pi == 0 && strcmp(key, "efficiency") == 0) {
      if (t->gear.n_efficiency > 0) {
        return failf(err, err_sz, "path '%s': joint '%s' has an efficiency curve, not one value",
                     path, j->name);
      }
      out->kind = TS_PATH_JOINT_FIELD;
      out->offset = JOFF(train.gear.efficiency);
      return TS_OK;
    }
    char keys[1024];
    size_t kl = 0;
    keys[0] = 0;
    for (const ts_dt_field* f = part->fields; f->key && kl < sizeof keys; f++) {
      kl += (size_t)snprintf(keys + kl, sizeof keys - kl, "%s%s", kl ? ", " : "", f->key);
    }
    return failf(err, err_sz, "unknown path '%s' (the %s's fields: %s%s)", path, part->name, keys,
                 pi == 0 ? ", efficiency" : "");
  }
  // the lumped actuator's ratio, input inertia and efficiency come from the parts where given
  const ts_drivetrain* t = &j->train;
  int has_gear = t->gear.type != TS_GEAR_NONE;
  int has_input = has_gear || t->motor.given || t->brake.given;
  if ((has_gear &&
       (strcmp(tail, "actuator.gear_ratio") == 0 || strcmp(tail, "actuator.efficiency") == 0)) ||
      (has_input && strcmp(tail, "actuator.rotor_inertia") == 0)) {
    return failf(err, err_sz,
                 "path '%s': joint '%s' has a drive train, which gives its %s (vary %s.%s)", path,
                 j->name, tail + strlen("actuator."), j->name,
                 strcmp(tail, "actuator.gear_ratio") == 0   ? "gear.ratio"
                 : strcmp(tail, "actuator.efficiency") == 0 ? "gear.efficiency"
                                                            : "motor.rotor_inertia");
  }
  return resolve_field(out, m, j, k_joint_fields, COUNT(k_joint_fields), tail,
                       "length, mass, add[k].mass, add[k].com[i], gear.FIELD, bearing.FIELD, "
                       "motor.FIELD, brake.FIELD, drive.FIELD",
                       err, err_sz);
}

//------------------------------------------------------------------------------------------------
// Get and set
//------------------------------------------------------------------------------------------------

static double* field_ptr(ts_model* m, const ts_path* p) {
  char* base = p->kind == TS_PATH_MODEL_FIELD ? (char*)m : (char*)&m->joints[p->joint];
  return (double*)(void*)(base + p->offset);
}

double ts_path_get(const ts_model* m, const ts_path* p) {
  if (p->kind == TS_PATH_LENGTH) {
    double* v[3];
    int k = 0;
    const char* why;
    if (segment_fields((ts_model*)m, p->joint, v, &k, &why) != 0) return 0.0;
    return segment_length((const double* const*)v, k);
  }
  return *field_ptr((ts_model*)m, p);
}

// stretch a point by k along the unit vector e about the origin: c += (k - 1) (e.c) e
static void stretch_point(double c[3], const double e[3], double k) {
  double s = (k - 1.0) * (e[0] * c[0] + e[1] * c[1] + e[2] * c[2]);
  for (int i = 0; i < 3; i++) c[i] += s * e[i];
}

// stretch a body's inertia about its COM by k along e (see path.h): S = tr(I)/2 1 - I,
// S' = A S A with A = 1 + (k - 1) e e', I' = tr(S') 1 - S'
static void stretch_inertia(double in[6], const double e[3], double k) {
  double I[9], S[9], A[9], Sp[9], tr = 0.5 * (in[0] + in[1] + in[2]);
  ts_m3_from_inertia6(I, in);
  for (int i = 0; i < 9; i++) S[i] = -I[i];
  for (int i = 0; i < 3; i++) {
    S[4 * i] += tr;
    for (int c = 0; c < 3; c++) A[3 * i + c] = (i == c) + (k - 1.0) * e[i] * e[c];
  }
  ts_m3_rotate_sym(Sp, A, S);  // A S A' = A S A: A is symmetric
  double t2 = Sp[0] + Sp[4] + Sp[8];
  in[0] = t2 - Sp[0], in[1] = t2 - Sp[4], in[2] = t2 - Sp[8];
  in[3] = -Sp[1], in[4] = -Sp[2], in[5] = -Sp[5];
}

// the length rule of path.h for joint i after its segment was scaled by k
static void stretch_link(ts_joint* j, double k) {
  const ts_joint_derived* dv = &j->dv;
  if (!(dv->length > 0)) return;  // no derived segment (never updated): nothing to stretch along
  double e[3];
  for (int i = 0; i < 3; i++) e[i] = (dv->seg1[i] - dv->seg0[i]) / dv->length;
  if (j->shape == TS_SHAPE_NONE) {
    // the inertia about the COM stretches as the body does; the COM moves with the segment
    stretch_point(j->link.com, e, k);
    stretch_inertia(j->link.inertia, e, k);
  }
  for (int a = 0; a < j->n_add && a < TS_ADD_MAX; a++) stretch_point(j->add[a].com, e, k);
}

ts_status ts_path_set(ts_model* m, const ts_path* p, double v) {
  if (!isfinite(v)) return TS_ERR_INPUT;
  if (p->kind == TS_PATH_LENGTH) {
    // scale the segment's fields by new / old length: the direction stays
    double* f[3];
    int k = 0;
    const char* why;
    if (segment_fields(m, p->joint, f, &k, &why) != 0) return TS_ERR_INPUT;
    double L0 = segment_length((const double* const*)f, k);
    if (!(L0 > 0)) return v == 0 ? TS_OK : TS_ERR_INPUT;
    double s = v / L0;
    for (int i = 0; i < k; i++) *f[i] *= s;
    stretch_link(&m->joints[p->joint], s);
    return TS_OK;
  }
  if (p->kind == TS_PATH_MASS) {
    ts_joint* j = &m->joints[p->joint];
    double m0 = j->link.mass;
    if (j->shape == TS_SHAPE_NONE && m0 > 0) {
      double r = v / m0;
      for (int i = 0; i < 6; i++) j->link.inertia[i] *= r;
    }
    j->link.mass = v;
    return TS_OK;
  }
  if (p->kind == TS_PATH_MODEL_FIELD && p->offset == offsetof(ts_model, payload.mass)) {
    double m0 = m->payload.mass;
    if (m0 > 0) {
      double r = v / m0;
      for (int i = 0; i < 6; i++) m->payload.inertia[i] *= r;
    }
    m->payload.mass = v;
    return TS_OK;
  }
  *field_ptr(m, p) = v;
  if (p->gear) m->joints[p->joint].act.has_gear_ratio = 1;
  // a component of the wrench at the tool makes the model's wrench given (the rest stays)
  if (p->kind == TS_PATH_MODEL_FIELD && p->offset >= offsetof(ts_model, external) &&
      p->offset < offsetof(ts_model, external) + sizeof(ts_external)) {
    m->external.given = 1;
  }
  return TS_OK;
}

ts_status ts_model_get_path(const ts_model* m, const char* path, double* out) {
  if (!m || !path || !out) return TS_ERR_USAGE;
  ts_path p;
  ts_status st = ts_path_parse(&p, m, path, NULL, 0);
  if (st != TS_OK) return st;
  *out = ts_path_get(m, &p);
  return TS_OK;
}

ts_status ts_model_set_path(ts_model* m, const char* path, double v, char* err, size_t err_sz) {
  if (!m || !path) return TS_ERR_USAGE;
  ts_path p;
  ts_status st = ts_path_parse(&p, m, path, err, err_sz);
  if (st != TS_OK) return st;
  if (ts_path_set(m, &p, v) != TS_OK) {
    return failf(err, err_sz, "path '%s': cannot set %g", path, v);
  }
  return ts_model_update(m, err, err_sz);
}
