// Direct shear box (seed 000 §5; ASTM D3080-style, nominal area). One fresh
// sample per normal stress: fill, settle under gravity, consolidate with the
// servo lid, then move the lower half at constant speed with the lid still
// servo-controlled (constant normal stress, the sample may dilate).
#include "biotill/tillage/shear_box.hpp"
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
constexpr double kPi = 3.14159265358979323846;
constexpr const char* kTest = "shear box test";

std::string kpa(double pa) { return fmt::format("{:.4g} kPa", pa * 1e-3); }
}  // namespace

MohrCoulombFit mohr_coulomb_fit(const std::vector<double>& sigma, const std::vector<double>& tau) {
  if (sigma.size() != tau.size())
    throw InputError(fmt::format("Mohr-Coulomb fit: {} normal stresses but {} shear stresses", sigma.size(),
                                 tau.size()));
  if (sigma.size() < 2) throw InputError("Mohr-Coulomb fit: needs at least two (sigma, tau) points");
  const std::size_t n = sigma.size();
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(sigma[i]) || sigma[i] < 0)
      throw InputError(fmt::format("Mohr-Coulomb fit: normal stress {} = {} Pa must be finite and >= 0", i, sigma[i]));
    if (!std::isfinite(tau[i])) throw InputError(fmt::format("Mohr-Coulomb fit: shear stress {} is not finite", i));
    sx += sigma[i], sy += tau[i];
  }
  const double mx = sx / double(n), my = sy / double(n);
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (sigma[i] - mx) * (sigma[i] - mx);
    sxy += (sigma[i] - mx) * (tau[i] - my);
    syy += (tau[i] - my) * (tau[i] - my);
  }
  if (!(sxx > 1e-12 * (mx * mx + 1)))
    throw InputError("Mohr-Coulomb fit: all normal stresses are equal; the envelope needs at least two");
  MohrCoulombFit f;
  f.points = int(n);
  f.slope = sxy / sxx;
  f.cohesion = my - f.slope * mx;
  f.friction_deg = std::atan(f.slope) * 180 / kPi;
  double sse = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = tau[i] - f.cohesion - f.slope * sigma[i];
    sse += e * e;
  }
  f.r_squared = syy > 0 ? 1 - sse / syy : 1.0;
  if (n > 2) {
    // Textbook standard errors of a straight line (s^2 = SSE / (n - 2)).
    const double s2 = sse / double(n - 2);
    f.slope_se = std::sqrt(s2 / sxx);
    f.cohesion_se = std::sqrt(s2 * (1.0 / double(n) + mx * mx / sxx));
  }
  return f;
}

ShearBoxResult plan_shear_box(const SoilPreset& p, const ShearBoxSpec& s) {
  auto bad = [](const std::string& key, double v, const std::string& what) { detail::bad_input(kTest, key, v, what); };
  if (s.normal_stresses.empty()) throw InputError("shear box test: no normal stress given");
  for (double sg : s.normal_stresses)
    if (!(sg > 0) || !std::isfinite(sg))
      throw InputError("shear box test: normal stress " + kpa(sg) + " must be > 0");
  if (!(s.box_diameters >= 4)) bad("box_diameters", s.box_diameters, "must be >= 4 particle diameters");
  if (!(s.half_height_diameters >= 2)) bad("half_height_diameters", s.half_height_diameters, "must be >= 2");
  if (!(s.shear_speed > 0)) bad("shear_speed", s.shear_speed, "m/s must be > 0");
  if (!(s.max_displacement > 0 && s.max_displacement <= 0.5))
    bad("max_displacement", s.max_displacement, "must be in (0, 0.5] of the box side");
  if (!(s.solid_fraction >= 0 && s.solid_fraction < 0.74)) bad("solid_fraction", s.solid_fraction, "must be in [0, 0.74)");
  if (!(s.settle_time >= 0)) bad("settle_time", s.settle_time, "s must be >= 0");
  if (!(s.consolidation_tolerance > 0 && s.consolidation_tolerance < 1))
    bad("consolidation_tolerance", s.consolidation_tolerance, "must be in (0, 1)");
  if (!(s.consolidation_hold >= 0)) bad("consolidation_hold", s.consolidation_hold, "s must be >= 0");
  if (!(s.max_consolidation_time > 0)) bad("max_consolidation_time", s.max_consolidation_time, "s must be > 0");
  if (!(s.servo_speed > 0)) bad("servo_speed", s.servo_speed, "m/s must be > 0");
  if (!(s.servo_band > 0)) bad("servo_band", s.servo_band, "must be > 0");
  if (s.servo_chunk < 1) bad("servo_chunk", double(s.servo_chunk), "must be >= 1");
  if (s.sample_every < 1) bad("sample_every", double(s.sample_every), "must be >= 1");
  if (!(s.smoothing >= 0 && s.smoothing < 0.2)) bad("smoothing", s.smoothing, "must be in [0, 0.2)");
  ShearBoxResult r;
  const double d = detail::mean_diameter(p);
  r.side = s.box_diameters * d;
  r.half_height = s.half_height_diameters * d;
  r.area = r.side * r.side;
  const double vmean = 4.0 / 3.0 * kPi * std::pow(p.nominal_radius, 3) * dem::mean_cube_factor(p.size);
  r.particles = std::size_t(std::lround(detail::fill_fraction(p, s.solid_fraction) * r.area * 2 * r.half_height / vmean));
  r.dt = s.dt > 0 ? s.dt : bed_time_step(p, 0.2);
  return r;
}

namespace {
ShearRun shear_one(const SoilPreset& p, const ShearBoxSpec& s, const ShearBoxResult& plan, double sigma) {
  const double L = plan.side, h = plan.half_height, A = plan.area;
  const double rmax = p.nominal_radius * dem::max_factor(p.size);
  const int mat = detail::soil_material(p), wall = p.tool_material;
  double fill_h = 0;
  const auto spheres = detail::loose_fill(p, L, L, 2 * h, detail::fill_fraction(p, s.solid_fraction), s.seed,
                                          "shear box fill", fill_h);

  auto sim = std::make_unique<dem::Simulation>(contact_table(p), detail::calib_config(plan.dt, s.threads));
  const double top = fill_h + 2 * rmax;
  const int lid = sim->add_plane({{0, 0, top}, {0, 0, -1}, wall, {}});
  // Lower half: floor, walls, flange at the shear plane reaching beyond the
  // largest displacement (it closes the opening under the upper half).
  const double out = s.max_displacement * L + 4 * rmax;
  detail::Panels lower, upper;
  lower.quad({0, 0, 0}, {L, 0, 0}, {L, L, 0}, {0, L, 0});
  lower.ring(0, L, 0, L, 0, h);
  lower.flange(0, L, 0, L, out, h);
  upper.ring(0, L, 0, L, h, top);
  upper.flange(0, L, 0, L, out, h);
  auto speed = std::make_shared<double>(0.0);
  dem::MeshWall lo(std::move(lower.v), std::move(lower.t), wall);
  lo.set_translation([speed](double) { return dem::Vec3{*speed, 0, 0}; });
  sim->add_mesh(std::move(lo));
  sim->add_mesh(dem::MeshWall(std::move(upper.v), std::move(upper.t), wall));
  for (const auto& q : spheres) sim->add_sphere(q.x, q.radius, mat);

  ShearRun run;
  run.normal_stress = sigma;
  run.particles = sim->particles().size();
  // One VTK folder per normal stress (a fresh sample each).
  VtkRecorder vtk(s.vtk_dir.empty() ? s.vtk_dir : s.vtk_dir / fmt::format("sigma_{:.0f}kPa", sigma * 1e-3),
                  s.vtk_interval_s, {"lower_half", "upper_half"});
  vtk.attach(*sim);
  sim->run(std::max(1L, std::lround(s.settle_time / plan.dt)));
  // Lid onto the settled sample, then servo to the normal force.
  sim->plane(lid).point.z = detail::top_of_particles(sim->particles()) + 0.1 * rmax;
  detail::LidServo servo{lid, sigma * A, s.servo_speed, s.servo_band};
  const double chunk_t = double(s.servo_chunk) * plan.dt;
  double t = 0, held = 0, f = 0;
  while (true) {
    f = servo.run_chunk(*sim, s.servo_chunk);
    t += chunk_t;
    held = std::abs(f - servo.target) <= s.consolidation_tolerance * servo.target ? held + chunk_t : 0.0;
    if (held >= s.consolidation_hold && held > 0) break;
    if (t > s.max_consolidation_time) {
      const auto ov = detail::overlap_stats(sim->particles());
      throw NumericalError(fmt::format(
          "shear box test: normal stress {} not reached in {} s (lid at {}, mean overlap {:.0f} % of a radius); "
          "raise max_consolidation_time or lower the stress",
          kpa(sigma), s.max_consolidation_time, kpa(f / A), 100 * ov.mean));
    }
  }
  run.consolidation_time = t;
  run.sample_height = sim->plane(lid).point.z;
  const auto ov = detail::overlap_stats(sim->particles());
  run.mean_overlap = ov.mean, run.max_overlap = ov.max;
  if (run.sample_height < h + 2 * rmax)
    throw NumericalError(fmt::format("shear box test: at {} the sample compressed to {:.1f} mm, below the shear plane "
                                     "({:.1f} mm) + one diameter; the contact law is too soft for this stress",
                                     kpa(sigma), run.sample_height * 1e3, h * 1e3));
  // Shear: lower half at constant speed, lid still servo-controlled.
  *speed = s.shear_speed;
  const double dmax = s.max_displacement * L;
  double fx_up = 0, fx_lo = 0, fz = 0;
  long n = 0;
  const long every = s.sample_every;
  auto per_step = [&]() {
    fx_up += sim->mesh(1).force().x + sim->plane_force(lid).x;
    fx_lo += sim->mesh(0).force().x;
    fz += sim->plane_force(lid).z;
    if (++n < every) return;
    const double k = 1.0 / double(n);
    run.series.push_back({double(run.series.size() + 1) * double(every) * plan.dt, sim->mesh(0).displacement().x,
                          fx_up * k / A, -fx_lo * k / A, fz * k / A, sim->plane(lid).point.z});
    fx_up = fx_lo = fz = 0;
    n = 0;
  };
  while (sim->mesh(0).displacement().x < dmax) servo.run_chunk(*sim, s.servo_chunk, per_step);
  vtk.finish();
  if (run.series.size() < 4) throw NumericalError("shear box test: fewer than 4 samples; lower sample_every");
  std::vector<double> x, tau, sg;
  for (const auto& q : run.series) x.push_back(q.displacement), tau.push_back(q.shear_stress), sg.push_back(q.normal_stress);
  const double dx = s.shear_speed * double(every) * plan.dt;
  const auto smooth = detail::moving_average(tau, int(std::lround(s.smoothing * L / dx)));
  const auto it = std::max_element(smooth.begin(), smooth.end());
  run.peak_shear_stress = *it;
  run.peak_displacement = x[std::size_t(it - smooth.begin())];
  run.no_peak = run.peak_displacement > 0.95 * x.back();
  run.residual_shear_stress = detail::window_mean(x, tau, 0.75 * dmax, 2 * dmax, kTest).mean;
  run.mean_normal_stress = detail::window_mean(x, sg, 0, 2 * dmax, kTest).mean;
  return run;
}
}  // namespace

ShearBoxResult run_shear_box(const SoilPreset& p, const ShearBoxSpec& s) {
  const auto t0 = std::chrono::steady_clock::now();
  ShearBoxResult r = plan_shear_box(p, s);
  // A stress the soil model cannot carry (the sample collapses through the
  // shear plane, or the lid never reaches it) is left out of the envelope
  // with a warning; the test fails only when no stress is left.
  for (double sigma : s.normal_stresses) {
    try {
      r.runs.push_back(shear_one(p, s, r, sigma));
    } catch (const NumericalError& e) {
      r.failed_stresses.push_back(sigma);
      r.warnings.push_back(std::string(e.what()) + "; left out of the envelope");
    }
  }
  if (r.runs.empty())
    throw NumericalError("shear box test: no normal stress could be sheared: " + r.warnings.front());
  std::vector<double> sg, tau;
  r.particles = r.runs.front().particles;
  for (const auto& run : r.runs) {
    sg.push_back(run.normal_stress), tau.push_back(run.peak_shear_stress);
    if (run.no_peak)
      r.warnings.push_back(fmt::format("at {} the shear stress still rises at the largest displacement (no peak: a "
                                       "loose or hardening sample, or particles pinched at the box edges); the peak "
                                       "reported is the value there",
                                       kpa(run.normal_stress)));
    if (run.mean_overlap > 0.1)
      r.warnings.push_back(fmt::format(
          "at {} the particles overlap {:.0f} % of their radius on average (max {:.0f} %): the contact law is loaded "
          "far beyond small overlaps, the envelope is that of the contact law, not of a soil",
          kpa(run.normal_stress), 100 * run.mean_overlap, 100 * run.max_overlap));
  }
  if (r.runs.size() >= 2) {
    std::vector<double> distinct = sg;
    std::sort(distinct.begin(), distinct.end());
    if (distinct.front() < distinct.back()) r.fit = mohr_coulomb_fit(sg, tau);
  }
  if (r.runs.size() < 2) r.warnings.push_back("one normal stress: no Mohr-Coulomb fit");
  if (r.fit.points >= 2 && r.fit.slope <= 0)
    r.warnings.push_back("peak shear stress does not rise with the normal stress (friction angle <= 0)");
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void write_shear_box(const std::filesystem::path& dir, const ShearBoxResult& r, const ShearBoxSpec& s,
                     const SoilPreset& p) {
  detail::make_dir(dir, kTest);
  std::vector<std::vector<double>> rows;
  for (const auto& run : r.runs)
    for (const auto& q : run.series)
      rows.push_back({run.normal_stress, q.t, q.displacement, q.shear_stress, q.shear_stress_lower, q.normal_stress,
                      q.lid_z});
  write_numeric_csv(dir / "timeseries.csv",
                    {"normal_stress_target_Pa", "t_s", "displacement_m", "shear_stress_Pa", "shear_stress_lower_Pa",
                     "normal_stress_Pa", "lid_z_m"},
                    rows,
                    {detail::soil_line("direct shear box test", p),
                     "shear stress = x force of the soil on the upper half + lid / nominal area; lower: -Fx on the "
                     "moving lower half / area; t from the shear start"});
  Summary sm = detail::calib_summary("shear", p);
  sm.add("box_side", r.side, "m");
  sm.add("half_height", r.half_height, "m");
  sm.add("area", r.area, "m^2");
  sm.add("particles", double(r.particles), "count");
  sm.add("particle_diameter", detail::mean_diameter(p), "m");
  sm.add("shear_speed", s.shear_speed, "m/s");
  sm.add("max_displacement", s.max_displacement * r.side, "m");
  std::vector<double> sg, msg, pk, pd, res, ht, ov;
  for (const auto& run : r.runs) {
    sg.push_back(run.normal_stress), msg.push_back(run.mean_normal_stress), pk.push_back(run.peak_shear_stress);
    pd.push_back(run.peak_displacement), res.push_back(run.residual_shear_stress), ht.push_back(run.sample_height);
    ov.push_back(run.mean_overlap);
  }
  sm.add_series("normal_stress", sg, "Pa");
  sm.add_series("measured_normal_stress", msg, "Pa");
  sm.add_series("peak_shear_stress", pk, "Pa");
  sm.add_series("peak_displacement", pd, "m");
  sm.add_series("residual_shear_stress", res, "Pa");
  sm.add_series("sample_height", ht, "m");
  sm.add_series("mean_overlap", ov, "1 (of a radius)");
  if (!r.failed_stresses.empty()) sm.add_series("failed_normal_stress", r.failed_stresses, "Pa");
  if (r.fit.points >= 2) {
    sm.add("cohesion", r.fit.cohesion, "Pa");
    sm.add("cohesion_se", r.fit.cohesion_se, "Pa");
    sm.add("friction_angle", r.fit.friction_deg, "deg");
    sm.add("friction_coefficient", r.fit.slope, "1");
    sm.add("friction_coefficient_se", r.fit.slope_se, "1");
    sm.add("fit_r_squared", r.fit.r_squared, "1");
  }
  if (p.name == "yrd-loam") sm.add("seed000_measured_cohesion", 23277, "Pa");  // seed 000 Table 1
  detail::finish_summary(sm, dir / "summary.json", r.dt, r.wall_seconds, r.warnings);

  const plot::Color colors[] = {plot::Color::Blue,   plot::Color::Red,  plot::Color::Green, plot::Color::Orange,
                                plot::Color::Purple, plot::Color::Cyan, plot::Color::Gray,  plot::Color::Black};
  plot::Figure f;
  f.title = fmt::format("Direct shear, {} ({})", p.name, scale_name(p.scale));
  f.xlabel = "displacement (mm)";
  f.ylabel = "shear stress (kPa)";
  for (std::size_t k = 0; k < r.runs.size(); ++k) {
    plot::Series se;
    for (const auto& q : r.runs[k].series) se.x.push_back(q.displacement * 1e3), se.y.push_back(q.shear_stress * 1e-3);
    se.label = "sigma = " + kpa(r.runs[k].normal_stress);
    se.color = colors[k % 8];
    se.width = 1.5;
    f.series.push_back(std::move(se));
  }
  plot::write_png(f, dir / "shear.png");
  plot::Figure e;
  e.title = fmt::format("Mohr-Coulomb envelope, {} ({})", p.name, scale_name(p.scale));
  e.xlabel = "normal stress (kPa)";
  e.ylabel = "peak shear stress (kPa)";
  plot::Series pts;
  for (std::size_t k = 0; k < sg.size(); ++k) pts.x.push_back(sg[k] * 1e-3), pts.y.push_back(pk[k] * 1e-3);
  pts.label = "peak shear stress";
  pts.style = plot::Style::Points;
  pts.color = plot::Color::Blue;
  pts.width = 4;
  e.series.push_back(pts);
  if (r.fit.points >= 2) {
    plot::Series line;
    const double smax = *std::max_element(sg.begin(), sg.end());
    for (double x : {0.0, smax}) line.x.push_back(x * 1e-3), line.y.push_back((r.fit.cohesion + r.fit.slope * x) * 1e-3);
    line.label = fmt::format("tau = {:.2f} kPa + sigma tan({:.1f} deg), R^2 = {:.3f}", r.fit.cohesion * 1e-3,
                             r.fit.friction_deg, r.fit.r_squared);
    line.color = plot::Color::Red;
    e.series.push_back(line);
    e.caption.push_back(line.label);
  }
  e.xmin = 0.0;
  plot::write_png(e, dir / "envelope.png");
}

}  // namespace biotill::tillage
