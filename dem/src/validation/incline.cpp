// A sphere on an incline (gravity tilted by theta over the plane z = 0),
// released at rest at its static Hertz overlap. Theory for a solid sphere
// (I = 2/5 m R^2): it rolls without slip (v = omega R) at a = 5/7 g sin(theta)
// while tan(theta) < 7/2 mu, and slides above with a = g (sin - mu cos) while
// its spin grows at 5/2 mu g cos / R, i.e. omega R / v = 5/2 mu / (tan - mu).
// Rolling resistance mu_r (epsd2, cdt, §3) holds it for tan(theta) < mu_r
// and lets it roll at 5/7 g (sin - mu_r cos) above.
#include <cmath>
#include <cstdio>

#include "setup.hpp"

namespace biotill::dem::validation {

namespace {
const double kR = 4e-3, kG = 9.81;

struct Slope {
  double accel;       // m/s^2, mean along the slope over [0.02 s, 0.07 s]
  double spin_ratio;  // omega_y R / v_x at the end
};

Slope run_slope(const ContactModelSpec& s, double theta) {
  SimulationConfig c;
  c.dt = 2e-6;
  c.gravity = {kG * std::sin(theta), 0, -kG * std::cos(theta)};
  Simulation sim(soil_table(s), c);
  sim.add_plane({{0, 0, 0}, {0, 0, 1}, 0, {}});
  const double Es = effective_youngs(soil(), soil());
  const double d = std::pow(sphere_mass(kR) * kG * std::cos(theta) / (4.0 / 3 * Es * std::sqrt(kR)), 2.0 / 3);
  sim.add_sphere({0, 0, kR - d}, kR, 0);  // no bounce at the start
  sim.run(10000);                         // 0.02 s: the tangential spring settles
  const Particles& p = sim.particles();
  const double x0 = p.x[0].x, v0 = p.v[0].x, T = 0.05;
  sim.run(long(T / c.dt + 0.5));
  return {2 * (p.x[0].x - x0 - v0 * T) / (T * T), p.w[0].y * kR / p.v[0].x};
}

ContactModelSpec spec(double mu) {
  ContactModelSpec s;
  s.friction = mu;
  s.restitution = 0.3;
  return s;
}

std::string label(const char* what, double tan_theta) {
  char b[96];
  std::snprintf(b, sizeof b, "%s, tan(theta) = %.3f", what, tan_theta);
  return b;
}

// mu = 0.2: the no-slip limit is tan(theta) = 0.7; one slope 15 % below, one 15 % above.
std::vector<ValidationCheck> friction_angle() {
  const double mu = 0.2, limit = 3.5 * mu, t_roll = 0.85 * limit, t_slide = 1.15 * limit;
  const double th_r = std::atan(t_roll), th_s = std::atan(t_slide);
  const Slope r = run_slope(spec(mu), th_r), s = run_slope(spec(mu), th_s);
  return {rel_check(label("rolling: a = 5/7 g sin", t_roll), "m/s^2", r.accel, 5.0 / 7 * kG * std::sin(th_r), 0.02),
          rel_check(label("rolling: omega R / v = 1", t_roll), "-", r.spin_ratio, 1.0, 0.01),
          rel_check(label("sliding: a = g (sin - mu cos)", t_slide), "m/s^2", s.accel,
                    kG * (std::sin(th_s) - mu * std::cos(th_s)), 0.02),
          rel_check(label("sliding: omega R / v = 5/2 mu / (tan - mu)", t_slide), "-", s.spin_ratio,
                    2.5 * mu / (t_slide - mu), 0.02)};
}

// mu = 0.8 (no sliding), mu_r = 0.3: held at tan = 0.2, rolls at tan = 0.5.
std::vector<ValidationCheck> rolling_resistance(RollingModel model) {
  ContactModelSpec s = spec(0.8);
  s.rolling = model;
  s.rolling_friction = 0.3;
  const double held = std::atan(0.2), rolls = std::atan(0.5);
  std::vector<ValidationCheck> out;
  out.push_back(abs_check(label("held: a = 0 (tolerance 0.002 g)", 0.2), "m/s^2", run_slope(s, held).accel, 0.0,
                            0.002 * kG));
  out.push_back(rel_check(label("rolls: a = 5/7 g (sin - mu_r cos)", 0.5), "m/s^2", run_slope(s, rolls).accel,
                          5.0 / 7 * kG * (std::sin(rolls) - 0.3 * std::cos(rolls)), 0.03));
  return out;
}
}  // namespace

std::vector<ValidationCase> incline_cases() {
  return {
      {"incline_friction_angle",
       "sphere on a plane tilted 15 % below and above the no-slip limit tan = 7/2 mu (mu = 0.2): rolls at 5/7 g sin, "
       "slides at g (sin - mu cos)",
       friction_angle},
      {"incline_rolling_epsd2", "epsd2 rolling resistance mu_r = 0.3: held at tan = 0.2, rolls at 5/7 g (sin - mu_r cos) at tan = 0.5",
       [] { return rolling_resistance(RollingModel::epsd2); }},
      {"incline_rolling_cdt", "cdt rolling resistance mu_r = 0.3: rolls at 5/7 g (sin - mu_r cos) at tan = 0.5",
       [] { return rolling_resistance(RollingModel::cdt); }},
  };
}

}  // namespace biotill::dem::validation
