#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "biotill/common/error.hpp"
#include "biotill/tillage/mixing.hpp"
#include "expect_error.hpp"

namespace bt = biotill::tillage;
using biotill::dem::Vec3;

namespace {

// 4 zones of 20 mm, each a 10 × 10 × 10 lattice (1000 particles), labelled
// by zone; sub-domains are the zones themselves.
constexpr int kZones = 4, kPerSide = 10;
const std::vector<double> kEdges = {-0.08, -0.06, -0.04, -0.02, 0.0};

void layered_bed(std::vector<Vec3>& x, std::vector<int>& type) {
  for (int z = 0; z < kZones; ++z)
    for (int i = 0; i < kPerSide; ++i)
      for (int j = 0; j < kPerSide; ++j)
        for (int k = 0; k < kPerSide; ++k) {
          x.push_back({i * 0.002, j * 0.002, -0.08 + z * 0.02 + (k + 0.5) * 0.002});
          type.push_back(z);
        }
}

}  // namespace

TEST(TillageMixing, UntouchedLayeredBedIsUnmixed) {
  std::vector<Vec3> x;
  std::vector<int> type;
  layered_bed(x, type);
  const auto m = bt::mixing_index(x, type, kZones, kEdges);
  ASSERT_EQ(m.subdomains.size(), 4u);
  for (const auto& s : m.subdomains) {
    EXPECT_EQ(s.particles, 1000u);
    EXPECT_EQ(s.smi, 0.0);
  }
  EXPECT_EQ(m.omi, 0.0);
  EXPECT_DOUBLE_EQ(m.subdomains[2].fraction[2], 1.0);
}

TEST(TillageMixing, ShuffledBedIsNearlyFullyMixed) {
  std::vector<Vec3> x;
  std::vector<int> type;
  layered_bed(x, type);
  // Fisher–Yates with a seeded mt19937 (its output is fixed by the standard).
  std::mt19937 rng(12345);
  for (std::size_t i = type.size() - 1; i > 0; --i) {
    const std::size_t j = rng() % (i + 1);
    std::swap(type[i], type[j]);
  }
  const auto m = bt::mixing_index(x, type, kZones, kEdges);
  // Random labels: 2N·ln Q·(1 − SMI) = 2N·(ln Q − H) → χ²(Q − 1) for N
  // particles in a sub-domain (G-test), so at the 99.99 % quantile of χ²(3),
  // 21.108, 1 − SMI ≤ 21.108 / (2·1000·ln 4) = 0.0076.
  const double tol = 21.108 / (2 * 1000 * std::log(4.0));
  for (const auto& s : m.subdomains) {
    EXPECT_GT(s.smi, 1 - tol);
    EXPECT_LE(s.smi, 1.0);
  }
  EXPECT_GT(m.omi, 1 - tol);
  EXPECT_LT(m.omi, 1.0);  // finite samples are never perfectly even in all four
}

TEST(TillageMixing, HandComputedTwoZoneExample) {
  // Sub-domain [0, 1): 3 of type 0, 1 of type 1; [1, 2] (top edge closed):
  // 1 and 1. One particle above the top edge (thrown) is left out.
  const std::vector<Vec3> x = {{0, 0, 0.1}, {0, 0, 0.2}, {0, 0, 0.3}, {0, 0, 0.4},
                               {0, 0, 1.1}, {0, 0, 2.0}, {0, 0, 2.5}};
  const std::vector<int> type = {0, 0, 0, 1, 0, 1, 1};
  const auto m = bt::mixing_index(x, type, 2, {0.0, 1.0, 2.0});
  // SMI_1 = −(¾ ln ¾ + ¼ ln ¼)/ln 2 = 0.811278124459133; SMI_2 = 1.
  EXPECT_NEAR(m.subdomains[0].smi, 0.811278124459133, 1e-14);
  EXPECT_NEAR(m.subdomains[1].smi, 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(m.subdomains[0].fraction[1], 0.25);
  EXPECT_EQ(m.subdomains[1].particles, 2u);
  EXPECT_EQ(m.particles_used, 6u);
  // Particle-weighted: OMI = (4·0.811278 + 2·1)/6 (the plain mean would be 0.9056).
  EXPECT_NEAR(m.omi, 0.874185416306089, 1e-14);
}

TEST(TillageMixing, BadInputNamesTheProblem) {
  const std::vector<Vec3> x = {{0, 0, 0.5}};
  EXPECT_THROW_MSG(bt::mixing_index(x, {2}, 2, {0, 1}), biotill::InputError, "particle 0 has zone label 2");
  EXPECT_THROW_MSG(bt::mixing_index(x, {0}, 1, {0, 1}), biotill::InputError, "needs >= 2 particle types");
  EXPECT_THROW_MSG(bt::mixing_index(x, {0}, 2, {0, 1, 1}), biotill::InputError, "z_edges_m must ascend");
  EXPECT_THROW_MSG(bt::mixing_index(x, {0}, 2, {2, 3}), biotill::InputError, "no particle lies in the sub-domains");
  EXPECT_THROW_MSG(bt::mixing_index(x, {0, 1}, 2, {0, 1}), biotill::InputError, "zone labels type has 2");
}
