#pragma once
// A small cohesive bed with rolling friction on a rotating floor mesh inside
// a box: exercises pair and wall histories, rebuilds and Morton reordering.
// Deterministic (seeded), so two builds give the same simulation.
#include <cstring>
#include <memory>
#include <random>
#include <string>

#include "helpers.hpp"

namespace dem_test {

inline std::unique_ptr<Simulation> cohesive_bed(int threads, int side = 6) {
  const ContactModelSpec s = cohesive_spec(true);
  SimulationConfig c;
  c.dt = 4e-6;
  c.threads = threads;
  c.reorder_every = 2;
  auto sim = std::make_unique<Simulation>(table(s), c);
  sim->add_box({0.0021, 0.0021, 0}, {0.03, 0.03, 0.1}, 0);  // side walls touch the first column
  MeshWall f = floor_mesh(0.015, 3, 0, 0.002);
  f.set_rotation({0.015, 0.015, 0}, {0, 0, 1}, [](double t) { return 3.0 + 500.0 * t; });
  sim->add_mesh(std::move(f));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < side; ++k)
    for (int j = 0; j < side; ++j)
      for (int i = 0; i < side; ++i)
        sim->add_sphere({0.004 + 0.0041 * i, 0.004 + 0.0041 * j, 0.0041 + 0.0041 * k}, 2e-3 * (1 + 0.04 * u(rng)), 0,
                        {0.5 * u(rng), 0.5 * u(rng), -0.8 + 0.5 * u(rng)}, {50 * u(rng), 50 * u(rng), 50 * u(rng)});
  return sim;
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

/// Every particle array plus walls, compared bit for bit; names what differs.
inline std::string state_difference(const Simulation& a, const Simulation& b) {
  const Particles &p = a.particles(), &q = b.particles();
  if (!bitwise_equal(p.x, q.x)) return "x";
  if (!bitwise_equal(p.v, q.v)) return "v";
  if (!bitwise_equal(p.w, q.w)) return "w";
  if (!bitwise_equal(p.f, q.f)) return "f";
  if (!bitwise_equal(p.t, q.t)) return "t";
  if (!bitwise_equal(p.radius, q.radius)) return "radius";
  if (!bitwise_equal(p.mass, q.mass)) return "mass";
  if (!bitwise_equal(p.inv_mass, q.inv_mass)) return "inv_mass";
  if (!bitwise_equal(p.inv_inertia, q.inv_inertia)) return "inv_inertia";
  if (!bitwise_equal(p.type, q.type)) return "type";
  if (!bitwise_equal(p.id, q.id)) return "id";
  const double ta = a.time(), tb = b.time();
  if (a.steps_done() != b.steps_done() || std::memcmp(&ta, &tb, sizeof ta) != 0) return "time";
  if (a.num_rebuilds() != b.num_rebuilds()) return "rebuilds";
  if (a.num_contacts() != b.num_contacts()) return "contacts";
  for (int m = 0; m < int(a.num_meshes()); ++m) {
    if (!bitwise_equal(a.mesh(m).vertices(), b.mesh(m).vertices())) return "mesh vertices";
    const Vec3 fa = a.mesh(m).force(), fb = b.mesh(m).force();
    const Vec3 ta = a.mesh(m).torque_about_pivot(), tb = b.mesh(m).torque_about_pivot();
    const double aa = a.mesh(m).rotation_angle(), ab = b.mesh(m).rotation_angle();
    if (std::memcmp(&fa, &fb, sizeof fa) || std::memcmp(&ta, &tb, sizeof ta) || std::memcmp(&aa, &ab, sizeof aa))
      return "mesh force/torque/angle";
  }
  for (int k = 0; k < int(a.num_planes()); ++k) {
    const Vec3 fa = a.plane_force(k), fb = b.plane_force(k);
    if (std::memcmp(&fa, &fb, sizeof fa)) return "plane force";
  }
  // Bond loads and mesh wear accumulators (when present), bit for bit.
  if (a.bonds().size() != b.bonds().size()) return "bond count";
  for (std::size_t k = 0; k < a.bonds().size(); ++k) {
    const Bond &x = a.bonds()[k], &y = b.bonds()[k];
    if (x.a != y.a || x.b != y.b || x.type != y.type || x.state.broken != y.state.broken ||
        std::memcmp(&x.state.fn, &y.state.fn, sizeof x.state.fn) || std::memcmp(&x.state.ft, &y.state.ft, sizeof x.state.ft) ||
        std::memcmp(&x.state.mn, &y.state.mn, sizeof x.state.mn) || std::memcmp(&x.state.mt, &y.state.mt, sizeof x.state.mt))
      return "bond " + std::to_string(k);
  }
  for (int m = 0; m < int(a.num_meshes()); ++m) {
    const MeshLoads &la = a.mesh(m).loads(), &lb = b.mesh(m).loads();
    if (la.enabled() != lb.enabled() || la.size() != lb.size()) return "mesh load tracking";
    if (!la.enabled()) continue;
    for (int t = 0; t < int(la.size()); ++t) {
      const double va[] = {la.wear_volume(t), la.normal_force(t), la.shear_force(t), la.mean_normal_stress(t),
                           la.mean_shear_stress(t)};
      const double vb[] = {lb.wear_volume(t), lb.normal_force(t), lb.shear_force(t), lb.mean_normal_stress(t),
                           lb.mean_shear_stress(t)};
      if (std::memcmp(va, vb, sizeof va)) return "mesh loads of triangle " + std::to_string(t);
    }
  }
  return "";
}

}  // namespace dem_test
