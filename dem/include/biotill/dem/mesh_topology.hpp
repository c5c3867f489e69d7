#pragma once
// Edge topology of a triangle mesh, so that callers can refuse open or
// non-manifold walls with a clear message (a blade must be a closed
// 2-manifold for its inside/outside and edge ownership, §5, to make sense).
#include <array>
#include <vector>

#include "biotill/dem/mesh_wall.hpp"

namespace biotill::dem {

struct MeshEdge {
  int a, b;       ///< vertex indices, a < b
  int triangles;  ///< number of triangles using the edge
};

struct MeshTopology {
  std::vector<MeshEdge> boundary;      ///< edges used by exactly one triangle (ascending a, b)
  std::vector<MeshEdge> non_manifold;  ///< edges used by more than two triangles
  int num_edges = 0;
  bool closed = false;    ///< no boundary edges
  bool manifold = false;  ///< no edge shared by more than two triangles
};

MeshTopology mesh_topology(const std::vector<std::array<int, 3>>& triangles);
MeshTopology mesh_topology(const MeshWall& mesh);

}  // namespace biotill::dem
