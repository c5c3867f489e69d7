#pragma once
// The library of candidate causes of a simulation-measurement discrepancy
// (docs/diagnose.md "Candidate causes"). Each is a physical extension of the
// simulation (model_extensions.hpp) with one or two parameters, simulated at
// a few levels per test condition; between levels a prediction is
// interpolated linearly (continuous parameters) or taken as it is (discrete
// ones), so that fitting on training folds needs no new runs.
#include <functional>
#include <string>
#include <vector>

#include "biotill/studies/condition_simulator.hpp"
#include "biotill/studies/measured_data.hpp"
#include "biotill/studies/model_extensions.hpp"

namespace biotill::studies {

struct CandidateParameter {
  std::string key, unit;           ///< deck key of the extension (e.g. extra-adhesion)
  bool discrete = false;           ///< choose one of `levels` (no interpolation)
  double null_value = 0;           ///< continuous: the value that switches the mechanism off
  std::vector<double> levels;      ///< simulated values (continuous: besides null, ascending)
};

struct CandidateCause {
  std::string key;                 ///< idle-torque, roller, stones, adhesion, plough-pan, strain-rate
  std::string title;
  std::string signature;           ///< the residual pattern it explains
  bool analytic = false;           ///< predicted from the base runs (no simulation)
  std::vector<CandidateParameter> params;  ///< at most one continuous parameter
  /// Writes parameter values (in `params` order) into an extension.
  std::function<void(ModelExtensions&, const std::vector<double>&)> apply;
  /// False where the mechanism cannot act on a condition (the blade stays
  /// clear of a plough pan): the base run stands for it.
  std::function<bool(const Condition&, const std::vector<double>&)> affects;
  std::string not_applicable;      ///< why the data or deck cannot test it ("" = applicable)
};

/// Simulated levels of the candidates (the upper end of the fitted range).
struct CandidateLevels {
  double stone_fraction = 0.3;     ///< volume share
  double extra_adhesion = 20000;   ///< J/m^3
  double pan_stiffness = 4;         ///< x seed 001 Table 2 bonds
  double rate_beta = 2;            ///< -
};

/// The candidates for a data set and deck, with the reasons where one is
/// not applicable (a response it cannot change, one depth only, ...).
std::vector<CandidateCause> candidate_library(const MeasuredData& data, const DiagnosisDeck& deck,
                                              const CandidateLevels& levels, double soil_radius_mm);

/// Keys of the library, in report order.
const std::vector<std::string>& candidate_keys();

/// Adds an idle torque T0 (N m) to the torque-like responses of a result at
/// a shaft speed (rpm): torque, per-blade torque (T0 / blades), peak, power.
ResponseMap with_idle_torque(ResponseMap r, double T0, double rpm, int blades);

}  // namespace biotill::studies
