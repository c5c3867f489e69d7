#include <cmath>

#include <gtest/gtest.h>

#include "biotill/common/error.hpp"
#include "biotill/tillage/kinematics.hpp"
#include "expect_error.hpp"

namespace bt = biotill::tillage;

TEST(TillageKinematics, Seed002RotorNumbers) {
  // Seed 002: R = 245 mm, 150 rpm, 0.5 m/s, Z = 3 blades per turn.
  const auto k = bt::rotor_kinematics(0.245, 150, 0.5, 3);
  EXPECT_NEAR(k.omega_rad_s, 15.707963267948966, 1e-12);
  EXPECT_NEAR(k.speed_ratio, 0.245 * 15.707963267948966 / 0.5, 1e-12);  // 7.6969
  EXPECT_NEAR(k.bite_length_m, 2 * M_PI * 0.5 / (3 * 15.707963267948966), 1e-12);  // 0.0667 m
  EXPECT_NEAR(k.bite_length_m, 0.2 / 3, 1e-12);
  // Seed 002 eq. 2 written the other way round: λ = 2πR/(S·Z).
  EXPECT_NEAR(k.speed_ratio, 2 * M_PI * 0.245 / (k.bite_length_m * 3), 1e-12);
  EXPECT_FALSE(k.speed_ratio_warning);
  EXPECT_TRUE(k.warning.empty());
}

TEST(TillageKinematics, TipPathIsTrochoid) {
  const double R = 0.245, w = 15.707963267948966, v = 0.5;
  auto p0 = bt::blade_tip_position(R, w, v, 0.0);
  EXPECT_DOUBLE_EQ(p0.x_m, R);
  EXPECT_DOUBLE_EQ(p0.z_m, 0.0);
  const double t = (M_PI / 2) / w;  // quarter turn: the tip at the bottom
  auto p1 = bt::blade_tip_position(R, w, v, t);
  EXPECT_NEAR(p1.x_m, v * t, 1e-15);
  EXPECT_NEAR(p1.z_m, -R, 1e-15);
  // λ > 1: near the bottom the tip moves backward (dx/dt = v − Rω < 0).
  auto p2 = bt::blade_tip_position(R, w, v, t + 1e-4);
  EXPECT_LT(p2.x_m, p1.x_m + 1e-9);
}

TEST(TillageKinematics, SpeedRatioAtMostOneIsAWarningNotAnError) {
  // R = 0.1 m at 30 rpm: tip speed 0.314 m/s < 0.5 m/s.
  const auto k = bt::rotor_kinematics(0.1, 30, 0.5, 2);
  EXPECT_NEAR(k.speed_ratio, 0.1 * M_PI / 0.5, 1e-12);
  EXPECT_TRUE(k.speed_ratio_warning);
  EXPECT_NE(k.warning.find("lambda = R*omega/v = 0.6283 <= 1"), std::string::npos) << k.warning;
}

TEST(TillageKinematics, BadInputNamesTheProblem) {
  EXPECT_THROW_MSG(bt::rotor_kinematics(0, 150, 0.5, 3), biotill::InputError, "radius_m must be");
  EXPECT_THROW_MSG(bt::rotor_kinematics(0.2, 150, 0.0, 3), biotill::InputError, "forward_speed_m_s must be");
  EXPECT_THROW_MSG(bt::rotor_kinematics(0.2, 150, 0.5, 0), biotill::InputError, "blades_per_flange must be >= 1");
}
