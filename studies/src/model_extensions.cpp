// Candidate-cause extensions of a rotary-tillage simulation (docs/diagnose.md).
#include "biotill/studies/model_extensions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "biotill/common/error.hpp"
#include "biotill/common/spelling.hpp"

namespace biotill::studies {

namespace {

double parse_number(const std::string& key, const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (...) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw InputError(fmt::format("extension '{}': '{}' is not a number", key, text));
  return v;
}

void check_range(const std::string& key, double v, double lo, double hi, const char* unit) {
  if (!(v >= lo && v <= hi))
    throw InputError(fmt::format("extension '{}' = {:g}{} is outside [{:g}, {:g}]", key, v,
                                 *unit ? std::string(" ") + unit : std::string(), lo, hi));
}

/// The law in force for a material pair.
dem::ContactModelSpec law_of(const tillage::SoilPreset& p, int a, int b) {
  for (const auto& l : p.laws)
    if ((l.a == a && l.b == b) || (l.a == b && l.b == a)) return l.spec;
  return p.default_law;
}

/// Inserts a soil material just before the tool (soil first, tool last) and
/// returns its index; laws, layers and inclusions keep their meaning.
int insert_soil_material(tillage::SoilPreset& p, const dem::Material& m) {
  const int at = p.tool_material;
  p.materials.insert(p.materials.begin() + at, m);
  auto shift = [at](int& i) {
    if (i >= at) ++i;
  };
  for (auto& l : p.laws) shift(l.a), shift(l.b);
  for (auto& l : p.layers) shift(l.material);
  for (auto& inc : p.inclusions) shift(inc.material);
  ++p.tool_material;
  return at;
}

void set_law(tillage::SoilPreset& p, int a, int b, const dem::ContactModelSpec& s) {
  for (auto& l : p.laws)
    if ((l.a == a && l.b == b) || (l.a == b && l.b == a)) {
      l.spec = s;
      return;
    }
  p.laws.push_back({a, b, s});
}

bool is_tool(const tillage::SoilPreset& p, int i) { return i == p.tool_material; }

void add_stones(tillage::SoilPreset& p, double fraction) {
  const int soil = p.layers.front().material;
  dem::Material stone = p.materials[soil];
  stone.name = "stone";
  stone.density = 2650;  // mineral density; elastic constants kept (time step unchanged), as seed 002
  const int n_before = static_cast<int>(p.materials.size());
  const int s = insert_soil_material(p, stone);
  // Stone pairs: the law of the soil material they replace, without cohesion.
  for (int m = 0; m < n_before + 1; ++m) {
    const int like = m == s ? soil : m;
    dem::ContactModelSpec l = law_of(p, soil, like);
    l.cohesion = dem::CohesionModel::none;
    l.cohesion_energy_density = 0;
    l.surface_energy = 0;
    if (l.normal == dem::NormalModel::jkr) l.normal = dem::NormalModel::hertz;
    set_law(p, s, m, l);
  }
  for (const auto& layer : std::vector<tillage::SoilLayer>(p.layers)) {
    tillage::Inclusion inc;
    inc.name = "stones-" + layer.name;
    inc.material = s;
    inc.layer = layer.name;
    // Volume share v of stones 2x the soil radius (8x the volume): count share v / (v + 8 (1 - v)).
    inc.count_fraction = fraction / (fraction + 8 * (1 - fraction));
    inc.nominal_radius = 2 * p.nominal_radius;
    inc.size = dem::SizeDistribution::uniform_factor(0.8, 1.2);
    p.inclusions.push_back(inc);
  }
}

std::map<int, int> add_pan(tillage::SoilPreset& p, double depth, double factor, double bed_depth) {
  if (!(depth < bed_depth))
    throw InputError(fmt::format("extension 'pan-depth' = {:g} mm is at or below the bed's floor ({:g} mm deep)",
                                 depth * 1e3, bed_depth * 1e3));
  if (p.bond)
    throw InputError("extension 'pan-stiffness': the " + p.name +
                     " preset has bonded layers of its own; a plough pan on top of them is not supported");
  // Seed 001 Table 2 bonds (stiffness 2.4e6 / 1.7e6 N/m^3, critical stress
  // 2.35e5 / 1.86e5 Pa) times the factor: a stiffer and stronger cementation
  // with the same extension at failure.
  p.bond = dem::BondParams{2.4e6 * factor, 1.7e6 * factor, 2.35e5 * factor, 1.86e5 * factor, 1.0};
  std::map<int, int> firm;  // soil material -> its pan copy (bonds form within one material)
  auto firm_of = [&](int m) {
    auto it = firm.find(m);
    if (it != firm.end()) return it->second;
    dem::Material f = p.materials[m];
    f.name += "-pan";
    const int fi = insert_soil_material(p, f);
    for (int o = 0; o < static_cast<int>(p.materials.size()); ++o)
      if (o != fi) set_law(p, fi, o, law_of(p, m, o));
    set_law(p, fi, fi, law_of(p, m, m));
    firm.emplace(m, fi);
    return fi;
  };
  std::vector<tillage::SoilLayer> out;
  std::vector<tillage::Inclusion> extra;
  for (std::size_t i = 0; i < p.layers.size(); ++i) {
    tillage::SoilLayer l = p.layers[i];
    const bool last = i + 1 == p.layers.size();
    const double bottom = last ? std::max(l.bottom, bed_depth) : l.bottom;
    if (bottom <= depth) {
      out.push_back(l);
      continue;
    }
    const std::string original = l.name;
    if (l.top < depth) {
      tillage::SoilLayer upper = l;
      upper.bottom = depth;
      out.push_back(upper);
      l.top = depth;
      l.name += "-pan";
      for (const auto& inc : p.inclusions)
        if (inc.layer == original) {
          tillage::Inclusion copy = inc;
          copy.name += "-pan";
          copy.layer = l.name;
          extra.push_back(copy);
        }
    }
    l.material = firm_of(l.material);
    l.bonded = true;
    out.push_back(l);
  }
  p.layers = out;
  p.inclusions.insert(p.inclusions.end(), extra.begin(), extra.end());
  p.notes.push_back(fmt::format("plough pan below {:.0f} mm: parallel bonds of seed 001 Table 2 x {:g}", depth * 1e3,
                                factor));
  return firm;
}

const std::vector<std::string> kKeys = {"idle-torque", "roller",       "stone-fraction", "extra-adhesion",
                                        "pan-depth",   "pan-stiffness",     "rate-beta"};

}  // namespace

bool ModelExtensions::any() const {
  return idle_torque_Nm != 0 || roller || stone_fraction > 0 || extra_adhesion != 0 ||
         has_pan() || rate_beta != 0;
}

std::vector<std::string> ModelExtensions::deck_lines() const {
  std::vector<std::string> v;
  if (idle_torque_Nm != 0) v.push_back(fmt::format("idle-torque: {:.6g}        # N m, drivetrain no-load torque", idle_torque_Nm));
  if (roller) v.push_back("roller: true              # simulate the measured blades on one shaft");
  if (stone_fraction > 0) v.push_back(fmt::format("stone-fraction: {:.6g}     # volume share of stones", stone_fraction));
  if (extra_adhesion != 0)
    v.push_back(fmt::format("extra-adhesion: {:.6g}     # J/m^3 added soil-steel adhesion", extra_adhesion));
  if (has_pan()) {
    v.push_back(fmt::format("pan-depth: {:.6g}          # mm, top of the bonded layer", pan_depth_mm));
    v.push_back(fmt::format("pan-stiffness: {:.6g}      # x seed 001 Table 2 bond stiffness and strength", pan_stiffness));
  }
  if (rate_beta != 0) v.push_back(fmt::format("rate-beta: {:.6g}          # strength x (1 + beta ln(v_tip / 1 m/s))", rate_beta));
  return v;
}

const std::vector<std::string>& extension_keys() { return kKeys; }

void set_extension(ModelExtensions& ext, const std::string& key, const std::string& value) {
  if (key == "roller") {
    if (value == "true" || value == "yes" || value == "1") ext.roller = true;
    else if (value == "false" || value == "no" || value == "0") ext.roller = false;
    else throw InputError(fmt::format("extension 'roller': '{}' is not true or false", value));
    return;
  }
  const double v = parse_number(key, value);
  if (key == "idle-torque") ext.idle_torque_Nm = v;
  else if (key == "stone-fraction") ext.stone_fraction = v;
  else if (key == "extra-adhesion") ext.extra_adhesion = v;
  else if (key == "pan-depth") ext.pan_depth_mm = v;
  else if (key == "pan-stiffness") ext.pan_stiffness = v;
  else if (key == "rate-beta") ext.rate_beta = v;
  else {
    const std::string near = closest_spelling(key, kKeys);
    throw InputError(fmt::format("'{}' is not a model extension{}", key,
                                 near.empty() ? "" : "; did you mean '" + near + "'?"));
  }
  validate(ext);
}

void validate(const ModelExtensions& e) {
  check_range("idle-torque", e.idle_torque_Nm, 0, 1e5, "N m");
  check_range("stone-fraction", e.stone_fraction, 0, 0.5, "");
  check_range("extra-adhesion", e.extra_adhesion, 0, 1e6, "J/m^3");
  check_range("pan-depth", e.pan_depth_mm, 0, 1e4, "mm");
  check_range("pan-stiffness", e.pan_stiffness, 0, 1e3, "x seed 001");
  check_range("rate-beta", e.rate_beta, 0, 10, "");
  if (!(e.rate_reference_speed > 0)) throw InputError("extension rate reference speed must be > 0 m/s");
}

void apply_bed_extensions(tillage::SoilPreset& p, const ModelExtensions& ext, double bed_depth) {
  validate(ext);
  if (ext.stone_fraction > 0) add_stones(p, ext.stone_fraction);
  if (ext.has_pan() && !(ext.pan_depth_mm * 1e-3 < bed_depth))
    throw InputError(fmt::format("extension 'pan-depth' = {:g} mm is at or below the bed's floor ({:g} mm deep)",
                                 ext.pan_depth_mm, bed_depth * 1e3));
}

double rate_factor(const ModelExtensions& ext, double tip_speed) {
  if (ext.rate_beta == 0) return 1.0;
  return std::max(0.0, 1 + ext.rate_beta * std::log(tip_speed / ext.rate_reference_speed));
}

void apply_run_extensions(tillage::SoilBed& bed, const ModelExtensions& ext, double tip_speed) {
  validate(ext);
  tillage::SoilPreset& p = bed.preset;
  if (ext.has_pan()) {
    // The settled bed is kept (same packing, same density): the particles
    // below the pan's top become the bonded pan material.
    const double d = ext.pan_depth_mm * 1e-3;
    const std::map<int, int> firm = add_pan(p, d, ext.pan_stiffness, bed.size.depth);
    for (auto& q : bed.particles) {
      if (q.material >= p.tool_material - static_cast<int>(firm.size())) continue;  // not a layer material
      const auto it = firm.find(q.material);
      if (it != firm.end() && bed.size.depth - q.x.z > d) q.material = it->second;
    }
  }
  if (ext.extra_adhesion == 0 && ext.rate_beta == 0) return;
  const double g = rate_factor(ext, tip_speed);
  // Every pair becomes explicit so that soil-soil and soil-steel change apart.
  const int n = static_cast<int>(p.materials.size());
  std::vector<tillage::PairLaw> laws;
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b) {
      dem::ContactModelSpec l = law_of(p, a, b);
      const bool steel = is_tool(p, a) || is_tool(p, b);
      if (steel && ext.extra_adhesion > 0) {
        if (l.cohesion == dem::CohesionModel::none) l.cohesion = dem::CohesionModel::edem_linear_v2;
        l.cohesion_energy_density += ext.extra_adhesion;
      }
      l.cohesion_energy_density *= g;
      l.surface_energy *= g;
      laws.push_back({a, b, l});
    }
  p.laws = laws;
}

}  // namespace biotill::studies
