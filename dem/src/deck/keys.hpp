#pragma once
// The deck key registry (internal): one row per key, exaDEM style. Paths use
// "[]" for list items, e.g. "materials[].density".
#include <string>
#include <vector>

namespace biotill::dem::detail {

struct DeckKey {
  const char* path;
  const char* type;   ///< number, integer, string, bool, vec3, map, list, or "a | b | c"
  const char* unit;   ///< SI unit, "-" for dimensionless
  const char* def;    ///< default as written in a deck; "required"; "-" for none
  double warn_lo, warn_hi;  ///< usual physical range (outside: a warning); lo > hi: none
  const char* doc;
};

const std::vector<DeckKey>& deck_keys();
/// The row of a registry path, or nullptr.
const DeckKey* find_key(const std::string& path);
/// Valid child keys of a registry path ("" = top level), in table order.
std::vector<std::string> child_keys(const std::string& parent);
/// The child of `parent` closest to `key` by edit distance when close enough
/// to be a misspelling, else "".
std::string closest_key(const std::string& parent, const std::string& key);

}  // namespace biotill::dem::detail
