#include "biotill/tillage/bin_size_text.hpp"

#include <sstream>

#include "biotill/common/error.hpp"

namespace biotill::tillage {

BinSize parse_bin_size_mm(const std::string& s, const std::string& what) {
  std::istringstream in(s);
  BinSize b;
  char x1 = 0, x2 = 0;
  if (!(in >> b.length >> x1 >> b.width >> x2 >> b.depth) || x1 != 'x' || x2 != 'x' || !(in >> std::ws).eof() ||
      !(b.length > 0 && b.width > 0 && b.depth > 0))
    throw InputError(what + " '" + s + "': expected LENGTHxWIDTHxDEPTH in millimetres, e.g. 800x250x200");
  return {b.length * 1e-3, b.width * 1e-3, b.depth * 1e-3};
}

}  // namespace biotill::tillage
