#include "biotill/tillage/wear_regions.hpp"

#include <cmath>

#include <fmt/format.h>

#include "biotill/common/error.hpp"
#include "checks.hpp"

namespace biotill::tillage {
namespace {

constexpr std::array<const char*, kBladeRegions> kNames = {"side_cutting_edge", "bending_zone", "sidelong_edge",
                                                           "body"};

}  // namespace

const char* region_name(BladeRegion r) { return kNames[static_cast<std::size_t>(r)]; }

BladeRegion parse_region(const std::string& label) {
  for (std::size_t k = 0; k < kBladeRegions; ++k)
    if (label == kNames[k]) return static_cast<BladeRegion>(k);
  throw InputError(fmt::format("unknown blade region '{}'; expected one of side_cutting_edge, bending_zone, "
                               "sidelong_edge, body",
                               label));
}

RegionWear wear_by_region(const std::vector<double>& wear_m3, const std::vector<std::string>& triangle_region) {
  detail::require_nonempty(wear_m3.size(), "per-triangle wear_m3");
  detail::require_same_size(wear_m3.size(), "per-triangle wear_m3", triangle_region.size(),
                            "triangle region labels");
  RegionWear out;
  for (std::size_t t = 0; t < wear_m3.size(); ++t) {
    if (!(wear_m3[t] >= 0) || !std::isfinite(wear_m3[t]))
      throw InputError(fmt::format("triangle {} has wear {} m^3; wear must be finite and >= 0", t, wear_m3[t]));
    BladeRegion r;
    try {
      r = parse_region(triangle_region[t]);
    } catch (const InputError& e) {
      throw InputError(fmt::format("triangle {}: {}", t, e.what()));
    }
    out.volume_m3[static_cast<std::size_t>(r)] += wear_m3[t];
    out.total_m3 += wear_m3[t];
  }
  if (out.total_m3 > 0) {
    out.fractions_defined = true;
    for (std::size_t k = 0; k < kBladeRegions; ++k) out.fraction[k] = out.volume_m3[k] / out.total_m3;
  }
  return out;
}

}  // namespace biotill::tillage
