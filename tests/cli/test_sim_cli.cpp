// biotill sim: the sample deck runs (time series with units, VTK, summary),
// a paused-and-resumed run writes the same time series as a straight one,
// and a misspelt key is an input error (exit 2) naming key and suggestion.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace fs = std::filesystem;
using biotill::test::run_cli;
using biotill::test::slurp;

namespace {
const std::string kDeck = std::string(BIOTILL_SOURCE_DIR) + "/samples/dem/soil_bin_blade.yaml";
fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("biotill_sim_cli_" + name);
  fs::remove_all(d);
  return d;
}
}  // namespace

TEST(SimCli, SampleDeckWritesTimeSeriesVtkAndSummary) {
  const fs::path out = fresh("run");
  auto r = run_cli("sim " + kDeck + " --out " + out.string() + " --steps 40 --threads 1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("3000 particles"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("particle-steps/s"), std::string::npos) << r.err;  // progress line
  const std::string ts = slurp(out / "timeseries.csv");
  EXPECT_NE(ts.find("time_s,step,kinetic_energy_J,contacts,blade_plate_Fx_N"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "particles.pvd"));
  EXPECT_TRUE(fs::exists(out / "blade_plate.pvd"));
  // The blade tracks wear (wear_constant): columns, cell data, per-triangle table.
  EXPECT_NE(ts.find(",blade_plate_wear_m3,blade_plate_mean_normal_stress_Pa"), std::string::npos);
  EXPECT_NE(slurp(out / "blade_plate_000000.vtp").find("Name=\"wear_depth_m\""), std::string::npos);
  EXPECT_NE(slurp(out / "blade_plate_triangles.csv").find("triangle,area_m2,wear_volume_m3"), std::string::npos);
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["status"], "stopped");
  EXPECT_EQ(j["step"].get<int>(), 40);
  EXPECT_EQ(j["particles"].get<int>(), 3000);
  EXPECT_GE(j["checkpoints_written"].get<int>(), 1);  // the pause is resumable
  fs::remove_all(out);
}

TEST(SimCli, PausedAndResumedRunMatchesStraightRun) {
  const fs::path a = fresh("straight"), b = fresh("paused");
  ASSERT_EQ(run_cli("sim " + kDeck + " --out " + a.string() + " --steps 60 --threads 1").code, 0);
  ASSERT_EQ(run_cli("sim " + kDeck + " --out " + b.string() + " --steps 25 --threads 1").code, 0);
  auto r = run_cli("sim " + kDeck + " --out " + b.string() + " --resume --steps 35 --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string ta = slurp(a / "timeseries.csv"), tb = slurp(b / "timeseries.csv");
  EXPECT_GT(std::count(ta.begin(), ta.end(), '\n'), 6);
  EXPECT_EQ(ta, tb);  // bitwise the same numbers, 1 then 2 threads
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(SimCli, MisspeltKeyIsInputErrorWithSuggestion) {
  const fs::path dir = fresh("bad");
  fs::create_directories(dir);
  std::string text = slurp(kDeck);
  const auto pos = text.find("restitution");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 11, "restitusion");
  const fs::path deck = dir / "bad.yaml";
  std::ofstream(deck) << text;
  fs::copy(fs::path(kDeck).parent_path() / "blade_plate.obj", dir / "blade_plate.obj");
  auto r = run_cli("sim " + deck.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("restitusion"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'restitution'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
  fs::remove_all(dir);
}
