// biotill till: one blade or a roller in a prepared soil bin
// (tillage/soil_bin.hpp, tillage/rotary.hpp): bed from the cache or prepared
// and cached, rotary run, CSVs, summary.json, PNG plots and VTK in --out (SI
// units; the depth option in mm). Options may come from a YAML deck.
// --engine liggghts --np N runs the same case in LIGGGHTS 3.8 under mpirun
// (tillage/rotary_liggghts.hpp) into the same torque outputs.
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "biotill/blades/roller.hpp"
#include "biotill/common/error.hpp"
#include "biotill/dem/run.hpp"
#include "biotill/tillage/rotary.hpp"
#include "biotill/tillage/rotary_liggghts.hpp"
#include "biotill/tillage/soil_bin.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "engine_args.hpp"
#include "soil_bin_args.hpp"
#include "till_deck.hpp"

namespace biotill::cli {

namespace {

struct TillArgs {
  std::string blade = "it245", soil = "yrd-loam", scale = "quick", rotation = "forward", out, bin, cache, roller,
      deck;
  double rpm = 240, speed = 0.5, depth_mm = 100, radius_scale = 1;
  bool no_cache = false;
  int threads = 1, wall_slots = 16, blade_count = 1, per_flange = 1, steady = 1, vtk_frames = 20;
  std::uint64_t seed = 1;
  EngineArgs engine;
  BedPreparationArgs bed_prep;
};

Runner setup_till(CLI::App& sub) {
  auto a = std::make_shared<TillArgs>();
  sub.add_option("deck", a->deck,
                 "Optional YAML deck: option: value lines with the long option names below (rpm: 240); the "
                 "command line wins");
  sub.add_option("--blade", a->blade, "Blade type of `biotill blade` (it245, it225, ...) or a mesh file in mm")
      ->capture_default_str();
  sub.add_option("--rpm", a->rpm, "Shaft speed, rev/min")->capture_default_str()->check(positive());
  sub.add_option("--speed", a->speed, "Forward speed, m/s")->capture_default_str()->check(positive());
  sub.add_option("--depth", a->depth_mm, "Tillage depth below the surface, mm")->capture_default_str();
  sub.add_option("--soil", a->soil,
                 "Soil preset (yrd-loam, tobacco-clay, sandy-loam-stones, xinjiang-sand, hm-cohesive-loam; only "
                 "hm-cohesive-loam runs in --engine liggghts)")
      ->capture_default_str();
  sub.add_option("--scale", a->scale, "quick (larger particles, small bin) or paper")->capture_default_str();
  sub.add_option("--rotation", a->rotation, "forward (down-cut) or reverse")->capture_default_str();
  sub.add_option("--bin", a->bin, "Bin size LENGTHxWIDTHxDEPTH in mm, e.g. 800x250x200 (default: the preset's at this scale)");
  sub.add_option("--seed", a->seed, "Seed of the bed's particle insertion")->capture_default_str();
  sub.add_option("--radius-scale", a->radius_scale, "Extra factor on the preset's particle radius (size-convergence studies: 2 turns the paper scale's 8 mm particles into 16 mm)")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 10.0));
  sub.add_option("--threads", a->threads, "OpenMP threads (results do not depend on it)")
      ->capture_default_str()
      ->check(positive());
  sub.add_option("--cache", a->cache, "Folder of prepared beds (default $XDG_CACHE_HOME/biotill/beds)");
  sub.add_flag("--no-cache", a->no_cache, "Prepare the bed without reading or writing the cache");
  sub.add_option("--roller", a->roller,
                 "Till with a roller of --blade blades instead of one: seed000 (10 blades, double spiral, 0.8 m) "
                 "or seed002 (herringbone); the bin is widened to fit unless --bin is given");
  sub.add_option("--blade-count", a->blade_count,
                 "Blades on the mesh given in --blade (a roller file): torque per blade = shaft torque / count")
      ->capture_default_str()
      ->check(positive());
  sub.add_option("--blades-per-flange", a->per_flange, "Blades per flange, for the bite length")
      ->capture_default_str()
      ->check(positive());
  sub.add_option("--steady-revolutions", a->steady, "Revolutions averaged after the skipped first bite")
      ->capture_default_str()
      ->check(positive());
  sub.add_option("--wall-slots", a->wall_slots,
                 "Simultaneous wall contacts per particle (1..32); raise it when a finely sampled blade edge "
                 "touches a particle at more vertices")
      ->capture_default_str()
      ->check(CLI::Range(1, 32));
  sub.add_option("--vtk-frames", a->vtk_frames, "VTK snapshots (soil + blade) over the run into OUT/vtk; 0: none")
      ->capture_default_str()
      ->check(non_negative());
  add_engine_options(sub, a->engine);
  add_bed_preparation_options(sub, a->bed_prep);
  sub.add_option("--out", a->out,
                 "Output folder: timeseries.csv, torque_vs_angle.csv, disturbed_profiles.csv, blade_wear.csv, "
                 "summary.json, PNG plots, vtk/; liggghts/ with --engine liggghts (required, here or in the deck)");
  CLI::App* app = &sub;
  return [a, app]() -> int {
    if (!a->deck.empty()) apply_till_deck(*app, a->deck, {"blade", "cache", "out"});
    if (a->out.empty()) throw InputError("till: --out is required (on the command line or as 'out:' in the deck)");
    tillage::BinSpec bs;
    bs.preset = a->soil;
    bs.scale = tillage::scale_from_name(a->scale);
    if (!a->bin.empty()) bs.size = parse_bin_mm(a->bin);
    bs.seed = a->seed;
    bs.radius_scale = a->radius_scale;
    bs.threads = a->threads;
    apply_bed_preparation(a->bed_prep, bs);
    tillage::RotarySpec rs;
    // Blade types get the DEM mesh settings (no bevel, coarser bend facets,
    // docs/tillage.md); a mesh file is used as it is.
    const bool file = std::filesystem::exists(a->blade);
    rs.blade_count = a->blade_count;
    rs.blades_per_flange = a->per_flange;
    if (!a->roller.empty()) {
      if (file) throw InputError("till: --roller builds the roller from a blade type; '" + a->blade +
                                 "' is a file (give a roller mesh with --blade-count instead)");
      tillage::blade_mesh(a->blade);  // names the valid types for an unknown one
      const blades::RollerSpec roller = blades::roller_preset(a->roller);
      rs.blade_mm = blades::build_roller_mesh(a->blade, tillage::dem_blade_settings(), roller);
      rs.blade_name = a->blade + "-roller-" + a->roller;
      rs.blade_count = roller.blades;
      rs.blades_per_flange = roller.per_flange;
      if (!bs.size) {
        // The preset's bin, widened to the roller's span + 0.1 m.
        tillage::BinSize b = tillage::soil_preset(a->soil, bs.scale).bin;
        const geometry::Box box = geometry::bounding_box(rs.blade_mm);
        b.width = std::max(b.width, (box.max[1] - box.min[1]) * 1e-3 + 0.1);
        bs.size = b;
      }
    } else {
      rs.blade_mm = tillage::blade_mesh(a->blade, file ? std::vector<std::string>{} : tillage::dem_blade_settings());
      rs.blade_name = std::filesystem::path(a->blade).stem().string();
    }
    rs.steady_revolutions = a->steady;
    rs.wall_slots = a->wall_slots;
    rs.progress = [](const dem::RunProgress& p) { info(dem::progress_line(p)); };
    rs.rpm = a->rpm;
    rs.speed = a->speed;
    rs.depth = a->depth_mm * 1e-3;
    rs.rotation = tillage::rotation_from_name(a->rotation);
    rs.threads = a->threads;
    const std::filesystem::path cache = bed_cache_dir(a->cache, a->no_cache);
    check_bundled_np(a->engine, "till", "use --threads for the bundled engine");
    // Input errors (and laws LIGGGHTS cannot reproduce) before the (long) bed preparation.
    tillage::plan_rotary(tillage::planned_bed(bs), rs);
    if (a->engine.liggghts()) tillage::check_rotary_liggghts(tillage::planned_bed(bs), rs);
    info(fmt::format("preparing the {} bed ({} scale){}", a->soil, a->scale,
                     cache.empty() ? "" : ", cache " + cache.string()));
    const tillage::SoilBed bed = tillage::prepare_bed(bs, cache);
    info(fmt::format("bed: {} particles, {:.0f} kg/m^3, {}", bed.particles.size(), bed.bulk_density,
                     bed.from_cache ? "from the cache" : fmt::format("settled in {:.3g} s", bed.settle_time)));
    const tillage::RotaryResult plan = tillage::plan_rotary(bed, rs);  // input errors before the run
    for (const auto& w : plan.warnings) warn(w);
    info(fmt::format("running {:.3g} s of tillage ({} steps), lambda = {:.2f}, bite {:.0f} mm", plan.t_end,
                     std::llround(plan.t_end / plan.dt), plan.speed_ratio, 1e3 * plan.bite_length));
    if (a->vtk_frames > 0 && !a->engine.liggghts()) {
      rs.vtk_dir = std::filesystem::path(a->out) / "vtk";
      rs.vtk_every = std::max<long>(1, plan.steps / a->vtk_frames);
    }
    tillage::RotaryResult r;
    if (a->engine.liggghts()) {
      info(fmt::format("LIGGGHTS 3.8, {} process{}, case in {}", a->engine.np, a->engine.np > 1 ? "es" : "",
                       (std::filesystem::path(a->out) / "liggghts" / "liggghts").string()));
      tillage::RotaryLiggghtsOptions lo;
      lo.np = a->engine.np;
      r = tillage::run_rotary_liggghts(bed, rs, a->out, lo);
      for (const auto& n : r.engine_notes) warn("not from LIGGGHTS: " + n);
    } else {
      r = tillage::run_rotary(bed, rs);
    }
    const auto plots = tillage::write_rotary(a->out, r, rs, bed);
    std::cout << fmt::format(
        "{} in {} ({}, {} rpm, {} m/s, {} mm): mean torque {:.3f} N m ({:.3f} N m per blade), peak {:.3f} N m, "
        "power {:.1f} W; {} particles, {:.0f} s ({})\n",
        rs.blade_name, a->soil, a->scale, a->rpm, a->speed, a->depth_mm, r.mean_drive_torque,
        r.mean_drive_torque / rs.blade_count, r.peak_drive_torque, r.mean_power, r.particles, r.wall_s, r.engine);
    std::cout << "results: " << (std::filesystem::path(a->out) / "summary.json").string() << "\nplots:";
    for (const auto& p : plots) std::cout << " " << p.string();
    std::cout << "\n";
    if (r.vtk_frames > 0)
      std::cout << "ParaView: " << (rs.vtk_dir / "soil.pvd").string() << ", " << (rs.vtk_dir / "blade.pvd").string()
                << "\n";
    return 0;
  };
}

}  // namespace

BIOTILL_REGISTER_COMMAND("till", "Rotary tillage of one blade in a soil bin: torque, forces, power (SI units)", 55,
                         setup_till);

}  // namespace biotill::cli
