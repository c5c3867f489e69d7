#pragma once
// Blade comparison on common random numbers: every blade runs on the same
// prepared beds (bed seeds seed, seed + 1, ...), so the bed-to-bed spread
// cancels in the paired difference. Each mean torque and each difference
// carries its confidence interval; docs/tillage.md "Comparing blades".
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "biotill/tillage/rotary.hpp"
#include "biotill/tillage/soil_bin.hpp"

namespace biotill::studies {

struct BladeComparisonSpec {
  /// Blade types of blades/ or mesh files (mm, blade frame); the first is
  /// the reference of the differences. At least two, no duplicates.
  std::vector<std::string> blades;
  tillage::BinSpec bed;       ///< the bed; bed.seed is the first bed seed
  int beds = 3;               ///< bed realisations (seeds bed.seed .. bed.seed + beds - 1), >= 1
  tillage::RotarySpec rotary; ///< rpm, speed, depth, rotation, steady revolutions ...; the blade mesh is set per blade
  double confidence = 0.95;   ///< of every interval, in (0, 1)
  std::filesystem::path bed_cache;  ///< prepared beds (empty: none)
  /// One line per bed and run (stderr in the CLI).
  std::function<void(const std::string&)> log;
};

/// One blade's drive torque.
struct BladeTorque {
  std::string blade;
  std::vector<double> per_bed;                ///< N m: steady-window mean in each bed
  std::vector<std::vector<double>> per_bite;  ///< N m: per bed, the mean of each steady revolution
  double mean = 0;                            ///< N m: mean of per_bed
  double ci_lo = 0, ci_hi = 0;                ///< N m: interval of the mean (see `spread`)
  double sd_bed = 0;                          ///< N m: sd of per_bed (0 with one bed)
  double sd_bite = 0;                         ///< N m: pooled within-bed sd of the bite means (0 with one bite)
  std::string spread;                         ///< "bed to bed (n beds)" or "bite to bite (one bed, n bites)"
  std::vector<double> angle_deg, angle_torque;  ///< mean drive torque per 10 deg of shaft angle over every bed, N m
};

/// blade - reference, in per cent of the reference.
struct BladeDifference {
  std::string blade, reference;
  std::vector<double> per_unit;  ///< per cent: per bed (or per bite with one bed), paired
  double percent = 0;            ///< mean of per_unit
  double ci_lo = 0, ci_hi = 0;   ///< per cent
  bool resolved = false;         ///< the interval excludes 0
  std::string spread;            ///< as BladeTorque::spread
};

struct BladeComparison {
  std::vector<BladeTorque> torques;          ///< in spec.blades order
  std::vector<BladeDifference> differences;  ///< each blade after the first against the first
  std::vector<std::uint64_t> bed_seeds;
  std::vector<std::size_t> bed_particles;
  std::vector<std::string> bed_keys;
  double confidence = 0.95;
  double wall_s = 0;
};

/// Checks every input (blades, counts, confidence, the bed and the rotary
/// plan on each blade) before any bed is prepared; InputError naming it.
void check_blade_comparison(const BladeComparisonSpec& spec);

/// Runs every blade on every bed. Needs >= 2 units (beds, or bites in one
/// bed) for an interval; with one unit the intervals are NaN and nothing is
/// resolved.
BladeComparison compare_blades(const BladeComparisonSpec& spec);

/// Paired per-cent differences and their interval (t with n - 1 degrees of
/// freedom); exposed for tests.
BladeDifference paired_difference(const std::vector<double>& blade, const std::vector<double>& reference,
                                  double confidence);

/// compare.json (setup, every torque and difference with its interval, units
/// in the keys), compare_runs.csv (bed, seed, blade, torque per bed and
/// bite) and torque_vs_angle.png (both curves), each written atomically.
/// Returns the files written.
std::vector<std::filesystem::path> write_blade_comparison(const std::filesystem::path& dir,
                                                          const BladeComparison& r,
                                                          const BladeComparisonSpec& spec);

}  // namespace biotill::studies
