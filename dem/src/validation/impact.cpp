// Normal Hertz impacts without gravity at v = 1 m/s, dt = t_c/2000:
// contact duration vs the elastic Hertz time (contact-models.md §8) and
// rebound/approach speed vs the input restitution e (§1.2 damping),
// sphere-plane, sphere-sphere and sphere-mesh.
#include <cstdio>

#include "biotill/dem/timestep.hpp"
#include "setup.hpp"

namespace biotill::dem::validation {

namespace {
const double kR = 4e-3, kV = 1.0;

double estar() { return effective_youngs(soil(), soil()); }

Simulation impact_sim(double e, double mstar, double rstar) {
  ContactModelSpec s;
  s.restitution = e;
  SimulationConfig c;
  c.dt = hertz_contact_time(mstar, rstar, estar(), kV) / 2000;
  c.gravity = {0, 0, 0};
  return Simulation(soil_table(s), c);
}

struct Impact {
  double ratio, duration;
  int max_contacts;
};

// Sphere onto the plane z = 0.
Impact plane_impact(double e) {
  Simulation sim = impact_sim(e, sphere_mass(kR), kR);
  sim.add_plane({{0, 0, 0}, {0, 0, 1}, 0, {}});
  sim.add_sphere({0, 0, kR + 1e-6}, kR, 0, {0, 0, -kV});
  Impact r{};
  r.ratio = run_impact(sim, &r.duration, &r.max_contacts) / kV;
  return r;
}

// Two equal spheres head-on at relative speed kV: relative speed after / before.
Impact pair_impact(double e) {
  Simulation sim = impact_sim(e, sphere_mass(kR) / 2, kR / 2);
  sim.add_sphere({0, 0, kR + 5e-7}, kR, 0, {0, 0, -kV / 2});
  sim.add_sphere({0, 0, -kR - 5e-7}, kR, 0, {0, 0, kV / 2});
  Impact r{};
  run_impact(sim, &r.duration, &r.max_contacts);
  const auto& p = sim.particles();
  r.ratio = (p.v[sim.index_of(0)].z - p.v[sim.index_of(1)].z) / kV;
  return r;
}

// Sphere onto the face of a 2 x 2 triangulated floor.
Impact mesh_impact(double e) {
  Simulation sim = impact_sim(e, sphere_mass(kR), kR);
  sim.add_mesh(floor_mesh(0.02, 2, 0));
  sim.add_sphere({0.003, 0.002, kR + 1e-6}, kR, 0, {0, 0, -kV});
  Impact r{};
  r.ratio = run_impact(sim, &r.duration, &r.max_contacts) / kV;
  return r;
}

std::string e_label(double e, const char* what) {
  char b[64];
  std::snprintf(b, sizeof b, "e = %.1f %s", e, what);
  return b;
}

std::vector<ValidationCheck> restitution(Impact (*impact)(double), bool count_contacts) {
  std::vector<ValidationCheck> out;
  for (double e : {0.2, 0.5, 0.9}) {
    const Impact r = impact(e);
    out.push_back(rel_check(e_label(e, "rebound speed ratio"), "-", r.ratio, e, 0.01));
    if (count_contacts)
      out.push_back(abs_check(e_label(e, "max simultaneous contacts"), "-", r.max_contacts, 1, 0));
  }
  return out;
}

std::vector<ValidationCheck> durations() {
  const double m = sphere_mass(kR);
  const Impact w = plane_impact(1.0), p = pair_impact(1.0);
  return {rel_check("sphere-plane contact duration", "s", w.duration, hertz_contact_time(m, kR, estar(), kV), 0.01),
          rel_check("sphere-plane elastic rebound speed ratio", "-", w.ratio, 1.0, 1e-4),
          rel_check("sphere-sphere contact duration", "s", p.duration,
                    hertz_contact_time(m / 2, kR / 2, estar(), kV), 0.01),
          rel_check("sphere-sphere elastic rebound speed ratio", "-", p.ratio, 1.0, 1e-4)};
}
}  // namespace

std::vector<ValidationCase> impact_cases() {
  return {
      {"hertz_contact_duration",
       "elastic Hertz impact at 1 m/s, R = 4 mm: duration vs t_c = 2.868 (m*^2/(R* E*^2 v))^(1/5) (§8)", durations},
      {"restitution_sphere_plane", "sphere onto a plane at 1 m/s: rebound/impact speed = e (§1.2)",
       [] { return restitution(plane_impact, false); }},
      {"restitution_sphere_sphere", "two spheres head-on at 1 m/s relative: relative speed ratio = e (§1.2)",
       [] { return restitution(pair_impact, false); }},
      {"restitution_sphere_mesh", "sphere onto a triangulated floor's face: speed ratio = e, one contact (§1.2, §5)",
       [] { return restitution(mesh_impact, true); }},
  };
}

}  // namespace biotill::dem::validation
