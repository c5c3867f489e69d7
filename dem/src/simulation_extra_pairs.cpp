// Extra pairs (declared in simulation.hpp): the pairs in contact reach that
// the neighbour list does not hold, found on each step between rebuilds and
// computed apart, so that a few fast particles (those a blade throws) no
// longer force a rebuild of the whole list every few steps.
//
// A pair left out at the last build was at least r_i + r_j + gap + skin
// apart; it can be in reach (r_i + r_j + gap) only once d_i + d_j > skin
// (d: displacement since the build), so one of the two moved more than
// skin / 2. Those "fast" particles are few; each is checked against the
// other fast particles (binned at their current positions) and against the
// slow ones through the grid of the last build (a slow particle is within
// skin / 2 of its binned position). The list is rebuilt when the fast set
// exceeds n / 16, where the check would cost about a rebuild.
//
// Results are thread-count independent: the pairs are sorted, computed in
// that order by one thread, and summed per particle in that order; the
// reduction adds each particle's sum after its list entries.
#include <algorithm>
#include <cmath>
#include <utility>

#include "biotill/dem/simulation.hpp"

namespace biotill::dem {

bool Simulation::refresh_extra_pairs() {
  const int n = int(p_.size());
  if (int(nl_.offset.size()) != n + 1 || int(x_ref_.size()) != n) return false;
  // Margin: round-off in d_i must not hide a pair at exactly the skin.
  const double tau = 0.5 * skin_ * (1 - 1e-9);
  if (!(tau > 0)) return false;
  std::vector<int>& fast = verlet_fast_;
  collect_moved(tau, fast);
  if (fast.size() > std::size_t(n) / 16) return false;
  if (fast.empty()) {
    extra_.clear();
    return true;
  }
  // The grid of the last build, binned again from the reference positions
  // after a checkpoint was loaded (the same positions: the same grid).
  if (!nl_.binned()) nl_.bin(x_ref_, p_, skin_ + gap_, cfg_.threads);
  if (int(fast_flag_.size()) != n) fast_flag_.assign(std::size_t(n), 0);
  for (int i : fast) fast_flag_[std::size_t(i)] = 1;

  // The fast particles in a cell grid over their bounding box, cells of at
  // least 2 r_max + gap (padded against round-off; larger if the box would
  // need more than 8 cells per fast particle), counting-sorted in index order.
  const int nf = int(fast.size());
  double rmax = 0;
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (int i : fast) {
    const Vec3 x = p_.x[i];
    rmax = std::max(rmax, p_.radius[i]);
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  }
  double h = (2 * rmax + gap_) * (1 + 1e-9);
  int gx = 1, gy = 1, gz = 1;
  for (;;) {
    gx = int((hi.x - lo.x) / h) + 1, gy = int((hi.y - lo.y) / h) + 1, gz = int((hi.z - lo.z) / h) + 1;
    if (double(gx) * gy * gz <= 8.0 * nf + 64) break;
    h *= 1.26;
  }
  auto cell_of = [&](Vec3 x, int& ix, int& iy, int& iz) {
    ix = std::min(int((x.x - lo.x) / h), gx - 1);
    iy = std::min(int((x.y - lo.y) / h), gy - 1);
    iz = std::min(int((x.z - lo.z) / h), gz - 1);
    return (iz * gy + iy) * gx + ix;
  };
  std::vector<int>& fcs = fast_cell_start_;
  std::vector<int>& fcl = fast_cell_list_;
  std::vector<int>& fco = fast_cell_of_;
  fcs.assign(std::size_t(gx) * gy * gz + 1, 0);
  fco.resize(std::size_t(nf));
  fcl.resize(std::size_t(nf));
  for (int q = 0; q < nf; ++q) {
    int ix, iy, iz;
    fco[std::size_t(q)] = cell_of(p_.x[fast[std::size_t(q)]], ix, iy, iz);
    ++fcs[std::size_t(fco[std::size_t(q)])];
  }
  for (std::size_t c = 1; c < fcs.size(); ++c) fcs[c] += fcs[c - 1];
  // fcs[c] now ends cell c; placing from the back moves it down to the
  // cell's start (ascending index within a cell), no fill copy needed.
  for (int q = nf - 1; q >= 0; --q) fcl[std::size_t(--fcs[std::size_t(fco[std::size_t(q)])])] = fast[std::size_t(q)];

  auto listed = [&](int a, int b) {  // a < b
    const auto first = nl_.j.begin() + nl_.offset[a], last = nl_.j.begin() + nl_.offset[a + 1];
    const auto it = std::lower_bound(first, last, b);
    return it != last && *it == b;
  };
  auto in_reach = [&](int a, int b) {
    if (p_.body[a] >= 0 && p_.body[a] == p_.body[b]) return false;  // one rigid clump
    const double reach = p_.radius[a] + p_.radius[b] + gap_;
    const double r2 = norm2(p_.x[a] - p_.x[b]);
    return r2 < reach * reach && r2 != 0.0;
  };
  // Fixed chunks of the fast list, joined in order; sorted afterwards.
  constexpr int kChunk = 64;
  const int nchunks = (nf + kChunk - 1) / kChunk;
  if (int(extra_runs_.size()) < nchunks) extra_runs_.resize(std::size_t(nchunks));
  const double slow_reach = gap_ + tau * (1 + 1e-9) + 1e-12 * skin_;
#pragma omp parallel for schedule(dynamic, 1) num_threads(cfg_.threads)
  for (int c = 0; c < nchunks; ++c) {
    std::vector<std::pair<int, int>> out;
    out.swap(extra_runs_[std::size_t(c)]);
    out.clear();
    std::vector<int> near;
    for (int q = c * kChunk; q < std::min(nf, (c + 1) * kChunk); ++q) {
      const int i = fast[std::size_t(q)];
      const Vec3 xi = p_.x[i];
      // Fast-slow: slow partners near their binned positions.
      near.clear();
      nl_.near_reference(xi, p_.radius[i], slow_reach, near);
      for (int j : near) {
        if (fast_flag_[std::size_t(j)] || !in_reach(i, j)) continue;
        const int a = std::min(i, j), b = std::max(i, j);
        if (!listed(a, b)) out.push_back({a, b});
      }
      // Fast-fast: each pair once, from its smaller index.
      int ix, iy, iz;
      cell_of(xi, ix, iy, iz);
      const int x0 = std::max(ix - 1, 0), x1 = std::min(ix + 1, gx - 1);
      for (int z = std::max(iz - 1, 0); z <= std::min(iz + 1, gz - 1); ++z)
        for (int y = std::max(iy - 1, 0); y <= std::min(iy + 1, gy - 1); ++y) {
          const int row = (z * gy + y) * gx;
          for (int k = fcs[std::size_t(row + x0)]; k < fcs[std::size_t(row + x1 + 1)]; ++k) {
            const int j = fcl[std::size_t(k)];
            if (j > i && in_reach(i, j) && !listed(i, j)) out.push_back({i, j});
          }
        }
    }
    out.swap(extra_runs_[std::size_t(c)]);
  }
  for (int i : fast) fast_flag_[std::size_t(i)] = 0;
  std::vector<std::pair<int, int>>& pairs = extra_found_;
  pairs.clear();
  for (int c = 0; c < nchunks; ++c)
    pairs.insert(pairs.end(), extra_runs_[std::size_t(c)].begin(), extra_runs_[std::size_t(c)].end());
  std::sort(pairs.begin(), pairs.end());
  // A bond is indexed by its list entry: with bonds, a missing pair rebuilds.
  if (!bonds_.empty() && !pairs.empty()) return false;
  // Histories carried from the last step's extra pairs (both sorted).
  extra_next_.clear();
  std::size_t e = 0;
  for (const auto& [a, b] : pairs) {
    while (e < extra_.size() && std::make_pair(extra_[e].a, extra_[e].b) < std::make_pair(a, b)) ++e;
    NeighborList::ExtraPair x{a, b, {}};
    if (e < extra_.size() && extra_[e].a == a && extra_[e].b == b) x.h = extra_[e].h;
    extra_next_.push_back(x);
  }
  extra_.swap(extra_next_);
  return true;
}

void Simulation::extra_pair_forces() {
  for (int i : extra_touched_) {
    extra_f_[std::size_t(i)] = Vec3{};
    extra_t_[std::size_t(i)] = Vec3{};
    extra_flag_[std::size_t(i)] = 0;
  }
  extra_touched_.clear();
  long touching = 0;
  auto add = [&](int i, Vec3 f, Vec3 t) {
    if (!extra_flag_[std::size_t(i)]) {
      extra_flag_[std::size_t(i)] = 1;
      extra_touched_.push_back(i);
    }
    extra_f_[std::size_t(i)] += f;
    extra_t_[std::size_t(i)] += t;
  };
  for (NeighborList::ExtraPair& e : extra_) {
    const int i = e.a, j = e.b;
    const Vec3 d = p_.x[i] - p_.x[j];
    const double ri = p_.radius[i], rj = p_.radius[j];
    const double rsum = ri + rj, reach = rsum + gap_;
    const double r2 = norm2(d);
    ContactOutput o;
    bool touch = false;
    if (r2 < reach * reach && r2 != 0.0) {
      const double r = std::sqrt(r2);
      const ContactInput in{(1.0 / r) * d, rsum - r, r, ri, rj, p_.mass[i], p_.mass[j], p_.v[i] - p_.v[j],
                            p_.w[i], p_.w[j]};
      touch = compute_contact(table_.pair(p_.type[i], p_.type[j]), in, cfg_.dt, e.h, o);
    }
    if (!touch) {
      if (any_history(e.h)) e.h = ContactHistory{};  // §1.5 item 7: reset on separation
      continue;
    }
    ++touching;
    add(i, o.f, o.ti);
    add(j, -o.f, o.tj);
  }
#pragma omp atomic
  pair_contacts_ += touching;
}

}  // namespace biotill::dem
