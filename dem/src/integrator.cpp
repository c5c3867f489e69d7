#include "biotill/dem/integrator.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

namespace biotill::dem {

double kick_drift(Particles& p, const std::vector<Vec3>& x_ref, double dt, int threads,
                  detail::BlockClaims* claims) {
  if (claims) return kick_drift(p, x_ref, dt, threads, *claims, MovedWatch{});
  const int n = int(p.size());
  const double h = 0.5 * dt;
  double maxd2 = 0;  // max is exact, so this reduction is thread-count independent
  auto one = [&](int i, double& m2) {
    p.v[i] += (h * p.inv_mass[i]) * p.f[i];
    p.w[i] += (h * p.inv_inertia[i]) * p.t[i];
    p.x[i] += dt * p.v[i];
    m2 = std::max(m2, norm2(p.x[i] - x_ref[i]));
  };
// Dynamic chunks: per-particle work, so the schedule cannot change results,
// and a slower core (shared virtual CPUs differ by up to 1.5x) takes fewer.
#pragma omp parallel for schedule(dynamic, 2048) num_threads(threads) reduction(max : maxd2)
  for (int i = 0; i < n; ++i) one(i, maxd2);
  return std::sqrt(maxd2);
}

double kick_drift(Particles& p, const std::vector<Vec3>& x_ref, double dt, int threads,
                  detail::BlockClaims& claims, const MovedWatch& watch) {
  const int n = int(p.size());
  const double h = 0.5 * dt;
  const double over2 = watch.over * watch.over;
  constexpr int kBlock = MovedWatch::kDriftBlock;
  const int nblocks = (n + kBlock - 1) / kBlock;
  std::vector<std::vector<int>>* moved = watch.blocks;
  if (moved && int(moved->size()) < nblocks) moved->resize(std::size_t(nblocks));
  double maxd2 = 0, maxc2 = 0;  // max is exact: thread-count independent
  const Vec3* xc = watch.x_cref ? watch.x_cref->data() : nullptr;
  claims.reset(nblocks, threads);
#pragma omp parallel num_threads(threads) reduction(max : maxd2, maxc2)
  {
    const int tid = omp_get_thread_num();
    for (int b; (b = claims.next(tid)) >= 0;) {
      std::vector<int> out;  // local while it grows (the headers in moved share cache lines)
      if (moved) out.swap((*moved)[std::size_t(b)]);
      out.clear();
      // Locals: the stores through v, w, x could alias the vectors' own
      // data pointers for all the compiler knows (it reloaded them).
      Vec3* const X = p.x.data();
      Vec3* const V = p.v.data();
      Vec3* const W = p.w.data();
      const Vec3* const F = p.f.data();
      const Vec3* const T = p.t.data();
      const double* const im = p.inv_mass.data();
      const double* const ii = p.inv_inertia.data();
      const Vec3* const xr = x_ref.data();
      for (int i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
        V[i] += (h * im[i]) * F[i];
        W[i] += (h * ii[i]) * T[i];
        X[i] += dt * V[i];
        const double d2 = norm2(X[i] - xr[i]);
        maxd2 = std::max(maxd2, d2);
        if (moved && d2 > over2) out.push_back(i);
        if (xc) maxc2 = std::max(maxc2, norm2(X[i] - xc[i]));
      }
      if (moved) out.swap((*moved)[std::size_t(b)]);
    }
  }
  if (moved)
    for (int b = nblocks; b < int(moved->size()); ++b) (*moved)[std::size_t(b)].clear();
  if (watch.max_cref) *watch.max_cref = std::sqrt(maxc2);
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
