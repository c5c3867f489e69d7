#pragma once
// Triangle-mesh wall with prescribed rigid motion (rotation omega(t) about an
// axis through a point + translation v(t)); contact geometry after LIGGGHTS
// fix wall/gran mesh (contact-models.md §5). SI units (m, m/s, rad/s).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "biotill/dem/mesh_loads.hpp"
#include "biotill/dem/vec3.hpp"

namespace biotill::dem {

namespace detail {
class StateWriter;
class StateReader;
}  // namespace detail

/// Which feature of a triangle is closest to a point (§5 barycentric regions).
/// Edge k joins vertex k and vertex (k+1)%3.
enum class TriFeature { face, edge0, edge1, edge2, vertex0, vertex1, vertex2 };

struct TriHit {
  Vec3 point;          ///< closest point (face: projection onto the plane)
  TriFeature feature;
  double dist2;        ///< squared distance, m^2
};

/// Face if all barycentric coordinates of the projection are >= -bary_tol
/// (LIGGGHTS tolerance), otherwise the closest edge or vertex region.
TriHit closest_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c, double bary_tol);

class MeshWall {
 public:
  /// curvature_cos: two triangles with |n_a . n_b| >= curvature_cos are
  /// coplanar (LIGGGHTS default cos ~ 1 - 1e-5, §5). Throws InputError on bad
  /// indices or degenerate triangles (naming the triangle).
  MeshWall(std::vector<Vec3> vertices, std::vector<std::array<int, 3>> triangles, int material,
           double curvature_cos = 1.0 - 1e-5);

  /// Rotation about the axis through 'point' along 'axis' with rate omega(t), rad/s.
  void set_rotation(Vec3 point, Vec3 axis, std::function<double(double)> omega);
  /// Translation velocity v(t), m/s (moves the rotation axis too).
  void set_translation(std::function<Vec3(double)> velocity);

  /// Moves the mesh from t to t+dt (midpoint rates; vertices recomputed from
  /// the reference ones, so no drift accumulates).
  void advance(double t, double dt);
  /// Rigid-body velocity of the mesh at a point, at the current step's rates.
  Vec3 velocity_at(Vec3 p) const { return vel_ + cross(omega_ * axis_, p - pivot_); }

  int material() const { return material_; }
  std::size_t num_triangles() const { return tris_.size(); }
  const std::vector<Vec3>& vertices() const { return verts_; }
  const std::array<int, 3>& triangle(int t) const { return tris_[t]; }
  bool edge_active(int t, int k) const { return edge_active_[3 * t + k]; }
  bool corner_active(int t, int k) const { return corner_active_[3 * t + k]; }
  /// Coplanar triangles sharing at least one node with t (§5 item 4).
  bool coplanar_neighbours(int t, int s) const;
  /// Triangles t and s share at least one vertex.
  bool node_neighbours(int t, int s) const;
  /// One contact per particle per smooth patch (docs/dem.md "Mesh contacts"): a closest point
  /// q of triangle t (squared distance d2 from p) on an edge or vertex is a
  /// contact only where it is a local minimum of the distance from p over the
  /// mesh surface, i.e. no other triangle using that edge or vertex comes
  /// closer. On a finely sampled convex edge the particle's closest points on
  /// the neighbouring facets all lie on their shared vertices; without this
  /// test each of them was a contact and the edge force was counted many
  /// times. Face points are always local minima.
  bool is_local_minimum(int t, TriFeature f, Vec3 p, double d2) const;
  /// Largest vertex displacement since mark_reference(), m.
  double max_displacement() const;
  void mark_reference() { verts_mark_ = verts_; }

  // Results of the last force evaluation (set by Simulation): total force
  // on the mesh and torque about the current rotation point.
  Vec3 force() const { return force_; }
  Vec3 torque_about_pivot() const { return torque_; }
  /// Torque about any point p: T_pivot + (pivot - p) x F.
  Vec3 torque_about(Vec3 p) const { return torque_ + cross(pivot_ - p, force_); }
  Vec3 pivot() const { return pivot_; }
  Vec3 axis() const { return axis_; }
  void set_result(Vec3 f, Vec3 t) { force_ = f; torque_ = t; }

  /// Largest rigid-body speed of any vertex at the rates of time t, m/s.
  double max_vertex_speed(double t) const;

  /// Opt-in per-triangle loads and Archard wear (mesh_loads.hpp); the wear
  /// constant alpha_s is in m^2/N = 1/Pa. Off by default (no cost).
  void track_loads(double wear_constant = 0) { loads_.enable(verts0_, tris_, wear_constant); }
  bool tracks_loads() const { return loads_.enabled(); }
  const MeshLoads& loads() const { return loads_; }
  MeshLoads& loads() { return loads_; }
  /// Named triangle group (InputError on a bad index, empty list, duplicate name).
  void add_group(const std::string& name, std::vector<int> triangles);
  GroupLoads group_loads(const std::string& name) const { return loads_.group(name); }
  // Motion state (for output and checkpoints).
  double rotation_angle() const { return theta_; }   ///< rad turned since t = 0
  Vec3 displacement() const { return disp_; }        ///< m translated since t = 0
  double current_omega() const { return omega_; }    ///< rad/s of the current step
  Vec3 current_velocity() const { return vel_; }     ///< m/s of the current step

  /// Checkpoint of everything that changes while running (angle, displacement,
  /// rates, pivot, vertex positions, last force and torque); the prescribed
  /// omega(t), v(t) functions and the topology are not part of it: the caller
  /// rebuilds the mesh, then loads. load_state checks that the reference
  /// vertices and triangles are the same (InputError otherwise). In
  /// mesh_wall_state.cpp.
  void save_state(detail::StateWriter& w) const;
  void load_state(detail::StateReader& r);

 private:
  std::vector<Vec3> verts0_, verts_, verts_mark_;
  std::vector<std::array<int, 3>> tris_;
  std::vector<char> edge_active_, corner_active_;
  std::vector<int> cop_off_, cop_list_;  // sorted coplanar node-neighbours
  std::vector<int> fan_off_, fan_list_;  // triangles using each vertex (ascending)
  int material_;
  Vec3 pivot0_, pivot_, axis_{0, 0, 1}, disp_;
  double theta_ = 0, omega_ = 0;
  Vec3 vel_;
  std::function<double(double)> omega_fn_;
  std::function<Vec3(double)> vel_fn_;
  Vec3 force_, torque_;
  MeshLoads loads_;
};

}  // namespace biotill::dem
