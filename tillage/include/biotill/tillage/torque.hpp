#pragma once
// Shaft torque statistics, torque vs rotation angle, power and specific
// energy (docs/metrics.md §1; seeds 000, 003). Input is a sampled series
// of the *resisting* torque about the shaft axis, N·m, positive when it
// opposes the rotation (for the DEM's `<mesh>_Taxis_Nm` column, the torque
// of the particles on the mesh along ω, that is −Taxis).
#include <cstddef>
#include <vector>

#include "biotill/dem/vec3.hpp"

namespace biotill::tillage {

/// Resisting torque about the shaft, N·m: −τ·ω̂ for τ the torque of the soil
/// on the blade (N·m, about a point on the shaft axis) and ω̂ the direction of
/// the angular velocity (any non-zero length). Throws InputError on an empty
/// series or a zero axis.
std::vector<double> resisting_torque_about_axis(const std::vector<dem::Vec3>& torque_on_blade_Nm,
                                                dem::Vec3 rotation_axis);

/// Closed time window [t_begin_s, t_end_s], s.
struct TimeWindow {
  double t_begin_s = 0;
  double t_end_s = 0;
};

/// The window from t.front() + revolutions·60/rpm to t.back(): the steady
/// state after the blade's first revolution(s) (seed 003 drops the torque
/// outside its data-collection zone). Throws InputError if t is empty,
/// rpm ≤ 0, or nothing is left after skipping.
TimeWindow skip_revolutions(const std::vector<double>& t_s, double rpm, double revolutions = 1.0);

struct TorqueStats {
  double mean_Nm = 0;  ///< sample mean over the window (samples equally spaced in time)
  double peak_Nm = 0;  ///< largest |T| in the window
  double rms_Nm = 0;   ///< sqrt(mean T²)
  double std_Nm = 0;   ///< population standard deviation
  std::size_t samples = 0;
  TimeWindow window;
};

/// Statistics of the samples with t in `window`. Throws InputError on empty
/// or mismatched series, a window with t_end ≤ t_begin, or no sample inside.
TorqueStats torque_stats(const std::vector<double>& t_s, const std::vector<double>& torque_Nm,
                         TimeWindow window);

struct AngleBin {
  double angle_lo_rad = 0;
  double angle_hi_rad = 0;
  double mean_torque_Nm = 0;  ///< mean over every sample in this bin, all revolutions
  std::size_t samples = 0;
};

/// Torque binned by shaft angle θ = θ0 + 2π(rpm/60)·t (mod 2π) into `bins`
/// equal bins over [0, 2π), samples in `window` only. Throws InputError if a
/// bin gets no sample (use fewer bins or a longer window).
std::vector<AngleBin> torque_vs_angle(const std::vector<double>& t_s, const std::vector<double>& torque_Nm,
                                      double rpm, TimeWindow window, std::size_t bins,
                                      double theta0_rad = 0.0);

/// Shaft power P = 2π·n·T/60, W (seed 003 eq. 1), n in rpm, T in N·m.
double shaft_power_W(double rpm, double torque_Nm);

/// Specific energy E = P / (v·A), J/m³: energy per volume of tilled soil,
/// A = tilled cross-section (working width × depth) in m², v forward speed
/// in m/s. Throws InputError unless v > 0 and A > 0.
double specific_energy_J_per_m3(double power_W, double forward_speed_m_s, double tilled_area_m2);

}  // namespace biotill::tillage
