#include "biotill/dem/size_distribution.hpp"

#include <cmath>

#include "biotill/common/error.hpp"

namespace biotill::dem {

namespace {
using K = SizeDistribution::Kind;
double phi(double x) { return std::exp(-0.5 * x * x) / std::sqrt(2.0 * M_PI); }
double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }
// Probability mass of the untruncated normal inside [min, max].
double mass(const SizeDistribution& d) {
  return Phi((d.max - d.mean) / d.sd) - Phi((d.min - d.mean) / d.sd);
}
// Simpson integral of f^k times the truncated normal density, over the
// support clipped to mean +- 12 sd (the rest weighs < 1e-32).
double normal_moment(const SizeDistribution& d, int k) {
  const int n = 4000;
  const double a = std::max(d.min, d.mean - 12 * d.sd), b = std::min(d.max, d.mean + 12 * d.sd);
  const double h = (b - a) / n, z = mass(d);
  double s = 0;
  for (int i = 0; i <= n; ++i) {
    const double x = a + i * h;
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    s += w * std::pow(x, k) * phi((x - d.mean) / d.sd) / d.sd;
  }
  return s * h / 3.0 / z;
}
}  // namespace

std::string kind_name(K k) {
  switch (k) {
    case K::constant: return "constant";
    case K::uniform: return "uniform";
    case K::normal: return "normal";
  }
  return "?";
}

K size_kind(const std::string& n) {
  if (n == "constant") return K::constant;
  if (n == "uniform") return K::uniform;
  if (n == "normal") return K::normal;
  throw InputError("unknown size distribution '" + n + "' (valid: constant, uniform, normal)");
}

void validate(const SizeDistribution& d, const std::string& what) {
  auto bad = [&](const std::string& m) { throw InputError(what + ": " + m); };
  if (d.kind == K::constant) return;
  if (!(std::isfinite(d.min) && std::isfinite(d.max) && d.min > 0))
    bad("scale factors must be finite and > 0 (min = " + std::to_string(d.min) + ")");
  if (!(d.min <= d.max))
    bad("min = " + std::to_string(d.min) + " must be <= max = " + std::to_string(d.max));
  if (d.kind == K::normal) {
    if (!(d.sd > 0 && std::isfinite(d.mean))) bad("normal needs a finite mean and sd > 0");
    if (!(mass(d) >= 1e-3))
      bad("truncation [min, max] keeps less than 0.1 % of the normal (mean " +
          std::to_string(d.mean) + ", sd " + std::to_string(d.sd) + ")");
  }
}

double min_factor(const SizeDistribution& d) { return d.kind == K::constant ? 1.0 : d.min; }
double max_factor(const SizeDistribution& d) { return d.kind == K::constant ? 1.0 : d.max; }

double mean_factor(const SizeDistribution& d) {
  switch (d.kind) {
    case K::constant: return 1.0;
    case K::uniform: return 0.5 * (d.min + d.max);
    case K::normal: {
      // Truncated normal: mu + sigma (phi(a) - phi(b)) / Z.
      const double a = (d.min - d.mean) / d.sd, b = (d.max - d.mean) / d.sd;
      return d.mean + d.sd * (phi(a) - phi(b)) / mass(d);
    }
  }
  return 1.0;
}

double sd_factor(const SizeDistribution& d) {
  switch (d.kind) {
    case K::constant: return 0.0;
    case K::uniform: return (d.max - d.min) / std::sqrt(12.0);
    case K::normal: {
      // sigma^2 [1 + (a phi(a) - b phi(b))/Z - ((phi(a) - phi(b))/Z)^2].
      const double a = (d.min - d.mean) / d.sd, b = (d.max - d.mean) / d.sd, z = mass(d);
      const double r = (phi(a) - phi(b)) / z;
      return d.sd * std::sqrt(1.0 + (a * phi(a) - b * phi(b)) / z - r * r);
    }
  }
  return 0.0;
}

double mean_cube_factor(const SizeDistribution& d) {
  switch (d.kind) {
    case K::constant: return 1.0;
    case K::uniform:
      if (d.max == d.min) return d.min * d.min * d.min;
      return (std::pow(d.max, 4) - std::pow(d.min, 4)) / (4.0 * (d.max - d.min));
    case K::normal: return normal_moment(d, 3);
  }
  return 1.0;
}

double sample(const SizeDistribution& d, Rng& rng) {
  switch (d.kind) {
    case K::constant: return 1.0;
    case K::uniform: return rng.uniform(d.min, d.max);
    case K::normal:
      for (;;) {
        const double x = d.mean + d.sd * rng.normal();
        if (x >= d.min && x <= d.max) return x;
      }
  }
  return 1.0;
}

}  // namespace biotill::dem
