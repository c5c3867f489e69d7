#pragma once
// Simulates one rotary-tillage test condition (blade, rpm, forward speed,
// depth, blades on the shaft) from a base deck plus model extensions, and
// returns the responses a measured data set may hold (docs/diagnose.md).
// The bin is resolved once for every condition of a study, so the base model
// and the run-time extensions till the same prepared bed (common random
// numbers: the differences between models are not bed noise).
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "biotill/geometry/mesh.hpp"
#include "biotill/studies/bed_pool.hpp"
#include "biotill/studies/engine.hpp"
#include "biotill/studies/jobs.hpp"
#include "biotill/studies/model_extensions.hpp"

namespace biotill::studies {

/// The base deck of `biotill diagnose` (flat YAML, keys in docs/diagnose.md).
struct DiagnosisDeck {
  std::string blade = "it245";          ///< blade type or mesh file (mm) when the data has no blade column
  std::map<std::string, std::string> blade_meshes;  ///< data blade name -> blade type or mesh file
  std::string soil = "yrd-loam";
  std::string scale = "quick";
  std::string rotation = "forward";
  std::optional<tillage::BinSize> bin;  ///< m; empty: the preset's bin (widened for a roller)
  double radius_scale = 1.0;            ///< extra factor on the particle radius (tiny test beds)
  std::uint64_t seed = 1;               ///< bed seed
  tillage::SettleCriteria settle;       ///< settle-* keys: bed settling
  int steady_revolutions = 1;
  int wall_slots = 32;                  ///< the bionic blades' finely sampled edges need more than 16
  std::string roller_layout = "seed000";  ///< blade placements when the roller is simulated
  double rpm = 240, speed = 0.5, depth_mm = 100;  ///< defaults of absent factor columns
  int blades = 1;
  ModelExtensions ext;                  ///< extensions the deck already has
  StudyEngine engine;                   ///< engine/np keys; case_dir set by the caller (default: temporary)
  std::filesystem::path source;         ///< for messages
};

/// Deck keys with unit and one line each (docs/diagnose.md lists them).
struct DeckKey {
  std::string key, unit, doc;
};
const std::vector<DeckKey>& diagnosis_deck_keys();

/// Reads a deck; InputError with file:line for unknown keys (did you mean),
/// bad values and missing files.
DiagnosisDeck read_diagnosis_deck(const std::filesystem::path& path);
/// The deck as YAML text (with the extensions of `ext` instead of deck.ext).
std::string deck_yaml(const DiagnosisDeck& deck, const ModelExtensions& ext, const std::string& header);

struct Condition {
  std::string blade;    ///< data blade name
  double rpm = 0;       ///< rev/min
  double speed = 0;     ///< m/s
  double depth_mm = 0;  ///< mm
  int blades = 1;       ///< on the measured shaft
};

/// Responses of a condition: torque_Nm (shaft, all blades), per_blade_torque_Nm,
/// power_kW, draft_N (soil force against travel), vertical_N (upward on the
/// tool), peak_torque_Nm; names and units in response_units().
const std::map<std::string, std::string>& response_units();

class ConditionSimulator {
 public:
  /// Checks every condition (blade names, roller layouts, bin length and
  /// width, depth) before anything runs; InputError naming the condition.
  ConditionSimulator(DiagnosisDeck deck, const std::vector<Condition>& conditions,
                     std::filesystem::path bed_cache = {},
                     std::function<void(const tillage::BedProgress&)> bed_progress = {},
                     bool reuse_other_builds = false);

  /// Thread-safe, single-threaded. Idle torque included.
  ResponseMap run(const Condition& c, const ModelExtensions& ext) const;

  /// Everything besides the condition and the extensions that defines a result.
  const std::string& fingerprint() const { return fingerprint_; }
  const tillage::BinSize& bin() const { return bin_; }
  const DiagnosisDeck& deck() const { return deck_; }
  /// Why the measured blades of `blade` cannot be simulated as a roller
  /// (a mesh file, overlapping blades ...); "" when they can.
  std::string roller_problem(const std::string& blade) const;
  /// Job parameters of a condition and extensions (idle torque excluded: it
  /// is added after the run), and back.
  ParamMap job_params(const Condition& c, const ModelExtensions& ext) const;
  ResponseMap run_job(const ParamMap& p) const;
  /// With the liggghts engine: the export's refusal (naming the law, pair or
  /// feature, e.g. the plough pan's bonds) of the base model plus `ext`; ""
  /// when LIGGGHTS can run it, or with the bundled engine. Needs no bed.
  std::string liggghts_problem(const ModelExtensions& ext) const;

 private:
  std::string mesh_source(const std::string& blade) const;
  tillage::BinSpec bin_spec() const;  ///< the base bed (no bed-changing extension)
  const geometry::TriMesh& mesh(const std::string& blade, int blades) const;
  DiagnosisDeck deck_;
  std::vector<std::string> blade_names_;
  tillage::BinSize bin_;
  std::string fingerprint_;
  std::shared_ptr<BedPool> pool_;
  std::map<std::string, std::string> roller_problems_;
  mutable std::mutex mesh_mu_;
  mutable std::map<std::pair<std::string, int>, std::shared_ptr<geometry::TriMesh>> meshes_;
};

}  // namespace biotill::studies
