// torquesize: decimal text to double, correctly rounded, by the fast_float library (Debian
// libfast-float-dev; Eisel-Lemire, with an exact fallback). The library's one C++ file: header-only
// templates behind a C entry point, built without exceptions or RTTI, so it needs no C++ runtime.
#define FASTFLOAT_ALLOWS_LEADING_PLUS 1  // "+1.5", as strtod reads it
#include <fast_float/fast_float.h>

#include "text_util.h"

extern "C" const char* ts_parse_double(const char* s, const char* end, double* v) {
  if (s >= end) return nullptr;
  double x = 0.0;
  fast_float::from_chars_result r = fast_float::from_chars(s, end, x);
  if (r.ec != std::errc() || r.ptr == s) return nullptr;
  *v = x;
  return r.ptr;
}
