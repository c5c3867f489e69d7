#pragma once
// Rotary-tillage virtual test (docs/tillage.md "Rotary test"): one blade in a
// prepared soil bin, rotating at n rpm about a horizontal shaft (axis +y,
// perpendicular to travel +x) while advancing at v, its tip reaching `depth`
// below the surface. Tip kinematics (shaft at x0, tip forward at t = 0):
//   x = x0 + v t + R cos(w t),  z = z_s - R sin(w t),  z_s = surface + R - depth,
// w > 0 forward (down-cut: the tip moves backward at the bottom), w < 0 reverse.
// SI units; blade meshes come in millimetres (blade frame, docs/blades.md).
#include <filesystem>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "biotill/dem/run.hpp"

#include "biotill/geometry/mesh.hpp"
#include "biotill/tillage/soil_bin.hpp"

namespace biotill::tillage {

enum class Rotation { forward, reverse };
/// "forward" / "reverse"; InputError otherwise.
Rotation rotation_from_name(const std::string& name);

struct RotarySpec {
  geometry::TriMesh blade_mm;     ///< blade frame: mm, shaft axis y, origin on the axis, pointing -z
  std::string blade_name = "blade";
  double rpm = 240;               ///< shaft speed, rev/min (> 0)
  double speed = 0.5;             ///< forward speed v, m/s (> 0)
  double depth = 0.1;             ///< tillage depth h below the surface, m
  Rotation rotation = Rotation::forward;
  int steady_revolutions = 1;     ///< revolutions averaged after the skipped first one
  double entry_margin = 0.01;     ///< m: the tip's first deepest point lies this far inside the front wall
  long sample_every = 10;         ///< steps between samples
  double dt = 0;                  ///< s; 0 = bed dt, capped so the tip moves <= 0.1 r_min per step
  int threads = 1;
  /// Simultaneous wall contacts per particle (1..32): a blade whose edges are
  /// sampled finer than the particles (a claw-curve edge) may need 32.
  int wall_slots = 16;
  /// Blades on the shaft (a roller from blades/roller.hpp: 10 in seed 000);
  /// the per-blade torque is the shaft torque / blade_count.
  int blade_count = 1;
  /// Blades per flange Z for the bite length S = 2 pi v / (Z w) (seed 002 eq 2).
  int blades_per_flange = 1;
  /// Archard wear constant alpha_s of the blade, 1/Pa (m^3 per N m of sliding,
  /// seed 002 eq 9). Assumed: K/H = 1e-4 / 5 GPa for 65Mn steel in abrasive
  /// soil; region fractions do not depend on it.
  double wear_constant = 2e-14;
  /// VTK snapshots (particles + blade, .vtp and a .pvd collection for
  /// ParaView) into this folder every vtk_every steps; empty or 0: none.
  std::filesystem::path vtk_dir;
  long vtk_every = 0;
  /// Called about once a wall second with step, rate and ETA (stderr in the CLI).
  std::function<void(const dem::RunProgress&)> progress;
  /// Neighbouring blade triangles with |n_a . n_b| >= this count as one face
  /// (MeshWall curvature, LIGGGHTS `curvature`): the blade's bend is finely
  /// faceted and a soil particle larger than the facets must not collect one
  /// contact per facet. cos 15 deg.
  double mesh_curvature_cos = 0.9659258262890683;
};

/// Blade parameters for DEM runs: no bevel (a 1 mm land and 30 deg bevel
/// strips are far below a soil particle and their vertex fans give a particle
/// dozens of wall contacts) and 15 deg facets in the bend.
std::vector<std::string> dem_blade_settings();

/// Mesh of a blade type of blades/ ("it245", ...) with its default parameters
/// then `settings` ("key=value", e.g. dem_blade_settings()), or of a mesh file
/// (STL, OBJ, ...; settings must be empty), in mm. InputError names the value.
geometry::TriMesh blade_mesh(const std::string& type_or_path, const std::vector<std::string>& settings = {});

struct TorqueSample {
  double t = 0;          ///< s
  double angle = 0;      ///< rad turned (signed, about +y)
  double shaft_x = 0;    ///< m
  double fx = 0, fy = 0, fz = 0;  ///< N, force of the soil on the blade (x travel, y shaft, z up)
  double torque_y = 0;   ///< N m, soil torque on the blade about the shaft, component along +y
  double drive_torque = 0;  ///< N m, torque the shaft must supply: -torque_y * sign(w) (> 0 resists)
};

/// Per bed particle (index = bed particle index = engine id), SI units.
struct SoilTrack {
  std::vector<dem::Vec3> x0;        ///< position at t = 0, m
  std::vector<dem::Vec3> x_peak;    ///< position when highest above the throw plane, m
  std::vector<dem::Vec3> x_final;   ///< m
  std::vector<dem::Vec3> v_final;   ///< m/s
  std::vector<double> max_speed;    ///< largest sampled |v| from the first blade contact on, m/s
  std::vector<double> mass, radius; ///< kg, m
  std::vector<int> material;
  double throw_plane_z = 0;         ///< m: surface + largest radius (a particle wholly out of the bed)
  /// Disturbance-intensity zone (seed 003's collection zone): the soil cut in
  /// the steady window (cut_x_lo..cut_x_hi), blade width + 2 radii each side,
  /// the tilled depth.
  dem::Vec3 zone_lo, zone_hi;
  double zone_mean_speed = 0;       ///< m/s, time mean over the window's samples of the zone mean |v|
  double zone_max_speed = 0;        ///< m/s, largest |v| seen in the zone in the window
  double zone_mean_particles = 0;
  /// Intact and broken bonds at the end (engine ids), for fragmentation.
  std::vector<std::array<std::int64_t, 2>> bond_ids;
  std::vector<char> bond_intact;
};

struct RotaryResult {
  std::vector<TorqueSample> series;
  double omega = 0;             ///< rad/s, signed about +y
  double radius = 0;            ///< m, blade rotation radius R
  double shaft_height = 0;      ///< m above the floor
  double start_x = 0;           ///< m, shaft x at t = 0
  double speed_ratio = 0;       ///< lambda = R |w| / v
  double bite_length = 0;       ///< m, advance per revolution of one blade v 2 pi / |w|
  double t_entry = 0;           ///< s, first soil contact of the tip (kinematics)
  double t_steady = 0;          ///< s, window start: the tip leaving the soil after the first bite (a wedge from the wall), skipped
  double t_end = 0;             ///< s
  /// x range (m) of the soil the tip cuts in the steady window: where its
  /// path is below the surface inside the bin (kinematics).
  double cut_x_lo = 0, cut_x_hi = 0;
  double dt = 0;                ///< s
  long steps = 0;
  std::size_t particles = 0;
  double mean_drive_torque = 0; ///< N m over the steady window
  double peak_drive_torque = 0; ///< N m, largest sample in the window
  double mean_fx = 0, mean_fy = 0, mean_fz = 0;  ///< N over the steady window
  double mean_power = 0;        ///< W, mean drive torque x |w|
  std::vector<std::string> warnings;  ///< e.g. lambda <= 1
  SoilTrack soil;               ///< per bed particle, for the disturbance metrics
  std::vector<double> triangle_wear_m3;  ///< Archard wear per blade triangle over the run
  int vtk_frames = 0;
  double wall_s = 0;            ///< wall seconds of the run (bed excluded)
  /// "bundled" (run_rotary) or "liggghts" (run_rotary_liggghts in rotary_liggghts.hpp).
  std::string engine = "bundled";
  /// false: `soil` holds x0, x_final, mass, radius, material and the zone only
  /// (no sampled peak heights or speeds): the metrics that need them are left
  /// out and named in engine_notes.
  bool particle_tracks = true;
  /// Outputs this engine cannot provide, one line each (summary.json "notes").
  std::vector<std::string> engine_notes;
};

/// Checks the spec against the bed and fills the kinematics of the result
/// (omega, R, shaft height, start, lambda, bite, window, dt, warnings) without
/// running; the same InputErrors as run_rotary. Needs only bed.size, preset, dt.
RotaryResult plan_rotary(const SoilBed& bed, const RotarySpec& spec);

/// Runs the test on a copy of the bed. InputError for a bad spec: depth <= 0
/// or beyond the bin, a blade that cannot reach the depth with the shaft above
/// the surface, a blade wider than the bin, a bin too short for the entry plus
/// the skipped and the steady revolutions.
RotaryResult run_rotary(const SoilBed& bed, const RotarySpec& spec);

namespace detail {
/// Shared by run_rotary and rotary_deck (rotary_liggghts.hpp): the x of the
/// bin's front plane, moved far behind the start (rotary.cpp); the blade's
/// vertices in m in the phase-0 pose (tip forward at shaft height); the
/// disturbance zone of the steady window; the steady-window means of the
/// series (mean/peak drive torque, mean forces, power).
double rotary_front_wall_x(const RotaryResult& plan);
std::vector<dem::Vec3> rotary_blade_vertices(const RotarySpec& spec, const RotaryResult& plan, const BinSize& bin);
void rotary_zone(SoilTrack& track, const RotarySpec& spec, const RotaryResult& plan, const SoilBed& bed);
void rotary_window_means(RotaryResult& r);
}  // namespace detail

/// Writes atomically into dir: timeseries.csv (forces, torques, seed 002
/// three-axis components), torque_vs_angle.csv, disturbed_profiles.csv,
/// blade_wear.csv, summary.json (every metric of rotary_report.hpp with its
/// unit) and the PNG plots; returns the plot paths.
std::vector<std::filesystem::path> write_rotary(const std::filesystem::path& dir, const RotaryResult& r,
                                                const RotarySpec& spec, const SoilBed& bed);

}  // namespace biotill::tillage
