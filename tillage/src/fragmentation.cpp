#include "biotill/tillage/fragmentation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include <fmt/format.h>

#include "biotill/common/error.hpp"
#include "checks.hpp"

namespace biotill::tillage {
namespace {

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t{0}); }
  std::size_t find(std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];  // path halving
    return a;
  }
  // The smaller index becomes the root, so roots are deterministic.
  void join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// Above this many members the exact O(n²) extent is replaced by the bounding
// box bound when that bound already exceeds the threshold.
constexpr std::size_t kPairwiseLimit = 2000;

void measure_max_extent(const std::vector<std::size_t>& members, const std::vector<dem::Vec3>& x,
                        const std::vector<double>& r, double threshold, Aggregate& a) {
  dem::Vec3 lo = x[members[0]], hi = x[members[0]];
  for (auto i : members) {
    lo = {std::min(lo.x, x[i].x - r[i]), std::min(lo.y, x[i].y - r[i]), std::min(lo.z, x[i].z - r[i])};
    hi = {std::max(hi.x, x[i].x + r[i]), std::max(hi.y, x[i].y + r[i]), std::max(hi.z, x[i].z + r[i])};
  }
  const double box_side = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  if (members.size() > kPairwiseLimit && box_side > threshold) {
    a.size_m = box_side;
    a.size_is_lower_bound = true;
    return;
  }
  double best = 0;
  for (std::size_t p = 0; p < members.size(); ++p) {
    const auto i = members[p];
    best = std::max(best, 2 * r[i]);
    for (std::size_t q = p + 1; q < members.size(); ++q) {
      const auto j = members[q];
      best = std::max(best, dem::norm(x[i] - x[j]) + r[i] + r[j]);
    }
  }
  a.size_m = best;
}

}  // namespace

Fragmentation fragmentation(const std::vector<std::int64_t>& id, const std::vector<dem::Vec3>& position_m,
                            const std::vector<double>& radius_m, const std::vector<double>& mass_kg,
                            const std::vector<BondLink>& bonds, double threshold_m, AggregateSize size) {
  detail::require_nonempty(id.size(), "particle ids");
  detail::require_same_size(position_m.size(), "position_m", id.size(), "particle ids");
  detail::require_same_size(radius_m.size(), "radius_m", id.size(), "particle ids");
  detail::require_same_size(mass_kg.size(), "mass_kg", id.size(), "particle ids");
  detail::require_positive(threshold_m, "fragment size threshold_m");
  std::unordered_map<std::int64_t, std::size_t> index;
  index.reserve(id.size());
  for (std::size_t i = 0; i < id.size(); ++i) {
    if (!index.emplace(id[i], i).second) throw InputError(fmt::format("particle id {} appears twice", id[i]));
    detail::require_positive(radius_m[i], fmt::format("radius_m of particle id {}", id[i]));
    detail::require_positive(mass_kg[i], fmt::format("mass_kg of particle id {}", id[i]));
  }
  UnionFind uf(id.size());
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    auto lookup = [&](std::int64_t pid) {
      const auto it = index.find(pid);
      if (it == index.end()) throw InputError(fmt::format("bond {} names unknown particle id {}", b, pid));
      return it->second;
    };
    const auto ia = lookup(bonds[b].id_a);
    const auto ib = lookup(bonds[b].id_b);
    if (bonds[b].intact) uf.join(ia, ib);
  }
  // Members per root, in ascending particle index (roots are the lowest index).
  std::vector<std::size_t> slot(id.size(), SIZE_MAX);
  std::vector<std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < id.size(); ++i) {
    const auto root = uf.find(i);
    if (slot[root] == SIZE_MAX) {
      slot[root] = members.size();
      members.emplace_back();
    }
    members[slot[root]].push_back(i);
  }
  Fragmentation out;
  out.threshold_m = threshold_m;
  for (const auto& m : members) {
    Aggregate a;
    a.particles = m.size();
    double d3 = 0;
    for (auto i : m) {
      a.mass_kg += mass_kg[i];
      d3 += std::pow(2 * radius_m[i], 3);
    }
    if (size == AggregateSize::kEquivalentDiameter)
      a.size_m = std::cbrt(d3);
    else
      measure_max_extent(m, position_m, radius_m, threshold_m, a);
    out.total_mass_kg += a.mass_kg;
    if (a.size_m <= threshold_m) out.fine_mass_kg += a.mass_kg;
    out.aggregates.push_back(a);
  }
  out.fine_mass_fraction = out.fine_mass_kg / out.total_mass_kg;
  return out;
}

}  // namespace biotill::tillage
