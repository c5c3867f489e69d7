// Sliding plate: input checks; a block whose particles cannot roll (epsd2
// rolling spring with mu_r above the sliding mu, no adhesion) slides on the plate at the
// contact mu within 10 % (a rigid block); with the preset's own rolling
// friction some particles roll and F_t / F_n falls below the contact mu.
#include <gtest/gtest.h>

#include <cmath>

#include "biotill/common/error.hpp"
#include "biotill/tillage/slide_plate.hpp"
#include "expect_error.hpp"

using namespace biotill;
using namespace biotill::tillage;

TEST(TillageSlidePlate, BadInputNamesTheProblem) {
  const SoilPreset p = soil_preset("yrd-loam", Scale::quick);
  SlidePlateSpec s;
  s.normal_stress = -1e3;
  EXPECT_THROW_MSG(plan_slide_plate(p, s), InputError, "normal stress -1 kPa must be > 0");
  s = SlidePlateSpec{};
  s.speed = 0;
  EXPECT_THROW_MSG(plan_slide_plate(p, s), InputError, "speed = 0");
  const SlidePlateResult r = plan_slide_plate(p, SlidePlateSpec{});
  EXPECT_NEAR(r.mu_contact, 0.74, 1e-12);  // seed 000 calibrated soil-steel friction
  EXPECT_NEAR(r.adhesion, 2142, 1e-9);
}

TEST(TillageSlidePlate, BlockWithoutAdhesionSlidesAtTheContactMu) {
  SoilPreset p = soil_preset("yrd-loam", Scale::quick);
  for (auto* law : {&p.laws[0].spec, &p.default_law}) law->cohesion = dem::CohesionModel::none;
  SlidePlateSpec s;
  s.block_diameters = 6;
  s.height_diameters = 3;
  const SlidePlateResult rolling = run_slide_plate(p, s);
  // epsd2 (a rolling spring capped at mu_r F_n R*) with mu_r > mu locks the
  // rotation: the particles slide like one rigid block.
  for (auto* law : {&p.laws[0].spec, &p.default_law}) law->rolling = dem::RollingModel::epsd2, law->rolling_friction = 1.0;
  const SlidePlateResult r = run_slide_plate(p, s);
  EXPECT_NEAR(r.mu_effective, r.mu_contact, 0.1 * r.mu_contact);
  EXPECT_LT(rolling.mu_effective, r.mu_effective);
  // The plate carries the lid force and the block's weight less what the
  // frame walls hold by friction (the locked block arches onto them).
  const double weight = double(r.particles) * 2600 * 4.0 / 3.0 * M_PI * std::pow(0.008, 3) * 9.81;
  const double load = s.normal_stress * r.side * r.side + weight;
  EXPECT_GT(r.mean_normal_force, 0.7 * load);
  EXPECT_LT(r.mean_normal_force, 1.05 * load);
  std::printf("slide: %zu particles, mu_eff %.3f (sd %.3f), with rolling %.3f, contact %.2f, F_n %.1f N (lid + weight %.1f N)\n",
              r.particles, r.mu_effective, r.mu_sd, rolling.mu_effective, r.mu_contact, r.mean_normal_force,
              load);
}
