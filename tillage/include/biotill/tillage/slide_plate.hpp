#pragma once
// Sliding-plate virtual test (soil-steel friction; docs/tillage.md "Sliding
// plate"): a block of soil held in a fixed open frame (four walls, their lower
// edge half a particle radius above the plate) rests on a steel plate; a
// servo lid holds a normal stress; the plate then slides along +x at constant
// speed. mu_eff = F_t / F_n, the plate's tangential and normal forces, over
// the steady sliding window, compared with the preset's soil-steel sliding
// friction coefficient. SI units.
#include <filesystem>
#include <string>
#include <vector>

#include "biotill/tillage/presets.hpp"

namespace biotill::tillage {

struct SlidePlateSpec {
  /// VTK snapshots (soil + meshes, ParaView .pvd) into this folder every
  /// vtk_interval_s of simulated time; empty or 0: none.
  std::filesystem::path vtk_dir;
  double vtk_interval_s = 0;
  double normal_stress = 2e3;      ///< Pa on the lid
  double block_diameters = 8;      ///< block side in mean particle diameters
  double height_diameters = 4;     ///< block height in mean particle diameters
  double speed = 0.05;             ///< m/s of the plate
  double travel_diameters = 4;     ///< plate travel in mean particle diameters
  double steady_from = 0.25;       ///< the window starts after this fraction of the travel
  double solid_fraction = 0;       ///< fill; 0 = preset bulk density / particle density (0.55 if none)
  double settle_time = 0.3;        ///< s under gravity before the lid comes down
  double consolidation_time = 0.3; ///< s of servo loading before the plate moves
  double servo_speed = 0.05;       ///< m/s
  double servo_band = 0.25;
  long servo_chunk = 10;
  long sample_every = 10;
  double dt = 0;                   ///< s; 0 = bed_time_step(preset, 0.2)
  std::uint64_t seed = 1;
  int threads = 1;
};

struct SlideSample {
  double t = 0;             ///< s since the plate started
  double travel = 0;        ///< m
  double friction_force = 0;///< N, F_t: the soil's drag on the plate along -x (> 0 resists)
  double normal_force = 0;  ///< N, F_n: the soil's push on the plate along -z (> 0 presses)
  double ratio = 0;         ///< F_t / F_n (0 when F_n <= 0)
  double lid_force = 0;     ///< N
};

struct SlidePlateResult {
  std::vector<SlideSample> series;
  double side = 0, height = 0;   ///< m
  std::size_t particles = 0;
  double dt = 0;
  double window_begin = 0, window_end = 0;  ///< m of plate travel
  double mean_friction_force = 0, mean_normal_force = 0;  ///< N over the window
  double mu_effective = 0;       ///< mean F_t / mean F_n
  double mu_sd = 0;              ///< sd of the sample ratios in the window
  double mu_contact = 0;         ///< preset's soil-steel sliding friction
  double rolling_contact = 0;    ///< preset's soil-steel rolling friction
  double adhesion = 0;           ///< preset's soil-steel cohesion energy density, J/m^3
  double wall_seconds = 0;
  std::vector<std::string> warnings;
};

/// Sizes and dt without running; InputError naming the key for a bad spec.
SlidePlateResult plan_slide_plate(const SoilPreset& preset, const SlidePlateSpec& spec);
SlidePlateResult run_slide_plate(const SoilPreset& preset, const SlidePlateSpec& spec);

/// DIR/summary.json, DIR/timeseries.csv (t_s, travel_m, friction_force_N,
/// normal_force_N, ratio, lid_force_N), DIR/friction.png (F_t / F_n vs time).
void write_slide_plate(const std::filesystem::path& dir, const SlidePlateResult& r, const SlidePlateSpec& spec,
                       const SoilPreset& preset);

}  // namespace biotill::tillage
