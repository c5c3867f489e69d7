#pragma once
// Blade regions of seed 002 §3.1 (side cutting edge, bending zone, sidelong
// edge, body) found on any closed blade mesh in the blade frame (mm, shaft
// axis y, docs/blades.md), so wear_by_region works for meshes from files too.
//
// A blade is a bent plate. A triangle is on a broad face when the ray from its
// centroid along -n leaves the plate after about one thickness; edge faces
// (the thin cut faces) see the plate's width instead. Each triangle gets a
// plate normal (its own on a broad face, the nearest broad face's on an edge
// face) and the angle beta of that normal from the side plate's (±y). The side
// plate has beta ~ 0, the bent tip plate beta ~ beta_max (the bend angle).
//   bending zone:       bend_margin < beta < beta_max - bend_margin (faces and edges)
//   side cutting edge:  edge face with beta <= bend_margin
//   sidelong edge:      edge face with beta >= beta_max - bend_margin
//   body:               the remaining broad faces
// A flat blade (beta_max < 2 bend_margin) has no bend: edges are side cutting edge.
#include <string>
#include <vector>

#include "biotill/geometry/mesh.hpp"

namespace biotill::tillage {

struct BladeRegionOptions {
  double bend_margin_deg = 12;   ///< tolerance on beta, deg
  double thickness_factor = 2.5; ///< broad face: ray exit within this x the thinnest plate thickness
};

/// One label per triangle (region_name of wear_regions.hpp). Throws
/// InputError on an empty mesh or a bad option.
std::vector<std::string> classify_blade_regions(const geometry::TriMesh& blade_mm,
                                                const BladeRegionOptions& opt = {});

}  // namespace biotill::tillage
