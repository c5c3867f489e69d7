// Parallel bonds of the Simulation: formation, per-rebuild indexing and the
// per-step bond pass (fixed-order reduction as for contacts).
#include <algorithm>
#include <string>

#include "biotill/common/error.hpp"
#include "biotill/dem/simulation.hpp"

namespace biotill::dem {

int Simulation::add_bond_type(const BondParams& b) {
  auto pos = [](double v, const char* key, const char* unit) {
    if (!(v > 0)) throw InputError(std::string("bond ") + key + " = " + std::to_string(v) + " must be > 0 " + unit);
  };
  pos(b.normal_stiffness, "normal_stiffness", "N/m^3");
  pos(b.shear_stiffness, "shear_stiffness", "N/m^3");
  pos(b.critical_normal_stress, "critical_normal_stress", "Pa");
  pos(b.critical_shear_stress, "critical_shear_stress", "Pa");
  pos(b.radius_multiplier, "radius_multiplier", "");
  bond_types_.push_back(b);
  return int(bond_types_.size()) - 1;
}

void Simulation::add_bond(std::int64_t a, std::int64_t b, int type) {
  if (type < 0 || type >= int(bond_types_.size()))
    throw InputError("bond type " + std::to_string(type) + " out of range");
  if (a < 0 || b < 0 || a >= std::int64_t(index_of_id_.size()) || b >= std::int64_t(index_of_id_.size()) || a == b)
    throw InputError("bond between particle ids " + std::to_string(a) + " and " + std::to_string(b) +
                     ": no such pair");
  Bond bd;
  bd.a = std::min(a, b);
  bd.b = std::max(a, b);
  bd.type = type;
  bonds_.push_back(bd);
  forces_valid_ = false;  // the next force evaluation rebuilds and indexes the bonds
}

std::size_t Simulation::bond_touching(int type, double gap, int ma, int mb) {
  if (type < 0 || type >= int(bond_types_.size()))
    throw InputError("bond type " + std::to_string(type) + " out of range");
  if (!(gap >= 0)) throw InputError("bond formation gap " + std::to_string(gap) + " must be >= 0 m");
  rebuild();  // a fresh list with every pair within the skin
  std::vector<std::uint64_t> have;
  for (const Bond& b : bonds_) have.push_back((std::uint64_t(b.a) << 32) | std::uint64_t(b.b));
  std::sort(have.begin(), have.end());
  std::size_t made = 0;
  const int n = int(p_.size());
  for (int i = 0; i < n; ++i)
    for (int k = nl_.offset[i]; k < nl_.offset[i + 1]; ++k) {
      const int j = nl_.j[k];
      if (p_.body[i] >= 0 && p_.body[i] == p_.body[j]) continue;
      const int ti = p_.type[i], tj = p_.type[j];
      if (ma >= 0 && !((ti == ma && tj == mb) || (ti == mb && tj == ma))) continue;
      const double reach = p_.radius[i] + p_.radius[j] + gap;
      if (norm2(p_.x[i] - p_.x[j]) >= reach * reach) continue;
      const std::int64_t a = std::min(p_.id[i], p_.id[j]), b = std::max(p_.id[i], p_.id[j]);
      const std::uint64_t key = (std::uint64_t(a) << 32) | std::uint64_t(b);
      if (std::binary_search(have.begin(), have.end(), key)) continue;
      Bond bd;
      bd.a = a;
      bd.b = b;
      bd.type = type;
      bonds_.push_back(bd);
      ++made;
    }
  forces_valid_ = false;
  return made;
}

std::size_t Simulation::num_broken_bonds() const {
  return std::size_t(std::count_if(bonds_.begin(), bonds_.end(), [](const Bond& b) { return b.state.broken; }));
}

// After every rebuild: per-particle bond references and the list entries of
// intact bonded pairs (their Hertz-Mindlin contact is replaced by the bond).
void Simulation::index_bonds() {
  const int n = int(p_.size());
  bond_force_.resize(bonds_.size());
  bond_off_.assign(n + 1, 0);
  bonded_entry_.assign(bonds_.empty() ? 0 : nl_.num_pairs(), 0);
  if (bonds_.empty()) return;
  for (const Bond& b : bonds_) {
    ++bond_off_[index_of_id_[b.a] + 1];
    ++bond_off_[index_of_id_[b.b] + 1];
  }
  for (int i = 0; i < n; ++i) bond_off_[i + 1] += bond_off_[i];
  bond_ref_.resize(bond_off_[n]);
  std::vector<int> fill(bond_off_.begin(), bond_off_.end() - 1);
  for (int k = 0; k < int(bonds_.size()); ++k) {
    Bond& b = bonds_[k];
    const int ia = index_of_id_[b.a], ib = index_of_id_[b.b];
    bond_ref_[fill[ia]++] = 2 * k;
    bond_ref_[fill[ib]++] = 2 * k + 1;
    b.entry = -1;
    if (b.state.broken) continue;
    const int lo = std::min(ia, ib), hi = std::max(ia, ib);
    const auto first = nl_.j.begin() + nl_.offset[lo], last = nl_.j.begin() + nl_.offset[lo + 1];
    const auto it = std::lower_bound(first, last, hi);
    if (it != last && *it == hi) {
      b.entry = int(it - nl_.j.begin());
      bonded_entry_[b.entry] = 1;
    }
  }
}

void Simulation::bond_pass() {
  const int nb = int(bonds_.size());
  int newly_broken = 0;
  std::int64_t coincide = -1;
#pragma omp parallel for schedule(static) num_threads(cfg_.threads) reduction(+ : newly_broken) reduction(max : coincide)
  for (int k = 0; k < nb; ++k) {
    Bond& b = bonds_[k];
    if (b.state.broken) {
      bond_force_[k] = BondOutput{};
      continue;
    }
    const int i = index_of_id_[b.a], j = index_of_id_[b.b];
    const Vec3 d = p_.x[i] - p_.x[j];
    const double r = norm(d);
    if (r == 0) {  // no exceptions inside the parallel loop
      coincide = std::max(coincide, std::int64_t(k));
      bond_force_[k] = BondOutput{};
      continue;
    }
    const Vec3 n = (1.0 / r) * d;
    const double ri = p_.radius[i], rj = p_.radius[j], delta = ri + rj - r;
    BondInput in;
    in.n = n;
    in.ci = ri - 0.5 * delta;
    in.cj = rj - 0.5 * delta;
    in.rb = bond_types_[b.type].radius_multiplier * std::min(ri, rj);
    in.v_rel = p_.v[i] - p_.v[j] - cross(in.ci * p_.w[i] + in.cj * p_.w[j], n);
    in.w_rel = p_.w[i] - p_.w[j];
    bond_force_[k] = update_parallel_bond(bond_types_[b.type], in, cfg_.dt, b.state);
    if (b.state.broken) {
      bond_force_[k] = BondOutput{};
      ++newly_broken;
    }
  }
  if (coincide >= 0)
    throw NumericalError("bonded particles " + std::to_string(bonds_[coincide].a) + " and " +
                         std::to_string(bonds_[coincide].b) + " coincide");
  if (newly_broken > 0)  // the pair's ordinary contact takes over from this step
    for (Bond& b : bonds_)
      if (b.state.broken && b.entry >= 0) {
        bonded_entry_[b.entry] = 0;
        b.entry = -1;
      }
}

}  // namespace biotill::dem
