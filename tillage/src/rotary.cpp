// Rotary-tillage virtual test. The blade turns about the shaft (axis +y
// through the shaft point) and the shaft translates at v along +x; the
// engine's MeshWall superposes the two (mesh_wall.hpp). Torque is the soil's
// torque on the blade about the current shaft axis (MeshWall pivot); the
// drive torque is its opposite along the rotation sense, so a resisting soil
// gives a positive drive torque (docs/tillage.md "Sign conventions").
#include "biotill/tillage/rotary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "biotill/blades/blade.hpp"
#include "biotill/common/error.hpp"
#include "biotill/tillage/vtk_recorder.hpp"
#include "biotill/geometry/mesh_io.hpp"

namespace biotill::tillage {

namespace {
constexpr double kPi = 3.14159265358979323846;

// The blade frame turned about the shaft so that its tip (the vertex of
// largest radius) points forward (+x) at shaft height: phase 0 of the
// kinematics. Tip polar angle psi from -z towards +x; rotating by a about +y
// (x' = x cos a + z sin a, z' = -x sin a + z cos a) adds a to the phase, and
// the tip's phase is pi/2 - psi. Returns (cos a, sin a).
std::pair<double, double> tip_forward_rotation(const geometry::TriMesh& blade_mm) {
  double best = -1, psi = 0;
  for (const auto& p : blade_mm.vertices) {
    const double rho = p[0] * p[0] + p[2] * p[2];
    if (rho > best) best = rho, psi = std::atan2(p[0], -p[2]);
  }
  const double a = psi - 0.5 * kPi;
  return {std::cos(a), std::sin(a)};
}

std::string mm(double m) {
  std::ostringstream o;
  o.precision(4);
  o << m * 1e3 << " mm";
  return o.str();
}
}  // namespace

namespace detail {

double rotary_front_wall_x(const RotaryResult& r) { return r.start_x - 2 * r.radius - 1.0; }

std::vector<dem::Vec3> rotary_blade_vertices(const RotarySpec& s, const RotaryResult& r, const BinSize& b) {
  // Blade mesh in m, tip forward at shaft height at t = 0 (phase 0).
  const geometry::Box box = geometry::bounding_box(s.blade_mm);
  const auto [ca, sa] = tip_forward_rotation(s.blade_mm);
  std::vector<dem::Vec3> v;
  v.reserve(s.blade_mm.vertices.size());
  const double yc = 0.5 * (box.min[1] + box.max[1]) * 1e-3;
  for (const auto& p : s.blade_mm.vertices) {
    const double x = p[0] * 1e-3, y = p[1] * 1e-3, z = p[2] * 1e-3;
    v.push_back({r.start_x + x * ca + z * sa, 0.5 * b.width + (y - yc), r.shaft_height - x * sa + z * ca});
  }
  return v;
}

void rotary_zone(SoilTrack& tr, const RotarySpec& s, const RotaryResult& r, const SoilBed& bed) {
  const geometry::Box box = geometry::bounding_box(s.blade_mm);
  const BinSize& b = bed.size;
  const double rnom = bed.preset.nominal_radius;
  const double half_w = 0.5 * (box.max[1] - box.min[1]) * 1e-3 + 2 * rnom;
  tr.zone_lo = {r.cut_x_lo, 0.5 * b.width - half_w, b.depth - s.depth};
  tr.zone_hi = {r.cut_x_hi, 0.5 * b.width + half_w, b.depth};
}

void rotary_window_means(RotaryResult& r) {
  double n = 0;
  for (const auto& q : r.series) {
    if (q.t < r.t_steady || q.t > r.t_end) continue;  // the window of torque_stats
    n += 1;
    r.mean_drive_torque += q.drive_torque;
    r.mean_fx += q.fx, r.mean_fy += q.fy, r.mean_fz += q.fz;
    r.peak_drive_torque = std::max(r.peak_drive_torque, q.drive_torque);
  }
  if (n == 0) throw NumericalError("rotary test: no samples in the steady window; lower sample_every");
  r.mean_drive_torque /= n, r.mean_fx /= n, r.mean_fy /= n, r.mean_fz /= n;
  r.mean_power = r.mean_drive_torque * std::abs(r.omega);
}

}  // namespace detail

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
  if (!std::filesystem::exists(type_or_path)) {
    std::string valid;
    for (const auto& t : types) valid += (valid.empty() ? "" : ", ") + t;
    throw InputError("blade '" + type_or_path + "' is neither a mesh file nor a blade type (" + valid + ")");
  }
  if (!settings.empty())
    throw InputError("blade '" + type_or_path + "': parameter settings apply to blade types, not to mesh files");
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
  // Start so that the tip's first deepest point (straight below the shaft,
  // at t_d0 = pi/(2w) forward or 3 pi/(2w) reverse) lies `entry_margin`
  // inside the front wall (x = 0): x0 = margin - v t_d0. At t = 0 the blade
  // points forward at shaft height, above the surface (R > h). The first bite
  // then cuts a wedge from the wall to its trochoid and the next bite is the
  // first whole one (its slice lies between two trochoids in the soil): the
  // first revolution is skipped, none is wasted outside the bin.
  const double chord = std::sqrt(R * R - (R - s.depth) * (R - s.depth));
  const double t_d0 = (s.rotation == Rotation::forward ? 0.5 : 1.5) * kPi / w;
  r.start_x = s.entry_margin - s.speed * t_d0;
  // First soil contact of the blade: the first time any vertex (turned by
  // the shaft angle w t, x = x0 + v t + x' cos wt + z' sin wt, z = z_s - x'
  // sin wt + z' cos wt) is in x >= 0, z <= surface; scanned at T/720 up to
  // the time the shaft itself reaches the wall plus two revolutions.
  const double tmax = (R - r.start_x) / s.speed + 2 * T;
  const auto [ca, sa] = tip_forward_rotation(s.blade_mm);
  std::vector<std::pair<double, double>> xz;
  xz.reserve(s.blade_mm.vertices.size());
  for (const auto& p : s.blade_mm.vertices)
    xz.push_back({(p[0] * ca + p[2] * sa) * 1e-3, (-p[0] * sa + p[2] * ca) * 1e-3});
  r.t_entry = -1;
  for (double t = 0; t <= tmax && r.t_entry < 0; t += T / 720) {
    const double c = std::cos(r.omega * t), sn = std::sin(r.omega * t), xs = r.start_x + s.speed * t;
    for (const auto& [x, z] : xz)
      if (xs + x * c + z * sn >= 0 && r.shaft_height - x * sn + z * c <= surface) {
        r.t_entry = t;
        break;
      }
  }
  if (r.t_entry < 0) throw NumericalError("rotary test: the blade never enters the soil (internal)");
  // Steady window. A bite's fresh slice lies between the previous trochoid
  // and its own; where the previous trochoid does not reach the bottom inside
  // the bin the bite is partial. The first steady bite follows the first
  // revolution whose deepest point (shaft x, tip straight down) lies inside
  // the bin (with the start above: the first revolution); the
  // window starts when the tip leaves the soil after that deepest point (the
  // tip is out of the soil at both window edges) and holds
  // steady_revolutions whole bites.
  const double dts = T / 3600;
  auto tip_z = [&](double t) { return r.shaft_height - R * std::sin(r.omega * t); };
  double t_deep = -1;
  r.t_steady = -1;
  for (double t = dts; t <= tmax + 4 * T + b.length / s.speed; t += dts) {
    const double z0 = tip_z(t - dts), z1 = tip_z(t), z2 = tip_z(t + dts);
    if (t_deep < 0 && z1 <= z0 && z1 < z2 && r.start_x + s.speed * t >= -1e-12) t_deep = t;
    if (t_deep >= 0 && z1 <= surface && z2 > surface) {
      r.t_steady = t + dts;
      break;
    }
  }
  if (r.t_steady < 0) throw NumericalError("rotary test: no steady bite found (internal)");
  r.t_end = r.t_steady + s.steady_revolutions * T;
  // The cut front (shaft + half-chord) must stay a diameter inside the back wall.
  const double front_end = r.start_x + s.speed * r.t_end + chord;
  if (front_end > b.length - 2 * rmin) {
    throw InputError("rotary test: bin length " + mm(b.length) + " too short for entry + 1 skipped + " +
                     std::to_string(s.steady_revolutions) + " steady revolution(s) at " + std::to_string(s.rpm) +
                     " rpm and " + std::to_string(s.speed) + " m/s: needs " +
                     mm(front_end + 2 * rmin) + " (bite " + mm(r.bite_length) + " per revolution)");
  }
  // The soil cut in the window: the tip path below the surface in the bin.
  r.cut_x_lo = b.length, r.cut_x_hi = 0;
  for (double t = r.t_steady; t <= r.t_end; t += T / 3600) {
    const double xt = r.start_x + s.speed * t + R * std::cos(r.omega * t);
    const double zt = r.shaft_height - R * std::sin(r.omega * t);
    if (zt < surface && xt >= 0 && xt <= b.length) r.cut_x_lo = std::min(r.cut_x_lo, xt), r.cut_x_hi = std::max(r.cut_x_hi, xt);
  }
  if (r.cut_x_hi <= r.cut_x_lo) throw NumericalError("rotary test: the tip does not cut the soil in the steady window (internal)");
  // Step: the bed's, capped so the tip moves at most 0.1 r_min per step.
  r.dt = s.dt > 0 ? s.dt : std::min(bed.dt, 0.1 * rmin / (R * w + s.speed));
  r.steps = long(std::ceil(r.t_end / r.dt));
  return r;
}

namespace {

// Per-particle tracking for the disturbance metrics (RotaryResult::soil),
// indexed by engine id = bed index (bed_simulation).
void init_track(SoilTrack& tr, const dem::Simulation& sim, const SoilBed& bed) {
  const auto& p = sim.particles();
  const std::size_t n = bed.particles.size();
  tr.x0.assign(n, {});
  tr.mass.assign(n, 0);
  tr.radius.assign(n, 0);
  tr.material.assign(n, 0);
  tr.max_speed.assign(n, 0);
  double rmax = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto id = std::size_t(p.id[i]);
    tr.x0[id] = p.x[i];
    tr.mass[id] = p.mass[i];
    tr.radius[id] = p.radius[i];
    tr.material[id] = p.type[i];
    rmax = std::max(rmax, p.radius[i]);
  }
  tr.x_peak = tr.x0;
  tr.throw_plane_z = bed.size.depth + rmax;
}

void sample_track(SoilTrack& tr, const dem::Simulation& sim, bool in_contact, bool in_window, double& zone_sum,
                  double& zone_n, long& zone_samples) {
  const auto& p = sim.particles();
  double sum = 0;
  std::size_t inside = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto id = std::size_t(p.id[i]);
    const double sp = norm(p.v[i]);
    // From the first contact on: a cached bed restarts without contact
    // history and jolts briefly (KE ~0.2 J for 13 k quick particles).
    if (in_contact) tr.max_speed[id] = std::max(tr.max_speed[id], sp);
    if (p.x[i].z > tr.x_peak[id].z) tr.x_peak[id] = p.x[i];
    if (!in_window) continue;
    const dem::Vec3& x = p.x[i];
    if (x.x >= tr.zone_lo.x && x.x <= tr.zone_hi.x && x.y >= tr.zone_lo.y && x.y <= tr.zone_hi.y &&
        x.z >= tr.zone_lo.z && x.z <= tr.zone_hi.z) {
      sum += sp;
      ++inside;
      tr.zone_max_speed = std::max(tr.zone_max_speed, sp);
    }
  }
  if (in_window && inside > 0) {
    zone_sum += sum / double(inside);
    zone_n += double(inside);
    ++zone_samples;
  }
}

void finish_track(SoilTrack& tr, const dem::Simulation& sim) {
  const auto& p = sim.particles();
  tr.x_final.assign(tr.x0.size(), {});
  tr.v_final.assign(tr.x0.size(), {});
  for (std::size_t i = 0; i < p.size(); ++i) {
    tr.x_final[std::size_t(p.id[i])] = p.x[i];
    tr.v_final[std::size_t(p.id[i])] = p.v[i];
  }
  for (const auto& b : sim.bonds()) {
    tr.bond_ids.push_back({b.a, b.b});
    tr.bond_intact.push_back(b.state.broken ? 0 : 1);
  }
}

}  // namespace

RotaryResult run_rotary(const SoilBed& bed, const RotarySpec& s) {
  RotaryResult r = plan_rotary(bed, s);
  const BinSize& b = bed.size;
  const double sign = r.omega > 0 ? 1.0 : -1.0;
  const auto wall0 = std::chrono::steady_clock::now();

  auto sim = bed_simulation(bed, r.dt, s.threads, s.wall_slots);
  // No front wall: the blade enters the bin through it, and a wall there
  // pinches soil against the blade wherever the blade sweeps back across
  // x = 0 (the first revolutions' back sweep, soil thrown against the wall
  // face above the surface): 6 kN spikes in the stiff sandy-loam-stones soil.
  // The plane is moved far behind the start (the bed's front face is free).
  for (std::size_t k = 0; k < sim->num_planes(); ++k) {
    dem::PlaneWall& pl = sim->plane(int(k));
    if (pl.normal.x > 0.999 && std::abs(pl.point.x) < 1e-12) pl.point.x = detail::rotary_front_wall_x(r);
  }
  dem::MeshWall mesh(detail::rotary_blade_vertices(s, r, b), s.blade_mm.triangles, bed.preset.tool_material, s.mesh_curvature_cos);
  const double omega = r.omega, vel = s.speed;
  mesh.set_rotation({r.start_x, 0.5 * b.width, r.shaft_height}, {0, 1, 0}, [omega](double) { return omega; });
  mesh.set_translation([vel](double) { return dem::Vec3{vel, 0, 0}; });
  if (!(s.wear_constant >= 0)) throw InputError("rotary test: wear_constant must be >= 0 (1/Pa)");
  mesh.track_loads(s.wear_constant);
  sim->add_mesh(std::move(mesh));
  r.particles = sim->particles().size();

  // Disturbance-intensity zone: the furrow stretch cut in the steady window.
  SoilTrack& tr = r.soil;
  init_track(tr, *sim, bed);
  detail::rotary_zone(tr, s, r, bed);
  double zone_sum = 0, zone_n = 0;
  long zone_samples = 0;

  sim->add_observer(s.sample_every, [&, sign](const dem::Simulation& sm) {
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
    sample_track(tr, sm, q.t >= r.t_entry, q.t >= r.t_steady, zone_sum, zone_n, zone_samples);
  });
  VtkRecorder vtk(s.vtk_dir, s.vtk_every > 0 ? double(s.vtk_every) * r.dt : 0.0, {"blade"});
  vtk.attach(*sim);
  // In chunks of about a wall second for the progress callback.
  long done = 0, chunk = std::max<long>(1, std::min<long>(r.steps, 20));
  while (done < r.steps) {
    const long n = std::min(chunk, r.steps - done);
    const auto c0 = std::chrono::steady_clock::now();
    sim->run(n);
    done += n;
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (secs < 0.5) chunk *= 2;
    if (s.progress) {
      dem::RunProgress pr;
      pr.step = done, pr.total_steps = r.steps, pr.sim_time_s = sim->time();
      pr.particle_steps_per_s = double(r.particles) * double(n) / std::max(secs, 1e-9);
      pr.eta_s = total / double(done) * double(r.steps - done);
      s.progress(pr);
    }
  }
  finish_track(tr, *sim);
  if (zone_samples > 0) tr.zone_mean_speed = zone_sum / double(zone_samples);
  tr.zone_mean_particles = zone_samples > 0 ? zone_n / double(zone_samples) : 0;
  const dem::MeshWall& m = sim->mesh(0);
  r.triangle_wear_m3.resize(m.loads().size());
  for (std::size_t t = 0; t < r.triangle_wear_m3.size(); ++t) r.triangle_wear_m3[t] = m.loads().wear_volume(int(t));
  vtk.finish();
  r.vtk_frames = vtk.frames();
  detail::rotary_window_means(r);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace biotill::tillage
