// Rigid multi-sphere clumps: mass properties, member rigidity in free flight,
// thread determinism. (Incline stick/slide, torque-free invariants and the
// collision's momenta are validation cases: dem/src/validation/clumps.cpp.)
#include <gtest/gtest.h>

#include <cmath>

#include "biotill/common/error.hpp"
#include "biotill/dem/clump.hpp"
#include "helpers.hpp"

using namespace dem_test;

namespace {
const double rho = 2600;
double sphere_mass(double r) { return rho * 4.0 / 3.0 * M_PI * r * r * r; }

ClumpTemplate dumbbell(double r, double half) {
  return {"dumbbell", {{{-half, 0, 0}, r}, {{half, 0, 0}, r}}, 0};
}
ClumpTemplate triple() {  // seed 002/004 style triple sphere, asymmetric
  return {"triple", {{{0, 0, 0}, 4e-3}, {{5e-3, 1e-3, 0}, 3e-3}, {{-2e-3, 4.5e-3, 1e-3}, 3.5e-3}}, 0};
}
}  // namespace

TEST(DemClump, DisjointSpheresExactMassProperties) {
  const double r = 2e-3, h = 3e-3;  // centres 6 mm apart, radii 2 mm: disjoint
  const ClumpProperties p = clump_properties(dumbbell(r, h), rho);
  const double m = sphere_mass(r);
  ASSERT_TRUE(p.exact);
  EXPECT_NEAR(p.mass, 2 * m, 1e-15);
  // Principal moments ascending: axial 2*(2/5 m r^2), transverse 2*(2/5 m r^2 + m h^2).
  EXPECT_NEAR(p.inertia.x / (2 * 0.4 * m * r * r), 1.0, 1e-12);
  EXPECT_NEAR(p.inertia.y / (2 * (0.4 * m * r * r + m * h * h)), 1.0, 1e-12);
  EXPECT_NEAR(p.inertia.z / p.inertia.y, 1.0, 1e-12);
  // Members sit on the body x axis (smallest moment) at +-h.
  EXPECT_NEAR(std::abs(p.offsets[0].x), h, 1e-15);
  EXPECT_NEAR(std::abs(p.offsets[0].y) + std::abs(p.offsets[0].z), 0.0, 1e-15);
  EXPECT_NEAR(p.bounding_radius, h + r, 1e-15);
}

TEST(DemClump, OverlappingSpheresUnionVolume) {
  const double r = 4e-3, d = 4e-3;  // centres one radius apart
  const ClumpProperties p = clump_properties({"pair", {{{0, 0, 0}, r}, {{d, 0, 0}, r}}, 0}, rho);
  ASSERT_FALSE(p.exact);
  // Union = 2 V - lens, lens = pi (4r + d)(2r - d)^2 / 12.
  const double V = 2 * 4.0 / 3.0 * M_PI * r * r * r - M_PI * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12;
  EXPECT_NEAR(p.volume / V, 1.0, 2e-3);
  EXPECT_NEAR(p.com.x, d / 2, 1e-3 * r);
  EXPECT_NEAR(p.com.y, 0.0, 1e-3 * r);
}

TEST(DemClump, BadTemplateNamesIt) {
  try {
    clump_properties({"rock", {{{0, 0, 0}, -1.0}}, 0}, rho);
    FAIL();
  } catch (const biotill::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'rock'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos) << e.what();
  }
}

TEST(DemClump, FreeFlightKeepsMembersRigid) {
  SimulationConfig c;
  c.dt = 1e-5;
  c.gravity = {0, 0, 0};
  Simulation sim(table(elastic_frictionless()), c);
  const int t = sim.add_clump_template(triple());
  // Spin about a non-principal axis: the body tumbles (precession).
  sim.add_clump(t, {0, 0, 0}, rotation_quat({0.3, -0.2, 0.5}), {0.1, 0, 0}, {40, -25, 60});
  const Vec3 L0 = sim.clumps().L[0];
  const double E0 = sim.kinetic_energy();
  const Vec3 w0 = sim.clumps().omega(0);
  auto member_dist = [&](int a, int b) {
    return norm(sim.particles().x[sim.index_of(a)] - sim.particles().x[sim.index_of(b)]);
  };
  const double d01 = member_dist(0, 1), d02 = member_dist(0, 2), d12 = member_dist(1, 2);
  sim.run(20000);  // 0.2 s, ~ 2 turns
  const Vec3 L1 = sim.clumps().L[0];
  EXPECT_EQ(L1.x, L0.x);
  EXPECT_EQ(L1.y, L0.y);
  EXPECT_EQ(L1.z, L0.z);
  EXPECT_NEAR(sim.kinetic_energy() / E0, 1.0, 1e-6);
  EXPECT_NEAR(member_dist(0, 1), d01, 1e-12);
  EXPECT_NEAR(member_dist(0, 2), d02, 1e-12);
  EXPECT_NEAR(member_dist(1, 2), d12, 1e-12);
  // Tumbling: omega changes direction while L stays fixed.
  EXPECT_GT(norm(sim.clumps().omega(0) - w0), 1.0);
  EXPECT_NEAR(sim.clumps().x[0].x, 0.1 * 0.2, 1e-12);
}

TEST(DemClump, BedIsBitwiseIdenticalOnOneAndTwoThreads) {
  auto run = [](int threads) {
    SimulationConfig c;
    c.dt = 2e-6;
    c.threads = threads;
    c.reorder_every = 2;
    ContactModelSpec s;
    s.cohesion = CohesionModel::sjkr;
    s.cohesion_energy_density = 5e4;
    Simulation sim(table(s), c);
    sim.add_box({-0.02, -0.02, 0}, {0.02, 0.02, 0.1}, 0);
    const int t = sim.add_clump_template(triple());
    for (int k = 0; k < 60; ++k)
      sim.add_clump(t, {-0.012 + 0.012 * (k % 3), -0.012 + 0.012 * ((k / 3) % 3), 0.01 + 0.011 * (k / 9)},
                    rotation_quat({0.1 * k, 0.05 * k, -0.07 * k}), {0, 0, -0.5});
    for (int k = 0; k < 40; ++k) sim.add_sphere({-0.015 + 0.0075 * (k % 5), 0.016, 0.005 + 0.009 * (k / 5)}, 3e-3, 0);
    sim.run(3000);
    return sim.particles().x;
  };
  const auto a = run(1), b = run(2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].x, b[i].x) << i;
    ASSERT_EQ(a[i].y, b[i].y) << i;
    ASSERT_EQ(a[i].z, b[i].z) << i;
  }
}
