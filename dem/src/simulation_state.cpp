// Simulation checkpoint/restart (declared in simulation.hpp). File layout:
//   8 bytes magic "BTDEMCK1", u32 version, u32 byte-order mark 0x01020304,
//   u32 sizes of Vec3, ContactHistory, WallSlot, PairForce, SlotForce,
//   u64 payload size, u64 FNV-1a checksum of the payload, payload.
// The payload is a sequence of raw values and (u64 count + raw elements)
// vectors in the order of save_state below.
#include <cstdint>
#include <cstring>
#include <istream>
#include <ostream>
#include <string>

#include "biotill/common/error.hpp"
#include "biotill/dem/simulation.hpp"
#include "state_io.hpp"

namespace biotill::dem {

namespace {
constexpr char kMagic[8] = {'B', 'T', 'D', 'E', 'M', 'C', 'K', '1'};
constexpr std::uint32_t kVersion = 6, kByteOrder = 0x01020304;

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}
}  // namespace

void Simulation::save_state(std::ostream& out) const {
  detail::StateWriter w;
  // Consistency block: the simulation this state belongs to.
  w.put(cfg_.dt);
  w.put(cfg_.gravity);
  w.put(std::int32_t(table_.num_types()));
  w.put(std::int32_t(cfg_.reorder_every));
  w.put(std::int32_t(cfg_.wall_slots));
  w.put(std::uint64_t(planes_.size()));
  w.put(std::uint64_t(meshes_.size()));
  // Scalars.
  w.put(time_);
  w.put(std::int64_t(steps_));
  w.put(std::int64_t(rebuilds_));
  w.put(skin_);
  w.put(gap_);
  w.put(std::uint8_t(forces_valid_));
  // Particles, every array.
  w.put_vec(p_.x);
  w.put_vec(p_.v);
  w.put_vec(p_.w);
  w.put_vec(p_.f);
  w.put_vec(p_.t);
  w.put_vec(p_.radius);
  w.put_vec(p_.mass);
  w.put_vec(p_.inv_mass);
  w.put_vec(p_.inv_inertia);
  w.put_vec(p_.type);
  w.put_vec(p_.id);
  w.put_vec(p_.body);
  w.put_vec(index_of_id_);
  // Clump bodies (templates and materials come from the deck).
  w.put(std::uint64_t(clump_props_.size()));
  w.put_vec(bodies_.x);
  w.put_vec(bodies_.v);
  w.put_vec(bodies_.q);
  w.put_vec(bodies_.L);
  w.put_vec(bodies_.f);
  w.put_vec(bodies_.t);
  w.put_vec(bodies_.mass);
  w.put_vec(bodies_.inv_inertia);
  w.put_vec(bodies_.tmpl);
  w.put_vec(bodies_.member_offset);
  w.put_vec(bodies_.member_id);
  w.put_vec(bodies_.member_pos);
  w.put_vec(bodies_.member_index);
  // Bonds (types come from the deck).
  w.put(std::uint64_t(bond_types_.size()));
  w.put_vec(bonds_);
  w.put_vec(bond_force_);
  w.put_vec(bond_off_);
  w.put_vec(bond_ref_);
  w.put_vec(bonded_entry_);
  // Walls.
  for (const auto& pl : planes_) {
    w.put(pl.point);
    w.put(pl.normal);
    w.put(std::int32_t(pl.material));
    w.put(pl.velocity);
  }
  w.put_vec(plane_force_);
  w.put_vec(plane_ref_);
  for (const auto& m : meshes_) m.save_state(w);
  // Neighbour list (order and histories) and the per-entry/slot buffers.
  w.put_vec(nl_.offset);
  w.put_vec(nl_.j);
  w.put_vec(nl_.hist);
  w.put_vec(nl_.t_offset);
  w.put_vec(nl_.t_pos);
  w.put_vec(nl_.built_ids());
  w.put(std::int64_t(pair_contacts_));  // version 6 (before: the pair-force buffer, per entry)
  w.put_vec(x_ref_);
  w.put_vec(slots_);
  w.put_vec(slot_count_);
  w.put_vec(slot_force_);
  w.put_vec(wall_torque_);
  w.put_vec(slot_wear_);
  w.put_vec(cand_off_);
  w.put_vec(cand_);
  w.put_vec(x_cref_);
  w.put(cand_excess_);
  w.put(std::int64_t(wall_searches_));
  // Extra pairs (version 5), field by field (no struct padding in the file).
  {
    std::vector<int> a, b;
    std::vector<ContactHistory> hs;
    for (const auto& x : extra_) a.push_back(x.a), b.push_back(x.b), hs.push_back(x.h);
    w.put_vec(a);
    w.put_vec(b);
    w.put_vec(hs);
  }

  const std::string& payload = w.bytes();
  detail::StateWriter h;
  for (char c : kMagic) h.put(c);
  h.put(kVersion);
  h.put(kByteOrder);
  for (std::size_t s : {sizeof(Vec3), sizeof(ContactHistory), sizeof(WallSlot), sizeof(PairForce),
                        sizeof(SlotForce)})
    h.put(std::uint32_t(s));
  h.put(std::uint64_t(payload.size()));
  h.put(fnv1a(payload));
  out.write(h.bytes().data(), std::streamsize(h.bytes().size()));
  out.write(payload.data(), std::streamsize(payload.size()));
  if (!out) throw IoError("writing the simulation checkpoint failed (disk full?)");
}

void Simulation::load_state(std::istream& in, const std::string& source) {
  pair_contacts_ = -1;  // the restored buffers, not a force pass of this object, say who touches
  type_used_.clear();   // every material pair counts for the law dispatch until the next rebuild
  auto bad = [&](const std::string& what) -> void { throw InputError(source + ": " + what); };
  char head[8 + 4 * 7 + 16];
  in.read(head, sizeof(head));
  if (in.gcount() < 8 || std::memcmp(head, kMagic, 8) != 0)
    bad("not a biotill DEM checkpoint (wrong magic bytes)");
  if (in.gcount() != std::streamsize(sizeof(head))) bad("checkpoint header is truncated");
  const std::string hs(head, sizeof(head));
  detail::StateReader hr(hs, source);
  for (int k = 0; k < 8; ++k) hr.get<char>("magic");
  const auto version = hr.get<std::uint32_t>("version");
  const auto order = hr.get<std::uint32_t>("byte order");
  if (order != kByteOrder) bad("checkpoint was written on a machine with another byte order");
  // 3: no separate wall-candidate reference; 4: no extra pairs.
  if (version < 3 || version > kVersion)
    bad("checkpoint format version " + std::to_string(version) + " is not supported (this build reads 3 to " +
        std::to_string(kVersion) + ")");
  for (std::size_t s : {sizeof(Vec3), sizeof(ContactHistory), sizeof(WallSlot), sizeof(PairForce),
                        sizeof(SlotForce)})
    if (hr.get<std::uint32_t>("struct size") != s) bad("checkpoint was written by a build with another data layout");
  const auto size = hr.get<std::uint64_t>("payload size");
  const auto sum = hr.get<std::uint64_t>("checksum");
  std::string payload;
  try {
    payload.resize(size);
  } catch (const std::exception&) {
    bad("checkpoint header is corrupt (payload size " + std::to_string(size) + ")");
  }
  in.read(payload.data(), std::streamsize(size));
  if (std::uint64_t(in.gcount()) != size)
    bad("checkpoint is truncated (" + std::to_string(in.gcount()) + " of " + std::to_string(size) +
        " payload bytes)");
  if (fnv1a(payload) != sum) bad("checkpoint is corrupt (checksum mismatch)");

  detail::StateReader r(payload, source);
  if (!same_bits(r.get<double>("dt"), cfg_.dt)) r.mismatch("different time step dt");
  if (!same_bits(r.get<Vec3>("gravity"), cfg_.gravity)) r.mismatch("different gravity");
  if (r.get<std::int32_t>("material count") != table_.num_types()) r.mismatch("different number of materials");
  if (r.get<std::int32_t>("reorder_every") != cfg_.reorder_every) r.mismatch("different reorder_every");
  if (r.get<std::int32_t>("wall_slots") != cfg_.wall_slots) r.mismatch("different wall_slots");
  if (r.get<std::uint64_t>("plane count") != planes_.size()) r.mismatch("different number of plane walls");
  if (r.get<std::uint64_t>("mesh count") != meshes_.size()) r.mismatch("different number of meshes");

  // Parse into a copy of the state; commit only when everything read.
  Simulation s = *this;
  s.time_ = r.get<double>("time");
  s.steps_ = long(r.get<std::int64_t>("step count"));
  s.pair_live_for_ = -1;  // lists replaced: every entry's slot unknown
  s.wall_list_for_ = -1;  // and the particles with wall candidates
  s.rebuilds_ = long(r.get<std::int64_t>("rebuild count"));
  s.skin_ = r.get<double>("skin");
  s.gap_ = r.get<double>("gap");
  s.forces_valid_ = r.get<std::uint8_t>("forces flag") != 0;
  Particles& p = s.p_;
  p.x = r.get_vec<Vec3>("positions");
  p.v = r.get_vec<Vec3>("velocities");
  p.w = r.get_vec<Vec3>("angular velocities");
  p.f = r.get_vec<Vec3>("forces");
  p.t = r.get_vec<Vec3>("torques");
  p.radius = r.get_vec<double>("radii");
  p.mass = r.get_vec<double>("masses");
  p.inv_mass = r.get_vec<double>("inverse masses");
  p.inv_inertia = r.get_vec<double>("inverse inertias");
  p.type = r.get_vec<int>("materials");
  p.id = r.get_vec<std::int64_t>("ids");
  p.body = r.get_vec<int>("clump body of each particle");
  s.index_of_id_ = r.get_vec<int>("id index");
  if (r.get<std::uint64_t>("clump template count") != clump_props_.size())
    r.mismatch("different number of clump templates");
  ClumpBodies& b = s.bodies_;
  b.x = r.get_vec<Vec3>("clump positions");
  b.v = r.get_vec<Vec3>("clump velocities");
  b.q = r.get_vec<Quat>("clump orientations");
  b.L = r.get_vec<Vec3>("clump angular momenta");
  b.f = r.get_vec<Vec3>("clump forces");
  b.t = r.get_vec<Vec3>("clump torques");
  b.mass = r.get_vec<double>("clump masses");
  b.inv_inertia = r.get_vec<Vec3>("clump inertias");
  b.tmpl = r.get_vec<int>("clump templates");
  b.member_offset = r.get_vec<int>("clump member offsets");
  b.member_id = r.get_vec<std::int64_t>("clump member ids");
  b.member_pos = r.get_vec<Vec3>("clump member positions");
  b.member_index = r.get_vec<int>("clump member indices");
  {
    const std::size_t nb = b.x.size();
    for (std::size_t sz : {b.v.size(), b.q.size(), b.L.size(), b.f.size(), b.t.size(), b.mass.size(),
                           b.inv_inertia.size(), b.tmpl.size()})
      if (sz != nb) r.mismatch("clump arrays of different lengths");
    if ((nb > 0 && b.member_offset.size() != nb + 1) || b.member_pos.size() != b.member_id.size() ||
        b.member_index.size() != b.member_id.size())
      r.mismatch("inconsistent clump members");
    for (std::size_t k = 0; k < b.member_id.size(); ++k)
      if (b.member_id[k] < 0 || std::size_t(b.member_id[k]) >= p.id.size() || b.member_index[k] < 0 ||
          std::size_t(b.member_index[k]) >= p.id.size())
        r.mismatch("clump member out of range");
  }
  if (r.get<std::uint64_t>("bond type count") != bond_types_.size()) r.mismatch("different number of bond types");
  s.bonds_ = r.get_vec<Bond>("bonds");
  s.bond_force_ = r.get_vec<BondOutput>("bond forces");
  s.bond_off_ = r.get_vec<int>("bond offsets");
  s.bond_ref_ = r.get_vec<int>("bond references");
  s.bonded_entry_ = r.get_vec<char>("bonded entries");
  for (const Bond& bd : s.bonds_)
    if (bd.a < 0 || bd.b < 0 || std::size_t(bd.a) >= p.id.size() || std::size_t(bd.b) >= p.id.size() ||
        bd.type < 0 || bd.type >= int(bond_types_.size()))
      r.mismatch("bond out of range");
  const std::size_t n = p.x.size();
  for (std::size_t sz : {p.v.size(), p.w.size(), p.f.size(), p.t.size(), p.radius.size(), p.mass.size(),
                         p.inv_mass.size(), p.inv_inertia.size(), p.type.size(), p.id.size(), p.body.size(),
                         s.index_of_id_.size()})
    if (sz != n) r.mismatch("particle arrays of different lengths");
  for (std::size_t k = 0; k < n; ++k) {
    if (p.id[k] < 0 || std::size_t(p.id[k]) >= n || s.index_of_id_[p.id[k]] != int(k))
      r.mismatch("particle ids are not a permutation of 0..n-1");
    if (p.type[k] < 0 || p.type[k] >= table_.num_types()) r.mismatch("particle material out of range");
  }
  for (auto& pl : s.planes_) {
    pl.point = r.get<Vec3>("plane point");
    const Vec3 nrm = r.get<Vec3>("plane normal");
    const int mat = r.get<std::int32_t>("plane material");
    pl.velocity = r.get<Vec3>("plane velocity");
    if (!same_bits(nrm, pl.normal) || mat != pl.material) r.mismatch("a plane wall has another normal or material");
  }
  s.plane_force_ = r.get_vec<Vec3>("plane forces");
  s.plane_ref_ = r.get_vec<Vec3>("plane reference points");
  if (s.plane_force_.size() != planes_.size() || (!s.plane_ref_.empty() && s.plane_ref_.size() != planes_.size()))
    r.mismatch("plane arrays of the wrong size");
  for (auto& m : s.meshes_) m.load_state(r);
  NeighborList& nl = s.nl_;
  nl.forget_bins();  // binned again from the reference positions when needed
  nl.offset = r.get_vec<int>("neighbour offsets");
  nl.j = r.get_vec<int>("neighbours");
  nl.hist = r.get_vec<ContactHistory>("contact histories");
  nl.t_offset = r.get_vec<int>("transposed offsets");
  nl.t_pos = r.get_vec<int>(version >= 4 ? "transposed positions" : "transposed entries");
  nl.set_built_ids(r.get_vec<std::int64_t>("neighbour list ids"));
  // Version 6 keeps the contact count of the last pass; older files the j
  // sides of every entry (counted below, as num_contacts did from them).
  std::vector<PairForce> old_pf;
  if (version >= 6)
    s.pair_contacts_ = long(r.get<std::int64_t>("pair contact count"));
  else
    old_pf = r.get_vec<PairForce>("pair forces");
  s.pair_force_.clear();
  s.cross_for_ = -1;  // indexed again from the list by the next force pass
  s.x_ref_ = r.get_vec<Vec3>("reference positions");
  s.slots_ = r.get_vec<WallSlot>("wall slots");
  s.slot_count_ = r.get_vec<int>("wall slot counts");
  s.slot_force_ = r.get_vec<SlotForce>("wall slot forces");
  s.wall_torque_ = r.get_vec<Vec3>("wall slot torques");
  s.slot_wear_ = r.get_vec<double>("wall slot wear rates");
  s.cand_off_ = r.get_vec<int>("candidate offsets");
  s.cand_ = r.get_vec<std::int64_t>("candidates");
  if (version >= 4) {
    s.x_cref_ = r.get_vec<Vec3>("wall-candidate reference positions");
    s.cand_excess_ = r.get<double>("wall-candidate reference offset");
    s.wall_searches_ = long(r.get<std::int64_t>("wall-candidate searches"));
  } else {  // version 3 searched the wall candidates at every rebuild only
    s.x_cref_ = s.x_ref_;
    s.cand_excess_ = 0;
    s.wall_searches_ = s.rebuilds_;
  }
  s.extra_.clear();
  s.forget_tracking();  // the next step searches every fast particle again
  if (version >= 5) {
    const auto a = r.get_vec<int>("extra pair firsts");
    const auto b = r.get_vec<int>("extra pair seconds");
    const auto hs = r.get_vec<ContactHistory>("extra pair histories");
    if (b.size() != a.size() || hs.size() != a.size()) r.mismatch("extra pair arrays of different lengths");
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (a[k] < 0 || a[k] >= b[k] || std::size_t(b[k]) >= p.x.size()) r.mismatch("extra pair out of range");
      if (k > 0 && std::make_pair(a[k - 1], b[k - 1]) >= std::make_pair(a[k], b[k]))
        r.mismatch("extra pairs not sorted");
      s.extra_.push_back({a[k], b[k], hs[k]});
    }
  }
  // Per-particle sums of the extra pairs are recomputed by the next force pass.
  s.extra_f_.clear(), s.extra_t_.clear(), s.extra_flag_.clear(), s.extra_touched_.clear();
  s.fast_flag_.clear();
  if (!r.at_end()) r.mismatch("unexpected bytes after the last array");

  // Structural checks, so that a bad file cannot index out of bounds later.
  const bool built = !nl.offset.empty();
  const std::size_t npairs = nl.j.size();
  auto csr_ok = [](const std::vector<int>& off, std::size_t rows, std::size_t total) {
    if (off.size() != rows + 1 || off[0] != 0 || std::size_t(off[rows]) != total) return false;
    for (std::size_t k = 0; k < rows; ++k)
      if (off[k + 1] < off[k]) return false;
    return true;
  };
  if (built && (!csr_ok(nl.offset, n, npairs) || !csr_ok(nl.t_offset, n, npairs) || nl.hist.size() != npairs ||
                nl.t_pos.size() != npairs || (version < 6 && old_pf.size() != npairs) || s.x_ref_.size() != n ||
                s.x_cref_.size() != n))
    r.mismatch("inconsistent neighbour list");
  for (int jj : nl.j)
    if (jj < 0 || std::size_t(jj) >= n) r.mismatch("neighbour index out of range");
  if (nl.built_ids().size() > n) r.mismatch("neighbour list ids out of range");
  for (int e : nl.t_pos)
    if (e < 0 || std::size_t(e) >= npairs) r.mismatch("transposed index out of range");
  if (version == 3) {  // entry per transposed slot and pair forces in entry order -> slot per entry, slot order
    const std::vector<int> entry = nl.t_pos;
    const std::vector<PairForce> pf = old_pf;
    for (std::size_t q = 0; q < npairs; ++q) {
      nl.t_pos[entry[q]] = int(q);
      old_pf[q] = pf[entry[q]];
    }
  }
  if (version < 6) {  // touching: a non-zero force or history (extra pairs: a history)
    long c = 0;
    for (std::size_t k = 0; k < npairs; ++k)
      c += norm2(old_pf[std::size_t(nl.t_pos[k])].f) != 0 || any_history(nl.hist[k]);
    for (const auto& x : s.extra_) c += any_history(x.h);
    s.pair_contacts_ = c;
  }
  if (s.slots_.size() != n * cfg_.wall_slots || s.slot_count_.size() != n || s.slot_force_.size() != n * cfg_.wall_slots ||
      (!s.wall_torque_.empty() && s.wall_torque_.size() != n * cfg_.wall_slots))
    r.mismatch("wall slot arrays of the wrong size");
  if (!s.bonds_.empty() && (s.bond_force_.size() != s.bonds_.size() || !csr_ok(s.bond_off_, n, s.bond_ref_.size()) ||
                            (built && s.bonded_entry_.size() != npairs)))
    r.mismatch("inconsistent bond arrays");
  for (int q : s.bond_ref_)
    if (q < 0 || std::size_t(q >> 1) >= s.bonds_.size()) r.mismatch("bond reference out of range");
  for (const Bond& bd : s.bonds_)
    if (bd.entry >= 0 && std::size_t(bd.entry) >= npairs) r.mismatch("bond entry out of range");
  for (int c : s.slot_count_)
    if (c < 0 || c > cfg_.wall_slots) r.mismatch("wall slot count out of range");
  if (!s.cand_off_.empty() && !csr_ok(s.cand_off_, n, s.cand_.size())) r.mismatch("inconsistent wall candidates");
  for (std::int64_t key : s.cand_) {
    const bool plane = key >= 0 && key < std::int64_t(planes_.size());
    const std::int64_t m = (key >> 32) - 1, t = key & 0xffffffff;
    const bool mesh = m >= 0 && m < std::int64_t(meshes_.size()) && t < std::int64_t(meshes_[m].num_triangles());
    if (!plane && !mesh) r.mismatch("wall candidate key out of range");
  }

  // Observers and the thread count stay those of this simulation.
  s.observers_ = std::move(observers_);
  s.observer_every_ = std::move(observer_every_);
  s.cfg_.threads = cfg_.threads;
  *this = std::move(s);
}

}  // namespace biotill::dem
