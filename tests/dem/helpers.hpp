#pragma once
// Shared set-ups for the DEM validation tests (SI units).
#include <cmath>

#include "biotill/dem/contact_table.hpp"
#include "biotill/dem/mesh_wall.hpp"
#include "biotill/dem/simulation.hpp"
#include "biotill/dem/timestep.hpp"

namespace dem_test {
using namespace biotill::dem;

inline Material soil() { return Material{"soil", 2600, 1e7, 0.3, 7e4}; }

inline ContactTable table(ContactModelSpec s) { return ContactTable({soil()}, s); }

inline ContactModelSpec elastic_frictionless() {
  ContactModelSpec s;
  s.restitution = 1.0;
  s.tangential = TangentialModel::none;
  return s;
}

/// Hertz-Mindlin + SJKR cohesion (2e4 J/m^3), e = 0.3, mu = 0.5, optionally
/// EPSD2 rolling friction 0.2: the bed law of the determinism tests.
inline ContactModelSpec cohesive_spec(bool rolling) {
  ContactModelSpec s;
  s.restitution = 0.3;
  s.friction = 0.5;
  if (rolling) {
    s.rolling = RollingModel::epsd2;
    s.rolling_friction = 0.2;
  }
  s.cohesion = CohesionModel::sjkr;
  s.cohesion_energy_density = 2e4;
  return s;
}

/// Positions, velocities and spins of every particle in id order, flattened.
inline std::vector<double> state_by_id(const Simulation& sim) {
  std::vector<double> out;
  for (std::int64_t id = 0; id < std::int64_t(sim.particles().size()); ++id) {
    const int i = sim.index_of(id);
    for (Vec3 q : {sim.particles().x[i], sim.particles().v[i], sim.particles().w[i]}) {
      out.push_back(q.x);
      out.push_back(q.y);
      out.push_back(q.z);
    }
  }
  return out;
}

/// Flat floor z = z0 covering [-L, L]^2 as an n x n grid of squares, each
/// split into two triangles along its diagonal.
inline MeshWall floor_mesh(double L, int n, int material, double z0 = 0) {
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> t;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.push_back({-L + 2 * L * i / n, -L + 2 * L * j / n, z0});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      t.push_back({a, b, d});
      t.push_back({a, d, c});
    }
  return MeshWall(v, t, material);
}

/// Drops one sphere of radius R normally at speed v onto whatever is below
/// (no gravity) and returns the rebound speed; max_contacts gets the largest
/// number of simultaneous contacts seen.
inline double rebound(Simulation& sim, double v, int* max_contacts = nullptr, double* duration = nullptr) {
  const int i = sim.index_of(0);
  (void)i;
  int mc = 0;
  long first = -1, last = -1;
  for (long s = 0; s < 200000; ++s) {
    sim.step();
    const int c = int(sim.num_contacts());
    mc = std::max(mc, c);
    if (c > 0) {
      if (first < 0) first = s;
      last = s;
    }
    if (first >= 0 && c == 0 && s > last + 5) break;
  }
  if (max_contacts) *max_contacts = mc;
  if (duration) *duration = double(last - first + 1) * sim.dt();
  return sim.particles().v[sim.index_of(0)].z / v;
}
}  // namespace dem_test
