#include "biotill/dem/insertion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <unordered_map>

#include "biotill/common/error.hpp"

namespace biotill::dem {

namespace {
bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}
// Two unit vectors completing a unit axis to a right-handed basis.
void basis(Vec3 a, Vec3& u, Vec3& w) {
  const Vec3 t = std::fabs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  u = cross(a, t);
  u = (1.0 / norm(u)) * u;
  w = cross(a, u);
}

// Uniform grid of sphere indices for the overlap test (cell = largest
// diameter, so a sphere can only touch spheres in the 27 cells around it).
class Grid {
 public:
  explicit Grid(double cell) : h_(cell) {}
  void add(int i, Vec3 x) { cells_[key(cell(x.x), cell(x.y), cell(x.z))].push_back(i); }
  /// tol: relative slack on the contact distance (touching within it is no overlap).
  bool overlaps(Vec3 x, double r, const std::vector<InsertedSphere>& all, double tol = 0) const {
    const long cx = cell(x.x), cy = cell(x.y), cz = cell(x.z);
    for (long i = cx - 1; i <= cx + 1; ++i)
      for (long j = cy - 1; j <= cy + 1; ++j)
        for (long k = cz - 1; k <= cz + 1; ++k) {
          auto it = cells_.find(key(i, j, k));
          if (it == cells_.end()) continue;
          for (int n : it->second) {
            const double d = (r + all[n].radius) * (1 - tol);
            if (norm2(all[n].x - x) < d * d) return true;
          }
        }
    return false;
  }

 private:
  long cell(double c) const { return long(std::floor(c / h_)); }
  static std::int64_t key(long i, long j, long k) {
    // 21 bits per axis, offset so negative cells map to distinct keys.
    const std::int64_t m = (1 << 21) - 1, o = 1 << 20;
    return ((i + o) & m) | (((j + o) & m) << 21) | (((k + o) & m) << 42);
  }
  double h_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

[[noreturn]] void cannot_hold(const InsertionSpec& s, std::size_t placed, std::size_t n,
                              const std::vector<double>& radii, const std::vector<InsertedSphere>& existing,
                              const std::string& how) {
  double vs = 0, ve = 0;
  for (double r : radii) vs += 4.0 / 3.0 * M_PI * r * r * r;
  std::size_t ne = 0;
  for (const auto& e : existing)
    if (s.region.contains(e.x, 0)) ++ne, ve += 4.0 / 3.0 * M_PI * e.radius * e.radius * e.radius;
  const double V = s.region.volume();
  const std::string earlier =
      ne ? " (" + fmt((vs + ve) / V) + " with the " + std::to_string(ne) + " earlier spheres in it)" : "";
  throw InputError(s.what + ": the region cannot hold the particles: placed " +
                   std::to_string(placed) + " of " + std::to_string(n) + " (" + how +
                   "); they need a solid fraction of " + fmt(vs / V) + earlier + " of the region's " + fmt(V) +
                   " m^3 (random sequential placement jams below 0.38, a cubic lattice holds at most 0.52): "
                   "enlarge the region, insert fewer or use placement: lattice");
}
}  // namespace

Region Region::cylinder(Vec3 base, Vec3 axis, double radius, double length) {
  Region r;
  r.kind = Kind::cylinder;
  r.base = base;
  r.axis = axis;
  r.radius = radius;
  r.length = length;
  return r;
}

double Region::volume() const {
  if (kind == Kind::box) return (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
  return M_PI * radius * radius * length;
}

bool Region::contains(Vec3 x, double r) const {
  if (kind == Kind::box)
    return x.x - r >= lo.x && x.x + r <= hi.x && x.y - r >= lo.y && x.y + r <= hi.y &&
           x.z - r >= lo.z && x.z + r <= hi.z;
  const Vec3 d = x - base;
  const double t = dot(d, axis);
  const double rho2 = norm2(d - t * axis);
  return t >= r && t <= length - r && radius - r >= 0 && rho2 <= (radius - r) * (radius - r);
}

void Region::bounds(Vec3& l, Vec3& h) const {
  if (kind == Kind::box) {
    l = lo;
    h = hi;
    return;
  }
  // Each disc end contributes radius * sqrt(1 - a_k^2) along axis k.
  const Vec3 top = base + length * axis;
  const Vec3 e{radius * std::sqrt(std::max(0.0, 1 - axis.x * axis.x)),
               radius * std::sqrt(std::max(0.0, 1 - axis.y * axis.y)),
               radius * std::sqrt(std::max(0.0, 1 - axis.z * axis.z))};
  l = {std::min(base.x, top.x) - e.x, std::min(base.y, top.y) - e.y, std::min(base.z, top.z) - e.z};
  h = {std::max(base.x, top.x) + e.x, std::max(base.y, top.y) + e.y, std::max(base.z, top.z) + e.z};
}

Region validated(Region r, const std::string& what) {
  if (r.kind == Region::Kind::box) {
    if (!(finite(r.lo) && finite(r.hi) && r.lo.x < r.hi.x && r.lo.y < r.hi.y && r.lo.z < r.hi.z))
      throw InputError(what + ": box region needs finite min < max on every axis");
    return r;
  }
  const double a = norm(r.axis);
  if (!(finite(r.base) && finite(r.axis) && a > 0))
    throw InputError(what + ": cylinder region needs a finite base and a non-zero axis");
  if (!(r.radius > 0 && r.length > 0 && std::isfinite(r.radius) && std::isfinite(r.length)))
    throw InputError(what + ": cylinder region needs radius > 0 and length > 0 (m)");
  r.axis = (1.0 / a) * r.axis;
  return r;
}

std::vector<double> sample_radii(const InsertionSpec& s) {
  if (!(s.nominal_radius > 0 && std::isfinite(s.nominal_radius)))
    throw InputError(s.what + ": nominal radius must be > 0 m");
  validate(s.size, s.what + " size distribution");
  Rng rng(s.seed);
  std::vector<double> r;
  if (s.count > 0) {
    r.reserve(std::size_t(s.count));
    for (long i = 0; i < s.count; ++i) r.push_back(s.nominal_radius * sample(s.size, rng));
    return r;
  }
  if (!(s.target_mass > 0 && (s.density > 0 || s.nominal_mass > 0)))
    throw InputError(s.what + ": give a particle count > 0, or a target mass > 0 with a density");
  // Mass at factor f: m1 f^3 (solid sphere: m1 = rho 4/3 pi r^3).
  const double m1 = s.nominal_mass > 0 ? s.nominal_mass
                                       : s.density * 4.0 / 3.0 * M_PI * std::pow(s.nominal_radius, 3);
  const double mean_m = m1 * mean_cube_factor(s.size);
  if (s.target_mass / mean_m > 1e8)
    throw InputError(s.what + ": target mass " + fmt(s.target_mass) + " kg needs about " +
                     fmt(s.target_mass / mean_m) + " particles (limit 1e8)");
  for (double m = 0; m < s.target_mass;) {
    const double f = sample(s.size, rng);
    r.push_back(s.nominal_radius * f);
    m += m1 * f * f * f;
  }
  return r;
}

std::vector<InsertedSphere> insert_spheres(const InsertionSpec& spec,
                                           const std::vector<InsertedSphere>& existing) {
  InsertionSpec s = spec;
  s.region = validated(s.region, s.what);
  const std::vector<double> radii = sample_radii(s);
  const std::size_t n = radii.size();
  double rmax = 0;
  for (double r : radii) rmax = std::max(rmax, r);
  double cell = 2 * rmax;
  for (const auto& e : existing) cell = std::max(cell, 2 * e.radius);

  std::vector<InsertedSphere> all = existing;
  all.reserve(existing.size() + n);
  Grid grid(cell);
  for (std::size_t i = 0; i < all.size(); ++i) grid.add(int(i), all[i].x);
  const Region& g = s.region;
  Vec3 blo, bhi;
  g.bounds(blo, bhi);

  if (s.placement == InsertionSpec::Placement::lattice) {
    // Simple cubic lattice, spacing one largest diameter: no two sites overlap.
    const double a = 2 * rmax;
    std::size_t k = 0;
    for (double z = blo.z + rmax; z <= bhi.z - rmax && k < n; z += a)
      for (double y = blo.y + rmax; y <= bhi.y - rmax && k < n; y += a)
        for (double x = blo.x + rmax; x <= bhi.x - rmax && k < n; x += a) {
          const Vec3 p{x, y, z};
          // Neighbouring sites are one diameter apart up to the round-off of
          // the running sums: exactly touching spheres must not count as overlapping.
          if (!g.contains(p, rmax) || grid.overlaps(p, radii[k], all, 1e-9)) continue;
          all.push_back({p, radii[k]});
          grid.add(int(all.size() - 1), p);
          if (++k == n) break;
        }
    if (k < n) cannot_hold(s, k, n, radii, existing, "lattice sites of spacing " + fmt(a) + " m ran out");
    return {all.begin() + long(existing.size()), all.end()};
  }

  // Random sequential addition, largest first (small ones fill the gaps).
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return radii[a] > radii[b]; });
  Rng rng(s.seed ^ 0x9E3779B97F4A7C15ULL);  // positions: a stream apart from the sizes
  Vec3 u, w;
  if (g.kind == Region::Kind::cylinder) basis(g.axis, u, w);
  for (std::size_t k = 0; k < n; ++k) {
    const double r = radii[order[k]];
    if (!g.contains(g.kind == Region::Kind::box ? 0.5 * (g.lo + g.hi) : g.base + 0.5 * g.length * g.axis, r))
      cannot_hold(s, k, n, radii, existing, "a sphere of radius " + fmt(r) + " m does not fit");
    bool ok = false;
    for (long t = 0; t < s.attempts_per_particle && !ok; ++t) {
      Vec3 p;
      if (g.kind == Region::Kind::box) {
        p = {rng.uniform(g.lo.x + r, g.hi.x - r), rng.uniform(g.lo.y + r, g.hi.y - r),
             rng.uniform(g.lo.z + r, g.hi.z - r)};
      } else {
        // Uniform in the shrunk disc (sqrt for area) times the shrunk length.
        const double h = rng.uniform(r, g.length - r);
        const double rho = (g.radius - r) * std::sqrt(rng.uniform());
        const double phi = 2 * M_PI * rng.uniform();
        p = g.base + h * g.axis + (rho * std::cos(phi)) * u + (rho * std::sin(phi)) * w;
      }
      if (grid.overlaps(p, r, all)) continue;
      all.push_back({p, r});
      grid.add(int(all.size() - 1), p);
      ok = true;
    }
    if (!ok)
      cannot_hold(s, k, n, radii, existing,
                  std::to_string(s.attempts_per_particle) + " random tries failed for the next one");
  }
  return {all.begin() + long(existing.size()), all.end()};
}

}  // namespace biotill::dem
