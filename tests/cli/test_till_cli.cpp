// biotill till: a small IT245 run writes timeseries.csv, summary.json with
// a positive (resisting) torque, PNG plots and VTK, and reuses the cached bed;
// the same run from a YAML deck; bad input (unknown soil, malformed --bin,
// misspelt deck key) exits 2 naming what is wrong.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>

#include "run_cli.hpp"

namespace fs = std::filesystem;
using biotill::test::run_cli;
using biotill::test::slurp;

namespace {
fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("biotill_till_cli_" + name);
  fs::remove_all(d);
  return d;
}
}  // namespace

TEST(TillCli, SmallRunWritesSummaryAndReusesTheBed) {
  const fs::path out = fresh("run"), cache = fresh("cache");
  const std::string args = "till --blade it245 --rpm 240 --speed 0.5 --depth 60 --bin 400x150x160 --cache " +
                           cache.string() + " --out " + out.string();
  auto r = run_cli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("settled in"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  const auto& m = j["metrics"];
  EXPECT_GT(m["drive_torque_mean"]["value"].get<double>(), 0.0);  // the soil resists the rotation
  EXPECT_NEAR(m["kinematics_speed_ratio"]["value"].get<double>(),
              j["setup"]["radius_m"].get<double>() * 240 * 2 * M_PI / 60 / 0.5, 1e-9);
  EXPECT_NE(slurp(out / "timeseries.csv").find("drive_torque_Nm"), std::string::npos);
  for (const char* f : {"torque_vs_angle.png", "three_axis.png", "disturbed_profiles.png", "vtk/soil.pvd",
                        "vtk/blade.pvd"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_NE(r.out.find("plots:"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("particle-steps/s"), std::string::npos) << r.err;  // progress
  auto again = run_cli(args);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("from the cache"), std::string::npos) << again.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "summary.json"))["metrics"]["drive_torque_mean"], m["drive_torque_mean"]);
  // The same run as a deck; the command line wins over the deck.
  const fs::path deck = out / "run.yaml", out2 = fresh("deck");
  {
    std::ofstream d(deck);
    d << "blade: it245\nrpm: 240\nspeed: 0.5\ndepth: 60\nbin: 400x150x160\nvtk-frames: 0\ncache: "
      << cache.string() << "\nout: " << out2.string() << "\n";
  }
  auto fromdeck = run_cli("till " + deck.string());
  ASSERT_EQ(fromdeck.code, 0) << fromdeck.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(out2 / "summary.json"))["metrics"]["drive_torque_mean"],
            m["drive_torque_mean"]);
  EXPECT_FALSE(fs::exists(out2 / "vtk"));
  {
    std::ofstream d(deck);
    d << "blade: it245\nrmp: 240\n";
  }
  auto typo = run_cli("till " + deck.string() + " --out " + out2.string());
  EXPECT_EQ(typo.code, 2);
  EXPECT_NE(typo.err.find("run.yaml:2: key 'rmp'"), std::string::npos) << typo.err;
  EXPECT_NE(typo.err.find("did you mean 'rpm'"), std::string::npos) << typo.err;
  fs::remove_all(out);
  fs::remove_all(out2);
  fs::remove_all(cache);
}

TEST(TillCli, BadInputNamesTheProblem) {
  const fs::path out = fresh("bad");
  auto soil = run_cli("till --soil clay-moon --no-cache --out " + out.string());
  EXPECT_EQ(soil.code, 2);
  EXPECT_NE(soil.err.find("clay-moon"), std::string::npos) << soil.err;
  EXPECT_NE(soil.err.find("yrd-loam"), std::string::npos) << soil.err;
  auto bin = run_cli("till --bin 400x150 --no-cache --out " + out.string());
  EXPECT_EQ(bin.code, 2);
  EXPECT_NE(bin.err.find("--bin '400x150'"), std::string::npos) << bin.err;
  auto slots = run_cli("till --wall-slots 40 --no-cache --out " + out.string());
  EXPECT_EQ(slots.code, 2);
  EXPECT_NE(slots.err.find("--wall-slots"), std::string::npos) << slots.err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

// The sample deck is read (blade, soil, rpm, ...) and a bad override is
// reported before any bed is prepared.
TEST(TillCli, SampleDeckIsReadAndCheckedBeforeTheBed) {
  const fs::path out = fresh("sample");
  auto r = run_cli("till " + (fs::path(BIOTILL_SOURCE_DIR) / "samples/tillage/baseline.yaml").string() +
                   " --depth 1000 --no-cache --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("beyond the bin"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("preparing"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST(TillCli, BladeMeshFileIsTilledAsItIs) {
  const fs::path dir = fresh("file");
  fs::create_directories(dir);
  const fs::path stl = dir / "it245.stl";
  ASSERT_EQ(run_cli("blade it245 --out " + stl.string()).code, 0);
  auto r = run_cli("till --blade " + stl.string() + " --depth 60 --bin 400x150x160 --no-cache --out " +
                   (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
  EXPECT_EQ(j["setup"]["blade"], "it245");
  EXPECT_GT(j["metrics"]["drive_torque_mean"]["value"].get<double>(), 0.0);
  fs::remove_all(dir);
}
