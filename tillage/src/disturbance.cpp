#include "biotill/tillage/disturbance.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "biotill/common/error.hpp"
#include "checks.hpp"

namespace biotill::tillage {

DisturbanceIntensity disturbance_intensity(const std::vector<dem::Vec3>& position_m,
                                           const std::vector<dem::Vec3>& velocity_m_s, const Box& zone) {
  detail::require_nonempty(position_m.size(), "particle positions position_m");
  detail::require_same_size(position_m.size(), "position_m", velocity_m_s.size(), "velocity_m_s");
  const auto& lo = zone.lo_m;
  const auto& hi = zone.hi_m;
  if (!(hi.x > lo.x && hi.y > lo.y && hi.z > lo.z))
    throw InputError(fmt::format("collection zone box lo = ({}, {}, {}) m, hi = ({}, {}, {}) m is empty or inverted",
                                 lo.x, lo.y, lo.z, hi.x, hi.y, hi.z));
  DisturbanceIntensity out;
  double sum = 0;
  for (std::size_t i = 0; i < position_m.size(); ++i) {
    const auto& p = position_m[i];
    if (p.x < lo.x || p.x > hi.x || p.y < lo.y || p.y > hi.y || p.z < lo.z || p.z > hi.z) continue;
    const double s = dem::norm(velocity_m_s[i]);
    sum += s;
    out.max_speed_m_s = std::max(out.max_speed_m_s, s);
    ++out.particles_in_zone;
  }
  if (out.particles_in_zone == 0)
    throw InputError(fmt::format("collection zone box lo = ({}, {}, {}) m, hi = ({}, {}, {}) m holds no particle",
                                 lo.x, lo.y, lo.z, hi.x, hi.y, hi.z));
  out.mean_speed_m_s = sum / static_cast<double>(out.particles_in_zone);
  return out;
}

}  // namespace biotill::tillage
