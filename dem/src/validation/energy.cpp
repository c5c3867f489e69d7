// Energy conservation of velocity Verlet with elastic (e = 1), frictionless
// Hertz contacts: 18 spheres bouncing in a 3 cm box under gravity,
// total energy (kinetic + gravity + Hertz elastic) drifts < 1e-4 over 1e5 steps.
#include <cmath>
#include <random>

#include "setup.hpp"

namespace biotill::dem::validation {

namespace {
std::vector<ValidationCheck> drift() {
  ContactModelSpec s;
  s.restitution = 1.0;
  s.tangential = TangentialModel::none;
  SimulationConfig c;
  c.dt = 2e-6;
  Simulation sim(soil_table(s), c);
  const double L = 0.03, R = 3e-3;
  sim.add_box({0, 0, 0}, {L, L, L}, 0);
  std::mt19937 rng(7);  // fixed seed: the same run every time
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int l = 0; l < 2; ++l)
        sim.add_sphere({0.006 + 0.009 * i, 0.006 + 0.009 * j, 0.008 + 0.012 * l}, R * (1 + 0.1 * u(rng)), 0,
                       {0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)});
  sim.step();
  const double e0 = sim.kinetic_energy() + sim.potential_energy();
  long contacts = 0;  // contact-steps: the spheres really collided
  sim.add_observer(1, [&](const Simulation& s) { contacts += long(s.num_contacts()); });
  sim.run(100000);
  const double e1 = sim.kinetic_energy() + sim.potential_energy();
  return {abs_check("relative energy drift |E1 - E0| / E0 over 1e5 steps", "-", std::abs(e1 - e0) / e0, 0, 1e-4),
          abs_check("neighbour-list rebuilds (> 2: the spheres moved)", "-", double(sim.num_rebuilds() > 2), 1, 0),
          abs_check("steps with a contact (> 1000: they collided)", "-", double(contacts > 1000), 1, 0)};
}
}  // namespace

std::vector<ValidationCase> energy_cases() {
  return {{"energy_drift",
           "18 elastic frictionless spheres bouncing in a box with gravity, dt = 2 us: energy drift < 1e-4 over 1e5 steps",
           drift}};
}

}  // namespace biotill::dem::validation
