// biotill export liggghts DECK.yaml --out DIR: the deck as the equivalent
// LIGGGHTS 3.8 case (biotill/dem/liggghts_export.hpp, docs/liggghts.md):
// input script, particle data file, STL meshes in metres, mesh motion.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "biotill/common/error.hpp"
#include "biotill/dem/deck.hpp"
#include "biotill/dem/liggghts_export.hpp"
#include "commands.hpp"

namespace biotill::cli {

namespace {

struct ExportArgs {
  std::string format, deck, out;
};

Runner setup_export(CLI::App& sub) {
  auto a = std::make_shared<ExportArgs>();
  sub.add_option("format", a->format, "Target: liggghts (LIGGGHTS 3.8 input script + data + STL in m)")
      ->required()
      ->check(CLI::IsMember({"liggghts"}));
  sub.add_option("deck", a->deck, "Simulation deck (YAML, SI units)")->required();
  sub.add_option("--out", a->out, "Output folder of the case (in.deck, particles.data, <mesh>.stl)")->required();
  return [a]() -> int {
    const dem::Deck deck = dem::load_deck(a->deck);
    for (const auto& w : deck.warnings) warn(w);
    dem::LiggghtsExportOptions o;
    for (const auto& m : deck.meshes) o.mesh_names.push_back(std::filesystem::path(m.file).stem().string());
    const dem::LiggghtsCase c = dem::export_liggghts(deck, a->out, o);
    for (const auto& n : c.notes) warn(n);
    std::cout << fmt::format("LIGGGHTS case in {}: {} ({} particles, {} steps, pair_style gran {}); run: cd {} && "
                             "mpirun -np N liggghts -in {}\n",
                             a->out, c.script, c.particles, c.total_steps, c.pair_style, a->out, c.script);
    return 0;
  };
}

}  // namespace

BIOTILL_REGISTER_COMMAND("export", "Write a DEM deck as the equivalent LIGGGHTS 3.8 case (script, data, STL in m)",
                         51, setup_export);

}  // namespace biotill::cli
