#pragma once
// Disturbance intensity (docs/metrics.md §6; seed 003: the mean velocity of
// the soil particles in the data-collection zone).
#include <cstddef>
#include <vector>

#include "biotill/dem/vec3.hpp"

namespace biotill::tillage {

/// Axis-aligned box [lo, hi], m.
struct Box {
  dem::Vec3 lo_m;
  dem::Vec3 hi_m;
};

struct DisturbanceIntensity {
  double mean_speed_m_s = 0;  ///< mean |v| of the particles inside the box
  double max_speed_m_s = 0;
  std::size_t particles_in_zone = 0;
};

/// Throws InputError on empty or mismatched arrays, an inverted box, or a
/// box with no particle in it.
DisturbanceIntensity disturbance_intensity(const std::vector<dem::Vec3>& position_m,
                                           const std::vector<dem::Vec3>& velocity_m_s, const Box& zone);

}  // namespace biotill::tillage
