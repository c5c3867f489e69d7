// Claw-curve options shared by `biotill blade bionic` and `biotill family`:
// --from-photo (runs extract and fit), --fit-outer/--fit-inner (fit reports),
// or --edges-outer/--edges-inner (raw aligned edge CSVs).
#include <fmt/format.h>

#include <functional>
#include <memory>

#include "biotill/blades/claw_source.hpp"
#include "biotill/common/error.hpp"
#include "biotill/curvefit/fit.hpp"
#include "biotill/imaging/extract.hpp"
#include "biotill/imaging/photo_io.hpp"
#include "commands.hpp"
#include "number_checks.hpp"

namespace biotill::cli {

namespace {
struct ClawArgs {
  std::string photo, fit_outer_json, fit_inner_json, edges_outer, edges_inner;
  std::string model_outer = "poly:6", model_inner = "poly:4";
  double length_mm = 60, mm_per_px = 0;
  std::unique_ptr<blades::ClawInput> loaded;
};
}  // namespace

/// Adds the options; the returned function loads the claw (once) and returns
/// it, or nullptr when no claw option was given.
std::function<const blades::ClawInput*()> add_claw_options(CLI::App& sub) {
  auto a = std::make_shared<ClawArgs>();
  const char* g = "Claw curves (bionic blades)";
  sub.add_option("--from-photo", a->photo, "Photo of the claw: runs extract and fits the aligned edges (empty: none)")
      ->group(g);
  sub.add_option("--length-mm", a->length_mm, "With --from-photo: the claw's tip-to-base chord, mm")
      ->check(non_negative())->group(g);
  sub.add_option("--mm-per-px", a->mm_per_px, "With --from-photo: scale in mm per pixel (0: use --length-mm)")
      ->check(non_negative())->group(g);
  sub.add_option("--model-outer", a->model_outer, "With --from-photo: model for the outer edge (seed 000: poly:6)")
      ->group(g);
  sub.add_option("--model-inner", a->model_inner, "With --from-photo: model for the inner edge (seed 000: poly:4)")
      ->group(g);
  sub.add_option("--fit-outer", a->fit_outer_json, "Fit report of the outer edge, aligned frame (fit_outer.json)")
      ->group(g);
  sub.add_option("--fit-inner", a->fit_inner_json, "Fit report of the inner edge, aligned frame (fit_inner.json)")
      ->group(g);
  sub.add_option("--edges-outer", a->edges_outer, "Raw outer edge CSV, aligned frame (aligned/outer.csv, x_mm,y_mm)")
      ->group(g);
  sub.add_option("--edges-inner", a->edges_inner, "Raw inner edge CSV, aligned frame (aligned/inner.csv, x_mm,y_mm)")
      ->group(g);
  return [a]() -> const blades::ClawInput* {
    if (a->loaded) return a->loaded.get();
    const int sources = !a->photo.empty() + (!a->fit_outer_json.empty() || !a->fit_inner_json.empty()) +
                        (!a->edges_outer.empty() || !a->edges_inner.empty());
    if (sources == 0) return nullptr;
    if (sources > 1) throw InputError("give one claw source: --from-photo, --fit-outer/--fit-inner or --edges-outer/--edges-inner");
    if (!a->photo.empty()) {
      imaging::ExtractOptions o;
      if (a->mm_per_px > 0)
        o.mm_per_px = a->mm_per_px;
      else if (a->length_mm > 0)
        o.length_mm = a->length_mm;
      const imaging::LoadedPhoto photo = imaging::load_photo(a->photo);
      const imaging::ExtractResult r = imaging::extract_claw(photo.bgr, o, a->photo);
      for (const auto& w : r.warnings) warn(fmt::format("{}: {}", a->photo, w));
      auto fit = [&](const imaging::Polyline& edge, const std::string& model, const char* name) {
        std::vector<double> x, y;
        for (const auto& p : edge) {
          const auto q = r.frames.aligned(r.frames.image_mm(p));
          x.push_back(q.x);
          y.push_back(q.y);
        }
        auto c = curvefit::make_curve(std::move(x), std::move(y), fmt::format("{} {} edge", a->photo, name),
                                      r.frames.scaled ? "mm" : "px");
        const curvefit::FitResult f = curvefit::fit_curve(c, model);
        info(fmt::format("{} edge: {} (R^2 {:.6f})", name, f.equation, f.stats.r2));
        return f;
      };
      const auto fo = fit(r.claw.outer, a->model_outer, "outer");
      const auto fi = fit(r.claw.inner, a->model_inner, "inner");
      a->loaded = std::make_unique<blades::ClawInput>(blades::claw_from_fits(fo, fi));
      a->loaded->curves.source = a->photo;
    } else if (!a->fit_outer_json.empty() || !a->fit_inner_json.empty()) {
      if (a->fit_outer_json.empty() || a->fit_inner_json.empty())
        throw InputError("--fit-outer and --fit-inner go together");
      a->loaded = std::make_unique<blades::ClawInput>(blades::claw_from_fit_files(a->fit_outer_json, a->fit_inner_json));
    } else {
      if (a->edges_outer.empty() || a->edges_inner.empty())
        throw InputError("--edges-outer and --edges-inner go together");
      a->loaded = std::make_unique<blades::ClawInput>(blades::claw_from_edge_csv(a->edges_outer, a->edges_inner));
    }
    return a->loaded.get();
  };
}

/// The --set help text listing a type's parameters.
std::string describe_params(const std::string& type) {
  const blades::Params p = blades::blade_params(type);
  std::string s;
  for (const auto& d : p.defs()) {
    s += fmt::format("\n    {} = {}{}  {}", d.key, d.value, d.unit.empty() ? "" : " " + d.unit, d.help);
    if (!d.choices.empty()) {
      std::string ch;
      for (const auto& c : d.choices) ch += (ch.empty() ? "" : "|") + c;
      s += " (" + ch + ")";
    }
  }
  return s;
}

}  // namespace biotill::cli
