// Simulation members for mesh walls that are not on the force path:
// per-triangle loads and wear, mesh travel per step, smallest radius.
#include <algorithm>
#include <limits>

#include "biotill/dem/simulation.hpp"

namespace biotill::dem {

// Serial pass over the particles' wall slots in particle order: the sums do
// not depend on the thread count. Only meshes that track loads are touched.
void Simulation::mesh_loads_pass(bool integrate) {
  bool any = false;
  for (auto& m : meshes_)
    if (m.tracks_loads()) {
      m.loads().begin(m.vertices());
      any = true;
    }
  if (!any) return;
  const int n = int(p_.size());
  const std::int64_t np = std::int64_t(planes_.size());
  for (int i = 0; i < n; ++i)
    for (int q = 0; q < slot_count_[i]; ++q) {
      const std::size_t s = std::size_t(i) * cfg_.wall_slots + q;
      const std::int64_t key = slots_[s].key;
      if (key < np) continue;
      MeshWall& mw = meshes_[std::size_t((key >> 32) - 1)];
      if (!mw.tracks_loads()) continue;
      mw.loads().add(int(key & 0xffffffff), -slot_force_[s].f, wall_torque_[s], slot_wear_[s]);
    }
  for (auto& m : meshes_)
    if (m.tracks_loads()) m.loads().finish(integrate ? cfg_.dt : 0.0);
}

double Simulation::max_mesh_travel_per_step() const {
  double v = 0;
  for (const auto& m : meshes_) v = std::max(v, m.max_vertex_speed(time_ + 0.5 * cfg_.dt));
  return v * cfg_.dt;
}

double Simulation::min_radius() const {
  double r = std::numeric_limits<double>::infinity();
  for (double x : p_.radius) r = std::min(r, x);
  return r;
}

}  // namespace biotill::dem
