#include "keys.hpp"

#include "biotill/common/spelling.hpp"

#include <algorithm>
#include <cstdio>

#include "biotill/dem/deck.hpp"

namespace biotill::dem::detail {

namespace {
constexpr double kNo = 1, kNone = 0;  // warn_lo > warn_hi: no range check
#define NORANGE kNo, kNone
}  // namespace

// Physical ranges are the usual values for soil DEM (seeds 000-004, EDEM and
// LIGGGHTS manuals); outside them the deck still runs, with a warning, because
// a value three decades off is usually a unit slip (1.82 for 1.82e6 Pa).
const std::vector<DeckKey>& deck_keys() {
  static const std::vector<DeckKey> k = {
      {"duration", "number", "s", "required", 1e-4, 1e3, "simulated time"},
      {"seed", "integer", "-", "1", NORANGE, "seed of every random draw (sizes, positions)"},
      {"threads", "integer", "-", "1", NORANGE, "OpenMP threads (results are identical for any count)"},
      {"gravity", "vec3", "m/s^2", "[0, 0, -9.81]", NORANGE, "gravitational acceleration"},
      {"time_step", "map", "-", "-", NORANGE, "time step: give dt or rayleigh_fraction"},
      {"time_step.dt", "number", "s", "-", 1e-8, 1e-3,
       "explicit step; must not exceed the Rayleigh time of the smallest particle"},
      {"time_step.rayleigh_fraction", "number", "-", "0.2", 0.05, 0.4,
       "step as a fraction of the Rayleigh time of the smallest particle (EDEM 0.2)"},
      {"neighbour", "map", "-", "-", NORANGE, "neighbour list"},
      {"neighbour.skin", "number", "m", "0", NORANGE,
       "Verlet skin; 0 = 0.25 x smallest diameter (engine default)"},
      {"neighbour.wall_slots", "integer", "-", "6", NORANGE,
       "simultaneous wall contacts per particle (1-32); raise for meshes sampled finer than the particles"},
      {"outputs", "map", "-", "-", NORANGE, "what the runner writes"},
      {"outputs.timeseries_interval", "number", "s", "0.001", NORANGE, "time-series CSV row interval; 0 = off"},
      {"outputs.vtk_interval", "number", "s", "0", NORANGE, "VTK snapshot interval; 0 = off"},
      {"outputs.checkpoint_interval", "number", "s", "0", NORANGE, "checkpoint interval; 0 = off"},
      {"outputs.particles_csv", "bool", "-", "false", NORANGE,
       "write particles.csv (id, material, position, radius, velocities of every sphere) at the end; input of "
       "insertions[].file"},
      {"outputs.directory", "string", "-", "\"\"", NORANGE,
       "output folder, relative to the deck; empty = the runner's default"},
      {"materials", "list", "-", "required", NORANGE, "material definitions"},
      {"materials[].name", "string", "-", "required", NORANGE, "name used by contacts, templates, walls, meshes"},
      {"materials[].density", "number", "kg/m^3", "required", 500, 20000, "solid density"},
      {"materials[].youngs_modulus", "number", "Pa", "-", 1e5, 1e12,
       "Young's modulus E (give this or shear_modulus)"},
      {"materials[].shear_modulus", "number", "Pa", "-", 1e5, 5e11,
       "shear modulus G; E = 2G(1 + nu) (EDEM input)"},
      {"materials[].poisson_ratio", "number", "-", "0.3", 0.05, 0.49, "Poisson ratio nu, in [0, 0.5]"},
      {"materials[].yield_strength", "number", "Pa", "0", 1e3, 1e10,
       "yield strength; used by normal: hysteretic_spring (seed 004 eq 3)"},
      {"contacts", "list", "-", "required", NORANGE,
       "contact law per material pair; every particle-particle and particle-wall pair needs one"},
      {"contacts[].materials", "list", "-", "required", NORANGE, "the two material names, e.g. [soil, steel]"},
      {"contacts[].normal", "hertz | hooke | hysteretic_spring | hooke_hysteresis | jkr", "-", "hertz",
       NORANGE, "normal sub-model (docs/dem.md)"},
      {"contacts[].tangential", "none | history", "-", "history", NORANGE, "tangential sub-model"},
      {"contacts[].cohesion", "none | sjkr | sjkr2 | edem_linear_v1 | edem_linear_v2", "-", "none", NORANGE,
       "cohesion sub-model"},
      {"contacts[].rolling", "none | cdt | epsd2 | edem_standard", "-", "none", NORANGE, "rolling sub-model"},
      {"contacts[].restitution", "number", "-", "0.5", 0.05, 1.0, "coefficient of restitution e, (0, 1]"},
      {"contacts[].friction", "number", "-", "0.5", 0.0, 1.5, "sliding friction mu"},
      {"contacts[].rolling_friction", "number", "-", "0", 0.0, 0.6, "rolling friction mu_r"},
      {"contacts[].cohesion_energy_density", "number", "J/m^3", "0", 0.0, 1e6,
       "cohesion energy density k (sjkr, EDEM linear cohesion)"},
      {"contacts[].surface_energy", "number", "J/m^2", "0", 0.0, 100, "JKR surface energy gamma"},
      {"contacts[].characteristic_velocity", "number", "m/s", "1", 0.01, 100,
       "hooke / hooke_hysteresis characteristic velocity"},
      {"contacts[].coefficient_max_elastic_stiffness", "number", "-", "1", 1.0, 100,
       "hooke_hysteresis k2max/k1"},
      {"contacts[].coefficient_adhesion_stiffness", "number", "-", "0", 0.0, 10, "hooke_hysteresis kc/k1"},
      {"contacts[].coefficient_plasticity_depth", "number", "-", "0", 0.0, 1, "hooke_hysteresis phi_f"},
      {"contacts[].tangential_stiffness_factor", "number", "-", "1", 0.1, 2,
       "hysteretic_spring tangential stiffness / K_1 (EDEM stiffness factor)"},
      {"contacts[].tangential_damping", "bool", "-", "true", NORANGE, "viscous tangential damping"},
      {"contacts[].tangential_reduce", "bool", "-", "false", NORANGE,
       "cohesion enters the Coulomb and rolling limits"},
      {"templates", "list", "-", "-", NORANGE, "particle templates"},
      {"templates[].name", "string", "-", "required", NORANGE, "name used by insertions"},
      {"templates[].material", "string", "-", "required", NORANGE, "material name"},
      {"templates[].radius", "number", "m", "-", 1e-5, 0.5, "single sphere radius (nominal)"},
      {"templates[].spheres", "list", "-", "-", NORANGE,
       "multi-sphere clump (instead of radius); placed as its bounding sphere, random orientation"},
      {"templates[].spheres[].offset", "vec3", "m", "[0, 0, 0]", NORANGE,
       "sphere centre from the clump reference point"},
      {"templates[].spheres[].radius", "number", "m", "required", 1e-5, 0.5, "sphere radius"},
      {"templates[].size", "map", "-", "-", NORANGE, "size distribution: scale factor of the nominal size"},
      {"templates[].size.distribution", "constant | uniform | normal", "-", "constant", NORANGE,
       "constant; uniform on [min, max]; normal(mean, sd) truncated to [min, max]"},
      {"templates[].size.min", "number", "-", "1", 0.1, 10, "lower factor (uniform bound, normal truncation)"},
      {"templates[].size.max", "number", "-", "1", 0.1, 10, "upper factor (uniform bound, normal truncation)"},
      {"templates[].size.mean", "number", "-", "1", 0.1, 10, "normal: mean factor"},
      {"templates[].size.sd", "number", "-", "0", 0.0, 1, "normal: standard deviation of the factor"},
      {"insertions", "list", "-", "-", NORANGE, "particle insertions, done in order, none overlapping"},
      {"insertions[].template", "string", "-", "required", NORANGE, "template name"},
      {"insertions[].file", "string", "-", "-", NORANGE,
       "CSV of spheres placed as they are (columns x_m, y_m, z_m, radius_m, optional vx_m_s .. wz_rad_s; a "
       "run's particles.csv), relative to the deck; instead of region and count"},
      {"insertions[].region", "map", "-", "-", NORANGE,
       "where particles are placed (wholly inside); required unless file is given"},
      {"insertions[].region.type", "box | cylinder", "-", "box", NORANGE, "region shape"},
      {"insertions[].region.min", "vec3", "m", "-", NORANGE, "box: lower corner"},
      {"insertions[].region.max", "vec3", "m", "-", NORANGE, "box: upper corner"},
      {"insertions[].region.base", "vec3", "m", "-", NORANGE, "cylinder: centre of the base disc"},
      {"insertions[].region.axis", "vec3", "-", "[0, 0, 1]", NORANGE, "cylinder: axis direction"},
      {"insertions[].region.radius", "number", "m", "-", NORANGE, "cylinder: radius"},
      {"insertions[].region.length", "number", "m", "-", NORANGE, "cylinder: length along the axis"},
      {"insertions[].count", "integer", "-", "-", NORANGE, "number of particles (or bulk_density, or mass)"},
      {"insertions[].bulk_density", "number", "kg/m^3", "-", 200, 2500,
       "particle mass per region volume (seed 000: 1563)"},
      {"insertions[].mass", "number", "kg", "-", NORANGE, "total particle mass"},
      {"insertions[].placement", "random | lattice", "-", "random", NORANGE,
       "seeded random non-overlapping, or a cubic lattice of one largest diameter"},
      {"insertions[].attempts", "integer", "-", "1000", NORANGE, "random: tries per particle before failing"},
      {"insertions[].velocity", "vec3", "m/s", "[0, 0, 0]", NORANGE, "initial velocity"},
      {"walls", "list", "-", "-", NORANGE, "analytic walls"},
      {"walls[].type", "box | plane", "-", "required", NORANGE, "six inward planes of a box, or one plane"},
      {"walls[].material", "string", "-", "required", NORANGE, "material name"},
      {"walls[].min", "vec3", "m", "-", NORANGE, "box: lower corner"},
      {"walls[].max", "vec3", "m", "-", NORANGE, "box: upper corner"},
      {"walls[].point", "vec3", "m", "-", NORANGE, "plane: a point on it"},
      {"walls[].normal", "vec3", "-", "-", NORANGE, "plane: normal pointing to the particles"},
      {"walls[].velocity", "vec3", "m/s", "[0, 0, 0]", NORANGE, "plane: translation velocity"},
      {"meshes", "list", "-", "-", NORANGE, "triangle-mesh walls from STL/OBJ files, with motion"},
      {"meshes[].file", "string", "-", "required", NORANGE, "mesh file, relative to the deck"},
      {"meshes[].material", "string", "-", "required", NORANGE, "material name"},
      {"meshes[].unit", "mm | cm | m | in", "-", "mm", NORANGE, "length unit of the file (CAD: mm)"},
      {"meshes[].allow_open", "bool", "-", "false", NORANGE,
       "accept an open (but manifold) mesh, e.g. a flat plate"},
      {"meshes[].offset", "vec3", "m", "[0, 0, 0]", NORANGE, "translation after unit conversion"},
      {"meshes[].rotation", "map", "-", "-", NORANGE, "rotation about an axis through a point"},
      {"meshes[].rotation.point", "vec3", "m", "[0, 0, 0]", NORANGE, "a point on the axis (after offset)"},
      {"meshes[].rotation.axis", "vec3", "-", "[0, 1, 0]", NORANGE, "axis direction (right-handed)"},
      {"meshes[].rotation.rpm", "number", "rev/min", "-", 0, 3000, "rate (or rad_per_s)"},
      {"meshes[].rotation.rad_per_s", "number", "rad/s", "-", 0, 300, "rate (or rpm)"},
      {"meshes[].rotation.ramp_time", "number", "s", "0", NORANGE,
       "omega rises linearly from 0 over this time; 0 = constant"},
      {"meshes[].translation", "map", "-", "-", NORANGE, "translation (superposed on rotation)"},
      {"meshes[].translation.velocity", "vec3", "m/s", "[0, 0, 0]", NORANGE,
       "velocity of the mesh and its rotation axis"},
      {"meshes[].track_loads", "bool", "-", "false", NORANGE,
       "per-triangle stresses and wear in the outputs; on whenever wear_constant is given"},
      {"meshes[].wear_constant", "number", "1/Pa", "-", 1e-15, 1e-6,
       "Archard wear constant alpha_s (m^2/N; seed 002: 1.4e-7); turns on track_loads"},
      {"meshes[].groups", "list", "-", "-", NORANGE, "named triangle sets with their own wear columns"},
      {"meshes[].groups[].name", "string", "-", "required", NORANGE,
       "group name (letters, digits, '_', '-'), used in column names"},
      {"meshes[].groups[].triangles", "list", "-", "required", NORANGE,
       "0-based triangle indices in the order of the file"},
      {"bonds", "list", "-", "-", NORANGE,
       "parallel bonds (Potyondy & Cundall 2004), formed once right after insertion"},
      {"bonds[].materials", "list", "-", "required", NORANGE, "the two particle material names, e.g. [soil, soil]"},
      {"bonds[].normal_stiffness", "number", "N/m^3", "required", 1e4, 1e12,
       "normal stiffness per unit area S_n (seed 001 Table 2: 2.4e6)"},
      {"bonds[].shear_stiffness", "number", "N/m^3", "required", 1e4, 1e12,
       "shear stiffness per unit area S_t (seed 001: 1.7e6)"},
      {"bonds[].critical_normal_stress", "number", "Pa", "required", 1e2, 1e9,
       "tensile strength sigma_c (seed 001: 2.35e5)"},
      {"bonds[].critical_shear_stress", "number", "Pa", "required", 1e2, 1e9,
       "shear strength tau_c (seed 001: 1.86e5)"},
      {"bonds[].radius_multiplier", "number", "-", "1", 0.1, 2,
       "bond disc radius R_B / min(r_i, r_j)"},
      {"bonds[].formation_gap", "number", "m", "0", NORANGE,
       "bond pairs whose surfaces are closer than this; 0 = touching only (1e-6 x radius round-off)"},
  };
  return k;
}

const DeckKey* find_key(const std::string& path) {
  for (const auto& k : deck_keys())
    if (path == k.path) return &k;
  return nullptr;
}

std::vector<std::string> child_keys(const std::string& parent) {
  std::vector<std::string> out;
  const std::string pre = parent.empty() ? "" : parent + ".";
  for (const auto& k : deck_keys()) {
    const std::string p = k.path;
    if (p.compare(0, pre.size(), pre) != 0) continue;
    std::string rest = p.substr(pre.size());
    if (rest.find('.') == std::string::npos && rest.find("[]") == std::string::npos) out.push_back(rest);
  }
  return out;
}


std::string closest_key(const std::string& parent, const std::string& key) {
  return closest_spelling(key, child_keys(parent));
}

}  // namespace biotill::dem::detail

namespace biotill::dem {

std::string deck_keys_markdown() {
  std::string s = "| key | type | unit | default | usual range | description |\n";
  s += "| --- | --- | --- | --- | --- | --- |\n";
  for (const auto& k : detail::deck_keys()) {
    std::string range = "";
    if (k.warn_lo <= k.warn_hi) {
      char b[64];
      std::snprintf(b, sizeof b, "%g – %g", k.warn_lo, k.warn_hi);
      range = b;
    }
    std::string type = k.type;
    // A '|' inside a table cell must be escaped in Markdown.
    std::string esc;
    for (char c : type) esc += c == '|' ? std::string("\\|") : std::string(1, c);
    s += std::string("| `") + k.path + "` | " + esc + " | " + k.unit + " | " + k.def + " | " + range +
         " | " + k.doc + " |\n";
  }
  return s;
}

}  // namespace biotill::dem
