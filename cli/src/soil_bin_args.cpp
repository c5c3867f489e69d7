#include "soil_bin_args.hpp"

#include "biotill/tillage/bin_size_text.hpp"

#include <chrono>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <sstream>

#include "biotill/common/error.hpp"
#include "commands.hpp"

namespace biotill::cli {

tillage::BinSize parse_bin_mm(const std::string& s) { return tillage::parse_bin_size_mm(s, "--bin"); }

std::filesystem::path bed_cache_dir(const std::string& explicit_dir, bool no_cache) {
  if (no_cache) return {};
  if (!explicit_dir.empty()) return explicit_dir;
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  if (xdg && *xdg) return std::filesystem::path(xdg) / "biotill" / "beds";
  if (home && *home) return std::filesystem::path(home) / ".cache" / "biotill" / "beds";
  return std::filesystem::temp_directory_path() / "biotill-beds";
}

void add_settle_options(CLI::App& sub, std::map<std::string, std::string>& texts) {
  for (const auto& k : tillage::settle_keys())
    sub.add_option("--" + k.key, texts[k.key], k.doc + (k.unit == "-" ? "" : " (" + k.unit + ")"))
        ->group("Bed settling");
}

tillage::SettleCriteria settle_from_options(const std::map<std::string, std::string>& texts) {
  tillage::SettleCriteria c;
  for (const auto& [key, text] : texts) {
    if (text.empty()) continue;
    try {
      tillage::set_settle_key(c, key, text);
    } catch (const InputError& e) {
      throw InputError("--" + std::string(e.what()));
    }
  }
  return c;
}

void add_bed_preparation_options(CLI::App& sub, BedPreparationArgs& a) {
  sub.add_flag("--reuse-other-builds", a.reuse_other_builds,
               "Reuse beds cached by another build of biotill (default: prepare them again, the code may differ)");
  add_settle_options(sub, a.settle);
}

void apply_bed_preparation(const BedPreparationArgs& a, tillage::BinSpec& spec) {
  spec.settle = settle_from_options(a.settle);
  spec.progress = bed_progress_printer();
  spec.reuse_other_builds = a.reuse_other_builds;
}

std::function<void(const tillage::BedProgress&)> bed_progress_printer() {
  using Clock = std::chrono::steady_clock;
  struct State {
    std::mutex mu;
    Clock::time_point last = Clock::now() - std::chrono::hours(1);
    std::string stage;
  };
  auto st = std::make_shared<State>();
  // Study workers may prepare several beds at once: one line at a time.
  return [st](const tillage::BedProgress& p) {
    std::lock_guard<std::mutex> lock(st->mu);
    const auto now = Clock::now();
    if (p.stage == st->stage && now - st->last < std::chrono::seconds(2)) return;
    st->stage = p.stage;
    st->last = now;
    info(tillage::bed_progress_line(p));
  };
}

}  // namespace biotill::cli
