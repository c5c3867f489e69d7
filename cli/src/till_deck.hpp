#pragma once
// `biotill till DECK.yaml`: a flat YAML map whose keys are the command's long
// option names without the dashes (rpm: 240, depth: 100, blade: it245.stl).
// Values given on the command line win over the deck's. Unknown keys, lists
// or maps → InputError "DECK:line: key 'k': ..." with the closest valid key.
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

namespace biotill::cli {

/// Applies the deck's values to the options of `sub` not given on the command
/// line. Keys naming files (`path_keys`) are resolved relative to the deck's
/// folder. Throws InputError for a missing or malformed deck.
void apply_till_deck(CLI::App& sub, const std::filesystem::path& deck, const std::vector<std::string>& path_keys);

}  // namespace biotill::cli
