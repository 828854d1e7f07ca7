// Tests of link geometry and stiffness (model.h ts_tube, path.h scaling rules, stiffness.h)
// against closed forms written out here: a hollow cylinder's mass m = rho pi (ro^2 - ri^2) L and
// inertias m (ro^2 + ri^2) / 2 and m (3 (ro^2 + ri^2) + L^2) / 12; the cantilever's end
// deflection P L^3 / 3 E I + w L^4 / 8 E I; two collinear tubes of one section bending as one of
// their summed length; a gear's torsion m g L^2 / k at the tool; the series stiffness
// 1 / (1 / k_g + L / 3 E I) in the modes; a rod given by mass, COM and inertia stretched by the
// length rule into the rod of the new length.
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"
#include "test_load.h"
#include "test_shell.h"
#include "test_readme.h"
#include "torquesize/torquesize.h"

static const double k_pi = 3.14159265358979323846;

// Under AddressSanitizer (about ten times slower) the design studies run with a small evaluation
// budget and their numbers are not compared: the Release pass compares them; the sanitizers watch
// the same code on the short runs.
#if defined(__SANITIZE_ADDRESS__)
static const int k_sanitized = 1;
#else
static const int k_sanitized = 0;
#endif

// the tube design study, or under the sanitizers a copy with 40 evaluations, into path
static void tube_design(char* path, size_t sz) {
  if (!k_sanitized) {
    snprintf(path, sz, "%s/data/planar2r_tube_design.yaml", TS_SOURCE_DIR);
    return;
  }
  snprintf(path, sz, "%s/short_design.yaml", dir);
  // the bundled design with its max_evaluations line replaced
  char src[400], text[8192];
  snprintf(src, sizeof src, "%s/data/planar2r_tube_design.yaml", TS_SOURCE_DIR);
  FILE* f = fopen(src, "rb");
  assert_non_null(f);
  size_t len = fread(text, 1, sizeof text - 1, f);
  fclose(f);
  text[len] = 0;
  char* at = strstr(text, "\nmax_evaluations:");
  assert_non_null(at);
  snprintf(at, sizeof text - (size_t)(at - text), "\nmax_evaluations: 40\n");
  write_file("short_design.yaml", text);
}

static void assert_close(double got, double want, double rel) {
  double tol = rel * fmax(1e-300, fabs(want));
  if (!(fabs(got - want) <= tol)) fail_msg("got %.17g want %.17g (tol %g)", got, want, tol);
}

// the error message of a model that must not load
static void load_fails(const char* yaml, const char* want) {
  ts_model* m = NULL;
  char err[512] = "";
  ts_status st = ts_model_load_string(&m, yaml, strlen(yaml), "bad.yaml", err, sizeof err);
  if (st != TS_ERR_INPUT) fail_msg("loaded (status %d), wanted an error with '%s'", st, want);
  if (!strstr(err, want)) fail_msg("error '%s' lacks '%s'", err, want);
  if (strncmp(err, "bad.yaml:", 9) != 0) fail_msg("error '%s' has no FILE:LINE:COL", err);
  assert_null(m);
}

// a tube of aluminium along a tilted segment (origin joint, tool at [0.3, 0, 0.4]: L = 0.5)
static const char k_tilted[] =
    "gravity: [0, 0, -9.81]\n"
    "joints:\n"
    "  - name: arm\n"
    "    type: revolute\n"
    "    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}\n"
    "    axis: [0, 0, 1]\n"
    "    link: {tube: {outer_diameter: 0.08, wall: 0.004, material: aluminium}}\n"
    "tool: {xyz: [0.3, 0, 0.4]}\n";

static void tube_mass_and_inertia(void** state) {
  (void)state;
  ts_model* m = load_text(k_tilted);
  const ts_joint_derived* dv = &m->joints[0].dv;
  double ro = 0.04, ri = 0.036, L = 0.5, rho = 2700;
  double mass = rho * k_pi * (ro * ro - ri * ri) * L;
  assert_close(dv->length, L, 1e-15);
  assert_close(dv->link.mass, mass, 1e-14);
  assert_close(dv->tube_mass, mass, 1e-14);
  assert_close(mass, 1.28931, 1e-5);  // worked by hand: 2700 pi 0.000152 0.5
  assert_close(dv->link.com[0], 0.15, 1e-15);
  assert_close(dv->link.com[2], 0.2, 1e-15);
  // the tensor about the COM: Ia along e = (0.6, 0, 0.8), It across it
  double Ia = 0.5 * mass * (ro * ro + ri * ri), It = mass * (3 * (ro * ro + ri * ri) + L * L) / 12;
  double e[3] = {0.6, 0, 0.8};
  const double* I6 = dv->link.inertia;
  double I[3][3] = {{I6[0], I6[3], I6[4]}, {I6[3], I6[1], I6[5]}, {I6[4], I6[5], I6[2]}};
  double Ie = 0, u[3] = {0.8, 0, -0.6}, Iu = 0, Iy = I[1][1];
  for (int r = 0; r < 3; r++) {
    for (int c = 0; c < 3; c++) Ie += e[r] * I[r][c] * e[c], Iu += u[r] * I[r][c] * u[c];
  }
  assert_close(Ie, Ia, 1e-13);
  assert_close(Iu, It, 1e-13);
  assert_close(Iy, It, 1e-13);
  assert_close(I[0][2], (Ia - It) * 0.6 * 0.8, 1e-13);
  // E I = E pi (ro^4 - ri^4) / 4
  assert_close(dv->bending, 68.9e9 * k_pi * (pow(ro, 4) - pow(ri, 4)) / 4, 1e-13);
  ts_model_destroy(m);
}

static void tube_solid_bar_and_custom_material(void** state) {
  (void)state;
  // wall = D / 2: a solid bar, m r^2 / 2 about its axis
  ts_model* m = load_text(
      "joints:\n"
      "  - name: a\n"
      "    type: revolute\n"
      "    mdh: {a: 0, alpha: 0, d: 0, theta: 0}\n"
      "    link: {tube: {outer_diameter: 0.02, wall: 0.01, material: {density: 1000, "
      "youngs_modulus: 2e9}}}\n"
      "tool: {xyz: [0, 0, 1.0]}\n");
  const ts_joint_derived* dv = &m->joints[0].dv;
  double mass = 1000 * k_pi * 0.01 * 0.01 * 1.0;
  assert_close(dv->link.mass, mass, 1e-14);
  assert_close(dv->link.inertia[2], 0.5 * mass * 1e-4, 1e-13);         // about z, the axis
  assert_close(dv->link.inertia[0], mass * (3e-4 + 1.0) / 12, 1e-13);  // across
  assert_close(dv->bending, 2e9 * k_pi * 1e-8 / 4, 1e-13);
  assert_int_equal(m->joints[0].tube.material, TS_MAT_CUSTOM);
  ts_model_destroy(m);
}

static void added_bodies_join_the_link(void** state) {
  (void)state;
  ts_model* m = load_text(
      "joints:\n"
      "  - name: a\n"
      "    type: revolute\n"
      "    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}\n"
      "    axis: [0, 0, 1]\n"
      "    link:\n"
      "      tube: {outer_diameter: 0.05, wall: 0.003, material: steel}\n"
      "      add:\n"
      "        - {mass: 1.5, com: [0.8, 0, 0]}\n"
      "        - {mass: 0.5, com: [0.2, 0.1, 0], inertia: [0.01, 0.01, 0.01, 0, 0, 0]}\n"
      "tool: {xyz: [0.8, 0, 0]}\n");
  const ts_joint_derived* dv = &m->joints[0].dv;
  double mt = 7850 * k_pi * (0.025 * 0.025 - 0.022 * 0.022) * 0.8;
  double M = mt + 2.0;
  assert_close(dv->link.mass, M, 1e-14);
  assert_close(dv->tube_mass, mt, 1e-14);
  assert_close(dv->link.com[0], (mt * 0.4 + 1.5 * 0.8 + 0.5 * 0.2) / M, 1e-14);
  assert_close(dv->link.com[1], 0.5 * 0.1 / M, 1e-14);
  // izz about the origin: the tube's It + mt 0.4^2, 1.5 0.8^2, 0.01 + 0.5 (0.2^2 + 0.1^2)
  double r2 = 0.025 * 0.025 + 0.022 * 0.022;
  double Izz_o = mt * (3 * r2 + 0.64) / 12 + mt * 0.16 + 1.5 * 0.64 + 0.01 + 0.5 * 0.05;
  double c[2] = {dv->link.com[0], dv->link.com[1]};
  assert_close(dv->link.inertia[2] + M * (c[0] * c[0] + c[1] * c[1]), Izz_o, 1e-13);
  assert_close(m->joints[0].dv.I_o[8], Izz_o, 1e-13);
  ts_model_destroy(m);
}

// one horizontal tube turning about a vertical axis (gravity holds no joint torque), a point
// payload at its end: the end drops by P L^3 / 3 E I + w L^4 / 8 E I
static void cantilever_deflection(void** state) {
  (void)state;
  ts_model* m = load_text(
      "gravity: [0, 0, -9.81]\n"
      "joints:\n"
      "  - name: a\n"
      "    type: revolute\n"
      "    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}\n"
      "    axis: [0, 0, 1]\n"
      "    link: {tube: {outer_diameter: 0.03, wall: 0.002, material: aluminium}}\n"
      "tool: {xyz: [0.6, 0, 0]}\n"
      "payload: {mass: 2.0}\n");
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  const ts_joint_derived* dv = &m->joints[0].dv;
  double L = 0.6, EI = dv->bending, P = 2.0 * 9.81, wl = dv->tube_mass * 9.81 / L;
  double want = P * L * L * L / (3 * EI) + wl * L * L * L * L / (8 * EI);
  for (int k = 0; k < 3; k++) {
    double q = 0.7 * k;  // turning about the vertical changes nothing
    ts_deflection d;
    ts_stiff_deflection(m, w, &q, &d);
    assert_close(d.d[2], -want, 1e-12);
    assert_close(d.norm, want, 1e-12);
    assert_close(d.tubes, want, 1e-12);
    assert_true(d.gears == 0);
    assert_true(fabs(d.d[0]) + fabs(d.d[1]) < 1e-15);
  }
  // worked by hand: E I = 68.9e9 pi (0.015^4 - 0.013^4) / 4 = 1193.97 N m^2, a tube of 0.28501 kg:
  // 19.62 0.216 / 3581.9 + 4.6599 0.1296 / 9551.8 = 0.0011831 + 0.0000632 = 0.0012464 m
  assert_close(EI, 68.9e9 * k_pi * (pow(0.015, 4) - pow(0.013, 4)) / 4, 1e-13);
  assert_close(EI, 1193.97, 1e-5);
  assert_close(want, 0.0012464, 1e-4);
  // an external wrench pressing down with 50 N at the tool adds 50 L^3 / 3 E I upwards
  m->external.given = 1;
  m->external.force[2] = -50;
  double q = 0;
  ts_deflection d;
  ts_stiff_deflection(m, w, &q, &d);
  assert_close(d.d[2], -want + 50 * L * L * L / (3 * EI), 1e-12);
  ts_dyn_ws_destroy(w);
  ts_model_destroy(m);
}

// two collinear tubes of one section, jointed by a revolute joint that a stiff... here rigid in
// bending terms: a joint about the vertical axis carries no gravity torque, so the chain is one
// beam of length L1 + L2 for the vertical load: P L^3 / 3 E I + w L^4 / 8 E I
static void two_tubes_bend_as_one(void** state) {
  (void)state;
  ts_model* m = load_text(
      "gravity: [0, 0, -9.81]\n"
      "joints:\n"
      "  - name: a\n"
      "    type: revolute\n"
      "    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}\n"
      "    axis: [0, 0, 1]\n"
      "    link: {tube: {outer_diameter: 0.04, wall: 0.003, material: carbon}}\n"
      "  - name: b\n"
      "    type: revolute\n"
      "    origin: {xyz: [0.35, 0, 0], rpy: [0, 0, 0]}\n"
      "    axis: [0, 0, 1]\n"
      "    link: {tube: {outer_diameter: 0.04, wall: 0.003, material: carbon}}\n"
      "tool: {xyz: [0.45, 0, 0]}\n"
      "payload: {mass: 1.2}\n");
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  double L = 0.8, EI = m->joints[0].dv.bending, P = 1.2 * 9.81;
  double wl = m->joints[0].dv.tube_mass * 9.81 / 0.35;
  assert_close(m->joints[1].dv.tube_mass * 9.81 / 0.45, wl, 1e-14);
  double want = P * L * L * L / (3 * EI) + wl * pow(L, 4) / (8 * EI);
  double q[2] = {0, 0};
  ts_deflection d;
  ts_stiff_deflection(m, w, q, &d);
  assert_close(d.d[2], -want, 1e-12);
  // the elbow turned by 90 degrees: the end of the first tube turns (bending and twist-free
  // rotation), the second tube's own bending adds; by hand, with the load P2 = P + w L2 at
  // the tool, the first tube's end sees P2 and the couple of its 0.45 m offset (torsion: not
  // modelled), so the tool drops by the first tube's end displacement plus the second's
  q[1] = k_pi / 2;
  ts_stiff_deflection(m, w, q, &d);
  double L1 = 0.35, L2 = 0.45, P2 = P + wl * L2;
  double d1 = P2 * pow(L1, 3) / (3 * EI) + wl * pow(L1, 4) / (8 * EI);
  double d2 = P * pow(L2, 3) / (3 * EI) + wl * pow(L2, 4) / (8 * EI);
  // the first tube's end rotation about its own axis is torsion (not modelled); its rotation
  // across (about y) moves the tool, which now lies at y = 0.45 beside the end, not at all
  assert_close(d.d[2], -(d1 + d2), 1e-12);
  ts_dyn_ws_destroy(w);
  ts_model_destroy(m);
}

// a gear of stiffness k under a horizontal arm holding m at L: dq = m g L / k, drop L dq
static void gear_torsion_at_the_tool(void** state) {
  (void)state;
  ts_model* m = load_text(
      "gravity: [0, 0, -9.81]\n"
      "joints:\n"
      "  - name: a\n"
      "    type: revolute\n"
      "    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}\n"
      "    axis: [0, 1, 0]\n"
      "    link: {mass: 0, com: [0, 0, 0], inertia: [0, 0, 0, 0, 0, 0]}\n"
      "    gear: {type: strain_wave, ratio: 100, stiffness: 2.0e4}\n"
      "tool: {xyz: [0.5, 0, 0]}\n"
      "payload: {mass: 3.0}\n");
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  double q = 0;
  ts_deflection d;
  ts_stiff_deflection(m, w, &q, &d);
  double want = 3.0 * 9.81 * 0.25 / 2.0e4;
  assert_close(d.d[2], -want, 1e-12);
  assert_close(d.gears, want, 1e-12);
  assert_true(d.tubes == 0);
  // modes: the gear alone, w^2 = k / (m L^2)
  double w2, work[4];
  assert_int_equal(ts_modes(m, w, &w2, NULL, work, &q), TS_OK);
  assert_close(ts_stiff_joint(m, 0), 2.0e4, 1e-15);
  ts_dyn_ws_destroy(w);
  ts_model_destroy(m);
}

// a horizontal tube on a gear about the vertical, a payload at its end, no gravity torque: the
// modes see k = 1 / (1 / k_g + L / 3 E I), and w^2 = k / I about the axis
static void series_stiffness_in_the_modes(void** state) {
  (void)state;
  ts_model* m = load_text(
      "gravity: [0, 0, -9.81]\n"
      "joints:\n"
      "  - name: a\n"
      "    type: revolute\n"
      "    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}\n"
      "    axis: [0, 0, 1]\n"
      "    link: {tube: {outer_diameter: 0.03, wall: 0.002, material: aluminium}}\n"
      "    gear: {type: strain_wave, ratio: 100, stiffness: 1.0e4}\n"
      "tool: {xyz: [0.6, 0, 0]}\n"
      "payload: {mass: 2.0}\n");
  const ts_joint_derived* dv = &m->joints[0].dv;
  double L = 0.6, EI = dv->bending;
  double k = 1.0 / (1.0 / 1.0e4 + L / (3 * EI));
  assert_close(ts_stiff_joint(m, 0), k, 1e-14);
  // inertia about the axis: payload m L^2, tube It + m (L/2)^2
  double r2 = 0.015 * 0.015 + 0.013 * 0.013, mt = dv->tube_mass;
  double I = 2.0 * L * L + mt * (3 * r2 + L * L) / 12 + mt * L * L / 4;
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  double q = 0.2, w2, work[4];
  assert_int_equal(ts_modes(m, w, &w2, NULL, work, &q), TS_OK);
  assert_close(w2, k / I, 1e-12);
  ts_dyn_ws_destroy(w);
  ts_model_destroy(m);
}

// the length rule: a rod written out as mass, COM and inertia, stretched, is the rod of the new
// length (dh: the link frame at the distal end; mdh: at the proximal end)
static void length_rule_stretches_a_rod(void** state) {
  (void)state;
  static const char* const forms[2] = {
      "joints:\n"
      "  - {name: a, type: revolute, dh: {a: 0.6, alpha: 0.3, d: 0.8, theta: 0},\n"
      "     link: {mass: 2, com: [-0.3, -0.1182015, -0.3795], inertia: [0, 0, 0, 0, 0, 0]}}\n",
      "joints:\n"
      "  - {name: a, type: revolute, mdh: {a: 0, alpha: 0, d: 0, theta: 0},\n"
      "     link: {mass: 2, com: [0.3, 0, 0.4], inertia: [0, 0, 0, 0, 0, 0]}}\n"
      "tool: {xyz: [0.6, 0, 0.8]}\n"};
  for (int f = 0; f < 2; f++) {
    ts_model* rod = load_text(
        f == 0 ? "joints:\n  - {name: a, type: revolute, dh: {a: 0.6, alpha: 0.3, d: 0.8, "
                 "theta: 0}, link: {shape: rod, mass: 2}}\n"
               : "joints:\n  - {name: a, type: revolute, mdh: {a: 0, alpha: 0, d: 0, theta: "
                 "0}, link: {shape: rod, mass: 2}}\n"
                 "tool: {xyz: [0.6, 0, 0.8]}\n");
    // the explicit form: the rod's derived values written out
    ts_model* m = load_text(forms[f]);
    m->joints[0].link = rod->joints[0].dv.link;
    assert_int_equal(ts_model_update(m, NULL, 0), TS_OK);
    char err[256];
    ts_path p;
    assert_int_equal(ts_path_parse(&p, m, "a.length", err, sizeof err), TS_OK);
    assert_non_null(p.rule);
    assert_non_null(strstr(p.rule, "length squared"));
    assert_int_equal(ts_model_set_path(m, "a.length", 1.6, err, sizeof err), TS_OK);
    assert_int_equal(ts_model_set_path(rod, "a.length", 1.6, err, sizeof err), TS_OK);
    for (int k = 0; k < 3; k++) {
      assert_close(m->joints[0].dv.link.com[k] + 1.0, rod->joints[0].dv.link.com[k] + 1.0, 1e-14);
    }
    for (int k = 0; k < 6; k++) {
      assert_close(m->joints[0].dv.link.inertia[k] + 1.0, rod->joints[0].dv.link.inertia[k] + 1.0,
                   1e-14);
    }
    // 2 (1.6)^2 / 12 across: the inertia grew as L^2 from 2 (1.0)^2 / 12
    assert_close(rod->joints[0].dv.length, 1.6, 1e-14);
    ts_model_destroy(m);
    ts_model_destroy(rod);
  }
}

static void mass_and_payload_rules(void** state) {
  (void)state;
  ts_model* m = load_text(
      "joints:\n"
      "  - {name: a, type: revolute, dh: {a: 0.5}, link: {mass: 8.06, com: [-0.2, 0, 0], inertia: "
      "[0.01, 0.334, "
      "0.334, 0, 0, 0]}}\n"
      "payload: {mass: 5, com: [0, 0, 0.05], inertia: [0.012, 0.012, 0.008, 0, 0, 0]}\n");
  char err[256];
  assert_int_equal(ts_model_set_path(m, "a.mass", 6.0, err, sizeof err), TS_OK);
  assert_close(m->joints[0].link.inertia[1], 0.334 * 6.0 / 8.06, 1e-14);
  assert_close(m->joints[0].link.inertia[0], 0.01 * 6.0 / 8.06, 1e-14);
  assert_close(m->joints[0].link.com[0], -0.2, 0);
  assert_int_equal(ts_model_set_path(m, "payload.mass", 2.5, err, sizeof err), TS_OK);
  assert_close(m->payload.inertia[0], 0.006, 1e-14);
  assert_close(m->payload.inertia[2], 0.004, 1e-14);
  assert_int_equal(ts_model_set_path(m, "payload.mass", 0, err, sizeof err), TS_OK);
  assert_true(m->payload.inertia[0] == 0 && m->payload.inertia[2] == 0);
  // the raw fields set only themselves
  assert_int_equal(ts_model_set_path(m, "a.link.mass", 3.0, err, sizeof err), TS_OK);
  assert_close(m->joints[0].link.inertia[1], 0.334 * 6.0 / 8.06, 1e-14);
  ts_model_destroy(m);
}

static void tube_paths(void** state) {
  (void)state;
  ts_model* m = load_text(k_tilted);
  char err[512];
  double m0 = m->joints[0].dv.link.mass;
  assert_int_equal(ts_model_set_path(m, "arm.wall", 0.002, err, sizeof err), TS_OK);
  assert_close(m->joints[0].dv.link.mass, 2700 * k_pi * (0.04 * 0.04 - 0.038 * 0.038) * 0.5, 1e-14);
  assert_int_equal(ts_model_set_path(m, "arm.outer_diameter", 0.1, err, sizeof err), TS_OK);
  assert_close(m->joints[0].dv.link.mass, 2700 * k_pi * (0.05 * 0.05 - 0.048 * 0.048) * 0.5, 1e-14);
  assert_int_equal(ts_model_set_path(m, "arm.length", 1.0, err, sizeof err), TS_OK);
  assert_close(m->joints[0].dv.link.com[0], 0.3, 1e-15);
  assert_true(m0 > 0);
  // refused: a tube's mass, a wall beyond half the diameter, a non-tube's wall
  ts_path p;
  assert_int_equal(ts_path_parse(&p, m, "arm.mass", err, sizeof err), TS_ERR_INPUT);
  assert_non_null(strstr(err, "outer_diameter"));
  assert_int_equal(ts_model_set_path(m, "arm.wall", 0.06, err, sizeof err), TS_ERR_INPUT);
  assert_non_null(strstr(err, "half its outer_diameter"));
  ts_model* r = load_text(
      "joints:\n  - {name: a, type: revolute, dh: {a: 1}, link: {shape: rod, mass: 1}}\n");
  assert_int_equal(ts_path_parse(&p, r, "a.wall", err, sizeof err), TS_ERR_INPUT);
  assert_non_null(strstr(err, "not a tube"));
  assert_int_equal(ts_path_parse(&p, r, "a.length", err, sizeof err), TS_OK);
  assert_null(p.rule);  // a rod follows its segment by definition
  ts_model_destroy(r);
  ts_model_destroy(m);
}

static void broken_geometry(void** state) {
  (void)state;
  static const char head[] =
      "joints:\n"
      "  - name: a\n"
      "    type: revolute\n"
      "    dh: {a: 0.5}\n";
  static const struct {
    const char* link;
    const char* want;
  } cases[] = {
      {"    link: {mass: 1, tube: {outer_diameter: 0.05, wall: 0.002, material: steel}}\n",
       "a tube gives the link's mass"},
      {"    link: {tube: {outer_diameter: 0.05, wall: 0.03, material: steel}}\n",
       "more than half the outer_diameter"},
      {"    link: {tube: {outer_diameter: 0.05, wall: 0, material: steel}}\n", "wall"},
      {"    link: {tube: {outer_diameter: -1, wall: 0.002, material: steel}}\n", "outer_diameter"},
      {"    link: {tube: {outer_diameter: 0.05, wall: 0.002, material: wood}}\n",
       "unknown material 'wood'"},
      {"    link: {tube: {outer_diameter: 0.05, wall: 0.002}}\n", "'material' is missing"},
      {"    link: {tube: {outer_diameter: 0.05, wall: 0.002, material: {density: 2000}}}\n",
       "'youngs_modulus' is missing"},
      {"    link: {tube: {outer_diameter: 0.05, wall: 0.002, material: steel, colour: red}}\n",
       "colour"},
      {"    link: {mass: 1, add: {mass: 1}}\n", "must be a list"},
      {"    link: {mass: 1, add: [{com: [0, 0, 0]}]}\n", "'mass' is missing"},
      {"    link: {mass: 1, add: [{mass: -1}]}\n", "mass"},
      {"    link: {mass: 1, add: [{mass: 1, inertia: [1, 1, -5, 0, 0, 0]}]}\n",
       "not positive semi-definite"},
      {"    link: {mass: 1, add: [{mass: 1}, {mass: 1}, {mass: 1}, {mass: 1}, {mass: 1}, "
       "{mass: 1}, {mass: 1}, {mass: 1}, {mass: 1}]}\n",
       "at most 8 bodies"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    char yaml[1024];
    snprintf(yaml, sizeof yaml, "%s%s", head, cases[i].link);
    load_fails(yaml, cases[i].want);
  }
  // a tube on a zero-length segment
  load_fails(
      "joints:\n  - {name: a, type: revolute, dh: {a: 0}, link: {tube: {outer_diameter: 0.05, "
      "wall: 0.002, "
      "material: steel}}}\n",
      "non-zero length");
}

static void write_round_trip(void** state) {
  (void)state;
  ts_model* m = load_text(
      "joints:\n"
      "  - name: a\n"
      "    type: revolute\n"
      "    dh: {a: 0.5}\n"
      "    link:\n"
      "      tube: {outer_diameter: 0.05, wall: 0.002, material: {density: 1550, youngs_modulus: "
      "1.2e11}}\n"
      "      add: [{mass: 0.7, com: [-0.1, 0, 0.02], inertia: [1e-3, 2e-3, 3e-3, 0, 0, 0]}]\n"
      "  - name: b\n"
      "    type: revolute\n"
      "    dh: {a: 0.4}\n"
      "    link: {tube: {outer_diameter: 0.04, wall: 0.003, material: carbon}}\n");
  char* buf = NULL;
  size_t len = 0;
  FILE* f = open_memstream(&buf, &len);
  assert_int_equal(ts_model_write_yaml(m, f), TS_OK);
  fclose(f);
  ts_model* r = load_text(buf);
  for (int i = 0; i < 2; i++) {
    const ts_joint *a = &m->joints[i], *b = &r->joints[i];
    assert_int_equal(a->shape, b->shape);
    assert_int_equal(a->tube.material, b->tube.material);
    assert_memory_equal(&a->tube, &b->tube, sizeof a->tube);
    assert_int_equal(a->n_add, b->n_add);
    assert_memory_equal(a->add, b->add, sizeof a->add);
    assert_memory_equal(&a->dv.link, &b->dv.link, sizeof a->dv.link);
  }
  free(buf);
  ts_model_destroy(r);
  ts_model_destroy(m);
}

// a mass-minimisation of the tube arm with only frequency_min: it stops where the lowest natural
// frequency over the cycle meets the bound, and says that constraint binds; with deflection_max
// as well, the static deflection meets its bound too (both checked by modes and stiffness anew)
static void min_mass_stops_at_stiffness(void** state) {
  (void)state;
  if (k_sanitized) skip();  // a converged search is its point (see k_sanitized)
  char path[512], err[1024];
  snprintf(path, sizeof path, "%s/data/planar2r_tube.yaml", TS_SOURCE_DIR);
  ts_model* m = NULL;
  if (ts_model_load(&m, path, err, sizeof err) != TS_OK) fail_msg("%s", err);
  snprintf(path, sizeof path, "%s/trajectories/planar2r_pick_place_200hz.csv", TS_SOURCE_DIR);
  ts_traj* tr = NULL;
  if (ts_traj_load(&tr, path, m, err, sizeof err) != TS_OK) fail_msg("%s", err);
  for (int with_defl = 0; with_defl < 2; with_defl++) {
    char text[1024];
    snprintf(text, sizeof text,
             "variables:\n"
             "  - {path: shoulder.outer_diameter, min: 0.03, max: 0.12}\n"
             "  - {path: shoulder.wall, min: 0.0015, max: 0.008}\n"
             "  - {path: elbow.outer_diameter, min: 0.03, max: 0.10}\n"
             "  - {path: elbow.wall, min: 0.0015, max: 0.006}\n"
             "objective: min_mass\n"
             "constraints: {margin: 0.1, frequency_min: 9%s}\n"
             "starts: 2\nmax_evaluations: 600\n",
             with_defl ? ", deflection_max: 0.0025" : "");
    ts_design* d = NULL;
    if (ts_design_load_string(&d, text, strlen(text), "design.yaml", m, err, sizeof err) != TS_OK) {
      fail_msg("%s", err);
    }
    ts_opt* o = NULL;
    if (ts_opt_create(&o, m, tr, d, NULL, err, sizeof err) != TS_OK) fail_msg("%s", err);
    ts_opt_result r;
    assert_int_equal(ts_opt_run(o, &r), TS_OK);
    assert_true(r.feasible);
    int found = 0;
    for (int k = 0; k < r.ncon; k++) {
      const ts_opt_constraint* c = &r.con[k];
      if (strcmp(c->name, "frequency_min") == 0 || strcmp(c->name, "deflection_max") == 0) {
        found++;
        if (!c->binding) fail_msg("%s does not bind: %g vs %g", c->name, c->value, c->bound);
        assert_close(c->value, c->bound, 1e-3);
      } else if (c->binding) {
        fail_msg("%s binds too", c->name);
      }
    }
    assert_int_equal(found, 1 + with_defl);
    // the walls at their lower bound: thin walls are lightest for a given bending stiffness
    assert_close(r.x[1], 0.0015, 1e-6);
    assert_close(r.x[3], 0.0015, 1e-6);
    assert_true(r.objective < 0.5 * r.start_objective);
    // the optimum's lowest frequency over the cycle, from the modes anew
    ts_dyn_ws* w = ts_dyn_ws_create(r.model);
    double f1 = INFINITY, dmax = 0, w2[2], work[16];
    for (size_t k = 0; k < tr->ns; k++) {
      assert_int_equal(ts_modes(r.model, w, w2, NULL, work, tr->q + 2 * k), TS_OK);
      f1 = fmin(f1, ts_modes_frequency(w2, 2, 0, NULL));
      ts_deflection dfl;
      ts_stiff_deflection(r.model, w, tr->q + 2 * k, &dfl);
      dmax = fmax(dmax, dfl.norm);
    }
    assert_close(f1, 9.0, 1e-3);
    if (with_defl) assert_close(dmax, 0.0025, 1e-3);
    ts_dyn_ws_destroy(w);
    ts_opt_destroy(o);
    ts_design_destroy(d);
  }
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

// the README's design example prints what the README shows, warns of nothing (tubes follow their
// dimensions by definition), writes a model whose re-solved task passes check with the margin and
// meets every task point to 1e-9 m, and modes finds the 10.75 Hz and the 2.5 mm in it
static void readme_design_example(void** state) {
  (void)state;
  const char* S = TS_SOURCE_DIR;
  char design[400];
  tube_design(design, sizeof design);
  assert_int_equal(run("%s optimize %s/data/planar2r_tube.yaml "
                       "%s/trajectories/planar2r_tube_task.yaml --design %s -o light.yaml",
                       TS_CLI, S, S, design),
                   0);
  if (!k_sanitized) {
    assert_prints_readme_block(
        slurp("stdout.txt"),
        readme_block("  --design data/planar2r_tube_design.yaml -o planar2r_tube_light.yaml\n"),
        17);
  }
  assert_true(strstr(slurp("stderr.txt"), "warning") == NULL);
  assert_int_equal(
      run("%s traj %s/trajectories/planar2r_tube_task.yaml --model light.yaml -o t.csv", TS_CLI, S),
      0);
  assert_int_equal(run("%s check light.yaml t.csv --margin 0.1", TS_CLI), 0);
  assert_int_equal(run("%s modes light.yaml t.csv --min-frequency 9", TS_CLI), 0);
  const char* out = slurp("stdout.txt");
  if (!k_sanitized) {
    assert_non_null(strstr(out, "   1         10.74         1.3"));
    assert_non_null(strstr(out, ": 2.5 mm (gears 1.159 mm, tubes 1.341 mm)"));
  }
  // the report names the tubes
  assert_int_equal(run("%s report light.yaml t.csv -o rep", TS_CLI), 0);
  const char* tube = k_sanitized ? "Links: shoulder: aluminium tube "
                                 : "Links: shoulder: aluminium tube 78.87 x 1.5 mm (";
  assert_non_null(strstr(slurp("rep/report.md"), tube));
  assert_non_null(strstr(slurp("rep/report.html"), tube));
  // the task held: the tool at the waypoint times is at the task's points
  ts_model* m = NULL;
  ts_traj* tr = NULL;
  char err[512], mp[300], tp[300];
  snprintf(mp, sizeof mp, "%s/light.yaml", dir);
  snprintf(tp, sizeof tp, "%s/t.csv", dir);
  if (ts_model_load(&m, mp, err, sizeof err) != TS_OK) fail_msg("%s", err);
  if (ts_traj_load(&tr, tp, m, err, sizeof err) != TS_OK) fail_msg("%s", err);
  static const double pts[9][3] = {{0.95, 0.15}, {1.2, -0.35}, {1.2, -0.6},
                                   {1.2, -0.6},  {1.2, -0.35}, {0.55, -0.95},
                                   {0.55, -1.2}, {0.55, -1.2}, {0.95, 0.15}};
  static const double times[9] = {0, 0.8, 1.3, 1.6, 2.1, 3.0, 3.5, 3.8, 5.0};
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  for (int i = 0; i < 9; i++) {
    size_t k = (size_t)lround(times[i] * 200);
    assert_close(tr->t[k], times[i], 1e-12);
    double p[3];
    ts_dyn_link_pose(m, w, NULL, p, 2, tr->q + 2 * k);
    if (!(fabs(p[0] - pts[i][0]) < 1e-9 && fabs(p[1] - pts[i][1]) < 1e-9 && fabs(p[2]) < 1e-9)) {
      fail_msg("waypoint %d: the tool is at (%.12g, %.12g, %.12g)", i + 1, p[0], p[1], p[2]);
    }
  }
  ts_dyn_ws_destroy(w);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

// a length or mass variable of a link given by mass, COM and inertia is named in a warning, by
// optimize (with its position in the design) and by sweep
static void scaling_rules_warn(void** state) {
  (void)state;
  const char* S = TS_SOURCE_DIR;
  write_file("d.yaml",
             "variables:\n"
             "  - {path: shoulder_lift_joint.mass, min: 6, max: 9}\n"
             "  - {path: payload.mass, min: 0, max: 5}\n"
             "objective: min_peak_utilization\n"
             "max_evaluations: 20\n");
  run("%s optimize %s/data/ur5e.yaml %s/trajectories/ur5e_pick_place.csv --design d.yaml", TS_CLI,
      S, S);
  const char* err = slurp("stderr.txt");
  assert_non_null(strstr(err,
                         "d.yaml:2:12: warning: shoulder_lift_joint.mass: the link is given "
                         "by mass, com and inertia: its inertia scales with its mass"));
  // the UR5e has no payload inertia: nothing to scale, no warning
  assert_null(strstr(err, "payload.mass: the payload's inertia"));
  assert_int_equal(
      run("%s sweep %s/data/planar2r_point.yaml %s/trajectories/planar2r_pick_place.csv "
          "--vary shoulder.length=0.8:1.0:0.2 -o s.csv",
          TS_CLI, S, S),
      0);
  // a point follows its segment: no scaling rule; but the joint trajectory is not held
  assert_null(strstr(slurp("stderr.txt"), "scales"));
  assert_non_null(strstr(slurp("stderr.txt"),
                         "warning: --vary shoulder.length changes the arm's "
                         "geometry under a joint trajectory"));
  run("%s sweep %s/data/ur5e.yaml %s/trajectories/ur5e_pick_place.csv "
      "--vary shoulder_lift_joint.length=0.4:0.45:0.05 -o s.csv",
      TS_CLI, S, S);
  assert_non_null(strstr(slurp("stderr.txt"),
                         "warning: --vary shoulder_lift_joint.length: the link is given by mass, "
                         "com and inertia: its COM moves along the segment"));
}

// a sweep over the lengths holds the Cartesian task: a design too short for a point is refused
// with the waypoint and the distance it misses by, one and two threads agree byte for byte, and
// a row's peak is the one `check` finds on the task solved for that design by `traj --model`
static void sweep_holds_the_task(void** state) {
  (void)state;
  const char* S = TS_SOURCE_DIR;
  for (int t = 1; t <= 2; t++) {
    assert_int_equal(
        run("%s sweep %s/data/planar2r_tube.yaml %s/trajectories/planar2r_tube_task.yaml "
            "--vary shoulder.length=0.7:0.9:0.1 --vary elbow.length=0.5:0.7:0.1 "
            "--threads %d -o s%d.csv",
            TS_CLI, S, S, t, t),
        0);
  }
  assert_non_null(strstr(slurp("stderr.txt"), "refused 3 of 9 points"));
  assert_non_null(strstr(slurp("stderr.txt"),
                         "waypoint 2: the tool pose is unreachable: it misses "
                         "by 0.05 m"));
  assert_int_equal(run("cmp s1.csv s2.csv"), 0);
  char* tab = strdup(slurp("s1.csv"));  // slurp's buffer is reused
  assert_non_null(strstr(tab, "\n0.7,0.5,nan,nan,nan,nan,nan,nan,0\n"));
  // the values as the range was written: 0.8, not 0.7999999999999999
  assert_non_null(strstr(tab, "\n0.8,0.6,"));
  assert_null(strstr(tab, "99999"));
  // the design (0.9, 0.6) by hand: its model, its task, check
  assert_int_equal(run("sed 's/a: 1.0,/a: 0.9,/; s/a: 0.8,/a: 0.6,/' %s/data/planar2r_tube.yaml > "
                       "m.yaml && %s traj %s/trajectories/planar2r_tube_task.yaml --model m.yaml "
                       "-o t.csv && %s check m.yaml t.csv --json c.json",
                       S, TS_CLI, S, TS_CLI),
                   0);
  const char* c = slurp("c.json");
  const char* pk = strstr(c, "\"peak\":");
  assert_non_null(pk);
  double want = strtod(pk + 7, NULL);
  const char* row = strstr(tab, "\n0.9,0.6");
  if (!row) row = strstr(tab, "\n0.9000000000000001,0.6");
  if (!row) row = strstr(tab, "\n0.8999999999999999,0.6");
  assert_non_null(row);
  const char* p = strchr(row + 1, ',');
  p = strchr(p + 1, ',');
  double got = strtod(p + 1, NULL);  // peak.shoulder
  assert_close(got, want, 1e-9);
  free(tab);
}

// the README's Pareto example prints what the README shows and writes its CSV
static void readme_pareto_example(void** state) {
  (void)state;
  const char* S = TS_SOURCE_DIR;
  char design[400];
  tube_design(design, sizeof design);
  assert_int_equal(run("%s optimize %s/data/planar2r_tube.yaml "
                       "%s/trajectories/planar2r_tube_task.yaml --design %s --pareto "
                       "mass,utilization --points %d -o front.csv --plot front.svg",
                       TS_CLI, S, S, design, k_sanitized ? 3 : 4),
                   0);
  if (!k_sanitized) {
    assert_prints_readme_block(slurp("stdout.txt"),
                               readme_block("--pareto mass,utilization --points 4 -o front.csv\n"),
                               6);
  }
  const char* csv = slurp("front.csv");
  assert_non_null(
      strstr(csv, "mass_max,mass,utilization,feasible,dominated,shoulder.length,elbow.length,"));
  assert_non_null(strstr(csv, k_sanitized ? "\ninf," : "\ninf,1.0679"));
  assert_non_null(strstr(slurp("front.svg"), "<svg"));
  // bad uses
  assert_int_equal(
      run("%s optimize %s/data/planar2r_tube.yaml %s/trajectories/planar2r_tube_task.yaml "
          "--design %s/data/planar2r_tube_design.yaml --pareto mass,reach",
          TS_CLI, S, S, S),
      2);
  assert_non_null(strstr(slurp("stderr.txt"), "--pareto takes mass,utilization"));
  assert_int_equal(
      run("%s optimize %s/data/planar2r_tube.yaml %s/trajectories/planar2r_tube_task.yaml "
          "--design %s/data/planar2r_tube_design.yaml --pareto mass,utilization "
          "--points 2",
          TS_CLI, S, S, S),
      2);
}

// a mounted body's mass and COM by path; the US spelling of aluminium; a spec where a trajectory
// belongs
static void add_paths_and_spellings(void** state) {
  (void)state;
  ts_model* m = load_text(
      "joints:\n"
      "  - name: a\n"
      "    type: revolute\n"
      "    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}\n"
      "    axis: [0, 0, 1]\n"
      "    link:\n"
      "      tube: {outer_diameter: 0.05, wall: 0.003, material: aluminum}\n"
      "      add: [{mass: 1.5, com: [0.8, 0, 0]}]\n"
      "tool: {xyz: [0.8, 0, 0]}\n");
  assert_int_equal(m->joints[0].tube.material, TS_MAT_ALUMINIUM);
  char err[512];
  double mt = m->joints[0].dv.tube_mass;
  assert_int_equal(ts_model_set_path(m, "a.add[0].mass", 2.5, err, sizeof err), TS_OK);
  assert_close(m->joints[0].dv.link.mass, mt + 2.5, 1e-14);
  assert_int_equal(ts_model_set_path(m, "a.add[0].com[0]", 0.4, err, sizeof err), TS_OK);
  assert_close(m->joints[0].dv.link.com[0], (mt * 0.4 + 2.5 * 0.4) / (mt + 2.5), 1e-14);
  ts_path p;
  assert_int_equal(ts_path_parse(&p, m, "a.add[1].mass", err, sizeof err), TS_ERR_INPUT);
  assert_non_null(strstr(err, "has 1 mounted body (add[0] .. add[0])"));
  assert_int_equal(ts_path_parse(&p, m, "a.add[0].inertia[0]", err, sizeof err), TS_ERR_INPUT);
  ts_model_destroy(m);
  // check on a waypoint spec
  assert_int_equal(
      run("%s check %s/data/planar2r_tube.yaml %s/trajectories/planar2r_tube_task.yaml", TS_CLI,
          TS_SOURCE_DIR, TS_SOURCE_DIR),
      2);
  assert_non_null(strstr(slurp("stderr.txt"),
                         "error: this is a waypoint spec (YAML), not a "
                         "trajectory CSV: write its trajectory first"));
}

// a task that leaves a joint free (a planar 3R arm given tool positions only): every command warns
// with the waypoint, and the optimiser's verdict and tables are what traj and check give for its
// optimum, bit for bit (each design is solved from the spec's seeds)
static void redundant_task(void** state) {
  (void)state;
  write_file(
      "arm3.yaml",
      "name: arm3\n"
      "gravity: [0.0, -9.81, 0.0]\n"
      "joints:\n"
      "  - name: shoulder\n"
      "    type: revolute\n"
      "    dh: {a: 0.6, alpha: 0.0, d: 0.0, theta: 0.0}\n"
      "    link:\n"
      "      tube: {outer_diameter: 0.07, wall: 0.003, material: aluminium}\n"
      "    gear: {type: strain_wave, ratio: 100, stiffness: 57000, mass: 2.1, input_inertia: "
      "1.07e-4}\n"
      "    actuator: {peak: 204, continuous: 87, max_speed: 5.86}\n"
      "  - name: elbow\n"
      "    type: revolute\n"
      "    dh: {a: 0.5, alpha: 0.0, d: 0.0, theta: 0.0}\n"
      "    link:\n"
      "      tube: {outer_diameter: 0.05, wall: 0.003, material: aluminium}\n"
      "      add: [{mass: 0.4, com: [-0.25, 0, 0.03], inertia: [2e-4, 2e-4, 2e-4, 0, 0, 0]}]\n"
      "    gear: {type: strain_wave, ratio: 100, stiffness: 16000, mass: 1.0, input_inertia: "
      "1.93e-5}\n"
      "    actuator: {peak: 70, continuous: 31, max_speed: 7.64}\n"
      "  - name: wrist\n"
      "    type: revolute\n"
      "    dh: {a: 0.15, alpha: 0.0, d: 0.0, theta: 0.0}\n"
      "    link:\n"
      "      tube: {outer_diameter: 0.04, wall: 0.002, material: carbon}\n"
      "    gear: {type: strain_wave, ratio: 100, stiffness: 5400, mass: 0.5, input_inertia: 5e-6}\n"
      "    actuator: {peak: 30, continuous: 12, max_speed: 7.64}\n"
      "payload: {mass: 3.0}\n");
  write_file("task3.yaml",
             "joints: [shoulder, elbow, wrist]\n"
             "rate: 200\n"
             "profile: quintic\n"
             "seed: [0.5, -1.5, 0.5]\n"
             "waypoints:\n"
             "  - {t: 0.0, xyz: [0.8, 0.3, 0]}\n"
             "  - {t: 1.0, xyz: [0.9, -0.4, 0]}\n"
             "  - {t: 1.5, xyz: [0.9, -0.4, 0]}\n"
             "  - {t: 2.5, xyz: [0.8, 0.3, 0]}\n"
             "  - {t: 3.0, xyz: [0.8, 0.3, 0]}\n");
  write_file("d.yaml",
             "variables:\n"
             "  - {path: shoulder.length, min: 0.5, max: 0.8}\n"
             "  - {path: elbow.wall, min: 0.0015, max: 0.005}\n"
             "objective: min_max_utilization\n"
             "constraints: {margin: 0.1, deflection_max: 0.004}\n"
             "max_evaluations: 40\n");
  assert_int_equal(run("%s traj task3.yaml --model arm3.yaml -o t0.csv", TS_CLI), 0);
  assert_non_null(strstr(slurp("stderr.txt"),
                         "task3.yaml:6:5: warning: waypoint 1 leaves 1 joint "
                         "free"));
  assert_int_equal(
      run("%s optimize arm3.yaml task3.yaml --design d.yaml -o o.yaml --json o.json", TS_CLI), 0);
  char* js = strdup(slurp("o.json"));
  assert_non_null(strstr(js, "\"status\": \"feasible\""));
  assert_non_null(strstr(js, "\"violated\": []"));
  assert_int_equal(run("%s traj task3.yaml --model o.yaml -o t.csv", TS_CLI), 0);
  assert_int_equal(run("%s check o.yaml t.csv --margin 0.1 --json c.json", TS_CLI), 0);
  // the first joint's peak in both JSONs (the optimiser's "joints" array is check's)
  const char* c = slurp("c.json");
  const char* a = strstr(strstr(js, "\"joints\""), "\"peak\":");
  const char* b = strstr(strstr(c, "\"joints\""), "\"peak\":");
  assert_non_null(a);
  assert_non_null(b);
  assert_close(strtod(a + 7, NULL), strtod(b + 7, NULL), 1e-12);
  free(js);
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(tube_mass_and_inertia),
    cmocka_unit_test(tube_solid_bar_and_custom_material),
    cmocka_unit_test(added_bodies_join_the_link),
    cmocka_unit_test(cantilever_deflection),
    cmocka_unit_test(two_tubes_bend_as_one),
    cmocka_unit_test(gear_torsion_at_the_tool),
    cmocka_unit_test(series_stiffness_in_the_modes),
    cmocka_unit_test(length_rule_stretches_a_rod),
    cmocka_unit_test(mass_and_payload_rules),
    cmocka_unit_test(tube_paths),
    cmocka_unit_test(broken_geometry),
    cmocka_unit_test(write_round_trip),
    cmocka_unit_test(min_mass_stops_at_stiffness),
    cmocka_unit_test_setup_teardown(readme_design_example, setup, teardown),
    cmocka_unit_test_setup_teardown(scaling_rules_warn, setup, teardown),
    cmocka_unit_test_setup_teardown(sweep_holds_the_task, setup, teardown),
    cmocka_unit_test_setup_teardown(readme_pareto_example, setup, teardown),
    cmocka_unit_test_setup_teardown(add_paths_and_spellings, setup, teardown),
    cmocka_unit_test_setup_teardown(redundant_task, setup, teardown),
};

TS_TEST_MAIN(tests)
