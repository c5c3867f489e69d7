#pragma once
// Particle size distributions as scale factors of a template's nominal size
// (EDEM "particle size distribution" / LIGGGHTS fix particledistribution):
// r = factor * r_nominal. Seed 000 uses uniform [0.95, 1.05] of 8 mm.
#include <string>

#include "biotill/dem/rng.hpp"

namespace biotill::dem {

struct SizeDistribution {
  enum class Kind { constant, uniform, normal };
  Kind kind = Kind::constant;
  double min = 1.0;   ///< uniform: lower bound; normal: truncation (lower)
  double max = 1.0;   ///< uniform: upper bound; normal: truncation (upper)
  double mean = 1.0;  ///< normal: mean of the untruncated normal
  double sd = 0.0;    ///< normal: standard deviation of the untruncated normal

  static SizeDistribution constant_factor() { return {}; }
  static SizeDistribution uniform_factor(double a, double b) { return {Kind::uniform, a, b, 0.5 * (a + b), 0}; }
  /// Normal truncated to [lo, hi] (resampled, not clipped).
  static SizeDistribution normal_factor(double mean, double sd, double lo, double hi) {
    return {Kind::normal, lo, hi, mean, sd};
  }
};

/// "constant", "uniform", "normal" (and back); InputError for other names.
std::string kind_name(SizeDistribution::Kind k);
SizeDistribution::Kind size_kind(const std::string& name);

/// Throws InputError naming 'what' unless the factors are positive and finite,
/// min <= max, sd > 0 for normal and [min, max] holds probability >= 1e-3.
void validate(const SizeDistribution& d, const std::string& what);

/// Smallest and largest factor the distribution can return.
double min_factor(const SizeDistribution& d);
double max_factor(const SizeDistribution& d);
/// Exact mean and standard deviation of the (truncated) distribution.
double mean_factor(const SizeDistribution& d);
double sd_factor(const SizeDistribution& d);
/// E[factor^3]: mean particle volume = E[f^3] * nominal volume.
double mean_cube_factor(const SizeDistribution& d);

/// One factor. Normal: rejection from the untruncated normal (validate()
/// bounds the acceptance probability from below).
double sample(const SizeDistribution& d, Rng& rng);

}  // namespace biotill::dem
