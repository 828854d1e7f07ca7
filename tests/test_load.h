// torquesize tests (private): models loaded from YAML text or from a file of the source tree,
// failing the test with the loader's message. Each test file includes it once, after
// test_main.h; unused helpers are marked so.
#ifndef TS_TEST_LOAD_H
#define TS_TEST_LOAD_H

#include <stdio.h>
#include <string.h>

#include "torquesize/torquesize.h"

#ifndef TS_SOURCE_DIR
#define TS_SOURCE_DIR "."
#endif

#if defined(__GNUC__)
#define TS_TEST_LOAD_UNUSED __attribute__((unused))
#else
#define TS_TEST_LOAD_UNUSED
#endif

// a model from YAML text (named test.yaml in messages)
TS_TEST_LOAD_UNUSED static ts_model* load_text(const char* yaml) {
  ts_model* m = NULL;
  char err[512];
  ts_status st = ts_model_load_string(&m, yaml, strlen(yaml), "test.yaml", err, sizeof err);
  if (st != TS_OK) fail_msg("%s", err);
  return m;
}

// a model from a file, its path relative to the source tree
TS_TEST_LOAD_UNUSED static ts_model* load_file(const char* rel) {
  char path[512], err[512];
  snprintf(path, sizeof path, "%s/%s", TS_SOURCE_DIR, rel);
  ts_model* m = NULL;
  if (ts_model_load(&m, path, err, sizeof err) != TS_OK) fail_msg("%s", err);
  return m;
}

#endif
