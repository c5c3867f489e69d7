// biotill sim DECK.yaml --out DIR [--resume] [--threads N]: runs a DEM deck
// (biotill/dem/deck.hpp) with the run driver (biotill/dem/run.hpp) and
// writes timeseries.csv, VTK snapshots, checkpoints and summary.json into DIR;
// --engine liggghts --np N runs the same deck in LIGGGHTS 3.8 under mpirun
// (biotill/dem/liggghts_run.hpp) into the same files.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "biotill/common/error.hpp"
#include "biotill/dem/deck.hpp"
#include "biotill/dem/liggghts_run.hpp"
#include "biotill/dem/run.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "engine_args.hpp"

namespace biotill::cli {

namespace {

// Divergence box: everything the deck places (box walls, insertion regions,
// meshes), grown by a quarter of its diagonal on every side.
void domain_of(const dem::Deck& d, dem::Vec3& lo, dem::Vec3& hi) {
  lo = {1e300, 1e300, 1e300};
  hi = {-1e300, -1e300, -1e300};
  auto grow = [&](dem::Vec3 a, dem::Vec3 b) {
    lo = {std::min(lo.x, a.x), std::min(lo.y, a.y), std::min(lo.z, a.z)};
    hi = {std::max(hi.x, b.x), std::max(hi.y, b.y), std::max(hi.z, b.z)};
  };
  for (const auto& w : d.walls)
    if (w.kind == dem::DeckWall::Kind::box) grow(w.lo, w.hi);
  for (const auto& ins : d.insertions) {
    dem::Vec3 a, b;
    ins.region.bounds(a, b);
    grow(a, b);
  }
  for (const auto& m : d.meshes)
    for (const auto& v : m.vertices) grow(v, v);
  if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) {
    lo = hi = {};
    return;
  }
  const double pad = 0.25 * dem::norm(hi - lo);
  lo = lo - dem::Vec3{pad, pad, pad};
  hi = hi + dem::Vec3{pad, pad, pad};
}

struct SimArgs {
  std::string deck, out;
  bool resume = false;
  int threads = 0;
  long steps = -1;
  EngineArgs engine;
};

int run_in_liggghts(const SimArgs& a, const dem::Deck& deck) {
  if (a.resume || a.steps >= 0)
    throw InputError("sim --engine liggghts: --resume and --steps apply to the bundled engine only");
  dem::LiggghtsRunOptions o;
  o.np = a.engine.np;
  o.particles_csv = deck.outputs.particles_csv;
  for (const auto& m : deck.meshes) o.mesh_names.push_back(std::filesystem::path(m.file).stem().string());
  info(fmt::format("{}: LIGGGHTS 3.8, {} process{}, dt = {:.3g} s, {} steps", deck.path, a.engine.np, a.engine.np > 1 ? "es" : "",
                   deck.dt_s, std::llround(deck.duration_s / deck.dt_s)));
  const dem::LiggghtsRunSummary s = dem::run_liggghts(deck, a.out, o);
  for (const auto& n : s.notes) warn(n);
  std::cout << fmt::format("completed in LIGGGHTS: {} steps, {} particles, {:.3g} particle-steps/s (loop {:.3g} s of "
                           "{:.3g} s), outputs in {}, log {}\n",
                           s.steps, s.particles, s.particle_steps_per_s, s.loop_s, s.wall_s, a.out, s.log.string());
  return 0;
}

Runner setup_sim(CLI::App& sub) {
  auto a = std::make_shared<SimArgs>();
  sub.add_option("deck", a->deck, "Simulation deck (YAML, SI units)")->required();
  sub.add_option("--out", a->out, "Output directory (timeseries.csv, *.vtp/*.pvd, checkpoint, summary.json)")
      ->required();
  sub.add_flag("--resume", a->resume,
               "Continue from the last checkpoint in --out (same deck and output intervals as the first run)");
  sub.add_option("--threads", a->threads, "OpenMP threads (0: the deck's 'threads'); results do not depend on it")
      ->check(non_negative());
  sub.add_option("--steps", a->steps,
                 "Pause after this many steps of this call (-1: run to the deck's duration), writing a checkpoint "
                 "there; continue with --resume")
      ->check(CLI::Range(-1L, 1L << 50));
  add_engine_options(sub, a->engine);
  return [a]() -> int {
    const dem::Deck deck = dem::load_deck(a->deck);
    for (const auto& w : deck.warnings) warn(w);
    if (a->engine.liggghts()) return run_in_liggghts(*a, deck);
    check_bundled_np(a->engine, "sim", "use --threads for the bundled engine");
    std::unique_ptr<dem::Simulation> sim = dem::build_simulation(deck);
    sim->set_threads(a->threads > 0 ? a->threads : deck.threads);

    dem::RunOptions o;
    o.duration_s = deck.duration_s;
    o.timeseries_interval_s = deck.outputs.timeseries_interval_s;
    o.vtk_interval_s = deck.outputs.vtk_interval_s;
    o.checkpoint_interval_s = deck.outputs.checkpoint_interval_s;
    o.out_dir = a->out;
    o.resume = a->resume;
    o.max_steps = a->steps;
    o.checkpoint_on_stop = true;
    o.particles_csv = deck.outputs.particles_csv;  // --steps is a planned pause: resumable
    o.progress = [](const dem::RunProgress& p) { info(dem::progress_line(p)); };
    domain_of(deck, o.domain_lo, o.domain_hi);
    for (const auto& m : deck.meshes) o.mesh_names.push_back(std::filesystem::path(m.file).stem().string());
    if (!deck.bonds.empty() && sim->bonds().empty())
      warn(fmt::format("{}: 'bonds' formed no bond: no two particles of the bonded materials touch after insertion "
                       "(use placement: lattice or a formation_gap > 0)",
                       deck.path));
    // A mesh that jumps a good part of a particle per step misses contacts.
    if (sim->num_meshes() > 0 && sim->particles().size() > 0) {
      const double travel = sim->max_mesh_travel_per_step(), rmin = sim->min_radius();
      if (travel > 0.1 * rmin)
        warn(fmt::format("{}: a mesh moves up to {:.3g} m per step, {:.0f} % of the smallest particle radius "
                         "({:.3g} m); reduce dt (keys 'time_step.dt' or 'time_step.rayleigh_fraction') below {:.3g} s",
                         deck.path, travel, 100 * travel / rmin, rmin, sim->dt() * 0.1 * rmin / travel));
    }
    info(fmt::format("{}: {} particles, dt = {:.3g} s, {} steps to t = {:.6g} s, {} threads{}", deck.path,
                     sim->particles().size(), sim->dt(), std::llround(deck.duration_s / sim->dt()),
                     deck.duration_s, sim->threads(), a->resume ? ", resuming" : ""));
    const dem::RunSummary s = dem::run_simulation(*sim, o);
    std::cout << fmt::format("{}: {} steps (from step {}), t = {:.6g} s, {:.3g} particle-steps/s, outputs in {}\n",
                             s.completed ? "completed" : "stopped", s.end_step - s.start_step, s.start_step,
                             s.end_time_s, s.particle_steps_per_s, a->out);
    return 0;
  };
}

}  // namespace

BIOTILL_REGISTER_COMMAND("sim", "Run a DEM simulation deck (outputs: time series, VTK, checkpoints; --resume)", 50,
                         setup_sim);

}  // namespace biotill::cli
