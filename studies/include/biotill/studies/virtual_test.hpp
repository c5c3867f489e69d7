#pragma once
// A virtual test: a function from parameters (actual units) to responses,
// with the names, units and physical bounds of what it accepts and returns.
// Calibration studies (calibration.hpp) are generic over it. Built-in tests:
// `chisel` (tillage/chisel.hpp in a prepared bed, seed 000 §4-5) and
// `analytic` (a known smooth function with seeded noise, for tests).
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "biotill/studies/engine.hpp"
#include "biotill/studies/jobs.hpp"
#include "biotill/tillage/presets.hpp"

namespace biotill::studies {

/// Reserved job key: replicate index (0, 1, ...). Replicates of one setting
/// differ only in their random seed (a fresh bed, new noise).
inline constexpr const char* kReplicateKey = "replicate";

struct ParameterInfo {
  std::string name, unit, description;
  double min = -std::numeric_limits<double>::infinity();  ///< physical bounds (inclusive unless *_open)
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;
  double baseline = 0;  ///< value used when a study does not list the parameter
  bool allowed(double v) const {
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
  }
};

struct ResponseInfo {
  std::string name, unit, description;
};

struct VirtualTest {
  std::string name;
  std::string fingerprint;  ///< everything besides the parameters that defines a result (cache key)
  std::string description;  ///< one line for reports
  std::vector<ParameterInfo> parameters;
  std::vector<ResponseInfo> responses;
  /// Thread-safe, single-threaded. Receives the study's parameters and
  /// kReplicateKey; parameters it is not given keep their baseline.
  JobFunction run;
  /// Optional: the set-up its jobs share (chisel: the prepared bed), for the
  /// runner's job order (jobs.hpp SharedSetup).
  SharedSetup setup;

  const ParameterInfo* parameter(const std::string& n) const;
  const ResponseInfo* response(const std::string& n) const;
  std::vector<std::string> parameter_names() const;
  std::vector<std::string> response_names() const;
};

/// Analytic test (`analytic`): draft_N and vertical_N as known smooth
/// functions of the seven seed-000 parameters (coded on their Table 3
/// ranges), plus Gaussian noise of sd `noise_N` seeded by the parameter
/// values, the replicate and `seed`. See docs/studies.md for the function.
VirtualTest analytic_test(double noise_N = 3.0, std::uint64_t seed = 1);
/// The noise-free analytic draft, N (what a calibration should hit).
double analytic_draft_truth(const ParamMap& params);

struct ChiselTestOptions {
  std::string soil = "yrd-loam";
  std::string scale = "quick";
  std::optional<tillage::BinSize> bin;  ///< m; empty = tillage::chisel_bin(preset)
  double depth = 0.22;         ///< m
  double speed = 0.94;         ///< m/s
  double entry = 0, steady = 0;  ///< m of travel (0 = chisel defaults)
  std::uint64_t seed = 1;      ///< bed seed of replicate 0 (replicate r uses seed + r)
  std::filesystem::path bed_cache;  ///< prepared beds (empty: memory only)
  tillage::SettleCriteria settle;   ///< bed settling (part of the bed key)
  std::function<void(const tillage::BedProgress&)> bed_progress;  ///< bed preparation progress (any thread)
  bool reuse_other_builds = false;  ///< take beds another build cached
};

/// Chisel draft test (`chisel`): the preset's DEM values as parameters
/// (soil_parameters.hpp), bed re-prepared (and cached by bed key) when a bed
/// parameter changes. Responses draft_N, draft_sd_N, vertical_N, lateral_N,
/// draft_trend_N_m, bulk_density_kg_m3, particles.
VirtualTest chisel_test(const ChiselTestOptions& opt);

struct RotaryTestOptions {
  std::string soil = "yrd-loam";
  std::string scale = "quick";
  std::optional<tillage::BinSize> bin;  ///< m; empty = the preset's bin at the scale
  std::string blade = "it245";  ///< blade type of blades/ or a mesh file (mm)
  double rpm = 240;             ///< rev/min
  double speed = 0.5;           ///< m/s
  double depth = 0.1;           ///< m
  int wall_slots = 32;
  std::uint64_t seed = 1;       ///< bed seed of replicate 0 (replicate r uses seed + r)
  std::filesystem::path bed_cache;
  tillage::SettleCriteria settle;  ///< bed settling (part of the bed key)
  std::function<void(const tillage::BedProgress&)> bed_progress;  ///< bed preparation progress (any thread)
  bool reuse_other_builds = false;  ///< take beds another build cached
  StudyEngine engine;           ///< bundled or LIGGGHTS 3.8 (engine.hpp)
};

/// Rotary tillage test (`rotary`): one blade (tillage/rotary.hpp) in a
/// prepared bed whose DEM values are the job's parameters, as the chisel
/// test. Responses torque_Nm (mean drive torque over the steady window),
/// peak_torque_Nm, power_kW, draft_N (soil force against travel),
/// vertical_N, particles: any of them can be a calibration target. With
/// engine liggghts every job runs in LIGGGHTS (all six responses come from
/// its mesh force/torque series and the bed); a preset whose laws LIGGGHTS
/// cannot reproduce is refused here (InputError naming the law), before
/// any job.
VirtualTest rotary_test(const RotaryTestOptions& opt);

/// The soil-calibration tests of `biotill calib-test` as virtual tests
/// (tillage/repose_test.hpp, shear_box.hpp, slide_plate.hpp at their default
/// set-ups; the sample is filled afresh from the job's preset values):
///  `repose`: angle_deg; `shear`: cohesion_kPa, friction_angle_deg,
///  r_squared (Mohr–Coulomb over seed 000's six normal stresses);
///  `slide`: mu_effective, friction_force_N, normal_force_N.
VirtualTest calibration_sample_test(const std::string& name, const std::string& soil = "yrd-loam",
                                    const std::string& scale = "quick", std::uint64_t seed = 1);

/// By name: "analytic", "chisel", "rotary", "repose", "shear" or "slide";
/// InputError naming the valid tests.
VirtualTest make_virtual_test(const std::string& name, const ChiselTestOptions& chisel = {});
std::vector<std::string> virtual_test_names();

}  // namespace biotill::studies
