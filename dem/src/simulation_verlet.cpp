// When the neighbour lists must be rebuilt (declared in simulation.hpp).
//
// Pair list: a pair left out at the last build was at least
// r_i + r_j + skin + gap apart, so it can be in contact reach (r_i + r_j +
// gap) only once d_i + d_j > skin (d: displacement since the build). The
// classic test 2 d_max > skin is the worst case; when it fires, only the
// particles with d_i > skin - d_max can form such a pair, and they are few
// (those the blade moves). pair_list_complete() looks at exactly those pairs:
// the list is kept until one of them is really in reach and not listed.
// Forces are unchanged by this (the pair pass sees every pair in reach
// either way); only the rebuild times, hence the Morton reorder times, differ.
//
// Wall candidates have their own reference (x_cref_, mesh and plane marks),
// so a moving mesh refreshes only them and not the pair list.
#include <algorithm>
#include <cmath>
#include <utility>

#include "biotill/dem/simulation.hpp"

namespace biotill::dem {

namespace {
double max_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b, int threads) {
  const int n = int(a.size());
  double m2 = 0;  // max is exact: thread-count independent
#pragma omp parallel for schedule(dynamic, 2048) num_threads(threads) reduction(max : m2)
  for (int i = 0; i < n; ++i) m2 = std::max(m2, norm2(a[i] - b[i]));
  return std::sqrt(m2);
}
}  // namespace

void Simulation::collect_moved(double t, std::vector<int>& out) {
  const int n = int(p_.size());
  out.clear();
  const double t2 = t * t;
  // Fixed blocks scanned in parallel, joined in block order (ascending i
  // whatever the thread count); this scan runs on most steps of a bed cut
  // by a fast blade and was the largest serial part of the step.
  constexpr int kBlock = 4096;
  const int nblocks = (n + kBlock - 1) / kBlock;
  std::vector<std::vector<int>>& runs = verlet_runs_;
  if (int(runs.size()) < nblocks) runs.resize(std::size_t(nblocks));
#pragma omp parallel for schedule(dynamic, 1) num_threads(cfg_.threads)
  for (int b = 0; b < nblocks; ++b) {
    std::vector<int> r;  // local while it grows (the headers in runs share cache lines)
    r.swap(runs[std::size_t(b)]);
    r.clear();
    const int i1 = std::min(n, (b + 1) * kBlock);
    for (int i = b * kBlock; i < i1; ++i)
      if (norm2(p_.x[i] - x_ref_[i]) > t2) r.push_back(i);
    r.swap(runs[std::size_t(b)]);
  }
  for (int b = 0; b < nblocks; ++b) out.insert(out.end(), runs[std::size_t(b)].begin(), runs[std::size_t(b)].end());
}

bool Simulation::pair_list_complete(double dmax) {
  const int n = int(p_.size());
  if (int(nl_.offset.size()) != n + 1) return false;
  // Margin: round-off in d_i must not hide a pair at exactly the skin.
  const double t = skin_ - dmax - 1e-9 * skin_;
  if (t <= 0) return false;
  std::vector<int>& fast = verlet_fast_;
  collect_moved(t, fast);
  // Beyond a few per cent of the bed the check would cost about a rebuild.
  if (fast.size() > std::size_t(n) / 16 + 64) return false;

  // The fast particles in a grid of cell 2 r_max + gap (the largest reach
  // of two fast particles, padded against round-off): sorted (cell key,
  // index), rows of 3 cells found by binary search.
  double rmax = 0;
  for (int i : fast) rmax = std::max(rmax, p_.radius[i]);
  const double h = (2 * rmax + gap_) * (1 + 1e-9);
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (int i : fast) {
    const Vec3 x = p_.x[i];
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  }
  const std::int64_t nx = std::int64_t((hi.x - lo.x) / h) + 3, ny = std::int64_t((hi.y - lo.y) / h) + 3;
  auto cell = [&](Vec3 x, int axis) {
    const double c = axis == 0 ? x.x - lo.x : axis == 1 ? x.y - lo.y : x.z - lo.z;
    return std::int64_t(c / h) + 1;  // >= 1: the row below stays non-negative
  };
  std::vector<std::pair<std::int64_t, int>>& keyed = verlet_keyed_;
  keyed.clear();
  for (int i : fast) keyed.push_back({(cell(p_.x[i], 2) * ny + cell(p_.x[i], 1)) * nx + cell(p_.x[i], 0), i});
  std::sort(keyed.begin(), keyed.end());

  auto listed = [&](int a, int b) {  // a < b
    const auto first = nl_.j.begin() + nl_.offset[a], last = nl_.j.begin() + nl_.offset[a + 1];
    const auto it = std::lower_bound(first, last, b);
    return it != last && *it == b;
  };
  // Each fast particle's check is independent: in parallel, the answer an
  // OR over them (thread-count free); a found pair stops the others early.
  const int nk = int(keyed.size());
  int missing = 0;
#pragma omp parallel for schedule(dynamic, 64) num_threads(cfg_.threads) reduction(|| : missing)
  for (int q = 0; q < nk; ++q) {
    bool found = false;
#pragma omp atomic read
    found = verlet_stop_;
    if (found) continue;
    const int i = keyed[std::size_t(q)].second;
    const Vec3 xi = p_.x[i];
    const std::int64_t ix = cell(xi, 0), iy = cell(xi, 1), iz = cell(xi, 2);
    for (std::int64_t z = iz - 1; z <= iz + 1 && !found; ++z)
      for (std::int64_t y = iy - 1; y <= iy + 1 && !found; ++y) {
        const std::int64_t row = (z * ny + y) * nx;
        auto it = std::lower_bound(keyed.begin(), keyed.end(), std::make_pair(row + ix - 1, -1));
        for (; it != keyed.end() && it->first <= row + ix + 1 && !found; ++it) {
          const int j = it->second;
          if (j <= i || (p_.body[i] >= 0 && p_.body[j] == p_.body[i])) continue;
          const double reach = p_.radius[i] + p_.radius[j] + gap_;
          found = norm2(xi - p_.x[j]) < reach * reach && !listed(i, j);
        }
      }
    if (found) {
      missing = 1;
#pragma omp atomic write
      verlet_stop_ = true;
    }
  }
  verlet_stop_ = false;
  return !missing;
}

bool Simulation::wall_candidates_stale(double dmax) {
  double dwall = 0;
  for (const auto& m : meshes_) dwall = std::max(dwall, m.max_displacement());
  for (std::size_t k = 0; k < planes_.size(); ++k) dwall = std::max(dwall, norm(planes_[k].point - plane_ref_[k]));
  // |x - x_cref| <= |x - x_ref| + |x_cref - x_ref|: the exact pass only
  // when this bound is not enough.
  cref_test_used_ = dmax + cand_excess_ + dwall > skin_;
  if (!cref_test_used_) return false;
  // The exact pass, done by this step's kick_drift when the last step needed it too.
  const double dc = drift_cref_ready_ ? drift_cref_max_ : max_distance(p_.x, x_cref_, cfg_.threads);
  return dc + dwall > skin_;
}

}  // namespace biotill::dem
