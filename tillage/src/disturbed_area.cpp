#include "biotill/tillage/disturbed_area.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "biotill/common/error.hpp"
#include "checks.hpp"

namespace biotill::tillage {
namespace {

double component(dem::Vec3 p, int axis) { return axis == 0 ? p.x : (axis == 1 ? p.y : p.z); }

}  // namespace

std::vector<char> disturbed_flags(const std::vector<dem::Vec3>& initial_position_m,
                                  const std::vector<dem::Vec3>& position_m,
                                  const std::vector<dem::Vec3>& velocity_m_s, DisturbanceCriterion criterion) {
  detail::require_nonempty(position_m.size(), "particle positions position_m");
  detail::require_same_size(initial_position_m.size(), "initial_position_m", position_m.size(), "position_m");
  detail::require_same_size(velocity_m_s.size(), "velocity_m_s", position_m.size(), "position_m");
  // +infinity is allowed (criterion off), so not require_positive.
  if (!(criterion.displacement_threshold_m > 0))
    throw InputError(fmt::format("displacement_threshold_m must be > 0, got {}", criterion.displacement_threshold_m));
  if (!(criterion.speed_threshold_m_s > 0))
    throw InputError(fmt::format("speed_threshold_m_s must be > 0, got {}", criterion.speed_threshold_m_s));
  std::vector<char> flags(position_m.size(), 0);
  for (std::size_t i = 0; i < position_m.size(); ++i) {
    const bool fast = dem::norm(velocity_m_s[i]) > criterion.speed_threshold_m_s;
    const bool moved = dem::norm(position_m[i] - initial_position_m[i]) > criterion.displacement_threshold_m;
    flags[i] = (fast || moved) ? 1 : 0;
  }
  return flags;
}

DisturbedProfile disturbed_profile(const std::vector<dem::Vec3>& position_m, const std::vector<char>& disturbed,
                                   const ProfileSpec& spec) {
  detail::require_nonempty(position_m.size(), "particle positions position_m");
  detail::require_same_size(position_m.size(), "position_m", disturbed.size(), "disturbed flags");
  if (spec.along_axis != 0 && spec.along_axis != 1)
    throw InputError(fmt::format("profile along_axis must be 0 (x) or 1 (y), got {}", spec.along_axis));
  if (spec.bins == 0) throw InputError("profile bins must be >= 1, got 0");
  if (!(spec.u_max_m > spec.u_min_m))
    throw InputError(fmt::format("profile extent [{}, {}] m is empty", spec.u_min_m, spec.u_max_m));
  detail::require_positive(spec.slab_half_thickness_m, "profile slab_half_thickness_m");
  detail::require_finite(spec.surface_z_m, "profile surface_z_m");
  const int normal_axis = 1 - spec.along_axis;
  const double width = (spec.u_max_m - spec.u_min_m) / static_cast<double>(spec.bins);

  DisturbedProfile out;
  out.u_m.resize(spec.bins);
  out.depth_m.assign(spec.bins, 0.0);
  for (std::size_t k = 0; k < spec.bins; ++k) out.u_m[k] = spec.u_min_m + width * (static_cast<double>(k) + 0.5);
  for (std::size_t i = 0; i < position_m.size(); ++i) {
    const dem::Vec3 p = position_m[i];
    if (std::abs(component(p, normal_axis) - spec.slab_center_m) > spec.slab_half_thickness_m) continue;
    const double u = component(p, spec.along_axis);
    if (u < spec.u_min_m || u > spec.u_max_m) continue;
    ++out.particles_in_slab;
    if (!disturbed[i]) continue;
    ++out.disturbed_in_slab;
    const auto k = std::min(spec.bins - 1, static_cast<std::size_t>((u - spec.u_min_m) / width));
    // Only the part below the original surface counts (seed 000: "areas
    // beneath the original soil surface").
    out.depth_m[k] = std::max(out.depth_m[k], spec.surface_z_m - p.z);
  }
  for (std::size_t k = 0; k + 1 < spec.bins; ++k)
    out.area_m2 += 0.5 * (out.depth_m[k] + out.depth_m[k + 1]) * (out.u_m[k + 1] - out.u_m[k]);
  return out;
}

}  // namespace biotill::tillage
