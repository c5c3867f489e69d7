#pragma once
// VTK snapshots of a virtual test for ParaView: every `interval_s` of
// simulated time the particles (soil_NNNNNN.vtp: radius, velocity, id,
// material) and each mesh (<name>_NNNNNN.vtp: stresses, wear) into one
// folder, and at finish() a .pvd collection per stream (soil.pvd,
// <name>.pvd). Positions in m. Files are written atomically (dem/vtk.hpp).
#include <filesystem>
#include <string>
#include <vector>

#include "biotill/dem/simulation.hpp"
#include "biotill/dem/vtk.hpp"

namespace biotill::tillage {

class VtkRecorder {
 public:
  /// Records nothing when dir is empty or interval_s <= 0. `mesh_names`:
  /// one per mesh of the simulation, in order (missing ones: mesh<k>).
  VtkRecorder(std::filesystem::path dir, double interval_s, std::vector<std::string> mesh_names = {});
  bool enabled() const { return !dir_.empty() && interval_s_ > 0; }
  /// Adds the observer (every max(1, round(interval / dt)) steps) and creates
  /// the folder; IoError when it cannot. Call after the meshes are added; the
  /// recorder must outlive the runs.
  void attach(dem::Simulation& sim);
  /// Writes the .pvd collections.
  void finish() const;
  int frames() const { return int(times_.size()); }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::string mesh_name(std::size_t k) const;
  std::filesystem::path dir_;
  double interval_s_;
  std::vector<std::string> names_;
  std::vector<double> times_;
  std::size_t meshes_ = 0;
};

}  // namespace biotill::tillage
