// heap_angle on synthetic cones of known angle built from spheres: a jittered
// simple-cubic lattice of spheres whose tops lie under the cone surface
// h = tan(theta) (R - rho), plus a few stray spheres on the floor.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "biotill/common/error.hpp"
#include "biotill/dem/heap_angle.hpp"

using namespace biotill::dem;

namespace {
const double r = 2e-3, d = 2 * r;

void cone(double theta, double R, double z0, double cx, double cy, std::vector<Vec3>& x, std::vector<double>& rad) {
  std::mt19937_64 rng(7);
  auto jit = [&]() { return 0.1 * d * (double(rng() >> 11) * 0x1.0p-53 - 0.5); };
  const double t = std::tan(theta);
  const int m = int(R / d) + 1;
  for (int k = 0; k * d < t * R; ++k)
    for (int j = -m; j <= m; ++j)
      for (int i = -m; i <= m; ++i) {
        const Vec3 p{cx + i * d + jit(), cy + j * d + jit(), z0 + r + k * d + jit()};
        const double rho = std::hypot(p.x - cx, p.y - cy);
        if (p.z + r - z0 <= t * (R - rho)) {
          x.push_back(p);
          rad.push_back(r);
        }
      }
  // Stray spheres that rolled away: must not count.
  for (int s = 0; s < 8; ++s) {
    const double a = 0.7 * s;
    x.push_back({cx + 1.5 * R * std::cos(a), cy + 1.5 * R * std::sin(a), z0 + r});
    rad.push_back(r);
  }
}
}  // namespace

class HeapAngleCone : public ::testing::TestWithParam<double> {};

TEST_P(HeapAngleCone, RecoversAngleWithinOneDegree) {
  const double deg = GetParam(), th = deg * M_PI / 180, R = 40 * d, z0 = 0.01;
  std::vector<Vec3> x;
  std::vector<double> rad;
  cone(th, R, z0, 0.003, -0.002, x, rad);
  const HeapAngle h = heap_angle(x, rad, z0);
  RecordProperty("angle_deg", std::to_string(h.angle * 180 / M_PI));
  EXPECT_NEAR(h.angle * 180 / M_PI, deg, 1.0);
  EXPECT_GT(h.r_squared, 0.97);
  EXPECT_NEAR(h.radius, R, 2 * d);
  EXPECT_NEAR(h.height, std::tan(th) * R, 2 * d);
  EXPECT_GE(h.points, 10);
}

INSTANTIATE_TEST_SUITE_P(Angles, HeapAngleCone, ::testing::Values(20.0, 30.0, 40.0));

TEST(HeapAngle, RejectsBadInput) {
  EXPECT_THROW(heap_angle({}, {}, 0), biotill::InputError);
  EXPECT_THROW(heap_angle({{0, 0, 0}}, {1e-3, 1e-3}, 0), biotill::InputError);
  HeapAngleOptions o;
  o.fit_lo = 0.9;
  o.fit_hi = 0.5;
  EXPECT_THROW(heap_angle({{0, 0, 0}}, {1e-3}, 0, o), biotill::InputError);
}

TEST(HeapAngle, FlatLayerIsNoHeap) {
  std::vector<Vec3> x;
  std::vector<double> rad;
  for (int j = -10; j <= 10; ++j)
    for (int i = -10; i <= 10; ++i) {
      x.push_back({i * d, j * d, r});
      rad.push_back(r);
    }
  EXPECT_THROW(heap_angle(x, rad, 0), biotill::NumericalError);
}

TEST(HeapAngle, EmptyCentralBinDoesNotStopTheHeap) {
  std::vector<Vec3> x, xs;
  std::vector<double> rad, rs;
  cone(30 * M_PI / 180, 40 * d, 0.0, 0.0, 0.0, x, rad);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::hypot(x[i].x, x[i].y) > 1.2 * d) {  // hollow axis: bin 0 empty
      xs.push_back(x[i]);
      rs.push_back(rad[i]);
    }
  HeapAngleOptions o;
  o.use_axis = true;  // the centroid of the hollow cone is still the axis
  const HeapAngle h = heap_angle(xs, rs, 0.0, o);
  EXPECT_NEAR(h.angle * 180 / M_PI, 30.0, 1.0);
}
