// Blade comparison on common beds (blade_comparison.hpp).
#include "biotill/studies/blade_comparison.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "biotill/common/atomic_write.hpp"
#include "biotill/common/build_id.hpp"
#include "biotill/common/error.hpp"
#include "biotill/doe/distributions.hpp"
#include "biotill/plot/figure.hpp"

namespace biotill::studies {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

geometry::TriMesh mesh_of(const std::string& blade) {
  const bool file = std::filesystem::exists(blade);
  return tillage::blade_mesh(blade, file ? std::vector<std::string>{} : tillage::dem_blade_settings());
}

std::string blade_label(const std::string& blade) {
  return std::filesystem::exists(blade) ? std::filesystem::path(blade).stem().string() : blade;
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? kNaN : s / double(v.size());
}

double sd_of(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  const double m = mean_of(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / double(v.size() - 1));
}

// Mean and t interval of the mean of v (NaN bounds below two values).
void t_interval(const std::vector<double>& v, double confidence, double& mean, double& lo, double& hi) {
  mean = mean_of(v);
  if (v.size() < 2) {
    lo = hi = kNaN;
    return;
  }
  const double n = double(v.size());
  const double half = doe::t_quantile(0.5 + confidence / 2, n - 1) * sd_of(v) / std::sqrt(n);
  lo = mean - half;
  hi = mean + half;
}

// Steady-window bite means: revolution k of the window is bite k.
std::vector<double> bite_means(const tillage::RotaryResult& r, int revolutions) {
  const double period = 2 * kPi / std::abs(r.omega);
  std::vector<double> sum(std::size_t(revolutions), 0.0), n(std::size_t(revolutions), 0.0);
  for (const auto& q : r.series) {
    if (q.t < r.t_steady || q.t > r.t_end) continue;
    const int b = std::clamp(int((q.t - r.t_steady) / period), 0, revolutions - 1);
    sum[std::size_t(b)] += q.drive_torque;
    n[std::size_t(b)] += 1;
  }
  std::vector<double> out;
  for (std::size_t b = 0; b < sum.size(); ++b)
    if (n[b] > 0) out.push_back(sum[b] / n[b]);
  return out;
}
}  // namespace

BladeDifference paired_difference(const std::vector<double>& blade, const std::vector<double>& reference,
                                  double confidence) {
  if (blade.size() != reference.size() || blade.empty())
    throw InputError(fmt::format("paired difference: {} values against {} reference values", blade.size(),
                                 reference.size()));
  BladeDifference d;
  for (std::size_t k = 0; k < blade.size(); ++k) {
    if (!(std::abs(reference[k]) > 0))
      throw NumericalError(fmt::format("blade comparison: the reference torque of unit {} is {} N m, so the "
                                       "difference in per cent is undefined",
                                       k + 1, reference[k]));
    d.per_unit.push_back(100.0 * (blade[k] - reference[k]) / reference[k]);
  }
  t_interval(d.per_unit, confidence, d.percent, d.ci_lo, d.ci_hi);
  d.resolved = std::isfinite(d.ci_lo) && (d.ci_lo > 0 || d.ci_hi < 0);
  return d;
}

void check_blade_comparison(const BladeComparisonSpec& spec) {
  if (spec.blades.size() < 2)
    throw InputError(fmt::format("blade comparison: {} blade(s) given; compare needs at least 2", spec.blades.size()));
  std::set<std::string> seen;
  for (const auto& b : spec.blades)
    if (!seen.insert(b).second) throw InputError("blade comparison: blade '" + b + "' is given twice");
  if (spec.beds < 1 || spec.beds > 1000)
    throw InputError(fmt::format("blade comparison: beds = {}: must be in 1..1000", spec.beds));
  if (!(spec.confidence > 0 && spec.confidence < 1))
    throw InputError(fmt::format("blade comparison: confidence = {}: must be in (0, 1)", spec.confidence));
  if (spec.beds == 1 && spec.rotary.steady_revolutions < 2)
    throw InputError("blade comparison: one bed and one steady revolution leave no spread to put an interval "
                     "on; use beds >= 2 or steady revolutions >= 2");
  const tillage::SoilBed planned = tillage::planned_bed(spec.bed);
  for (const auto& b : spec.blades) {
    tillage::RotarySpec rs = spec.rotary;
    rs.blade_mm = mesh_of(b);
    rs.blade_name = blade_label(b);
    tillage::plan_rotary(planned, rs);
  }
}

BladeComparison compare_blades(const BladeComparisonSpec& spec) {
  check_blade_comparison(spec);
  const auto t0 = std::chrono::steady_clock::now();
  BladeComparison out;
  out.confidence = spec.confidence;
  std::vector<tillage::RotarySpec> runs;
  for (const auto& b : spec.blades) {
    tillage::RotarySpec rs = spec.rotary;
    rs.blade_mm = mesh_of(b);
    rs.blade_name = blade_label(b);
    runs.push_back(std::move(rs));
    BladeTorque t;
    t.blade = b;
    out.torques.push_back(t);
  }
  const int nbins = 36;
  std::vector<std::vector<double>> asum(runs.size(), std::vector<double>(nbins, 0.0)),
      an(runs.size(), std::vector<double>(nbins, 0.0));
  for (int k = 0; k < spec.beds; ++k) {
    tillage::BinSpec bs = spec.bed;
    bs.seed = spec.bed.seed + std::uint64_t(k);
    if (spec.log) spec.log(fmt::format("bed {}/{} (seed {})", k + 1, spec.beds, bs.seed));
    const tillage::SoilBed bed = tillage::prepare_bed(bs, spec.bed_cache);
    out.bed_seeds.push_back(bs.seed);
    out.bed_particles.push_back(bed.particles.size());
    out.bed_keys.push_back(bed.key);
    for (std::size_t b = 0; b < runs.size(); ++b) {
      const tillage::RotaryResult r = tillage::run_rotary(bed, runs[b]);
      BladeTorque& t = out.torques[b];
      t.per_bed.push_back(r.mean_drive_torque);
      t.per_bite.push_back(bite_means(r, runs[b].steady_revolutions));
      for (const auto& q : r.series) {
        if (q.t < r.t_steady || q.t > r.t_end) continue;
        const double deg = std::fmod(std::abs(r.omega) * q.t * 180 / kPi, 360.0);
        const int bin = std::clamp(int(deg / 10), 0, nbins - 1);
        asum[b][std::size_t(bin)] += q.drive_torque;
        an[b][std::size_t(bin)] += 1;
      }
      if (spec.log)
        spec.log(fmt::format("  {}: mean drive torque {:.4g} N m ({} particles, {:.0f} s)", runs[b].blade_name,
                             r.mean_drive_torque, r.particles, r.wall_s));
    }
  }
  const bool by_bed = spec.beds >= 2;
  for (std::size_t b = 0; b < runs.size(); ++b) {
    BladeTorque& t = out.torques[b];
    const std::vector<double>& units = by_bed ? t.per_bed : t.per_bite.front();
    double m = 0;
    t_interval(units, spec.confidence, m, t.ci_lo, t.ci_hi);
    t.mean = mean_of(t.per_bed);
    if (!by_bed) {  // the interval is about the bite mean; centre it on the run's window mean
      const double shift = t.mean - m;
      t.ci_lo += shift;
      t.ci_hi += shift;
    }
    t.sd_bed = sd_of(t.per_bed);
    double ss = 0, df = 0;
    for (const auto& bites : t.per_bite) {
      if (bites.size() < 2) continue;
      const double s = sd_of(bites);
      ss += s * s * double(bites.size() - 1);
      df += double(bites.size() - 1);
    }
    t.sd_bite = df > 0 ? std::sqrt(ss / df) : 0.0;
    t.spread = by_bed ? fmt::format("bed to bed ({} beds)", spec.beds)
                      : fmt::format("bite to bite (one bed, {} bites)", t.per_bite.front().size());
    for (int k = 0; k < nbins; ++k)
      if (an[b][std::size_t(k)] > 0) {
        t.angle_deg.push_back(10.0 * k + 5.0);
        t.angle_torque.push_back(asum[b][std::size_t(k)] / an[b][std::size_t(k)]);
      }
  }
  const BladeTorque& ref = out.torques.front();
  for (std::size_t b = 1; b < runs.size(); ++b) {
    const BladeTorque& t = out.torques[b];
    std::vector<double> x = by_bed ? t.per_bed : t.per_bite.front();
    std::vector<double> y = by_bed ? ref.per_bed : ref.per_bite.front();
    const std::size_t n = std::min(x.size(), y.size());
    x.resize(n), y.resize(n);
    BladeDifference d = paired_difference(x, y, spec.confidence);
    d.blade = t.blade;
    d.reference = ref.blade;
    d.spread = t.spread;
    out.differences.push_back(d);
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<std::filesystem::path> write_blade_comparison(const std::filesystem::path& dir,
                                                          const BladeComparison& r,
                                                          const BladeComparisonSpec& spec) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError("compare: cannot create " + dir.string() + ": " + ec.message());
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j;
  auto& s = j["setup"];
  s["blades"] = spec.blades;
  s["reference"] = spec.blades.front();
  s["soil"] = spec.bed.values ? spec.bed.values->name : spec.bed.preset;
  s["scale"] = tillage::scale_name(spec.bed.scale);
  s["bed_seeds"] = r.bed_seeds;
  s["bed_particles"] = r.bed_particles;
  s["bed_keys"] = r.bed_keys;
  s["rpm"] = spec.rotary.rpm;
  s["speed_m_s"] = spec.rotary.speed;
  s["depth_m"] = spec.rotary.depth;
  s["steady_revolutions"] = spec.rotary.steady_revolutions;
  s["confidence"] = r.confidence;
  s["wall_s"] = r.wall_s;
  s["build"] = build_id();
  for (const auto& t : r.torques) {
    nlohmann::json o;
    o["blade"] = t.blade;
    o["mean_drive_torque_Nm"] = num(t.mean);
    o["ci_lo_Nm"] = num(t.ci_lo);
    o["ci_hi_Nm"] = num(t.ci_hi);
    o["sd_bed_Nm"] = t.sd_bed;
    o["sd_bite_Nm"] = t.sd_bite;
    o["spread"] = t.spread;
    o["per_bed_Nm"] = t.per_bed;
    o["per_bite_Nm"] = t.per_bite;
    j["torques"].push_back(o);
  }
  j["differences"] = nlohmann::json::array();
  for (const auto& d : r.differences) {
    nlohmann::json o;
    o["blade"] = d.blade;
    o["reference"] = d.reference;
    o["difference_percent"] = num(d.percent);
    o["ci_lo_percent"] = num(d.ci_lo);
    o["ci_hi_percent"] = num(d.ci_hi);
    o["resolved"] = d.resolved;
    o["spread"] = d.spread;
    o["per_unit_percent"] = d.per_unit;
    j["differences"].push_back(o);
  }
  std::vector<std::filesystem::path> files;
  files.push_back(dir / "compare.json");
  write_file_atomic(files.back(), j.dump(1) + "\n");
  std::ostringstream csv;
  csv << "bed,seed,blade,bite,drive_torque_Nm\n";
  csv.precision(10);
  for (const auto& t : r.torques)
    for (std::size_t k = 0; k < t.per_bed.size(); ++k) {
      csv << k + 1 << ',' << r.bed_seeds[k] << ',' << t.blade << ",all," << t.per_bed[k] << '\n';
      for (std::size_t b = 0; b < t.per_bite[k].size(); ++b)
        csv << k + 1 << ',' << r.bed_seeds[k] << ',' << t.blade << ',' << b + 1 << ',' << t.per_bite[k][b] << '\n';
    }
  files.push_back(dir / "compare_runs.csv");
  write_file_atomic(files.back(), csv.str());
  plot::Figure f;
  f.title = fmt::format("Drive torque vs shaft angle, mean of {} bed(s)", r.bed_seeds.size());
  f.xlabel = "shaft angle from tip forward (deg)";
  f.ylabel = "drive torque (N m)";
  const plot::Color colors[] = {plot::Color::Blue, plot::Color::Red, plot::Color::Green, plot::Color::Orange,
                                plot::Color::Purple, plot::Color::Cyan, plot::Color::Black, plot::Color::Gray};
  for (std::size_t b = 0; b < r.torques.size(); ++b) {
    const auto& t = r.torques[b];
    f.series.push_back({t.angle_deg, t.angle_torque,
                        fmt::format("{}: mean {:.3g} N m [{:.3g}, {:.3g}]", blade_label(t.blade), t.mean, t.ci_lo,
                                    t.ci_hi),
                        plot::Style::LinePoints, colors[b % 8], 2.0});
  }
  for (const auto& d : r.differences)
    f.caption.push_back(fmt::format("{} - {}: {:+.1f} % [{:+.1f}, {:+.1f}] ({:g} % CI, {}), {}", blade_label(d.blade),
                                    blade_label(d.reference), d.percent, d.ci_lo, d.ci_hi, 100 * r.confidence,
                                    d.spread, d.resolved ? "resolved" : "not resolved"));
  f.xmin = 0, f.xmax = 360;
  files.push_back(dir / "torque_vs_angle.png");
  plot::write_png(f, files.back());
  return files;
}

}  // namespace biotill::studies
