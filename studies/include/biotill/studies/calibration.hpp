#pragma once
// Calibration of a virtual test's parameters to a measured target, as seed 000
// §5 did in Design-Expert (docs/studies.md "Pipeline"):
//  1. Plackett–Burman screening of the listed parameters with dummy columns
//     (12 runs for 7 parameters + 4 dummies), effects t-tested against the
//     dummies' error (doe::screen); the significant ones (at least the largest);
//  2. steepest ascent (or descent) from the centre along the screening
//     gradient toward the target, until the response passes it;
//  3. a central composite design in the significant factors around the step
//     closest to the target (+-1 = one ascent step), the others at the centre;
//  4. a quadratic response surface (doe OLS + ANOVA, backward elimination);
//  5. the parameter set on the surface that hits the target (doe::optimize,
//     target goal, the point nearest the CCD centre), inside the +-1 cube, or
//     the +-alpha cube when the target lies outside it;
//  6. a validation run there and its relative error.
// Every run is a job of a JobRunner (parallel, cached).
#include <Eigen/Dense>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "biotill/doe/anova.hpp"
#include "biotill/doe/design.hpp"
#include "biotill/doe/reduction.hpp"
#include "biotill/doe/screening.hpp"
#include "biotill/studies/jobs.hpp"
#include "biotill/studies/params_file.hpp"
#include "biotill/studies/virtual_test.hpp"

namespace biotill::studies {

struct CalibrationOptions {
  double alpha = 0.05;            ///< significance level of the screening t test
  /// Significant factors carried on (largest |effect| first). 3, not seed
  /// 000's 5: a 3-factor CCD is 17 runs instead of 47 (docs/studies.md).
  int max_factors = 3;
  double ascent_step = 0.5;       ///< coded units (screening half-ranges) of the reference factor per step
  int ascent_max_steps = 10;
  int ccd_centre = 3;             ///< centre replicates (seed 000: 5; 3 = 2 df of pure error)
  doe::AlphaKind ccd_alpha = doe::AlphaKind::Orthogonal;  ///< seed 000: alpha = 1.84 for k = 5
  double min_half_range_fraction = 0.1;  ///< CCD half-range >= this x screening half-range
  bool reduce = true;             ///< backward elimination of the quadratic model
  double alpha_out = 0.1;
  std::uint64_t seed = 1;         ///< optimiser starts
  bool screening_only = false;    ///< stop after the Plackett–Burman stage (later stages left empty)
  std::function<void(const std::string&)> log;  ///< stage messages (CLI: stderr)
};

struct ScreeningStage {
  doe::Design design;               ///< parameters then dummy columns
  std::vector<ParamMap> settings;   ///< per run (standard order)
  Eigen::VectorXd y;
  doe::Screening screening;
  std::vector<int> significant;     ///< indices into StudyParams::parameters, largest |t| first
  std::string rule;                 ///< how they were chosen
};

struct AscentStep {
  int step = 0;
  ParamMap settings;
  double y = 0, rel_error_percent = 0;
};

struct AscentStage {
  std::vector<int> factors;         ///< the significant parameters
  std::vector<double> coef;         ///< coded first-order coefficients (effect / 2)
  std::vector<double> increment;    ///< actual units per step
  bool descent = false;
  std::vector<AscentStep> steps;    ///< step 0 = centre, up to the first that passes the target
  int best = 0;                     ///< index of the step closest to the target
  bool crossed = false;
  std::string stop_reason;
};

struct CcdStage {
  doe::Design design;               ///< in the significant factors, coded around the best step
  std::vector<ParamMap> settings;
  std::vector<int> replicate;
  Eigen::VectorXd y;
  doe::Analysis full;               ///< full quadratic
  doe::Analysis model;              ///< after reduction (= full without it)
  std::vector<doe::ReductionStep> removed;
};

struct SolutionStage {
  std::vector<double> coded;        ///< in the CCD coding
  ParamMap params;                  ///< every study and fixed parameter
  double predicted = 0;
  double radius = 1;                ///< cube half-side searched (1 or alpha)
  bool reached = false;             ///< |predicted - target| <= 0.1 % of the target
};

struct ValidationStage {
  ParamMap params;
  ResponseMap responses;
  double value = 0, rel_error_percent = 0;  ///< (value - target) / target
};

/// Jobs and wall time of one stage (for the report and benchmarks).
struct StageStats {
  std::string stage;                    ///< screening, ascent, ccd, validation
  std::size_t computed = 0, cached = 0;
  double wall_seconds = 0;
};

struct CalibrationResult {
  std::string test, test_description;
  Target target;
  StudyParams study;
  ScreeningStage screening;
  AscentStage ascent;
  CcdStage ccd;
  SolutionStage solution;
  ValidationStage validation;
  RunnerStats jobs;
  std::vector<StageStats> stages;   ///< in pipeline order
  double wall_seconds = 0;
  std::vector<std::string> warnings;
};

/// The screening stage alone (jobs "pb-NN").
ScreeningStage run_screening(const VirtualTest& test, const StudyParams& study, const Target& target,
                             JobRunner& runner, const CalibrationOptions& opt = {});

/// The whole pipeline. InputError for a target the test does not return;
/// NumericalError where a stage has no trustworthy answer.
CalibrationResult calibrate(const VirtualTest& test, const StudyParams& study, const Target& target,
                            JobRunner& runner, const CalibrationOptions& opt = {});

/// The runner for a test: fingerprint and job function of the test.
JobRunner make_runner(const VirtualTest& test, RunnerOptions opt);

}  // namespace biotill::studies
