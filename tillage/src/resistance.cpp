#include "biotill/tillage/resistance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "biotill/common/error.hpp"
#include "checks.hpp"

namespace biotill::tillage {
namespace {

dem::Vec3 unit(dem::Vec3 v, const char* name) {
  const double n = dem::norm(v);
  if (!(n > 0) || !std::isfinite(n))
    throw InputError(fmt::format("resistance frame direction '{}' must be a finite non-zero vector", name));
  return (1.0 / n) * v;
}

struct Frame {
  dem::Vec3 f, u, i;
};

Frame checked(const ResistanceFrame& in) {
  Frame fr{unit(in.forward, "forward"), unit(in.up, "up"), unit(in.inward, "inward")};
  auto orth = [](dem::Vec3 a, dem::Vec3 b, const char* na, const char* nb) {
    if (std::abs(dem::dot(a, b)) > 1e-6)
      throw InputError(fmt::format("resistance frame directions '{}' and '{}' are not orthogonal (cos = {:.3g})", na,
                                   nb, dem::dot(a, b)));
  };
  orth(fr.f, fr.u, "forward", "up");
  orth(fr.f, fr.i, "forward", "inward");
  orth(fr.u, fr.i, "up", "inward");
  return fr;
}

void accumulate(ComponentStats& s, double v, bool first) {
  if (first) {
    s.min_N = s.max_N = v;
  } else {
    s.min_N = std::min(s.min_N, v);
    s.max_N = std::max(s.max_N, v);
  }
  s.mean_N += v;
  s.peak_abs_N = std::max(s.peak_abs_N, std::abs(v));
}

}  // namespace

ThreeAxisResistance three_axis_resistance(const std::vector<dem::Vec3>& force_on_blade_N,
                                          const ResistanceFrame& frame) {
  detail::require_nonempty(force_on_blade_N.size(), "force series force_on_blade_N");
  const Frame fr = checked(frame);
  ThreeAxisResistance r;
  r.horizontal_N.reserve(force_on_blade_N.size());
  r.vertical_N.reserve(force_on_blade_N.size());
  r.lateral_N.reserve(force_on_blade_N.size());
  for (const auto& F : force_on_blade_N) {
    r.horizontal_N.push_back(dem::dot(F, fr.f));
    r.vertical_N.push_back(-dem::dot(F, fr.u));  // seed 002: downward is positive
    r.lateral_N.push_back(dem::dot(F, fr.i));
  }
  return r;
}

ThreeAxisStats three_axis_stats(const std::vector<double>& t_s, const std::vector<dem::Vec3>& force_on_blade_N,
                                const ResistanceFrame& frame, TimeWindow window) {
  detail::require_nonempty(t_s.size(), "time series t_s");
  detail::require_same_size(t_s.size(), "time series t_s", force_on_blade_N.size(), "force series force_on_blade_N");
  if (!(window.t_end_s > window.t_begin_s))
    throw InputError(
        fmt::format("window [{}, {}] s has zero or negative length", window.t_begin_s, window.t_end_s));
  const ThreeAxisResistance r = three_axis_resistance(force_on_blade_N, frame);
  ThreeAxisStats s;
  s.window = window;
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    if (t_s[k] < window.t_begin_s || t_s[k] > window.t_end_s) continue;
    const bool first = s.samples == 0;
    accumulate(s.horizontal, r.horizontal_N[k], first);
    accumulate(s.vertical, r.vertical_N[k], first);
    accumulate(s.lateral, r.lateral_N[k], first);
    ++s.samples;
  }
  if (s.samples == 0)
    throw InputError(fmt::format("no force sample in window [{}, {}] s", window.t_begin_s, window.t_end_s));
  const double n = static_cast<double>(s.samples);
  s.horizontal.mean_N /= n;
  s.vertical.mean_N /= n;
  s.lateral.mean_N /= n;
  return s;
}

}  // namespace biotill::tillage
