#pragma once
// Helpers shared by the soil-calibration virtual tests (chisel, shear box,
// sliding plate, repose; docs/tillage.md "Calibration tests").
#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "biotill/dem/insertion.hpp"
#include "biotill/dem/particles.hpp"
#include "biotill/dem/simulation.hpp"
#include "biotill/dem/vec3.hpp"
#include "biotill/tillage/presets.hpp"
#include "biotill/tillage/summary.hpp"

namespace biotill::tillage::detail {

/// InputError "<test>: <key> = <value> <what>".
[[noreturn]] void bad_input(const std::string& test, const std::string& key, double value, const std::string& what);

struct WindowMean {
  double mean = 0, sd = 0;  ///< of y over the window
  long n = 0;               ///< samples in the window
};
/// Mean and standard deviation of y over the samples with lo <= x <= hi;
/// NumericalError naming `what` when the window holds no sample.
WindowMean window_mean(const std::vector<double>& x, const std::vector<double>& y, double lo, double hi,
                       const std::string& what);

/// Centred moving average over `half` samples on each side (shorter at the ends).
std::vector<double> moving_average(const std::vector<double>& y, int half);

/// Open triangle surfaces built from quads (box halves, frames), SI units.
struct Panels {
  std::vector<dem::Vec3> v;
  std::vector<std::array<int, 3>> t;
  /// Two triangles (a, b, c) and (a, c, d); a b c d in order around the quad.
  void quad(dem::Vec3 a, dem::Vec3 b, dem::Vec3 c, dem::Vec3 d);
  /// The four vertical sides of [x0, x1] x [y0, y1] between z0 and z1.
  void ring(double x0, double x1, double y0, double y1, double z0, double z1);
  /// The horizontal frame between the rectangle [x0, x1] x [y0, y1] and one
  /// enlarged by `out` on every side, at height z (a flange).
  void flange(double x0, double x1, double y0, double y1, double out, double z);
};

/// Creates the output folder; IoError naming it.
void make_dir(const std::filesystem::path& dir, const std::string& test);

/// A lid plane held at a compressive force by moving it (LIGGGHTS fix
/// wall/gran ... servo): between chunks of steps the lid velocity along its
/// normal is v = v_max * clamp((F_target - F) / F_target / band, -1, 1), F the
/// mean force over the last chunk. `band` is the relative force error at
/// which the lid moves at full speed.
struct LidServo {
  int plane = -1;         ///< index of the lid plane (normal pointing into the particles)
  double target = 0;      ///< N, compressive force wanted on the lid (> 0)
  double v_max = 0.05;    ///< m/s
  double band = 0.25;
  /// Runs `steps` steps, averaging the lid's compressive force (component
  /// against its normal), sets the lid velocity for the next chunk and
  /// returns that mean force, N.
  /// `per_step` (optional) runs after every step.
  double run_chunk(dem::Simulation& sim, long steps, const std::function<void()>& per_step = {}) const;
};

struct OverlapStats {
  double mean = 0, max = 0;  ///< overlap / smaller radius of touching pairs
  long contacts = 0;
};
/// Particle-particle overlaps (cell grid, O(n)).
OverlapStats overlap_stats(const dem::Particles& p);

/// Engine configuration of the calibration tests (dt, threads, 16 wall slots
/// as in the soil bins).
dem::SimulationConfig calib_config(double dt, int threads);

/// Solid mass of the particles, kg.
double total_mass(const dem::Particles& p);

/// Mean particle diameter of a preset, m.
double mean_diameter(const SoilPreset& p);
/// Material of the preset's top layer (the soil the calibration tests use).
int soil_material(const SoilPreset& p);
/// `requested` > 0, else the preset's bulk density / particle density (0.55 if none).
double fill_fraction(const SoilPreset& p, double requested);

/// Loose fill of the box [0, L] x [0, W] above z = 0 with the mass of
/// `height` m of soil at solid fraction `fraction`, inserted at solid fraction
/// 0.22 (random placement); `fill_height` gets the inserted column height.
std::vector<dem::InsertedSphere> loose_fill(const SoilPreset& p, double L, double W, double height, double fraction,
                                            std::uint64_t seed, const std::string& what, double& fill_height);

/// The preset's contact law of materials a and b (a per-pair law or the default).
const dem::ContactModelSpec& pair_law(const SoilPreset& p, int a, int b);

/// A summary with info "test", "soil", "scale".
Summary calib_summary(const std::string& test, const SoilPreset& p);
/// Adds dt (s), wall_time (s) and the warnings, then writes `file` atomically.
void finish_summary(Summary& s, const std::filesystem::path& file, double dt, double wall_seconds,
                    const std::vector<std::string>& warnings);
/// "<title>, soil preset <name> (<scale>)": the first comment line of a CSV.
std::string soil_line(const std::string& title, const SoilPreset& p);

/// Highest particle top, m.
double top_of_particles(const dem::Particles& p);

}  // namespace biotill::tillage::detail
