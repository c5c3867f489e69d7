// Calibration pipeline on the analytic test (a known function of the seven
// seed-000 parameters with 3 N noise): the screening finds the influential
// factors, the pipeline hits the target, the results do not depend on the
// number of workers, and the report is written.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>

#include "biotill/studies/calibration.hpp"
#include "biotill/studies/report.hpp"

using namespace biotill;
using namespace biotill::studies;
namespace fs = std::filesystem;

namespace {
StudyParams sample(const VirtualTest& t) {
  return read_params_file(std::string(BIOTILL_SOURCE_DIR) + "/samples/studies/chisel_params.yaml", t);
}
}  // namespace

TEST(StudiesCalibration, ScreeningFindsTheInfluentialFactors) {
  const VirtualTest t = analytic_test();
  const StudyParams s = sample(t);
  JobRunner r = make_runner(t, {});
  CalibrationOptions five;
  five.max_factors = 5;  // seed 000
  const ScreeningStage st = run_screening(t, s, {"draft_N", 712}, r, five);
  EXPECT_EQ(st.design.runs(), 12);
  EXPECT_EQ(st.design.factors.size(), 11u);  // 7 + 4 dummies
  // Truth: X3 200, X5 -162, X6 134, X1 116, X7 46 (effects = 2 x coefficient); X2, X4 none.
  std::vector<std::string> sig;
  for (int j : st.significant) sig.push_back(s.parameters[j].symbol);
  EXPECT_EQ(sig, (std::vector<std::string>{"X3", "X5", "X6", "X1", "X7"}));
  // Default: the three largest of them (seed 000 Table 5: 82 % of the SS).
  const ScreeningStage three = run_screening(t, s, {"draft_N", 712}, r);
  ASSERT_EQ(three.significant.size(), 3u);
  EXPECT_EQ(three.significant, std::vector<int>(st.significant.begin(), st.significant.begin() + 3));
  const auto& e = st.screening.effects;
  EXPECT_NEAR(e[2].effect, 200, 10);
  EXPECT_NEAR(e[4].effect, -162, 10);
  EXPECT_NEAR(e[5].effect, 134, 10);
  EXPECT_NEAR(e[0].effect, 116, 10);
  EXPECT_NEAR(e[6].effect, 46, 10);
  EXPECT_LT(std::fabs(e[1].t), st.screening.t_limit);
  EXPECT_LT(std::fabs(e[3].t), st.screening.t_limit);
  EXPECT_EQ(e[2].rank, 1);
}

TEST(StudiesCalibration, PipelineHitsTheAnalyticTargetOnAnyWorkerCount) {
  const VirtualTest t = analytic_test();
  const StudyParams s = sample(t);
  const Target target{"draft_N", 712};
  JobRunner r1 = make_runner(t, {});
  RunnerOptions o2;
  o2.workers = 2;
  JobRunner r2 = make_runner(t, o2);
  const CalibrationResult a = calibrate(t, s, target, r1);
  const CalibrationResult b = calibrate(t, s, target, r2);
  // Centre 560 N: the ascent must climb, and stop once past 712 N.
  EXPECT_FALSE(a.ascent.descent);
  EXPECT_TRUE(a.ascent.crossed);
  EXPECT_GE(a.ascent.steps.size(), 2u);
  EXPECT_GT(a.ascent.steps.back().y, 712);
  EXPECT_LT(a.ascent.steps[a.ascent.steps.size() - 2].y, 712);
  EXPECT_EQ(a.ccd.design.runs(), 8 + 6 + 3);  // 3 factors, 3 centre runs
  EXPECT_NEAR(a.ccd.design.alpha, 1.3531, 1e-3);  // orthogonal, N = 17
  ASSERT_EQ(a.stages.size(), 4u);
  EXPECT_EQ(a.stages[0].stage, "screening");
  EXPECT_EQ(a.stages[0].computed, 12u);
  EXPECT_EQ(a.stages[2].stage, "ccd");
  EXPECT_EQ(a.stages[2].computed + a.stages[2].cached, 17u);
  // Steps 0, 1, 2 with 1 best: the centre and the two corners along the path are ascent runs.
  ASSERT_EQ(a.ascent.steps.size(), 3u);
  ASSERT_EQ(a.ascent.best, 1);
  int reused = 0;  // CCD runs with exactly an ascent step's settings (cached with a disk cache)
  for (std::size_t r = 0; r < a.ccd.settings.size(); ++r)
    for (const auto& st : a.ascent.steps) reused += a.ccd.replicate[r] == 0 && a.ccd.settings[r] == st.settings;
  EXPECT_EQ(reused, 3);
  EXPECT_EQ(a.stages[3].computed, 1u);
  EXPECT_GT(a.ccd.model.r2, 0.98);
  EXPECT_TRUE(a.solution.reached);
  EXPECT_LT(std::fabs(a.validation.rel_error_percent), 2.0);
  // The truth (noise-free) at the calibrated set is on target too.
  EXPECT_NEAR(analytic_draft_truth(a.solution.params), 712, 0.02 * 712);
  // Rolling frictions were not significant, X1 and X7 not among the three
  // largest: held at the screening centre.
  EXPECT_DOUBLE_EQ(a.solution.params.at("soil_soil_friction"), 0.55);
  EXPECT_DOUBLE_EQ(a.solution.params.at("soil_soil_rolling_friction"), 0.225);
  EXPECT_DOUBLE_EQ(a.solution.params.at("soil_steel_rolling_friction"), 0.25);
  // 1 and 2 workers: identical tables and result.
  ASSERT_EQ(a.ascent.steps.size(), b.ascent.steps.size());
  for (std::size_t i = 0; i < a.ascent.steps.size(); ++i) EXPECT_EQ(a.ascent.steps[i].y, b.ascent.steps[i].y);
  EXPECT_EQ(a.ccd.y, b.ccd.y);
  EXPECT_EQ(a.solution.params, b.solution.params);
  EXPECT_EQ(a.validation.value, b.validation.value);

  const fs::path dir = fs::temp_directory_path() / ("biotill_studies_report_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  write_calibration(dir, a, t);
  for (const char* f : {"report.md", "screening.csv", "effects.csv", "ascent.csv", "ccd.csv", "anova.csv",
                        "pareto.png", "ascent.png", "contour.png", "calibrated.yaml", "summary.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const YAML::Node y = YAML::LoadFile((dir / "calibrated.yaml").string());
  EXPECT_NEAR(y["parameters"]["soil_steel_friction"].as<double>(), a.solution.params.at("soil_steel_friction"), 1e-8);
  fs::remove_all(dir);
}

TEST(StudiesCalibration, SeedZeroDesignFiveFactorsFiveCentres) {
  // Seed 000's own choice: 5 factors, 5 centre runs, the 47-run orthogonal CCD.
  const VirtualTest t = analytic_test();
  const StudyParams s = sample(t);
  JobRunner r = make_runner(t, {});
  CalibrationOptions o;
  o.max_factors = 5;
  o.ccd_centre = 5;
  const CalibrationResult a = calibrate(t, s, {"draft_N", 712}, r, o);
  EXPECT_EQ(a.ccd.design.runs(), 32 + 10 + 5);
  EXPECT_NEAR(a.ccd.design.alpha, 1.8417, 1e-3);
  EXPECT_GT(a.ccd.model.r2, 0.98);
  EXPECT_LT(std::fabs(a.validation.rel_error_percent), 2.0);
  EXPECT_NEAR(analytic_draft_truth(a.solution.params), 712, 0.02 * 712);
}

TEST(StudiesCalibration, DescendsWhenTheTargetIsBelowTheCentre) {
  const VirtualTest t = analytic_test();
  const StudyParams s = sample(t);
  JobRunner r = make_runner(t, {});
  const CalibrationResult a = calibrate(t, s, {"draft_N", 420}, r);
  EXPECT_TRUE(a.ascent.descent);
  EXPECT_LT(std::fabs(a.validation.rel_error_percent), 2.0);
  EXPECT_NEAR(analytic_draft_truth(a.solution.params), 420, 0.02 * 420);
}
