// Rotary test on LIGGGHTS 3.8 (rotary_liggghts.hpp): run_rotary's set-up as
// a deck, exported and run by dem/liggghts_run, read back into a RotaryResult.
// The deck repeats run_rotary step by step (same helpers for the blade pose,
// the front plane and the zone), so both engines start from the same bed,
// blade, motion, dt and sampling.
#include "biotill/tillage/rotary_liggghts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "biotill/common/csv.hpp"
#include "biotill/common/error.hpp"
#include "biotill/dem/liggghts_export.hpp"
#include "biotill/dem/liggghts_run.hpp"

namespace biotill::tillage {

namespace fs = std::filesystem;

dem::Deck rotary_deck(const SoilBed& bed, const RotarySpec& spec, const RotaryResult& plan) {
  const SoilPreset& p = bed.preset;
  const BinSize& b = bed.size;
  dem::Deck d;
  d.path = "rotary test (blade " + spec.blade_name + ", soil " + p.name + ")";
  d.duration_s = double(plan.steps) * plan.dt;
  d.threads = spec.threads;
  d.dt_s = plan.dt;
  d.wall_slots = spec.wall_slots;
  d.outputs.timeseries_interval_s = double(spec.sample_every) * plan.dt;
  d.outputs.particles_csv = true;  // final positions: the mixing index
  d.materials = p.materials;
  const dem::ContactTable table = contact_table(p);
  const int nm = int(p.materials.size());
  for (int a = 0; a < nm; ++a)
    for (int c = a; c < nm; ++c) d.contacts.push_back({p.materials[a].name, p.materials[c].name, table.spec(a, c)});
  const std::string tool = p.materials.at(p.tool_material).name;

  // Particles in bed order (engine id = bed index): one insertion per run of
  // equal material; a soil material without particles gets an empty one.
  std::vector<bool> seen(nm, false);
  for (int k = 0; k < nm; ++k)
    if (k != p.tool_material) d.templates.push_back({p.materials[k].name, p.materials[k].name, p.nominal_radius, {}, {}});
  for (const auto& q : bed.particles) {
    if (d.insertions.empty() || d.insertions.back().template_name != p.materials.at(q.material).name) {
      dem::DeckInsertion ins;
      ins.template_name = p.materials.at(q.material).name;
      ins.file = "bed " + bed.key;
      d.insertions.push_back(ins);
      seen[q.material] = true;
    }
    dem::DeckInsertion& ins = d.insertions.back();
    ins.file_x.push_back(q.x);
    ins.file_radius.push_back(q.radius);
    ins.file_v.push_back({});
    ins.file_w.push_back({});
  }
  for (int k = 0; k < nm; ++k)
    if (k != p.tool_material && !seen[k]) {
      dem::DeckInsertion ins;
      ins.template_name = p.materials[k].name;
      ins.file = "bed " + bed.key;
      d.insertions.push_back(ins);
    }
  if (p.bond)  // as bed_simulation (refused by the export: LIGGGHTS has no bonds)
    for (const auto& L : p.layers)
      if (L.bonded)
        d.bonds.push_back({p.materials[L.material].name, p.materials[L.material].name, *p.bond, 0.1 * p.nominal_radius});

  // Floor and four sides in make_sim's order, the front one moved away as in run_rotary.
  auto plane = [&](dem::Vec3 at, dem::Vec3 n) {
    dem::DeckWall w;
    w.kind = dem::DeckWall::Kind::plane;
    w.point = at, w.normal = n, w.material = tool;
    d.walls.push_back(w);
  };
  plane({0, 0, 0}, {0, 0, 1});
  plane({detail::rotary_front_wall_x(plan), 0, 0}, {1, 0, 0});
  plane({b.length, 0, 0}, {-1, 0, 0});
  plane({0, 0, 0}, {0, 1, 0});
  plane({0, b.width, 0}, {0, -1, 0});

  dem::DeckMesh m;
  m.file = "blade";
  m.material = tool;
  m.unit_to_m = 1;
  m.vertices = detail::rotary_blade_vertices(spec, plan, b);
  m.triangles = spec.blade_mm.triangles;
  m.rotates = true;
  m.rotation_point = {plan.start_x, 0.5 * b.width, plan.shaft_height};
  m.rotation_axis = {0, 1, 0};
  m.omega_rad_s = plan.omega;
  m.velocity = {spec.speed, 0, 0};
  m.curvature_cos = spec.mesh_curvature_cos;
  d.meshes.push_back(std::move(m));
  return d;
}

void check_rotary_liggghts(const SoilBed& bed, const RotarySpec& spec) {
  dem::liggghts_model(rotary_deck(bed, spec, plan_rotary(bed, spec)));
}

RotaryResult run_rotary_liggghts(const SoilBed& bed, const RotarySpec& spec, const fs::path& out_dir,
                                 const RotaryLiggghtsOptions& opt) {
  RotaryResult r = plan_rotary(bed, spec);
  const dem::Deck deck = rotary_deck(bed, spec, r);
  dem::LiggghtsRunOptions lo;
  lo.np = opt.np;
  lo.liggghts = opt.liggghts;
  lo.mpirun = opt.mpirun;
  lo.mesh_names = {"blade"};
  lo.particles_csv = true;
  // Room above the bin for thrown soil (LIGGGHTS drops a particle leaving its
  // box; the bundled run has none): the ballistic height of 1.5 x the tip
  // speed, h = (1.5 (R w + v))^2 / (2 g), above the surface.
  const double vmax = 1.5 * (r.radius * std::abs(r.omega) + spec.speed);
  lo.include_box = std::array<dem::Vec3, 2>{dem::Vec3{0, 0, 0},
                                            dem::Vec3{bed.size.length, bed.size.width,
                                                      bed.size.depth + vmax * vmax / (2 * 9.81)}};
  const fs::path eng = out_dir / "liggghts";
  const dem::LiggghtsRunSummary ls = dem::run_liggghts(deck, eng, lo);
  r.engine = "liggghts";
  r.particle_tracks = false;
  r.particles = bed.particles.size();
  r.wall_s = ls.wall_s;

  // The series: the bundled observer's samples are the steps that are
  // multiples of sample_every; LIGGGHTS' extra row at a last step that is
  // not one is dropped.
  const CsvTable ts = read_numeric_csv(eng / "timeseries.csv");
  const std::vector<double> &t = ts.values("time_s"), &step = ts.values("step"), &fx = ts.values("blade_Fx_N"),
                            &fy = ts.values("blade_Fy_N"), &fz = ts.values("blade_Fz_N"), &ty = ts.values("blade_Ty_Nm");
  const double sign = r.omega > 0 ? 1.0 : -1.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (std::llround(step[k]) % spec.sample_every != 0) continue;
    TorqueSample q;
    q.t = t[k];
    q.angle = r.omega * q.t;  // constant rate from t = 0 (MeshWall::rotation_angle)
    q.shaft_x = r.start_x + spec.speed * q.t;
    q.fx = fx[k], q.fy = fy[k], q.fz = fz[k];
    q.torque_y = ty[k];
    q.drive_torque = -sign * ty[k];
    r.series.push_back(q);
  }
  detail::rotary_window_means(r);

  // Particles: start (the bed) and end (LIGGGHTS' final dump).
  SoilTrack& tr = r.soil;
  const std::size_t n = bed.particles.size();
  double rmax = 0;
  for (const auto& q : bed.particles) {
    tr.x0.push_back(q.x);
    tr.radius.push_back(q.radius);
    tr.material.push_back(q.material);
    tr.mass.push_back(bed.preset.materials.at(q.material).density * 4.0 / 3.0 * M_PI * q.radius * q.radius * q.radius);
    rmax = std::max(rmax, q.radius);
  }
  tr.throw_plane_z = bed.size.depth + rmax;
  detail::rotary_zone(tr, spec, r, bed);
  const CsvTable pc = read_numeric_csv(eng / "particles.csv");
  const std::vector<double> &id = pc.values("id"), &x = pc.values("x_m"), &y = pc.values("y_m"), &z = pc.values("z_m"),
                            &vx = pc.values("vx_m_s"), &vy = pc.values("vy_m_s"), &vz = pc.values("vz_m_s");
  std::vector<dem::Vec3> xf(n), vf(n);
  std::vector<char> have(n, 0);
  for (std::size_t k = 0; k < id.size(); ++k) {
    const long i = std::lround(id[k]);
    if (i < 0 || std::size_t(i) >= n)
      throw InputError(fmt::format("{}: particle id {} outside the bed's 0..{}", pc.source, i, n - 1));
    xf[i] = {x[k], y[k], z[k]}, vf[i] = {vx[k], vy[k], vz[k]}, have[i] = 1;
  }
  const std::size_t lost = n - std::size_t(std::count(have.begin(), have.end(), 1));
  if (lost == 0) {
    tr.x_final = std::move(xf);
    tr.v_final = std::move(vf);
  } else {
    r.engine_notes.push_back(fmt::format("mixing index: {} particles left the LIGGGHTS domain, no final positions",
                                         lost));
  }
  r.engine_notes.push_back(
      "blade wear (blade_wear.csv, wear_* metrics): LIGGGHTS 3.8 has no Archard wear or per-triangle loads");
  r.engine_notes.push_back(
      "disturbed profiles (disturbed_profiles.csv/.png, disturbed_* metrics): need each particle's largest speed "
      "sampled since the first blade contact, which the LIGGGHTS run does not track");
  r.engine_notes.push_back("soil thrown (soil_thrown_* metrics): needs each particle's sampled peak height, not tracked");
  r.engine_notes.push_back(
      "disturbance intensity (disturbance_* metrics): needs the sampled speeds in the zone, not tracked");
  r.engine_notes.push_back("VTK snapshots (vtk/): not written by the LIGGGHTS run");
  for (const auto& note : ls.notes) r.engine_notes.push_back(note);
  return r;
}

}  // namespace biotill::tillage
