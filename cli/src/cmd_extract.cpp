// biotill extract PHOTO --out DIR: photo -> inner and outer claw edges in mm.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>

#include "biotill/common/atomic_write.hpp"
#include "biotill/common/staging_dir.hpp"
#include "biotill/imaging/extract.hpp"
#include "biotill/imaging/extract_output.hpp"
#include "biotill/imaging/photo_io.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "extract_fits.hpp"

namespace biotill::cli {
namespace {

struct ExtractArgs {
  std::string photo, out;
  std::string threshold = "otsu", polarity = "auto", morphology = "open-close";
  double threshold_value = 128, adaptive_offset = 5, presmooth = 1.0;
  int adaptive_block = 0, kernel = 0;
  bool no_fill = false, keep_largest = false, no_subpixel = false;
  double several_ratio = 0.5;
  int min_area = 50;
  double canny_low = 50, canny_high = 150;
  double edge_sigma = 1.0, edge_search = 4.0;
  double corner_scale = 0.025, min_corner = 35.0, base_trim = 3.0;
  double mm_per_px = 0, length_mm = 0;
  int preview_px = 1600;
  std::string fit_outer, fit_inner;
};

Runner setup(CLI::App& sub) {
  auto a = std::make_shared<ExtractArgs>();
  sub.add_option("photo", a->photo, "Photograph of the claw (JPEG, PNG, TIFF, BMP; <= 50 megapixels)")->required();
  sub.add_option("--out", a->out, "Output directory (created; files replaced only when the job succeeds)")->required();
  auto* g1 = "Binarisation";
  sub.add_option("--threshold", a->threshold, "Binarisation: otsu | adaptive | fixed")
      ->check(CLI::IsMember({"otsu", "adaptive", "fixed"}))->group(g1);
  sub.add_option("--threshold-value", a->threshold_value, "Grey level for --threshold fixed (0..255)")
      ->check(CLI::Range(0.0, 255.0))->group(g1);
  sub.add_option("--adaptive-block", a->adaptive_block, "Adaptive threshold block size, px (odd; 0 = short side / 8)")
      ->check(non_negative())->group(g1);
  sub.add_option("--adaptive-offset", a->adaptive_offset, "Adaptive threshold offset from the local mean, grey levels")
      ->group(g1);
  sub.add_option("--polarity", a->polarity, "Object darker (dark) or lighter (light) than the background; auto = "
                                            "decide from the image border")
      ->check(CLI::IsMember({"auto", "dark", "light"}))->group(g1);
  sub.add_option("--presmooth", a->presmooth, "Gaussian sigma before thresholding, px (0 = none)")
      ->check(non_negative())->group(g1);
  auto* g2 = "Mask clean-up";
  sub.add_option("--morphology", a->morphology, "none | open | close | open-close | close-open")
      ->check(CLI::IsMember({"none", "open", "close", "open-close", "close-open"}))->group(g2);
  sub.add_option("--kernel", a->kernel, "Morphology kernel (ellipse) size, px (odd; 0 = short side / 250, >= 3)")
      ->check(non_negative())->group(g2);
  sub.add_flag("--no-fill-holes", a->no_fill, "Do not fill holes inside the object")->group(g2);
  sub.add_flag("--keep-largest", a->keep_largest, "With several similar objects, keep the largest instead of failing")
      ->group(g2);
  sub.add_option("--several-ratio", a->several_ratio,
                 "A second object with this fraction of the largest's area counts as 'several objects'")
      ->check(CLI::Range(0.0, 1.0))->group(g2);
  sub.add_option("--min-area", a->min_area, "Regions smaller than this are specks, px^2")
      ->check(positive())->group(g2);
  auto* g3 = "Edges";
  sub.add_option("--canny-low", a->canny_low, "Canny low hysteresis threshold (stage image)")->group(g3);
  sub.add_option("--canny-high", a->canny_high, "Canny high hysteresis threshold (stage image)")->group(g3);
  sub.add_flag("--no-subpixel", a->no_subpixel, "Keep the traced pixel outline (no sub-pixel refinement)")->group(g3);
  sub.add_option("--edge-sigma", a->edge_sigma, "Gaussian sigma of the grey image for sub-pixel edges, px")
      ->check(non_negative())->group(g3);
  sub.add_option("--edge-search", a->edge_search, "Half-length of the sub-pixel search along the normal, px")
      ->check(CLI::Range(1.0, 50.0))->group(g3);
  sub.add_option("--corner-scale", a->corner_scale, "Scale of the tip/base-corner detector, fraction of the perimeter")
      ->check(CLI::Range(0.005, 0.2))->group(g3);
  sub.add_option("--min-corner", a->min_corner, "Least turning angle of a tip or base corner, degrees")
      ->check(CLI::Range(5.0, 170.0))->group(g3);
  sub.add_option("--base-trim", a->base_trim, "Edge length dropped next to each base corner, px")
      ->check(non_negative())->group(g3);
  auto* g4 = "Scale and output";
  sub.add_option("--mm-per-px", a->mm_per_px, "Scale, mm per pixel (0 = not given)")
      ->check(non_negative())->group(g4);
  sub.add_option("--length-mm", a->length_mm, "Tip-to-base chord length, mm, sets the scale (0 = not given)")
      ->check(non_negative())->group(g4);
  sub.add_option("--preview-px", a->preview_px, "Long side of stage images, overlay and montage tiles, px")
      ->check(CLI::Range(200, 20000))->group(g4);
  sub.add_option("--fit-outer", a->fit_outer, "Also fit the aligned outer edge with this model (e.g. poly:6); "
                                              "empty = no fit")->group(g4);
  sub.add_option("--fit-inner", a->fit_inner, "Also fit the aligned inner edge with this model (e.g. poly:4); "
                                              "empty = no fit")->group(g4);

  return [a]() -> int {
    using namespace biotill::imaging;
    ExtractOptions o;
    o.binarize.method = parse_threshold_method(a->threshold);
    o.binarize.polarity = parse_polarity(a->polarity);
    o.binarize.fixed_threshold = a->threshold_value;
    o.binarize.adaptive_block_px = a->adaptive_block;
    o.binarize.adaptive_offset = a->adaptive_offset;
    o.binarize.presmooth_sigma_px = a->presmooth;
    o.morphology = parse_morphology(a->morphology);
    o.kernel_px = a->kernel;
    o.fill_holes = !a->no_fill;
    o.components.keep_largest = a->keep_largest;
    o.components.several_ratio = a->several_ratio;
    o.components.min_area_px = a->min_area;
    o.canny_low = a->canny_low;
    o.canny_high = a->canny_high;
    o.subpixel = !a->no_subpixel;
    o.refine.smooth_sigma_px = a->edge_sigma;
    o.refine.search_px = a->edge_search;
    o.split.corner_scale_frac = a->corner_scale;
    o.split.min_corner_deg = a->min_corner;
    o.split.base_trim_px = a->base_trim;
    if (a->mm_per_px > 0) o.mm_per_px = a->mm_per_px;
    if (a->length_mm > 0) o.length_mm = a->length_mm;

    LoadedPhoto photo = load_photo(a->photo);
    for (const auto& w : photo.warnings) warn(fmt::format("{}: {}", a->photo, w));
    info(fmt::format("extract: {} ({}x{} px, {})", a->photo, photo.bgr.cols, photo.bgr.rows, photo.format));
    ExtractResult r = extract_claw(photo.bgr, o, a->photo);
    for (const auto& w : r.warnings) warn(fmt::format("{}: {}", a->photo, w));

    StagingDir stage(a->out);
    write_extraction_files(stage, r, photo.bgr, a->preview_px);
    nlohmann::json j = extraction_json(r, o, a->photo);
    if (!a->fit_outer.empty() || !a->fit_inner.empty())
      j["fits"] = fit_extracted_edges(stage, r, photo.bgr, a->fit_outer, a->fit_inner, a->preview_px);
    write_file_atomic(stage.path("extract.json"), j.dump(2) + "\n");
    stage.commit("extract.json");

    const std::string unit = r.frames.scaled ? "mm" : "px";
    std::cout << fmt::format("claw: chord {:.3f} {}, base width {:.3f} {}, outer edge {} points, inner edge {} points\n",
                             r.chord_px * r.frames.mm_per_px, unit,
                             cv::norm(r.claw.base_outer - r.claw.base_inner) * r.frames.mm_per_px, unit,
                             r.claw.outer.size(), r.claw.inner.size());
    if (j.contains("fits"))
      for (const auto& [edge, f] : j["fits"].items())
        std::cout << fmt::format("{} edge: {}   R^2 = {:.6f}\n", edge, f.value("equation", "?"), f.value("r2", 0.0));
    std::cout << "results in " << stage.destination().string() << "/ (extract.json, inner.csv, outer.csv, "
              << "aligned/, stages/, overlay.png, montage.png)\n";
    return 0;
  };
}

}  // namespace

BIOTILL_REGISTER_COMMAND("extract", "Photo of a claw -> inner and outer edges (mm), stage images, overlay", 10, setup);

}  // namespace biotill::cli
