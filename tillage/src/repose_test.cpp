// Angle of repose with a soil preset: dem::heap_initial gives the seeded
// column and the cylinder mesh (the engine's repose case, validated against
// LIGGGHTS in docs/VALIDATION.md), the preset gives the materials and laws.
#include "biotill/tillage/repose_test.hpp"
#include "biotill/tillage/vtk_recorder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "biotill/common/csv.hpp"
#include "biotill/common/error.hpp"
#include "biotill/dem/repose_case.hpp"
#include "biotill/plot/figure.hpp"
#include "biotill/tillage/soil_bin.hpp"
#include "calib_util.hpp"

namespace biotill::tillage {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr const char* kTest = "repose test";

dem::HeapCase heap_case(const SoilPreset& p, const ReposeSpec& s) {
  dem::HeapCase c;
  c.n = s.particles;
  // heap_initial draws radii uniform in r (1 +- spread): the preset's range.
  const double lo = dem::min_factor(p.size), hi = dem::max_factor(p.size);
  c.radius = p.nominal_radius * 0.5 * (lo + hi);
  c.radius_spread = (hi - lo) / (hi + lo);
  c.particle = p.materials.at(detail::soil_material(p));
  c.floor = p.materials.at(p.tool_material);
  c.column_radius = 0.5 * s.column_diameters * 2 * c.radius;
  c.solid_fraction = s.solid_fraction;
  c.cylinder_segments = s.cylinder_segments;
  c.settle_time = s.settle_time;
  c.lift_speed = s.lift_speed;
  c.duration = 1e9;  // phases are timed here
  c.seed = s.seed;
  return c;
}
}  // namespace

ReposeResult plan_repose(const SoilPreset& p, const ReposeSpec& s) {
  auto bad = [](const std::string& key, double v, const std::string& what) { detail::bad_input(kTest, key, v, what); };
  if (s.particles < 100) bad("particles", s.particles, "must be >= 100");
  if (!(s.column_diameters >= 4)) bad("column_diameters", s.column_diameters, "must be >= 4");
  if (!(s.lift_speed > 0)) bad("lift_speed", s.lift_speed, "m/s must be > 0");
  if (!(s.rest_time >= 0)) bad("rest_time", s.rest_time, "s must be >= 0");
  if (s.sample_every < 0) bad("sample_every", double(s.sample_every), "must be >= 0");
  ReposeResult r;
  const dem::HeapInitial in = dem::heap_initial(heap_case(p, s));  // checks the remaining fields
  r.column_radius = heap_case(p, s).column_radius;
  r.cylinder_height = in.cylinder_height;
  r.particles = in.x.size();
  r.dt = s.dt > 0 ? s.dt : bed_time_step(p, 0.2);
  r.t_end = s.settle_time + in.cylinder_height / s.lift_speed + s.rest_time;
  r.steps = long(std::ceil(r.t_end / r.dt));
  return r;
}

ReposeResult run_repose(const SoilPreset& p, const ReposeSpec& s) {
  const auto t0 = std::chrono::steady_clock::now();
  ReposeResult r = plan_repose(p, s);
  const dem::HeapInitial in = dem::heap_initial(heap_case(p, s));
  dem::Simulation sim(contact_table(p), detail::calib_config(r.dt, s.threads));
  const int mat = detail::soil_material(p), wall = p.tool_material;
  for (std::size_t i = 0; i < in.x.size(); ++i) sim.add_sphere(in.x[i], in.radius[i], mat);
  sim.add_plane({{0, 0, 0}, {0, 0, 1}, wall, {}});
  dem::MeshWall cyl(in.cyl_vertices, in.cyl_triangles, wall);
  const double ta = s.settle_time, tb = s.settle_time + in.cylinder_height / s.lift_speed, v = s.lift_speed;
  cyl.set_translation([ta, tb, v](double t) { return t >= ta && t < tb ? dem::Vec3{0, 0, v} : dem::Vec3{}; });
  sim.add_mesh(std::move(cyl));
  const long every = s.sample_every > 0 ? s.sample_every : std::max(1L, std::lround(0.01 / r.dt));
  sim.add_observer(every, [&r](const dem::Simulation& sm) {
    r.series.push_back({sm.time(), sm.kinetic_energy(), sm.mesh(0).displacement().z});
  });
  VtkRecorder vtk(s.vtk_dir, s.vtk_interval_s, {"cylinder"});
  vtk.attach(sim);
  sim.run(r.steps);
  vtk.finish();
  const dem::Particles& q = sim.particles();
  std::vector<dem::Vec3> x(q.x.begin(), q.x.end());
  double weight = 0, dmean = 0, ket = 0;
  for (std::size_t k = 0; k < q.size(); ++k) {
    weight += q.mass[k] * 9.81;
    ket += 0.5 * q.mass[k] * norm2(q.v[k]);
    dmean += 2 * q.radius[k];
  }
  dmean /= double(q.size());
  r.ke_per_weight = ket / (weight * dmean);
  dem::HeapAngleOptions opt;
  opt.use_axis = true;  // the cylinder axis
  try {
    r.heap = dem::heap_angle(x, q.radius, 0.0, opt);
  } catch (const NumericalError& e) {
    throw NumericalError(std::string("repose test (") + p.name + "): no heap to measure: " + e.what());
  }
  r.angle_deg = r.heap.angle * 180 / kPi;
  if (r.ke_per_weight > 1e-4)
    r.warnings.push_back(fmt::format("the heap is still moving at the end (KE / (m g d) = {:.2g}); raise rest_time",
                                     r.ke_per_weight));
  if (r.heap.r_squared < 0.9)
    r.warnings.push_back(fmt::format("the free surface is not straight (R^2 = {:.3f})", r.heap.r_squared));
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void write_repose(const std::filesystem::path& dir, const ReposeResult& r, const ReposeSpec& s, const SoilPreset& p) {
  detail::make_dir(dir, kTest);
  std::vector<std::vector<double>> rows, prof;
  for (const auto& q : r.series) rows.push_back({q.t, q.kinetic_energy, q.lift});
  write_numeric_csv(dir / "timeseries.csv", {"t_s", "kinetic_energy_J", "lift_m"}, rows,
                    {detail::soil_line("angle of repose test (lifted cylinder)", p),
                     "lift: height the cylinder has risen"});
  for (std::size_t k = 0; k < r.heap.profile_rho.size(); ++k) prof.push_back({r.heap.profile_rho[k], r.heap.profile_h[k]});
  write_numeric_csv(dir / "profile.csv", {"rho_m", "height_m"}, prof,
                    {detail::soil_line("heap free-surface profile", p),
                     "highest particle top per radial bin about the cylinder axis (dem/heap_angle.hpp)"});
  Summary sm = detail::calib_summary("repose", p);
  sm.add("angle_of_repose", r.angle_deg, "deg");
  sm.add("fit_r_squared", r.heap.r_squared, "1");
  sm.add("heap_radius", r.heap.radius, "m");
  sm.add("heap_height", r.heap.height, "m");
  sm.add("fit_points", double(r.heap.points), "count");
  sm.add("particles", double(r.particles), "count");
  sm.add("particle_diameter", detail::mean_diameter(p), "m");
  sm.add("column_radius", r.column_radius, "m");
  sm.add("cylinder_height", r.cylinder_height, "m");
  sm.add("lift_speed", s.lift_speed, "m/s");
  sm.add("ke_per_weight", r.ke_per_weight, "1");
  sm.add("steps", double(r.steps), "count");
  sm.add("simulated_time", r.t_end, "s");
  detail::finish_summary(sm, dir / "summary.json", r.dt, r.wall_seconds, r.warnings);
  plot::Figure f;
  f.title = fmt::format("Heap profile, {} ({}): {:.1f} deg", p.name, scale_name(p.scale), r.angle_deg);
  f.xlabel = "distance from the axis (mm)";
  f.ylabel = "heap surface height (mm)";
  f.equal_aspect = true;
  plot::Series prof_s, line;
  for (std::size_t k = 0; k < r.heap.profile_rho.size(); ++k)
    prof_s.x.push_back(r.heap.profile_rho[k] * 1e3), prof_s.y.push_back(r.heap.profile_h[k] * 1e3);
  prof_s.label = "free surface (highest particle top per bin)";
  prof_s.style = plot::Style::LinePoints;
  const double tn = std::tan(r.heap.angle);
  for (double rho : {0.0, r.heap.radius}) line.x.push_back(rho * 1e3), line.y.push_back((r.heap.radius - rho) * tn * 1e3);
  line.label = fmt::format("fitted slope {:.1f} deg (R^2 {:.3f})", r.angle_deg, r.heap.r_squared);
  line.color = plot::Color::Red;
  f.series = {prof_s, line};
  f.ymin = 0.0;
  plot::write_png(f, dir / "heap.png");
}

}  // namespace biotill::tillage
