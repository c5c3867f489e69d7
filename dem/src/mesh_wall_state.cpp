// MeshWall checkpoint state (see Simulation::save_state for the file).
#include <cstdint>
#include <string>

#include "biotill/dem/mesh_wall.hpp"
#include "state_io.hpp"

namespace biotill::dem {

namespace {
// FNV-1a over the reference geometry: detects a checkpoint loaded into a
// simulation built from a different mesh.
std::uint64_t fingerprint(const std::vector<Vec3>& v, const std::vector<std::array<int, 3>>& t) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
  };
  mix(v.data(), v.size() * sizeof(Vec3));
  mix(t.data(), t.size() * sizeof(t[0]));
  return h;
}
}  // namespace

void MeshWall::save_state(detail::StateWriter& w) const {
  w.put(std::uint64_t(verts0_.size()));
  w.put(std::uint64_t(tris_.size()));
  w.put(fingerprint(verts0_, tris_));
  w.put(pivot0_);
  w.put(pivot_);
  w.put(axis_);
  w.put(disp_);
  w.put(theta_);
  w.put(omega_);
  w.put(vel_);
  w.put(force_);
  w.put(torque_);
  w.put_vec(verts_);
  w.put_vec(verts_mark_);
  loads_.save_state(w);
}

void MeshWall::load_state(detail::StateReader& r) {
  const auto nv = r.get<std::uint64_t>("mesh vertex count");
  const auto nt = r.get<std::uint64_t>("mesh triangle count");
  const auto fp = r.get<std::uint64_t>("mesh fingerprint");
  if (nv != verts0_.size() || nt != tris_.size() || fp != fingerprint(verts0_, tris_))
    r.mismatch("a mesh has other vertices or triangles (" + std::to_string(nv) + " vertices, " +
               std::to_string(nt) + " triangles in the checkpoint, " + std::to_string(verts0_.size()) +
               ", " + std::to_string(tris_.size()) + " here)");
  MeshWall m = *this;  // all or nothing
  m.pivot0_ = r.get<Vec3>("mesh pivot0");
  m.pivot_ = r.get<Vec3>("mesh pivot");
  m.axis_ = r.get<Vec3>("mesh axis");
  m.disp_ = r.get<Vec3>("mesh displacement");
  m.theta_ = r.get<double>("mesh angle");
  m.omega_ = r.get<double>("mesh omega");
  m.vel_ = r.get<Vec3>("mesh velocity");
  m.force_ = r.get<Vec3>("mesh force");
  m.torque_ = r.get<Vec3>("mesh torque");
  m.verts_ = r.get_vec<Vec3>("mesh vertices");
  m.verts_mark_ = r.get_vec<Vec3>("mesh reference vertices");
  if (m.verts_.size() != nv || m.verts_mark_.size() != nv) r.mismatch("mesh vertex arrays have the wrong size");
  m.loads_.load_state(r);
  *this = std::move(m);
}

void MeshLoads::save_state(detail::StateWriter& w) const {
  w.put(std::uint8_t(enabled_));
  w.put(std::uint64_t(area_.size()));
  if (!enabled_) return;
  w.put(alpha_);
  w.put(interval_);
  for (const auto* v : {&fn_, &ft_, &wr_, &ifn_, &ift_, &wear_}) w.put_vec(*v);
  for (const auto* v : {&f_, &tq_, &n_}) w.put_vec(*v);
}

void MeshLoads::load_state(detail::StateReader& r) {
  const bool en = r.get<std::uint8_t>("mesh load tracking flag") != 0;
  const auto nt = r.get<std::uint64_t>("mesh load triangle count");
  if (en != enabled_ || nt != area_.size()) r.mismatch("a mesh tracks loads in one and not the other, or has other triangles");
  if (!en) return;
  MeshLoads m = *this;
  m.alpha_ = r.get<double>("wear constant");
  m.interval_ = r.get<double>("load interval");
  for (auto* v : {&m.fn_, &m.ft_, &m.wr_, &m.ifn_, &m.ift_, &m.wear_}) {
    *v = r.get_vec<double>("per-triangle loads");
    if (v->size() != nt) r.mismatch("per-triangle load array of the wrong size");
  }
  for (auto* v : {&m.f_, &m.tq_, &m.n_}) {
    *v = r.get_vec<Vec3>("per-triangle vectors");
    if (v->size() != nt) r.mismatch("per-triangle vector array of the wrong size");
  }
  *this = std::move(m);
}

}  // namespace biotill::dem
