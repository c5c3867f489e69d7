// Simulation neighbour rebuild (declared in simulation.hpp): optional Morton
// reordering, the particle pair list, and the wall (plane + mesh triangle)
// candidates of every particle.
#include <algorithm>

#include <omp.h>

#include "biotill/dem/simulation.hpp"

namespace biotill::dem {

namespace {
std::int64_t mesh_key(int m, int t) { return (std::int64_t(m + 1) << 32) | std::int64_t(t); }

// to = from, split over the threads (a serial copy of every position at
// each rebuild and wall search was a visible serial share of the step).
void copy_positions(const std::vector<Vec3>& from, std::vector<Vec3>& to, int threads) {
  to.resize(from.size());
  const std::ptrdiff_t n = std::ptrdiff_t(from.size());
#pragma omp parallel num_threads(threads)
  {
    const std::ptrdiff_t nt = omp_get_num_threads(), t = omp_get_thread_num();
    std::copy(from.begin() + n * t / nt, from.begin() + n * (t + 1) / nt, to.begin() + n * t / nt);
  }
}
}  // namespace

void Simulation::rebuild() {
  const int n = int(p_.size());
  double rmin = 1e300, rmax = 0;
  type_used_.assign(std::size_t(table_.num_types()), 0);
  for (int i = 0; i < n; ++i) {
    rmin = std::min(rmin, p_.radius[i]);
    rmax = std::max(rmax, p_.radius[i]);
    type_used_[std::size_t(p_.type[i])] = 1;
  }
  // Default skin r_min/2 (= d/4; 2 mm for 4 mm spheres): against 0.2 r_min
  // it halves the rebuilds of a bed cut by a fast blade for a few more
  // non-touching list entries (docs/BENCHMARKS.md, DEM solver).
  if (skin_ <= 0) skin_ = n > 0 ? 0.5 * rmin : 1e-3;
  gap_ = table_.max_gap(rmax);
  const bool reorder = cfg_.reorder_every > 0 && rebuilds_ % cfg_.reorder_every == 0 && n > 1;
  std::vector<int> order;  // old index of the particle now at k (histories follow it)
  if (reorder) {
    order = NeighborList::morton_order(p_, 2 * rmax + skin_ + gap_);
    p_.permute(order);
    // Only the first slot_count_ slots of a particle are live: gather them
    // in the new order, then scatter (no full-size copy of the slot array).
    std::vector<WallSlot> live;
    std::vector<int> c(n);
    for (int k = 0; k < n; ++k) {
      c[k] = slot_count_[order[k]];
      for (int q = 0; q < c[k]; ++q) live.push_back(slots_[std::size_t(order[k]) * cfg_.wall_slots + q]);
    }
    for (int k = 0, pos = 0; k < n; ++k)
      for (int q = 0; q < c[k]; ++q) slots_[std::size_t(k) * cfg_.wall_slots + q] = live[pos++];
    slot_count_.swap(c);
    for (int k = 0; k < n; ++k) index_of_id_[p_.id[k]] = k;
    bodies_.refresh_indices(index_of_id_);
  }
  nl_.rebuild_keep_history(p_, skin_ + gap_, cfg_.threads, reorder ? &order : nullptr, &extra_);
  extra_.clear();  // now in the list, histories carried
  forget_tracking();
  index_bonds();
  copy_positions(p_.x, x_ref_, cfg_.threads);
  build_wall_candidates(rmax);
  cand_excess_ = 0;
  ++rebuilds_;
}

// Cross entries (i and j in different row blocks) in transposed order: mark
// each transposed position whose entry is cross, and number the marks in
// position order; an entry's slot is the number of its position, a
// partner's first slot that of its first position.
void Simulation::index_cross_entries() {
  const int n = int(p_.size());
  const std::size_t ne = nl_.num_pairs();
  const int* off = nl_.offset.data();
  const int* J = nl_.j.data();
  const int* TP = nl_.t_pos.data();
  std::vector<int>& num = cross_num_;  // per transposed position (+ end): 1 if cross, then its number
  num.assign(ne + 1, 0);
  cross_slot_.resize(ne);
  cross_off_.resize(std::size_t(n) + 1);
#pragma omp parallel num_threads(cfg_.threads)
  {
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i)
      for (int k = off[i]; k < off[i + 1]; ++k) num[std::size_t(TP[k])] = J[k] / kPairRows != i / kPairRows;
#pragma omp single
    {
      int s = 0;
      for (std::size_t q = 0; q <= ne; ++q) {
        const int c = num[q];
        num[q] = s;
        s += c;
      }
      pair_force_.assign(std::size_t(num[ne]), PairForce{});
    }
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
      cross_off_[std::size_t(i)] = num[std::size_t(nl_.t_offset[i])];
      for (int k = off[i]; k < off[i + 1]; ++k)
        cross_slot_[std::size_t(k)] = J[k] / kPairRows != i / kPairRows ? num[std::size_t(TP[k])] : -1;
    }
  }
  cross_off_[std::size_t(n)] = num[ne];
  cross_for_ = rebuilds_;
}

double Simulation::max_radius() const {
  double r = 0;
  for (double x : p_.radius) r = std::max(r, x);
  return r;
}

// Wall candidates: planes and triangles within r + skin + gap of the centre,
// per particle in the order planes, then mesh m, triangle t ascending
// (binned = brute force). One search per particle, in fixed blocks (below).
void Simulation::build_wall_candidates(double rmax, bool partial) {
  const int n = int(p_.size());
  ++wall_searches_;
  const int np = int(planes_.size());
  // A partial search keeps a particle's candidates when they cannot have
  // changed: the planes have not moved since the last search (so its plane
  // candidates, found at x_cref_, stay valid while |x - x_cref_| + d_wall <=
  // skin, the test of wall_candidates_stale), it has no mesh candidates, and
  // x_cref_ lies farther than r + gap + 2 skin from the box of the current
  // mesh vertices: until the next search the particle and the mesh close by
  // at most a skin, so no triangle comes within r + gap + skin of it. The
  // kept lists are supersets in the same order (planes ascending), so the
  // wall contacts are bitwise those of a full search.
  if (partial) {
    partial = !cfg_.full_wall_search && int(cand_off_.size()) == n + 1 && int(x_cref_.size()) == n &&
              int(plane_ref_.size()) == np;
    for (int k = 0; partial && k < np; ++k) {
      const Vec3 d = planes_[k].point - plane_ref_[k];
      partial = d.x == 0 && d.y == 0 && d.z == 0;
    }
  }
  if (!partial) x_cref_.resize(std::size_t(n));
  for (auto& m : meshes_) m.mark_reference();
  plane_ref_.resize(planes_.size());
  for (std::size_t k = 0; k < planes_.size(); ++k) plane_ref_[k] = planes_[k].point;
  std::vector<int>& off = cand_off_next_;
  off.assign(n + 1, 0);
  if (meshes_.empty() && planes_.empty()) {
    copy_positions(p_.x, x_cref_, cfg_.threads);
    cand_off_.swap(off);
    cand_.clear();
    return;
  }
  if (!meshes_.empty()) tri_bins_.build(meshes_, 2 * (rmax + skin_ + gap_));
  const double keep2 = 0.25 * skin_ * skin_;  // kept only with half the skin left
  // Fixed blocks of particles taken dynamically (the particles near a mesh,
  // whose searches cost most, sit in a few blocks), each filling its own
  // buffer; joined in block order, so the result does not depend on the
  // thread count.
  constexpr int kBlock = 1024;
  const int nblocks = (n + kBlock - 1) / kBlock;
  std::vector<std::vector<std::int64_t>>& buf = cand_scratch_;
  if (int(buf.size()) < nblocks) buf.resize(std::size_t(nblocks));
  long searched = 0;
#pragma omp parallel num_threads(cfg_.threads) reduction(+ : searched)
  {
    std::vector<int> near;
#pragma omp for schedule(dynamic, 1)
    for (int b = 0; b < nblocks; ++b) {
      // The block's buffer moved into a local vector while it grows: the
      // vector headers in buf share cache lines, and a push_back through
      // them bounced the line between the cores.
      std::vector<std::int64_t> out;
      out.swap(buf[std::size_t(b)]);
      out.clear();
      const int lo = b * kBlock, hi = std::min(n, lo + kBlock);
      for (int i = lo; i < hi; ++i) {
        const std::size_t first = out.size();
        const Vec3 xi = p_.x[i];
        if (partial) {
          const int o0 = cand_off_[i], o1 = cand_off_[i + 1];
          const bool has_mesh = o1 > o0 && cand_[std::size_t(o1 - 1)] >= np;  // mesh keys follow the planes
          const Vec3 xc = x_cref_[std::size_t(i)];
          if (!has_mesh && norm2(xi - xc) <= keep2 &&
              !(!meshes_.empty() && tri_bins_.near_box(xc, p_.radius[i] + gap_ + 2 * skin_))) {
            out.insert(out.end(), cand_.begin() + o0, cand_.begin() + o1);
            off[i + 1] = o1 - o0;
            continue;
          }
        }
        ++searched;
        x_cref_[std::size_t(i)] = xi;
        const double cut = p_.radius[i] + skin_ + gap_;
        for (int k = 0; k < np; ++k) {
          const double d = dot(xi - planes_[k].point, planes_[k].normal);
          if (d < cut && d > -cut) out.push_back(k);
        }
        if (!meshes_.empty()) {
          if (cfg_.brute_force_mesh_search)
            brute_force_near(meshes_, xi, cut, near);
          else
            tri_bins_.query(xi, cut, near);
          for (int g : near) out.push_back(mesh_key(tri_bins_.mesh_of(g), tri_bins_.local_of(g)));
        }
        off[i + 1] = int(out.size() - first);
      }
      out.swap(buf[std::size_t(b)]);
    }
  }
  wall_particle_searches_ += searched;
  for (int i = 0; i < n; ++i) off[i + 1] += off[i];
  cand_off_.swap(off);
  cand_.resize(cand_off_[n]);
#pragma omp parallel for schedule(dynamic, 4) num_threads(cfg_.threads)
  for (int b = 0; b < nblocks; ++b)
    std::copy(buf[std::size_t(b)].begin(), buf[std::size_t(b)].end(), cand_.begin() + cand_off_[b * kBlock]);
}

}  // namespace biotill::dem
