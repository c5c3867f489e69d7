// biotill dem-heap: poured-heap angle of repose in our DEM engine, the same
// case written as a LIGGGHTS 3.8 deck (--liggghts-dir), or the angle of a
// LIGGGHTS dump of that deck (--from-dump). SI units in the options.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

#include "biotill/dem/repose_case.hpp"
#include "commands.hpp"

namespace biotill::cli {

namespace {

struct HeapArgs {
  dem::HeapCase c;
  std::string liggghts_dir, from_dump;
  bool json = false;
};

nlohmann::json angle_json(const dem::HeapAngle& a) {
  return {{"angle_deg", a.angle * 180 / M_PI}, {"r_squared", a.r_squared}, {"heap_radius_m", a.radius},
          {"heap_height_m", a.height},          {"fit_points", a.points}};
}

void print(const nlohmann::json& j, bool json) {
  if (json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  for (auto it = j.begin(); it != j.end(); ++it) std::cout << fmt::format("{:<16} {}\n", it.key(), it.value().dump());
}

Runner setup_dem_heap(CLI::App& sub) {
  auto a = std::make_shared<HeapArgs>();
  dem::HeapCase& c = a->c;
  sub.add_option("--n", c.n, "Number of spheres");
  sub.add_option("--radius", c.radius, "Mean sphere radius, m");
  sub.add_option("--radius-spread", c.radius_spread, "Radii uniform in r(1 +- spread), -");
  sub.add_option("--density", c.particle.density, "Sphere density, kg/m^3");
  sub.add_option("--youngs", c.particle.youngs_modulus, "Young's modulus of spheres and floor, Pa");
  sub.add_option("--poisson", c.particle.poisson_ratio, "Poisson ratio of spheres and floor, -");
  sub.add_option("--restitution", c.restitution, "Restitution coefficient (all pairs), -");
  sub.add_option("--friction", c.friction, "Sliding friction sphere-sphere, -");
  sub.add_option("--rolling-friction", c.rolling_friction, "epsd2 rolling friction sphere-sphere, -");
  sub.add_option("--floor-friction", c.floor_friction, "Sliding friction sphere-floor, -");
  sub.add_option("--floor-rolling-friction", c.floor_rolling_friction, "epsd2 rolling friction sphere-floor, -");
  sub.add_option("--wall-friction", c.wall_friction, "Sliding friction sphere-cylinder, -");
  sub.add_option("--wall-rolling-friction", c.wall_rolling_friction, "epsd2 rolling friction sphere-cylinder, -");
  sub.add_option("--settle-time", c.settle_time, "Settling time before the lift, s");
  sub.add_option("--lift-speed", c.lift_speed, "Cylinder lift speed, m/s");
  sub.add_option("--cohesion", c.cohesion, "sjkr cohesion energy density (0 = off), J/m^3");
  sub.add_option("--column-radius", c.column_radius, "Radius of the initial column, m");
  sub.add_option("--solid-fraction", c.solid_fraction, "Solid fraction of the initial column, -");
  sub.add_option("--dt-fraction", c.dt_fraction, "Time step as a fraction of the Rayleigh time, -");
  sub.add_option("--duration", c.duration, "Simulated time, s");
  sub.add_option("--seed", c.seed, "Seed of the initial positions");
  sub.add_option("--threads", c.threads, "Engine threads");
  sub.add_option("--liggghts-dir", a->liggghts_dir,
                 "Write the same case as a LIGGGHTS deck (in.heap, heap.data, cylinder.stl) into this folder and exit");
  sub.add_option("--from-dump", a->from_dump,
                 "Measure the angle of the last snapshot of this LIGGGHTS dump (floor z = 0) and exit");
  sub.add_flag("--json", a->json, "Print the result as JSON");
  return [a]() -> int {
    dem::HeapCase c = a->c;
    c.floor.youngs_modulus = c.particle.youngs_modulus;
    c.floor.poisson_ratio = c.particle.poisson_ratio;
    if (!a->liggghts_dir.empty()) {
      dem::write_liggghts_case(c, a->liggghts_dir);
      info("wrote " + a->liggghts_dir + "/in.heap and heap.data");
      return 0;
    }
    if (!a->from_dump.empty()) {
      const dem::DumpFrame f = dem::read_liggghts_dump(a->from_dump);
      nlohmann::json j = angle_json(dem::heap_angle(f.x, f.radius, 0.0));
      j["step"] = f.step;
      j["spheres"] = f.x.size();
      print(j, a->json);
      return 0;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const dem::HeapResult r =
        dem::run_heap(c, [](double t, double ke) { info(fmt::format("t = {:.2f} s  KE = {:.3e} J", t, ke)); });
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nlohmann::json j = angle_json(r.angle);
    j["kinetic_energy_J"] = r.kinetic_energy;
    j["translational_ke_J"] = r.translational_ke;
    j["ke_per_weight_diameter"] = r.ke_per_weight;
    j["dt_s"] = r.dt;
    j["steps"] = r.steps;
    j["wall_s"] = wall;
    print(j, a->json);
    return 0;
  };
}

}  // namespace

BIOTILL_REGISTER_COMMAND("dem-heap", "Poured-heap angle of repose (DEM), or the same case as a LIGGGHTS deck", 75,
                         setup_dem_heap);

}  // namespace biotill::cli
