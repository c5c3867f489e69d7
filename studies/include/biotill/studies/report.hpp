#pragma once
// Output of a calibration (docs/studies.md "Outputs"), written atomically into
// one folder: report.md (every stage as seed 000's Tables 3-8), the stage
// CSVs, PNG plots (Pareto chart of effects, ascent path, response-surface
// contour), calibrated.yaml (the parameter set) and summary.json.
#include <filesystem>
#include <string>

#include "biotill/studies/calibration.hpp"

namespace biotill::studies {

void write_calibration(const std::filesystem::path& dir, const CalibrationResult& r, const VirtualTest& test);

/// The text of calibrated.yaml (a params-style map name: value with units).
std::string calibrated_yaml(const CalibrationResult& r, const VirtualTest& test);

}  // namespace biotill::studies
