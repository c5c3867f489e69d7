#pragma once
// Per-triangle loads and Archard wear of one mesh wall (opt-in per mesh:
// MeshWall::track_loads). Filled by Simulation after every force evaluation
// in a serial pass over the particles' wall slots in particle order, so the
// sums are bitwise identical for any thread count. SI: N, Pa, m^3, s.
//
// Conventions: n_t is triangle t's unit normal by vertex order (right hand);
// F_t is the force the particles exert on triangle t. normal_force(t) =
// -F_t . n_t (positive = pushing onto the front face), shear_force(t) =
// |F_t - (F_t . n_t) n_t|, stresses = force / triangle area.
// Archard wear (seed 002 eq 9, W_v = alpha_s F_n l): per step and contact
// alpha_s |F_n| |v_t,rel| dt, v_t,rel the tangential velocity of the particle
// surface relative to the mesh at the contact point (contact-models.md §1.4).
#include <array>
#include <string>
#include <vector>

#include "biotill/dem/vec3.hpp"

namespace biotill::dem {

struct GroupLoads {
  Vec3 force;                     ///< N, sum of member triangle forces (last evaluation)
  Vec3 torque;                    ///< N m about the mesh rotation point
  double normal_force = 0;        ///< N, sum of member normal forces
  double shear_force = 0;         ///< N, sum of member shear force magnitudes
  double area = 0;                ///< m^2
  double normal_stress = 0;       ///< Pa, normal_force / area
  double shear_stress = 0;        ///< Pa, shear_force / area
  double mean_normal_stress = 0;  ///< Pa, time mean since reset_interval()
  double mean_shear_stress = 0;   ///< Pa
  double wear_volume = 0;         ///< m^3 since reset_wear()
};

class MeshLoads {
 public:
  /// Enables tracking; areas from the (rigidly moving) vertices.
  void enable(const std::vector<Vec3>& verts, const std::vector<std::array<int, 3>>& tris,
              double wear_constant);
  bool enabled() const { return enabled_; }
  /// alpha_s in m^2/N = 1/Pa (W_v m^3 = alpha_s * F_n N * l m). Throws InputError if < 0.
  void set_wear_constant(double alpha);
  double wear_constant() const { return alpha_; }

  std::size_t size() const { return area_.size(); }
  double area(int t) const { return area_.at(t); }
  Vec3 force(int t) const { return f_.at(t); }
  Vec3 torque(int t) const { return tq_.at(t); }
  double normal_force(int t) const { return fn_.at(t); }
  double shear_force(int t) const { return ft_.at(t); }
  double normal_stress(int t) const { return fn_.at(t) / area_[t]; }
  double shear_stress(int t) const { return ft_.at(t) / area_[t]; }
  /// Wear volume rate of the last evaluation, m^3/s.
  double wear_rate(int t) const { return alpha_ * wr_.at(t); }

  /// Time since reset_interval(), s, and the time-mean stresses over it (Pa).
  double interval() const { return interval_; }
  double mean_normal_stress(int t) const;
  double mean_shear_stress(int t) const;
  double wear_volume(int t) const { return wear_.at(t); }              ///< m^3
  double wear_depth(int t) const { return wear_.at(t) / area_[t]; }    ///< m
  void reset_interval();
  void reset_wear();

  /// Named group of triangles; throws InputError on a bad index, an empty
  /// list or a duplicate name. Groups can be added before enable().
  void add_group(const std::string& name, std::vector<int> triangles);
  std::vector<std::string> group_names() const;
  /// Sums in member order. Throws InputError for an unknown name or when
  /// tracking is off.
  GroupLoads group(const std::string& name) const;

  // Engine side (Simulation): begin, add per contact, finish.
  void begin(const std::vector<Vec3>& verts);
  void add(int t, Vec3 f_on_triangle, Vec3 torque, double fn_abs_times_vslide) {
    f_[t] += f_on_triangle;
    tq_[t] += torque;
    wr_[t] += fn_abs_times_vslide;
  }
  /// Normal/shear split; dt > 0 also integrates the accumulators over dt.
  void finish(double dt);

 private:
  bool enabled_ = false;
  double alpha_ = 0, interval_ = 0;
  std::vector<std::array<int, 3>> tris_;
  std::vector<double> area_, fn_, ft_, wr_, ifn_, ift_, wear_;
  std::vector<Vec3> f_, tq_, n_;
  std::vector<std::string> gname_;
  std::vector<std::vector<int>> gtris_;
};

}  // namespace biotill::dem
