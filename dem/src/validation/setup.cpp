// Shared set-ups of the validation cases.
#include "setup.hpp"

#include <algorithm>
#include <cmath>

namespace biotill::dem::validation {

double sphere_mass(double radius, double density) { return density * 4.0 / 3.0 * M_PI * std::pow(radius, 3); }

MeshWall floor_mesh(double L, int n, int material, double z0) {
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

double run_impact(Simulation& sim, double* duration, int* max_contacts, long max_steps) {
  int mc = 0;
  long first = -1, last = -1;
  for (long s = 0; s < max_steps; ++s) {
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
  if (duration) *duration = first < 0 ? 0.0 : double(last - first + 1) * sim.dt();
  return sim.particles().v[sim.index_of(0)].z;
}

ValidationCheck rel_check(std::string quantity, std::string unit, double measured, double expected,
                          double tolerance) {
  return {"", std::move(quantity), std::move(unit), measured, expected, tolerance, true};
}

ValidationCheck abs_check(std::string quantity, std::string unit, double measured, double expected,
                          double tolerance) {
  return {"", std::move(quantity), std::move(unit), measured, expected, tolerance, false};
}

}  // namespace biotill::dem::validation
