#pragma once
// Rotary-tillage virtual test (docs/tillage.md "Rotary test"): one blade in a
// prepared soil bin, rotating at n rpm about a horizontal shaft (axis +y,
// perpendicular to travel +x) while advancing at v, its tip reaching `depth`
// below the surface. Tip kinematics (shaft at x0, tip forward at t = 0):
//   x = x0 + v t + R cos(w t),  z = z_s - R sin(w t),  z_s = surface + R - depth,
// w > 0 forward (down-cut: the tip moves backward at the bottom), w < 0 reverse.
// SI units; blade meshes come in millimetres (blade frame, docs/blades.md).
#include <filesystem>
#include <string>
#include <vector>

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
  double entry_margin = 0.01;     ///< m between the blade circle at the surface and the front wall at t = 0
  long sample_every = 10;         ///< steps between samples
  double dt = 0;                  ///< s; 0 = bed dt, capped so the tip moves <= 0.1 r_min per step
  int threads = 1;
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

struct RotaryResult {
  std::vector<TorqueSample> series;
  double omega = 0;             ///< rad/s, signed about +y
  double radius = 0;            ///< m, blade rotation radius R
  double shaft_height = 0;      ///< m above the floor
  double start_x = 0;           ///< m, shaft x at t = 0
  double speed_ratio = 0;       ///< lambda = R |w| / v
  double bite_length = 0;       ///< m, advance per revolution of one blade v 2 pi / |w|
  double t_entry = 0;           ///< s, first soil contact of the tip (kinematics)
  double t_steady = 0;          ///< s, window start: half a revolution after entry (the first, partial bite is skipped)
  double t_end = 0;             ///< s
  double dt = 0;                ///< s
  long steps = 0;
  std::size_t particles = 0;
  double mean_drive_torque = 0; ///< N m over the steady window
  double peak_drive_torque = 0; ///< N m, largest sample in the window
  double mean_fx = 0, mean_fy = 0, mean_fz = 0;  ///< N over the steady window
  double mean_power = 0;        ///< W, mean drive torque x |w|
  std::vector<std::string> warnings;  ///< e.g. lambda <= 1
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

/// timeseries.csv (t_s, angle_rad, shaft_x_m, Fx_N, Fy_N, Fz_N, Ty_Nm,
/// drive_torque_Nm) and summary.json, written atomically into dir.
void write_rotary(const std::filesystem::path& dir, const RotaryResult& r, const RotarySpec& spec,
                  const SoilBed& bed);

}  // namespace biotill::tillage
