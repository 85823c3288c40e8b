#pragma once
// The valid word nearest to a mistyped one, for "did you mean" in usage errors.
#include <cstddef>
#include <string>
#include <vector>

namespace lidar_slam {

/// Levenshtein distance: insertions, deletions and substitutions of one character.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The candidate nearest to `word` (the first of equals), or "" when none is close enough to
/// be a likely typo: more than half of the word's characters, and at least 3, would change.
std::string nearest_word(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace lidar_slam
