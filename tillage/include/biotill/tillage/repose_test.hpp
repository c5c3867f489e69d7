#pragma once
// Angle-of-repose virtual test with a soil preset (lifted-cylinder method;
// docs/tillage.md "Angle of repose"). The column and cylinder are those of
// dem::heap_initial (seeded loose fill of an open cylinder mesh standing on
// the floor z = 0); the contact laws are the preset's (contact_table), the
// floor and cylinder are its tool material (steel); the angle is measured by
// dem::heap_angle on the final heap. SI units, angles in degrees.
#include <filesystem>
#include <string>
#include <vector>

#include "biotill/dem/heap_angle.hpp"
#include "biotill/tillage/presets.hpp"

namespace biotill::tillage {

struct ReposeSpec {
  /// VTK snapshots (soil + meshes, ParaView .pvd) into this folder every
  /// vtk_interval_s of simulated time; empty or 0: none.
  std::filesystem::path vtk_dir;
  double vtk_interval_s = 0;
  int particles = 1500;
  double column_diameters = 16;   ///< cylinder diameter in mean particle diameters
  double solid_fraction = 0.25;   ///< of the loose initial column (random insertion)
  int cylinder_segments = 48;
  double settle_time = 0.4;       ///< s in the cylinder before the lift
  double lift_speed = 0.15;       ///< m/s
  double rest_time = 1.0;         ///< s after the cylinder has cleared the heap
  long sample_every = 0;          ///< steps between samples; 0 = every 0.01 s
  double dt = 0;                  ///< s; 0 = bed_time_step(preset, 0.2)
  std::uint64_t seed = 1;
  int threads = 1;
};

struct ReposeSample {
  double t = 0;               ///< s
  double kinetic_energy = 0;  ///< J
  double lift = 0;            ///< m the cylinder has risen
};

struct ReposeResult {
  dem::HeapAngle heap;        ///< angle (rad), R^2, radius, height, profile (m)
  double angle_deg = 0;
  double column_radius = 0;   ///< m
  double cylinder_height = 0; ///< m
  std::size_t particles = 0;
  double dt = 0, t_end = 0;   ///< s
  long steps = 0;
  double ke_per_weight = 0;   ///< translational KE / (sum m g d_mean) at the end; < ~1e-4: at rest
  std::vector<ReposeSample> series;
  double wall_seconds = 0;
  std::vector<std::string> warnings;
};

/// Geometry, dt and steps without running; InputError naming the key.
ReposeResult plan_repose(const SoilPreset& preset, const ReposeSpec& spec);
/// NumericalError when no heap can be measured (e.g. a cohesive column that stands).
ReposeResult run_repose(const SoilPreset& preset, const ReposeSpec& spec);

/// DIR/summary.json, DIR/timeseries.csv (t_s, kinetic_energy_J, lift_m),
/// DIR/profile.csv (rho_m, height_m), DIR/heap.png (profile and fitted slope).
void write_repose(const std::filesystem::path& dir, const ReposeResult& r, const ReposeSpec& spec,
                  const SoilPreset& preset);

}  // namespace biotill::tillage
