#pragma once
// One contact, all sub-models in the LIGGGHTS order surface -> normal ->
// cohesion -> tangential -> rolling (contact-models.md §0). Shared by
// particle-particle, plane-wall and mesh contacts; walls pass rj = 0, mj = 0
// (R* = R_i, m* = m_i, §1.1, §5) and w_j = 0.
#include "biotill/dem/contact/cohesion.hpp"
#include "biotill/dem/contact/hertz.hpp"
#include "biotill/dem/contact/hooke.hpp"
#include "biotill/dem/contact/hysteretic.hpp"
#include "biotill/dem/contact/jkr.hpp"
#include "biotill/dem/contact/rolling.hpp"
#include "biotill/dem/contact/tangential_history.hpp"
#include "biotill/dem/contact_table.hpp"
#include "biotill/dem/vec3.hpp"

namespace biotill::dem {

/// Per-contact state carried between steps (zero at contact creation).
struct ContactHistory {
  Vec3 shear;          ///< m, tangential displacement xi (§1.5), oriented for i
  Vec3 roll;           ///< N m, epsd2 torque M (§3.1), oriented for i
  double plastic = 0;  ///< m, delta_0 (seed 004) or delta_max (§4)
};

/// Whether a history is non-zero (a contact that must be reset on separation).
inline bool any_history(const ContactHistory& h) {
  return h.plastic != 0 || norm2(h.shear) != 0 || norm2(h.roll) != 0;
}

struct ContactInput {
  Vec3 n;             ///< unit normal from j (or wall) towards i
  double delta;       ///< m overlap (> 0 in contact; JKR accepts >= delta_c)
  double r;           ///< m centre distance (wall: centre to contact point)
  double ri, rj;      ///< m radii (rj = 0: wall)
  double mi, mj;      ///< kg masses (mj = 0: wall)
  Vec3 vrel;          ///< m/s, v_i - v_j (wall: v_i - wall velocity at contact)
  Vec3 wi, wj;        ///< rad/s
};

struct ContactOutput {
  Vec3 f;        ///< N on i (minus that on j)
  Vec3 ti, tj;   ///< N m torques on i and j
  double fn;     ///< N total scalar normal force (incl. cohesion)
};

#if defined(__GNUC__)
#define BIOTILL_DEM_INLINE inline __attribute__((always_inline))
#else
#define BIOTILL_DEM_INLINE inline
#endif

/// Returns false (and leaves out untouched) when the pair exerts no force.
/// The template arguments fix sub-models at compile time (-1: read them from
/// pc at run time); the force loop instantiates the common combinations so
/// that the whole law inlines without branches.
template <int kN = -1, int kT = -1, int kC = -1, int kR = -1>
BIOTILL_DEM_INLINE bool compute_contact_t(const PairConst& pc, const ContactInput& in, double dt,
                                          ContactHistory& h, ContactOutput& out) {
  const NormalModel normal = kN < 0 ? pc.normal : NormalModel(kN);
  const TangentialModel tangential = kT < 0 ? pc.tangential : TangentialModel(kT);
  const CohesionModel cohesion = kC < 0 ? pc.cohesion : CohesionModel(kC);
  const RollingModel rolling = kR < 0 ? pc.rolling : RollingModel(kR);
  const bool wall = in.rj <= 0;
  const double delta = in.delta;
  const double Rstar = wall ? in.ri : in.ri * in.rj / (in.ri + in.rj);
  const double mstar = wall ? in.mi : in.mi * in.mj / (in.mi + in.mj);
  // Surface model (§1.4): lever arms and relative velocities.
  const double ci = in.ri - 0.5 * delta;
  const double cj = wall ? 0.0 : in.rj - 0.5 * delta;
  const Vec3 n = in.n;
  const double vn = dot(in.vrel, n);
  const Vec3 vt = in.vrel - vn * n;
  const Vec3 vtr = vt - cross(ci * in.wi + cj * in.wj, n);

  NormalResult nr;
  switch (normal) {
    case NormalModel::hertz:
      if (delta <= 0) return false;
      nr = hertz_normal({pc.Estar, pc.Gstar, pc.damp, pc.tdamp, pc.sqrt_4g_over_e}, delta, Rstar, mstar,
                        vn);
      break;
    case NormalModel::hooke: {
      if (delta <= 0) return false;
      const double k1 = hooke_stiffness(pc.Estar, Rstar, mstar, pc.Vc);
      nr = hooke_normal({k1, pc.e, pc.tdamp}, delta, mstar, vn);
      break;
    }
    case NormalModel::hysteretic_spring: {
      if (delta <= 0) return false;
      const double k1 = hysteretic_k1(Rstar, pc.min_yield, pc.min_yield);
      const double k2 = hysteretic_k2(k1, pc.e);
      nr.fn_elastic = hysteretic_spring_force(k1, k2, delta, h.plastic);
      nr.fn = nr.fn_elastic;  // energy loss from K1 != K2 only (§6.2)
      nr.kt = pc.kt_factor * k1;
      nr.gamma_t = 0.0;
      break;
    }
    case NormalModel::hooke_hysteresis: {
      if (delta <= 0) return false;
      const double k1 = hooke_stiffness(pc.Estar, Rstar, mstar, pc.Vc);
      HookeHysteresisParams hp{k1, k1 * pc.k2max_coef, k1 * pc.kc_coef, pc.phi_f};
      const double gn = hooke_damping(mstar, k1, pc.e);
      nr.fn_elastic = hooke_hysteresis_force(hp, Rstar, delta, h.plastic);
      nr.fn = nr.fn_elastic - gn * vn;  // §4: viscous damping on top
      nr.kt = k1;
      nr.gamma_t = pc.tdamp ? gn : 0.0;
      break;
    }
    case NormalModel::jkr: {
      if (delta < jkr_separation_overlap(Rstar, pc.Estar, pc.gamma_s)) return false;
      const double a = jkr_contact_radius(delta, Rstar, pc.Estar, pc.gamma_s);
      nr.fn_elastic = jkr_force(a, Rstar, pc.Estar, pc.gamma_s);
      // Damping and tangential stiffness as Hertz-Mindlin with sqrt(R* delta)
      // replaced by the JKR contact radius a (§7 "same as Hertz-Mindlin").
      const double Sn = 2.0 * pc.Estar * a, St = 8.0 * pc.Gstar * a;
      nr.fn = nr.fn_elastic - pc.damp * std::sqrt(Sn * mstar) * vn;
      nr.kt = St;
      nr.gamma_t = pc.tdamp ? pc.damp * std::sqrt(St * mstar) : 0.0;
      break;
    }
  }

  double fcoh = 0.0;
  if (cohesion != CohesionModel::none && delta > 0) {
    fcoh = cohesion_force(pc.kcoh,
                          cohesion_area(CohesionArea(int(cohesion) - 1), in.ri, in.rj, in.r, delta));
  }
  const double fn_seen = pc.treduce ? nr.fn + fcoh : nr.fn;  // §2 tangential_reduce
  const double fn_abs = std::abs(fn_seen);

  Vec3 ft;
  if (tangential == TangentialModel::history && nr.kt > 0) {
    ft = tangential_history(h.shear, vtr, n, dt, nr.kt, nr.gamma_t, pc.mu, fn_abs);
  }

  const Vec3 nxft = cross(n, ft);
  out.f = (nr.fn + fcoh) * n + ft;
  out.ti = (-ci) * nxft;
  out.tj = (-cj) * nxft;
  out.fn = nr.fn + fcoh;

  switch (rolling) {
    case RollingModel::none:
      break;
    case RollingModel::epsd2: {
      const Vec3 wr = wall ? ((in.ri - 0.5 * delta) / (in.ri - delta)) * in.wi : in.wi - in.wj;
      const Vec3 M = rolling_epsd2(h.roll, wr, n, dt, nr.kt, Rstar, pc.mu_r, fn_abs);
      out.ti -= M;
      out.tj += M;
      break;
    }
    case RollingModel::cdt: {
      const Vec3 wr = wall ? ((in.ri - 0.5 * delta) / (in.ri - delta)) * in.wi : in.wi - in.wj;
      const Vec3 M = rolling_cdt(wr, n, Rstar, pc.mu_r, nr.fn_elastic);
      out.ti -= M;
      out.tj += M;
      break;
    }
    case RollingModel::edem_standard:
      out.ti += rolling_edem_standard(in.wi, ci, pc.mu_r, std::abs(out.fn));
      if (!wall) out.tj += rolling_edem_standard(in.wj, cj, pc.mu_r, std::abs(out.fn));
      break;
  }
  return true;
}

inline bool compute_contact(const PairConst& pc, const ContactInput& in, double dt,
                            ContactHistory& h, ContactOutput& out) {
  return compute_contact_t<>(pc, in, dt, h, out);
}

}  // namespace biotill::dem
