// Rotary-tillage virtual test. The blade turns about the shaft (axis +y
// through the shaft point) and the shaft translates at v along +x; the
// engine's MeshWall superposes the two (mesh_wall.hpp). Torque is the soil's
// torque on the blade about the current shaft axis (MeshWall pivot); the
// drive torque is its opposite along the rotation sense, so a resisting soil
// gives a positive drive torque (docs/tillage.md "Sign conventions").
#include "biotill/tillage/rotary.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "biotill/blades/blade.hpp"
#include "biotill/common/atomic_write.hpp"
#include "biotill/common/csv.hpp"
#include "biotill/common/error.hpp"
#include "biotill/geometry/mesh_io.hpp"

namespace biotill::tillage {

namespace {
constexpr double kPi = 3.14159265358979323846;

std::string mm(double m) {
  std::ostringstream o;
  o.precision(4);
  o << m * 1e3 << " mm";
  return o.str();
}
}  // namespace

Rotation rotation_from_name(const std::string& name) {
  if (name == "forward") return Rotation::forward;
  if (name == "reverse") return Rotation::reverse;
  throw InputError("rotation '" + name + "' is not known (valid: forward, reverse)");
}

std::vector<std::string> dem_blade_settings() { return {"bevel=off", "bend_step=15"}; }

geometry::TriMesh blade_mesh(const std::string& type_or_path, const std::vector<std::string>& settings) {
  const auto types = blades::blade_types();
  if (std::find(types.begin(), types.end(), type_or_path) != types.end()) {
    if (type_or_path == "bionic")
      throw InputError("blade 'bionic' needs claw curves: write it with `biotill blade` and pass the mesh file");
    blades::Params p = blades::blade_params(type_or_path);
    for (const auto& a : settings) p.assign(a);
    return blades::build_blade(type_or_path, p).mesh;
  }
  if (!settings.empty())
    throw InputError("blade '" + type_or_path + "': parameter settings apply to blade types, not to mesh files");
  if (!std::filesystem::exists(type_or_path)) {
    std::string valid;
    for (const auto& t : types) valid += (valid.empty() ? "" : ", ") + t;
    throw InputError("blade '" + type_or_path + "' is neither a mesh file nor a blade type (" + valid + ")");
  }
  return geometry::read_mesh(type_or_path);
}

RotaryResult plan_rotary(const SoilBed& bed, const RotarySpec& s) {
  auto bad = [](const std::string& key, double v, const std::string& what) {
    std::ostringstream o;
    o << "rotary test: " << key << " = " << v << " " << what;
    throw InputError(o.str());
  };
  if (!(s.rpm > 0) || !std::isfinite(s.rpm)) bad("rpm", s.rpm, "must be > 0");
  if (!(s.speed > 0) || !std::isfinite(s.speed)) bad("speed", s.speed, "m/s must be > 0");
  if (s.steady_revolutions < 1) bad("steady_revolutions", s.steady_revolutions, "must be >= 1");
  if (s.sample_every < 1) bad("sample_every", double(s.sample_every), "must be >= 1");
  if (s.entry_margin < 0) bad("entry_margin", s.entry_margin, "m must be >= 0");
  if (s.blade_mm.triangles.empty()) throw InputError("rotary test: blade '" + s.blade_name + "' has no triangles");
  const BinSize& b = bed.size;
  const double surface = b.depth;
  const double rmin = bed.preset.nominal_radius * dem::min_factor(bed.preset.size);
  if (!(s.depth > 0)) bad("depth", s.depth, "m must be > 0");
  if (s.depth > surface - 2 * rmin)
    throw InputError("rotary test: depth " + mm(s.depth) + " is beyond the bin: the soil is " + mm(surface) +
                     " deep and the blade must stay one particle diameter (" + mm(2 * rmin) + ") above the floor");
  const double R = geometry::max_radius_about_y(s.blade_mm) * 1e-3;
  if (R <= s.depth)
    throw InputError("rotary test: blade '" + s.blade_name + "' (rotation radius " + mm(R) +
                     ") does not reach the soil at depth " + mm(s.depth) + " with its shaft above the surface");
  const geometry::Box box = geometry::bounding_box(s.blade_mm);
  const double bw = (box.max[1] - box.min[1]) * 1e-3;
  if (bw > b.width - 4 * rmin)
    throw InputError("rotary test: blade '" + s.blade_name + "' is " + mm(bw) + " wide across the shaft; the bin (" +
                     mm(b.width) + ") must be wider by two particle diameters");

  RotaryResult r;
  const double sign = s.rotation == Rotation::forward ? 1.0 : -1.0;
  r.omega = sign * s.rpm * 2 * kPi / 60;
  const double w = std::abs(r.omega), T = 2 * kPi / w;
  r.radius = R;
  r.shaft_height = surface + R - s.depth;
  r.speed_ratio = R * w / s.speed;
  r.bite_length = s.speed * T;
  if (r.speed_ratio <= 1)
    r.warnings.push_back("speed ratio lambda = R w / v = " + std::to_string(r.speed_ratio) +
                         " <= 1: the tip never moves backward, the blade pushes the soil like a wheel");
  // Start where the blade circle meets the surface a margin before the front
  // wall (x = 0): x0 = -(chord + margin), chord = sqrt(R^2 - (R - h)^2) the
  // half-chord at the surface, so no part of the blade is in the soil at t = 0.
  const double chord = std::sqrt(R * R - (R - s.depth) * (R - s.depth));
  r.start_x = -chord - s.entry_margin;
  // First soil contact of the tip (x = x0 + v t + R cos wt, z = z_s - R sin wt
  // in x >= 0, z <= surface), scanned at T/3600 up to the time the shaft
  // itself reaches the wall plus one revolution.
  const double tmax = (chord + s.entry_margin + R) / s.speed + T;
  r.t_entry = -1;
  for (double t = 0; t <= tmax; t += T / 3600) {
    const double xt = r.start_x + s.speed * t + R * std::cos(r.omega * t);
    const double zt = r.shaft_height - R * std::sin(r.omega * t);
    if (xt >= 0 && zt <= surface) {
      r.t_entry = t;
      break;
    }
  }
  if (r.t_entry < 0) throw NumericalError("rotary test: the blade tip never enters the soil (internal)");
  // The first bite is partial (it starts at the wall): skip it. The window
  // starts half a revolution after the first contact, when the tip is out of
  // the soil, and holds the next steady_revolutions whole bites.
  r.t_steady = r.t_entry + 0.5 * T;
  r.t_end = r.t_steady + s.steady_revolutions * T;
  // The cut front (shaft + half-chord) must stay a diameter inside the back wall.
  const double front_end = r.start_x + s.speed * r.t_end + chord;
  if (front_end > b.length - 2 * rmin) {
    throw InputError("rotary test: bin length " + mm(b.length) + " too short for entry + 1 skipped + " +
                     std::to_string(s.steady_revolutions) + " steady revolution(s) at " + std::to_string(s.rpm) +
                     " rpm and " + std::to_string(s.speed) + " m/s: needs " +
                     mm(front_end + 2 * rmin) + " (bite " + mm(r.bite_length) + " per revolution)");
  }
  // Step: the bed's, capped so the tip moves at most 0.1 r_min per step.
  r.dt = s.dt > 0 ? s.dt : std::min(bed.dt, 0.1 * rmin / (R * w + s.speed));
  r.steps = long(std::ceil(r.t_end / r.dt));
  return r;
}

RotaryResult run_rotary(const SoilBed& bed, const RotarySpec& s) {
  RotaryResult r = plan_rotary(bed, s);
  const BinSize& b = bed.size;
  const geometry::Box box = geometry::bounding_box(s.blade_mm);
  const double sign = r.omega > 0 ? 1.0 : -1.0;

  auto sim = bed_simulation(bed, r.dt, s.threads);
  // Blade mesh in m, turned about the shaft so that its tip (the vertex of
  // largest radius) points forward (+x) at shaft height at t = 0: phase 0 of
  // the kinematics. Tip polar angle psi from -z towards +x (blade frame);
  // rotating by a about +y (x' = x cos a + z sin a, z' = -x sin a + z cos a)
  // adds a to the phase, and the tip's phase is pi/2 - psi.
  double best = -1, psi = 0;
  for (const auto& p : s.blade_mm.vertices) {
    const double rho = p[0] * p[0] + p[2] * p[2];
    if (rho > best) best = rho, psi = std::atan2(p[0], -p[2]);
  }
  const double a = psi - 0.5 * kPi, ca = std::cos(a), sa = std::sin(a);
  std::vector<dem::Vec3> v;
  v.reserve(s.blade_mm.vertices.size());
  const double yc = 0.5 * (box.min[1] + box.max[1]) * 1e-3;
  for (const auto& p : s.blade_mm.vertices) {
    const double x = p[0] * 1e-3, y = p[1] * 1e-3, z = p[2] * 1e-3;
    v.push_back({r.start_x + x * ca + z * sa, 0.5 * b.width + (y - yc), r.shaft_height - x * sa + z * ca});
  }
  dem::MeshWall mesh(std::move(v), s.blade_mm.triangles, bed.preset.tool_material, s.mesh_curvature_cos);
  const double omega = r.omega, vel = s.speed;
  mesh.set_rotation({r.start_x, 0.5 * b.width, r.shaft_height}, {0, 1, 0}, [omega](double) { return omega; });
  mesh.set_translation([vel](double) { return dem::Vec3{vel, 0, 0}; });
  sim->add_mesh(std::move(mesh));
  r.particles = sim->particles().size();
  sim->add_observer(s.sample_every, [&r, sign](const dem::Simulation& sm) {
    const dem::MeshWall& m = sm.mesh(0);
    TorqueSample q;
    q.t = sm.time();
    q.angle = m.rotation_angle();
    q.shaft_x = m.pivot().x;
    const dem::Vec3 f = m.force(), tq = m.torque_about_pivot();
    q.fx = f.x, q.fy = f.y, q.fz = f.z;
    q.torque_y = tq.y;
    q.drive_torque = -sign * tq.y;
    r.series.push_back(q);
  });
  sim->run(r.steps);
  double n = 0;
  for (const auto& q : r.series) {
    if (q.t < r.t_steady) continue;
    n += 1;
    r.mean_drive_torque += q.drive_torque;
    r.mean_fx += q.fx, r.mean_fy += q.fy, r.mean_fz += q.fz;
    r.peak_drive_torque = std::max(r.peak_drive_torque, q.drive_torque);
  }
  if (n == 0) throw NumericalError("rotary test: no samples in the steady window; lower sample_every");
  r.mean_drive_torque /= n, r.mean_fx /= n, r.mean_fy /= n, r.mean_fz /= n;
  r.mean_power = r.mean_drive_torque * std::abs(r.omega);
  return r;
}

void write_rotary(const std::filesystem::path& dir, const RotaryResult& r, const RotarySpec& s, const SoilBed& bed) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError("rotary test: cannot create " + dir.string() + ": " + ec.message());
  std::vector<std::vector<double>> rows;
  for (const auto& q : r.series)
    rows.push_back({q.t, q.angle, q.shaft_x, q.fx, q.fy, q.fz, q.torque_y, q.drive_torque});
  write_numeric_csv(dir / "timeseries.csv",
                    {"t_s", "angle_rad", "shaft_x_m", "Fx_N", "Fy_N", "Fz_N", "Ty_Nm", "drive_torque_Nm"}, rows,
                    {"rotary tillage test, soil preset " + bed.preset.name + " (" + scale_name(bed.preset.scale) + ")",
                     "F: soil on blade (x travel, y shaft, z up); Ty about +y; drive torque > 0 resists rotation"});
  nlohmann::json j;
  j["units"] = "SI (m, s, N, N m, W, rad/s)";
  j["blade"] = s.blade_name;
  j["soil"] = {{"preset", bed.preset.name}, {"scale", scale_name(bed.preset.scale)}, {"particles", r.particles},
               {"bulk_density_kg_m3", bed.bulk_density}, {"key", bed.key}};
  j["rpm"] = s.rpm;
  j["speed_m_s"] = s.speed;
  j["depth_m"] = s.depth;
  j["rotation"] = s.rotation == Rotation::forward ? "forward" : "reverse";
  j["omega_rad_s"] = r.omega;
  j["radius_m"] = r.radius;
  j["shaft_height_m"] = r.shaft_height;
  j["speed_ratio"] = r.speed_ratio;
  j["bite_length_m"] = r.bite_length;
  j["t_entry_s"] = r.t_entry;
  j["t_steady_s"] = r.t_steady;
  j["t_end_s"] = r.t_end;
  j["dt_s"] = r.dt;
  j["steps"] = r.steps;
  j["mean_drive_torque_Nm"] = r.mean_drive_torque;
  j["peak_drive_torque_Nm"] = r.peak_drive_torque;
  j["mean_force_N"] = {r.mean_fx, r.mean_fy, r.mean_fz};
  j["mean_power_W"] = r.mean_power;
  j["warnings"] = r.warnings;
  write_file_atomic(dir / "summary.json", j.dump(2) + "\n");
}

}  // namespace biotill::tillage
