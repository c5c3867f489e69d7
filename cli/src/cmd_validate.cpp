// biotill validate dem: runs the DEM engine's validation cases (the same
// registry the test suite runs, dem/include/biotill/dem/validation.hpp) and
// prints measured vs expected for every check. Exit code 5 when a check is
// out of tolerance, so scripts and CI can gate on it.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "biotill/common/atomic_write.hpp"
#include "biotill/dem/validation.hpp"
#include "commands.hpp"

namespace biotill::cli {

namespace {

constexpr int kOutOfTolerance = 5;  // documented in --help and main.cpp

struct DemOpts {
  std::vector<std::string> cases;
  bool list = false;
  std::string json;
};

// Dimensionless quantities (unit "-") are printed without a unit.
std::string with_unit(const std::string& number, const std::string& unit) {
  return unit == "-" ? number : number + " " + unit;
}
std::string tolerance_text(const dem::ValidationCheck& k) {
  return k.relative ? fmt::format("{:.3g} rel", k.tolerance) : with_unit(fmt::format("{:.3g}", k.tolerance), k.unit);
}
std::string error_text(const dem::ValidationCheck& k) {
  return k.relative ? fmt::format("{:.2e}", k.error()) : with_unit(fmt::format("{:.2e}", k.error()), k.unit);
}
std::string value_text(double v, const std::string& unit) { return with_unit(fmt::format("{:.7g}", v), unit); }

void print_table(const std::vector<dem::ValidationCheck>& checks) {
  const char* head[] = {"case", "quantity", "measured", "expected", "rel. error", "tolerance", "result"};
  std::vector<std::array<std::string, 7>> rows;
  for (const auto& k : checks)
    rows.push_back({k.case_name, k.quantity, value_text(k.measured, k.unit), value_text(k.expected, k.unit),
                    error_text(k), tolerance_text(k), k.passed() ? "PASS" : "FAIL"});
  std::array<std::size_t, 7> w{};
  for (int c = 0; c < 7; ++c) {
    w[c] = std::string(head[c]).size();
    for (const auto& r : rows) w[c] = std::max(w[c], r[c].size());
  }
  auto line = [&](const std::array<std::string, 7>& r) {
    std::cout << fmt::format("{:<{}} | {:<{}} | {:>{}} | {:>{}} | {:>{}} | {:>{}} | {}\n", r[0], w[0], r[1], w[1], r[2],
                             w[2], r[3], w[3], r[4], w[4], r[5], w[5], r[6]);
  };
  line({head[0], head[1], head[2], head[3], head[4], head[5], head[6]});
  std::size_t total = 6 * 3;
  for (auto x : w) total += x;
  std::cout << std::string(total, '-') << "\n";
  for (const auto& r : rows) line(r);
}

nlohmann::json to_json(const std::vector<const dem::ValidationCase*>& cases,
                       const std::vector<std::vector<dem::ValidationCheck>>& results, double seconds) {
  nlohmann::json j;
  j["suite"] = "dem";
  j["units"] = "SI; each check names its unit";
  j["seconds"] = seconds;
  int failed = 0, total = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    nlohmann::json c{{"name", cases[i]->name}, {"description", cases[i]->description}};
    c["checks"] = nlohmann::json::array();
    for (const auto& k : results[i]) {
      c["checks"].push_back({{"quantity", k.quantity}, {"unit", k.unit}, {"measured", k.measured},
                             {"expected", k.expected}, {"error", k.error()}, {"tolerance", k.tolerance},
                             {"relative", k.relative}, {"passed", k.passed()}});
      ++total;
      failed += !k.passed();
    }
    j["cases"].push_back(c);
  }
  j["checks"] = total;
  j["failed"] = failed;
  return j;
}

int run_dem(const DemOpts& o) {
  // Resolve every name before running anything (InputError lists the valid ones).
  std::vector<const dem::ValidationCase*> cases;
  if (o.cases.empty())
    for (const auto& c : dem::dem_validation_cases()) cases.push_back(&c);
  else
    for (const auto& n : o.cases) cases.push_back(&dem::dem_validation_case(n));
  if (o.list) {
    for (const auto* c : cases) std::cout << fmt::format("{:<26} {}\n", c->name, c->description);
    return 0;
  }
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  std::vector<std::vector<dem::ValidationCheck>> results;
  std::vector<dem::ValidationCheck> all;
  for (const auto* c : cases) {
    const auto t = clock::now();
    results.push_back(c->run());
    all.insert(all.end(), results.back().begin(), results.back().end());
    info(fmt::format("{}: {} checks in {:.2f} s", c->name, results.back().size(),
                     std::chrono::duration<double>(clock::now() - t).count()));
  }
  const double seconds = std::chrono::duration<double>(clock::now() - t0).count();
  print_table(all);
  const auto failed = std::count_if(all.begin(), all.end(), [](const auto& k) { return !k.passed(); });
  std::cout << fmt::format("{} cases, {} checks, {} out of tolerance ({:.1f} s)\n", cases.size(), all.size(), failed,
                           seconds);
  if (!o.json.empty()) {
    write_file_atomic(o.json, to_json(cases, results, seconds).dump(2) + "\n");
    info("wrote " + o.json);
  }
  return failed > 0 ? kOutOfTolerance : 0;
}

Runner setup_validate(CLI::App& sub) {
  sub.require_subcommand(1);
  auto o = std::make_shared<DemOpts>();
  CLI::App* s = sub.add_subcommand("dem", "Run the DEM engine's validation cases against theory (tolerances of the "
                                          "DEM issue; numbers in docs/VALIDATION.md)");
  s->add_option("--case", o->cases, "Run only this case (repeatable; default: every case; see --list)");
  s->add_flag("--list", o->list, "List the cases with a one-line description and exit");
  s->add_option("--json", o->json, "Also write every check (measured, expected, error, tolerance; SI units) as JSON");
  s->footer("Exit codes: 0 every check within tolerance; 5 a check out of tolerance; 2 unknown case or bad option;\n"
            "3 a case could not be computed (numerical failure); 4 the JSON file could not be written.");
  return [o]() { return run_dem(*o); };
}

}  // namespace

BIOTILL_REGISTER_COMMAND("validate", "Validate the bundled solvers against theory: biotill validate dem", 95,
                         setup_validate);

}  // namespace biotill::cli
