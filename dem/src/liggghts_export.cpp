// Deck -> LIGGGHTS 3.8 case (docs/liggghts.md). Contact laws after
// contact-models.md: hertz §1, cohesion sjkr/sjkr2 §2, rolling epsd2/cdt §3,
// hooke and hooke/hysteresis §4, meshes §5. The script's motion was checked
// against LIGGGHTS 3.8 itself: a fix move/mesh linear given first and a
// rotate second turns the mesh about an origin that travels with it (the
// trochoid of MeshWall), and the reference_point of fix mesh/surface/stress
// (a frame_general mesh property) travels with it too, as MeshWall's pivot.
#include "biotill/dem/liggghts_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "biotill/common/atomic_write.hpp"
#include "biotill/common/error.hpp"
#include "biotill/dem/contact_table.hpp"

namespace biotill::dem {

namespace fs = std::filesystem;

namespace {

std::string num(double v) { return fmt::format("{:.17g}", v); }

struct Used {
  std::set<int> particle, wall;  // material indices
  std::vector<std::pair<int, int>> pairs;  // a <= b, particle-particle and particle-wall
};

Used used_materials(const Deck& d) {
  Used u;
  for (const auto& ins : d.insertions) u.particle.insert(d.material_index(d.template_named(ins.template_name).material));
  for (const auto& w : d.walls) u.wall.insert(d.material_index(w.material));
  for (const auto& m : d.meshes) u.wall.insert(d.material_index(m.material));
  std::set<std::pair<int, int>> s;
  for (int a : u.particle) {
    for (int b : u.particle) s.insert({std::min(a, b), std::max(a, b)});
    for (int b : u.wall) s.insert({std::min(a, b), std::max(a, b)});
  }
  u.pairs.assign(s.begin(), s.end());
  return u;
}

ContactTable deck_table(const Deck& d) {
  ContactTable t(d.materials, ContactModelSpec{});
  for (const auto& c : d.contacts) t.set(d.material_index(c.material_a), d.material_index(c.material_b), c.spec);
  return t;
}

std::string pair_name(const Deck& d, std::pair<int, int> p) {
  return "[" + d.materials[p.first].name + ", " + d.materials[p.second].name + "]";
}

[[noreturn]] void refuse(const Deck& d, const std::string& what) {
  throw InputError(d.path + ": cannot export to LIGGGHTS 3.8: " + what + " (docs/liggghts.md)");
}

// One sub-model name shared by every used pair (LIGGGHTS picks sub-models
// per pair_style, not per type pair); "" when no pair uses one.
template <class F>
std::string common_name(const Deck& d, const Used& u, const char* kind, F name_of_pair) {
  std::string name;
  std::pair<int, int> first;
  for (const auto& p : u.pairs) {
    const std::string n = name_of_pair(p);
    if (n.empty()) continue;
    if (name.empty()) {
      name = n;
      first = p;
    } else if (n != name) {
      refuse(d, fmt::format("{} model '{}' for {} and '{}' for {}: LIGGGHTS applies one {} model to every pair",
                            kind, name, pair_name(d, first), n, pair_name(d, p), kind));
    }
  }
  return name;
}

struct Model {
  std::string text;  // "model hertz tangential history ..."
  std::string normal, cohesion, rolling;
  bool tdamp = true, treduce = false;
  double vc = 0;  // characteristicVelocity (hooke, hooke/hysteresis)
};

Model map_model(const Deck& d, const Used& u, const ContactTable& t) {
  Model m;
  m.normal = common_name(d, u, "normal", [&](std::pair<int, int> p) -> std::string {
    const ContactModelSpec& s = t.spec(p.first, p.second);
    switch (s.normal) {
      case NormalModel::hertz: return "hertz";
      case NormalModel::hooke: return "hooke";
      case NormalModel::hooke_hysteresis: return "hooke/hysteresis";
      case NormalModel::hysteretic_spring:
        refuse(d, "normal law 'hysteretic_spring' (EDEM Hysteretic Spring, Walton-Braun, K1 from the yield "
                  "strength, K2 = K1/e^2) of material pair " + pair_name(d, p) +
                  ": LIGGGHTS 3.8's hooke/hysteresis is a different law (contact-models.md §4)");
      case NormalModel::jkr:
        refuse(d, "normal law 'jkr' (EDEM Hertz-Mindlin with JKR) of material pair " + pair_name(d, p) +
                  ": LIGGGHTS-PUBLIC 3.8 has no JKR model (contact-models.md §7)");
    }
    return "";
  });
  if (m.normal.empty()) m.normal = "hertz";  // no particles: any law
  for (const auto& p : u.pairs) {
    const ContactModelSpec& s = t.spec(p.first, p.second);
    if (!(s.restitution > 0.05))
      refuse(d, fmt::format("restitution {} of material pair {}: LIGGGHTS 3.8 requires 0.05 < e <= 1", s.restitution,
                            pair_name(d, p)));
  }
  // Global switches: tangential damping (of the normal model) over the pairs
  // with a tangential spring, characteristic velocity over all pairs.
  bool have_t = false;
  for (const auto& p : u.pairs) {
    const ContactModelSpec& s = t.spec(p.first, p.second);
    if (s.tangential != TangentialModel::history) continue;
    if (have_t && s.tangential_damping != m.tdamp)
      refuse(d, "tangential_damping differs between material pairs (" + pair_name(d, p) +
                    "); LIGGGHTS sets it once for every pair");
    m.tdamp = s.tangential_damping;
    have_t = true;
  }
  if (m.normal != "hertz") {
    bool have = false;
    for (const auto& p : u.pairs) {
      const double vc = t.spec(p.first, p.second).characteristic_velocity;
      if (have && vc != m.vc)
        refuse(d, fmt::format("characteristic_velocity {} of material pair {} differs from {}: LIGGGHTS' "
                              "characteristicVelocity is one scalar",
                              vc, pair_name(d, p), m.vc));
      m.vc = vc;
      have = true;
    }
  }
  m.cohesion = common_name(d, u, "cohesion", [&](std::pair<int, int> p) -> std::string {
    const ContactModelSpec& s = t.spec(p.first, p.second);
    switch (s.cohesion) {
      case CohesionModel::none: return "";
      case CohesionModel::sjkr: return "sjkr";
      case CohesionModel::sjkr2: return "sjkr2";
      case CohesionModel::edem_linear_v1:
      case CohesionModel::edem_linear_v2:
        refuse(d, "cohesion law '" + name_of(s.cohesion) + "' (EDEM Linear Cohesion) of material pair " +
                      pair_name(d, p) +
                      ": its contact area differs from LIGGGHTS' sjkr and sjkr2 (contact-models.md §6.3)");
    }
    return "";
  });
  bool have_r = false;
  for (const auto& p : u.pairs) {
    const ContactModelSpec& s = t.spec(p.first, p.second);
    if (s.cohesion == CohesionModel::none) continue;
    if (have_r && s.tangential_reduce != m.treduce)
      refuse(d, "tangential_reduce differs between cohesive material pairs (" + pair_name(d, p) +
                    "); LIGGGHTS sets it once for every pair");
    m.treduce = s.tangential_reduce;
    have_r = true;
  }
  m.rolling = common_name(d, u, "rolling", [&](std::pair<int, int> p) -> std::string {
    const ContactModelSpec& s = t.spec(p.first, p.second);
    switch (s.rolling) {
      case RollingModel::none: return "";
      case RollingModel::cdt: return "cdt";
      case RollingModel::epsd2: return "epsd2";
      case RollingModel::edem_standard:
        refuse(d, "rolling law 'edem_standard' (EDEM Standard Rolling Friction: the particle's own spin, F_n R_i) "
                  "of material pair " + pair_name(d, p) +
                  ": LIGGGHTS' cdt uses the relative spin, the elastic F_n and R* (contact-models.md §3.2, §6.1)");
    }
    return "";
  });
  // Features without a counterpart (after the laws: those name the pair).
  for (const auto& ins : d.insertions)
    if (d.template_named(ins.template_name).is_clump())
      refuse(d, "template '" + ins.template_name +
                    "' is a multi-sphere clump; LIGGGHTS' fix multisphere is not mapped by biotill");
  if (!d.bonds.empty())
    refuse(d, "bonds (parallel bonds, Potyondy & Cundall 2004): LIGGGHTS-PUBLIC 3.8 has no bonded-particle model");
  for (std::size_t k = 0; k < d.meshes.size(); ++k) {
    const DeckMesh& m = d.meshes[k];
    if (m.track_loads || m.wear_constant > 0 || !m.groups.empty())
      refuse(d, fmt::format("meshes[{}] ('{}'): Archard wear and per-triangle load tracking (wear_constant, "
                            "track_loads, groups) have no LIGGGHTS 3.8 counterpart (its only wear model is Finnie's)",
                            k, m.file));
  }
  // A pair without friction, cohesion or rolling gets a zero coefficient in
  // the shared sub-model: mu = 0 makes the history spring slide with zero
  // force (§1.5), k = 0 zero cohesion, mu_r = 0 a zero rolling torque (§3).
  m.text = "model " + m.normal + (m.tdamp ? "" : " tangential_damping off") + " tangential history";
  if (!m.cohesion.empty()) m.text += " cohesion " + m.cohesion + (m.treduce ? " tangential_reduce on" : "");
  if (!m.rolling.empty()) m.text += " rolling_friction " + m.rolling;
  return m;
}

// Type-pair matrix over all materials; pairs that never touch (wall-wall)
// get `fill`.
template <class F>
std::string matrix(const Deck& d, const Used& u, const char* name, double fill, F value) {
  const int n = int(d.materials.size());
  std::set<std::pair<int, int>> used(u.pairs.begin(), u.pairs.end());
  std::string s = fmt::format("fix m_{0} all property/global {0} peratomtypepair {1}", name, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const std::pair<int, int> p{std::min(a, b), std::max(a, b)};
      s += " " + num(used.count(p) ? value(p) : fill);
    }
  return s + "\n";
}

std::string stl_text(const DeckMesh& m, const std::string& name) {
  std::string s = "solid " + name + "\n";
  for (const auto& t : m.triangles) {
    const Vec3 A = m.vertices[t[0]], B = m.vertices[t[1]], C = m.vertices[t[2]];
    Vec3 n = cross(B - A, C - A);
    n = (1.0 / norm(n)) * n;
    s += fmt::format(" facet normal {} {} {}\n  outer loop\n", num(n.x), num(n.y), num(n.z));
    for (const Vec3& v : {A, B, C}) s += fmt::format("   vertex {} {} {}\n", num(v.x), num(v.y), num(v.z));
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid " + name + "\n";
}

struct Bounds {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  void add(Vec3 a, Vec3 b) {
    lo = {std::min(lo.x, a.x), std::min(lo.y, a.y), std::min(lo.z, a.z)};
    hi = {std::max(hi.x, b.x), std::max(hi.y, b.y), std::max(hi.z, b.z)};
  }
  void add(Vec3 p, double r) { add(p - Vec3{r, r, r}, p + Vec3{r, r, r}); }
  bool ok() const { return lo.x < hi.x && lo.y < hi.y && lo.z < hi.z; }
};

// Axis index and coordinate of an axis-aligned plane, -1 otherwise.
int plane_axis(const PlaneWall& w) {
  const double c[3] = {w.normal.x, w.normal.y, w.normal.z};
  for (int k = 0; k < 3; ++k)
    if (std::abs(std::abs(c[k]) - 1) < 1e-12 && std::abs(c[(k + 1) % 3]) < 1e-12 && std::abs(c[(k + 2) % 3]) < 1e-12)
      return k;
  return -1;
}

}  // namespace

std::array<int, 3> liggghts_processor_grid(const std::vector<Vec3>& x, Vec3 lo, Vec3 hi, int np) {
  if (np < 1) throw InputError(fmt::format("LIGGGHTS processor grid: np = {} must be >= 1", np));
  const double L[3] = {hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}, o[3] = {lo.x, lo.y, lo.z};
  std::array<int, 3> best{np, 1, 1};
  std::size_t best_max = std::size_t(-1);
  double best_cut = 0;
  for (int px = np; px >= 1; --px)
    for (int py = np / px; py >= 1; --py) {
      if (np % (px * py) != 0) continue;
      const int n[3] = {px, py, np / (px * py)};
      std::vector<std::size_t> count(std::size_t(np), 0);
      for (const Vec3& q : x) {
        const double c[3] = {q.x, q.y, q.z};
        int cell[3];
        for (int k = 0; k < 3; ++k)
          cell[k] = std::clamp(int(std::floor((c[k] - o[k]) / L[k] * n[k])), 0, n[k] - 1);
        ++count[std::size_t((cell[2] * n[1] + cell[1]) * n[0] + cell[0])];
      }
      const std::size_t mx = *std::max_element(count.begin(), count.end());
      const double cut = (n[0] - 1) * L[1] * L[2] + (n[1] - 1) * L[0] * L[2] + (n[2] - 1) * L[0] * L[1];
      if (mx < best_max || (mx == best_max && cut < best_cut)) best = {n[0], n[1], n[2]}, best_max = mx, best_cut = cut;
    }
  return best;
}

std::string liggghts_model(const Deck& deck) {
  const Used u = used_materials(deck);
  return map_model(deck, u, deck_table(deck)).text;
}

LiggghtsCase export_liggghts(const Deck& d, const fs::path& dir, const LiggghtsExportOptions& opt) {
  const Used u = used_materials(d);
  const ContactTable table = deck_table(d);
  const Model model = map_model(d, u, table);
  for (std::size_t k = 0; k < d.walls.size(); ++k)
    if (d.walls[k].kind == DeckWall::Kind::plane && norm2(d.walls[k].velocity) > 0)
      refuse(d, fmt::format("walls[{}]: a moving plane (velocity); LIGGGHTS primitive walls do not move", k));

  LiggghtsCase c;
  c.dir = dir;
  c.dt_s = d.dt_s;
  c.pair_style = model.text;
  c.total_steps = std::max(1L, long(std::llround(d.duration_s / d.dt_s)));
  c.series_every =
      d.outputs.timeseries_interval_s > 0 ? std::max(1L, long(std::llround(d.outputs.timeseries_interval_s / d.dt_s))) : 0;
  if (d.outputs.vtk_interval_s > 0) c.notes.push_back("outputs.vtk_interval: no VTK snapshots from the LIGGGHTS run");
  if (d.outputs.checkpoint_interval_s > 0)
    c.notes.push_back("outputs.checkpoint_interval: no checkpoints from the LIGGGHTS run (no --resume)");
  if (opt.mesh_names.empty())
    for (std::size_t k = 0; k < d.meshes.size(); ++k) c.mesh_names.push_back(fmt::format("mesh{}", k));
  else
    c.mesh_names = opt.mesh_names;
  if (c.mesh_names.size() != d.meshes.size())
    throw InputError(fmt::format("LIGGGHTS export: {} mesh names for {} meshes", c.mesh_names.size(), d.meshes.size()));

  // The very particles of the bundled run: same seed, same insertion code.
  const std::unique_ptr<Simulation> sim = build_simulation(d);
  const Particles& p = sim->particles();
  c.particles = long(p.size());
  for (int k = 0; k < int(sim->num_planes()); ++k)
    if (plane_axis(sim->plane(k)) < 0)
      refuse(d, fmt::format("plane {} with normal ({}, {}, {}): LIGGGHTS primitive planes are axis-aligned", k,
                            sim->plane(k).normal.x, sim->plane(k).normal.y, sim->plane(k).normal.z));

  // Domain: particles, walls, regions and the space each mesh sweeps over
  // the run (LIGGGHTS stops when a mesh leaves the box).
  Bounds b;
  double rmax = 0, rmin = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i) {
    b.add(p.x[i], p.radius[i]);
    rmax = std::max(rmax, p.radius[i]);
    rmin = std::min(rmin, p.radius[i]);
  }
  for (const auto& w : d.walls)
    if (w.kind == DeckWall::Kind::box) b.add(w.lo, w.hi);
  for (const auto& ins : d.insertions)
    if (!ins.from_file()) {
      Vec3 lo, hi;
      ins.region.bounds(lo, hi);
      b.add(lo, hi);
    }
  const double T = double(c.total_steps) * d.dt_s;
  for (const auto& m : d.meshes) {
    if (m.rotates) {
      // Each vertex sweeps a circle about the axis: centre c = pivot + (r.a) a,
      // radius rho; its extent along e_i is c_i +- rho sqrt(1 - a_i^2). The
      // box of the circles at the start and the end of the travel holds the
      // mesh at every time (a sphere of the largest radius about the pivot
      // would add the blade's radius on both sides of the axis, too).
      const Vec3 a = (1.0 / norm(m.rotation_axis)) * m.rotation_axis;
      const Vec3 h{std::sqrt(std::max(0.0, 1 - a.x * a.x)), std::sqrt(std::max(0.0, 1 - a.y * a.y)),
                   std::sqrt(std::max(0.0, 1 - a.z * a.z))};
      for (const auto& v : m.vertices) {
        const Vec3 r = v - m.rotation_point;
        const Vec3 cen = m.rotation_point + dot(r, a) * a;
        const double rho = norm(r - dot(r, a) * a);
        const Vec3 e = rho * h;
        b.add(cen - e, cen + e);
        b.add(cen - e + T * m.velocity, cen + e + T * m.velocity);
      }
    } else {
      for (const auto& v : m.vertices) {
        b.add(v, 0.0);
        b.add(v + T * m.velocity, 0.0);
      }
    }
  }
  if (!b.ok()) refuse(d, "the deck places nothing with an extent (no particles, box walls or meshes)");
  if (opt.include_box) b.add((*opt.include_box)[0], (*opt.include_box)[1]);
  for (int k = 0; k < int(sim->num_planes()); ++k) {  // keep every plane inside the box
    const PlaneWall& w = sim->plane(k);
    b.add(w.point, 0.0);
  }
  // Pad each side by 2 % of its own extent and two radii (a pad from the
  // longest side would widen a narrow bin and leave uniform sub-domains empty).
  const Vec3 ext = b.hi - b.lo;
  const Vec3 pad{0.02 * ext.x + 2 * rmax, 0.02 * ext.y + 2 * rmax, 0.02 * ext.z + 2 * rmax};
  b.lo = b.lo - pad;
  b.hi = b.hi + pad;

  const int ntypes = int(d.materials.size());
  std::string data = fmt::format("LIGGGHTS data file written by biotill from {} (SI units)\n\n{} atoms\n{} atom types\n\n"
                                 "{} {} xlo xhi\n{} {} ylo yhi\n{} {} zlo zhi\n\nAtoms\n\n",
                                 d.path, p.size(), ntypes, num(b.lo.x), num(b.hi.x), num(b.lo.y), num(b.hi.y),
                                 num(b.lo.z), num(b.hi.z));
  std::vector<int> order(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) order[std::size_t(p.id[i])] = int(i);
  bool moving = false;
  // atom_style granular: id type diameter density x y z (ids from 1).
  for (int i : order) {
    data += fmt::format("{} {} {} {} {} {} {}\n", p.id[i] + 1, p.type[i] + 1, num(2 * p.radius[i]),
                        num(d.materials[p.type[i]].density), num(p.x[i].x), num(p.x[i].y), num(p.x[i].z));
    moving = moving || norm2(p.v[i]) > 0 || norm2(p.w[i]) > 0;
  }
  if (moving) {
    data += "\nVelocities\n\n";  // id vx vy vz wx wy wz
    for (int i : order)
      data += fmt::format("{} {} {} {} {} {} {}\n", p.id[i] + 1, num(p.v[i].x), num(p.v[i].y), num(p.v[i].z),
                          num(p.w[i].x), num(p.w[i].y), num(p.w[i].z));
  }

  // ---- the input script ----------------------------------------------------
  double emin = 1e300, emax = 0;
  for (const auto& m : d.materials) emin = std::min(emin, m.youngs_modulus), emax = std::max(emax, m.youngs_modulus);
  const double skin = d.skin_m > 0 ? d.skin_m : 0.5 * (std::isfinite(rmin) && rmin < 1e300 ? rmin : 1e-3);
  std::string s = fmt::format(
      "# LIGGGHTS 3.8 input written by biotill (dem/src/liggghts_export.cpp) from {}\n"
      "# {} spheres, {} steps of dt = {} s; contact laws: pair_style gran {}\n"
      "# Types = biotill materials + 1:",
      d.path, p.size(), c.total_steps, num(d.dt_s), model.text);
  for (int k = 0; k < ntypes; ++k) s += fmt::format(" {}={}", k + 1, d.materials[k].name);
  s += "\natom_style granular\natom_modify map array\nboundary f f f\nnewton off\ncommunicate single vel yes\nunits si\n";
  // LIGGGHTS refuses E outside [5e6, 1e9] Pa in SI unless told.
  if (emax > 1e9) s += "hard_particles yes\n";
  if (emin < 5e6) s += "soft_particles yes\n";
  // MPI grid. LIGGGHTS' default splits the longest side of the box, often
  // the empty height above a soil bed or the travel behind it, which leaves
  // one process with nearly every particle; 3.8 has neither `balance` nor
  // `fix balance` (LAMMPS' non-uniform cuts), so the grid is chosen here.
  if (p.size() > 0 && opt.np > 0) {
    const std::array<int, 3> g = liggghts_processor_grid(p.x, b.lo, b.hi, opt.np);
    s += fmt::format("processors {} {} {}\n", g[0], g[1], g[2]);
  } else if (p.size() > 0) {
    Bounds pb;
    for (std::size_t i = 0; i < p.size(); ++i) pb.add(p.x[i], p.radius[i]);
    const Vec3 pe = pb.hi - pb.lo;
    s += pe.x >= pe.y && pe.x >= pe.z ? "processors * 1 1\n" : pe.y >= pe.z ? "processors 1 * 1\n" : "processors 1 1 *\n";
  }
  s += "read_data " + c.data + "\n";
  s += fmt::format("neighbor {} bin\nneigh_modify delay 0\n", num(skin));
  s += "fix m_youngsModulus all property/global youngsModulus peratomtype";
  for (const auto& m : d.materials) s += " " + num(m.youngs_modulus);
  s += "\nfix m_poissonsRatio all property/global poissonsRatio peratomtype";
  for (const auto& m : d.materials) s += " " + num(m.poisson_ratio);
  s += "\n";
  auto spec = [&](std::pair<int, int> q) -> const ContactModelSpec& { return table.spec(q.first, q.second); };
  s += matrix(d, u, "coefficientRestitution", 0.5, [&](auto q) { return spec(q).restitution; });
  s += matrix(d, u, "coefficientFriction", 0.0, [&](auto q) {
    return spec(q).tangential == TangentialModel::history ? spec(q).friction : 0.0;
  });
  if (!model.rolling.empty())
    s += matrix(d, u, "coefficientRollingFriction", 0.0, [&](auto q) {
      return spec(q).rolling == RollingModel::none ? 0.0 : spec(q).rolling_friction;
    });
  if (!model.cohesion.empty())
    s += matrix(d, u, "cohesionEnergyDensity", 0.0, [&](auto q) {
      return spec(q).cohesion == CohesionModel::none ? 0.0 : spec(q).cohesion_energy_density;
    });
  if (model.normal != "hertz")
    s += "fix m_characteristicVelocity all property/global characteristicVelocity scalar " + num(model.vc) + "\n";
  if (model.normal == "hooke/hysteresis") {
    s += matrix(d, u, "coefficientMaxElasticStiffness", 1.0,
                [&](auto q) { return spec(q).coefficient_max_elastic_stiffness; });
    s += matrix(d, u, "coefficientAdhesionStiffness", 0.0, [&](auto q) { return spec(q).coefficient_adhesion_stiffness; });
    s += matrix(d, u, "coefficientPlasticityDepth", 0.0, [&](auto q) { return spec(q).coefficient_plasticity_depth; });
  }
  s += "pair_style gran " + model.text + "\npair_coeff * *\n";
  s += "timestep " + num(d.dt_s) + "\n";
  const double g = norm(d.gravity);
  if (g > 0)
    s += fmt::format("fix gravi all gravity {} vector {} {} {}\n", num(g), num(d.gravity.x / g), num(d.gravity.y / g),
                     num(d.gravity.z / g));
  // Planes (box walls are six): one primitive wall each, in engine order.
  for (int k = 0; k < int(sim->num_planes()); ++k) {
    const PlaneWall& w = sim->plane(k);
    const int ax = plane_axis(w);
    const double at = ax == 0 ? w.point.x : ax == 1 ? w.point.y : w.point.z;
    s += fmt::format("fix plane{} all wall/gran {} primitive type {} {}plane {}\n", k, model.text, w.material + 1,
                     "xyz"[ax], num(at));
  }
  // Meshes: force and torque about the pivot (mesh/surface/stress), the
  // motion as move/mesh (linear first: the rotation origin then travels).
  std::string wall_meshes;
  for (std::size_t k = 0; k < d.meshes.size(); ++k) {
    const DeckMesh& m = d.meshes[k];
    const std::string id = fmt::format("mesh{}", k);  // LIGGGHTS ids: letters, digits, '_'
    c.mesh_files.push_back(c.mesh_names[k] + ".stl");
    const Vec3 pivot = m.rotates ? m.rotation_point : Vec3{};
    const Vec3 axis = m.rotates ? (1.0 / norm(m.rotation_axis)) * m.rotation_axis : Vec3{0, 0, 1};
    c.mesh_axes.push_back(axis);
    // Coplanar test: LIGGGHTS' default is MeshWall's (cos ~ 1 - 1e-5); another
    // one goes in as `curvature <deg>` (LIGGGHTS takes cos of it, (0, 60] deg).
    // With it LIGGGHTS also refuses any triangle with an interior angle below
    // that angle (SurfaceMesh::qualityCheck, aborting without a message on
    // 3.8): `curvature_tolerant yes` makes that a warning; the coplanar test
    // is unchanged, and MeshWall has no such check.
    std::string curv;
    if (m.curvature_cos != DeckMesh{}.curvature_cos) {
      const double deg = std::acos(std::clamp(m.curvature_cos, -1.0, 1.0)) * 180 / M_PI;
      if (!(deg > 0 && deg <= 60))
        refuse(d, fmt::format("meshes[{}] ('{}'): coplanar angle {} deg; LIGGGHTS' curvature takes (0, 60] deg", k,
                              m.file, deg));
      curv = " curvature " + num(deg) + " curvature_tolerant yes";
    }
    s += fmt::format("fix {} all mesh/surface/stress file {} type {}{} reference_point {} {} {}\n", id,
                     c.mesh_files[k], d.material_index(m.material) + 1, curv, num(pivot.x), num(pivot.y),
                     num(pivot.z));
    wall_meshes += " " + id;
  }
  if (!d.meshes.empty())
    s += fmt::format("fix meshes all wall/gran {} mesh n_meshes {} meshes{}\n", model.text, d.meshes.size(), wall_meshes);
  for (std::size_t k = 0; k < d.meshes.size(); ++k) {
    const DeckMesh& m = d.meshes[k];
    const std::string id = fmt::format("mesh{}", k);
    if (norm2(m.velocity) > 0)
      s += fmt::format("fix {}_linear all move/mesh mesh {} linear {} {} {}\n", id, id, num(m.velocity.x),
                       num(m.velocity.y), num(m.velocity.z));
    if (m.rotates && m.omega_rad_s != 0) {
      const Vec3 a = c.mesh_axes[k];
      if (m.ramp_s > 0) {
        // omega(t) = omega min(1, t / ramp) (LIGGGHTS variables have no min()).
        s += fmt::format("variable {0}_omega equal {1}*((time<{2})*time/{2}+(time>={2}))\n", id, num(m.omega_rad_s),
                         num(m.ramp_s));
        s += fmt::format("fix {0}_rotate all move/mesh mesh {0} rotate/variable origin {1} {2} {3} axis {4} {5} {6} "
                         "omega v_{0}_omega\n",
                         id, num(m.rotation_point.x), num(m.rotation_point.y), num(m.rotation_point.z), num(a.x),
                         num(a.y), num(a.z));
      } else {
        // rotate takes a period > 0: a negative rate turns about -axis.
        const double sg = m.omega_rad_s > 0 ? 1 : -1;
        s += fmt::format("fix {0}_rotate all move/mesh mesh {0} rotate origin {1} {2} {3} axis {4} {5} {6} period {7}\n",
                         id, num(m.rotation_point.x), num(m.rotation_point.y), num(m.rotation_point.z), num(sg * a.x),
                         num(sg * a.y), num(sg * a.z), num(2 * M_PI / std::abs(m.omega_rad_s)));
      }
    }
  }
  s += "fix integr all nve/sphere\n";
  // Outputs: time, step, KE (translation + rotation, as Simulation::kinetic_energy),
  // then per mesh F and T about the pivot (forces of the particles on the mesh).
  s += "compute bt_tke all ke\ncompute bt_rke all erotate/sphere\n"
       "variable bt_t equal time\nvariable bt_step equal step\nvariable bt_ke equal c_bt_tke+c_bt_rke\n";
  std::string line = "${bt_t} ${bt_step} ${bt_ke}", title = "# time_s step kinetic_energy_J";
  for (std::size_t k = 0; k < d.meshes.size(); ++k) {
    const std::string id = fmt::format("mesh{}", k);
    const char* comp[6] = {"Fx_N", "Fy_N", "Fz_N", "Tx_Nm", "Ty_Nm", "Tz_Nm"};
    for (int q = 0; q < 6; ++q) {
      s += fmt::format("variable bt_{}_{} equal f_{}[{}]\n", id, q, id, q + 1);
      line += fmt::format(" ${{bt_{}_{}}}", id, q);
      title += fmt::format(" {}_{}", c.mesh_names[k], comp[q]);
    }
  }
  s += "thermo_style custom step atoms ke c_bt_rke cpu\nthermo_modify lost ignore norm no\n";
  s += fmt::format("thermo {}\n", std::max(1L, c.total_steps / 20));
  // The bundled driver writes a row every k steps and one at the last step:
  // two runs when the step count is no multiple of k.
  const long k = c.series_every;
  const long main_steps = k > 0 ? c.total_steps - c.total_steps % k : c.total_steps;
  if (k > 0) {
    c.series = "series.txt";
    s += fmt::format("fix bt_series all print {} \"{}\" file {} screen no title \"{}\"\n", k, line, c.series, title);
  }
  if (main_steps > 0) s += fmt::format("run {}\n", main_steps);
  if (main_steps < c.total_steps) {
    const long rest = c.total_steps - main_steps;
    s += fmt::format("unfix bt_series\nfix bt_series2 all print {} \"{}\" append {} screen no title \"{}\"\n", rest, line,
                     c.series, title);
    s += fmt::format("run {}\n", rest);
  }
  if (opt.final_dump) {
    c.final_dump = "final.dump";
    s += "write_dump all custom final.dump id type x y z radius vx vy vz omegax omegay omegaz modify sort id\n";
  }

  fs::create_directories(dir);
  write_file_atomic(dir / c.data, data);
  for (std::size_t m = 0; m < d.meshes.size(); ++m)
    write_file_atomic(dir / c.mesh_files[m], stl_text(d.meshes[m], c.mesh_names[m]));
  write_file_atomic(dir / c.script, s);
  return c;
}

}  // namespace biotill::dem
