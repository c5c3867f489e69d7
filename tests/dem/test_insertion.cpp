// Insertion: every sphere inside the region, none overlapping (brute force
// check), the asked count or mass reached, a clear error when the region
// cannot hold them, identical output for the same seed.
#include <gtest/gtest.h>

#include <cmath>

#include "biotill/common/error.hpp"
#include "biotill/dem/insertion.hpp"

using namespace biotill::dem;

namespace {
// Smallest gap between any two spheres (negative = overlap), O(n^2).
double min_gap(const std::vector<InsertedSphere>& s) {
  double g = 1e300;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      g = std::min(g, norm(s[i].x - s[j].x) - s[i].radius - s[j].radius);
  return g;
}
InsertionSpec soil_box(long n) {
  InsertionSpec s;
  s.region = Region::box({0, 0, 0}, {0.1, 0.1, 0.1});
  s.size = SizeDistribution::uniform_factor(0.95, 1.05);
  s.nominal_radius = 0.004;
  s.count = n;
  s.seed = 5;
  return s;
}
}  // namespace

TEST(Insertion, RandomBoxNoOverlapAllInsideCountReached) {
  const auto s = soil_box(1000);  // solid fraction 0.27 of 1 litre
  const auto out = insert_spheres(s);
  ASSERT_EQ(out.size(), 1000u);
  for (const auto& p : out) {
    EXPECT_TRUE(s.region.contains(p.x, p.radius));
    EXPECT_GE(p.radius, 0.95 * 0.004);
    EXPECT_LE(p.radius, 1.05 * 0.004);
  }
  EXPECT_GE(min_gap(out), 0.0);
}

TEST(Insertion, CylinderAlongAnyAxis) {
  InsertionSpec s = soil_box(400);
  s.region = validated(Region::cylinder({0.1, 0.2, 0.3}, {1, 1, 0}, 0.04, 0.15), "t");
  const auto out = insert_spheres(s);
  ASSERT_EQ(out.size(), 400u);
  const Vec3 a = (1.0 / std::sqrt(2.0)) * Vec3{1, 1, 0};
  for (const auto& p : out) {
    const Vec3 d = p.x - Vec3{0.1, 0.2, 0.3};
    const double t = dot(d, a);
    EXPECT_GE(t, p.radius - 1e-12);
    EXPECT_LE(t, 0.15 - p.radius + 1e-12);
    EXPECT_LE(norm(d - t * a), 0.04 - p.radius + 1e-12);
  }
  EXPECT_GE(min_gap(out), 0.0);
  EXPECT_NEAR(s.region.volume(), M_PI * 0.04 * 0.04 * 0.15, 1e-15);
}

TEST(Insertion, SameSeedIdenticalOtherSeedDifferent) {
  const auto a = insert_spheres(soil_box(300));
  const auto b = insert_spheres(soil_box(300));
  auto s = soil_box(300);
  s.seed = 6;
  const auto c = insert_spheres(s);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x.x, b[i].x.x);
    EXPECT_EQ(a[i].x.y, b[i].x.y);
    EXPECT_EQ(a[i].x.z, b[i].x.z);
    EXPECT_EQ(a[i].radius, b[i].radius);
  }
  EXPECT_NE(a[0].x.x, c[0].x.x);
}

TEST(Insertion, RegionTooSmallIsAClearError) {
  // 3000 spheres of 8 mm need a solid fraction of 0.80 of 1 litre.
  auto s = soil_box(3000);
  s.what = "insertions[0]";
  try {
    insert_spheres(s);
    FAIL() << "expected InputError";
  } catch (const biotill::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("insertions[0]: the region cannot hold the particles: placed "), std::string::npos) << m;
    EXPECT_NE(m.find("of 3000"), std::string::npos) << m;
    EXPECT_NE(m.find("solid fraction of 0.80"), std::string::npos) << m;
  }
  // A sphere larger than the region.
  auto big = soil_box(1);
  big.nominal_radius = 0.06;
  EXPECT_THROW(insert_spheres(big), biotill::InputError);
}

TEST(Insertion, LatticeFillsSitesOfOneDiameter) {
  auto s = soil_box(0);
  s.placement = InsertionSpec::Placement::lattice;
  // 0.1 m / 8.4 mm = 11 sites per axis: 1331 sites.
  s.count = 1331;
  const auto out = insert_spheres(s);
  ASSERT_EQ(out.size(), 1331u);
  EXPECT_GE(min_gap(out), 0.0);
  // Spacing: the largest sampled diameter.
  double rmax = 0;
  for (const auto& p : out) rmax = std::max(rmax, p.radius);
  EXPECT_LE(rmax, 1.05 * 0.004);
  EXPECT_NEAR(out[1].x.x - out[0].x.x, 2 * rmax, 1e-15);
  EXPECT_NEAR(out[0].x.x, rmax, 1e-15);
  s.count = 1332;
  EXPECT_THROW(insert_spheres(s), biotill::InputError);
}

TEST(Insertion, TargetMassReachedByTheLastParticle) {
  auto s = soil_box(0);
  s.density = 2600;
  s.target_mass = 0.5;  // kg
  const auto out = insert_spheres(s);
  double m = 0;
  for (const auto& p : out) m += 2600 * 4.0 / 3.0 * M_PI * std::pow(p.radius, 3);
  // The sum first reaches the target with the last particle (sampling order
  // differs from placement order, so compare with the heaviest possible one).
  EXPECT_GE(m, 0.5);
  EXPECT_LT(m, 0.5 + 2600 * 4.0 / 3.0 * M_PI * std::pow(1.05 * 0.004, 3));
  EXPECT_EQ(out.size(), sample_radii(s).size());
  EXPECT_GE(min_gap(out), 0.0);
}

TEST(Insertion, AvoidsExistingSpheres) {
  const auto first = insert_spheres(soil_box(400));
  auto s = soil_box(400);
  s.seed = 9;
  const auto second = insert_spheres(s, first);
  std::vector<InsertedSphere> all = first;
  all.insert(all.end(), second.begin(), second.end());
  EXPECT_EQ(all.size(), 800u);
  EXPECT_GE(min_gap(all), 0.0);
}
