// torquesize: the robot model loader (YAML, see SPEC.md "Robot model (YAML)").
//
// Two passes: yaml_doc builds a tree of nodes that keep their line and column, then a schema walk
// validates every key and fills a ts_model from ts_model_create(). Nothing is printed.
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "torquesize/model.h"
#include "drivetrain_yaml.h"
#include "model_check.h"
#include "yaml_doc.h"

//------------------------------------------------------------------------------------------------
// Physical checks
//------------------------------------------------------------------------------------------------

// inertia must be positive semi-definite (tolerance 1e-9 of |ixx| + |iyy| + |izz|); a body with
// mass whose principal moments break I3 <= I1 + I2 gets a warning
static int check_inertia(ts_yld* L, const ts_yn* at, const char* path, const char* owner,
                         const double in[6], double mass) {
  double ev[3];
  int k = ts_inertia_classify(in, mass, ev);
  if (k < 0) {
    return ts_yd_fail(L, at,
                      "%s is not positive semi-definite (principal moments %.6g, %.6g, %.6g)", path,
                      ev[0], ev[1], ev[2]);
  }
  if (k > 0) {
    return ts_yd_warn(L, at,
                      "%s: principal moments of inertia %.6g, %.6g, %.6g break the triangle "
                      "inequality (no rigid body has them)",
                      owner, ev[0], ev[1], ev[2]);
  }
  return 0;
}

// a value >= 0 (strict: > 0)
static int check_min(ts_yld* L, const ts_yn* at, const char* where, const char* key, double v,
                     int strict) {
  if (strict ? v > 0 : v >= 0) return 0;
  char p[160];
  ts_yd_join(p, sizeof p, where, key);
  char t[48];
  ts_yd_clip(t, sizeof t, at->text, at->len);
  return ts_yd_fail(L, at, "%s must be %s, got %s", p, strict ? "positive" : "non-negative", t);
}

//------------------------------------------------------------------------------------------------
// The schema
//------------------------------------------------------------------------------------------------

static const char* const k_top_keys[] = {"name", "gravity", "joints",   "payload",
                                         "tool", "bus",     "external", NULL};
static const char* const k_joint_keys[] = {
    "name",     "type", "dh",      "mdh",   "origin", "axis",  "link",  "spring", "friction",
    "actuator", "gear", "bearing", "motor", "brake",  "drive", "range", NULL};
static const char* const k_dh_keys[] = {"a", "alpha", "d", "theta", NULL};
static const char* const k_origin_keys[] = {"xyz", "rpy", NULL};
static const char* const k_link_keys[] = {"mass",    "com",  "inertia", "shape",
                                          "density", "tube", "add",     NULL};
static const char* const k_tube_keys[] = {"outer_diameter", "wall", "material", NULL};
static const char* const k_material_keys[] = {"density", "youngs_modulus", NULL};
static const char* const k_add_keys[] = {"mass", "com", "inertia", NULL};
static const char* const k_spring_keys[] = {"stiffness", "rest", NULL};
static const char* const k_friction_keys[] = {"viscous", "coulomb", NULL};
static const char* const k_act_keys[] = {"peak",       "continuous", "max_speed",
                                         "envelope",   "gear_ratio", "rotor_inertia",
                                         "efficiency", "mass",       NULL};
static const char* const k_payload_keys[] = {"mass", "com", "inertia", NULL};
static const char* const k_tool_keys[] = {"xyz", "rpy", NULL};
static const char* const k_external_keys[] = {"force", "moment", "frame", NULL};

static int parse_name(ts_yld* L, const ts_yn* n, const char* path, char out[TS_NAME_MAX],
                      int strict) {
  const char* s = NULL;
  if (ts_yd_text(L, n, path, &s)) return -1;
  char shown[48];
  ts_yd_clip(shown, sizeof shown, n->text, n->len);
  if (n->len >= TS_NAME_MAX) {
    return ts_yd_fail(L, n, "%s '%s' is too long (at most %d characters)", path, shown,
                      TS_NAME_MAX - 1);
  }
  for (size_t i = 0; i < n->len; i++) {
    unsigned char c = (unsigned char)s[i];
    int ok = strict ? ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '_' || c == '-')
                    : (c >= 0x20 && c != 0x7f);
    if (!ok) {
      return ts_yd_fail(L, n, "%s '%s' has a character that is not allowed (%s)", path, shown,
                        strict ? "use letters, digits, '_' and '-'" : "control character");
    }
  }
  memcpy(out, s, n->len + 1);
  return 0;
}

// a dh / mdh block
static int parse_dh(ts_yld* L, const ts_yn* v, const char* where, ts_joint* j) {
  if (ts_yd_check_map(L, v, where, where, k_dh_keys)) return -1;
  if (ts_yd_opt_num(L, v, where, "a", &j->a, NULL) < 0) return -1;
  if (ts_yd_opt_angle(L, v, where, "alpha", &j->alpha) < 0) return -1;
  if (ts_yd_opt_num(L, v, where, "d", &j->d, NULL) < 0) return -1;
  if (ts_yd_opt_angle(L, v, where, "theta", &j->theta) < 0) return -1;
  return 0;
}

static int parse_kinematics(ts_yld* L, const ts_yn* jn, const char* jw, ts_joint* j) {
  static const char* const blocks[] = {"dh", "mdh", "origin"};
  static const ts_kin_type kins[] = {TS_KIN_DH, TS_KIN_MDH, TS_KIN_ORIGIN};
  ts_yn* key = NULL;
  const ts_yn* found = NULL;
  int which = -1;
  // the blocks in file order, so that the second one is reported
  for (int i = 0; i + 1 < jn->n; i += 2) {
    for (int b = 0; b < 3; b++) {
      if (!ts_yd_scalar_is(jn->kids[i], blocks[b])) continue;
      if (found) {
        return ts_yd_fail(
            L, jn->kids[i],
            "%s has two kinematics blocks, '%s' and '%s' (give exactly one of dh, mdh "
            "or origin)",
            jw, blocks[which], blocks[b]);
      }
      found = jn->kids[i + 1];
      which = b;
    }
  }
  if (!found) {
    return ts_yd_fail(L, jn, "%s has no kinematics block (give exactly one of dh, mdh or origin)",
                      jw);
  }
  j->kin = kins[which];
  char w[128];
  ts_yd_join(w, sizeof w, jw, blocks[which]);
  if (j->kin != TS_KIN_ORIGIN) {
    if (parse_dh(L, found, w, j)) return -1;
  } else {
    if (ts_yd_check_map(L, found, w, w, k_origin_keys)) return -1;
    if (ts_yd_opt_vec(L, found, w, "xyz", 3, j->xyz, 0) < 0) return -1;
    if (ts_yd_opt_vec(L, found, w, "rpy", 3, j->rpy, 1) < 0) return -1;
  }
  const ts_yn* axis = ts_yd_map_get2(jn, "axis", &key);
  if (axis) {
    if (j->kin != TS_KIN_ORIGIN) {
      return ts_yd_fail(L, key,
                        "%s: 'axis' is only allowed with an 'origin' block (dh and mdh joints "
                        "move about / along z)",
                        jw);
    }
    char p[128];
    ts_yd_join(p, sizeof p, jw, "axis");
    if (ts_yd_vec(L, axis, p, 3, j->axis, 0)) return -1;
    if (j->axis[0] == 0 && j->axis[1] == 0 && j->axis[2] == 0) {
      return ts_yd_fail(L, axis, "%s must not be zero", p);
    }
  }
  return 0;
}

// tube: {outer_diameter, wall, material: NAME | {density, youngs_modulus}}
static int parse_tube(ts_yld* L, const ts_yn* v, const char* where, ts_tube* t) {
  if (ts_yd_check_map(L, v, where, where, k_tube_keys)) return -1;
  static const char* const req[] = {"outer_diameter", "wall", "material"};
  for (int k = 0; k < 3; k++) {
    if (!ts_yd_map_get(v, req[k])) return ts_yd_fail(L, v, "%s: '%s' is missing", where, req[k]);
  }
  const ts_yn* n = NULL;
  if (ts_yd_opt_num(L, v, where, "outer_diameter", &t->outer_diameter, &n) < 0) return -1;
  if (check_min(L, n, where, "outer_diameter", t->outer_diameter, 1)) return -1;
  if (ts_yd_opt_num(L, v, where, "wall", &t->wall, &n) < 0) return -1;
  if (check_min(L, n, where, "wall", t->wall, 1)) return -1;
  if (!(t->wall <= 0.5 * t->outer_diameter)) {
    return ts_yd_fail(L, n, "%s.wall %g is more than half the outer_diameter %g", where, t->wall,
                      t->outer_diameter);
  }
  const ts_yn* mat = ts_yd_map_get(v, "material");
  char p[200];
  ts_yd_join(p, sizeof p, where, "material");
  if (mat->kind == TS_YN_MAP) {
    if (ts_yd_check_map(L, mat, p, p, k_material_keys)) return -1;
    for (int k = 0; k < 2; k++) {
      if (!ts_yd_map_get(mat, k_material_keys[k])) {
        return ts_yd_fail(L, mat, "%s: '%s' is missing", p, k_material_keys[k]);
      }
    }
    t->material = TS_MAT_CUSTOM;
    if (ts_yd_opt_num(L, mat, p, "density", &t->density, &n) < 0) return -1;
    if (check_min(L, n, p, "density", t->density, 1)) return -1;
    if (ts_yd_opt_num(L, mat, p, "youngs_modulus", &t->youngs_modulus, &n) < 0) return -1;
    if (check_min(L, n, p, "youngs_modulus", t->youngs_modulus, 1)) return -1;
    return 0;
  }
  const char* name = NULL;
  if (ts_yd_text(L, mat, p, &name)) return -1;
  t->material = ts_material_parse(name);
  if (t->material == TS_MAT_COUNT) {
    char b[64];
    ts_yd_clip(b, sizeof b, name, strlen(name));
    return ts_yd_fail(L, mat,
                      "%s: unknown material '%s' (aluminium, steel, carbon, or "
                      "{density: KG_PER_M3, youngs_modulus: PA})",
                      p, b);
  }
  (void)ts_material_props(t->material, &t->density, &t->youngs_modulus);
  return 0;
}

// add: [{mass, com, inertia}, ...], bodies mounted on the link (link frame)
static int parse_add(ts_yld* L, const ts_yn* v, const char* where, const char* owner, ts_joint* j) {
  if (v->kind != TS_YN_SEQ) {
    char kb[96];
    return ts_yd_fail(L, v, "%s must be a list of {mass, com, inertia}, got %s", where,
                      ts_yd_kind_name(kb, sizeof kb, v));
  }
  if (v->n > TS_ADD_MAX) {
    return ts_yd_fail(L, v->kids[TS_ADD_MAX], "%s: at most %d bodies per link", where, TS_ADD_MAX);
  }
  for (int k = 0; k < v->n; k++) {
    const ts_yn* b = v->kids[k];
    char p[200];
    snprintf(p, sizeof p, "%s[%d]", where, k);
    if (ts_yd_check_map(L, b, p, p, k_add_keys)) return -1;
    ts_inertial* in = &j->add[k];
    memset(in, 0, sizeof *in);
    const ts_yn* n = NULL;
    if (!ts_yd_map_get(b, "mass")) return ts_yd_fail(L, b, "%s: 'mass' is missing", p);
    if (ts_yd_opt_num(L, b, p, "mass", &in->mass, &n) < 0) return -1;
    if (check_min(L, n, p, "mass", in->mass, 0)) return -1;
    if (ts_yd_opt_vec(L, b, p, "com", 3, in->com, 0) < 0) return -1;
    const ts_yn* inn = ts_yd_map_get(b, "inertia");
    if (inn) {
      char q[220];
      ts_yd_join(q, sizeof q, p, "inertia");
      if (ts_yd_vec(L, inn, q, 6, in->inertia, 0)) return -1;
      if (check_inertia(L, inn, q, owner, in->inertia, in->mass)) return -1;
    }
  }
  j->n_add = v->n;
  return 0;
}

static int parse_link(ts_yld* L, const ts_yn* v, const char* where, const char* owner,
                      ts_joint* j) {
  if (ts_yd_check_map(L, v, where, where, k_link_keys)) return -1;
  ts_yn *kmass = NULL, *kcom = NULL, *kin = NULL, *kshape = NULL, *kdens = NULL, *ktube = NULL;
  const ts_yn* mass = ts_yd_map_get2(v, "mass", &kmass);
  const ts_yn* com = ts_yd_map_get2(v, "com", &kcom);
  const ts_yn* inertia = ts_yd_map_get2(v, "inertia", &kin);
  const ts_yn* shape = ts_yd_map_get2(v, "shape", &kshape);
  const ts_yn* dens = ts_yd_map_get2(v, "density", &kdens);
  const ts_yn* tube = ts_yd_map_get2(v, "tube", &ktube);
  const ts_yn* add = ts_yd_map_get(v, "add");
  char p[160];
  if (add) {
    ts_yd_join(p, sizeof p, where, "add");
    if (parse_add(L, add, p, owner, j)) return -1;
  }
  if (tube) {
    if (mass || com || inertia || shape || dens) {
      return ts_yd_fail(L, ktube,
                        "%s: a tube gives the link's mass, com and inertia (mount other bodies "
                        "with 'add', not 'mass', 'com', 'inertia', 'shape' or 'density')",
                        where);
    }
    ts_yd_join(p, sizeof p, where, "tube");
    if (parse_tube(L, tube, p, &j->tube)) return -1;
    j->shape = TS_SHAPE_TUBE;
    return 0;
  }
  if (mass) {
    ts_yd_join(p, sizeof p, where, "mass");
    if (ts_yd_num(L, mass, p, &j->link.mass)) return -1;
    if (check_min(L, mass, where, "mass", j->link.mass, 0)) return -1;
  }
  if (shape) {
    ts_yd_join(p, sizeof p, where, "shape");
    const char* s = NULL;
    if (ts_yd_text(L, shape, p, &s)) return -1;
    if (strcmp(s, "rod") == 0) {
      j->shape = TS_SHAPE_ROD;
    } else if (strcmp(s, "point") == 0) {
      j->shape = TS_SHAPE_POINT;
    } else {
      char kb[96];
      return ts_yd_fail(L, shape, "%s must be 'rod' or 'point', got %s", p,
                        ts_yd_kind_name(kb, sizeof kb, shape));
    }
    if (com || inertia) {
      return ts_yd_fail(
          L, com ? kcom : kin,
          "%s: shape replaces com and inertia (give either 'shape' or 'com' and 'inertia')", where);
    }
    if (!mass && !dens)
      return ts_yd_fail(L, kshape, "%s: 'shape' needs a 'mass' or a 'density'", where);
  }
  if (dens) {
    if (!shape) {
      return ts_yd_fail(L, kdens, "%s: 'density' needs a 'shape' (rod or point)", where);
    }
    if (mass) {
      return ts_yd_fail(L, kdens, "%s: give either 'mass' or 'density', not both", where);
    }
    ts_yd_join(p, sizeof p, where, "density");
    if (ts_yd_num(L, dens, p, &j->density)) return -1;
    if (check_min(L, dens, where, "density", j->density, 1)) return -1;
  }
  if (com) {
    ts_yd_join(p, sizeof p, where, "com");
    if (ts_yd_vec(L, com, p, 3, j->link.com, 0)) return -1;
  }
  if (inertia) {
    ts_yd_join(p, sizeof p, where, "inertia");
    if (ts_yd_vec(L, inertia, p, 6, j->link.inertia, 0)) return -1;
    if (check_inertia(L, inertia, p, owner, j->link.inertia, j->link.mass)) return -1;
  }
  return 0;
}

static int parse_actuator(ts_yld* L, const ts_yn* v, const char* where, ts_actuator* a) {
  if (ts_yd_check_map(L, v, where, where, k_act_keys)) return -1;
  static const char* const limits[] = {"peak", "continuous", "max_speed"};
  double* lim[] = {&a->peak, &a->continuous, &a->max_speed};
  const ts_yn* n = NULL;
  for (int i = 0; i < 3; i++) {
    int rc = ts_yd_opt_num(L, v, where, limits[i], lim[i], &n);
    if (rc < 0) return -1;
    if (rc && check_min(L, n, where, limits[i], *lim[i], 1)) return -1;
  }
  int rc = ts_yd_opt_num(L, v, where, "gear_ratio", &a->gear_ratio, &n);
  if (rc < 0) return -1;
  if (rc) {
    if (check_min(L, n, where, "gear_ratio", a->gear_ratio, 1)) return -1;
    a->has_gear_ratio = 1;
  }
  rc = ts_yd_opt_num(L, v, where, "rotor_inertia", &a->rotor_inertia, &n);
  if (rc < 0 || (rc && check_min(L, n, where, "rotor_inertia", a->rotor_inertia, 0))) return -1;
  rc = ts_yd_opt_num(L, v, where, "efficiency", &a->efficiency, &n);
  if (rc < 0) return -1;
  if (rc && !(a->efficiency > 0 && a->efficiency <= 1)) {
    char p[160];
    ts_yd_join(p, sizeof p, where, "efficiency");
    char t[48];
    ts_yd_clip(t, sizeof t, n->text, n->len);
    return ts_yd_fail(L, n, "%s must be in (0, 1], got %s", p, t);
  }
  rc = ts_yd_opt_num(L, v, where, "mass", &a->mass, &n);
  if (rc < 0 || (rc && check_min(L, n, where, "mass", a->mass, 0))) return -1;

  // envelope: [[speed, torque], ...], speeds >= 0 strictly increasing, torques >= 0
  const ts_yn* env = ts_yd_map_get(v, "envelope");
  if (!env) return 0;
  char p[160], q[192], kb[96];
  ts_yd_join(p, sizeof p, where, "envelope");
  if (env->kind != TS_YN_SEQ) {
    return ts_yd_fail(L, env, "%s must be a sequence of [speed, torque] points, got %s", p,
                      ts_yd_kind_name(kb, sizeof kb, env));
  }
  if (env->n < 2) return ts_yd_fail(L, env, "%s needs at least 2 points, got %d", p, env->n);
  if (env->n > TS_ENVELOPE_MAX) {
    return ts_yd_fail(L, env->kids[TS_ENVELOPE_MAX], "%s has more than %d points", p,
                      TS_ENVELOPE_MAX);
  }
  for (int i = 0; i < env->n; i++) {
    const ts_yn* pt = env->kids[i];
    snprintf(q, sizeof q, "%s[%d]", p, i);
    if (pt->kind != TS_YN_SEQ || pt->n != 2) {
      return ts_yd_fail(L, pt, "%s must be a point [speed, torque], got %s", q,
                        pt->kind == TS_YN_SEQ ? "a sequence of another length"
                                              : ts_yd_kind_name(kb, sizeof kb, pt));
    }
    double sp = 0, tq = 0;
    char qs[200];
    snprintf(qs, sizeof qs, "%s speed", q);
    if (ts_yd_num(L, pt->kids[0], qs, &sp)) return -1;
    snprintf(qs, sizeof qs, "%s torque", q);
    if (ts_yd_num(L, pt->kids[1], qs, &tq)) return -1;
    const ts_yn* ns = pt->kids[0];
    const ts_yn* nt = pt->kids[1];
    if (sp < 0) return ts_yd_fail(L, ns, "%s speed must be non-negative, got %s", q, ns->text);
    if (i > 0 && !(sp > a->envelope[i - 1][0])) {
      return ts_yd_fail(L, ns, "%s speeds must be strictly increasing (%s after %s)", p, ns->text,
                        env->kids[i - 1]->kids[0]->text);
    }
    if (tq < 0) return ts_yd_fail(L, nt, "%s torque must be non-negative, got %s", q, nt->text);
    a->envelope[i][0] = sp;
    a->envelope[i][1] = tq;
  }
  a->n_envelope = env->n;
  return 0;
}

// the spring, friction and actuator blocks of joint node jn (messages name it jw)
static int parse_joint_dynamics(ts_yld* L, const ts_yn* jn, const char* jw, ts_joint* j) {
  char w[160];
  const ts_yn* v = NULL;
  v = ts_yd_map_get(jn, "spring");
  if (v) {
    ts_yd_join(w, sizeof w, jw, "spring");
    if (ts_yd_check_map(L, v, w, w, k_spring_keys)) return -1;
    const ts_yn* n = NULL;
    int rc = ts_yd_opt_num(L, v, w, "stiffness", &j->stiffness, &n);
    if (rc < 0 || (rc && check_min(L, n, w, "stiffness", j->stiffness, 0))) return -1;
    rc = j->type == TS_JOINT_REVOLUTE ? ts_yd_opt_angle(L, v, w, "rest", &j->rest)
                                      : ts_yd_opt_num(L, v, w, "rest", &j->rest, NULL);
    if (rc < 0) return -1;
  }

  v = ts_yd_map_get(jn, "friction");
  if (v) {
    ts_yd_join(w, sizeof w, jw, "friction");
    if (ts_yd_check_map(L, v, w, w, k_friction_keys)) return -1;
    const ts_yn* n = NULL;
    int rc = ts_yd_opt_num(L, v, w, "viscous", &j->viscous, &n);
    if (rc < 0 || (rc && check_min(L, n, w, "viscous", j->viscous, 0))) return -1;
    rc = ts_yd_opt_num(L, v, w, "coulomb", &j->coulomb, &n);
    if (rc < 0 || (rc && check_min(L, n, w, "coulomb", j->coulomb, 0))) return -1;
  }

  v = ts_yd_map_get(jn, "actuator");
  if (v) {
    ts_yd_join(w, sizeof w, jw, "actuator");
    if (parse_actuator(L, v, w, &j->act)) return -1;
  }
  return ts_parse_drivetrain(L, jn, jw, j);
}

static int parse_joint(ts_yld* L, const ts_yn* jn, int idx, ts_model* m) {
  ts_joint* j = &m->joints[idx];
  char jw[TS_NAME_MAX + 32], p[160], w[160];
  snprintf(jw, sizeof jw, "joints[%d]", idx);
  if (jn->kind != TS_YN_MAP) {
    char kb[96];
    return ts_yd_fail(L, jn, "%s must be a mapping, got %s", jw,
                      ts_yd_kind_name(kb, sizeof kb, jn));
  }
  j->line = jn->line;
  j->col = jn->col;

  // the name first, so that every later message can use it
  const ts_yn* name = ts_yd_map_get(jn, "name");
  if (name) {
    ts_yd_join(p, sizeof p, jw, "name");
    if (parse_name(L, name, p, j->name, 1)) return -1;
    for (int i = 0; i < idx; i++) {
      if (strcmp(m->joints[i].name, j->name) == 0) {
        return ts_yd_fail(L, name, "duplicate joint name '%s' (first at line %d)", j->name,
                          m->joints[i].line);
      }
    }
    snprintf(jw, sizeof jw, "joint '%s'", j->name);
  }
  if (ts_yd_check_map(L, jn, jw, jw, k_joint_keys)) return -1;
  if (!name) return ts_yd_fail(L, jn, "%s: missing required key 'name'", jw);

  ts_yn* key = NULL;
  const ts_yn* type = ts_yd_map_get2(jn, "type", &key);
  if (!type)
    return ts_yd_fail(L, jn, "%s: missing required key 'type' (revolute or prismatic)", jw);
  ts_yd_join(p, sizeof p, jw, "type");
  if (ts_yd_scalar_is(type, "revolute")) {
    j->type = TS_JOINT_REVOLUTE;
  } else if (ts_yd_scalar_is(type, "prismatic")) {
    j->type = TS_JOINT_PRISMATIC;
  } else {
    char kb[96];
    return ts_yd_fail(L, type, "%s must be 'revolute' or 'prismatic', got %s", p,
                      ts_yd_kind_name(kb, sizeof kb, type));
  }

  if (parse_kinematics(L, jn, jw, j)) return -1;

  const ts_yn* v = ts_yd_map_get(jn, "link");
  if (v) {
    ts_yd_join(w, sizeof w, jw, "link");
    char owner[TS_NAME_MAX + 32];
    snprintf(owner, sizeof owner, "the link of joint '%s'", j->name);
    if (parse_link(L, v, w, owner, j)) return -1;
  }

  return parse_joint_dynamics(L, jn, jw, j);
}

// the default model name: the file name without directory and extension
static void default_name(char out[TS_NAME_MAX], const char* fname) {
  const char* b = fname;
  for (const char* s = fname; *s; s++) {
    if (*s == '/' || *s == '\\') b = s + 1;
  }
  size_t len = strlen(b);
  const char* dot = strrchr(b, '.');
  if (dot && dot != b) len = (size_t)(dot - b);
  if (b[0] == '<' || len == 0) {
    b = "model";
    len = 5;
  }
  if (len >= TS_NAME_MAX) len = TS_NAME_MAX - 1;
  for (size_t i = 0; i < len; i++) {
    unsigned char c = (unsigned char)b[i];
    out[i] = (c < 0x20 || c == 0x7f) ? '_' : (char)c;
  }
  out[len] = '\0';
}

// the payload and tool blocks of the root mapping
static int parse_payload_tool(ts_yld* L, const ts_yn* root, ts_model* m) {
  const ts_yn* v = ts_yd_map_get(root, "payload");
  if (v) {
    if (ts_yd_check_map(L, v, "payload", "payload", k_payload_keys)) return -1;
    const ts_yn* n = NULL;
    int rc = ts_yd_opt_num(L, v, "payload", "mass", &m->payload.mass, &n);
    if (rc < 0 || (rc && check_min(L, n, "payload", "mass", m->payload.mass, 0))) return -1;
    if (ts_yd_opt_vec(L, v, "payload", "com", 3, m->payload.com, 0) < 0) return -1;
    const ts_yn* in = ts_yd_map_get(v, "inertia");
    if (in) {
      if (ts_yd_vec(L, in, "payload.inertia", 6, m->payload.inertia, 0)) return -1;
      if (check_inertia(L, in, "payload.inertia", "the payload", m->payload.inertia,
                        m->payload.mass)) {
        return -1;
      }
    }
  }
  v = ts_yd_map_get(root, "tool");
  if (v) {
    if (ts_yd_check_map(L, v, "tool", "tool", k_tool_keys)) return -1;
    if (ts_yd_opt_vec(L, v, "tool", "xyz", 3, m->tool_xyz, 0) < 0) return -1;
    if (ts_yd_opt_vec(L, v, "tool", "rpy", 3, m->tool_rpy, 1) < 0) return -1;
  }
  return 0;
}

// the external block of the root mapping: the wrench the tool applies to its surroundings; a
// block replaces the whole wrench (what it omits is zero, the frame base)
static int parse_external(ts_yld* L, const ts_yn* root, ts_model* m) {
  const ts_yn* v = ts_yd_map_get(root, "external");
  if (!v) return 0;
  if (ts_yd_check_map(L, v, "external", "external", k_external_keys)) return -1;
  ts_external e = {1, {0, 0, 0}, {0, 0, 0}, TS_EXT_BASE};
  if (ts_yd_opt_vec(L, v, "external", "force", 3, e.force, 0) < 0) return -1;
  if (ts_yd_opt_vec(L, v, "external", "moment", 3, e.moment, 0) < 0) return -1;
  const ts_yn* fr = ts_yd_map_get(v, "frame");
  if (fr) {
    if (ts_yd_scalar_is(fr, "base")) {
      e.frame = TS_EXT_BASE;
    } else if (ts_yd_scalar_is(fr, "tool")) {
      e.frame = TS_EXT_TOOL;
    } else {
      char kb[96];
      return ts_yd_fail(L, fr, "external.frame must be 'base' or 'tool', got %s",
                        ts_yd_kind_name(kb, sizeof kb, fr));
    }
  }
  m->external = e;
  return 0;
}

static ts_model* parse_model(ts_yld* L, const ts_yn* root) {
  if (root->kind != TS_YN_MAP) {
    char kb[96];
    ts_yd_fail(L, root, "the model must be a mapping with 'joints', got %s",
               ts_yd_kind_name(kb, sizeof kb, root));
    return NULL;
  }
  if (ts_yd_check_map(L, root, "the model", "", k_top_keys)) return NULL;
  const ts_yn* joints = ts_yd_map_get(root, "joints");
  if (!joints) {
    ts_yd_fail(L, root, "missing required key 'joints'");
    return NULL;
  }
  if (joints->kind != TS_YN_SEQ) {
    char kb[96];
    ts_yd_fail(L, joints, "joints must be a sequence of joints, got %s",
               ts_yd_kind_name(kb, sizeof kb, joints));
    return NULL;
  }
  if (joints->n == 0) {
    ts_yd_fail(L, joints, "joints must not be empty");
    return NULL;
  }
  if (joints->n > TS_MAX_DOF) {
    ts_yd_fail(L, joints->kids[TS_MAX_DOF], "too many joints: at most %d are supported",
               TS_MAX_DOF);
    return NULL;
  }
  ts_model* m = ts_model_create(joints->n);
  if (!m) {
    ts_yd_nomem(L);
    return NULL;
  }

  const ts_yn* v = ts_yd_map_get(root, "name");
  if (v) {
    if (parse_name(L, v, "name", m->name, 0)) goto ts_yd_fail;
  } else {
    default_name(m->name, L->fname);
  }
  if (ts_yd_opt_vec(L, root, "", "gravity", 3, m->gravity, 0) < 0) goto ts_yd_fail;
  for (int i = 0; i < joints->n; i++) {
    if (parse_joint(L, joints->kids[i], i, m)) goto ts_yd_fail;
  }
  if (parse_payload_tool(L, root, m)) goto ts_yd_fail;
  if (parse_external(L, root, m)) goto ts_yd_fail;
  if (ts_parse_bus(L, root, m)) goto ts_yd_fail;
  return m;
ts_yd_fail:
  ts_model_destroy(m);
  return NULL;
}

//------------------------------------------------------------------------------------------------
// Public entry points
//------------------------------------------------------------------------------------------------

static ts_status load_text(ts_model** out, const char* text, size_t len, const char* fname,
                           char* err, size_t err_sz) {
  ts_yld L = {fname, "model", err, err_sz, TS_OK, NULL, 0, 0};
  ts_ytree t;
  memset(&t, 0, sizeof t);
  t.L = &L;
  ts_model* m = NULL;
  ts_yn* root = ts_yd_parse(&t, text, len);
  if (root) m = parse_model(&L, root);
  ts_yd_close(&t);
  if (m) {
    size_t fl = strlen(fname) + 1;
    m->source = malloc(fl);
    if (!m->source) {
      ts_yd_nomem(&L);
    } else {
      memcpy(m->source, fname, fl);
      m->warnings = L.warn;
      L.warn = NULL;
      ts_status st = ts_model_update(m, err, err_sz);
      if (st != TS_OK) L.st = st;
    }
  }
  free(L.warn);
  if (L.st != TS_OK || !m) {
    ts_model_destroy(m);
    if (L.st == TS_OK) L.st = TS_ERR_INTERNAL;
    return L.st;
  }
  *out = m;
  return TS_OK;
}

ts_status ts_model_load_string(ts_model** out, const char* text, size_t len, const char* fname,
                               char* err, size_t err_sz) {
  if (err && err_sz) err[0] = '\0';
  if (!out) return TS_ERR_USAGE;
  *out = NULL;
  if (!fname) fname = "<string>";
  if (!text) {
    if (err && err_sz) snprintf(err, err_sz, "%s: error: no text given", fname);
    return TS_ERR_USAGE;
  }
  return load_text(out, text, len, fname, err, err_sz);
}

//------------------------------------------------------------------------------------------------
// Actuator overlay
//------------------------------------------------------------------------------------------------

static const char* const k_overlay_keys[] = {"joints", "payload",  "tool", "gravity",
                                             "bus",    "external", NULL};
static const char* const k_overlay_joint_keys[] = {
    "actuator", "friction", "spring", "gear", "bearing", "motor", "brake", "drive", "range", NULL};

static int overlay_walk(ts_yld* L, const ts_yn* root, void* ctx) {
  ts_model* m = ctx;
  if (root->kind != TS_YN_MAP) {
    char kb[96];
    return ts_yd_fail(L, root,
                      "the overlay must be a mapping with 'joints', 'payload', 'tool' or "
                      "'gravity', got %s",
                      ts_yd_kind_name(kb, sizeof kb, root));
  }
  if (ts_yd_check_map(L, root, "the overlay", "", k_overlay_keys)) return -1;
  if (ts_yd_opt_vec(L, root, "", "gravity", 3, m->gravity, 0) < 0) return -1;
  const ts_yn* joints = ts_yd_map_get(root, "joints");
  if (joints) {
    if (joints->kind != TS_YN_MAP) {
      char kb[96];
      return ts_yd_fail(L, joints,
                        "joints must be a mapping from joint names to their "
                        "actuator, friction and spring, got %s",
                        ts_yd_kind_name(kb, sizeof kb, joints));
    }
    int first_line[TS_MAX_DOF] = {0};  // where each joint was given, 0 when not yet
    for (int i = 0; i + 1 < joints->n; i += 2) {
      const ts_yn* key = joints->kids[i];
      const ts_yn* jn = joints->kids[i + 1];
      char name[TS_NAME_MAX];
      if (parse_name(L, key, "a joint name", name, 0)) return -1;
      int idx = ts_model_joint_index(m, name);
      if (idx < 0) {
        char list[256] = "";
        size_t used = 0;
        for (int k = 0; k < m->n && used + 4 < sizeof list; k++) {
          int w =
              snprintf(list + used, sizeof list - used, "%s%s", k ? ", " : "", m->joints[k].name);
          if (w < 0) break;
          used += (size_t)w < sizeof list - used ? (size_t)w : sizeof list - used - 1;
        }
        return ts_yd_fail(L, key, "the model has no joint '%s' (its joints: %s)", name, list);
      }
      if (first_line[idx]) {
        return ts_yd_fail(L, key, "joint '%s' is given twice (first at line %d)", name,
                          first_line[idx]);
      }
      first_line[idx] = key->line;
      char jw[TS_NAME_MAX + 32];
      snprintf(jw, sizeof jw, "joint '%s'", name);
      if (jn->kind != TS_YN_MAP) {
        char kb[96];
        return ts_yd_fail(L, jn, "%s must be a mapping, got %s", jw,
                          ts_yd_kind_name(kb, sizeof kb, jn));
      }
      if (ts_yd_check_map(L, jn, jw, jw, k_overlay_joint_keys)) return -1;
      if (parse_joint_dynamics(L, jn, jw, &m->joints[idx])) return -1;
    }
  }
  if (ts_parse_bus(L, root, m)) return -1;
  if (parse_external(L, root, m)) return -1;
  return parse_payload_tool(L, root, m);
}

ts_status ts_model_apply_overlay(ts_model* m, const char* path, char* err, size_t err_sz) {
  if (err && err_sz) err[0] = '\0';
  if (!m || !path) return TS_ERR_USAGE;
  char* text = NULL;
  size_t len = 0;
  const char* fname = NULL;
  ts_status st = ts_yd_read_file(path, "overlay", &text, &len, &fname, err, err_sz);
  if (st != TS_OK) return st;
  ts_model* c = ts_model_clone(m);
  ts_yld L = {fname, "overlay", err, err_sz, TS_OK, NULL, 0, 0};
  char* ov = malloc(strlen(path) + 1);
  if (!c || !ov) {
    st = TS_ERR_NOMEM;
    if (err && err_sz) snprintf(err, err_sz, "%s: error: out of memory", fname);
    goto done;
  }
  strcpy(ov, path);
  st = ts_yd_walk(&L, text, len, overlay_walk, c);
  if (st == TS_OK) {
    // the overlay's own messages name the overlay; a value out of range names the joint
    char uerr[512];
    st = ts_model_update(c, uerr, sizeof uerr);
    if (st != TS_OK && err && err_sz)
      snprintf(err, err_sz, "%s: error: after the overlay: %s", fname, uerr);
  }
  if (st == TS_OK && L.warn) {
    size_t a = m->warnings ? strlen(m->warnings) : 0, b = strlen(L.warn);
    char* w = realloc(m->warnings, a + b + 1);
    if (!w) {
      st = TS_ERR_NOMEM;
      goto done;
    }
    memcpy(w + a, L.warn, b + 1);
    m->warnings = w;
  }
  if (st == TS_OK) {
    ts_model_assign(m, c);
    free(m->overlay);
    m->overlay = ov;
    ov = NULL;
  }
done:
  free(L.warn);
  free(ov);
  ts_model_destroy(c);
  free(text);
  return st;
}

static int is_urdf_path(const char* path) {
  size_t n = strlen(path);
  if (n <= 5 || path[n - 5] != '.') return 0;
  const char* e = path + n - 4;
  for (int i = 0; i < 4; i++) {
    char c = e[i];
    if (c >= 'A' && c <= 'Z') c = (char)(c - 'A' + 'a');
    if (c != "urdf"[i]) return 0;
  }
  return 1;
}

ts_status ts_model_load_with(ts_model** out, const char* path, const ts_load_options* o, char* err,
                             size_t err_sz) {
  if (err && err_sz) err[0] = '\0';
  if (!out) return TS_ERR_USAGE;
  *out = NULL;
  if (!path) {
    if (err && err_sz) snprintf(err, err_sz, "<model>: error: no path given");
    return TS_ERR_USAGE;
  }
  static const ts_load_options none = {NULL, TS_EFFORT_NONE, NULL};
  if (!o) o = &none;
  ts_status st;
  if (is_urdf_path(path)) {
    st = ts_model_load_urdf(out, path, o->tip, o->effort_as, err, err_sz);
  } else if (o->tip || o->effort_as != TS_EFFORT_NONE) {
    if (err && err_sz) {
      snprintf(err, err_sz, "%s: error: %s applies to URDF models only (this one is YAML)", path,
               o->tip ? "--tip" : "--effort-as");
    }
    return TS_ERR_USAGE;
  } else {
    char* text = NULL;
    size_t len = 0;
    const char* fname = NULL;
    st = ts_yd_read_file(path, "model", &text, &len, &fname, err, err_sz);
    if (st == TS_OK) st = load_text(out, text, len, fname, err, err_sz);
    free(text);
  }
  if (st == TS_OK && o->actuators) {
    st = ts_model_apply_overlay(*out, o->actuators, err, err_sz);
    if (st != TS_OK) {
      ts_model_destroy(*out);
      *out = NULL;
    }
  }
  return st;
}

ts_status ts_model_load(ts_model** out, const char* path, char* err, size_t err_sz) {
  return ts_model_load_with(out, path, NULL, err, err_sz);
}
