#include <vector>

#include <gtest/gtest.h>

#include "biotill/common/error.hpp"
#include "biotill/tillage/resistance.hpp"
#include "expect_error.hpp"

namespace bt = biotill::tillage;
using biotill::dem::Vec3;

TEST(TillageResistance, Seed002SignConvention) {
  // World: x forward, z up, blade on the −y side of the roller centre, so
  // "inward" is +y. Soil pushes the blade forward 3 N, up 5 N, inward 4 N.
  const bt::ResistanceFrame fr{{1, 0, 0}, {0, 0, 1}, {0, 1, 0}};
  const auto r = bt::three_axis_resistance({{3, 4, 5}, {-1, -2, -7}}, fr);
  EXPECT_DOUBLE_EQ(r.horizontal_N[0], 3);
  EXPECT_DOUBLE_EQ(r.vertical_N[0], -5);  // upward force = negative vertical resistance
  EXPECT_DOUBLE_EQ(r.lateral_N[0], 4);
  EXPECT_DOUBLE_EQ(r.horizontal_N[1], -1);
  EXPECT_DOUBLE_EQ(r.vertical_N[1], 7);
  EXPECT_DOUBLE_EQ(r.lateral_N[1], -2);
  // Frame vectors need not be unit length.
  const bt::ResistanceFrame scaled{{2, 0, 0}, {0, 0, 3}, {0, -5, 0}};
  const auto s = bt::three_axis_resistance({{3, 4, 5}}, scaled);
  EXPECT_DOUBLE_EQ(s.lateral_N[0], -4);
}

TEST(TillageResistance, WindowStats) {
  const std::vector<double> t = {0.0, 0.1, 0.2, 0.3};
  const std::vector<Vec3> F = {{100, 0, 0}, {2, 1, -4}, {4, -3, 2}, {6, 5, -10}};
  const auto s = bt::three_axis_stats(t, F, {}, {0.05, 0.3});
  EXPECT_EQ(s.samples, 3u);
  EXPECT_DOUBLE_EQ(s.horizontal.mean_N, 4);
  EXPECT_DOUBLE_EQ(s.horizontal.max_N, 6);
  EXPECT_DOUBLE_EQ(s.vertical.mean_N, 4);  // −(−4 + 2 − 10)/3
  EXPECT_DOUBLE_EQ(s.vertical.min_N, -2);
  EXPECT_DOUBLE_EQ(s.vertical.peak_abs_N, 10);
  EXPECT_DOUBLE_EQ(s.lateral.min_N, -3);
  EXPECT_DOUBLE_EQ(s.lateral.peak_abs_N, 5);
}

TEST(TillageResistance, BadInputNamesTheProblem) {
  const bt::ResistanceFrame skew{{1, 0, 0}, {1, 0, 1}, {0, 1, 0}};
  EXPECT_THROW_MSG(bt::three_axis_resistance({{1, 2, 3}}, skew), biotill::InputError,
                   "'forward' and 'up' are not orthogonal");
  const bt::ResistanceFrame zero{{0, 0, 0}, {0, 0, 1}, {0, 1, 0}};
  EXPECT_THROW_MSG(bt::three_axis_resistance({{1, 2, 3}}, zero), biotill::InputError, "'forward' must be");
  EXPECT_THROW_MSG(bt::three_axis_resistance({}, {}), biotill::InputError, "force_on_blade_N is empty");
  EXPECT_THROW_MSG(bt::three_axis_stats({0.0}, {{1, 2, 3}, {1, 2, 3}}, {}, {0, 1}), biotill::InputError,
                   "t_s has 1 entries but force series force_on_blade_N has 2");
  EXPECT_THROW_MSG(bt::three_axis_stats({0.0}, {{1, 2, 3}}, {}, {1, 1}), biotill::InputError,
                   "zero or negative length");
}
