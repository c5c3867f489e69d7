#include "biotill/dem/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "biotill/common/error.hpp"
#include "biotill/dem/contact/hertz.hpp"
#include "biotill/dem/integrator.hpp"

namespace biotill::dem {

namespace {
constexpr double kBaryTol = 1e-8;  // face-region tolerance (LIGGGHTS precision_trimesh, §5)
constexpr int kBlock = 1024;       // fixed reduction blocks: thread-count independent sums

bool nonzero(const ContactHistory& h) {
  return h.plastic != 0 || norm2(h.shear) != 0 || norm2(h.roll) != 0;
}
}  // namespace

Simulation::Simulation(ContactTable table, SimulationConfig cfg)
    : table_(std::move(table)), cfg_(cfg) {
  if (!(cfg_.dt > 0)) throw InputError("dt = " + std::to_string(cfg_.dt) + " must be > 0 s");
  if (!(cfg_.skin >= 0)) throw InputError("skin = " + std::to_string(cfg_.skin) + " must be >= 0 m");
  if (cfg_.threads < 1) cfg_.threads = 1;
  if (cfg_.wall_slots < 1 || cfg_.wall_slots > kMaxWallSlots)
    throw InputError("wall_slots = " + std::to_string(cfg_.wall_slots) + " must be in 1.." +
                     std::to_string(kMaxWallSlots));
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

// Plane and mesh contacts of particle i; fills the new slots (history +
// forces). Only touches particle i's data, so it runs inside the parallel
// particle loop.
void Simulation::wall_contacts(int i, WallSlot* out, int& nnew) {
  const WallSlot* old = &slots_[std::size_t(i) * cfg_.wall_slots];
  const int nold = slot_count_[i];
  SlotForce* sf = &slot_force_[std::size_t(i) * cfg_.wall_slots];
  const Vec3 xi = p_.x[i];
  const double ri = p_.radius[i];
  const double reach = ri + gap_;
  const int ti = p_.type[i];
  auto find_old = [&](std::int64_t key) -> const WallSlot* {
    for (int q = 0; q < nold; ++q)
      if (old[q].key == key) return &old[q];
    return nullptr;
  };

  nnew = 0;
  const int c0 = cand_off_[i], c1 = cand_off_[i + 1];
  const std::int64_t np = std::int64_t(planes_.size());
  for (int c = c0; c < c1 && cand_[c] < np; ++c) {
    const int k = int(cand_[c]);
    const PlaneWall& w = planes_[k];
    const double d = dot(xi - w.point, w.normal);
    if (d >= reach || d <= 0) continue;
    const WallSlot* o = find_old(k);
    const PairConst& pc = table_.pair(ti, w.material);
    ContactInput in{w.normal, ri - d, d, ri, 0.0, p_.mass[i], 0.0, p_.v[i] - w.velocity, p_.w[i], {}};
    ContactHistory h = o ? o->h : ContactHistory{};
    ContactOutput res;
    if (!compute_contact(pc, in, cfg_.dt, h, res)) continue;
    if (nnew >= cfg_.wall_slots)
      throw NumericalError("particle id " + std::to_string(p_.id[i]) + ": more than " +
                           std::to_string(cfg_.wall_slots) +
                           " simultaneous wall contacts (raise SimulationConfig::wall_slots, deck key "
                           "neighbour.wall_slots, or use a mesh whose edges are not sampled finer than the particles)");
    out[nnew] = {k, h};
    sf[nnew] = {res.f, res.ti};
    ++nnew;
  }
  // Persisting contacts first so that they win the coplanar rejection (§5 item 4).
  for (int pass = 0; pass < 2; ++pass) {
    for (int c = c0; c < c1; ++c) {
      const std::int64_t key = cand_[c];
      if (key < np) continue;  // planes done above
      const WallSlot* o = find_old(key);
      if ((pass == 0) != (o != nullptr)) continue;
      const int m = int((key >> 32) - 1), t = int(key & 0xffffffff);
      const MeshWall& mw = meshes_[m];
      const auto& V = mw.vertices();
      const auto& tr = mw.triangle(t);
      const TriHit hit = closest_on_triangle(xi, V[tr[0]], V[tr[1]], V[tr[2]], kBaryTol);
      if (hit.dist2 >= reach * reach || hit.dist2 <= 0) continue;
      // §5 items 1-3: a contact in an inactive edge/corner region is owned by
      // another triangle (or by the coplanar face) and gives no contact here.
      switch (hit.feature) {
        case TriFeature::face: break;
        case TriFeature::edge0: if (!mw.edge_active(t, 0)) continue; break;
        case TriFeature::edge1: if (!mw.edge_active(t, 1)) continue; break;
        case TriFeature::edge2: if (!mw.edge_active(t, 2)) continue; break;
        case TriFeature::vertex0: if (!mw.corner_active(t, 0)) continue; break;
        case TriFeature::vertex1: if (!mw.corner_active(t, 1)) continue; break;
        case TriFeature::vertex2: if (!mw.corner_active(t, 2)) continue; break;
      }
      ContactHistory h = o ? o->h : ContactHistory{};
      if (hit.feature == TriFeature::face) {
        bool rejected = false;
        for (int q = 0; q < nnew && !rejected; ++q) {
          const std::int64_t k2 = out[q].key;
          if ((k2 >> 32) - 1 == m && mw.coplanar_neighbours(t, int(k2 & 0xffffffff))) rejected = true;
        }
        if (rejected) continue;
        if (!o) {  // hand-over from a coplanar neighbour that had the contact last step
          for (int q = 0; q < nold; ++q) {
            const std::int64_t k2 = old[q].key;
            if ((k2 >> 32) - 1 == m && mw.coplanar_neighbours(t, int(k2 & 0xffffffff))) {
              h = old[q].h;
              break;
            }
          }
        }
      }
      const double d = std::sqrt(hit.dist2);
      const Vec3 nrm = (1.0 / d) * (xi - hit.point);
      const PairConst& pc = table_.pair(ti, mw.material());
      ContactInput in{nrm, ri - d, d, ri, 0.0, p_.mass[i], 0.0, p_.v[i] - mw.velocity_at(hit.point),
                      p_.w[i], {}};
      ContactOutput res;
      if (!compute_contact(pc, in, cfg_.dt, h, res)) continue;
      if (nnew >= cfg_.wall_slots)
        throw NumericalError("particle id " + std::to_string(p_.id[i]) + ": more than " +
                           std::to_string(cfg_.wall_slots) +
                           " simultaneous wall contacts (raise SimulationConfig::wall_slots, deck key "
                           "neighbour.wall_slots, or use a mesh whose edges are not sampled finer than the particles)");
      out[nnew] = {key, h};
      sf[nnew] = {res.f, res.ti};
      // Mesh torque about its pivot: the contact force -F acts at hit.point.
      wall_torque_[std::size_t(i) * cfg_.wall_slots + nnew] = cross(hit.point - mw.pivot(), -res.f);
      if (mw.tracks_loads()) {  // Archard sliding speed, surface model as in the kernel (§1.4)
        const double ci = ri - 0.5 * in.delta;
        const Vec3 vt = in.vrel - dot(in.vrel, nrm) * nrm - cross(ci * in.wi, nrm);
        slot_wear_[std::size_t(i) * cfg_.wall_slots + nnew] = std::abs(res.fn) * norm(vt);
      }
      ++nnew;
    }
  }
}

template <int kN, int kT, int kC, int kR>
void Simulation::pair_pass() {
  const int n = int(p_.size());
  const double dt = cfg_.dt;
  const double gap = gap_;
  const Vec3* X = p_.x.data();
  const Vec3* Vv = p_.v.data();
  const Vec3* W = p_.w.data();
  const double* Rad = p_.radius.data();
  const double* Mass = p_.mass.data();
  const int* Type = p_.type.data();
  const int* off = nl_.offset.data();
  const int* J = nl_.j.data();
  ContactHistory* H = nl_.hist.data();
  PairForce* PF = pair_force_.data();
  const char* BE = bonded_entry_.empty() ? nullptr : bonded_entry_.data();
  const int* Body = p_.body.data();
  const Vec3 g = cfg_.gravity;
#pragma omp parallel for schedule(dynamic, 256) num_threads(cfg_.threads)
  for (int i = 0; i < n; ++i) {
    const Vec3 xi = X[i], vi = Vv[i], wi = W[i];
    const double ri = Rad[i], mi = Mass[i];
    const int ti = Type[i];
    // Gravity plus i's own entries, summed here in entry order (the order
    // of the final reduction, which continues from p_.f / p_.t), so only
    // the j-side results go through the pair buffer.
    // Clump members: gravity acts on the body (at its centre of mass).
    Vec3 fi = Body[i] < 0 ? mi * g : Vec3{}, tqi{};
    for (int k = off[i]; k < off[i + 1]; ++k) {
      const int j = J[k];
      const Vec3 d = xi - X[j];
      const double rj = Rad[j];
      const double rsum = ri + rj;
      const double r2 = norm2(d);
      ContactHistory& h = H[k];
      PairForce& pf = PF[k];
      const double reach = rsum + gap;
      if (r2 >= reach * reach || r2 == 0.0 || (BE && BE[k])) {
        pf = PairForce{};
        if (nonzero(h)) h = ContactHistory{};  // §1.5 item 7: reset on separation
        continue;
      }
      const double r = std::sqrt(r2);
      ContactInput in{(1.0 / r) * d, rsum - r, r, ri, rj, mi, Mass[j], vi - Vv[j], wi, W[j]};
      ContactOutput o;
      if (compute_contact_t<kN, kT, kC, kR>(table_.pair(ti, Type[j]), in, dt, h, o)) {
        pf = {o.f, o.tj};
        fi += o.f;
        tqi += o.ti;
      } else {
        pf = PairForce{};
        if (nonzero(h)) h = ContactHistory{};
      }
    }
    p_.f[i] = fi;
    p_.t[i] = tqi;
  }
}

void Simulation::dispatch_pair_pass() {
  // One law for every type pair (the common case): use a compile-time
  // specialised loop; otherwise the run-time switch inside the kernel.
  const PairConst& c0 = table_.pair(0, 0);
  bool uniform = true;
  for (int a = 0; a < table_.num_types(); ++a)
    for (int b = 0; b < table_.num_types(); ++b) {
      const PairConst& c = table_.pair(a, b);
      uniform = uniform && c.normal == c0.normal && c.tangential == c0.tangential &&
                c.cohesion == c0.cohesion && c.rolling == c0.rolling;
    }
  constexpr int H = int(NormalModel::hertz), T = int(TangentialModel::history);
  if (uniform && c0.normal == NormalModel::hertz && c0.tangential == TangentialModel::history) {
#define BIOTILL_DEM_CASE(C, R)                                                  \
  if (c0.cohesion == CohesionModel::C && c0.rolling == RollingModel::R) {       \
    pair_pass<H, T, int(CohesionModel::C), int(RollingModel::R)>();             \
    return;                                                                     \
  }
    BIOTILL_DEM_CASE(none, none)
    BIOTILL_DEM_CASE(none, epsd2)
    BIOTILL_DEM_CASE(none, cdt)
    BIOTILL_DEM_CASE(sjkr, none)
    BIOTILL_DEM_CASE(sjkr, epsd2)
    BIOTILL_DEM_CASE(sjkr, cdt)
    BIOTILL_DEM_CASE(sjkr2, epsd2)
    BIOTILL_DEM_CASE(edem_linear_v2, epsd2)
    BIOTILL_DEM_CASE(edem_linear_v2, none)
#undef BIOTILL_DEM_CASE
  }
  pair_pass<-1, -1, -1, -1>();
}

void Simulation::compute_forces(bool final_kick) {
  const int n = int(p_.size());
  if (wall_torque_.size() != slots_.size()) wall_torque_.resize(slots_.size());
  if (slot_wear_.size() != slots_.size()) slot_wear_.resize(slots_.size());
  if (!bonds_.empty()) bond_pass();
  dispatch_pair_pass();

  if (!cand_.empty()) {
    int failed = 0;
    std::string failure;
#pragma omp parallel for schedule(dynamic, 256) num_threads(cfg_.threads)
    for (int i = 0; i < n; ++i) {
      if (cand_off_[i] == cand_off_[i + 1]) {
        slot_count_[i] = 0;
        continue;
      }
      WallSlot fresh[kMaxWallSlots];
      int nnew = 0;
      try {
        wall_contacts(i, fresh, nnew);
      } catch (const std::exception& e) {
#pragma omp critical(dem_failure)
        {
          failed = 1;
          failure = e.what();
        }
      }
      std::copy(fresh, fresh + nnew, &slots_[std::size_t(i) * cfg_.wall_slots]);
      slot_count_[i] = nnew;
    }
    if (failed) throw NumericalError(failure);
  } else {
    std::fill(slot_count_.begin(), slot_count_.end(), 0);
  }

  // Fixed-order per-particle reduction: gravity and own entries (pair_pass),
  // then transposed entries, then walls; optionally the closing half kick.
  const double h = 0.5 * cfg_.dt;
#pragma omp parallel for schedule(static) num_threads(cfg_.threads)
  for (int i = 0; i < n; ++i) {
    Vec3 f = p_.f[i], t = p_.t[i];  // gravity + own entries, from pair_pass
    for (int q = nl_.t_offset[i]; q < nl_.t_offset[i + 1]; ++q) {
      const PairForce& pf = pair_force_[nl_.t_entry[q]];
      f -= pf.f;
      t += pf.tj;
    }
    if (!bonds_.empty())
      for (int q = bond_off_[i]; q < bond_off_[i + 1]; ++q) {
        const BondOutput& bo = bond_force_[bond_ref_[q] >> 1];
        if (bond_ref_[q] & 1) {
          f -= bo.f;
          t += bo.tj;
        } else {
          f += bo.f;
          t += bo.ti;
        }
      }
    const int ns = slot_count_[i];
    for (int q = 0; q < ns; ++q) {
      f += slot_force_[std::size_t(i) * cfg_.wall_slots + q].f;
      t += slot_force_[std::size_t(i) * cfg_.wall_slots + q].torque;
    }
    p_.f[i] = f;
    p_.t[i] = t;
    if (final_kick) {
      p_.v[i] += (h * p_.inv_mass[i]) * f;
      p_.w[i] += (h * p_.inv_inertia[i]) * t;
    }
  }

  if (bodies_.size() > 0) {
    bodies_.gather(p_, cfg_.gravity, cfg_.threads);
    if (final_kick) {
      bodies_.kick(cfg_.dt, cfg_.threads);
      bodies_.sync_members(p_, cfg_.threads);
    }
  }

  // Wall resultants, summed in fixed blocks then blocks in order.
  const int np = int(planes_.size()), nm = int(meshes_.size());
  const int nw = np + 2 * nm;
  if (nw > 0) {
    const int nb = (n + kBlock - 1) / kBlock;
    std::vector<Vec3>& part = wall_part_;
    part.assign(std::size_t(nb) * nw, Vec3{});  // capacity kept: no allocation per step
#pragma omp parallel for schedule(static) num_threads(cfg_.threads)
    for (int b = 0; b < nb; ++b) {
      Vec3* acc = &part[std::size_t(b) * nw];
      for (int i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
        for (int q = 0; q < slot_count_[i]; ++q) {
          const std::size_t s = std::size_t(i) * cfg_.wall_slots + q;
          const std::int64_t key = slots_[s].key;
          if (key < np) {
            acc[key] -= slot_force_[s].f;
          } else {
            const int m = int((key >> 32) - 1);
            acc[np + 2 * m] -= slot_force_[s].f;
            acc[np + 2 * m + 1] += wall_torque_[s];
          }
        }
      }
    }
    Vec3 tot[64] = {};
    for (int b = 0; b < nb; ++b)
      for (int w = 0; w < nw; ++w) tot[w] += part[std::size_t(b) * nw + w];
    for (int k = 0; k < np; ++k) plane_force_[k] = tot[k];
    for (int m = 0; m < nm; ++m) meshes_[m].set_result(tot[np + 2 * m], tot[np + 2 * m + 1]);
  }
  if (nm > 0) mesh_loads_pass(final_kick);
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
  double dmax = kick_drift(p_, x_ref_, cfg_.dt, cfg_.threads);
  if (bodies_.size() > 0) {
    bodies_.kick(cfg_.dt, cfg_.threads);
    dmax = std::max(dmax, bodies_.drift(p_, x_ref_, cfg_.dt, cfg_.threads));
  }
  move_walls();
  // A pair can close by d_i + d_j, a particle-wall pair by d_i + d_wall
  // (simulation_verlet.cpp); walls alone refresh only the wall candidates.
  if (2 * dmax > skin_ && (cfg_.classic_rebuild_test || !pair_list_complete(dmax))) {
    rebuild();
  } else if ((!meshes_.empty() || !planes_.empty()) && wall_candidates_stale(dmax)) {
    build_wall_candidates(max_radius());
    cand_excess_ = dmax;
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
  return e;
}

std::size_t Simulation::num_contacts() const {
  std::size_t c = 0;
  for (std::size_t k = 0; k < pair_force_.size(); ++k)
    if (norm2(pair_force_[k].f) != 0 || nonzero(nl_.hist[k])) ++c;
  for (int s : slot_count_) c += std::size_t(s);
  return c;
}

std::size_t Simulation::memory_bytes() const {
  return p_.size() * p_.bytes_per_particle() + nl_.bytes() + pair_force_.size() * sizeof(PairForce) +
         (x_ref_.size() + x_cref_.size()) * sizeof(Vec3) + slots_.size() * (sizeof(WallSlot) + sizeof(SlotForce)) +
         wall_torque_.size() * sizeof(Vec3) + slot_count_.size() * sizeof(int) +
         index_of_id_.size() * sizeof(int) + cand_.size() * sizeof(std::int64_t) + bodies_.bytes();
}

}  // namespace biotill::dem
