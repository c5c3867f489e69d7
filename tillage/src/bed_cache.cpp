// Bed cache: key = FNV-1a-64 of a canonical text of every input that defines
// a bed; file = "BTBED002", u64 payload size, u64 FNV checksum, payload
// (metadata doubles, u32 length + the build identity that prepared it, u64
// count, per particle x y z r as doubles + i32 material), native byte order.
// A foreign or corrupt file is a miss.
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "biotill/common/atomic_write.hpp"
#include "biotill/common/error.hpp"
#include "biotill/tillage/soil_bin.hpp"

namespace biotill::tillage {

namespace {
// Bump when the preparation procedure or the engine changes results.
constexpr const char* kEngineVersion = "biotill-dem-0.1.0/bed-2";
constexpr char kMagic[8] = {'B', 'T', 'B', 'E', 'D', '0', '0', '2'};

void spec_text(std::ostream& o, const dem::ContactModelSpec& s) {
  o << int(s.normal) << ' ' << int(s.tangential) << ' ' << int(s.cohesion) << ' ' << int(s.rolling) << ' '
    << s.restitution << ' ' << s.friction << ' ' << s.rolling_friction << ' ' << s.cohesion_energy_density << ' '
    << s.surface_energy << ' ' << s.characteristic_velocity << ' ' << s.coefficient_max_elastic_stiffness << ' '
    << s.coefficient_adhesion_stiffness << ' ' << s.coefficient_plasticity_depth << ' '
    << s.tangential_stiffness_factor << ' ' << s.tangential_damping << ' ' << s.tangential_reduce << '\n';
}

void size_text(std::ostream& o, const dem::SizeDistribution& d) {
  o << int(d.kind) << ' ' << d.min << ' ' << d.max << ' ' << d.mean << ' ' << d.sd << '\n';
}

template <class T>
void put(std::string& s, const T& v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
bool get(const std::string& s, std::size_t& at, T& v) {
  if (at + sizeof(T) > s.size()) return false;
  std::memcpy(&v, s.data() + at, sizeof(T));
  at += sizeof(T);
  return true;
}
}  // namespace

namespace detail {
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

std::string bed_key_text(const BinSpec& spec) {
  const SoilPreset p = spec.values ? *spec.values : soil_preset(spec.preset, spec.scale);
  std::ostringstream o;
  o.precision(17);
  o << kEngineVersion << '\n' << p.name << ' ' << scale_name(spec.scale) << '\n';
  for (const auto& m : p.materials)
    o << m.name << ' ' << m.density << ' ' << m.youngs_modulus << ' ' << m.poisson_ratio << ' ' << m.yield_strength << '\n';
  o << p.tool_material << '\n';
  spec_text(o, p.default_law);
  for (const auto& l : p.laws) o << l.a << ' ' << l.b << ' ', spec_text(o, l.spec);
  o << p.nominal_radius << '\n';
  size_text(o, p.size);
  for (const auto& L : p.layers) o << L.name << ' ' << L.top << ' ' << L.bottom << ' ' << L.material << ' ' << L.bonded << '\n';
  for (const auto& i : p.inclusions)
    o << i.name << ' ' << i.material << ' ' << i.layer << ' ' << i.count_fraction << ' ' << i.nominal_radius << '\n', size_text(o, i.size);
  if (p.bond) o << "bond " << p.bond->normal_stiffness << ' ' << p.bond->shear_stiffness << ' ' << p.bond->critical_normal_stress << ' '
                << p.bond->critical_shear_stress << ' ' << p.bond->radius_multiplier << '\n';
  o << p.bulk_density << '\n';
  const BinSize b = spec.size ? *spec.size : p.bin;
  o << "bin " << b.length << ' ' << b.width << ' ' << b.depth << '\n';
  o << spec.radius_scale << ' ' << spec.seed << ' ' << spec.overfill << ' ' << spec.count << ' ' << spec.insert_solid_fraction << ' '
    << spec.default_solid_fraction << ' ' << spec.dt_fraction << '\n';
  const auto& c = spec.settle;
  o << int(c.mode) << ' ' << c.check_interval << ' ' << c.min_time << ' ' << c.max_time << ' ' << c.time << ' '
    << c.speed_percentile << ' ' << c.max_speed << ' ' << c.max_rms_speed << ' ' << c.contact_rise << '\n';
  return o.str();  // threads are not part of it: results do not depend on them
}

std::string encode_bed(const SoilBed& bed) {
  std::string pl;
  for (double v : {bed.size.length, bed.size.width, bed.size.depth, bed.dt, bed.settle_time, double(bed.contacts),
                   bed.kinetic_energy, bed.bulk_density})
    put(pl, v);
  put(pl, std::uint32_t(bed.build.size()));
  pl += bed.build;
  put(pl, std::uint64_t(bed.particles.size()));
  for (const auto& q : bed.particles) {
    put(pl, q.x.x), put(pl, q.x.y), put(pl, q.x.z), put(pl, q.radius);
    put(pl, std::int32_t(q.material));
  }
  std::string out(kMagic, 8);
  put(out, std::uint64_t(pl.size()));
  put(out, fnv1a(pl));
  return out + pl;
}

bool decode_bed(const std::string& data, SoilBed& bed) {
  if (data.size() < 24 || std::memcmp(data.data(), kMagic, 8) != 0) return false;
  std::size_t at = 8;
  std::uint64_t n = 0, sum = 0;
  get(data, at, n), get(data, at, sum);
  if (data.size() != 24 + n) return false;
  const std::string pl = data.substr(24);
  if (fnv1a(pl) != sum) return false;
  at = 0;
  double meta[8];
  for (double& v : meta)
    if (!get(pl, at, v)) return false;
  std::uint32_t blen = 0;
  if (!get(pl, at, blen) || blen > 4096 || at + blen > pl.size()) return false;
  bed.build = pl.substr(at, blen);
  at += blen;
  std::uint64_t count = 0;
  if (!get(pl, at, count) || pl.size() != at + count * (4 * sizeof(double) + sizeof(std::int32_t))) return false;
  std::vector<BedParticle> ps(count);
  for (auto& q : ps) {
    std::int32_t m = 0;
    get(pl, at, q.x.x), get(pl, at, q.x.y), get(pl, at, q.x.z), get(pl, at, q.radius), get(pl, at, m);
    if (m < 0 || m >= int(bed.preset.materials.size())) return false;
    q.material = m;
  }
  bed.particles = std::move(ps);
  bed.dt = meta[3];
  bed.settle_time = meta[4];
  bed.contacts = std::size_t(meta[5]);
  bed.kinetic_energy = meta[6];
  bed.bulk_density = meta[7];
  return true;
}

std::string read_cache_file(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  if (!in) throw IoError("soil bed cache: cannot read " + f.string());
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_cache_file(const std::filesystem::path& f, const std::string& data) {
  std::error_code ec;
  std::filesystem::create_directories(f.parent_path(), ec);
  if (ec) throw IoError("soil bed cache: cannot create " + f.parent_path().string() + ": " + ec.message());
  write_file_atomic(f, data);
}
}  // namespace detail

std::string bed_key(const BinSpec& spec) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(detail::fnv1a(detail::bed_key_text(spec))));
  return buf;
}

}  // namespace biotill::tillage
