#include "biotill/dem/clump_bodies.hpp"

#include <algorithm>
#include <cmath>

namespace biotill::dem {

void ClumpBodies::add(const ClumpProperties& p, int template_index, Vec3 com, Quat orientation, Vec3 vel,
                      Vec3 omega, const std::vector<std::int64_t>& ids) {
  if (member_offset.empty()) member_offset.push_back(0);
  const Quat qn = normalized(orientation);
  x.push_back(com);
  v.push_back(vel);
  q.push_back(qn);
  // L = R I R^T w.
  const Vec3 wb = rotate_inv(qn, omega);
  L.push_back(rotate(qn, {p.inertia.x * wb.x, p.inertia.y * wb.y, p.inertia.z * wb.z}));
  f.push_back({});
  t.push_back({});
  mass.push_back(p.mass);
  inv_inertia.push_back({1.0 / p.inertia.x, 1.0 / p.inertia.y, 1.0 / p.inertia.z});
  tmpl.push_back(template_index);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    member_id.push_back(ids[k]);
    member_pos.push_back(p.offsets[k]);
    member_index.push_back(-1);
  }
  member_offset.push_back(int(member_id.size()));
}

void ClumpBodies::refresh_indices(const std::vector<int>& index_of_id) {
  for (std::size_t k = 0; k < member_id.size(); ++k) member_index[k] = index_of_id[member_id[k]];
}

void ClumpBodies::gather(const Particles& p, Vec3 g, int threads) {
  const int n = int(size());
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int b = 0; b < n; ++b) {
    Vec3 F = mass[b] * g, T{};
    for (int k = member_offset[b]; k < member_offset[b + 1]; ++k) {
      const int i = member_index[k];
      F += p.f[i];
      T += p.t[i] + cross(p.x[i] - x[b], p.f[i]);
    }
    f[b] = F;
    t[b] = T;
  }
}

void ClumpBodies::kick(double dt, int threads) {
  const int n = int(size());
  const double h = 0.5 * dt;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int b = 0; b < n; ++b) {
    v[b] += (h / mass[b]) * f[b];
    L[b] += h * t[b];
  }
}

double ClumpBodies::drift(Particles& p, const std::vector<Vec3>& x_ref, double dt, int threads) {
  const int n = int(size());
  double maxd2 = 0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max : maxd2)
  for (int b = 0; b < n; ++b) {
    x[b] += dt * v[b];
    q[b] = detail::advance_orientation(q[b], inv_inertia[b], L[b], dt);
    const Vec3 w = omega(b);
    for (int k = member_offset[b]; k < member_offset[b + 1]; ++k) {
      const int i = member_index[k];
      const Vec3 r = rotate(q[b], member_pos[k]);
      p.x[i] = x[b] + r;
      p.v[i] = v[b] + cross(w, r);
      p.w[i] = w;
      maxd2 = std::max(maxd2, norm2(p.x[i] - x_ref[i]));
    }
  }
  return std::sqrt(maxd2);
}

void ClumpBodies::sync_members(Particles& p, int threads) const {
  const int n = int(size());
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int b = 0; b < n; ++b) {
    const Vec3 w = omega(b);
    for (int k = member_offset[b]; k < member_offset[b + 1]; ++k) {
      const int i = member_index[k];
      p.v[i] = v[b] + cross(w, p.x[i] - x[b]);
      p.w[i] = w;
    }
  }
}

double ClumpBodies::kinetic_energy() const {
  double e = 0;
  for (std::size_t b = 0; b < size(); ++b) e += 0.5 * mass[b] * norm2(v[b]) + 0.5 * dot(omega(int(b)), L[b]);
  return e;
}

std::size_t ClumpBodies::bytes() const {
  return size() * (6 * sizeof(Vec3) + sizeof(Quat) + sizeof(double) + 2 * sizeof(int)) +
         member_id.size() * (sizeof(std::int64_t) + sizeof(Vec3) + sizeof(int));
}

}  // namespace biotill::dem
