// The validation registry. To add a group of cases (e.g. clumps): write
// dem/src/validation/<group>.cpp with a function returning its cases,
// declare it in setup.hpp and append it below (an explicit list, because a
// static library drops self-registering objects nobody references).
#include <cmath>
#include <string>

#include "biotill/common/error.hpp"
#include "setup.hpp"

namespace biotill::dem {

double ValidationCheck::error() const {
  const double d = std::abs(measured - expected);
  return relative && expected != 0.0 ? d / std::abs(expected) : d;
}

bool ValidationCheck::passed() const {
  const double e = error();
  return std::isfinite(measured) && std::isfinite(e) && e <= tolerance;
}

const std::vector<ValidationCase>& dem_validation_cases() {
  static const std::vector<ValidationCase> cases = [] {
    std::vector<ValidationCase> all;
    for (auto group : {validation::impact_cases, validation::mesh_cases, validation::contact_law_cases,
                       validation::incline_cases, validation::energy_cases, validation::clump_cases})
      for (ValidationCase& c : group()) {
        // Every check names its case, whoever runs it.
        auto run = std::move(c.run);
        c.run = [run, name = c.name] {
          std::vector<ValidationCheck> checks = run();
          for (ValidationCheck& k : checks) k.case_name = name;
          return checks;
        };
        all.push_back(std::move(c));
      }
    return all;
  }();
  return cases;
}

const ValidationCase& dem_validation_case(const std::string& name) {
  std::string valid;
  for (const ValidationCase& c : dem_validation_cases()) {
    if (c.name == name) return c;
    valid += (valid.empty() ? "" : ", ") + c.name;
  }
  throw InputError("unknown DEM validation case '" + name + "' (valid: " + valid + ")");
}

}  // namespace biotill::dem
