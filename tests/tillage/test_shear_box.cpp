// Direct shear box: the Mohr-Coulomb fit on exact and noisy synthetic data
// (pure function), its input checks, the plan's input checks, and a tiny DEM
// run in which the peak shear stress rises with the normal stress.
#include <gtest/gtest.h>

#include <cmath>

#include "biotill/common/error.hpp"
#include "biotill/tillage/shear_box.hpp"
#include "expect_error.hpp"

using namespace biotill;
using namespace biotill::tillage;

TEST(TillageShearBox, FitRecoversCohesionAndFrictionExactly) {
  const double c = 23277, phi = 31.5 * M_PI / 180;
  std::vector<double> sg{12e3, 18e3, 24e3, 30e3, 40e3, 50e3}, tau;
  for (double s : sg) tau.push_back(c + s * std::tan(phi));
  const MohrCoulombFit f = mohr_coulomb_fit(sg, tau);
  EXPECT_NEAR(f.cohesion, c, 1e-6);
  EXPECT_NEAR(f.friction_deg, 31.5, 1e-9);
  EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
  EXPECT_NEAR(f.cohesion_se, 0.0, 1e-6);
  EXPECT_EQ(f.points, 6);
}

TEST(TillageShearBox, FitOfNoisyPointsMatchesTheNormalEquations) {
  // tau = 5 + sigma plus residuals +1, -1, -1, +1 at sigma 0..3: the residuals
  // sum to 0 and are orthogonal to sigma - 1.5, so the line is exactly 5 + sigma.
  const MohrCoulombFit f = mohr_coulomb_fit({0, 1, 2, 3}, {6, 5, 6, 9});
  EXPECT_NEAR(f.slope, 1.0, 1e-12);
  EXPECT_NEAR(f.cohesion, 5.0, 1e-12);
  // SSE = 4, SST = sum (tau - 6.5)^2 = 0.25 + 2.25 + 0.25 + 6.25 = 9.
  EXPECT_NEAR(f.r_squared, 1 - 4.0 / 9.0, 1e-12);
  EXPECT_NEAR(f.slope_se, std::sqrt(2.0 / 5.0), 1e-12);  // s^2 = 4/2, sxx = 5
}

TEST(TillageShearBox, BadInputNamesTheProblem) {
  EXPECT_THROW_MSG(mohr_coulomb_fit({1e3}, {2e3}), InputError, "at least two");
  EXPECT_THROW_MSG(mohr_coulomb_fit({1e3, 1e3}, {2e3, 3e3}), InputError, "all normal stresses are equal");
  EXPECT_THROW_MSG(mohr_coulomb_fit({1e3, 2e3}, {2e3}), InputError, "2 normal stresses but 1");
  const SoilPreset p = soil_preset("yrd-loam", Scale::quick);
  ShearBoxSpec s;
  s.normal_stresses = {12e3, -5e3};
  EXPECT_THROW_MSG(plan_shear_box(p, s), InputError, "normal stress -5 kPa must be > 0");
  s.normal_stresses = {};
  EXPECT_THROW_MSG(plan_shear_box(p, s), InputError, "no normal stress");
  s = ShearBoxSpec{};
  s.box_diameters = 2;
  EXPECT_THROW_MSG(plan_shear_box(p, s), InputError, "box_diameters = 2");
  s = ShearBoxSpec{};
  const ShearBoxResult plan = plan_shear_box(p, s);
  EXPECT_NEAR(plan.side, 8 * 0.016, 1e-12);  // 8 quick-scale diameters
}

TEST(TillageShearBox, PeakShearStressRisesWithNormalStress) {
  ShearBoxSpec s;
  s.normal_stresses = {1e3, 4e3};
  s.box_diameters = 6;
  s.half_height_diameters = 2.5;
  s.max_displacement = 0.12;
  s.shear_speed = 0.05;
  const ShearBoxResult r = run_shear_box(soil_preset("yrd-loam", Scale::quick), s);
  ASSERT_EQ(r.runs.size(), 2u);
  for (const auto& run : r.runs) {
    EXPECT_NEAR(run.mean_normal_stress, run.normal_stress, 0.15 * run.normal_stress);  // the servo holds the lid
    EXPECT_GT(run.peak_shear_stress, 0.0);
  }
  EXPECT_GT(r.runs[1].peak_shear_stress, 1.5 * r.runs[0].peak_shear_stress);
  EXPECT_GT(r.fit.friction_deg, 5.0);
  std::printf("shear box: %zu particles, tau peak %.0f Pa at %.0f Pa, %.0f Pa at %.0f Pa; c = %.0f Pa, phi = %.1f deg\n",
              r.particles, r.runs[0].peak_shear_stress, r.runs[0].mean_normal_stress, r.runs[1].peak_shear_stress,
              r.runs[1].mean_normal_stress, r.fit.cohesion, r.fit.friction_deg);
}
