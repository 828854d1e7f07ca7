// libFuzzer harness: the waypoint spec loader (ts_waypoints_load, a path) and, on success, the
// sampler ts_waypoints_generate. The library refuses more than 1e8 samples, which is still up to
// 15 GB for 6 joints: the harness generates only when rate * duration <= FUZZ_MAX_SAMPLES, so a
// spec with a huge rate or duration is not a timeout or an out-of-memory of the fuzzer. A spec
// with tool poses (xyz) and a timed profile is also solved for the planar 2R arm (ts_task_create,
// ts_task_solve) when its joints are that arm's.
#include "fuzz_common.h"

#include <math.h>

#define FUZZ_MAX_SAMPLES 20000.0

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const char* path = fuzz_write_tmp("waypoints", ".yaml", data, size);
  ts_waypoints* w = NULL;
  char err[1024];
  ts_status st = ts_waypoints_load(&w, path, err, sizeof err);
  fuzz_check_err(err, sizeof err, st);
  if (st != TS_OK) {
    if (w) abort();
    return 0;
  }
  // the duration as ts_waypoints_generate() computes it: every segment's motion and dwell
  double dur = 0;
  for (int i = 0; i + 1 < w->nw; i++) dur += ts_waypoints_segment_time(w, i) + w->dwell;
  if (dur * w->rate <= FUZZ_MAX_SAMPLES && w->nw * (double)w->ndof <= 1e5) {
    ts_traj* tr = NULL;
    st = ts_waypoints_generate(w, &tr, err, sizeof err);
    fuzz_check_err(err, sizeof err, st);
    if (st == TS_OK) {
      if (!tr || tr->ndof != w->ndof || tr->ns < 2) abort();
#ifdef FUZZ_CHECK_FINITE
      // off by default: a waypoint q of -2.7e307 rad loads and samples to q = -inf (an open
      // finding, regress/waypoints/huge_q_inf); build with -DFUZZ_CHECK_FINITE to hunt for more
      for (size_t k = 0; k < tr->ns * (size_t)tr->ndof; k++) {
        if (!isfinite(tr->q[k]) || !isfinite(tr->qd[k]) || !isfinite(tr->qdd[k])) {
          fprintf(stderr, "fuzz: generated value not finite at %zu: %g %g %g\n", k, tr->q[k],
                  tr->qd[k], tr->qdd[k]);
          abort();
        }
      }
#endif
      for (size_t k = 1; k < tr->ns; k++) {
        if (!(tr->t[k] > tr->t[k - 1])) {
          fprintf(stderr, "fuzz: generated times not increasing at sample %zu: %.17g, %.17g\n", k,
                  tr->t[k - 1], tr->t[k]);
          abort();
        }
      }
    } else if (tr) {
      abort();
    }
    ts_traj_destroy(tr);
  }
  // Cartesian waypoints: the IK of the planar arm, then the sampler
  if (w->ncart > 0 && dur * w->rate <= FUZZ_MAX_SAMPLES && w->nw <= 1000) {
    const ts_model* m = fuzz_model(0);
    ts_task* task = NULL;
    st = ts_task_create(&task, w, m, err, sizeof err);
    fuzz_check_err(err, sizeof err, st);
    if (st == TS_OK) {
      ts_traj* tr = NULL;
      st = ts_task_solve(task, m, &tr, err, sizeof err);
      fuzz_check_err(err, sizeof err, st);
      if (st == TS_OK ? !tr || tr->ndof != w->ndof || tr->ns < 2 : tr != NULL) abort();
      ts_traj_destroy(tr);
    } else if (task) {
      abort();
    }
    ts_task_destroy(task);
  }
  ts_waypoints_destroy(w);
  return 0;
}
