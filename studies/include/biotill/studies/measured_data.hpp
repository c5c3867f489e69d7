#pragma once
// Measured tillage data for `biotill diagnose` (format: docs/diagnose.md).
// One row per test condition: factor columns named as the deck's parameters
// (blade, rpm, speed_m_s, depth_mm, blades; soil; other factors with a unit
// suffix, used in the residual analysis only), response columns with their
// unit (torque_Nm, power_kW, draft_N, ...) and optional <response>_sd
// replicate spreads. Lines starting with '#' are comments.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "biotill/studies/condition_simulator.hpp"

namespace biotill::studies {

struct MeasuredRow {
  int line = 0;                             ///< 1-based line in the file
  Condition condition;                      ///< simulated factors (deck defaults where a cell is empty)
  std::map<std::string, double> extra;      ///< other numeric factors (name with unit suffix)
  std::map<std::string, double> value;      ///< response -> measured value (absent: cell empty)
  std::map<std::string, double> sd;         ///< response -> replicate sd (absent: not given)
};

struct MeasuredData {
  std::filesystem::path source;
  std::vector<std::string> factor_columns;  ///< simulated factor columns present (blade, rpm, ...)
  std::vector<std::string> extra_columns;   ///< other numeric factor columns
  std::vector<std::string> responses;       ///< response columns present, file order
  std::vector<std::string> comments;        ///< '#' lines (provenance), without the '#'
  std::vector<MeasuredRow> rows;
  std::vector<std::string> warnings;        ///< empty factor cells filled from the deck, ...
};

/// The simulated factor columns a measured file may use.
const std::vector<std::string>& measured_factor_columns();

/// Reads and checks a measured file against the deck (defaults for empty
/// factor cells, the deck's soil). InputError naming file, line and column
/// for: no column matching a deck parameter, a response or factor without a
/// unit, unknown columns, non-numeric cells, fewer than two usable rows,
/// duplicate conditions with different values.
MeasuredData read_measured(const std::filesystem::path& path, const DiagnosisDeck& deck);

}  // namespace biotill::studies
