#include "till_deck.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fmt/format.h>

#include "biotill/common/error.hpp"
#include "biotill/common/spelling.hpp"

namespace biotill::cli {


void apply_till_deck(CLI::App& sub, const std::filesystem::path& deck, const std::vector<std::string>& path_keys) {
  if (!std::filesystem::is_regular_file(deck)) throw InputError("deck '" + deck.string() + "' does not exist");
  YAML::Node root;
  try {
    root = YAML::LoadFile(deck.string());
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}: not valid YAML: {}", deck.string(), e.mark.line + 1, e.msg));
  }
  if (!root.IsMap()) throw InputError("deck '" + deck.string() + "': expected a map of option: value");
  std::vector<std::string> valid;
  for (const CLI::Option* o : sub.get_options())
    for (const auto& n : o->get_lnames())
      if (n != "help" && n != "out-of-deck") valid.push_back(n);
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const std::string at = fmt::format("{}:{}: key '{}'", deck.string(), kv.first.Mark().line + 1, key);
    if (std::find(valid.begin(), valid.end(), key) == valid.end()) {
      const std::string best = closest_spelling(key, valid);
      throw InputError(at + " is not an option of `biotill till`" + (best.empty() ? "" : " (did you mean '" + best + "'?)"));
    }
    if (!kv.second.IsScalar()) throw InputError(at + ": expected a single value, not a list or map");
    CLI::Option* o = sub.get_option("--" + key);
    if (o->count() > 0) continue;  // the command line wins
    std::string value = kv.second.as<std::string>();
    if (std::find(path_keys.begin(), path_keys.end(), key) != path_keys.end() &&
        std::filesystem::path(value).is_relative() && std::filesystem::exists(deck.parent_path() / value))
      value = (deck.parent_path() / value).string();
    try {
      if (o->get_type_size() == 0) {  // a flag
        if (value != "true" && value != "false") throw CLI::ConversionError(key, value);
        if (value == "false") continue;
        o->add_result(std::string("true"));
      } else {
        o->add_result(value);
      }
      o->run_callback();
    } catch (const CLI::Error& e) {
      throw InputError(at + ": value '" + value + "' is not valid: " + e.what());
    }
  }
}

}  // namespace biotill::cli
