#pragma once
// Soil-bin preparation: a box bin filled layer by layer with a preset's
// particles (seeded random insertion, loosely, to the target mass), settled
// under gravity, trimmed to the working depth, optionally cached on disk.
// SI units. See docs/tillage.md.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "biotill/dem/simulation.hpp"
#include "biotill/tillage/presets.hpp"

namespace biotill::tillage {

/// When a bed counts as settled (checked every check_interval after min_time).
/// Every criterion is a property of a typical particle, not of the slowest
/// or of the sum, so it does not get stricter as the bed grows.
struct SettleCriteria {
  enum class Mode {
    kinetic,   ///< seed 003's speed test on a percentile: the speed_percentile of the speeds below max_speed and the RMS speed below max_rms_speed
    contacts,  ///< seed 000: the contact count stopped rising (rise <= contact_rise over one interval)
    time       ///< settle for exactly `time` s (no test; LIGGGHTS-style fixed pour and settle)
  };
  Mode mode = Mode::kinetic;
  double check_interval = 0.02;     ///< s
  double min_time = 0.1;            ///< s
  double max_time = 5.0;            ///< s; not settled by then: NumericalError
  double time = 1.0;                ///< s, the settling time of Mode::time
  double speed_percentile = 99;     ///< %, of the particle speeds (kinetic)
  double max_speed = 0.05;          ///< m/s (seed 003), for the speed_percentile
  double max_rms_speed = 0.02;      ///< m/s, sqrt(2 KE / total mass)
  double contact_rise = 0.002;      ///< relative rise per interval (contacts mode)
};

/// Mode by name: kinetic, contacts, time; InputError listing them otherwise.
SettleCriteria::Mode settle_mode_from_name(const std::string& name);
const char* settle_mode_name(SettleCriteria::Mode m);

/// The settle settings as option / deck keys ("settle-max-time"), with unit
/// and one line each: the same names in every command and deck.
struct SettleKey {
  std::string key, unit, doc;
};
const std::vector<SettleKey>& settle_keys();
/// Sets one key from its text; InputError naming the key, the value, the
/// unit and the range (unknown key, not a number, out of range).
void set_settle_key(SettleCriteria& c, const std::string& key, const std::string& value);
/// "key: value" lines of the settings that differ from the defaults.
std::vector<std::string> settle_deck_lines(const SettleCriteria& c);

/// Bed preparation progress, after every settle check (and once per fill).
struct BedProgress {
  std::string stage;              ///< "settling", "settling after trimming"
  std::size_t particles = 0;
  double time = 0;                ///< s simulated in this stage
  double end_time = 0;            ///< s: the stage's limit (max_time, or time in Mode::time)
  double speed_percentile = 0;    ///< m/s: the criterion's percentile speed now
  double rms_speed = 0;           ///< m/s
  std::size_t contacts = 0;
  double particle_steps_per_s = 0;  ///< over the stage so far
  double eta_s = -1;              ///< wall s to end_time at that rate (an upper bound unless Mode::time)
  SettleCriteria criteria;        ///< the criteria of this stage
};

struct BinSpec {
  std::string preset = "yrd-loam";
  Scale scale = Scale::quick;
  /// The preset's values to use instead of soil_preset(preset, scale), e.g.
  /// a calibration study's trial parameters (studies/); part of the bed key.
  std::optional<SoilPreset> values;
  std::optional<BinSize> size;      ///< overrides the preset's bin
  double radius_scale = 1.0;        ///< extra factor on the preset's nominal radius (tiny test beds)
  std::uint64_t seed = 1;
  double overfill = 0.15;           ///< fill mass = target * (1 + overfill), trimmed afterwards
  /// > 0: fill this many particles (before trimming; shared among the layers
  /// in proportion to their target mass) instead of the bulk-density mass.
  long count = 0;
  double insert_solid_fraction = 0.22; ///< loose random insertion (jams near 0.38), then settle
  double default_solid_fraction = 0.55;  ///< bulk target where the paper gives no bulk density
  double dt_fraction = 0.2;         ///< of the Rayleigh time (EDEM default), capped by the hysteretic period
  SettleCriteria settle;
  int threads = 1;
  /// Called after every settle check (not part of the bed key).
  std::function<void(const BedProgress&)> progress;
  /// Reuse a cached bed that another build of biotill prepared (by default
  /// it is prepared again: the code that made it may differ). Not part of the key.
  bool reuse_other_builds = false;
};

/// "settling: 0.42 / 5 s simulated, p99 speed 0.12 m/s (< 0.05), ..." for a terminal.
std::string bed_progress_line(const BedProgress& p);

struct BedParticle {
  dem::Vec3 x;        ///< centre, m
  double radius = 0;  ///< m
  int material = 0;
};

struct SoilBed {
  SoilPreset preset;                 ///< with the radius scale applied
  BinSize size;                      ///< surface at z = size.depth, floor z = 0, x in [0, L], y in [0, W]
  double dt = 0;                     ///< s, the step used for settling
  std::vector<BedParticle> particles;
  double settle_time = 0;            ///< s simulated until settled (both stages)
  std::size_t contacts = 0;          ///< at the end of settling
  double kinetic_energy = 0;         ///< J at the end of settling
  double bulk_density = 0;           ///< kg/m^3 achieved: particle mass / (L W depth)
  std::string key;                   ///< cache key (hex)
  std::string build;                 ///< build identity of the code that prepared it (common/build_id.hpp)
  bool from_cache = false;
};

/// Hex FNV-1a-64 of everything that defines the bed (preset values, scale,
/// size, radius scale, seed, fill and settle settings, dt, engine version).
std::string bed_key(const BinSpec& spec);

/// Time step for a preset: dt_fraction * Rayleigh time of the smallest
/// particle, capped at 1/20 of the hysteretic-spring K_2 period, s.
double bed_time_step(const SoilPreset& p, double dt_fraction);

/// The bed of `spec` without particles (preset, size, dt, key): enough for
/// the input checks of the virtual tests before a long preparation.
SoilBed planned_bed(const BinSpec& spec);

/// Prepares (or, with a cache_dir, loads) the bed. InputError for bad specs,
/// NumericalError when it does not settle within settle.max_time.
SoilBed prepare_bed(const BinSpec& spec, const std::filesystem::path& cache_dir = {});

/// A simulation holding the bed: the preset's contact table, floor and four
/// side planes (tool material), the particles at rest, bonds formed between
/// touching particles of bonded layers. `dt` 0 = bed.dt. `wall_slots`:
/// simultaneous wall contacts per particle (1..dem::Simulation::kMaxWallSlots; a mesh
/// sampled finer than the particles needs more, InputError outside).
std::unique_ptr<dem::Simulation> bed_simulation(const SoilBed& bed, double dt = 0, int threads = 1,
                                                int wall_slots = 16);

namespace detail {
/// Compact bed file (magic, counts, metadata, particles, FNV checksum).
std::string encode_bed(const SoilBed& bed);
/// Fills particles and metadata; false for a foreign, truncated or corrupt file.
bool decode_bed(const std::string& data, SoilBed& bed);
std::uint64_t fnv1a(const std::string& s);
/// Whole file as bytes; IoError when it cannot be read.
std::string read_cache_file(const std::filesystem::path& f);
/// Atomic write (temp + rename; concurrent writers of one key write the same bytes).
void write_cache_file(const std::filesystem::path& f, const std::string& data);
/// The canonical text that bed_key hashes.
std::string bed_key_text(const BinSpec& spec);
}  // namespace detail

}  // namespace biotill::tillage
