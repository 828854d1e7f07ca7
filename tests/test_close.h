// torquesize tests (private): got == want within a relative tolerance, absolute below 1
// (|got - want| <= rel max(1, |want|)). Each test file includes it once, after test_main.h.
#ifndef TS_TEST_CLOSE_H
#define TS_TEST_CLOSE_H

#include <math.h>

static void assert_close(double got, double want, double rel) {
  double tol = rel * fmax(1.0, fabs(want));
  if (!(fabs(got - want) <= tol)) fail_msg("got %.17g want %.17g (tol %g)", got, want, tol);
}

#endif
