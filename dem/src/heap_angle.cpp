#include "biotill/dem/heap_angle.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "biotill/common/error.hpp"

namespace biotill::dem {

namespace {
struct Line {
  double a = 0, b = 0, r2 = 0;
  int n = 0;
};

// Ordinary least squares h = a rho + b over the points with lo <= rho <= hi.
Line fit(const std::vector<double>& rho, const std::vector<double>& h, double lo, double hi) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  int n = 0;
  for (std::size_t k = 0; k < rho.size(); ++k) {
    if (rho[k] < lo || rho[k] > hi) continue;
    sx += rho[k];
    sy += h[k];
    sxx += rho[k] * rho[k];
    sxy += rho[k] * h[k];
    syy += h[k] * h[k];
    ++n;
  }
  Line l;
  l.n = n;
  if (n < 3) return l;
  const double vxx = sxx - sx * sx / n, vxy = sxy - sx * sy / n, vyy = syy - sy * sy / n;
  if (!(vxx > 0)) return l;
  l.a = vxy / vxx;
  l.b = (sy - l.a * sx) / n;
  l.r2 = vyy > 0 ? vxy * vxy / (vxx * vyy) : 1.0;
  return l;
}
}  // namespace

HeapAngle heap_angle(const std::vector<Vec3>& x, const std::vector<double>& radius, double z0,
                     const HeapAngleOptions& opt) {
  const std::size_t n = x.size();
  if (n == 0) throw InputError("heap_angle: no particles");
  if (radius.size() != n)
    throw InputError("heap_angle: " + std::to_string(n) + " positions but " + std::to_string(radius.size()) +
                     " radii");
  if (!(opt.fit_lo >= 0 && opt.fit_lo < opt.fit_hi && opt.fit_hi <= 1))
    throw InputError("heap_angle: fit range [" + std::to_string(opt.fit_lo) + ", " + std::to_string(opt.fit_hi) +
                     "] must satisfy 0 <= lo < hi <= 1");
  if (opt.bin_width < 0 || opt.min_height < 0)
    throw InputError("heap_angle: bin_width and min_height must be >= 0 m");

  HeapAngle out;
  double rmean = 0, cx = 0, cy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(radius[i] > 0)) throw InputError("heap_angle: radius " + std::to_string(i) + " must be > 0 m");
    rmean += radius[i];
    cx += x[i].x;
    cy += x[i].y;
    out.height = std::max(out.height, x[i].z + radius[i] - z0);
  }
  rmean /= double(n);
  out.axis_x = opt.use_axis ? opt.axis_x : cx / double(n);
  out.axis_y = opt.use_axis ? opt.axis_y : cy / double(n);
  // One diameter: narrower bins often hold only a grain sunk below a loose
  // surface (on real heaps they lower the angle and R^2).
  const double w = opt.bin_width > 0 ? opt.bin_width : 2 * rmean;
  const double hmin = opt.min_height > 0 ? opt.min_height : 4 * rmean;

  // Step 2: highest top per radial bin (its own rho, not the bin centre).
  double rho_max = 0;
  std::vector<double> rho(n);
  for (std::size_t i = 0; i < n; ++i) {
    rho[i] = std::hypot(x[i].x - out.axis_x, x[i].y - out.axis_y);
    rho_max = std::max(rho_max, rho[i]);
  }
  const std::size_t nb = std::size_t(rho_max / w) + 1;
  std::vector<double> top(nb, -1e300), top_rho(nb, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t b = std::size_t(rho[i] / w);
    const double h = x[i].z + radius[i] - z0;
    if (h > top[b]) {
      top[b] = h;
      top_rho[b] = rho[i];
    }
  }
  // Step 3: heap = bins contiguous from the axis with a surface >= hmin.
  // Empty bins (possible near the axis, where bins are small) neither end
  // nor extend the heap.
  std::size_t last = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    if (top[b] <= -1e300) continue;
    if (top[b] < hmin) break;
    last = b + 1;
  }
  if (last == 0) throw NumericalError("heap_angle: no heap (the central bins are below " + std::to_string(hmin) + " m)");
  for (std::size_t b = 0; b < std::min(nb, last + 1); ++b) {
    if (top[b] <= -1e300) continue;
    out.profile_rho.push_back(top_rho[b]);
    out.profile_h.push_back(top[b]);
  }

  // Step 4: fit in [lo R, hi R], R -> toe of the line, repeat.
  double R = double(last) * w;
  Line l;
  for (int pass = 0; pass < 8; ++pass) {
    l = fit(out.profile_rho, out.profile_h, opt.fit_lo * R, opt.fit_hi * R);
    if (l.n < 3)
      throw NumericalError("heap_angle: only " + std::to_string(l.n) + " surface points between " +
                           std::to_string(opt.fit_lo * R) + " and " + std::to_string(opt.fit_hi * R) + " m");
    if (!(l.a < 0)) throw NumericalError("heap_angle: fitted surface slope " + std::to_string(l.a) + " is not negative");
    const double toe = -l.b / l.a;
    const double Rmax = out.profile_rho.back() + w;  // the fit may not reach beyond the data
    const double Rn = std::min(toe, Rmax);
    if (std::abs(Rn - R) <= 1e-3 * R) {
      R = Rn;
      break;
    }
    R = Rn;
  }
  out.angle = std::atan(-l.a);
  out.r_squared = l.r2;
  out.radius = -l.b / l.a;
  out.points = l.n;
  return out;
}

}  // namespace biotill::dem
