#include <vector>

#include <gtest/gtest.h>

#include "biotill/common/error.hpp"
#include "biotill/tillage/disturbance.hpp"
#include "expect_error.hpp"

namespace bt = biotill::tillage;
using biotill::dem::Vec3;

TEST(TillageDisturbance, MeanSpeedInsideTheZoneOnly) {
  const std::vector<Vec3> x = {{0.1, 0.1, 0.1}, {0.2, 0.5, 0.9}, {0.9, 0.9, 0.0}, {2, 0, 0}};
  const std::vector<Vec3> v = {{0, 0, 1}, {0, 1.2, 1.6}, {1, 2, 2}, {10, 0, 0}};  // |v| = 1, 2, 3, 10
  const auto d = bt::disturbance_intensity(x, v, {{0, 0, 0}, {1, 1, 1}});
  EXPECT_EQ(d.particles_in_zone, 3u);
  EXPECT_NEAR(d.mean_speed_m_s, 2.0, 1e-15);
  EXPECT_NEAR(d.max_speed_m_s, 3.0, 1e-15);
}

TEST(TillageDisturbance, BadInputNamesTheProblem) {
  const std::vector<Vec3> x = {{5, 5, 5}}, v = {{1, 0, 0}};
  EXPECT_THROW_MSG(bt::disturbance_intensity(x, v, {{0, 0, 0}, {1, 1, 1}}), biotill::InputError,
                   "holds no particle");
  EXPECT_THROW_MSG(bt::disturbance_intensity(x, v, {{0, 0, 0}, {1, 0, 1}}), biotill::InputError,
                   "is empty or inverted");
  EXPECT_THROW_MSG(bt::disturbance_intensity(x, {}, {{0, 0, 0}, {1, 1, 1}}), biotill::InputError,
                   "position_m has 1 entries but velocity_m_s has 0");
  EXPECT_THROW_MSG(bt::disturbance_intensity({}, {}, {{0, 0, 0}, {1, 1, 1}}), biotill::InputError, "is empty");
}
