// biotill compare: two or more blades on the same beds (common random
// numbers, studies/blade_comparison.hpp): mean drive torque of each with its
// confidence interval, the difference to the first blade in per cent with
// its interval and whether it is resolved, one plot of the torque curves.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "biotill/common/error.hpp"
#include "biotill/studies/blade_comparison.hpp"
#include "biotill/tillage/rotary.hpp"
#include "biotill/tillage/soil_bin.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "soil_bin_args.hpp"

namespace biotill::cli {

namespace {

struct CompareArgs {
  std::vector<std::string> blades;
  std::string soil = "yrd-loam", scale = "quick", rotation = "forward", bin, cache, out;
  double rpm = 240, speed = 0.5, depth_mm = 100, confidence = 0.95, radius_scale = 1;
  int beds = 3, steady = 2, threads = 1, wall_slots = 32;
  std::uint64_t seed = 1;
  bool no_cache = false;
  BedPreparationArgs bed_prep;
};

Runner setup_compare(CLI::App& sub) {
  auto a = std::make_shared<CompareArgs>();
  sub.add_option("--blade", a->blades,
                 "Blade type of `biotill blade` (it245, ...) or a mesh file in mm; give it two or more times. The "
                 "first is the reference of the differences")
      ->required();
  sub.add_option("--soil", a->soil,
                 "Soil preset (yrd-loam, tobacco-clay, sandy-loam-stones, xinjiang-sand, hm-cohesive-loam)")
      ->capture_default_str();
  sub.add_option("--scale", a->scale, "quick (larger particles, small bin) or paper")->capture_default_str();
  sub.add_option("--bin", a->bin, "Bin size LENGTHxWIDTHxDEPTH in mm (default: the preset's at this scale)");
  sub.add_option("--rpm", a->rpm, "Shaft speed, rev/min")->capture_default_str()->check(positive());
  sub.add_option("--speed", a->speed, "Forward speed, m/s")->capture_default_str()->check(positive());
  sub.add_option("--depth", a->depth_mm, "Tillage depth below the surface, mm")->capture_default_str();
  sub.add_option("--rotation", a->rotation, "forward (down-cut) or reverse")->capture_default_str();
  sub.add_option("--beds", a->beds, "Bed realisations (seeds SEED .. SEED + BEDS - 1), each run by every blade")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  sub.add_option("--seed", a->seed, "Seed of the first bed")->capture_default_str();
  sub.add_option("--radius-scale", a->radius_scale, "Extra factor on the preset's particle radius (size-convergence studies: 2 turns the paper scale's 8 mm particles into 16 mm)")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 10.0));
  sub.add_option("--steady-revolutions", a->steady, "Revolutions averaged after the skipped first bite (bites)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  sub.add_option("--confidence", a->confidence, "Confidence level of every interval, in (0, 1)")
      ->capture_default_str();
  sub.add_option("--wall-slots", a->wall_slots, "Simultaneous wall contacts per particle (1..32)")
      ->capture_default_str()
      ->check(CLI::Range(1, 32));
  sub.add_option("--threads", a->threads, "OpenMP threads (results do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  sub.add_option("--cache", a->cache, "Folder of prepared beds (default $XDG_CACHE_HOME/biotill/beds)");
  sub.add_flag("--no-cache", a->no_cache, "Prepare the beds without reading or writing the cache");
  add_bed_preparation_options(sub, a->bed_prep);
  sub.add_option("--out", a->out, "Output folder: compare.json, compare_runs.csv, torque_vs_angle.png")->required();
  return [a]() -> int {
    studies::BladeComparisonSpec spec;
    spec.blades = a->blades;
    spec.bed.preset = a->soil;
    spec.bed.scale = tillage::scale_from_name(a->scale);
    if (!a->bin.empty()) spec.bed.size = parse_bin_mm(a->bin);
    spec.bed.seed = a->seed;
    spec.bed.radius_scale = a->radius_scale;
    spec.bed.threads = a->threads;
    apply_bed_preparation(a->bed_prep, spec.bed);
    spec.beds = a->beds;
    if (!(a->confidence > 0 && a->confidence < 1))
      throw InputError(fmt::format("--confidence = {}: must be in (0, 1)", a->confidence));
    spec.confidence = a->confidence;
    if (!(a->depth_mm > 0 && std::isfinite(a->depth_mm)))
      throw InputError(fmt::format("--depth = {} mm: must be > 0", a->depth_mm));
    spec.rotary.rpm = a->rpm;
    spec.rotary.speed = a->speed;
    spec.rotary.depth = a->depth_mm * 1e-3;
    spec.rotary.rotation = tillage::rotation_from_name(a->rotation);
    spec.rotary.steady_revolutions = a->steady;
    spec.rotary.wall_slots = a->wall_slots;
    spec.rotary.threads = a->threads;
    spec.bed_cache = bed_cache_dir(a->cache, a->no_cache);
    spec.log = [](const std::string& s) { info(s); };
    studies::check_blade_comparison(spec);  // every input before the first bed
    if (std::filesystem::exists(a->out) && !std::filesystem::is_directory(a->out))
      throw IoError("--out '" + a->out + "' is a file, not a folder");
    info(fmt::format("comparing {} blades on {} {} bed(s) ({} scale), {} steady revolution(s) each", a->blades.size(),
                     a->beds, a->soil, a->scale, a->steady));
    const studies::BladeComparison r = studies::compare_blades(spec);
    const auto files = studies::write_blade_comparison(a->out, r, spec);
    const double pct = 100 * r.confidence;
    for (const auto& t : r.torques)
      std::cout << fmt::format("{}: mean drive torque {:.4g} N m, {:g} % CI [{:.4g}, {:.4g}] ({})\n", t.blade, t.mean,
                               pct, t.ci_lo, t.ci_hi, t.spread);
    for (const auto& d : r.differences)
      std::cout << fmt::format("{} vs {}: {:+.2f} %, {:g} % CI [{:+.2f}, {:+.2f}] % ({}): {}\n", d.blade, d.reference,
                               d.percent, pct, d.ci_lo, d.ci_hi, d.spread,
                               d.resolved ? "resolved" : "not resolved (the interval contains 0)");
    std::cout << "results:";
    for (const auto& f : files) std::cout << " " << f.string();
    std::cout << "\n";
    return 0;
  };
}

}  // namespace

BIOTILL_REGISTER_COMMAND("compare",
                         "Blades on the same beds: each mean torque and the difference in per cent, with intervals",
                         56, setup_compare);

}  // namespace biotill::cli
