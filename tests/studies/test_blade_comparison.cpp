// Blade comparison on common beds: the paired per-cent difference and its t
// interval (known numbers), one blade against its own mesh file (exactly
// zero on common beds), two blades on a tiny bed with the intervals and the
// files, and the input checks before any bed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "biotill/common/error.hpp"
#include "biotill/geometry/mesh_io.hpp"
#include "biotill/studies/blade_comparison.hpp"

using namespace biotill;
using namespace biotill::studies;
namespace fs = std::filesystem;

namespace {
BladeComparisonSpec tiny(const std::vector<std::string>& blades) {
  BladeComparisonSpec s;
  s.blades = blades;
  s.bed.preset = "yrd-loam";
  s.bed.scale = tillage::Scale::quick;
  s.bed.size = tillage::BinSize{0.5, 0.15, 0.12};
  s.bed.seed = 5;
  s.beds = 2;
  s.rotary.rpm = 240;
  s.rotary.speed = 0.5;
  s.rotary.depth = 0.06;
  s.rotary.steady_revolutions = 2;
  s.rotary.wall_slots = 32;
  return s;
}
fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("biotill_test_compare_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(BladeComparison, PairedDifferenceAndItsInterval) {
  // Per bed: +11.111 %, +20 %, +10 %; mean 13.7037 %, sd 5.4882 %, t(0.975, 2) = 4.302653.
  const BladeDifference d = paired_difference({10, 12, 11}, {9, 10, 10}, 0.95);
  ASSERT_EQ(d.per_unit.size(), 3u);
  EXPECT_NEAR(d.per_unit[0], 100.0 / 9, 1e-12);
  EXPECT_NEAR(d.percent, (100.0 / 9 + 20 + 10) / 3, 1e-12);
  const double m = (100.0 / 9 + 20 + 10) / 3;
  const double sd = std::sqrt((std::pow(100.0 / 9 - m, 2) + std::pow(20 - m, 2) + std::pow(10 - m, 2)) / 2);
  const double half = 4.302652729749464 * sd / std::sqrt(3.0);
  EXPECT_NEAR(d.ci_lo, m - half, 1e-9);
  EXPECT_NEAR(d.ci_hi, m + half, 1e-9);
  EXPECT_TRUE(d.resolved);  // 13.70 +- 13.64 %: the interval just excludes 0
  EXPECT_NEAR(d.ci_lo, 0.0882, 0.0005);
  EXPECT_FALSE(paired_difference({10, 9, 11}, {9, 10, 10}, 0.95).resolved);  // +11.1, -10, +10 %
  const BladeDifference e = paired_difference({10, 11, 10.5, 10.2}, {9, 10, 9.6, 9.2}, 0.95);
  EXPECT_TRUE(e.resolved);
  EXPECT_GT(e.ci_lo, 0.0);
  EXPECT_THROW(paired_difference({1, 2}, {1}, 0.95), InputError);
  EXPECT_THROW(paired_difference({1}, {0}, 0.95), NumericalError);
}

TEST(BladeComparison, InputsAreCheckedBeforeAnyBed) {
  auto message = [](const BladeComparisonSpec& s) {
    try {
      check_blade_comparison(s);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(tiny({"it245"})), "blade comparison: 1 blade(s) given; compare needs at least 2");
  EXPECT_EQ(message(tiny({"it245", "it245"})), "blade comparison: blade 'it245' is given twice");
  BladeComparisonSpec s = tiny({"it245", "it225"});
  s.beds = 0;
  EXPECT_EQ(message(s), "blade comparison: beds = 0: must be in 1..1000");
  s = tiny({"it245", "it225"});
  s.confidence = 1.5;
  EXPECT_EQ(message(s), "blade comparison: confidence = 1.5: must be in (0, 1)");
  s = tiny({"it245", "it225"});
  s.beds = 1;
  s.rotary.steady_revolutions = 1;
  EXPECT_NE(message(s).find("no spread"), std::string::npos);
  s = tiny({"it245", "it999"});
  EXPECT_NE(message(s).find("blade 'it999' is neither a mesh file nor a blade type"), std::string::npos) << message(s);
  s = tiny({"it245", "it225"});
  s.rotary.depth = 0.5;  // deeper than the bin
  EXPECT_NE(message(s).find("depth"), std::string::npos) << message(s);
  EXPECT_EQ(message(tiny({"it245", "it225"})), "accepted");
}

TEST(BladeComparison, TwoBladesOnCommonBeds) {
  const fs::path dir = temp_dir("two");
  // The IT245 against its own mesh as a file: on common beds the runs are
  // identical, so the difference is exactly 0 with a zero-width interval.
  const geometry::TriMesh m = tillage::blade_mesh("it245", tillage::dem_blade_settings());
  geometry::write_mesh(dir / "same.obj", m);
  BladeComparisonSpec s = tiny({"it245", (dir / "same.obj").string(), "it225"});
  const BladeComparison r = compare_blades(s);
  ASSERT_EQ(r.torques.size(), 3u);
  ASSERT_EQ(r.differences.size(), 2u);
  ASSERT_EQ(r.bed_seeds, (std::vector<std::uint64_t>{5, 6}));
  const BladeTorque& it245 = r.torques[0];
  ASSERT_EQ(it245.per_bed.size(), 2u);
  ASSERT_EQ(it245.per_bite.size(), 2u);
  EXPECT_EQ(it245.per_bite[0].size(), 2u);
  EXPECT_GT(it245.mean, 0.0);
  EXPECT_LT(it245.ci_lo, it245.mean);
  EXPECT_GT(it245.ci_hi, it245.mean);
  // Two beds: mean +- t(0.975, 1) sd / sqrt 2.
  EXPECT_NEAR(it245.ci_hi - it245.mean, 12.706204736174707 * it245.sd_bed / std::sqrt(2.0), 1e-9 * it245.mean);
  EXPECT_EQ(r.differences[0].percent, 0.0);
  EXPECT_EQ(r.differences[0].ci_lo, 0.0);
  EXPECT_EQ(r.differences[0].ci_hi, 0.0);
  EXPECT_FALSE(r.differences[0].resolved);
  const BladeDifference& d = r.differences[1];
  const double expect = 50.0 * ((r.torques[2].per_bed[0] - it245.per_bed[0]) / it245.per_bed[0] +
                                (r.torques[2].per_bed[1] - it245.per_bed[1]) / it245.per_bed[1]);
  EXPECT_NEAR(d.percent, expect, 1e-9);
  EXPECT_EQ(d.spread, "bed to bed (2 beds)");
  std::printf("it245 %.3f N m [%.3f, %.3f]; it225 %.3f N m; it225 - it245 %+.1f %% [%+.1f, %+.1f]\n", it245.mean,
              it245.ci_lo, it245.ci_hi, r.torques[2].mean, d.percent, d.ci_lo, d.ci_hi);
  const auto files = write_blade_comparison(dir / "out", r, s);
  ASSERT_EQ(files.size(), 3u);
  for (const auto& f : files) EXPECT_GT(fs::file_size(f), 100u) << f;
  std::ifstream in(dir / "out" / "compare.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["differences"][1]["difference_percent"].get<double>(), d.percent);
  EXPECT_EQ(j["torques"][0]["per_bed_Nm"].size(), 2u);
  fs::remove_all(dir);
}
