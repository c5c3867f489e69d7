// insertions[].file: spheres placed exactly as a particle CSV gives them
// (the particles.csv a run writes with outputs.particles_csv), so a bed
// settled once can start many runs, in biotill and in LIGGGHTS alike.
#include <cmath>
#include <filesystem>

#include "biotill/common/csv.hpp"
#include "biotill/common/error.hpp"
#include "biotill/dem/size_distribution.hpp"
#include "deck_internal.hpp"

namespace biotill::dem::detail {

namespace fs = std::filesystem;

void load_particle_file(const Reader& r, const YAML::Node& n, const Where& w, const Deck& d, DeckInsertion& ins) {
  const Where wf = w.key("file");
  const std::string file = r.string(n, w, "file");
  fs::path p(file);
  if (p.is_relative()) p = fs::path(d.path).parent_path() / p;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) r.fail(n["file"], wf, "particle file '" + file + "' not found (looked for " + p.string() + ")");
  const DeckTemplate& t = d.template_named(ins.template_name);
  if (t.is_clump())
    r.fail(n["template"], w.key("template"),
           "template '" + t.name + "' is a clump; a particle file holds single spheres");
  CsvTable tab;
  try {
    tab = read_numeric_csv(p);
  } catch (const InputError& e) {
    r.fail(n["file"], wf, e.what());
  }
  auto has = [&](const char* name) {
    for (const auto& c : tab.columns)
      if (c == name) return true;
    return false;
  };
  for (const char* c : {"x_m", "y_m", "z_m", "radius_m"})
    if (!has(c)) r.fail(n["file"], wf, p.string() + ": no column '" + c + "' (needs x_m, y_m, z_m, radius_m)");
  if (tab.rows.empty()) r.fail(n["file"], wf, p.string() + ": no particles");
  const auto x = tab.values("x_m"), y = tab.values("y_m"), z = tab.values("z_m"), rad = tab.values("radius_m");
  const bool vel = has("vx_m_s") && has("vy_m_s") && has("vz_m_s");
  const bool spin = has("wx_rad_s") && has("wy_rad_s") && has("wz_rad_s");
  std::vector<double> vx, vy, vz, wx, wy, wz;
  if (vel) vx = tab.values("vx_m_s"), vy = tab.values("vy_m_s"), vz = tab.values("vz_m_s");
  if (spin) wx = tab.values("wx_rad_s"), wy = tab.values("wy_rad_s"), wz = tab.values("wz_rad_s");
  // The deck's time step is checked against the template's smallest sphere:
  // a smaller sphere in the file would void that check.
  const double lo = t.radius * min_factor(t.size), hi = t.radius * max_factor(t.size);
  for (std::size_t i = 0; i < rad.size(); ++i) {
    if (!(rad[i] >= lo * (1 - 1e-9) && rad[i] <= hi * (1 + 1e-9)))
      r.fail(n["file"], wf,
             p.string() + ":" + std::to_string(tab.line_of_row[i]) + ": radius_m = " + std::to_string(rad[i]) +
                 " lies outside template '" + t.name + "' sizes [" + std::to_string(lo) + ", " + std::to_string(hi) +
                 "] m");
    ins.file_x.push_back({x[i], y[i], z[i]});
    ins.file_radius.push_back(rad[i]);
    ins.file_v.push_back(vel ? Vec3{vx[i], vy[i], vz[i]} : Vec3{});
    ins.file_w.push_back(spin ? Vec3{wx[i], wy[i], wz[i]} : Vec3{});
  }
  ins.file = p.string();
}

}  // namespace biotill::dem::detail
