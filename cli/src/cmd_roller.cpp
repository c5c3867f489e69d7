// biotill roller: N blades on a shaft -> one mesh and a placement CSV.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "biotill/blades/blade.hpp"
#include "biotill/blades/roller.hpp"
#include "biotill/common/error.hpp"
#include "biotill/common/staging_dir.hpp"
#include "commands.hpp"
#include "number_checks.hpp"

namespace biotill::cli {

namespace {

struct RollerArgs {
  std::string type = "it245", out = "roller", preset = "seed002", hands = "alternate";
  std::vector<std::string> sets;
  int blades = 10, per_flange = 2;
  double spacing = 33, phase = 72;
};

Runner setup_roller(CLI::App& sub) {
  auto a = std::make_shared<RollerArgs>();
  sub.add_option("--blade", a->type, "Blade type on the roller: it225, it245, it260, ltype")
      ->check(CLI::IsMember({"it225", "it245", "it260", "ltype"}));
  sub.add_option("--set", a->sets, "Blade parameter key=value (repeatable; see `biotill blade --help`)");
  sub.add_option("--preset", a->preset,
                 "seed002: herringbone, 2 blades per flange 180° apart (left/right), 72° between flanges, 33 mm "
                 "apart; seed000: 10 blades, 1 per flange, 5 left + 5 right in a double spiral on 0.8 m (80 mm "
                 "spacing, 72° steps); none: only the options below. Explicit options override the preset")
      ->check(CLI::IsMember({"seed002", "seed000", "none"}));
  auto* ob = sub.add_option("--blades", a->blades, "Number of blades")->check(CLI::Range(1, 1000));
  auto* op = sub.add_option("--per-flange", a->per_flange, "Blades per flange (evenly spaced in phase)")
                 ->check(CLI::Range(1, 12));
  auto* os = sub.add_option("--flange-spacing", a->spacing, "Distance between flanges along the shaft, mm")
                 ->check(positive());
  auto* oh = sub.add_option("--phase-step", a->phase, "Phase increment from one flange to the next, degrees");
  auto* ohd = sub.add_option("--hands", a->hands,
                             "alternate (right/left within a flange), split (left half left, right half right), "
                             "right, left")
                  ->check(CLI::IsMember({"alternate", "split", "right", "left"}));
  sub.add_option("-o,--out", a->out, "Output folder: roller.stl, blade_right.stl, blade_left.stl (+ sidecars), "
                                     "placements.csv");
  return [=]() -> int {
    blades::RollerSpec s;
    if (a->preset != "none") s = blades::roller_preset(a->preset);
    if (a->preset == "none" || ob->count()) s.blades = a->blades;
    if (a->preset == "none" || op->count()) s.per_flange = a->per_flange;
    if (a->preset == "none" || os->count()) s.flange_spacing_mm = a->spacing;
    if (a->preset == "none" || oh->count()) s.phase_step_deg = a->phase;
    if (a->preset == "none" || ohd->count()) s.hands = blades::parse_hand_pattern(a->hands);
    const auto placements = blades::place_blades(s);
    blades::Params p = blades::blade_params(a->type);
    for (const auto& t : a->sets) p.assign(t);
    p.set("hand", "right");
    const blades::Blade right = blades::build_blade(a->type, p);
    p.set("hand", "left");
    const blades::Blade left = blades::build_blade(a->type, p);
    geometry::TriMesh all = blades::roller_mesh(right.mesh, left.mesh, placements);
    const geometry::MeshCheck c = geometry::check_mesh(all);
    if (!c.valid()) {
      std::string why;
      for (const auto& e : c.problems) why += (why.empty() ? "" : "; ") + e;
      throw InputError(fmt::format("the blades of this roller overlap or the mesh is invalid: {} (increase "
                                   "--flange-spacing or change --phase-step)",
                                   why));
    }
    StagingDir stage(a->out);
    blades::write_blade(stage.path("blade_right.stl"), right);
    blades::write_blade(stage.path("blade_left.stl"), left);
    geometry::write_mesh(stage.path("roller.stl"), all, geometry::MeshFormat::StlBinary, "roller");
    blades::write_placements_csv(stage.path("placements.csv"), placements, "blade_right.stl", "blade_left.stl");
    stage.commit("placements.csv");
    const geometry::Box b = geometry::bounding_box(all);
    std::cout << fmt::format("roller: {} blades on {} flanges, shaft span {:.1f} mm (y {:.1f} .. {:.1f}), "
                             "{} triangles, valid; {}/placements.csv\n",
                             placements.size(), s.blades / s.per_flange, b.max[1] - b.min[1], b.min[1], b.max[1],
                             all.triangles.size(), a->out);
    return 0;
  };
}

}  // namespace

BIOTILL_REGISTER_COMMAND("roller", "Place blades on a shaft (flanges, phase, left/right pattern): one mesh and a "
                         "placement file", 42, setup_roller);

}  // namespace biotill::cli
