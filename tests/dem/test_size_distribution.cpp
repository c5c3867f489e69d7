// Size distributions: sampled scale factors have the requested bounds and
// moments; tolerances are 5 standard errors for n samples.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "biotill/common/error.hpp"
#include "biotill/dem/size_distribution.hpp"

using namespace biotill::dem;

namespace {
struct Stats {
  double mean = 0, var = 0, lo = 1e300, hi = -1e300;
};
Stats draw(const SizeDistribution& d, int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> x(n);
  Stats s;
  for (auto& v : x) {
    v = sample(d, rng);
    s.mean += v / n;
    s.lo = std::min(s.lo, v);
    s.hi = std::max(s.hi, v);
  }
  for (double v : x) s.var += (v - s.mean) * (v - s.mean) / (n - 1);
  return s;
}
}  // namespace

TEST(SizeDistribution, UniformSeed000BoundsAndMoments) {
  // Seed 000: 0.95-1.05 of the nominal 8 mm.
  const auto d = SizeDistribution::uniform_factor(0.95, 1.05);
  const int n = 20000;
  const Stats s = draw(d, n, 7);
  EXPECT_GE(s.lo, 0.95);
  EXPECT_LT(s.hi, 1.05);
  const double sd = 0.1 / std::sqrt(12.0);
  EXPECT_NEAR(sd_factor(d), sd, 1e-15);
  EXPECT_NEAR(s.mean, 1.0, 5 * sd / std::sqrt(n));
  // Var(s^2) = (mu4 - sigma^4)/n, mu4 = w^4/80 for a uniform of width w.
  const double mu4 = std::pow(0.1, 4) / 80.0;
  EXPECT_NEAR(s.var, sd * sd, 5 * std::sqrt((mu4 - std::pow(sd, 4)) / n));
  // The extremes of 20000 draws lie within 1e-3 of the bounds (P(miss) = e^-200).
  EXPECT_LT(s.lo, 0.951);
  EXPECT_GT(s.hi, 1.049);
  // E[f^3] = (b^4 - a^4) / (4 (b - a)).
  EXPECT_NEAR(mean_cube_factor(d), (std::pow(1.05, 4) - std::pow(0.95, 4)) / 0.4, 1e-14);
}

TEST(SizeDistribution, TruncatedNormalMomentsMatchTheory) {
  // Truncated at +-2 sd: sd = sigma sqrt(1 - 2*2 phi(2) / (Phi(2) - Phi(-2))) = 0.87962 sigma.
  const auto d = SizeDistribution::normal_factor(1.0, 0.05, 0.9, 1.1);
  EXPECT_NEAR(mean_factor(d), 1.0, 1e-14);
  EXPECT_NEAR(sd_factor(d), 0.05 * 0.879626, 2e-6);
  const int n = 20000;
  const Stats s = draw(d, n, 11);
  EXPECT_GE(s.lo, 0.9);
  EXPECT_LE(s.hi, 1.1);
  EXPECT_NEAR(s.mean, 1.0, 5 * sd_factor(d) / std::sqrt(n));
  // sd of the sample variance, bounded by that of a uniform of the same range.
  EXPECT_NEAR(std::sqrt(s.var), sd_factor(d), 5 * sd_factor(d) / std::sqrt(2.0 * n));
}

TEST(SizeDistribution, AsymmetricTruncationShiftsTheMean) {
  // One-sided truncation at the mean: half-normal, mean mu + sigma sqrt(2/pi).
  const auto d = SizeDistribution::normal_factor(1.0, 0.1, 1.0, 10.0);
  EXPECT_NEAR(mean_factor(d), 1.0 + 0.1 * std::sqrt(2.0 / M_PI), 1e-12);
  EXPECT_NEAR(sd_factor(d), 0.1 * std::sqrt(1.0 - 2.0 / M_PI), 1e-12);
  const int n = 20000;
  const Stats s = draw(d, n, 3);
  EXPECT_GE(s.lo, 1.0);
  EXPECT_NEAR(s.mean, mean_factor(d), 5 * sd_factor(d) / std::sqrt(n));
  // E[f^3] by Simpson against the closed form of the half-normal's moments:
  // E[(mu + sigma Z)^3], Z half-normal: E Z = sqrt(2/pi), E Z^2 = 1, E Z^3 = 2 sqrt(2/pi).
  const double c = std::sqrt(2.0 / M_PI), m = 1.0, sg = 0.1;
  const double e3 = m * m * m + 3 * m * m * sg * c + 3 * m * sg * sg + sg * sg * sg * 2 * c;
  EXPECT_NEAR(mean_cube_factor(d), e3, 1e-12);
}

TEST(SizeDistribution, SameSeedSameSequence) {
  const auto d = SizeDistribution::normal_factor(1.0, 0.05, 0.9, 1.1);
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = sample(d, a);
    EXPECT_EQ(x, sample(d, b));
    differs = differs || x != sample(d, c);
  }
  EXPECT_TRUE(differs);
}

TEST(SizeDistribution, BadParametersAreInputErrors) {
  EXPECT_THROW(validate(SizeDistribution::uniform_factor(1.1, 0.9), "t"), biotill::InputError);
  EXPECT_THROW(validate(SizeDistribution::uniform_factor(0, 1), "t"), biotill::InputError);
  EXPECT_THROW(validate(SizeDistribution::normal_factor(1, 0, 0.9, 1.1), "t"), biotill::InputError);
  // [2, 3] keeps ~1e-88 of N(1, 0.05): refused rather than looping forever.
  try {
    validate(SizeDistribution::normal_factor(1, 0.05, 2, 3), "templates[0].size");
    FAIL();
  } catch (const biotill::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("templates[0].size"), std::string::npos);
  }
  EXPECT_THROW(size_kind("lognormal"), biotill::InputError);
}
