#pragma once
// Parallel bond between two spheres: EDEM "Hertz-Mindlin with Bonding"
// after Potyondy & Cundall (2004), used by seed 001 for the firm soil layer
// (Table 2: normal/tangential stiffness per unit area, critical stresses).
// Incremental forces and moments on particle i over a disc of radius R_B:
//   dF_n = -S_n A v_n dt, dF_t = -S_t A v_t dt,
//   dM_n = -S_t J w_n dt, dM_t = -S_n (J/2) w_t dt,  A = pi R_B^2, J = pi R_B^4 / 2;
// the bond breaks when sigma = F_n,tensile/A + 2|M_t|R_B/J > sigma_c or
// tau = |F_t|/A + |M_n|R_B/J > tau_c. SI units.
#include "biotill/dem/vec3.hpp"

namespace biotill::dem {

struct BondParams {
  double normal_stiffness = 0;      ///< S_n, N/m^3 (stiffness per unit area)
  double shear_stiffness = 0;       ///< S_t, N/m^3
  double critical_normal_stress = 0;  ///< sigma_c, Pa
  double critical_shear_stress = 0;   ///< tau_c, Pa
  double radius_multiplier = 1.0;   ///< R_B = multiplier * min(r_i, r_j)
};

/// Stored bond loads, all acting on particle i (j gets the opposite).
struct BondState {
  double fn = 0;  ///< normal force along n (n from j to i; > 0 pushes i away), N
  Vec3 ft;        ///< tangential force, N
  double mn = 0;  ///< twisting moment along n, N m
  Vec3 mt;        ///< bending moment, N m
  bool broken = false;
};

struct BondInput {
  Vec3 n;        ///< unit normal from j to i
  double ci, cj; ///< centre-to-contact-point distances, m
  double rb;     ///< bond radius R_B, m
  Vec3 v_rel;    ///< relative velocity of i's contact point w.r.t. j's, m/s
  Vec3 w_rel;    ///< w_i - w_j, rad/s
};

struct BondOutput {
  Vec3 f;        ///< force on i, N
  Vec3 ti, tj;   ///< torques on i and j, N m
  double sigma = 0, tau = 0;  ///< max normal and shear stress of the bond, Pa
};

namespace detail {
// Keeps a stored tangential vector perpendicular to the current normal
// without changing its length (the pair's rotation carries it along).
inline Vec3 rotate_into_plane(Vec3 v, Vec3 n) {
  const double m2 = norm2(v);
  if (m2 == 0) return v;
  Vec3 p = v - dot(v, n) * n;
  const double p2 = norm2(p);
  return p2 > 0 ? std::sqrt(m2 / p2) * p : Vec3{};
}
}  // namespace detail

/// Advances an intact bond by dt; sets s.broken (and returns zero loads)
/// when a critical stress is exceeded.
inline BondOutput update_parallel_bond(const BondParams& b, const BondInput& in, double dt, BondState& s) {
  BondOutput o;
  if (s.broken) return o;
  const double A = M_PI * in.rb * in.rb, J = 0.5 * M_PI * in.rb * in.rb * in.rb * in.rb;
  const double vn = dot(in.v_rel, in.n), wn = dot(in.w_rel, in.n);
  const Vec3 vt = in.v_rel - vn * in.n, wt = in.w_rel - wn * in.n;
  s.ft = detail::rotate_into_plane(s.ft, in.n);
  s.mt = detail::rotate_into_plane(s.mt, in.n);
  s.fn -= b.normal_stiffness * A * vn * dt;
  s.ft -= (b.shear_stiffness * A * dt) * vt;
  s.mn -= b.shear_stiffness * J * wn * dt;
  s.mt -= (b.normal_stiffness * 0.5 * J * dt) * wt;
  o.sigma = std::max(0.0, -s.fn) / A + 2.0 * norm(s.mt) * in.rb / J;
  o.tau = norm(s.ft) / A + std::abs(s.mn) * in.rb / J;
  if (o.sigma > b.critical_normal_stress || o.tau > b.critical_shear_stress) {
    s = BondState{};
    s.broken = true;
    return o;
  }
  o.f = s.fn * in.n + s.ft;
  const Vec3 m = s.mn * in.n + s.mt;
  o.ti = -in.ci * cross(in.n, s.ft) + m;
  o.tj = -in.cj * cross(in.n, s.ft) - m;
  return o;
}

}  // namespace biotill::dem
