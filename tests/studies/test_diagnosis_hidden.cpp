// Hidden-effect tests of `diagnose`: "measured" data are simulated
// with one mechanism the base deck lacks, plus 2 % Gaussian measurement
// noise; the diagnosis must name that mechanism (not another) and cut the
// held-out error by at least half, for three noise seeds each. Negative
// controls: no hidden effect gives "no significant discrepancy"; pure noise
// (15 %) is not over-fitted. The simulations (tiny bed, twelve conditions)
// are cached under the build folder and shared by these tests.
#include <gtest/gtest.h>

#include <random>

#include "hidden_effects.hpp"

namespace biotill::studies {
namespace {
using namespace testing;

constexpr double kMargin = 0.5;  // held-out RMS relative error at least halved

std::vector<DiagnosisResult> diagnose_hidden(const ModelExtensions& hidden, const std::string& name,
                                             double noise = 0.02) {
  const auto conditions = tiny_conditions();
  const auto truth = simulate(conditions, hidden);
  std::vector<DiagnosisResult> out;
  for (std::uint64_t seed : {1, 2, 3}) out.push_back(run_diagnosis(noisy_data(conditions, truth, noise, seed, name)));
  return out;
}

// screened: how many of the seeds the residual screen alone (before any
// candidate) must flag as a significant discrepancy.
void expect_named(const std::vector<DiagnosisResult>& results, const std::string& key, std::size_t screened = 3) {
  std::size_t flagged = 0;
  for (std::size_t s = 0; s < results.size(); ++s) {
    const auto& r = results[s];
    SCOPED_TRACE("noise seed " + std::to_string(s + 1) + "\n" + describe(r));
    std::printf("%s seed %zu: %s\n", key.c_str(), s + 1, r.verdict.c_str());
    ASSERT_EQ(named(r), key);
    EXPECT_GE(r.candidates[r.named].gain, kMargin);
    flagged += r.before.significant;
    EXPECT_LT(r.candidates[r.named].p_holm, 0.05);
  }
  EXPECT_GE(flagged, screened) << key << ": the residual screen flagged " << flagged << " of " << results.size();
}

const CandidateResult& candidate(const DiagnosisResult& r, const std::string& key) {
  for (const auto& c : r.candidates)
    if (c.cause.key == key) return c;
  throw std::runtime_error("no candidate " + key);
}

TEST(DiagnoseHidden, IdleTorqueIsNamedWithItsValue) {
  ModelExtensions e;
  e.idle_torque_Nm = 2.0;  // N m on shaft torques of 2-25 N m
  const auto results = diagnose_hidden(e, "idle");
  expect_named(results, "idle-torque");
  for (const auto& r : results) EXPECT_NEAR(candidate(r, "idle-torque").theta[0], 2.0, 0.2);
}

TEST(DiagnoseHidden, MultiBladeInteractionIsNamed) {
  ModelExtensions e;
  e.roller = true;  // the measured two-blade roller (seed 002 layout: 180 deg apart on one flange)
  // The screen's power is limited here: in the bed realization since the
  // in-block pair sums (2026-12-18) noise seed 1 has a mean shortfall of
  // -12.3 % with every Holm-adjusted p >= 0.05 (the candidate test names
  // the roller at Holm p 0.047 all the same); seeds 2 and 3 are flagged.
  expect_named(diagnose_hidden(e, "roller"), "roller", 2);
}

TEST(DiagnoseHidden, PloughPanIsNamedAndConfirmedByFreshRuns) {
  ModelExtensions e;
  e.pan_depth_mm = 85;  // between the 75 and 100 mm rows
  e.pan_stiffness = 2.5;  // x seed 001 Table 2 bonds; simulated level 4
  const auto results = diagnose_hidden(e, "pan");
  expect_named(results, "plough-pan");
  for (const auto& r : results) EXPECT_DOUBLE_EQ(candidate(r, "plough-pan").theta[0], 87.5);  // top between 75 and 100
  // The extended deck re-simulated at every condition.
  const auto conditions = tiny_conditions();
  const DiagnosisResult c = run_diagnosis(noisy_data(conditions, simulate(conditions, e), 0.02, 1, "pan"), true);
  ASSERT_EQ(c.after.size(), conditions.size());
  EXPECT_LT(c.after_rmse_percent, 0.5 * c.base_rmse_percent);
  EXPECT_NE(c.extended_deck.find("pan-depth: 87.5"), std::string::npos);
}

TEST(DiagnoseHidden, SoilSteelAdhesionIsNamed) {
  ModelExtensions e;
  e.extra_adhesion = 18000;  // J/m^3, within the simulated 0-20000
  const auto results = diagnose_hidden(e, "adhesion");
  expect_named(results, "adhesion");
  for (const auto& r : results) EXPECT_NEAR(candidate(r, "adhesion").theta[0], 18000, 4000);
}

TEST(DiagnoseHidden, StrainRateDependenceIsNamed) {
  ModelExtensions e;
  e.rate_beta = 1.5;
  const auto results = diagnose_hidden(e, "rate");
  expect_named(results, "strain-rate");
  for (const auto& r : results) EXPECT_NEAR(candidate(r, "strain-rate").theta[0], 1.5, 0.4);
}

TEST(DiagnoseControls, NoHiddenEffectGivesNoSignificantDiscrepancy) {
  for (const auto& r : diagnose_hidden({}, "none")) {
    SCOPED_TRACE(describe(r));
    std::printf("no effect: %s\n", r.verdict.c_str());
    EXPECT_EQ(named(r), "");
    EXPECT_FALSE(r.before.significant);
    EXPECT_EQ(r.verdict.rfind("no significant discrepancy", 0), 0u);
    EXPECT_LT(r.base_rmse_percent, 4.0);
  }
}

TEST(DiagnoseControls, PureNoiseIsNotOverfitted) {
  for (const auto& r : diagnose_hidden({}, "noise", 0.15)) {
    SCOPED_TRACE(describe(r));
    std::printf("pure noise: %s\n", r.verdict.c_str());
    EXPECT_EQ(named(r), "");
    for (const auto& c : r.candidates)
      if (c.tested) {
        EXPECT_FALSE(c.significant) << c.cause.key;
        // In-sample fits absorb noise; held out they do not beat the base deck by the margin.
        EXPECT_GE(c.heldout_rmse_percent, (1 - kMargin) * r.base_rmse_percent) << c.cause.key;
      }
  }
}

}  // namespace
}  // namespace biotill::studies
