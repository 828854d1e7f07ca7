// torquesize: the robot model writer (YAML, see SPEC.md "Robot model (YAML)").
//
// Writes the "as given" fields of a model (never the derived `dv`) in the form the loader reads,
// so that loading the text gives back the same model, every as-given double bit for bit. Only
// fields that differ from the loader's defaults are written where a default exists (spring,
// friction, actuator fields, payload, tool); kinematics, link and gravity are always written.
// Plain stdio, deterministic output: the same model always gives the same bytes.
//
// The writer runs twice over the model: a dry run that only checks that every value it is going
// to write has a text (finite numbers, valid enumerations, envelope sizes), then the real run.
// So on TS_ERR_INPUT nothing has been written.
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "drivetrain_yaml.h"
#include "text_util.h"
#include "torquesize/model.h"

// until include/torquesize/model.h declares it (the declaration there supersedes this one)

//------------------------------------------------------------------------------------------------
// Output with one sticky status
//------------------------------------------------------------------------------------------------

typedef struct wr {
  FILE* f;       // NULL in the dry run
  ts_status st;  // first failure, TS_OK while none
} wr;

static void put(wr* w, const char* s) {
  if (w->f && w->st == TS_OK && fputs(s, w->f) == EOF) w->st = TS_ERR_IO;
}

static void put_char(wr* w, char c) {
  if (w->f && w->st == TS_OK && fputc((unsigned char)c, w->f) == EOF) w->st = TS_ERR_IO;
}

// the value has no YAML text (a NaN or an infinity, a bad enumeration): refuse the model
static void bad(wr* w) {
  if (w->st == TS_OK) w->st = TS_ERR_INPUT;
}

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

//------------------------------------------------------------------------------------------------
// Scalars
//------------------------------------------------------------------------------------------------

static void put_num(wr* w, double v) {
  if (!isfinite(v)) {
    bad(w);
    return;
  }
  char buf[32];
  ts_fmt_shortest(buf, v);
  put(w, buf);
}

// "[x, y, z]"
static void put_vec(wr* w, const double* v, int k) {
  put_char(w, '[');
  for (int i = 0; i < k; i++) {
    if (i) put(w, ", ");
    put_num(w, v[i]);
  }
  put_char(w, ']');
}

// "KEY: NUMBER" / "KEY: [..]" with the given indentation, one line
static void line_num(wr* w, const char* indent, const char* key, double v) {
  put(w, indent);
  put(w, key);
  put(w, ": ");
  put_num(w, v);
  put_char(w, '\n');
}

static void line_vec(wr* w, const char* indent, const char* key, const double* v, int k) {
  put(w, indent);
  put(w, key);
  put(w, ": ");
  put_vec(w, v, k);
  put_char(w, '\n');
}

static int is_alpha(unsigned char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
static int is_digit(unsigned char c) { return c >= '0' && c <= '9'; }

// the length of a name held in a TS_NAME_MAX array; -1 when it is not NUL-terminated there
static int name_len(const char name[TS_NAME_MAX]) {
  const char* z = memchr(name, '\0', TS_NAME_MAX);
  return z ? (int)(z - name) : -1;
}

// a plain scalar that every YAML reader takes as this string: a letter or '_', then letters,
// digits, '_' and '-', and not a word that YAML 1.1 or 1.2 reads as null or a boolean
static int plain_safe(const char* s) {
  static const char* const reserved[] = {"null", "true", "false", "yes", "no",
                                         "on",   "off",  "y",     "n",   NULL};
  if (!(is_alpha((unsigned char)s[0]) || s[0] == '_')) return 0;
  for (const char* c = s; *c; c++) {
    unsigned char u = (unsigned char)*c;
    if (!(is_alpha(u) || is_digit(u) || u == '_' || u == '-')) return 0;
  }
  for (const char* const* r = reserved; *r; r++) {
    size_t k = strlen(*r);
    if (strlen(s) != k) continue;
    size_t i = 0;
    while (i < k && (s[i] | 0x20) == (*r)[i]) i++;
    if (i == k) return 0;
  }
  return 1;
}

// the code point of the UTF-8 sequence at s in *cp and its length (1 to 4); 0 when the bytes
// are not well-formed UTF-8 (a stray continuation byte, an overlong form, a surrogate, > U+10FFFF)
static int utf8_next(const unsigned char* s, unsigned* cp) {
  unsigned c = s[0];
  int k = 0;
  if (c < 0x80) {
    k = 1;
  } else if ((c & 0xe0) == 0xc0) {
    k = 2;
  } else if ((c & 0xf0) == 0xe0) {
    k = 3;
  } else if ((c & 0xf8) == 0xf0) {
    k = 4;
  }
  if (!k) return 0;
  unsigned v = k == 1 ? c : c & (0x7fu >> k);
  for (int i = 1; i < k; i++) {
    if ((s[i] & 0xc0) != 0x80) return 0;  // also stops at the NUL
    v = (v << 6) | (s[i] & 0x3fu);
  }
  static const unsigned min[5] = {0, 0, 0x80, 0x800, 0x10000};
  if (v < min[k] || v > 0x10ffff || (v >= 0xd800 && v <= 0xdfff)) return 0;
  *cp = v;
  return k;
}

// a code point YAML writes only escaped: C0 and C1 controls, DEL, the line and paragraph
// separators, the byte order mark
static int needs_escape(unsigned cp) {
  return cp < 0x20 || (cp >= 0x7f && cp <= 0x9f) || cp == 0x2028 || cp == 0x2029 || cp == 0xfeff;
}

// a name: plain when safe, else a YAML double-quoted string with the quote, the backslash and
// the code points of needs_escape() escaped, other UTF-8 text copied; a name that is not UTF-8
// has no YAML text
static void put_name(wr* w, const char name[TS_NAME_MAX]) {
  if (name_len(name) < 0) {
    bad(w);
    return;
  }
  if (plain_safe(name)) {
    put(w, name);
    return;
  }
  put_char(w, '"');
  for (const unsigned char* c = (const unsigned char*)name; *c;) {
    unsigned cp = 0;
    int k = utf8_next(c, &cp);
    if (!k) {
      bad(w);
      return;
    }
    char esc[16];
    if (cp == '"' || cp == '\\') {
      snprintf(esc, sizeof esc, "\\%c", (char)cp);
    } else if (cp == '\t') {
      snprintf(esc, sizeof esc, "\\t");
    } else if (cp == '\n') {
      snprintf(esc, sizeof esc, "\\n");
    } else if (cp == '\r') {
      snprintf(esc, sizeof esc, "\\r");
    } else if (cp == 0x85 || cp == 0x2028 || cp == 0x2029) {
      snprintf(esc, sizeof esc, "\\%c", cp == 0x85 ? 'N' : cp == 0x2028 ? 'L' : 'P');
    } else if (cp <= 0xff && needs_escape(cp)) {
      snprintf(esc, sizeof esc, "\\x%02x", cp);
    } else if (needs_escape(cp)) {
      snprintf(esc, sizeof esc, "\\u%04x", cp);
    } else {
      memcpy(esc, c, (size_t)k);
      esc[k] = '\0';
    }
    put(w, esc);
    c += k;
  }
  put_char(w, '"');
}

// the first comment line; a character of the source path that a comment cannot hold (a control
// character, a line separator, a byte that is not UTF-8) becomes '?', so that the comment stays
// one line and the file stays readable YAML
static void put_header(wr* w, const ts_model* m) {
  put(w, "# written by torquesize ");
  put(w, ts_version());
  put(w, " from ");
  const char* src = m->source ? m->source : "memory";
  for (const unsigned char* c = (const unsigned char*)src; *c;) {
    unsigned cp = 0;
    int k = utf8_next(c, &cp);
    if (!k || needs_escape(cp)) {
      put_char(w, '?');
      c += k ? k : 1;
      continue;
    }
    for (int i = 0; i < k; i++) put_char(w, (char)c[i]);
    c += k;
  }
  put_char(w, '\n');
}

//------------------------------------------------------------------------------------------------
// Blocks
//------------------------------------------------------------------------------------------------

// the kinematics block: dh / mdh {a, alpha, d, theta}, or origin {xyz, rpy} and axis
static void put_kinematics(wr* w, const ts_joint* j) {
  if (j->kin == TS_KIN_DH || j->kin == TS_KIN_MDH) {
    put(w, j->kin == TS_KIN_DH ? "    dh: {a: " : "    mdh: {a: ");
    put_num(w, j->a);
    put(w, ", alpha: ");
    put_num(w, j->alpha);
    put(w, ", d: ");
    put_num(w, j->d);
    put(w, ", theta: ");
    put_num(w, j->theta);
    put(w, "}\n");
  } else if (j->kin == TS_KIN_ORIGIN) {
    put(w, "    origin: {xyz: ");
    put_vec(w, j->xyz, 3);
    put(w, ", rpy: ");
    put_vec(w, j->rpy, 3);
    put(w, "}\n");
    line_vec(w, "    ", "axis", j->axis, 3);
  } else {
    bad(w);
  }
}

// link: shape (+ density, or mass), or mass, com and inertia
static void put_link(wr* w, const ts_joint* j) {
  static const char* const in = "      ";
  put(w, "    link:\n");
  if (j->shape == TS_SHAPE_ROD || j->shape == TS_SHAPE_POINT) {
    put(w, j->shape == TS_SHAPE_ROD ? "      shape: rod\n" : "      shape: point\n");
    if (!isnan(j->density)) {
      line_num(w, in, "density", j->density);
    } else {
      line_num(w, in, "mass", j->link.mass);
    }
  } else if (j->shape == TS_SHAPE_NONE) {
    line_num(w, in, "mass", j->link.mass);
    line_vec(w, in, "com", j->link.com, 3);
    line_vec(w, in, "inertia", j->link.inertia, 6);
  } else if (j->shape == TS_SHAPE_TUBE) {
    const ts_tube* t = &j->tube;
    put(w, "      tube:\n");
    line_num(w, "        ", "outer_diameter", t->outer_diameter);
    line_num(w, "        ", "wall", t->wall);
    const char* mat = ts_material_name(t->material);
    if (t->material == TS_MAT_CUSTOM) {
      put(w, "        material:\n");
      line_num(w, "          ", "density", t->density);
      line_num(w, "          ", "youngs_modulus", t->youngs_modulus);
    } else if (mat) {
      put(w, "        material: ");
      put(w, mat);
      put(w, "\n");
    } else {
      bad(w);
    }
  } else {
    bad(w);
  }
  if (j->n_add > 0) {
    put(w, "      add:\n");
    for (int k = 0; k < j->n_add && k < TS_ADD_MAX; k++) {
      put(w, "        - mass: ");
      put_num(w, j->add[k].mass);
      put(w, "\n");
      line_vec(w, "          ", "com", j->add[k].com, 3);
      line_vec(w, "          ", "inertia", j->add[k].inertia, 6);
    }
  }
}

// the drive train's parts (only those given), each field that differs from its absent value;
// speeds in rad/s, as the loader reads a plain number
static void put_train(wr* w, const ts_joint* j) {
  const ts_drivetrain* t = &j->train;
  for (int p = 0; p < TS_DT_PARTS; p++) {
    const ts_dt_part* part = &ts_dt_parts[p];
    const char* base = (const char*)t + part->off;
    int given = p == 0   ? t->gear.type != TS_GEAR_NONE
                : p == 1 ? t->bearing.given
                : p == 2 ? t->motor.given
                : p == 3 ? t->brake.given
                         : t->drive.given;
    if (!given) continue;
    // a block with nothing but defaults is written as an empty mapping
    int fields = p == 0;
    for (const ts_dt_field* f = part->fields; f->key && !fields; f++) {
      double v;
      memcpy(&v, base + f->off, sizeof v);
      fields = !(isnan(v) && (f->k == TS_DT_POS || f->k == TS_DT_SPEED)) &&
               !(same_bits(v, 0.0) && (f->k == TS_DT_NONNEG || f->k == TS_DT_ANY));
    }
    if ((p == 0 && t->gear.name[0]) || (p == 2 && t->motor.name[0])) fields = 1;
    put(w, "    ");
    put(w, part->name);
    put(w, fields ? ":\n" : ": {}\n");
    const char* nm = p == 0 ? t->gear.name : p == 2 ? t->motor.name : "";
    if (nm[0]) {
      char nb[TS_NAME_MAX];
      snprintf(nb, sizeof nb, "%s", nm);
      put(w, "      name: ");
      put_name(w, nb);
      put_char(w, '\n');
    }
    if (p == 0) {
      const char* type = ts_gear_type_name(t->gear.type);
      if (!type) {
        bad(w);
        return;
      }
      put(w, "      type: ");
      put(w, type);
      put_char(w, '\n');
      if (t->gear.n_efficiency < 0 || t->gear.n_efficiency == 1 ||
          t->gear.n_efficiency > TS_EFFICIENCY_CURVE_MAX) {
        bad(w);
        return;
      }
      if (t->gear.n_efficiency > 0) {
        put(w, "      efficiency: [");
        for (int k = 0; k < t->gear.n_efficiency; k++) {
          if (k) put(w, ", ");
          put_vec(w, t->gear.efficiency_curve[k], 2);
        }
        put(w, "]\n");
      } else if (!same_bits(t->gear.efficiency, 1.0)) {
        line_num(w, "      ", "efficiency", t->gear.efficiency);
      }
    }
    for (const ts_dt_field* f = part->fields; f->key; f++) {
      double v;
      memcpy(&v, base + f->off, sizeof v);
      if (isnan(v) && (f->k == TS_DT_POS || f->k == TS_DT_SPEED)) continue;
      if (same_bits(v, 0.0) && (f->k == TS_DT_NONNEG || f->k == TS_DT_ANY)) continue;
      if (f->k == TS_DT_SPEED) {
        // a speed with its unit, so that no reader takes a large number for rpm
        if (!isfinite(v)) {
          bad(w);
          continue;
        }
        char buf[48];
        put(w, "      ");
        put(w, f->key);
        put(w, ": \"");
        put(w, ts_fmt_shortest(buf, v));
        put(w, " rad/s\"\n");
      } else {
        line_num(w, "      ", f->key, v);
      }
    }
  }
  if (!isnan(j->range[0]) || !isnan(j->range[1])) line_vec(w, "    ", "range", j->range, 2);
}

// actuator: only the fields that differ from the loader's defaults (and that no part of the
// drive train gives); nothing when none does
static void put_actuator(wr* w, const ts_joint* j) {
  static const char* const in = "      ";
  const ts_actuator* a = &j->act;
  const ts_drivetrain* t = &j->train;
  int has_gear = t->gear.type != TS_GEAR_NONE;
  int has_input = has_gear || t->motor.given || t->brake.given;
  int gear = !has_gear && (a->has_gear_ratio || !same_bits(a->gear_ratio, 1.0));
  int rotor = !has_input && !same_bits(a->rotor_inertia, 0.0), mass = !same_bits(a->mass, 0.0);
  int eff = !has_gear && !same_bits(a->efficiency, 1.0);
  if (a->n_envelope < 0 || a->n_envelope == 1 || a->n_envelope > TS_ENVELOPE_MAX) {
    bad(w);
    return;
  }
  if (isnan(a->peak) && isnan(a->continuous) && isnan(a->max_speed) && a->n_envelope == 0 &&
      !gear && !rotor && !mass && !eff) {
    return;
  }
  put(w, "    actuator:\n");
  if (!isnan(a->peak)) line_num(w, in, "peak", a->peak);
  if (!isnan(a->continuous)) line_num(w, in, "continuous", a->continuous);
  if (!isnan(a->max_speed)) line_num(w, in, "max_speed", a->max_speed);
  if (a->n_envelope > 0) {
    put(w, "      envelope: [");
    for (int k = 0; k < a->n_envelope; k++) {
      if (k) put(w, ", ");
      put_vec(w, a->envelope[k], 2);
    }
    put(w, "]\n");
  }
  if (gear) line_num(w, in, "gear_ratio", a->gear_ratio);
  if (rotor) line_num(w, in, "rotor_inertia", a->rotor_inertia);
  if (eff) line_num(w, in, "efficiency", a->efficiency);
  if (mass) line_num(w, in, "mass", a->mass);
}

static void put_joint(wr* w, const ts_joint* j) {
  put(w, "  - name: ");
  put_name(w, j->name);
  put_char(w, '\n');
  if (j->type == TS_JOINT_REVOLUTE || j->type == TS_JOINT_PRISMATIC) {
    put(w, j->type == TS_JOINT_REVOLUTE ? "    type: revolute\n" : "    type: prismatic\n");
  } else {
    bad(w);
  }
  put_kinematics(w, j);
  put_link(w, j);
  // spring and friction: both keys when either differs from 0 (a -0.0 counts: bit for bit)
  if (!same_bits(j->stiffness, 0.0) || !same_bits(j->rest, 0.0)) {
    put(w, "    spring: {stiffness: ");
    put_num(w, j->stiffness);
    put(w, ", rest: ");
    put_num(w, j->rest);
    put(w, "}\n");
  }
  if (!same_bits(j->viscous, 0.0) || !same_bits(j->coulomb, 0.0)) {
    put(w, "    friction: {viscous: ");
    put_num(w, j->viscous);
    put(w, ", coulomb: ");
    put_num(w, j->coulomb);
    put(w, "}\n");
  }
  put_actuator(w, j);
  put_train(w, j);
}

static int all_zero(const double* v, int k) {
  for (int i = 0; i < k; i++) {
    if (!same_bits(v[i], 0.0)) return 0;
  }
  return 1;
}

// the wrench the tool applies to its surroundings, whole, where one was given
static void put_external(wr* w, const ts_external* e) {
  if (!e->given) return;
  const char* frame = ts_ext_frame_name(e->frame);
  if (!frame) {
    bad(w);
    return;
  }
  put(w, "external: {force: ");
  put_vec(w, e->force, 3);
  put(w, ", moment: ");
  put_vec(w, e->moment, 3);
  put(w, ", frame: ");
  put(w, frame);
  put(w, "}\n");
}

static void put_model(wr* w, const ts_model* m) {
  put_header(w, m);
  put(w, "name: ");
  put_name(w, m->name);
  put_char(w, '\n');
  line_vec(w, "", "gravity", m->gravity, 3);
  put(w, "joints:\n");
  for (int i = 0; i < m->n; i++) put_joint(w, &m->joints[i]);
  const ts_inertial* p = &m->payload;
  if (!same_bits(p->mass, 0.0) || !all_zero(p->com, 3) || !all_zero(p->inertia, 6)) {
    put(w, "payload:\n");
    line_num(w, "  ", "mass", p->mass);
    line_vec(w, "  ", "com", p->com, 3);
    line_vec(w, "  ", "inertia", p->inertia, 6);
  }
  if (m->bus.given) {
    int any = !isnan(m->bus.voltage) || !isnan(m->bus.capacitance) || !isnan(m->bus.max_voltage);
    put(w, any ? "bus:\n" : "bus: {}\n");
    if (!isnan(m->bus.voltage)) line_num(w, "  ", "voltage", m->bus.voltage);
    if (!isnan(m->bus.capacitance)) line_num(w, "  ", "capacitance", m->bus.capacitance);
    if (!isnan(m->bus.max_voltage)) line_num(w, "  ", "max_voltage", m->bus.max_voltage);
  }
  if (!all_zero(m->tool_xyz, 3) || !all_zero(m->tool_rpy, 3)) {
    put(w, "tool: {xyz: ");
    put_vec(w, m->tool_xyz, 3);
    put(w, ", rpy: ");
    put_vec(w, m->tool_rpy, 3);
    put(w, "}\n");
  }
  put_external(w, &m->external);
}

//------------------------------------------------------------------------------------------------
// Public entry point
//------------------------------------------------------------------------------------------------

ts_status ts_model_write_yaml(const ts_model* m, FILE* f) {
  if (!m || !f || !m->joints || m->n < 1 || m->n > TS_MAX_DOF) return TS_ERR_USAGE;
  // dry run: every value has a text
  wr w = {NULL, TS_OK};
  put_model(&w, m);
  if (w.st != TS_OK) return w.st;
  w.f = f;
  put_model(&w, m);
  if (fflush(f) != 0 || ferror(f)) return TS_ERR_IO;
  return w.st;
}
