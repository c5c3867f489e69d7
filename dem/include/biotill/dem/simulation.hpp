#pragma once
// The DEM engine: spheres, plane and mesh walls, one contact table, velocity
// Verlet. Forces are computed per neighbour-list entry into a pair buffer
// and then summed per particle in a fixed order, so results are bitwise
// identical for any thread count (no atomics, no racing float sums).
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "biotill/dem/clump_bodies.hpp"
#include "biotill/dem/contact/parallel_bond.hpp"
#include "biotill/dem/contact_table.hpp"
#include "biotill/dem/detail/block_claims.hpp"
#include "biotill/dem/detail/pair_batch.hpp"
#include "biotill/dem/mesh_wall.hpp"
#include "biotill/dem/neighbor_list.hpp"
#include "biotill/dem/particles.hpp"
#include "biotill/dem/triangle_bins.hpp"
#include "biotill/dem/walls.hpp"

// Rows per block of the pair loops (a fixed constant: the sums, and so the
// results, follow the blocks; -DBIOTILL_DEM_PAIR_ROWS=... for measurements).
#ifndef BIOTILL_DEM_PAIR_ROWS
#define BIOTILL_DEM_PAIR_ROWS 256
#endif

namespace biotill::dem {

struct SimulationConfig {
  double dt = 1e-5;             ///< s
  Vec3 gravity{0, 0, -9.81};    ///< m/s^2
  double skin = 0.0;            ///< m Verlet skin; 0 = 0.25 * smallest diameter at first build
  int threads = 1;              ///< OpenMP threads of every loop
  int reorder_every = 10;       ///< Morton reordering every this many rebuilds (0 = never)
  bool brute_force_mesh_search = false;  ///< test only: every triangle per particle, not the bins
  bool full_wall_search = false;  ///< test only: search every particle's wall candidates at each refresh
  /// Test only: rebuild the pair list whenever 2 d_max > skin instead of
  /// first checking whether a pair really came into reach (simulation_verlet.cpp).
  bool classic_rebuild_test = false;
  /// Between rebuilds, find the pairs in reach that the list misses (only
  /// particles moved more than half the skin can form one) and compute them
  /// apart, rebuilding only when those particles exceed n/16
  /// (simulation_extra_pairs.cpp). false: rebuild at the first missing pair
  /// (the trajectory of the classic rule, bitwise, without reordering).
  bool extra_pairs = true;
  /// Margin of the extra-pair candidates, in skins (0..2; 0: search every
  /// step). The fast particles' unlisted pairs within reach + margin are kept
  /// as candidates, and a fast particle is searched again only after moving
  /// a quarter margin; forces are bitwise those of a search every step
  /// (simulation_extra_pairs.cpp). Ignored with bonds.
  double extra_pair_margin = 1.0;
  /// Simultaneous wall contacts a particle may have (1..kMaxWallSlots). A
  /// particle on a mesh edge sampled finer than its size touches one vertex or
  /// edge per segment (blade meshes: up to ~12); memory grows ~150 B per slot.
  int wall_slots = 6;
};

/// A parallel bond between particles a and b (ids), see contact/parallel_bond.hpp.
struct Bond {
  std::int64_t a = -1, b = -1;
  int type = 0;
  BondState state;
  int entry = -1;  ///< neighbour-list entry of the pair (-1: not listed), set at rebuild
};

/// One wall contact of one particle; kept across steps with its history.
struct WallSlot {
  std::int64_t key = -1;  ///< plane k: k; mesh m triangle t: ((m+1) << 32) | t
  ContactHistory h;
};

class Simulation {
 public:
  static constexpr int kMaxWallSlots = 32;  ///< upper bound of SimulationConfig::wall_slots

  Simulation(ContactTable table, SimulationConfig cfg);

  /// Adds a solid sphere; returns its id (0, 1, 2, ...). Throws InputError on
  /// a bad radius or material index.
  std::int64_t add_sphere(Vec3 x, double radius, int material, Vec3 v = {}, Vec3 w = {});
  /// Registers a multi-sphere template (mass properties from the template
  /// material's density); returns its index. Throws InputError on a bad template.
  int add_clump_template(const ClumpTemplate& t);
  /// Adds a rigid clump of template 'tmpl' with its centre of mass at 'com',
  /// orientation q (principal frame -> world), velocity v and angular velocity
  /// w; returns the body index. Its member spheres get consecutive particle ids.
  int add_clump(int tmpl, Vec3 com, Quat q = {}, Vec3 v = {}, Vec3 w = {});
  /// Registers bond parameters; returns the bond type index. Throws InputError
  /// on a non-positive stiffness, strength or radius multiplier.
  int add_bond_type(const BondParams& b);
  /// Bonds every pair of particles (not of one clump) whose surfaces are
  /// closer than 'gap' (m) now, optionally only between materials ma and mb
  /// (-1: any), skipping pairs already bonded (EDEM: bonds form at a bond
  /// formation time between touching particles). Returns the number created.
  std::size_t bond_touching(int type, double gap, int ma = -1, int mb = -1);
  /// Bonds particles with ids a and b.
  void add_bond(std::int64_t a, std::int64_t b, int type);
  const std::vector<Bond>& bonds() const { return bonds_; }
  std::size_t num_broken_bonds() const;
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
  Particles& particles_mutable() {
    forces_valid_ = false;
    type_used_.clear();  // materials may change: every pair counts until the next rebuild
    return p_;
  }
  /// Current index of a particle id (indices change when reordering).
  int index_of(std::int64_t id) const { return index_of_id_.at(id); }

  const ClumpBodies& clumps() const { return bodies_; }
  /// Mutable body state for initial conditions; marks the forces as stale.
  ClumpBodies& clumps_mutable() { forces_valid_ = false; return bodies_; }
  const ClumpProperties& clump_template(int k) const { return clump_props_.at(k); }
  std::size_t num_clump_templates() const { return clump_props_.size(); }

  const ContactTable& table() const { return table_; }
  std::size_t num_planes() const { return planes_.size(); }
  PlaneWall& plane(int k) { return planes_.at(k); }
  /// Force on plane k (N) from the last force evaluation.
  Vec3 plane_force(int k) const { return plane_force_.at(k); }
  std::size_t num_meshes() const { return meshes_.size(); }
  MeshWall& mesh(int k) { return meshes_.at(k); }
  const MeshWall& mesh(int k) const { return meshes_.at(k); }

  /// Largest distance any mesh vertex moves in one step at the rates of the
  /// next step (speed x dt, >= the chord), m; 0 without moving meshes.
  double max_mesh_travel_per_step() const;
  /// Smallest particle radius, m (+infinity without particles).
  double min_radius() const;

  /// Kinetic energy (translation + rotation), J.
  double kinetic_energy() const;
  /// Gravity potential -m g.x plus stored Hertz elastic energy of the pair
  /// and wall contacts (Hertz contacts only; other laws add 0), J.
  double potential_energy() const;
  /// Number of touching particle-particle and particle-wall contacts.
  std::size_t num_contacts() const;
  long num_rebuilds() const { return rebuilds_; }
  /// Pairs in reach outside the neighbour list, computed apart (SimulationConfig::extra_pairs).
  std::size_t num_extra_pairs() const { return extra_.size(); }
  /// Fast particles searched for extra pairs so far (one per particle and step searched).
  long num_extra_searches() const { return extra_searches_; }
  /// Wall-candidate searches (at every rebuild, and alone when only walls moved).
  long num_wall_searches() const { return wall_searches_; }
  /// Particles whose wall candidates were searched, over all searches (a
  /// partial search keeps those far from every mesh, simulation_rebuild.cpp).
  long num_wall_particle_searches() const { return wall_particle_searches_; }
  /// Memory of particle, neighbour, history and force buffers, bytes.
  std::size_t memory_bytes() const;

  /// Checkpoint: every quantity that evolves (particles, time, step and
  /// rebuild counts, skin, neighbour list with contact histories in list
  /// order, pair and wall-slot forces, wall candidates, plane points, mesh
  /// motion state), so that load + run continues bitwise identically.
  /// Binary, format in docs/dem.md "Run and checkpoints"; IoError on a failed
  /// write. Not saved: observers, the thread count and prescribed motions
  /// (std::function): rebuild the simulation the same way (same deck), then
  /// load_state. In simulation_state.cpp.
  void save_state(std::ostream& out) const;
  /// Replaces the evolving state by the checkpoint's (all or nothing).
  /// InputError naming `source` for a foreign, truncated or corrupt file or one
  /// that does not match this simulation (dt, gravity, materials, walls, meshes).
  void load_state(std::istream& in, const std::string& source = "checkpoint");

 private:
  void ensure_forces();
  void rebuild();                            // simulation_rebuild.cpp
  void build_wall_candidates(double rmax, bool partial = false);  // simulation_rebuild.cpp
  bool pair_list_complete(double dmax);      // simulation_verlet.cpp
  void collect_moved(double t, std::vector<int>& out);  // simulation_verlet.cpp: |x - x_ref| > t, ascending
  bool refresh_extra_pairs();                // simulation_extra_pairs.cpp
  double extra_fast_threshold() const;       // skin / 2, less round-off: "fast" particles
  bool search_extra_pairs(const std::vector<int>& fast);   // every step (margin 0)
  bool track_extra_pairs(const std::vector<int>& fast);    // candidates with a margin
  void forget_tracking();                                  // tracked set emptied (list rebuilt)
  struct FastGrid;                                         // simulation_extra_pairs.cpp
  FastGrid bin_fast(const std::vector<int>& set, double reach);
  template <class F>
  void find_in_chunks(int count, F&& fn);                 // simulation_extra_pairs.cpp
  void extra_pair_forces();                  // simulation_extra_pairs.cpp
  double max_radius() const;                 // simulation_rebuild.cpp
  bool wall_candidates_stale(double dmax);  // simulation_verlet.cpp
  // Force pass (simulation_forces.cpp, simulation_walls.cpp): one parallel
  // region; the *_rows members are worksharing loops run inside it.
  static constexpr int kWallBlock = 1024;  // fixed wall-resultant blocks: thread-count independent sums
  void compute_forces(bool final_kick);
  void dispatch_pair_rows();
  template <int kN, int kT, int kC, int kR>
  void pair_rows();
  template <int kC, int kR>
  void pair_rows_batched();
  void wall_rows(int& failed, std::string& failure);
  void reduce_rows(bool final_kick);
  void move_walls();
  void index_bonds();
  void bond_pass();
  void wall_contacts(int i, WallSlot* slots_new, int& nnew);
  void mesh_loads_pass(bool integrate);  // simulation_mesh.cpp

  ContactTable table_;
  SimulationConfig cfg_;
  Particles p_;
  ClumpBodies bodies_;
  std::vector<ClumpProperties> clump_props_;
  std::vector<int> clump_material_;
  std::vector<BondParams> bond_types_;
  std::vector<Bond> bonds_;
  std::vector<BondOutput> bond_force_;
  std::vector<int> bond_off_, bond_ref_;  // per particle: 2*bond + side (0: a, 1: b), ascending
  std::vector<char> bonded_entry_;        // per neighbour entry: an intact bond replaces the contact
  std::vector<PlaneWall> planes_;
  std::vector<MeshWall> meshes_;
  NeighborList nl_;
  struct PairForce {  // j-side result of one entry (i's side is summed in the pair loop)
    Vec3 f, tj;
  };
  // The pair loops sum both sides of an entry into their row block's sums
  // when j lies in the same block of kPairRows rows as i (three entries in
  // four in a Morton-ordered bed); only the other entries ("cross") leave
  // their j side in pair_force_, in transposed order (ascending i per j),
  // for the reduction. Indexed from the list (index_cross_entries) at the
  // first force pass after each rebuild or checkpoint load.
  std::vector<PairForce> pair_force_;
  std::vector<int> cross_slot_;  // per entry: its slot in pair_force_, -1 within a block
  std::vector<int> cross_off_;   // per particle j: its slots [cross_off_[j], cross_off_[j + 1])
  long cross_for_ = -1;          // rebuilds_ when cross_slot_ was indexed (-1: never, or a load since)
  std::vector<int> cross_num_;   // index_cross_entries scratch
  void index_cross_entries();
  struct PairScratch {  // per thread: one row block of pair_rows_batched
    detail::PairLanes in;
    detail::PairLanesOut out;
    std::vector<int> cand_k, cand_r, apart_k;  // the block's entries within reach (and row) / apart
    std::vector<double> cand_x, cand_y, cand_z;  // x_i - x_j of the entries within reach
  };
  std::vector<PairScratch> pair_scratch_;
  // Per entry: 0 = its pair-buffer slot and history are known zero (it was
  // apart at the last force pass), so the batched loop need not touch them.
  // Set to 1 (unknown) for every entry after a rebuild or a checkpoint load.
  std::vector<char> pair_live_;
  long pair_live_for_ = -1;                       // rebuilds_ when pair_live_ was set (-1: never)
  std::vector<unsigned char> pair_block_sparse_;  // per row block: < 75 % within reach at the last pass
  static constexpr int kPairRows = BIOTILL_DEM_PAIR_ROWS;  // rows per block of the pair loops
  detail::BlockClaims pair_claims_;     // its blocks' distribution over the threads
  static constexpr int kReduceBlock = 1024;  // particles per block of reduce_rows
  detail::BlockClaims wall_claims_, reduce_claims_, drift_claims_;  // wall_rows, reduce_rows, kick_drift
  std::vector<char> type_used_;  // per material: a particle of it exists (set at each rebuild)
  long pair_contacts_ = -1;  // touching pairs of the last force pass (-1: none yet, count the histories)
  std::vector<Vec3> x_ref_;   // positions at the last rebuild
  std::vector<Vec3> x_cref_;  // positions at the last wall-candidate search
  double cand_excess_ = 0;    // max |x_cref_ - x_ref_|, m
  std::vector<int> verlet_fast_;                              // pair_list_complete scratch
  std::vector<std::vector<int>> verlet_runs_;                 // pair_list_complete: per-block fast particles
  bool verlet_stop_ = false;                                  // pair_list_complete: a missing pair was found
  std::vector<std::pair<std::int64_t, int>> verlet_keyed_;  // pair_list_complete scratch
  // Extra pairs: in reach, not in the list (simulation_extra_pairs.cpp).
  std::vector<NeighborList::ExtraPair> extra_, extra_next_;  // sorted by (a, b), a < b
  std::vector<Vec3> extra_f_, extra_t_;  // per particle: force / torque sums of its extra pairs
  std::vector<char> extra_flag_;         // per particle: extra_f_ / extra_t_ hold a sum
  std::vector<int> extra_touched_;       // particles with extra_flag_ set
  std::vector<char> fast_flag_;          // refresh_extra_pairs scratch (all 0 between calls)
  std::vector<int> fast_cell_start_, fast_cell_list_, fast_cell_of_;  // refresh_extra_pairs: fast-particle grid
  std::vector<std::vector<std::pair<int, int>>> extra_runs_;  // refresh_extra_pairs: per-chunk pairs
  std::vector<std::pair<int, int>> extra_found_;             // refresh_extra_pairs: joined, sorted
  // track_extra_pairs: particles fast since the last build, each with the
  // position of its last search (simulation_extra_pairs.cpp).
  std::vector<int> tracked_, track_check_;
  std::vector<char> track_flag_;
  std::vector<Vec3> track_ref_;
  long extra_searches_ = 0;
  std::vector<std::vector<int>> drift_moved_;  // kick_drift: fast particles per block
  bool drift_moved_ready_ = false;             // drift_moved_ is this step's
  bool cref_test_used_ = false;    // the last wall-candidate test needed max |x - x_cref_|
  bool drift_cref_ready_ = false;  // drift_cref_max_ is this step's max |x - x_cref_|, m
  double drift_cref_max_ = 0;
  std::vector<int> index_of_id_;
  // Wall contacts: cfg_.wall_slots per particle, with per-slot results.
  std::vector<WallSlot> slots_;
  std::vector<int> slot_count_;
  struct SlotForce {
    Vec3 f, torque;  // force and torque on the particle
  };
  std::vector<SlotForce> slot_force_;
  std::vector<Vec3> wall_torque_;  // per slot: torque on a mesh about its pivot
  std::vector<double> slot_wear_;  // per slot: |F_n| |v_t,rel| for meshes tracking loads
  std::vector<Vec3> wall_part_;    // per kWallBlock block: wall force / mesh torque sums
  // The particles with wall candidates (ascending) and each kWallBlock
  // block's first of them: wall_rows visits only those (an eighth of a bed
  // in a box). Listed at the first force pass after each candidate search
  // or checkpoint load, when the others' slot counts are set to zero.
  std::vector<int> wall_list_, wall_list_off_;
  long wall_list_for_ = -1;  // wall_searches_ when listed (-1: never, or a load since)
  int wall_list_n_ = -1;     // particle count when listed
  void list_wall_particles();
  // Wall candidates per particle (CSR of keys: planes, then mesh triangles).
  std::vector<int> cand_off_, cand_off_next_;
  std::vector<std::int64_t> cand_;
  TriangleBins tri_bins_;  // rebuilt at every wall-candidate search from the current vertices
  std::vector<std::vector<std::int64_t>> cand_scratch_;  // per-thread candidate runs (capacity reused)
  std::vector<Vec3> plane_force_;
  std::vector<Vec3> plane_ref_;  // plane points at the last wall-candidate search
  std::vector<std::function<void(const Simulation&)>> observers_;
  std::vector<long> observer_every_;
  double skin_ = 0, gap_ = 0, time_ = 0;
  long steps_ = 0, rebuilds_ = 0, wall_searches_ = 0;
  long wall_particle_searches_ = 0;  // particles whose wall candidates were searched
  bool forces_valid_ = false;
};

}  // namespace biotill::dem
