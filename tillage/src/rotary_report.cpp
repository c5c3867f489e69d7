// Rotary-run metrics (rotary_report.hpp): the pure metric functions of
// tillage/ applied to the run's time series and particle tracks.
#include "biotill/tillage/rotary_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "biotill/common/error.hpp"
#include "biotill/tillage/blade_regions.hpp"

namespace biotill::tillage {

namespace {

std::optional<MixingIndex> tilled_mixing(const SoilTrack& tr, const RotaryResult& r, const RotarySpec& spec,
                                         const SoilBed& bed, int zones, std::vector<std::string>& notes) {
  const double top = bed.size.depth, bottom = top - spec.depth;
  std::vector<dem::Vec3> pos;
  std::vector<int> type;
  double zmax = top;
  for (std::size_t i = 0; i < tr.x0.size(); ++i) {
    const dem::Vec3& x = tr.x0[i];
    if (x.x < tr.zone_lo.x || x.x > tr.zone_hi.x || x.y < tr.zone_lo.y || x.y > tr.zone_hi.y || x.z < bottom ||
        x.z > top)
      continue;
    const int k = std::min(zones - 1, int((x.z - bottom) / (top - bottom) * zones));
    pos.push_back(tr.x_final[i]);
    type.push_back(k);
    zmax = std::max(zmax, tr.x_final[i].z);
  }
  std::vector<double> edges;
  for (int k = 0; k <= zones; ++k) edges.push_back(bottom + (top - bottom) * k / zones);
  edges.back() = zmax + 1e-9;  // thrown soil counts in the top sub-domain
  try {
    return mixing_index(pos, type, std::size_t(zones), edges);
  } catch (const InputError& e) {
    notes.push_back(std::string("mixing index not computed: ") + e.what());
    (void)r;
    return std::nullopt;
  }
}

constexpr double kDeg = 180.0 / 3.14159265358979323846;

double centre_deg(const AngleBin& b) { return 0.5 * (b.angle_lo_rad + b.angle_hi_rad) * kDeg; }

ResistanceShape resistance_shape(const std::vector<double>& t, const ThreeAxisResistance& f, double rpm,
                                 TimeWindow w, std::size_t bins, double radius, double depth) {
  ResistanceShape s;
  s.f1 = torque_vs_angle(t, f.horizontal_N, rpm, w, bins);
  s.f2 = torque_vs_angle(t, f.vertical_N, rpm, w, bins);
  s.f3 = torque_vs_angle(t, f.lateral_N, rpm, w, bins);
  s.entry_deg = std::asin(std::clamp((radius - depth) / radius, -1.0, 1.0)) * kDeg;
  s.exit_deg = 180 - s.entry_deg;
  for (std::size_t k = 0; k < s.f1.size(); ++k) {
    if (k == 0 || s.f1[k].mean_torque_Nm > s.f1_peak_N) s.f1_peak_N = s.f1[k].mean_torque_Nm, s.f1_peak_deg = centre_deg(s.f1[k]);
    if (k == 0 || s.f2[k].mean_torque_Nm < s.f2_min_N) s.f2_min_N = s.f2[k].mean_torque_Nm, s.f2_min_deg = centre_deg(s.f2[k]);
    if (k == 0 || s.f2[k].mean_torque_Nm > s.f2_max_N) s.f2_max_N = s.f2[k].mean_torque_Nm, s.f2_max_deg = centre_deg(s.f2[k]);
    if (k == 0 || std::abs(s.f3[k].mean_torque_Nm) > s.f3_peak_abs_N)
      s.f3_peak_abs_N = std::abs(s.f3[k].mean_torque_Nm), s.f3_peak_deg = centre_deg(s.f3[k]);
  }
  return s;
}

}  // namespace

RotaryReport report_rotary(const RotaryResult& r, const RotarySpec& spec, const SoilBed& bed,
                           const RotaryReportOptions& opt) {
  if (r.series.empty()) throw InputError("rotary report: the run has no samples");
  if (opt.mixing_zones < 2) throw InputError("rotary report: mixing_zones must be >= 2");
  if (spec.blade_count < 1 || spec.blades_per_flange < 1)
    throw InputError("rotary report: blade_count and blades_per_flange must be >= 1");
  RotaryReport rep;
  std::vector<double> t, tq, tq1;
  std::vector<dem::Vec3> f;
  for (const auto& q : r.series) {
    t.push_back(q.t);
    tq.push_back(q.drive_torque);
    tq1.push_back(q.drive_torque / spec.blade_count);
    f.push_back({q.fx, q.fy, q.fz});
  }
  const TimeWindow w{r.t_steady, r.t_end};
  rep.torque = torque_stats(t, tq, w);
  rep.torque_per_blade = torque_stats(t, tq1, w);
  const std::size_t bins = std::max<std::size_t>(4, std::min(opt.angle_bins, rep.torque.samples / 3));
  // theta0: the tip points forward at shaft height at t = 0 (rotary.hpp).
  rep.torque_angle = torque_vs_angle(t, tq, spec.rpm, w, bins, 0.0);
  rep.kinematics = rotor_kinematics(r.radius, spec.rpm, spec.speed, spec.blades_per_flange);
  const ResistanceFrame frame;  // forward +x, up +z, along the shaft +y
  rep.three_axis = three_axis_stats(t, f, frame, w);
  rep.three_axis_series = three_axis_resistance(f, frame);
  // The shape bins are for one blade's phase: the angle is the tip's (a
  // roller's blades have other phases, their curves overlap).
  const std::size_t sbins = std::max<std::size_t>(8, std::min(opt.shape_bins, rep.torque.samples / 3));
  rep.shape = resistance_shape(t, rep.three_axis_series, spec.rpm, w, sbins, r.radius, spec.depth);
  rep.power_W = shaft_power_W(spec.rpm, rep.torque.mean_Nm);
  const geometry::Box box = geometry::bounding_box(spec.blade_mm);
  rep.tilled_width_m = (box.max[1] - box.min[1]) * 1e-3;
  rep.specific_energy_J_m3 = specific_energy_J_per_m3(rep.power_W, spec.speed, rep.tilled_width_m * spec.depth);

  const SoilTrack& tr = r.soil;
  rep.particle_tracks = r.particle_tracks;
  rep.triangle_region = classify_blade_regions(spec.blade_mm);
  rep.wear_tracked = r.triangle_wear_m3.size() == rep.triangle_region.size();
  if (!r.particle_tracks) {
    // Only the start and end positions (another engine): the mixing index.
    if (tr.x_final.size() == tr.x0.size()) rep.mixing = tilled_mixing(tr, r, spec, bed, opt.mixing_zones, rep.notes);
    return rep;
  }
  const double rnom = bed.preset.nominal_radius;
  std::vector<dem::Vec3> vmax(tr.max_speed.size());
  for (std::size_t i = 0; i < vmax.size(); ++i) vmax[i] = {tr.max_speed[i], 0, 0};
  const auto flags = disturbed_flags(tr.x0, tr.x_final, vmax, {opt.disturbed_speed_m_s, opt.displacement_radii * rnom});
  ProfileSpec lp;
  lp.along_axis = 0;
  lp.slab_center_m = 0.5 * bed.size.width;
  lp.slab_half_thickness_m = opt.slab_radii * rnom;
  lp.u_min_m = 0, lp.u_max_m = bed.size.length;
  lp.bins = std::max<std::size_t>(2, std::size_t(std::lround(bed.size.length / (2 * rnom))));
  lp.surface_z_m = bed.size.depth;
  rep.longitudinal = disturbed_profile(tr.x0, flags, lp);
  ProfileSpec cp = lp;
  cp.along_axis = 1;
  rep.cross_section_x_m = 0.5 * (tr.zone_lo.x + tr.zone_hi.x);
  cp.slab_center_m = rep.cross_section_x_m;
  cp.u_max_m = bed.size.width;
  cp.bins = std::max<std::size_t>(2, std::size_t(std::lround(bed.size.width / (2 * rnom))));
  rep.cross_section = disturbed_profile(tr.x0, flags, cp);
  rep.thrown = soil_thrown({tr.x0, tr.x_peak, tr.x_final}, tr.mass, Plane{{0, 0, tr.throw_plane_z}, {0, 0, 1}});
  rep.intensity.mean_speed_m_s = tr.zone_mean_speed;
  rep.intensity.max_speed_m_s = tr.zone_max_speed;
  rep.intensity.particles_in_zone = std::size_t(std::lround(tr.zone_mean_particles));
  rep.mixing = tilled_mixing(tr, r, spec, bed, opt.mixing_zones, rep.notes);
  if (!tr.bond_ids.empty()) {
    std::vector<std::int64_t> ids(tr.x0.size());
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = std::int64_t(i);
    std::vector<BondLink> links;
    for (std::size_t k = 0; k < tr.bond_ids.size(); ++k)
      links.push_back({tr.bond_ids[k][0], tr.bond_ids[k][1], tr.bond_intact[k] != 0});
    rep.fragmentation = fragmentation(ids, tr.x_final, tr.radius, tr.mass, links);
  }
  if (rep.wear_tracked)
    rep.wear = wear_by_region(r.triangle_wear_m3, rep.triangle_region);
  else
    rep.notes.push_back("wear per region not computed: the run tracked no per-triangle wear");
  return rep;
}

Summary rotary_summary(const RotaryReport& rep, const RotaryResult& r, const RotarySpec& s, const SoilBed& bed) {
  Summary sum;
  nlohmann::ordered_json setup;
  setup["units"] = "SI (m, s, kg, N, N.m, W, J/m^3, rad); blade mesh input in mm";
  setup["blade"] = s.blade_name;
  setup["blade_count"] = s.blade_count;
  setup["blades_per_flange"] = s.blades_per_flange;
  setup["soil"] = {{"preset", bed.preset.name}, {"scale", scale_name(bed.preset.scale)},
                   {"particles", r.particles}, {"bin_m", {bed.size.length, bed.size.width, bed.size.depth}},
                   {"bulk_density_kg_m3", bed.bulk_density}, {"bed_key", bed.key}};
  setup["rpm"] = s.rpm;
  setup["speed_m_s"] = s.speed;
  setup["depth_m"] = s.depth;
  setup["rotation"] = s.rotation == Rotation::forward ? "forward" : "reverse";
  setup["radius_m"] = r.radius;
  setup["shaft_height_m"] = r.shaft_height;
  setup["start_x_m"] = r.start_x;
  setup["t_entry_s"] = r.t_entry;
  setup["steady_window_s"] = {r.t_steady, r.t_end};
  setup["cut_x_m"] = {r.cut_x_lo, r.cut_x_hi};
  setup["dt_s"] = r.dt;
  setup["steps"] = r.steps;
  setup["wear_constant_1_Pa"] = s.wear_constant;
  setup["wall_s"] = r.wall_s;
  sum.set_setup(setup);
  add_metric(sum, "drive_torque", rep.torque);
  add_metric(sum, "torque_per_blade", rep.torque_per_blade);
  add_metric(sum, "torque_vs_angle", rep.torque_angle);
  add_metric(sum, "kinematics", rep.kinematics);
  add_metric(sum, "resistance", rep.three_axis);
  const ResistanceShape& sh = rep.shape;
  sum.add("resistance_shape_entry_angle", sh.entry_deg, "deg");
  sum.add("resistance_shape_exit_angle", sh.exit_deg, "deg");
  sum.add("resistance_shape_F1_peak", sh.f1_peak_N, "N");
  sum.add("resistance_shape_F1_peak_angle", sh.f1_peak_deg, "deg");
  sum.add("resistance_shape_F2_min", sh.f2_min_N, "N");
  sum.add("resistance_shape_F2_min_angle", sh.f2_min_deg, "deg");
  sum.add("resistance_shape_F2_max", sh.f2_max_N, "N");
  sum.add("resistance_shape_F2_max_angle", sh.f2_max_deg, "deg");
  sum.add("resistance_shape_F3_peak_abs", sh.f3_peak_abs_N, "N");
  sum.add("resistance_shape_F3_peak_angle", sh.f3_peak_deg, "deg");
  sum.add("power", rep.power_W, "W");
  sum.add("tilled_width", rep.tilled_width_m, "m");
  sum.add("specific_energy", rep.specific_energy_J_m3, "J/m^3");
  if (rep.particle_tracks) {
    add_metric(sum, "disturbed_longitudinal", rep.longitudinal);
    add_metric(sum, "disturbed_cross_section", rep.cross_section);
    sum.add("disturbed_cross_section_x", rep.cross_section_x_m, "m");
    add_metric(sum, "soil_thrown", rep.thrown);
    sum.add("soil_thrown_plane_z", r.soil.throw_plane_z, "m");
    add_metric(sum, "disturbance", rep.intensity);
  }
  if (rep.mixing) add_metric(sum, "mixing", *rep.mixing);
  if (rep.fragmentation) add_metric(sum, "fragmentation", *rep.fragmentation);
  if (rep.wear_tracked && (rep.wear.total_m3 > 0 || !rep.triangle_region.empty())) add_metric(sum, "wear", rep.wear);
  for (const auto& w : r.warnings) sum.add_warning(w);
  for (const auto& n : rep.notes) sum.add_warning(n);
  sum.set_engine(r.engine, r.engine_notes);
  return sum;
}

}  // namespace biotill::tillage
