#pragma once
// Number checks for command-line flags that say what they want in words
// ("--lr: must be a positive number, got '-1'"): CLI11's PositiveNumber and
// NonNegativeNumber print the range up to DBL_MAX in 300 digits. Header-only
// (CLI11); lagat_cli_checks.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <string>

namespace lagat {

namespace detail {

inline CLI::Validator number_check(bool allow_zero, const std::string& what,
                                   const std::string& label) {
  return CLI::Validator(
      [allow_zero, what](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !(allow_zero ? v >= 0 : v > 0))
          return std::string("must be ") + (allow_zero ? "zero or a positive " : "a positive ") +
                 what + ", got '" + text + "'";
        return "";
      },
      label);
}

}  // namespace detail

// > 0 (`what` names the unit: "number", "number of seconds", "count").
inline CLI::Validator positive(const std::string& what = "number") {
  return detail::number_check(false, what, ">0");
}
// >= 0.
inline CLI::Validator nonnegative(const std::string& what = "number") {
  return detail::number_check(true, what, ">=0");
}
// A time limit: a positive number of seconds.
inline CLI::Validator positive_seconds() {
  return detail::number_check(false, "number of seconds", "SECONDS>0");
}

}  // namespace lagat
