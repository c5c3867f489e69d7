#pragma once
// State and velocity-Verlet integration of rigid multi-sphere bodies. The
// member spheres live in Particles (body >= 0, inv_mass = inv_inertia = 0)
// so contact detection is unchanged; their forces are gathered here, the
// body is integrated (translation + quaternion rotation at constant angular
// momentum between kicks), and the members are placed back rigidly.
#include <cstdint>
#include <vector>

#include "biotill/dem/clump.hpp"
#include "biotill/dem/particles.hpp"

namespace biotill::dem {

class ClumpBodies {
 public:
  std::vector<Vec3> x, v;          ///< centre of mass (m), velocity (m/s)
  std::vector<Quat> q;             ///< body frame -> world
  std::vector<Vec3> L;             ///< world angular momentum, kg m^2/s
  std::vector<Vec3> f, t;          ///< total force (N) and torque about the COM (N m)
  std::vector<double> mass;        ///< kg
  std::vector<Vec3> inv_inertia;   ///< 1 / principal moments
  std::vector<int> tmpl;           ///< template index
  std::vector<int> member_offset;  ///< size n+1; members of b: [offset[b], offset[b+1])
  std::vector<std::int64_t> member_id;
  std::vector<Vec3> member_pos;    ///< member centre in the body frame, m
  std::vector<int> member_index;   ///< current particle index of each member

  std::size_t size() const { return x.size(); }
  std::size_t num_members() const { return member_id.size(); }
  Vec3 omega(int b) const { return detail::omega_from_momentum(q[b], inv_inertia[b], L[b]); }

  /// Appends a body; 'ids' are the member particle ids (already added).
  void add(const ClumpProperties& p, int template_index, Vec3 com, Quat orientation, Vec3 vel, Vec3 omega,
           const std::vector<std::int64_t>& ids);
  /// After particles were reordered: member_index[k] = index_of_id[member_id[k]].
  void refresh_indices(const std::vector<int>& index_of_id);
  /// f = M g + sum f_k; t = sum (t_k + (x_k - X) x f_k), members in fixed order.
  void gather(const Particles& p, Vec3 gravity, int threads);
  /// v += dt/2 f/M, L += dt/2 t.
  void kick(double dt, int threads);
  /// X += dt v, q advanced at constant L, members placed rigidly; returns the
  /// largest member displacement from x_ref (m).
  double drift(Particles& p, const std::vector<Vec3>& x_ref, double dt, int threads);
  /// Member velocities and spins from the body state.
  void sync_members(Particles& p, int threads) const;
  /// Translational + rotational kinetic energy, J.
  double kinetic_energy() const;
  std::size_t bytes() const;
};

}  // namespace biotill::dem
