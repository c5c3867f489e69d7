#pragma once
// Every metric of a rotary-tillage run (docs/metrics.md, docs/tillage.md
// "Rotary outputs") computed from a RotaryResult: torque statistics and
// torque vs angle (per shaft and per blade), kinematics, seed 002 three-axis
// resistance, power and specific energy, disturbed areas in the central
// longitudinal and cross-sectional profiles (seed 000), soil thrown (seed
// 001), disturbance intensity and mixing index (seed 003), fragmentation when
// the soil is bonded (seed 000) and wear per blade region (seed 002). SI units.
#include <optional>
#include <string>
#include <vector>

#include "biotill/tillage/disturbance.hpp"
#include "biotill/tillage/disturbed_area.hpp"
#include "biotill/tillage/fragmentation.hpp"
#include "biotill/tillage/kinematics.hpp"
#include "biotill/tillage/mixing.hpp"
#include "biotill/tillage/resistance.hpp"
#include "biotill/tillage/rotary.hpp"
#include "biotill/tillage/soil_throw.hpp"
#include "biotill/tillage/summary.hpp"
#include "biotill/tillage/torque.hpp"
#include "biotill/tillage/wear_regions.hpp"

namespace biotill::tillage {

struct RotaryReportOptions {
  /// Disturbed particle (seed 000: "particle velocities immediately after the
  /// blade passed"): largest sampled speed since the first blade contact
  /// above this (a tenth of the tip speed at 240 rpm; surface rattlers of a
  /// resting bed reach ~0.2 m/s), or moved farther than displacement_radii
  /// nominal radii from where it started.
  double disturbed_speed_m_s = 0.5;
  double displacement_radii = 1.0;
  double slab_radii = 1.5;       ///< profile slab half thickness, nominal radii
  std::size_t angle_bins = 36;   ///< torque vs angle, 10 deg bins
  std::size_t shape_bins = 72;   ///< three-axis curves, 5 deg bins
  int mixing_zones = 3;          ///< seed 003: horizontal zones over the tilled depth (Q = M)
};

/// The shape of seed 002's three-axis curves (Fig. 10: F1 peaks at 53 deg,
/// F2 is first negative (up) to -230 N before the maximum depth, then
/// positive to 64.9 N): per-angle means over the steady window, the tip
/// phase theta from the forward horizontal (rotary.hpp), degrees.
struct ResistanceShape {
  std::vector<AngleBin> f1, f2, f3;  ///< per-bin means, N (mean_torque_Nm holds the force)
  double entry_deg = 0, max_depth_deg = 90, exit_deg = 0;  ///< tip kinematics (shaft fixed)
  double f1_peak_N = 0, f1_peak_deg = 0;
  double f2_min_N = 0, f2_min_deg = 0;  ///< most upward (negative F2)
  double f2_max_N = 0, f2_max_deg = 0;  ///< most downward
  double f3_peak_abs_N = 0, f3_peak_deg = 0;
};

struct RotaryReport {
  TorqueStats torque;            ///< drive torque of the shaft over the steady window
  TorqueStats torque_per_blade;  ///< the same / blade_count
  std::vector<AngleBin> torque_angle;
  RotorKinematics kinematics;
  ThreeAxisStats three_axis;
  ThreeAxisResistance three_axis_series;  ///< every sample
  ResistanceShape shape;
  double power_W = 0;
  double specific_energy_J_m3 = 0;
  double tilled_width_m = 0;     ///< blade extent along the shaft x blade_count / blades_per_flange
  DisturbedProfile longitudinal, cross_section;
  double cross_section_x_m = 0;  ///< where the cross-section is taken
  SoilThrow thrown;
  DisturbanceIntensity intensity;
  std::optional<MixingIndex> mixing;        ///< empty when the zone holds too few particles
  std::optional<Fragmentation> fragmentation;  ///< bonded soils only
  RegionWear wear;
  std::vector<std::string> triangle_region;
  std::vector<std::string> notes;           ///< metrics that could not be computed, with why
  /// false (RotaryResult::particle_tracks): longitudinal, cross_section,
  /// thrown and intensity were not computed and stay out of the outputs.
  bool particle_tracks = true;
  bool wear_tracked = true;                 ///< false: no per-triangle wear, wear left out
};

/// Throws InputError for bad options; metrics that need particles where
/// there are none (e.g. mixing in an empty zone) are left out with a note.
RotaryReport report_rotary(const RotaryResult& r, const RotarySpec& spec, const SoilBed& bed,
                           const RotaryReportOptions& opt = {});

/// The report as summary.json content (Summary: every value with its unit),
/// with the run's set-up under "setup".
Summary rotary_summary(const RotaryReport& rep, const RotaryResult& r, const RotarySpec& spec, const SoilBed& bed);

/// PNGs into dir: torque_vs_angle.png, three_axis.png, disturbed_profiles.png;
/// returns their paths.
std::vector<std::filesystem::path> write_rotary_plots(const std::filesystem::path& dir, const RotaryReport& rep,
                                                      const RotaryResult& r, const RotarySpec& spec);

}  // namespace biotill::tillage
