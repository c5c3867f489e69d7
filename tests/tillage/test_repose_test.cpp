// Angle of repose with a soil preset: input checks, and two small heaps of
// the quick yrd-loam soil without cohesion: the angle lies in a sane range
// and rises with the soil-soil sliding and rolling friction.
#include <gtest/gtest.h>

#include "biotill/common/error.hpp"
#include "biotill/tillage/repose_test.hpp"
#include "expect_error.hpp"

using namespace biotill;
using namespace biotill::tillage;

TEST(TillageRepose, BadInputNamesTheProblem) {
  const SoilPreset p = soil_preset("yrd-loam", Scale::quick);
  ReposeSpec s;
  s.particles = 10;
  EXPECT_THROW_MSG(plan_repose(p, s), InputError, "particles = 10");
  s = ReposeSpec{};
  s.lift_speed = -1;
  EXPECT_THROW_MSG(plan_repose(p, s), InputError, "lift_speed = -1");
  const ReposeResult r = plan_repose(p, ReposeSpec{});
  EXPECT_NEAR(r.column_radius, 8 * 0.016, 1e-12);
}

TEST(TillageRepose, AngleRisesWithFriction) {
  SoilPreset p = soil_preset("yrd-loam", Scale::quick);
  p.default_law.cohesion = dem::CohesionModel::none;
  p.laws[0].spec.cohesion = dem::CohesionModel::none;
  ReposeSpec s;
  s.particles = 500;
  s.column_diameters = 10;
  s.rest_time = 0.6;
  p.default_law.friction = 0.2, p.default_law.rolling_friction = 0.05;
  const ReposeResult low = run_repose(p, s);
  p.default_law.friction = 0.7, p.default_law.rolling_friction = 0.3;
  const ReposeResult high = run_repose(p, s);
  EXPECT_GT(low.angle_deg, 5.0);
  EXPECT_LT(high.angle_deg, 60.0);
  EXPECT_GT(high.angle_deg, low.angle_deg + 5.0);
  std::printf("repose: %zu particles, %.1f deg (R^2 %.3f) at mu 0.2, %.1f deg (R^2 %.3f) at mu 0.7\n", low.particles,
              low.angle_deg, low.heap.r_squared, high.angle_deg, high.heap.r_squared);
}
