// Cell-list half neighbour list vs brute force; history carried across a
// rebuild with Morton reordering, matched by ids with orientation flips.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "biotill/dem/neighbor_list.hpp"

using namespace biotill::dem;

namespace {
Particles cloud(int n, unsigned seed) {
  Particles p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 0.05), r(1.5e-3, 2.5e-3);
  for (int i = 0; i < n; ++i) p.add(i, {u(rng), u(rng), u(rng)}, {}, {}, r(rng), 0, 2600);
  return p;
}
}  // namespace

TEST(DemNeighbor, MatchesBruteForce) {
  const Particles p = cloud(2000, 3);
  const double extra = 4e-4;
  NeighborList nl;
  nl.build(p, extra, 2);
  std::set<std::pair<int, int>> got, want;
  for (int i = 0; i < int(p.size()); ++i)
    for (int k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      EXPECT_GT(nl.j[k], i);
      got.insert({i, nl.j[k]});
    }
  for (int i = 0; i < int(p.size()); ++i)
    for (int j = i + 1; j < int(p.size()); ++j) {
      const double c = p.radius[i] + p.radius[j] + extra;
      if (norm2(p.x[i] - p.x[j]) < c * c) want.insert({i, j});
    }
  EXPECT_EQ(got, want);
  EXPECT_GT(want.size(), 100u);
  // Transposed index: every entry in its own slot, within its partner's
  // range, and in ascending entry order there.
  std::vector<int> entry_at(nl.num_pairs(), -1);
  for (int k = 0; k < int(nl.num_pairs()); ++k) {
    const int q = nl.t_pos[k], jj = nl.j[k];
    ASSERT_TRUE(q >= 0 && q < int(nl.num_pairs()));
    EXPECT_EQ(entry_at[q], -1);
    entry_at[q] = k;
    EXPECT_GE(q, nl.t_offset[jj]);
    EXPECT_LT(q, nl.t_offset[jj + 1]);
  }
  for (int i = 0; i < int(p.size()); ++i)
    for (int q = nl.t_offset[i] + 1; q < nl.t_offset[i + 1]; ++q) EXPECT_LT(entry_at[q - 1], entry_at[q]);
}

TEST(DemNeighbor, HistorySurvivesReorderAndRebuild) {
  Particles p = cloud(500, 5);
  NeighborList nl;
  nl.build(p, 4e-4, 1);
  ASSERT_GT(nl.num_pairs(), 10u);
  // Tag each history with the ids of its pair (shear.x = id_i, shear.y = id_j).
  for (int i = 0; i < int(p.size()); ++i)
    for (int k = nl.offset[i]; k < nl.offset[i + 1]; ++k)
      nl.hist[k] = {{double(p.id[i]), double(p.id[nl.j[k]]), 1.0}, {0, 0, 2.0}, 3.0};
  const auto saved = nl.save_history(p);
  p.permute(NeighborList::morton_order(p, 5e-3));
  nl.build(p, 4e-4, 2);
  nl.restore_history(p, saved);
  int flipped = 0;
  for (int i = 0; i < int(p.size()); ++i)
    for (int k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const ContactHistory& h = nl.hist[k];
      const double a = double(p.id[i]), b = double(p.id[nl.j[k]]);
      ASSERT_EQ(h.plastic, 3.0);
      if (h.shear.z > 0) {  // same orientation as saved
        EXPECT_EQ(h.shear.x, a);
        EXPECT_EQ(h.shear.y, b);
        EXPECT_EQ(h.roll.z, 2.0);
      } else {  // i and j swapped by the reordering: vectors negated
        EXPECT_EQ(-h.shear.x, b);
        EXPECT_EQ(-h.shear.y, a);
        EXPECT_EQ(h.roll.z, -2.0);
        ++flipped;
      }
    }
  EXPECT_GT(flipped, 0);  // the reordering really swapped some pairs
}

// rebuild_keep_history (index carry-over, used by Simulation::rebuild) must
// give the same histories as the id path above: through a reordering, after
// particles moved (pairs appear and vanish), and with a particle appended.
TEST(DemNeighbor, KeepHistoryMatchesIdPath) {
  Particles p = cloud(800, 9);
  NeighborList by_index;
  by_index.build(p, 4e-4, 1);
  for (int i = 0; i < int(p.size()); ++i)
    for (int k = by_index.offset[i]; k < by_index.offset[i + 1]; ++k)
      by_index.hist[k] = {{double(p.id[i]), double(p.id[by_index.j[k]]), 1.0}, {0, 0, 2.0}, 3.0};
  NeighborList by_id = by_index;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-6e-4, 6e-4);
  for (int round = 0; round < 3; ++round) {
    for (auto& x : p.x) x = x + Vec3{u(rng), u(rng), u(rng)};
    if (round == 1) p.add(800, {0.025, 0.025, 0.025}, {}, {}, 2e-3, 0, 2600);
    const auto saved = by_id.save_history(p);
    std::vector<int> order;
    if (round != 1) {  // rounds 0 and 2 reorder, round 1 keeps indices
      order = NeighborList::morton_order(p, 3e-3 * (round + 1));
      p.permute(order);
    }
    by_id.build(p, 4e-4, 2);
    by_id.restore_history(p, saved);
    by_index.rebuild_keep_history(p, 4e-4, 2, round != 1 ? &order : nullptr);
    ASSERT_EQ(by_index.j, by_id.j);
    ASSERT_EQ(by_index.num_pairs(), by_id.num_pairs());
    int carried = 0;
    for (std::size_t k = 0; k < by_id.num_pairs(); ++k) {
      const ContactHistory &a = by_index.hist[k], &b = by_id.hist[k];
      EXPECT_EQ(a.shear.x, b.shear.x);
      EXPECT_EQ(a.shear.y, b.shear.y);
      EXPECT_EQ(a.shear.z, b.shear.z);
      EXPECT_EQ(a.roll.z, b.roll.z);
      EXPECT_EQ(a.plastic, b.plastic);
      carried += b.plastic == 3.0;
    }
    EXPECT_GT(carried, 100);                         // histories really were carried
    EXPECT_LT(carried, int(by_id.num_pairs()));      // and new pairs start from zero
  }
}
