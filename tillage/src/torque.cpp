#include "biotill/tillage/torque.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "biotill/common/error.hpp"
#include "checks.hpp"

namespace biotill::tillage {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

void check_series(const std::vector<double>& t, const std::vector<double>& T) {
  detail::require_nonempty(t.size(), "time series t_s");
  detail::require_same_size(t.size(), "time series t_s", T.size(), "torque series torque_Nm");
}

void check_window(TimeWindow w) {
  detail::require_finite(w.t_begin_s, "window t_begin_s");
  detail::require_finite(w.t_end_s, "window t_end_s");
  if (!(w.t_end_s > w.t_begin_s))
    throw InputError(fmt::format("window [{}, {}] s has zero or negative length", w.t_begin_s, w.t_end_s));
}

bool inside(double t, TimeWindow w) { return t >= w.t_begin_s && t <= w.t_end_s; }

}  // namespace

std::vector<double> resisting_torque_about_axis(const std::vector<dem::Vec3>& torque_on_blade_Nm,
                                                dem::Vec3 rotation_axis) {
  detail::require_nonempty(torque_on_blade_Nm.size(), "torque series torque_on_blade_Nm");
  const double n = dem::norm(rotation_axis);
  if (!(n > 0) || !std::isfinite(n)) throw InputError("rotation_axis must be a finite non-zero vector");
  const dem::Vec3 w = (1.0 / n) * rotation_axis;
  std::vector<double> out;
  out.reserve(torque_on_blade_Nm.size());
  // Soil resisting the rotation pushes against ω: its torque along ω̂ is negative.
  for (const auto& tau : torque_on_blade_Nm) out.push_back(-dem::dot(tau, w));
  return out;
}

TimeWindow skip_revolutions(const std::vector<double>& t_s, double rpm, double revolutions) {
  detail::require_nonempty(t_s.size(), "time series t_s");
  detail::require_positive(rpm, "rotational speed rpm");
  if (!(revolutions >= 0)) throw InputError(fmt::format("revolutions to skip must be >= 0, got {}", revolutions));
  TimeWindow w{t_s.front() + revolutions * 60.0 / rpm, t_s.back()};
  if (!(w.t_end_s > w.t_begin_s))
    throw InputError(fmt::format("series ends at t = {} s, before {} revolution(s) at {} rpm are over (t = {} s)",
                                 t_s.back(), revolutions, rpm, w.t_begin_s));
  return w;
}

TorqueStats torque_stats(const std::vector<double>& t_s, const std::vector<double>& torque_Nm, TimeWindow window) {
  check_series(t_s, torque_Nm);
  check_window(window);
  TorqueStats s;
  s.window = window;
  double sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (!inside(t_s[i], window)) continue;
    const double T = torque_Nm[i];
    sum += T;
    sum2 += T * T;
    s.peak_Nm = std::max(s.peak_Nm, std::abs(T));
    ++s.samples;
  }
  if (s.samples == 0)
    throw InputError(fmt::format("no torque sample in window [{}, {}] s", window.t_begin_s, window.t_end_s));
  const double n = static_cast<double>(s.samples);
  s.mean_Nm = sum / n;
  s.rms_Nm = std::sqrt(sum2 / n);
  // Two-pass for the deviation: sum2/n − mean² loses digits when std ≪ mean.
  double dev2 = 0;
  for (std::size_t i = 0; i < t_s.size(); ++i)
    if (inside(t_s[i], window)) dev2 += (torque_Nm[i] - s.mean_Nm) * (torque_Nm[i] - s.mean_Nm);
  s.std_Nm = std::sqrt(dev2 / n);
  return s;
}

std::vector<AngleBin> torque_vs_angle(const std::vector<double>& t_s, const std::vector<double>& torque_Nm,
                                      double rpm, TimeWindow window, std::size_t bins, double theta0_rad) {
  check_series(t_s, torque_Nm);
  check_window(window);
  detail::require_positive(rpm, "rotational speed rpm");
  if (bins == 0) throw InputError("number of angle bins must be >= 1, got 0");
  const double omega = kTwoPi * rpm / 60.0;
  const double width = kTwoPi / static_cast<double>(bins);
  std::vector<AngleBin> out(bins);
  std::vector<double> sum(bins, 0.0);
  for (std::size_t k = 0; k < bins; ++k) {
    out[k].angle_lo_rad = width * static_cast<double>(k);
    out[k].angle_hi_rad = width * static_cast<double>(k + 1);
  }
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (!inside(t_s[i], window)) continue;
    double theta = std::fmod(theta0_rad + omega * t_s[i], kTwoPi);
    if (theta < 0) theta += kTwoPi;
    const auto k = std::min(bins - 1, static_cast<std::size_t>(theta / width));
    sum[k] += torque_Nm[i];
    ++out[k].samples;
  }
  for (std::size_t k = 0; k < bins; ++k) {
    if (out[k].samples == 0)
      throw InputError(fmt::format("angle bin {} [{:.4f}, {:.4f}) rad has no torque sample; use fewer than {} bins "
                                   "or a longer window",
                                   k, out[k].angle_lo_rad, out[k].angle_hi_rad, bins));
    out[k].mean_torque_Nm = sum[k] / static_cast<double>(out[k].samples);
  }
  return out;
}

double shaft_power_W(double rpm, double torque_Nm) {
  detail::require_finite(rpm, "rotational speed rpm");
  detail::require_finite(torque_Nm, "torque_Nm");
  return kTwoPi * rpm * torque_Nm / 60.0;
}

double specific_energy_J_per_m3(double power_W, double forward_speed_m_s, double tilled_area_m2) {
  detail::require_finite(power_W, "power_W");
  detail::require_positive(forward_speed_m_s, "forward speed forward_speed_m_s");
  detail::require_positive(tilled_area_m2, "tilled cross-section tilled_area_m2");
  // Soil volume tilled per second is v·A (m³/s); P over it is J/m³.
  return power_W / (forward_speed_m_s * tilled_area_m2);
}

}  // namespace biotill::tillage
