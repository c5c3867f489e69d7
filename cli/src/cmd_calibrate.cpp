// biotill calibrate: calibrates a virtual test's parameters to a target value
// of one of its responses (seed 000 §5: Plackett–Burman screening -> steepest
// ascent -> central composite design -> response surface -> target ->
// validation), with every run a cached parallel job (docs/studies.md).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "biotill/common/error.hpp"
#include "biotill/studies/calibration.hpp"
#include "biotill/studies/report.hpp"
#include "biotill/studies/virtual_test.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "engine_args.hpp"
#include "job_progress.hpp"
#include "soil_bin_args.hpp"

namespace biotill::cli {

namespace {

struct CalibrateArgs {
  std::string test = "chisel", target, params, soil = "yrd-loam", scale = "quick", bin, cache, bed_cache, out;
  double depth_mm = 220, speed = 0.94, noise = 3.0;
  // Study defaults from the library (one place): docs/studies.md "Pipeline".
  int workers = 1, max_factors = studies::CalibrationOptions{}.max_factors,
      centre = studies::CalibrationOptions{}.ccd_centre, ascent_steps = studies::CalibrationOptions{}.ascent_max_steps;
  double ascent_step = studies::CalibrationOptions{}.ascent_step, alpha = studies::CalibrationOptions{}.alpha;
  std::uint64_t seed = 1;
  double entry_mm = 0, steady_mm = 0;
  bool no_cache = false, screening_only = false, reuse_other_builds = false;
  std::string blade = "it245";
  double rpm = 240;
  bool depth_given = false, speed_given = false;
  EngineArgs engine;
  std::map<std::string, std::string> settle;
};

int run(const CalibrateArgs& a) {
  check_bundled_np(a.engine, "calibrate", "use --workers for the bundled engine");
  if (a.engine.liggghts() && a.test != "rotary")
    throw InputError("calibrate: --engine liggghts runs the rotary test only (--test rotary), not --test " + a.test);
  int workers = a.workers;
  studies::VirtualTest test;
  if (a.test == "chisel") {
    studies::ChiselTestOptions o;
    o.soil = a.soil;
    o.scale = a.scale;
    if (!a.bin.empty()) o.bin = parse_bin_mm(a.bin);
    o.depth = a.depth_mm * 1e-3;
    o.speed = a.speed;
    o.entry = a.entry_mm * 1e-3;
    o.steady = a.steady_mm * 1e-3;
    o.seed = a.seed;
    o.bed_cache = bed_cache_dir(a.bed_cache, a.no_cache);
    o.settle = settle_from_options(a.settle);
    o.bed_progress = bed_progress_printer();
    o.reuse_other_builds = a.reuse_other_builds;
    test = studies::chisel_test(o);
  } else if (a.test == "rotary") {
    studies::RotaryTestOptions o;
    o.soil = a.soil;
    o.scale = a.scale;
    if (!a.bin.empty()) o.bin = parse_bin_mm(a.bin);
    o.blade = a.blade;
    o.rpm = a.rpm;
    // --depth/--speed default to the chisel's; a rotary run takes seed 000's baseline unless given.
    o.depth = (a.depth_given ? a.depth_mm : 100.0) * 1e-3;
    o.speed = a.speed_given ? a.speed : 0.5;
    o.seed = a.seed;
    o.bed_cache = bed_cache_dir(a.bed_cache, a.no_cache);
    o.settle = settle_from_options(a.settle);
    o.bed_progress = bed_progress_printer();
    o.reuse_other_builds = a.reuse_other_builds;
    o.engine.name = a.engine.engine;
    o.engine.np = a.engine.np;
    if (!a.out.empty()) o.engine.case_dir = std::filesystem::path(a.out) / "liggghts";
    test = studies::rotary_test(o);
    studies::check_engine_installed(o.engine);
    std::string note;
    workers = studies::engine_workers(o.engine, a.workers, std::thread::hardware_concurrency(), &note);
    if (!note.empty()) warn("calibrate: " + note);
  } else if (a.test == "repose" || a.test == "shear" || a.test == "slide") {
    test = studies::calibration_sample_test(a.test, a.soil, a.scale, a.seed);
  } else if (a.test == "analytic") {
    test = studies::analytic_test(a.noise, a.seed);
  } else {
    test = studies::make_virtual_test(a.test);  // throws the unknown-test message
  }
  const studies::Target target = studies::parse_target(a.target, test);
  if (a.params.empty()) throw InputError("--params: missing (a YAML file of parameters, e.g. samples/studies/chisel_params.yaml)");
  const studies::StudyParams study = studies::read_params_file(a.params, test);
  if (a.out.empty()) throw InputError("--out: missing (the output folder)");

  studies::RunnerOptions ro;
  ro.reuse_other_builds = a.reuse_other_builds;
  ro.workers = workers;
  ro.cache_dir = a.no_cache ? std::filesystem::path{}
                            : !a.cache.empty() ? std::filesystem::path(a.cache)
                                               : std::filesystem::path(a.out) / "jobs";
  ro.progress = print_job_progress;
  studies::JobRunner runner = studies::make_runner(test, ro);
  studies::CalibrationOptions co;
  co.alpha = a.alpha;
  co.max_factors = a.max_factors;
  co.ascent_step = a.ascent_step;
  co.ascent_max_steps = a.ascent_steps;
  co.ccd_centre = a.centre;
  co.seed = a.seed;
  co.screening_only = a.screening_only;
  co.log = [](const std::string& m) { info(m); };
  info(fmt::format("calibrating {} to {} = {:g} ({} parameters, {} worker(s), cache {})", test.description,
                   target.response, target.value, study.parameters.size(), workers,
                   ro.cache_dir.empty() ? "off" : ro.cache_dir.string()));
  const studies::CalibrationResult r = studies::calibrate(test, study, target, runner, co);
  for (const auto& w : r.warnings) warn(w);
  studies::write_calibration(a.out, r, test);
  if (a.screening_only) {
    std::string sig;
    for (int j : r.screening.significant) sig += (sig.empty() ? "" : ", ") + study.parameters[j].name;
    std::cout << fmt::format("screened {} parameters of {} for {}: significant {}; {} jobs computed, {} cached, "
                             "{:.1f} s; {}\n",
                             study.parameters.size(), r.test, target.response, sig, r.jobs.computed, r.jobs.cached,
                             r.wall_seconds, a.out);
    return 0;
  }
  std::cout << fmt::format("calibrated {} to {} = {:g}: validation {:.6g} ({:+.2f} %), {} jobs computed, {} cached, "
                           "{:.1f} s; {}\n",
                           r.test, target.response, target.value, r.validation.value, r.validation.rel_error_percent,
                           r.jobs.computed, r.jobs.cached, r.wall_seconds, a.out);
  return 0;
}

Runner setup(CLI::App& sub) {
  auto a = std::make_shared<CalibrateArgs>();
  sub.add_option("--test", a->test,
                 "Virtual test: chisel (draft in a soil bin), rotary (one blade's torque, power, forces), repose, shear, "
                 "slide (the calib-test samples) or analytic (known function, for checks)")
      ->capture_default_str();
  sub.add_option("--target", a->target, "RESPONSE=VALUE to hit, e.g. draft_N=712 (unit in the response name)");
  sub.add_option("--params", a->params, "YAML file of the parameters and their screening levels (docs/studies.md)");
  sub.add_option("--soil", a->soil, "chisel/rotary: soil preset (yrd-loam, tobacco-clay, sandy-loam-stones, xinjiang-sand, hm-cohesive-loam; "
                 "only hm-cohesive-loam runs with --engine liggghts)")
      ->capture_default_str();
  sub.add_option("--scale", a->scale, "chisel: quick (16 mm particles) or paper")->capture_default_str();
  sub.add_option("--bin", a->bin, "chisel: bin LENGTHxWIDTHxDEPTH in mm (default: quick 1000x300x250)");
  sub.add_option("--depth", a->depth_mm, "chisel/rotary: working depth, mm (rotary default 100)")->capture_default_str();
  sub.add_option("--speed", a->speed, "chisel/rotary: travel speed, m/s (rotary default 0.5)")->capture_default_str();
  sub.add_option("--blade", a->blade, "rotary: blade type (it245, ...) or mesh file (mm)")->capture_default_str();
  sub.add_option("--rpm", a->rpm, "rotary: shaft speed, rev/min")->capture_default_str()->check(positive());
  sub.add_option("--entry", a->entry_mm, "chisel: start of the steady window, mm of travel (0 = 0.25 x bin length)")
      ->capture_default_str();
  sub.add_option("--steady", a->steady_mm, "chisel: length of the steady window, mm (0 = 0.4 x bin length)")
      ->capture_default_str();
  sub.add_flag("--screening-only", a->screening_only, "Stop after the Plackett–Burman screening");
  sub.add_option("--noise", a->noise, "analytic: noise sd, N")->capture_default_str();
  sub.add_option("--seed", a->seed, "Seed of replicate 0 (bed insertion / noise) and of the optimiser")
      ->capture_default_str();
  sub.add_option("--workers", a->workers, "Parallel jobs (each single-threaded); results do not depend on it")
      ->capture_default_str()
      ->check(positive());
  sub.add_option("--cache", a->cache, "Folder of cached job results (default OUT/jobs)");
  sub.add_option("--bed-cache", a->bed_cache, "chisel: folder of prepared beds (default $XDG_CACHE_HOME/biotill/beds)");
  add_settle_options(sub, a->settle);
  sub.add_flag("--no-cache", a->no_cache, "Neither read nor write job results or beds");
  sub.add_flag("--reuse-other-builds", a->reuse_other_builds, "Reuse beds and results cached by another build of biotill (default: compute them again, the code may differ)");
  sub.add_option("--alpha", a->alpha, "Significance level of the screening t test")->capture_default_str();
  sub.add_option("--max-factors", a->max_factors, "Most significant factors carried into ascent and CCD (seed 000: 5; 5 factors = a 47-run CCD)")
      ->capture_default_str()
      ->check(positive());
  sub.add_option("--ascent-step", a->ascent_step, "Reference factor's step, coded units (screening half-ranges)")
      ->capture_default_str()
      ->check(positive());
  sub.add_option("--ascent-steps", a->ascent_steps, "Most ascent steps")->capture_default_str()->check(positive());
  sub.add_option("--centre", a->centre, "CCD centre replicates (seed 000: 5; each a new bed for the chisel)")->capture_default_str()->check(non_negative());
  add_engine_options(sub, a->engine);
  sub.add_option("--out", a->out,
                 "Output folder: report.md, CSVs, PNGs, calibrated.yaml, summary.json; liggghts/job-KEY/ cases with "
                 "--engine liggghts");
  CLI::App* app = &sub;
  return [a, app]() {
    a->depth_given = app->get_option("--depth")->count() > 0;
    a->speed_given = app->get_option("--speed")->count() > 0;
    return run(*a);
  };
}

}  // namespace

BIOTILL_REGISTER_COMMAND("calibrate",
                         "Calibrate a virtual test to a target (Plackett–Burman, steepest ascent, CCD, response "
                         "surface, validation; cached parallel jobs)",
                         57, setup);

}  // namespace biotill::cli
