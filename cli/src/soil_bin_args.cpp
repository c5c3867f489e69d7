#include "soil_bin_args.hpp"

#include <cstdlib>
#include <sstream>

#include "biotill/common/error.hpp"

namespace biotill::cli {

tillage::BinSize parse_bin_mm(const std::string& s) {
  std::istringstream in(s);
  tillage::BinSize b;
  char x1 = 0, x2 = 0;
  if (!(in >> b.length >> x1 >> b.width >> x2 >> b.depth) || x1 != 'x' || x2 != 'x' || !(in >> std::ws).eof() ||
      !(b.length > 0 && b.width > 0 && b.depth > 0))
    throw InputError("--bin '" + s + "': expected LENGTHxWIDTHxDEPTH in millimetres, e.g. 800x250x200");
  return {b.length * 1e-3, b.width * 1e-3, b.depth * 1e-3};
}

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
