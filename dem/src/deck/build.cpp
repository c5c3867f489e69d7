// Deck -> Simulation: contact table, walls, moving meshes and the seeded
// particle insertions (spheres and multi-sphere clumps), in deck order, then
// the parallel bonds between touching particles.
#include <cmath>

#include "biotill/common/error.hpp"
#include "biotill/dem/deck.hpp"
#include "biotill/dem/clump.hpp"
#include "biotill/dem/rng.hpp"

namespace biotill::dem {

namespace {
// Uniformly random orientation (Shoemake 1992, three uniform draws).
Quat random_orientation(Rng& rng) {
  const double u1 = rng.uniform(), u2 = 2 * M_PI * rng.uniform(), u3 = 2 * M_PI * rng.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return {a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3)};
}
}  // namespace

std::unique_ptr<Simulation> build_simulation(const Deck& d) {
  ContactTable table(d.materials, ContactModelSpec{});
  for (const auto& c : d.contacts) table.set(d.material_index(c.material_a), d.material_index(c.material_b), c.spec);
  SimulationConfig cfg;
  cfg.dt = d.dt_s;
  cfg.gravity = d.gravity;
  cfg.skin = d.skin_m;
  cfg.wall_slots = d.wall_slots;
  cfg.threads = d.threads;
  auto sim = std::make_unique<Simulation>(std::move(table), cfg);

  for (const auto& w : d.walls) {
    const int mat = d.material_index(w.material);
    if (w.kind == DeckWall::Kind::box)
      sim->add_box(w.lo, w.hi, mat);
    else
      sim->add_plane(PlaneWall{w.point, w.normal, mat, w.velocity});
  }
  for (const auto& m : d.meshes) {
    MeshWall mw(m.vertices, m.triangles, d.material_index(m.material), m.curvature_cos);
    if (m.rotates) {
      const double omega = m.omega_rad_s, ramp = m.ramp_s;
      mw.set_rotation(m.rotation_point, m.rotation_axis,
                      [omega, ramp](double t) { return ramped_omega(omega, ramp, t); });
    }
    if (norm2(m.velocity) > 0) {
      const Vec3 v = m.velocity;
      mw.set_translation([v](double) { return v; });
    }
    if (m.track_loads) mw.track_loads(m.wear_constant);
    for (const auto& g : m.groups) mw.add_group(g.name, g.triangles);
    sim->add_mesh(std::move(mw));
  }

  // Clump templates: registered once (mass properties of the sphere union).
  std::vector<int> clump_index(d.templates.size(), -1);
  for (std::size_t i = 0; i < d.templates.size(); ++i) {
    const DeckTemplate& t = d.templates[i];
    if (!t.is_clump()) continue;
    ClumpTemplate ct;
    ct.name = t.name;
    ct.material = d.material_index(t.material);
    for (const auto& s : t.spheres) ct.spheres.push_back({s.offset, s.radius});
    clump_index[i] = sim->add_clump_template(ct);
  }

  std::vector<InsertedSphere> placed;
  for (std::size_t k = 0; k < d.insertions.size(); ++k) {
    const DeckInsertion& ins = d.insertions[k];
    const DeckTemplate& t = d.template_named(ins.template_name);
    const int ti = int(&t - d.templates.data());
    const int mat = d.material_index(t.material);
    if (ins.from_file()) {  // as the file gives them; later draws avoid them
      for (std::size_t q = 0; q < ins.file_x.size(); ++q) {
        sim->add_sphere(ins.file_x[q], ins.file_radius[q], mat, ins.file_v[q] + ins.velocity, ins.file_w[q]);
        placed.push_back({ins.file_x[q], ins.file_radius[q]});
      }
      continue;
    }
    InsertionSpec s;
    s.region = ins.region;
    s.size = t.size;
    s.nominal_radius = t.radius;
    if (t.is_clump()) {
      // A clump is placed as its bounding sphere about the centre of mass,
      // so no two clumps can overlap whatever their orientations.
      const ClumpProperties& cp = sim->clump_template(clump_index[ti]);
      s.nominal_radius = cp.bounding_radius;
      s.nominal_mass = cp.mass;
    }
    s.count = ins.count;
    s.target_mass = ins.bulk_density > 0 ? ins.bulk_density * ins.region.volume() : ins.mass;
    s.density = d.materials[mat].density;
    s.placement = ins.placement;
    s.attempts_per_particle = ins.attempts_per_particle;
    s.seed = mix_seed(d.seed, k);
    s.what = d.path + ": insertions[" + std::to_string(k) + "]";
    const auto out = insert_spheres(s, placed);
    if (t.is_clump()) {
      Rng orient(mix_seed(d.seed, 1000003 + k));  // a stream apart from sizes and positions
      for (const auto& p : out) sim->add_clump(clump_index[ti], p.x, random_orientation(orient), ins.velocity);
    } else {
      for (const auto& p : out) sim->add_sphere(p.x, p.radius, mat, ins.velocity);
    }
    placed.insert(placed.end(), out.begin(), out.end());
  }

  // Bonds form once, now (EDEM: at the bond formation time). A lattice puts
  // neighbours exactly one diameter apart up to round-off, so "touching"
  // admits a gap of 1e-6 of the smallest radius.
  // Candidates come from the neighbour list, which holds the pairs closer
  // than the skin (engine default 0.2 x smallest radius): a wider formation
  // gap would silently miss pairs.
  const double rmin = sim->min_radius();
  const double touch = std::isfinite(rmin) ? 1e-6 * rmin : 0.0;
  const double skin = d.skin_m > 0 ? d.skin_m : 0.5 * rmin;  // the engine's default skin
  for (std::size_t k = 0; k < d.bonds.size(); ++k) {
    const DeckBond& b = d.bonds[k];
    if (b.formation_gap_m + touch > skin)
      throw InputError(d.path + ": key 'bonds[" + std::to_string(k) + "].formation_gap': " +
                       std::to_string(b.formation_gap_m) + " m exceeds the neighbour skin " + std::to_string(skin) +
                       " m; set neighbour.skin to at least the formation gap");
    const int type = sim->add_bond_type(b.params);
    sim->bond_touching(type, b.formation_gap_m + touch, d.material_index(b.material_a),
                       d.material_index(b.material_b));
  }
  return sim;
}

}  // namespace biotill::dem
