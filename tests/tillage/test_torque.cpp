#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "biotill/common/error.hpp"
#include "biotill/tillage/torque.hpp"
#include "expect_error.hpp"

namespace bt = biotill::tillage;

namespace {

constexpr double kPi = 3.14159265358979323846;

// T(t) over `revs` revolutions at `rpm`, `per_rev` samples per revolution
// starting half a step after t = 0 (so no sample sits on a bin edge).
struct Series {
  std::vector<double> t, T;
};
template <class F>
Series sample(double rpm, int revs, int per_rev, F f) {
  Series s;
  const double period = 60.0 / rpm;
  const double dt = period / per_rev;
  for (int i = 0; i < revs * per_rev; ++i) {
    const double t = (i + 0.5) * dt;
    s.t.push_back(t);
    s.T.push_back(f(t));
  }
  return s;
}

}  // namespace

TEST(TillageTorque, ResistingTorqueIsMinusTheAxialComponent) {
  // Shaft along −y (any length): τ = (1, 4, 2) has component −4 along ω̂,
  // so the resisting torque is +4 N·m.
  const auto T = bt::resisting_torque_about_axis({{1, 4, 2}, {0, -3, 0}}, {0, -2, 0});
  ASSERT_EQ(T.size(), 2u);
  EXPECT_DOUBLE_EQ(T[0], 4);
  EXPECT_DOUBLE_EQ(T[1], -3);
  EXPECT_THROW_MSG(bt::resisting_torque_about_axis({{1, 0, 0}}, {0, 0, 0}), biotill::InputError, "rotation_axis");
  EXPECT_THROW_MSG(bt::resisting_torque_about_axis({}, {0, 0, 1}), biotill::InputError,
                   "torque_on_blade_Nm is empty");
}

TEST(TillageTorque, SkipFirstRevolutionAt240Rpm) {
  const std::vector<double> t = {0.0, 0.1, 0.2, 0.3, 1.0};
  const auto w = bt::skip_revolutions(t, 240.0);  // one revolution = 0.25 s
  EXPECT_DOUBLE_EQ(w.t_begin_s, 0.25);
  EXPECT_DOUBLE_EQ(w.t_end_s, 1.0);
}

TEST(TillageTorque, StatsOfSineOverWholeRevolutionsIgnoreStartTransient) {
  const double rpm = 240, omega = 2 * kPi * rpm / 60, T0 = 30, A = 8;
  // First revolution: a 1000 N·m spike that the window must drop.
  auto s = sample(rpm, 5, 64, [&](double t) { return t < 0.25 ? 1000.0 : T0 + A * std::sin(omega * t); });
  const auto st = bt::torque_stats(s.t, s.T, bt::skip_revolutions(s.t, rpm));
  EXPECT_EQ(st.samples, 4u * 64u);
  EXPECT_NEAR(st.mean_Nm, T0, 1e-12);
  EXPECT_NEAR(st.std_Nm, A / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(st.rms_Nm, std::sqrt(T0 * T0 + A * A / 2), 1e-12);
  // Samples sit at odd multiples of π/64, the nearest to π/2 is ±π/128 away.
  EXPECT_NEAR(st.peak_Nm, T0 + A * std::cos(kPi / 64), 1e-12);
}

TEST(TillageTorque, AngleBinsRecoverAStepProfile) {
  const double rpm = 300, omega = 2 * kPi * rpm / 60;
  auto s = sample(rpm, 6, 40, [&](double t) { return std::fmod(omega * t, 2 * kPi) < kPi ? 10.0 : 20.0; });
  const bt::TimeWindow w{0.0, s.t.back()};
  const auto b2 = bt::torque_vs_angle(s.t, s.T, rpm, w, 2);
  ASSERT_EQ(b2.size(), 2u);
  EXPECT_DOUBLE_EQ(b2[0].mean_torque_Nm, 10.0);
  EXPECT_DOUBLE_EQ(b2[1].mean_torque_Nm, 20.0);
  EXPECT_EQ(b2[0].samples, 120u);
  const auto b4 = bt::torque_vs_angle(s.t, s.T, rpm, w, 4);
  EXPECT_DOUBLE_EQ(b4[1].mean_torque_Nm, 10.0);
  EXPECT_DOUBLE_EQ(b4[2].mean_torque_Nm, 20.0);
  EXPECT_DOUBLE_EQ(b4[3].angle_hi_rad, 2 * kPi);
  // A quarter-turn phase shift θ0 = π/2 moves the step by one 4-bin.
  const auto b4s = bt::torque_vs_angle(s.t, s.T, rpm, w, 4, kPi / 2);
  EXPECT_DOUBLE_EQ(b4s[0].mean_torque_Nm, 20.0);
  EXPECT_DOUBLE_EQ(b4s[1].mean_torque_Nm, 10.0);
  EXPECT_DOUBLE_EQ(b4s[3].mean_torque_Nm, 20.0);
}

TEST(TillageTorque, PowerAndSpecificEnergy) {
  // 240 rpm, 30 N·m: P = 2π·240·30/60 = 753.982 W.
  const double P = bt::shaft_power_W(240, 30);
  EXPECT_NEAR(P, 753.98223686155, 1e-9);
  // 0.5 m/s through a 0.2 m × 0.1 m cross-section: 0.01 m³/s.
  EXPECT_NEAR(bt::specific_energy_J_per_m3(P, 0.5, 0.02), 75398.223686155, 1e-6);
}

TEST(TillageTorque, BadInputNamesTheProblem) {
  const std::vector<double> t = {0, 1, 2}, T = {1, 2};
  EXPECT_THROW_MSG(bt::torque_stats(t, T, {0, 2}), biotill::InputError, "t_s has 3 entries but torque");
  EXPECT_THROW_MSG(bt::torque_stats({}, {}, {0, 2}), biotill::InputError, "t_s is empty");
  const std::vector<double> T3 = {1, 2, 3};
  EXPECT_THROW_MSG(bt::torque_stats(t, T3, {1, 1}), biotill::InputError, "zero or negative length");
  EXPECT_THROW_MSG(bt::torque_stats(t, T3, {5, 6}), biotill::InputError, "no torque sample in window");
  EXPECT_THROW_MSG(bt::skip_revolutions(t, 20.0, 1.0), biotill::InputError, "before 1 revolution(s)");
  EXPECT_THROW_MSG(bt::skip_revolutions(t, 0.0), biotill::InputError, "rpm must be a finite number > 0");
  EXPECT_THROW_MSG(bt::torque_vs_angle(t, T3, 60, {0, 2}, 8), biotill::InputError, "has no torque sample");
  EXPECT_THROW_MSG(bt::specific_energy_J_per_m3(1.0, 0.5, 0.0), biotill::InputError, "tilled_area_m2");
}
