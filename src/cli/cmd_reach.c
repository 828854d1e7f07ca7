// torquesize reach MODEL
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "cli_run.h"
#include "cli_util.h"

// x, with what prints as zero at `tol` printed as 0 (no "-0.0000")
static double clean(double x, double tol) { return fabs(x) < tol ? 0.0 : x; }

static const char* usage =
    "usage: torquesize reach MODEL [--actuators YAML] [--tip LINK] [--effort-as peak|continuous]\n"
    "\n"
    "The arm's reach: the largest distance from the first joint's axis to the tool point over the\n"
    "joint ranges (a revolute joint without a range: [-180, 180] deg; a prismatic joint after the\n"
    "first needs one), the pose where it occurs and how it was found: constant, closed-form (one\n"
    "angle: a degree-2 trigonometric polynomial), grid (one or two joints: a dense grid, then a\n"
    "local polish) or global (NLopt DIRECT-L and a Halton sample, then LN_BOBYQA); deterministic.\n"
    "The upper bound is the sum of the link lengths between the joint axes; a reach that attains\n"
    "it is proven to be the maximum. Exit 0, 2 for bad input.\n"
    "\n" TS_CLI_MODEL_USAGE;

int ts_cmd_reach(int argc, char** argv) {
  const char* pos[1] = {NULL};
  ts_cli_common o = ts_cli_common_defaults();
  const ts_cli_spec spec = {usage, TS_CLI_MODEL_OPTS, NULL, NULL, pos, 1, "reach needs MODEL"};
  int rc;
  if (ts_cli_parse(argc, argv, &spec, &o, &rc)) return rc;
  ts_model* m = NULL;
  rc = ts_cli_load_model(&m, pos[0], &o);
  if (rc != TS_EXIT_OK) return rc;
  ts_reach_ws* w = NULL;
  ts_reach_result r;
  char err[512];
  ts_status st = ts_reach_ws_create(&w, m, NULL);
  if (st == TS_OK) st = ts_reach(m, w, &r, err, sizeof err);
  if (st != TS_OK) {
    ts_cli_error("%s: %s", pos[0], st == TS_ERR_INPUT ? err : ts_status_str(st));
    rc = ts_cli_exit_code(st);
  } else {
    printf("reach %.9g m: the tool point's largest distance from the axis of joint '%s'\n", r.reach,
           m->joints[0].name);
    printf("method %s (%d joint%s searched, %d evaluations)\n", ts_reach_method_name(r.method),
           r.vars, r.vars == 1 ? "" : "s", r.evaluations);
    if (isnan(r.bound)) {
      printf("upper bound: none (a prismatic joint after the first)\n");
    } else {
      printf("upper bound %.9g m (sum of the link lengths between the axes)%s\n", r.bound,
             r.proven ? ": attained, the reach is the maximum" : "");
    }
    printf("tool point [%.6f, %.6f, %.6f] m (base frame)\n", clean(r.p[0], 5e-7),
           clean(r.p[1], 5e-7), clean(r.p[2], 5e-7));
    int wid = ts_cli_name_width(m);
    for (int i = 0; i < m->n; i++) {
      const ts_joint* j = &m->joints[i];
      if (j->type == TS_JOINT_REVOLUTE) {
        printf("  %-*s %10.4f deg\n", wid, j->name,
               clean(r.q[i] * 180.0 / 3.14159265358979323846, 5e-5));
      } else {
        printf("  %-*s %10.6f m\n", wid, j->name, clean(r.q[i], 5e-7));
      }
    }
  }
  ts_reach_ws_destroy(w);
  ts_model_destroy(m);
  return rc;
}
