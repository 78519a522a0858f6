#pragma once
// Every number the program writes as text, in one place, built on fmt. fmt's `g`, `e` and `f`
// give the digits of printf's %g, %e and %f (both round the exact binary value correctly),
// so files written before and after moving here are the same byte for byte. One catch of
// fmt 9: a width right-aligns numbers but left-aligns inf and nan, so a padded column of
// numbers says `>` (e.g. "{:>12.4g}").
#include <charconv>
#include <string>

#include <fmt/format.h>

namespace biofsi::core {

// printf's %.<digits>g: at most `digits` significant digits, trailing zeros dropped.
inline std::string significant(double x, int digits) { return fmt::format("{:.{}g}", x, digits); }

// A number of a CSV table (io/csv_writer.hpp): 10 significant digits, as the tables have always held.
inline std::string csv_number(double x) { return significant(x, 10); }

// 17 significant digits: reads back to the same double (VTK data, checkpoints).
inline std::string exact_number(double x) { return significant(x, 17); }

// The shortest text that reads back to the same double ("0.5", "1e-06", "inf"): a scene's
// values as written back into a run. fmt's shortest form differs (it writes 1e6 as 1000000),
// so this is std::to_chars'.
inline std::string shortest_number(double x) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

// Three significant digits and a bare exponent ("0.0123", "1.23e7", "4.5e-5"): an estimate or
// a bound in a message, where the reader wants the size, not the digits.
inline std::string short_number(double x) {
  std::string s = significant(x, 3);
  const auto e = s.find('e');
  if (e == std::string::npos) return s;
  std::string exponent = s.substr(e + 1);
  const bool negative = exponent[0] == '-';
  exponent.erase(0, exponent.find_first_not_of("+-0"));
  return s.substr(0, e + 1) + (negative ? "-" : "") + (exponent.empty() ? "0" : exponent);
}

}  // namespace biofsi::core
