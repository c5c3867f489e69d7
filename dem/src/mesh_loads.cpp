#include "biotill/dem/mesh_loads.hpp"

#include <algorithm>
#include <cmath>

#include "biotill/common/error.hpp"

namespace biotill::dem {

void MeshLoads::enable(const std::vector<Vec3>& verts, const std::vector<std::array<int, 3>>& tris,
                       double wear_constant) {
  set_wear_constant(wear_constant);
  for (std::size_t g = 0; g < gtris_.size(); ++g)
    for (int t : gtris_[g])
      if (t >= int(tris.size()))
        throw InputError("mesh group '" + gname_[g] + "': triangle " + std::to_string(t) + " out of range");
  tris_ = tris;
  const std::size_t nt = tris.size();
  area_.resize(nt);
  for (std::size_t t = 0; t < nt; ++t)
    area_[t] = 0.5 * norm(cross(verts[tris[t][1]] - verts[tris[t][0]], verts[tris[t][2]] - verts[tris[t][0]]));
  fn_.assign(nt, 0);
  ft_.assign(nt, 0);
  wr_.assign(nt, 0);
  f_.assign(nt, {});
  tq_.assign(nt, {});
  n_.assign(nt, {});
  ifn_.assign(nt, 0);
  ift_.assign(nt, 0);
  wear_.assign(nt, 0);
  interval_ = 0;
  enabled_ = true;
}

void MeshLoads::set_wear_constant(double alpha) {
  if (!(alpha >= 0) || !std::isfinite(alpha))
    throw InputError("mesh wear constant = " + std::to_string(alpha) + " must be >= 0 m^2/N (1/Pa)");
  alpha_ = alpha;
}

double MeshLoads::mean_normal_stress(int t) const {
  return interval_ > 0 ? ifn_.at(t) / (interval_ * area_[t]) : 0.0;
}
double MeshLoads::mean_shear_stress(int t) const {
  return interval_ > 0 ? ift_.at(t) / (interval_ * area_[t]) : 0.0;
}

void MeshLoads::reset_interval() {
  std::fill(ifn_.begin(), ifn_.end(), 0.0);
  std::fill(ift_.begin(), ift_.end(), 0.0);
  interval_ = 0;
}

void MeshLoads::reset_wear() { std::fill(wear_.begin(), wear_.end(), 0.0); }

void MeshLoads::add_group(const std::string& name, std::vector<int> triangles) {
  if (name.empty()) throw InputError("mesh group: empty name");
  if (std::find(gname_.begin(), gname_.end(), name) != gname_.end())
    throw InputError("mesh group '" + name + "' defined twice");
  if (triangles.empty()) throw InputError("mesh group '" + name + "': no triangles");
  for (int t : triangles)
    if (t < 0 || (enabled_ && t >= int(area_.size())))
      throw InputError("mesh group '" + name + "': triangle " + std::to_string(t) + " out of range");
  gname_.push_back(name);
  gtris_.push_back(std::move(triangles));
}

std::vector<std::string> MeshLoads::group_names() const { return gname_; }

GroupLoads MeshLoads::group(const std::string& name) const {
  const auto it = std::find(gname_.begin(), gname_.end(), name);
  if (it == gname_.end()) throw InputError("mesh group '" + name + "' not defined");
  if (!enabled_) throw InputError("mesh group '" + name + "': loads not tracked (call track_loads)");
  GroupLoads g;
  double ifn = 0, ift = 0;
  for (int t : gtris_[std::size_t(it - gname_.begin())]) {
    g.force += f_[t];
    g.torque += tq_[t];
    g.normal_force += fn_[t];
    g.shear_force += ft_[t];
    g.area += area_[t];
    g.wear_volume += wear_[t];
    ifn += ifn_[t];
    ift += ift_[t];
  }
  g.normal_stress = g.normal_force / g.area;
  g.shear_stress = g.shear_force / g.area;
  if (interval_ > 0) {
    g.mean_normal_stress = ifn / (interval_ * g.area);
    g.mean_shear_stress = ift / (interval_ * g.area);
  }
  return g;
}

void MeshLoads::begin(const std::vector<Vec3>& verts) {
  std::fill(f_.begin(), f_.end(), Vec3{});
  std::fill(tq_.begin(), tq_.end(), Vec3{});
  std::fill(wr_.begin(), wr_.end(), 0.0);
  for (std::size_t t = 0; t < tris_.size(); ++t) {
    const auto& tr = tris_[t];
    const Vec3 n = cross(verts[tr[1]] - verts[tr[0]], verts[tr[2]] - verts[tr[0]]);
    n_[t] = (1.0 / norm(n)) * n;
  }
}

void MeshLoads::finish(double dt) {
  for (std::size_t t = 0; t < f_.size(); ++t) {
    const double c = dot(f_[t], n_[t]);
    fn_[t] = -c;
    ft_[t] = norm(f_[t] - c * n_[t]);
  }
  if (!(dt > 0)) return;
  // Rectangle rule per step with this evaluation's loads (the step's end).
  for (std::size_t t = 0; t < f_.size(); ++t) {
    ifn_[t] += dt * fn_[t];
    ift_[t] += dt * ft_[t];
    wear_[t] += alpha_ * wr_[t] * dt;
  }
  interval_ += dt;
}

}  // namespace biotill::dem
