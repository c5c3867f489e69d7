#pragma once
// A bin size written as "LENGTHxWIDTHxDEPTH" in millimetres (decks, options).
#include <string>

#include "biotill/tillage/presets.hpp"

namespace biotill::tillage {

/// "800x250x200" (mm) to metres; InputError naming `what` (an option or a
/// deck key) and the expected form otherwise.
BinSize parse_bin_size_mm(const std::string& text, const std::string& what);

}  // namespace biotill::tillage
