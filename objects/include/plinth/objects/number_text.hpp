#pragma once
// The one number formatter: every message, generated name, CSV cell and report figure that
// prints a double goes through number_text(). By default it prints the shortest text that
// reads back to the same double (std::to_chars: exact round trip, locale-free, and several
// times faster than printf("%.17g")). Where a caller's bytes were fixed by printf or an
// ostream before, it names that form explicitly: Significant{n} is printf's "%.{n}g" (what an
// ostream prints at precision(n), 6 when nobody set one), Decimals{n} is printf's "%.{n}f".

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <system_error>

namespace plinth {

// printf's "%.{digits}g": at most `digits` significant digits, trailing zeros dropped,
// exponent form below 1e-4 or from 10^digits on (e.g. 3 digits: 0.123, 1.23e+03).
struct Significant {
  int digits = 6;
};

// printf's "%.{places}f": exactly `places` decimals, never an exponent.
struct Decimals {
  int places = 0;
};

// How a NaN is spelled: "nan" or "-nan" by its sign bit as to_chars and printf print it, or
// "nan" always (a message quoting a user's value: the sign of a NaN carries nothing).
enum class NanSign { Shown, Hidden };

// Appends the shortest round-trip text of x: "0.1", "1e+300", "-0", "inf", "-inf", "nan"
// ("-nan" for a NaN with its sign bit set unless nan is Hidden). Inline: CSV rows call it per cell.
inline void append_number_text(std::string& out, double x, NanSign nan = NanSign::Shown) {
  if (nan == NanSign::Hidden && std::isnan(x)) {
    out += "nan";
    return;
  }
  char buf[32];  // the longest shortest double, -2.2250738585072014e-308, is 24 characters
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, end);
}

inline std::string number_text(double x, NanSign nan = NanSign::Shown) {
  std::string out;
  append_number_text(out, x, nan);
  return out;
}

namespace detail {
// std::to_chars with a precision is printf's conversion in the "C" locale (C++17 [charconv]);
// printf itself only for the texts that do not fit 64 characters ("%.{n}f" of 1e300).
inline std::string precise_text(double x, std::chars_format form, int precision, const char* printf_format) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x, form, precision);
  if (ec == std::errc()) return std::string(buf, end);
  const int n = std::snprintf(nullptr, 0, printf_format, precision, x);
  std::string out(static_cast<std::size_t>(n), '\0');
  std::snprintf(out.data(), out.size() + 1, printf_format, precision, x);
  return out;
}
}  // namespace detail

inline std::string number_text(double x, Significant s) {
  return detail::precise_text(x, std::chars_format::general, s.digits, "%.*g");
}

inline std::string number_text(double x, Decimals d) {
  return detail::precise_text(x, std::chars_format::fixed, d.places, "%.*f");
}

}  // namespace plinth
