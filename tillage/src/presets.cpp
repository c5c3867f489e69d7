// Soil presets of the seed papers. Every number cites its table; the same
// numbers are in tillage/data/seed00N_soil.csv and test_tillage_bin checks
// that the two agree. Assumptions (values a paper does not give) are listed
// in each preset's `notes` and in docs/tillage.md.
#include "biotill/tillage/presets.hpp"

#include <functional>
#include <map>

#include "biotill/common/error.hpp"

namespace biotill::tillage {

namespace {
using dem::CohesionModel;
using dem::ContactModelSpec;
using dem::Material;
using dem::NormalModel;
using dem::RollingModel;
using dem::TangentialModel;

// E = 2G(1 + nu): the papers give shear moduli, the engine takes E.
Material mat(const std::string& name, double rho, double G, double nu, double yield = 0) {
  return Material{name, rho, 2 * G * (1 + nu), nu, yield};
}

ContactModelSpec law(NormalModel n, double e, double mu, double mur) {
  ContactModelSpec s;
  s.normal = n;
  s.tangential = TangentialModel::history;
  s.rolling = mur > 0 ? RollingModel::edem_standard : RollingModel::none;  // EDEM standard rolling friction
  s.restitution = e;
  s.friction = mu;
  s.rolling_friction = mur;
  return s;
}

// Quick scale: 8 mm radius particles (16 mm diameter) in a 0.8 x 0.25 m bin,
// about 10-20k particles; depth as given.
constexpr double kQuickRadius = 0.008;

void apply_quick(SoilPreset& p, double depth) {
  p.notes.push_back("quick scale: nominal radius " + std::to_string(p.nominal_radius * 1e3) +
                    " mm -> 8 mm, bin " + std::to_string(p.bin.length) + " x " + std::to_string(p.bin.width) +
                    " m -> 0.8 x 0.25 m");
  p.nominal_radius = kQuickRadius;
  p.bin = BinSize{0.8, 0.25, depth};
  p.paper_particle_count = 0;
}

// Seed 000 (Zhao et al. 2026, Yellow River Delta saline loam): Tables 1-2 with
// the calibrated values of section 2.3 (tillage/data/seed000_soil.csv).
SoilPreset yrd_loam(Scale s) {
  SoilPreset p;
  p.name = "yrd-loam";
  p.title = "Yellow River Delta saline loam (hysteretic spring + linear cohesion)";
  p.provenance = "seed 000 (Zhao et al. 2026, INMATEH 78) Tables 1-2, calibrated values of section 2.3";
  // Table 2 particle: rho 2600, G 1.82 MPa, nu 0.37; calibrated yield strength 41402 Pa.
  p.materials.push_back(mat("soil", 2600, 1.82e6, 0.37, 41402));
  // Table 2 steel: rho 7865, G 79 GPa, nu 0.3. Yield strength: 65Mn ~430 MPa
  // (only min(Y_soil, Y_steel) enters K_1, seed 004 eq 3, so it never matters).
  p.materials.push_back(mat("steel", 7865, 7.9e10, 0.3, 4.3e8));
  p.tool_material = 1;
  ContactModelSpec ss = law(NormalModel::hysteretic_spring, 0.22, 0.65, 0.225);
  ss.cohesion = CohesionModel::edem_linear_v2;
  ss.cohesion_energy_density = 2415;       // calibrated (Table 2 initial 10540)
  ss.tangential_stiffness_factor = 0.95;   // Table 2 stiffness factor
  ContactModelSpec st = law(NormalModel::hysteretic_spring, 0.36, 0.74, 0.25);
  st.cohesion = CohesionModel::edem_linear_v2;
  st.cohesion_energy_density = 2142;       // calibrated adhesion (Table 2 initial 1500)
  st.tangential_stiffness_factor = 0.95;
  p.default_law = ss;
  p.laws = {{0, 1, st}};
  p.nominal_radius = 0.004;                // 8 mm diameter
  p.size = dem::SizeDistribution::uniform_factor(0.95, 1.05);
  p.layers = {{"soil", 0, 0.25, 0, false}};
  p.bulk_density = 1563;                   // Table 1 wet bulk density
  p.bin = BinSize{2.0, 0.6, 0.25};         // section 5.1: 2000 x 600 x 800 mm filled, cut to 250 mm
  p.paper_particle_count = 960352;
  p.notes = {"linear cohesion taken as EDEM Linear Cohesion V2 (the paper says 'linear cohesion'; seed 003 uses V2)",
             "Table 2 damping factor 0.05 not used: the engine's hysteretic spring has no viscous damping (docs/dem.md)",
             "the paper fills 800 mm and cuts to 250 mm; we fill by mass to the working depth plus 15 % and trim"};
  if (s == Scale::quick) apply_quick(p, 0.2), p.layers[0].bottom = 0.2;
  return p;
}

// Seed 001 (Guo et al., tobacco field): Table 2 soil, Table 3 steel, three
// layers (section 2.2): JKR in L1 (0-80 mm) and L2 (80-200 mm), Hertz-Mindlin
// with bonding in the core layer L3 (200-300 mm).
SoilPreset tobacco_clay(Scale s) {
  SoilPreset p;
  p.name = "tobacco-clay";
  p.title = "tobacco-field clay (JKR top layers + bonded core layer)";
  p.provenance = "seed 001 (Guo et al., tobacco-field rotary tiller) section 2.2, Tables 1-3";
  for (const char* n : {"soil-L1", "soil-L2", "soil-L3"}) p.materials.push_back(mat(n, 2680, 1.2e6, 0.38));
  p.materials.push_back(mat("steel", 7830, 7.27e10, 0.35));
  p.tool_material = 3;
  ContactModelSpec jkr = law(NormalModel::jkr, 0.55, 0.84, 0.1);
  jkr.surface_energy = 12.73;  // Table 2
  ContactModelSpec hm = law(NormalModel::hertz, 0.55, 0.84, 0.1);
  ContactModelSpec steel = law(NormalModel::hertz, 0.3, 0.6, 0.1);  // Table 3
  p.default_law = jkr;         // every pair touching L1 or L2
  p.laws = {{2, 2, hm}, {0, 3, steel}, {1, 3, steel}, {2, 3, steel}};
  p.bond = dem::BondParams{2.4e6, 1.7e6, 2.35e5, 1.86e5, 1.0};  // Table 2 bonding parameters
  p.nominal_radius = 0.003;
  p.size = dem::SizeDistribution::normal_factor(1.0, 0.05, 0.85, 1.15);
  p.layers = {{"L1", 0, 0.08, 0, false}, {"L2", 0.08, 0.2, 1, false}, {"L3", 0.2, 0.3, 2, true}};
  p.bulk_density = 0;
  p.bin = BinSize{1.5, 0.4, 0.3};
  p.paper_particle_count = 1.2e6;
  p.notes = {"multi-sphere shapes of Table 1 (34:26:20:20) replaced by single spheres",
             "Table 2 'dynamic friction' used as rolling friction (EDEM standard rolling)",
             "normal size factor (mean 1, sd 0.05) truncated to [0.85, 1.15]",
             "soil-steel contact: Hertz-Mindlin without JKR (Table 3 gives no soil-steel surface energy)",
             "bin: section 2.2 gives 1500 x 400 x 450 mm with layers to 300 mm; filled to 300 mm",
             "no bulk density reported: filled to solid fraction 0.55"};
  if (s == Scale::quick) apply_quick(p, 0.3);
  return p;
}

// Seed 002 (Agriculture 2025, sandy loam with stones): Table 1, section 2.4.
SoilPreset sandy_loam_stones(Scale s) {
  SoilPreset p;
  p.name = "sandy-loam-stones";
  p.title = "sandy loam with stones (Hertz-Mindlin + JKR)";
  p.provenance = "seed 002 (Agriculture 2025, DEM-MBD rotary blade wear) Table 1, section 2.4";
  p.materials.push_back(mat("soil", 1600, 5.6e7, 0.35));
  // Stones: the paper gives no stone properties; soil elastic constants (keeps
  // the time step) and a mineral density of 2650 kg/m^3 are assumptions.
  p.materials.push_back(mat("stone", 2650, 5.6e7, 0.35));
  p.materials.push_back(mat("steel", 7850, 7.86e10, 0.28));
  p.tool_material = 2;
  ContactModelSpec ss = law(NormalModel::jkr, 0.25, 0.30, 0.14);
  ss.surface_energy = 5.75;    // Table 1
  ContactModelSpec stone = law(NormalModel::hertz, 0.25, 0.30, 0.14);
  ContactModelSpec steel = law(NormalModel::hertz, 0.50, 0.50, 0.05);
  p.default_law = ss;
  p.laws = {{1, 1, stone}, {0, 1, stone}, {0, 2, steel}, {1, 2, steel}};
  p.nominal_radius = 0.005;    // section 2.4: 2.5 mm enlarged once to 5 mm
  p.size = dem::SizeDistribution::uniform_factor(0.9, 1.1);
  p.layers = {{"topsoil", 0, 0.15, 0, false}};
  p.inclusions = {{"stones", 1, "topsoil", 0.05, 0.01, dem::SizeDistribution::uniform_factor(0.3, 0.9)}};
  p.bulk_density = 0;
  p.bin = BinSize{1.2, 0.3, 0.15};
  p.notes = {"single/double/triple-sphere soil particles replaced by single spheres",
             "Table 1 'kinetic friction' used as rolling friction",
             "stones: radius factor 0.3-0.9 (section 2.4) of an assumed 10 mm nominal radius, 5 % of the particles,"
             " soil elastic constants, density 2650 kg/m^3 (not in the paper)",
             "no bulk density reported: filled to solid fraction 0.55",
             "bin: the 300 x 300 x 1200 mm block factory taken as 1200 long, 300 wide, filled to 150 mm"};
  if (s == Scale::quick) {
    apply_quick(p, 0.15);
    p.inclusions[0].nominal_radius = 0.016;  // keeps stones larger than the soil particles
  }
  return p;
}

// Seed 004 (Zhang et al. 2022, Xinjiang sandy soil): Tables 1-2, hysteretic
// spring, no cohesion (section 2.2: "JKR surface energy is not considered").
SoilPreset xinjiang_sand(Scale s) {
  SoilPreset p;
  p.name = "xinjiang-sand";
  p.title = "Xinjiang (Shihezi) sandy soil (hysteretic spring, no cohesion)";
  p.provenance = "seed 004 (Zhang et al. 2022, Appl. Sci. 12 8177) Tables 1-2, section 2.3";
  // Yield strength: not in the paper; seed 000's calibrated 41402 Pa assumed.
  p.materials.push_back(mat("soil", 1250, 1.0e6, 0.36, 41402));
  p.materials.push_back(mat("steel", 7850, 0.25e10, 0.37, 4.3e8));  // Table 1 as printed
  p.tool_material = 1;
  p.default_law = law(NormalModel::hysteretic_spring, 0.43, 0.24, 0.50);
  p.laws = {{0, 1, law(NormalModel::hysteretic_spring, 0.52, 0.3, 0.06)}};
  p.nominal_radius = 0.003;   // Figure 7a single sphere "6 mm" read as the diameter
  p.size = dem::SizeDistribution::uniform_factor(0.95, 1.05);
  p.layers = {{"soil", 0, 0.25, 0, false}};
  p.bulk_density = 0;
  p.bin = BinSize{1.2, 0.6, 0.25};
  p.paper_particle_count = 1.8e6;
  p.notes = {"yield strength not given: seed 000's calibrated 41402 Pa assumed",
             "double- and triple-sphere templates replaced by single spheres; size spread 0.95-1.05 assumed",
             "no bulk density reported: filled to solid fraction 0.55"};
  if (s == Scale::quick) apply_quick(p, 0.2), p.layers[0].bottom = 0.2;
  return p;
}

// Issue 8 benchmark soil: seed 000 Table 2 (the initial values EDEM used to
// generate and settle the assembly, not the section 2.3 calibration) with laws
// LIGGGHTS 3.8 reproduces exactly (docs/liggghts.md): Hertz-Mindlin instead of
// the hysteretic spring, SJKR for the linear cohesion, EPSD2 rolling.
SoilPreset hm_cohesive_loam(Scale s) {
  SoilPreset p;
  p.name = "hm-cohesive-loam";
  p.title = "benchmark loam: seed 000 Table 2 initial values with Hertz-Mindlin, SJKR cohesion and EPSD2 rolling (LIGGGHTS-exportable)";
  p.provenance = "benchmark soil: seed 000 (Zhao et al. 2026, INMATEH 78) Table 2 initial values with "
                 "Hertz-Mindlin instead of the hysteretic spring; Table 1 bulk density";
  // Table 2: rho 2600, nu 0.37; E = 5 MPa (rounded: Table 2's G 1.82 MPa gives 2G(1 + nu) = 4.99 MPa).
  p.materials.push_back(Material{"soil", 2600, 5.0e6, 0.37, 0});
  p.materials.push_back(mat("steel", 7865, 7.9e10, 0.3));  // Table 2 steel: rho 7865, G 79 GPa, nu 0.3
  p.tool_material = 1;
  auto hm = [](double e, double mu, double mur, double k) {  // law() with LIGGGHTS' sjkr and epsd2
    ContactModelSpec c = law(NormalModel::hertz, e, mu, mur);
    c.cohesion = CohesionModel::sjkr;
    c.rolling = RollingModel::epsd2;
    c.cohesion_energy_density = k;
    return c;
  };
  p.default_law = hm(0.22, 0.5, 0.28, 10540);  // Table 2 soil-soil: e, friction, rolling, cohesion energy density
  p.laws = {{0, 1, hm(0.36, 0.5, 0.17, 1500)}};  // Table 2 soil-steel: e, friction, rolling, adhesion
  p.nominal_radius = 0.004;                     // Table 2: 8 mm diameter, 0.95-1.05
  p.size = dem::SizeDistribution::uniform_factor(0.95, 1.05);
  p.layers = {{"soil", 0, 0.25, 0, false}};
  p.bulk_density = 1563;                        // Table 1 wet bulk density
  p.bin = BinSize{2.0, 0.6, 0.25};              // seed 000 section 5.1, as yrd-loam
  p.notes = {"laws chosen so that LIGGGHTS 3.8 reproduces them exactly, not seed 000's: Hertz-Mindlin instead of the hysteretic spring "
             "(Table 2 yield strength 70000 Pa, damping 0.05 and stiffness factor 0.95 unused), SJKR instead of "
             "EDEM Linear Cohesion, EPSD2 instead of EDEM standard rolling",
             "Table 2 initial values (friction 0.5, rolling 0.28 / 0.17, cohesion 10540 / 1500 J/m^3), not the "
             "section 2.3 calibration that yrd-loam uses",
             "E = 5 MPa, rounded (Table 2: G = 1.82 MPa, E = 2G(1 + nu) = 4.99 MPa)"};
  if (s == Scale::quick) apply_quick(p, 0.2), p.layers[0].bottom = 0.2;
  return p;
}

const std::map<std::string, std::function<SoilPreset(Scale)>>& registry() {
  static const std::map<std::string, std::function<SoilPreset(Scale)>> r = {
      {"yrd-loam", yrd_loam},
      {"tobacco-clay", tobacco_clay},
      {"sandy-loam-stones", sandy_loam_stones},
      {"xinjiang-sand", xinjiang_sand},
      {"hm-cohesive-loam", hm_cohesive_loam}};
  return r;
}
}  // namespace

Scale scale_from_name(const std::string& name) {
  if (name == "quick") return Scale::quick;
  if (name == "paper") return Scale::paper;
  throw InputError("soil scale '" + name + "' is not known (valid: quick, paper)");
}

std::string scale_name(Scale s) { return s == Scale::quick ? "quick" : "paper"; }

std::vector<std::string> soil_preset_names() {
  return {"yrd-loam", "tobacco-clay", "sandy-loam-stones", "xinjiang-sand", "hm-cohesive-loam"};
}

SoilPreset soil_preset(const std::string& name, Scale scale) {
  auto it = registry().find(name);
  if (it == registry().end()) {
    std::string valid;
    for (const auto& n : soil_preset_names()) valid += (valid.empty() ? "" : ", ") + n;
    throw InputError("soil preset '" + name + "' is not known (valid: " + valid + ")");
  }
  SoilPreset p = it->second(scale);
  p.scale = scale;
  return p;
}

dem::ContactTable contact_table(const SoilPreset& p) {
  dem::ContactTable t(p.materials, p.default_law);
  for (const auto& l : p.laws) t.set(l.a, l.b, l.spec);
  return t;
}

}  // namespace biotill::tillage
