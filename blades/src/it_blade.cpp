// IT rotary blade (GB/T 5669 naming): handle with bolt holes, lengthwise part
// with an Archimedes-spiral side cutting edge ρ = ρ0 + kθ, curved section
// (bending radius, bending angle) and sidelong part ending in the tangent
// edge. Blank geometry and defaults: docs/blades.md (literature estimates).
#include <fmt/format.h>

#include <cmath>

#include "biotill/common/error.hpp"
#include "layout.hpp"

namespace biotill::blades::detail {

namespace {
constexpr double kDeg = M_PI / 180.0;
}

double ITGeom::psi0() const { return -std::asin(0.5 * handle_width / rho0); }
Point2 ITGeom::edge_start() const { return polar(rho0, psi0()); }
Point2 ITGeom::edge_end() const { return polar(rho1, psi_b()); }
double ITGeom::bevel_width() const {
  return bevel_mask ? (t - bevel_land) / std::tan(bevel_angle_deg * kDeg) : 0.0;
}

ITGeom it_geom(const Params& p, const std::string& what) {
  ITGeom g;
  g.R = p.num("radius");
  g.width = p.num("width");
  g.handle_width = p.num("handle_width");
  g.handle_length = p.num("handle_length");
  g.t = p.num("thickness");
  g.beta = p.num("bend_angle");
  g.r = p.num("bend_radius");
  g.h = p.num("end_face_height");
  g.rho0 = p.is_auto("edge_start_radius") ? g.R - 130 : p.num("edge_start_radius");
  g.rho1 = p.is_auto("edge_end_radius") ? g.R - 80 : p.num("edge_end_radius");
  g.span_rad = p.num("edge_span") * kDeg;
  const double segs = p.num("edge_segments");
  require(segs >= 4 && segs <= 5000 && segs == std::floor(segs), what, "edge_segments", segs, "",
          "must be a whole number in 4..5000");
  g.edge_segments = int(segs);
  g.hole_d = p.num("hole_diameter");
  g.hole_pitch = p.num("hole_pitch");
  g.hole_offset = p.num("hole_offset");
  g.step_deg = p.num("bend_step");
  require(g.R > 50, what, "radius", g.R, "mm", "must be > 50");
  require(g.t > 0, what, "thickness", g.t, "mm", "must be > 0");
  require(g.width > 2 * g.t, what, "width", g.width, "mm", "must exceed twice the thickness");
  require(g.handle_width > 0, what, "handle_width", g.handle_width, "mm", "must be > 0");
  require(g.handle_length > 0, what, "handle_length", g.handle_length, "mm", "must be > 0");
  require(g.h > 0, what, "end_face_height", g.h, "mm", "must be > 0");
  require(g.rho0 > 0.5 * g.handle_width + 1, what, "edge_start_radius", g.rho0, "mm",
          "must exceed half the handle width");
  require(g.rho1 > g.rho0, what, "edge_end_radius", g.rho1, "mm", "must exceed edge_start_radius");
  require(g.rho1 < g.R, what, "edge_end_radius", g.rho1, "mm", "must be below the rotation radius");
  require(g.span_rad > 0 && g.span_rad < 90 * kDeg, what, "edge_span", g.span_rad / kDeg, "deg",
          "must be in (0, 90)");
  // Edge bevel (docs/blades.md): angle 0 or bevel=off = none.
  g.bevel_angle_deg = p.num("bevel_angle_deg");
  g.bevel_land = p.num("bevel_land_mm");
  g.bevel_back = p.str("bevel_side") == "back";
  if (p.str("bevel") == "on" && g.bevel_angle_deg != 0) {
    require(g.bevel_angle_deg > 0 && g.bevel_angle_deg < 90, what, "bevel_angle_deg", g.bevel_angle_deg, "deg",
            "must be in (0, 90) (0 or bevel=off: no bevel)");
    require(g.bevel_land >= 0, what, "bevel_land_mm", g.bevel_land, "mm", "must be >= 0 (0 = knife edge)");
    require(g.bevel_land < g.t, what, "bevel_land_mm", g.bevel_land, "mm",
            fmt::format("must be below the thickness ({} mm)", g.t));
    const std::string& e = p.str("bevel_edges");
    g.bevel_mask = e == "side" ? kSideEdge : e == "sidelong" ? kSidelongEdge : kSideEdge | kSidelongEdge;
  }
  const double rho_h1 = std::sqrt(g.rho0 * g.rho0 - 0.25 * g.handle_width * g.handle_width);
  require(rho_h1 - g.handle_length > 10, what, "handle_length", g.handle_length, "mm",
          "reaches the shaft axis (handle top must stay > 10 mm from it)");
  if (g.hole_d > 0) {
    require(g.hole_d < g.handle_width - 6, what, "hole_diameter", g.hole_d, "mm",
            "leaves less than 3 mm of handle on each side");
    require(g.hole_offset - 0.5 * g.hole_d >= 3, what, "hole_offset", g.hole_offset, "mm",
            "puts the first bolt hole within 3 mm of the handle's end");
    require(g.hole_pitch >= g.hole_d + 3 || g.hole_pitch <= 0, what, "hole_pitch", g.hole_pitch, "mm",
            "makes the bolt holes overlap (pitch < diameter + 3 mm); 0 = one hole");
    require(g.hole_offset + std::max(0.0, g.hole_pitch) + 0.5 * g.hole_d <= g.handle_length - 3, what,
            "hole_pitch", g.hole_pitch, "mm", "puts the second hole beyond the handle (handle_length)");
  }
  return g;
}

Layout it_layout(const ITGeom& g, double d, const std::vector<Point2>* edge) {
  Layout l;
  const double psib = g.psi_b();
  const Point2 er{std::sin(psib), -std::cos(psib)}, et{std::cos(psib), std::sin(psib)};
  const double rho_h1 = std::sqrt(g.rho0 * g.rho0 - 0.25 * g.handle_width * g.handle_width);
  const double rho_top = rho_h1 - g.handle_length;
  l.bend.line_point = {d * er[0], d * er[1]};
  l.bend.normal = er;
  l.bend.radius_mm = g.r;
  l.bend.angle_deg = g.beta;
  l.bend.thickness_mm = g.t;
  l.bend.y0 = 0;
  l.bend.max_step_deg = g.step_deg;
  const double Lf = l.bend.arc_length_mm() + g.h;
  auto at = [&](double s, double tau) { return Point2{s * er[0] + tau * et[0], s * er[1] + tau * et[1]}; };

  auto& ring = l.profile.outer;
  auto& tags = l.profile.outer_tags;
  auto push = [&](Point2 q, int tag) {
    ring.push_back(q);
    tags.push_back(tag);
  };
  const double hw = 0.5 * g.handle_width;
  push({-hw, -rho_top}, 0);
  if (edge) {
    l.side_edge = *edge;
  } else {
    // Archimedes spiral ρ = ρ0 + kθ, θ in [0, span], ψ = ψ0 + θ (seed 000: the
    // IT blade's side cutting edge).
    const int n = g.edge_segments;
    const double k = (g.rho1 - g.rho0) / g.span_rad;
    for (int i = 0; i <= n; ++i) {
      const double th = g.span_rad * i / n;
      l.side_edge.push_back(polar(g.rho0 + k * th, g.psi0() + th));
    }
    l.derived["spiral_k_mm_per_rad"] = k;
  }
  // Labels: the spiral's end E also starts the sidelong edge; the sidelong
  // edge's end also starts the tangent edge.
  for (std::size_t i = 0; i < l.side_edge.size(); ++i)
    push(l.side_edge[i], i + 1 == l.side_edge.size() ? kSideEdge | kSidelongEdge : kSideEdge);
  if (d - g.rho1 > 1e-9) push(at(d, 0), kSidelongEdge);
  push(at(d + Lf, 0), kSidelongEdge | kTangentEdge);  // sidelong edge ends at the tangent edge
  push(at(d + Lf, g.width), kTangentEdge);            // tangent edge (end face)
  push(at(d, g.width), 0);                            // back edge at the bending line
  push({hw, -rho_h1}, 0);
  push({hw, -rho_top}, 0);
  if (g.bevel_mask) {
    l.bevel.tag_mask = g.bevel_mask;
    l.bevel.width_mm = g.bevel_width();
    l.bevel.land_mm = g.bevel_land;
    l.bevel.lower_face = g.bevel_back;
    l.bevel.margin_mm = 2;
    l.bevel.source = fmt::format("bevel_angle_deg = {:g} deg, bevel_land_mm = {:g} mm, thickness = {:g} mm: w = "
                                 "(thickness - bevel_land_mm) / tan(bevel_angle_deg)",
                                 g.bevel_angle_deg, g.bevel_land, g.t);
  }
  if (g.hole_d > 0) {
    l.profile.holes.push_back(hole({0, -(rho_top + g.hole_offset)}, g.hole_d));
    if (g.hole_pitch > 0) l.profile.holes.push_back(hole({0, -(rho_top + g.hole_offset + g.hole_pitch)}, g.hole_d));
  }
  l.derived["edge_start_radius_mm"] = g.rho0;
  l.derived["edge_end_radius_mm"] = g.rho1;
  l.derived["edge_start_angle_deg"] = g.psi0() * 180 / M_PI;
  l.derived["edge_end_angle_deg"] = psib * 180 / M_PI;
  l.derived["handle_top_radius_mm"] = rho_top;
  l.derived["polar_angle"] = "about the shaft axis in the x-z plane, from -z towards +x";
  return l;
}

}  // namespace biotill::blades::detail
