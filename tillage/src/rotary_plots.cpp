// PNG plots of a rotary run (rotary_report.hpp write_rotary_plots).
#include <cmath>

#include "biotill/plot/figure.hpp"
#include "biotill/tillage/rotary_report.hpp"

namespace biotill::tillage {

namespace {
constexpr double kDeg = 180.0 / 3.14159265358979323846;
}

std::vector<std::filesystem::path> write_rotary_plots(const std::filesystem::path& dir, const RotaryReport& rep,
                                                      const RotaryResult& r, const RotarySpec& s) {
  std::vector<std::filesystem::path> out;
  const double w = std::abs(r.omega);
  {
    plot::Figure f;
    f.title = "Drive torque vs shaft angle: " + s.blade_name;
    f.xlabel = "shaft angle from tip forward (deg)";
    f.ylabel = "drive torque (N m)";
    plot::Series raw{{}, {}, "samples in the steady window", plot::Style::Points, plot::Color::Gray, 1.0};
    for (const auto& q : r.series) {
      if (q.t < r.t_steady) continue;
      raw.x.push_back(std::fmod(w * q.t * kDeg, 360.0));
      raw.y.push_back(q.drive_torque);
    }
    plot::Series mean{{}, {}, "bin mean", plot::Style::LinePoints, plot::Color::Blue, 2.0};
    for (const auto& b : rep.torque_angle) {
      mean.x.push_back(0.5 * (b.angle_lo_rad + b.angle_hi_rad) * kDeg);
      mean.y.push_back(b.mean_torque_Nm);
    }
    f.series = {raw, mean};
    f.refs.push_back({false, rep.torque.mean_Nm, "mean", plot::Color::Red});
    f.xmin = 0, f.xmax = 360;
    out.push_back(dir / "torque_vs_angle.png");
    plot::write_png(f, out.back());
  }
  {
    // Seed 002 Fig. 10: the three components against the tip's angle.
    plot::Figure f;
    f.title = "Three-axis resistance vs tip angle (seed 002 convention): " + s.blade_name;
    f.xlabel = "tip angle from the forward horizontal (deg)";
    f.ylabel = "force, steady-window mean per 5 deg (N)";
    const ResistanceShape& sh = rep.shape;
    auto curve = [](const std::vector<AngleBin>& bins, const std::string& label, plot::Color c) {
      plot::Series out{{}, {}, label, plot::Style::Line, c, 2.0};
      for (const auto& b : bins) {
        out.x.push_back(0.5 * (b.angle_lo_rad + b.angle_hi_rad) * kDeg);
        out.y.push_back(b.mean_torque_Nm);
      }
      return out;
    };
    f.series = {curve(sh.f1, "F1 horizontal (along travel)", plot::Color::Blue),
                curve(sh.f2, "F2 vertical (down)", plot::Color::Red),
                curve(sh.f3, "F3 lateral (along shaft)", plot::Color::Green)};
    f.refs.push_back({true, sh.entry_deg, "tip enters", plot::Color::Gray});
    f.refs.push_back({true, 90.0, "deepest", plot::Color::Gray});
    f.refs.push_back({true, sh.exit_deg, "tip leaves", plot::Color::Gray});
    f.xmin = 0, f.xmax = 360;
    out.push_back(dir / "three_axis.png");
    plot::write_png(f, out.back());
  }
  if (!rep.particle_tracks) {
    std::error_code e;
    std::filesystem::remove(dir / "disturbed_profiles.png", e);  // no stale plot of an earlier run
  } else {
    plot::Figure f;
    f.title = "Disturbed soil profiles (seed 000 Fig. 14)";
    f.xlabel = "position along the profile (mm)";
    f.ylabel = "boundary height from the original surface (mm)";
    plot::Series lo{{}, {}, "central longitudinal (u = x)", plot::Style::LinePoints, plot::Color::Blue, 1.5};
    plot::Series cr{{}, {}, "cross-section (u = y)", plot::Style::LinePoints, plot::Color::Orange, 1.5};
    for (std::size_t k = 0; k < rep.longitudinal.u_m.size(); ++k) {
      lo.x.push_back(1e3 * rep.longitudinal.u_m[k]);
      lo.y.push_back(-1e3 * rep.longitudinal.depth_m[k]);
    }
    for (std::size_t k = 0; k < rep.cross_section.u_m.size(); ++k) {
      cr.x.push_back(1e3 * rep.cross_section.u_m[k]);
      cr.y.push_back(-1e3 * rep.cross_section.depth_m[k]);
    }
    f.series = {lo, cr};
    f.refs.push_back({false, -1e3 * s.depth, "tillage depth", plot::Color::Red});
    f.caption.push_back("areas: longitudinal " + std::to_string(rep.longitudinal.area_m2 * 1e4) +
                        " cm^2, cross-section " + std::to_string(rep.cross_section.area_m2 * 1e4) + " cm^2");
    out.push_back(dir / "disturbed_profiles.png");
    plot::write_png(f, out.back());
  }
  return out;
}

}  // namespace biotill::tillage
