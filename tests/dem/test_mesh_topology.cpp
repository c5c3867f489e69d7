// Mesh edge topology (mesh_topology.hpp) and the Archard wear constant of
// seed 002 eqs 16-22 (archard.hpp), with the paper's numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "biotill/common/error.hpp"
#include "biotill/dem/archard.hpp"
#include "biotill/dem/mesh_topology.hpp"
#include "helpers.hpp"

using namespace dem_test;

TEST(DemMeshTopology, ClosedTetrahedronAndCube) {
  const auto tet = mesh_topology(std::vector<std::array<int, 3>>{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}});
  EXPECT_TRUE(tet.closed);
  EXPECT_TRUE(tet.manifold);
  EXPECT_EQ(tet.num_edges, 6);
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) v.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  const MeshWall cube(v, {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}}, 0);
  const auto c = mesh_topology(cube);
  EXPECT_TRUE(c.closed);
  EXPECT_TRUE(c.manifold);
  EXPECT_EQ(c.num_edges, 18);  // 12 cube edges + 6 face diagonals
  EXPECT_TRUE(c.boundary.empty());
}

TEST(DemMeshTopology, OpenPlateHasBoundaryEdges) {
  const auto t = mesh_topology(floor_mesh(0.02, 2, 0));  // 3 x 3 nodes
  EXPECT_FALSE(t.closed);
  EXPECT_TRUE(t.manifold);
  EXPECT_EQ(t.boundary.size(), 8u);  // 2 per side
  EXPECT_EQ(t.num_edges, 16);        // 12 grid edges + 4 diagonals
  EXPECT_EQ(t.boundary[0].a, 0);
  EXPECT_EQ(t.boundary[0].b, 1);
}

TEST(DemMeshTopology, FinIsNonManifold) {
  // Square 0-1-2-3 plus a fin on its diagonal 0-2 (three triangles on one edge).
  const MeshWall fin({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}},
                     {{0, 1, 2}, {0, 2, 3}, {0, 2, 4}}, 0);
  const auto t = mesh_topology(fin);
  EXPECT_FALSE(t.manifold);
  ASSERT_EQ(t.non_manifold.size(), 1u);
  EXPECT_EQ(t.non_manifold[0].a, 0);
  EXPECT_EQ(t.non_manifold[0].b, 2);
  EXPECT_EQ(t.non_manifold[0].triangles, 3);
  EXPECT_FALSE(t.closed);
}

TEST(DemArchard, EquationEighteenIsPhiA0OverFn) {
  // Eq 11 with A_0 (eq 16) and the Hertz force (eq 17, delta^(3/2)) computed
  // independently: alpha_s does not depend on R_p.
  const double phi = 0.84, Es = 2e9;
  for (double x : {1e-4, 0.01, 0.3}) {
    for (double Rp : {2.5e-3, 5e-3}) {
      const double d = x * Rp, s = std::sqrt(x);
      const double A0 = (std::asin(s) - s + std::pow(x, 1.5)) * Rp * Rp;
      const double Fn = 4.0 / 3 * Es * std::sqrt(Rp) * std::pow(d, 1.5);
      EXPECT_NEAR(archard_wear_constant_from_ratio(x, phi, Es), phi * A0 / Fn, 1e-12 * phi * A0 / Fn);
    }
  }
  // Small-indentation limit: asin s - s + s^3 -> (7/6) s^3, alpha E* -> 3 phi 7/24 = 0.735.
  EXPECT_NEAR(archard_wear_constant_from_ratio(1e-8, phi, Es) * Es, 0.735, 1e-6);
  // x -> 1: 3 phi (pi/2) / 4 = 0.9896: alpha E* lies in [0.735, 0.99] for every valid x.
  EXPECT_NEAR(archard_wear_constant_from_ratio(1 - 1e-12, phi, Es) * Es, 3 * phi * M_PI / 8, 1e-5);
  EXPECT_THROW(archard_wear_constant_from_ratio(1.2, phi, Es), biotill::InputError);
  EXPECT_DOUBLE_EQ(archard_overlap_ratio(4.2e8, 1e11), std::pow(M_PI * 4.2e8 / 6e11, 2));
  EXPECT_DOUBLE_EQ(archard_overlap_ratio(4.2e8, 1e11, true), M_PI * 4.2e8 / 6e11);
}

TEST(DemArchard, PaperTableOneGivesNoValidIndentation) {
  // Seed 002 Table 1: soil G = 56 MPa, nu = 0.35; 65Mn G = 78 600 MPa, nu = 0.28;
  // quartz hardness H_e = 4.2e8 Pa. E* of soil on blade = 172.17 MPa, so
  // delta/R = pi H / (6 E*) = 1.277 (as printed) or 1.631 (squared): > 1,
  // eq 18 is undefined and the paper's alpha_s = 1.4e-7 cannot come from it.
  const Material s{"soil", 1600, 2 * 56e6 * 1.35, 0.35}, b{"65Mn", 7850, 2 * 78600e6 * 1.28, 0.28};
  const double Es = effective_youngs(s, b);
  EXPECT_NEAR(Es, 172.17e6, 0.01e6);
  EXPECT_NEAR(archard_overlap_ratio(4.2e8, Es, true), 1.2773, 1e-4);
  EXPECT_THROW(archard_wear_constant(4.2e8, 0.84, Es), biotill::InputError);
  EXPECT_THROW(archard_wear_constant(4.2e8, 0.84, Es, true), biotill::InputError);
  // 1.4e-7 read as 1/Pa needs E* = 0.735..0.99 / 1.4e-7 = 5.3..7.1 MPa, where
  // delta/R = pi H/(6E*) > 30: no E* reproduces it in SI; in mm^2/N (1.4e-13 1/Pa)
  // it needs E* = 5.3..7.1 TPa.
  EXPECT_GT(archard_overlap_ratio(4.2e8, 0.99 / 1.4e-7, true), 30.0);
}
