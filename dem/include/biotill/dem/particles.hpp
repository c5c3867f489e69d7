#pragma once
// Sphere storage as structure of arrays (one contiguous array per quantity).
#include <cstdint>
#include <vector>

#include "biotill/dem/vec3.hpp"

namespace biotill::dem {

class Particles {
 public:
  std::vector<Vec3> x;      ///< m
  std::vector<Vec3> v;      ///< m/s
  std::vector<Vec3> w;      ///< rad/s
  std::vector<Vec3> f;      ///< N, total force of the last force evaluation
  std::vector<Vec3> t;      ///< N m, total torque
  std::vector<double> radius, mass, inv_mass, inv_inertia;  ///< m, kg, 1/kg, 1/(kg m^2)
  std::vector<int> type;            ///< material index
  std::vector<std::int64_t> id;     ///< stable id (index changes on reordering)
  std::vector<int> body;            ///< clump body index, -1 for a free sphere

  std::size_t size() const { return x.size(); }
  /// Solid sphere: m = rho 4/3 pi r^3, I = 2/5 m r^2.
  void add(std::int64_t pid, Vec3 pos, Vec3 vel, Vec3 omega, double r, int mat, double density);
  /// Reorders every array: new[k] = old[order[k]].
  void permute(const std::vector<int>& order);
  std::size_t bytes_per_particle() const;
};

}  // namespace biotill::dem
