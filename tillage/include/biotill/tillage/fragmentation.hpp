#pragma once
// Soil fragmentation rate (docs/metrics.md §8; seed 000 eq. 1): the mass
// fraction M_f/M_t of aggregates of size ≤ 10 mm. An aggregate is a set of
// particles connected by intact bonds (union–find); a lone particle is an
// aggregate of one.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "biotill/dem/vec3.hpp"

namespace biotill::tillage {

struct BondLink {
  std::int64_t id_a = 0;
  std::int64_t id_b = 0;
  bool intact = true;  ///< broken bonds do not join aggregates
};

enum class AggregateSize {
  /// Diameter of the sphere of the aggregate's solid volume,
  /// d = (Σ d_i³)^(1/3) (default; pores between particles are not counted).
  kEquivalentDiameter,
  /// Largest distance between two surface points of member spheres,
  /// max_ij |x_i − x_j| + r_i + r_j (the longest dimension; stricter than a
  /// sieve, which passes on the intermediate dimension).
  kMaxExtent,
};

struct Aggregate {
  std::size_t particles = 0;
  double mass_kg = 0;
  double size_m = 0;
  /// kMaxExtent only: for aggregates too large to measure pairwise, size_m is
  /// the largest bounding-box side, a lower bound already above the threshold.
  bool size_is_lower_bound = false;
};

struct Fragmentation {
  std::vector<Aggregate> aggregates;  ///< ordered by their lowest particle index
  double fine_mass_kg = 0;            ///< M_f: aggregates with size ≤ threshold
  double total_mass_kg = 0;           ///< M_t
  double fine_mass_fraction = 0;      ///< M_f / M_t
  double threshold_m = 0;
};

/// Throws InputError on empty or mismatched arrays, duplicate ids, a bond
/// naming an unknown id, non-positive radius/mass/threshold.
Fragmentation fragmentation(const std::vector<std::int64_t>& id, const std::vector<dem::Vec3>& position_m,
                            const std::vector<double>& radius_m, const std::vector<double>& mass_kg,
                            const std::vector<BondLink>& bonds, double threshold_m = 0.010,
                            AggregateSize size = AggregateSize::kEquivalentDiameter);

}  // namespace biotill::tillage
