#pragma once
// How a simulation misses measured data (docs/diagnose.md "Residuals"):
// the papers' error measures per response (relative error per row, mean
// relative error, RMSE, bias, Bland–Altman limits, chi-square against the
// replicate spreads) and the structure of the relative residuals
// r = (measured - simulated) / measured: a bias, a trend against each factor,
// dependence on the configuration (blade, blade count), a spread that grows
// with a factor (Glejser test) and a heavy upper tail (skewness), each with
// its p-value and Holm's adjustment over the family.
#include <optional>
#include <string>
#include <vector>

#include "biotill/studies/jobs.hpp"
#include "biotill/studies/measured_data.hpp"

namespace biotill::studies {

struct RowError {
  std::size_t row = 0;                   ///< index into MeasuredData::rows
  std::string response;
  double measured = 0, simulated = 0;
  double rel_error_percent = 0;          ///< (simulated - measured) / measured x 100
};

struct ErrorStats {
  std::string response, unit;
  std::size_t n = 0;
  double mean_rel_error_percent = 0;     ///< signed mean of the row relative errors (< 0: under-predicted)
  double mean_abs_rel_error_percent = 0; ///< the papers' "mean relative error"
  double rmse = 0;                       ///< in the response unit
  double rel_rmse_percent = 0;           ///< RMS of the row relative errors
  double bias = 0;                       ///< mean(simulated - measured), unit
  double bias_p = 1;                     ///< two-sided t test of the bias (n >= 2)
  double ba_mean = 0, ba_lower = 0, ba_upper = 0;  ///< Bland–Altman: mean difference +- 1.96 sd, unit
  std::optional<double> chi2, chi2_p;    ///< sum ((sim - meas) / sd)^2, df = rows with an sd
};

struct StructureTest {
  std::string kind;       ///< bias, trend, configuration, spread, upper-tail, replicate-spread
  std::string factor;     ///< factor or group column ("" for bias, tail)
  double statistic = 0;   ///< t, F, z or chi-square
  double effect = 0;      ///< slope per factor unit, range of group means, skewness ...
  double p = 1, p_holm = 1;
  std::string text;       ///< one line for the report
};

struct ResidualAnalysis {
  std::vector<RowError> rows;
  std::vector<ErrorStats> stats;         ///< per response
  std::vector<StructureTest> tests;
  bool significant = false;              ///< any p_holm < alpha
  std::string summary;                   ///< one sentence
  std::string findings;                  ///< the significant tests' texts, "; "-joined ("" when none)
};

/// Relative residual of one row averaged over its responses: mean of
/// (measured - simulated) / measured.
double row_relative_residual(const MeasuredRow& m, const ResponseMap& sim);

/// `sim[i]` holds the simulated responses of `data.rows[i]`.
ResidualAnalysis analyse_residuals(const MeasuredData& data, const std::vector<ResponseMap>& sim, double alpha = 0.05);

/// Upper tail of the chi-square distribution, P(X > x) for k degrees of freedom.
double chi2_sf(double x, double k);

}  // namespace biotill::studies
