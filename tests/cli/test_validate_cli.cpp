// biotill validate dem: every case runs and passes (exit 0), --list names
// every case of the registry, --json writes each check, and an unknown
// --case is an input error (exit 2) that names the valid cases.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "biotill/dem/validation.hpp"
#include "run_cli.hpp"

namespace fs = std::filesystem;
using biotill::test::run_cli;
using biotill::test::slurp;

TEST(ValidateCli, DemListsEveryCase) {
  auto r = run_cli("validate dem --list");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const auto& c : biotill::dem::dem_validation_cases()) EXPECT_NE(r.out.find(c.name), std::string::npos) << c.name;
}

TEST(ValidateCli, DemRunsEveryCaseAndExitsZero) {
  const fs::path json = fs::temp_directory_path() / "biotill_validate_cli.json";
  fs::remove(json);
  auto r = run_cli("validate dem --json " + json.string());
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;
  std::size_t checks = 0;
  const auto j = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(j["cases"].size(), biotill::dem::dem_validation_cases().size());
  for (const auto& c : biotill::dem::dem_validation_cases()) {
    EXPECT_NE(r.out.find(c.name), std::string::npos) << c.name;  // a table row per case
  }
  for (const auto& c : j["cases"])
    for (const auto& k : c["checks"]) {
      EXPECT_TRUE(k["passed"].get<bool>()) << c["name"] << ": " << k["quantity"];
      ++checks;
    }
  EXPECT_EQ(j["checks"].get<std::size_t>(), checks);
  EXPECT_EQ(j["failed"].get<int>(), 0);
  fs::remove(json);
}

TEST(ValidateCli, OneCaseByName) {
  auto r = run_cli("validate dem --case jkr_pulloff --case linear_cohesion");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("jkr_pulloff"), std::string::npos);
  EXPECT_NE(r.out.find("linear_cohesion"), std::string::npos);
  EXPECT_EQ(r.out.find("energy_drift"), std::string::npos);
  EXPECT_NE(r.out.find("2 cases"), std::string::npos) << r.out;
}

TEST(ValidateCli, UnknownCaseIsAnInputErrorNamingTheValidCases) {
  auto r = run_cli("validate dem --case no_such_case");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no_such_case"), std::string::npos) << r.err;
  for (const auto& c : biotill::dem::dem_validation_cases()) EXPECT_NE(r.err.find(c.name), std::string::npos) << c.name;
  EXPECT_TRUE(r.out.empty()) << r.out;  // nothing ran
}
