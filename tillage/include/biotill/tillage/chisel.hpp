#pragma once
// Chisel-draft virtual test (seed 000 §4-5, docs/tillage.md "Chisel draft"):
// a curved chisel shank pulled at constant speed through a prepared soil bin
// at a working depth; draft = force of the soil on the shank along -travel
// (positive when it resists), averaged over a steady travel window (seed 000:
// 0.8 m at 0.94 m/s, 220 mm deep, measured 712 +- 73 N in the field).
// Frame: x travel, y across, z up (floor z = 0, surface z = bin depth). SI
// units except the shank geometry (mm, like the blade meshes).
#include <filesystem>
#include <string>
#include <vector>

#include "biotill/geometry/mesh.hpp"
#include "biotill/tillage/soil_bin.hpp"

namespace biotill::tillage {

/// Shank geometry (mm). Seed 000's SolidWorks model is not given; this is a
/// generic curved shank: in side view a plate `chord` deep (front to back)
/// rising vertically, bending forward about a radius `bend_radius` (of its
/// centre line) until it points `rake_deg` below the horizontal, then a
/// straight point `point_length` long tapering to a blunt nose
/// `nose_thickness` thick; extruded `width` across the travel direction.
struct ChiselGeometry {
  double width = 25;          ///< mm across travel (seed 000's furrow: narrow shank)
  double chord = 40;          ///< mm, plate depth front to back in side view
  double bend_radius = 150;   ///< mm, centre line
  double rake_deg = 30;       ///< point angle below the horizontal, deg (0 < rake < 90)
  double point_length = 60;   ///< mm, straight tapering point
  double nose_thickness = 4;  ///< mm, blunt nose of the point
  double height = 450;        ///< mm, from the lowest point to the top of the shank
  double arc_step_deg = 10;   ///< facet angle along the bend
};

/// Closed mesh of the shank, mm: x forward, y across (centred on y = 0), z up,
/// the lowest point at z = 0 and the nose (most forward point) at x = 0.
/// InputError naming the key for impossible values.
geometry::TriMesh chisel_mesh(const ChiselGeometry& g);

struct ChiselSpec {
  /// VTK snapshots (soil + meshes, ParaView .pvd) into this folder every
  /// vtk_interval_s of simulated time; empty or 0: none.
  std::filesystem::path vtk_dir;
  double vtk_interval_s = 0;
  ChiselGeometry geometry;
  double speed = 0.94;        ///< m/s travel (seed 000 §4)
  double depth = 0.22;        ///< m, lowest point of the shank below the surface (seed 000 §4)
  /// Steady window, as travel of the nose from the front wall x = 0, m:
  /// [entry, entry + steady]. 0 = the paper's proportions scaled to the bin:
  /// entry 0.25 L, steady 0.4 L (L = 2.0 m gives seed 000's 0.5 m + 0.8 m).
  double entry = 0;
  double steady = 0;
  double start_margin = 0.01; ///< m between the nose and the front wall at t = 0
  long sample_every = 10;     ///< steps between samples
  double dt = 0;              ///< s; 0 = bed dt, capped so the shank moves <= 0.1 r_min per step
  int threads = 1;
  /// Facets of the bend with |n_a . n_b| >= this are one face (MeshWall curvature).
  double mesh_curvature_cos = 0.9659258262890683;  // cos 15 deg
};

/// Default bin of the chisel test: paper scale the preset's bin (seed 000:
/// 2.0 x 0.6 x 0.25 m), quick scale 1.0 x 0.3 m and at least 0.25 m deep (the
/// 220 mm working depth must fit above a particle diameter).
BinSize chisel_bin(const SoilPreset& preset);

struct ChiselSample {
  double t = 0;       ///< s
  double travel = 0;  ///< m, nose x (0 at the front wall)
  double fx = 0, fy = 0, fz = 0;  ///< N, soil on the shank (x travel, y across, z up)
  double draft = 0;   ///< N, -fx (> 0 resists the travel)
};

struct ChiselResult {
  std::vector<ChiselSample> series;
  double window_begin = 0, window_end = 0;  ///< m of nose travel
  double t_end = 0;                         ///< s
  double dt = 0;
  long steps = 0;
  std::size_t particles = 0;
  double mean_draft = 0, sd_draft = 0;      ///< N over the window (sd of the samples)
  double draft_trend = 0;                   ///< N/m, least-squares slope of the draft over the window
  double mean_vertical = 0;                 ///< N, fz over the window (> 0 pushes the shank up)
  double mean_lateral = 0;                  ///< N, fy over the window
  long window_samples = 0;
  double wall_seconds = 0;                  ///< s of computer time for the run
  std::vector<std::string> warnings;
};

/// Checks the spec against the bed (InputError naming key and value: speed,
/// depth <= 0 or beyond the bin, a shank wider than the bin or too short to
/// stick out of the soil, a window that does not fit the bin) and fills the
/// window, dt and steps without running.
ChiselResult plan_chisel(const SoilBed& bed, const ChiselSpec& spec);

/// Runs the test on a copy of the bed.
ChiselResult run_chisel(const SoilBed& bed, const ChiselSpec& spec);

/// DIR/summary.json, DIR/timeseries.csv (t_s, travel_m, Fx_N, Fy_N, Fz_N,
/// draft_N), DIR/draft.png (draft vs travel, window marked), atomically.
void write_chisel(const std::filesystem::path& dir, const ChiselResult& r, const ChiselSpec& spec,
                  const SoilBed& bed);

}  // namespace biotill::tillage
