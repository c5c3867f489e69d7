#include "biotill/dem/mesh_wall.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "biotill/common/error.hpp"

namespace biotill::dem {

TriHit closest_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c, double tol) {
  // Ericson, Real-Time Collision Detection §5.1.5, with the face test first
  // on the barycentric coordinates of the projection (LIGGGHTS §5).
  const Vec3 ab = b - a, ac = c - a, ap = p - a, bp = p - b, cp = p - c;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap), d3 = dot(ab, bp), d4 = dot(ac, bp);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  const double va = d3 * d6 - d5 * d4, vb = d5 * d2 - d1 * d6, vc = d1 * d4 - d3 * d2;
  const double denom = va + vb + vc;
  auto hit = [&](Vec3 q, TriFeature f) { return TriHit{q, f, norm2(p - q)}; };
  if (denom > 0) {
    const double u = va / denom, v = vb / denom, w = vc / denom;
    if (u >= -tol && v >= -tol && w >= -tol) return hit(a + v * ab + w * ac, TriFeature::face);
  }
  if (d1 <= 0 && d2 <= 0) return hit(a, TriFeature::vertex0);
  if (d3 >= 0 && d4 <= d3) return hit(b, TriFeature::vertex1);
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return hit(a + (d1 / (d1 - d3)) * ab, TriFeature::edge0);
  if (d6 >= 0 && d5 <= d6) return hit(c, TriFeature::vertex2);
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return hit(a + (d2 / (d2 - d6)) * ac, TriFeature::edge2);
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return hit(b + w * (c - b), TriFeature::edge1);
  }
  const double v = vb / denom, w = vc / denom;  // numerically inside after all
  return hit(a + v * ab + w * ac, TriFeature::face);
}

namespace {
Vec3 unit_normal(const std::vector<Vec3>& v, const std::array<int, 3>& t) {
  const Vec3 n = cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]);
  return (1.0 / norm(n)) * n;
}
Vec3 rotate(Vec3 v, Vec3 k, double th) {  // Rodrigues
  const double c = std::cos(th), s = std::sin(th);
  return c * v + s * cross(k, v) + (dot(k, v) * (1 - c)) * k;
}
}  // namespace

MeshWall::MeshWall(std::vector<Vec3> vertices, std::vector<std::array<int, 3>> triangles,
                   int material, double curvature_cos)
    : verts0_(std::move(vertices)), tris_(std::move(triangles)), material_(material) {
  if (tris_.empty()) throw InputError("mesh: no triangles");
  const int nv = int(verts0_.size()), nt = int(tris_.size());
  for (int t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k)
      if (tris_[t][k] < 0 || tris_[t][k] >= nv)
        throw InputError("mesh: triangle " + std::to_string(t) + " vertex index " +
                         std::to_string(tris_[t][k]) + " out of range");
    const Vec3 n = cross(verts0_[tris_[t][1]] - verts0_[tris_[t][0]],
                         verts0_[tris_[t][2]] - verts0_[tris_[t][0]]);
    if (!(norm(n) > 0)) throw InputError("mesh: triangle " + std::to_string(t) + " is degenerate");
  }
  verts_ = verts_mark_ = verts0_;
  std::vector<Vec3> nrm(nt);
  for (int t = 0; t < nt; ++t) nrm[t] = unit_normal(verts0_, tris_[t]);
  auto coplanar = [&](int a, int b) { return std::abs(dot(nrm[a], nrm[b])) >= curvature_cos; };

  // §5 item 1: edge ownership.
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edges;  // -> (tri, k)
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      int a = tris_[t][k], b = tris_[t][(k + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back({t, k});
    }
  edge_active_.assign(3 * nt, 0);
  for (const auto& [e, users] : edges) {
    if (users.size() == 1) {
      edge_active_[3 * users[0].first + users[0].second] = 1;
      continue;
    }
    bool all_coplanar = true;
    for (std::size_t u = 1; u < users.size(); ++u)
      all_coplanar = all_coplanar && coplanar(users[0].first, users[u].first);
    if (all_coplanar) continue;  // coplanar: inactive in both
    auto owner = *std::max_element(users.begin(), users.end());
    edge_active_[3 * owner.first + owner.second] = 1;  // larger triangle id owns it
  }

  // §5 item 2: corner ownership.
  std::vector<std::vector<int>> node_tris(nv);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) node_tris[tris_[t][k]].push_back(t);
  corner_active_.assign(3 * nt, 0);
  for (int v = 0; v < nv; ++v) {
    if (node_tris[v].empty()) continue;
    std::set<int> others;
    bool any_edge_active = false;
    for (int t : node_tris[v])
      for (int k = 0; k < 3; ++k) {
        const int a = tris_[t][k], b = tris_[t][(k + 1) % 3];
        if (a != v && b != v) continue;
        others.insert(a == v ? b : a);
        if (edge_active_[3 * t + k]) any_edge_active = true;
      }
    bool colinear = false;
    std::vector<Vec3> dirs;
    for (int o : others) {
      Vec3 d = verts0_[o] - verts0_[v];
      dirs.push_back((1.0 / norm(d)) * d);
    }
    for (std::size_t a = 0; a < dirs.size() && !colinear; ++a)
      for (std::size_t b = a + 1; b < dirs.size(); ++b)
        if (std::abs(dot(dirs[a], dirs[b])) >= 1.0 - 1e-10) colinear = true;
    if (colinear || !any_edge_active) continue;
    const int owner = *std::max_element(node_tris[v].begin(), node_tris[v].end());
    for (int k = 0; k < 3; ++k)
      if (tris_[owner][k] == v) corner_active_[3 * owner + k] = 1;
  }

  // §5 item 4: coplanar node-neighbours.
  cop_off_.assign(nt + 1, 0);
  std::vector<std::vector<int>> cop(nt);
  for (int t = 0; t < nt; ++t) {
    std::set<int> s;
    for (int k = 0; k < 3; ++k)
      for (int u : node_tris[tris_[t][k]])
        if (u != t && coplanar(t, u)) s.insert(u);
    cop[t].assign(s.begin(), s.end());
    cop_off_[t + 1] = cop_off_[t] + int(s.size());
  }
  for (auto& c : cop) cop_list_.insert(cop_list_.end(), c.begin(), c.end());

  fan_off_.assign(nv + 1, 0);
  for (int v = 0; v < nv; ++v) fan_off_[v + 1] = fan_off_[v] + int(node_tris[v].size());
  fan_list_.reserve(std::size_t(fan_off_[nv]));
  for (const auto& f : node_tris) fan_list_.insert(fan_list_.end(), f.begin(), f.end());
}

bool MeshWall::node_neighbours(int t, int s) const {
  for (int a : tris_[t])
    for (int b : tris_[s])
      if (a == b) return true;
  return false;
}

bool MeshWall::is_local_minimum(int t, TriFeature f, Vec3 p, double d2) const {
  int v0 = -1, v1 = -1;  // the edge (v0, v1) or the vertex v0 the closest point lies on
  switch (f) {
    case TriFeature::face: return true;
    case TriFeature::edge0: v0 = tris_[t][0]; v1 = tris_[t][1]; break;
    case TriFeature::edge1: v0 = tris_[t][1]; v1 = tris_[t][2]; break;
    case TriFeature::edge2: v0 = tris_[t][2]; v1 = tris_[t][0]; break;
    case TriFeature::vertex0: v0 = tris_[t][0]; break;
    case TriFeature::vertex1: v0 = tris_[t][1]; break;
    case TriFeature::vertex2: v0 = tris_[t][2]; break;
  }
  // Relative tolerance: a neighbour whose closest point is the same edge or
  // vertex point gives the same distance up to round-off.
  const double limit = d2 * (1 - 1e-9);
  for (int q = fan_off_[v0]; q < fan_off_[v0 + 1]; ++q) {
    const int s = fan_list_[q];
    if (s == t) continue;
    const auto& u = tris_[s];
    if (v1 >= 0 && u[0] != v1 && u[1] != v1 && u[2] != v1) continue;  // does not use the edge
    if (closest_on_triangle(p, verts_[u[0]], verts_[u[1]], verts_[u[2]], 0.0).dist2 < limit) return false;
  }
  return true;
}

bool MeshWall::coplanar_neighbours(int t, int s) const {
  return std::binary_search(cop_list_.begin() + cop_off_[t], cop_list_.begin() + cop_off_[t + 1], s);
}

void MeshWall::set_rotation(Vec3 point, Vec3 axis, std::function<double(double)> omega) {
  const double n = norm(axis);
  if (!(n > 0)) throw InputError("mesh rotation: axis must be non-zero");
  pivot0_ = point - disp_;
  pivot_ = point;
  axis_ = (1.0 / n) * axis;
  omega_fn_ = std::move(omega);
}

void MeshWall::set_translation(std::function<Vec3(double)> velocity) {
  vel_fn_ = std::move(velocity);
}

void MeshWall::advance(double t, double dt) {
  const double tm = t + 0.5 * dt;
  omega_ = omega_fn_ ? omega_fn_(tm) : 0.0;
  vel_ = vel_fn_ ? vel_fn_(tm) : Vec3{};
  if (omega_ == 0.0 && norm2(vel_) == 0.0 && theta_ == 0.0 && norm2(disp_) == 0.0) return;
  theta_ += omega_ * dt;
  disp_ += dt * vel_;
  pivot_ = pivot0_ + disp_;
  for (std::size_t i = 0; i < verts0_.size(); ++i)
    verts_[i] = pivot_ + rotate(verts0_[i] - pivot0_, axis_, theta_);
}

double MeshWall::max_vertex_speed(double t) const {
  const double w = omega_fn_ ? omega_fn_(t) : 0.0;
  const Vec3 v = vel_fn_ ? vel_fn_(t) : Vec3{};
  double m = 0;
  for (const Vec3& x : verts_) m = std::max(m, norm2(v + cross(w * axis_, x - pivot_)));
  return std::sqrt(m);
}

void MeshWall::add_group(const std::string& name, std::vector<int> triangles) {
  for (int t : triangles)
    if (t < 0 || t >= int(tris_.size()))
      throw InputError("mesh group '" + name + "': triangle " + std::to_string(t) + " out of range (mesh has " +
                       std::to_string(tris_.size()) + ")");
  loads_.add_group(name, std::move(triangles));
}

double MeshWall::max_displacement() const {
  double m = 0;
  for (std::size_t i = 0; i < verts_.size(); ++i) m = std::max(m, norm2(verts_[i] - verts_mark_[i]));
  return std::sqrt(m);
}

}  // namespace biotill::dem
