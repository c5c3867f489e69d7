#include "biotill/tillage/vtk_recorder.hpp"

#include <fmt/format.h>

#include <cmath>
#include <system_error>

#include "biotill/common/error.hpp"

namespace biotill::tillage {

VtkRecorder::VtkRecorder(std::filesystem::path dir, double interval_s, std::vector<std::string> mesh_names)
    : dir_(std::move(dir)), interval_s_(interval_s), names_(std::move(mesh_names)) {}

std::string VtkRecorder::mesh_name(std::size_t k) const {
  return k < names_.size() ? names_[k] : "mesh" + std::to_string(k);
}

void VtkRecorder::attach(dem::Simulation& sim) {
  if (!enabled()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw IoError("VTK snapshots: cannot create " + dir_.string() + ": " + ec.message());
  meshes_ = sim.num_meshes();
  const long every = std::max(1L, std::lround(interval_s_ / sim.dt()));
  sim.add_observer(every, [this](const dem::Simulation& sm) {
    const std::string stem = fmt::format("{:06d}", times_.size());
    dem::write_particles_vtp(dir_ / ("soil_" + stem + ".vtp"), sm);
    for (std::size_t k = 0; k < meshes_; ++k)
      dem::write_mesh_vtp(dir_ / (mesh_name(k) + "_" + stem + ".vtp"), sm.mesh(int(k)));
    times_.push_back(sm.time());
  });
}

void VtkRecorder::finish() const {
  if (!enabled() || times_.empty()) return;
  auto collection = [&](const std::string& prefix) {
    std::vector<dem::PvdEntry> e;
    for (std::size_t f = 0; f < times_.size(); ++f) e.push_back({times_[f], fmt::format("{}_{:06d}.vtp", prefix, f)});
    dem::write_pvd(dir_ / (prefix + ".pvd"), e);
  };
  collection("soil");
  for (std::size_t k = 0; k < meshes_; ++k) collection(mesh_name(k));
}

}  // namespace biotill::tillage
