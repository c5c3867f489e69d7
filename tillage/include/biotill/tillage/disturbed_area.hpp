#pragma once
// Disturbed soil area in a profile (docs/metrics.md §4; seed 000 §4,
// Figs 14–15): particles in a thin slab about a vertical plane are binned
// along the profile; in each bin the deepest disturbed particle centre gives
// the boundary depth D below the original surface; the area is the
// trapezoidal sum Σ (D1 + D2)/2 · (u2 − u1) over the bin centres.
#include <cstddef>
#include <vector>

#include "biotill/dem/vec3.hpp"

namespace biotill::tillage {

/// A particle is disturbed if |v| > speed_threshold_m_s or its displacement
/// since the initial snapshot exceeds displacement_threshold_m. Set a
/// threshold to +infinity to disable that criterion.
struct DisturbanceCriterion {
  double speed_threshold_m_s;
  double displacement_threshold_m;
};

/// One flag per particle (1 = disturbed). Arrays in the same particle order.
std::vector<char> disturbed_flags(const std::vector<dem::Vec3>& initial_position_m,
                                  const std::vector<dem::Vec3>& position_m,
                                  const std::vector<dem::Vec3>& velocity_m_s, DisturbanceCriterion criterion);

/// Axis indices: 0 = x, 1 = y. The vertical is always z (index 2).
struct ProfileSpec {
  int along_axis = 0;              ///< profile coordinate u: 0 = x (longitudinal), 1 = y (cross-section)
  double slab_center_m = 0;        ///< position of the profile plane on the other horizontal axis
  double slab_half_thickness_m = 0;
  double u_min_m = 0, u_max_m = 0;  ///< profile extent
  std::size_t bins = 0;
  double surface_z_m = 0;  ///< original soil surface height
};

struct DisturbedProfile {
  std::vector<double> u_m;      ///< bin centres
  std::vector<double> depth_m;  ///< boundary depth below the surface (0 where no disturbed particle)
  double area_m2 = 0;
  std::size_t particles_in_slab = 0;
  std::size_t disturbed_in_slab = 0;
};

/// Throws InputError on empty or mismatched arrays, bins == 0, u_max ≤ u_min,
/// half thickness ≤ 0 or an axis other than 0/1.
DisturbedProfile disturbed_profile(const std::vector<dem::Vec3>& position_m, const std::vector<char>& disturbed,
                                   const ProfileSpec& spec);

}  // namespace biotill::tillage
