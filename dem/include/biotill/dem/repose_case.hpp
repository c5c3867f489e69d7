#pragma once
// Poured-heap angle-of-repose case (lifted-cylinder method), run in our
// engine or written as the same LIGGGHTS 3.8 deck (contact-models.md, table
// "what must be identical"). A loose column of spheres (seeded random
// non-overlapping positions) inside an open cylinder mesh falls onto a rough
// floor plane z = 0 and settles for `settle_time`; the cylinder is then
// lifted at `lift_speed` until its bottom has passed its initial top, the
// spheres flow out into a heap, and after `duration` the angle is measured
// with heap_angle(). Both codes get: the same initial positions and radii
// (LIGGGHTS via read_data), the same cylinder triangles (an STL file), the
// same materials, Hertz + tangential history + epsd2 rolling (+ sjkr
// cohesion when k_coh > 0), the same per-pair coefficients (types 1
// sphere, 2 floor, 3 cylinder), the same dt and step counts of the three
// phases (settle, lift, rest).
// SI units.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "biotill/dem/heap_angle.hpp"
#include "biotill/dem/materials.hpp"
#include "biotill/dem/vec3.hpp"

namespace biotill::dem {

struct HeapCase {
  int n = 3000;                  ///< spheres
  double radius = 2e-3;          ///< m, mean radius
  double radius_spread = 0.05;   ///< radii uniform in r (1 +- spread): avoids crystallisation
  Material particle{"particle", 2500, 1e7, 0.3, 0};
  Material floor{"floor", 2500, 1e7, 0.3, 0};  ///< the floor's own E, nu enter Y*, G* (§1.1)
  double restitution = 0.5;      ///< particle-particle and particle-floor
  double friction = 0.5;         ///< sliding mu, particle-particle
  double rolling_friction = 0.1; ///< epsd2 mu_r, particle-particle
  double floor_friction = 0.9;   ///< particle-floor mu: a rough floor
  double floor_rolling_friction = 0.5;  ///< particle-floor mu_r
  double wall_friction = 0.1;    ///< particle-cylinder mu (type 3)
  double wall_rolling_friction = 0.0;  ///< particle-cylinder mu_r
  double cohesion = 0;           ///< sjkr cohesion energy density, J/m^3 (0 = no cohesion model)
  double column_radius = 0.03;   ///< m, radius of the initial cylinder
  double solid_fraction = 0.25;  ///< of the initial column (sets its height)
  int cylinder_segments = 48;    ///< facets around the cylinder
  double settle_time = 0.3;      ///< s before the lift starts
  double lift_speed = 0.15;      ///< m/s
  double dt_fraction = 0.2;      ///< dt = fraction * Rayleigh time of r (1 - spread), the smallest radius (§8)
  double duration = 1.5;         ///< s, total simulated time in both codes (>= settle + lift)
  std::uint64_t seed = 1;
  int threads = 1;
};

/// Initial state: seeded, so identical for both codes.
struct HeapInitial {
  std::vector<Vec3> x;         ///< m, centres
  std::vector<double> radius;  ///< m
  double dt = 0;               ///< s
  long steps = 0;              ///< round(duration / dt), all phases
  long settle_steps = 0;       ///< round(settle_time / dt)
  long lift_steps = 0;         ///< round(cylinder height / lift_speed / dt)
  double column_height = 0;    ///< m, top of the insertion region
  double cylinder_height = 0;  ///< m, the open cylinder spans z in [0, this]
  std::vector<Vec3> cyl_vertices;                 ///< m
  std::vector<std::array<int, 3>> cyl_triangles;  ///< open tube, no caps
};

struct HeapResult {
  HeapAngle angle;
  double kinetic_energy = 0;   ///< J at the end
  double translational_ke = 0; ///< J; the spin about the floor normal is never damped
                               ///< by epsd2 (torsion removed, §3.1), so KE alone does not settle
  double ke_per_weight = 0;    ///< translational KE / (sum m g d_mean): < ~1e-4 means settled
  double dt = 0;
  long steps = 0;
  std::vector<Vec3> x;         ///< final centres, m
  std::vector<double> radius;  ///< m
};

/// Throws InputError on out-of-range fields (naming the field) or when the
/// column cannot hold the spheres.
HeapInitial heap_initial(const HeapCase& c);

/// Runs the case in our engine. progress(t, KE) is called every 0.05 s of
/// simulated time when given. Throws NumericalError when the heap cannot
/// be measured.
HeapResult run_heap(const HeapCase& c, const std::function<void(double, double)>& progress = {});

/// Writes dir/in.heap (the LIGGGHTS deck), dir/heap.data (read_data file
/// with the initial spheres) and dir/cylinder.stl (ASCII, m); the deck dumps "id x y z radius" to
/// dir/heap.dump at step 0 and at the last step. Throws IoError.
void write_liggghts_case(const HeapCase& c, const std::filesystem::path& dir);

/// The last snapshot of a LIGGGHTS custom dump holding columns x y z radius
/// (any order, others ignored). Throws IoError / InputError naming the file
/// and line.
struct DumpFrame {
  long step = 0;
  std::vector<Vec3> x;
  std::vector<double> radius;
};
DumpFrame read_liggghts_dump(const std::filesystem::path& file);

}  // namespace biotill::dem
