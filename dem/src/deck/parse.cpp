// Deck parsing: YAML -> Deck, with every reference and value checked
// (docs/deck.md). Meshes are read and checked in mesh_load.cpp, the time
// step resolved in time_step.cpp.
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

#include "biotill/common/error.hpp"
#include "biotill/dem/contact_registry.hpp"
#include "biotill/dem/deck.hpp"
#include "deck_internal.hpp"
#include "yaml_reader.hpp"

namespace biotill::dem {

using detail::Reader;
using detail::Where;

namespace {

bool known(const Deck& d, const std::string& m) {
  for (const auto& x : d.materials)
    if (x.name == m) return true;
  return false;
}

std::string defined_materials(const Deck& d) {
  std::string s;
  for (const auto& m : d.materials) s += (s.empty() ? "" : ", ") + m.name;
  return s;
}

std::string material_ref(const Reader& r, const YAML::Node& map, const Where& w, const Deck& d) {
  const std::string m = r.string(map, w, "material");
  if (!known(d, m))
    r.fail(map["material"], w.key("material"),
           "material '" + m + "' is not defined in materials (defined: " + defined_materials(d) + ")");
  return m;
}

// Keys that belong to another variant (a box wall's 'normal') are errors, not
// silently ignored.
void only_for(const Reader& r, const YAML::Node& n, const Where& w, const std::string& type,
              std::initializer_list<const char*> keys) {
  for (const char* k : keys)
    if (n[k]) r.fail(n[k], w.key(k), std::string("does not apply to type '") + type + "'");
}

void parse_materials(const Reader& r, const YAML::Node& root, Deck& d) {
  const Where top;
  const auto list = r.list(root, top, "materials");
  if (list.empty()) r.fail(root, top.key("materials"), "at least one material is required");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node& n = list[i];
    const Where w = top.key("materials").item(i);
    r.check_map(n, w);
    Material m;
    m.name = r.string(n, w, "name");
    if (known(d, m.name)) r.fail(n["name"], w.key("name"), "material '" + m.name + "' is defined twice");
    m.density = r.number(n, w, "density");
    m.poisson_ratio = r.number(n, w, "poisson_ratio");
    const auto E = r.opt_number(n, w, "youngs_modulus");
    const auto G = r.opt_number(n, w, "shear_modulus");
    if (E && G) r.fail(n, w, "give youngs_modulus or shear_modulus, not both");
    if (!E && !G) r.fail(n, w, "give youngs_modulus or shear_modulus");
    m.youngs_modulus = E ? *E : 2.0 * *G * (1.0 + m.poisson_ratio);  // isotropic E = 2G(1+nu)
    m.yield_strength = r.number(n, w, "yield_strength");
    try {
      validate(m);
    } catch (const InputError& e) {
      r.fail(n, w, e.what());
    }
    d.materials.push_back(m);
  }
}

void parse_contacts(const Reader& r, const YAML::Node& root, Deck& d) {
  const Where top;
  const auto list = r.list(root, top, "contacts");
  ContactTable table(d.materials, ContactModelSpec{});  // validates each spec as it is set
  std::set<std::pair<int, int>> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node& n = list[i];
    const Where w = top.key("contacts").item(i);
    r.check_map(n, w);
    const auto pair = r.list(n, w, "materials");
    if (pair.size() != 2) r.fail(n["materials"], w.key("materials"), "expected two material names");
    DeckContact c;
    std::string names[2];
    for (int k = 0; k < 2; ++k) {
      if (!pair[k].IsScalar()) r.fail(pair[k], w.key("materials"), "expected a material name");
      names[k] = pair[k].Scalar();
      if (!known(d, names[k]))
        r.fail(pair[k], w.key("materials"),
               "material '" + names[k] + "' is not defined in materials (defined: " + defined_materials(d) +
                   ")");
    }
    c.material_a = names[0];
    c.material_b = names[1];
    const int a = d.material_index(names[0]), b = d.material_index(names[1]);
    if (!seen.insert({std::min(a, b), std::max(a, b)}).second)
      r.fail(n, w, "pair (" + names[0] + ", " + names[1] + ") has a contact law already");
    ContactModelSpec& s = c.spec;
    s.normal = normal_model(r.string(n, w, "normal"));
    s.tangential = tangential_model(r.string(n, w, "tangential"));
    s.cohesion = cohesion_model(r.string(n, w, "cohesion"));
    s.rolling = rolling_model(r.string(n, w, "rolling"));
    s.restitution = r.number(n, w, "restitution");
    s.friction = r.number(n, w, "friction");
    s.rolling_friction = r.number(n, w, "rolling_friction");
    s.cohesion_energy_density = r.number(n, w, "cohesion_energy_density");
    s.surface_energy = r.number(n, w, "surface_energy");
    s.characteristic_velocity = r.number(n, w, "characteristic_velocity");
    s.coefficient_max_elastic_stiffness = r.number(n, w, "coefficient_max_elastic_stiffness");
    s.coefficient_adhesion_stiffness = r.number(n, w, "coefficient_adhesion_stiffness");
    s.coefficient_plasticity_depth = r.number(n, w, "coefficient_plasticity_depth");
    s.tangential_stiffness_factor = r.number(n, w, "tangential_stiffness_factor");
    s.tangential_damping = r.boolean(n, w, "tangential_damping");
    s.tangential_reduce = r.boolean(n, w, "tangential_reduce");
    if (s.cohesion != CohesionModel::none && !(s.cohesion_energy_density > 0))
      r.warn(n, w, "cohesion '" + name_of(s.cohesion) + "' with cohesion_energy_density 0 adds no force");
    if (s.normal == NormalModel::jkr && !(s.surface_energy > 0))
      r.warn(n, w, "normal 'jkr' with surface_energy 0 is plain Hertz");
    try {
      table.set(a, b, s);
    } catch (const InputError& e) {
      r.fail(n, w, e.what());
    }
    d.contacts.push_back(c);
  }
}

void parse_templates(const Reader& r, const YAML::Node& root, Deck& d) {
  const Where top;
  const auto list = r.list(root, top, "templates");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node& n = list[i];
    const Where w = top.key("templates").item(i);
    r.check_map(n, w);
    DeckTemplate t;
    t.name = r.string(n, w, "name");
    for (const auto& o : d.templates)
      if (o.name == t.name) r.fail(n["name"], w.key("name"), "template '" + t.name + "' is defined twice");
    t.material = material_ref(r, n, w, d);
    const auto rad = r.opt_number(n, w, "radius");
    const auto spheres = r.list(n, w, "spheres");
    if (rad && !spheres.empty()) r.fail(n, w, "give radius (a sphere) or spheres (a clump), not both");
    if (!rad && spheres.empty()) r.fail(n, w, "give radius (a sphere) or spheres (a clump)");
    if (rad) {
      if (!(*rad > 0)) r.fail(n["radius"], w.key("radius"), "must be > 0 m");
      t.radius = *rad;
    }
    for (std::size_t k = 0; k < spheres.size(); ++k) {
      const Where ws = w.key("spheres").item(k);
      r.check_map(spheres[k], ws);
      DeckSphere s{r.vec3(spheres[k], ws, "offset"), r.number(spheres[k], ws, "radius")};
      if (!(s.radius > 0)) r.fail(spheres[k]["radius"], ws.key("radius"), "must be > 0 m");
      t.spheres.push_back(s);
    }
    if (n["size"]) {
      const YAML::Node z = n["size"];
      const Where wz = w.key("size");
      r.check_map(z, wz);
      t.size.kind = size_kind(r.string(z, wz, "distribution"));
      t.size.min = r.number(z, wz, "min");
      t.size.max = r.number(z, wz, "max");
      t.size.mean = r.number(z, wz, "mean");
      t.size.sd = r.number(z, wz, "sd");
      if (t.size.kind == SizeDistribution::Kind::uniform && !z["mean"]) t.size.mean = 0.5 * (t.size.min + t.size.max);
      if (t.size.kind == SizeDistribution::Kind::normal && !(z["min"] && z["max"])) {
        // Untruncated bounds default to mean -/+ 3 sd (99.7 % kept).
        if (!z["min"]) t.size.min = std::max(1e-3, t.size.mean - 3 * t.size.sd);
        if (!z["max"]) t.size.max = t.size.mean + 3 * t.size.sd;
      }
      if (t.is_clump() && t.size.kind != SizeDistribution::Kind::constant)
        r.fail(z, wz, "clump templates take no size distribution (their size is that of their spheres); "
                      "use distribution: constant or single spheres");
      try {
        validate(t.size, "size distribution");
      } catch (const InputError& e) {
        r.fail(z, wz, e.what());
      }
    }
    d.templates.push_back(t);
  }
}

void parse_insertions(const Reader& r, const YAML::Node& root, Deck& d) {
  const Where top;
  const auto list = r.list(root, top, "insertions");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node& n = list[i];
    const Where w = top.key("insertions").item(i);
    r.check_map(n, w);
    DeckInsertion ins;
    ins.template_name = r.string(n, w, "template");
    bool found = false;
    std::string names;
    for (const auto& t : d.templates) {
      found = found || t.name == ins.template_name;
      names += (names.empty() ? "" : ", ") + t.name;
    }
    if (!found)
      r.fail(n["template"], w.key("template"),
             "template '" + ins.template_name + "' is not defined in templates (defined: " + names + ")");
    if (n["file"]) {
      for (const char* k : {"region", "count", "bulk_density", "mass", "placement", "attempts"})
        if (n[k]) r.fail(n[k], w.key(k), "does not apply to an insertion from a file (the file gives the spheres)");
      detail::load_particle_file(r, n, w, d, ins);
      ins.velocity = r.vec3(n, w, "velocity");
      d.insertions.push_back(ins);
      continue;
    }
    if (!n["region"]) r.fail(n, w.key("region"), "missing (required unless file is given)");
    const YAML::Node g = n["region"];
    const Where wg = w.key("region");
    r.check_map(g, wg);
    const std::string type = r.string(g, wg, "type");
    auto need = [&](const char* k) {
      if (!g[k]) r.fail(g, wg.key(k), std::string("missing (required for a ") + type + ")");
    };
    if (type == "box") {
      only_for(r, g, wg, type, {"base", "axis", "radius", "length"});
      need("min");
      need("max");
      ins.region = Region::box(r.vec3(g, wg, "min"), r.vec3(g, wg, "max"));
    } else {
      only_for(r, g, wg, type, {"min", "max"});
      need("base");
      need("radius");
      need("length");
      ins.region = Region::cylinder(r.vec3(g, wg, "base"), r.vec3(g, wg, "axis"), r.number(g, wg, "radius"),
                                    r.number(g, wg, "length"));
    }
    try {
      ins.region = validated(ins.region, "region");
    } catch (const InputError& e) {
      r.fail(g, wg, e.what());
    }
    const auto count = r.opt_integer(n, w, "count");
    const auto bulk = r.opt_number(n, w, "bulk_density");
    const auto mass = r.opt_number(n, w, "mass");
    if (int(bool(count)) + int(bool(bulk)) + int(bool(mass)) != 1)
      r.fail(n, w, "give exactly one of count, bulk_density or mass");
    if (count && !(*count > 0)) r.fail(n["count"], w.key("count"), "must be > 0");
    if (bulk && !(*bulk > 0)) r.fail(n["bulk_density"], w.key("bulk_density"), "must be > 0 kg/m^3");
    if (mass && !(*mass > 0)) r.fail(n["mass"], w.key("mass"), "must be > 0 kg");
    ins.count = count.value_or(0);
    ins.bulk_density = bulk.value_or(0);
    ins.mass = mass.value_or(0);
    ins.placement = r.string(n, w, "placement") == "lattice" ? InsertionSpec::Placement::lattice
                                                              : InsertionSpec::Placement::random;
    ins.attempts_per_particle = r.integer(n, w, "attempts");
    if (!(ins.attempts_per_particle > 0)) r.fail(n["attempts"], w.key("attempts"), "must be > 0");
    ins.velocity = r.vec3(n, w, "velocity");
    d.insertions.push_back(ins);
  }
}

void parse_walls(const Reader& r, const YAML::Node& root, Deck& d) {
  const Where top;
  const auto list = r.list(root, top, "walls");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node& n = list[i];
    const Where w = top.key("walls").item(i);
    r.check_map(n, w);
    DeckWall wall;
    const std::string type = r.string(n, w, "type");
    wall.material = material_ref(r, n, w, d);
    auto need = [&](const char* k) {
      if (!n[k]) r.fail(n, w.key(k), std::string("missing (required for a ") + type + ")");
    };
    if (type == "box") {
      wall.kind = DeckWall::Kind::box;
      only_for(r, n, w, type, {"point", "normal", "velocity"});
      need("min");
      need("max");
      wall.lo = r.vec3(n, w, "min");
      wall.hi = r.vec3(n, w, "max");
      if (!(wall.lo.x < wall.hi.x && wall.lo.y < wall.hi.y && wall.lo.z < wall.hi.z))
        r.fail(n, w, "box needs min < max on every axis");
    } else {
      only_for(r, n, w, type, {"min", "max"});
      need("point");
      need("normal");
      wall.point = r.vec3(n, w, "point");
      wall.normal = r.vec3(n, w, "normal");
      wall.velocity = r.vec3(n, w, "velocity");
      if (!(norm(wall.normal) > 0)) r.fail(n["normal"], w.key("normal"), "must be non-zero");
    }
    d.walls.push_back(wall);
  }
}

// Every particle material must meet every particle and wall material through
// a law; walls never touch walls.
void check_pairs(const Reader& r, const YAML::Node& root, Deck& d) {
  std::set<std::string> particle, wall;
  for (const auto& t : d.templates) particle.insert(t.material);
  for (const auto& w : d.walls) wall.insert(w.material);
  for (const auto& m : d.meshes) wall.insert(m.material);
  auto has = [&](const std::string& a, const std::string& b) {
    for (const auto& c : d.contacts)
      if ((c.material_a == a && c.material_b == b) || (c.material_a == b && c.material_b == a)) return true;
    return false;
  };
  std::set<std::string> all = particle;
  all.insert(wall.begin(), wall.end());
  for (const auto& a : particle)
    for (const auto& b : all)
      if (!has(a, b))
        throw InputError(r.file() + ": material pair (" + a + ", " + b +
                         ") has no contact law: add an entry to contacts with materials: [" + a + ", " + b + "]");
  for (const auto& m : d.materials)
    if (!all.count(m.name))
      d.warnings.push_back(r.loc(root) + ": material '" + m.name + "' is not used by any template, wall or mesh");
}

}  // namespace

Deck parse_deck(const std::string& text, const std::string& name) {
  Deck d;
  d.path = name;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(name + ": a deck is a map of keys (docs/deck.md)");
  Reader r(name, &d.warnings);
  const Where top;
  try {
    r.check_map(root, top);
    d.duration_s = r.number(root, top, "duration");
    if (!(d.duration_s > 0)) r.fail(root["duration"], top.key("duration"), "must be > 0 s");
    const long seed = r.integer(root, top, "seed");
    if (seed < 0) r.fail(root["seed"], top.key("seed"), "must be >= 0");
    d.seed = std::uint64_t(seed);
    d.threads = int(r.integer(root, top, "threads"));
    if (d.threads < 1) r.fail(root["threads"], top.key("threads"), "must be >= 1");
    d.gravity = r.vec3(root, top, "gravity");
    for (const char* k : {"time_step", "neighbour", "outputs"})
      if (root[k]) r.check_map(root[k], top.key(k));
    const YAML::Node nb = root["neighbour"] ? root["neighbour"] : YAML::Node(YAML::NodeType::Map);
    d.skin_m = r.number(nb, top.key("neighbour"), "skin");
    if (d.skin_m < 0) r.fail(nb["skin"], top.key("neighbour").key("skin"), "must be >= 0 m");
    d.wall_slots = int(r.integer(nb, top.key("neighbour"), "wall_slots"));
    if (d.wall_slots < 1 || d.wall_slots > Simulation::kMaxWallSlots)
      r.fail(nb["wall_slots"], top.key("neighbour").key("wall_slots"),
             "must be in 1.." + std::to_string(Simulation::kMaxWallSlots));
    const YAML::Node out = root["outputs"] ? root["outputs"] : YAML::Node(YAML::NodeType::Map);
    const Where wo = top.key("outputs");
    d.outputs.timeseries_interval_s = r.number(out, wo, "timeseries_interval");
    d.outputs.vtk_interval_s = r.number(out, wo, "vtk_interval");
    d.outputs.checkpoint_interval_s = r.number(out, wo, "checkpoint_interval");
    d.outputs.directory = r.string(out, wo, "directory");
    d.outputs.particles_csv = r.boolean(out, wo, "particles_csv");
    for (const char* k : {"timeseries_interval", "vtk_interval", "checkpoint_interval"})
      if (r.number(out, wo, k) < 0) r.fail(out[k], wo.key(k), "must be >= 0 s (0 = off)");

    parse_materials(r, root, d);
    parse_contacts(r, root, d);
    parse_templates(r, root, d);
    parse_insertions(r, root, d);
    parse_walls(r, root, d);
    detail::parse_meshes(r, root, d);
    detail::parse_bonds(r, root, d);
    check_pairs(r, root, d);
    detail::resolve_time_step(r, root, d);
  } catch (const InputError&) {
    throw;
  } catch (const YAML::Exception& e) {
    throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return d;
}

Deck load_deck(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError("deck '" + path + "': cannot open the file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_deck(ss.str(), path);
}

int Deck::material_index(const std::string& name) const {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == name) return int(i);
  throw InputError(path + ": unknown material '" + name + "'");
}

const DeckTemplate& Deck::template_named(const std::string& name) const {
  for (const auto& t : templates)
    if (t.name == name) return t;
  throw InputError(path + ": unknown template '" + name + "'");
}

double DeckTemplate::bounding_radius() const {
  if (!is_clump()) return radius;
  double b = 0;
  for (const auto& s : spheres) b = std::max(b, norm(s.offset) + s.radius);
  return b;
}

double DeckTemplate::smallest_radius() const {
  if (!is_clump()) return radius;
  double m = spheres.front().radius;
  for (const auto& s : spheres) m = std::min(m, s.radius);
  return m;
}

double ramped_omega(double omega, double ramp_s, double t) {
  return ramp_s > 0 && t < ramp_s ? omega * std::max(0.0, t) / ramp_s : omega;
}

double DeckMesh::omega_at(double t) const { return ramped_omega(omega_rad_s, ramp_s, t); }

}  // namespace biotill::dem
