#include "biotill/dem/mesh_topology.hpp"

#include <algorithm>
#include <utility>

namespace biotill::dem {

MeshTopology mesh_topology(const std::vector<std::array<int, 3>>& tris) {
  std::vector<std::pair<int, int>> e;
  e.reserve(3 * tris.size());
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      e.push_back({std::min(a, b), std::max(a, b)});
    }
  std::sort(e.begin(), e.end());
  MeshTopology topo;
  for (std::size_t i = 0; i < e.size();) {
    std::size_t j = i;
    while (j < e.size() && e[j] == e[i]) ++j;
    const int uses = int(j - i);
    if (uses == 1) topo.boundary.push_back({e[i].first, e[i].second, 1});
    if (uses > 2) topo.non_manifold.push_back({e[i].first, e[i].second, uses});
    ++topo.num_edges;
    i = j;
  }
  topo.closed = topo.boundary.empty();
  topo.manifold = topo.non_manifold.empty();
  return topo;
}

MeshTopology mesh_topology(const MeshWall& m) {
  std::vector<std::array<int, 3>> t(m.num_triangles());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = m.triangle(int(k));
  return mesh_topology(t);
}

}  // namespace biotill::dem
