// Blade-region classification (blade_regions.hpp) on a flat plate (known
// answer: broad faces body, rim faces side cutting edge) and on the IT245
// DEM mesh (all four seed 002 regions present, in the expected places).
#include <gtest/gtest.h>

#include <map>

#include "biotill/common/error.hpp"
#include "biotill/tillage/blade_regions.hpp"
#include "biotill/tillage/rotary.hpp"

using namespace biotill;
using namespace biotill::tillage;

namespace {
// Axis-aligned box [0,a]x[0,b]x[0,c] (mm), 12 outward triangles.
geometry::TriMesh box(double a, double b, double c) {
  geometry::TriMesh m;
  m.vertices = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}, {0, 0, c}, {a, 0, c}, {a, b, c}, {0, b, c}};
  m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  return m;
}
}  // namespace

TEST(TillageBladeRegions, FlatPlateHasBodyFacesAndCuttingEdges) {
  // 100 x 6 x 60 mm plate, thin along y (the side plate of a blade).
  const auto labels = classify_blade_regions(box(100, 6, 60));
  ASSERT_EQ(labels.size(), 12u);
  // Faces y = 0 (triangles 4, 5) and y = 6 (8, 9) are the broad faces.
  EXPECT_EQ(labels[4], "body");
  EXPECT_EQ(labels[5], "body");
  EXPECT_EQ(labels[8], "body");
  EXPECT_EQ(labels[9], "body");
  for (int t : {0, 1, 2, 3, 6, 7, 10, 11}) EXPECT_EQ(labels[t], "side_cutting_edge") << t;
}

TEST(TillageBladeRegions, It245HasTheFourRegionsOfSeed002) {
  const geometry::TriMesh m = blade_mesh("it245", dem_blade_settings());
  const auto labels = classify_blade_regions(m);
  std::map<std::string, int> count;
  for (const auto& l : labels) ++count[l];
  EXPECT_GT(count["body"], 0);
  EXPECT_GT(count["side_cutting_edge"], 0);
  EXPECT_GT(count["bending_zone"], 0);
  EXPECT_GT(count["sidelong_edge"], 0);
  // The bend is farther from the mounting plane (|y| larger) than the side
  // cutting edge: the tip part is bent along the shaft.
  auto mean_abs_y = [&](const std::string& label) {
    double s = 0;
    int n = 0;
    for (std::size_t t = 0; t < labels.size(); ++t) {
      if (labels[t] != label) continue;
      for (int k = 0; k < 3; ++k) s += std::abs(m.vertices[m.triangles[t][k]][1]);
      n += 3;
    }
    return s / n;
  };
  EXPECT_GT(mean_abs_y("sidelong_edge"), mean_abs_y("side_cutting_edge"));
  EXPECT_GT(mean_abs_y("bending_zone"), mean_abs_y("side_cutting_edge"));
}

TEST(TillageBladeRegions, BadInput) {
  EXPECT_THROW(classify_blade_regions(geometry::TriMesh{}), InputError);
  BladeRegionOptions o;
  o.bend_margin_deg = 0;
  EXPECT_THROW(classify_blade_regions(box(10, 1, 10), o), InputError);
}
