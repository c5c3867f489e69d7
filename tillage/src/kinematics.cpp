#include "biotill/tillage/kinematics.hpp"

#include <cmath>

#include <fmt/format.h>

#include "biotill/common/error.hpp"
#include "checks.hpp"

namespace biotill::tillage {

RotorKinematics rotor_kinematics(double radius_m, double rpm, double forward_speed_m_s, int blades_per_flange) {
  detail::require_positive(radius_m, "rotation radius radius_m");
  detail::require_positive(rpm, "rotational speed rpm");
  detail::require_positive(forward_speed_m_s, "forward speed forward_speed_m_s");
  if (blades_per_flange < 1)
    throw InputError(fmt::format("blades_per_flange must be >= 1, got {}", blades_per_flange));
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  RotorKinematics k;
  k.omega_rad_s = kTwoPi * rpm / 60.0;
  k.speed_ratio = radius_m * k.omega_rad_s / forward_speed_m_s;
  // One revolution takes 2π/ω and advances 2πv/ω; Z blades share it.
  k.bite_length_m = kTwoPi * forward_speed_m_s / (blades_per_flange * k.omega_rad_s);
  if (k.speed_ratio <= 1.0) {
    k.speed_ratio_warning = true;
    k.warning = fmt::format("speed ratio lambda = R*omega/v = {:.4g} <= 1: the blade tip never moves backward, "
                            "so the blade pushes soil forward instead of cutting and throwing it",
                            k.speed_ratio);
  }
  return k;
}

TipPosition blade_tip_position(double radius_m, double omega_rad_s, double forward_speed_m_s, double t_s) {
  const double theta = omega_rad_s * t_s;
  return {forward_speed_m_s * t_s + radius_m * std::cos(theta), -radius_m * std::sin(theta)};
}

}  // namespace biotill::tillage
