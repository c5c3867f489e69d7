// Hertz impacts beyond the validation cases (durations and restitution are
// the validation cases hertz_contact_duration and restitution_*, run by
// test_validation.cpp): the damped contact lasts longer than the elastic one.
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace dem_test;

namespace {
const double R = 4e-3, V = 1.0;
double mass() { return 2600 * 4.0 / 3 * M_PI * R * R * R; }
double estar() { return effective_youngs(soil(), soil()); }

SimulationConfig config(double dt) {
  SimulationConfig c;
  c.dt = dt;
  c.gravity = {0, 0, 0};
  return c;
}
double dt_for(double mstar, double rstar) {
  return hertz_contact_time(mstar, rstar, estar(), V) / 2000;
}

double wall_rebound(double e, double* duration = nullptr) {
  ContactModelSpec s;
  s.restitution = e;
  Simulation sim(table(s), config(dt_for(mass(), R)));
  sim.add_plane({{0, 0, 0}, {0, 0, 1}, 0, {}});
  sim.add_sphere({0, 0, R + 1e-6}, R, 0, {0, 0, -V});
  int mc = 0;
  const double r = rebound(sim, V, &mc, duration);
  EXPECT_EQ(mc, 1);
  return r;
}

}  // namespace

TEST(DemImpact, DampedContactIsLongerThanElastic) {
  double t_el = 0, t_d = 0;
  wall_rebound(1.0, &t_el);
  wall_rebound(0.5, &t_d);
  EXPECT_GT(t_d, t_el * 1.05);  // the damped Hertz contact lasts longer (Tsuji model)
}
