#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "biotill/common/error.hpp"
#include "biotill/tillage/disturbed_area.hpp"
#include "expect_error.hpp"

namespace bt = biotill::tillage;
using biotill::dem::Vec3;

namespace {

constexpr double kH = 0.005;  // lattice spacing, m
constexpr double kInf = std::numeric_limits<double>::infinity();

// Simple cubic lattice of centres (i + ½)h in x ∈ [0, 0.5], y ∈ [−0.02, 0.02],
// z ∈ [−0.2, 0]; the original surface is z = 0.
struct Bed {
  std::vector<Vec3> x, v;
};
Bed lattice(const std::function<bool(Vec3)>& disturbed) {
  Bed b;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 40; ++k) {
        const Vec3 p{(i + 0.5) * kH, -0.02 + (j + 0.5) * kH, -(k + 0.5) * kH};
        b.x.push_back(p);
        b.v.push_back(disturbed(p) ? Vec3{0.3, 0, 0.4} : Vec3{0.01, 0, 0});
      }
  return b;
}

bt::ProfileSpec longitudinal() {
  bt::ProfileSpec s;
  s.along_axis = 0;
  s.slab_center_m = 0.0;
  s.slab_half_thickness_m = 0.006;
  s.u_min_m = 0.0;
  s.u_max_m = 0.5;
  s.bins = 100;  // one lattice column per bin
  s.surface_z_m = 0.0;
  return s;
}

}  // namespace

TEST(TillageDisturbedArea, RectangleMatchesAnalyticWithinBinResolution) {
  // Disturbed: 0.1 ≤ x ≤ 0.3, depth ≤ 0.1 m → analytic area 0.02 m².
  const Bed b = lattice([](Vec3 p) { return p.x >= 0.1 && p.x <= 0.3 && p.z >= -0.1; });
  const auto flags = bt::disturbed_flags(b.x, b.x, b.v, {0.1, kInf});
  const auto prof = bt::disturbed_profile(b.x, flags, longitudinal());
  // 40 columns with centre depth 0.0975 m; trapezoids over bin centres add
  // two half ramps, so exactly 40·h·0.0975.
  EXPECT_NEAR(prof.area_m2, 40 * kH * 0.0975, 1e-12);
  EXPECT_NEAR(prof.area_m2, 0.02, kH * (0.2 + 0.1));
  EXPECT_DOUBLE_EQ(prof.depth_m[30], 0.0975);
  EXPECT_DOUBLE_EQ(prof.depth_m[10], 0.0);
  // Slab |y| ≤ 6 mm holds the 2 lattice rows at y = ±2.5 mm... and ±7.5 mm is out.
  EXPECT_EQ(prof.particles_in_slab, 100u * 2u * 40u);
  EXPECT_EQ(prof.disturbed_in_slab, 40u * 2u * 20u);
}

TEST(TillageDisturbedArea, TrapezoidMatchesAnalyticWithinBinResolution) {
  // Depth rises linearly 0.05 → 0.15 m over 0.1 ≤ x ≤ 0.3: area 0.02 m².
  auto H = [](double x) { return 0.05 + 0.5 * (x - 0.1); };
  const Bed b = lattice([&](Vec3 p) { return p.x >= 0.1 && p.x <= 0.3 && -p.z <= H(p.x); });
  const auto flags = bt::disturbed_flags(b.x, b.x, b.v, {0.1, kInf});
  const auto prof = bt::disturbed_profile(b.x, flags, longitudinal());
  EXPECT_NEAR(prof.area_m2, 0.02, kH * (0.2 + 0.15));
  // Centre depths floor H(x) to the lattice; summed by hand: 0.0195 m².
  EXPECT_NEAR(prof.area_m2, 0.0195, 1e-12);
  EXPECT_LT(prof.area_m2, 0.02);  // centres sit inside the boundary: never over
}

TEST(TillageDisturbedArea, CrossSectionAndDisplacementCriterion) {
  // Cross-section along y through the slab |x − 0.2025| ≤ 3 mm (one column
  // row); disturbed by displacement: particles with |y| ≤ 10 mm, depth ≤ 50 mm
  // moved 20 mm up.
  Bed b = lattice([](Vec3) { return false; });
  std::vector<Vec3> moved = b.x;
  for (auto& p : moved)
    if (std::abs(p.y) <= 0.01 && p.z >= -0.05) p.z += 0.02;
  const auto flags = bt::disturbed_flags(b.x, moved, b.v, {kInf, 0.015});
  bt::ProfileSpec s;
  s.along_axis = 1;
  s.slab_center_m = 0.2025;
  s.slab_half_thickness_m = 0.003;
  s.u_min_m = -0.02;
  s.u_max_m = 0.02;
  s.bins = 8;
  s.surface_z_m = 0.0;
  // Boundary taken from the original positions (the disturbed region).
  const auto prof = bt::disturbed_profile(b.x, flags, s);
  // 4 columns (y = ±2.5, ±7.5 mm) at depth 0.0475 m: 4·h·0.0475.
  EXPECT_NEAR(prof.area_m2, 4 * kH * 0.0475, 1e-12);
  EXPECT_NEAR(prof.area_m2, 0.02 * 0.05, kH * (0.02 + 0.05));
}

TEST(TillageDisturbedArea, BadInputNamesTheProblem) {
  const std::vector<Vec3> x = {{0, 0, 0}};
  EXPECT_THROW_MSG(bt::disturbed_flags(x, x, {}, {1, 1}), biotill::InputError,
                   "velocity_m_s has 0 entries but position_m has 1");
  EXPECT_THROW_MSG(bt::disturbed_flags(x, x, x, {0, 1}), biotill::InputError, "speed_threshold_m_s must be > 0");
  auto s = longitudinal();
  EXPECT_THROW_MSG(bt::disturbed_profile({}, {}, s), biotill::InputError, "position_m is empty");
  EXPECT_THROW_MSG(bt::disturbed_profile(x, {1, 0}, s), biotill::InputError, "disturbed flags has 2");
  s.along_axis = 2;
  EXPECT_THROW_MSG(bt::disturbed_profile(x, {1}, s), biotill::InputError, "along_axis must be 0 (x) or 1 (y)");
  s = longitudinal();
  s.bins = 0;
  EXPECT_THROW_MSG(bt::disturbed_profile(x, {1}, s), biotill::InputError, "bins must be >= 1");
}
