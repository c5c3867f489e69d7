#include "biotill/dem/repose_case.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <unordered_map>

#include "biotill/common/atomic_write.hpp"
#include "biotill/common/error.hpp"
#include "biotill/dem/contact_table.hpp"
#include "biotill/dem/mesh_wall.hpp"
#include "biotill/dem/simulation.hpp"
#include "biotill/dem/timestep.hpp"

namespace biotill::dem {

namespace {
const double kG = 9.81;

// Portable uniform [0, 1): mt19937_64 is specified bit for bit, the
// std distributions are not.
double uniform(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

void check(bool ok, const std::string& field, double v, const std::string& what) {
  if (!ok) throw InputError("heap case: " + field + " = " + std::to_string(v) + " " + what);
}

void validate_case(const HeapCase& c) {
  check(c.n >= 1, "n", c.n, "must be >= 1");
  check(c.radius > 0, "radius", c.radius, "must be > 0 m");
  check(c.radius_spread >= 0 && c.radius_spread < 0.5, "radius_spread", c.radius_spread, "must be in [0, 0.5)");
  validate(c.particle);
  validate(c.floor);
  check(c.restitution > 0.05 && c.restitution <= 1, "restitution", c.restitution, "must be in (0.05, 1] (LIGGGHTS range)");
  check(c.friction >= 0, "friction", c.friction, "must be >= 0");
  check(c.rolling_friction >= 0, "rolling_friction", c.rolling_friction, "must be >= 0");
  check(c.floor_friction >= 0, "floor_friction", c.floor_friction, "must be >= 0");
  check(c.floor_rolling_friction >= 0, "floor_rolling_friction", c.floor_rolling_friction, "must be >= 0");
  check(c.wall_friction >= 0, "wall_friction", c.wall_friction, "must be >= 0");
  check(c.wall_rolling_friction >= 0, "wall_rolling_friction", c.wall_rolling_friction, "must be >= 0");
  check(c.cylinder_segments >= 8, "cylinder_segments", c.cylinder_segments, "must be >= 8");
  check(c.settle_time >= 0, "settle_time", c.settle_time, "must be >= 0 s");
  check(c.lift_speed > 0, "lift_speed", c.lift_speed, "must be > 0 m/s");
  check(c.cohesion >= 0, "cohesion", c.cohesion, "must be >= 0 J/m^3");
  check(c.column_radius > 3 * c.radius * (1 + c.radius_spread), "column_radius", c.column_radius,
        "must exceed 1.5 sphere diameters");
  check(c.solid_fraction > 0 && c.solid_fraction <= 0.35, "solid_fraction", c.solid_fraction,
        "must be in (0, 0.35] (random insertion)");
  check(c.dt_fraction > 0 && c.dt_fraction <= 1, "dt_fraction", c.dt_fraction, "must be in (0, 1]");
  check(c.duration > 0, "duration", c.duration, "must be > 0 s");
}

ContactModelSpec spec(const HeapCase& c, double mu, double mur) {
  ContactModelSpec s;
  s.normal = NormalModel::hertz;
  s.tangential = TangentialModel::history;
  s.rolling = RollingModel::epsd2;
  s.cohesion = c.cohesion > 0 ? CohesionModel::sjkr : CohesionModel::none;
  s.cohesion_energy_density = c.cohesion;
  s.restitution = c.restitution;
  s.friction = mu;
  s.rolling_friction = mur;
  return s;  // tangential_damping on, tangential_reduce off: the LIGGGHTS defaults
}

std::string num(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}
}  // namespace

HeapInitial heap_initial(const HeapCase& c) {
  validate_case(c);
  HeapInitial in;
  std::mt19937_64 rng(c.seed);
  const double rmax = c.radius * (1 + c.radius_spread), rmin = c.radius * (1 - c.radius_spread);
  in.radius.resize(c.n);
  double vol = 0;
  for (int i = 0; i < c.n; ++i) {
    in.radius[i] = c.radius * (1 + c.radius_spread * (2 * uniform(rng) - 1));
    vol += 4.0 / 3 * M_PI * std::pow(in.radius[i], 3);
  }
  const double Rc = c.column_radius;
  const double Rin = Rc * std::cos(M_PI / c.cylinder_segments);  // facets are chords
  const double H = vol / (c.solid_fraction * M_PI * Rc * Rc);
  const double z_lo = 1.1 * rmax;  // clear of the floor
  in.column_height = z_lo + H + rmax;
  // Random sequential insertion with a cell grid of size 2 rmax.
  const double cell = 2 * rmax;
  const int nx = int(2 * Rc / cell) + 1, nz = int(H / cell) + 1;
  std::vector<std::vector<int>> grid(std::size_t(nx) * nx * nz);
  auto cell_of = [&](Vec3 p, int& i, int& j, int& k) {
    i = std::clamp(int((p.x + Rc) / cell), 0, nx - 1);
    j = std::clamp(int((p.y + Rc) / cell), 0, nx - 1);
    k = std::clamp(int((p.z - z_lo) / cell), 0, nz - 1);
  };
  in.x.resize(c.n);
  const long max_tries = 2000L * c.n;
  long tries = 0;
  for (int s = 0; s < c.n; ++s) {
    const double r = in.radius[s];
    for (;;) {
      if (++tries > max_tries)
        throw InputError("heap case: could not place " + std::to_string(c.n) + " spheres at solid_fraction " +
                         std::to_string(c.solid_fraction) + "; lower it");
      const double rho = (Rin - 1.05 * r) * std::sqrt(uniform(rng)), phi = 2 * M_PI * uniform(rng);
      const Vec3 p{rho * std::cos(phi), rho * std::sin(phi), z_lo + H * uniform(rng)};
      int ci, cj, ck;
      cell_of(p, ci, cj, ck);
      bool ok = true;
      for (int k = std::max(0, ck - 1); ok && k <= std::min(nz - 1, ck + 1); ++k)
        for (int j = std::max(0, cj - 1); ok && j <= std::min(nx - 1, cj + 1); ++j)
          for (int i = std::max(0, ci - 1); ok && i <= std::min(nx - 1, ci + 1); ++i)
            for (int q : grid[(std::size_t(k) * nx + j) * nx + i]) {
              const double dmin = r + in.radius[q];
              if (norm2(p - in.x[q]) < dmin * dmin) {
                ok = false;
                break;
              }
            }
      if (!ok) continue;
      in.x[s] = p;
      grid[(std::size_t(ck) * nx + cj) * nx + ci].push_back(s);
      break;
    }
  }
  in.dt = rayleigh_time_step(rmin, c.particle.density, c.particle.youngs_modulus, c.particle.poisson_ratio,
                             c.dt_fraction);
  in.steps = std::max(1L, std::lround(c.duration / in.dt));
  in.settle_steps = std::lround(c.settle_time / in.dt);
  in.cylinder_height = in.column_height + 2 * rmax;
  in.lift_steps = std::max(1L, std::lround(in.cylinder_height / c.lift_speed / in.dt));
  if (in.settle_steps + in.lift_steps > in.steps)
    throw InputError("heap case: duration = " + std::to_string(c.duration) + " s is shorter than settle_time + lift (" +
                     std::to_string((in.settle_steps + in.lift_steps) * in.dt) + " s)");
  // Open tube of radius Rc (vertices on the circle), z in [0, height].
  const int m = c.cylinder_segments;
  for (int k = 0; k < m; ++k) {
    const double a = 2 * M_PI * k / m;
    in.cyl_vertices.push_back({Rc * std::cos(a), Rc * std::sin(a), 0.0});
    in.cyl_vertices.push_back({Rc * std::cos(a), Rc * std::sin(a), in.cylinder_height});
  }
  for (int k = 0; k < m; ++k) {
    const int b0 = 2 * k, t0 = 2 * k + 1, b1 = 2 * ((k + 1) % m), t1 = b1 + 1;
    in.cyl_triangles.push_back({b0, b1, t1});
    in.cyl_triangles.push_back({b0, t1, t0});
  }
  return in;
}

HeapResult run_heap(const HeapCase& c, const std::function<void(double, double)>& progress) {
  const HeapInitial in = heap_initial(c);
  Material wall = c.floor;
  wall.name = "cylinder";
  ContactTable table({c.particle, c.floor, wall}, spec(c, c.friction, c.rolling_friction));
  table.set(0, 1, spec(c, c.floor_friction, c.floor_rolling_friction));
  table.set(1, 1, spec(c, c.floor_friction, c.floor_rolling_friction));
  table.set(0, 2, spec(c, c.wall_friction, c.wall_rolling_friction));
  SimulationConfig cfg;
  cfg.dt = in.dt;
  cfg.gravity = {0, 0, -kG};
  cfg.threads = c.threads;
  Simulation sim(std::move(table), cfg);
  for (int i = 0; i < c.n; ++i) sim.add_sphere(in.x[i], in.radius[i], 0);
  sim.add_plane({{0, 0, 0}, {0, 0, 1}, 1, {}});
  MeshWall cyl(in.cyl_vertices, in.cyl_triangles, 2);
  // Lift during steps [settle, settle + lift): the mesh takes its rate at the
  // step midpoint, as LIGGGHTS' fix move/mesh between two run commands.
  const double t0 = in.settle_steps * in.dt, t1 = (in.settle_steps + in.lift_steps) * in.dt, v = c.lift_speed;
  cyl.set_translation([t0, t1, v](double t) { return t >= t0 && t < t1 ? Vec3{0, 0, v} : Vec3{}; });
  sim.add_mesh(std::move(cyl));
  if (progress) {
    const long every = std::max(1L, std::lround(0.05 / in.dt));
    sim.add_observer(every, [&](const Simulation& s) { progress(s.time(), s.kinetic_energy()); });
  }
  sim.run(in.steps);

  HeapResult res;
  res.dt = in.dt;
  res.steps = in.steps;
  const Particles& p = sim.particles();
  res.x.resize(p.size());
  res.radius.resize(p.size());
  double weight = 0, dmean = 0, ket = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {  // back in id order
    res.x[p.id[k]] = p.x[k];
    res.radius[p.id[k]] = p.radius[k];
    weight += p.mass[k] * kG;
    ket += 0.5 * p.mass[k] * norm2(p.v[k]);
    dmean += 2 * p.radius[k];
  }
  dmean /= double(p.size());
  res.kinetic_energy = sim.kinetic_energy();
  res.translational_ke = ket;
  res.ke_per_weight = ket / (weight * dmean);
  res.angle = heap_angle(res.x, res.radius, 0.0);
  return res;
}

void write_liggghts_case(const HeapCase& c, const std::filesystem::path& dir) {
  const HeapInitial in = heap_initial(c);
  const double rmax = c.radius * (1 + c.radius_spread), rmin = c.radius * (1 - c.radius_spread);
  // Box: fixed boundaries; spheres that leave it are dropped (thermo_modify
  // lost ignore) and are outside any heap anyway. Kept small because
  // LIGGGHTS clears every bin at each neighbour rebuild; tall enough for the
  // lifted cylinder (top at 2 x its height).
  const double L = std::max(0.15, 5 * c.column_radius);
  std::ostringstream d;
  d << "LIGGGHTS data file: biotill poured heap, seed " << c.seed << " (SI units)\n\n"
    << c.n << " atoms\n3 atom types\n\n"
    << num(-L) << " " << num(L) << " xlo xhi\n"
    << num(-L) << " " << num(L) << " ylo yhi\n"
    << num(-2 * rmax) << " " << num(2 * in.cylinder_height + 0.02) << " zlo zhi\n\nAtoms\n\n";
  // atom_style granular: id type diameter density x y z
  for (int i = 0; i < c.n; ++i)
    d << i + 1 << " 1 " << num(2 * in.radius[i]) << " " << num(c.particle.density) << " " << num(in.x[i].x) << " "
      << num(in.x[i].y) << " " << num(in.x[i].z) << "\n";

  std::ostringstream stl;
  stl << "solid cylinder\n";
  for (const auto& t : in.cyl_triangles) {
    const Vec3 A = in.cyl_vertices[t[0]], B = in.cyl_vertices[t[1]], C = in.cyl_vertices[t[2]];
    Vec3 nrm = cross(B - A, C - A);
    nrm = (1.0 / norm(nrm)) * nrm;
    stl << " facet normal " << num(nrm.x) << " " << num(nrm.y) << " " << num(nrm.z) << "\n  outer loop\n";
    for (const Vec3& v : {A, B, C}) stl << "   vertex " << num(v.x) << " " << num(v.y) << " " << num(v.z) << "\n";
    stl << "  endloop\n endfacet\n";
  }
  stl << "endsolid cylinder\n";

  const std::string model = std::string("model hertz tangential history") +
                            (c.cohesion > 0 ? " cohesion sjkr" : "") + " rolling_friction epsd2";
  // Type-pair matrices (row-major 3 x 3): 1 sphere, 2 floor, 3 cylinder;
  // pairs without spheres never touch and take the floor values.
  auto pair = [&](double pp, double pf, double pw, double ff) {
    return "peratomtypepair 3 " + num(pp) + " " + num(pf) + " " + num(pw) + " " + num(pf) + " " + num(ff) + " " +
           num(ff) + " " + num(pw) + " " + num(ff) + " " + num(ff);
  };
  const double e = c.restitution;
  std::ostringstream s;
  s << "# biotill poured heap (lifted cylinder) vs LIGGGHTS 3.8: written by biotill (dem/src/repose_case.cpp).\n"
    << "# " << c.n << " spheres r = " << num(c.radius) << " m +- " << num(c.radius_spread * 100)
    << " %, cylinder radius " << num(c.column_radius) << " m, floor plane z = 0 (type 2), cylinder type 3\n"
    << "atom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
    << "communicate single vel yes\nunits si\nprocessors 1 1 1\n"
    << "read_data heap.data\n"
    << "neighbor " << num(0.2 * rmin) << " bin\nneigh_modify delay 0\n"
    << "fix m1 all property/global youngsModulus peratomtype " << num(c.particle.youngs_modulus) << " "
    << num(c.floor.youngs_modulus) << " " << num(c.floor.youngs_modulus) << "\n"
    << "fix m2 all property/global poissonsRatio peratomtype " << num(c.particle.poisson_ratio) << " "
    << num(c.floor.poisson_ratio) << " " << num(c.floor.poisson_ratio) << "\n"
    << "fix m3 all property/global coefficientRestitution " << pair(e, e, e, e) << "\n"
    << "fix m4 all property/global coefficientFriction "
    << pair(c.friction, c.floor_friction, c.wall_friction, c.floor_friction) << "\n"
    << "fix m5 all property/global coefficientRollingFriction "
    << pair(c.rolling_friction, c.floor_rolling_friction, c.wall_rolling_friction, c.floor_rolling_friction)
    << "\n";
  if (c.cohesion > 0)
    s << "fix m6 all property/global cohesionEnergyDensity " << pair(c.cohesion, c.cohesion, c.cohesion, c.cohesion)
      << "\n";
  s << "pair_style gran " << model << "\npair_coeff * *\n"
    << "timestep " << num(in.dt) << "\n"
    << "fix gravi all gravity " << num(kG) << " vector 0.0 0.0 -1.0\n"
    << "fix cyl all mesh/surface file cylinder.stl type 3\n"
    << "fix floor all wall/gran " << model << " primitive type 2 zplane 0.0\n"
    << "fix cylw all wall/gran " << model << " mesh n_meshes 1 meshes cyl\n"
    << "fix integr all nve/sphere\n"
    << "compute rke all erotate/sphere\n"
    << "thermo_style custom step atoms ke c_rke\nthermo_modify lost ignore norm no\n"
    << "thermo " << std::max(1L, std::lround(0.05 / in.dt)) << "\n"
    << "dump d1 all custom " << in.steps << " heap.dump id x y z radius\n"
    << "# settle\nrun " << in.settle_steps << "\n"
    << "# lift the cylinder by its height\nfix lift all move/mesh mesh cyl linear 0.0 0.0 " << num(c.lift_speed)
    << "\nrun " << in.lift_steps << "\nunfix lift\n"
    << "# rest\nrun " << in.steps - in.settle_steps - in.lift_steps << "\n";
  std::filesystem::create_directories(dir);
  write_file_atomic(dir / "heap.data", d.str());
  write_file_atomic(dir / "cylinder.stl", stl.str());
  write_file_atomic(dir / "in.heap", s.str());
}

DumpFrame read_liggghts_dump(const std::filesystem::path& file) {
  std::ifstream f(file);
  if (!f) throw IoError("cannot open LIGGGHTS dump " + file.string());
  DumpFrame last, cur;
  bool have = false;
  std::size_t natoms = 0;
  std::string line;
  long ln = 0;
  auto fail = [&](const std::string& what) {
    throw InputError(file.string() + ":" + std::to_string(ln) + ": " + what);
  };
  auto to_count = [&](const std::string& t) {
    std::istringstream r(t);
    long v = -1;
    if (!(r >> v) || v < 0) fail("expected a non-negative integer, got '" + t + "'");
    return v;
  };
  while (std::getline(f, line)) {
    ++ln;
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
      if (!std::getline(f, line)) fail("missing timestep");
      ++ln;
      cur = DumpFrame{};
      cur.step = to_count(line);
    } else if (line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
      if (!std::getline(f, line)) fail("missing atom count");
      ++ln;
      natoms = std::size_t(to_count(line));
    } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
      std::istringstream h(line.substr(11));
      std::unordered_map<std::string, int> col;
      std::string name;
      int k = 0;
      while (h >> name) col[name] = k++;
      for (const char* need : {"x", "y", "z", "radius"})
        if (!col.count(need)) fail(std::string("no column '") + need + "' in the ATOMS header");
      const std::size_t n = natoms;
      std::vector<double> v(k);
      for (std::size_t a = 0; a < n; ++a) {
        if (!std::getline(f, line)) fail("dump ends inside a snapshot");
        ++ln;
        std::istringstream r(line);
        for (int q = 0; q < k; ++q)
          if (!(r >> v[q])) fail("expected " + std::to_string(k) + " numbers");
        cur.x.push_back({v[col["x"]], v[col["y"]], v[col["z"]]});
        cur.radius.push_back(v[col["radius"]]);
      }
      last = cur;
      have = true;
    }
  }
  if (!have) throw InputError(file.string() + ": no ATOMS snapshot");
  return last;
}

}  // namespace biotill::dem
