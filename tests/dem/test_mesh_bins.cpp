// Triangle binning (triangle_bins.hpp): the binned candidate search returns
// exactly the brute-force candidates, so a rotating mesh sweeping through a
// bed gives bitwise identical particle states either way, on 1 and 2 threads.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "biotill/dem/triangle_bins.hpp"
#include "helpers.hpp"

using namespace dem_test;

namespace {
/// Vertical plate y = y0, x in [x0, x1], z in [z0, z1], n x n squares.
MeshWall vertical_plate(double x0, double x1, double z0, double z1, double y0, int n) {
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> t;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.push_back({x0 + (x1 - x0) * i / n, y0, z0 + (z1 - z0) * j / n});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      t.push_back({a, b, d});
      t.push_back({a, d, c});
    }
  return MeshWall(v, t, 0);
}

// nx x 10 x 3 spheres (r = 2 mm +- 5 %, random slow velocities, seeded),
// none through the plate of vertical_plate(..., 0.03, ...) in the first 10 columns.
void add_bed_around_plate(Simulation& sim, int nx, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < nx; ++i) {
        const double y = 0.004 + 0.0058 * j;
        if (i < 10 && std::abs(y - 0.03) < 0.003) continue;  // not through the plate
        sim.add_sphere({0.006 + 0.0052 * i, y, 0.003 + 0.0052 * k}, 2e-3 * (1 + 0.05 * u(rng)), 0,
                       {0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)});
      }
}

std::vector<double> run_sweep(bool brute, int threads, double* mesh_force) {
  const ContactModelSpec s = cohesive_spec(false);
  SimulationConfig c;
  c.dt = 4e-6;
  c.threads = threads;
  c.reorder_every = 2;
  c.skin = 0.4e-3;  // small: several rebuilds (and reorders) in the run
  c.brute_force_mesh_search = brute;
  Simulation sim(table(s), c);
  sim.add_box({0, 0, 0}, {0.06, 0.06, 0.2}, 0);
  // A 128-triangle plate standing in the bed, spinning about a horizontal axis.
  MeshWall plate = vertical_plate(0.008, 0.052, 0.004, 0.036, 0.03, 8);
  plate.set_rotation({0.03, 0.03, 0.02}, {1, 0, 0}, [](double) { return 40.0; });
  plate.track_loads(1e-12);  // loads and wear must be thread-count independent too
  sim.add_mesh(std::move(plate));
  add_bed_around_plate(sim, 10, 5);
  sim.run(500);
  EXPECT_GE(sim.num_rebuilds(), 2);       // a reorder after the first build
  EXPECT_GT(sim.num_wall_searches(), 4);  // the spinning plate refreshes its candidates
  std::vector<double> out = state_by_id(sim);
  const Vec3 fm = sim.mesh(0).force(), tm = sim.mesh(0).torque_about_pivot();
  for (double q : {fm.x, fm.y, fm.z, tm.x, tm.y, tm.z}) out.push_back(q);
  const MeshLoads& L = sim.mesh(0).loads();
  double wear = 0;
  for (int t = 0; t < int(L.size()); ++t) {
    for (double q : {L.normal_force(t), L.shear_force(t), L.mean_normal_stress(t), L.wear_volume(t)})
      out.push_back(q);
    wear += L.wear_volume(t);
  }
  EXPECT_GT(wear, 0.0);
  *mesh_force = norm(fm);
  return out;
}
}  // namespace

TEST(DemMeshBins, QueryEqualsBruteForce) {
  // Two meshes, one with a huge triangle (many cells), random points near
  // and far: same ids in the same order.
  std::vector<MeshWall> meshes;
  meshes.push_back(vertical_plate(-0.05, 0.05, -0.02, 0.03, 0.001, 12));
  meshes.push_back(MeshWall({{-1, -1, -0.01}, {1, -1, -0.01}, {0, 1, 0.02}}, {{0, 1, 2}}, 0));
  TriangleBins bins;
  bins.build(meshes, 0.006);
  EXPECT_EQ(bins.num_triangles(), 12u * 12 * 2 + 1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.08, 0.08);
  std::vector<int> a, b;
  std::size_t found = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec3 x{u(rng), 0.05 * u(rng), u(rng)};
    const double cut = 0.003 + 0.01 * std::abs(u(rng));
    bins.query(x, cut, a);
    brute_force_near(meshes, x, cut, b);
    ASSERT_EQ(a, b) << "point " << k;
    found += a.size();
  }
  EXPECT_GT(found, 3000u) << found;  // the test exercised real candidates
  bins.query({10, 10, 10}, 0.01, a);  // far outside the grid
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(bins.mesh_of(12 * 12 * 2), 1);
  EXPECT_EQ(bins.local_of(12 * 12 * 2), 0);
}

TEST(DemMeshBins, RotatingMeshBitwiseSameAsBruteForceOneAndTwoThreads) {
  double f[4];
  const auto brute1 = run_sweep(true, 1, &f[0]);
  const auto bins1 = run_sweep(false, 1, &f[1]);
  const auto bins2 = run_sweep(false, 2, &f[2]);
  const auto brute2 = run_sweep(true, 2, &f[3]);
  ASSERT_EQ(brute1.size(), bins1.size());
  EXPECT_EQ(std::memcmp(brute1.data(), bins1.data(), brute1.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(brute1.data(), bins2.data(), brute1.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(brute1.data(), brute2.data(), brute1.size() * sizeof(double)), 0);
  EXPECT_GT(f[0], 0.0);  // the plate really hit particles
}

namespace {
// A 1 200-sphere bed in a 0.2 x 0.06 m box and the spinning plate near one
// end: most of the bed is far from the mesh, so a partial wall search keeps
// those particles' candidates (simulation_rebuild.cpp).
std::vector<double> run_corner_sweep(bool full, int threads, long* searched, long* searches) {
  const ContactModelSpec s = cohesive_spec(false);
  SimulationConfig c;
  c.dt = 4e-6;
  c.threads = threads;
  c.reorder_every = 2;
  c.skin = 0.4e-3;
  c.full_wall_search = full;
  Simulation sim(table(s), c);
  sim.add_box({0, 0, 0}, {0.2, 0.06, 0.2}, 0);
  MeshWall plate = vertical_plate(0.008, 0.052, 0.004, 0.036, 0.03, 8);
  plate.set_rotation({0.03, 0.03, 0.02}, {1, 0, 0}, [](double) { return 40.0; });
  plate.track_loads(1e-12);
  sim.add_mesh(std::move(plate));
  add_bed_around_plate(sim, 37, 7);
  sim.run(600);
  *searched = sim.num_wall_particle_searches();
  *searches = sim.num_wall_searches();
  std::vector<double> out = state_by_id(sim);
  const Vec3 fm = sim.mesh(0).force(), tm = sim.mesh(0).torque_about_pivot();
  for (double q : {fm.x, fm.y, fm.z, tm.x, tm.y, tm.z}) out.push_back(q);
  const MeshLoads& L = sim.mesh(0).loads();
  for (int t = 0; t < int(L.size()); ++t)
    for (double q : {L.normal_force(t), L.shear_force(t), L.wear_volume(t)}) out.push_back(q);
  for (int k = 0; k < int(sim.num_planes()); ++k) {
    const Vec3 fp = sim.plane_force(k);
    for (double q : {fp.x, fp.y, fp.z}) out.push_back(q);
  }
  EXPECT_GT(norm(fm), 0.0);  // the plate really hit particles
  return out;
}
}  // namespace

TEST(DemMeshBins, PartialWallSearchBitwiseSameAsFullSearch) {
  long searched_full, searched_part, n_full, n_part, searched_part2, n_part2;
  const auto full = run_corner_sweep(true, 1, &searched_full, &n_full);
  const auto part = run_corner_sweep(false, 1, &searched_part, &n_part);
  const auto part2 = run_corner_sweep(false, 2, &searched_part2, &n_part2);
  ASSERT_EQ(full.size(), part.size());
  EXPECT_EQ(std::memcmp(full.data(), part.data(), full.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(full.data(), part2.data(), full.size() * sizeof(double)), 0);
  // Kept particles keep older references, so refreshes may come sooner.
  EXPECT_GE(n_part, n_full);
  EXPECT_GE(n_full, 4);  // the spinning plate refreshed its candidates
  EXPECT_EQ(searched_part, searched_part2);
  RecordProperty("particle_searches_full", std::to_string(searched_full));
  RecordProperty("particle_searches_partial", std::to_string(searched_part));
  EXPECT_LT(2 * searched_part, searched_full);  // most of the bed was kept
}
