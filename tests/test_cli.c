// End-to-end tests of the torquesize command: numbers through the CSV interface, exit codes,
// messages, and that a failing command leaves no output file behind.
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <libxml/parser.h>

#include "test_main.h"
#include "test_shell.h"

#include <stdarg.h>

// number of entries in the test folder (to see that no temporary file was left)
static int count_entries(void) {
  DIR* d = opendir(dir);
  int n = 0;
  for (struct dirent* e; (e = readdir(d));) n += e->d_name[0] != '.';
  closedir(d);
  return n;
}

// a JUnit file that libxml2 parses, with the given counts on its testsuite and that many
// testcase, failure and skipped elements
static int junit_counts(const char* name, int tests, int failures, int skipped) {
  char path[512];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  xmlDocPtr doc = xmlReadFile(path, NULL, XML_PARSE_NONET | XML_PARSE_NOERROR);
  if (!doc) return 0;
  xmlNodePtr root = xmlDocGetRootElement(doc);
  int ok = root && strcmp((const char*)root->name, "testsuites") == 0;
  xmlNodePtr suite = root ? root->children : NULL;
  while (suite && suite->type != XML_ELEMENT_NODE) suite = suite->next;
  ok = ok && suite && strcmp((const char*)suite->name, "testsuite") == 0;
  int nt = 0, nf = 0, nsk = 0;
  for (xmlNodePtr c = ok ? suite->children : NULL; c; c = c->next) {
    if (c->type != XML_ELEMENT_NODE) continue;
    nt += strcmp((const char*)c->name, "testcase") == 0;
    for (xmlNodePtr d = c->children; d; d = d->next) {
      if (d->type != XML_ELEMENT_NODE) continue;
      nf += strcmp((const char*)d->name, "failure") == 0;
      nsk += strcmp((const char*)d->name, "skipped") == 0;
    }
  }
  if (ok) {
    char want[3][16];
    const char* attr[3] = {"tests", "failures", "skipped"};
    snprintf(want[0], 16, "%d", tests), snprintf(want[1], 16, "%d", failures);
    snprintf(want[2], 16, "%d", skipped);
    for (int k = 0; k < 3; k++) {
      xmlChar* v = xmlGetProp(suite, (const xmlChar*)attr[k]);
      ok = ok && v && strcmp((const char*)v, want[k]) == 0;
      xmlFree(v);
    }
  }
  xmlFreeDoc(doc);
  return ok && nt == tests && nf == failures && nsk == skipped;
}

// a CSV of numbers: rows x cols, header skipped; returns rows
static int read_csv(const char* name, double* v, int max_rows, int cols, char* header, size_t hsz) {
  char path[512];
  if (name[0] == '/') {
    snprintf(path, sizeof path, "%s", name);
  } else {
    snprintf(path, sizeof path, "%s/%s", dir, name);
  }
  FILE* f = fopen(path, "r");
  if (!f) return -1;
  if (!fgets(header, (int)hsz, f)) return -1;
  int r = 0;
  while (r < max_rows) {
    int c = 0;
    for (; c < cols; c++) {
      if (fscanf(f, " %lf%*[,]", &v[r * cols + c]) != 1) break;
    }
    if (c < cols) break;
    r++;
  }
  fclose(f);
  return r;
}

//------------------------------------------------------------------------------------------------

static void cli_version_and_help(void** state) {
  (void)state;
  assert_int_equal(run("%s --version", TS_CLI), 0);
  assert_contains(slurp("stdout.txt"), "torquesize 0.1.0");
  assert_int_equal(run("%s --help", TS_CLI), 0);
  assert_contains(slurp("stdout.txt"), "torque MODEL TRAJ");
  assert_int_equal(run("%s torque --help", TS_CLI), 0);
  assert_contains(slurp("stdout.txt"), "--method le|rne");
  assert_int_equal(run("%s", TS_CLI), 2);
  assert_int_equal(run("%s frobnicate", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "unknown command 'frobnicate'");
}

// the CSV interface reproduces KDL's PUMA 560 torques with both methods (1e-9 of each joint's
// largest |tau|)
static void cli_torque_matches_kdl(void** state) {
  (void)state;
  static double got[201 * 7], want[201 * 7];
  char h[4096];
  const char* ref = TS_TEST_DIR "/reference";
  assert_int_equal(
      read_csv(TS_TEST_DIR "/reference/puma560_tau_kdl.csv", want, 201, 7, h, sizeof h), 200);
  double scale[7] = {0};
  for (int k = 0; k < 200; k++) {
    for (int j = 1; j < 7; j++) scale[j] = fmax(scale[j], fabs(want[k * 7 + j]));
  }
  const char* methods[] = {"le", "rne"};
  for (int mi = 0; mi < 2; mi++) {
    assert_int_equal(run("%s torque %s/puma560.yaml %s/puma560_samples.csv --method %s -o out.csv",
                         TS_CLI, ref, ref, methods[mi]),
                     0);
    assert_int_equal(read_csv("out.csv", got, 201, 7, h, sizeof h), 200);
    assert_string_equal(h, "t,tau.j1,tau.j2,tau.j3,tau.j4,tau.j5,tau.j6\n");
    for (int k = 0; k < 200; k++) {
      assert_true(got[k * 7] == want[k * 7]);
      for (int j = 1; j < 7; j++) {
        double d = fabs(got[k * 7 + j] - want[k * 7 + j]);
        if (d > 1e-9 * scale[j])
          fail_msg("sample %d joint %d: %.17g vs %.17g", k, j, got[k * 7 + j], want[k * 7 + j]);
      }
    }
  }
  // the model's triangle-inequality warning reaches stderr, not the CSV
  assert_contains(slurp("stderr.txt"), "warning");
}

// --terms: six terms per joint that sum to tau, and motor-side torque where a gear ratio is set
static void cli_terms_sum_to_tau(void** state) {
  (void)state;
  write_file("arm.yaml",
             "name: arm\n"
             "gravity: [0, -9.81, 0]\n"
             "joints:\n"
             "  - name: a\n"
             "    type: revolute\n"
             "    dh: {a: 0.5, alpha: 0, d: 0, theta: 0}\n"
             "    link: {mass: 2.0, shape: rod}\n"
             "    friction: {viscous: 0.2, coulomb: 0.5}\n"
             "    spring: {stiffness: 3, rest: 0.1}\n"
             "    actuator: {gear_ratio: 100, rotor_inertia: 1e-5, efficiency: 0.9}\n"
             "  - name: b\n"
             "    type: revolute\n"
             "    dh: {a: 0.4, alpha: 0, d: 0, theta: 0}\n"
             "    link: {mass: 1.0, shape: point}\n");
  write_file("traj.csv",
             "# t, positions, velocities, accelerations\n"
             "t,q.a,q.b,qd.a,qd.b,qdd.a,qdd.b\n"
             "0,0.1,0.2,1.0,-1.0,2.0,3.0\n"
             "0.01,0.11,0.19,-1.0,0,-2.0,1.0\n");
  assert_int_equal(run("%s torque arm.yaml traj.csv --terms -o out.csv", TS_CLI), 0);
  double v[2 * 16];
  char h[4096];
  assert_int_equal(read_csv("out.csv", v, 2, 16, h, sizeof h), 2);
  assert_string_equal(h,
                      "t,tau.a,tau.b,inertial.a,inertial.b,coriolis.a,coriolis.b,gravity.a,"
                      "gravity.b,rotor.a,rotor.b,friction.a,friction.b,spring.a,spring.b,"
                      "motor.a\n");
  double qd_a[2] = {1.0, -1.0}, qdd_a[2] = {2.0, -2.0}, q_a[2] = {0.1, 0.11};
  for (int k = 0; k < 2; k++) {
    const double* r = v + 16 * k;
    for (int j = 0; j < 2; j++) {
      double sum = 0;
      for (int t = 0; t < 6; t++) sum += r[3 + 2 * t + j];
      assert_true(fabs(sum - r[1 + j]) <= 1e-12 * fabs(r[1 + j]));
    }
    // joint a: rotor 100^2 1e-5 qdd, friction 0.2 qd + 0.5 sign(qd), spring 3 (q - 0.1)
    assert_true(fabs(r[9] - 0.1 * qdd_a[k]) < 1e-15);
    assert_true(fabs(r[11] - (0.2 * qd_a[k] + 0.5 * (qd_a[k] > 0 ? 1 : -1))) < 1e-15);
    assert_true(fabs(r[13] - 3 * (q_a[k] - 0.1)) < 1e-15);
    // motor side: the gearbox carries tau - rotor; the rotor adds N Jm qdd = 1e-3 qdd
    double tg = r[1] - 0.1 * qdd_a[k];
    double motor = (tg * qd_a[k] >= 0 ? tg / 90 : tg * 0.9 / 100) + 1e-3 * qdd_a[k];
    assert_true(fabs(r[15] - motor) <= 1e-14 * fabs(motor));
  }
}

// --speed S: the pendulum's closed form with t/S, qd*S, qdd*S^2; also '-' for standard input
static void cli_speed_and_stdin(void** state) {
  (void)state;
  write_file("pend.yaml",
             "name: pendulum\n"
             "gravity: [0, -9.81, 0]\n"
             "joints:\n"
             "  - name: p\n"
             "    type: revolute\n"
             "    dh: {a: 0.8, alpha: 0, d: 0, theta: \"-90 deg\"}\n"
             "    link: {mass: 1.5, com: [0, 0, 0], inertia: [0, 0, 0, 0, 0, 0]}\n");
  write_file("swing.csv",
             "t,q1,qd1,qdd1\n"
             "0,0.3,0.5,1.5\n"
             "0.5,0.6,-0.25,-2.0\n"
             "1.0,1.2,0.0,0.0\n");
  assert_int_equal(run("cat swing.csv | %s torque pend.yaml - --speed 2 --method rne", TS_CLI), 0);
  double v[3 * 2];
  char h[256];
  assert_int_equal(read_csv("stdout.txt", v, 3, 2, h, sizeof h), 3);
  assert_string_equal(h, "t,tau.p\n");
  double t[3] = {0, 0.5, 1.0}, q[3] = {0.3, 0.6, 1.2}, qdd[3] = {1.5, -2.0, 0.0};
  for (int k = 0; k < 3; k++) {
    double want = 1.5 * 0.64 * 4 * qdd[k] + 1.5 * 9.81 * 0.8 * sin(q[k]);
    assert_true(v[2 * k] == t[k] / 2);
    assert_true(fabs(v[2 * k + 1] - want) <= 1e-12 * fabs(want));
  }
}

// positions only: velocities and accelerations from the spline (a cubic is reproduced exactly)
static void cli_positions_only_use_spline(void** state) {
  (void)state;
  write_file("pend.yaml",
             "name: pendulum\n"
             "gravity: [0, -9.81, 0]\n"
             "joints:\n"
             "  - name: p\n"
             "    type: revolute\n"
             "    dh: {a: 0.8, alpha: 0, d: 0, theta: \"-90 deg\"}\n"
             "    link: {mass: 1.5, shape: point}\n");
  // q = 0.2 + 0.5 t - 0.3 t^3 on non-uniform times
  char csv[4096] = "t,p\n";
  double ts[7] = {0, 0.1, 0.25, 0.3, 0.5, 0.8, 1.0};
  for (int k = 0; k < 7; k++) {
    double tt = ts[k];
    char row[128];
    snprintf(row, sizeof row, "%.17g,%.17g\n", tt, 0.2 + 0.5 * tt - 0.3 * tt * tt * tt);
    strcat(csv, row);
  }
  write_file("cubic.csv", csv);
  assert_int_equal(run("%s torque pend.yaml cubic.csv -o out.csv", TS_CLI), 0);
  double v[7 * 2];
  char h[256];
  assert_int_equal(read_csv("out.csv", v, 7, 2, h, sizeof h), 7);
  for (int k = 0; k < 7; k++) {
    double tt = ts[k], q = 0.2 + 0.5 * tt - 0.3 * tt * tt * tt, qdd = -1.8 * tt;
    double want = 1.5 * 0.64 * qdd + 1.5 * 9.81 * 0.8 * sin(q);
    assert_true(fabs(v[2 * k + 1] - want) <= 1e-9 * 12);
  }
}

// bad input: exit 2, a FILE:LINE message, no output file, an existing output file untouched
static void cli_bad_input_leaves_no_output(void** state) {
  (void)state;
  write_file("good.yaml",
             "name: one\n"
             "joints:\n"
             "  - name: a\n"
             "    type: revolute\n"
             "    dh: {a: 0.5, alpha: 0, d: 0, theta: 0}\n"
             "    link: {mass: 1.0, shape: point}\n");
  write_file("bad.yaml",
             "name: one\n"
             "joints:\n"
             "  - name: a\n"
             "    type: revolute\n"
             "    dh: {a: 0.5, alpha: 0, d: 0, theta: 0}\n"
             "    link: {mass: -1.0, shape: point}\n");
  // a long trajectory whose error comes after many good rows (the output is already streaming)
  char* csv = malloc(1 << 20);
  strcpy(csv, "t,a,qd.a,qdd.a\n");
  size_t len = strlen(csv);
  for (int k = 0; k < 5000; k++) {
    len += (size_t)snprintf(csv + len, 64, "%d,0.1,0.2,0.3\n", k);
  }
  strcpy(csv + len, "5000,0.1,oops,0.3\n");
  write_file("bad.csv", csv);
  free(csv);
  write_file("ok.csv", "t,a\n0,0\n1,1\n");
  int before = count_entries();

  assert_int_equal(run("%s torque bad.yaml ok.csv -o out.csv", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "bad.yaml:6:");
  assert_contains(slurp("stderr.txt"), "error:");
  assert_false(exists("out.csv"));

  assert_int_equal(run("%s torque good.yaml bad.csv -o out.csv", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "bad.csv:5002");
  assert_false(exists("out.csv"));
  assert_int_equal(count_entries(), before + 2);  // only stdout.txt and stderr.txt

  // an existing output survives a failing run unchanged
  write_file("keep.csv", "precious\n");
  assert_int_equal(run("%s torque good.yaml bad.csv -o keep.csv", TS_CLI), 2);
  assert_string_equal(slurp("keep.csv"), "precious\n");

  assert_int_equal(run("%s torque good.yaml missing.csv", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "missing.csv");
  assert_int_equal(run("%s torque missing.yaml ok.csv", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "missing.yaml");
}

// outputs: a device is written, not replaced; a symbolic link is written through; the file gets
// the permissions of a new file; a name as long as the system allows still works; a run killed
// by a signal leaves no temporary file
static void cli_output_targets_and_signals(void** state) {
  (void)state;
  write_file("one.yaml",
             "joints:\n"
             "  - name: a\n"
             "    type: revolute\n"
             "    dh: {a: 0.5, alpha: 0, d: 0, theta: 0}\n"
             "    link: {mass: 1.0, shape: point}\n");
  write_file("ok.csv", "t,a,qd.a,qdd.a\n0,0,0,0\n1,1,0,0\n");
  assert_int_equal(run("mkfifo fifo && (cat fifo > fifo.txt &) && %s torque one.yaml ok.csv -o fifo"
                       " && sleep 0.2 && test -p fifo",
                       TS_CLI),
                   0);
  assert_contains(slurp("fifo.txt"), "t,tau.a\n0,");
  assert_int_equal(run("touch real.csv && ln -s real.csv link.csv && %s torque one.yaml ok.csv "
                       "-o link.csv && test -L link.csv",
                       TS_CLI),
                   0);
  assert_contains(slurp("real.csv"), "t,tau.a");
  assert_int_equal(run("umask 022 && %s torque one.yaml ok.csv -o perm.csv && "
                       "stat -c %%a perm.csv",
                       TS_CLI),
                   0);
  assert_string_equal(slurp("stdout.txt"), "644\n");
  char longname[256];
  memset(longname, 'x', 250);
  strcpy(longname + 250, ".csv");
  assert_int_equal(run("%s torque one.yaml ok.csv -o %s", TS_CLI, longname), 0);
  // a long run stopped by SIGTERM: no output and no temporary file
  char* big = malloc(1 << 23);
  size_t len = (size_t)sprintf(big, "t,a,qd.a,qdd.a\n");
  for (int k = 0; k < 200000; k++) len += (size_t)sprintf(big + len, "%d,0.1,0.2,0.3\n", k);
  write_file("big.csv", big);
  free(big);
  assert_int_equal(run("mkdir sig && (%s torque one.yaml big.csv --terms -o sig/out.csv & "
                       "sleep 0.05; kill -TERM $!; wait $!; true) && ls -A sig | wc -l",
                       TS_CLI),
                   0);
  assert_string_equal(slurp("stdout.txt"), "0\n");
}

// numbers that overflow in the computation are an error, not a CSV of nan; NUL bytes are refused
static void cli_non_finite_and_nul(void** state) {
  (void)state;
  write_file("one.yaml",
             "joints:\n"
             "  - name: a\n"
             "    type: revolute\n"
             "    dh: {a: 0.5, alpha: 0, d: 0, theta: 0}\n"
             "    link: {mass: 1.0, shape: point}\n");
  write_file("ok.csv", "t,a,qd.a,qdd.a\n0,0,0,1\n1,1,0,0\n");
  assert_int_equal(run("%s torque one.yaml ok.csv --speed 1e200 -o out.csv", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "ok.csv: error: sample 1 (t = 0 s): the torque is not a");
  assert_false(exists("out.csv"));
  write_file("tiny.csv", "t,a\n0,0\n1e-320,1\n");
  assert_int_equal(run("%s torque one.yaml tiny.csv", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "not a finite number");
  assert_int_equal(run("printf 't,a\\n0,0.1\\n\\0000.5,9\\n1,0.3\\n' > nul.csv && "
                       "%s torque one.yaml nul.csv",
                       TS_CLI),
                   2);
  assert_contains(slurp("stderr.txt"), "nul.csv:3:1: error: a NUL byte");
  assert_int_equal(run("printf 'joints:\\n  - name: a\\n\\000\\n' > nul.yaml && "
                       "%s torque nul.yaml ok.csv",
                       TS_CLI),
                   2);
  assert_contains(slurp("stderr.txt"), "nul.yaml:3:1: error: a NUL byte");
}

// check: exit 0 when every limit holds, 1 when one is exceeded, 2 for a bad budget; JSON,
// JUnit and the baseline comparison
static void cli_check_exit_codes_and_outputs(void** state) {
  (void)state;
  // pendulum at rest at q = 90 deg: holding torque m g l = 1.5 * 9.81 * 0.8 = 11.772 N m
  write_file("pend.yaml",
             "name: pendulum\n"
             "gravity: [0, -9.81, 0]\n"
             "joints:\n"
             "  - name: p\n"
             "    type: revolute\n"
             "    dh: {a: 0.8, alpha: 0, d: 0, theta: \"-90 deg\"}\n"
             "    link: {mass: 1.5, shape: point}\n"
             "    actuator: {peak: 12, continuous: 13, max_speed: 1}\n");
  write_file("hold.csv", "t,p,qd.p,qdd.p\n0,1.5707963267948966,0,0\n1,1.5707963267948966,0,0\n");
  assert_int_equal(run("%s check pend.yaml hold.csv --json c.json --junit c.xml", TS_CLI), 0);
  const char* out = slurp("stdout.txt");
  assert_contains(out, "11.77 N*m");
  assert_contains(out, "98.1%");  // 11.772 / 12
  assert_contains(out, "gravity");
  assert_contains(out, "PASS");
  assert_contains(slurp("c.json"), "\"peak\": 11.772");
  assert_contains(slurp("c.xml"), "<testcase classname=\"pendulum.p\" name=\"peak\" time=\"0\"/>");
  assert_true(junit_counts("c.xml", 4, 0, 1));  // peak, continuous, max_speed; no envelope
  // a 5 % margin: 11.772 > 0.95 * 12 = 11.4; against a baseline at 50 % peak use
  write_file("old.json",
             "{\"joints\": [{\"name\": \"p\", \"utilization\": "
             "{\"peak\": 0.5, \"continuous\": null}}, {\"name\": \"gone\"}]}\n");
  assert_int_equal(run("%s check pend.yaml hold.csv --margin 0.05 --junit f.xml --baseline "
                       "old.json",
                       TS_CLI),
                   1);
  out = slurp("stdout.txt");
  assert_contains(out, "FAIL: 1 limit exceeded (margin 0.05): p.peak 98.1%");
  assert_contains(out, "p            peak          50.0%    98.1%  +48.1 pt");
  assert_contains(out, "gone         (removed)");
  assert_true(junit_counts("f.xml", 4, 1, 1));  // the peak fails
  // a broken baseline is refused before anything is written
  write_file("broken.json", "{\"joints\": [{\"name\": \"p\"}, {\"name\": \"p\"}]}\n");
  assert_int_equal(
      run("%s check pend.yaml hold.csv --json new.json --baseline broken.json", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "broken.json:1:");
  assert_contains(slurp("stderr.txt"), "appears twice");
  assert_false(exists("new.json"));
  assert_contains(slurp("f.xml"), "<failure message=\"p peak 11.77");
  assert_contains(slurp("f.xml"), "exceeds 95% of the limit 12 N*m (utilisation 98.1%");
  // a budget: peak 11 fails, an unknown joint is a positioned error
  write_file("b.yaml", "margin: 0\njoints:\n  p: {peak: 11}\n");
  assert_int_equal(run("%s check pend.yaml hold.csv --budget b.yaml", TS_CLI), 1);
  write_file("bad.yaml", "joints:\n  elbow: {peak: 11}\n");
  assert_int_equal(run("%s check pend.yaml hold.csv --budget bad.yaml --json x.json", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "bad.yaml:2:3: error: the model has no joint 'elbow'");
  assert_false(exists("x.json"));
  // JSON to standard output, nothing else there
  assert_int_equal(run("%s check pend.yaml hold.csv --json -", TS_CLI), 0);
  assert_true(slurp("stdout.txt")[0] == '{');
  assert_int_equal(run("%s check pend.yaml", TS_CLI), 2);
  assert_int_equal(run("%s check pend.yaml hold.csv --margin 1.5", TS_CLI), 2);
}

// select: the chosen model is written, loads again and passes its own check; a shortfall is
// named and exits 1 without writing; a bad catalogue exits 2
static void cli_select_round_trip(void** state) {
  (void)state;
  int rc =
      run("%s select %s/data/puma560.yaml %s/trajectories/puma560_pick_place.csv "
          "--catalog %s/data/actuators/cobot_joints.csv --margin 0.1 -o chosen.yaml",
          TS_CLI, TS_SOURCE_DIR, TS_SOURCE_DIR, TS_SOURCE_DIR);
  if (rc != 0) fail_msg("select: exit %d\n%s", rc, slurp("stderr.txt"));
  assert_contains(slurp("stdout.txt"), "PASS: re-checked");
  assert_int_equal(run("%s check chosen.yaml %s/trajectories/puma560_pick_place.csv --margin 0.1",
                       TS_CLI, TS_SOURCE_DIR),
                   0);
  // ten times faster: nothing holds the shoulder; no model is written
  rc =
      run("%s select %s/data/puma560.yaml %s/trajectories/puma560_pick_place.csv --speed 10 "
          "--catalog %s/data/actuators/cobot_joints.csv -o fast.yaml",
          TS_CLI, TS_SOURCE_DIR, TS_SOURCE_DIR, TS_SOURCE_DIR);
  assert_int_equal(rc, 1);
  assert_contains(slurp("stdout.txt"), "nothing in");
  assert_contains(slurp("stdout.txt"), "is needed (short by");
  assert_false(exists("fast.yaml"));
  write_file("bad.csv", "name,type,peak\nx,revolute,3\n");
  assert_int_equal(run("%s select %s/data/puma560.yaml %s/trajectories/puma560_pick_place.csv "
                       "--catalog bad.csv",
                       TS_CLI, TS_SOURCE_DIR, TS_SOURCE_DIR),
                   2);
  assert_contains(slurp("stderr.txt"), "bad.csv:1");
  assert_int_equal(run("%s select a.yaml b.csv", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "--catalog");
}

// report: three files, the page self-contained with a plot per joint and the overview, nothing
// staged left behind; a folder that cannot be made is exit 2 with nothing written
static void cli_report_files(void** state) {
  (void)state;
  int rc =
      run("%s report %s/data/planar2r_rod.yaml %s/trajectories/planar2r_pick_place.csv "
          "--catalog %s/data/actuators/cobot_joints.csv -o rep",
          TS_CLI, TS_SOURCE_DIR, TS_SOURCE_DIR, TS_SOURCE_DIR);
  // the bundled arm passes its limits and `select` finds actuators that hold (both tested
  // above): the report says so with exit 0
  if (rc != 0) fail_msg("report: exit %d\n%s", rc, slurp("stderr.txt"));
  assert_contains(slurp("stdout.txt"), "PASS: rep/report.html");
  const char* html = slurp("rep/report.html");
  assert_non_null(html);
  int svgs = 0;
  for (const char* p = html; (p = strstr(p, "<svg")); p++) svgs++;
  assert_int_equal(svgs, 1 + 3 * 2);  // overview, then torque, operating points, motion per joint
  // ids are global to the page: no two elements share one
  static char ids[512][64];
  int nid = 0;
  for (const char* p = html; (p = strstr(p, " id=\"")) && nid < 512; p++) {
    const char* e = strchr(p + 5, '"');
    int len = e ? (int)(e - (p + 5)) : 0;
    snprintf(ids[nid], sizeof ids[nid], "%.*s", len < 63 ? len : 63, p + 5);
    for (int k = 0; k < nid; k++) {
      if (strcmp(ids[k], ids[nid]) == 0) fail_msg("id '%s' appears twice", ids[nid]);
    }
    nid++;
  }
  assert_contains(html, "<h3>shoulder</h3>");
  // the plots hold the data: the overview's bars are labelled with each joint, its binding
  // limit and its utilisation from the JSON (PLplot writes text as &#xHEX; characters)
  static char text[1 << 22];
  size_t tl = 0;
  for (const char* p = html; *p && tl + 1 < sizeof text;) {
    unsigned cp;
    int used;
    if (sscanf(p, "&#x%x;%n", &cp, &used) == 1 && cp < 128) {
      text[tl++] = (char)cp, p += used;
    } else {
      text[tl++] = *p++;
    }
  }
  text[tl] = 0;
  assert_non_null(strstr(text, "shoulder ("));
  assert_non_null(strstr(text, "elbow ("));
  assert_non_null(strstr(text, "Largest utilisation per joint"));
  assert_non_null(strstr(text, "shoulder: torque and its terms"));
  assert_contains(html, "Selected actuators");
  assert_contains(html, "Fastest: the motion between rests holds every limit up to");
  assert_null(strstr(html, "src=\""));  // self-contained: no external images or scripts
  assert_contains(slurp("rep/report.md"), "| joint | peak abs(tau) |");
  assert_contains(slurp("rep/report.json"), "\"selection\": {\"all_fit\":");
  assert_int_equal(run("ls -A rep | wc -l"), 0);
  assert_string_equal(slurp("stdout.txt"), "3\n");
  // -o onto a regular file: exit 2, the file untouched
  write_file("taken", "keep\n");
  rc = run("%s report %s/data/pendulum.yaml %s/trajectories/pendulum_swing.csv -o taken", TS_CLI,
           TS_SOURCE_DIR, TS_SOURCE_DIR);
  assert_int_equal(rc, 2);
  assert_contains(slurp("stderr.txt"), "taken: error: exists and is not a folder");
  assert_string_equal(slurp("taken"), "keep\n");
}

// check --find-speed-scale-dwells (every sample scaled, as --speed does): the factor found
// passes as --speed, 0.1 % faster fails
static void cli_find_speed(void** state) {
  (void)state;
  int rc =
      run("%s check %s/data/puma560.yaml %s/trajectories/puma560_pick_place.csv --margin 0.1 "
          "--find-speed-scale-dwells --json fs.json",
          TS_CLI, TS_SOURCE_DIR, TS_SOURCE_DIR);
  assert_int_equal(rc, 0);
  assert_contains(slurp("stdout.txt"), "fastest: --speed ");
  const char* js = slurp("fs.json");
  assert_contains(js, "\"speed_rule\": \"scale_all\"");
  const char* at = strstr(js, "\"max_speed_factor\": ");
  assert_non_null(at);
  double S = strtod(at + 20, NULL);
  assert_contains(js, "\"binding\": \"j2.max_speed\"");
  assert_true(S > 1.0 && S < 2.0);
  assert_int_equal(run("%s check %s/data/puma560.yaml %s/trajectories/puma560_pick_place.csv "
                       "--margin 0.1 --speed %.17g",
                       TS_CLI, TS_SOURCE_DIR, TS_SOURCE_DIR, S),
                   0);
  assert_int_equal(run("%s check %s/data/puma560.yaml %s/trajectories/puma560_pick_place.csv "
                       "--margin 0.1 --speed %.17g",
                       TS_CLI, TS_SOURCE_DIR, TS_SOURCE_DIR, S * 1.001),
                   1);
}

// from waypoints to a checked report in two commands; the quintic spec reproduces the bundled
// CSV (written independently when the examples were made) to rounding
static void cli_traj_then_report(void** state) {
  (void)state;
  int rc = run("%s traj %s/trajectories/puma560_pick_place.yaml -o gen.csv", TS_CLI, TS_SOURCE_DIR);
  assert_int_equal(rc, 0);
  static double a[3300 * 19], b[3300 * 19];
  char h1[4096], h2[4096];
  // (run() redirects the last command's output: end with `true`)
  assert_int_equal(run("grep -v '^#' gen.csv > g.csv && grep -v '^#' "
                       "%s/trajectories/puma560_pick_place.csv > r.csv && true",
                       TS_SOURCE_DIR),
                   0);
  int na = read_csv("g.csv", a, 3300, 19, h1, sizeof h1);
  int nb = read_csv("r.csv", b, 3300, 19, h2, sizeof h2);
  assert_int_equal(na, 3251);
  assert_int_equal(na, nb);
  assert_string_equal(h1, h2);
  for (int k = 0; k < na * 19; k++) {
    if (!(fabs(a[k] - b[k]) <= 1e-12 * (1 + fabs(b[k]))))
      fail_msg("value %d: %g vs %g", k, a[k], b[k]);
  }
  rc = run("%s report %s/data/puma560.yaml gen.csv -o rep", TS_CLI, TS_SOURCE_DIR);
  assert_int_equal(rc, 0);
  assert_true(exists("rep/report.html"));
  write_file("bad.yaml",
             "joints: [a]\nrate: 100\nprofile: cubic\nwaypoints:\n  - {t: 0, q: [0]}\n");
  assert_int_equal(run("%s traj bad.yaml -o x.csv", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "bad.yaml:3:");
  assert_false(exists("x.csv"));
}

// sweep: 3 shards run as separate processes concatenate to the unsharded table (shard 0 writes
// the header; rows interleave by index K mod N, so the check sorts); bad --vary exits 2
static void cli_sweep_shards(void** state) {
  (void)state;
  const char* args =
      "%s sweep %s/data/planar2r_point.yaml "
      "%s/trajectories/planar2r_pick_place_200hz.csv --vary elbow.length=0.5:0.9:0.1 "
      "--vary payload.mass=0:2:0.5 --threads 2";
  char cmd[2048];
  snprintf(cmd, sizeof cmd, args, TS_CLI, TS_SOURCE_DIR, TS_SOURCE_DIR);
  assert_int_equal(run("%s -o full.csv", cmd), 0);
  for (int k = 0; k < 3; k++) assert_int_equal(run("%s --shard %d/3 -o s%d.csv", cmd, k, k), 0);
  assert_int_equal(run("grep -c . full.csv"), 0);
  assert_string_equal(slurp("stdout.txt"), "26\n");  // header + 5 x 5 points
  assert_int_equal(run("head -1 s1.csv | grep -c elbow.length > c.txt; true"), 0);
  assert_string_equal(slurp("c.txt"), "0\n");  // no header but in shard 0
  assert_int_equal(run("cat s0.csv s1.csv s2.csv | sort > a.txt && sort full.csv > b.txt && "
                       "cmp a.txt b.txt"),
                   0);
  assert_int_equal(run("head -2 full.csv | tail -1 | cut -d, -f1-2"), 0);
  assert_string_equal(slurp("stdout.txt"), "0.5,0\n");  // first --vary slowest
  // --plot: a line plot for one axis, a heat map for two; three axes are refused
  snprintf(cmd, sizeof cmd, args, TS_CLI, TS_SOURCE_DIR, TS_SOURCE_DIR);
  assert_int_equal(run("%s --plot heat.svg -o two.csv", cmd), 0);
  const char* svg = slurp("heat.svg");
  assert_non_null(svg);
  assert_non_null(strstr(svg, "</svg>"));
  assert_int_equal(run("%s sweep %s/data/planar2r_point.yaml "
                       "%s/trajectories/planar2r_pick_place_200hz.csv --vary payload.mass=0:2:0.5 "
                       "--plot line.png -o one.csv",
                       TS_CLI, TS_SOURCE_DIR, TS_SOURCE_DIR),
                   0);
  assert_int_equal(run("head -c 4 line.png | od -An -c | tr -d ' '"), 0);
  assert_contains(slurp("stdout.txt"), "211PNG");
  assert_int_equal(run("%s --vary shoulder.mass=1:2:1 --plot three.svg -o three.csv", cmd), 2);
  assert_contains(slurp("stderr.txt"), "--plot needs one or two axes");
  assert_false(exists("three.csv"));
  snprintf(cmd, sizeof cmd,
           "%s sweep %s/data/planar2r_point.yaml x.csv --vary elbow.lenght=1:2:0.1", TS_CLI,
           TS_SOURCE_DIR);
  assert_int_equal(run("%s", cmd), 2);
  assert_contains(slurp("stderr.txt"), "unknown path");
}

// a URDF model through the CLI: the same torques as the equivalent YAML (the library test
// compares them to 1e-12; here the files are the bundled test fixtures)
static void cli_urdf_model(void** state) {
  (void)state;
  write_file("t.csv", "t,q1,q2\n0,0.1,0.2\n1,0.3,0.4\n");
  assert_int_equal(run("%s check %s/urdf/planar2.urdf t.csv", TS_CLI, TS_TEST_DIR), 0);
  assert_contains(slurp("stdout.txt"), "shoulder");
  write_file(
      "bad.urdf",
      "<robot name=\"x\">\n  <link name=\"a\"/>\n  <joint name=\"j\" type=\"floating\">\n"
      "    <parent link=\"a\"/><child link=\"b\"/>\n  </joint>\n  <link name=\"b\"/>\n</robot>\n");
  assert_int_equal(run("%s torque bad.urdf t.csv", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "bad.urdf:3: error:");
}

// the URDF options through the CLI: convert gives the same torque bytes, --effort-as and
// --actuators reach the check JSON and the report, --tip chooses a branch, misuse exits 2
static void cli_urdf_options(void** state) {
  (void)state;
  write_file("t.csv", "t,q1,q2\n0,0.1,0.2\n0.5,0.2,0.1\n1,0.3,0.4\n");
  const char* u = TS_TEST_DIR "/urdf/planar2.urdf";
  assert_int_equal(run("%s convert %s -o conv.yaml", TS_CLI, u), 0);
  assert_contains(slurp("conv.yaml"), "origin: {xyz: [0, 0, 0.1], rpy: [0.1, -0.2, 0.3]}");
  assert_contains(slurp("conv.yaml"), "read as the peak rating");
  assert_int_equal(run("%s torque %s t.csv --terms -o a.csv && %s torque conv.yaml t.csv --terms "
                       "-o b.csv && cmp a.csv b.csv && true",
                       TS_CLI, u, TS_CLI),
                   0);
  // --effort-as continuous: the 40 N m rating is the RMS limit now
  assert_int_equal(run("%s check %s t.csv --effort-as continuous --json c.json", TS_CLI, u), 0);
  const char* j = slurp("c.json");
  assert_contains(j, "\"effort_as\": \"continuous\"");
  assert_contains(j, "\"limits\": {\"peak\": null, \"continuous\": 40, \"max_speed\": 3}");
  // --actuators: the overlay's ratings and gear ratio (the 15 N m continuous rating fails)
  assert_int_equal(run("%s check %s t.csv --actuators %s/urdf/planar2_overlay.yaml --json o.json",
                       TS_CLI, u, TS_TEST_DIR),
                   1);
  j = slurp("o.json");
  assert_contains(j, "\"effort_as\": \"peak\"");
  assert_contains(j, "planar2_overlay.yaml");
  assert_contains(j, "\"limits\": {\"peak\": 40, \"continuous\": 15, \"max_speed\": 3}");
  assert_contains(j, "\"limits\": {\"peak\": 20, \"continuous\": null, \"max_speed\": 4}");
  assert_int_equal(run("%s report %s t.csv --actuators %s/urdf/planar2_overlay.yaml -o rep", TS_CLI,
                       u, TS_TEST_DIR),
                   1);
  assert_contains(slurp("rep/report.md"), "Limits: URDF `<limit effort>` read as the peak rating");
  assert_contains(slurp("rep/report.html"), "read as the peak rating of each joint");
  // a bad overlay: its position, exit 2, no output
  assert_int_equal(run("%s torque %s t.csv --actuators %s/urdf/overlay_unknown_joint.yaml -o x.csv",
                       TS_CLI, u, TS_TEST_DIR),
                   2);
  assert_contains(slurp("stderr.txt"),
                  "overlay_unknown_joint.yaml:4:3: error: the model has no joint");
  assert_false(exists("x.csv"));
  // --tip
  write_file("f.csv", "t,left\n0,0\n1,0.01\n");
  assert_int_equal(run("%s torque %s/urdf/branch.urdf f.csv", TS_CLI, TS_TEST_DIR), 2);
  assert_contains(slurp("stderr.txt"), "choose a tip link");
  assert_int_equal(run("%s torque %s/urdf/branch.urdf f.csv --tip finger_l", TS_CLI, TS_TEST_DIR),
                   0);
  assert_contains(slurp("stdout.txt"), "t,tau.left");
  // URDF options on a YAML model, a bad --effort-as
  assert_int_equal(run("%s check %s/data/pendulum.yaml t.csv --tip x", TS_CLI, TS_SOURCE_DIR), 2);
  assert_contains(slurp("stderr.txt"), "--tip applies to URDF models only");
  assert_int_equal(run("%s check %s t.csv --effort-as rms", TS_CLI, u), 2);
  assert_contains(slurp("stderr.txt"), "--effort-as must be peak or continuous");
  assert_int_equal(run("%s convert", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "convert needs MODEL");
  assert_int_equal(run("%s check %s t.csv --tip a --tip b", TS_CLI, u), 2);
  assert_contains(slurp("stderr.txt"), "--tip is given twice");
  assert_int_equal(run("%s check %s - --actuators - < t.csv", TS_CLI, u), 2);
  assert_contains(slurp("stderr.txt"), "standard input can be read only once");
}

// stream ns samples of a 6-joint trajectory with qd and qdd into `torque` through a pipe; the
// output's row count is checked; returns the largest RSS of the children so far (kB)
static long stream_torque(long ns) {
  char cmd[1024];
  snprintf(cmd, sizeof cmd, "cd '%s' && %s torque %s/data/puma560.yaml - -o big.csv 2>/dev/null",
           dir, TS_CLI, TS_SOURCE_DIR);
  FILE* p = popen(cmd, "w");
  assert_non_null(p);
  fputs("t,q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,qdd1,qdd2,qdd3,qdd4,qdd5,qdd6\n", p);
  for (long k = 0; k < ns; k++) {
    double t = 1e-3 * (double)k;
    fprintf(p, "%.6f", t);
    for (int j = 0; j < 6; j++) fprintf(p, ",%.6f", sin(t + j));
    for (int j = 0; j < 6; j++) fprintf(p, ",%.6f", cos(t + j));
    for (int j = 0; j < 6; j++) fprintf(p, ",%.6f", -sin(t + j));
    fputc('\n', p);
  }
  int st = pclose(p);
  assert_true(WIFEXITED(st) && WEXITSTATUS(st) == 0);
  struct rusage ru;
  getrusage(RUSAGE_CHILDREN, &ru);
  return ru.ru_maxrss;
}

// a trajectory with every column streams: the peak memory of 200,000 samples is that of 2,000
static void cli_torque_memory_flat(void** state) {
  (void)state;
  long small = stream_torque(2000);
  assert_int_equal(run("test $(wc -l < big.csv) -eq 2001"), 0);
  long big = stream_torque(200000);
  assert_int_equal(run("test $(wc -l < big.csv) -eq 200001"), 0);
  if (big > small + 2048) fail_msg("peak RSS grew from %ld kB to %ld kB", small, big);
  assert_true(small > 0);
}

// a small tmpfs at dir/name (size "64k", or "ro" for a read-only one); 0 when mounted. Needs
// root; the caller skips otherwise.
static int mount_tmpfs(const char* name, const char* opts) {
  if (geteuid() != 0) return -1;
  return run("mkdir -p %s && mount -t tmpfs -o %s tmpfs %s", name, opts, name);
}

// a full disk and a read-only folder: a clear message, exit 2, no temporary file left and the
// file that was there unchanged; for every command that writes a file
static void cli_output_full_disk_and_read_only(void** state) {
  (void)state;
  if (mount_tmpfs("full", "size=64k") != 0) {
    print_message("not root or no tmpfs here: skipped\n");
    skip();
  }
  int ro = mount_tmpfs("ro", "ro,size=64k") == 0;
  const char* model = TS_SOURCE_DIR "/data/puma560.yaml";
  const char* traj = TS_SOURCE_DIR "/trajectories/puma560_pick_place.csv";
  const char* cmds[][2] = {
      {"torque %s %s -o %s/out.csv", "out.csv"},
      {"torque %s %s --terms -o %s/out.csv", "out.csv"},
      {"check %s %s --json %s/out.json", "out.json"},
      {"report %s %s -o %s/rep", "rep/report.html"},
      {"sweep %s %s --vary payload.mass=0:2:0.001 -o %s/out.csv", "out.csv"},
  };
  const char* where[2] = {"full", "ro"};
  for (int w = 0; w < 1 + ro; w++) {
    for (size_t c = 0; c < sizeof cmds / sizeof cmds[0]; c++) {
      char fmt[256], cmd[2048];
      if (w == 0) {
        // the old files, then fill the disk
        assert_int_equal(run("rm -rf full/* && echo old > full/out.csv && echo old > "
                             "full/out.json && mkdir full/rep && echo old > full/rep/report.html "
                             "&& { cat /dev/zero > full/fill 2>/dev/null; true; }"),
                         0);
      }
      snprintf(fmt, sizeof fmt, "%%s %s", cmds[c][0]);
      snprintf(cmd, sizeof cmd, fmt, TS_CLI, model, traj, where[w]);
      int rc = run("%s", cmd);
      const char* err = slurp("stderr.txt");
      if (rc != 2) fail_msg("%s: exit %d, want 2\n%s", cmd, rc, err);
      if (!strstr(err, w == 0 ? "No space left on device" : "Read-only file system"))
        fail_msg("%s: no reason given\n%s", cmd, err);
      if (w == 0) {
        char chk[128];
        snprintf(chk, sizeof chk, "full/%s", cmds[c][1]);
        assert_string_equal(slurp(chk), "old\n");
        // nothing else left behind: out.csv, out.json, rep, rep/report.html and fill only
        assert_int_equal(run("test $(find full -mindepth 1 | wc -l) -eq 5"), 0);
      }
    }
  }
  run("umount full; umount ro");
}

// standard output that refuses the bytes (/dev/full): exit 2 with the reason, whatever the size
// of the output and whichever command printed it
static void cli_stdout_full(void** state) {
  (void)state;
  const char* cmds[] = {
      "traj %s/trajectories/puma560_pick_place.yaml",
      "check %s/data/puma560.yaml %s/trajectories/puma560_pick_place.csv",
      "check %s/data/puma560.yaml %s/trajectories/puma560_pick_place.csv --json -",
      "convert %s/data/ur5e.urdf",
      "torque %s/data/pendulum.yaml %s/trajectories/pendulum_swing.csv",
  };
  for (size_t c = 0; c < sizeof cmds / sizeof cmds[0]; c++) {
    char fmt[512], cmd[2048];
    snprintf(fmt, sizeof fmt, "%%s %s > /dev/full", cmds[c]);
    snprintf(cmd, sizeof cmd, fmt, TS_CLI, TS_SOURCE_DIR, TS_SOURCE_DIR);
    // run() sends stdout to a file: call the shell directly for this redirection
    char full[4096];
    snprintf(full, sizeof full, "cd '%s' && %s 2>stderr.txt", dir, cmd);
    int st = system(full);
    int rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    if (rc != 2) fail_msg("%s: exit %d, want 2\n%s", cmd, rc, slurp("stderr.txt"));
    assert_contains(slurp("stderr.txt"), "No space left on device");
  }
}

// usage errors exit 2 with a message
static void cli_usage_errors(void** state) {
  (void)state;
  write_file("ok.csv", "t,a\n0,0\n1,1\n");
  assert_int_equal(run("%s torque", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "needs MODEL and TRAJ");
  assert_int_equal(run("%s torque a.yaml ok.csv --method euler", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "--method must be le or rne");
  assert_int_equal(run("%s torque a.yaml ok.csv --speed -1", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "--speed");
  assert_int_equal(run("%s torque a.yaml ok.csv --frob", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "unknown option '--frob'");
  assert_int_equal(run("%s torque a.yaml ok.csv -o", TS_CLI), 2);
  assert_int_equal(run("%s torque - -", TS_CLI), 2);
  assert_int_equal(run("%s torque a.yaml ok.csv -o ''", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "-o needs a value");
  assert_int_equal(run("%s torque a.yaml ok.csv --speed 0x2", TS_CLI), 2);
  assert_int_equal(run("%s", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"), "torquesize: error: missing COMMAND");
}

// the bundled examples run, and the bench prints a line per model and method
static void cli_bundled_examples(void** state) {
  (void)state;
  const char* pairs[][2] = {{"spring_mass", "spring_mass_oscillation"},
                            {"pendulum", "pendulum_swing"},
                            {"planar2r_point", "planar2r_pick_place"},
                            {"planar2r_rod", "planar2r_pick_place"},
                            {"puma560", "puma560_pick_place"},
                            {"panda", "panda_pick_place"},
                            {"ur5e", "ur5e_pick_place"}};
  for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++) {
    int rc = run("%s torque %s/data/%s.yaml %s/trajectories/%s.csv --terms -o out.csv", TS_CLI,
                 TS_SOURCE_DIR, pairs[i][0], TS_SOURCE_DIR, pairs[i][1]);
    if (rc != 0)
      fail_msg("%s on %s: exit %d\n%s", pairs[i][0], pairs[i][1], rc, slurp("stderr.txt"));
  }
  // the bundled URDFs: the report of issue 7's "done when", and no warning on a clean file
  const char* urdfs[][2] = {{"ur5e", "ur5e_pick_place"}, {"panda", "panda_pick_place"}};
  for (size_t i = 0; i < 2; i++) {
    int rc = run("%s report %s/data/%s.urdf %s/trajectories/%s.csv -o rep_%s", TS_CLI,
                 TS_SOURCE_DIR, urdfs[i][0], TS_SOURCE_DIR, urdfs[i][1], urdfs[i][0]);
    if (rc != 0) fail_msg("%s.urdf: exit %d\n%s", urdfs[i][0], rc, slurp("stderr.txt"));
    const char* e = slurp("stderr.txt");
    if (e[0]) fail_msg("%s.urdf: unexpected messages\n%s", urdfs[i][0], e);
    char name[64];
    snprintf(name, sizeof name, "rep_%s/report.html", urdfs[i][0]);
    assert_contains(slurp(name), "read as the peak rating of each joint");
  }
  // the two closed forms of the lecture through the bundled files: pendulum
  // tau = m l^2 qdd + m g l sin q (m 1.5 kg, l 0.8 m), spring-mass F = m xdd + k x (2 kg, 50 N/m)
  struct {
    const char *model, *traj;
    double a, b;
    int is_sin;
  } cf[] = {{"pendulum", "pendulum_swing", 1.5 * 0.64, 1.5 * 9.81 * 0.8, 1},
            {"spring_mass", "spring_mass_oscillation", 2.0, 50.0, 0}};
  for (int c = 0; c < 2; c++) {
    assert_int_equal(run("grep -v '^#' %s/trajectories/%s.csv > traj.csv && %s torque "
                         "%s/data/%s.yaml traj.csv -o out.csv",
                         TS_SOURCE_DIR, cf[c].traj, TS_CLI, TS_SOURCE_DIR, cf[c].model),
                     0);
    static double tv[4 * 4000], ov[2 * 4000];
    char h[256];
    int rows = read_csv("traj.csv", tv, 4000, 4, h, sizeof h);
    assert_true(rows > 1000);
    assert_int_equal(read_csv("out.csv", ov, 4000, 2, h, sizeof h), rows);
    for (int k = 0; k < rows; k++) {
      double q = tv[4 * k + 1], qdd = tv[4 * k + 3];
      double want = cf[c].a * qdd + cf[c].b * (cf[c].is_sin ? sin(q) : q);
      if (!(fabs(ov[2 * k + 1] - want) <= 1e-12 * fmax(fabs(want), cf[c].b * 1e-3))) {
        fail_msg("%s row %d: %.17g vs %.17g", cf[c].model, k, ov[2 * k + 1], want);
      }
    }
  }
  assert_int_equal(run("%s bench --samples 50 --repeat 3", TS_CLI), 0);
  const char* out = slurp("stdout.txt");
  assert_contains(out, "puma560");
  assert_contains(out, "panda");
  assert_contains(out, "le+terms");
  assert_contains(out, "rne batch");
  assert_contains(out, "csv read (t q qd qdd)");
  // with MuJoCo in the build, the peer comparison ran and agreed before it was timed
  if (strstr(out, "MuJoCo 2")) {
    assert_contains(out, "(rigid body): torques agree to");
    assert_contains(out, "x the mujoco rne route");
  } else {
    assert_contains(out, "MuJoCo: not in this build");
  }
}

// a model that sets no limit is not a PASS: check and report say nothing was checked (exit 0,
// with a warning); a usage error is one line and a pointer to the help; --name=value works
static void cli_no_limits_and_habits(void** state) {
  (void)state;
  write_file("nolim.yaml",
             "joints:\n  - {name: pivot, type: revolute, dh: {a: 0.5}, link: {shape: point, "
             "mass: 1}}\n");
  assert_int_equal(
      run("%s check nolim.yaml %s/trajectories/pendulum_swing.csv", TS_CLI, TS_SOURCE_DIR), 0);
  assert_contains(slurp("stdout.txt"), "NO LIMITS: the model sets none");
  assert_null(strstr(slurp("stdout.txt"), "PASS"));
  assert_contains(slurp("stderr.txt"), "warning: nolim sets no limit: nothing was checked");
  assert_int_equal(run("%s check nolim.yaml %s/trajectories/pendulum_swing.csv --find-speed",
                       TS_CLI, TS_SOURCE_DIR),
                   0);
  assert_contains(slurp("stdout.txt"), "fastest: the model sets no limit, so no speed is too fast");
  assert_int_equal(
      run("%s report nolim.yaml %s/trajectories/pendulum_swing.csv -o r", TS_CLI, TS_SOURCE_DIR),
      0);
  assert_contains(slurp("stdout.txt"), "NO LIMITS (nothing was checked)");
  assert_contains(slurp("r/report.html"), "class=\"verdict none\"");
  assert_int_equal(run("%s check nolim.yaml --bogus", TS_CLI), 2);
  const char* e = slurp("stderr.txt");
  assert_contains(e, "unknown option '--bogus'\nsee 'torquesize check --help'\n");
  assert_null(strstr(e, "usage:"));
  assert_int_equal(run("%s check %s/data/puma560.yaml %s/trajectories/puma560_pick_place.csv "
                       "--margin=0.1",
                       TS_CLI, TS_SOURCE_DIR, TS_SOURCE_DIR),
                   0);
  assert_contains(slurp("stdout.txt"), "PASS: every limit holds with margin 0.1");
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test_setup_teardown(cli_version_and_help, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_torque_matches_kdl, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_terms_sum_to_tau, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_speed_and_stdin, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_positions_only_use_spline, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_bad_input_leaves_no_output, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_output_targets_and_signals, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_non_finite_and_nul, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_check_exit_codes_and_outputs, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_select_round_trip, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_report_files, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_find_speed, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_traj_then_report, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_sweep_shards, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_urdf_model, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_urdf_options, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_torque_memory_flat, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_output_full_disk_and_read_only, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_stdout_full, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_usage_errors, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_no_limits_and_habits, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_bundled_examples, setup, teardown),
};

TS_TEST_MAIN(tests)
