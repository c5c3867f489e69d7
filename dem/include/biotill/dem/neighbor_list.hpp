#pragma once
// Half neighbour list (each pair once, i < j by index) from a cell grid,
// with per-pair contact history that survives rebuilds and reordering
// because it is matched by particle ids, and the transposed index used for
// the fixed-order (thread-count independent) force reduction.
#include <cstdint>
#include <vector>

#include "biotill/dem/contact_kernel.hpp"
#include "biotill/dem/particles.hpp"

namespace biotill::dem {

class NeighborList {
 public:
  /// Pairs with |x_i - x_j| < r_i + r_j + extra (extra = skin + attraction range).
  void build(const Particles& p, double extra, int threads);
  /// Space-filling-curve (Morton) order of the cells of a grid of cell size
  /// 'cell'; permuting particles by it keeps neighbours close in memory.
  static std::vector<int> morton_order(const Particles& p, double cell);

  /// Active (non-zero) histories keyed by ordered id pairs; call before the
  /// particles are reordered or the list rebuilt.
  struct Saved {
    std::uint64_t key;  // (min id << 32) | max id
    ContactHistory h;   // oriented with the smaller id as i
  };
  std::vector<Saved> save_history(const Particles& p) const;
  void restore_history(const Particles& p, const std::vector<Saved>& saved);
  /// build() that carries the histories of the previous build over by
  /// particle index: order[k] = index before the last permutation of the
  /// particle now at k (nullptr: unchanged; appended particles have none).
  /// Same result as save_history + permute + build + restore_history, but a
  /// short sorted-list search per entry instead of a global sort by ids.
  /// A pair the list does not hold (a < b, indices at the last build), with
  /// its history oriented for a; see Simulation's extra pairs.
  struct ExtraPair {
    int a = 0, b = 0;
    ContactHistory h;
  };
  /// `extra` (sorted by (a, b), optional): histories of pairs outside the old
  /// list, carried over like the list's own.
  void rebuild_keep_history(const Particles& p, double extra, int threads,
                            const std::vector<int>* order = nullptr,
                            const std::vector<ExtraPair>* extra_pairs = nullptr);

  /// Appends to `out` every particle j whose position at the last build (the
  /// grid binned then) lies within r + r_j + extra of x; extra + r must not
  /// exceed r_max + the build's extra (one cell). Needs bin() or a build.
  void near_reference(Vec3 x, double r, double extra, std::vector<int>& out) const;
  /// Bins positions x (radii of p) into the cell grid of a build with this
  /// extra (done by every build; call it after a checkpoint is loaded, with
  /// the build's positions, to query near_reference).
  void bin(const std::vector<Vec3>& x, const Particles& p, double extra, int threads);
  bool binned() const { return grid_.ok; }
  /// Drops the grid (the lists were replaced, e.g. from a checkpoint).
  void forget_bins() { grid_.ok = false; }

  std::size_t num_pairs() const { return j.size(); }
  std::size_t bytes() const;

  /// Particle ids at the last build (rebuild_keep_history matches the old
  /// lists by index only while they agree); part of a checkpoint.
  const std::vector<std::int64_t>& built_ids() const { return built_ids_; }
  void set_built_ids(std::vector<std::int64_t> ids) { built_ids_ = std::move(ids); }

  std::vector<int> offset;             ///< size n+1, entries of i: [offset[i], offset[i+1])
  std::vector<int> j;                  ///< neighbour index per entry
  std::vector<ContactHistory> hist;    ///< per entry
  /// Transposed index: the entries in which p is the j partner occupy the
  /// slots [t_offset[p], t_offset[p+1]) in ascending entry order, and entry k
  /// sits at slot t_pos[k] (so a per-entry j-side result written at t_pos[k]
  /// is read contiguously per particle).
  std::vector<int> t_offset, t_pos;

 private:
  void build_lists(const Particles& p, double extra, int threads);  // all but hist
  void transpose(int n, int threads);                              // t_offset, t_pos from offset, j
  std::vector<Saved> save_history(const std::int64_t* id,
                                  const std::vector<ExtraPair>* extra_pairs = nullptr) const;
  std::vector<std::int64_t> built_ids_;  ///< p.id at the last build (guards rebuild_same_order)
  struct GridInfo {  // the cell grid of the last bin()
    Vec3 lo;
    double inv_cell = 1;
    int nx = 1, ny = 1, nz = 1;
    bool ok = false;
  } grid_;
  std::vector<int> old_offset_, old_j_;  ///< rebuild_same_order scratch (capacity reused)
  std::vector<ContactHistory> old_hist_;
  struct Packed {  // position and radius, in cell order
    double x, y, z, r;
  };
  struct Scratch {  // build work arrays, kept so that rebuilds reuse their memory
    std::vector<int> cell_of, cell_start, cell_list, fill;
    std::vector<Packed> packed;
    std::vector<std::vector<int>> block;  // per-thread neighbour runs
    std::vector<std::vector<int>> t_count;  // per-thread partner counts, then write positions
  } scr_;
};

}  // namespace biotill::dem
