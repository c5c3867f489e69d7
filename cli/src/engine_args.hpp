#pragma once
// --engine bundled|liggghts and --np N, shared by `biotill sim`,
// `biotill till` and `biotill calibrate --test rotary` (docs/liggghts.md,
// docs/studies.md "Engines").
#include <string>

#include <CLI/CLI.hpp>

namespace biotill::cli {

struct EngineArgs {
  std::string engine = "bundled";  ///< bundled (biotill's solver) or liggghts
  int np = 1;                      ///< LIGGGHTS MPI processes
  bool liggghts() const { return engine == "liggghts"; }
};

/// Adds --engine (bundled or liggghts; any other value is a parse error
/// naming it, exit 2) and --np (> 0) to sub.
void add_engine_options(CLI::App& sub, EngineArgs& a);

/// InputError "<command>: --np applies to --engine liggghts; <hint>" for an
/// np other than 1 with the bundled engine.
void check_bundled_np(const EngineArgs& a, const std::string& command, const std::string& hint);

}  // namespace biotill::cli
