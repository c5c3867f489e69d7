#pragma once
// Wear per blade region (docs/metrics.md §9; seed 002 §3.1: wear falls on
// the side cutting edge, the bending zone edge and the sidelong edge; the
// blade body wears little).
#include <array>
#include <string>
#include <vector>

namespace biotill::tillage {

enum class BladeRegion { kSideCuttingEdge = 0, kBendingZone = 1, kSidelongEdge = 2, kBody = 3 };
inline constexpr std::size_t kBladeRegions = 4;

/// "side_cutting_edge", "bending_zone", "sidelong_edge", "body".
const char* region_name(BladeRegion r);
/// Inverse of region_name; throws InputError naming the label and the valid ones.
BladeRegion parse_region(const std::string& label);

struct RegionWear {
  std::array<double, kBladeRegions> volume_m3{};  ///< per region, indexed by BladeRegion
  std::array<double, kBladeRegions> fraction{};   ///< volume / total; all 0 when total is 0
  double total_m3 = 0;
  bool fractions_defined = false;  ///< false when the blade did not wear at all
};

/// Sums per-triangle wear volumes (m³, e.g. the DEM's Archard wear) into
/// regions by the triangle's label. Throws InputError on empty or mismatched
/// arrays, a negative or non-finite wear, or an unknown label (naming the
/// triangle).
RegionWear wear_by_region(const std::vector<double>& wear_m3, const std::vector<std::string>& triangle_region);

}  // namespace biotill::tillage
