// Triangle-mesh walls (contact-models.md §5): a sphere dropped on a
// triangulated floor rebounds as on the analytic plane wherever it lands
// (face, shared edge, diagonal edge, vertex of six triangles), with one
// contact; and the mesh torque is the sum of r x F over its contacts.
#include <cmath>
#include <cstdio>

#include "biotill/dem/timestep.hpp"
#include "setup.hpp"

namespace biotill::dem::validation {

namespace {
const double kR = 4e-3, kV = 1.0, kG = 9.81;

SimulationConfig drop_config() {
  SimulationConfig c;
  c.dt = hertz_contact_time(sphere_mass(kR), kR, effective_youngs(soil(), soil()), kV) / 2000;
  c.gravity = {0, 0, -kG};
  return c;
}

// Dropped from h0 = v^2/2g + 1 um (started 1 um above the floor at v), e = 0.5.
// Rebound height of the sphere's bottom above z = 0 from the state just after
// separation: z - R + vz^2 / 2g (free flight). mesh == false: the plane z = 0.
double rebound_height(bool mesh, Vec3 at, int* max_contacts) {
  ContactModelSpec s;
  s.restitution = 0.5;
  Simulation sim(soil_table(s), drop_config());
  if (mesh)
    sim.add_mesh(floor_mesh(0.02, 2, 0));
  else
    sim.add_plane({{0, 0, 0}, {0, 0, 1}, 0, {}});
  sim.add_sphere({at.x, at.y, kR + 1e-6}, kR, 0, {0, 0, -kV});
  const double vz = run_impact(sim, nullptr, max_contacts);
  return sim.particles().x[sim.index_of(0)].z - kR + vz * vz / (2 * kG);
}

// Triangles of the mesh that have 'node' as a vertex.
int triangles_at(const MeshWall& m, Vec3 node) {
  int n = 0;
  for (std::size_t t = 0; t < m.num_triangles(); ++t)
    for (int k : m.triangle(int(t)))
      if (norm(m.vertices()[k] - node) < 1e-12) ++n;
  return n;
}

std::vector<ValidationCheck> floor_rebound() {
  int mc = 0;
  const double ref = rebound_height(false, {}, &mc);
  // floor_mesh(0.02, 2): nodes at -0.02, 0, 0.02 m; diagonals along x = y.
  struct Spot {
    const char* name;
    Vec3 at;
  };
  const Spot spots[] = {{"face", {0.012, 0.004, 0}},
                        {"edge between squares", {0.0, 0.007, 0}},
                        {"diagonal edge", {0.01, 0.01, 0}},
                        {"vertex of 6 triangles", {0.0, 0.0, 0}}};
  std::vector<ValidationCheck> out;
  out.push_back(abs_check("triangles sharing the centre vertex", "-", triangles_at(floor_mesh(0.02, 2, 0), {}), 6, 0));
  for (const Spot& s : spots) {
    const double h = rebound_height(true, s.at, &mc);
    out.push_back(rel_check(std::string("rebound height, impact on ") + s.name, "m", h, ref, 0.005));
    out.push_back(abs_check(std::string("max contacts, impact on ") + s.name, "-", mc, 1, 0));
  }
  return out;
}

// Three spheres of different radii sliding and spinning on a 3 x 3 floor
// (friction on), the mesh's rotation point p away from the origin. With no
// pair contacts the force of the mesh on sphere i is f_i - m_i g, acting at
// its contact point c_i = (x_i, y_i, 0); so T_p = sum (c_i - p) x -(f_i - m_i g).
std::vector<ValidationCheck> torque() {
  ContactModelSpec s;
  s.restitution = 0.2;
  s.friction = 0.3;
  SimulationConfig c;
  c.dt = 2e-6;
  Simulation sim(soil_table(s), c);
  const Vec3 p{0.01, -0.02, 0};
  MeshWall f = floor_mesh(0.05, 3, 0);
  f.set_rotation(p, {0, 1, 0}, [](double) { return 0.0; });
  sim.add_mesh(std::move(f));
  const double Es = effective_youngs(soil(), soil());
  const Vec3 at[3] = {{0.02, 0.01, 0}, {-0.03, 0.005, 0}, {0.004, -0.035, 0}};
  const Vec3 vel[3] = {{0.2, 0.1, 0}, {-0.1, 0.15, 0}, {0.05, -0.2, 0}};
  const Vec3 spin[3] = {{0, 0, 30}, {10, 0, 0}, {0, -20, 5}};
  const double radii[3] = {4e-3, 3e-3, 5e-3};
  for (int k = 0; k < 3; ++k) {
    // Start at the static Hertz overlap so the spheres stay on the floor.
    const double d = std::pow(sphere_mass(radii[k]) * kG / (4.0 / 3 * Es * std::sqrt(radii[k])), 2.0 / 3);
    sim.add_sphere({at[k].x, at[k].y, radii[k] - d}, radii[k], 0, vel[k], spin[k]);
  }
  sim.run(3000);
  Vec3 tp{}, t0{}, ftot{};
  const Particles& P = sim.particles();
  for (int k = 0; k < 3; ++k) {
    const int i = sim.index_of(k);
    const Vec3 F = -(P.f[i] - P.mass[i] * c.gravity);  // on the mesh
    const Vec3 ci{P.x[i].x, P.x[i].y, 0};
    tp += cross(ci - p, F);
    t0 += cross(ci, F);
    ftot += F;
  }
  const Vec3 mp = sim.mesh(0).torque_about_pivot(), m0 = sim.mesh(0).torque_about({0, 0, 0});
  const double tol_p = 1e-9 * norm(tp), tol_0 = 1e-9 * norm(t0);
  return {abs_check("contacts (one per sphere)", "-", double(sim.num_contacts()), 3, 0),
          rel_check("mesh force z = -sum (f_i - m_i g)_z", "N", sim.mesh(0).force().z, ftot.z, 1e-9),
          abs_check("torque about p, x", "N m", mp.x, tp.x, tol_p),
          abs_check("torque about p, y", "N m", mp.y, tp.y, tol_p),
          abs_check("torque about p, z (friction)", "N m", mp.z, tp.z, tol_p),
          abs_check("torque about origin, x", "N m", m0.x, t0.x, tol_0),
          abs_check("torque about origin, y", "N m", m0.y, t0.y, tol_0),
          abs_check("torque about origin, z", "N m", m0.z, t0.z, tol_0)};
}
}  // namespace

std::vector<ValidationCase> mesh_cases() {
  return {
      {"mesh_floor_rebound",
       "sphere dropped (e = 0.5) on a triangulated floor at a face, two edges and a 6-triangle vertex: rebound height "
       "= analytic plane's within 0.5 %, one contact (§5)",
       floor_rebound},
      {"mesh_torque",
       "3 spheres sliding and spinning on a floor mesh: mesh torque about its rotation point and the origin = "
       "sum r x F over its contacts",
       torque},
  };
}

}  // namespace biotill::dem::validation
