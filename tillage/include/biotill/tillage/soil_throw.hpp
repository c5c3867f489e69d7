#pragma once
// Soil thrown across a plane (docs/metrics.md §5; seed 001 §2.3: the
// number of particles passing a selection plane above the soil trough).
#include <cstddef>
#include <vector>

#include "biotill/dem/vec3.hpp"

namespace biotill::tillage {

/// Oriented plane: points with (p − point)·normal ≥ 0 are on its far side.
struct Plane {
  dem::Vec3 point_m;
  dem::Vec3 normal;  ///< any non-zero length; normalised on use
};

struct SoilThrow {
  std::size_t crossed_count = 0;  ///< started on the near side, reached the far side in some frame
  double crossed_mass_kg = 0;
  std::size_t particles = 0;
  /// Horizontal (x–y) distance from the initial to the last-frame position of
  /// the crossed particles, m. All zero when none crossed.
  double throw_distance_mean_m = 0;
  double throw_distance_max_m = 0;
  double throw_distance_std_m = 0;
};

/// `frames[f][i]` is particle i's position in frame f (f = 0 is the initial
/// state; give at least two frames: initial and final, or a trajectory).
/// A particle that starts on the far side is never counted. Throws
/// InputError on fewer than 2 frames, empty or mismatched frames/masses or a
/// zero normal.
SoilThrow soil_thrown(const std::vector<std::vector<dem::Vec3>>& frames, const std::vector<double>& mass_kg,
                      const Plane& plane);

}  // namespace biotill::tillage
