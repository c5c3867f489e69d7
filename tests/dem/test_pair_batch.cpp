// The SIMD pair batch (detail/pair_batch.hpp) against the scalar contact
// kernel: bitwise equal force, torques and history for every lane, for each
// cohesion and rolling law it serves, in sticking, sliding, rolling-capped and
// separated contacts, with per-lane constants of two materials.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "biotill/dem/contact_kernel.hpp"
#include "biotill/dem/detail/pair_batch.hpp"

using namespace biotill::dem;
namespace {

ContactTable two_materials(CohesionModel c, RollingModel r, bool treduce, bool tdamp) {
  ContactModelSpec s;
  s.cohesion = c;
  s.rolling = r;
  s.restitution = 0.22;
  s.friction = 0.5;
  s.rolling_friction = 0.28;
  s.cohesion_energy_density = 10540;
  s.tangential_reduce = treduce;
  s.tangential_damping = tdamp;
  ContactTable t({{"soil", 2600, 5e6, 0.37}, {"stone", 2650, 5e7, 0.25}}, s);
  ContactModelSpec s2 = s;
  s2.friction = 0.3;
  s2.restitution = 0.6;
  s2.rolling_friction = 0.05;
  s2.cohesion_energy_density = 1500;
  t.set(0, 1, s2);
  return t;
}

Vec3 rand_vec(std::mt19937& g, double s) {
  std::uniform_real_distribution<double> u(-s, s);
  return {u(g), u(g), u(g)};
}

struct Case {
  int ti, tj;
  ContactInput in;
  Vec3 d;
  ContactHistory h;
};

// Random contacts: overlaps from separated (-5 %) to deep (5 % of R), large
// and small stored histories (sliding and sticking), spins that cap rolling.
std::vector<Case> random_cases(int count, unsigned seed) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Case> cs;
  for (int c = 0; c < count; ++c) {
    Case k;
    k.ti = int(u(g) * 2), k.tj = int(u(g) * 2);
    const double ri = 4e-3 * (0.95 + 0.1 * u(g)), rj = 4e-3 * (0.95 + 0.1 * u(g));
    const double overlap = (u(g) * 0.1 - 0.02) * std::min(ri, rj);
    Vec3 dir = rand_vec(g, 1.0);
    dir = (1.0 / norm(dir)) * dir;
    k.d = (ri + rj - overlap) * dir;
    const double r = norm(k.d);
    const double mi = 2600 * 4.18879 * ri * ri * ri, mj = 2650 * 4.18879 * rj * rj * rj;
    k.in = {(1.0 / r) * k.d, ri + rj - r, r, ri, rj, mi, mj, rand_vec(g, 0.5), rand_vec(g, 50), rand_vec(g, 50)};
    const double hs = u(g) < 0.5 ? 1e-6 : 1e-4;  // small: sticks; large: slides
    k.h.shear = rand_vec(g, hs);
    k.h.roll = rand_vec(g, u(g) < 0.5 ? 1e-7 : 1e-3);
    cs.push_back(k);
  }
  return cs;
}

template <int kC, int kR>
void expect_bitwise(const ContactTable& table, double dt, unsigned seed) {
  constexpr int L = detail::kPairLanes;
  const auto cases = random_cases(40 * L + 3, seed);
  int separated = 0, compared = 0;
  for (std::size_t c0 = 0; c0 < cases.size(); c0 += L) {
    const int cnt = int(std::min<std::size_t>(L, cases.size() - c0));
    detail::PairLanes in;
    for (int l = 0; l < cnt; ++l) {
      const Case& k = cases[c0 + l];
      in.set_consts(l, table.pair(k.ti, k.tj));
      in.set_pair(l, k.d, k.in.ri, k.in.rj, k.in.mi, k.in.mj, k.in.vrel, k.in.wi, k.in.wj, k.h);
    }
    if (cnt < L) in.pad_from(cnt - 1);
    detail::PairLanesOut out;
    detail::pair_lanes<kC, kR>(in, dt, out);
    for (int l = 0; l < cnt; ++l) {
      const Case& k = cases[c0 + l];
      ContactHistory h = k.h;
      ContactOutput o;
      const bool touching = compute_contact_t<int(NormalModel::hertz), int(TangentialModel::history), kC, kR>(
          table.pair(k.ti, k.tj), k.in, dt, h, o);
      if (!touching) {  // the force loop: zero result, history reset
        o = ContactOutput{};
        h = ContactHistory{};
        ++separated;
      }
      const Vec3 got[5] = {out.f(l), out.ti(l), out.tj(l), out.history(l).shear, out.history(l).roll};
      const Vec3 want[5] = {o.f, o.ti, o.tj, h.shear, h.roll};
      for (int q = 0; q < 5; ++q) {
        EXPECT_EQ(got[q].x, want[q].x) << "case " << c0 + l << " quantity " << q;
        EXPECT_EQ(got[q].y, want[q].y) << "case " << c0 + l << " quantity " << q;
        EXPECT_EQ(got[q].z, want[q].z) << "case " << c0 + l << " quantity " << q;
      }
      ++compared;
    }
  }
  EXPECT_GT(separated, 0);              // the set includes separated pairs
  EXPECT_LT(separated, compared / 2);  // ... and mostly contacts
}

template <int kC>
void all_rolling(bool treduce, bool tdamp, unsigned seed) {
  const ContactTable t0 = two_materials(CohesionModel(kC), RollingModel::none, treduce, tdamp);
  expect_bitwise<kC, int(RollingModel::none)>(t0, 1e-4, seed);
  const ContactTable t1 = two_materials(CohesionModel(kC), RollingModel::epsd2, treduce, tdamp);
  expect_bitwise<kC, int(RollingModel::epsd2)>(t1, 1e-4, seed + 1);
  const ContactTable t2 = two_materials(CohesionModel(kC), RollingModel::cdt, treduce, tdamp);
  expect_bitwise<kC, int(RollingModel::cdt)>(t2, 1e-4, seed + 2);
}

TEST(PairBatch, NoCohesionBitwiseScalar) { all_rolling<int(CohesionModel::none)>(false, true, 10); }
TEST(PairBatch, SjkrBitwiseScalar) {
  all_rolling<int(CohesionModel::sjkr)>(false, true, 20);
  all_rolling<int(CohesionModel::sjkr)>(true, false, 30);  // tangential_reduce on, no tangential damping
}
TEST(PairBatch, Sjkr2BitwiseScalar) { all_rolling<int(CohesionModel::sjkr2)>(true, true, 40); }
TEST(PairBatch, EdemLinearBitwiseScalar) {
  all_rolling<int(CohesionModel::edem_linear_v1)>(false, true, 50);
  all_rolling<int(CohesionModel::edem_linear_v2)>(false, true, 60);
}

// The random set exercises the sliding and rolling-cap branches, not only
// sticking: sliding leaves k_t |xi| = mu |F_n|, a capped rolling spring
// |M| = mu_r |F_n| R* (no cohesion here, so F_n is the Hertz force).
TEST(PairBatch, CasesCoverSlidingAndRollingCap) {
  const ContactTable t = two_materials(CohesionModel::none, RollingModel::epsd2, false, true);
  int slide = 0, stick = 0, capped = 0;
  for (const Case& k : random_cases(400, 7)) {
    if (k.in.delta <= 0) continue;
    ContactHistory h = k.h;
    ContactOutput o;
    compute_contact_t<0, 1, 0, 2>(t.pair(k.ti, k.tj), k.in, 1e-4, h, o);
    const PairConst& pc = t.pair(k.ti, k.tj);
    const double Rstar = k.in.ri * k.in.rj / (k.in.ri + k.in.rj);
    const double kt = 8 * pc.Gstar * std::sqrt(Rstar * k.in.delta);
    const double fn = std::abs(o.fn);
    (std::abs(kt * norm(h.shear) - pc.mu * fn) <= 1e-9 * pc.mu * fn ? slide : stick)++;
    if (std::abs(norm(h.roll) - pc.mu_r * fn * Rstar) <= 1e-9 * pc.mu_r * fn * Rstar) ++capped;
  }
  EXPECT_GT(slide, 20);
  EXPECT_GT(stick, 20);
  EXPECT_GT(capped, 20);
}

}  // namespace

#if BIOTILL_DEM_PAIR_GATHER
// The gathered lanes are bit for bit those set_pair fills, lane by lane,
// for scattered rows, partners and histories, repeated entries included.
TEST(PairBatch, GatherFillsTheLanesOfSetPair) {
  std::mt19937 g(7);
  std::uniform_real_distribution<double> u(0, 1);
  const int n = 500, ne = 3000;
  std::vector<Vec3> x(n), v(n), w(n);
  std::vector<double> rad(n), mass(n);
  for (int i = 0; i < n; ++i) {
    x[i] = rand_vec(g, 0.1), v[i] = rand_vec(g, 2.0), w[i] = rand_vec(g, 50.0);
    rad[i] = 4e-3 * (0.9 + 0.2 * u(g)), mass[i] = 1e-3 * (0.5 + u(g));
  }
  std::vector<int> J(ne);
  std::vector<ContactHistory> H(ne);
  for (int k = 0; k < ne; ++k) {
    J[k] = int(u(g) * n);
    H[k].shear = rand_vec(g, 1e-4), H[k].roll = rand_vec(g, 1e-5), H[k].plastic = u(g);
  }
  for (int batch = 0; batch < 200; ++batch) {
    int kk[8], rr[8];
    double dx[8], dy[8], dz[8];
    const int i0 = int(u(g) * (n - 64));
    for (int l = 0; l < 8; ++l) kk[l] = l == 7 ? kk[6] : int(u(g) * ne), rr[l] = int(u(g) * 64);
    detail::PairLanes a, b;
    for (int l = 0; l < 8; ++l) {
      const int i = i0 + rr[l], j = J[kk[l]];
      const Vec3 d = x[i] - x[j];
      dx[l] = d.x, dy[l] = d.y, dz[l] = d.z;
      a.set_pair(l, d, rad[i], rad[j], mass[i], mass[j], v[i] - v[j], w[i], w[j], H[kk[l]]);
    }
    b.gather(kk, rr, i0, dx, dy, dz, J.data(), v.data(), w.data(), rad.data(), mass.data(), H.data());
    for (int f = 0; f <= detail::PairLanes::MZ; ++f)
      for (int l = 0; l < 8; ++l)
        ASSERT_EQ(std::memcmp(&a.v[f][l], &b.v[f][l], sizeof(double)), 0) << "field " << f << " lane " << l;
  }
}
#endif
