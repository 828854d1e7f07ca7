// torquesize (private): text helpers: the number reader of the trajectory parser, and the output
// helpers shared by the writers (JSON, JUnit, YAML).
#ifndef TS_TEXT_UTIL_H
#define TS_TEXT_UTIL_H

#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

// The decimal number at s (before end): [+-]digits[.digits][(e|E)[+-]digits], or inf, infinity
// or nan in any case; no blanks. Sets *v to the correctly rounded double (an overflow gives
// inf, an underflow 0 or a subnormal) and returns the first byte after the number, or NULL when
// s does not start with one. (number_parse.cc, by fast_float)
const char* ts_parse_double(const char* s, const char* end, double* v);

// The shortest of %.15g, %.16g, %.17g that reads back to x, into buf (>= 32 bytes); returns buf.
const char* ts_fmt_shortest(char buf[32], double x);

// s as a JSON string literal, quotes included
void ts_json_string(FILE* f, const char* s);

// s with XML's five special characters escaped
void ts_xml_text(FILE* f, const char* s);

#ifdef __cplusplus
}
#endif

#endif  // TS_TEXT_UTIL_H
