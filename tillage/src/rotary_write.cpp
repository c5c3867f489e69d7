// Rotary-run outputs (rotary.hpp write_rotary): CSVs with units in their
// headers, summary.json with every metric and its unit, PNG plots.
#include <system_error>

#include "biotill/common/csv.hpp"
#include "biotill/common/error.hpp"
#include "biotill/tillage/rotary.hpp"
#include "biotill/tillage/rotary_report.hpp"

namespace biotill::tillage {

std::vector<std::filesystem::path> write_rotary(const std::filesystem::path& dir, const RotaryResult& r,
                                                const RotarySpec& s, const SoilBed& bed) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError("rotary test: cannot create " + dir.string() + ": " + ec.message());
  const RotaryReport rep = report_rotary(r, s, bed);
  const std::string what = "rotary tillage test, blade " + s.blade_name + ", soil preset " + bed.preset.name + " (" +
                           scale_name(bed.preset.scale) + ")";
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < r.series.size(); ++k) {
    const auto& q = r.series[k];
    rows.push_back({q.t, q.angle, q.shaft_x, q.fx, q.fy, q.fz, q.torque_y, q.drive_torque,
                    q.drive_torque / s.blade_count, rep.three_axis_series.horizontal_N[k],
                    rep.three_axis_series.vertical_N[k], rep.three_axis_series.lateral_N[k]});
  }
  write_numeric_csv(dir / "timeseries.csv",
                    {"t_s", "angle_rad", "shaft_x_m", "Fx_N", "Fy_N", "Fz_N", "Ty_Nm", "drive_torque_Nm",
                     "torque_per_blade_Nm", "F1_horizontal_N", "F2_vertical_N", "F3_lateral_N"},
                    rows,
                    {what,
                     "F: soil on blade (x travel, y shaft, z up); Ty about +y; drive torque > 0 resists rotation",
                     "F1 = F.x (along travel), F2 = -F.z (down), F3 = F.y (along the shaft): seed 002 convention"});
  rows.clear();
  for (const auto& b : rep.torque_angle) rows.push_back({b.angle_lo_rad, b.angle_hi_rad, b.mean_torque_Nm, double(b.samples)});
  write_numeric_csv(dir / "torque_vs_angle.csv", {"angle_lo_rad", "angle_hi_rad", "mean_drive_torque_Nm", "samples"},
                    rows, {what, "angle 0: blade tip forward at shaft height; steady window only"});
  // Outputs the run could not provide are left out (and named in
  // summary.json "notes"); a stale one from an earlier run in dir goes.
  auto drop = [&](const char* f) {
    std::error_code e;
    std::filesystem::remove(dir / f, e);
  };
  if (rep.particle_tracks) {
    rows.clear();
    for (int p = 0; p < 2; ++p) {
      const DisturbedProfile& d = p == 0 ? rep.longitudinal : rep.cross_section;
      for (std::size_t k = 0; k < d.u_m.size(); ++k) rows.push_back({double(p), d.u_m[k], d.depth_m[k]});
    }
    write_numeric_csv(dir / "disturbed_profiles.csv", {"profile", "u_m", "depth_m"}, rows,
                      {what, "profile 0: central longitudinal (u = x at y = W/2), 1: cross-section (u = y)",
                       "depth: deepest disturbed particle centre below the original surface (seed 000 Fig. 15)"});
  } else {
    drop("disturbed_profiles.csv");
  }
  if (rep.wear_tracked) {
    rows.clear();
    for (std::size_t t = 0; t < r.triangle_wear_m3.size(); ++t)
      rows.push_back({double(t), double(parse_region(rep.triangle_region.at(t))), r.triangle_wear_m3[t]});
    write_numeric_csv(dir / "blade_wear.csv", {"triangle", "region", "wear_m3"}, rows,
                      {what, "region 0 side cutting edge, 1 bending zone, 2 sidelong edge, 3 body (seed 002)",
                       "Archard wear volume per blade triangle over the run, m^3"});
  } else {
    drop("blade_wear.csv");
  }
  rotary_summary(rep, r, s, bed).write(dir / "summary.json");
  return write_rotary_plots(dir, rep, r, s);
}

}  // namespace biotill::tillage
