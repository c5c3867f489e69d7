#include "calib_util.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "biotill/common/error.hpp"

namespace biotill::tillage::detail {

void bad_input(const std::string& test, const std::string& key, double value, const std::string& what) {
  std::ostringstream o;
  o << test << ": " << key << " = " << value << " " << what;
  throw InputError(o.str());
}

WindowMean window_mean(const std::vector<double>& x, const std::vector<double>& y, double lo, double hi,
                       const std::string& what) {
  WindowMean w;
  double s = 0, s2 = 0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (x[i] < lo || x[i] > hi) continue;
    s += y[i], s2 += y[i] * y[i];
    ++w.n;
  }
  if (w.n == 0) throw NumericalError(what + ": no samples in the window; lower sample_every");
  w.mean = s / double(w.n);
  w.sd = w.n > 1 ? std::sqrt(std::max(0.0, (s2 - double(w.n) * w.mean * w.mean) / double(w.n - 1))) : 0.0;
  return w;
}

std::vector<double> moving_average(const std::vector<double>& y, int half) {
  std::vector<double> out(y.size());
  const long n = long(y.size());
  for (long i = 0; i < n; ++i) {
    const long a = std::max(0L, i - half), b = std::min(n - 1, i + half);
    double s = 0;
    for (long k = a; k <= b; ++k) s += y[k];
    out[i] = s / double(b - a + 1);
  }
  return out;
}

void Panels::quad(dem::Vec3 a, dem::Vec3 b, dem::Vec3 c, dem::Vec3 d) {
  const int k = int(v.size());
  v.insert(v.end(), {a, b, c, d});
  t.push_back({k, k + 1, k + 2});
  t.push_back({k, k + 2, k + 3});
}

void Panels::ring(double x0, double x1, double y0, double y1, double z0, double z1) {
  quad({x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1});
  quad({x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1});
  quad({x1, y1, z0}, {x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1});
  quad({x0, y1, z0}, {x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1});
}

void Panels::flange(double x0, double x1, double y0, double y1, double out, double z) {
  const double X0 = x0 - out, X1 = x1 + out, Y0 = y0 - out, Y1 = y1 + out;
  quad({X0, Y0, z}, {X1, Y0, z}, {x1, y0, z}, {x0, y0, z});
  quad({X1, Y0, z}, {X1, Y1, z}, {x1, y1, z}, {x1, y0, z});
  quad({X1, Y1, z}, {X0, Y1, z}, {x0, y1, z}, {x1, y1, z});
  quad({X0, Y1, z}, {X0, Y0, z}, {x0, y0, z}, {x0, y1, z});
}

void make_dir(const std::filesystem::path& dir, const std::string& test) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(test + ": cannot create " + dir.string() + ": " + ec.message());
}

double LidServo::run_chunk(dem::Simulation& sim, long steps, const std::function<void()>& per_step) const {
  double sum = 0;
  const dem::Vec3 n = sim.plane(plane).normal;
  for (long k = 0; k < steps; ++k) {
    sim.step();
    sum += -dot(sim.plane_force(plane), n);  // particles push the lid against its normal
    if (per_step) per_step();
  }
  const double f = sum / double(std::max(1L, steps));
  const double e = (target - f) / target / band;
  // Too little force: move along the normal, into the particles.
  sim.plane(plane).velocity = v_max * std::clamp(e, -1.0, 1.0) * n;
  return f;
}

OverlapStats overlap_stats(const dem::Particles& p) {
  OverlapStats s;
  if (p.size() == 0) return s;
  const double rmax = *std::max_element(p.radius.begin(), p.radius.end());
  const double cell = 2 * rmax;
  auto key = [&](long i, long j, long k) { return (i * 73856093L) ^ (j * 19349663L) ^ (k * 83492791L); };
  std::unordered_multimap<long, int> grid;
  auto cidx = [&](double c) { return long(std::floor(c / cell)); };
  for (int i = 0; i < int(p.size()); ++i) grid.emplace(key(cidx(p.x[i].x), cidx(p.x[i].y), cidx(p.x[i].z)), i);
  double sum = 0;
  for (int i = 0; i < int(p.size()); ++i) {
    const long ci = cidx(p.x[i].x), cj = cidx(p.x[i].y), ck = cidx(p.x[i].z);
    for (long a = ci - 1; a <= ci + 1; ++a)
      for (long b = cj - 1; b <= cj + 1; ++b)
        for (long c = ck - 1; c <= ck + 1; ++c) {
          auto range = grid.equal_range(key(a, b, c));
          for (auto it = range.first; it != range.second; ++it) {
            const int j = it->second;
            if (j <= i) continue;
            const double d = norm(p.x[i] - p.x[j]);
            const double ov = p.radius[i] + p.radius[j] - d;
            if (ov <= 0) continue;
            const double rel = ov / std::min(p.radius[i], p.radius[j]);
            sum += rel;
            s.max = std::max(s.max, rel);
            ++s.contacts;
          }
        }
  }
  if (s.contacts > 0) s.mean = sum / double(s.contacts);
  return s;
}

dem::SimulationConfig calib_config(double dt, int threads) {
  dem::SimulationConfig cfg;
  cfg.dt = dt;
  cfg.threads = threads;
  cfg.wall_slots = 16;
  return cfg;
}

double mean_diameter(const SoilPreset& p) { return 2 * p.nominal_radius * dem::mean_factor(p.size); }

int soil_material(const SoilPreset& p) { return p.layers.empty() ? 0 : p.layers.front().material; }

double fill_fraction(const SoilPreset& p, double requested) {
  if (requested > 0) return requested;
  const double rho = p.materials.at(soil_material(p)).density;
  return p.bulk_density > 0 ? p.bulk_density / rho : 0.55;
}

std::vector<dem::InsertedSphere> loose_fill(const SoilPreset& p, double L, double W, double height, double fraction,
                                            std::uint64_t seed, const std::string& what, double& fill_height) {
  const dem::Material& m = p.materials.at(soil_material(p));
  dem::InsertionSpec is;
  const double mass = fraction * L * W * height * m.density;
  fill_height = mass / (m.density * 0.22 * L * W);
  is.region = dem::Region::box({0, 0, 0}, {L, W, fill_height});
  is.size = p.size;
  is.nominal_radius = p.nominal_radius;
  is.target_mass = mass;
  is.density = m.density;
  is.seed = seed;
  is.what = what;
  return dem::insert_spheres(is);
}

const dem::ContactModelSpec& pair_law(const SoilPreset& p, int a, int b) {
  for (const auto& l : p.laws)
    if ((l.a == a && l.b == b) || (l.a == b && l.b == a)) return l.spec;
  return p.default_law;
}

Summary calib_summary(const std::string& test, const SoilPreset& p) {
  Summary s;
  s.add_info("test", test);
  s.add_info("soil", p.name);
  s.add_info("scale", scale_name(p.scale));
  return s;
}

void finish_summary(Summary& s, const std::filesystem::path& file, double dt, double wall_seconds,
                    const std::vector<std::string>& warnings) {
  s.add("dt", dt, "s");
  s.add("wall_time", wall_seconds, "s");
  for (const auto& w : warnings) s.add_warning(w);
  s.write(file);
}

std::string soil_line(const std::string& title, const SoilPreset& p) {
  return title + ", soil preset " + p.name + " (" + scale_name(p.scale) + ")";
}

double top_of_particles(const dem::Particles& p) {
  double z = 0;
  for (std::size_t i = 0; i < p.size(); ++i) z = std::max(z, p.x[i].z + p.radius[i]);
  return z;
}

double total_mass(const dem::Particles& p) {
  double m = 0;
  for (double q : p.mass) m += q;
  return m;
}

}  // namespace biotill::tillage::detail
