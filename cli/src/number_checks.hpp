#pragma once
// Option validators with plain messages ("--rpm: 0 is not > 0"), instead of
// CLI11's PositiveNumber, whose message prints the largest double in full.
#include <CLI/CLI.hpp>

#include <cmath>
#include <string>

namespace biotill::cli {

namespace detail {
inline CLI::Validator bound_check(bool strict, const char* text) {
  return CLI::Validator(
      [strict](std::string& s) -> std::string {
        double v = 0;
        std::size_t used = 0;
        try {
          v = std::stod(s, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != s.size() || !std::isfinite(v)) return "'" + s + "' is not a finite number";
        if (strict ? !(v > 0) : !(v >= 0)) return s + (strict ? " is not > 0" : " is not >= 0");
        return {};
      },
      text);
}
}  // namespace detail

/// A finite number > 0.
inline CLI::Validator positive() { return detail::bound_check(true, "> 0"); }
/// A finite number >= 0.
inline CLI::Validator non_negative() { return detail::bound_check(false, ">= 0"); }

}  // namespace biotill::cli
