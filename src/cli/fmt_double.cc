// torquesize CLI: the shortest text of a double that reads back to it, by the Dragonbox algorithm
// of the {fmt} library (Debian libfmt-dev), laid out here. The only C++ in torquesize: a C entry
// point, nothing else.
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstring>

extern "C" int ts_fmt_double(char* buf, double x);
extern "C" int ts_fmt_digits8(char* p, unsigned x);

// the 8 decimal digits of x < 10^8 as bytes 0..9, the last digit in the lowest byte: each step
// splits every lane of the word into its quotient (upper half) and remainder (lower half), by
// 10^4, 10^2 and 10 (multiply-shift quotients, exact in these ranges; every x checked in
// tests/test_fmt.c)
static inline std::uint64_t digits8(std::uint32_t x) {
  std::uint64_t a = x + ((1ull << 32) - 10000) * ((x * 109951163ull) >> 40);
  std::uint64_t b = a + ((1ull << 16) - 100) * (((a * 10486) >> 20) & ((0x7Full << 32) | 0x7F));
  std::uint64_t c = b + ((1ull << 8) - 10) * (((b * 103) >> 10) & ((0xFull << 48) | (0xFull << 32) |
                                                                   (0xFull << 16) | 0xF));
  return c;
}

// the 8 digits of x < 10^8 as ASCII at p, first digit first; the number of leading zeros
static inline int ascii8(char* p, std::uint32_t x) {
  std::uint64_t d = __builtin_bswap64(digits8(x));  // first digit in the lowest byte
  std::uint64_t t = d | 0x3030303030303030ull;
  std::memcpy(p, &t, 8);
  return d ? __builtin_ctzll(d) / 8 : 8;
}

// for tests: ascii8
int ts_fmt_digits8(char* p, unsigned x) { return ascii8(p, x); }

// Decimal notation when the decimal exponent e of the leading digit is in [-5, 17) ("0.00001",
// "123.25", "12345678901234567000" is not: 1.2345678901234567e19), exponent notation outside
// ("1.5e-7", "2e21"); "-0" prints as "0", then "inf", "-inf", "nan". The text is laid out in a
// local buffer by copies of fixed size (no calls), then copied out as 32 bytes.
int ts_fmt_double(char* buf, double x) {
  if (std::isnan(x)) return (int)(std::strcpy(buf, "nan"), 3);
  char out[64];
  char* p = out;
  if (std::signbit(x) && x != 0) *p++ = '-', x = -x;
  if (std::isinf(x)) return (int)(std::memcpy(p, "inf", 4), std::memcpy(buf, out, 5), p + 3 - out);
  if (x == 0) return (int)(std::strcpy(buf, "0"), 1);
  auto d = fmt::detail::dragonbox::to_decimal(x);  // x = significand * 10^exponent, shortest
  // the significand's digits (at most 17): one, then two groups of eight; s is the first that
  // is not a leading zero, and 17 bytes from s are readable
  char dig[48] = {0};
  std::uint64_t v = d.significand;
  std::uint32_t hi = (std::uint32_t)(v / 100000000u), lo = (std::uint32_t)(v % 100000000u);
  dig[0] = (char)('0' + hi / 100000000u);
  int z1 = ascii8(dig + 1, hi % 100000000u), z2 = ascii8(dig + 9, lo);
  int z = dig[0] != '0' ? 0 : z1 < 8 ? 1 + z1 : 9 + z2;
  const char* s = dig + z;
  int L = 17 - z;
  int point = L + d.exponent;  // digits before the decimal point
  int e = point - 1;
  static const char zeros[17] = {'0', '0', '0', '0', '0', '0', '0', '0', '0',
                                 '0', '0', '0', '0', '0', '0', '0', '0'};
  if (e >= -5 && e < 17) {
    if (point <= 0) {  // 0.[0000]digits
      std::memcpy(p, "0.0000", 6);
      p += 2 - point;
      std::memcpy(p, s, 17);
      p += L;
    } else if (point >= L) {  // digits[000]
      std::memcpy(p, s, 17);
      std::memcpy(p + L, zeros, 17);
      p += point;
    } else {  // dig.its
      std::memcpy(p, s, 17);
      p[point] = '.';
      std::memcpy(p + point + 1, s + point, 17);
      p += L + 1;
    }
  } else {  // d[.igits]e[-]x
    p[0] = s[0], p[1] = '.';
    std::memcpy(p + 2, s + 1, 16);
    p += L > 1 ? L + 1 : 1;
    *p++ = 'e';
    if (e < 0) *p++ = '-', e = -e;
    if (e >= 100) *p++ = (char)('0' + e / 100);
    if (e >= 10) *p++ = (char)('0' + e / 10 % 10);
    *p++ = (char)('0' + e % 10);
  }
  *p = '\0';
  std::memcpy(buf, out, 32);
  return (int)(p - out);
}
