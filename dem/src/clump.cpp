#include "biotill/dem/clump.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "biotill/common/error.hpp"

namespace biotill::dem {

namespace {

Eigen::Vector3d ev(Vec3 v) { return {v.x, v.y, v.z}; }
Vec3 vv(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

bool disjoint(const ClumpTemplate& t) {
  for (std::size_t a = 0; a < t.spheres.size(); ++a)
    for (std::size_t b = a + 1; b < t.spheres.size(); ++b) {
      const double d = norm(t.spheres[a].offset - t.spheres[b].offset);
      if (d < t.spheres[a].radius + t.spheres[b].radius) return false;
    }
  return true;
}

// Mass, first moment and second moment tensor (sum m r r^T) of the union.
struct Moments {
  double mass = 0, volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
};

Moments exact_moments(const ClumpTemplate& t, double rho) {
  Moments m;
  for (const auto& s : t.spheres) {
    const double vol = 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius;
    const double ms = rho * vol;
    const Eigen::Vector3d c = ev(s.offset);
    m.volume += vol;
    m.mass += ms;
    m.first += ms * c;
    // Solid sphere: sum m r r^T about its centre = (m r^2 / 5) * Id.
    m.second += ms * (c * c.transpose()) + (ms * s.radius * s.radius / 5.0) * Eigen::Matrix3d::Identity();
  }
  return m;
}

Moments grid_moments(const ClumpTemplate& t, double rho, int res) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  for (const auto& s : t.spheres) {
    lo = lo.cwiseMin(ev(s.offset) - Eigen::Vector3d::Constant(s.radius));
    hi = hi.cwiseMax(ev(s.offset) + Eigen::Vector3d::Constant(s.radius));
  }
  const double h = (hi - lo).maxCoeff() / res;
  const int nx = int(std::ceil((hi.x() - lo.x()) / h)), ny = int(std::ceil((hi.y() - lo.y()) / h)),
            nz = int(std::ceil((hi.z() - lo.z()) / h));
  const double dv = h * h * h;
  Moments m;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Eigen::Vector3d p = lo + h * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
        bool inside = false;
        for (const auto& s : t.spheres)
          if ((p - ev(s.offset)).squaredNorm() <= s.radius * s.radius) {
            inside = true;
            break;
          }
        if (!inside) continue;
        m.volume += dv;
        m.first += (rho * dv) * p;
        // Each cell's own inertia (h^2/12 per axis) keeps the sum second order.
        m.second += (rho * dv) * (p * p.transpose() + (h * h / 12.0) * Eigen::Matrix3d::Identity());
      }
  m.mass = rho * m.volume;
  return m;
}

}  // namespace

ClumpProperties clump_properties(const ClumpTemplate& t, double density, int resolution) {
  const std::string who = "clump template '" + t.name + "'";
  if (t.spheres.empty()) throw InputError(who + " has no spheres");
  if (!(density > 0)) throw InputError(who + ": density " + std::to_string(density) + " must be > 0 kg/m^3");
  if (resolution < 8) throw InputError(who + ": integration resolution must be >= 8");
  for (std::size_t k = 0; k < t.spheres.size(); ++k)
    if (!(t.spheres[k].radius > 0))
      throw InputError(who + ": sphere " + std::to_string(k) + " radius " + std::to_string(t.spheres[k].radius) +
                       " must be > 0 m");

  ClumpProperties out;
  out.exact = disjoint(t);
  const Moments m = out.exact ? exact_moments(t, density) : grid_moments(t, density, resolution);
  out.mass = m.mass;
  out.volume = m.volume;
  const Eigen::Vector3d com = m.first / m.mass;
  out.com = vv(com);
  // Inertia about the centre of mass: I = tr(S) Id - S with S = sum m r r^T.
  const Eigen::Matrix3d S = m.second - m.mass * com * com.transpose();
  const Eigen::Matrix3d I = S.trace() * Eigen::Matrix3d::Identity() - S;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  Eigen::Matrix3d V = es.eigenvectors();  // columns: principal axes in the template frame
  if (V.determinant() < 0) V.col(2) = -V.col(2);
  const Eigen::Quaterniond q(V);
  out.principal = normalized({q.w(), q.x(), q.y(), q.z()});
  out.inertia = vv(es.eigenvalues());
  for (const auto& s : t.spheres) {
    const Vec3 b = rotate_inv(out.principal, s.offset - out.com);
    out.offsets.push_back(b);
    out.radii.push_back(s.radius);
    out.bounding_radius = std::max(out.bounding_radius, norm(b) + s.radius);
  }
  // A single sphere or collinear spheres have one (near-)zero moment only for
  // point masses; solid spheres always give positive moments.
  if (!(out.inertia.x > 0 && out.inertia.y > 0 && out.inertia.z > 0))
    throw NumericalError(who + ": non-positive principal moment of inertia");
  return out;
}

}  // namespace biotill::dem
