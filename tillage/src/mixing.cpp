#include "biotill/tillage/mixing.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "biotill/common/error.hpp"
#include "checks.hpp"

namespace biotill::tillage {

MixingIndex mixing_index(const std::vector<dem::Vec3>& position_m, const std::vector<int>& type, std::size_t types,
                         const std::vector<double>& z_edges_m) {
  detail::require_nonempty(position_m.size(), "particle positions position_m");
  detail::require_same_size(position_m.size(), "position_m", type.size(), "zone labels type");
  if (types < 2) throw InputError(fmt::format("mixing index needs >= 2 particle types, got {}", types));
  if (z_edges_m.size() < 2)
    throw InputError(fmt::format("sub-domain z_edges_m needs >= 2 edges, got {}", z_edges_m.size()));
  for (std::size_t e = 0; e + 1 < z_edges_m.size(); ++e)
    if (!(z_edges_m[e + 1] > z_edges_m[e]))
      throw InputError(fmt::format("sub-domain z_edges_m must ascend: edge {} = {} m, edge {} = {} m", e,
                                   z_edges_m[e], e + 1, z_edges_m[e + 1]));
  const std::size_t M = z_edges_m.size() - 1;
  std::vector<std::vector<std::size_t>> count(M, std::vector<std::size_t>(types, 0));
  MixingIndex out;
  out.types = types;
  for (std::size_t p = 0; p < position_m.size(); ++p) {
    if (type[p] < 0 || static_cast<std::size_t>(type[p]) >= types)
      throw InputError(fmt::format("particle {} has zone label {}, outside 0..{}", p, type[p], types - 1));
    const double z = position_m[p].z;
    if (z < z_edges_m.front() || z > z_edges_m.back()) continue;
    const auto it = std::upper_bound(z_edges_m.begin(), z_edges_m.end(), z);
    const auto i = std::min(M - 1, static_cast<std::size_t>(it - z_edges_m.begin()) - 1);
    ++count[i][static_cast<std::size_t>(type[p])];
  }
  const double lnQ = std::log(static_cast<double>(types));
  double weighted = 0;
  for (std::size_t i = 0; i < M; ++i) {
    SubdomainMixing s;
    s.z_lo_m = z_edges_m[i];
    s.z_hi_m = z_edges_m[i + 1];
    s.fraction.assign(types, 0.0);
    for (std::size_t k = 0; k < types; ++k) s.particles += count[i][k];
    if (s.particles > 0) {
      double h = 0;
      for (std::size_t k = 0; k < types; ++k) {
        const double P = static_cast<double>(count[i][k]) / static_cast<double>(s.particles);
        s.fraction[k] = P;
        if (P > 0) h -= P * std::log(P);
      }
      s.smi = h / lnQ;
    }
    weighted += static_cast<double>(s.particles) * s.smi;
    out.particles_used += s.particles;
    out.subdomains.push_back(std::move(s));
  }
  if (out.particles_used == 0)
    throw InputError(fmt::format("no particle lies in the sub-domains [{}, {}] m", z_edges_m.front(),
                                 z_edges_m.back()));
  out.omi = weighted / static_cast<double>(out.particles_used);
  return out;
}

}  // namespace biotill::tillage
