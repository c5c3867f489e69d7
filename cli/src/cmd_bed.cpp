// biotill bed: prepare (or load from the cache) one soil bed, the step every
// bin test starts from, with its progress; prints and writes what it holds
// (particles, bulk density, settling time, memory) so that long paper-scale
// beds can be prepared ahead of a study.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "biotill/common/atomic_write.hpp"
#include "biotill/common/build_id.hpp"
#include "biotill/common/error.hpp"
#include "biotill/tillage/soil_bin.hpp"
#include "commands.hpp"
#include "soil_bin_args.hpp"

namespace biotill::cli {

namespace {

struct BedArgs {
  std::string soil = "yrd-loam", scale = "quick", bin, cache, out;
  long count = 0;
  double radius_scale = 1;
  int threads = 1;
  std::uint64_t seed = 1;
  bool no_cache = false;
  BedPreparationArgs bed_prep;
};

Runner setup_bed(CLI::App& sub) {
  auto a = std::make_shared<BedArgs>();
  sub.add_option("--soil", a->soil,
                 "Soil preset (yrd-loam, tobacco-clay, sandy-loam-stones, xinjiang-sand, hm-cohesive-loam)")
      ->capture_default_str();
  sub.add_option("--scale", a->scale, "quick (larger particles, small bin) or paper")->capture_default_str();
  sub.add_option("--bin", a->bin, "Bin size LENGTHxWIDTHxDEPTH in mm (default: the preset's at this scale)");
  sub.add_option("--seed", a->seed, "Seed of the bed's particle insertion")->capture_default_str();
  sub.add_option("--radius-scale", a->radius_scale, "Extra factor on the preset's particle radius (size-convergence studies: 2 turns the paper scale's 8 mm particles into 16 mm)")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 10.0));
  sub.add_option("--count", a->count,
                 "Particles to pour before trimming (0: the preset's bulk density x the bin + 15 %)")
      ->capture_default_str()
      ->check(CLI::Range(0L, 100000000L));
  sub.add_option("--threads", a->threads, "OpenMP threads (results do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  sub.add_option("--cache", a->cache, "Folder of prepared beds (default $XDG_CACHE_HOME/biotill/beds)");
  sub.add_flag("--no-cache", a->no_cache, "Prepare the bed without reading or writing the cache");
  add_bed_preparation_options(sub, a->bed_prep);
  sub.add_option("--out", a->out, "Optional: write bed.json (what the bed holds, SI units) into this folder");
  return [a]() -> int {
    tillage::BinSpec bs;
    bs.preset = a->soil;
    bs.scale = tillage::scale_from_name(a->scale);
    if (!a->bin.empty()) bs.size = parse_bin_mm(a->bin);
    bs.seed = a->seed;
    bs.count = a->count;
    bs.radius_scale = a->radius_scale;
    bs.threads = a->threads;
    apply_bed_preparation(a->bed_prep, bs);
    const tillage::SoilBed plan = tillage::planned_bed(bs);  // input errors before the preparation
    if (!a->out.empty() && std::filesystem::exists(a->out) && !std::filesystem::is_directory(a->out))
      throw IoError("--out '" + a->out + "' is a file, not a folder");
    const std::filesystem::path cache = bed_cache_dir(a->cache, a->no_cache);
    info(fmt::format("preparing the {} bed ({} scale, {:.0f} x {:.0f} x {:.0f} mm, dt {:.3g} s){}", a->soil, a->scale,
                     plan.size.length * 1e3, plan.size.width * 1e3, plan.size.depth * 1e3, plan.dt,
                     cache.empty() ? "" : ", cache " + cache.string()));
    const auto t0 = std::chrono::steady_clock::now();
    const tillage::SoilBed bed = tillage::prepare_bed(bs, cache);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Engine memory of the bed as a simulation (the state a run starts from).
    const auto sim = tillage::bed_simulation(bed, 0, a->threads);
    const double bytes = double(sim->memory_bytes());
    std::cout << fmt::format(
        "bed {}: {} particles, bulk density {:.0f} kg/m^3, {}, {} contacts, {:.0f} s wall; engine memory {:.1f} MB "
        "({:.0f} bytes per particle)\n",
        bed.key, bed.particles.size(), bed.bulk_density,
        bed.from_cache ? "from the cache" : fmt::format("settled in {:.3g} s simulated", bed.settle_time),
        bed.contacts, wall, bytes / 1e6, bytes / std::max<double>(1, double(bed.particles.size())));
    if (!a->out.empty()) {
      nlohmann::json j;
      j["soil"] = a->soil;
      j["scale"] = a->scale;
      j["bin_m"] = {bed.size.length, bed.size.width, bed.size.depth};
      j["seed"] = a->seed;
      j["key"] = bed.key;
      j["particles"] = bed.particles.size();
      j["bulk_density_kg_m3"] = bed.bulk_density;
      j["settle_time_s"] = bed.settle_time;
      j["settle_mode"] = tillage::settle_mode_name(bs.settle.mode);
      j["contacts"] = bed.contacts;
      j["kinetic_energy_J"] = bed.kinetic_energy;
      j["dt_s"] = bed.dt;
      j["from_cache"] = bed.from_cache;
      j["wall_s"] = wall;
      j["build"] = build_id();
      j["git_commit"] = git_commit();
      j["engine_memory_bytes"] = bytes;
      std::filesystem::create_directories(a->out);
      write_file_atomic(std::filesystem::path(a->out) / "bed.json", j.dump(1) + "\n");
    }
    return 0;
  };
}

}  // namespace

BIOTILL_REGISTER_COMMAND("bed", "Prepare and cache a soil bed (fill, settle, trim) with progress; what it holds", 54,
                         setup_bed);

}  // namespace biotill::cli
