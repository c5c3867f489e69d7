// Parallel bonds (EDEM Hertz-Mindlin with Bonding / Potyondy & Cundall 2004):
// increments of the pure update, the axial spring period of a bonded pair,
// breakage at the critical stress, formation on a lattice, determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "biotill/common/error.hpp"
#include "helpers.hpp"

using namespace dem_test;

namespace {
// Seed 001 Table 2 bond parameters.
BondParams seed001_bond() {
  BondParams b;
  b.normal_stiffness = 2.4e6;
  b.shear_stiffness = 1.7e6;
  b.critical_normal_stress = 2.35e5;
  b.critical_shear_stress = 1.86e5;
  return b;
}
}  // namespace

TEST(DemBond, IncrementsFollowStiffnessTimesArea) {
  const BondParams b = seed001_bond();
  const double rb = 2e-3, A = M_PI * rb * rb, J = 0.5 * M_PI * std::pow(rb, 4), dt = 1e-6;
  BondState s;
  BondInput in{{0, 0, 1}, 2e-3, 2e-3, rb, {1e-3, 0, 2e-3}, {0.5, 0, 3.0}};
  BondOutput o;
  for (int k = 0; k < 10; ++k) o = update_parallel_bond(b, in, dt, s);
  EXPECT_NEAR(s.fn, -b.normal_stiffness * A * 2e-3 * 10 * dt, 1e-20);      // separating: tensile
  EXPECT_NEAR(s.ft.x, -b.shear_stiffness * A * 1e-3 * 10 * dt, 1e-20);
  EXPECT_NEAR(s.mn, -b.shear_stiffness * J * 3.0 * 10 * dt, 1e-24);        // twist
  EXPECT_NEAR(s.mt.x, -b.normal_stiffness * 0.5 * J * 0.5 * 10 * dt, 1e-24);  // bending
  EXPECT_NEAR(o.sigma, -s.fn / A + 2 * std::abs(s.mt.x) * rb / J, 1e-9);
  EXPECT_NEAR(o.tau, std::abs(s.ft.x) / A + std::abs(s.mn) * rb / J, 1e-9);
  // Torques: i gets -c_i n x F_t + M, j gets -c_j n x F_t - M.
  EXPECT_NEAR(o.ti.y, -2e-3 * s.ft.x, 1e-22);
  EXPECT_NEAR(o.tj.x, -s.mt.x, 1e-24);
  EXPECT_NEAR(o.tj.z, -s.mn, 1e-24);
}

namespace {
struct PairRun {
  double period = 0, break_time = -1;
  std::size_t broken = 0;
  double v_after = 0;
};
// Two bonded spheres touching along x, separating at +-v/2: a pure axial
// spring k = S_n A (the Hertz contact of a bonded pair is replaced).
PairRun bonded_pair(double v, double t_end) {
  SimulationConfig c;
  c.dt = 1e-6;
  c.gravity = {0, 0, 0};
  Simulation sim(table(elastic_frictionless()), c);
  sim.add_bond_type(seed001_bond());
  const double r = 2e-3;
  sim.add_sphere({-r, 0, 0}, r, 0, {-v / 2, 0, 0});
  sim.add_sphere({r, 0, 0}, r, 0, {v / 2, 0, 0});
  EXPECT_EQ(sim.bond_touching(0, 1e-9), 1u);
  PairRun out;
  double prev = v;
  int crossings = 0;
  double t_first = 0;
  const long n = long(t_end / c.dt);
  for (long s = 0; s < n; ++s) {
    sim.step();
    const double rel = sim.particles().v[sim.index_of(1)].x - sim.particles().v[sim.index_of(0)].x;
    if (out.break_time < 0 && sim.num_broken_bonds() > 0) out.break_time = sim.time();
    if (prev > 0 && rel <= 0) {  // relative velocity changes sign: each half period
      if (++crossings == 1) t_first = sim.time();
      if (crossings == 2) out.period = sim.time() - t_first;
    }
    prev = rel;
  }
  out.broken = sim.num_broken_bonds();
  out.v_after = sim.particles().v[sim.index_of(1)].x - sim.particles().v[sim.index_of(0)].x;
  return out;
}
}  // namespace

TEST(DemBond, AxialSpringPeriod) {
  const double r = 2e-3, m = 2600 * 4.0 / 3 * M_PI * r * r * r;
  const double k = 2.4e6 * M_PI * r * r, mstar = m / 2;
  const double T = 2 * M_PI * std::sqrt(mstar / k);
  // Amplitude v/omega well below breakage: sigma_max = k v/(omega A) << 2.35e5 Pa.
  const PairRun p = bonded_pair(1e-3, 3 * T);
  EXPECT_EQ(p.broken, 0u);
  EXPECT_NEAR(p.period / T, 1.0, 0.01);
}

TEST(DemBond, BreaksAtCriticalNormalStress) {
  const double r = 2e-3, m = 2600 * 4.0 / 3 * M_PI * r * r * r;
  const double A = M_PI * r * r, k = 2.4e6 * A, w = std::sqrt(k / (m / 2));
  // Peak tensile stress k (v/w) / A = 2 sigma_c: breaks at k x / A = sigma_c,
  // x(t) = (v/w) sin(w t) -> t = asin(1/2)/w.
  const double v = 2 * 2.35e5 * A * w / k;
  const PairRun p = bonded_pair(v, 2 * M_PI / w);
  EXPECT_EQ(p.broken, 1u);
  EXPECT_NEAR(p.break_time, std::asin(0.5) / w, 2e-6);
  // After breaking the spheres fly apart at v cos(30 deg) with no force.
  EXPECT_NEAR(p.v_after / (v * std::cos(M_PI / 6)), 1.0, 1e-3);
}

TEST(DemBond, FormsBetweenTouchingLatticeNeighbours) {
  SimulationConfig c;
  c.gravity = {0, 0, 0};
  Simulation sim(table(elastic_frictionless()), c);
  const double r = 2e-3;
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) sim.add_sphere({2 * r * x, 2 * r * y, 2 * r * z}, r, 0);
  sim.add_bond_type(seed001_bond());
  // Simple cubic 3x3x3: 3 * (2 * 3 * 3) = 54 face-neighbour pairs.
  EXPECT_EQ(sim.bond_touching(0, 1e-6 * r), 54u);
  EXPECT_EQ(sim.bond_touching(0, 1e-6 * r), 0u);  // already bonded
  EXPECT_EQ(sim.bonds().size(), 54u);
}

TEST(DemBond, BadParametersNameTheKey) {
  Simulation sim(table(elastic_frictionless()), SimulationConfig{});
  BondParams b = seed001_bond();
  b.critical_shear_stress = 0;
  try {
    sim.add_bond_type(b);
    FAIL();
  } catch (const biotill::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("critical_shear_stress"), std::string::npos) << e.what();
  }
}

TEST(DemBond, BondedBeamIsBitwiseIdenticalOnOneAndTwoThreads) {
  auto run = [](int threads, std::size_t* broken) {
    SimulationConfig c;
    c.dt = 1e-6;
    c.threads = threads;
    c.reorder_every = 1;
    Simulation sim(table(ContactModelSpec{}), c);
    const double r = 2e-3;
    // A 3 x 3 x 20 bonded block hitting a plane at 1 m/s, one end first.
    for (int x = 0; x < 20; ++x)
      for (int y = 0; y < 3; ++y)
        for (int z = 0; z < 3; ++z) sim.add_sphere({2 * r * x, 2 * r * y, r + 2e-4 + 2 * r * z + 1e-4 * x}, r, 0, {0, 0, -1});
    sim.add_plane({{0, 0, 0}, {0, 0, 1}, 0, {}});
    BondParams b;  // stiff, weak bonds: k = S A ~ 1e5 N/m, break at ~ 2 um stretch
    b.normal_stiffness = 1e10;
    b.shear_stiffness = 7e9;
    b.critical_normal_stress = 2e4;
    b.critical_shear_stress = 2e4;
    sim.add_bond_type(b);
    const std::size_t nb = sim.bond_touching(0, 5e-6);
    EXPECT_GT(nb, 400u);
    sim.run(3000);
    *broken = sim.num_broken_bonds();
    return sim.particles().x;
  };
  std::size_t b1 = 0, b2 = 0;
  const auto a = run(1, &b1), b = run(2, &b2);
  EXPECT_EQ(b1, b2);
  EXPECT_GT(b1, 0u);  // the impact broke some bonds
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].x, b[i].x) << i;
    ASSERT_EQ(a[i].z, b[i].z) << i;
  }
}
