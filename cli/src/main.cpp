// biotill: one command line for the photo -> curves -> blade -> soil pipeline.
// Exit codes: 0 success, 1 internal error, 2 bad input or usage,
// 3 numerical failure (no trustworthy answer), 4 file-system error,
// 5 a validation check out of tolerance (biotill validate).
#include <malloc.h>

#include <algorithm>
#include <iostream>

#include "biotill/common/build_id.hpp"
#include "biotill/common/error.hpp"
#include "commands.hpp"

namespace biotill::cli {

namespace {
bool g_quiet = false;
}

std::vector<CommandSpec>& command_registry() {
  static std::vector<CommandSpec> registry;
  return registry;
}

bool register_command(CommandSpec spec) {
  command_registry().push_back(std::move(spec));
  return true;
}

void warn(const std::string& message) { std::cerr << "biotill: warning: " << message << "\n"; }
void info(const std::string& message) {
  if (!g_quiet) std::cerr << message << "\n";
}

}  // namespace biotill::cli

int main(int argc, char** argv) {
  using namespace biotill;
  // Photos give many short-lived 10-100 MB images. glibc maps each such
  // block fresh (and zero-fills it page by page) unless it may keep freed
  // memory on the heap: that costs a 12 MP extract 0.25 s of page faults.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
  CLI::App app{"biotill: from a photo of a claw to fitted curves, blade meshes, simulated tillage in virtual soil "
               "bins, designed experiments, calibration and diagnosis.\n"
               "Units: millimetres for geometry, curves and the CLI; SI inside the solver."};
  app.option_defaults()->always_capture_default();
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("biotill ") + biotill::build_id() + " (" + biotill::git_commit() + ")");
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "Suppress progress messages on stderr");

  auto specs = cli::command_registry();
  std::stable_sort(specs.begin(), specs.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  std::vector<std::pair<CLI::App*, cli::Runner>> commands;
  for (auto& s : specs) {
    CLI::App* sub = app.add_subcommand(s.name, s.description);
    sub->option_defaults()->always_capture_default();
    commands.emplace_back(sub, s.setup(*sub));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  cli::g_quiet = quiet;

  for (auto& [sub, run] : commands) {
    if (!sub->parsed()) continue;
    const std::string who = "biotill " + sub->get_name();
    try {
      return run();
    } catch (const InputError& e) {
      std::cerr << who << ": error: " << e.what() << "\n";
      return 2;
    } catch (const NumericalError& e) {
      std::cerr << who << ": error: " << e.what() << "\n";
      return 3;
    } catch (const IoError& e) {
      std::cerr << who << ": error: " << e.what() << "\n";
      return 4;
    } catch (const std::exception& e) {
      std::cerr << who << ": internal error: " << e.what() << "\n";
      return 1;
    }
  }
  return 1;
}
