// Chisel-draft test: the shank mesh (closed, valid, sized as specified), the
// plan's input checks, and two runs in a small quick-scale yrd-loam bed: the
// draft is positive (the soil resists) and larger at 120 mm than at 60 mm.
#include <gtest/gtest.h>

#include <cmath>

#include "empty_bed.hpp"
#include "biotill/common/error.hpp"
#include "biotill/geometry/checks.hpp"
#include "biotill/tillage/chisel.hpp"
#include "expect_error.hpp"

using namespace biotill;
using namespace biotill::tillage;

namespace {
using biotill::tillage::test::empty_bed;

const SoilBed& run_bed() {
  static const SoilBed bed = [] {
    BinSpec s;
    s.size = BinSize{0.5, 0.2, 0.16};
    return prepare_bed(s);
  }();
  return bed;
}

ChiselSpec small(double depth) {
  ChiselSpec s;
  s.depth = depth;
  s.entry = 0.17;
  s.steady = 0.15;
  return s;
}
}  // namespace

TEST(TillageChisel, MeshIsAValidCurvedShankOfTheGivenSize) {
  ChiselGeometry g;
  const geometry::TriMesh m = chisel_mesh(g);
  EXPECT_TRUE(geometry::check_mesh(m).valid());
  const geometry::Box b = geometry::bounding_box(m);
  EXPECT_NEAR(b.size()[1], 25.0, 1e-9);   // width across travel
  EXPECT_NEAR(b.max[0], 0.0, 1e-9);       // nose at x = 0
  EXPECT_NEAR(b.min[2], 0.0, 1e-9);       // lowest point at z = 0
  EXPECT_NEAR(b.max[2], 450.0, 1e-9);     // height
  // The bend carries the point forward: R (1 - cos 60) + point + half chord.
  EXPECT_GT(b.size()[0], 150 * 0.5 + 60 * std::cos(M_PI / 6));
  EXPECT_THROW_MSG(chisel_mesh(ChiselGeometry{25, 40, 15}), InputError, "bend_radius");
}

TEST(TillageChisel, PlanRejectsBadInput) {
  const SoilBed bed = empty_bed(1.0, 0.3, 0.25);
  ChiselSpec s;
  const ChiselResult r = plan_chisel(bed, s);
  EXPECT_NEAR(r.window_begin, 0.25, 1e-12);  // the paper's 0.5 + 0.8 m of 2 m, scaled to 1 m
  EXPECT_NEAR(r.window_end, 0.65, 1e-12);
  EXPECT_NEAR(r.t_end, 0.66 / 0.94, 1e-12);
  s.depth = 0.24;
  EXPECT_THROW_MSG(plan_chisel(bed, s), InputError, "beyond the bin");
  s.depth = -0.1;
  EXPECT_THROW_MSG(plan_chisel(bed, s), InputError, "depth = -0.1");
  s = ChiselSpec{};
  s.speed = 0;
  EXPECT_THROW_MSG(plan_chisel(bed, s), InputError, "speed = 0");
  s = ChiselSpec{};
  s.steady = 0.6;
  EXPECT_THROW_MSG(plan_chisel(bed, s), InputError, "too short");
  s = ChiselSpec{};
  s.geometry.width = 280;
  EXPECT_THROW_MSG(plan_chisel(bed, s), InputError, "geometry.width");
}

TEST(TillageChisel, DraftIsPositiveAndRisesWithDepth) {
  const ChiselResult shallow = run_chisel(run_bed(), small(0.06));
  const ChiselResult deep = run_chisel(run_bed(), small(0.12));
  EXPECT_GT(shallow.mean_draft, 0.5);
  EXPECT_GT(deep.mean_draft, 1.5 * shallow.mean_draft);
  EXPECT_GT(shallow.window_samples, 10);
  std::printf("chisel draft: 60 mm %.2f N (sd %.2f), 120 mm %.2f N (sd %.2f), vertical %.2f / %.2f N, %zu particles\n",
              shallow.mean_draft, shallow.sd_draft, deep.mean_draft, deep.sd_draft, shallow.mean_vertical,
              deep.mean_vertical, shallow.particles);
}
