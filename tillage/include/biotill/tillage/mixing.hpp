#pragma once
// Sub-domain and overall mixing index (docs/metrics.md §7; seed 003). The
// bed is built in horizontal particle zones; a particle's type k is the
// zone it started in. After tillage the bed is cut into M horizontal
// sub-domains (by final z); in sub-domain i with type fractions P_ki,
//   SMI_i = −Σ_k P_ki·ln P_ki / ln Q        (0·ln 0 = 0)
// (normalised Shannon entropy: 0 when one type fills it, 1 when all Q types
// are equally present), and OMI = Σ_i N_i·SMI_i / Σ_i N_i.
#include <cstddef>
#include <vector>

#include "biotill/dem/vec3.hpp"

namespace biotill::tillage {

struct SubdomainMixing {
  double z_lo_m = 0, z_hi_m = 0;
  std::size_t particles = 0;     ///< N_i
  std::vector<double> fraction;  ///< P_ki, k = 0..Q−1 (all 0 if N_i = 0)
  double smi = 0;                ///< 0 when N_i = 0 (it then has no weight in OMI)
};

struct MixingIndex {
  std::vector<SubdomainMixing> subdomains;
  double omi = 0;
  std::size_t types = 0;           ///< Q
  std::size_t particles_used = 0;  ///< Σ N_i (particles outside every sub-domain are left out)
};

/// `type` are the original zone labels, 0..Q−1 with Q = `types`; `z_edges_m`
/// are the M+1 ascending sub-domain boundaries (sub-domain i is
/// [z_i, z_{i+1}), the last one closed). Throws InputError on empty or
/// mismatched arrays, Q < 2, a label ≥ Q, fewer than 2 or non-ascending
/// edges, or no particle in any sub-domain.
MixingIndex mixing_index(const std::vector<dem::Vec3>& position_m, const std::vector<int>& type,
                         std::size_t types, const std::vector<double>& z_edges_m);

}  // namespace biotill::tillage
