// The rotary virtual test: a tillage metric (torque, power, forces) as a
// calibration target; bed and run parameters split as in the chisel test.
#include <gtest/gtest.h>

#include <cmath>

#include "../cli/run_cli.hpp"
#include "biotill/common/error.hpp"
#include "biotill/studies/params_file.hpp"
#include "biotill/studies/virtual_test.hpp"

namespace biotill::studies {
namespace {

RotaryTestOptions tiny() {
  RotaryTestOptions o;
  o.bin = tillage::BinSize{0.5, 0.15, 0.16};
  o.depth = 0.06;
  o.rpm = 240;
  return o;
}

TEST(StudiesRotaryTest, RunsOneBladeAndReportsConsistentMetrics) {
  const VirtualTest t = rotary_test(tiny());
  EXPECT_EQ(t.name, "rotary");
  for (const char* r : {"torque_Nm", "peak_torque_Nm", "power_kW", "draft_N", "vertical_N"})
    EXPECT_NE(t.response(r), nullptr) << r;
  EXPECT_NE(t.parameter("soil_steel_friction"), nullptr);
  const Target target = parse_target("torque_Nm=27.22", t);
  EXPECT_EQ(target.response, "torque_Nm");
  // Soil-steel parameters run on the shared bed; soil parameters change it.
  EXPECT_EQ(t.setup.key({{"soil_steel_friction", 0.3}}), t.setup.key({{"soil_steel_friction", 0.6}}));
  EXPECT_NE(t.setup.key({{"yield_strength", 30000}}), t.setup.key({{"yield_strength", 70000}}));
  const ResponseMap r = t.run({{kReplicateKey, 0}});
  EXPECT_GT(r.at("torque_Nm"), 0.5);
  EXPECT_GT(r.at("peak_torque_Nm"), r.at("torque_Nm"));
  // Power is the mean drive torque times the shaft speed.
  EXPECT_NEAR(r.at("power_kW"), r.at("torque_Nm") * 240 * 2 * M_PI / 60 * 1e-3, 1e-9 * r.at("power_kW"));
  EXPECT_GT(r.at("particles"), 1000);
}

TEST(StudiesRotaryTest, BadInputNamesTheProblem) {
  RotaryTestOptions o = tiny();
  o.depth = 0.3;  // beyond the 160 mm bin
  EXPECT_THROW(rotary_test(o), InputError);
  o = tiny();
  o.blade = "it999";
  EXPECT_THROW(rotary_test(o), InputError);
  const auto r = biotill::test::run_cli("calibrate --test rotary --target torque_Nm=27 --params " +
                                        std::string(BIOTILL_SOURCE_DIR) + "/samples/studies/chisel_params.yaml" +
                                        " --bin 500x150x160 --depth 400 --out /tmp/biotill-rotary-bad");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("depth"), std::string::npos) << r.err;
  const auto r2 = biotill::test::run_cli("calibrate --test rotray --target torque_Nm=27 --params x --out /tmp/x");
  EXPECT_EQ(r2.code, 2);
  EXPECT_NE(r2.err.find("did you mean 'rotary'"), std::string::npos) << r2.err;
}

}  // namespace
}  // namespace biotill::studies

namespace biotill::studies {
namespace {

TEST(StudiesSampleTests, CalibTestSamplesAreVirtualTests) {
  for (const char* name : {"repose", "shear", "slide"}) {
    const VirtualTest t = make_virtual_test(name);
    EXPECT_EQ(t.name, name);
    EXPECT_NE(t.parameter("soil_soil_friction"), nullptr) << name;
    EXPECT_FALSE(t.responses.empty());
  }
  EXPECT_NE(make_virtual_test("shear").response("cohesion_kPa"), nullptr);
  EXPECT_NE(make_virtual_test("repose").response("angle_deg"), nullptr);
  // The sliding plate: its effective friction follows the soil-steel contact friction.
  const VirtualTest slide = make_virtual_test("slide");
  const ResponseMap lo = slide.run({{"soil_steel_friction", 0.3}, {kReplicateKey, 0}});
  const ResponseMap hi = slide.run({{"soil_steel_friction", 0.6}, {kReplicateKey, 0}});
  std::printf("slide mu_eff %.4f (mu 0.3), %.4f (mu 0.6)\n", lo.at("mu_effective"), hi.at("mu_effective"));
  EXPECT_GT(lo.at("normal_force_N"), 0);
  EXPECT_GT(hi.at("mu_effective"), lo.at("mu_effective") + 0.1);
  try {
    make_virtual_test("slid");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'slide'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace biotill::studies
