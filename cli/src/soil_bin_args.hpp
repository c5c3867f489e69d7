#pragma once
// Soil-bin options shared by `biotill till` and `biotill calib-test`.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <map>
#include <string>

#include "biotill/tillage/presets.hpp"
#include "biotill/tillage/soil_bin.hpp"

namespace biotill::cli {

/// "LENGTHxWIDTHxDEPTH" in millimetres (e.g. 800x250x200) to metres;
/// InputError naming the option otherwise.
tillage::BinSize parse_bin_mm(const std::string& s);

/// The bed cache folder: `explicit_dir` if given, else
/// $XDG_CACHE_HOME/biotill/beds, ~/.cache/biotill/beds or the temp folder;
/// empty (no cache) with no_cache.
std::filesystem::path bed_cache_dir(const std::string& explicit_dir, bool no_cache);

/// The settle settings of bed preparation as options --settle-mode,
/// --settle-time, ... (tillage::settle_keys(): the same names as the deck
/// keys); texts given land in `texts` by key.
void add_settle_options(CLI::App& sub, std::map<std::string, std::string>& texts);
/// Criteria from the texts (defaults for the rest); InputError naming the
/// option, value, unit and range.
tillage::SettleCriteria settle_from_options(const std::map<std::string, std::string>& texts);
/// How the commands that prepare a bed (till, bed, compare, calib-test)
/// prepare it: the --settle-* texts and the cache's build rule.
struct BedPreparationArgs {
  std::map<std::string, std::string> settle;  ///< --settle-* texts by key
  bool reuse_other_builds = false;            ///< --reuse-other-builds
};
/// --reuse-other-builds, then the --settle-* options (add_settle_options).
void add_bed_preparation_options(CLI::App& sub, BedPreparationArgs& a);
/// The settle criteria, the progress printer and the cache's build rule into
/// `spec`; InputError naming a bad --settle-* value.
void apply_bed_preparation(const BedPreparationArgs& a, tillage::BinSpec& spec);

/// One progress line per settle check on stderr (info()), at most every 2 s
/// of wall time and at the end of each stage.
std::function<void(const tillage::BedProgress&)> bed_progress_printer();

}  // namespace biotill::cli
