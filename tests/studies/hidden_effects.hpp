#pragma once
// Shared set-up of the hidden-effect diagnosis tests: a tiny yrd-loam bed,
// twelve conditions (depth 50-125 mm x rpm 160-320, 1 or 2 blades), "measured"
// data simulated with one mechanism the base deck lacks plus Gaussian
// measurement noise. Simulations are cached under the build folder, so the
// tests (run one at a time through a ctest resource lock) share them.
#include <filesystem>
#include <string>
#include <vector>

#include "biotill/studies/diagnosis.hpp"

namespace biotill::studies::testing {

std::filesystem::path cache_root();
/// The base deck (written to the cache folder and read back).
DiagnosisDeck tiny_deck();
std::vector<Condition> tiny_conditions();
/// Simulated responses of the conditions with `ext` (cached, 2 workers).
std::vector<ResponseMap> simulate(const std::vector<Condition>& conditions, const ModelExtensions& ext);
/// Measured file of torque_Nm = truth x (1 + noise_sd N(0,1)) (seeded),
/// written and read back through read_measured.
MeasuredData noisy_data(const std::vector<Condition>& conditions, const std::vector<ResponseMap>& truth,
                        double noise_sd, std::uint64_t seed, const std::string& name);
/// diagnose() on the tiny deck with 2 workers and the shared cache.
DiagnosisResult run_diagnosis(const MeasuredData& data, bool confirm = false);
/// Key of the named cause ("" for none).
std::string named(const DiagnosisResult& r);
/// One line per candidate for failure messages.
std::string describe(const DiagnosisResult& r);

}  // namespace biotill::studies::testing
