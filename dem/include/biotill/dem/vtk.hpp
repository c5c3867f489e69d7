#pragma once
// VTK XML PolyData (.vtp, raw appended binary, UInt64 headers) and ParaView
// collection (.pvd) writers for particles and meshes. Files are written
// atomically (temp + rename); IoError on failure.
#include <filesystem>
#include <string>
#include <vector>

#include "biotill/dem/mesh_wall.hpp"
#include "biotill/dem/simulation.hpp"

namespace biotill::dem {

/// Particles in id order as vertices, point arrays radius_m, velocity_m_s,
/// angular_velocity_rad_s (3 components), id (Int64), material (Int32); positions in m.
void write_particles_vtp(const std::filesystem::path& path, const Simulation& sim);
/// Current mesh vertices (m) and triangles; for a mesh tracking loads also
/// cell arrays normal_stress_Pa, shear_stress_Pa (last evaluation) and
/// wear_depth_m (accumulated).
void write_mesh_vtp(const std::filesystem::path& path, const MeshWall& mesh);

struct PvdEntry {
  double time_s;
  std::string file;  ///< relative to the .pvd
};
/// ParaView collection listing the files with their times.
void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);

}  // namespace biotill::dem
