// Per-law reference values, hand computed (Python, formulas re-typed from
// contact-models.md) for E = 1e7 Pa, nu = 0.3, R = 4 mm spheres, rho = 2600.
#include <gtest/gtest.h>

#include "biotill/dem/contact/cohesion.hpp"
#include "biotill/dem/contact/hertz.hpp"
#include "biotill/dem/contact/hooke.hpp"
#include "biotill/dem/contact/hysteretic.hpp"
#include "biotill/dem/contact/jkr.hpp"
#include "biotill/dem/contact/rolling.hpp"
#include "biotill/dem/contact/tangential_history.hpp"
#include "biotill/dem/materials.hpp"

using namespace biotill::dem;

namespace {
const double kEs = 5494505.494505494, kGs = 1131221.7194570135;
const double kM = 0.0006970146900764554;  // rho 4/3 pi R^3
const double kRs = 2e-3, kMs = kM / 2, kDelta = 1e-4;
HertzParams params(double e) { return {kEs, kGs, hertz_damping_factor(e), true}; }
}  // namespace

TEST(DemHertz, ReferenceValues) {
  const NormalResult r = hertz_normal(params(0.5), kDelta, kRs, kMs, -0.5);
  EXPECT_NEAR(r.fn_elastic, 0.3276290076922769, 1e-13);
  EXPECT_NEAR(r.fn, 0.5850276365309764, 1e-13);  // damping adds while approaching
  EXPECT_NEAR(r.kt, 4047.1818597281263, 1e-9);
  EXPECT_NEAR(r.gamma_t, 0.46717089902130643, 1e-13);
  HertzParams p = params(0.5);
  p.tangential_damping = false;
  EXPECT_EQ(hertz_normal(p, kDelta, kRs, kMs, -0.5).gamma_t, 0.0);
  // Separating fast: damping can make F_n attractive (limitForce off, §1.3).
  EXPECT_LT(hertz_normal(params(0.2), 1e-7, kRs, kMs, 2.0).fn, 0.0);
}

TEST(DemTangentialHistory, StickProjectSlide) {
  const double kt = 4047.1818597281263, gt = 0.46717089902130643, fn = 0.3276290076922769;
  const Vec3 n{0, 0, 1}, vtr{0.1, 0, 0.05};
  Vec3 xi{1e-5, 0, 0};
  Vec3 ft = tangential_history(xi, vtr, n, 1e-5, kt, gt, 0.5, fn);
  EXPECT_NEAR(xi.x, 1.1e-5, 1e-18);
  EXPECT_EQ(xi.z, 0.0);  // projected onto the tangent plane
  EXPECT_NEAR(ft.x, -0.09123609035914004, 1e-14);
  EXPECT_NEAR(ft.z, -0.023358544951065322, 1e-14);  // damping of the z velocity
  // Sliding: |F_t| = mu |F_n|, no damping, history truncated to F_t/k_t.
  xi = {1e-5, 0, 0};
  ft = tangential_history(xi, vtr, n, 1e-5, kt, gt, 0.01, fn);
  EXPECT_NEAR(ft.x, -0.0032762900769227688, 1e-15);
  EXPECT_EQ(ft.z, 0.0);
  EXPECT_NEAR(xi.x, 0.0032762900769227688 / kt, 1e-18);
  // Projection does not restore the magnitude (§1.5 step 2).
  Vec3 x2{1e-5, 0, 1e-5};
  tangential_history(x2, {}, n, 1e-5, kt, 0, 1.0, 1.0);
  EXPECT_NEAR(norm(x2), 1e-5, 1e-20);
}

TEST(DemCohesion, AreasOfEveryConvention) {
  const double ri = 4e-3, rj = 3e-3, r = 6.9e-3, d = ri + rj - r;
  EXPECT_NEAR(cohesion_area(CohesionArea::sjkr, ri, rj, r, d), 1.0687733180083528e-06, 1e-18);
  EXPECT_NEAR(cohesion_area(CohesionArea::sjkr2, ri, rj, r, d), 2.154234962461578e-06, 1e-18);
  EXPECT_NEAR(cohesion_area(CohesionArea::edem_linear_v1, ri, rj, r, d), 2.5132741228718414e-06, 1e-18);
  EXPECT_NEAR(cohesion_area(CohesionArea::edem_linear_v2, ri, rj, r, d), 5.385587406153945e-07, 1e-18);
  EXPECT_NEAR(cohesion_area(CohesionArea::sjkr, ri, 0, ri - d, d), 2.4818581963359395e-06, 1e-18);
  EXPECT_NEAR(cohesion_area(CohesionArea::sjkr2, ri, 0, ri - d, d), 2.5132741228718414e-06, 1e-18);
  // EDEM ratios stated in §6.3: equal spheres V2 = V1/4, wall V2 = V1/2.
  const double e = 1e-5;
  EXPECT_NEAR(cohesion_area(CohesionArea::edem_linear_v2, ri, ri, 2 * ri - e, e) /
                  cohesion_area(CohesionArea::edem_linear_v1, ri, ri, 2 * ri - e, e), 0.25, 1e-12);
  EXPECT_NEAR(cohesion_area(CohesionArea::edem_linear_v2, ri, 0, ri - e, e) /
                  cohesion_area(CohesionArea::edem_linear_v1, ri, 0, ri - e, e), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(cohesion_force(10540, 2e-6), -10540 * 2e-6);  // F = -k A
}

TEST(DemRolling, Epsd2SpringAndCap) {
  const double kt = 4047.1818597281263, fn = 0.3276290076922769;
  Vec3 M{};
  const Vec3 n{0, 0, 1}, wr{0, 1, 5};  // the torsion part (z) is dropped
  Vec3 m = rolling_epsd2(M, wr, n, 1e-5, kt, kRs, 0.3, fn);
  EXPECT_NEAR(m.y, kt * kRs * kRs * 1e-5, 1e-20);
  EXPECT_EQ(m.z, 0.0);
  EXPECT_EQ(M.y, m.y);
  m = rolling_epsd2(M, wr, n, 1.0, kt, kRs, 0.3, fn);  // huge increment -> capped
  EXPECT_NEAR(norm(m), 0.3 * fn * kRs, 1e-15);
}

TEST(DemRolling, CdtConstantDirectionalTorque) {
  const double fe = 0.3276290076922769;
  const Vec3 m = rolling_cdt({0, 3, 4}, {0, 0, 1}, kRs, 0.3, fe);
  EXPECT_NEAR(m.y, 0.3 * fe * kRs * 0.6, 1e-16);  // normal part removed after normalising
  EXPECT_EQ(m.z, 0.0);
  EXPECT_EQ(norm(rolling_cdt({}, {0, 0, 1}, kRs, 0.3, fe)), 0.0);
  const Vec3 t = rolling_edem_standard({0, 0, 2}, 4e-3, 0.2, 1.0);
  EXPECT_NEAR(t.z, -0.2 * 1.0 * 4e-3, 1e-16);
}

TEST(DemHysteretic, Seed004LoadUnloadReload) {
  const double k1 = hysteretic_k1(2e-3, 7e4, 9e4);  // eq 3: 5 R* min(Y)
  EXPECT_DOUBLE_EQ(k1, 700.0);
  const double k2 = hysteretic_k2(k1, 0.5);  // eq 4
  EXPECT_DOUBLE_EQ(k2, 2800.0);
  double d0 = 0;
  EXPECT_NEAR(hysteretic_spring_force(k1, k2, 1e-4, d0), 0.07, 1e-15);  // loading K1
  EXPECT_NEAR(d0, 7.5e-5, 1e-18);  // eq 5: delta0 = delta (1 - K1/K2)
  EXPECT_NEAR(hysteretic_spring_force(k1, k2, 9e-5, d0), 0.042, 1e-15);  // unloading K2
  EXPECT_NEAR(d0, 7.5e-5, 1e-18);
  EXPECT_EQ(hysteretic_spring_force(k1, k2, 7e-5, d0), 0.0);  // below residual overlap
  EXPECT_NEAR(d0, 7e-5, 1e-18);                                // eq 5 third case
  EXPECT_NEAR(hysteretic_spring_force(k1, k2, 8e-5, d0), 0.028, 1e-15);  // reload on K2
  EXPECT_NEAR(hysteretic_spring_force(k1, k2, 1.1e-4, d0), 0.077, 1e-15);  // back on K1
  EXPECT_NEAR(d0, 8.25e-5, 1e-18);
}

TEST(DemHysteretic, LiggghtsHookeHysteresis) {
  HookeHysteresisParams p{100, 500, 0, 0.05};
  double dmax = 0;
  EXPECT_NEAR(hooke_hysteresis_force(p, 2e-3, 1e-4, dmax), 0.01, 1e-16);  // k1 loading
  EXPECT_NEAR(hooke_hysteresis_force(p, 2e-3, 8e-5, dmax), 0.0048, 1e-16);  // k2 = 260
  EXPECT_NEAR(hooke_hysteresis_force(p, 2e-3, 1e-4 * (1 - 100.0 / 260), dmax), 0.0, 1e-16);
  p.kc = 50;
  EXPECT_NEAR(hooke_hysteresis_force(p, 2e-3, 5e-5, dmax), -0.0025, 1e-16);  // adhesive branch
  EXPECT_NEAR(dmax, 9.788689868556626e-05, 1e-15);
  // Hooke stiffness from the characteristic velocity (§4).
  const double k = hooke_stiffness(kEs, kRs, kMs, 1.0);
  EXPECT_NEAR(k, 16.0 / 15 * std::sqrt(kRs) * kEs *
                     std::pow(15 * kMs / (16 * std::sqrt(kRs) * kEs), 0.2), 1e-9);
  EXPECT_EQ(hooke_damping(kMs, k, 1.0), 0.0);
}

TEST(DemJkr, Seed001Force) {
  const double g = 0.5;
  EXPECT_NEAR(jkr_contact_radius(2.647806927526167e-05, kRs, kEs, g), 3e-4, 1e-13);
  EXPECT_NEAR(jkr_force(3e-4, kRs, kEs, g), 0.03783978881954397, 1e-14);
  EXPECT_NEAR(jkr_force(jkr_contact_radius(1e-4, kRs, kEs, 0.0), kRs, kEs, 0.0),
              4.0 / 3 * kEs * std::sqrt(kRs) * 1e-6, 1e-12);  // gamma = 0 -> Hertz
  EXPECT_NEAR(jkr_separation_overlap(kRs, kEs, g), -6.487032112395431e-06, 1e-17);
  // The pull-off force and the curve minimum are the validation case jkr_pulloff.
}
