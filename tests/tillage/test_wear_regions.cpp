#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "biotill/common/error.hpp"
#include "biotill/tillage/wear_regions.hpp"
#include "expect_error.hpp"

namespace bt = biotill::tillage;

TEST(TillageWearRegions, SumsAndFractions) {
  const std::vector<double> w = {1e-9, 2e-9, 3e-9, 4e-9, 0.0};
  const std::vector<std::string> l = {"side_cutting_edge", "bending_zone", "sidelong_edge", "sidelong_edge", "body"};
  const auto r = bt::wear_by_region(w, l);
  EXPECT_NEAR(r.total_m3, 1e-8, 1e-24);
  EXPECT_NEAR(r.volume_m3[static_cast<int>(bt::BladeRegion::kSidelongEdge)], 7e-9, 1e-24);
  EXPECT_TRUE(r.fractions_defined);
  EXPECT_NEAR(r.fraction[0], 0.1, 1e-15);
  EXPECT_NEAR(r.fraction[1], 0.2, 1e-15);
  EXPECT_NEAR(r.fraction[2], 0.7, 1e-15);
  EXPECT_EQ(r.fraction[3], 0.0);
}

TEST(TillageWearRegions, NoWearLeavesFractionsUndefined) {
  const auto r = bt::wear_by_region({0.0, 0.0}, {"body", "bending_zone"});
  EXPECT_FALSE(r.fractions_defined);
  EXPECT_EQ(r.total_m3, 0.0);
}

TEST(TillageWearRegions, BadInputNamesTheProblem) {
  EXPECT_THROW_MSG(bt::wear_by_region({1e-9, 1e-9}, {"body", "tip"}), biotill::InputError,
                   "triangle 1: unknown blade region 'tip'; expected one of side_cutting_edge");
  EXPECT_THROW_MSG(bt::wear_by_region({-1e-9}, {"body"}), biotill::InputError, "triangle 0 has wear -1e-09");
  EXPECT_THROW_MSG(bt::wear_by_region({1e-9}, {}), biotill::InputError,
                   "wear_m3 has 1 entries but triangle region labels has 0");
  EXPECT_THROW_MSG(bt::wear_by_region({}, {}), biotill::InputError, "wear_m3 is empty");
  EXPECT_EQ(bt::parse_region("bending_zone"), bt::BladeRegion::kBendingZone);
}
