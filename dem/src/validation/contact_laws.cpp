// Contact laws driven through the full contact kernel (compute_contact, as
// the engine calls it) along prescribed overlap paths, with the expected
// values typed from the papers' equations, not from the dem/ headers:
// JKR pull-off (seed 001 eq 5, contact-models.md §7), linear cohesion
// F = -k A (§2, §6.3) and the EDEM hysteretic spring (seed 004 eqs 2-5, §6.2).
#include <cmath>
#include <limits>

#include "biotill/dem/contact/jkr.hpp"
#include "biotill/dem/contact_kernel.hpp"
#include "setup.hpp"

namespace biotill::dem::validation {

namespace {
const double kR = 4e-3;

// Normal force (N, + repulsive) on sphere i of a resting pair (rj = 0: a
// wall) at overlap delta; NaN when the kernel reports no contact.
double normal_force(const ContactTable& t, ContactHistory& h, double ri, double rj, double delta) {
  const bool wall = rj <= 0;
  ContactInput in{{0, 0, 1}, delta, wall ? ri - delta : ri + rj - delta, ri, rj,
                  sphere_mass(ri), wall ? 0.0 : sphere_mass(rj), {}, {}, {}};
  ContactOutput o;
  if (!compute_contact(t.pair(0, 0), in, 1e-6, h, o)) return std::numeric_limits<double>::quiet_NaN();
  return o.fn;
}

// Two R = 4 mm spheres (R* = 2 mm), gamma = 0.5 J/m^2, seed 001 / §7.
// EDEM's a_c = [(9 pi gamma R*^2 / 2E*)(3/4 - 1/sqrt 2)]^(1/3) lies below the
// turning point of delta(a) (a_t^3 = pi gamma R*^2 / 4E*), i.e. on the
// unstable branch: the engine, which follows the stable branch, never has
// a = a_c. So the EDEM pull-off -1.5 pi gamma R* is checked as eq 5 (the
// engine's jkr_force) at a_c, and the quasi-static pull apart through the
// kernel (no velocity, no damping; the break point bisected to 1e-16 m) is
// checked against its own theory: release at delta_c with the stable-branch
// force there, and the curve minimum -3 pi gamma R* on the way.
std::vector<ValidationCheck> jkr() {
  ContactModelSpec s;
  s.normal = NormalModel::jkr;
  s.tangential = TangentialModel::none;
  s.surface_energy = 0.5;
  const ContactTable t = soil_table(s);
  const double g = s.surface_energy, Rs = kR / 2, Es = effective_youngs(soil(), soil());
  const double ac = std::cbrt(9 * M_PI * g * Rs * Rs / (2 * Es) * (0.75 - 1 / std::sqrt(2.0)));
  auto overlap = [&](double a) { return a * a / Rs - std::sqrt(4 * M_PI * g * a / Es); };
  auto eq5 = [&](double a) { return -4 * std::sqrt(M_PI * g * Es) * std::pow(a, 1.5) + 4 * Es * a * a * a / (3 * Rs); };
  const double dc = overlap(ac);
  // Stable-branch contact radius at delta_c: bisection above the turning point.
  double lo = std::cbrt(M_PI * g * Rs * Rs / (4 * Es)), hi = 1e-3;
  for (int it = 0; it < 200; ++it) ((overlap(0.5 * (lo + hi)) < dc) ? lo : hi) = 0.5 * (lo + hi);
  const double f_release = eq5(0.5 * (lo + hi));

  ContactHistory h;
  double fmin = 0, d = 5e-5, step = 1e-9, last = 0;
  while (step > 1e-16) {
    const double f = normal_force(t, h, kR, kR, d - step);
    if (std::isnan(f)) {
      step *= 0.5;  // broke: retry closer to the last point in contact
      continue;
    }
    d -= step;
    last = f;
    fmin = std::min(fmin, f);
  }
  const double fpo = -1.5 * M_PI * g * Rs;
  return {rel_check("EDEM pull-off: eq 5 (jkr_force) at a_c = -1.5 pi gamma R*", "N", jkr_force(ac, Rs, Es, g), fpo,
                    0.02),
          rel_check("pulled apart: overlap at release = delta_c", "m", d, dc, 1e-9),
          rel_check("pulled apart: force at release (eq 5, stable branch at delta_c)", "N", last,
                    f_release, 1e-6),
          rel_check("pulled apart: curve minimum (classical JKR -3 pi gamma R*, informational)", "N", fmin,
                    -3.0 * M_PI * g * Rs, 1e-4)};
}

// k = 10540 J/m^3, R_i = 4 mm on R_j = 3 mm and on a wall, overlap 0.1 mm.
// Cohesion = kernel force minus the undamped Hertz force 4/3 E* sqrt(R*) d^1.5.
std::vector<ValidationCheck> cohesion() {
  const double k = 10540, ri = kR, rj = 3e-3, d = 1e-4;
  const double Es = effective_youngs(soil(), soil());
  struct Conv {
    CohesionModel model;
    const char* name;
    double area_pp, area_wall;  // m^2
  };
  const double r = ri + rj - d, x = (r * r + ri * ri - rj * rj) / (2 * r);  // centre i to the lens plane
  const double Rs = ri * rj / (ri + rj);
  const Conv convs[] = {
      {CohesionModel::sjkr, "sjkr (lens circle)", M_PI * (ri * ri - x * x), M_PI * d * (2 * ri - d)},
      {CohesionModel::sjkr2, "sjkr2 (4 pi R* d, wall 2 pi R d)", 4 * M_PI * Rs * d, 2 * M_PI * ri * d},
      {CohesionModel::edem_linear_v1, "EDEM linear V1 (2 pi R_1 d)", 2 * M_PI * ri * d, 2 * M_PI * ri * d},
      {CohesionModel::edem_linear_v2, "EDEM linear V2 (pi R* d)", M_PI * Rs * d, M_PI * ri * d},
  };
  std::vector<ValidationCheck> out;
  for (const Conv& c : convs) {
    ContactModelSpec s;
    s.cohesion = c.model;
    s.cohesion_energy_density = k;
    s.tangential = TangentialModel::none;
    const ContactTable t = soil_table(s);
    ContactHistory h;
    const double hz_pp = 4.0 / 3 * Es * std::sqrt(Rs) * std::pow(d, 1.5);
    const double hz_w = 4.0 / 3 * Es * std::sqrt(ri) * std::pow(d, 1.5);
    out.push_back(rel_check(std::string(c.name) + " sphere-sphere force", "N",
                            normal_force(t, h, ri, rj, d) - hz_pp, -k * c.area_pp, 1e-9));
    out.push_back(rel_check(std::string(c.name) + " sphere-wall force", "N", normal_force(t, h, ri, 0, d) - hz_w,
                            -k * c.area_wall, 1e-9));
  }
  return out;
}

// Least-squares line F = a + b delta through points; returns {b, -a/b}.
struct Line {
  double slope, zero;  // N/m, m (overlap where F = 0)
};
Line fit(const std::vector<double>& d, const std::vector<double>& f) {
  double sd = 0, sf = 0, sdd = 0, sdf = 0;
  const double n = double(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    sd += d[i];
    sf += f[i];
    sdd += d[i] * d[i];
    sdf += d[i] * f[i];
  }
  const double b = (n * sdf - sd * sf) / (n * sdd - sd * sd), a = (sf - b * sd) / n;
  return {b, -a / b};
}

// Seed 004: K1 = 5 R* min(Y) (eq 3), K2 = K1/e^2 (eq 4); loading on K1,
// unloading and reloading on K2 through delta_0 = delta_max (1 - K1/K2)
// (eq 5), no force at or below delta_0 (eq 2), delta_0 following the overlap
// down when it is unloaded below it (eq 5, third case). R* = 2 mm, Y = 70 kPa,
// e = 0.5; path in steps of 0.1 um: load to 0.1 mm, unload to 80 um (above
// delta_0), reload to 0.15 mm, unload to 0.1 mm (below the new delta_0),
// reload to 0.11 mm.
std::vector<ValidationCheck> hysteretic() {
  ContactModelSpec s;
  s.normal = NormalModel::hysteretic_spring;
  s.tangential = TangentialModel::none;
  s.restitution = 0.5;
  const ContactTable t = soil_table(s);
  const double K1 = 5 * (kR / 2) * soil().yield_strength, K2 = K1 / (0.5 * 0.5);
  const double step = 1e-7;
  ContactHistory h;
  struct Leg {
    std::vector<double> d, f;  // points with F > 0
    double zero_force_max = 0;  // N, largest |F| where F <= 0
  };
  // Overlaps from a (excluded) to b in steps; every point goes through the
  // kernel (the history evolves) but only lo < delta < hi are recorded.
  auto leg = [&](double a, double b, double lo = 0, double hi = 1) {
    Leg l;
    const int n = int(std::lround(std::abs(b - a) / step));
    for (int k = 1; k <= n; ++k) {
      const double d = a + (b - a) * k / n;
      const double f = normal_force(t, h, kR, kR, d);
      if (d <= lo || d >= hi) continue;
      if (f > 0) {
        l.d.push_back(d);
        l.f.push_back(f);
      } else {
        l.zero_force_max = std::max(l.zero_force_max, std::abs(f));
      }
    }
    return l;
  };
  const double d1 = 1e-4, du = 8e-5, d2 = 1.5e-4, du2 = 1e-4, d3 = 1.1e-4;
  const Leg load = leg(0, d1), unload = leg(d1, du);
  // Reload: on K2 up to the old maximum d1, on K1 beyond (the corner point left out).
  const Leg reload = leg(du, d1 - step / 2), beyond = leg(d1 - step / 2, d2, d1 + step / 2);
  const Leg unload2 = leg(d2, du2), reload2 = leg(du2, d3);
  const Line L = fit(load.d, load.f), U = fit(unload.d, unload.f), R = fit(reload.d, reload.f),
             B = fit(beyond.d, beyond.f), U2 = fit(unload2.d, unload2.f), R2 = fit(reload2.d, reload2.f);
  return {rel_check("loading slope K1 = 5 R* Y (eq 3)", "N/m", L.slope, K1, 1e-9),
          rel_check("unloading slope K2 = K1/e^2 (eq 4)", "N/m", U.slope, K2, 1e-9),
          rel_check("residual overlap after 0.1 mm, d_max (1 - K1/K2) (eq 5)", "m", U.zero, d1 * (1 - K1 / K2), 1e-9),
          rel_check("reloading slope below the old maximum", "N/m", R.slope, K2, 1e-9),
          rel_check("reloading force at the old maximum = K1 d_max", "N", R.slope * (d1 - R.zero), K1 * d1, 1e-9),
          rel_check("loading slope beyond the old maximum", "N/m", B.slope, K1, 1e-9),
          abs_check("loading line beyond the old maximum passes through 0", "m", B.zero, 0, 1e-15),
          rel_check("residual overlap after 0.15 mm (eq 5)", "m", U2.zero, d2 * (1 - K1 / K2), 1e-9),
          abs_check("force at and below the residual overlap (eq 2)", "N", unload2.zero_force_max, 0, 0),
          rel_check("residual overlap after unloading below it to 0.1 mm (eq 5)", "m", R2.zero, du2, 1e-9),
          rel_check("reloading slope from there", "N/m", R2.slope, K2, 1e-9)};
}
}  // namespace

std::vector<ValidationCase> contact_law_cases() {
  return {
      {"jkr_pulloff",
       "JKR V1 (seed 001 eq 5, §7), R* = 2 mm, gamma = 0.5 J/m^2: EDEM pull-off -1.5 pi gamma R* at a_c; quasi-static pull "
       "apart through the kernel: release at delta_c, curve minimum -3 pi gamma R*",
       jkr},
      {"linear_cohesion",
       "linear cohesion in the kernel, k = 10540 J/m^3, 0.1 mm overlap, pp and wall: F = -k A for each area convention",
       cohesion},
      {"hysteretic_spring",
       "EDEM hysteretic spring load-unload-reload (seed 004 eqs 2-5), R* = 2 mm, Y = 70 kPa, e = 0.5: slopes and "
       "residual overlaps",
       hysteretic},
  };
}

}  // namespace biotill::dem::validation
