// biotill diagnose end to end on the tiny hidden-effect bed (shared cache):
// a hidden idle torque is named, the outputs are complete, the extended deck
// it writes removes the discrepancy; bad input exits 2 naming the problem.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "../cli/run_cli.hpp"
#include "hidden_effects.hpp"

namespace biotill::studies {
namespace {
using biotill::test::run_cli;
using biotill::test::slurp;
using namespace testing;
namespace fs = std::filesystem;

fs::path out_dir(const std::string& n) {
  return fs::temp_directory_path() / ("biotill_diagcli_" + n + "_" + std::to_string(::getpid()));
}

std::string common_args() {
  return " --workers 2 --cache " + (cache_root() / "jobs").string() + " --bed-cache " + (cache_root() / "beds").string();
}

TEST(DiagnoseCli, NamesAHiddenIdleTorqueAndItsExtendedDeckFixesIt) {
  ModelExtensions e;
  e.idle_torque_Nm = 2.0;
  const auto conditions = tiny_conditions();
  const MeasuredData data = noisy_data(conditions, simulate(conditions, e), 0.02, 7, "cli-idle");
  const fs::path deck = cache_root() / "tiny_deck.yaml";
  tiny_deck();  // writes it
  const fs::path out = out_dir("idle");
  fs::remove_all(out);
  auto r = run_cli("diagnose --measured " + data.source.string() + " --deck " + deck.string() + common_args() +
                   " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("simulation vs measured (12 conditions): torque_Nm: mean error"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cause: drivetrain / idle torque"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("report: " + (out / "report.md").string()), std::string::npos) << r.out;
  for (const char* f : {"report.md", "errors.csv", "residual_tests.csv", "candidates.csv", "summary.json",
                        "extended.yaml", "measured_vs_simulated_torque_Nm.png", "bland_altman_torque_Nm.png",
                        "residuals_vs_depth_mm.png", "residuals_vs_rpm.png", "candidates.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["named"], "idle-torque");
  EXPECT_EQ(j["conditions"], 12);
  EXPECT_LT(j["extended_rms_error_percent"].get<double>(), 0.25 * j["base_rms_error_percent"].get<double>());
  const std::string report = slurp(out / "report.md");
  EXPECT_NE(report.find("## Candidate causes"), std::string::npos);
  EXPECT_NE(report.find("**named**"), std::string::npos);
  const std::string ext = slurp(out / "extended.yaml");
  const auto at = ext.find("\nidle-torque: ");
  ASSERT_NE(at, std::string::npos) << ext;
  EXPECT_NEAR(std::stod(ext.substr(at + 14)), 2.0, 0.2) << ext;
  // The extended deck as the new base: nothing left to explain.
  const fs::path again = out_dir("idle-again");
  fs::remove_all(again);
  r = run_cli("diagnose --measured " + data.source.string() + " --deck " + (out / "extended.yaml").string() +
              common_args() + " --out " + again.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("cause: no significant discrepancy"), std::string::npos) << r.out;
  const auto j2 = nlohmann::json::parse(slurp(again / "summary.json"));
  EXPECT_TRUE(j2["named"].is_null());
  EXPECT_LT(j2["base_rms_error_percent"].get<double>(), 4.0);
  EXPECT_EQ(j2["jobs"]["computed"], 0);  // every run from the cache
  fs::remove_all(out);
  fs::remove_all(again);
}

TEST(DiagnoseCli, BadInputExits2AndWritesNothing) {
  tiny_deck();
  const fs::path deck = cache_root() / "tiny_deck.yaml";
  const fs::path dir = out_dir("bad");
  fs::create_directories(dir);
  auto put = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const fs::path out = dir / "out";
  auto diagnose = [&](const std::string& measured, const std::string& deck_path) {
    return run_cli("diagnose --measured " + measured + " --deck " + deck_path + common_args() + " --out " + out.string());
  };
  auto r = diagnose(put("units.csv", "rpm,depth_mm,torque\n160,50,3\n240,75,5\n"), deck.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("column 'torque' has no unit"), std::string::npos) << r.err;
  r = diagnose(put("one.csv", "rpm,depth_mm,torque_Nm\n160,50,3\n"), deck.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("at least two conditions"), std::string::npos) << r.err;
  r = diagnose(put("deep.csv", "rpm,depth_mm,torque_Nm\n160,50,3\n240,400,5\n"), deck.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("condition blade=it245 rpm=240"), std::string::npos) << r.err;
  r = diagnose(put("ok.csv", "rpm,depth_mm,torque_Nm\n160,50,3\n240,75,5\n"), put("deck.yaml", "blade: it245\nsoyl: x\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("did you mean 'soil'"), std::string::npos) << r.err;
  r = run_cli("diagnose --measured " + (dir / "ok.csv").string() + " --deck " + deck.string() +
              " --candidates idle-torqe,roller --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("did you mean 'idle-torque'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace biotill::studies
