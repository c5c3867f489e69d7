// biotill till: a small IT245 run writes timeseries.csv and summary.json with
// a positive (resisting) torque and reuses the cached bed; bad input (unknown
// soil, depth beyond the bin, malformed --bin) exits 2 naming what is wrong.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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
  const std::string args = "till --blade it245 --rpm 240 --speed 0.5 --depth 60 --bin 0.4x0.15x0.16 --cache " +
                           cache.string() + " --out " + out.string();
  auto r = run_cli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("settled in"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_GT(j["mean_drive_torque_Nm"].get<double>(), 0.0);  // the soil resists the rotation
  EXPECT_NEAR(j["speed_ratio"].get<double>(), j["radius_m"].get<double>() * 240 * 2 * M_PI / 60 / 0.5, 1e-9);
  EXPECT_NE(slurp(out / "timeseries.csv").find("drive_torque_Nm"), std::string::npos);
  auto again = run_cli(args);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("from the cache"), std::string::npos) << again.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "summary.json"))["mean_drive_torque_Nm"], j["mean_drive_torque_Nm"]);
  fs::remove_all(out);
  fs::remove_all(cache);
}

TEST(TillCli, BadInputNamesTheProblem) {
  const fs::path out = fresh("bad");
  auto soil = run_cli("till --soil clay-moon --no-cache --out " + out.string());
  EXPECT_EQ(soil.code, 2);
  EXPECT_NE(soil.err.find("clay-moon"), std::string::npos) << soil.err;
  EXPECT_NE(soil.err.find("yrd-loam"), std::string::npos) << soil.err;
  auto bin = run_cli("till --bin 0.4x0.15 --no-cache --out " + out.string());
  EXPECT_EQ(bin.code, 2);
  EXPECT_NE(bin.err.find("--bin '0.4x0.15'"), std::string::npos) << bin.err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST(TillCli, BladeMeshFileIsTilledAsItIs) {
  const fs::path dir = fresh("file");
  fs::create_directories(dir);
  const fs::path stl = dir / "it245.stl";
  ASSERT_EQ(run_cli("blade it245 --out " + stl.string()).code, 0);
  auto r = run_cli("till --blade " + stl.string() + " --depth 60 --bin 0.4x0.15x0.16 --no-cache --out " +
                   (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
  EXPECT_EQ(j["blade"], "it245");
  EXPECT_GT(j["mean_drive_torque_Nm"].get<double>(), 0.0);
  fs::remove_all(dir);
}
