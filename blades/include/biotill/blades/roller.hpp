#pragma once
// Blades on a shaft (a roller): flanges along the y axis, blades per flange,
// a phase increment between flanges, and a left/right pattern.
//  seed 000: 10 blades, 5 left + 5 right, symmetric double spiral, 0.8 m shaft.
//  seed 002: herringbone; left and right 180° apart in one plane, 72° between
//            neighbours along a helix, 33 mm between planes.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "biotill/geometry/mesh.hpp"

namespace biotill::blades {

enum class HandPattern {
  Alternate,  ///< within a flange: right, left, right, ... (seed 002)
  Split,      ///< flanges on the -y half left, on the +y half right; phases mirrored (seed 000 double spiral)
  AllRight,
  AllLeft,
};
HandPattern parse_hand_pattern(const std::string& s);  ///< alternate, split, right, left

struct RollerSpec {
  int blades = 10;
  int per_flange = 2;
  double flange_spacing_mm = 33;
  double phase_step_deg = 72;
  HandPattern hands = HandPattern::Alternate;
};

struct Placement {
  int index = 0, flange = 0;
  bool left = false;
  double y_mm = 0, phase_deg = 0;
  std::array<double, 9> rotation{};  ///< row-major, blade frame -> roller frame
  geometry::Vec3 translation_mm{0, 0, 0};
};

/// Roller layouts of the seeds: "seed000" (10 blades, 1 per flange, 80 mm
/// apart, 72 deg steps, split hands: the 0.8 m double spiral) and "seed002"
/// (herringbone: 10 blades, 2 per flange 180 deg apart, 33 mm, 72 deg,
/// alternate hands). InputError naming the valid ones otherwise.
RollerSpec roller_preset(const std::string& name);

/// Right and left blades of `type` (blades/blade.hpp) with `settings`
/// ("key=value") on the placements of `spec`, as one mesh (mm, roller frame).
/// InputError when the blades overlap (the mesh check fails).
geometry::TriMesh build_roller_mesh(const std::string& type, const std::vector<std::string>& settings,
                                    const RollerSpec& spec);

/// InputError for blades < 1, per_flange < 1, blades not a multiple of
/// per_flange, spacing <= 0.
std::vector<Placement> place_blades(const RollerSpec& spec);

/// One mesh: every blade (right or left mesh) moved to its placement.
geometry::TriMesh roller_mesh(const geometry::TriMesh& right, const geometry::TriMesh& left,
                              const std::vector<Placement>& placements);

/// CSV: index,flange,hand,y_mm,phase_deg,r11..r33,tx_mm,ty_mm,tz_mm (p_roller = R p_blade + t).
void write_placements_csv(const std::filesystem::path& path, const std::vector<Placement>& placements,
                          const std::string& right_mesh, const std::string& left_mesh);

}  // namespace biotill::blades
