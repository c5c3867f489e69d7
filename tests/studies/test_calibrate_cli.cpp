// biotill calibrate: bad input exits 2 with the file, line and key; the
// analytic calibration writes its outputs, and a second run with the same
// cache computes nothing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "../cli/run_cli.hpp"

using biotill::test::run_cli;
using biotill::test::slurp;
namespace fs = std::filesystem;

namespace {
const std::string kSample = std::string(BIOTILL_SOURCE_DIR) + "/samples/studies/chisel_params.yaml";
fs::path tmp(const std::string& n) {
  return fs::temp_directory_path() / ("biotill_calcli_" + n + "_" + std::to_string(::getpid()));
}
}  // namespace

TEST(StudiesCalibrateCli, BadInputExits2WithWhere) {
  const fs::path bad = tmp("bad.yaml");
  { std::ofstream(bad) << "parameters:\n  - {name: soil_soil_friction, low: 0.4, high: 0.7}\n  - {name: yeild_strength, low: 1, high: 2}\n"; }
  auto r = run_cli("calibrate --test analytic --target draft_N=712 --params " + bad.string() + " --out " + tmp("o1").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(bad.string() + ":3: key 'parameters[1].name': unknown parameter 'yeild_strength'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'yield_strength'?"), std::string::npos) << r.err;
  r = run_cli("calibrate --test analytc --target draft_N=712 --params " + kSample + " --out " + tmp("o1").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("did you mean 'analytic'"), std::string::npos) << r.err;
  r = run_cli("calibrate --test analytic --params " + kSample + " --out " + tmp("o1").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--target: missing"), std::string::npos) << r.err;
  r = run_cli("calibrate --test analytic --target torque_Nm=27 --params " + kSample + " --out " + tmp("o1").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown response 'torque_Nm'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp("o1")));
  fs::remove(bad);
}

TEST(StudiesCalibrateCli, AnalyticRunWritesOutputsAndResumesFromCache) {
  const fs::path out = tmp("out"), cache = tmp("cache");
  fs::remove_all(out);
  fs::remove_all(cache);
  const std::string args = "calibrate --test analytic --target draft_N=712 --params " + kSample + " --workers 2 --cache " +
                           cache.string() + " --out " + out.string();
  auto r = run_cli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_LT(std::fabs(j["validation"]["relative_error_percent"].get<double>()), 2.0);
  const int computed = j["jobs"]["computed"].get<int>() + j["jobs"]["cached"].get<int>();
  EXPECT_GE(computed, 12 + 2 + 16);  // PB, ascent (>= 2 steps), CCD 17 less the reused centre
  EXPECT_NE(slurp(out / "report.md").find("Table 5"), std::string::npos);
  ASSERT_EQ(j["stages"].size(), 4u);
  EXPECT_EQ(j["stages"][1]["stage"], "ascent");
  EXPECT_EQ(j["stages"][3]["computed"].get<int>(), 1);  // the validation run
  EXPECT_EQ(j["stages"][2]["cached"].get<int>(), 3);    // CCD centre and two corners = ascent steps 1, 0, 2
  // X1 (effect 116 N) is significant but the fourth: held, not carried (--max-factors 3).
  const std::string effects = slurp(out / "effects.csv");
  const auto x1 = effects.find("\nX1,");
  ASSERT_NE(x1, std::string::npos);
  EXPECT_EQ(effects.substr(effects.find('\n', x1 + 1) - 4, 4), ",1,0");
  EXPECT_NE(slurp(out / "report.md").find("yes, held (--max-factors)"), std::string::npos);
  r = run_cli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j2 = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j2["jobs"]["computed"].get<int>(), 0);
  EXPECT_EQ(j2["jobs"]["cached"].get<int>(), computed);
  EXPECT_EQ(j2["validation"]["value"].get<double>(), j["validation"]["value"].get<double>());
  fs::remove_all(out);
  fs::remove_all(cache);
}
