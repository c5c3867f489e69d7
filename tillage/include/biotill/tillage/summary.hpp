#pragma once
// summary.json: every metric of a tillage run with its unit (docs/metrics.md
// §10). Layout: {"format": "biotill-tillage-summary", "version": 1,
// "metrics": {"<key>": {"value": v, "unit": "<unit>"}, ...}, "warnings": [...]}
// with keys in insertion order; a series is {"values": [...], "unit": ...}.
// add_info puts text (soil preset, test name) in an "info" object, created on
// first use so that summaries without info keep the layout above.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "biotill/tillage/disturbance.hpp"
#include "biotill/tillage/disturbed_area.hpp"
#include "biotill/tillage/fragmentation.hpp"
#include "biotill/tillage/kinematics.hpp"
#include "biotill/tillage/mixing.hpp"
#include "biotill/tillage/resistance.hpp"
#include "biotill/tillage/soil_throw.hpp"
#include "biotill/tillage/torque.hpp"
#include "biotill/tillage/wear_regions.hpp"

namespace biotill::tillage {

class Summary {
 public:
  /// Throws InputError on an empty or repeated key or empty unit, and
  /// NumericalError on a non-finite value (JSON has no NaN), naming the key.
  void add(const std::string& key, double value, const std::string& unit);
  void add_series(const std::string& key, const std::vector<double>& values, const std::string& unit);
  void add_flag(const std::string& key, bool value);
  void add_warning(const std::string& text);
  /// A free-form "setup" object (the run's inputs), written before "metrics".
  void set_setup(const nlohmann::ordered_json& setup);
  /// Text field in "info" (InputError on an empty or repeated key).
  void add_info(const std::string& key, const std::string& value);
  /// Top-level "engine" (bundled, liggghts) and "notes": outputs that engine
  /// cannot provide, one line each (as `biotill sim --engine liggghts`).
  void set_engine(const std::string& engine, const std::vector<std::string>& notes);

  const nlohmann::ordered_json& json() const { return doc_; }
  std::string dump() const;
  /// Atomic write (temp file + rename). Throws IoError.
  void write(const std::filesystem::path& path) const;

 private:
  nlohmann::ordered_json& slot(const std::string& key);
  nlohmann::ordered_json doc_ = {{"format", "biotill-tillage-summary"},
                                 {"version", 1},
                                 {"metrics", nlohmann::ordered_json::object()},
                                 {"warnings", nlohmann::ordered_json::array()}};
};

// Each adds every field of a metric under "<prefix>_<field>" with its unit.
void add_metric(Summary& s, const std::string& prefix, const TorqueStats& m);
void add_metric(Summary& s, const std::string& prefix, const std::vector<AngleBin>& m);
void add_metric(Summary& s, const std::string& prefix, const RotorKinematics& m);
void add_metric(Summary& s, const std::string& prefix, const ThreeAxisStats& m);
void add_metric(Summary& s, const std::string& prefix, const DisturbedProfile& m);
void add_metric(Summary& s, const std::string& prefix, const SoilThrow& m);
void add_metric(Summary& s, const std::string& prefix, const DisturbanceIntensity& m);
void add_metric(Summary& s, const std::string& prefix, const MixingIndex& m);
void add_metric(Summary& s, const std::string& prefix, const Fragmentation& m);
void add_metric(Summary& s, const std::string& prefix, const RegionWear& m);

}  // namespace biotill::tillage
