#include "engine_args.hpp"

#include "biotill/common/error.hpp"
#include "number_checks.hpp"

namespace biotill::cli {

void add_engine_options(CLI::App& sub, EngineArgs& a) {
  sub.add_option("--engine", a.engine, "bundled (biotill's solver) or liggghts (LIGGGHTS 3.8 under mpirun)")
      ->capture_default_str()
      ->check(CLI::IsMember({"bundled", "liggghts"}));
  sub.add_option("--np", a.np, "LIGGGHTS MPI processes (--engine liggghts)")
      ->capture_default_str()
      ->check(positive());
}

void check_bundled_np(const EngineArgs& a, const std::string& command, const std::string& hint) {
  if (!a.liggghts() && a.np != 1)
    throw InputError(command + ": --np applies to --engine liggghts; " + hint);
}

}  // namespace biotill::cli
