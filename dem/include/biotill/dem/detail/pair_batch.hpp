#pragma once
// The particle-particle contact law of compute_contact_t (contact_kernel.hpp)
// for Hertz-Mindlin + tangential history (+ cohesion, + rolling), evaluated
// for kPairLanes contacts at once in SIMD lanes (std::experimental::simd).
// Every lane performs the scalar kernel's operations in the scalar kernel's
// order (IEEE +, -, *, /, sqrt, no FMA contraction: -ffp-contract=off), so a
// lane's result is bitwise that of compute_contact_t, whatever lanes and
// batches the entries fall into — the force loop stays thread-count
// independent. tests/dem/test_pair_batch.cpp checks the bitwise equality.
#include <cmath>
#include <experimental/simd>
#include <type_traits>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "biotill/dem/contact_kernel.hpp"

namespace biotill::dem::detail {

namespace stdx = std::experimental;
#ifndef BIOTILL_DEM_PAIR_LANES
#define BIOTILL_DEM_PAIR_LANES 8
#endif
inline constexpr int kPairLanes = BIOTILL_DEM_PAIR_LANES;
// PairLanes::gather (AVX-512 F + VL for the masked 256-bit loads, 8 lanes);
// elsewhere the callers use set_pair.
#if defined(__AVX512F__) && defined(__AVX512VL__) && BIOTILL_DEM_PAIR_LANES == 8
#define BIOTILL_DEM_PAIR_GATHER 1
#else
#define BIOTILL_DEM_PAIR_GATHER 0
#endif
// The native ABI where it has kPairLanes lanes (AVX-512: 8): GCC 12 left the
// fixed-size ABI's masked assignments (where()) as out-of-line calls, and the
// kernel took 1.6 times as long; the same operations either way.
using VD = std::conditional_t<stdx::native_simd<double>::size() == kPairLanes, stdx::native_simd<double>,
                              stdx::fixed_size_simd<double, kPairLanes>>;
using MD = VD::mask_type;

#if BIOTILL_DEM_PAIR_GATHER
/// Eight lanes of three doubles (x, y, z), one register each.
struct Lanes3 {
  __m512d x, y, z;
};
/// Lane l's x, y, z from the three doubles at p(l): one masked load per lane
/// (it reads no further, so the last element of an array is safe) and a
/// transpose of the eight; bitwise the values, 2.4 times faster than three
/// AVX-512 gathers on this project's AMD machine.
template <class P>
inline Lanes3 load_lanes3(P p) {
  __m256d q[8];
  for (int l = 0; l < 8; ++l) q[l] = _mm256_maskz_loadu_pd(__mmask8(0x7), p(l));
  const __m512d z01 = _mm512_insertf64x4(_mm512_castpd256_pd512(q[0]), q[1], 1);
  const __m512d z23 = _mm512_insertf64x4(_mm512_castpd256_pd512(q[2]), q[3], 1);
  const __m512d z45 = _mm512_insertf64x4(_mm512_castpd256_pd512(q[4]), q[5], 1);
  const __m512d z67 = _mm512_insertf64x4(_mm512_castpd256_pd512(q[6]), q[7], 1);
  // t0 = (x0 x2 z0 z2 | x1 x3 z1 z3), t1 the same with y; t2, t3 lanes 4-7.
  const __m512d t0 = _mm512_unpacklo_pd(z01, z23), t1 = _mm512_unpackhi_pd(z01, z23);
  const __m512d t2 = _mm512_unpacklo_pd(z45, z67), t3 = _mm512_unpackhi_pd(z45, z67);
  const __m512i ix = _mm512_set_epi64(13, 9, 12, 8, 5, 1, 4, 0);
  const __m512i iz = _mm512_set_epi64(15, 11, 14, 10, 7, 3, 6, 2);
  return {_mm512_permutex2var_pd(t0, ix, t2), _mm512_permutex2var_pd(t1, ix, t3), _mm512_permutex2var_pd(t0, iz, t2)};
}
#endif

/// Inputs of kPairLanes contacts, lane-major (SoA), filled by the caller.
/// Vectors as in ContactInput: d = x_i - x_j, vrel = v_i - v_j; shear and
/// roll are the stored ContactHistory. Pair constants per lane (from
/// PairConst, set_consts).
struct PairLanes {
  enum Field : int {
    dX, dY, dZ, RI, RJ, MI, MJ, VX, VY, VZ, WIX, WIY, WIZ, WJX, WJY, WJZ, SX, SY, SZ, MX, MY, MZ,
    ESTAR, GSTAR, DAMP, S4, MU, MUR, KCOH, TRED, kFields
  };
  alignas(64) double v[kFields][kPairLanes];
  /// Lane l's constants from pc (the gamma_t factor of hertz_normal: 0
  /// without tangential damping).
  void set_consts(int l, const PairConst& pc) {
    v[ESTAR][l] = pc.Estar, v[GSTAR][l] = pc.Gstar, v[DAMP][l] = pc.damp;
    v[S4][l] = pc.tdamp ? (pc.sqrt_4g_over_e > 0 ? pc.sqrt_4g_over_e : std::sqrt(4.0 * pc.Gstar / pc.Estar))
                        : 0.0;
    v[MU][l] = pc.mu, v[MUR][l] = pc.mu_r, v[KCOH][l] = pc.kcoh, v[TRED][l] = pc.treduce ? 1.0 : 0.0;
  }
  /// Lane l's particle data and history.
  void set_pair(int l, Vec3 d, double ri, double rj, double mi, double mj, Vec3 vrel, Vec3 wi, Vec3 wj,
                const ContactHistory& h) {
    v[dX][l] = d.x, v[dY][l] = d.y, v[dZ][l] = d.z;
    v[RI][l] = ri, v[RJ][l] = rj, v[MI][l] = mi, v[MJ][l] = mj;
    v[VX][l] = vrel.x, v[VY][l] = vrel.y, v[VZ][l] = vrel.z;
    v[WIX][l] = wi.x, v[WIY][l] = wi.y, v[WIZ][l] = wi.z;
    v[WJX][l] = wj.x, v[WJY][l] = wj.y, v[WJZ][l] = wj.z;
    v[SX][l] = h.shear.x, v[SY][l] = h.shear.y, v[SZ][l] = h.shear.z;
    v[MX][l] = h.roll.x, v[MY][l] = h.roll.y, v[MZ][l] = h.roll.z;
  }
#if BIOTILL_DEM_PAIR_GATHER
  /// All 8 lanes as set_pair would fill them for entries kk[l] of rows
  /// i0 + rr[l] (partner J[kk[l]], history H[kk[l]], d = x_i - x_j given in
  /// dx, dy, dz): the same values (vrel by the same IEEE subtraction), one
  /// vector store per field instead of eight scalar ones. Radii and masses by
  /// AVX-512 gathers (32-bit particle indices), the Vec3s (v, w, shear, roll)
  /// by load_lanes3.
  void gather(const int* kk, const int* rr, int i0, const double* dx, const double* dy, const double* dz,
              const int* J, const Vec3* V, const Vec3* W, const double* rad, const double* mass,
              const ContactHistory* H) {
    static_assert(sizeof(Vec3) == 3 * sizeof(double));
    int il[8], jl[8];
    for (int l = 0; l < 8; ++l) il[l] = i0 + rr[l], jl[l] = J[kk[l]];
    const __m256i i = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(il));
    const __m256i j = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(jl));
    // (Masked form with a zero source: the plain one starts from an undefined register.)
    auto g = [](__m256i idx, const double* base) {
      return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), __mmask8(0xff), idx, base, 8);
    };
    auto st = [&](int f, __m512d x) { _mm512_store_pd(&v[f][0], x); };
    auto put3 = [&](int f0, const Lanes3& t) { st(f0, t.x), st(f0 + 1, t.y), st(f0 + 2, t.z); };
    st(dX, _mm512_loadu_pd(dx)), st(dY, _mm512_loadu_pd(dy)), st(dZ, _mm512_loadu_pd(dz));
    st(RI, g(i, rad)), st(RJ, g(j, rad)), st(MI, g(i, mass)), st(MJ, g(j, mass));
    const Lanes3 vi = load_lanes3([&](int l) { return &V[il[l]].x; });
    const Lanes3 vj = load_lanes3([&](int l) { return &V[jl[l]].x; });
    put3(VX, Lanes3{_mm512_sub_pd(vi.x, vj.x), _mm512_sub_pd(vi.y, vj.y), _mm512_sub_pd(vi.z, vj.z)});
    put3(WIX, load_lanes3([&](int l) { return &W[il[l]].x; }));
    put3(WJX, load_lanes3([&](int l) { return &W[jl[l]].x; }));
    put3(SX, load_lanes3([&](int l) { return &H[kk[l]].shear.x; }));
    put3(MX, load_lanes3([&](int l) { return &H[kk[l]].roll.x; }));
  }
#endif
  /// Copies lane 'from' into lanes [from + 1, kPairLanes) (padding a batch).
  void pad_from(int from) {
    for (int f = 0; f < kFields; ++f)
      for (int l = from + 1; l < kPairLanes; ++l) v[f][l] = v[f][from];
  }
};

/// Results per lane: force on i (minus that on j), torques on i and j, the
/// new history (zero for a lane whose overlap is not positive), TOUCH = 1 for
/// a lane in contact, else 0.
struct PairLanesOut {
  enum Field : int { FX, FY, FZ, TIX, TIY, TIZ, TJX, TJY, TJZ, SX, SY, SZ, MX, MY, MZ, TOUCH, kFields };
  alignas(64) double v[kFields][kPairLanes];
  Vec3 f(int l) const { return {v[FX][l], v[FY][l], v[FZ][l]}; }
  Vec3 ti(int l) const { return {v[TIX][l], v[TIY][l], v[TIZ][l]}; }
  Vec3 tj(int l) const { return {v[TJX][l], v[TJY][l], v[TJZ][l]}; }
  ContactHistory history(int l) const {
    ContactHistory h;
    h.shear = {v[SX][l], v[SY][l], v[SZ][l]};
    h.roll = {v[MX][l], v[MY][l], v[MZ][l]};
    return h;
  }
};

struct V3 {
  VD x, y, z;
};
BIOTILL_DEM_INLINE V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
BIOTILL_DEM_INLINE V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
BIOTILL_DEM_INLINE V3 operator*(const VD& s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
BIOTILL_DEM_INLINE VD dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
BIOTILL_DEM_INLINE V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
BIOTILL_DEM_INLINE void select(const MD& m, V3& a, const V3& b) {
  where(m, a.x) = b.x;
  where(m, a.y) = b.y;
  where(m, a.z) = b.z;
}

#if defined(__GNUC__)
#define BIOTILL_DEM_FLATTEN __attribute__((flatten))
#else
#define BIOTILL_DEM_FLATTEN
#endif

/// The contact law (Hertz + history, cohesion kC, rolling kR) of every lane.
template <int kC, int kR>
BIOTILL_DEM_FLATTEN inline void pair_lanes(const PairLanes& in, double dt, PairLanesOut& out) {
  using F = PairLanes::Field;
  constexpr CohesionModel cohesion = CohesionModel(kC);
  constexpr RollingModel rolling = RollingModel(kR);
  auto ld = [&](F f) { return VD(&in.v[f][0], stdx::vector_aligned); };
  const V3 d{ld(F::dX), ld(F::dY), ld(F::dZ)};
  const VD ri = ld(F::RI), rj = ld(F::RJ), mi = ld(F::MI), mj = ld(F::MJ);
  const V3 vrel{ld(F::VX), ld(F::VY), ld(F::VZ)};
  const V3 wi{ld(F::WIX), ld(F::WIY), ld(F::WIZ)}, wj{ld(F::WJX), ld(F::WJY), ld(F::WJZ)};
  V3 xi{ld(F::SX), ld(F::SY), ld(F::SZ)};
  const VD Estar = ld(F::ESTAR), Gstar = ld(F::GSTAR), damp = ld(F::DAMP), s4 = ld(F::S4), mu = ld(F::MU);

  // ContactInput of the force loop and the surface model (§1.4).
  const VD r = stdx::sqrt(dot(d, d));
  const V3 n = (VD(1.0) / r) * d;
  const VD rsum = ri + rj;
  const VD delta = rsum - r;
  const MD touching = delta > VD(0.0);
  const VD Rstar = ri * rj / (ri + rj);
  const VD mstar = mi * mj / (mi + mj);
  const VD ci = ri - VD(0.5) * delta;
  const VD cj = rj - VD(0.5) * delta;
  const VD vn = dot(vrel, n);
  const V3 vt = vrel - vn * n;
  const V3 vtr = vt - cross(ci * wi + cj * wj, n);

  // hertz_normal (§1.2, §1.3).
  const VD a = stdx::sqrt(Rstar * delta);
  const VD Sn = VD(2.0) * Estar * a;
  const VD St = VD(8.0) * Gstar * a;
  const VD kn = VD(4.0 / 3.0) * Estar * a;
  const VD gn = damp * stdx::sqrt(Sn * mstar);
  const VD fn_elastic = kn * delta;
  const VD fn = fn_elastic - gn * vn;
  const VD kt = St;
  const VD gamma_t = gn * s4;

  // cohesion_area / cohesion_force (§2, §6.3).
  VD fcoh(0.0);
  if constexpr (cohesion == CohesionModel::sjkr) {
    const VD a2 = (ri + rj - r) * (r + ri - rj) * (r - ri + rj) * (r + ri + rj) / (VD(4.0) * r * r);
    fcoh = -ld(F::KCOH) * (VD(M_PI) * a2);
  } else if constexpr (cohesion == CohesionModel::sjkr2) {
    fcoh = -ld(F::KCOH) * (VD(2.0 * M_PI) * (VD(2.0) * ri * rj / (ri + rj)) * delta);
  } else if constexpr (cohesion == CohesionModel::edem_linear_v1) {
    fcoh = -ld(F::KCOH) * (VD(M_PI * 2.0) * ri * delta);
  } else if constexpr (cohesion == CohesionModel::edem_linear_v2) {
    fcoh = -ld(F::KCOH) * (VD(M_PI) * (ri * rj / (ri + rj)) * delta);
  }
  VD fn_seen = fn;
  if constexpr (cohesion != CohesionModel::none) where(ld(F::TRED) != VD(0.0), fn_seen) = fn + fcoh;
  const VD fn_abs = stdx::abs(fn_seen);

  // tangential_history (§1.5): both branches, selected per lane.
  const MD has_kt = kt > VD(0.0);
  V3 ft{VD(0.0), VD(0.0), VD(0.0)};
  {
    V3 s = xi + dt * vtr;
    s = s - dot(s, n) * n;
    const VD limit = mu * fn_abs;
    const VD ft2 = kt * kt * dot(s, s);
    const MD slide = ft2 > limit * limit;
    V3 f_t = (-kt) * s - gamma_t * vtr;  // sticking: spring + dashpot
    if (stdx::any_of(slide && has_kt)) {
      const VD sc = limit / stdx::sqrt(ft2);
      const V3 f_sl = ((-kt) * sc) * s;
      select(slide, f_t, f_sl);
      select(slide, s, (VD(-1.0) / kt) * f_sl);
    }
    select(has_kt, ft, f_t);
    select(has_kt, xi, s);
  }

  const V3 nxft = cross(n, ft);
  V3 Fo = (fn + fcoh) * n + ft;
  V3 Ti = (-ci) * nxft;
  V3 Tj = (-cj) * nxft;

  V3 M{ld(F::MX), ld(F::MY), ld(F::MZ)};
  if constexpr (rolling == RollingModel::epsd2) {
    const V3 wr = wi - wj;
    const V3 wrt = wr - dot(wr, n) * n;
    const VD kr = kt * Rstar * Rstar;
    V3 m = M + (kr * dt) * wrt;
    const VD lim = ld(F::MUR) * fn_abs * Rstar;
    const VD mm2 = dot(m, m);
    const MD cap = mm2 > lim * lim;
    if (stdx::any_of(cap && touching)) select(cap, m, (lim / stdx::sqrt(mm2)) * m);
    M = m;
    Ti = Ti - m;
    Tj = Tj + m;
  } else if constexpr (rolling == RollingModel::cdt) {
    const V3 wr = wi - wj;
    const VD w = stdx::sqrt(dot(wr, wr));
    const V3 m0 = (ld(F::MUR) * fn_elastic * Rstar / w) * wr;
    V3 m = m0 - dot(m0, n) * n;
    const V3 zero{VD(0.0), VD(0.0), VD(0.0)};
    select(w == VD(0.0), m, zero);
    Ti = Ti - m;
    Tj = Tj + m;
  }

  // Lanes out of contact: zero result, reset history.
  const V3 zero{VD(0.0), VD(0.0), VD(0.0)};
  select(!touching, Fo, zero);
  select(!touching, Ti, zero);
  select(!touching, Tj, zero);
  select(!touching, xi, zero);
  select(!touching, M, zero);

  using O = PairLanesOut::Field;
  auto st = [&](O f, const VD& x) { x.copy_to(&out.v[f][0], stdx::vector_aligned); };
  st(O::FX, Fo.x), st(O::FY, Fo.y), st(O::FZ, Fo.z);
  st(O::TIX, Ti.x), st(O::TIY, Ti.y), st(O::TIZ, Ti.z);
  st(O::TJX, Tj.x), st(O::TJY, Tj.y), st(O::TJZ, Tj.z);
  st(O::SX, xi.x), st(O::SY, xi.y), st(O::SZ, xi.z);
  st(O::MX, M.x), st(O::MY, M.y), st(O::MZ, M.z);
  VD in_contact(0.0);
  where(touching, in_contact) = VD(1.0);
  st(O::TOUCH, in_contact);
}

}  // namespace biotill::dem::detail
