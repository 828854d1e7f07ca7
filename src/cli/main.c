// torquesize: command-line entry point.
#define _POSIX_C_SOURCE 200809L  // _exit
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "cli_run.h"
#include "cli_util.h"

static const char* usage =
    "usage: torquesize COMMAND [options]\n"
    "\n"
    "Sizes the actuators of serial robot arms from a model (YAML or URDF) and a joint trajectory "
    "(CSV).\n"
    "\n"
    "commands:\n"
    "  torque MODEL TRAJ   torque/force profile the equation of motion demands\n"
    "  check MODEL TRAJ    compare peak, RMS, speed and envelope with the limits (CI gate)\n"
    "  select MODEL TRAJ --catalog CSV   pick an actuator per joint from a catalogue\n"
    "  report MODEL TRAJ   actuator sizing report: HTML with plots, Markdown, JSON\n"
    "  optimize MODEL TRAJ --design YAML   NLopt search of link masses and lengths\n"
    "  traj SPEC           joint trajectory CSV from waypoints (quintic, trapezoidal, scurve, "
    "spline)\n"
    "  sweep MODEL TRAJ --vary PATH=START:STOP:STEP ...   what-if grid, one row per point\n"
    "  montecarlo MODEL TRAJ --vary PATH=normal(M,SD)|uniform(LO,HI) ...   pass share of draws\n"
    "  convert MODEL       write a model (URDF) as model YAML\n"
    "  modes MODEL (TRAJ | --at POSE)   natural frequencies about the poses\n"
    "  simulate MODEL TORQUES.csv   forward dynamics: the motion the torques produce\n"
    "  stop MODEL TRAJ     emergency stops from every sample: stopping time, distance, gear "
    "torque\n"
    "  worst MODEL [--speeds V...] [--accelerations A...]   worst holding torque and pose\n"
    "  reach MODEL         the largest distance of the tool point from the first joint's axis\n"
    "  bench               speed of each dynamics method\n"
    "\n"
    "\n"
    "'torquesize COMMAND --help' describes a command; 'torquesize --version' prints the version.\n"
    "exit codes: 0 success, 1 a limit is exceeded, 2 bad input or usage, 3 internal failure\n";

#if defined(__SANITIZE_ADDRESS__)
// Sanitizer builds (TS_SANITIZE): fontconfig, under PLplot's PNG driver, keeps its caches for the
// life of the process; LeakSanitizer would call them leaks. (Default visibility: the build hides
// symbols, and LSan looks this one up by name.)
const char* __lsan_default_suppressions(void);
__attribute__((visibility("default"), used)) const char* __lsan_default_suppressions(void) {
  return "leak:libfontconfig.so\n";
}
#endif

// What the command printed on standard output must have arrived (a full disk, a closed file):
// otherwise exit 2 with the reason. After an abandoned reader (see cli_run.h), _exit().
static int finish(int rc) {
  // (a command that failed has said why already)
  if ((fflush(stdout) != 0 || ferror(stdout)) && (rc == TS_EXIT_OK || rc == TS_EXIT_LIMIT)) {
    int e = errno ? errno : EIO;
    fprintf(stderr, "torquesize: error: cannot write standard output: %s\n", strerror(e));
    rc = TS_EXIT_INPUT;
  }
  if (ts_cli_reader_abandoned) {
    fflush(stderr);
    _exit(rc);
  }
  return rc;
}

// "--name=value" as the two arguments "--name" "value" (every command's options take both forms);
// the names are copied into names (freed by the caller), the values point into argv
static char** split_equals(int argc, char** argv, int* out_argc, char** names) {
  char** v = calloc((size_t)argc * 2 + 1, sizeof *v);
  if (!v) return NULL;
  int k = 0;
  for (int i = 0; i < argc; i++) {
    const char* a = argv[i];
    const char* eq = i >= 2 && a[0] == '-' && a[1] == '-' && a[2] ? strchr(a, '=') : NULL;
    int plain = eq != NULL;
    for (const char* c = a + 2; plain && c < eq; c++) {
      plain = (*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '-';
    }
    if (plain && eq > a + 2) {
      size_t n = (size_t)(eq - a);
      char* name = malloc(n + 1);
      if (!name) {
        free(v);
        return NULL;
      }
      memcpy(name, a, n);
      name[n] = 0;
      names[i] = name;
      v[k++] = name;
      v[k++] = (char*)(eq + 1);
    } else {
      v[k++] = argv[i];
    }
  }
  v[k] = NULL;
  *out_argc = k;
  return v;
}

int main(int argc, char** argv) {
  if (argc < 2) {
    ts_cli_error("missing COMMAND");
    fputs(usage, stderr);
    return TS_EXIT_INPUT;
  }
  ts_cli_install_signal_cleanup();
  const char* cmd = argv[1];
  if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
    fputs(usage, stdout);
    return TS_EXIT_OK;
  }
  if (strcmp(cmd, "--version") == 0) {
    printf("torquesize %s\n", ts_version());
    return TS_EXIT_OK;
  }
  static const struct {
    const char* name;
    int (*run)(int argc, char** argv);
  } cmds[] = {
      {"torque", ts_cmd_torque}, {"bench", ts_cmd_bench},           {"check", ts_cmd_check},
      {"select", ts_cmd_select}, {"report", ts_cmd_report},         {"optimize", ts_cmd_optimize},
      {"traj", ts_cmd_traj},     {"sweep", ts_cmd_sweep},           {"convert", ts_cmd_convert},
      {"modes", ts_cmd_modes},   {"simulate", ts_cmd_simulate},     {"stop", ts_cmd_stop},
      {"worst", ts_cmd_worst},   {"montecarlo", ts_cmd_montecarlo}, {"reach", ts_cmd_reach}};
  char** names = calloc((size_t)argc, sizeof *names);
  int ac = 0;
  char** av = names ? split_equals(argc, argv, &ac, names) : NULL;
  if (!av) {
    free(names);
    ts_cli_error("out of memory");
    return TS_EXIT_INTERNAL;
  }
  int rc = -1;
  for (size_t i = 0; i < sizeof cmds / sizeof cmds[0] && rc < 0; i++) {
    if (strcmp(cmd, cmds[i].name) == 0) rc = cmds[i].run(ac - 1, av + 1);
  }
  for (int i = 0; i < argc; i++) free(names[i]);
  free(names);
  free(av);
  if (rc < 0) {
    ts_cli_error("unknown command '%s'\n%s", cmd, usage);
    return TS_EXIT_INPUT;
  }
  return finish(rc);
}
