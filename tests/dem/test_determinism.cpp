// Bitwise identical trajectories on 1 and 2 threads (pair-buffer forces,
// fixed-order reductions), through rebuilds and Morton reorderings.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "helpers.hpp"

using namespace dem_test;

namespace {
struct BedRun {
  std::vector<double> state;
  long rebuilds = 0, wall_searches = 0;
};

BedRun run_bed_with(int threads, int reorder_every, bool classic_rebuild, bool extra_pairs = false) {
  const ContactModelSpec s = cohesive_spec(true);
  SimulationConfig c;
  c.dt = 4e-6;
  c.threads = threads;
  c.reorder_every = reorder_every;
  c.classic_rebuild_test = classic_rebuild;
  c.extra_pairs = extra_pairs;
  Simulation sim(table(s), c);
  sim.add_box({0, 0, 0}, {0.06, 0.06, 0.2}, 0);
  MeshWall f = floor_mesh(0.03, 3, 0, 0.002);
  f.set_rotation({0.03, 0.03, 0}, {0, 0, 1}, [](double) { return 3.0; });
  sim.add_mesh(std::move(f));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i)
        sim.add_sphere({0.004 + 0.0045 * i, 0.004 + 0.0045 * j, 0.006 + 0.0045 * k},
                       2e-3 * (1 + 0.05 * u(rng)), 0, {0.2 * u(rng), 0.2 * u(rng), -0.8 + 0.2 * u(rng)});
  sim.run(1500);
  EXPECT_GT(sim.num_rebuilds(), 2);
  std::vector<double> out = state_by_id(sim);
  const Vec3 fm = sim.mesh(0).force(), tm = sim.mesh(0).torque_about_pivot();
  for (double q : {fm.x, fm.y, fm.z, tm.x, tm.y, tm.z, sim.plane_force(4).z}) out.push_back(q);
  return {out, sim.num_rebuilds(), sim.num_wall_searches()};
}

// With extra pairs (the default), as the engine runs.
std::vector<double> run_bed(int threads) { return run_bed_with(threads, 2, false, true).state; }
}  // namespace

// Keeping the pair list while no unlisted pair is in reach (and searching
// wall candidates on their own) changes only when lists are rebuilt: without
// Morton reordering the trajectory is bitwise that of the classic
// 2 d_max > skin rule, with fewer rebuilds (extra pairs off: they change the
// summation order; test_extra_pairs.cpp).
TEST(DemDeterminism, ListKeptUntilAPairComesIntoReachSameTrajectory) {
  const BedRun classic = run_bed_with(1, 0, true);
  const BedRun kept = run_bed_with(1, 0, false);
  ASSERT_EQ(classic.state.size(), kept.state.size());
  EXPECT_EQ(std::memcmp(classic.state.data(), kept.state.data(), kept.state.size() * sizeof(double)), 0);
  EXPECT_LT(kept.rebuilds, classic.rebuilds);
  EXPECT_GE(kept.wall_searches, kept.rebuilds);
}

TEST(DemDeterminism, OneAndTwoThreadsBitwiseIdentical) {
  const auto a = run_bed(1);
  const auto b = run_bed(2);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_LT(a.back(), 0.0);            // the floor plane really carried load
  EXPECT_LT(a[a.size() - 5], 0.0);     // and so did the rotating mesh (F_z)
}
