#pragma once
// Three-axis working resistance of a blade (docs/metrics.md §3; seed 002
// §2.5, Fig. 9): from the force of the soil on the blade F (N, world frame),
//   F1 horizontal = F·forward   (positive along the direction of travel)
//   F2 vertical   = −F·up       (positive pointing down into the soil)
//   F3 lateral    = F·inward    (positive along the shaft axis, toward the
//                                roller centre from the blade)
#include <cstddef>
#include <vector>

#include "biotill/dem/vec3.hpp"
#include "biotill/tillage/torque.hpp"

namespace biotill::tillage {

/// Unit directions of the seed-002 frame; normalised on use, must be
/// mutually orthogonal (|cos| < 1e-6) or InputError.
struct ResistanceFrame {
  dem::Vec3 forward{1, 0, 0};
  dem::Vec3 up{0, 0, 1};
  dem::Vec3 inward{0, 1, 0};
};

struct ThreeAxisResistance {
  std::vector<double> horizontal_N;  ///< F1
  std::vector<double> vertical_N;    ///< F2
  std::vector<double> lateral_N;     ///< F3
};

/// Per-sample F1, F2, F3. Throws InputError on an empty series or a bad frame.
ThreeAxisResistance three_axis_resistance(const std::vector<dem::Vec3>& force_on_blade_N,
                                          const ResistanceFrame& frame);

struct ComponentStats {
  double mean_N = 0;
  double min_N = 0;
  double max_N = 0;
  double peak_abs_N = 0;  ///< largest |F|
};

struct ThreeAxisStats {
  ComponentStats horizontal, vertical, lateral;
  std::size_t samples = 0;
  TimeWindow window;
};

/// Statistics over the samples with t in `window`.
ThreeAxisStats three_axis_stats(const std::vector<double>& t_s, const std::vector<dem::Vec3>& force_on_blade_N,
                                const ResistanceFrame& frame, TimeWindow window);

}  // namespace biotill::tillage
