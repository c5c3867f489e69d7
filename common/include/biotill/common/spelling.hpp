#pragma once
// "Did you mean" suggestions for misspelt keys and names (decks, options).
#include <string>
#include <vector>

namespace biotill {

/// Levenshtein distance (insertions, deletions, substitutions).
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The candidate closest to `word` when close enough to be a misspelling
/// (at most a third of its letters wrong, at least 2 allowed), else "".
std::string closest_spelling(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace biotill
