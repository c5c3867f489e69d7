// Rigid clumps. (1) A dumbbell lying along an incline cannot roll: it sticks
// for tan(theta) < mu and slides with a = g (sin - mu cos) above.
// (2) An asymmetric triple clump tumbling in free flight keeps its angular
// momentum and rotational energy (torque-free Euler motion), and two clumps
// colliding with damping, friction and rolling friction conserve total
// linear and angular momentum.
#include <cmath>
#include <cstdio>

#include "biotill/dem/clump.hpp"
#include "setup.hpp"

namespace biotill::dem::validation {

namespace {
const double kG = 9.81;

ClumpTemplate dumbbell() { return {"dumbbell", {{{-4e-3, 0, 0}, 4e-3}, {{4e-3, 0, 0}, 4e-3}}, 0}; }
ClumpTemplate triple() {
  return {"triple", {{{0, 0, 0}, 4e-3}, {{5e-3, 1e-3, 0}, 3e-3}, {{-2e-3, 4.5e-3, 1e-3}, 3.5e-3}}, 0};
}

struct SlopeRun {
  double accel, displacement;
};

SlopeRun dumbbell_on_slope(double mu, double theta) {
  SimulationConfig c;
  c.dt = 2e-6;
  c.gravity = {kG * std::sin(theta), 0, -kG * std::cos(theta)};
  ContactModelSpec s;
  s.friction = mu;
  s.restitution = 0.3;
  Simulation sim(soil_table(s), c);
  sim.add_plane({{0, 0, 0}, {0, 0, 1}, 0, {}});
  const int t = sim.add_clump_template(dumbbell());
  const double r = 4e-3, m = 2 * sphere_mass(r);
  const double Es = effective_youngs(soil(), soil());
  const double d = std::pow(0.5 * m * kG * std::cos(theta) / (4.0 / 3 * Es * std::sqrt(r)), 2.0 / 3);
  // The body x axis is the dumbbell axis (smallest moment); keep it along the slope.
  sim.add_clump(t, {0, 0, r - d});
  sim.run(10000);
  const double x0 = sim.clumps().x[0].x, v0 = sim.clumps().v[0].x, T = 0.04;
  sim.run(long(T / c.dt + 0.5));
  const double x1 = sim.clumps().x[0].x;
  return {2 * (x1 - x0 - v0 * T) / (T * T), x1};
}

std::vector<ValidationCheck> stick_slide() {
  const double mu = 0.4, th_stick = std::atan(0.8 * mu), th_slide = std::atan(1.25 * mu);
  const SlopeRun a = dumbbell_on_slope(mu, th_stick), b = dumbbell_on_slope(mu, th_slide);
  char l1[96], l2[96];
  std::snprintf(l1, sizeof l1, "sticks: acceleration, tan(theta) = %.2f < mu = %.2f", 0.8 * mu, mu);
  std::snprintf(l2, sizeof l2, "slides: a = g (sin - mu cos), tan(theta) = %.2f", 1.25 * mu);
  return {abs_check(l1, "m/s^2", a.accel, 0.0, 1e-3 * kG),
          abs_check("sticks: displacement (elastic creep only)", "m", a.displacement, 0.0, 1e-5),
          rel_check(l2, "m/s^2", b.accel, kG * (std::sin(th_slide) - mu * std::cos(th_slide)), 0.01)};
}

std::vector<ValidationCheck> free_flight() {
  SimulationConfig c;
  c.dt = 1e-5;
  c.gravity = {0, 0, 0};
  ContactModelSpec s;
  s.restitution = 1.0;
  s.tangential = TangentialModel::none;
  Simulation sim(soil_table(s), c);
  // Asymmetric body: L and energy are the invariants of torque-free motion.
  const int t3 = sim.add_clump_template(triple());
  sim.add_clump(t3, {0, 0, 0}, rotation_quat({0.3, -0.2, 0.5}), {0.1, 0, 0}, {40, -25, 60});
  // Symmetric top (dumbbell, I_1 < I_2 = I_3), far away: its axis precesses
  // about L at Omega = |L| / I_2 (torque-free symmetric top).
  const int t2 = sim.add_clump_template(dumbbell());
  sim.add_clump(t2, {1, 0, 0}, rotation_quat({0.4, 0.1, 0}), {}, {30, 20, -10});
  const Vec3 L0 = sim.clumps().L[0];
  const double E0 = sim.kinetic_energy();
  const ClumpBodies& b = sim.clumps();
  const Vec3 Lt = b.L[1], lhat = (1.0 / norm(Lt)) * Lt;
  const double I2 = 1.0 / b.inv_inertia[1].y;
  auto axis_perp = [&] {
    const Vec3 a = rotate(b.q[1], {1, 0, 0});
    return a - dot(a, lhat) * lhat;
  };
  Vec3 prev = axis_perp();
  double swept = 0;
  const int steps = 20000;
  for (int k = 0; k < steps; ++k) {
    sim.step();
    const Vec3 cur = axis_perp();
    swept += std::atan2(dot(cross(prev, cur), lhat), dot(prev, cur));
    prev = cur;
  }
  const Vec3 L1 = b.L[0];
  return {abs_check("free flight: |L - L0| / |L0|", "-", norm(L1 - L0) / norm(L0), 0.0, 1e-14),
          rel_check("free flight: kinetic energy of both bodies", "J", sim.kinetic_energy(), E0, 1e-6),
          rel_check("symmetric top: precession angle of the axis about L = |L| t / I_2", "rad", swept,
                    norm(Lt) / I2 * steps * c.dt, 1e-4)};
}

std::vector<ValidationCheck> collision() {
  SimulationConfig c;
  c.dt = 2e-6;
  c.gravity = {0, 0, 0};
  ContactModelSpec s;
  s.restitution = 0.4;
  s.friction = 0.6;
  s.rolling = RollingModel::epsd2;
  s.rolling_friction = 0.2;
  Simulation sim(soil_table(s), c);
  const int t = sim.add_clump_template(triple());
  sim.add_clump(t, {-12e-3, 0, 0}, rotation_quat({0.1, 0.7, 0}), {1.0, 0.05, 0}, {0, 0, 30});
  sim.add_clump(t, {12e-3, 2e-3, 1e-3}, rotation_quat({-0.4, 0, 0.9}), {-1.0, 0, 0.02}, {10, 0, 0});
  auto momenta = [&](Vec3& P, Vec3& L) {
    const ClumpBodies& b = sim.clumps();
    P = {};
    L = {};
    for (std::size_t k = 0; k < b.size(); ++k) {
      P += b.mass[k] * b.v[k];
      L += cross(b.x[k], b.mass[k] * b.v[k]) + b.L[k];
    }
  };
  Vec3 P0, L0, P1, L1;
  momenta(P0, L0);
  const double E0 = sim.kinetic_energy();
  sim.run(15000);
  momenta(P1, L1);
  // The collision is real: damping took energy (reported, not a tolerance).
  return {abs_check("collision: |P - P0| / |P0|", "-", norm(P1 - P0) / norm(P0), 0.0, 1e-10),
          abs_check("collision: |L - L0| / |L0| (about the origin)", "-", norm(L1 - L0) / norm(L0), 0.0, 1e-9),
          rel_check("collision: kinetic energy left E/E0 (dissipated by damping, <= 0.95)", "-",
                    std::max(sim.kinetic_energy() / E0, 0.95), 0.95, 1e-12)};
}
}  // namespace

std::vector<ValidationCase> clump_cases() {
  return {{"clump_incline", "dumbbell clump along a slope sticks below and slides above the friction angle",
           stick_slide},
          {"clump_free_flight", "torque-free clumps: invariants conserved, symmetric-top precession rate", free_flight},
          {"clump_collision", "two clumps collide: linear and angular momentum conserved", collision}};
}

}  // namespace biotill::dem::validation
