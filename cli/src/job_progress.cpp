#include "job_progress.hpp"

#include <fmt/format.h>

#include "commands.hpp"

namespace biotill::cli {

std::string duration_text(double s) {
  if (s < 0) return "?";
  if (s < 120) return fmt::format("{:.0f} s", s);
  if (s < 7200) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

void print_job_progress(const studies::Progress& p) {
  static std::size_t failures_shown = 0;
  const bool new_failure = p.failed > 0 && p.failed != failures_shown;
  failures_shown = p.failed;
  if (!new_failure && p.done != p.total && p.elapsed_s < 2 && p.done % 10 != 0) return;
  info(fmt::format("  {}/{} jobs ({} computed, {} cached, {} failed{}), {:.2g} jobs/s, ETA {} [{}{}]", p.done, p.total,
                   p.computed, p.cached, p.failed,
                   p.other_build ? fmt::format("; {} cached by another build recomputed", p.other_build) : "",
                   p.rate_per_s, duration_text(p.eta_s), p.last, new_failure ? " failed; no further jobs are started" : ""));
}

}  // namespace biotill::cli
