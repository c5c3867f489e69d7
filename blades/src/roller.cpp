#include "biotill/blades/roller.hpp"

#include <fmt/format.h>

#include <cmath>

#include "biotill/common/atomic_write.hpp"
#include "biotill/blades/blade.hpp"
#include "biotill/common/error.hpp"
#include "biotill/geometry/checks.hpp"

namespace biotill::blades {

RollerSpec roller_preset(const std::string& name) {
  if (name == "seed000") return {10, 1, 80, 72, HandPattern::Split};
  if (name == "seed002") return {10, 2, 33, 72, HandPattern::Alternate};
  throw InputError("roller preset '" + name + "' is not known (valid: seed000, seed002)");
}

geometry::TriMesh build_roller_mesh(const std::string& type, const std::vector<std::string>& settings,
                                    const RollerSpec& spec) {
  const auto placements = place_blades(spec);
  Params p = blade_params(type);
  for (const auto& t : settings) p.assign(t);
  p.set("hand", "right");
  const Blade right = build_blade(type, p);
  p.set("hand", "left");
  const Blade left = build_blade(type, p);
  geometry::TriMesh all = roller_mesh(right.mesh, left.mesh, placements);
  const geometry::MeshCheck c = geometry::check_mesh(all);
  if (!c.valid()) {
    std::string why;
    for (const auto& e : c.problems) why += (why.empty() ? "" : "; ") + e;
    throw InputError("the blades of this roller overlap or the mesh is invalid: " + why +
                     " (increase the flange spacing or change the phase step)");
  }
  return all;
}

HandPattern parse_hand_pattern(const std::string& s) {
  if (s == "alternate") return HandPattern::Alternate;
  if (s == "split") return HandPattern::Split;
  if (s == "right") return HandPattern::AllRight;
  if (s == "left") return HandPattern::AllLeft;
  throw InputError(fmt::format("hands = '{}': expected alternate, split, right or left", s));
}

std::vector<Placement> place_blades(const RollerSpec& s) {
  if (s.blades < 1) throw InputError(fmt::format("blades = {}: at least 1", s.blades));
  if (s.per_flange < 1) throw InputError(fmt::format("per-flange = {}: at least 1", s.per_flange));
  if (s.blades % s.per_flange != 0)
    throw InputError(fmt::format("blades = {} is not a multiple of per-flange = {}", s.blades, s.per_flange));
  if (!(s.flange_spacing_mm > 0)) throw InputError(fmt::format("flange-spacing = {} mm: must be > 0", s.flange_spacing_mm));
  const int flanges = s.blades / s.per_flange;
  std::vector<Placement> out;
  for (int k = 0; k < flanges; ++k) {
    const double y = (k - 0.5 * (flanges - 1)) * s.flange_spacing_mm;
    // Split: the two halves wind in opposite senses from the middle (double spiral).
    const bool left_half = 2 * k < flanges;
    const int step_index = s.hands == HandPattern::Split ? (left_half ? flanges / 2 - 1 - k : k - (flanges + 1) / 2) : k;
    for (int j = 0; j < s.per_flange; ++j) {
      Placement p;
      p.index = static_cast<int>(out.size());
      p.flange = k;
      p.y_mm = y;
      p.phase_deg = std::fmod(step_index * s.phase_step_deg + j * 360.0 / s.per_flange, 360.0);
      if (p.phase_deg < 0) p.phase_deg += 360;
      switch (s.hands) {
        case HandPattern::Alternate: p.left = j % 2 == 1; break;
        case HandPattern::Split: p.left = left_half; break;
        case HandPattern::AllRight: p.left = false; break;
        case HandPattern::AllLeft: p.left = true; break;
      }
      const double a = p.phase_deg * M_PI / 180, c = std::cos(a), sn = std::sin(a);
      p.rotation = {c, 0, sn, 0, 1, 0, -sn, 0, c};  // about +y, +z towards +x
      p.translation_mm = {0, y, 0};
      out.push_back(p);
    }
  }
  return out;
}

geometry::TriMesh roller_mesh(const geometry::TriMesh& right, const geometry::TriMesh& left,
                              const std::vector<Placement>& placements) {
  geometry::TriMesh all;
  for (const auto& p : placements) {
    geometry::TriMesh b = p.left ? left : right;
    geometry::transform(b, p.rotation, p.translation_mm);
    geometry::append(all, b);
  }
  return all;
}

void write_placements_csv(const std::filesystem::path& path, const std::vector<Placement>& placements,
                          const std::string& right_mesh, const std::string& left_mesh) {
  std::string s = fmt::format(
      "# biotill roller: blade meshes right={} left={}; p_roller = R p_blade + t (mm); shaft axis y; phase about +y "
      "(+z towards +x)\n",
      right_mesh, left_mesh);
  s += "index,flange,hand,y_mm,phase_deg,r11,r12,r13,r21,r22,r23,r31,r32,r33,tx_mm,ty_mm,tz_mm\n";
  for (const auto& p : placements) {
    s += fmt::format("{},{},{},{:.9g},{:.9g}", p.index, p.flange, p.left ? "left" : "right", p.y_mm, p.phase_deg);
    for (double r : p.rotation) s += fmt::format(",{:.12g}", r);
    for (double t : p.translation_mm) s += fmt::format(",{:.9g}", t);
    s += "\n";
  }
  write_file_atomic(path, s);
}

}  // namespace biotill::blades
