#pragma once
// Rigid multi-sphere particles ("clumps", EDEM multi-sphere, LIGGGHTS
// multisphere). SI units: m, kg, kg m^2.
#include <string>
#include <vector>

#include "biotill/dem/quaternion.hpp"
#include "biotill/dem/vec3.hpp"

namespace biotill::dem {

struct ClumpSphere {
  Vec3 offset;    ///< m, centre in the template's own frame
  double radius;  ///< m
};

struct ClumpTemplate {
  std::string name;
  std::vector<ClumpSphere> spheres;
  int material = 0;
};

/// Mass properties of the union of the spheres (overlaps counted once).
struct ClumpProperties {
  double mass = 0;               ///< kg
  double volume = 0;             ///< m^3
  Vec3 inertia;                  ///< principal moments, kg m^2
  Vec3 com;                      ///< centre of mass in the template frame, m
  Quat principal;                ///< principal (body) frame -> template frame
  std::vector<Vec3> offsets;     ///< member centres in the body frame, m
  std::vector<double> radii;     ///< m
  double bounding_radius = 0;    ///< max |offset| + r, m
  bool exact = false;            ///< true: spheres disjoint, analytic values
};

/// Disjoint spheres: exact sums with the parallel-axis theorem. Overlapping
/// spheres: midpoint-grid integration of the union with 'resolution' cells
/// along the longest side (LIGGGHTS fix particletemplate/multisphere uses
/// Monte Carlo for the same integral). Throws InputError on an empty
/// template, a radius <= 0 or density <= 0 (naming the template).
ClumpProperties clump_properties(const ClumpTemplate& t, double density, int resolution = 96);

namespace detail {
/// World-frame angular velocity from world angular momentum:
/// w = R diag(1/I) R^T L.
inline Vec3 omega_from_momentum(Quat q, Vec3 inv_inertia, Vec3 L) {
  const Vec3 b = rotate_inv(q, L);
  return rotate(q, {b.x * inv_inertia.x, b.y * inv_inertia.y, b.z * inv_inertia.z});
}
/// Orientation update over dt at constant angular momentum L: midpoint
/// rotation (second order; |q| renormalised).
inline Quat advance_orientation(Quat q, Vec3 inv_inertia, Vec3 L, double dt) {
  const Vec3 w0 = omega_from_momentum(q, inv_inertia, L);
  const Quat qh = normalized(rotation_quat(0.5 * dt * w0) * q);
  const Vec3 wh = omega_from_momentum(qh, inv_inertia, L);
  return normalized(rotation_quat(dt * wh) * q);
}
}  // namespace detail

}  // namespace biotill::dem
