// Plane and mesh wall contacts of the force pass (declared in
// simulation.hpp): per particle the new wall slots from its candidates, and
// per fixed block of particles the wall resultants.
#include <algorithm>
#include <cmath>
#include <string>

#include <omp.h>

#include "biotill/common/error.hpp"
#include "biotill/dem/simulation.hpp"

namespace biotill::dem {

namespace {
constexpr double kBaryTol = 1e-8;  // face-region tolerance (LIGGGHTS precision_trimesh, §5)

[[noreturn]] void too_many_wall_contacts(std::int64_t id, int slots) {
  throw NumericalError("particle id " + std::to_string(id) + ": more than " + std::to_string(slots) +
                       " simultaneous wall contacts (raise SimulationConfig::wall_slots, deck key "
                       "neighbour.wall_slots, or use a mesh whose edges are not sampled finer than the particles)");
}
}  // namespace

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
    if (nnew >= cfg_.wall_slots) too_many_wall_contacts(p_.id[i], cfg_.wall_slots);
    out[nnew] = {k, h};
    sf[nnew] = {res.f, res.ti};
    ++nnew;
  }
  // Old slots carried on or handed over (bit q: old[q]); a new contact takes
  // the history of an unused old one on a neighbouring triangle.
  std::uint64_t used = 0;
  static_assert(kMaxWallSlots <= 64, "used is a 64-bit mask of old slots");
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
      // One contact per smooth patch: an edge or vertex point that a
      // neighbouring triangle undercuts is not where the particle touches.
      if (hit.feature != TriFeature::face && !mw.is_local_minimum(t, hit.feature, xi, hit.dist2)) continue;
      ContactHistory h = o ? o->h : ContactHistory{};
      if (hit.feature == TriFeature::face) {
        bool rejected = false;
        for (int q = 0; q < nnew && !rejected; ++q) {
          const std::int64_t k2 = out[q].key;
          if ((k2 >> 32) - 1 == m && mw.coplanar_neighbours(t, int(k2 & 0xffffffff))) rejected = true;
        }
        if (rejected) continue;
      }
      if (o) {
        used |= std::uint64_t(1) << (o - old);
      } else {
        // Hand-over: the contact moved to a neighbouring triangle (a coplanar
        // face first, then any triangle sharing a vertex, as along a finely
        // sampled edge), whose old slot no contact carried on.
        int from = -1;
        for (int pass2 = 0; pass2 < 2 && from < 0; ++pass2)
          for (int q = 0; q < nold; ++q) {
            if (used >> q & 1) continue;
            const std::int64_t k2 = old[q].key;
            if (k2 < np || (k2 >> 32) - 1 != m) continue;
            const int s2 = int(k2 & 0xffffffff);
            if (pass2 == 0 ? (hit.feature == TriFeature::face && mw.coplanar_neighbours(t, s2))
                           : mw.node_neighbours(t, s2)) {
              from = q;
              break;
            }
          }
        if (from >= 0) {
          h = old[from].h;
          used |= std::uint64_t(1) << from;
        }
      }
      const double d = std::sqrt(hit.dist2);
      const Vec3 nrm = (1.0 / d) * (xi - hit.point);
      const PairConst& pc = table_.pair(ti, mw.material());
      ContactInput in{nrm, ri - d, d, ri, 0.0, p_.mass[i], 0.0, p_.v[i] - mw.velocity_at(hit.point),
                      p_.w[i], {}};
      ContactOutput res;
      if (!compute_contact(pc, in, cfg_.dt, h, res)) continue;
      if (nnew >= cfg_.wall_slots) too_many_wall_contacts(p_.id[i], cfg_.wall_slots);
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

void Simulation::list_wall_particles() {
  const int n = int(p_.size());
  const int nb = (n + kWallBlock - 1) / kWallBlock;
  const bool any = int(cand_off_.size()) == n + 1;
  wall_list_off_.assign(std::size_t(nb) + 1, 0);
  // Per block: count, then (after the prefix) list; blocks in parallel.
#pragma omp parallel num_threads(cfg_.threads)
  {
#pragma omp for schedule(static)
    for (int b = 0; b < nb; ++b) {
      int c = 0;
      for (int i = b * kWallBlock; i < std::min(n, (b + 1) * kWallBlock); ++i)
        c += any && cand_off_[i] != cand_off_[i + 1];
      wall_list_off_[std::size_t(b) + 1] = c;
    }
#pragma omp single
    {
      for (int b = 0; b < nb; ++b) wall_list_off_[std::size_t(b) + 1] += wall_list_off_[std::size_t(b)];
      wall_list_.resize(std::size_t(wall_list_off_[std::size_t(nb)]));
    }
#pragma omp for schedule(static)
    for (int b = 0; b < nb; ++b) {
      int q = wall_list_off_[std::size_t(b)];
      for (int i = b * kWallBlock; i < std::min(n, (b + 1) * kWallBlock); ++i)
        if (any && cand_off_[i] != cand_off_[i + 1])
          wall_list_[std::size_t(q++)] = i;
        else
          slot_count_[i] = 0;  // no candidate, no wall contact
    }
  }
  wall_list_for_ = wall_searches_;
  wall_list_n_ = n;
}

// Worksharing loop (inside the force pass's parallel region, no barrier at
// the end) over the particles with candidates (wall_list_), in fixed blocks of kWallBlock particles: new wall slots, then
// the block's sums of wall forces and mesh torques (ascending particle and
// slot order within a block, blocks summed in order afterwards: the totals
// do not depend on the thread count).
void Simulation::wall_rows(int& failed, std::string& failure) {
  const int np = int(planes_.size()), nm = int(meshes_.size());
  const int nw = np + 2 * nm;
  WallSlot fresh[kMaxWallSlots];
  // Blocks from wall_claims_ (reset in compute_forces); no barrier at the end.
  const int tid = omp_get_thread_num();
  const int* list = wall_list_.data();
  for (int b; (b = wall_claims_.next(tid)) >= 0;) {
    // Block sums kept on the stack and stored once: neighbouring blocks'
    // sums share cache lines, which two threads would bounce (nw <= 64,
    // add_plane / add_mesh).
    Vec3 acc[64];
    std::fill(acc, acc + nw, Vec3{});
    const int q0 = wall_list_off_[std::size_t(b)], q1 = wall_list_off_[std::size_t(b) + 1];
    for (int q = q0; q < q1; ++q) {
      const int i = list[q];
      // The slots of the particle two ahead in the list, prefetched: those
      // particles are sparse, and their slot lines missed the caches (the
      // old-slot lookup took most of wall_contacts).
      if (q + 2 < q1) {
        const std::size_t s2 = std::size_t(list[q + 2]) * cfg_.wall_slots;
        __builtin_prefetch(&slots_[s2]);
        __builtin_prefetch(reinterpret_cast<const char*>(&slots_[s2]) + 63);  // a slot may span two lines
        __builtin_prefetch(&slot_force_[s2], 1);
      }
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
      const std::size_t s0 = std::size_t(i) * cfg_.wall_slots;
      std::copy(fresh, fresh + nnew, &slots_[s0]);
      slot_count_[i] = nnew;
      for (int c = 0; c < nnew; ++c) {
        const std::int64_t key = fresh[c].key;
        if (key < np) {
          acc[key] -= slot_force_[s0 + c].f;
        } else {
          const int m = int((key >> 32) - 1);
          acc[np + 2 * m] -= slot_force_[s0 + c].f;
          acc[np + 2 * m + 1] += wall_torque_[s0 + c];
        }
      }
    }
    std::copy(acc, acc + nw, wall_part_.begin() + std::ptrdiff_t(b) * nw);
  }
}

}  // namespace biotill::dem
