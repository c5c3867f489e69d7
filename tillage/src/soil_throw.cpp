#include "biotill/tillage/soil_throw.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "biotill/common/error.hpp"
#include "checks.hpp"

namespace biotill::tillage {

SoilThrow soil_thrown(const std::vector<std::vector<dem::Vec3>>& frames, const std::vector<double>& mass_kg,
                      const Plane& plane) {
  if (frames.size() < 2)
    throw InputError(fmt::format("soil throw needs >= 2 position frames (initial and final), got {}", frames.size()));
  detail::require_nonempty(frames[0].size(), "position frame 0");
  for (std::size_t f = 1; f < frames.size(); ++f)
    detail::require_same_size(frames[f].size(), fmt::format("position frame {}", f), frames[0].size(),
                              "position frame 0");
  detail::require_same_size(mass_kg.size(), "mass_kg", frames[0].size(), "position frame 0");
  const double nn = dem::norm(plane.normal);
  if (!(nn > 0) || !std::isfinite(nn)) throw InputError("plane normal must be a finite non-zero vector");
  const dem::Vec3 n = (1.0 / nn) * plane.normal;
  auto side = [&](dem::Vec3 p) { return dem::dot(p - plane.point_m, n); };

  SoilThrow out;
  out.particles = frames[0].size();
  std::vector<double> dist;
  for (std::size_t i = 0; i < out.particles; ++i) {
    if (side(frames[0][i]) >= 0) continue;
    bool crossed = false;
    for (std::size_t f = 1; f < frames.size() && !crossed; ++f) crossed = side(frames[f][i]) >= 0;
    if (!crossed) continue;
    ++out.crossed_count;
    out.crossed_mass_kg += mass_kg[i];
    const dem::Vec3 d = frames.back()[i] - frames[0][i];
    dist.push_back(std::hypot(d.x, d.y));
  }
  if (!dist.empty()) {
    double sum = 0;
    for (double d : dist) sum += d;
    out.throw_distance_mean_m = sum / static_cast<double>(dist.size());
    out.throw_distance_max_m = *std::max_element(dist.begin(), dist.end());
    double dev2 = 0;
    for (double d : dist) dev2 += (d - out.throw_distance_mean_m) * (d - out.throw_distance_mean_m);
    out.throw_distance_std_m = std::sqrt(dev2 / static_cast<double>(dist.size()));
  }
  return out;
}

}  // namespace biotill::tillage
