// Soil-preset parameters by name (seed 000 Table 3 and the other DEM values a
// calibration may vary). Units: Pa, kg/m^3, J/m^3, dimensionless coefficients.
#include "biotill/studies/soil_parameters.hpp"

#include <fmt/format.h>

#include <functional>

#include "biotill/common/error.hpp"
#include "biotill/common/spelling.hpp"

namespace biotill::studies {

namespace {
using tillage::SoilPreset;
using dem::ContactModelSpec;

enum class Pairs { soil_soil, soil_steel };

bool in_class(const SoilPreset& p, int a, int b, Pairs c) {
  const bool ta = a == p.tool_material, tb = b == p.tool_material;
  return c == Pairs::soil_soil ? (!ta && !tb) : (ta != tb);
}

const ContactModelSpec& law_of(const SoilPreset& p, int a, int b) {
  for (const auto& l : p.laws)
    if ((l.a == a && l.b == b) || (l.a == b && l.b == a)) return l.spec;
  return p.default_law;
}

int first_soil(const SoilPreset& p) { return p.tool_material == 0 ? 1 : 0; }

/// The law of the class's first pair (the baseline reported for the class).
const ContactModelSpec& class_law(const SoilPreset& p, Pairs c) {
  const int s = first_soil(p);
  return c == Pairs::soil_soil ? law_of(p, s, s) : law_of(p, s, p.tool_material);
}

/// Applies f to the law of every pair of the class, making each explicit.
void for_class(SoilPreset& p, Pairs c, const std::function<void(ContactModelSpec&)>& f) {
  const int n = static_cast<int>(p.materials.size());
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b) {
      if (!in_class(p, a, b, c)) continue;
      bool found = false;
      for (auto& l : p.laws)
        if ((l.a == a && l.b == b) || (l.a == b && l.b == a)) f(l.spec), found = true;
      if (!found) {
        tillage::PairLaw l{a, b, p.default_law};
        f(l.spec);
        p.laws.push_back(l);
      }
    }
}

struct Def {
  const char* name;
  const char* unit;
  const char* description;
  double min, max;
  bool min_open;
  bool changes_bed;
  std::function<double(const SoilPreset&)> get;
  std::function<void(SoilPreset&, double, const std::string&)> set;
};

void need_cohesion(const ContactModelSpec& s, const SoilPreset& p, const std::string& name) {
  if (s.cohesion == dem::CohesionModel::none)
    throw InputError(fmt::format("parameter '{}': the {} preset has no cohesion law for these pairs", name, p.name));
}

Def pair_def(const char* name, const char* unit, const char* desc, double min, double max, Pairs c,
             double ContactModelSpec::*field) {
  const bool coh = field == &ContactModelSpec::cohesion_energy_density;
  const bool roll = field == &ContactModelSpec::rolling_friction;
  return Def{name, unit, desc, min, max, false, c == Pairs::soil_soil,
             [c, field](const SoilPreset& p) { return class_law(p, c).*field; },
             [c, field, coh, roll](SoilPreset& p, double v, const std::string& n) {
               if (coh) need_cohesion(class_law(p, c), p, n);
               for_class(p, c, [&](ContactModelSpec& s) {
                 s.*field = v;
                 // EDEM standard rolling friction, as the presets use it (presets.cpp law()).
                 if (roll && v > 0 && s.rolling == dem::RollingModel::none) s.rolling = dem::RollingModel::edem_standard;
               });
             }};
}

const std::vector<Def>& defs() {
  static const std::vector<Def> d = [] {
    std::vector<Def> v;
    v.push_back(Def{"yield_strength", "Pa", "yield strength of the soil particles (hysteretic spring)", 0, 1e12, true, true,
                    [](const SoilPreset& p) { return p.materials[first_soil(p)].yield_strength; },
                    [](SoilPreset& p, double x, const std::string&) {
                      for (std::size_t i = 0; i < p.materials.size(); ++i)
                        if (int(i) != p.tool_material) p.materials[i].yield_strength = x;
                    }});
    v.push_back(Def{"soil_density", "kg/m^3", "particle density of the soil", 0, 1e5, true, true,
                    [](const SoilPreset& p) { return p.materials[first_soil(p)].density; },
                    [](SoilPreset& p, double x, const std::string&) {
                      for (std::size_t i = 0; i < p.materials.size(); ++i)
                        if (int(i) != p.tool_material) p.materials[i].density = x;
                    }});
    v.push_back(pair_def("soil_soil_friction", "-", "soil-soil static friction coefficient", 0, 10, Pairs::soil_soil,
                         &ContactModelSpec::friction));
    v.push_back(pair_def("soil_soil_rolling_friction", "-", "soil-soil rolling friction coefficient", 0, 10,
                         Pairs::soil_soil, &ContactModelSpec::rolling_friction));
    v.push_back(pair_def("soil_soil_restitution", "-", "soil-soil coefficient of restitution", 0, 1, Pairs::soil_soil,
                         &ContactModelSpec::restitution));
    v.push_back(pair_def("cohesion_energy_density", "J/m^3", "soil-soil cohesion energy density (linear cohesion)", 0,
                         1e9, Pairs::soil_soil, &ContactModelSpec::cohesion_energy_density));
    v.push_back(pair_def("soil_steel_friction", "-", "soil-steel static friction coefficient", 0, 10,
                         Pairs::soil_steel, &ContactModelSpec::friction));
    v.push_back(pair_def("soil_steel_rolling_friction", "-", "soil-steel rolling friction coefficient", 0, 10,
                         Pairs::soil_steel, &ContactModelSpec::rolling_friction));
    v.push_back(pair_def("soil_steel_restitution", "-", "soil-steel coefficient of restitution", 0, 1,
                         Pairs::soil_steel, &ContactModelSpec::restitution));
    v.push_back(pair_def("adhesion_energy_density", "J/m^3", "soil-steel adhesion energy density (linear cohesion)", 0,
                         1e9, Pairs::soil_steel, &ContactModelSpec::cohesion_energy_density));
    // Restitution 0 is not a valid hysteretic/Hertz law: open lower bound.
    v[4].min_open = v[8].min_open = true;
    return v;
  }();
  return d;
}

bool applicable(const Def& d, const SoilPreset& p) {
  const std::string n = d.name;
  if (n == "cohesion_energy_density") return class_law(p, Pairs::soil_soil).cohesion != dem::CohesionModel::none;
  if (n == "adhesion_energy_density") return class_law(p, Pairs::soil_steel).cohesion != dem::CohesionModel::none;
  return true;
}
}  // namespace

std::vector<SoilParameter> soil_parameters(const SoilPreset& p) {
  std::vector<SoilParameter> out;
  for (const auto& d : defs()) {
    if (!applicable(d, p)) continue;
    SoilParameter s;
    s.info.name = d.name;
    s.info.unit = d.unit;
    s.info.description = d.description;
    s.info.min = d.min;
    s.info.max = d.max;
    s.info.min_open = d.min_open;
    s.info.baseline = d.get(p);
    s.changes_bed = d.changes_bed;
    out.push_back(s);
  }
  return out;
}

void apply_soil_parameter(SoilPreset& p, const std::string& name, double value) {
  for (const auto& d : defs()) {
    if (name != d.name) continue;
    ParameterInfo info;
    info.min = d.min, info.max = d.max, info.min_open = d.min_open;
    if (!std::isfinite(value) || !info.allowed(value))
      throw InputError(fmt::format("parameter '{}' = {:g} {} is outside its physical range {}{:g}, {:g}]", name, value,
                                   d.unit, d.min_open ? "(" : "[", d.min, d.max));
    d.set(p, value, name);
    return;
  }
  std::vector<std::string> names;
  for (const auto& d : defs()) names.push_back(d.name);
  const std::string near = closest_spelling(name, names);
  throw InputError(fmt::format("unknown soil parameter '{}'{}", name,
                               near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

}  // namespace biotill::studies
