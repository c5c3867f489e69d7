#include "soil_bin_args.hpp"

#include "biotill/tillage/bin_size_text.hpp"

#include <cstdlib>
#include <sstream>

#include "biotill/common/error.hpp"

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

}  // namespace biotill::cli
