#include "soil_bin_args.hpp"

#include "biotill/tillage/bin_size_text.hpp"

#include <chrono>
#include <cstdlib>
#include <memory>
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

std::function<void(const tillage::BedProgress&)> bed_progress_printer(const tillage::SettleCriteria& c) {
  using Clock = std::chrono::steady_clock;
  auto last = std::make_shared<Clock::time_point>(Clock::now() - std::chrono::hours(1));
  auto stage = std::make_shared<std::string>();
  return [c, last, stage](const tillage::BedProgress& p) {
    const auto now = Clock::now();
    if (p.stage == *stage && now - *last < std::chrono::seconds(2)) return;
    *stage = p.stage;
    *last = now;
    info(tillage::bed_progress_line(p, c));
  };
}

}  // namespace biotill::cli
