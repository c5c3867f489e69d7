#pragma once
// Angle of repose of a heap of spheres resting on the floor z = z0, from the
// heap's free-surface profile. SI units (m, rad).
//
// Method: the angle of repose is the slope of the heap's free surface, the
// convention of DEM repose studies that measure it on the simulated heap's
// profile (e.g. Zhou, Xu, Yu & Zulli 2002, Powder Technol. 125:45-54). The
// discretisation below (highest particle per radial bin, fit window 20-80 %
// of the heap radius to leave out the rounded apex and the toe) is ours:
//  1. heap axis: the mean (x, y) of the centres (or a given axis);
//  2. radial bins of width w (default one mean diameter); in each bin the
//     particle with the highest top z + r is a point (rho_i, z_i + r_i - z0)
//     of the free surface;
//  3. the heap extends, contiguously from the axis, over the bins whose
//     surface is at least `min_height` (default two mean diameters) above the
//     floor (empty bins are skipped); stray particles outside do not count;
//  4. least-squares line h = a rho + b through the surface points with
//     lo R <= rho <= hi R (default 20 % .. 80 %); R is then replaced by the
//     toe of that line (h = 0 at rho = -b/a) and the fit repeated until R
//     stops changing (<= 8 passes);
//  5. angle = atan(-a); R^2 of the last fit.
#include <vector>

#include "biotill/dem/vec3.hpp"

namespace biotill::dem {

struct HeapAngleOptions {
  double bin_width = 0;      ///< m; 0 = one mean diameter
  double min_height = 0;     ///< m; 0 = two mean diameters (step 3)
  double fit_lo = 0.2;       ///< fraction of the heap radius where the fit starts
  double fit_hi = 0.8;       ///< ... and ends
  bool use_axis = false;     ///< true: use (axis_x, axis_y) instead of the centroid
  double axis_x = 0, axis_y = 0;  ///< m
};

struct HeapAngle {
  double angle = 0;      ///< rad, atan(-slope) of the fitted free surface
  double r_squared = 0;  ///< of the linear fit
  double radius = 0;     ///< m, toe of the fitted line (where it meets the floor)
  double height = 0;     ///< m, highest particle top above the floor
  double axis_x = 0, axis_y = 0;  ///< m, heap axis used
  int points = 0;        ///< surface points in the fit
  /// The free-surface profile, one point per non-empty bin out to the heap
  /// edge (rho, h), m.
  std::vector<double> profile_rho, profile_h;
};

/// Throws InputError on mismatched/empty input or bad options,
/// NumericalError when fewer than 3 surface points fall in the fit range or
/// the fitted slope is not negative (no heap).
HeapAngle heap_angle(const std::vector<Vec3>& x, const std::vector<double>& radius, double z0,
                     const HeapAngleOptions& opt = {});

}  // namespace biotill::dem
