// biotill calib-test: the soil-calibration virtual tests of docs/tillage.md
// ("Calibration tests"): chisel draft in a prepared soil bin (cached like
// `biotill till`), angle of repose, direct shear box, sliding plate; each
// writes summary.json, timeseries.csv and PNG plots into --out. Options in
// mm and kPa as named; SI in the files.
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "biotill/common/error.hpp"
#include "biotill/tillage/chisel.hpp"
#include "biotill/tillage/repose_test.hpp"
#include "biotill/tillage/shear_box.hpp"
#include "biotill/tillage/slide_plate.hpp"
#include "biotill/tillage/soil_bin.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "soil_bin_args.hpp"

namespace biotill::cli {

namespace {

struct CalibArgs {
  std::string test, soil = "yrd-loam", scale = "quick", out, bin, cache;
  double depth_mm = 220, speed = 0.94, vtk_interval = 0.05;
  std::vector<double> normal_kpa;
  bool no_cache = false;
  int threads = 1;
  std::uint64_t seed = 1;
  BedPreparationArgs bed_prep;
};

std::filesystem::path bed_cache(const CalibArgs& a) { return bed_cache_dir(a.cache, a.no_cache); }

// VTK snapshots into OUT/vtk (one subfolder per normal stress for shear).
template <class Spec>
void set_vtk(Spec& s, const CalibArgs& a) {
  if (a.vtk_interval <= 0) return;
  s.vtk_dir = std::filesystem::path(a.out) / "vtk";
  s.vtk_interval_s = a.vtk_interval;
  info("VTK snapshots for ParaView every " + fmt::format("{:.3g}", a.vtk_interval) + " s into " + s.vtk_dir.string());
}

void warn_all(const std::vector<std::string>& ws) {
  for (const auto& w : ws) warn(w);
}

int run_chisel(const CalibArgs& a, const tillage::SoilPreset& preset) {
  tillage::BinSpec bs;
  bs.preset = a.soil;
  bs.scale = preset.scale;
  bs.size = a.bin.empty() ? tillage::chisel_bin(preset) : parse_bin_mm(a.bin);
  bs.seed = a.seed;
  bs.threads = a.threads;
  apply_bed_preparation(a.bed_prep, bs);
  tillage::ChiselSpec cs;
  cs.depth = a.depth_mm * 1e-3;
  cs.speed = a.speed;
  cs.threads = a.threads;
  set_vtk(cs, a);
  // Input errors of the test before the (long) bed preparation.
  tillage::plan_chisel(tillage::planned_bed(bs), cs);
  const auto cache = bed_cache(a);
  info(fmt::format("preparing the {} bed ({} scale, {:.0f} x {:.0f} x {:.0f} mm){}", a.soil, a.scale,
                   bs.size->length * 1e3, bs.size->width * 1e3, bs.size->depth * 1e3,
                   cache.empty() ? "" : ", cache " + cache.string()));
  const tillage::SoilBed bed = tillage::prepare_bed(bs, cache);
  info(fmt::format("bed: {} particles, {:.0f} kg/m^3, {}", bed.particles.size(), bed.bulk_density,
                   bed.from_cache ? "from the cache" : fmt::format("settled in {:.3g} s", bed.settle_time)));
  const tillage::ChiselResult plan = tillage::plan_chisel(bed, cs);
  warn_all(plan.warnings);
  info(fmt::format("pulling the shank {:.2f} m at {} m/s ({} steps), window {:.3f}-{:.3f} m of travel",
                   plan.window_end, a.speed, plan.steps, plan.window_begin, plan.window_end));
  const tillage::ChiselResult r = tillage::run_chisel(bed, cs);
  tillage::write_chisel(a.out, r, cs, bed);
  std::cout << fmt::format("chisel in {} ({}, {} mm, {} m/s): mean draft {:.1f} N (sd {:.1f}), vertical {:.1f} N, "
                           "{} particles, {:.0f} s; {}\n",
                           a.soil, a.scale, a.depth_mm, a.speed, r.mean_draft, r.sd_draft, r.mean_vertical,
                           r.particles, r.wall_seconds, a.out);
  return 0;
}

int run_shear(const CalibArgs& a, const tillage::SoilPreset& preset) {
  tillage::ShearBoxSpec s;
  if (!a.normal_kpa.empty()) {
    s.normal_stresses.clear();
    for (double k : a.normal_kpa) s.normal_stresses.push_back(k * 1e3);
  }
  s.seed = a.seed;
  s.threads = a.threads;
  set_vtk(s, a);
  const auto plan = tillage::plan_shear_box(preset, s);
  info(fmt::format("shear box {:.0f} mm square, halves {:.0f} mm, ~{} particles, {} normal stress(es)", plan.side * 1e3,
                   plan.half_height * 1e3, plan.particles, s.normal_stresses.size()));
  const auto r = tillage::run_shear_box(preset, s);
  warn_all(r.warnings);
  tillage::write_shear_box(a.out, r, s, preset);
  std::string peaks;
  for (const auto& run : r.runs)
    peaks += fmt::format("{}{:.3g}/{:.3g}", peaks.empty() ? "" : ", ", run.normal_stress * 1e-3,
                         run.peak_shear_stress * 1e-3);
  std::cout << fmt::format("shear box in {} ({}): sigma/tau_peak kPa {}", a.soil, a.scale, peaks);
  if (r.fit.points >= 2)
    std::cout << fmt::format("; c = {:.2f} kPa, phi = {:.1f} deg, R^2 = {:.3f}", r.fit.cohesion * 1e-3,
                             r.fit.friction_deg, r.fit.r_squared);
  std::cout << fmt::format("; {}\n", a.out);
  return 0;
}

int run_slide(const CalibArgs& a, const tillage::SoilPreset& preset) {
  tillage::SlidePlateSpec s;
  if (a.normal_kpa.size() > 1) throw InputError("--normal-stress: the slide test takes one normal stress");
  if (!a.normal_kpa.empty()) s.normal_stress = a.normal_kpa[0] * 1e3;
  s.seed = a.seed;
  s.threads = a.threads;
  set_vtk(s, a);
  const auto r = tillage::run_slide_plate(preset, s);
  warn_all(r.warnings);
  tillage::write_slide_plate(a.out, r, s, preset);
  std::cout << fmt::format("sliding plate in {} ({}, {:.3g} kPa): mu_eff = {:.3f} (sd {:.3f}), contact mu {:.2f}; {}\n",
                           a.soil, a.scale, s.normal_stress * 1e-3, r.mu_effective, r.mu_sd, r.mu_contact, a.out);
  return 0;
}

int run_repose(const CalibArgs& a, const tillage::SoilPreset& preset) {
  tillage::ReposeSpec s;
  s.seed = a.seed;
  s.threads = a.threads;
  set_vtk(s, a);
  const auto plan = tillage::plan_repose(preset, s);
  info(fmt::format("repose: {} particles, cylinder radius {:.0f} mm, {:.3g} s simulated", plan.particles,
                   plan.column_radius * 1e3, plan.t_end));
  const auto r = tillage::run_repose(preset, s);
  warn_all(r.warnings);
  tillage::write_repose(a.out, r, s, preset);
  std::cout << fmt::format("angle of repose in {} ({}): {:.1f} deg (R^2 {:.3f}), heap {:.0f} mm radius, {:.0f} mm "
                           "high; {}\n",
                           a.soil, a.scale, r.angle_deg, r.heap.r_squared, r.heap.radius * 1e3, r.heap.height * 1e3,
                           a.out);
  return 0;
}

Runner setup_calib(CLI::App& sub) {
  auto a = std::make_shared<CalibArgs>();
  sub.add_option("test", a->test, "chisel (draft), repose (angle of repose), shear (direct shear box), slide "
                                  "(soil-steel sliding plate)")
      ->required();
  sub.add_option("--soil", a->soil, "Soil preset (yrd-loam, tobacco-clay, sandy-loam-stones, xinjiang-sand)")
      ->capture_default_str();
  sub.add_option("--scale", a->scale, "quick (16 mm particles) or paper (the paper's particles)")->capture_default_str();
  sub.add_option("--bin", a->bin,
                 "chisel: bin LENGTHxWIDTHxDEPTH in mm (default quick 1000x300x250, paper the preset's bin)");
  sub.add_option("--depth", a->depth_mm, "chisel: working depth of the shank below the surface, mm")
      ->capture_default_str();
  sub.add_option("--speed", a->speed, "chisel: travel speed, m/s")->capture_default_str();
  sub.add_option("--normal-stress", a->normal_kpa,
                 "shear: normal stresses, kPa, comma separated (default 12,18,24,30,40,50, seed 000); slide: one "
                 "(default 2)")
      ->delimiter(',');
  sub.add_option("--seed", a->seed, "Seed of the particle insertion")->capture_default_str();
  add_bed_preparation_options(sub, a->bed_prep);
  sub.add_option("--threads", a->threads, "OpenMP threads (results do not depend on it)")
      ->capture_default_str()
      ->check(positive());
  sub.add_option("--cache", a->cache, "chisel: folder of prepared beds (default $XDG_CACHE_HOME/biotill/beds)");
  sub.add_flag("--no-cache", a->no_cache, "chisel: prepare the bed without reading or writing the cache");
  sub.add_option("--vtk-interval", a->vtk_interval,
                 "Simulated seconds between VTK snapshots (soil + tool meshes) in OUT/vtk for ParaView; 0: none")
      ->capture_default_str()
      ->check(non_negative());
  sub.add_option("--out", a->out, "Output folder: summary.json, timeseries.csv, PNG plots, vtk/")->required();
  return [a]() -> int {
    const bool chisel = a->test == "chisel";
    if (!chisel && a->test != "repose" && a->test != "shear" && a->test != "slide")
      throw InputError("calib-test: unknown test '" + a->test + "' (valid: chisel, repose, shear, slide)");
    if (!chisel && !a->bin.empty()) throw InputError("--bin applies to the chisel test only");
    if (!a->normal_kpa.empty() && a->test != "shear" && a->test != "slide")
      throw InputError("--normal-stress applies to the shear and slide tests only");
    const tillage::SoilPreset preset = tillage::soil_preset(a->soil, tillage::scale_from_name(a->scale));
    if (chisel) return run_chisel(*a, preset);
    if (a->test == "shear") return run_shear(*a, preset);
    if (a->test == "slide") return run_slide(*a, preset);
    return run_repose(*a, preset);
  };
}

}  // namespace

BIOTILL_REGISTER_COMMAND("calib-test",
                         "Soil calibration virtual tests: chisel draft, angle of repose, direct shear box, sliding "
                         "plate (summary.json, CSV, PNG)",
                         56, setup_calib);

}  // namespace biotill::cli
