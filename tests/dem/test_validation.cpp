// The DEM validation cases (dem/src/validation/, the same registry that
// `biotill validate dem` runs): one test per case, each check within its
// tolerance. The numbers are recorded in docs/VALIDATION.md.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <ostream>
#include <set>

#include "biotill/common/error.hpp"
#include "biotill/dem/validation.hpp"

using biotill::dem::dem_validation_case;
using biotill::dem::dem_validation_cases;
using biotill::dem::ValidationCase;
using biotill::dem::ValidationCheck;

namespace biotill::dem {
// gtest prints a parameter on failure; the name says which case it was.
void PrintTo(const ValidationCase& c, std::ostream* os) { *os << c.name; }
}  // namespace biotill::dem

namespace {
class DemValidation : public ::testing::TestWithParam<ValidationCase> {};
}  // namespace

TEST_P(DemValidation, EveryCheckWithinTolerance) {
  const ValidationCase& c = GetParam();
  const std::vector<ValidationCheck> checks = c.run();
  ASSERT_FALSE(checks.empty()) << c.name;
  for (const ValidationCheck& k : checks) {
    EXPECT_EQ(k.case_name, c.name);
    EXPECT_TRUE(k.passed()) << c.name << ": " << k.quantity << ": measured " << k.measured << " " << k.unit
                            << ", expected " << k.expected << ", error " << k.error() << " > tolerance "
                            << k.tolerance << (k.relative ? " (relative)" : " (absolute)");
    RecordProperty(k.quantity, std::to_string(k.measured));
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, DemValidation, ::testing::ValuesIn(dem_validation_cases()),
                         [](const ::testing::TestParamInfo<ValidationCase>& i) { return i.param.name; });

TEST(DemValidationRegistry, NamesAreUniqueIdentifiers) {
  std::set<std::string> seen;
  for (const ValidationCase& c : dem_validation_cases()) {
    EXPECT_TRUE(seen.insert(c.name).second) << "duplicate " << c.name;
    for (char ch : c.name) EXPECT_TRUE(std::islower(ch) || std::isdigit(ch) || ch == '_') << c.name;
    EXPECT_FALSE(c.description.empty()) << c.name;
  }
  EXPECT_GE(seen.size(), 13u);
}

TEST(DemValidationRegistry, UnknownCaseIsAnInputErrorListingTheValidNames) {
  for (const ValidationCase& c : dem_validation_cases()) EXPECT_EQ(&dem_validation_case(c.name), &c);
  try {
    dem_validation_case("no_such_case");
    FAIL() << "no exception";
  } catch (const biotill::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no_such_case"), std::string::npos) << m;
    for (const ValidationCase& c : dem_validation_cases()) EXPECT_NE(m.find(c.name), std::string::npos) << m;
  }
}

TEST(DemValidationCheck, RelativeAndAbsoluteErrors) {
  const ValidationCheck rel{"c", "q", "-", 1.01, 1.0, 0.02, true};
  EXPECT_NEAR(rel.error(), 0.01, 1e-12);
  EXPECT_TRUE(rel.passed());
  const ValidationCheck far{"c", "q", "-", 1.03, 1.0, 0.02, true};
  EXPECT_FALSE(far.passed());
  const ValidationCheck abs{"c", "q", "N", 3e-5, 0.0, 1e-4, false};
  EXPECT_DOUBLE_EQ(abs.error(), 3e-5);
  EXPECT_TRUE(abs.passed());
  const ValidationCheck nan{"c", "q", "N", std::nan(""), 0.0, 1e-4, false};
  EXPECT_FALSE(nan.passed());
}
