// Blade-region classification (blade_regions.hpp): ray-cast thickness test
// (Moller-Trumbore) per triangle, O(T^2) over the triangles, which is
// milliseconds for the few thousand triangles of a DEM blade.
#include "biotill/tillage/blade_regions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "biotill/common/error.hpp"
#include "biotill/tillage/wear_regions.hpp"

namespace biotill::tillage {

namespace {
using P = geometry::Vec3;
P sub(P a, P b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
P cross(P a, P b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double dot(P a, P b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double len(P a) { return std::sqrt(dot(a, a)); }

// Distance along d from o to triangle (a, b, c), or +inf.
double ray_hit(P o, P d, P a, P b, P c) {
  const P e1 = sub(b, a), e2 = sub(c, a), h = cross(d, e2);
  const double det = dot(e1, h);
  if (std::abs(det) < 1e-14) return std::numeric_limits<double>::infinity();
  const double inv = 1 / det;
  const P s = sub(o, a);
  const double u = dot(s, h) * inv;
  if (u < -1e-9 || u > 1 + 1e-9) return std::numeric_limits<double>::infinity();
  const P q = cross(s, e1);
  const double v = dot(d, q) * inv;
  if (v < -1e-9 || u + v > 1 + 1e-9) return std::numeric_limits<double>::infinity();
  const double t = dot(e2, q) * inv;
  return t > 1e-9 ? t : std::numeric_limits<double>::infinity();
}
}  // namespace

std::vector<std::string> classify_blade_regions(const geometry::TriMesh& m, const BladeRegionOptions& opt) {
  if (m.triangles.empty()) throw InputError("blade regions: the mesh has no triangles");
  if (!(opt.bend_margin_deg > 0 && opt.bend_margin_deg < 45))
    throw InputError("blade regions: bend_margin_deg must be in (0, 45)");
  if (!(opt.thickness_factor > 1)) throw InputError("blade regions: thickness_factor must be > 1");
  const std::size_t nt = m.triangles.size();
  std::vector<P> cen(nt), nrm(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = m.triangles[t];
    const P a = m.vertices.at(tri[0]), b = m.vertices.at(tri[1]), c = m.vertices.at(tri[2]);
    cen[t] = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
    P n = cross(sub(b, a), sub(c, a));
    const double l = len(n);
    nrm[t] = l > 0 ? P{n[0] / l, n[1] / l, n[2] / l} : P{0, 0, 0};
  }
  // Exit distance of the inward ray of every triangle.
  std::vector<double> exit(nt, std::numeric_limits<double>::infinity());
  for (std::size_t t = 0; t < nt; ++t) {
    if (len(nrm[t]) == 0) continue;
    const P d{-nrm[t][0], -nrm[t][1], -nrm[t][2]};
    for (std::size_t u = 0; u < nt; ++u) {
      if (u == t) continue;
      const auto& tri = m.triangles[u];
      exit[t] = std::min(exit[t], ray_hit(cen[t], d, m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]]));
    }
  }
  // Plate thickness: the 10th percentile of the finite exit distances (the
  // broad faces dominate the area but not always the count).
  std::vector<double> fin;
  for (double e : exit)
    if (std::isfinite(e)) fin.push_back(e);
  if (fin.empty()) throw InputError("blade regions: no ray leaves the mesh through another face (not closed?)");
  std::sort(fin.begin(), fin.end());
  const double thick = fin[fin.size() / 10];
  std::vector<char> broad(nt);
  for (std::size_t t = 0; t < nt; ++t) broad[t] = exit[t] <= opt.thickness_factor * thick;
  // Angle of each normal from the side plate's (±y), and the tip plate's
  // angle beta_max: the largest broad-face angle still carried by 5 % of the
  // broad-face area (small walls, e.g. of bolt holes, do not count).
  const double kDeg = 180.0 / 3.14159265358979323846;
  std::vector<double> own(nt), area(nt);
  std::vector<std::pair<double, double>> by_angle;  // (beta, area) of broad faces
  double broad_area = 0;
  for (std::size_t t = 0; t < nt; ++t) {
    own[t] = std::acos(std::min(1.0, std::abs(nrm[t][1]))) * kDeg;
    const auto& tri = m.triangles[t];
    area[t] = 0.5 * len(cross(sub(m.vertices[tri[1]], m.vertices[tri[0]]), sub(m.vertices[tri[2]], m.vertices[tri[0]])));
    if (broad[t]) by_angle.push_back({own[t], area[t]}), broad_area += area[t];
  }
  std::sort(by_angle.rbegin(), by_angle.rend());
  double beta_max = 0, acc = 0;
  for (const auto& [b, a] : by_angle) {
    acc += a;
    if (acc >= 0.05 * broad_area) {
      beta_max = b;
      break;
    }
  }
  const double g = opt.bend_margin_deg;
  // Plate faces: broad faces within the plate's range of angles.
  std::vector<char> plate(nt);
  for (std::size_t t = 0; t < nt; ++t) plate[t] = broad[t] && own[t] <= beta_max + g;
  std::vector<double> beta(nt, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    std::size_t src = t;
    if (!plate[t]) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t u = 0; u < nt; ++u) {
        if (!plate[u]) continue;
        const double d = len(sub(cen[u], cen[t]));
        if (d < best) best = d, src = u;
      }
    }
    beta[t] = own[src];
  }
  const bool bent = beta_max >= 2 * g;
  std::vector<std::string> out(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    BladeRegion r = BladeRegion::kBody;
    if (bent && beta[t] > g && beta[t] < beta_max - g)
      r = BladeRegion::kBendingZone;
    else if (!plate[t] && !broad[t])
      r = (bent && beta[t] >= beta_max - g) ? BladeRegion::kSidelongEdge : BladeRegion::kSideCuttingEdge;
    out[t] = region_name(r);
  }
  return out;
}

}  // namespace biotill::tillage
