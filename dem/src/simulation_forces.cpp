// The force pass (declared in simulation.hpp): pair entries, wall slots
// and the per-particle reduction in one parallel region. Forces are computed
// per neighbour-list entry into a pair buffer and summed per particle in a
// fixed order, so results are bitwise identical for any thread count.
#include <algorithm>
#include <cmath>
#include <string>

#include "biotill/common/error.hpp"
#include "biotill/dem/simulation.hpp"

namespace biotill::dem {

// Worksharing loop (inside the force pass's parallel region, no barrier at
// the end): gravity and i's own entries per particle i, j-side results of
// each entry into the pair buffer.
template <int kN, int kT, int kC, int kR>
void Simulation::pair_rows() {
  const int n = int(p_.size());
  const double dt = cfg_.dt;
  const double gap = gap_;
  const Vec3* X = p_.x.data();
  const Vec3* Vv = p_.v.data();
  const Vec3* W = p_.w.data();
  const double* Rad = p_.radius.data();
  const double* Mass = p_.mass.data();
  const int* Type = p_.type.data();
  const int* off = nl_.offset.data();
  const int* J = nl_.j.data();
  const int* TP = nl_.t_pos.data();
  ContactHistory* H = nl_.hist.data();
  PairForce* PF = pair_force_.data();  // in transposed order: the reduction reads it contiguously
  const char* BE = bonded_entry_.empty() ? nullptr : bonded_entry_.data();
  const int* Body = p_.body.data();
  const Vec3 g = cfg_.gravity;
#pragma omp for schedule(dynamic, 256) nowait
  for (int i = 0; i < n; ++i) {
    const Vec3 xi = X[i], vi = Vv[i], wi = W[i];
    const double ri = Rad[i], mi = Mass[i];
    const int ti = Type[i];
    // Gravity plus i's own entries, summed here in entry order (the order
    // of the final reduction, which continues from p_.f / p_.t), so only
    // the j-side results go through the pair buffer.
    // Clump members: gravity acts on the body (at its centre of mass).
    Vec3 fi = Body[i] < 0 ? mi * g : Vec3{}, tqi{};
    for (int k = off[i]; k < off[i + 1]; ++k) {
      const int j = J[k];
      const Vec3 d = xi - X[j];
      const double rj = Rad[j];
      const double rsum = ri + rj;
      const double r2 = norm2(d);
      ContactHistory& h = H[k];
      PairForce& pf = PF[TP[k]];
      const double reach = rsum + gap;
      if (r2 >= reach * reach || r2 == 0.0 || (BE && BE[k])) {
        pf = PairForce{};
        if (any_history(h)) h = ContactHistory{};  // §1.5 item 7: reset on separation
        continue;
      }
      const double r = std::sqrt(r2);
      ContactInput in{(1.0 / r) * d, rsum - r, r, ri, rj, mi, Mass[j], vi - Vv[j], wi, W[j]};
      ContactOutput o;
      if (compute_contact_t<kN, kT, kC, kR>(table_.pair(ti, Type[j]), in, dt, h, o)) {
        pf = {o.f, o.tj};
        fi += o.f;
        tqi += o.ti;
      } else {
        pf = PairForce{};
        if (any_history(h)) h = ContactHistory{};
      }
    }
    p_.f[i] = fi;
    p_.t[i] = tqi;
  }
}

void Simulation::dispatch_pair_rows() {
  // One law for every type pair (the common case): use a compile-time
  // specialised loop; otherwise the run-time switch inside the kernel.
  const PairConst& c0 = table_.pair(0, 0);
  bool uniform = true;
  for (int a = 0; a < table_.num_types(); ++a)
    for (int b = 0; b < table_.num_types(); ++b) {
      const PairConst& c = table_.pair(a, b);
      uniform = uniform && c.normal == c0.normal && c.tangential == c0.tangential &&
                c.cohesion == c0.cohesion && c.rolling == c0.rolling;
    }
  constexpr int H = int(NormalModel::hertz), T = int(TangentialModel::history);
  if (uniform && c0.normal == NormalModel::hertz && c0.tangential == TangentialModel::history) {
#define BIOTILL_DEM_CASE(C, R)                                                  \
  if (c0.cohesion == CohesionModel::C && c0.rolling == RollingModel::R) {       \
    pair_rows<H, T, int(CohesionModel::C), int(RollingModel::R)>();             \
    return;                                                                     \
  }
    BIOTILL_DEM_CASE(none, none)
    BIOTILL_DEM_CASE(none, epsd2)
    BIOTILL_DEM_CASE(none, cdt)
    BIOTILL_DEM_CASE(sjkr, none)
    BIOTILL_DEM_CASE(sjkr, epsd2)
    BIOTILL_DEM_CASE(sjkr, cdt)
    BIOTILL_DEM_CASE(sjkr2, epsd2)
    BIOTILL_DEM_CASE(edem_linear_v2, epsd2)
    BIOTILL_DEM_CASE(edem_linear_v2, none)
#undef BIOTILL_DEM_CASE
  }
  pair_rows<-1, -1, -1, -1>();
}

// Worksharing loop after the pair and wall loops (barrier before it):
// fixed-order per-particle reduction: gravity and own entries (pair_rows),
// then transposed entries, then walls; optionally the closing half kick.
void Simulation::reduce_rows(bool final_kick) {
  const int n = int(p_.size());
  const double h = 0.5 * cfg_.dt;
#pragma omp for schedule(static)
  for (int i = 0; i < n; ++i) {
    Vec3 f = p_.f[i], t = p_.t[i];  // gravity + own entries, from pair_rows
    for (int q = nl_.t_offset[i]; q < nl_.t_offset[i + 1]; ++q) {
      const PairForce& pf = pair_force_[q];
      f -= pf.f;
      t += pf.tj;
    }
    if (!bonds_.empty())
      for (int q = bond_off_[i]; q < bond_off_[i + 1]; ++q) {
        const BondOutput& bo = bond_force_[bond_ref_[q] >> 1];
        if (bond_ref_[q] & 1) {
          f -= bo.f;
          t += bo.tj;
        } else {
          f += bo.f;
          t += bo.ti;
        }
      }
    const int ns = slot_count_[i];
    for (int q = 0; q < ns; ++q) {
      f += slot_force_[std::size_t(i) * cfg_.wall_slots + q].f;
      t += slot_force_[std::size_t(i) * cfg_.wall_slots + q].torque;
    }
    p_.f[i] = f;
    p_.t[i] = t;
    if (final_kick) {
      p_.v[i] += (h * p_.inv_mass[i]) * f;
      p_.w[i] += (h * p_.inv_inertia[i]) * t;
    }
  }
}

void Simulation::compute_forces(bool final_kick) {
  const int n = int(p_.size());
  if (wall_torque_.size() != slots_.size()) wall_torque_.resize(slots_.size());
  if (slot_wear_.size() != slots_.size()) slot_wear_.resize(slots_.size());
  if (!bonds_.empty()) bond_pass();
  const int np = int(planes_.size()), nm = int(meshes_.size());
  const int nw = np + 2 * nm;
  const int nb = (n + kWallBlock - 1) / kWallBlock;
  wall_part_.assign(std::size_t(nb) * nw, Vec3{});  // capacity kept: no allocation per step
  int failed = 0;
  std::string failure;
  // One parallel region per force pass (a barrier between the loops that
  // write the buffers and the reduction that reads them).
#pragma omp parallel num_threads(cfg_.threads)
  {
    dispatch_pair_rows();
    wall_rows(failed, failure);
#pragma omp barrier
    reduce_rows(final_kick);
  }
  if (failed) throw NumericalError(failure);

  if (bodies_.size() > 0) {
    bodies_.gather(p_, cfg_.gravity, cfg_.threads);
    if (final_kick) {
      bodies_.kick(cfg_.dt, cfg_.threads);
      bodies_.sync_members(p_, cfg_.threads);
    }
  }

  if (nw > 0) {  // wall resultants: the blocks of wall_rows in order
    Vec3 tot[64] = {};
    for (int b = 0; b < nb; ++b)
      for (int w = 0; w < nw; ++w) tot[w] += wall_part_[std::size_t(b) * nw + w];
    for (int k = 0; k < np; ++k) plane_force_[k] = tot[k];
    for (int m = 0; m < nm; ++m) meshes_[m].set_result(tot[np + 2 * m], tot[np + 2 * m + 1]);
  }
  if (nm > 0) mesh_loads_pass(final_kick);
}

}  // namespace biotill::dem
