// Chisel-draft virtual test (seed 000 §4-5). The shank is a rigid MeshWall
// translated at constant speed through the bed; its draft is the soil's force
// on it along -x. Geometry and window choices: docs/tillage.md "Chisel draft".
#include "biotill/tillage/chisel.hpp"
#include "biotill/tillage/vtk_recorder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "biotill/common/csv.hpp"
#include "biotill/common/error.hpp"
#include "biotill/geometry/extrude.hpp"
#include "biotill/plot/figure.hpp"
#include "biotill/tillage/summary.hpp"
#include "calib_util.hpp"

namespace biotill::tillage {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr const char* kTest = "chisel test";

void check_geometry(const ChiselGeometry& g) {
  auto need = [](bool ok, const std::string& key, double v, const std::string& what) {
    if (!ok || !std::isfinite(v)) detail::bad_input("chisel geometry", key, v, what);
  };
  need(g.width > 0, "width", g.width, "mm must be > 0");
  need(g.chord > 0, "chord", g.chord, "mm must be > 0");
  need(g.bend_radius > 0.5 * g.chord, "bend_radius", g.bend_radius, "mm must exceed half the chord");
  need(g.rake_deg > 0 && g.rake_deg < 90, "rake_deg", g.rake_deg, "deg must be in (0, 90)");
  need(g.point_length > 0, "point_length", g.point_length, "mm must be > 0");
  need(g.nose_thickness > 0 && g.nose_thickness < g.chord, "nose_thickness", g.nose_thickness,
       "mm must be in (0, chord)");
  need(g.arc_step_deg > 0 && g.arc_step_deg <= 45, "arc_step_deg", g.arc_step_deg, "deg must be in (0, 45]");
  need(g.height > 0, "height", g.height, "mm must be > 0");
}
}  // namespace

geometry::TriMesh chisel_mesh(const ChiselGeometry& g) {
  check_geometry(g);
  // Centre line from the top down (u forward, v up, mm): vertical, then an arc
  // about (R, 0) turning forward by beta = 90 deg - rake, then the straight
  // point. Each sample carries its tangent and half-thickness.
  struct C {
    double u, v, tu, tv, h;
  };
  std::vector<C> c;
  const double R = g.bend_radius, beta = (90 - g.rake_deg) * kPi / 180, h0 = 0.5 * g.chord;
  c.push_back({0, 1, 0, -1, h0});  // top; moved up below
  const int m = std::max(1, int(std::ceil(beta * 180 / kPi / g.arc_step_deg)));
  for (int k = 0; k <= m; ++k) {
    const double th = beta * k / m;
    c.push_back({R - R * std::cos(th), -R * std::sin(th), std::sin(th), -std::cos(th), h0});
  }
  const C e = c.back();
  c.push_back({e.u + g.point_length * e.tu, e.v + g.point_length * e.tv, e.tu, e.tv, 0.5 * g.nose_thickness});
  // Front edge n = (-tv, tu) (forward on the vertical part), back edge -n.
  auto front = [](const C& q) { return geometry::Point2{q.u - q.h * q.tv, q.v + q.h * q.tu}; };
  auto back = [](const C& q) { return geometry::Point2{q.u + q.h * q.tv, q.v - q.h * q.tu}; };
  double vmin = 1e300, umax = -1e300;
  for (const auto& q : c) {
    for (const auto& p : {front(q), back(q)}) vmin = std::min(vmin, p[1]), umax = std::max(umax, p[0]);
  }
  // The top of the vertical part at `height` above the lowest point.
  const double top = vmin + g.height;
  if (top <= h0)
    detail::bad_input("chisel geometry", "height", g.height,
                      fmt::format("mm is too short for the bend and point ({:.1f} mm)", h0 - vmin));
  c[0].v = top;
  geometry::Profile p;
  for (const auto& q : c) p.outer.push_back(front(q));
  for (auto it = c.rbegin(); it != c.rend(); ++it) p.outer.push_back(back(*it));
  for (auto& q : p.outer) q = {q[0] - umax, q[1] - vmin};
  return geometry::extrude(p, g.width, -0.5 * g.width, {}, "chisel shank");
}

BinSize chisel_bin(const SoilPreset& preset) {
  if (preset.scale == Scale::paper) return preset.bin;
  return BinSize{1.0, 0.3, std::max(preset.bin.depth, 0.25)};
}

ChiselResult plan_chisel(const SoilBed& bed, const ChiselSpec& s) {
  auto bad = [](const std::string& key, double v, const std::string& what) { detail::bad_input(kTest, key, v, what); };
  if (!(s.speed > 0) || !std::isfinite(s.speed)) bad("speed", s.speed, "m/s must be > 0");
  if (!(s.depth > 0) || !std::isfinite(s.depth)) bad("depth", s.depth, "m must be > 0");
  if (s.sample_every < 1) bad("sample_every", double(s.sample_every), "must be >= 1");
  if (!(s.start_margin >= 0)) bad("start_margin", s.start_margin, "m must be >= 0");
  if (s.entry < 0) bad("entry", s.entry, "m must be >= 0 (0: 0.25 x bin length)");
  if (s.steady < 0) bad("steady", s.steady, "m must be >= 0 (0: 0.4 x bin length)");
  const geometry::TriMesh mesh = chisel_mesh(s.geometry);
  const BinSize& b = bed.size;
  const double rmin = bed.preset.nominal_radius * dem::min_factor(bed.preset.size);
  const double rmax = bed.preset.nominal_radius * dem::max_factor(bed.preset.size);
  if (s.depth > b.depth - 2 * rmin)
    throw InputError(fmt::format("chisel test: depth {:.4g} mm is beyond the bin: the soil is {:.4g} mm deep and the "
                                 "shank must stay one particle diameter ({:.3g} mm) above the floor",
                                 s.depth * 1e3, b.depth * 1e3, 2e3 * rmin));
  if (s.geometry.height * 1e-3 < s.depth + 4 * rmax)
    bad("geometry.height", s.geometry.height,
        fmt::format("mm: the shank must stick out of the soil by two particle diameters at depth {:.4g} mm",
                    s.depth * 1e3));
  if (s.geometry.width * 1e-3 > b.width - 8 * rmax)
    bad("geometry.width", s.geometry.width,
        fmt::format("mm: the bin ({:.4g} mm wide) must be wider than the shank by 8 particle radii", b.width * 1e3));
  const geometry::Box box = geometry::bounding_box(mesh);
  ChiselResult r;
  r.window_begin = s.entry > 0 ? s.entry : 0.25 * b.length;
  r.window_end = r.window_begin + (s.steady > 0 ? s.steady : 0.4 * b.length);
  const double shank_length = box.size()[0] * 1e-3;
  if (r.window_begin < shank_length)
    bad("entry", r.window_begin,
        fmt::format("m: the window must start after the whole shank ({:.3g} m long) is in the bin", shank_length));
  // The soil fails ahead of a tine over about one working depth (the
  // failure wedge); that part must stay inside the bin.
  if (r.window_end + s.depth > b.length)
    throw InputError(fmt::format("chisel test: bin length {:.4g} m too short for the window {:.3g}-{:.3g} m of nose "
                                 "travel plus one working depth ahead of the nose: needs {:.4g} m",
                                 b.length, r.window_begin, r.window_end, r.window_end + s.depth));
  const double side = 0.5 * (b.width - s.geometry.width * 1e-3);
  if (side < s.depth)
    r.warnings.push_back(fmt::format("the side walls are {:.0f} mm from the shank, less than the working depth "
                                     "({:.0f} mm): they confine the soil failure and raise the draft",
                                     side * 1e3, s.depth * 1e3));
  if (4 * rmax > s.geometry.width * 1e-3)
    r.warnings.push_back(fmt::format("particles ({:.1f} mm) are more than half the shank width ({:.0f} mm): the draft "
                                     "is that of a coarse granular bed, not of the seed 000 soil at its 8 mm scale",
                                     2e3 * bed.preset.nominal_radius, s.geometry.width));
  r.t_end = (r.window_end + s.start_margin) / s.speed;
  r.dt = s.dt > 0 ? s.dt : std::min(bed.dt, 0.1 * rmin / s.speed);
  r.steps = long(std::ceil(r.t_end / r.dt));
  r.particles = bed.particles.size();
  return r;
}

ChiselResult run_chisel(const SoilBed& bed, const ChiselSpec& s) {
  const auto t0 = std::chrono::steady_clock::now();
  ChiselResult r = plan_chisel(bed, s);
  const geometry::TriMesh mesh = chisel_mesh(s.geometry);
  auto sim = bed_simulation(bed, r.dt, s.threads);
  std::vector<dem::Vec3> v;
  v.reserve(mesh.vertices.size());
  const double z0 = bed.size.depth - s.depth, y0 = 0.5 * bed.size.width;
  for (const auto& p : mesh.vertices) v.push_back({p[0] * 1e-3 - s.start_margin, p[1] * 1e-3 + y0, p[2] * 1e-3 + z0});
  dem::MeshWall wall(std::move(v), mesh.triangles, bed.preset.tool_material, s.mesh_curvature_cos);
  const double speed = s.speed;
  wall.set_translation([speed](double) { return dem::Vec3{speed, 0, 0}; });
  sim->add_mesh(std::move(wall));
  r.particles = sim->particles().size();
  const double margin = s.start_margin;
  sim->add_observer(s.sample_every, [&r, margin](const dem::Simulation& sm) {
    const dem::MeshWall& m = sm.mesh(0);
    const dem::Vec3 f = m.force();
    r.series.push_back({sm.time(), m.displacement().x - margin, f.x, f.y, f.z, -f.x});
  });
  VtkRecorder vtk(s.vtk_dir, s.vtk_interval_s, {"shank"});
  vtk.attach(*sim);
  sim->run(r.steps);
  vtk.finish();
  std::vector<double> x, d, fy, fz;
  for (const auto& q : r.series) x.push_back(q.travel), d.push_back(q.draft), fy.push_back(q.fy), fz.push_back(q.fz);
  const auto wd = detail::window_mean(x, d, r.window_begin, r.window_end, kTest);
  r.mean_draft = wd.mean, r.sd_draft = wd.sd, r.window_samples = wd.n;
  // Steadiness: least-squares slope of the draft over the window.
  double sxx = 0, sxy = 0, xm = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] >= r.window_begin && x[i] <= r.window_end) xm += x[i] / double(wd.n);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] >= r.window_begin && x[i] <= r.window_end) sxx += (x[i] - xm) * (x[i] - xm), sxy += (x[i] - xm) * (d[i] - wd.mean);
  r.draft_trend = sxx > 0 ? sxy / sxx : 0.0;
  const double rise = r.draft_trend * (r.window_end - r.window_begin);
  if (std::abs(rise) > 0.1 * std::abs(r.mean_draft))
    r.warnings.push_back(fmt::format("the draft is not steady over the window: it changes by {:.0f} N ({:.0f} % of the "
                                     "mean) from its start to its end (soil heaping ahead of the shank in a short or "
                                     "narrow bin)",
                                     rise, 100 * rise / r.mean_draft));
  r.mean_vertical = detail::window_mean(x, fz, r.window_begin, r.window_end, kTest).mean;
  r.mean_lateral = detail::window_mean(x, fy, r.window_begin, r.window_end, kTest).mean;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void write_chisel(const std::filesystem::path& dir, const ChiselResult& r, const ChiselSpec& s, const SoilBed& bed) {
  detail::make_dir(dir, kTest);
  std::vector<std::vector<double>> rows;
  std::vector<double> x, d;
  for (const auto& q : r.series) {
    rows.push_back({q.t, q.travel, q.fx, q.fy, q.fz, q.draft});
    x.push_back(q.travel), d.push_back(q.draft);
  }
  write_numeric_csv(dir / "timeseries.csv", {"t_s", "travel_m", "Fx_N", "Fy_N", "Fz_N", "draft_N"}, rows,
                    {detail::soil_line("chisel draft test", bed.preset),
                     "F: soil on the shank (x travel, y across, z up); draft = -Fx; travel = nose x from the front wall"});
  Summary sm = detail::calib_summary("chisel", bed.preset);
  sm.add_info("bed_key", bed.key);
  sm.add_info("geometry", "generic curved shank (seed 000's SolidWorks model is not published), docs/tillage.md");
  sm.add("speed", s.speed, "m/s");
  sm.add("depth", s.depth, "m");
  sm.add("shank_width", s.geometry.width * 1e-3, "m");
  sm.add("shank_chord", s.geometry.chord * 1e-3, "m");
  sm.add("shank_rake", s.geometry.rake_deg, "deg");
  sm.add("bin_length", bed.size.length, "m");
  sm.add("bin_width", bed.size.width, "m");
  sm.add("bin_depth", bed.size.depth, "m");
  sm.add("particles", double(r.particles), "count");
  sm.add("particle_diameter", 2 * bed.preset.nominal_radius, "m");
  sm.add("bulk_density", bed.bulk_density, "kg/m^3");
  sm.add("window_begin", r.window_begin, "m");
  sm.add("window_end", r.window_end, "m");
  sm.add("window_length", r.window_end - r.window_begin, "m");
  sm.add("window_samples", double(r.window_samples), "count");
  sm.add("mean_draft", r.mean_draft, "N");
  sm.add("sd_draft", r.sd_draft, "N");
  sm.add("draft_trend", r.draft_trend, "N/m");
  sm.add("mean_vertical_force", r.mean_vertical, "N");
  sm.add("mean_lateral_force", r.mean_lateral, "N");
  if (bed.preset.name == "yrd-loam") {
    sm.add("seed000_measured_draft", 712, "N");  // seed 000 §4, 220 mm, 0.94 m/s, field
    sm.add("seed000_measured_draft_sd", 73, "N");
  }
  sm.add("steps", double(r.steps), "count");
  sm.add("simulated_time", r.t_end, "s");
  detail::finish_summary(sm, dir / "summary.json", r.dt, r.wall_seconds, r.warnings);
  plot::Figure f;
  f.title = fmt::format("Chisel draft, {} ({}), {:.0f} mm, {:.2f} m/s", bed.preset.name,
                        scale_name(bed.preset.scale), s.depth * 1e3, s.speed);
  f.xlabel = "nose travel (m)";
  f.ylabel = "draft force (N)";
  f.series.push_back({x, d, "draft (soil on shank, -Fx)", plot::Style::Line, plot::Color::Blue, 1.5});
  f.refs.push_back({true, r.window_begin, "steady window", plot::Color::Gray});
  f.refs.push_back({true, r.window_end, "", plot::Color::Gray});
  f.refs.push_back({false, r.mean_draft, fmt::format("mean {:.1f} N", r.mean_draft), plot::Color::Red});
  f.caption.push_back(fmt::format("mean draft over {:.2f}-{:.2f} m: {:.1f} N (sd {:.1f} N); {} particles",
                                  r.window_begin, r.window_end, r.mean_draft, r.sd_draft, r.particles));
  plot::write_png(f, dir / "draft.png");
}

}  // namespace biotill::tillage
