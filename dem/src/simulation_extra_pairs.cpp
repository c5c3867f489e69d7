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
// Candidates with a margin m (SimulationConfig::extra_pair_margin, default
// one skin): the search keeps every unlisted pair within reach + m (slow
// partners: within reach + skin / 2 + m / 4 of their binned positions), and
// a fast particle ("tracked" from its first search until the next build) is
// searched again only once it moved m / 4 since its last search. A pair
// missing from the candidates cannot come into reach: if both are tracked,
// the later search saw them more than reach + m apart and since then they
// closed by at most m / 4 + m / 2; if one is slow, the other closed by at most
// m / 4 on a partner still within skin / 2 of its binned position; two slow
// particles never make an unlisted pair in reach. Candidates out of reach
// give no force, so the forces are bitwise those of searching every step.
//
// Results are thread-count independent: the pairs are sorted, computed in
// that order by one thread, and summed per particle in that order; the
// reduction adds each particle's sum after its list entries.
#include <algorithm>
#include <cmath>
#include <utility>

#include "biotill/dem/simulation.hpp"

namespace biotill::dem {

// A set of fast particles in a cell grid over their bounding box (cells of
// at least the given reach, padded against round-off; larger if the box
// would need more than 8 cells per particle), counting-sorted in index order.
struct Simulation::FastGrid {
  Vec3 lo;
  double h = 0;
  int gx = 1, gy = 1, gz = 1;
  const std::vector<int>* start = nullptr;  // per cell: first entry of list (+ one end)
  const std::vector<int>* list = nullptr;   // particle indices, by cell
  int cell_of(Vec3 x, int& ix, int& iy, int& iz) const {
    ix = std::min(int((x.x - lo.x) / h), gx - 1);
    iy = std::min(int((x.y - lo.y) / h), gy - 1);
    iz = std::min(int((x.z - lo.z) / h), gz - 1);
    return (iz * gy + iy) * gx + ix;
  }
  /// f(j) for every binned particle j in the 27 cells around x.
  template <class F>
  void for_near(Vec3 x, F&& f) const {
    int ix, iy, iz;
    cell_of(x, ix, iy, iz);
    const int x0 = std::max(ix - 1, 0), x1 = std::min(ix + 1, gx - 1);
    for (int z = std::max(iz - 1, 0); z <= std::min(iz + 1, gz - 1); ++z)
      for (int y = std::max(iy - 1, 0); y <= std::min(iy + 1, gy - 1); ++y) {
        const int row = (z * gy + y) * gx;
        for (int k = (*start)[std::size_t(row + x0)]; k < (*start)[std::size_t(row + x1 + 1)]; ++k)
          f((*list)[std::size_t(k)]);
      }
  }
};

namespace {
// Whether the pair (a, b), a < b, is in the neighbour list (rows sorted).
bool listed(const NeighborList& nl, int a, int b) {
  const auto first = nl.j.begin() + nl.offset[a], last = nl.j.begin() + nl.offset[a + 1];
  const auto it = std::lower_bound(first, last, b);
  return it != last && *it == b;
}
}  // namespace

// Pairs found by fn(q, out) for each q < count, in fixed chunks of 64 in
// parallel; joined in chunk order into extra_found_, sorted, without repeats.
template <class F>
void Simulation::find_in_chunks(int count, F&& fn) {
  constexpr int kChunk = 64;
  const int nchunks = (count + kChunk - 1) / kChunk;
  if (int(extra_runs_.size()) < nchunks) extra_runs_.resize(std::size_t(nchunks));
#pragma omp parallel for schedule(dynamic, 1) num_threads(cfg_.threads)
  for (int c = 0; c < nchunks; ++c) {
    std::vector<std::pair<int, int>> out;  // local while it grows (headers share cache lines)
    out.swap(extra_runs_[std::size_t(c)]);
    out.clear();
    for (int q = c * kChunk; q < std::min(count, (c + 1) * kChunk); ++q) fn(q, out);
    out.swap(extra_runs_[std::size_t(c)]);
  }
  std::vector<std::pair<int, int>>& pairs = extra_found_;
  pairs.clear();
  for (int c = 0; c < nchunks; ++c)
    pairs.insert(pairs.end(), extra_runs_[std::size_t(c)].begin(), extra_runs_[std::size_t(c)].end());
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
}

Simulation::FastGrid Simulation::bin_fast(const std::vector<int>& set, double reach) {
  FastGrid g;
  const int nf = int(set.size());
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (int i : set) {
    const Vec3 x = p_.x[i];
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  }
  g.lo = lo;
  g.h = reach * (1 + 1e-9);
  for (;;) {
    g.gx = int((hi.x - lo.x) / g.h) + 1, g.gy = int((hi.y - lo.y) / g.h) + 1, g.gz = int((hi.z - lo.z) / g.h) + 1;
    if (double(g.gx) * g.gy * g.gz <= 8.0 * nf + 64) break;
    g.h *= 1.26;
  }
  std::vector<int>& fcs = fast_cell_start_;
  std::vector<int>& fcl = fast_cell_list_;
  std::vector<int>& fco = fast_cell_of_;
  fcs.assign(std::size_t(g.gx) * g.gy * g.gz + 1, 0);
  fco.resize(std::size_t(nf));
  fcl.resize(std::size_t(nf));
  for (int q = 0; q < nf; ++q) {
    int ix, iy, iz;
    fco[std::size_t(q)] = g.cell_of(p_.x[set[std::size_t(q)]], ix, iy, iz);
    ++fcs[std::size_t(fco[std::size_t(q)])];
  }
  for (std::size_t c = 1; c < fcs.size(); ++c) fcs[c] += fcs[c - 1];
  // fcs[c] now ends cell c; placing from the back moves it down to the
  // cell's start (ascending index within a cell), no fill copy needed.
  for (int q = nf - 1; q >= 0; --q) fcl[std::size_t(--fcs[std::size_t(fco[std::size_t(q)])])] = set[std::size_t(q)];
  g.start = &fcs;
  g.list = &fcl;
  return g;
}

void Simulation::forget_tracking() {
  for (int i : tracked_) track_flag_[std::size_t(i)] = 0;
  tracked_.clear();
}

double Simulation::extra_fast_threshold() const {
  return 0.5 * skin_ * (1 - 1e-9);  // round-off in d_i must not hide a pair at exactly the skin
}

bool Simulation::refresh_extra_pairs() {
  const int n = int(p_.size());
  if (int(nl_.offset.size()) != n + 1 || int(x_ref_.size()) != n) return false;
  const double tau = extra_fast_threshold();
  if (!(tau > 0)) return false;
  std::vector<int>& fast = verlet_fast_;
  if (drift_moved_ready_) {  // collected by this step's kick_drift, blocks in order
    fast.clear();
    for (const auto& run : drift_moved_) fast.insert(fast.end(), run.begin(), run.end());
  } else {
    collect_moved(tau, fast);
  }
  if (fast.size() > std::size_t(n) / 16) return false;
  if (fast.empty()) {
    extra_.clear();
    forget_tracking();
    return true;
  }
  // The grid of the last build, binned again from the reference positions
  // after a checkpoint was loaded (the same positions: the same grid).
  if (!nl_.binned()) nl_.bin(x_ref_, p_, skin_ + gap_, cfg_.threads);
  // A bond is indexed by its list entry: with bonds, a missing pair rebuilds
  // (search_extra_pairs), so candidates out of reach must not count as one.
  if (cfg_.extra_pair_margin > 0 && bonds_.empty()) return track_extra_pairs(fast);
  return search_extra_pairs(fast);
}

bool Simulation::search_extra_pairs(const std::vector<int>& fast) {
  const int n = int(p_.size());
  const double tau = extra_fast_threshold();
  if (int(fast_flag_.size()) != n) fast_flag_.assign(std::size_t(n), 0);
  for (int i : fast) fast_flag_[std::size_t(i)] = 1;
  const int nf = int(fast.size());
  extra_searches_ += nf;
  double rmax = 0;
  for (int i : fast) rmax = std::max(rmax, p_.radius[i]);
  const FastGrid g = bin_fast(fast, 2 * rmax + gap_);
  auto in_reach = [&](int a, int b) {
    if (p_.body[a] >= 0 && p_.body[a] == p_.body[b]) return false;  // one rigid clump
    const double reach = p_.radius[a] + p_.radius[b] + gap_;
    const double r2 = norm2(p_.x[a] - p_.x[b]);
    return r2 < reach * reach && r2 != 0.0;
  };
  const double slow_reach = gap_ + tau * (1 + 1e-9) + 1e-12 * skin_;
  find_in_chunks(nf, [&](int q, std::vector<std::pair<int, int>>& out) {
    const int i = fast[std::size_t(q)];
    const Vec3 xi = p_.x[i];
    // Fast-slow: slow partners near their binned positions.
    thread_local std::vector<int> near;  // reused: searched for hundreds of particles a step
    near.clear();
    nl_.near_reference(xi, p_.radius[i], slow_reach, near);
    for (int j : near) {
      if (fast_flag_[std::size_t(j)] || !in_reach(i, j)) continue;
      const int a = std::min(i, j), b = std::max(i, j);
      if (!listed(nl_, a, b)) out.push_back({a, b});
    }
    // Fast-fast: each pair once, from its smaller index.
    g.for_near(xi, [&](int j) {
      if (j > i && in_reach(i, j) && !listed(nl_, i, j)) out.push_back({i, j});
    });
  });
  for (int i : fast) fast_flag_[std::size_t(i)] = 0;
  const std::vector<std::pair<int, int>>& pairs = extra_found_;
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

bool Simulation::track_extra_pairs(const std::vector<int>& fast) {
  const int n = int(p_.size());
  const double tau = extra_fast_threshold();
  const double m = cfg_.extra_pair_margin * skin_;
  if (int(track_flag_.size()) != n) {
    track_flag_.assign(std::size_t(n), 0);
    track_ref_.resize(std::size_t(n));
    tracked_.clear();
  }
  // Searched this step: tracked particles that moved m / 4 since their last
  // search, then the newly fast ones.
  std::vector<int>& chk = track_check_;
  chk.clear();
  const double again2 = 0.0625 * m * m * (1 - 1e-9);
  for (int i : tracked_)
    if (norm2(p_.x[i] - track_ref_[std::size_t(i)]) > again2) chk.push_back(i);
  for (int i : fast)
    if (!track_flag_[std::size_t(i)]) {
      track_flag_[std::size_t(i)] = 1;
      tracked_.push_back(i);
      chk.push_back(i);
    }
  // Tracked particles only grow until the next build; past n / 8 the
  // searches cost about a rebuild.
  if (tracked_.size() > std::size_t(n) / 8 + 64) return false;
  if (chk.empty()) return true;
  for (int i : chk) track_ref_[std::size_t(i)] = p_.x[i];
  extra_searches_ += long(chk.size());

  double rmax = 0;
  for (int i : tracked_) rmax = std::max(rmax, p_.radius[i]);
  const FastGrid g = bin_fast(tracked_, 2 * rmax + gap_ + m);
  auto one_body = [&](int a, int b) { return p_.body[a] >= 0 && p_.body[a] == p_.body[b]; };
  // Padded against round-off like the reach tests of the exact search.
  const double pad = 1 + 1e-9, abs_pad = 1e-12 * skin_;
  const double slow_reach = (gap_ + tau + 0.25 * m) * pad + abs_pad;
  find_in_chunks(int(chk.size()), [&](int q, std::vector<std::pair<int, int>>& out) {
    const int i = chk[std::size_t(q)];
    const Vec3 xi = p_.x[i];
    const double ri = p_.radius[i];
    auto keep = [&](int j) {
      const int a = std::min(i, j), b = std::max(i, j);
      if (!listed(nl_, a, b)) out.push_back({a, b});
    };
    // Slow partners by their binned positions (near_reference's test).
    thread_local std::vector<int> near;  // reused: searched for hundreds of particles a step
    near.clear();
    nl_.near_reference(xi, ri, slow_reach, near);
    for (int j : near)
      if (!track_flag_[std::size_t(j)] && !one_body(i, j)) keep(j);
    // Tracked partners at their current positions.
    g.for_near(xi, [&](int j) {
      if (j == i || one_body(i, j)) return;
      const double cut = (ri + p_.radius[j] + gap_ + m) * pad + abs_pad;
      if (norm2(xi - p_.x[j]) < cut * cut) keep(j);
    });
  });
  const std::vector<std::pair<int, int>>& pairs = extra_found_;
  // Joined with the candidates kept so far (both sorted), histories kept.
  extra_next_.clear();
  std::size_t e = 0;
  for (const auto& [a, b] : pairs) {
    for (; e < extra_.size() && std::make_pair(extra_[e].a, extra_[e].b) < std::make_pair(a, b); ++e)
      extra_next_.push_back(extra_[e]);
    if (e < extra_.size() && extra_[e].a == a && extra_[e].b == b)
      extra_next_.push_back(extra_[e++]);
    else
      extra_next_.push_back({a, b, {}});
  }
  for (; e < extra_.size(); ++e) extra_next_.push_back(extra_[e]);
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
