#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "biotill/common/error.hpp"
#include "biotill/tillage/summary.hpp"
#include "expect_error.hpp"

namespace bt = biotill::tillage;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const char* name) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(TillageSummary, WritesEveryMetricWithItsUnit) {
  bt::Summary s;
  bt::TorqueStats t;
  t.mean_Nm = 30.5;
  t.peak_Nm = 50;
  t.rms_Nm = 31;
  t.std_Nm = 5.5;
  t.samples = 100;
  t.window = {0.25, 1.0};
  bt::add_metric(s, "torque", t);
  bt::add_metric(s, "rotor", bt::rotor_kinematics(0.1, 30, 0.5, 2));  // λ ≤ 1: a warning
  bt::add_metric(s, "wear", bt::wear_by_region({1e-9, 3e-9}, {"bending_zone", "sidelong_edge"}));
  s.add("power", bt::shaft_power_W(240, 30.5), "W");

  const fs::path dir = temp_dir("biotill_test_tillage_summary");
  s.write(dir / "summary.json");
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["format"], "biotill-tillage-summary");
  EXPECT_EQ(j["metrics"]["torque_mean"]["value"], 30.5);
  EXPECT_EQ(j["metrics"]["torque_mean"]["unit"], "N.m");
  EXPECT_EQ(j["metrics"]["torque_samples"]["unit"], "count");
  EXPECT_EQ(j["metrics"]["rotor_speed_ratio"]["unit"], "1");
  EXPECT_NEAR(j["metrics"]["rotor_speed_ratio"]["value"].get<double>(), 0.1 * M_PI / 0.5, 1e-12);
  EXPECT_EQ(j["metrics"]["rotor_speed_ratio_warning"]["value"], true);
  EXPECT_EQ(j["metrics"]["rotor_bite_length"]["unit"], "m");
  EXPECT_NEAR(j["metrics"]["wear_sidelong_edge_fraction"]["value"].get<double>(), 0.75, 1e-15);
  EXPECT_EQ(j["metrics"]["wear_sidelong_edge_volume"]["unit"], "m^3");
  EXPECT_NEAR(j["metrics"]["power"]["value"].get<double>(), 2 * M_PI * 240 * 30.5 / 60, 1e-9);
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_NE(j["warnings"][0].get<std::string>().find("<= 1"), std::string::npos);
  for (const auto& [key, m] : j["metrics"].items()) EXPECT_TRUE(m.contains("unit")) << key;
  // Atomic write leaves no temp file beside the target.
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
  fs::remove_all(dir);
}

TEST(TillageSummary, BadInputNamesTheProblem) {
  bt::Summary s;
  s.add("a", 1.0, "m");
  EXPECT_THROW_MSG(s.add("a", 2.0, "m"), biotill::InputError, "summary metric 'a' added twice");
  EXPECT_THROW_MSG(s.add("b", 2.0, ""), biotill::InputError, "summary metric 'b' has no unit");
  EXPECT_THROW_MSG(s.add("", 2.0, "m"), biotill::InputError, "key is empty");
  EXPECT_THROW_MSG(s.add("c", std::nan(""), "m"), biotill::NumericalError, "summary metric 'c' is not finite");
  EXPECT_THROW_MSG(s.add_series("d", {1.0, INFINITY}, "m"), biotill::NumericalError, "'d[1]' is not finite");
  // The parent "directory" is a regular file: the write must fail as IoError.
  const fs::path dir = temp_dir("biotill_test_tillage_summary_bad");
  std::ofstream(dir / "plain_file") << "x";
  EXPECT_THROW_MSG(s.write(dir / "plain_file" / "summary.json"), biotill::IoError, "cannot create directory");
  EXPECT_FALSE(fs::exists(dir / "plain_file" / "summary.json"));
  fs::remove_all(dir);
}

TEST(TillageSummary, InfoIsAddedOnlyWhenUsed) {
  bt::Summary s;
  EXPECT_FALSE(s.json().contains("info"));  // the layout of summaries without info is unchanged
  s.add_info("soil", "yrd-loam");
  EXPECT_EQ(s.json()["info"]["soil"], "yrd-loam");
  EXPECT_THROW_MSG(s.add_info("soil", "x"), biotill::InputError, "summary info 'soil' added twice");
  EXPECT_THROW_MSG(s.add_info("", "x"), biotill::InputError, "info key is empty");
}
