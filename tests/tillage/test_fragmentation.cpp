#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "biotill/common/error.hpp"
#include "biotill/tillage/fragmentation.hpp"
#include "expect_error.hpp"

namespace bt = biotill::tillage;
using biotill::dem::Vec3;

namespace {

// 4 mm spheres. A: ids 10–12, a touching row of 3 (1 g each).
// B: ids 20–39, a row of 20 (1 g each). C: id 50 alone (5 g), tied to B by a
// broken bond.
struct Bed {
  std::vector<std::int64_t> id;
  std::vector<Vec3> x;
  std::vector<double> r, m;
  std::vector<bt::BondLink> bonds;
};
Bed clusters() {
  Bed b;
  auto add = [&](std::int64_t id, Vec3 p, double mass) {
    b.id.push_back(id);
    b.x.push_back(p);
    b.r.push_back(0.002);
    b.m.push_back(mass);
  };
  for (int i = 0; i < 3; ++i) add(10 + i, {i * 0.004, 0, 0}, 0.001);
  for (int i = 0; i < 20; ++i) add(20 + i, {i * 0.004, 0.1, 0}, 0.001);
  add(50, {0, 0.2, 0}, 0.005);
  b.bonds = {{10, 11, true}, {12, 11, true}, {50, 39, false}};
  for (int i = 0; i < 19; ++i) b.bonds.push_back({20 + i, 21 + i, true});
  return b;
}

}  // namespace

TEST(TillageFragmentation, EquivalentDiameter) {
  const Bed b = clusters();
  const auto f = bt::fragmentation(b.id, b.x, b.r, b.m, b.bonds);
  ASSERT_EQ(f.aggregates.size(), 3u);
  EXPECT_EQ(f.aggregates[0].particles, 3u);
  EXPECT_NEAR(f.aggregates[0].size_m, 0.004 * std::cbrt(3.0), 1e-15);  // 5.77 mm ≤ 10 mm
  EXPECT_NEAR(f.aggregates[1].size_m, 0.004 * std::cbrt(20.0), 1e-15);  // 10.86 mm > 10 mm
  EXPECT_NEAR(f.aggregates[2].size_m, 0.004, 1e-15);
  EXPECT_NEAR(f.total_mass_kg, 0.028, 1e-15);
  EXPECT_NEAR(f.fine_mass_kg, 0.008, 1e-15);  // A + C
  EXPECT_NEAR(f.fine_mass_fraction, 0.008 / 0.028, 1e-14);
}

TEST(TillageFragmentation, MaxExtentIsStricter) {
  const Bed b = clusters();
  const auto f = bt::fragmentation(b.id, b.x, b.r, b.m, b.bonds, 0.010, bt::AggregateSize::kMaxExtent);
  EXPECT_NEAR(f.aggregates[0].size_m, 0.012, 1e-15);  // 8 mm centre span + 2 radii
  EXPECT_NEAR(f.aggregates[1].size_m, 0.080, 1e-15);
  EXPECT_FALSE(f.aggregates[1].size_is_lower_bound);
  EXPECT_NEAR(f.fine_mass_fraction, 0.005 / 0.028, 1e-14);  // C only
  // With the bond to C intact, C joins B and nothing is fine.
  Bed joined = b;
  joined.bonds[2].intact = true;
  const auto g = bt::fragmentation(joined.id, joined.x, joined.r, joined.m, joined.bonds, 0.010,
                                   bt::AggregateSize::kMaxExtent);
  EXPECT_EQ(g.aggregates.size(), 2u);
  EXPECT_EQ(g.fine_mass_fraction, 0.0);
}

TEST(TillageFragmentation, LargeAggregateUsesBoundingBoxBound) {
  std::vector<std::int64_t> id;
  std::vector<Vec3> x;
  std::vector<double> r, m;
  std::vector<bt::BondLink> bonds;
  for (int i = 0; i < 2500; ++i) {
    id.push_back(i);
    x.push_back({i * 0.004, 0, 0});
    r.push_back(0.002);
    m.push_back(0.001);
    if (i > 0) bonds.push_back({i - 1, i, true});
  }
  const auto f = bt::fragmentation(id, x, r, m, bonds, 0.010, bt::AggregateSize::kMaxExtent);
  ASSERT_EQ(f.aggregates.size(), 1u);
  EXPECT_TRUE(f.aggregates[0].size_is_lower_bound);
  EXPECT_NEAR(f.aggregates[0].size_m, 2499 * 0.004 + 0.004, 1e-12);
  EXPECT_EQ(f.fine_mass_fraction, 0.0);
}

TEST(TillageFragmentation, BadInputNamesTheProblem) {
  Bed b = clusters();
  b.bonds.push_back({10, 99, true});
  EXPECT_THROW_MSG(bt::fragmentation(b.id, b.x, b.r, b.m, b.bonds), biotill::InputError,
                   "bond 22 names unknown particle id 99");
  b = clusters();
  b.id[1] = 10;
  EXPECT_THROW_MSG(bt::fragmentation(b.id, b.x, b.r, b.m, b.bonds), biotill::InputError, "particle id 10 appears twice");
  b = clusters();
  b.m.pop_back();
  EXPECT_THROW_MSG(bt::fragmentation(b.id, b.x, b.r, b.m, b.bonds), biotill::InputError,
                   "mass_kg has 23 entries but particle ids has 24");
  b = clusters();
  b.r[0] = 0;
  EXPECT_THROW_MSG(bt::fragmentation(b.id, b.x, b.r, b.m, b.bonds), biotill::InputError, "radius_m of particle id 10");
  EXPECT_THROW_MSG(bt::fragmentation({}, {}, {}, {}, {}), biotill::InputError, "particle ids is empty");
}
