// The force pass (declared in simulation.hpp): pair entries, wall slots
// and the per-particle reduction in one parallel region. Forces are computed
// per neighbour-list entry into a pair buffer and summed per particle in a
// fixed order, so results are bitwise identical for any thread count.
#include <algorithm>
#include <cmath>
#include <string>

#include <omp.h>

#include "biotill/common/error.hpp"
#include "biotill/dem/detail/pair_batch.hpp"
#include "biotill/dem/simulation.hpp"

namespace biotill::dem {

namespace {
// Entries looked ahead by the pair loops' prefetch: far enough to cover a
// load from L3, near enough to stay within the row block.
constexpr int kPairPrefetch = 8;
// The reach test reads only J (a stream) and X, Rad of j: it can look further.
constexpr int kReachPrefetch = 16;

// The j-side data of entry k and its pair-buffer slot (XS[k], if a cross entry), prefetched: j is
// scattered over the Morton order and its lines are mostly outside L2 (the
// stalls perf annotate showed in the reach test; 12 % of a blade step).
template <class PF>
inline void prefetch_entry(int k, const int* J, const int* XS, const Vec3* X, const Vec3* V, const Vec3* W,
                           const double* Rad, const double* Mass, PF* P, bool slot = true) {
  const int j = J[k];
  __builtin_prefetch(&X[j]);
  __builtin_prefetch(&V[j]);
  __builtin_prefetch(&W[j]);
  __builtin_prefetch(&Rad[j]);
  __builtin_prefetch(&Mass[j]);
  if (slot && XS[k] >= 0) __builtin_prefetch(&P[XS[k]], 1);  // written in the flush
}

// The reach test of row block [i0, i1) of pair_rows_batched without a
// branch: about half the entries of a poured bed touch, in no order a
// predictor learns. Entries within reach go to ck (entry) / cr (row - i0)
// / cx, cy, cz (x_i - x_j) in entry order; those apart whose slot or history may be non-zero (Live)
// to ak, to be cleared. The rest were apart at the last pass already: their
// scattered slots and histories (a cache miss each) stay untouched.
inline void compact_reach(int i0, int i1, const int* off, const int* J, const Vec3* X, const double* Rad, double gap,
                          const char* BE, const char* Live, int* ck, int* cr, int* ak, double* cx, double* cy,
                          double* cz, int& nc, int& na) {
  const int kend = off[i1];
  for (int i = i0; i < i1; ++i) {
    const Vec3 xi = X[i];
    const double ri = Rad[i];
    for (int k = off[i]; k < off[i + 1]; ++k) {
      if (k + kReachPrefetch < kend) {
        const int jp = J[k + kReachPrefetch];
        __builtin_prefetch(&X[jp]);
        __builtin_prefetch(&Rad[jp]);
      }
      const int j = J[k];
      const double reach = ri + Rad[j] + gap;
      const Vec3 d = xi - X[j];
      const double r2 = norm2(d);
      // The scalar test's verdict (r2 >= reach^2, r2 == 0 or bonded: apart),
      // so NaN distances count as within reach (the health check reports them).
      const int within = int(!(r2 >= reach * reach)) & int(r2 != 0.0) & int(!(BE && BE[k]));
      ck[nc] = k;
      cr[nc] = i - i0;
      cx[nc] = d.x, cy[nc] = d.y, cz[nc] = d.z;  // d = x_i - x_j, for the lanes
      ak[na] = k;
      nc += within;
      na += (1 - within) & int(Live[k]);
    }
  }
}
}  // namespace

// Worksharing loop (inside the force pass's parallel region, no barrier at
// the end) over blocks of kPairRows rows: per block, gravity, then each
// entry in order, its i side and (j in the block) its j side added to the
// block's row sums; a cross entry's j side goes to its pair-buffer slot.
template <int kN, int kT, int kC, int kR>
void Simulation::pair_rows() {
  constexpr int kRows = kPairRows;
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
  const int* XS = cross_slot_.data();
  ContactHistory* H = nl_.hist.data();
  PairForce* PF = pair_force_.data();  // cross entries, transposed order: the reduction reads it contiguously
  char* Live = pair_live_.data();      // kept for the batched loop (pair_live_)
  const char* BE = bonded_entry_.empty() ? nullptr : bonded_entry_.data();
  const int* Body = p_.body.data();
  const Vec3 g = cfg_.gravity;
  Vec3 acc_f[kRows], acc_t[kRows];
  long touching = 0;
  // Blocks of rows claimed as in pair_rows_batched (no barrier at the end).
  const int tid = omp_get_thread_num();
  for (int b; (b = pair_claims_.next(tid)) >= 0;) {
    const int i0 = b * kRows, i1 = std::min(n, i0 + kRows), kend = off[i1];
    // Clump members: gravity acts on the body (at its centre of mass).
    for (int i = i0; i < i1; ++i) {
      acc_f[i - i0] = Body[i] < 0 ? Mass[i] * g : Vec3{};
      acc_t[i - i0] = Vec3{};
    }
    for (int i = i0; i < i1; ++i) {
      const Vec3 xi = X[i], vi = Vv[i], wi = W[i];
      const double ri = Rad[i], mi = Mass[i];
      const int ti = Type[i];
      for (int k = off[i]; k < off[i + 1]; ++k) {
        if (k + kPairPrefetch < kend) prefetch_entry(k + kPairPrefetch, J, XS, X, Vv, W, Rad, Mass, PF);
        const int j = J[k];
        const Vec3 d = xi - X[j];
        const double rj = Rad[j];
        const double rsum = ri + rj;
        const double r2 = norm2(d);
        ContactHistory& h = H[k];
        const double reach = rsum + gap;
        if (r2 >= reach * reach || r2 == 0.0 || (BE && BE[k])) {
          if (XS[k] >= 0) PF[XS[k]] = PairForce{};
          if (any_history(h)) h = ContactHistory{};  // §1.5 item 7: reset on separation
          continue;
        }
        const double r = std::sqrt(r2);
        ContactInput in{(1.0 / r) * d, rsum - r, r, ri, rj, mi, Mass[j], vi - Vv[j], wi, W[j]};
        ContactOutput o;
        if (compute_contact_t<kN, kT, kC, kR>(table_.pair(ti, Type[j]), in, dt, h, o)) {
          ++touching;
          Live[k] = 1;
          acc_f[i - i0] += o.f;
          acc_t[i - i0] += o.ti;
          if (XS[k] >= 0) {
            PF[XS[k]] = {o.f, o.tj};
          } else {
            acc_f[j - i0] -= o.f;
            acc_t[j - i0] += o.tj;
          }
        } else {
          if (XS[k] >= 0) PF[XS[k]] = PairForce{};
          if (any_history(h)) h = ContactHistory{};
        }
      }
    }
    for (int i = i0; i < i1; ++i) {
      p_.f[i] = acc_f[i - i0];
      p_.t[i] = acc_t[i - i0];
    }
  }
#pragma omp atomic
  pair_contacts_ += touching;
}

// The same worksharing loop for Hertz + history laws, in SIMD batches
// (detail/pair_batch.hpp, bitwise the scalar kernel): per block of rows, the
// entries within reach fill kPairLanes lanes at a time, and i's side is
// summed per row in entry order as above.
template <int kC, int kR>
void Simulation::pair_rows_batched() {
  constexpr int L = detail::kPairLanes;
  constexpr int kRows = kPairRows;  // rows per block
  const int n = int(p_.size());
  const double dt = cfg_.dt;
  const double gap = gap_;
  const Vec3* X = p_.x.data();
  const Vec3* V = p_.v.data();
  const Vec3* W = p_.w.data();
  const double* Rad = p_.radius.data();
  const double* Mass = p_.mass.data();
  const int* Type = p_.type.data();
  const int* off = nl_.offset.data();
  const int* J = nl_.j.data();
  const int* XS = cross_slot_.data();
  ContactHistory* H = nl_.hist.data();
  PairForce* PF = pair_force_.data();
  char* Live = pair_live_.data();
  const char* BE = bonded_entry_.empty() ? nullptr : bonded_entry_.data();
  const int* Body = p_.body.data();
  const Vec3 g = cfg_.gravity;
  // One particle material: its constants in every lane, set once.
  int single = -1, nused = 0;
  for (int t = 0; t < table_.num_types(); ++t)
    if (type_used_.empty() || type_used_[std::size_t(t)]) single = t, ++nused;
  const bool per_lane = nused != 1;
  PairScratch& s = pair_scratch_[omp_get_thread_num()];
  detail::PairLanes& in = s.in;
  detail::PairLanesOut& out = s.out;
  if (!per_lane)
    for (int l = 0; l < L; ++l) in.set_consts(l, table_.pair(single, single));
  int lane_k[L], lane_r[L];  // entry and row (within the block) of each lane
  Vec3 acc_f[kRows], acc_t[kRows];  // per row of the block: both sides of its entries
  int nl = 0, blk_i0 = 0;  // blk_i0: first row of the block being filled
  long touching = 0;
  auto flush = [&] {
    if (nl < L) in.pad_from(nl - 1);
    detail::pair_lanes<kC, kR>(in, dt, out);
    // Field by field from the lane arrays (whole-struct copies went through
    // the stack and stalled on store forwarding). Lanes are in entry order,
    // so each row's sum runs in entry order.
    using O = detail::PairLanesOut::Field;
    const auto& o = out.v;
    // Local copies: for all the compiler knows, the stores below could
    // change what the closure's references point to (it reloaded them).
    Vec3* const af = acc_f;
    Vec3* const at = acc_t;
    const int* const Jl = J;
    const int* const XSl = XS;
    PairForce* const PFl = PF;
    ContactHistory* const Hl = H;
    char* const Lv = Live;
    const int bi0 = blk_i0, m = nl;
    long touch = 0;
    // Row i's sums in registers while its lanes last (i side), written back
    // when the row changes: a j side always goes to a later row (j > i), so
    // every row still sees its terms in lane order.
    int cur = lane_r[0];
    Vec3 cf = af[cur], ct = at[cur];
    for (int l = 0; l < m; ++l) {
      const int k = lane_k[l];
      if (const int r = lane_r[l]; r != cur) {
        af[cur] = cf, at[cur] = ct;
        cur = r, cf = af[r], ct = at[r];
      }
      cf.x += o[O::FX][l], cf.y += o[O::FY][l], cf.z += o[O::FZ][l];
      ct.x += o[O::TIX][l], ct.y += o[O::TIY][l], ct.z += o[O::TIZ][l];
      if (const int q = XSl[k]; q >= 0) {
        PairForce& pf = PFl[q];
        pf.f.x = o[O::FX][l], pf.f.y = o[O::FY][l], pf.f.z = o[O::FZ][l];
        pf.tj.x = o[O::TJX][l], pf.tj.y = o[O::TJY][l], pf.tj.z = o[O::TJZ][l];
      } else {  // j in this block: the same sums, in lane (entry) order
        Vec3& bf = af[Jl[k] - bi0];
        Vec3& bt = at[Jl[k] - bi0];
        bf.x -= o[O::FX][l], bf.y -= o[O::FY][l], bf.z -= o[O::FZ][l];
        bt.x += o[O::TJX][l], bt.y += o[O::TJY][l], bt.z += o[O::TJZ][l];
      }
      ContactHistory& h = Hl[k];
      h.shear.x = o[O::SX][l], h.shear.y = o[O::SY][l], h.shear.z = o[O::SZ][l];
      h.roll.x = o[O::MX][l], h.roll.y = o[O::MY][l], h.roll.z = o[O::MZ][l];
      h.plastic = 0;
      if (!Lv[k]) Lv[k] = 1;  // (a store only when it changes: the line stays clean)
      touch += long(o[O::TOUCH][l]);
    }
    af[cur] = cf, at[cur] = ct;
    touching += touch;
    nl = 0;
  };
  // Blocks claimed from contiguous per-thread ranges (detail/block_claims.hpp;
  // reset in compute_forces), no barrier at the end.
  const int tid = omp_get_thread_num();
  for (int b; (b = pair_claims_.next(tid)) >= 0;) {
    const int i0 = b * kRows, i1 = std::min(n, i0 + kRows);
    const int k0 = off[i0], kend = off[i1];
    blk_i0 = i0;
    // Two forms of the same loop, bitwise alike (the same lanes in the same
    // order): where most entries touch (a dense or lattice bed) the reach
    // branch predicts well and one pass is cheapest; where about half touch
    // (a poured bed) a branch-free compaction pass first is 13 % faster.
    // The form follows the block's share within reach at the last pass.
    unsigned char& sparse = pair_block_sparse_[std::size_t(b)];
    int within_here = 0;
    // Gravity (clump members: on the body) first, then each row's entries in order.
    for (int i = i0; i < i1; ++i) {
      acc_f[i - i0] = Body[i] < 0 ? Mass[i] * g : Vec3{};
      acc_t[i - i0] = Vec3{};
    }
    if (sparse) {
      if (int(s.cand_k.size()) < kend - k0 + L) {  // + L: padding of the last batch
        s.cand_k.resize(std::size_t(kend - k0 + L));
        s.cand_r.resize(std::size_t(kend - k0 + L));
        s.apart_k.resize(std::size_t(kend - k0));
        for (auto* c : {&s.cand_x, &s.cand_y, &s.cand_z}) c->resize(std::size_t(kend - k0 + L));
      }
      int* ck = s.cand_k.data();
      int* cr = s.cand_r.data();
      int* ak = s.apart_k.data();
      // 1. Which entries are within reach (ck, cr), which apart need clearing (ak).
      int nc = 0, na = 0;
      bool nc_done = false;
      double* cx = s.cand_x.data();
      double* cy = s.cand_y.data();
      double* cz = s.cand_z.data();
      compact_reach(i0, i1, off, J, X, Rad, gap, BE, Live, ck, cr, ak, cx, cy, cz, nc, na);
      for (int a = 0; a < na; ++a) {
        const int k = ak[a];
        if (XS[k] >= 0) PF[XS[k]] = PairForce{};
        H[k] = ContactHistory{};  // §1.5 item 7: reset on separation
        Live[k] = 0;
      }
      // 2. The entries within reach in order, kPairLanes at a time.
#if BIOTILL_DEM_PAIR_GATHER
      if (!per_lane) {  // (gather indices are particle indices: int like n)
        for (int c = nc; c < ((nc + L - 1) / L) * L; ++c)  // pad: lane copies
          ck[c] = ck[nc - 1], cr[c] = cr[nc - 1], cx[c] = cx[nc - 1], cy[c] = cy[nc - 1], cz[c] = cz[nc - 1];
        for (int c = 0; c < nc; c += L) {
          for (int q = c + L; q < std::min(nc, c + 2 * L); ++q) {  // the next batch's scattered lines
            const int kp = ck[q], jp = J[kp];
            __builtin_prefetch(&V[jp]);
            __builtin_prefetch(&W[jp]);
            __builtin_prefetch(&Mass[jp]);
            __builtin_prefetch(&H[kp]);
            __builtin_prefetch(reinterpret_cast<const char*>(&H[kp]) + sizeof(ContactHistory) - 1);
            if (XS[kp] >= 0) __builtin_prefetch(&PF[XS[kp]], 1);
          }
          in.gather(ck + c, cr + c, i0, cx + c, cy + c, cz + c, J, V, W, Rad, Mass, H);
          nl = std::min(L, nc - c);
          for (int l = 0; l < L; ++l) lane_k[l] = ck[c + l], lane_r[l] = cr[c + l];
          flush();
        }
        nc_done = true;
      }
#endif
      for (int c = 0; c < nc && !nc_done; ++c) {
        if (c + kPairPrefetch < nc) {
          const int kp = ck[c + kPairPrefetch], jp = J[kp];
          __builtin_prefetch(&V[jp]);
          __builtin_prefetch(&W[jp]);
          __builtin_prefetch(&Mass[jp]);
          __builtin_prefetch(&H[kp]);  // 56 B: may straddle two lines
          __builtin_prefetch(reinterpret_cast<const char*>(&H[kp]) + sizeof(ContactHistory) - 1);
          if (XS[kp] >= 0) __builtin_prefetch(&PF[XS[kp]], 1);  // written in the flush
        }
        const int k = ck[c], i = i0 + cr[c], j = J[k];
        if (per_lane) in.set_consts(nl, table_.pair(Type[i], Type[j]));
        in.set_pair(nl, {cx[c], cy[c], cz[c]}, Rad[i], Rad[j], Mass[i], Mass[j], V[i] - V[j], W[i], W[j], H[k]);
        lane_k[nl] = k;
        lane_r[nl++] = cr[c];
        if (nl == L) flush();
      }
      within_here = nc;
    } else {
      for (int i = i0; i < i1; ++i) {
        const Vec3 xi = X[i], vi = V[i], wi = W[i];
        const double ri = Rad[i], mi = Mass[i];
        for (int k = off[i]; k < off[i + 1]; ++k) {
          // The slot of an entry apart at the last pass is likely left alone.
          if (k + kPairPrefetch < kend)
            prefetch_entry(k + kPairPrefetch, J, XS, X, V, W, Rad, Mass, PF, Live[k + kPairPrefetch] != 0);
          const int j = J[k];
          const double rj = Rad[j];
          const double reach = ri + rj + gap;
          const Vec3 d = xi - X[j];
          const double r2 = norm2(d);
          if (r2 >= reach * reach || r2 == 0.0 || (BE && BE[k])) {
            // Apart: clear the slot and history (§1.5 item 7: reset on
            // separation) unless the last pass found the entry apart too; then
            // both are zero already and their lines stay untouched (pair_live_).
            if (Live[k]) {
              if (XS[k] >= 0) PF[XS[k]] = PairForce{};
              H[k] = ContactHistory{};
              Live[k] = 0;
            }
            continue;
          }
          if (per_lane) in.set_consts(nl, table_.pair(Type[i], Type[j]));
          in.set_pair(nl, d, ri, rj, mi, Mass[j], vi - V[j], wi, W[j], H[k]);
          lane_k[nl] = k;
          lane_r[nl++] = i - i0;
          ++within_here;
          if (nl == L) flush();
        }
      }
    }
    sparse = 4 * within_here < 3 * (kend - k0);  // under 75 % within reach
    if (nl > 0) flush();
    for (int i = i0; i < i1; ++i) {
      p_.f[i] = acc_f[i - i0];
      p_.t[i] = acc_t[i - i0];
    }
  }
#pragma omp atomic
  pair_contacts_ += touching;
}

void Simulation::dispatch_pair_rows() {
  // One law for every type pair (the common case): use a compile-time
  // specialised loop; otherwise the run-time switch inside the kernel.
  // Only the pairs of particle materials count (a deck's wall-only
  // material, e.g. steel-steel, never meets in the pair list).
  const int nt = table_.num_types();
  auto used = [&](int t) { return type_used_.empty() || type_used_[std::size_t(t)]; };
  int t0 = 0;
  while (t0 + 1 < nt && !used(t0)) ++t0;
  const PairConst& c0 = table_.pair(t0, t0);
  bool uniform = true;
  for (int a = 0; a < nt; ++a)
    for (int b = 0; b < nt; ++b) {
      if (!used(a) || !used(b)) continue;
      const PairConst& c = table_.pair(a, b);
      uniform = uniform && c.normal == c0.normal && c.tangential == c0.tangential &&
                c.cohesion == c0.cohesion && c.rolling == c0.rolling;
    }
  if (uniform && c0.normal == NormalModel::hertz && c0.tangential == TangentialModel::history) {
    // Batched SIMD kernel for every cohesion and for rolling none / epsd2 /
    // cdt (EDEM standard rolling: the scalar loop below).
#define BIOTILL_DEM_CASE(C, R)                                            \
  if (c0.cohesion == CohesionModel::C && c0.rolling == RollingModel::R) { \
    pair_rows_batched<int(CohesionModel::C), int(RollingModel::R)>();     \
    return;                                                               \
  }
#define BIOTILL_DEM_CASES(C) BIOTILL_DEM_CASE(C, none) BIOTILL_DEM_CASE(C, epsd2) BIOTILL_DEM_CASE(C, cdt)
    BIOTILL_DEM_CASES(none)
    BIOTILL_DEM_CASES(sjkr)
    BIOTILL_DEM_CASES(sjkr2)
    BIOTILL_DEM_CASES(edem_linear_v1)
    BIOTILL_DEM_CASES(edem_linear_v2)
#undef BIOTILL_DEM_CASES
#undef BIOTILL_DEM_CASE
  }
  pair_rows<-1, -1, -1, -1>();
}

// Loop after the pair and wall loops (barrier before it), last in the region:
// fixed-order per-particle reduction: gravity and own entries (pair_rows),
// then transposed entries, bonds, extra pairs, then walls; optionally the
// closing half kick.
void Simulation::reduce_rows(bool final_kick) {
  const int n = int(p_.size());
  const double h = 0.5 * cfg_.dt;
  // Locals (the stores through f, v, ... could alias members, for all the
  // compiler knows: it reloaded each vector's data every particle).
  Vec3* const F = p_.f.data();
  Vec3* const T = p_.t.data();
  Vec3* const V = p_.v.data();
  Vec3* const W = p_.w.data();
  const double* const inv_m = p_.inv_mass.data();
  const double* const inv_i = p_.inv_inertia.data();
  const int* const xoff = cross_off_.data();
  const PairForce* const PF = pair_force_.data();
  const bool bonds = !bonds_.empty();
  const char* const xflag = extra_flag_.data();
  const Vec3* const xf = extra_f_.data();
  const Vec3* const xt = extra_t_.data();
  const int* const ns_of = slot_count_.data();
  const SlotForce* const SF = slot_force_.data();
  const std::size_t ws = std::size_t(cfg_.wall_slots);
  // Blocks from the same contiguous per-thread ranges as the pair loop (a
  // thread mostly reads what it wrote there); the region's end is the barrier.
  const int tid = omp_get_thread_num();
  for (int b; (b = reduce_claims_.next(tid)) >= 0;)
  for (int i = b * kReduceBlock; i < std::min(n, (b + 1) * kReduceBlock); ++i) {
    // Wall slot forces of a particle 8 ahead: few particles have any, so
    // the hardware prefetcher does not see them coming.
    if (i + 8 < n && ns_of[i + 8] > 0) __builtin_prefetch(&SF[std::size_t(i + 8) * ws]);
    Vec3 f = F[i], t = T[i];  // gravity + the block's entries, from the pair loop
    for (int q = xoff[i]; q < xoff[i + 1]; ++q) {
      f -= PF[q].f;
      t += PF[q].tj;
    }
    if (bonds)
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
    if (xflag[i]) {  // extra pairs (simulation_extra_pairs.cpp)
      f += xf[i];
      t += xt[i];
    }
    const int ns = ns_of[i];
    for (int q = 0; q < ns; ++q) {
      f += SF[std::size_t(i) * ws + q].f;
      t += SF[std::size_t(i) * ws + q].torque;
    }
    F[i] = f;
    T[i] = t;
    if (final_kick) {
      V[i] += (h * inv_m[i]) * f;
      W[i] += (h * inv_i[i]) * t;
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
  wall_part_.resize(std::size_t(nb) * nw);  // every block's sums are stored by wall_rows
  if (int(pair_scratch_.size()) < cfg_.threads) pair_scratch_.resize(std::size_t(cfg_.threads));
  pair_contacts_ = 0;  // counted by the pair loops (integer sums: thread-count free)
  if (cross_for_ != rebuilds_ || cross_slot_.size() != nl_.num_pairs()) index_cross_entries();
  if (pair_live_for_ != rebuilds_ || pair_live_.size() != nl_.num_pairs()) {
    pair_live_.assign(nl_.num_pairs(), 1);
    pair_live_for_ = rebuilds_;
  }
  pair_claims_.reset((n + kPairRows - 1) / kPairRows, cfg_.threads);
  pair_block_sparse_.resize(std::size_t((n + kPairRows - 1) / kPairRows), 1);
  if (wall_list_for_ != wall_searches_ || wall_list_n_ != n) list_wall_particles();
  wall_claims_.reset(nb, cfg_.threads);
  reduce_claims_.reset((n + kReduceBlock - 1) / kReduceBlock, cfg_.threads);
  if (extra_flag_.size() != std::size_t(n)) {
    extra_flag_.assign(std::size_t(n), 0);
    extra_f_.assign(std::size_t(n), Vec3{});
    extra_t_.assign(std::size_t(n), Vec3{});
    extra_touched_.clear();
  }
  int failed = 0;
  std::string failure;
  // One parallel region per force pass (a barrier between the loops that
  // write the buffers and the reduction that reads them).
#pragma omp parallel num_threads(cfg_.threads)
  {
    // The extra pairs by one thread (in their order); the block claims of
    // the loops below let the other threads take its share.
#pragma omp single nowait
    extra_pair_forces();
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
