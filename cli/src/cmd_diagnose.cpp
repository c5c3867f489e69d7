// biotill diagnose: where and why the simulation misses measured data
// (docs/diagnose.md). Simulates every measured condition with the base deck,
// analyses the residuals, tests the candidate causes by cross-validation,
// names the one the data support (or none) and writes the extended deck.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "biotill/common/error.hpp"
#include "biotill/studies/diagnosis.hpp"
#include "biotill/studies/diagnosis_report.hpp"
#include "biotill/studies/model_extensions.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "job_progress.hpp"
#include "soil_bin_args.hpp"

namespace biotill::cli {

namespace {

struct DiagnoseArgs {
  std::string measured, deck, out, cache, bed_cache, candidates, levels;
  int workers = 1, folds = 0;
  double alpha = 0.05, min_gain = 0.10;
  std::uint64_t seed = 1;
  bool no_cache = false, no_confirm = false, reuse_other_builds = false;
};

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream ss(s);
  for (std::string x; std::getline(ss, x, ',');)
    if (!x.empty()) v.push_back(x);
  return v;
}

studies::CandidateLevels parse_levels(const std::string& text) {
  studies::CandidateLevels lv;
  for (const auto& item : split_list(text)) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw InputError("--levels '" + item + "': expected KEY=VALUE, e.g. extra-adhesion=30000");
    const std::string k = item.substr(0, eq), v = item.substr(eq + 1);
    double x = 0;
    try {
      std::size_t used = 0;
      x = std::stod(v, &used);
      if (used != v.size()) throw std::invalid_argument(v);
    } catch (const std::exception&) {
      throw InputError("--levels " + k + ": '" + v + "' is not a number");
    }
    if (!(x > 0)) throw InputError("--levels " + k + " = " + v + " must be > 0");
    // The extension's own range check names the key and its bounds.
    studies::ModelExtensions probe;
    if (k == "stone-fraction" || k == "extra-adhesion" || k == "pan-stiffness" || k == "rate-beta")
      studies::set_extension(probe, k, v);
    if (k == "stone-fraction") lv.stone_fraction = x;
    else if (k == "extra-adhesion") lv.extra_adhesion = x;
    else if (k == "pan-stiffness") lv.pan_stiffness = x;
    else if (k == "rate-beta") lv.rate_beta = x;
    else
      throw InputError("--levels: '" + k + "' is not a simulated level (stone-fraction, extra-adhesion, pan-stiffness, rate-beta)");
  }
  return lv;
}

int run(const DiagnoseArgs& a) {
  if (a.measured.empty()) throw InputError("--measured: missing (a CSV of measured conditions, docs/diagnose.md)");
  if (a.deck.empty()) throw InputError("--deck: missing (the base deck, e.g. samples/measured/quick_it245.yaml)");
  if (a.out.empty()) throw InputError("--out: missing (the output folder)");
  studies::DiagnosisDeck deck = studies::read_diagnosis_deck(a.deck);
  deck.engine.case_dir = std::filesystem::path(a.out) / "liggghts";  // engine: liggghts; one folder per run
  const studies::MeasuredData data = studies::read_measured(a.measured, deck);
  for (const auto& w : data.warnings) warn(w);
  studies::DiagnosisOptions o;
  o.workers = a.workers;
  o.folds = a.folds;
  o.alpha = a.alpha;
  o.min_gain = a.min_gain;
  o.seed = a.seed;
  o.only = split_list(a.candidates);
  o.levels = parse_levels(a.levels);
  o.confirm = !a.no_confirm;
  o.cache_dir = a.no_cache ? std::filesystem::path{}
                           : !a.cache.empty() ? std::filesystem::path(a.cache) : std::filesystem::path(a.out) / "jobs";
  o.bed_cache = bed_cache_dir(a.bed_cache, a.no_cache);
  o.bed_progress = bed_progress_printer();
  o.reuse_other_builds = a.reuse_other_builds;
  o.progress = print_job_progress;
  o.log = [](const std::string& m) { info(m); };
  info(fmt::format("diagnosing {} ({} conditions) against {} ({} {}), {} worker(s)", a.measured, data.rows.size(),
                   a.deck, deck.soil, deck.scale, a.workers));
  const studies::DiagnosisResult r = studies::diagnose(deck, data, o);
  for (const auto& w : r.warnings)
    if (std::find(data.warnings.begin(), data.warnings.end(), w) == data.warnings.end()) warn(w);
  studies::write_diagnosis(a.out, r);
  std::cout << studies::diagnosis_headline(r) << "\nreport: " << (std::filesystem::path(a.out) / "report.md").string();
  if (!r.extended_deck.empty()) std::cout << ", extended deck: " << (std::filesystem::path(a.out) / "extended.yaml").string();
  std::cout << fmt::format(" ({} runs computed, {} cached, {:.0f} s)\n", r.jobs.computed, r.jobs.cached, r.wall_seconds);
  return 0;
}

Runner setup(CLI::App& sub) {
  auto a = std::make_shared<DiagnoseArgs>();
  sub.add_option("--measured", a->measured, "Measured data CSV: one row per condition (docs/diagnose.md)");
  sub.add_option("--deck", a->deck, "Base deck YAML (blade, soil, scale, bin, ...; docs/diagnose.md)");
  sub.add_option("--out", a->out, "Output folder: report.md, errors.csv, candidates.csv, PNGs, extended.yaml, summary.json; liggghts/job-KEY/ "
                 "cases with the deck's engine: liggghts");
  sub.add_option("--workers", a->workers, "Parallel simulations (each single-threaded); results do not depend on it")
      ->capture_default_str()
      ->check(positive());
  sub.add_option("--candidates", a->candidates,
                 "Comma-separated candidate causes to test (default all: idle-torque, roller, stones, adhesion, "
                 "plough-pan, strain-rate)");
  sub.add_option("--levels", a->levels,
                 "Simulated levels, KEY=VALUE,...: stone-fraction (0.3), extra-adhesion (20000 J/m^3), pan-stiffness "
                 "(4 x seed 001 bonds), rate-beta (2)");
  sub.add_option("--folds", a->folds, "Cross-validation folds (0: leave-one-out up to 12 rows, 10 above)")
      ->capture_default_str()
      ->check(non_negative());
  sub.add_option("--alpha", a->alpha, "Significance level (Holm-adjusted over the candidates)")->capture_default_str();
  sub.add_option("--min-gain", a->min_gain, "Least fall of the held-out error for a cause to be named (0.1 = 10 %)")
      ->capture_default_str();
  sub.add_option("--seed", a->seed, "Seed of the fold assignment and the sign-flip test")->capture_default_str();
  sub.add_option("--cache", a->cache, "Folder of cached simulation results (default OUT/jobs)");
  sub.add_option("--bed-cache", a->bed_cache, "Folder of prepared beds (default $XDG_CACHE_HOME/biotill/beds)");
  sub.add_flag("--no-cache", a->no_cache, "Neither read nor write results or beds");
  sub.add_flag("--reuse-other-builds", a->reuse_other_builds, "Reuse beds and results cached by another build of biotill (default: compute them again, the code may differ)");
  sub.add_flag("--no-confirm", a->no_confirm, "Skip the fresh runs of the extended deck");
  return [a]() { return run(*a); };
}

}  // namespace

BIOTILL_REGISTER_COMMAND("diagnose",
                         "Diagnose a simulation against measured data: errors, residual structure, candidate causes "
                         "tested by cross-validation, the extended deck",
                         58, setup);

}  // namespace biotill::cli
