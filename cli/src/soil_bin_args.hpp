#pragma once
// Soil-bin options shared by `biotill till` and `biotill calib-test`.
#include <filesystem>
#include <string>

#include "biotill/tillage/presets.hpp"

namespace biotill::cli {

/// "LENGTHxWIDTHxDEPTH" in millimetres (e.g. 800x250x200) to metres;
/// InputError naming the option otherwise.
tillage::BinSize parse_bin_mm(const std::string& s);

/// The bed cache folder: `explicit_dir` if given, else
/// $XDG_CACHE_HOME/biotill/beds, ~/.cache/biotill/beds or the temp folder;
/// empty (no cache) with no_cache.
std::filesystem::path bed_cache_dir(const std::string& explicit_dir, bool no_cache);

}  // namespace biotill::cli
