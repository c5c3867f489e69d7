#pragma once
// Seeded random numbers that are identical on every platform: the standard
// <random> engines are specified bit for bit, the distributions are not, so
// the conversions to doubles are written out here.
#include <cmath>
#include <cstdint>
#include <random>

namespace biotill::dem {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  /// Uniform on [0, 1): the top 53 bits of one 64-bit draw.
  double uniform() { return double(g_() >> 11) * 0x1.0p-53; }
  /// Uniform on [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// Standard normal by Box-Muller (both draws used once each: no cached state
  /// that would make the sequence depend on call parity).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  std::uint64_t next() { return g_(); }

 private:
  std::mt19937_64 g_;
};

/// Independent seed for stream k of a run (splitmix64 finaliser of
/// seed + k * golden ratio), so insertion k does not repeat insertion 0.
inline std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t k) {
  std::uint64_t z = seed + (k + 1) * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace biotill::dem
