#pragma once
// The parameters of a calibration study (YAML, docs/studies.md "Params file"):
//
//   parameters:
//     - {name: soil_soil_friction, low: 0.4, high: 0.7, unit: "-", symbol: X1}
//     - ...
//   fixed: {soil_soil_restitution: 0.22}    # optional, held for every job
//   pb_runs: 12                             # optional: 12, 20 or 24 (default: smallest with >= 3 dummies)
//
// Names are checked against the virtual test (with a suggestion for a
// misspelling); every error is an InputError "file:line: key 'path': what".
#include <filesystem>
#include <string>
#include <vector>

#include "biotill/studies/virtual_test.hpp"

namespace biotill::studies {

struct StudyParameter {
  std::string name, unit, symbol;  ///< symbol default X1, X2, ... in file order
  double low = 0, high = 0;        ///< screening levels, actual units, low < high
  double centre() const { return 0.5 * (low + high); }
  double half_range() const { return 0.5 * (high - low); }
};

struct StudyParams {
  std::string source;  ///< file name, for reports
  std::vector<StudyParameter> parameters;
  ParamMap fixed;      ///< parameters held at a value (not screened)
  int pb_runs = 0;     ///< 0 = automatic
};

/// Reads and checks a params file against `test`.
StudyParams read_params_file(const std::filesystem::path& path, const VirtualTest& test);
/// The same from YAML text (`source` names it in messages).
StudyParams parse_params_yaml(const std::string& text, const std::string& source, const VirtualTest& test);

struct Target {
  std::string response;
  double value = 0;
};

/// "NAME=VALUE" (e.g. draft_N=712) against the test's responses; InputError
/// naming the option for a malformed spec, an unknown response (with a
/// suggestion) or a non-finite value.
Target parse_target(const std::string& spec, const VirtualTest& test);

}  // namespace biotill::studies
