#include "biotill/tillage/summary.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "biotill/common/atomic_write.hpp"
#include "biotill/common/error.hpp"

namespace biotill::tillage {
namespace {

void check_finite(const std::string& key, double v) {
  if (!std::isfinite(v)) throw NumericalError(fmt::format("summary metric '{}' is not finite ({})", key, v));
}

}  // namespace

nlohmann::ordered_json& Summary::slot(const std::string& key) {
  if (key.empty()) throw InputError("summary metric key is empty");
  auto& metrics = doc_["metrics"];
  if (metrics.contains(key)) throw InputError(fmt::format("summary metric '{}' added twice", key));
  return metrics[key];
}

void Summary::add(const std::string& key, double value, const std::string& unit) {
  check_finite(key, value);
  if (unit.empty()) throw InputError(fmt::format("summary metric '{}' has no unit (use \"1\" if dimensionless)", key));
  slot(key) = {{"value", value}, {"unit", unit}};
}

void Summary::add_series(const std::string& key, const std::vector<double>& values, const std::string& unit) {
  for (std::size_t i = 0; i < values.size(); ++i) check_finite(fmt::format("{}[{}]", key, i), values[i]);
  if (unit.empty()) throw InputError(fmt::format("summary metric '{}' has no unit (use \"1\" if dimensionless)", key));
  slot(key) = {{"values", values}, {"unit", unit}};
}

void Summary::add_flag(const std::string& key, bool value) { slot(key) = {{"value", value}, {"unit", "bool"}}; }

void Summary::add_warning(const std::string& text) { doc_["warnings"].push_back(text); }

void Summary::set_setup(const nlohmann::ordered_json& setup) {
  nlohmann::ordered_json d = {{"format", doc_["format"]}, {"version", doc_["version"]}, {"setup", setup}};
  for (auto it = doc_.begin(); it != doc_.end(); ++it)
    if (it.key() != "format" && it.key() != "version" && it.key() != "setup") d[it.key()] = it.value();
  doc_ = std::move(d);
}

void Summary::add_info(const std::string& key, const std::string& value) {
  if (key.empty()) throw InputError("summary info key is empty");
  auto& info = doc_["info"];
  if (info.is_null()) info = nlohmann::ordered_json::object();
  if (info.contains(key)) throw InputError(fmt::format("summary info '{}' added twice", key));
  info[key] = value;
}

void Summary::set_engine(const std::string& engine, const std::vector<std::string>& notes) {
  if (engine.empty()) throw InputError("summary engine is empty");
  doc_["engine"] = engine;
  doc_["notes"] = notes;
}

std::string Summary::dump() const { return doc_.dump(2) + "\n"; }

void Summary::write(const std::filesystem::path& path) const { write_file_atomic(path, dump()); }

void add_metric(Summary& s, const std::string& p, const TorqueStats& m) {
  s.add(p + "_mean", m.mean_Nm, "N.m");
  s.add(p + "_peak", m.peak_Nm, "N.m");
  s.add(p + "_rms", m.rms_Nm, "N.m");
  s.add(p + "_std", m.std_Nm, "N.m");
  s.add(p + "_samples", static_cast<double>(m.samples), "count");
  s.add(p + "_window_begin", m.window.t_begin_s, "s");
  s.add(p + "_window_end", m.window.t_end_s, "s");
}

void add_metric(Summary& s, const std::string& p, const std::vector<AngleBin>& m) {
  std::vector<double> lo, hi, mean;
  for (const auto& b : m) {
    lo.push_back(b.angle_lo_rad);
    hi.push_back(b.angle_hi_rad);
    mean.push_back(b.mean_torque_Nm);
  }
  s.add_series(p + "_angle_lo", lo, "rad");
  s.add_series(p + "_angle_hi", hi, "rad");
  s.add_series(p + "_mean_torque", mean, "N.m");
}

void add_metric(Summary& s, const std::string& p, const RotorKinematics& m) {
  s.add(p + "_omega", m.omega_rad_s, "rad/s");
  s.add(p + "_speed_ratio", m.speed_ratio, "1");
  s.add(p + "_bite_length", m.bite_length_m, "m");
  s.add_flag(p + "_speed_ratio_warning", m.speed_ratio_warning);
  if (m.speed_ratio_warning) s.add_warning(m.warning);
}

void add_metric(Summary& s, const std::string& p, const ThreeAxisStats& m) {
  const std::pair<const char*, const ComponentStats*> parts[] = {
      {"horizontal", &m.horizontal}, {"vertical", &m.vertical}, {"lateral", &m.lateral}};
  for (const auto& [name, c] : parts) {
    const std::string q = p + "_" + name;
    s.add(q + "_mean", c->mean_N, "N");
    s.add(q + "_min", c->min_N, "N");
    s.add(q + "_max", c->max_N, "N");
    s.add(q + "_peak_abs", c->peak_abs_N, "N");
  }
  s.add(p + "_samples", static_cast<double>(m.samples), "count");
}

void add_metric(Summary& s, const std::string& p, const DisturbedProfile& m) {
  s.add(p + "_area", m.area_m2, "m^2");
  s.add(p + "_max_depth", m.depth_m.empty() ? 0.0 : *std::max_element(m.depth_m.begin(), m.depth_m.end()), "m");
  s.add(p + "_particles_in_slab", static_cast<double>(m.particles_in_slab), "count");
  s.add(p + "_disturbed_in_slab", static_cast<double>(m.disturbed_in_slab), "count");
  s.add_series(p + "_u", m.u_m, "m");
  s.add_series(p + "_depth", m.depth_m, "m");
}

void add_metric(Summary& s, const std::string& p, const SoilThrow& m) {
  s.add(p + "_crossed_count", static_cast<double>(m.crossed_count), "count");
  s.add(p + "_crossed_mass", m.crossed_mass_kg, "kg");
  s.add(p + "_distance_mean", m.throw_distance_mean_m, "m");
  s.add(p + "_distance_max", m.throw_distance_max_m, "m");
  s.add(p + "_distance_std", m.throw_distance_std_m, "m");
}

void add_metric(Summary& s, const std::string& p, const DisturbanceIntensity& m) {
  s.add(p + "_mean_speed", m.mean_speed_m_s, "m/s");
  s.add(p + "_max_speed", m.max_speed_m_s, "m/s");
  s.add(p + "_particles_in_zone", static_cast<double>(m.particles_in_zone), "count");
}

void add_metric(Summary& s, const std::string& p, const MixingIndex& m) {
  s.add(p + "_omi", m.omi, "1");
  std::vector<double> smi, n;
  for (const auto& d : m.subdomains) {
    smi.push_back(d.smi);
    n.push_back(static_cast<double>(d.particles));
  }
  s.add_series(p + "_smi", smi, "1");
  s.add_series(p + "_subdomain_particles", n, "count");
}

void add_metric(Summary& s, const std::string& p, const Fragmentation& m) {
  s.add(p + "_fine_mass_fraction", m.fine_mass_fraction, "1");
  s.add(p + "_fine_mass", m.fine_mass_kg, "kg");
  s.add(p + "_total_mass", m.total_mass_kg, "kg");
  s.add(p + "_threshold", m.threshold_m, "m");
  s.add(p + "_aggregates", static_cast<double>(m.aggregates.size()), "count");
}

void add_metric(Summary& s, const std::string& p, const RegionWear& m) {
  for (std::size_t k = 0; k < kBladeRegions; ++k) {
    const std::string q = p + "_" + region_name(static_cast<BladeRegion>(k));
    s.add(q + "_volume", m.volume_m3[k], "m^3");
    if (m.fractions_defined) s.add(q + "_fraction", m.fraction[k], "1");
  }
  s.add(p + "_total_volume", m.total_m3, "m^3");
}

}  // namespace biotill::tillage
