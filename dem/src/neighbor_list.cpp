#include "biotill/dem/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include <omp.h>

#include "biotill/common/error.hpp"

namespace biotill::dem {

namespace {

struct Grid {
  Vec3 lo;
  double inv_cell = 1;
  int nx = 1, ny = 1, nz = 1;
  int cell_of(Vec3 x) const {
    int ix = std::clamp(int((x.x - lo.x) * inv_cell), 0, nx - 1);
    int iy = std::clamp(int((x.y - lo.y) * inv_cell), 0, ny - 1);
    int iz = std::clamp(int((x.z - lo.z) * inv_cell), 0, nz - 1);
    return (iz * ny + iy) * nx + ix;
  }
};

Grid make_grid(const std::vector<Vec3>& X, const Particles& p, double cell) {
  Grid g;
  const std::size_t n = X.size();
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x = X[i];
    if (!(std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z)))
      throw NumericalError("particle id " + std::to_string(p.id[i]) +
                           " has a non-finite position (time step too large?)");
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  }
  if (n == 0) lo = hi = {};
  // Cap the cell count near 2n so that escaped particles cannot blow up memory.
  const double max_cells = 2.0 * double(n) + 64.0;
  for (;;) {
    const double ex = hi.x - lo.x, ey = hi.y - lo.y, ez = hi.z - lo.z;
    g.nx = int(ex / cell) + 1;
    g.ny = int(ey / cell) + 1;
    g.nz = int(ez / cell) + 1;
    if (double(g.nx) * g.ny * g.nz <= max_cells) break;
    cell *= 1.26;
  }
  g.lo = lo;
  g.inv_cell = 1.0 / cell;
  return g;
}

std::uint32_t spread3(std::uint32_t v) {  // 10 bits -> every third bit
  v &= 0x3ff;
  v = (v | (v << 16)) & 0x030000FF;
  v = (v | (v << 8)) & 0x0300F00F;
  v = (v | (v << 4)) & 0x030C30C3;
  v = (v | (v << 2)) & 0x09249249;
  return v;
}

std::uint64_t make_key(std::int64_t a, std::int64_t b) {
  return (std::uint64_t(std::min(a, b)) << 32) | std::uint64_t(std::max(a, b));
}

}  // namespace

std::vector<int> NeighborList::morton_order(const Particles& p, double cell) {
  const std::size_t n = p.size();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (n == 0) return order;
  const Grid g = make_grid(p.x, p, cell);
  std::vector<std::uint32_t> code(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x = p.x[i];
    auto q = [&](double c, double l, int nc) {
      return std::uint32_t(std::clamp(int((c - l) * g.inv_cell), 0, nc - 1)) & 0x3ff;
    };
    code[i] = spread3(q(x.x, g.lo.x, g.nx)) | (spread3(q(x.y, g.lo.y, g.ny)) << 1) |
              (spread3(q(x.z, g.lo.z, g.nz)) << 2);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return code[a] < code[b]; });
  return order;
}

void NeighborList::build(const Particles& p, double extra, int threads) {
  build_lists(p, extra, threads);
  hist.assign(j.size(), ContactHistory{});
}

void NeighborList::bin(const std::vector<Vec3>& X, const Particles& p, double extra, int threads) {
  const int n = int(X.size());
  double rmax = 0;
  for (int i = 0; i < n; ++i) rmax = std::max(rmax, p.radius[i]);
  const double cell = std::max(2.0 * rmax + extra, 1e-12);
  const Grid g = make_grid(X, p, cell);
  grid_ = {g.lo, g.inv_cell, g.nx, g.ny, g.nz, true};
  const int ncell = g.nx * g.ny * g.nz;

  // Counting sort of particles into cells (in index order: deterministic).
  // Work arrays are members: their memory is reused by every rebuild (page
  // faults on fresh buffers cost as much as the search itself).
  std::vector<int>& cell_of = scr_.cell_of;
  std::vector<int>& cell_start = scr_.cell_start;
  std::vector<int>& cell_list = scr_.cell_list;
  cell_of.resize(n);
  cell_list.resize(n);
  cell_start.assign(ncell + 1, 0);
#pragma omp parallel for schedule(dynamic, 4096) num_threads(threads)
  for (int i = 0; i < n; ++i) cell_of[i] = g.cell_of(X[i]);
  for (int i = 0; i < n; ++i) ++cell_start[cell_of[i] + 1];
  for (int c = 0; c < ncell; ++c) cell_start[c + 1] += cell_start[c];
  {
    std::vector<int>& fill = scr_.fill;
    fill.assign(cell_start.begin(), cell_start.end() - 1);
    for (int i = 0; i < n; ++i) cell_list[fill[cell_of[i]]++] = i;
  }

  // Positions and radii in cell order: the distance tests of one particle
  // read a few contiguous runs instead of scattered particle data.
  std::vector<Packed>& packed = scr_.packed;
  packed.resize(n);
#pragma omp parallel for schedule(dynamic, 4096) num_threads(threads)
  for (int k = 0; k < n; ++k) {
    const int i = cell_list[k];
    packed[k] = {X[i].x, X[i].y, X[i].z, p.radius[i]};
  }
}

void NeighborList::near_reference(Vec3 x, double r, double extra, std::vector<int>& out) const {
  const GridInfo& g = grid_;
  const int ix = std::clamp(int((x.x - g.lo.x) * g.inv_cell), 0, g.nx - 1);
  const int iy = std::clamp(int((x.y - g.lo.y) * g.inv_cell), 0, g.ny - 1);
  const int iz = std::clamp(int((x.z - g.lo.z) * g.inv_cell), 0, g.nz - 1);
  const int x0 = std::max(ix - 1, 0), x1 = std::min(ix + 1, g.nx - 1);
  const std::vector<int>& cs = scr_.cell_start;
  for (int z = std::max(iz - 1, 0); z <= std::min(iz + 1, g.nz - 1); ++z)
    for (int y = std::max(iy - 1, 0); y <= std::min(iy + 1, g.ny - 1); ++y) {
      const int row = (z * g.ny + y) * g.nx;
      for (int k = cs[std::size_t(row + x0)]; k < cs[std::size_t(row + x1 + 1)]; ++k) {
        const Packed& q = scr_.packed[std::size_t(k)];
        const double dx = x.x - q.x, dy = x.y - q.y, dz = x.z - q.z;
        const double cut = r + q.r + extra;
        if (dx * dx + dy * dy + dz * dz < cut * cut) out.push_back(scr_.cell_list[std::size_t(k)]);
      }
    }
}

void NeighborList::build_lists(const Particles& p, double extra, int threads) {
  const int n = int(p.size());
  bin(p.x, p, extra, threads);
  const Grid g{grid_.lo, grid_.inv_cell, grid_.nx, grid_.ny, grid_.nz};
  const std::vector<int>& cell_of = scr_.cell_of;
  const std::vector<int>& cell_start = scr_.cell_start;
  const std::vector<int>& cell_list = scr_.cell_list;
  const std::vector<Packed>& packed = scr_.packed;

  // One pass over the 3 x 3 rows of 3 consecutive cells around each
  // particle, keeping j > i. Fixed blocks of particles (boundaries set by n
  // alone) taken dynamically, so a slower core takes fewer; concatenating
  // the blocks in order is thread-count free.
  offset.assign(n + 1, 0);
  constexpr int kBlock = 1024;
  const int nblocks = (n + kBlock - 1) / kBlock;
  std::vector<std::vector<int>>& block = scr_.block;
  if (int(block.size()) < nblocks) block.resize(nblocks);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int b = 0; b < nblocks; ++b) {
    const int lo = b * kBlock, hi = std::min(n, lo + kBlock);
    std::vector<int> out;  // local while it grows (block's headers share cache lines)
    out.swap(block[b]);
    out.clear();
    // Locals: out's stores could alias the vectors' own data pointers for all
    // the compiler knows (it reloaded them at every candidate).
    const int* const CS = cell_start.data();
    const int* const CL = cell_list.data();
    const Packed* const PK = packed.data();
    const int* const Body = p.body.data();
    std::vector<int> row_buf;  // one particle's partners, sorted before they join out
    for (int i = lo; i < hi; ++i) {
      const std::size_t first = out.size();
      const int c = cell_of[i];
      const int ix = c % g.nx, iy = (c / g.nx) % g.ny, iz = c / (g.nx * g.ny);
      const int x0 = std::max(ix - 1, 0), x1 = std::min(ix + 1, g.nx - 1);
      const int z0 = std::max(iz - 1, 0), z1 = std::min(iz + 1, g.nz - 1);
      const int y0 = std::max(iy - 1, 0), y1 = std::min(iy + 1, g.ny - 1);
      int ncand = 0;
      for (int z = z0; z <= z1; ++z)
        for (int y = y0; y <= y1; ++y) {
          const int row = (z * g.ny + y) * g.nx;
          ncand += CS[row + x1 + 1] - CS[row + x0];
        }
      if (int(row_buf.size()) < ncand) row_buf.resize(std::size_t(ncand));
      int* const rb = row_buf.data();
      int m = 0;
      const Vec3 xi = p.x[i];
      const double ri = p.radius[i];
      const int bi = Body[i];
      for (int z = z0; z <= z1; ++z)
        for (int y = y0; y <= y1; ++y) {
          const int row = (z * g.ny + y) * g.nx;
          for (int k = CS[row + x0]; k < CS[row + x1 + 1]; ++k) {
            const int jj = CL[k];
            if (jj <= i) continue;
            if (bi >= 0 && Body[jj] == bi) continue;  // members of one rigid clump never touch
            const Packed& q = PK[k];
            const double dx = xi.x - q.x, dy = xi.y - q.y, dz = xi.z - q.z;
            const double cut = ri + q.r + extra;
            if (dx * dx + dy * dy + dz * dz < cut * cut) rb[m++] = jj;
          }
        }
      std::sort(rb, rb + m);
      out.insert(out.end(), rb, rb + m);
      offset[i + 1] = int(out.size() - first);
    }
    out.swap(block[b]);
  }
  for (int i = 0; i < n; ++i) offset[i + 1] += offset[i];
  j.resize(offset[n]);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int b = 0; b < nblocks; ++b)
    std::copy(block[b].begin(), block[b].end(), j.begin() + offset[b * kBlock]);
  built_ids_ = p.id;

  transpose(n, threads);
}

// For each particle the entries where it is the j partner, ascending. Each
// thread counts and then places the entries of a contiguous range of i;
// thread b's entries for a partner go after those of threads < b, which is
// the ascending order whatever the thread count.
void NeighborList::transpose(int n, int threads) {
  t_offset.assign(n + 1, 0);
  t_pos.resize(j.size());
  std::vector<std::vector<int>>& cnt = scr_.t_count;
  if (int(cnt.size()) < threads) cnt.resize(threads);
#pragma omp parallel num_threads(threads)
  {
    const int nb = omp_get_num_threads(), b = omp_get_thread_num();
    const int e0 = offset[int(std::int64_t(n) * b / nb)], e1 = offset[int(std::int64_t(n) * (b + 1) / nb)];
    std::vector<int>& c = cnt[b];
    c.assign(n, 0);
    for (int k = e0; k < e1; ++k) ++c[j[k]];
#pragma omp barrier
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {  // per partner: total, and each thread's start
      int s = 0;
      for (int t = 0; t < nb; ++t) {
        const int ct = cnt[t][i];
        cnt[t][i] = s;
        s += ct;
      }
      t_offset[i + 1] = s;
    }
#pragma omp single
    for (int i = 0; i < n; ++i) t_offset[i + 1] += t_offset[i];
    for (int k = e0; k < e1; ++k) t_pos[k] = t_offset[j[k]] + c[j[k]]++;
  }
}

void NeighborList::rebuild_keep_history(const Particles& p, double extra, int threads,
                                        const std::vector<int>* order,
                                        const std::vector<ExtraPair>* extra_pairs) {
  const bool have_extra = extra_pairs && !extra_pairs->empty();
  // The previous lists become the scratch copies (kept as members so that
  // their memory is reused by the next rebuild instead of re-faulted).
  std::vector<int>& old_off = old_offset_;
  std::vector<int>& old_j = old_j_;
  std::vector<ContactHistory>& old_hist = old_hist_;
  old_off.swap(offset);
  old_j.swap(j);
  old_hist.swap(hist);
  const int n = int(p.size());
  const int n_old = std::max(0, std::min(int(old_off.size()) - 1, int(built_ids_.size())));
  auto old_index = [&](int k) { return order ? (*order)[k] : k; };  // -1: no old particle
  bool same = !order || int(order->size()) == n;
  for (int k = 0; k < n && same; ++k) {
    const int o = old_index(k);
    if (o < n_old && built_ids_[o] != p.id[k]) same = false;
  }
  if (!same) {
    // Indices do not match the old list: fall back to matching by ids.
    offset.swap(old_off);
    j.swap(old_j);
    hist.swap(old_hist);
    const auto saved = save_history(built_ids_.data(), extra_pairs);
    build(p, extra, threads);
    restore_history(p, saved);
    return;
  }
  build_lists(p, extra, threads);
  hist.resize(j.size());  // (reused capacity) every entry is written below
  // Old history of the pair of old indices (a, b): stored in a's list when
  // a < b, else in b's list oriented for b (vectors negated for a).
  auto find = [&](int a, int b, ContactHistory& h) {
    const bool flip = a > b;
    if (flip) std::swap(a, b);
    if (b >= n_old) return false;
    const auto first = old_j.begin() + old_off[a], last = old_j.begin() + old_off[a + 1];
    const auto it = std::lower_bound(first, last, b);
    if (it != last && *it == b) {
      h = old_hist[it - old_j.begin()];
    } else {
      if (!have_extra) return false;
      const auto e = std::lower_bound(extra_pairs->begin(), extra_pairs->end(), std::make_pair(a, b),
                                      [](const ExtraPair& x, std::pair<int, int> key) {
                                        return std::make_pair(x.a, x.b) < key;
                                      });
      if (e == extra_pairs->end() || e->a != a || e->b != b) return false;
      h = e->h;
    }
    if (flip) {
      h.shear = -h.shear;
      h.roll = -h.roll;
    }
    return true;
  };
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int i = 0; i < n; ++i) {
    const int a = old_index(i);
    for (int k = offset[i]; k < offset[i + 1]; ++k) {
      ContactHistory h{};
      if (a < n_old) find(a, old_index(j[k]), h);
      hist[k] = h;
    }
  }
}

std::vector<NeighborList::Saved> NeighborList::save_history(const Particles& p) const {
  return save_history(p.id.data());
}

std::vector<NeighborList::Saved> NeighborList::save_history(const std::int64_t* id,
                                                            const std::vector<ExtraPair>* extra_pairs) const {
  std::vector<Saved> out;
  auto keep = [&](std::int64_t a, std::int64_t b, ContactHistory h) {
    if (!any_history(h)) return;
    if (a > b) {  // store oriented with the smaller id as i
      h.shear = -h.shear;
      h.roll = -h.roll;
    }
    out.push_back({make_key(a, b), h});
  };
  const int n = int(offset.size()) - 1;
  for (int i = 0; i < n; ++i)
    for (int k = offset[i]; k < offset[i + 1]; ++k) keep(id[i], id[j[k]], hist[k]);
  if (extra_pairs)  // pairs outside the list, indices as the list's
    for (const ExtraPair& e : *extra_pairs) keep(id[e.a], id[e.b], e.h);
  std::sort(out.begin(), out.end(), [](const Saved& x, const Saved& y) { return x.key < y.key; });
  return out;
}

void NeighborList::restore_history(const Particles& p, const std::vector<Saved>& saved) {
  if (saved.empty()) return;
  const int n = int(offset.size()) - 1;
  for (int i = 0; i < n; ++i) {
    for (int k = offset[i]; k < offset[i + 1]; ++k) {
      const std::int64_t a = p.id[i], b = p.id[j[k]];
      const std::uint64_t key = make_key(a, b);
      auto it = std::lower_bound(saved.begin(), saved.end(), key,
                                 [](const Saved& s, std::uint64_t kk) { return s.key < kk; });
      if (it == saved.end() || it->key != key) continue;
      ContactHistory h = it->h;
      if (a > b) {
        h.shear = -h.shear;
        h.roll = -h.roll;
      }
      hist[k] = h;
    }
  }
}

std::size_t NeighborList::bytes() const {
  return (offset.size() + j.size() + t_offset.size() + t_pos.size()) * sizeof(int) +
         hist.size() * sizeof(ContactHistory) + built_ids_.size() * sizeof(std::int64_t) +
         (old_offset_.capacity() + old_j_.capacity()) * sizeof(int) +
         old_hist_.capacity() * sizeof(ContactHistory) +
         (scr_.cell_of.capacity() + scr_.cell_start.capacity() + scr_.cell_list.capacity() +
          scr_.fill.capacity()) * sizeof(int) + scr_.packed.capacity() * sizeof(Packed) +
         [&] {
           std::size_t b = 0;
           for (const auto& v : scr_.block) b += v.capacity() * sizeof(int);
           for (const auto& v : scr_.t_count) b += v.capacity() * sizeof(int);
           return b;
         }();
}

}  // namespace biotill::dem
