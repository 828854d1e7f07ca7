// Tests of the gear and motor catalogues (parts.h) and of choosing a gear and a motor together
// (ts_select_parts), with the numbers worked by hand.
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"
#include "test_close.h"
#include "test_shell.h"
#include "torquesize/torquesize.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const char* k_gear_header =
    "name,type,ratio,rated_torque,rated_input_speed,rated_life,life_exponent,repeated_peak,"
    "average_torque_limit,momentary_peak,max_input_speed,max_average_input_speed,efficiency,"
    "input_inertia,stiffness,mass,max_tilting_moment,max_axial_load,max_radial_load,source\n";
static const char* k_motor_header =
    "name,torque_constant,back_emf_constant,resistance,inductance,continuous_torque,peak_torque,"
    "max_speed,rotor_inertia,thermal_resistance,thermal_time_constant,max_winding_temperature,"
    "mass,source\n";

static void write2(const char* name, const char* a, const char* b) {
  char text[4096];
  snprintf(text, sizeof text, "%s%s", a, b);
  write_file(name, text);
}

static ts_status load_gears(ts_parts* p, const char* text, char* err) {
  write2("g.csv", k_gear_header, text);
  return ts_parts_load_gears(p, path_in("g.csv"), err, 512);
}

static ts_status load_motors(ts_parts* p, const char* text, char* err) {
  write2("m.csv", k_motor_header, text);
  return ts_parts_load_motors(p, path_in("m.csv"), err, 512);
}

// the bundled catalogues load; one row of each read back as the file has it
static void bundled_catalogues(void** state) {
  (void)state;
  ts_parts* p = ts_parts_create();
  char err[512];
  assert_int_equal(ts_parts_load_gears(p, TS_SOURCE_DIR "/data/gears", err, sizeof err), TS_OK);
  assert_int_equal(ts_parts_load_motors(p, TS_SOURCE_DIR "/data/motors", err, sizeof err), TS_OK);
  assert_true(p->n_gears >= 60);
  assert_true(p->n_motors >= 25);
  int found = 0;
  for (int k = 0; k < p->n_gears; k++) {
    const ts_gear_entry* g = &p->gears[k];
    if (strcmp(g->name, "HD_CSG-25-100") != 0) continue;
    found = 1;
    // the row: 100, rated 87 N m at 2000 rpm, 10000 h, repeated 204, average 140, momentary 369
    assert_int_equal(g->gear.type, TS_GEAR_STRAIN_WAVE);
    assert_close(g->gear.ratio, 100, 0);
    assert_close(g->gear.rated_torque, 87, 0);
    assert_close(g->gear.rated_input_speed, 2000 * 2 * M_PI / 60, 1e-15);
    assert_close(g->gear.repeated_peak, 204, 0);
    assert_close(g->gear.average_torque_limit, 140, 0);
    assert_close(g->gear.momentary_peak, 369, 0);
    assert_true(isnan(g->gear.efficiency));  // HD gives curves: unknown, not 0
    assert_non_null(g->source);
  }
  assert_true(found);
  ts_parts_destroy(p);
}

static void broken_catalogues(void** state) {
  (void)state;
  static const struct {
    int gears;
    const char* text;
    const char* msg;
  } cases[] = {
      {1, "G1,strain_wave,0,,,,,,,,,,,,,,,,,\n", "g.csv:2:16: error: ratio must be > 0, got '0'"},
      {1, "G1,worm,50,,,,,,,,,,,,,,,,,\n", "g.csv:2:4: error: type must be strain_wave"},
      {1, "G1,strain_wave,50,,,,,30,40,,,,,,,,,,,\n",
       "g.csv:2:26: error: average_torque_limit (40) must not exceed repeated_peak (30)"},
      {1, "G1,strain_wave,50,,,,,,,,,,1.5,,,,,,,\n",
       "g.csv:2:28: error: efficiency must be in (0, 1], got '1.5'"},
      {1, "G1,strain_wave,50,inf,,,,,,,,,,,,,,,,\n",
       "g.csv:2:19: error: rated_torque: 'inf' is not a finite decimal number"},
      {1, "G1,strain_wave,50,,,,,,,,,,,,,,,,,\nG1,planetary,5,,,,,,,,,,,,,,,,,\n",
       "g.csv:3:1: error: name 'G1' is given twice"},
      {1, "G1,strain_wave,50\n", "g.csv:2: error: 3 fields where the header has 20"},
      {0, "M1,0.1,,1,,2,1,,,,,,,\n",
       "m.csv:2:12: error: continuous_torque (2) must not exceed peak_torque (1)"},
      {0, "M1,0.1,,1,,,,,-1,,,,,\n", "m.csv:2:15: error: rotor_inertia must be >= 0, got '-1'"},
  };
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    ts_parts* p = ts_parts_create();
    char err[512];
    ts_status st =
        cases[c].gears ? load_gears(p, cases[c].text, err) : load_motors(p, cases[c].text, err);
    if (st != TS_ERR_INPUT) fail_msg("case %zu loaded", c);
    // the message names the file by the path it was given
    const char* e = strstr(err, cases[c].gears ? "g.csv" : "m.csv");
    if (!e || strncmp(e, cases[c].msg, strlen(cases[c].msg)) != 0) {
      fail_msg("case %zu: got '%s', want '%s'", c, err, cases[c].msg);
    }
    assert_int_equal(cases[c].gears ? p->n_gears : p->n_motors, 0);  // unchanged
    ts_parts_destroy(p);
  }
  // an unknown column, a missing one
  ts_parts* p = ts_parts_create();
  char err[512];
  write_file("u.csv", "name,type,ratio,colour\nG,belt,3,red\n");
  assert_int_equal(ts_parts_load_gears(p, path_in("u.csv"), err, sizeof err), TS_ERR_INPUT);
  assert_non_null(strstr(err, "u.csv:1:17: error: unknown column 'colour' in a gear catalogue"));
  write_file("u.csv", "name,type\nG,belt\n");
  assert_int_equal(ts_parts_load_gears(p, path_in("u.csv"), err, sizeof err), TS_ERR_INPUT);
  assert_non_null(strstr(err, "u.csv:1: error: the header has no 'ratio' column"));
  ts_parts_destroy(p);
}

// a joint held at 0.5 rad against a spring of 100 N m/rad: 50 N m at rest for 10 s
static const char* k_hold =
    "joints:\n"
    "  - name: hold\n"
    "    type: revolute\n"
    "    dh: {a: 0}\n"
    "    spring: {stiffness: 100}\n";

static ts_model* load_model(const char* yaml) {
  ts_model* m = NULL;
  char err[512];
  if (ts_model_load_string(&m, yaml, strlen(yaml), "m.yaml", err, sizeof err) != TS_OK) {
    fail_msg("%s", err);
  }
  return m;
}

static ts_traj* constant(double q, double qd, double T, size_t ns) {
  ts_traj* tr = ts_traj_create(1, ns);
  for (size_t k = 0; k < ns; k++) {
    tr->t[k] = T * (double)k / (double)(ns - 1);
    tr->q[k] = q + qd * tr->t[k];
    tr->qd[k] = qd;
  }
  return tr;
}

// the lighter motor overheats and is passed over for the heavier one:
//   motor torque 50 / (100 * 0.8) = 0.625 N m; light: kt 0.05 -> 12.5 A, R 2 ohm: the winding
//   settles at 25 + P0 / (1/3 - P1), P0 = 2 (1 + 0.00393 * 5) 156.25 = 318.6 W: runaway
//   (1/3 < P1 = 2 * 0.00393 * 156.25 = 1.23); heavy: kt 0.5 -> 1.25 A: x = 3.186 / (1/3 - 0.0123)
//   = 9.93 K, 34.9 C against 120 C
static void select_rejects_hot_motor(void** state) {
  (void)state;
  ts_model* m = load_model(k_hold);
  ts_traj* tr = constant(0.5, 0.0, 10.0, 101);
  ts_parts* p = ts_parts_create();
  char err[512];
  assert_int_equal(load_gears(p, "G100,strain_wave,100,,,,,,,,,,0.8,,,1.0,,,,\n", err), TS_OK);
  assert_int_equal(load_motors(p,
                               "LIGHT,0.05,,2,,,,,,3,600,120,0.3,\n"
                               "HEAVY,0.5,,2,,,,,,3,600,120,0.9,\n",
                               err),
                   TS_OK);
  ts_model* chosen = NULL;
  ts_parts_selection sel;
  assert_int_equal(ts_select_parts(m, tr, TS_METHOD_LE, p, NULL, 0.0, &chosen, &sel), TS_OK);
  assert_int_equal(sel.all_fit, 1);
  assert_int_equal(sel.joint[0].motor, 1);
  assert_int_equal(sel.joint[0].candidates, 2);
  assert_int_equal(sel.joint[0].passing, 1);
  assert_int_equal(sel.joint[0].binding, TS_LIMIT_MOTOR_TEMPERATURE);
  double i2 = 1.25 * 1.25, P0 = 2 * (1 + 0.00393 * 5) * i2, P1 = 2 * 0.00393 * i2;
  double x = P0 / (1.0 / 3 - P1);
  assert_close(sel.joint[0].max_util, x / (120 - 25), 1e-9);
  assert_close(sel.joint[0].mass, 1.9, 1e-15);
  // the chosen model carries the pair
  assert_int_equal(chosen->joints[0].train.gear.type, TS_GEAR_STRAIN_WAVE);
  assert_close(chosen->joints[0].train.motor.torque_constant, 0.5, 0);
  ts_model_destroy(chosen);
  ts_parts_destroy(p);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

// the lighter, higher ratio needs more voltage than the bus has: at 3 rad/s out, 100:1 turns
// the motor at 300 rad/s, ke w = 0.1 * 300 = 30 V > 24 V; 50:1 needs 15 V + R i
//   (i = 2 N m / (50 * 1.0) / 0.1 = 0.4 A, R(20 C) = 0.5: u = 15.2 V, 63.3 % of 24 V)
static void select_ratio_by_voltage(void** state) {
  (void)state;
  ts_model* m = load_model(
      "joints:\n"
      "  - name: fast\n"
      "    type: revolute\n"
      "    dh: {a: 0}\n"
      "    friction: {viscous: 0.6666666666666666}\n"
      "    drive: {bus_voltage: 24}\n");
  ts_traj* tr = constant(0.0, 3.0, 2.0, 201);
  ts_parts* p = ts_parts_create();
  char err[512];
  assert_int_equal(load_gears(p,
                              "R100,planetary,100,,,,,,,,,,1,,,1.0,,,,\n"
                              "R50,planetary,50,,,,,,,,,,1,,,2.0,,,,\n",
                              err),
                   TS_OK);
  assert_int_equal(load_motors(p, "M,0.1,0.1,0.5,,1,3,,,,,,0.5,\n", err), TS_OK);
  ts_model* chosen = NULL;
  ts_parts_selection sel;
  assert_int_equal(ts_select_parts(m, tr, TS_METHOD_LE, p, NULL, 0.0, &chosen, &sel), TS_OK);
  assert_int_equal(sel.all_fit, 1);
  assert_int_equal(sel.joint[0].gear, 1);  // R50, though heavier
  assert_int_equal(sel.joint[0].binding, TS_LIMIT_MOTOR_VOLTAGE);
  double i = 2.0 / 50 / 0.1, u = 0.5 * i + 0.1 * 150;
  assert_close(sel.joint[0].max_util, u / 24, 1e-12);
  ts_model_destroy(chosen);
  ts_parts_destroy(p);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

// the same with the bus voltage given for the model, not per drive (the review found the choice
// then judged the voltage against no bus at all)
static void select_ratio_by_model_bus(void** state) {
  (void)state;
  ts_model* m = load_model(
      "bus: {voltage: 24}\n"
      "joints:\n"
      "  - name: fast\n"
      "    type: revolute\n"
      "    dh: {a: 0}\n"
      "    friction: {viscous: 0.6666666666666666}\n");
  ts_traj* tr = constant(0.0, 3.0, 2.0, 201);
  ts_parts* p = ts_parts_create();
  char err[512];
  assert_int_equal(load_gears(p,
                              "R100,planetary,100,,,,,,,,,,1,,,1.0,,,,\n"
                              "R50,planetary,50,,,,,,,,,,1,,,2.0,,,,\n",
                              err),
                   TS_OK);
  assert_int_equal(load_motors(p, "M,0.1,0.1,0.5,,1,3,,,,,,0.5,\n", err), TS_OK);
  ts_model* chosen = NULL;
  ts_parts_selection sel;
  assert_int_equal(ts_select_parts(m, tr, TS_METHOD_LE, p, NULL, 0.0, &chosen, &sel), TS_OK);
  assert_int_equal(sel.all_fit, 1);
  assert_int_equal(sel.joint[0].gear, 1);
  assert_int_equal(sel.joint[0].binding, TS_LIMIT_MOTOR_VOLTAGE);
  ts_model_destroy(chosen);
  ts_parts_destroy(p);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

// nothing fits: the closest pair and its shortfall (50 N m against a 40 N m repeated peak)
static void select_nothing_fits(void** state) {
  (void)state;
  ts_model* m = load_model(k_hold);
  ts_traj* tr = constant(0.5, 0.0, 10.0, 11);
  ts_parts* p = ts_parts_create();
  char err[512];
  assert_int_equal(load_gears(p,
                              "SMALL,strain_wave,100,,,,,40,,,,,0.8,,,0.5,,,,\n"
                              "TINY,strain_wave,100,,,,,20,,,,,0.8,,,0.2,,,,\n",
                              err),
                   TS_OK);
  assert_int_equal(load_motors(p, "M,0.5,,2,,5,10,,,,,,0.9,\n", err), TS_OK);
  ts_model* chosen = NULL;
  ts_parts_selection sel;
  assert_int_equal(ts_select_parts(m, tr, TS_METHOD_LE, p, NULL, 0.1, &chosen, &sel), TS_OK);
  assert_int_equal(sel.all_fit, 0);
  assert_int_equal(sel.joint[0].fits, 0);
  assert_int_equal(sel.joint[0].gear, 0);  // the closer of the two
  assert_int_equal(sel.joint[0].binding, TS_LIMIT_GEAR_PEAK);
  assert_close(sel.joint[0].max_util, 50.0 / 40.0, 1e-12);
  assert_int_equal(sel.joint[0].passing, 0);
  ts_model_destroy(chosen);
  ts_parts_destroy(p);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

// the command line: select --gears --motors on the bundled UR5e, -o, and the re-check
static void cli_select_parts(void** state) {
  (void)state;
  const char* S = TS_SOURCE_DIR;
  assert_int_equal(run("%s select %s/data/ur5e.urdf %s/trajectories/ur5e_pick_place.csv "
                       "--actuators %s/data/ur5e_drives.yaml --gears %s/data/gears --motors "
                       "%s/data/motors --margin 0.1 -o chosen.yaml",
                       TS_CLI, S, S, S, S, S),
                   0);
  const char* out = slurp("stdout.txt");
  assert_contains(out, "PASS: re-checked with the chosen parts in the model, margin 0.1");
  assert_contains(out, "wrist_1_joint");
  assert_int_equal(
      run("%s check chosen.yaml %s/trajectories/ur5e_pick_place.csv --margin 0.1", TS_CLI, S), 0);
  // the written model names the chosen parts, and loads without a warning
  assert_contains(slurp("chosen.yaml"), "      name: HD_CSG-");
  assert_string_equal(slurp("stderr.txt"), "");
  // --only: the wrists from Harmonic Drive's SHG family, the shoulder from strain-wave gears;
  // --json lists what was tried, each with its binding limit and use
  assert_int_equal(run("%s select %s/data/ur5e.urdf %s/trajectories/ur5e_pick_place.csv "
                       "--actuators %s/data/ur5e_drives.yaml --gears %s/data/gears --motors "
                       "%s/data/motors --margin 0.1 --only 'wrist_*:gear=HD_SHG-*' --only "
                       "shoulder_pan_joint:type=strain_wave --json sel.json",
                       TS_CLI, S, S, S, S, S),
                   0);
  assert_int_equal(
      run("python3 -c \"import json; d = json.load(open('sel.json')); j = d['joints']; "
          "assert all(x['chosen']['gear'].startswith('HD_SHG-') for x in j[3:]); "
          "assert j[0]['chosen']['gear'].startswith('HD_'); "
          "c = j[0]['candidates']; assert c and all('utilization' in x and 'binding' in x "
          "for x in c); assert sum(x['pass'] for x in c) == 2; "
          "assert c[-1]['pass'] and abs(j[0]['utilization'] - [x for x in c if x['pass']][0]"
          "['utilization']) < 1e-15\""),
      0);
  // usage errors
  assert_int_equal(run("%s select %s/data/ur5e.yaml %s/trajectories/ur5e_pick_place.csv "
                       "--gears %s/data/gears",
                       TS_CLI, S, S, S),
                   2);
  assert_contains(slurp("stderr.txt"), "--gears and --motors together");
}

// the report of a selection: its numbers are the selected design's check; printed to PDF (headless
// Chromium, as a browser's print does) every table column is there
static void cli_report_parts(void** state) {
  (void)state;
  const char* S = TS_SOURCE_DIR;
  char args[1024];
  snprintf(args, sizeof args,
           "%s/data/ur5e.urdf %s/trajectories/ur5e_pick_place.csv --actuators "
           "%s/data/ur5e_drives.yaml --gears %s/data/gears --motors %s/data/motors --margin 0.1",
           S, S, S, S, S);
  assert_int_equal(run("%s report %s -o rep", TS_CLI, args), 0);
  assert_int_equal(run("%s select %s -o chosen.yaml", TS_CLI, args), 0);
  assert_int_equal(run("%s check chosen.yaml %s/trajectories/ur5e_pick_place.csv --margin 0.1 "
                       "--json check.json",
                       TS_CLI, S),
                   0);
  // the report's JSON is the check of the chosen model; its HTML shows the same uses
  write_file(
      "same.py",
      "import json, re\n"
      "r = json.load(open('rep/report.json'))\n"
      "c = json.load(open('check.json'))\n"
      "assert r['joints'] == c['joints'], 'joints differ'\n"
      "h = open('rep/report.html').read()\n"
      "s = h[h.index('Selected drive trains'):]\n"
      "s = s[:s.index('</table>')]\n"
      "cells = re.findall(r'<td class=\"[a-z]*\">([0-9.]+)%</td>', s)\n"
      "want = ['%.1f' % (100 * max(v for v in j['utilization'].values() if v is not None))\n"
      "        for j in c['joints']]\n"
      "assert cells == want, (cells, want)\n"
      "ps = r['parts_selection']\n"
      "y = open('chosen.yaml').read()\n"
      "assert ps['all_fit'] and all(x['gear'] in y and x['motor'] in y for x in ps['joints'])\n"
      "assert all(isinstance(x['unchecked'], list) for x in ps['joints'])\n");
  assert_int_equal(run("python3 same.py"), 0);
  const char* html = slurp("rep/report.html");
  assert_contains(html, "The motor on its torque-speed diagram");
  assert_contains(html, "The winding temperature, the cycle repeated from 25 &deg;C");
  assert_contains(html, "The input model as given");
  // the Markdown has every table of the page
  const char* md = slurp("rep/report.md");
  static const char* const sections[] = {
      "## Selected drive trains", "### The input model as given", "## Model",
      "## Utilisation",           "## For the drive train",       "## Drive-train checks"};
  for (size_t k = 0; k < sizeof sections / sizeof sections[0]; k++)
    assert_contains(md, sections[k]);
  assert_contains(md, "Assumptions:");
  // printed
  assert_int_equal(run("chromium --headless --no-sandbox --disable-gpu --no-pdf-header-footer "
                       "--print-to-pdf=rep.pdf rep/report.html && pdftotext rep.pdf rep.txt"),
                   0);
  write_file("cols.py",
             "import re, html\n"
             "h = open('rep/report.html').read()\n"
             "t = ' '.join(open('rep.txt').read().split())\n"
             "heads = [html.unescape(re.sub('<[^>]+>', ' ', x))\n"
             "         for x in re.findall(r'<th>(.*?)</th>', h)]\n"
             "missing = [x for x in heads for w in x.split() if w not in t]\n"
             "assert len(heads) > 40 and not missing, missing\n");
  assert_int_equal(run("python3 cols.py"), 0);
}

// a catalogue gear without output-bearing ratings leaves the joint's bearing unrated (offset
// kept), rather than letting it borrow the ratings of the part it replaces
static void gear_without_bearing(void** state) {
  (void)state;
  ts_model* m = load_model(
      "joints:\n"
      "  - name: j\n"
      "    type: revolute\n"
      "    dh: {a: 0}\n"
      "    bearing: {offset: 0.03, max_tilting_moment: 258, max_axial_load: 4657,\n"
      "              max_radial_load: 3120}\n");
  ts_parts* p = ts_parts_create();
  char err[512];
  assert_int_equal(load_gears(p,
                              "PLAIN,planetary,20,,,,,40,,,,,0.9,,,1.0,,,,\n"
                              "UNIT,strain_wave,100,,,,,60,,,,,,,,1.5,100,2000,1500,\n",
                              err),
                   TS_OK);
  ts_joint* j = &m->joints[0];
  ts_parts_apply_gear(j, &p->gears[0]);
  assert_int_equal(j->train.bearing.given, 1);
  assert_close(j->train.bearing.offset, 0.03, 0);
  assert_true(isnan(j->train.bearing.max_tilting_moment));
  assert_true(isnan(j->train.bearing.max_axial_load));
  assert_true(isnan(j->train.bearing.max_radial_load));
  ts_parts_apply_gear(j, &p->gears[1]);
  assert_close(j->train.bearing.max_tilting_moment, 100, 0);
  assert_close(j->train.bearing.offset, 0.03, 0);
  assert_close(j->train.gear.efficiency, 0.70, 0);  // the type's typical one
  ts_parts_destroy(p);
  ts_model_destroy(m);
}

// --by inertia_ratio: the pair whose N^2 J is nearest the joint's load inertia. A point mass of
// 1.5 kg at 0.8 m on a vertical-axis joint: M = 1.5 * 0.64 = 0.96 kg m^2; through 10:1 a rotor
// of 0.0096 kg m^2 matches it (ratio 1), one of 0.001 gives 9.6
static void select_by_inertia_ratio(void** state) {
  (void)state;
  ts_model* m = load_model(
      "gravity: [0, 0, -9.81]\n"
      "joints:\n"
      "  - name: j\n"
      "    type: revolute\n"
      "    dh: {a: 0.8}\n"
      "    link: {mass: 1.5, shape: point}\n");
  ts_traj* tr = ts_traj_create(1, 201);
  for (size_t k = 0; k < 201; k++) {
    double t = 0.01 * (double)k;
    tr->t[k] = t, tr->q[k] = 0.5 * sin(t), tr->qd[k] = 0.5 * cos(t), tr->qdd[k] = -0.5 * sin(t);
  }
  ts_parts* p = ts_parts_create();
  char err[512];
  assert_int_equal(load_gears(p, "G10,planetary,10,,,,,,,,,,1,0,,1.0,,,,\n", err), TS_OK);
  assert_int_equal(load_motors(p,
                               "SMALLROTOR,0.5,,1,,10,,,0.001,,,,0.3,\n"
                               "MATCHED,0.5,,1,,10,,,0.0096,,,,0.9,\n",
                               err),
                   TS_OK);
  ts_model* chosen = NULL;
  ts_parts_selection sel;
  memset(&sel, 0, sizeof sel);
  ts_parts_options o = {NULL, 0, 0, TS_SELECT_MASS};
  assert_int_equal(ts_select_parts_with(m, tr, TS_METHOD_LE, p, NULL, 0.0, &o, &chosen, &sel),
                   TS_OK);
  assert_int_equal(sel.joint[0].motor, 0);  // the lighter
  ts_parts_selection_free(&sel);
  ts_model_destroy(chosen);
  o.by = TS_SELECT_INERTIA;
  assert_int_equal(ts_select_parts_with(m, tr, TS_METHOD_LE, p, NULL, 0.0, &o, &chosen, &sel),
                   TS_OK);
  assert_int_equal(sel.joint[0].motor, 1);  // the matched one
  ts_parts_selection_free(&sel);
  ts_model_destroy(chosen);
  ts_parts_destroy(p);
  ts_traj_destroy(tr);
  ts_model_destroy(m);
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(bundled_catalogues),
    cmocka_unit_test_setup_teardown(broken_catalogues, setup, teardown),
    cmocka_unit_test_setup_teardown(select_rejects_hot_motor, setup, teardown),
    cmocka_unit_test_setup_teardown(select_ratio_by_voltage, setup, teardown),
    cmocka_unit_test_setup_teardown(select_ratio_by_model_bus, setup, teardown),
    cmocka_unit_test_setup_teardown(select_nothing_fits, setup, teardown),
    cmocka_unit_test_setup_teardown(gear_without_bearing, setup, teardown),
    cmocka_unit_test_setup_teardown(select_by_inertia_ratio, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_select_parts, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_report_parts, setup, teardown),
};

TS_TEST_MAIN(tests)
