#pragma once
// Checks of command-line values that CLI11 does not make: its Range
// (CLI11 2.1.2) compares with < and >, so NaN passes it, and a NaN
// duration, period or angle would run on unnoticed.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

namespace scarab::app {

/// A finite number in [lo, hi]; anything else (NaN, inf, out of range,
/// not a number) is refused in CLI11's one line, e.g.
/// "--hold: Value nan is not a finite number in [0.2, 10]".
inline CLI::Validator finite_range(double lo, double hi) {
  const std::string range = "[" + CLI::detail::to_string(lo) + ", " + CLI::detail::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        const bool number = end != text.c_str() && *end == '\0';
        if (number && std::isfinite(value) && value >= lo && value <= hi) return "";
        return "Value " + text + " is not a finite number in " + range;
      },
      "FLOAT in " + range);
}

}  // namespace scarab::app
