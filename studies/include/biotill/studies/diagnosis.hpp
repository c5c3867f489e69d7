#pragma once
// Model-discrepancy diagnosis (docs/diagnose.md): simulate every measured
// condition with the base deck, analyse the residuals, then for each
// candidate cause fit its parameters on training folds and predict the
// held-out rows; name the cause whose held-out gain is significant (one-sided
// sign-flip test on the per-row squared errors, Holm over the candidates),
// at least `min_gain` and largest, or report that none is. The named cause
// is fitted on all rows and confirmed by fresh runs of the extended deck.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "biotill/studies/candidate_causes.hpp"
#include "biotill/studies/condition_simulator.hpp"
#include "biotill/studies/jobs.hpp"
#include "biotill/studies/measured_data.hpp"
#include "biotill/studies/residual_analysis.hpp"

namespace biotill::studies {

struct DiagnosisOptions {
  int workers = 1;                       ///< parallel simulation jobs
  std::filesystem::path cache_dir;       ///< job results (empty: none)
  std::filesystem::path bed_cache;       ///< prepared beds (empty: memory only)
  std::function<void(const tillage::BedProgress&)> bed_progress;  ///< bed preparation progress (any thread)
  bool reuse_other_builds = false;       ///< take beds and results another build cached
  double alpha = 0.05;                   ///< significance level (Holm-adjusted)
  double min_gain = 0.10;                ///< held-out relative RMSE must fall by at least this share
  int folds = 0;                         ///< 0: leave-one-out up to 12 rows, 10-fold above
  std::uint64_t seed = 1;                ///< fold assignment and Monte Carlo sign flips
  CandidateLevels levels;
  std::vector<std::string> only;         ///< candidate keys to test (empty: all)
  bool confirm = true;                   ///< re-run the extended deck at the fitted parameters
  std::function<void(const Progress&)> progress;
  std::function<void(const std::string&)> log;
};

struct CandidateResult {
  CandidateCause cause;
  bool tested = false;                   ///< applicable and selected
  std::vector<double> theta;             ///< fitted on all rows (params order)
  bool at_edge = false;                  ///< a continuous parameter at its largest simulated level
  double in_sample_rmse_percent = 0;     ///< all rows, at theta
  std::vector<double> heldout_error;     ///< per row, relative (predicted - measured) / measured, mean over responses
  double heldout_rmse_percent = 0;
  double gain = 0;                       ///< 1 - heldout RMSE / base RMSE
  double p = 1, p_holm = 1;              ///< one-sided, rows' squared errors base vs candidate
  bool significant = false;              ///< p_holm < alpha and gain >= min_gain
  std::vector<std::vector<double>> fold_theta;  ///< per fold
  std::vector<ResponseMap> fitted;       ///< all-rows predictions at theta (surrogate)
};

struct DiagnosisResult {
  MeasuredData data;
  std::string deck_text;                 ///< the base deck as read
  std::filesystem::path deck_source;     ///< its file
  std::vector<ResponseMap> base;         ///< per row
  ResidualAnalysis before;
  double base_rmse_percent = 0;          ///< RMS relative error of the base model
  int folds = 0;
  std::vector<CandidateResult> candidates;
  int named = -1;                        ///< index into candidates, -1: none
  std::string verdict;                   ///< one sentence
  ModelExtensions extension;             ///< deck extensions + the named cause at its fit
  std::vector<ResponseMap> after;        ///< confirmation runs (empty without)
  std::optional<ResidualAnalysis> after_analysis;
  double after_rmse_percent = 0;
  std::string extended_deck;             ///< YAML of the extended deck ("" when none named)
  RunnerStats jobs;
  double wall_seconds = 0;
  std::vector<std::string> warnings;
};

/// InputError for an unknown candidate key in options.only, bad options or
/// conditions the deck cannot simulate (named).
DiagnosisResult diagnose(const DiagnosisDeck& deck, const MeasuredData& data, const DiagnosisOptions& opt);

/// One-sided sign-flip permutation p-value that the mean of `d` is > 0
/// (exact up to 16 values, 65536 seeded random flips above).
double sign_flip_p(const std::vector<double>& d, std::uint64_t seed = 1);

/// Row error: mean over the row's responses of ((predicted - measured) / measured)^2.
double row_squared_error(const MeasuredRow& m, const ResponseMap& predicted);

}  // namespace biotill::studies
