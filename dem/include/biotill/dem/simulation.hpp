#pragma once
// The DEM engine: spheres, plane and mesh walls, one contact table, velocity
// Verlet. Forces are computed per neighbour-list entry into a pair buffer
// and then summed per particle in a fixed order, so results are bitwise
// identical for any thread count (no atomics, no racing float sums).
#include <cstdint>
#include <functional>
#include <vector>

#include "biotill/dem/contact_table.hpp"
#include "biotill/dem/mesh_wall.hpp"
#include "biotill/dem/neighbor_list.hpp"
#include "biotill/dem/particles.hpp"
#include "biotill/dem/walls.hpp"

namespace biotill::dem {

struct SimulationConfig {
  double dt = 1e-5;             ///< s
  Vec3 gravity{0, 0, -9.81};    ///< m/s^2
  double skin = 0.0;            ///< m Verlet skin; 0 = 0.25 * smallest diameter at first build
  int threads = 1;              ///< OpenMP threads of every loop
  int reorder_every = 10;       ///< Morton reordering every this many rebuilds (0 = never)
};

/// One wall contact of one particle; kept across steps with its history.
struct WallSlot {
  std::int64_t key = -1;  ///< plane k: k; mesh m triangle t: ((m+1) << 32) | t
  ContactHistory h;
};

class Simulation {
 public:
  static constexpr int kWallSlots = 6;  ///< max simultaneous wall contacts per particle

  Simulation(ContactTable table, SimulationConfig cfg);

  /// Adds a solid sphere; returns its id (0, 1, 2, ...). Throws InputError on
  /// a bad radius or material index.
  std::int64_t add_sphere(Vec3 x, double radius, int material, Vec3 v = {}, Vec3 w = {});
  int add_plane(PlaneWall w);
  void add_box(Vec3 lo, Vec3 hi, int material);
  int add_mesh(MeshWall m);

  /// Advances n steps (velocity Verlet). Observers run after each step whose
  /// count is a multiple of their interval.
  void run(long n);
  void step();
  void add_observer(long every, std::function<void(const Simulation&)> fn);

  double time() const { return time_; }
  long steps_done() const { return steps_; }
  double dt() const { return cfg_.dt; }
  void set_threads(int n) { cfg_.threads = n > 0 ? n : 1; }
  int threads() const { return cfg_.threads; }
  double skin() const { return skin_; }

  const Particles& particles() const { return p_; }
  /// Mutable access for initial conditions; marks the forces as stale.
  Particles& particles_mutable() { forces_valid_ = false; return p_; }
  /// Current index of a particle id (indices change when reordering).
  int index_of(std::int64_t id) const { return index_of_id_.at(id); }

  const ContactTable& table() const { return table_; }
  std::size_t num_planes() const { return planes_.size(); }
  PlaneWall& plane(int k) { return planes_.at(k); }
  /// Force on plane k (N) from the last force evaluation.
  Vec3 plane_force(int k) const { return plane_force_.at(k); }
  std::size_t num_meshes() const { return meshes_.size(); }
  MeshWall& mesh(int k) { return meshes_.at(k); }
  const MeshWall& mesh(int k) const { return meshes_.at(k); }

  /// Kinetic energy (translation + rotation), J.
  double kinetic_energy() const;
  /// Gravity potential -m g.x plus stored Hertz elastic energy of the pair
  /// and wall contacts (Hertz contacts only; other laws add 0), J.
  double potential_energy() const;
  /// Number of touching particle-particle and particle-wall contacts.
  std::size_t num_contacts() const;
  long num_rebuilds() const { return rebuilds_; }
  /// Memory of particle, neighbour, history and force buffers, bytes.
  std::size_t memory_bytes() const;

 private:
  void ensure_forces();
  void rebuild();
  void compute_forces(bool final_kick);
  void dispatch_pair_pass();
  template <int kN, int kT, int kC, int kR>
  void pair_pass();
  void move_walls();
  void wall_contacts(int i, WallSlot* slots_new, int& nnew);

  ContactTable table_;
  SimulationConfig cfg_;
  Particles p_;
  std::vector<PlaneWall> planes_;
  std::vector<MeshWall> meshes_;
  NeighborList nl_;
  struct PairForce {  // j-side result of one entry (i's side is summed in pair_pass)
    Vec3 f, tj;
  };
  std::vector<PairForce> pair_force_;
  std::vector<Vec3> x_ref_;  // positions at the last rebuild
  std::vector<int> index_of_id_;
  // Wall contacts: kWallSlots per particle, with per-slot results.
  std::vector<WallSlot> slots_;
  std::vector<int> slot_count_;
  struct SlotForce {
    Vec3 f, torque;  // force and torque on the particle
  };
  std::vector<SlotForce> slot_force_;
  std::vector<Vec3> wall_torque_;
  std::vector<Vec3> wall_part_;  // per-block wall sums  // per slot: torque on a mesh about its pivot
  // Mesh candidates per particle (CSR of keys), built at rebuild.
  std::vector<int> cand_off_;
  std::vector<std::int64_t> cand_;
  std::vector<Vec3> plane_force_;
  std::vector<Vec3> plane_ref_;  // plane points at the last rebuild
  std::vector<std::function<void(const Simulation&)>> observers_;
  std::vector<long> observer_every_;
  double skin_ = 0, gap_ = 0, time_ = 0;
  long steps_ = 0, rebuilds_ = 0;
  bool forces_valid_ = false;
};

}  // namespace biotill::dem
