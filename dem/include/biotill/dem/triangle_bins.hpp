#pragma once
// Uniform grid of mesh triangles (bins of their bounding boxes) for the
// particle -> triangle candidate search at each neighbour rebuild. Built from
// the current vertex positions, so moving and rotating meshes are handled by
// rebuilding. A query returns exactly the triangles that the brute-force
// search returns, in the same ascending (mesh, triangle) order, so physics
// results do not depend on which search is used. SI units (m).
#include <cstdint>
#include <vector>

#include "biotill/dem/mesh_wall.hpp"
#include "biotill/dem/vec3.hpp"

namespace biotill::dem {

class TriangleBins {
 public:
  /// Bins every triangle of every mesh into cubic cells of edge >= cell (m);
  /// the edge grows when the grid or the number of bin entries would exceed
  /// a few per triangle (huge triangles, far-flung meshes).
  void build(const std::vector<MeshWall>& meshes, double cell);

  /// out = global ids (ascending) of the triangles whose closest point lies
  /// strictly within cut of x (the same test as brute_force_near).
  void query(Vec3 x, double cut, std::vector<int>& out) const;

  /// Whether x lies within cut of the bounding box of every binned corner
  /// (padded as in query): false means no triangle is within cut of x.
  bool near_box(Vec3 x, double cut) const;

  int mesh_of(int g) const { return mesh_[g]; }
  int local_of(int g) const { return local_[g]; }
  std::size_t num_triangles() const { return mesh_.size(); }
  std::size_t num_cells() const { return start_.empty() ? 0 : start_.size() - 1; }
  double cell() const { return 1.0 / inv_; }
  std::size_t bytes() const;

 private:
  bool near(int g, Vec3 x, double cut2) const;
  std::vector<Vec3> corner_;       // 3 per triangle (current positions)
  std::vector<int> mesh_, local_;  // global id -> (mesh, triangle)
  std::vector<int> start_, entry_; // CSR: cell -> global triangle ids
  Vec3 lo_, hi_;  // bounding box of all triangle corners
  double inv_ = 1;
  int nx_ = 0, ny_ = 0, nz_ = 0;
};

/// Brute force reference: out = global ids (mesh offsets in order) of every
/// triangle of every mesh within cut of x, ascending.
void brute_force_near(const std::vector<MeshWall>& meshes, Vec3 x, double cut, std::vector<int>& out);

}  // namespace biotill::dem
