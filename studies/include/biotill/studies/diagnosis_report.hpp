#pragma once
// Output of `biotill diagnose` (docs/diagnose.md "Outputs"), written into a
// staging folder and moved into `dir` only when every file is complete:
// report.md, errors.csv, residual_tests.csv, candidates.csv, summary.json,
// extended.yaml (when a cause is named) and PNG plots.
#include <filesystem>
#include <vector>

#include "biotill/studies/diagnosis.hpp"

namespace biotill::studies {

/// Returns the written files (relative to dir).
std::vector<std::filesystem::path> write_diagnosis(const std::filesystem::path& dir, const DiagnosisResult& r);

/// The two-line console summary (also the first lines of report.md).
std::string diagnosis_headline(const DiagnosisResult& r);

}  // namespace biotill::studies
