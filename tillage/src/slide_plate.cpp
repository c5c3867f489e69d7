// Sliding plate: soil-steel friction measured on the plate (its tangential
// and normal force), so wall friction in the frame and the lid do not enter
// mu_eff. The frame's lower edge sits half a smallest radius above the plate:
// no particle can pass under it and the frame never touches the plate.
#include "biotill/tillage/slide_plate.hpp"
#include "biotill/tillage/vtk_recorder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "biotill/common/csv.hpp"
#include "biotill/common/error.hpp"
#include "biotill/plot/figure.hpp"
#include "biotill/tillage/soil_bin.hpp"
#include "biotill/tillage/summary.hpp"
#include "calib_util.hpp"

namespace biotill::tillage {

namespace {
constexpr const char* kTest = "slide test";
}

SlidePlateResult plan_slide_plate(const SoilPreset& p, const SlidePlateSpec& s) {
  auto bad = [](const std::string& key, double v, const std::string& what) { detail::bad_input(kTest, key, v, what); };
  if (!(s.normal_stress > 0) || !std::isfinite(s.normal_stress))
    throw InputError(fmt::format("slide test: normal stress {:.4g} kPa must be > 0", s.normal_stress * 1e-3));
  if (!(s.block_diameters >= 4)) bad("block_diameters", s.block_diameters, "must be >= 4");
  if (!(s.height_diameters >= 2)) bad("height_diameters", s.height_diameters, "must be >= 2");
  if (!(s.speed > 0)) bad("speed", s.speed, "m/s must be > 0");
  if (!(s.travel_diameters > 0)) bad("travel_diameters", s.travel_diameters, "must be > 0");
  if (!(s.steady_from >= 0 && s.steady_from < 0.9)) bad("steady_from", s.steady_from, "must be in [0, 0.9)");
  if (!(s.solid_fraction >= 0 && s.solid_fraction < 0.74)) bad("solid_fraction", s.solid_fraction, "must be in [0, 0.74)");
  if (!(s.settle_time >= 0)) bad("settle_time", s.settle_time, "s must be >= 0");
  if (!(s.consolidation_time > 0)) bad("consolidation_time", s.consolidation_time, "s must be > 0");
  if (!(s.servo_speed > 0)) bad("servo_speed", s.servo_speed, "m/s must be > 0");
  if (!(s.servo_band > 0)) bad("servo_band", s.servo_band, "must be > 0");
  if (s.servo_chunk < 1) bad("servo_chunk", double(s.servo_chunk), "must be >= 1");
  if (s.sample_every < 1) bad("sample_every", double(s.sample_every), "must be >= 1");
  SlidePlateResult r;
  const double d = detail::mean_diameter(p);
  r.side = s.block_diameters * d;
  r.height = s.height_diameters * d;
  r.dt = s.dt > 0 ? s.dt : bed_time_step(p, 0.2);
  const double travel = s.travel_diameters * d;
  r.window_begin = s.steady_from * travel;
  r.window_end = travel;
  const auto& law = detail::pair_law(p, detail::soil_material(p), p.tool_material);
  r.mu_contact = law.friction;
  r.rolling_contact = law.rolling_friction;
  r.adhesion = law.cohesion == dem::CohesionModel::none ? 0.0 : law.cohesion_energy_density;
  return r;
}

SlidePlateResult run_slide_plate(const SoilPreset& p, const SlidePlateSpec& s) {
  const auto t0 = std::chrono::steady_clock::now();
  SlidePlateResult r = plan_slide_plate(p, s);
  const double L = r.side, A = L * L;
  const double rmin = p.nominal_radius * dem::min_factor(p.size), rmax = p.nominal_radius * dem::max_factor(p.size);
  const int mat = detail::soil_material(p), wall = p.tool_material;
  double fill_h = 0;
  const auto spheres =
      detail::loose_fill(p, L, L, r.height, detail::fill_fraction(p, s.solid_fraction), s.seed, "slide block fill", fill_h);
  auto sim = std::make_unique<dem::Simulation>(contact_table(p), detail::calib_config(r.dt, s.threads));
  const int plate = sim->add_plane({{0, 0, 0}, {0, 0, 1}, wall, {}});
  const double top = fill_h + 2 * rmax;
  const int lid = sim->add_plane({{0, 0, top}, {0, 0, -1}, wall, {}});
  detail::Panels frame;
  frame.ring(0, L, 0, L, 0.5 * rmin, top);
  sim->add_mesh(dem::MeshWall(std::move(frame.v), std::move(frame.t), wall));
  for (const auto& q : spheres) sim->add_sphere(q.x, q.radius, mat);
  r.particles = sim->particles().size();
  VtkRecorder vtk(s.vtk_dir, s.vtk_interval_s, {"frame"});
  vtk.attach(*sim);
  sim->run(std::max(1L, std::lround(s.settle_time / r.dt)));
  sim->plane(lid).point.z = detail::top_of_particles(sim->particles()) + 0.1 * rmax;
  detail::LidServo servo{lid, s.normal_stress * A, s.servo_speed, s.servo_band};
  const long chunks = std::max(1L, std::lround(s.consolidation_time / (double(s.servo_chunk) * r.dt)));
  for (long k = 0; k < chunks; ++k) servo.run_chunk(*sim, s.servo_chunk);
  // Slide: the plate moves in its own plane.
  sim->plane(plate).velocity = {s.speed, 0, 0};
  double ft = 0, fn = 0, fl = 0, travel = 0;
  long n = 0;
  const long every = s.sample_every;
  auto per_step = [&]() {
    const dem::Vec3 f = sim->plane_force(plate);
    ft += -f.x, fn += -f.z, fl += sim->plane_force(lid).z;
    travel += s.speed * r.dt;
    if (++n < every) return;
    const double k = 1.0 / double(n);
    SlideSample q{double(r.series.size() + 1) * double(every) * r.dt, travel, ft * k, fn * k, 0, fl * k};
    q.ratio = q.normal_force > 0 ? q.friction_force / q.normal_force : 0.0;
    r.series.push_back(q);
    ft = fn = fl = 0;
    n = 0;
  };
  while (travel < r.window_end) servo.run_chunk(*sim, s.servo_chunk, per_step);
  vtk.finish();
  std::vector<double> x, t, nf, ratio;
  for (const auto& q : r.series)
    x.push_back(q.travel), t.push_back(q.friction_force), nf.push_back(q.normal_force), ratio.push_back(q.ratio);
  r.mean_friction_force = detail::window_mean(x, t, r.window_begin, r.window_end, kTest).mean;
  r.mean_normal_force = detail::window_mean(x, nf, r.window_begin, r.window_end, kTest).mean;
  if (!(r.mean_normal_force > 0))
    throw NumericalError("slide test: the soil does not press on the plate (mean normal force <= 0)");
  r.mu_effective = r.mean_friction_force / r.mean_normal_force;
  r.mu_sd = detail::window_mean(x, ratio, r.window_begin, r.window_end, kTest).sd;
  if (r.adhesion > 0)
    r.warnings.push_back(fmt::format("the soil-steel contact has adhesion ({:.0f} J/m^3): it adds to the pressing "
                                     "force, so F_t / F_n can exceed the contact mu",
                                     r.adhesion));
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void write_slide_plate(const std::filesystem::path& dir, const SlidePlateResult& r, const SlidePlateSpec& s,
                       const SoilPreset& p) {
  detail::make_dir(dir, kTest);
  std::vector<std::vector<double>> rows;
  std::vector<double> t, ratio;
  for (const auto& q : r.series) {
    rows.push_back({q.t, q.travel, q.friction_force, q.normal_force, q.ratio, q.lid_force});
    t.push_back(q.t), ratio.push_back(q.ratio);
  }
  write_numeric_csv(dir / "timeseries.csv",
                    {"t_s", "travel_m", "friction_force_N", "normal_force_N", "ratio", "lid_force_N"}, rows,
                    {detail::soil_line("sliding plate test", p),
                     "forces of the soil on the plate: friction along -x (plate moves +x), normal along -z; "
                     "t from the plate start"});
  Summary sm = detail::calib_summary("slide", p);
  sm.add("block_side", r.side, "m");
  sm.add("block_height", r.height, "m");
  sm.add("particles", double(r.particles), "count");
  sm.add("particle_diameter", detail::mean_diameter(p), "m");
  sm.add("normal_stress", s.normal_stress, "Pa");
  sm.add("speed", s.speed, "m/s");
  sm.add("window_begin", r.window_begin, "m");
  sm.add("window_end", r.window_end, "m");
  sm.add("mean_friction_force", r.mean_friction_force, "N");
  sm.add("mean_normal_force", r.mean_normal_force, "N");
  sm.add("mu_effective", r.mu_effective, "1");
  sm.add("mu_sd", r.mu_sd, "1");
  sm.add("mu_contact", r.mu_contact, "1");
  sm.add("rolling_friction_contact", r.rolling_contact, "1");
  sm.add("adhesion_energy_density", r.adhesion, "J/m^3");
  sm.add("mu_ratio", r.mu_effective / r.mu_contact, "1");
  detail::finish_summary(sm, dir / "summary.json", r.dt, r.wall_seconds, r.warnings);
  plot::Figure f;
  f.title = fmt::format("Sliding plate, {} ({}), {:.3g} kPa", p.name, scale_name(p.scale), s.normal_stress * 1e-3);
  f.xlabel = "time (s)";
  f.ylabel = "friction force / normal force";
  f.series.push_back({t, ratio, "F_t / F_n on the plate", plot::Style::Line, plot::Color::Blue, 1.5});
  f.refs.push_back({false, r.mu_contact, fmt::format("contact mu {:.2f}", r.mu_contact), plot::Color::Gray});
  f.refs.push_back({false, r.mu_effective, fmt::format("mean {:.3f}", r.mu_effective), plot::Color::Red});
  f.refs.push_back({true, r.window_begin / s.speed, "steady window", plot::Color::Gray});
  f.caption.push_back(fmt::format("mu_eff = {:.3f} (sd {:.3f}) over {:.1f}-{:.1f} mm of travel; contact mu {:.2f}",
                                  r.mu_effective, r.mu_sd, r.window_begin * 1e3, r.window_end * 1e3, r.mu_contact));
  plot::write_png(f, dir / "friction.png");
}

}  // namespace biotill::tillage
