// Soil presets: values from the seed tables, agreement with the data files
// copied into tillage/data/, lookups and the derived time step.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "biotill/common/error.hpp"
#include "biotill/dem/size_distribution.hpp"
#include "biotill/tillage/presets.hpp"
#include "biotill/tillage/soil_bin.hpp"

using namespace biotill;
using namespace biotill::tillage;

namespace {
// property -> value column of a tillage/data CSV (comment lines skipped).
std::map<std::string, std::string> data_file(const std::string& name) {
  std::ifstream in(std::string(BIOTILL_SOURCE_DIR) + "/tillage/data/" + name);
  EXPECT_TRUE(in.good()) << name;
  std::map<std::string, std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string k, v;
    std::getline(ss, k, ',');
    std::getline(ss, v, ',');
    out[k] = v;
  }
  return out;
}
double num(const std::map<std::string, std::string>& m, const std::string& k) {
  auto it = m.find(k);
  EXPECT_NE(it, m.end()) << k;
  return it == m.end() ? NAN : std::stod(it->second);
}
double shear(const dem::Material& m) { return m.youngs_modulus / (2 * (1 + m.poisson_ratio)); }
const dem::ContactModelSpec& pair_law(const SoilPreset& p, int a, int b) {
  for (const auto& l : p.laws)
    if ((l.a == a && l.b == b) || (l.a == b && l.b == a)) return l.spec;
  return p.default_law;
}
}  // namespace

TEST(TillagePresets, YrdLoamHasSeed000CalibratedValues) {
  const SoilPreset p = soil_preset("yrd-loam", Scale::paper);
  EXPECT_DOUBLE_EQ(p.default_law.friction, 0.65);
  EXPECT_DOUBLE_EQ(p.default_law.cohesion_energy_density, 2415);
  EXPECT_DOUBLE_EQ(p.default_law.rolling_friction, 0.225);
  EXPECT_DOUBLE_EQ(p.default_law.restitution, 0.22);
  EXPECT_EQ(p.default_law.normal, dem::NormalModel::hysteretic_spring);
  EXPECT_EQ(p.default_law.cohesion, dem::CohesionModel::edem_linear_v2);
  const auto& st = pair_law(p, 0, p.tool_material);
  EXPECT_DOUBLE_EQ(st.friction, 0.74);
  EXPECT_DOUBLE_EQ(st.cohesion_energy_density, 2142);
  EXPECT_DOUBLE_EQ(st.restitution, 0.36);
  EXPECT_DOUBLE_EQ(p.materials[0].yield_strength, 41402);
  EXPECT_NEAR(shear(p.materials[0]), 1.82e6, 1e-6);
  EXPECT_DOUBLE_EQ(p.nominal_radius, 0.004);
  EXPECT_DOUBLE_EQ(dem::min_factor(p.size), 0.95);
  EXPECT_DOUBLE_EQ(dem::max_factor(p.size), 1.05);
  EXPECT_DOUBLE_EQ(p.bulk_density, 1563);
  EXPECT_DOUBLE_EQ(p.bin.depth, 0.25);
  EXPECT_DOUBLE_EQ(p.paper_particle_count, 960352);
  const SoilPreset q = soil_preset("yrd-loam", Scale::quick);
  EXPECT_DOUBLE_EQ(q.nominal_radius, 0.008);
  EXPECT_DOUBLE_EQ(q.default_law.friction, 0.65);  // laws do not change with the scale
}

TEST(TillagePresets, AgreeWithTheDataFiles) {
  const auto d0 = data_file("seed000_soil.csv");
  const SoilPreset p0 = soil_preset("yrd-loam", Scale::paper);
  EXPECT_DOUBLE_EQ(p0.materials[0].density, num(d0, "particle_density"));
  EXPECT_NEAR(shear(p0.materials[0]), num(d0, "particle_shear_modulus"), 1e-6);
  EXPECT_DOUBLE_EQ(p0.materials[0].poisson_ratio, num(d0, "particle_poisson_ratio"));
  EXPECT_DOUBLE_EQ(p0.materials[1].density, num(d0, "steel_density"));
  EXPECT_NEAR(shear(p0.materials[1]), num(d0, "steel_shear_modulus"), 1);
  EXPECT_DOUBLE_EQ(p0.default_law.friction, num(d0, "soil_soil_static_friction"));
  EXPECT_DOUBLE_EQ(p0.default_law.cohesion_energy_density, num(d0, "soil_soil_cohesion_energy_density"));
  EXPECT_DOUBLE_EQ(pair_law(p0, 0, 1).cohesion_energy_density, num(d0, "soil_steel_adhesion_energy_density"));
  EXPECT_DOUBLE_EQ(pair_law(p0, 0, 1).rolling_friction, num(d0, "soil_steel_rolling_friction"));
  EXPECT_DOUBLE_EQ(p0.default_law.tangential_stiffness_factor, num(d0, "stiffness_factor"));
  EXPECT_DOUBLE_EQ(p0.bulk_density, num(d0, "wet_bulk_density"));
  EXPECT_DOUBLE_EQ(2e3 * p0.nominal_radius, num(d0, "particle_diameter"));

  const auto d1 = data_file("seed001_soil.csv");
  const SoilPreset p1 = soil_preset("tobacco-clay", Scale::paper);
  EXPECT_DOUBLE_EQ(p1.default_law.surface_energy, num(d1, "jkr_surface_energy"));
  EXPECT_DOUBLE_EQ(p1.default_law.friction, num(d1, "soil_soil_static_friction"));
  EXPECT_DOUBLE_EQ(p1.default_law.restitution, num(d1, "soil_soil_restitution"));
  EXPECT_NEAR(shear(p1.materials[0]), num(d1, "soil_shear_modulus"), 1e-6);
  ASSERT_TRUE(p1.bond.has_value());
  EXPECT_DOUBLE_EQ(p1.bond->normal_stiffness, num(d1, "bond_normal_stiffness"));
  EXPECT_DOUBLE_EQ(p1.bond->shear_stiffness, num(d1, "bond_tangential_stiffness"));
  EXPECT_DOUBLE_EQ(p1.bond->critical_normal_stress, num(d1, "bond_critical_normal_stress"));
  EXPECT_DOUBLE_EQ(p1.bond->critical_shear_stress, num(d1, "bond_critical_tangential_stress"));
  EXPECT_DOUBLE_EQ(pair_law(p1, 0, p1.tool_material).friction, num(d1, "soil_steel_static_friction"));
  EXPECT_DOUBLE_EQ(1e3 * p1.nominal_radius, num(d1, "particle_radius"));
  ASSERT_EQ(p1.layers.size(), 3u);
  EXPECT_TRUE(p1.layers[2].bonded);
  EXPECT_FALSE(p1.layers[0].bonded);
  EXPECT_DOUBLE_EQ(p1.layers[1].top, 0.08);
  EXPECT_DOUBLE_EQ(p1.layers[2].top, 0.2);

  const auto d2 = data_file("seed002_soil.csv");
  const SoilPreset p2 = soil_preset("sandy-loam-stones", Scale::paper);
  EXPECT_DOUBLE_EQ(p2.default_law.surface_energy, num(d2, "soil_surface_energy"));
  EXPECT_NEAR(shear(p2.materials[0]), num(d2, "soil_shear_modulus"), 1e-3);
  EXPECT_DOUBLE_EQ(p2.default_law.friction, num(d2, "soil_soil_static_friction"));
  EXPECT_DOUBLE_EQ(pair_law(p2, 0, p2.tool_material).restitution, num(d2, "soil_steel_restitution"));
  EXPECT_DOUBLE_EQ(1e3 * p2.nominal_radius, num(d2, "particle_radius"));
  ASSERT_EQ(p2.inclusions.size(), 1u);
  EXPECT_DOUBLE_EQ(dem::max_factor(p2.inclusions[0].size), 0.9);

  const auto d4 = data_file("seed004_soil.csv");
  const SoilPreset p4 = soil_preset("xinjiang-sand", Scale::paper);
  EXPECT_DOUBLE_EQ(p4.default_law.restitution, num(d4, "soil_soil_restitution"));
  EXPECT_DOUBLE_EQ(p4.default_law.friction, num(d4, "soil_soil_static_friction"));
  EXPECT_DOUBLE_EQ(p4.default_law.rolling_friction, num(d4, "soil_soil_rolling_friction"));
  EXPECT_DOUBLE_EQ(pair_law(p4, 0, 1).friction, num(d4, "soil_steel_static_friction"));
  EXPECT_DOUBLE_EQ(p4.materials[0].density, num(d4, "soil_density"));
  EXPECT_NEAR(shear(p4.materials[1]), num(d4, "steel_shear_modulus"), 1e-3);
  EXPECT_EQ(p4.default_law.cohesion, dem::CohesionModel::none);
}

TEST(TillagePresets, UnknownNamesListTheValidOnes) {
  try {
    soil_preset("clay-loam");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("clay-loam"), std::string::npos) << m;
    for (const auto& n : soil_preset_names()) EXPECT_NE(m.find(n), std::string::npos) << m;
  }
  EXPECT_THROW(scale_from_name("huge"), InputError);
  EXPECT_EQ(scale_from_name("paper"), Scale::paper);
}

TEST(TillagePresets, EveryPresetIsConsistentAndBuildsItsContactTable) {
  for (const auto& n : soil_preset_names())
    for (Scale s : {Scale::quick, Scale::paper}) {
      const SoilPreset p = soil_preset(n, s);
      SCOPED_TRACE(n + " " + scale_name(s));
      EXPECT_NO_THROW(contact_table(p));
      ASSERT_FALSE(p.layers.empty());
      EXPECT_DOUBLE_EQ(p.layers.front().top, 0.0);
      for (std::size_t k = 1; k < p.layers.size(); ++k) EXPECT_DOUBLE_EQ(p.layers[k].top, p.layers[k - 1].bottom);
      EXPECT_DOUBLE_EQ(p.layers.back().bottom, p.bin.depth);
      EXPECT_EQ(p.tool_material, int(p.materials.size()) - 1);
      const double dt = bed_time_step(p, 0.2);
      EXPECT_TRUE(dt > 0 && std::isfinite(dt));
      if (s == Scale::quick) EXPECT_DOUBLE_EQ(p.nominal_radius, 0.008);
    }
}

TEST(TillagePresets, TimeStepIsATwentiethOfTheHystereticPeriod) {
  // yrd-loam quick: r_min = 0.95 * 8 mm; K_2/m* = 5 r Y/(e^2 m) (seed 004
  // eqs 3-4), e = 0.22 soil-soil; 2 pi / omega / 20 = 1.2048e-4 s, below
  // 0.2 T_R = 1.92e-4 s.
  const SoilPreset p = soil_preset("yrd-loam", Scale::quick);
  const double r = 0.0076, m = 2600 * 4.0 / 3.0 * M_PI * r * r * r;
  const double w = std::sqrt(5 * r * 41402 / (0.22 * 0.22 * m));
  EXPECT_NEAR(bed_time_step(p, 0.2), 2 * M_PI / w / 20, 1e-12);
  EXPECT_NEAR(bed_time_step(p, 0.2), 1.2048e-4, 1e-7);
}
