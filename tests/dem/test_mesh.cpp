// Triangle-mesh walls (contact-models.md §5): feature ownership, convex
// edge / vertex impacts without double counting, moving meshes. The flat
// floor rebound and the mesh torque are the validation cases
// mesh_floor_rebound and mesh_torque (test_validation.cpp).
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace dem_test;

namespace {
const double R = 4e-3, V = 1.0;
double mass() { return 2600 * 4.0 / 3 * M_PI * R * R * R; }
SimulationConfig cfg() {
  SimulationConfig c;
  c.dt = hertz_contact_time(mass(), R, effective_youngs(soil(), soil()), V) / 2000;
  c.gravity = {0, 0, 0};
  return c;
}
ContactModelSpec spec(double e) {
  ContactModelSpec s;
  s.restitution = e;
  return s;
}
double plane_rebound(double e) {
  Simulation sim(table(spec(e)), cfg());
  sim.add_plane({{0, 0, 0}, {0, 0, 1}, 0, {}});
  sim.add_sphere({0, 0, R + 1e-6}, R, 0, {0, 0, -V});
  return rebound(sim, V);
}
double mesh_rebound(MeshWall m, Vec3 at, double e, int* mc) {
  Simulation sim(table(spec(e)), cfg());
  sim.add_mesh(std::move(m));
  sim.add_sphere(at, R, 0, {0, 0, -V});
  return rebound(sim, V, mc);
}
}  // namespace

TEST(DemMesh, ClosestFeatureRegions) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  EXPECT_EQ(closest_on_triangle({0.2, 0.2, 1}, a, b, c, 1e-8).feature, TriFeature::face);
  EXPECT_EQ(closest_on_triangle({0.5, -1, 1}, a, b, c, 1e-8).feature, TriFeature::edge0);
  EXPECT_EQ(closest_on_triangle({1, 1, 0}, a, b, c, 1e-8).feature, TriFeature::edge1);
  EXPECT_EQ(closest_on_triangle({-1, 0.5, 0}, a, b, c, 1e-8).feature, TriFeature::edge2);
  EXPECT_EQ(closest_on_triangle({-1, -1, 0}, a, b, c, 1e-8).feature, TriFeature::vertex0);
  EXPECT_EQ(closest_on_triangle({2, -0.1, 0}, a, b, c, 1e-8).feature, TriFeature::vertex1);
  EXPECT_EQ(closest_on_triangle({-0.1, 2, 0}, a, b, c, 1e-8).feature, TriFeature::vertex2);
  const TriHit h = closest_on_triangle({0.5, -1, 1}, a, b, c, 1e-8);
  EXPECT_NEAR(h.dist2, 2.0, 1e-14);
  EXPECT_EQ(closest_on_triangle({0.5, 0, 1}, a, b, c, 1e-8).feature, TriFeature::face);  // on edge: face
}

TEST(DemMesh, FlatGridOwnership) {
  const MeshWall m = floor_mesh(0.02, 2, 0);
  int active_edges = 0, active_corners = 0;
  for (int t = 0; t < int(m.num_triangles()); ++t)
    for (int k = 0; k < 3; ++k) {
      active_edges += m.edge_active(t, k);
      active_corners += m.corner_active(t, k);
    }
  EXPECT_EQ(active_edges, 8);    // only the boundary edges; coplanar interior edges are off
  EXPECT_EQ(active_corners, 4);  // the four outer corners; side nodes have colinear edges
  EXPECT_TRUE(m.coplanar_neighbours(0, 1));
}

TEST(DemMesh, CubeEdgesOwnedOnce) {
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) v.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  std::vector<std::array<int, 3>> t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                       {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  const MeshWall m(v, t, 0);
  int edges = 0, corners = 0;
  for (int k = 0; k < 12; ++k)
    for (int q = 0; q < 3; ++q) {
      edges += m.edge_active(k, q);
      corners += m.corner_active(k, q);
    }
  EXPECT_EQ(edges, 12);   // 12 cube edges, each in exactly one triangle; diagonals off
  EXPECT_EQ(corners, 8);  // each cube corner once
}

TEST(DemMesh, ConvexRidgeEdgeAndApexVertex) {
  const double e = 0.5, ref = plane_rebound(e), s = 0.3;  // slopes 0.3 down from the ridge
  MeshWall ridge({{-0.02, -0.02, -0.02 * s}, {0, -0.02, 0}, {0, 0.02, 0}, {-0.02, 0.02, -0.02 * s},
                  {0.02, -0.02, -0.02 * s}, {0.02, 0.02, -0.02 * s}},
                 {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}}, 0);
  int mc = 0;
  EXPECT_NEAR(mesh_rebound(std::move(ridge), {0, 0.003, R + 1e-6}, e, &mc) / ref, 1.0, 0.01);
  EXPECT_EQ(mc, 1);
  MeshWall apex({{0, 0, 0}, {0.02, 0, -0.02 * s}, {0, 0.02, -0.02 * s}, {-0.02, 0, -0.02 * s},
                 {0, -0.02, -0.02 * s}},
                {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}}, 0);
  EXPECT_NEAR(mesh_rebound(std::move(apex), {0, 0, R + 1e-6}, e, &mc) / ref, 1.0, 0.01);
  EXPECT_EQ(mc, 1);
}

TEST(DemMesh, RollingAcrossCoplanarEdgesKeepsOneContact) {
  // A sphere pushed sideways across the grid (gravity on, friction on) keeps
  // exactly one floor contact while crossing edges and nodes (history hand-over).
  SimulationConfig c;
  c.dt = 2e-6;
  Simulation sim(table(spec(0.3)), c);
  sim.add_mesh(floor_mesh(0.04, 4, 0));
  const double m = mass(), Es = effective_youngs(soil(), soil());
  const double d = std::pow(m * 9.81 / (4.0 / 3 * Es * std::sqrt(R)), 2.0 / 3);
  sim.add_sphere({-0.015, -0.012, R - d}, R, 0, {0.3, 0.25, 0});
  int minc = 99, maxc = 0;
  for (int k = 0; k < 40000; ++k) {
    sim.step();
    if (k > 2000) {
      minc = std::min(minc, int(sim.num_contacts()));
      maxc = std::max(maxc, int(sim.num_contacts()));
    }
  }
  EXPECT_EQ(minc, 1);
  EXPECT_EQ(maxc, 1);
  EXPECT_GT(sim.particles().x[0].x, 0.0);  // it crossed the central edges and node
  EXPECT_NEAR(sim.mesh(0).force().z, -m * 9.81, 0.02 * m * 9.81);
}

TEST(DemMesh, MovingFloorLaunchesSphereAtTwiceItsSpeed) {
  Simulation sim(table(spec(1.0)), cfg());
  MeshWall f = floor_mesh(0.02, 2, 0);
  f.set_translation([](double) { return Vec3{0, 0, 0.5}; });
  sim.add_mesh(std::move(f));
  sim.add_sphere({0, 0, R + 1e-6}, R, 0);
  sim.run(4000);
  EXPECT_NEAR(sim.particles().v[0].z, 1.0, 0.005);  // elastic: 2 v_wall
}

TEST(DemMesh, RotationMovesVerticesAndVelocity) {
  MeshWall m({{0.1, 0, 0}, {0.2, 0, 0}, {0.1, 0.1, 0}}, {{0, 1, 2}}, 0);
  m.set_rotation({0, 0, 0}, {0, 0, 2}, [](double) { return M_PI / 2; });  // rad/s about z
  for (int k = 0; k < 1000; ++k) m.advance(k * 1e-3, 1e-3);  // 1 s -> quarter turn
  EXPECT_NEAR(m.vertices()[0].x, 0.0, 1e-12);
  EXPECT_NEAR(m.vertices()[0].y, 0.1, 1e-12);
  const Vec3 v = m.velocity_at({0, 0.1, 0});
  EXPECT_NEAR(v.x, -M_PI / 2 * 0.1, 1e-12);
}

namespace {
// Force on a sphere of radius R held at `at` (at rest, no gravity) from
// whatever walls `build` adds; one step, so the overlap is the placed one.
template <class Build>
Vec3 static_force(Build build, Vec3 at, int* contacts = nullptr) {
  SimulationConfig c = cfg();
  c.wall_slots = 32;
  Simulation sim(table(spec(0.5)), c);
  build(sim);
  sim.add_sphere(at, R, 0);
  sim.step();
  if (contacts) *contacts = int(sim.num_contacts());
  return sim.mesh(0).force();
}
// Sphere-plane reference force at overlap delta (the analytic wall contact).
double plane_force(double delta) {
  SimulationConfig c = cfg();
  Simulation sim(table(spec(0.5)), c);
  sim.add_plane({{0, 0, 0}, {0, 0, 1}, 0, {}});
  sim.add_sphere({0, 0, R - delta}, R, 0);
  sim.step();
  return norm(sim.plane_force(0));
}
// Closed disc (regular n-gon prism) of radius rd and thickness th about the
// z axis, mid-plane z = 0: a finely sampled convex rim for n large.
MeshWall disc(double rd, double th, int n) {
  std::vector<Vec3> v{{0, 0, th / 2}, {0, 0, -th / 2}};
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    v.push_back({rd * std::cos(a), rd * std::sin(a), th / 2});
    v.push_back({rd * std::cos(a), rd * std::sin(a), -th / 2});
  }
  std::vector<std::array<int, 3>> t;
  for (int k = 0; k < n; ++k) {
    const int a = 2 + 2 * k, b = 2 + 2 * ((k + 1) % n);
    t.push_back({0, a, b});
    t.push_back({1, b + 1, a + 1});
    t.push_back({a, a + 1, b + 1});
    t.push_back({a, b + 1, b});
  }
  return MeshWall(v, t, 0);
}
}  // namespace

TEST(DemMesh, PlaneForceDoesNotDependOnTheTriangulation) {
  // 2, 8 and 32 triangles (1x, 4x, 16x); sphere over a face, an interior
  // edge of the finer grids and a node of the finest.
  const double delta = 0.02 * R, ref = plane_force(delta);
  const double L = 0.02;
  for (const Vec3 at : {Vec3{0.0031, -0.0047, R - delta}, Vec3{0.0, 0.0033, R - delta}, Vec3{0.01, 0.01, R - delta}})
    for (int n : {1, 2, 4}) {
      int nc = 0;
      const Vec3 f = static_force([&](Simulation& s) { s.add_mesh(floor_mesh(L, n, 0)); }, at, &nc);
      EXPECT_NEAR(-f.z, ref, 0.01 * ref) << "grid " << n << " at " << at.x << "," << at.y;
      EXPECT_EQ(nc, 1) << "grid " << n << " at " << at.x << "," << at.y;
    }
}

TEST(DemMesh, FinelySampledConvexEdgeGivesTheAnalyticEdgeForce) {
  // A 50 mm disc rim sampled every 0.25 mm (1256 segments, 16 per particle
  // diameter of 8 mm) touched at 45 degrees on its top edge and radially on
  // its side: one contact each, with the force of the true circular edge at
  // the same overlap (the chords lie inside the circle by at most 1.6e-7 m,
  // 0.2 % of the overlap).
  const double rd = 0.05, th = 0.002, delta = 0.02 * R, ref = plane_force(delta);
  const int n = 1256;
  for (double phi : {0.3, 0.3 + M_PI / n}) {  // over a rim vertex's neighbourhood and mid-segment
    const Vec3 radial{std::cos(phi), std::sin(phi), 0};
    const double s = (R - delta) / std::sqrt(2.0);
    int nc = 0;
    const Vec3 at_edge = (rd + s) * radial + Vec3{0, 0, th / 2 + s};
    const Vec3 f = static_force([&](Simulation& sim) { sim.add_mesh(disc(rd, th, n)); }, at_edge, &nc);
    EXPECT_NEAR(norm(f), ref, 0.02 * ref) << "edge, phi " << phi;
    EXPECT_EQ(nc, 1) << "edge, phi " << phi;
    const Vec3 at_side = (rd + R - delta) * radial;
    const Vec3 g = static_force([&](Simulation& sim) { sim.add_mesh(disc(rd, th, n)); }, at_side, &nc);
    EXPECT_NEAR(norm(g), ref, 0.02 * ref) << "side, phi " << phi;
    EXPECT_EQ(nc, 1) << "side, phi " << phi;
  }
}

TEST(DemMesh, ConcaveCornerKeepsBothFaces) {
  // A sphere pressed into the inside corner of an L (two perpendicular
  // plates of one mesh) touches both faces: two contacts, each the plane force.
  const double delta = 0.02 * R, ref = plane_force(delta);
  std::vector<Vec3> v{{-0.02, -0.02, 0}, {0.02, -0.02, 0}, {0.02, 0.02, 0}, {-0.02, 0.02, 0},
                      {0.02, -0.02, 0.04}, {0.02, 0.02, 0.04}};
  std::vector<std::array<int, 3>> t{{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}};
  int nc = 0;
  const Vec3 f = static_force([&](Simulation& s) { s.add_mesh(MeshWall(v, t, 0)); },
                              {0.02 - (R - delta), 0.003, R - delta}, &nc);
  EXPECT_EQ(nc, 2);
  EXPECT_NEAR(-f.z, ref, 0.01 * ref);
  EXPECT_NEAR(f.x, ref, 0.01 * ref);
}
