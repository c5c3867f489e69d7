// biotill calib-test: small shear-box and sliding-plate runs write
// summary.json (metrics with units), timeseries.csv and the PNG plots; bad
// input (unknown test, negative stress, depth beyond the bin, malformed --bin,
// options of another test) exits 2 naming what is wrong, before any run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace fs = std::filesystem;
using biotill::test::run_cli;
using biotill::test::slurp;

namespace {
fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("biotill_calib_cli_" + name);
  fs::remove_all(d);
  return d;
}
}  // namespace

TEST(CalibTestCli, ShearWritesTheEnvelope) {
  const fs::path out = fresh("shear");
  auto r = run_cli("calib-test shear --soil yrd-loam --normal-stress 2,6 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("phi ="), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["info"]["test"], "shear");
  EXPECT_EQ(j["metrics"]["friction_angle"]["unit"], "deg");
  EXPECT_GT(j["metrics"]["friction_angle"]["value"].get<double>(), 0.0);
  EXPECT_EQ(j["metrics"]["peak_shear_stress"]["values"].size(), 2u);
  EXPECT_EQ(j["metrics"]["cohesion"]["unit"], "Pa");
  EXPECT_NE(slurp(out / "timeseries.csv").find("shear_stress_Pa"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "shear.png"));
  EXPECT_TRUE(fs::exists(out / "envelope.png"));
  fs::remove_all(out);
}

TEST(CalibTestCli, SlideReportsBothFrictionCoefficients) {
  const fs::path out = fresh("slide");
  auto r = run_cli("calib-test slide --soil yrd-loam --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_NEAR(j["metrics"]["mu_contact"]["value"].get<double>(), 0.74, 1e-12);
  EXPECT_GT(j["metrics"]["mu_effective"]["value"].get<double>(), 0.2);
  EXPECT_TRUE(fs::exists(out / "friction.png"));
  EXPECT_NE(slurp(out / "timeseries.csv").find("friction_force_N"), std::string::npos);
  // VTK snapshots for ParaView (default every 0.05 s): soil and the frame mesh.
  EXPECT_TRUE(fs::exists(out / "vtk" / "soil.pvd"));
  EXPECT_TRUE(fs::exists(out / "vtk" / "frame.pvd"));
  EXPECT_TRUE(fs::exists(out / "vtk" / "soil_000000.vtp"));
  fs::remove_all(out);
}

TEST(CalibTestCli, BadInputNamesTheProblem) {
  const fs::path out = fresh("bad");
  auto name = run_cli("calib-test drop --out " + out.string());
  EXPECT_EQ(name.code, 2);
  EXPECT_NE(name.err.find("unknown test 'drop'"), std::string::npos) << name.err;
  auto stress = run_cli("calib-test shear --normal-stress=12,-5 --out " + out.string());
  EXPECT_EQ(stress.code, 2);
  EXPECT_NE(stress.err.find("normal stress -5 kPa must be > 0"), std::string::npos) << stress.err;
  auto depth = run_cli("calib-test chisel --depth 300 --no-cache --out " + out.string());
  EXPECT_EQ(depth.code, 2);
  EXPECT_NE(depth.err.find("beyond the bin"), std::string::npos) << depth.err;
  auto bin = run_cli("calib-test chisel --bin 1000x300 --no-cache --out " + out.string());
  EXPECT_EQ(bin.code, 2);
  EXPECT_NE(bin.err.find("--bin '1000x300'"), std::string::npos) << bin.err;
  auto other = run_cli("calib-test repose --bin 1000x300x250 --out " + out.string());
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("chisel test only"), std::string::npos) << other.err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}
