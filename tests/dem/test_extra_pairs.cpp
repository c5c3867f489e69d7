// Extra pairs (simulation_extra_pairs.cpp): between rebuilds, the pairs in
// reach that the neighbour list misses are found and computed apart. A bed
// at rest crossed by a few fast spheres: the same trajectory as rebuilding
// at the first missing pair (to round-off, before the bed's chaos amplifies
// the last bits), far fewer rebuilds, bitwise the same on 1 and 2 threads,
// and a checkpoint taken while extra pairs are live resumes bitwise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "biotill/common/error.hpp"
#include "helpers.hpp"

using namespace dem_test;

namespace {
// 12 x 12 x 5 spheres (r = 2 mm, 0.2 mm apart, no gravity) and 4 spheres
// shot through them at 8 m/s: the skin is 1 mm, so a rebuild at the first
// missing pair comes every few dozen steps.
Simulation projectile_bed(int threads, bool extra_pairs, double margin = SimulationConfig{}.extra_pair_margin) {
  SimulationConfig c;
  c.extra_pair_margin = margin;
  c.dt = 4e-6;
  c.gravity = {0, 0, 0};
  c.threads = threads;
  c.reorder_every = 0;
  c.extra_pairs = extra_pairs;
  Simulation sim(table(cohesive_spec(true)), c);
  sim.add_box({0, 0, 0}, {0.07, 0.06, 0.03}, 0);
  const double a = 4.2e-3;
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i) sim.add_sphere({0.012 + a * i, 0.006 + a * j, 0.005 + a * k}, 2e-3, 0);
  for (int p = 0; p < 4; ++p)
    sim.add_sphere({0.004, 0.006 + a * (2 + 2.5 * p) + 0.3e-3, 0.005 + a * (1 + p % 3) + 0.2e-3}, 2e-3, 0,
                   {8.0, 0.3 * p, 0});
  return sim;
}

std::vector<double> run(Simulation& sim, long steps) {
  sim.run(steps);
  return state_by_id(sim);
}

double max_position_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t k = 0; k + 2 < a.size(); k += 9)
    for (std::size_t c = 0; c < 3; ++c) d = std::max(d, std::abs(a[k + c] - b[k + c]));
  return d;
}
}  // namespace

TEST(DemExtraPairs, SameTrajectoryAsRebuildingWithFarFewerRebuilds) {
  Simulation classic = projectile_bed(1, false), extra = projectile_bed(1, true);
  const auto a = run(classic, 1500), b = run(extra, 1500);
  ASSERT_EQ(a.size(), b.size());
  const double d = max_position_difference(a, b);
  char txt[32];
  std::snprintf(txt, sizeof txt, "%.3g", d);
  RecordProperty("max_position_difference_m", txt);
  RecordProperty("rebuilds_classic", std::to_string(classic.num_rebuilds()));
  RecordProperty("rebuilds_extra", std::to_string(extra.num_rebuilds()));
  EXPECT_LT(d, 1e-12);  // positions ~0.05 m: agreement to ~1e-11 relative
  EXPECT_EQ(classic.num_contacts(), extra.num_contacts());
  EXPECT_GT(classic.num_rebuilds(), 8);           // the projectiles needed new pairs often
  EXPECT_LE(3 * extra.num_rebuilds(), classic.num_rebuilds());
  // The projectiles really hit the bed (momentum went into it).
  double moved = 0;
  for (std::size_t k = 0; k + 8 < 720 * 9; k += 9) moved = std::max(moved, std::abs(b[k + 3]));
  EXPECT_GT(moved, 0.1);
}

TEST(DemExtraPairs, OneAndTwoThreadsBitwiseIdentical) {
  Simulation s1 = projectile_bed(1, true), s2 = projectile_bed(2, true);
  const auto a = run(s1, 1200), b = run(s2, 1200);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_EQ(s1.num_rebuilds(), s2.num_rebuilds());
}

TEST(DemExtraPairs, CheckpointWithExtraPairsResumesBitwise) {
  // Checkpoint at the first step after 300 with live extra pairs.
  Simulation first = projectile_bed(1, true);
  first.run(300);
  while (first.num_extra_pairs() == 0 && first.steps_done() < 1500) first.step();
  ASSERT_GT(first.num_extra_pairs(), 0u);
  const long k = first.steps_done();
  std::stringstream buf;
  first.save_state(buf);
  Simulation whole = projectile_bed(1, true);
  const auto ref = run(whole, k + 400);
  Simulation resumed = projectile_bed(2, true);
  resumed.load_state(buf, "extra-pairs checkpoint");
  EXPECT_EQ(resumed.num_extra_pairs(), first.num_extra_pairs());
  const auto got = run(resumed, 400);
  ASSERT_EQ(ref.size(), got.size());
  EXPECT_EQ(std::memcmp(ref.data(), got.data(), ref.size() * sizeof(double)), 0);
  EXPECT_EQ(resumed.num_rebuilds(), whole.num_rebuilds());
}

TEST(DemExtraPairs, CandidateMarginGivesBitwiseTheForcesOfSearchingEveryStep) {
  // Margin 0 searches every fast particle on every step; with a margin the
  // candidates are a superset, searched again only after a quarter margin.
  Simulation every = projectile_bed(1, true, 0.0);
  const auto ref = run(every, 1500);
  ASSERT_GT(every.num_extra_searches(), 0);
  for (double margin : {0.5, 1.0, 2.0}) {
    Simulation cand = projectile_bed(2, true, margin);
    const auto got = run(cand, 1500);
    ASSERT_EQ(ref.size(), got.size());
    EXPECT_EQ(std::memcmp(ref.data(), got.data(), ref.size() * sizeof(double)), 0) << "margin " << margin;
    EXPECT_EQ(cand.num_rebuilds(), every.num_rebuilds()) << "margin " << margin;
    EXPECT_EQ(cand.num_contacts(), every.num_contacts()) << "margin " << margin;
    EXPECT_GE(cand.num_extra_pairs(), every.num_extra_pairs()) << "margin " << margin;
    RecordProperty("searches_margin_" + std::to_string(int(10 * margin)), std::to_string(cand.num_extra_searches()));
    if (margin >= 1.0) EXPECT_LT(2 * cand.num_extra_searches(), every.num_extra_searches()) << "margin " << margin;
  }
  RecordProperty("searches_every_step", std::to_string(every.num_extra_searches()));
}

TEST(DemExtraPairs, MarginOutsideZeroToTwoSkinsIsRefused) {
  for (double bad : {-0.1, 2.5}) {
    SimulationConfig c;
    c.extra_pair_margin = bad;
    try {
      Simulation sim(table(cohesive_spec(true)), c);
      ADD_FAILURE() << "margin " << bad << " accepted";
    } catch (const biotill::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("extra_pair_margin"), std::string::npos) << e.what();
    }
  }
}
