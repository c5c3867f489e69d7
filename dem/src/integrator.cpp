#include "biotill/dem/integrator.hpp"

#include <algorithm>
#include <cmath>

namespace biotill::dem {

double kick_drift(Particles& p, const std::vector<Vec3>& x_ref, double dt, int threads) {
  const int n = int(p.size());
  const double h = 0.5 * dt;
  double maxd2 = 0;  // max is exact, so this reduction is thread-count independent
// Dynamic chunks: per-particle work, so the schedule cannot change results,
// and a slower core (shared virtual CPUs differ by up to 1.5x) takes fewer.
#pragma omp parallel for schedule(dynamic, 2048) num_threads(threads) reduction(max : maxd2)
  for (int i = 0; i < n; ++i) {
    p.v[i] += (h * p.inv_mass[i]) * p.f[i];
    p.w[i] += (h * p.inv_inertia[i]) * p.t[i];
    p.x[i] += dt * p.v[i];
    maxd2 = std::max(maxd2, norm2(p.x[i] - x_ref[i]));
  }
  return std::sqrt(maxd2);
}

void kick(Particles& p, double dt, int threads) {
  const int n = int(p.size());
  const double h = 0.5 * dt;
#pragma omp parallel for schedule(dynamic, 2048) num_threads(threads)
  for (int i = 0; i < n; ++i) {
    p.v[i] += (h * p.inv_mass[i]) * p.f[i];
    p.w[i] += (h * p.inv_inertia[i]) * p.t[i];
  }
}

}  // namespace biotill::dem
