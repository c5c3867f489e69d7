#include "biotill/dem/particle_csv.hpp"

#include <fmt/format.h>

#include "biotill/common/atomic_write.hpp"
#include "biotill/common/error.hpp"

namespace biotill::dem {

const char* particle_csv_header() {
  return "id,material,x_m,y_m,z_m,radius_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s";
}

void write_particle_csv(const std::filesystem::path& file, const std::vector<ParticleRow>& rows,
                        const std::string& comment) {
  std::string out;
  out.reserve(rows.size() * 200 + 512);
  std::size_t a = 0;
  while (a < comment.size()) {  // one '#' line per comment line
    std::size_t b = comment.find('\n', a);
    if (b == std::string::npos) b = comment.size();
    out += "# " + comment.substr(a, b - a) + "\n";
    a = b + 1;
  }
  out += particle_csv_header();
  out += "\n";
  for (const auto& r : rows)
    // 17 significant digits: the positions round-trip bit for bit.
    out += fmt::format("{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", r.id,
                       r.material, r.x.x, r.x.y, r.x.z, r.radius, r.v.x, r.v.y, r.v.z, r.w.x, r.w.y, r.w.z);
  write_file_atomic(file, out);
}

std::vector<ParticleRow> particle_rows(const Simulation& sim) {
  const Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.body[i] >= 0)
      throw InputError("particles.csv: the simulation holds clumps; only free spheres can be written");
  std::vector<ParticleRow> rows(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto id = p.id[i];
    if (id < 0 || std::size_t(id) >= p.size())
      throw InputError("particles.csv: particle ids are not 0 .. n-1 (internal)");
    rows[std::size_t(id)] = {id, p.type[i], p.x[i], p.v[i], p.w[i], p.radius[i]};
  }
  return rows;
}

}  // namespace biotill::dem
