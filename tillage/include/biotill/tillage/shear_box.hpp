#pragma once
// Direct-shear-box virtual test (seed 000 §5: normal stresses 12, 18, 24, 30,
// 40, 50 kPa, Mohr-Coulomb envelope; docs/tillage.md "Direct shear box").
// A square box split at mid-height: the lower half (floor + four walls +
// an outward flange at the shear plane) moves at constant speed along +x,
// the upper half (four walls + flange) stays; the soil is filled, settled and
// loaded by a lid plane whose height is servo-controlled to the normal force
// (the engine has no force-controlled wall: the lid velocity is set between
// chunks of steps from the force error, as LIGGGHTS fix wall/gran ... servo).
// Shear force = x force of the soil on the upper half and lid; shear stress =
// that / the nominal box area. SI units (Pa inside; kPa only in CLI options).
#include <filesystem>
#include <string>
#include <vector>

#include "biotill/tillage/presets.hpp"

namespace biotill::tillage {

struct MohrCoulombFit {
  double cohesion = 0;      ///< c, Pa
  double friction_deg = 0;  ///< phi, deg: tau = c + sigma tan(phi)
  double slope = 0;         ///< tan(phi)
  double r_squared = 0;     ///< of the least-squares line (1 for two points)
  double cohesion_se = 0;   ///< standard errors (0 for two points), Pa
  double slope_se = 0;
  int points = 0;
};

/// Least-squares line tau = c + sigma tan(phi) through (sigma_i, tau_i), Pa.
/// InputError for fewer than two points, mismatched sizes, non-finite or
/// negative stresses, or all sigma equal.
MohrCoulombFit mohr_coulomb_fit(const std::vector<double>& sigma, const std::vector<double>& tau);

struct ShearBoxSpec {
  /// VTK snapshots (soil + meshes, ParaView .pvd) into this folder every
  /// vtk_interval_s of simulated time; empty or 0: none.
  std::filesystem::path vtk_dir;
  double vtk_interval_s = 0;
  /// Normal stresses, Pa (seed 000 §5: 12, 18, 24, 30, 40, 50 kPa).
  std::vector<double> normal_stresses{12e3, 18e3, 24e3, 30e3, 40e3, 50e3};
  double box_diameters = 8;        ///< box side in mean particle diameters
  double half_height_diameters = 3;///< height of each half in mean particle diameters
  double shear_speed = 0.02;       ///< m/s of the lower half
  double max_displacement = 0.15;  ///< fraction of the box side sheared
  double solid_fraction = 0;       ///< fill; 0 = preset bulk density / particle density (0.55 if none)
  double settle_time = 0.3;        ///< s under gravity before the lid comes down
  double consolidation_tolerance = 0.05;  ///< relative lid force error counted as consolidated
  double consolidation_hold = 0.05;       ///< s the error must stay below it
  double max_consolidation_time = 3;      ///< s; not consolidated by then: NumericalError
  double servo_speed = 0.05;       ///< m/s, largest lid speed
  double servo_band = 0.25;        ///< relative force error at full lid speed
  long servo_chunk = 10;           ///< steps between lid velocity updates
  long sample_every = 10;          ///< steps between samples (a multiple of servo_chunk is not needed)
  double smoothing = 0.01;         ///< fraction of the box side: moving-average half-width for the peak
  double dt = 0;                   ///< s; 0 = bed_time_step(preset, 0.2)
  std::uint64_t seed = 1;
  int threads = 1;
};

struct ShearSample {
  double t = 0;             ///< s since the shear start
  double displacement = 0;  ///< m of the lower half
  double shear_stress = 0;  ///< Pa, (Fx upper half + Fx lid) / A
  double shear_stress_lower = 0;  ///< Pa, -Fx lower half / A (same in a quasi-static test)
  double normal_stress = 0; ///< Pa, lid force / A
  double lid_z = 0;         ///< m, lid height above the floor
};

struct ShearRun {
  double normal_stress = 0;      ///< Pa, target
  std::size_t particles = 0;
  double mean_normal_stress = 0; ///< Pa measured on the lid while shearing
  double peak_shear_stress = 0;  ///< Pa, largest smoothed shear stress
  double peak_displacement = 0;  ///< m at the peak
  bool no_peak = false;          ///< the largest stress is at the end (still rising)
  double residual_shear_stress = 0;  ///< Pa, mean over the last quarter of the displacement
  double consolidation_time = 0; ///< s
  double sample_height = 0;      ///< m, lid above the floor at the shear start
  double mean_overlap = 0, max_overlap = 0;  ///< particle overlap / radius at the shear start
  std::vector<ShearSample> series;
};

struct ShearBoxResult {
  double side = 0, half_height = 0;  ///< m
  double area = 0;                   ///< m^2, nominal
  std::size_t particles = 0;
  double dt = 0;
  std::vector<ShearRun> runs;          ///< the normal stresses that could be sheared
  std::vector<double> failed_stresses; ///< Pa, left out (reason in warnings)
  MohrCoulombFit fit;
  double wall_seconds = 0;
  std::vector<std::string> warnings;
};

/// Box size, particle count and dt without running; InputError naming the
/// key for a bad spec (empty or non-positive normal stresses, ...).
ShearBoxResult plan_shear_box(const SoilPreset& preset, const ShearBoxSpec& spec);

/// One sample filled and consolidated afresh per normal stress (same seed).
/// A stress whose sample collapses below the shear plane or is not reached is
/// left out with a warning; NumericalError when none is left.
ShearBoxResult run_shear_box(const SoilPreset& preset, const ShearBoxSpec& spec);

/// DIR/summary.json, DIR/timeseries.csv (normal_stress_target_Pa, t_s,
/// displacement_m, shear_stress_Pa, shear_stress_lower_Pa, normal_stress_Pa,
/// lid_z_m), DIR/shear.png (shear stress vs displacement), DIR/envelope.png
/// (peak shear stress vs normal stress and the Mohr-Coulomb line).
void write_shear_box(const std::filesystem::path& dir, const ShearBoxResult& r, const ShearBoxSpec& spec,
                     const SoilPreset& preset);

}  // namespace biotill::tillage
