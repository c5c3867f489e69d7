// Unit tests of the diagnosis parts that need no simulation: measured-data
// reader, residual statistics, the sign-flip test, the extensions.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <unistd.h>

#include "biotill/common/error.hpp"
#include "biotill/studies/candidate_causes.hpp"
#include "biotill/studies/diagnosis.hpp"
#include "biotill/studies/measured_data.hpp"
#include "biotill/studies/model_extensions.hpp"
#include "biotill/studies/residual_analysis.hpp"
#include "biotill/tillage/presets.hpp"

namespace biotill::studies {
namespace {

namespace fs = std::filesystem;

// One folder per test process: ctest runs these tests side by side.
fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("biotill-diagnosis-units-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

MeasuredData measured(const std::string& text, const DiagnosisDeck& deck = {}) {
  return read_measured(temp_file("m.csv", text), deck);
}

TEST(DiagnoseMeasured, SeedFileReadsWithItsConditions) {
  const MeasuredData d = read_measured(fs::path(BIOTILL_SOURCE_DIR) / "samples/measured/seed000_soil_bin.csv", {});
  ASSERT_EQ(d.rows.size(), 2u);
  EXPECT_EQ(d.rows[0].condition.blade, "it245");
  EXPECT_EQ(d.rows[1].condition.blade, "bionic");
  EXPECT_EQ(d.rows[0].condition.blades, 10);
  EXPECT_DOUBLE_EQ(d.rows[0].condition.rpm, 240);
  EXPECT_DOUBLE_EQ(d.rows[0].condition.depth_mm, 100);
  EXPECT_DOUBLE_EQ(d.rows[0].value.at("torque_Nm"), 272.2);
  EXPECT_DOUBLE_EQ(d.rows[1].value.at("torque_Nm"), 223.7);
  EXPECT_TRUE(d.rows[0].sd.empty());
  EXPECT_FALSE(d.comments.empty());
}

TEST(DiagnoseMeasured, EmptyFactorCellTakesTheDeckValueWithAWarning) {
  DiagnosisDeck deck;
  deck.depth_mm = 130;
  const MeasuredData d = measured("rpm,depth_mm,torque_Nm,torque_Nm_sd\n200,,10,0.5\n300,80,12,\n", deck);
  EXPECT_DOUBLE_EQ(d.rows[0].condition.depth_mm, 130);
  EXPECT_DOUBLE_EQ(d.rows[0].sd.at("torque_Nm"), 0.5);
  EXPECT_EQ(d.rows[1].sd.count("torque_Nm"), 0u);
  EXPECT_EQ(d.rows[0].condition.blade, "it245");
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("depth_mm"), std::string::npos);
  EXPECT_NE(d.warnings[0].find("line 2"), std::string::npos);
}

TEST(DiagnoseMeasured, BadFilesNameTheProblem) {
  EXPECT_NE(error_of([] { measured("rpm,torque\n200,10\n300,12\n"); }).find("column 'torque' has no unit"),
            std::string::npos);
  EXPECT_NE(error_of([] { measured("rpn,torque_Nm\n200,10\n300,12\n"); }).find("did you mean 'rpm'"),
            std::string::npos);
  EXPECT_NE(error_of([] { measured("width_mm,torque_Nm\n100,10\n120,12\n"); }).find("no column matches a deck parameter"),
            std::string::npos);
  EXPECT_NE(error_of([] { measured("rpm,torque_Nm\n200,10\n"); }).find("1 usable row(s)"), std::string::npos);
  EXPECT_NE(error_of([] { measured("rpm,torque_Nm\n200,10\n200,14\n"); }).find("lines 2 and 3 are the same condition"),
            std::string::npos);
  EXPECT_NE(error_of([] { measured("rpm,torque_Nm\n200,10\n250,1o\n"); }).find(":3: column 'torque_Nm': '1o'"),
            std::string::npos);
  EXPECT_NE(error_of([] { measured("rpm,soil,torque_Nm\n200,xinjiang-sand,10\n250,xinjiang-sand,12\n"); })
                .find("not the deck's soil 'yrd-loam'"),
            std::string::npos);
  EXPECT_NE(error_of([] { measured("rpm,force_N\n200,10\n250,12\n"); }).find("neither a deck factor"), std::string::npos);
  EXPECT_NE(error_of([] { measured("rpm,blades,torque_Nm\n200,2.5,10\n250,2,12\n"); }).find("whole number of blades"),
            std::string::npos);
  EXPECT_NE(error_of([] { measured("rpm,draft_N_sd\n200,1\n250,2\n"); }).find("which is not a column"), std::string::npos);
  // Identical repeats are merged, leaving one condition: refused.
  EXPECT_NE(error_of([] { measured("rpm,torque_Nm\n200,10\n200,10\n"); }).find("only one distinct condition"),
            std::string::npos);
}

TEST(DiagnoseResiduals, KnownAnswerErrorsAndBlandAltman) {
  const MeasuredData d = measured("depth_mm,torque_Nm,torque_Nm_sd\n50,10,1\n75,20,1\n100,30,1\n125,40,1\n");
  std::vector<ResponseMap> sim;
  for (double s : {9.0, 18.0, 27.0, 36.0}) sim.push_back({{"torque_Nm", s}});
  const ResidualAnalysis a = analyse_residuals(d, sim);
  ASSERT_EQ(a.stats.size(), 1u);
  const ErrorStats& s = a.stats[0];
  EXPECT_NEAR(s.mean_rel_error_percent, -10, 1e-12);
  EXPECT_NEAR(s.mean_abs_rel_error_percent, 10, 1e-12);
  EXPECT_NEAR(s.rel_rmse_percent, 10, 1e-12);
  EXPECT_NEAR(s.bias, -2.5, 1e-12);
  EXPECT_NEAR(s.rmse, std::sqrt(7.5), 1e-12);
  const double sd = std::sqrt((2.25 + 0.25 + 0.25 + 2.25) / 3);
  EXPECT_NEAR(s.ba_lower, -2.5 - 1.96 * sd, 1e-12);
  EXPECT_NEAR(s.ba_upper, -2.5 + 1.96 * sd, 1e-12);
  EXPECT_NEAR(*s.chi2, 1 + 4 + 9 + 16, 1e-12);
  EXPECT_NEAR(*s.chi2_p, chi2_sf(30, 4), 1e-15);
  // A constant relative shortfall: a significant bias, no trend against depth.
  bool saw_trend = false;
  for (const auto& t : a.tests) {
    if (t.kind == "bias") EXPECT_NEAR(t.effect, 0.1, 1e-12);
    if (t.kind == "trend" && t.factor == "depth_mm") {
      saw_trend = true;
      EXPECT_NEAR(t.effect, 0, 1e-12);
    }
  }
  EXPECT_TRUE(saw_trend);
  EXPECT_TRUE(a.significant);
}

TEST(DiagnoseResiduals, TrendAgainstAFactorIsFoundAndHolmAdjusted) {
  // r = 0.002 (depth - 80) + small wiggle: a clear trend, zero mean.
  std::string csv = "depth_mm,rpm,torque_Nm\n";
  std::vector<ResponseMap> sim;
  const double wiggle[] = {0.003, -0.002, 0.001, -0.003, 0.002, -0.001, 0.0025, -0.0015};
  for (int i = 0; i < 8; ++i) {
    const double depth = 45 + 10 * i, r = 0.002 * (depth - 80) + wiggle[i];
    csv += std::to_string(depth) + "," + std::to_string(200 + 10 * (i % 2)) + ",10\n";
    sim.push_back({{"torque_Nm", 10 * (1 - r)}});
  }
  const ResidualAnalysis a = analyse_residuals(measured(csv), sim);
  const auto trend = std::find_if(a.tests.begin(), a.tests.end(),
                                  [](const StructureTest& t) { return t.kind == "trend" && t.factor == "depth_mm"; });
  ASSERT_NE(trend, a.tests.end());
  EXPECT_NEAR(trend->effect, 0.002, 2e-4);  // per mm
  EXPECT_LT(trend->p_holm, 1e-4);
  EXPECT_GE(trend->p_holm, trend->p);
  for (const auto& t : a.tests)
    if (t.kind == "bias") EXPECT_GT(t.p, 0.3);
  EXPECT_TRUE(a.significant);
}

TEST(DiagnoseStatistics, ChiSquareAndSignFlip) {
  EXPECT_NEAR(chi2_sf(3.841458820694124, 1), 0.05, 1e-9);
  EXPECT_NEAR(chi2_sf(18.307038053275146, 10), 0.05, 1e-9);
  EXPECT_NEAR(chi2_sf(2, 2), std::exp(-1.0), 1e-12);
  EXPECT_NEAR(chi2_sf(0, 3), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(sign_flip_p({1, 2, 3, 4, 5}), 1.0 / 32);
  EXPECT_DOUBLE_EQ(sign_flip_p({1, -1}), 0.75);
  EXPECT_DOUBLE_EQ(sign_flip_p({0, 0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(sign_flip_p({-1, -2, -3}), 1.0);
  // Zeros carry no evidence: four positive rows and four unchanged give 1/16.
  EXPECT_DOUBLE_EQ(sign_flip_p({1, 1, 1, 1, 0, 0, 0, 0}), 1.0 / 16);
  // Above 16 values: seeded Monte Carlo, p >= 1 / (N + 1).
  std::vector<double> all(20, 1.0);
  EXPECT_NEAR(sign_flip_p(all, 3), 1.0 / 65537, 1e-12);
}

TEST(DiagnoseExtensions, StonesAreAVolumeShareOfLargerParticles) {
  tillage::SoilPreset p = tillage::soil_preset("yrd-loam", tillage::Scale::quick);
  const int tool = p.tool_material;
  ModelExtensions e;
  e.stone_fraction = 0.2;
  apply_bed_extensions(p, e, 0.2);
  EXPECT_EQ(p.tool_material, tool + 1);
  EXPECT_EQ(p.materials[tool].name, "stone");
  EXPECT_DOUBLE_EQ(p.materials[tool].density, 2650);
  ASSERT_EQ(p.inclusions.size(), 1u);
  EXPECT_NEAR(p.inclusions[0].count_fraction, 0.2 / (0.2 + 8 * 0.8), 1e-15);
  EXPECT_DOUBLE_EQ(p.inclusions[0].nominal_radius, 2 * p.nominal_radius);
  EXPECT_NO_THROW(tillage::contact_table(p));
}

TEST(DiagnoseExtensions, PloughPanBondsTheParticlesBelowItsTop) {
  tillage::SoilBed bed;
  bed.preset = tillage::soil_preset("yrd-loam", tillage::Scale::quick);
  bed.size = {0.5, 0.2, 0.15};
  for (int i = 0; i < 10; ++i) bed.particles.push_back({{0.1, 0.1, 0.005 + 0.015 * i}, 0.008, 0});
  ModelExtensions e;
  e.pan_depth_mm = 80;
  e.pan_stiffness = 2;
  apply_run_extensions(bed, e, 5.0);
  ASSERT_TRUE(bed.preset.bond.has_value());
  EXPECT_DOUBLE_EQ(bed.preset.bond->normal_stiffness, 4.8e6);
  EXPECT_DOUBLE_EQ(bed.preset.bond->shear_stiffness, 3.4e6);
  EXPECT_DOUBLE_EQ(bed.preset.bond->critical_normal_stress, 4.7e5);
  EXPECT_DOUBLE_EQ(bed.preset.bond->critical_shear_stress, 3.72e5);
  EXPECT_EQ(bed.preset.tool_material, 2);
  ASSERT_EQ(bed.preset.layers.size(), 2u);
  EXPECT_TRUE(bed.preset.layers[1].bonded);
  EXPECT_DOUBLE_EQ(bed.preset.layers[1].top, 0.08);
  for (const auto& q : bed.particles) EXPECT_EQ(q.material, 0.15 - q.x.z > 0.08 ? 1 : 0) << q.x.z;
  EXPECT_NO_THROW(tillage::contact_table(bed.preset));
}

TEST(DiagnoseExtensions, RateLawAdhesionIdleAndBadValues) {
  ModelExtensions e;
  e.rate_beta = 0.5;
  EXPECT_NEAR(rate_factor(e, std::exp(2.0)), 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(rate_factor(e, 1.0), 1.0);
  tillage::SoilBed bed;
  bed.preset = tillage::soil_preset("yrd-loam", tillage::Scale::quick);
  bed.size = {0.5, 0.2, 0.15};
  e.extra_adhesion = 1000;
  apply_run_extensions(bed, e, std::exp(2.0));
  // soil-soil cohesion 2415 x 2; soil-steel (2142 + 1000) x 2
  for (const auto& l : bed.preset.laws) {
    const bool steel = l.a == bed.preset.tool_material || l.b == bed.preset.tool_material;
    if (l.a == 0 && (l.b == 0 || steel)) EXPECT_NEAR(l.spec.cohesion_energy_density, steel ? 6284 : 4830, 1e-9);
  }
  const ResponseMap r = with_idle_torque({{"torque_Nm", 10}, {"per_blade_torque_Nm", 5}, {"power_kW", 1}, {"draft_N", 3}},
                                         2, 300, 2);
  EXPECT_DOUBLE_EQ(r.at("torque_Nm"), 12);
  EXPECT_DOUBLE_EQ(r.at("per_blade_torque_Nm"), 6);
  EXPECT_NEAR(r.at("power_kW"), 1 + 2 * 300 * 2 * M_PI / 60 / 1000, 1e-15);
  EXPECT_DOUBLE_EQ(r.at("draft_N"), 3);
  ModelExtensions x;
  EXPECT_NE(error_of([&] { set_extension(x, "stone-fraction", "0.7"); }).find("outside [0, 0.5]"), std::string::npos);
  EXPECT_NE(error_of([&] { set_extension(x, "pan-stifness", "3"); }).find("did you mean 'pan-stiffness'"), std::string::npos);
  EXPECT_NE(error_of([&] { set_extension(x, "roller", "maybe"); }).find("not true or false"), std::string::npos);
  tillage::SoilPreset p = tillage::soil_preset("yrd-loam", tillage::Scale::quick);
  ModelExtensions deep;
  deep.pan_depth_mm = 200;
  deep.pan_stiffness = 100;
  EXPECT_NE(error_of([&] { apply_bed_extensions(p, deep, 0.15); }).find("at or below the bed's floor"),
            std::string::npos);
}

TEST(DiagnoseDeck, KeysDefaultsAndErrors) {
  const DiagnosisDeck d = read_diagnosis_deck(temp_file("d.yaml", "blade: it245\nbin: 500x200x150\nidle-torque: 1.5\n"));
  ASSERT_TRUE(d.bin.has_value());
  EXPECT_DOUBLE_EQ(d.bin->width, 0.2);
  EXPECT_DOUBLE_EQ(d.ext.idle_torque_Nm, 1.5);
  EXPECT_EQ(d.soil, "yrd-loam");
  EXPECT_NE(error_of([] { read_diagnosis_deck(temp_file("d2.yaml", "blade: it245\nsoyl: yrd-loam\n")); })
                .find("d2.yaml:2: key 'soyl' is not a diagnosis deck key (did you mean 'soil'?)"),
            std::string::npos);
  EXPECT_NE(error_of([] { read_diagnosis_deck(temp_file("d3.yaml", "bin: 500x200\n")); }).find("LENGTHxWIDTHxDEPTH"),
            std::string::npos);
  EXPECT_NE(error_of([] { read_diagnosis_deck(temp_file("d4.yaml", "rate-beta: -1\n")); }).find("rate-beta"),
            std::string::npos);
  // The extended deck reads back with the same extensions.
  ModelExtensions e;
  e.pan_depth_mm = 87.5;
  e.pan_stiffness = 250;
  e.roller = true;
  const DiagnosisDeck back = read_diagnosis_deck(temp_file("d5.yaml", deck_yaml(d, e, "test")));
  EXPECT_DOUBLE_EQ(back.ext.pan_depth_mm, 87.5);
  EXPECT_DOUBLE_EQ(back.ext.pan_stiffness, 250);
  EXPECT_TRUE(back.ext.roller);
  EXPECT_DOUBLE_EQ(back.bin->length, 0.5);
}

}  // namespace
}  // namespace biotill::studies
