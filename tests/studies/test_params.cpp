// Params file, target and soil-parameter mapping: good input parsed, bad
// input rejected with the file, line, key and a suggestion.
#include <gtest/gtest.h>

#include "../tillage/expect_error.hpp"
#include "biotill/common/error.hpp"
#include "biotill/studies/params_file.hpp"
#include "biotill/studies/soil_parameters.hpp"
#include "biotill/studies/virtual_test.hpp"
#include "biotill/tillage/soil_bin.hpp"

using namespace biotill;
using namespace biotill::studies;

namespace {
const VirtualTest& test() {
  static const VirtualTest t = analytic_test();
  return t;
}
StudyParams parse(const std::string& s) { return parse_params_yaml(s, "p.yaml", test()); }

const dem::ContactModelSpec& law(const tillage::SoilPreset& p, int a, int b) {
  for (const auto& l : p.laws)
    if ((l.a == a && l.b == b) || (l.a == b && l.b == a)) return l.spec;
  return p.default_law;
}
}  // namespace

TEST(StudiesParams, SampleFileIsSeed000Table3) {
  const StudyParams s = read_params_file(std::string(BIOTILL_SOURCE_DIR) + "/samples/studies/chisel_params.yaml", test());
  ASSERT_EQ(s.parameters.size(), 7u);
  EXPECT_EQ(s.pb_runs, 12);
  EXPECT_EQ(s.parameters[4].name, "yield_strength");
  EXPECT_EQ(s.parameters[4].symbol, "X5");
  EXPECT_EQ(s.parameters[4].unit, "Pa");
  EXPECT_DOUBLE_EQ(s.parameters[4].low, 30000);
  EXPECT_DOUBLE_EQ(s.parameters[4].high, 70000);
  EXPECT_DOUBLE_EQ(s.parameters[6].centre(), 850);
}

TEST(StudiesParams, BadInputNamesFileLineAndKey) {
  EXPECT_THROW_MSG(parse("parameters:\n  - {name: soil_soil_friction, low: 0.4, high: 0.7}\n"
                         "  - {name: soil_stel_friction, low: 0.3, high: 0.6}\n"),
                   InputError, "p.yaml:3: key 'parameters[1].name': unknown parameter 'soil_stel_friction' for the "
                               "analytic test (did you mean 'soil_steel_friction'?)");
  EXPECT_THROW_MSG(parse("parameters:\n  - {name: soil_soil_friction, low: 0.7, high: 0.4}\n"), InputError,
                   "p.yaml:2: key 'parameters[0].high': soil_soil_friction: low = 0.7 must be below high = 0.4");
  EXPECT_THROW_MSG(parse("parameters:\n  - {name: yield_strength, low: 30, high: 70, unit: kPa}\n"), InputError,
                   "yield_strength is in Pa for the analytic test, not 'kPa'");
  EXPECT_THROW_MSG(parse("parameters:\n  - name: yield_strength\n    low: 30000\n    hihg: 70000\n"), InputError,
                   "p.yaml:4: unknown key 'parameters[0].hihg' (did you mean 'high'?)");
  EXPECT_THROW_MSG(parse("parameters:\n  - {name: yield_strength, low: 30000}\n"), InputError,
                   "key 'parameters[0].high': missing (required)");
  EXPECT_THROW_MSG(parse("parameters:\n  - {name: soil_steel_friction, low: -0.1, high: 0.6}\n"), InputError,
                   "soil_steel_friction = -0.1 - is outside its physical range [0, inf]");
  EXPECT_THROW_MSG(parse("parameter:\n  - {name: yield_strength, low: 1, high: 2}\n"), InputError,
                   "p.yaml:1: unknown key 'parameter' (did you mean 'parameters'?)");
  EXPECT_THROW_MSG(parse("parameters:\n  - {name: yield_strength, low: 1, high: 2}\nfixed: {yield_strength: 3}\n"),
                   InputError, "p.yaml:3: key 'fixed.yield_strength': 'yield_strength' is both screened and fixed");
  EXPECT_THROW_MSG(parse("parameters: [\n"), InputError, "p.yaml:2: YAML syntax error");
  EXPECT_THROW_MSG(parse("parameters:\n  - {name: yield_strength, low: 1, high: 2}\npb_runs: 16\n"), InputError,
                   "key 'pb_runs': 16: Plackett–Burman runs are 12, 20 or 24");
}

TEST(StudiesParams, TargetsAndTests) {
  const Target t = parse_target("draft_N=712", test());
  EXPECT_EQ(t.response, "draft_N");
  EXPECT_DOUBLE_EQ(t.value, 712);
  EXPECT_THROW_MSG(parse_target("draf_N=712", test()), InputError,
                   "--target: unknown response 'draf_N' of the analytic test (did you mean 'draft_N'?)");
  EXPECT_THROW_MSG(parse_target("draft_N", test()), InputError, "expected RESPONSE=VALUE");
  EXPECT_THROW_MSG(parse_target("draft_N=abc", test()), InputError, "'abc' is not a finite number");
  EXPECT_THROW_MSG(parse_target("", test()), InputError, "--target: missing");
  EXPECT_THROW_MSG(make_virtual_test("chisle"), InputError, "did you mean 'chisel'?");
}

TEST(StudiesParams, SoilParametersMapOntoThePreset) {
  const auto base = tillage::soil_preset("yrd-loam", tillage::Scale::quick);
  const auto sp = soil_parameters(base);
  auto find = [&](const std::string& n) {
    for (const auto& s : sp)
      if (s.info.name == n) return s;
    ADD_FAILURE() << n;
    return SoilParameter{};
  };
  // Baselines are the seed 000 calibrated values (section 2.3).
  EXPECT_DOUBLE_EQ(find("yield_strength").info.baseline, 41402);
  EXPECT_DOUBLE_EQ(find("soil_soil_friction").info.baseline, 0.65);
  EXPECT_DOUBLE_EQ(find("soil_steel_friction").info.baseline, 0.74);
  EXPECT_DOUBLE_EQ(find("cohesion_energy_density").info.baseline, 2415);
  EXPECT_DOUBLE_EQ(find("adhesion_energy_density").info.baseline, 2142);
  EXPECT_TRUE(find("yield_strength").changes_bed);
  EXPECT_FALSE(find("soil_steel_friction").changes_bed);
  tillage::SoilPreset p = base;
  apply_soil_parameter(p, "soil_steel_friction", 0.5);
  apply_soil_parameter(p, "soil_soil_friction", 0.45);
  apply_soil_parameter(p, "yield_strength", 50000);
  apply_soil_parameter(p, "adhesion_energy_density", 900);
  EXPECT_DOUBLE_EQ(law(p, 0, 1).friction, 0.5);
  EXPECT_DOUBLE_EQ(law(p, 0, 0).friction, 0.45);
  EXPECT_DOUBLE_EQ(law(p, 0, 1).cohesion_energy_density, 900);
  EXPECT_DOUBLE_EQ(law(p, 0, 0).cohesion_energy_density, 2415);  // soil-soil untouched
  EXPECT_DOUBLE_EQ(p.materials[0].yield_strength, 50000);
  EXPECT_DOUBLE_EQ(p.materials[1].yield_strength, base.materials[1].yield_strength);  // steel untouched
  EXPECT_THROW_MSG(apply_soil_parameter(p, "soil_steel_fricton", 0.5), InputError,
                   "unknown soil parameter 'soil_steel_fricton' (did you mean 'soil_steel_friction'?)");
  EXPECT_THROW_MSG(apply_soil_parameter(p, "soil_soil_restitution", 1.5), InputError, "outside its physical range");
  // Tobacco clay has no cohesion law: no cohesion parameters.
  const auto clay = soil_parameters(tillage::soil_preset("tobacco-clay", tillage::Scale::quick));
  for (const auto& s : clay) EXPECT_NE(s.info.name, "cohesion_energy_density");
}

TEST(StudiesParams, ChiselTestChecksItsSpecBeforeAnyJob) {
  ChiselTestOptions o;
  o.bin = tillage::BinSize{0.5, 0.2, 0.16};
  o.depth = 0.06;
  o.entry = 0.17;
  o.steady = 0.15;
  const VirtualTest t = chisel_test(o);
  ASSERT_NE(t.parameter("yield_strength"), nullptr);
  EXPECT_DOUBLE_EQ(t.parameter("yield_strength")->baseline, 41402);
  EXPECT_EQ(t.parameter("yield_strength")->unit, "Pa");
  ASSERT_NE(t.response("draft_N"), nullptr);
  // The fingerprint (cache key) changes with anything that changes the result.
  ChiselTestOptions deeper = o;
  deeper.depth = 0.07;
  EXPECT_NE(chisel_test(deeper).fingerprint, t.fingerprint);
  ChiselTestOptions reseeded = o;
  reseeded.seed = 2;
  EXPECT_NE(chisel_test(reseeded).fingerprint, t.fingerprint);
  ChiselTestOptions too_deep = o;
  too_deep.depth = 0.2;
  EXPECT_THROW(chisel_test(too_deep), InputError);
  // Shared set-up = the bed: soil-steel values and the replicate's seed
  // decide whether two jobs share one (only the latter and soil values do).
  ASSERT_TRUE(t.setup.key && t.setup.ready);
  const ParamMap base{{"yield_strength", 41402}, {"soil_steel_friction", 0.4}, {kReplicateKey, 0}};
  ParamMap steel = base, soft = base, rep = base;
  steel["soil_steel_friction"] = 0.6;
  soft["yield_strength"] = 30000;
  rep[kReplicateKey] = 1;
  EXPECT_EQ(t.setup.key(steel), t.setup.key(base));
  EXPECT_NE(t.setup.key(soft), t.setup.key(base));
  EXPECT_NE(t.setup.key(rep), t.setup.key(base));
  EXPECT_FALSE(t.setup.ready(t.setup.key(base)));  // nothing prepared yet
  EXPECT_THROW(t.setup.key({{"yield_strenght", 1}}), InputError);
}

TEST(StudiesParams, TrialValuesEnterTheBedKey) {
  tillage::BinSpec a;
  tillage::BinSpec b = a;
  b.values = tillage::soil_preset(a.preset, a.scale);
  EXPECT_EQ(tillage::bed_key(a), tillage::bed_key(b));  // the same values: the same bed
  apply_soil_parameter(*b.values, "yield_strength", 50000);
  EXPECT_NE(tillage::bed_key(a), tillage::bed_key(b));
  EXPECT_DOUBLE_EQ(tillage::planned_bed(b).preset.materials[0].yield_strength, 50000);
}
