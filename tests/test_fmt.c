// torquesize tests: the CLI's number formatter (src/cli/fmt_double.cc): the layout, and that every
// double is written in the fewest digits that read back to it.
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"

int ts_fmt_double(char* buf, double x);
int ts_fmt_digits8(char* p, unsigned x);

static void layout(void** state) {
  (void)state;
  static const struct {
    double x;
    const char* text;
  } cases[] = {
      {0.1, "0.1"},
      {-0.0, "0"},
      {0.0, "0"},
      {1.0, "1"},
      {-2.5, "-2.5"},
      {123.25, "123.25"},
      {1e-5, "0.00001"},
      {1.5e-5, "0.000015"},
      {9.99e-6, "9.99e-6"},
      {1e-7, "1e-7"},
      {1.5e-7, "1.5e-7"},
      {1e16, "10000000000000000"},
      {12345678901234567.0, "12345678901234568"},
      {1e17, "1e17"},
      {2e21, "2e21"},
      {-1.2345e-300, "-1.2345e-300"},
      {5e-324, "5e-324"},
      {1.7976931348623157e308, "1.7976931348623157e308"},
      {0.30000000000000004, "0.30000000000000004"},
      {9.81, "9.81"},
      {INFINITY, "inf"},
      {-INFINITY, "-inf"},
      {NAN, "nan"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    char b[32];
    int n = ts_fmt_double(b, cases[i].x);
    if (strcmp(b, cases[i].text) != 0 || n != (int)strlen(b))
      fail_msg("%.17g: got '%s' (%d), want '%s'", cases[i].x, b, n, cases[i].text);
  }
}

// the number of significant digits of a decimal text: its mantissa's digits without the leading
// and trailing zeros ("0.00120" and "12000" have 2)
static int digits(const char* s) {
  char d[40];
  int n = 0;
  for (; *s && *s != 'e' && n < 39; s++) {
    if (*s < '0' || *s > '9' || (n == 0 && *s == '0')) continue;
    d[n++] = *s;
  }
  while (n > 0 && d[n - 1] == '0') n--;
  return n;
}

// random bit patterns (every exponent, subnormals) and decimal-looking values: strtod reads the
// text back to the same double, and one digit fewer (%.*g) never does
static void round_trip_and_shortest(void** state) {
  (void)state;
  uint64_t s = 88172645463325252ULL;
  for (int i = 0; i < 300000; i++) {
    s ^= s << 13, s ^= s >> 7, s ^= s << 17;
    double x;
    if (i % 3 == 0) {
      x = (double)(int64_t)(s % 2000001 - 1000000) / 1000.0;
    } else {
      memcpy(&x, &s, sizeof x);
      if (!isfinite(x)) continue;
    }
    char b[32], c[40];
    ts_fmt_double(b, x);
    double back = strtod(b, NULL);
    if (memcmp(&back, &x, sizeof x) != 0 && !(x == 0 && back == 0))
      fail_msg("%.17g written as '%s' reads back as %.17g", x, b, back);
    int d = digits(b);
    if (d > 1) {
      snprintf(c, sizeof c, "%.*g", d - 1, x);
      if (strtod(c, NULL) == x) fail_msg("%.17g: '%s' but '%s' reads back too", x, b, c);
    }
  }
}

// the eight-digit conversion behind ts_fmt_double, for every x < 10^8
static void digits8_every_value(void** state) {
  (void)state;
  char want[9] = "00000000", got[9];
  for (unsigned x = 0; x < 100000000u; x++) {
    int zeros = ts_fmt_digits8(got, x);
    int z = 0;
    while (z < 8 && want[z] == '0') z++;
    if (memcmp(got, want, 8) != 0 || zeros != z)
      fail_msg("%u: got '%.8s' (%d leading zeros), want '%.8s' (%d)", x, got, zeros, want, z);
    for (int i = 7; i >= 0 && ++want[i] > '9'; i--) want[i] = '0';  // the next x in decimal
  }
}

// the layout of ts_fmt_double against one built from printf's digits: the fewest "%.*e" digits
// that read back, placed by the rules of fmt_double.cc, over 1 to 17 digits and every exponent
static void layout_against_printf(void** state) {
  (void)state;
  uint64_t s = 0x9E3779B97F4A7C15ULL;
  for (int i = 0; i < 200000; i++) {
    s ^= s << 13, s ^= s >> 7, s ^= s << 17;
    double x;
    memcpy(&x, &s, sizeof x);
    if (i % 2) x = ldexp((double)(s >> 11), (int)(s % 120) - 100) * (i % 4 == 1 ? 1 : -1);
    if (i % 5 == 0) x = (double)(int64_t)(s % 100000000000ULL) * pow(10.0, (int)(s >> 58) - 40);
    if (!isfinite(x) || x == 0) continue;
    char e[40], want[64], got[40];
    int p = 0;
    for (; p < 17; p++) {
      snprintf(e, sizeof e, "%.*e", p, x);
      if (strtod(e, NULL) == x) break;
    }
    // e is [-]d[.ddd]e(+|-)XX: its digits and exponent
    char dig[24];
    int L = 0, neg = e[0] == '-';
    const char* c = e + neg;
    for (; *c != 'e'; c++)
      if (*c != '.') dig[L++] = *c;
    int ex = atoi(c + 1);
    while (L > 1 && dig[L - 1] == '0') L--;
    char* w = want;
    if (neg) *w++ = '-';
    if (ex >= -5 && ex < 17) {
      int point = ex + 1;
      if (point <= 0) {
        w += sprintf(w, "0.");
        for (int k = 0; k < -point; k++) *w++ = '0';
        for (int k = 0; k < L; k++) *w++ = dig[k];
      } else {
        for (int k = 0; k < (L > point ? L : point); k++) {
          if (k == point) *w++ = '.';
          *w++ = k < L ? dig[k] : '0';
        }
      }
      *w = '\0';
    } else {
      *w++ = dig[0];
      if (L > 1) *w++ = '.', memcpy(w, dig + 1, (size_t)(L - 1)), w += L - 1;
      sprintf(w, "e%d", ex);
    }
    int n = ts_fmt_double(got, x);
    if (strcmp(got, want) != 0 || n != (int)strlen(got))
      fail_msg("%.17g: got '%s', printf's digits give '%s'", x, got, want);
  }
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(layout),
    cmocka_unit_test(round_trip_and_shortest),
    cmocka_unit_test(digits8_every_value),
    cmocka_unit_test(layout_against_printf),
};

TS_TEST_MAIN(tests)
