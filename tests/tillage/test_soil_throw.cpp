#include <vector>

#include <gtest/gtest.h>

#include "biotill/common/error.hpp"
#include "biotill/tillage/soil_throw.hpp"
#include "expect_error.hpp"

namespace bt = biotill::tillage;
using biotill::dem::Vec3;

namespace {

// Plane z = 0.1 m (normal up). p0 ends above it; p1 rises above it in the
// middle frame and falls back; p2 never reaches it; p3 starts above it.
const std::vector<Vec3> kStart = {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 0, 0.2}};
const std::vector<Vec3> kMid = {{0.1, 0.2, 0.05}, {1.3, 1.4, 0.3}, {2, 0, 0.05}, {3, 0, 0.3}};
const std::vector<Vec3> kEnd = {{0.3, 0.4, 0.2}, {1.6, 1.8, 0.0}, {2, 0, 0.0}, {3, 5, 0.0}};
const std::vector<double> kMass = {1, 2, 3, 4};
const bt::Plane kPlane{{0, 0, 0.1}, {0, 0, 2}};

}  // namespace

TEST(TillageSoilThrow, InitialAndFinalOnly) {
  const auto r = bt::soil_thrown({kStart, kEnd}, kMass, kPlane);
  EXPECT_EQ(r.particles, 4u);
  EXPECT_EQ(r.crossed_count, 1u);
  EXPECT_DOUBLE_EQ(r.crossed_mass_kg, 1);
  EXPECT_DOUBLE_EQ(r.throw_distance_mean_m, 0.5);  // |(0.3, 0.4)|
  EXPECT_DOUBLE_EQ(r.throw_distance_std_m, 0.0);
}

TEST(TillageSoilThrow, TrajectoryCatchesParticlesThatFellBack) {
  const auto r = bt::soil_thrown({kStart, kMid, kEnd}, kMass, kPlane);
  EXPECT_EQ(r.crossed_count, 2u);
  EXPECT_DOUBLE_EQ(r.crossed_mass_kg, 3);
  EXPECT_NEAR(r.throw_distance_mean_m, 0.75, 1e-12);  // 0.5 and |(0.6, 0.8)| = 1
  EXPECT_NEAR(r.throw_distance_max_m, 1.0, 1e-12);
  EXPECT_NEAR(r.throw_distance_std_m, 0.25, 1e-12);
}

TEST(TillageSoilThrow, BadInputNamesTheProblem) {
  EXPECT_THROW_MSG(bt::soil_thrown({kStart}, kMass, kPlane), biotill::InputError, "needs >= 2 position frames");
  EXPECT_THROW_MSG(bt::soil_thrown({kStart, {{0, 0, 0}}}, kMass, kPlane), biotill::InputError,
                   "position frame 1 has 1 entries but position frame 0 has 4");
  EXPECT_THROW_MSG(bt::soil_thrown({kStart, kEnd}, {1.0}, kPlane), biotill::InputError, "mass_kg has 1 entries");
  EXPECT_THROW_MSG(bt::soil_thrown({{}, {}}, {}, kPlane), biotill::InputError, "position frame 0 is empty");
  EXPECT_THROW_MSG(bt::soil_thrown({kStart, kEnd}, kMass, {{0, 0, 0}, {0, 0, 0}}), biotill::InputError,
                   "plane normal");
}
