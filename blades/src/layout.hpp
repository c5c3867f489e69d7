#pragma once
// Internal: a blade as a flat blank (profile in the x-z plane, thickness
// along +y from the mounting plane y = 0) plus one bend, positioned so that
// the bent blade's rotation radius is the requested one.
#include <functional>
#include <string>
#include <vector>

#include "biotill/blades/blade.hpp"
#include "biotill/geometry/bend.hpp"
#include "biotill/geometry/extrude.hpp"
#include "biotill/geometry/profile.hpp"

namespace biotill::blades::detail {

using geometry::Point2;

/// Outer-ring vertex labels (bit sets, profile.hpp): the edge a->b is the
/// side cutting edge when both ends carry kSideEdge, etc.
inline constexpr int kSideEdge = 1;      ///< side cutting edge (IT: Archimedes spiral)
inline constexpr int kSidelongEdge = 2;  ///< sidelong part's cutting edge
inline constexpr int kTangentEdge = 4;   ///< tangent edge (end face)

struct Layout {
  geometry::Profile profile;
  geometry::BendSpec bend;
  geometry::EdgeBevel bevel;      ///< sharpened cutting edges (inactive: none)
  std::vector<Point2> side_edge;  ///< (x, z), inner end first
  nlohmann::json derived = nlohmann::json::object();
};

/// Layout for a bending-line distance d from the shaft axis.
using LayoutFn = std::function<Layout(double d)>;

/// Largest distance from the y axis of the bent blank's vertices (exactly the
/// mesh's vertices, bevel included).
double bent_radius(const Layout& l, const std::string& what = "blade");

/// Finds d in [d_lo, d_hi] with bent_radius = R (bisection; the radius grows
/// with d), builds, bends, mirrors for the left hand, checks. InputError
/// naming `what` when R is out of reach.
Blade build_plate_blade(const std::string& type, const Params& p, const LayoutFn& layout, double d_lo, double d_hi,
                        double R, bool left, const std::string& what);

/// Polar point about the shaft axis in the x-z plane: angle ψ from -z towards +x.
inline Point2 polar(double rho, double psi) { return {rho * std::sin(psi), -rho * std::cos(psi)}; }

/// Bolt-hole ring (clockwise), 24 segments.
geometry::Ring hole(Point2 c, double diameter);

/// Sanity check helper: InputError "<what>: <key> = v unit: <why>" unless ok.
void require(bool ok, const std::string& what, const std::string& key, double v, const std::string& unit,
             const std::string& why);

/// The IT blade's blank (also the bionic blade's, with `edge` replacing the
/// Archimedes spiral between its start and end points).
struct ITGeom {
  int edge_segments = 80;  // straight segments of the spiral side cutting edge
  double R, width, handle_width, handle_length, t, beta, r, h, rho0, rho1, span_rad, hole_d, hole_pitch, hole_offset,
      step_deg;
  // Edge bevel: mask 0 = none; w = (t - land) / tan(angle).
  int bevel_mask = 0;
  double bevel_angle_deg = 0, bevel_land = 0;
  bool bevel_back = true;
  double bevel_width() const;
  Point2 edge_start() const;  ///< S: spiral start (leading corner of the handle's end)
  Point2 edge_end() const;    ///< E: spiral end
  double psi0() const;
  double psi_b() const { return psi0() + span_rad; }
};
ITGeom it_geom(const Params& p, const std::string& what);
Layout it_layout(const ITGeom& g, double d, const std::vector<Point2>* edge);

}  // namespace biotill::blades::detail
