// Accuracy on generated photos with known edges: mean distance
// extracted -> true edge <= 0.5 px (clean) / 1.0 px (noisy JPEG), inner and
// outer never swapped, >= 90 % of each true edge within 2 px.
#include <gtest/gtest.h>

#include <cstdlib>
#include <opencv2/imgcodecs.hpp>

#include "biotill/imaging/extract.hpp"
#include "biotill/imaging/synthetic_claw.hpp"
#include "edge_metrics.hpp"

using namespace biotill::imaging;
using biotill::test::coverage;
using biotill::test::mean_distance;

namespace {

struct Score {
  double inner_mean, outer_mean, inner_cov, outer_cov;
  bool swapped;
};

Score score(const SynthClaw& truth, const ExtractResult& r) {
  Score s;
  s.inner_mean = mean_distance(r.claw.inner, truth.inner);
  s.outer_mean = mean_distance(r.claw.outer, truth.outer);
  s.inner_cov = coverage(truth.inner, r.claw.inner, 2.0);
  s.outer_cov = coverage(truth.outer, r.claw.outer, 2.0);
  const double cross = mean_distance(r.claw.inner, truth.outer) + mean_distance(r.claw.outer, truth.inner);
  s.swapped = cross < s.inner_mean + s.outer_mean;
  return s;
}

void run_class(const std::string& difficulty, int count, double max_mean) {
  double worst_mean = 0, worst_cov = 1, sum_mean = 0, worst_tip = 0, worst_xtip = 0, sum_xtip = 0;
  for (int i = 0; i < count; ++i) {
    const std::uint64_t seed = 1000 + 37 * i;
    SynthClaw c = render_synthetic_claw(random_synth_options(seed, difficulty));
    ExtractResult r = extract_claw(c.image, ExtractOptions{}, "synthetic " + difficulty);
    const Score s = score(c, r);
    SCOPED_TRACE(::testing::Message() << difficulty << " seed " << seed << " polarity " << c.polarity << " mirrored "
                                      << c.mirrored << " rotation " << c.rotation_deg << " curvature "
                                      << c.curvature_deg);
    EXPECT_FALSE(s.swapped);
    EXPECT_LE(s.inner_mean, max_mean);
    EXPECT_LE(s.outer_mean, max_mean);
    EXPECT_GE(s.inner_cov, 0.90);
    EXPECT_GE(s.outer_cov, 0.90);
    // A needle tip narrower than about a pixel cannot be seen: the found tip
    // sits a few px short of the true one (recorded in docs/VALIDATION.md).
    const double tip_err = cv::norm(r.claw.tip - c.tip);
    EXPECT_LE(tip_err, std::max(3.0, 0.03 * c.chord_px));
    worst_tip = std::max(worst_tip, tip_err);
    // Extending both edges recovers most of the invisible needle.
    const double xtip_err = cv::norm(r.tip_extrapolated - c.tip) / c.chord_px;
    EXPECT_LE(xtip_err, 0.025);
    worst_xtip = std::max(worst_xtip, xtip_err);
    sum_xtip += xtip_err;
    EXPECT_EQ(r.threshold.polarity == Polarity::Dark ? 1 : -1, c.polarity);
    worst_mean = std::max({worst_mean, s.inner_mean, s.outer_mean});
    worst_cov = std::min({worst_cov, s.inner_cov, s.outer_cov});
    sum_mean += 0.5 * (s.inner_mean + s.outer_mean);
  }
  std::printf("[ %s x%d ] mean edge distance %.3f px (worst %.3f px), worst coverage within 2 px %.1f %%, "
              "worst tip offset %.2f px, extrapolated tip %.2f %% of the chord on average (worst %.2f %%)\n",
              difficulty.c_str(), count, sum_mean / count, worst_mean, 100 * worst_cov, worst_tip, 100 * sum_xtip / count,
              100 * worst_xtip);
  EXPECT_LE(sum_xtip / count, 0.006);
}

// 20 photos per class in ctest; BIOTILL_VALIDATION_PHOTOS=N runs N (the
// numbers in docs/VALIDATION.md come from N = 200).
int photo_count() {
  const char* env = std::getenv("BIOTILL_VALIDATION_PHOTOS");
  return env ? std::max(20, std::atoi(env)) : 20;
}

}  // namespace

TEST(ExtractAccuracy, CleanPhotosWithinHalfPixel) { run_class("clean", photo_count(), 0.5); }

TEST(ExtractAccuracy, NoisyJpegPhotosWithinOnePixel) { run_class("noisy", photo_count(), 1.0); }

TEST(ExtractAccuracy, FilePathJpegRoundTripKeepsAccuracy) {
  // Through an actual JPEG file on disk, as a user's photo arrives.
  SynthClaw c = render_synthetic_claw(random_synth_options(77, "noisy"));
  std::vector<unsigned char> buf;
  cv::imencode(".jpg", c.image, buf, {cv::IMWRITE_JPEG_QUALITY, 80});
  cv::Mat decoded = cv::imdecode(buf, cv::IMREAD_COLOR);
  ExtractResult r = extract_claw(decoded, ExtractOptions{}, "jpeg");
  const Score s = score(c, r);
  EXPECT_FALSE(s.swapped);
  EXPECT_LE(std::max(s.inner_mean, s.outer_mean), 1.0);
}

TEST(ExtractAccuracy, LengthScaleAndAlignedFrame) {
  SynthClaw c = render_synthetic_claw(random_synth_options(5, "clean"));
  ExtractOptions o;
  o.length_mm = 60.0;
  ExtractResult r = extract_claw(c.image, o, "scaled");
  EXPECT_NEAR(r.chord_px * r.frames.mm_per_px, 60.0, 1e-9);
  EXPECT_NEAR(r.chord_px, c.chord_px, 0.01 * c.chord_px);
  // Aligned frame: tip on +x at the chord length, base midpoint at origin,
  // inner edge on average below the outer.
  const auto tip = r.frames.aligned(r.frames.image_mm(r.tip_extrapolated));
  EXPECT_NEAR(tip.x, 60.0, 1e-9);
  EXPECT_NEAR(tip.y, 0.0, 1e-9);
  double yi = 0, yo = 0;
  for (const auto& p : r.claw.inner) yi += r.frames.aligned(r.frames.image_mm(p)).y;
  for (const auto& p : r.claw.outer) yo += r.frames.aligned(r.frames.image_mm(p)).y;
  EXPECT_LT(yi / r.claw.inner.size(), yo / r.claw.outer.size());
  // Round trips between frames.
  const cv::Point2d px(123.25, 456.5);
  const auto back = r.frames.pixel(r.frames.unaligned(r.frames.aligned(r.frames.image_mm(px))));
  EXPECT_NEAR(back.x, px.x, 1e-9);
  EXPECT_NEAR(back.y, px.y, 1e-9);
  // Image frame: bottom-left corner of the image is the origin.
  const auto corner = r.frames.image_mm({-0.5, c.image.rows - 0.5});
  EXPECT_NEAR(corner.x, 0.0, 1e-12);
  EXPECT_NEAR(corner.y, 0.0, 1e-12);
}
