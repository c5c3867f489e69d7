// The rotary test as a deck for LIGGGHTS (rotary_liggghts.hpp): the deck is
// run_rotary's set-up (the bundled engine running it gives run_rotary's
// torque series), its laws export exactly for hm-cohesive-loam, and the
// presets with laws LIGGGHTS cannot reproduce are refused by name without a
// bed. The LIGGGHTS run itself: tests/cli/test_till_cli.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "biotill/common/error.hpp"
#include "biotill/dem/liggghts_export.hpp"
#include "biotill/tillage/rotary_liggghts.hpp"

using namespace biotill;
using namespace biotill::tillage;

namespace {
RotarySpec it245_spec() {
  RotarySpec s;
  s.blade_mm = blade_mesh("it245", dem_blade_settings());
  s.blade_name = "it245";
  s.depth = 0.1;
  return s;
}

std::string refusal(const std::string& preset) {
  BinSpec b;
  b.preset = preset;
  b.size = BinSize{0.4, 0.15, 0.16};
  try {
    check_rotary_liggghts(planned_bed(b), it245_spec());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(TillageRotaryLiggghts, PresetHasIssue8Soil) {
  const SoilPreset p = soil_preset("hm-cohesive-loam", Scale::paper);
  const auto& ss = p.default_law;
  EXPECT_EQ(ss.normal, dem::NormalModel::hertz);
  EXPECT_EQ(ss.cohesion, dem::CohesionModel::sjkr);
  EXPECT_EQ(ss.rolling, dem::RollingModel::epsd2);
  EXPECT_DOUBLE_EQ(ss.restitution, 0.22);
  EXPECT_DOUBLE_EQ(ss.friction, 0.5);
  EXPECT_DOUBLE_EQ(ss.rolling_friction, 0.28);
  EXPECT_DOUBLE_EQ(ss.cohesion_energy_density, 10540);
  ASSERT_EQ(p.laws.size(), 1u);
  const auto& st = p.laws[0].spec;
  EXPECT_DOUBLE_EQ(st.restitution, 0.36);
  EXPECT_DOUBLE_EQ(st.friction, 0.5);
  EXPECT_DOUBLE_EQ(st.rolling_friction, 0.17);
  EXPECT_DOUBLE_EQ(st.cohesion_energy_density, 1500);
  EXPECT_DOUBLE_EQ(p.materials[0].youngs_modulus, 5e6);
  EXPECT_DOUBLE_EQ(p.materials[0].poisson_ratio, 0.37);
  EXPECT_DOUBLE_EQ(p.materials[0].density, 2600);
  EXPECT_DOUBLE_EQ(p.materials[1].density, 7865);
  EXPECT_NEAR(p.materials[1].youngs_modulus, 2 * 7.9e10 * 1.3, 1);
  EXPECT_DOUBLE_EQ(p.nominal_radius, 0.004);
  EXPECT_DOUBLE_EQ(soil_preset("hm-cohesive-loam", Scale::quick).nominal_radius, 0.008);
}

TEST(TillageRotaryLiggghts, PresetsLiggghtsCannotReproduceAreRefusedByLaw) {
  EXPECT_EQ(refusal("hm-cohesive-loam"), "");
  for (const auto& [preset, law] : {std::pair<std::string, std::string>{"yrd-loam", "'hysteretic_spring'"},
                                    {"xinjiang-sand", "'hysteretic_spring'"},
                                    {"tobacco-clay", "'jkr'"},
                                    {"sandy-loam-stones", "'jkr'"}}) {
    const std::string e = refusal(preset);
    EXPECT_NE(e.find("cannot export to LIGGGHTS 3.8"), std::string::npos) << preset << ": " << e;
    EXPECT_NE(e.find(law), std::string::npos) << preset << ": " << e;
  }
}

// A 2 245-particle hm-cohesive-loam bed, IT245 at 100 mm: the deck holds the
// bed, planes and blade pose of run_rotary, and the bundled engine running it
// reproduces run_rotary's drive torque sample by sample (the only differences
// are the order the engine is set up in and run_rotary's wear tracking).
TEST(TillageRotaryLiggghts, DeckIsTheRunOfRunRotary) {
  BinSpec b;
  b.preset = "hm-cohesive-loam";
  b.size = BinSize{0.4, 0.15, 0.16};
  const SoilBed bed = prepare_bed(b);
  const RotarySpec spec = it245_spec();
  const RotaryResult plan = plan_rotary(bed, spec);
  const dem::Deck d = rotary_deck(bed, spec, plan);
  EXPECT_EQ(dem::liggghts_model(d), "model hertz tangential history cohesion sjkr rolling_friction epsd2");
  EXPECT_EQ(std::llround(d.duration_s / d.dt_s), plan.steps);
  EXPECT_EQ(std::llround(d.outputs.timeseries_interval_s / d.dt_s), spec.sample_every);
  ASSERT_EQ(d.meshes.size(), 1u);
  EXPECT_EQ(d.meshes[0].curvature_cos, spec.mesh_curvature_cos);
  auto sim = dem::build_simulation(d);
  ASSERT_EQ(sim->particles().size(), bed.particles.size());
  for (std::size_t i = 0; i < bed.particles.size(); ++i) {
    const int k = sim->index_of(std::int64_t(i));
    ASSERT_EQ(sim->particles().x[k].x, bed.particles[i].x.x) << i;
    ASSERT_EQ(sim->particles().radius[k], bed.particles[i].radius) << i;
  }
  ASSERT_EQ(sim->num_planes(), 5u);
  EXPECT_LT(sim->plane(1).point.x, plan.start_x - 2 * plan.radius);  // the front plane, moved away

  std::vector<double> torque;
  const double sign = plan.omega > 0 ? 1.0 : -1.0;
  sim->add_observer(spec.sample_every, [&](const dem::Simulation& s) {
    torque.push_back(-sign * s.mesh(0).torque_about_pivot().y);
  });
  sim->run(plan.steps);
  const RotaryResult r = run_rotary(bed, spec);
  ASSERT_EQ(torque.size(), r.series.size());
  double diff = 0, sd = 0;
  for (std::size_t k = 0; k < torque.size(); ++k) {
    diff = std::max(diff, std::abs(torque[k] - r.series[k].drive_torque));
    sd += r.series[k].drive_torque * r.series[k].drive_torque;
  }
  sd = std::sqrt(sd / double(torque.size()));
  RecordProperty("max_sample_difference_Nm", std::to_string(diff));
  EXPECT_GT(r.mean_drive_torque, 2.0);
  EXPECT_LT(diff, 1e-6 * sd) << "rms torque " << sd;
}
