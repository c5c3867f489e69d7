#include "biotill/dem/particles.hpp"

#include <cmath>

namespace biotill::dem {

void Particles::add(std::int64_t pid, Vec3 pos, Vec3 vel, Vec3 omega, double r, int mat,
                    double density) {
  const double m = density * 4.0 / 3.0 * M_PI * r * r * r;
  x.push_back(pos);
  v.push_back(vel);
  w.push_back(omega);
  f.push_back({});
  t.push_back({});
  radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * r * r));
  type.push_back(mat);
  id.push_back(pid);
  body.push_back(-1);
}

namespace {
template <class T>
void apply(std::vector<T>& a, const std::vector<int>& order) {
  std::vector<T> b(a.size());
  for (std::size_t k = 0; k < order.size(); ++k) b[k] = a[order[k]];
  a.swap(b);
}
}  // namespace

void Particles::permute(const std::vector<int>& order) {
  apply(x, order);
  apply(v, order);
  apply(w, order);
  apply(f, order);
  apply(t, order);
  apply(radius, order);
  apply(mass, order);
  apply(inv_mass, order);
  apply(inv_inertia, order);
  apply(type, order);
  apply(id, order);
  apply(body, order);
}

std::size_t Particles::bytes_per_particle() const {
  return 5 * sizeof(Vec3) + 4 * sizeof(double) + 2 * sizeof(int) + sizeof(std::int64_t);
}

}  // namespace biotill::dem
