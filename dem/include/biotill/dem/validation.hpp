#pragma once
// The DEM engine's validation cases: each runs a small simulation (or drives
// the contact kernel) and compares what it measures with the analytic value
// and the tolerance of the DEM issue. `biotill validate dem` and the test
// suite (tests/dem/test_validation.cpp) run the same registry, so the
// numbers in docs/VALIDATION.md are what both see. SI units.
#include <functional>
#include <string>
#include <vector>

namespace biotill::dem {

/// One measured quantity against its expected value.
struct ValidationCheck {
  std::string case_name;  ///< the ValidationCase it belongs to
  std::string quantity;   ///< what was measured, e.g. "e = 0.5 rebound speed ratio"
  std::string unit;       ///< SI unit of measured/expected ("-" for ratios)
  double measured = 0;
  double expected = 0;
  double tolerance = 0;   ///< on error(): relative (fraction) or absolute (in unit)
  bool relative = true;   ///< false: tolerance and error() are absolute
  /// |measured - expected| / |expected| when relative (and expected != 0),
  /// otherwise |measured - expected|. NaN stays NaN.
  double error() const;
  /// error() <= tolerance (false for a non-finite measurement).
  bool passed() const;
};

struct ValidationCase {
  std::string name;         ///< identifier: [a-z0-9_], unique
  std::string description;  ///< one line: set-up and the theory compared with
  std::function<std::vector<ValidationCheck>()> run;
};

/// Every case, in a fixed order. Built once; each group of cases lives in
/// its own file in dem/src/validation/ and is listed in registry.cpp.
const std::vector<ValidationCase>& dem_validation_cases();

/// The case called 'name'; InputError listing the valid names if none is.
const ValidationCase& dem_validation_case(const std::string& name);

}  // namespace biotill::dem
