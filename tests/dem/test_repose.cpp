// Poured heap (lifted cylinder): the angle of repose rises with sliding and
// rolling friction; the seeded initial state and the LIGGGHTS deck/dump I/O.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "biotill/common/error.hpp"
#include "biotill/dem/repose_case.hpp"

using namespace biotill::dem;

namespace {
// Small enough for ctest (~3 s CPU per run): 500 spheres r = 2 mm, 1 s
// (the low-friction heap of some realizations still creeps at 0.8 s).
HeapCase small_case(double mu, double mur) {
  HeapCase c;
  c.n = 500;
  c.column_radius = 0.015;
  c.solid_fraction = 0.3;
  c.settle_time = 0.2;
  c.lift_speed = 0.2;
  c.duration = 1.0;
  c.dt_fraction = 0.3;
  c.friction = mu;
  c.rolling_friction = mur;
  return c;
}

std::filesystem::path temp_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("biotill_test_repose_" + name);
  std::filesystem::remove_all(d);
  return d;
}
}  // namespace

TEST(DemRepose, AngleRisesWithSlidingAndRollingFriction) {
  // Two seeded realizations per setting: one 500-sphere heap's angle
  // scatters by several degrees between realizations (other seed, or only
  // another summation order from other Morton reorder times: 9-19 deg at
  // mu = 0.2 and 22-26 deg at mu = 0.7 in 2026-12-17 runs), and so does the
  // quality of the cone fit (R^2 0.70-0.97).
  double alo = 0, ahi = 0, rlo = 0, rhi = 0;
  for (std::uint64_t seed : {1, 2}) {
    HeapCase clo = small_case(0.2, 0.02), chi = small_case(0.7, 0.3);
    clo.seed = chi.seed = seed;
    const HeapResult lo = run_heap(clo);
    const HeapResult hi = run_heap(chi);
    alo += 0.5 * lo.angle.angle * 180 / M_PI;
    ahi += 0.5 * hi.angle.angle * 180 / M_PI;
    rlo += 0.5 * lo.angle.r_squared;
    rhi += 0.5 * hi.angle.r_squared;
    EXPECT_LT(lo.ke_per_weight, 1e-4);  // settled
    EXPECT_LT(hi.ke_per_weight, 1e-4);
    EXPECT_GT(lo.angle.radius, hi.angle.radius);  // the low-friction heap spreads wider
  }
  RecordProperty("angle_low_deg", std::to_string(alo));
  RecordProperty("angle_high_deg", std::to_string(ahi));
  EXPECT_GT(ahi - alo, 6.0);
  EXPECT_GT(alo, 3.0);
  EXPECT_LT(ahi, 45.0);
  EXPECT_GT(rlo, 0.75);
  EXPECT_GT(rhi, 0.75);
}

TEST(DemRepose, InitialStateIsSeededAndInsideTheCylinder) {
  HeapCase c = small_case(0.5, 0.1);
  const HeapInitial a = heap_initial(c), b = heap_initial(c);
  ASSERT_EQ(a.x.size(), 500u);
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    EXPECT_EQ(a.x[i].x, b.x[i].x);
    EXPECT_EQ(a.x[i].z, b.x[i].z);
    EXPECT_EQ(a.radius[i], b.radius[i]);
  }
  const double rin = c.column_radius * std::cos(M_PI / c.cylinder_segments);
  double min_gap = 1e9;
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    EXPECT_LE(std::hypot(a.x[i].x, a.x[i].y) + a.radius[i], rin);
    EXPECT_GT(a.x[i].z - a.radius[i], 0.0);
    EXPECT_LT(a.x[i].z + a.radius[i], a.cylinder_height);
    for (std::size_t j = 0; j < i; ++j) min_gap = std::min(min_gap, norm(a.x[i] - a.x[j]) - a.radius[i] - a.radius[j]);
  }
  EXPECT_GE(min_gap, 0.0);
  EXPECT_NEAR(a.lift_steps * a.dt * c.lift_speed, a.cylinder_height, c.lift_speed * a.dt);
  c.seed = 2;
  EXPECT_NE(heap_initial(c).x[0].x, a.x[0].x);
}

TEST(DemRepose, RejectsBadCases) {
  HeapCase c = small_case(0.5, 0.1);
  c.duration = 0.3;  // shorter than settle + lift
  EXPECT_THROW(heap_initial(c), biotill::InputError);
  c = small_case(0.5, 0.1);
  c.solid_fraction = 0.6;
  EXPECT_THROW(heap_initial(c), biotill::InputError);
  c = small_case(0.5, 0.1);
  c.restitution = 0.01;  // outside the LIGGGHTS range
  EXPECT_THROW(heap_initial(c), biotill::InputError);
}

TEST(DemRepose, LiggghtsDeckCarriesTheSameCase) {
  const HeapCase c = small_case(0.3, 0.05);
  const auto dir = temp_dir("deck");
  write_liggghts_case(c, dir);
  const HeapInitial in = heap_initial(c);
  std::ifstream data(dir / "heap.data");
  std::string line;
  while (std::getline(data, line) && line != "Atoms") {
  }
  std::getline(data, line);
  int id, type, count = 0;
  double dia, rho, x, y, z;
  while (data >> id >> type >> dia >> rho >> x >> y >> z) {
    ASSERT_LE(id, c.n);
    EXPECT_EQ(type, 1);
    EXPECT_EQ(dia, 2 * in.radius[id - 1]);  // 17 significant digits: exact
    EXPECT_EQ(x, in.x[id - 1].x);
    EXPECT_EQ(z, in.x[id - 1].z);
    ++count;
  }
  EXPECT_EQ(count, c.n);
  std::ifstream deck(dir / "in.heap");
  std::stringstream ss;
  ss << deck.rdbuf();
  const std::string s = ss.str();
  EXPECT_NE(s.find("pair_style gran model hertz tangential history rolling_friction epsd2\n"), std::string::npos);
  EXPECT_NE(s.find("coefficientFriction peratomtypepair 3 0.29999999999999999 0.90000000000000002 "
                   "0.10000000000000001"),
            std::string::npos);
  EXPECT_NE(s.find("run " + std::to_string(in.settle_steps) + "\n"), std::string::npos);
  EXPECT_NE(s.find("run " + std::to_string(in.lift_steps) + "\n"), std::string::npos);
  EXPECT_NE(s.find("run " + std::to_string(in.steps - in.settle_steps - in.lift_steps) + "\n"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "cylinder.stl"));
  std::filesystem::remove_all(dir);
}

TEST(DemRepose, ReadsTheLastDumpSnapshot) {
  const auto dir = temp_dir("dump");
  std::filesystem::create_directories(dir);
  std::ofstream f(dir / "heap.dump");
  for (int step : {0, 100}) {
    f << "ITEM: TIMESTEP\n" << step << "\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n0 1\n"
      << "ITEM: ATOMS id radius x y z \n1 0.002 " << step << " 0 0.002\n2 0.003 0.01 0.02 0.03\n";
  }
  f.close();
  const DumpFrame fr = read_liggghts_dump(dir / "heap.dump");
  EXPECT_EQ(fr.step, 100);
  ASSERT_EQ(fr.x.size(), 2u);
  EXPECT_EQ(fr.x[0].x, 100.0);
  EXPECT_EQ(fr.x[1].z, 0.03);
  EXPECT_EQ(fr.radius[1], 0.003);
  std::ofstream bad(dir / "bad.dump");
  bad << "ITEM: TIMESTEP\n1\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id x y\n1 0 0\n";
  bad.close();
  EXPECT_THROW(read_liggghts_dump(dir / "bad.dump"), biotill::InputError);
  std::ofstream bad2(dir / "bad2.dump");
  bad2 << "ITEM: TIMESTEP\nxyz\n";
  bad2.close();
  EXPECT_THROW(read_liggghts_dump(dir / "bad2.dump"), biotill::InputError);
  EXPECT_THROW(read_liggghts_dump(dir / "missing.dump"), biotill::IoError);
  std::filesystem::remove_all(dir);
}
