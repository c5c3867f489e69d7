// Per-triangle loads, Archard wear and groups (mesh_loads.hpp), and the
// mesh travel per step: known answers (statics m g, wear alpha F_n v t).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "biotill/common/error.hpp"
#include "helpers.hpp"

using namespace dem_test;

namespace {
const double R = 4e-3, g = 9.81;
double mass(double r = R) { return 2600 * 4.0 / 3 * M_PI * r * r * r; }
double rest_overlap(double r = R) {
  const double Es = effective_youngs(soil(), soil());
  return std::pow(mass(r) * g / (4.0 / 3 * Es * std::sqrt(r)), 2.0 / 3);
}
SimulationConfig cfg() {
  SimulationConfig c;
  c.dt = 2e-6;
  return c;
}
ContactModelSpec frictionless() {
  ContactModelSpec s;
  s.restitution = 0.5;
  s.tangential = TangentialModel::none;
  return s;
}
}  // namespace

TEST(DemMeshLoads, SphereAtRestNormalForceIsWeightAndStressIsForceOverArea) {
  Simulation sim(table(frictionless()), cfg());
  MeshWall f = floor_mesh(0.02, 2, 0);  // 8 triangles of area 0.02^2 / 2
  f.track_loads();
  f.add_group("left", {0, 1, 4, 5});
  f.add_group("all", {0, 1, 2, 3, 4, 5, 6, 7});
  sim.add_mesh(std::move(f));
  sim.add_sphere({0.012, 0.004, R - rest_overlap()}, R, 0);
  sim.run(300);
  const MeshLoads& L = sim.mesh(0).loads();
  double sum = 0;
  int touched = -1, count = 0;
  for (int t = 0; t < 8; ++t) {
    sum += L.normal_force(t);
    if (L.normal_force(t) != 0) {
      touched = t;
      ++count;
    }
  }
  const double W = mass() * g;
  EXPECT_NEAR(sum, W, 1e-6 * W);
  EXPECT_EQ(count, 1);
  ASSERT_GE(touched, 0);
  EXPECT_NEAR(L.area(touched), 2e-4, 1e-18);
  EXPECT_DOUBLE_EQ(L.normal_stress(touched), L.normal_force(touched) / 2e-4);
  EXPECT_NEAR(L.shear_force(touched), 0.0, 1e-9 * W);
  EXPECT_NEAR(L.force(touched).z, -W, 1e-6 * W);  // the particle pushes the floor down
  // Time mean over the 300 steps of statics: the same stress.
  EXPECT_NEAR(L.interval(), 300 * 2e-6, 1e-15);
  EXPECT_NEAR(L.mean_normal_stress(touched), W / 2e-4, 1e-5 * W / 2e-4);
  // Groups: sums of members in member order.
  for (const char* name : {"left", "all"}) {
    const GroupLoads G = sim.mesh(0).group_loads(name);
    const std::vector<int> m = std::string(name) == "left" ? std::vector<int>{0, 1, 4, 5}
                                                             : std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7};
    Vec3 F{};
    double fn = 0, a = 0;
    for (int t : m) {
      F += L.force(t);
      fn += L.normal_force(t);
      a += L.area(t);
    }
    EXPECT_EQ(G.force.z, F.z);
    EXPECT_EQ(G.normal_force, fn);
    EXPECT_EQ(G.area, a);
    EXPECT_EQ(G.normal_stress, fn / a);
  }
  EXPECT_NEAR(sim.mesh(0).group_loads("all").normal_force, W, 1e-6 * W);
  EXPECT_NEAR(sim.mesh(0).group_loads("all").mean_normal_stress, W / 16e-4, 1e-5 * W / 16e-4);
  sim.mesh(0).loads().reset_interval();
  EXPECT_EQ(sim.mesh(0).loads().interval(), 0.0);
  EXPECT_THROW(sim.mesh(0).group_loads("nope"), biotill::InputError);
  EXPECT_THROW(sim.mesh(0).add_group("bad", {8}), biotill::InputError);
  EXPECT_THROW(sim.mesh(0).add_group("left", {1}), biotill::InputError);
}

namespace {
// Frictionless sphere resting on a floor that slides under it at speed v
// (crossing the interior edge x = 0): F_n = m g, sliding speed v.
double sliding_wear(double v, long steps, double alpha, double* depth_sum, double* group_wear) {
  Simulation sim(table(frictionless()), cfg());
  MeshWall f = floor_mesh(0.04, 4, 0);
  f.track_loads(alpha);
  std::vector<int> all(32);
  for (int t = 0; t < 32; ++t) all[t] = t;
  f.add_group("all", all);
  f.set_translation([v](double) { return Vec3{v, 0, 0}; });
  sim.add_mesh(std::move(f));
  sim.add_sphere({0.003, 0.001, R - rest_overlap()}, R, 0);
  sim.run(steps);
  EXPECT_LT(sim.mesh(0).vertices()[0].x + 0.04, v * steps * 2e-6 + 1e-9);
  const MeshLoads& L = sim.mesh(0).loads();
  double w = 0;
  *depth_sum = 0;
  for (int t = 0; t < 32; ++t) {
    w += L.wear_volume(t);
    *depth_sum += L.wear_depth(t) * L.area(t);
  }
  *group_wear = sim.mesh(0).group_loads("all").wear_volume;
  return w;
}
}  // namespace

TEST(DemMeshLoads, ArchardWearOfSlidingContactIsAlphaFnVT) {
  const double alpha = 1e-12, v = 2.0;  // 1/Pa, m/s
  const long steps = 4000;              // 8 ms: 16 mm of sliding, across the edge x = 0
  double dsum = 0, gw = 0;
  const double w = sliding_wear(v, steps, alpha, &dsum, &gw);
  const double expect = alpha * mass() * g * v * (steps * 2e-6);
  EXPECT_NEAR(w, expect, 1e-9 * expect);
  EXPECT_NEAR(dsum, w, 1e-12 * w);  // depth = volume / area
  EXPECT_NEAR(gw, w, 1e-12 * w);
  // At rest: no sliding, no wear (to rounding of the contact normal: ~5e-34 m^3 vs 1e-16 m^3 sliding).
  EXPECT_LT(sliding_wear(0.0, 4000, alpha, &dsum, &gw), 1e-15 * expect);
}

TEST(DemMeshLoads, TriangleTorquesSumToMeshTorque) {
  ContactModelSpec s;
  s.restitution = 0.2;
  Simulation sim(table(s), cfg());
  MeshWall f = floor_mesh(0.05, 3, 0);
  f.set_rotation({0.01, -0.02, 0}, {0, 1, 0}, [](double) { return 0.0; });
  f.track_loads(1e-12);
  sim.add_mesh(std::move(f));
  const Vec3 at[3] = {{0.02, 0.01, 0}, {-0.03, 0.005, 0}, {0.004, -0.035, 0}};
  const double radii[3] = {4e-3, 3e-3, 5e-3};
  for (int k = 0; k < 3; ++k) sim.add_sphere({at[k].x, at[k].y, radii[k] - rest_overlap(radii[k])}, radii[k], 0);
  sim.run(500);
  const MeshLoads& L = sim.mesh(0).loads();
  Vec3 F{}, T{};
  for (int t = 0; t < int(L.size()); ++t) {
    F += L.force(t);
    T += L.torque(t);
  }
  const Vec3 Tm = sim.mesh(0).torque_about_pivot(), Fm = sim.mesh(0).force();
  EXPECT_NEAR(F.z, Fm.z, 1e-12 * std::abs(Fm.z));
  EXPECT_NEAR(T.x, Tm.x, 1e-12 * norm(Tm));
  EXPECT_NEAR(T.y, Tm.y, 1e-12 * norm(Tm));
  // and Sigma r x F with r the contact points (x_i, y_i, 0) about the pivot
  Vec3 expect{};
  for (int k = 0; k < 3; ++k) {
    const int i = sim.index_of(k);
    expect += cross(Vec3{sim.particles().x[i].x, sim.particles().x[i].y, 0} - Vec3{0.01, -0.02, 0},
                    sim.particles().mass[i] * Vec3{0, 0, -g});
  }
  EXPECT_NEAR(T.x, expect.x, 1e-3 * norm(expect));
  EXPECT_NEAR(T.y, expect.y, 1e-3 * norm(expect));
}

TEST(DemMeshLoads, MaxMeshTravelIsROmegaDt) {
  SimulationConfig c;
  c.dt = 1e-5;
  Simulation sim(table(frictionless()), c);
  MeshWall f = floor_mesh(0.02, 2, 0, -0.05);
  f.set_rotation({0, 0, 0}, {0, 0, 1}, [](double) { return 3.0; });
  sim.add_mesh(std::move(f));
  EXPECT_EQ(sim.min_radius(), std::numeric_limits<double>::infinity());
  sim.add_sphere({0, 0, 0.01}, 3e-3, 0);
  sim.add_sphere({0, 0, 0.02}, 2e-3, 0);
  EXPECT_EQ(sim.min_radius(), 2e-3);
  const double expect = 0.02 * std::sqrt(2.0) * 3.0 * 1e-5;  // corner at R = 0.02 sqrt 2
  EXPECT_NEAR(sim.max_mesh_travel_per_step(), expect, 1e-12 * expect);
  sim.run(50);  // rotating: the corners keep their distance from the axis
  EXPECT_NEAR(sim.max_mesh_travel_per_step(), expect, 1e-9 * expect);
}
