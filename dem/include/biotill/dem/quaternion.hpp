#pragma once
// Unit quaternions for rigid-body orientation (body frame -> world frame).
#include <cmath>

#include "biotill/dem/vec3.hpp"

namespace biotill::dem {

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};

inline Quat operator*(Quat a, Quat b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline Quat conj(Quat q) { return {q.w, -q.x, -q.y, -q.z}; }
inline Quat normalized(Quat q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}
/// R(q) v: body-frame vector to world frame.
inline Vec3 rotate(Quat q, Vec3 v) {
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}
/// R(q)^T v: world-frame vector to body frame.
inline Vec3 rotate_inv(Quat q, Vec3 v) { return rotate(conj(q), v); }
/// exp(theta/2): rotation by the vector theta (axis * angle, rad).
inline Quat rotation_quat(Vec3 theta) {
  const double a = norm(theta);
  if (a < 1e-300) return {};
  const double s = std::sin(0.5 * a) / a;
  return {std::cos(0.5 * a), s * theta.x, s * theta.y, s * theta.z};
}

}  // namespace biotill::dem
