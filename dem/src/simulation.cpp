#include "biotill/dem/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "biotill/common/error.hpp"
#include "biotill/dem/contact/hertz.hpp"
#include "biotill/dem/integrator.hpp"

namespace biotill::dem {

Simulation::Simulation(ContactTable table, SimulationConfig cfg)
    : table_(std::move(table)), cfg_(cfg) {
  if (!(cfg_.dt > 0)) throw InputError("dt = " + std::to_string(cfg_.dt) + " must be > 0 s");
  if (!(cfg_.skin >= 0)) throw InputError("skin = " + std::to_string(cfg_.skin) + " must be >= 0 m");
  if (cfg_.threads < 1) cfg_.threads = 1;
  if (cfg_.wall_slots < 1 || cfg_.wall_slots > kMaxWallSlots)
    throw InputError("wall_slots = " + std::to_string(cfg_.wall_slots) + " must be in 1.." +
                     std::to_string(kMaxWallSlots));
  if (!(cfg_.extra_pair_margin >= 0 && cfg_.extra_pair_margin <= 2))
    throw InputError("extra_pair_margin = " + std::to_string(cfg_.extra_pair_margin) +
                     " must be in 0..2 skins");
  skin_ = cfg_.skin;
}

std::int64_t Simulation::add_sphere(Vec3 x, double radius, int material, Vec3 v, Vec3 w) {
  if (!(radius > 0)) throw InputError("sphere radius = " + std::to_string(radius) + " must be > 0 m");
  if (material < 0 || material >= table_.num_types())
    throw InputError("sphere material index " + std::to_string(material) + " out of range");
  const std::int64_t id = std::int64_t(index_of_id_.size());
  p_.add(id, x, v, w, radius, material, table_.material(material).density);
  index_of_id_.push_back(int(p_.size()) - 1);
  slots_.resize(p_.size() * cfg_.wall_slots);
  slot_count_.resize(p_.size(), 0);
  slot_force_.resize(p_.size() * cfg_.wall_slots);
  forces_valid_ = false;
  return id;
}

int Simulation::add_clump_template(const ClumpTemplate& t) {
  if (t.material < 0 || t.material >= table_.num_types())
    throw InputError("clump template '" + t.name + "': material index " + std::to_string(t.material) +
                     " out of range");
  clump_props_.push_back(clump_properties(t, table_.material(t.material).density));
  clump_material_.push_back(t.material);
  return int(clump_props_.size()) - 1;
}

int Simulation::add_clump(int tmpl, Vec3 com, Quat q, Vec3 v, Vec3 w) {
  if (tmpl < 0 || tmpl >= int(clump_props_.size()))
    throw InputError("clump template index " + std::to_string(tmpl) + " out of range");
  const ClumpProperties& cp = clump_props_[tmpl];
  const Quat qn = normalized(q);
  const int b = int(bodies_.size());
  std::vector<std::int64_t> ids;
  for (std::size_t k = 0; k < cp.offsets.size(); ++k) {
    const Vec3 r = rotate(qn, cp.offsets[k]);
    const std::int64_t id = add_sphere(com + r, cp.radii[k], clump_material_[tmpl], v + cross(w, r), w);
    const int i = index_of_id_[id];
    // Members carry the body mass for the contact laws' effective mass (as
    // LIGGGHTS multisphere does) and are moved only through the body.
    p_.mass[i] = cp.mass;
    p_.inv_mass[i] = 0;
    p_.inv_inertia[i] = 0;
    p_.body[i] = b;
    ids.push_back(id);
  }
  bodies_.add(cp, tmpl, com, qn, v, w, ids);
  bodies_.refresh_indices(index_of_id_);
  return b;
}

int Simulation::add_plane(PlaneWall w) {
  if (w.material < 0 || w.material >= table_.num_types())
    throw InputError("plane wall material index " + std::to_string(w.material) + " out of range");
  if (planes_.size() + 2 * meshes_.size() + 1 > 64)
    throw InputError("at most 64 wall slots (planes + 2 per mesh) are supported");
  planes_.push_back(checked(w));
  plane_force_.push_back({});
  forces_valid_ = false;
  return int(planes_.size()) - 1;
}

void Simulation::add_box(Vec3 lo, Vec3 hi, int material) {
  for (const auto& w : box_walls(lo, hi, material)) add_plane(w);
}

int Simulation::add_mesh(MeshWall m) {
  if (m.material() < 0 || m.material() >= table_.num_types())
    throw InputError("mesh material index " + std::to_string(m.material()) + " out of range");
  if (planes_.size() + 2 * meshes_.size() + 2 > 64)
    throw InputError("at most 64 wall slots (planes + 2 per mesh) are supported");
  meshes_.push_back(std::move(m));
  forces_valid_ = false;
  return int(meshes_.size()) - 1;
}

void Simulation::add_observer(long every, std::function<void(const Simulation&)> fn) {
  if (every < 1) throw InputError("observer interval must be >= 1 step");
  observer_every_.push_back(every);
  observers_.push_back(std::move(fn));
}

void Simulation::ensure_forces() {
  if (forces_valid_) return;
  rebuild();
  compute_forces(false);
  forces_valid_ = true;
}

void Simulation::move_walls() {
  for (auto& w : planes_) w.point += cfg_.dt * w.velocity;
  for (auto& m : meshes_) m.advance(time_, cfg_.dt);
}

void Simulation::step() {
  ensure_forces();
  // The extra-pair check's fast particles come with the drift (without
  // clumps: their members move again in the bodies' drift).
  // So does the wall candidates' exact test when the last step needed it.
  drift_moved_ready_ = cfg_.extra_pairs && bodies_.size() == 0 && skin_ > 0;
  drift_cref_ready_ = drift_moved_ready_ && cref_test_used_ && x_cref_.size() == p_.size();
  MovedWatch watch;
  if (drift_moved_ready_) watch.over = extra_fast_threshold(), watch.blocks = &drift_moved_;
  if (drift_cref_ready_) watch.x_cref = &x_cref_, watch.max_cref = &drift_cref_max_;
  double dmax = kick_drift(p_, x_ref_, cfg_.dt, cfg_.threads, drift_claims_, watch);
  if (bodies_.size() > 0) {
    bodies_.kick(cfg_.dt, cfg_.threads);
    dmax = std::max(dmax, bodies_.drift(p_, x_ref_, cfg_.dt, cfg_.threads));
  }
  move_walls();
  // A pair can close by d_i + d_j, a particle-wall pair by d_i + d_wall
  // (simulation_verlet.cpp); walls alone refresh only the wall candidates.
  bool rebuild_now = false;
  if (2 * dmax > skin_)
    rebuild_now = cfg_.classic_rebuild_test ||
                  !(cfg_.extra_pairs ? refresh_extra_pairs() : pair_list_complete(dmax));
  else {
    extra_.clear();  // no particle moved skin / 2: every pair in reach is listed
    forget_tracking();
  }
  if (rebuild_now) {
    rebuild();
  } else if ((!meshes_.empty() || !planes_.empty()) && wall_candidates_stale(dmax)) {
    build_wall_candidates(max_radius(), true);
    // Kept particles keep older references: the bound takes every search's.
    cand_excess_ = std::max(cand_excess_, dmax);
  }
  compute_forces(true);  // includes the closing half kick
  time_ += cfg_.dt;
  ++steps_;
  for (std::size_t k = 0; k < observers_.size(); ++k)
    if (steps_ % observer_every_[k] == 0) observers_[k](*this);
}

void Simulation::run(long n) {
  for (long s = 0; s < n; ++s) step();
}

double Simulation::kinetic_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.body[i] < 0) e += 0.5 * p_.mass[i] * norm2(p_.v[i]) + 0.5 / p_.inv_inertia[i] * norm2(p_.w[i]);
  return e + bodies_.kinetic_energy();
}

double Simulation::potential_energy() const {
  double e = 0;
  const int n = int(p_.size());
  for (int i = 0; i < n; ++i)
    if (p_.body[i] < 0) e -= p_.mass[i] * dot(cfg_.gravity, p_.x[i]);
  for (std::size_t b = 0; b < bodies_.size(); ++b) e -= bodies_.mass[b] * dot(cfg_.gravity, bodies_.x[b]);
  if (nl_.offset.size() != p_.size() + 1) return e;
  for (int i = 0; i < n; ++i) {
    for (int k = nl_.offset[i]; k < nl_.offset[i + 1]; ++k) {
      const int j = nl_.j[k];
      const PairConst& pc = table_.pair(p_.type[i], p_.type[j]);
      const double delta = p_.radius[i] + p_.radius[j] - norm(p_.x[i] - p_.x[j]);
      if (pc.normal == NormalModel::hertz && delta > 0)
        e += hertz_energy(pc.Estar, p_.radius[i] * p_.radius[j] / (p_.radius[i] + p_.radius[j]), delta);
    }
    for (const auto& w : planes_) {
      const PairConst& pc = table_.pair(p_.type[i], w.material);
      const double d = dot(p_.x[i] - w.point, w.normal);
      const double delta = p_.radius[i] - d;
      if (pc.normal == NormalModel::hertz && delta > 0 && d > 0)
        e += hertz_energy(pc.Estar, p_.radius[i], delta);
    }
  }
  for (const auto& x : extra_) {
    const PairConst& pc = table_.pair(p_.type[x.a], p_.type[x.b]);
    const double ra = p_.radius[x.a], rb = p_.radius[x.b];
    const double delta = ra + rb - norm(p_.x[x.a] - p_.x[x.b]);
    if (pc.normal == NormalModel::hertz && delta > 0) e += hertz_energy(pc.Estar, ra * rb / (ra + rb), delta);
  }
  return e;
}

std::size_t Simulation::num_contacts() const {
  std::size_t c = 0;
  if (pair_contacts_ >= 0) {
    c = std::size_t(pair_contacts_);
  } else {  // no force pass yet (nor a count from a checkpoint): the histories say who touched
    for (const auto& h : nl_.hist) c += any_history(h);
    for (const auto& x : extra_) c += any_history(x.h);
  }
  for (int s : slot_count_) c += std::size_t(s);
  return c;
}

std::size_t Simulation::memory_bytes() const {
  return p_.size() * p_.bytes_per_particle() + nl_.bytes() + pair_force_.size() * sizeof(PairForce) +
         (x_ref_.size() + x_cref_.size()) * sizeof(Vec3) + slots_.size() * (sizeof(WallSlot) + sizeof(SlotForce)) +
         wall_torque_.size() * sizeof(Vec3) + slot_count_.size() * sizeof(int) +
         index_of_id_.size() * sizeof(int) + cand_.size() * sizeof(std::int64_t) + bodies_.bytes() +
         (extra_.capacity() + extra_next_.capacity()) * sizeof(NeighborList::ExtraPair) +
         (extra_f_.size() + extra_t_.size()) * sizeof(Vec3) + extra_flag_.size() + fast_flag_.size() +
         tracked_.capacity() * sizeof(int) + track_flag_.size() + track_ref_.size() * sizeof(Vec3) +
         pair_live_.size() + pair_block_sparse_.size() +
         (cross_slot_.size() + cross_off_.size() + cross_num_.size() + wall_list_.size() + wall_list_off_.size()) *
             sizeof(int);
}

}  // namespace biotill::dem
