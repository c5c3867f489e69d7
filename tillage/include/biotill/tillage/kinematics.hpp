#pragma once
// Rotary-tiller kinematics (docs/metrics.md §2; seed 002 eqs 1–2, seed 003):
// blade tip path x = v·t + R·cos ωt, z = −R·sin ωt (shaft at the origin,
// x forward, z up); speed ratio λ = Rω/v; bite length S = 2πv/(Z·ω).
#include <string>

namespace biotill::tillage {

struct RotorKinematics {
  double omega_rad_s = 0;     ///< ω = 2π·n/60
  double speed_ratio = 0;     ///< λ = R·ω/v, dimensionless
  double bite_length_m = 0;   ///< S = 2π·v/(Z·ω): forward advance between two cuts of the Z blades of one flange
  bool speed_ratio_warning = false;  ///< λ ≤ 1: the tip never moves backward, the blade pushes soil (seed 002)
  std::string warning;               ///< empty unless speed_ratio_warning
};

/// Throws InputError unless R > 0, rpm > 0, v > 0 and Z ≥ 1. λ ≤ 1 is not an
/// error: it sets speed_ratio_warning.
RotorKinematics rotor_kinematics(double radius_m, double rpm, double forward_speed_m_s, int blades_per_flange);

struct TipPosition {
  double x_m = 0;  ///< forward, from the shaft's position at t = 0
  double z_m = 0;  ///< up, from the shaft axis
};

/// Blade tip position at time t (seed 002 eq. 1 with θ = ωt).
TipPosition blade_tip_position(double radius_m, double omega_rad_s, double forward_speed_m_s, double t_s);

}  // namespace biotill::tillage
